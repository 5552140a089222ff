"""Corrections that name the rule they change by its ids or its kind of place, rather than
being read against the latest rule: "Robot 4 is exempt from the depot 1 ban" (:func:`exempt_from`:
a narrow aimed at the rule that names depot 1), "drop robot 5 from the task 10 rule" and "robot 6
goes on the depot 1 list too" (:func:`dropped_from`, :func:`added_to`), "it's task 41 for robot
15" and "depot 2 for robot 7, not depot 1" (:func:`for_ids`: a replace aimed at the rule of robot
15 or 7) and "move the depot ban to robot 11" (:func:`moved`: a replace aimed at the rule with one
depot), as :func:`nl2ltl.corrections.parse_directive` reads them (lower-cased text).

>>> exempt_from("robot 4 is exempt from the depot 1 ban.").about[0].ids
(1,)
>>> moved("move the depot ban to robot 11").place_kinds
('depot',)
"""

from __future__ import annotations

import re
from dataclasses import replace

from nl2ltl import correction_cues as cues
from nl2ltl import replacement_cues as swaps
from nl2ltl import which_rule_cues as which
from nl2ltl.correction_bodies import shifted
from nl2ltl.correction_cues import only_ids
from nl2ltl.directive import BARE_KIND, Directive
from nl2ltl.mentions import Mention, mentions

__all__ = [
    "added_to",
    "aimed_at_kind",
    "described",
    "dropped_from",
    "exempt_from",
    "for_ids",
    "moved",
    "named_for",
]

#: "Robot 4 is exempt from the depot 1 ban": the ids that leave the rule, and the rule's ids.
_EXEMPT_FROM = re.compile(
    r"^\W*(?P<who>.+?)\s+(?:is|are)\s+(?:now\s+|also\s+)?(?:exempt(?:ed)?|excused|spared"
    r"|excluded|released|let off)\s+from\s+(?:the|that|this|my|our)\s+(?P<ids>[\w\s#-]{0,40}?)"
    r"\s*(?:rule|ban|restriction|one|order)\b(?:\s+(?:too|as well|either))?[\s.!]*$"
)


#: "exempt robot 3 from the first rule", "excuse robot 2 from the depot 1 ban": the ids before
#: "from", and the rule after it (by its place or its ids).
_EXEMPT_WHO = re.compile(
    r"^(?:please\s+)?(?:exempt|excuse|spare|exclude|release|let\s+off)\s+(?P<who>.+?)\s+from\s+"
    r"(?:the|that|this|my)\s+(?:(?P<ord>first|second|third|fourth|fifth|last)\s+|(?P<ids>[\w\s#-]"
    r"{0,40}?)\s*)(?:rule|ban|restriction|one|order)\b"
)


def exempt_from(text: str) -> Directive | None:
    """ "Robot 4 is exempt from the depot 1 ban": a narrow of the robots before "exempt", aimed
    at the rule that names the ids after "from the" (the latest rule of those robots where it
    names none); None for any other text."""
    m = _EXEMPT_FROM.match(text)
    told = _EXEMPT_WHO.match(_without_lead(text)) if m is None else None
    if told and mentions(told["who"]) and only_ids(told["who"]):  # "exempt robot 3 from ..."
        place = which.PLACES_IN_LIST.get(told["ord"] or "", None)
        if told["ord"] == "last":
            place = -1
        abouts = mentions(told["ids"] or "")
        return Directive("narrow", body=text, new=mentions(told["who"]), about=abouts, target=place)
    if m is None or not mentions(m["who"]) or not only_ids(m["who"]):
        return None
    abouts = mentions(m["ids"])
    if abouts and not only_ids(m["ids"]):
        return None
    return Directive("narrow", body=text, new=mentions(m["who"]), about=abouts)


#: "drop robot 5 from the task 10 rule", "take robot 2 off the depot 1 list": the ids that leave
#: the rule, and the rule's ids.
_DROP_FROM = re.compile(
    r"^(?:please\s+|pls\s+)?(?:drop|remove|take|leave|strike|cross|scratch|scrap|exclude|pull"
    r"|delete)\s+(?P<who>.+?)\s+"
    r"(?:off|out\s+of|from)\s+(?:the|that|this|my)\s+(?P<ids>[\w\s#-]{0,40}?)\s*(?:rule|ban"
    r"|restriction|list|one)\b[\s.!]*$"
)
#: "robot 6 goes on the depot 1 list too", "add robot 4 to the task 9 ban": the ids that join
#: the rule, and the rule's ids.
_ADD_TO = re.compile(
    r"^(?:(?:please\s+|pls\s+)?(?:add|put)\s+(?P<who>.+?)\s+(?:on|onto|to|in|into)"
    r"|(?P<who2>.+?)\s+(?:goes|go|belongs?|is\s+added|gets\s+added|joins|should\s+go|can\s+go)"
    r"(?:\s+(?:on|onto|to|in|into))?)\s+(?:the|that|this|my)\s+(?P<ids>[\w\s#-]{0,40}?)\s*"
    r"(?:list|rule|ban|restriction)\b(?:\s*,?\s*(?:too|as\s+well|also))?[\s.!]*$"
)


#: "the depot rule applies to robot 2 as well": the ids that join the rule, after it.
_APPLIES_TO = re.compile(
    r"^(?:the|that|this|my)\s+(?P<ids>[\w\s#-]{0,40}?)\s*(?:rule|ban|restriction|one)\s+"
    r"(?:also\s+|now\s+)?(?:applies|goes|holds)\s+(?:to|for)\s+(?P<who>.+?)"
    r"(?:\s*,?\s*(?:too|as\s+well|also))?[\s.!]*$"
)
#: The nouns that name a rule, which the two forms above end with.
_RULE_NOUN = re.compile(r"\b(?:rule|ban|restriction|list|one)\b")


def _without_lead(text: str) -> str:
    for cue in (cues.INTERJECTION, cues.WEAK, cues.INTERJECTION):
        lead = cue.match(text)
        text = text[lead.end() :] if lead else text  # "on reflection, drop", "actually, add"
    return text


def dropped_from(text: str) -> Directive | None:
    """ "Drop robot 5 from the task 10 rule": a narrow of the ids before "from", aimed at the
    rule that names the ids after it, or at the rule before that holds them where a kind names
    the rule ("from the depot rule"); None for any other text ("drop robot 2 from that" is a
    narrow of the rule before)."""
    if not _RULE_NOUN.search(text):
        return None
    text = _without_lead(text)
    m = _DROP_FROM.match(text)
    bare = re.fullmatch(r"#?(\d+)(?:\s*(?:,|and|&)\s*#?(\d+))*", m["who"].strip()) if m else None
    if m is not None and bare and _KIND_ONLY.match(m["ids"]):  # "take 4 off that list"
        ids = tuple(int(n) for n in re.findall(r"\d+", m["who"]))
        return Directive("narrow", body=text, new=(Mention(BARE_KIND, ids, 0, 0),))
    if m is None or not mentions(m["who"]) or not only_ids(m["who"]):
        return None
    abouts = mentions(m["ids"])
    if not abouts and _KIND_ONLY.match(m["ids"]):  # "remove robot 17 from the depot rule"
        return Directive("narrow", body=text, new=mentions(m["who"]))
    if not abouts or not only_ids(m["ids"]):
        return None
    return Directive("narrow", body=text, new=mentions(m["who"]), about=abouts)


#: A rule named by its kind of place or rule only ("the depot rule", "that ban").
_KIND_ONLY = re.compile(r"^(?:(?:depot|task|robot|ordering|order|safety|precedence)s?)?\s*$")


def added_to(text: str) -> Directive | None:
    """ "Robot 6 goes on the depot 1 list too": a widening by the ids before the list, aimed at
    the latest rule that names the ids of the list; None for any other text."""
    if not _RULE_NOUN.search(text):
        return None
    text = _without_lead(text)
    applies = _APPLIES_TO.match(text)
    if applies and mentions(applies["who"]) and only_ids(applies["who"]):
        news = shifted(mentions(applies["who"]), applies.start("who"))
        if _KIND_ONLY.match(applies["ids"]):  # "the depot rule applies to robot 2 as well"
            return Directive("widen", body=text, new=news)
        text = f"add {applies['who']} to the {applies['ids']} rule"
    m = _ADD_TO.match(text)
    who = m["who"] or m["who2"] if m else ""
    if m is None or not mentions(who) or not only_ids(who):
        return None
    abouts = mentions(m["ids"])
    if not abouts or not only_ids(m["ids"]):
        return None
    news = shifted(mentions(who), m.start("who") if m["who"] else m.start("who2"))
    if {x.kind for x in news} & {x.kind for x in abouts}:
        return None  # "add depot 2 to the depot 1 rule": not ids of another kind
    return Directive("widen", body=text, new=news, old=abouts)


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


#: "the task 9 ban is for robot 7", "the depot rule should be robot 5": a rule named by its ids
#: or its kind of place, then the ids it is for.
_NAMED_FOR = re.compile(
    r"^\W*(?:(?:make|change|set|narrow|restrict|limit|cut|correct|fix)\s+)?(?:the|that|my)\s+"
    r"(?P<desc>(?:depot|task|job)s?(?:\s*#?\d+)?)\s+(?:rule|ban|restriction|one)\s+(?:(?:is|was|should\s+(?:only\s+)?(?:be|cover|apply\s+to|read)"
    r"|should\s+have\s+been|(?:only\s+)?covers?|applies\s+to|to)\s+)?(?:(?:meant|supposed\s+to"
    r"\s+be|intended)\s+)?(?:for\s+)?(?P<new>[^.;!?]+?)(?:\s*,?\s*(?:instead|actually|only"
    r"|not the rest|not the others))?[\s.!]*$"
)


def named_for(text: str) -> Directive | None:
    """ "the task 9 ban is for robot 7": a replace of the robots of the rule that names task 9;
    "the depot rule should be robot 5": of the rule with one depot; None for any other text."""
    m = _NAMED_FOR.match(text)
    if m is None or not mentions(m["new"]) or not only_ids(m["new"]):
        return None
    news = shifted(mentions(m["new"]), m.start("new"))
    if any(x.kind != "robot" for x in news):
        return None  # a place for the rule of a place is a replace the other cues read
    abouts = mentions(m["desc"])
    if abouts:
        return Directive("replace", body=text, new=news, about=abouts)
    kinds = tuple(k for k, p in which.PLACE_WORD.items() if p.search(m["desc"]))
    return Directive("replace", body=text, new=news, place_kinds=kinds) if kinds else None


#: "for the depot rule", "to the depot ban", "in the order", "for the task one": the kind of
#: rule a replace or a widening is for.
_DESCRIBED = re.compile(
    r"\b(?:for|to|on|in|of|from)\s+(?:the|that|this|my)\s+(?P<what>depot|task|job|order(?:ing)?"
    r"|sequence|chain|precedence)(?:\s+(?:rule|ban|one|restriction|list))?\b(?!\s*#?\d)"
)


def described(text: str, d: Directive) -> Directive:
    """``d`` (a replace or a widening) aimed at the kind of rule ``text`` names ("add robot 8 to
    the depot ban": a rule with a depot; "in the order, make it task 5": a precedence); ``d``
    itself where it names none or is aimed already."""
    if d.kind not in ("replace", "widen") or d.about or d.target is not None or d.place_kinds:
        return d
    m = _DESCRIBED.search(text)
    if m is None or d.family:
        return d
    return aimed_at_kind(d, m["what"])


#: The words that name a rule by its kind of place, and the kinds they name; any other word of
#: :func:`aimed_at_kind` names an ordering.
_PLACE_OF_WORD = {"depot": ("depot",), "task": ("task",), "job": ("task",)}


def aimed_at_kind(d: Directive, what: str) -> Directive:
    """``d`` aimed at the rules of the kind ``what`` names: "depot(s)" a rule with a depot,
    "task(s)" or "job(s)" one with a task, any other word ("order", "sequence") a precedence."""
    kinds = _PLACE_OF_WORD.get(what.removesuffix("s"))
    return replace(d, place_kinds=kinds) if kinds else replace(d, family="sequential")


def for_ids(text: str) -> Directive | None:
    """ "and it's task 41 for robot 15": a replace aimed at the rule of robot 15, where the new
    ids are of another kind than those that name the rule; None for any other text."""
    m = swaps.FOR_IDS.match(text.strip())
    if m is None:
        return _for_ids_not(text)
    new, about = (m["new"], m["about"]) if m["new"] else (m["new2"], m["about2"])
    news, abouts = mentions(new), mentions(about)
    if not news or not abouts or not only_ids(new) or not only_ids(about):
        return None
    if {x.kind == "robot" for x in news} & {x.kind == "robot" for x in abouts}:
        return None
    at = text.index(new)
    return Directive("replace", body=text, new=shifted(news, at), about=abouts)


def _for_ids_not(text: str) -> Directive | None:
    """ "wait, depot 2 for robot 7, not depot 1": a replace of depot 1 by depot 2, aimed at the
    rule of robot 7 (the new and the old ids of one kind, the rule's of another); None for any
    other text."""
    if " for " not in text or not re.search(r"\b(?:not|instead|rather)\b", text):
        return None
    said = text
    for cue in (cues.INTERJECTION, cues.STRONG, cues.WEAK, cues.INTERJECTION):
        lead = cue.match(text)
        text = text[lead.end() :] if lead else text
    if text == said:
        return None  # "depot 3 for robot 10, not depot 2" with no correction word: a rule
    m = swaps.FOR_NOT.match(text.strip())
    if m is None or not all(only_ids(m[g]) and mentions(m[g]) for g in ("new", "about", "old")):
        return None
    news, abouts, olds = (mentions(m[g]) for g in ("new", "about", "old"))
    robots = {x.kind == "robot" for x in news}
    if robots != {x.kind == "robot" for x in olds} or robots & {x.kind == "robot" for x in abouts}:
        return None
    at = text.index(m["new"])
    return Directive("replace", body=text, new=shifted(news, at), old=olds, about=abouts)
