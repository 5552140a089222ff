"""Corrections that name the rule they change by its ids or its kind of place, rather than
being read against the latest rule: "Robot 4 is exempt from the depot 1 ban" (:func:`exempt_from`:
a narrow aimed at the rule that names depot 1) and "move the depot ban to robot 11"
(:func:`moved`: a replace aimed at the rule with one depot), as :func:`nl2ltl.corrections.
parse_directive` reads them (lower-cased text).

>>> exempt_from("robot 4 is exempt from the depot 1 ban.").about[0].ids
(1,)
>>> moved("move the depot ban to robot 11").place_kinds
('depot',)
"""

from __future__ import annotations

import re

from nl2ltl import correction_cues as cues
from nl2ltl import which_rule_cues as which
from nl2ltl.correction_bodies import shifted
from nl2ltl.correction_cues import only_ids
from nl2ltl.directive import Directive
from nl2ltl.mentions import mentions

__all__ = ["exempt_from", "moved"]

#: "Robot 4 is exempt from the depot 1 ban": the ids that leave the rule, and the rule's ids.
_EXEMPT_FROM = re.compile(
    r"^\W*(?P<who>.+?)\s+(?:is|are)\s+(?:now\s+|also\s+)?(?:exempt(?:ed)?|excused|spared"
    r"|excluded|released|let off)\s+from\s+(?:the|that|this|my|our)\s+(?P<ids>[\w\s#-]{0,40}?)"
    r"\s*(?:rule|ban|restriction|one|order)\b[\s.!]*$"
)


def exempt_from(text: str) -> Directive | None:
    """ "Robot 4 is exempt from the depot 1 ban": a narrow of the robots before "exempt", aimed
    at the rule that names the ids after "from the" (the latest rule of those robots where it
    names none); None for any other text."""
    m = _EXEMPT_FROM.match(text)
    if m is None or not mentions(m["who"]) or not only_ids(m["who"]):
        return None
    abouts = mentions(m["ids"])
    if abouts and not only_ids(m["ids"]):
        return None
    return Directive("narrow", body=text, new=mentions(m["who"]), about=abouts)


#: "move the depot ban to robot 11", "give the robot 3 rule to robot 5": a rule named by its
#: description, and the ids it goes to.
_MOVE_TO = re.compile(
    r"^\W*(?:(?:please|pls|then|so|ok|okay)\s*,?\s+)?(?:move|give|transfer|shift|switch|reassign"
    r"|hand|put)\s+(?:the|that|this|my)\s+(?P<desc>[\w\s#-]{0,40}?)\s*(?:ban|rule|restriction"
    r"|one)\s+(?:over\s+)?(?:to|onto|on)\s+(?P<new>[^.;!]+?)(?:\s+instead)?[\s.!]*$"
)


def moved(text: str) -> Directive | None:
    """ "move the depot ban to robot 11": a replace of the rule's ids of the new ids' kind, in
    the rule the description names (its ids, else its kind of place); None for any other
    text."""
    for cue in (cues.INTERJECTION, cues.WEAK, cues.INTERJECTION):
        lead = cue.match(text)
        text = text[lead.end() :] if lead else text  # "on reflection, move", "actually, move"
    m = _MOVE_TO.match(text)
    if m is None or not mentions(m["new"]) or not only_ids(m["new"]):
        return None
    news = shifted(mentions(m["new"]), m.start("new"))
    abouts = mentions(m["desc"])
    if abouts and not only_ids(m["desc"]):
        return None
    kinds = tuple(k for k, p in which.PLACE_WORD.items() if p.search(m["desc"]))
    if not abouts and not kinds:
        return Directive("replace", body=text, new=news)  # "move that ban to robot 11"
    return Directive("replace", body=text, new=news, about=abouts, place_kinds=kinds)
