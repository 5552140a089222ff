"""Corrections aimed at a rule by what they say of it, and the ids meant said after an
explanation, for :func:`nl2ltl.corrections.parse_directive`.

:func:`aimed_edit` reads a correction that names its rule by its ids ("regarding robot 3: it's
depot 1, not depot 2", "for robot 15 it's task 41", "what I said about task 4 - make it task
5"), by its kind ("on the depot rule, just robot 5", "make the depot ban robots 10 to 14") or
by what it drops or adds ("drop robot 5 from the task 10 rule"), after any opening words
("actually,", "correction -", "fifth,"). :func:`meant_at_end` reads the ids meant at the end of
a statement that first explains itself ("ugh, typo on my side, make that task 13", "i'm
thinking of the wrong robot - it's robot 3"). Both take the parser of a whole correction, which
reads the fix after the words that aim it.

>>> from nl2ltl.corrections import parse_directive
>>> aimed_edit("regarding robot 3: it's depot 1, not depot 2", parse_directive).about[0].ids
(3,)
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import replace

from nl2ltl import correction_cues as cues
from nl2ltl import which_rule_cues as which
from nl2ltl.correction_cues import only_ids
from nl2ltl.directive import Directive
from nl2ltl.mentions import mentions
from nl2ltl.named_rule_edits import (
    added_to,
    aimed_at_kind,
    dropped_from,
    exempt_from,
    for_ids,
    moved,
    named_for,
)
from nl2ltl.pair_fixes import parse_pairs

__all__ = ["aimed_edit", "meant_at_end"]

#: A parser of a whole correction (:func:`nl2ltl.corrections.parse_directive`).
Parse = Callable[[str], Directive | None]

#: "regarding robot 3: it's depot 1, not depot 2": the ids that name the rule, then its fix.
_ABOUT_IDS = re.compile(
    rf"^\W*(?:and\s+)?(?:{which.ABOUT}|(?:change|fix|update|amend|edit)|in|for|on)\s+(?:the\s+)?"
    r"(?P<ids>[^:;,-]+?)(?:\s+(?:rule|ban|one|restriction|order(?:ing)?)s?)?"
    r"\s*(?::|,|;|\s[-\u2013\u2014]+|\s+(?=so\b|to\b|make\b|just\b|only\b))\s*(?P<rest>.+)$"
)
_SAYS_SO = re.compile(r"\b(?:it'?s|it is|is|was|that'?s)\b")
#: The words that name a rule by its kind before its fix ("on the depot rule, just robot 5").
_KIND_WORDS = frozenset(
    {"depot", "depots", "task", "tasks", "job", "jobs", "order", "ordering", "sequence"}
    | {"chain", "precedence"}
)
#: How the fix after the ids may open ("so it's about robot 6 instead of robot 2", "it should
#: be task 13 before task 14", "to robot 6"): as "make it ...".
_FIX_LEAD = re.compile(
    r"^(?:so\s+(?:that\s+)?|to\s+)?(?:(?:it|that)\s*(?:'s|is|should be|needs to be|has to be"
    r"|should say|should read)(?:\s+(?:about|for))?\s+|make it\s+)?"
)


def _about_ids(text: str, parse: Parse) -> Directive | None:
    """ "Regarding robot 3: it's depot 1, not depot 2", "About the depot 2 ban - that's for
    robot 6": the correction after the ids, aimed at the rule that names them; None for any
    other text."""
    m = _ABOUT_IDS.match(text)
    if m is None:
        return None
    if m["ids"] in _KIND_WORDS:  # "on the depot rule, just robot 5": the rule with a depot
        d = parse(m["rest"])
        if d is None or d.kind not in ("replace", "narrow", "widen") or d.about or d.place_kinds:
            return None
        return aimed_at_kind(d, m["ids"])
    if not mentions(m["ids"]) or not only_ids(m["ids"]) or _SAYS_SO.search(m["ids"]):
        return None  # "for robot 17 it's task 31, not 30": the fix for_ids reads
    rest = m["rest"]
    fix = _FIX_LEAD.match(rest)
    led = fix is not None and fix.end() > 0
    d = parse("make it " + rest[fix.end() :] if led else rest)  # type: ignore[union-attr]
    if d is not None and d.kind == "restate":
        d = None
    if d is None and led:  # "it should be task 13 before task 14": the whole rule
        d = parse("correction: " + rest[fix.end() :])  # type: ignore[union-attr]
    if d is None or d.kind not in ("replace", "narrow", "widen", "restate") or d.about or d.target:
        return None
    about = mentions(m["ids"])
    if d.kind == "replace" and not d.old and {n.kind for n in d.new} == {a.kind for a in about}:
        return replace(d, old=about)  # "what I said about task 4 - make it task 5": 4 goes
    return replace(d, about=about)


def _named_rule_edit(low: str, parse: Parse) -> Directive | None:
    """A correction aimed at the rule its ids or its kind name ("regarding robot 3: ...", "for
    robot 15 it's task 41", "drop robot 5 from the task 10 rule"), or None."""
    about = _about_ids(low, parse) or for_ids(low) or exempt_from(low) or moved(low)
    about = about or parse_pairs(low) or named_for(low)  # "wrong way round, 12 gets 31 ..."
    return about or dropped_from(low) or added_to(low)  # "drop robot 5 from the task 10 rule"


def aimed_edit(low: str, parse: Parse) -> Directive | None:
    """The correction the lower-cased statement ``low`` aims at a rule by its ids or its kind
    (see the module), after any opening words; None where it aims at none."""
    about = _named_rule_edit(low, parse)
    rest = low
    while about is None:  # "quick fix: for robot 17 it's task 31", "actually, make the ..."
        leads = (
            cue.match(rest) for cue in (cues.INTERJECTION, cues.STRONG, cues.WEAK, _LIST_ORDINAL)
        )
        lead = next((m for m in leads if m is not None and m.end()), None)
        if lead is None:
            break
        rest = rest[lead.end() :].lstrip(" ,:\u2013\u2014-")
        about = _named_rule_edit(rest, parse)
    return about


def meant_at_end(low: str, parse: Parse) -> Directive | None:
    """The replace by the ids meant at the end of ``low`` after what it says of them ("typo on
    my side, make that task 13"); None where it ends with none, or is a permission ("robot 2 is
    fine at task 4 after all, it's just task 3": a lift)."""
    fix = _FIX_AT_END.search(low)
    if fix is None or fix.start("fix") == 0 or cues.PERMITS.search(low[: fix.start()]):
        return None
    if only_ids(fix["ids"]) and mentions(fix["ids"]):
        return parse("make that " + fix["ids"])
    return None


#: The ids meant, at the end of a statement after what it says of them ("ugh, typo on my side,
#: make that task 13", "i'm thinking of the wrong robot - it's robot 3").
_FIX_AT_END = re.compile(
    r"(?:[,;:]|\s[-\u2013\u2014]+)\s*(?P<fix>(?:make (?:that|it)|it'?s|it is|that'?s)\s+"
    r"(?P<ids>[^,;:.!?]+?))[\s.!]*$"
)

#: The word that places a statement in a list ("fifth, narrow the depot 5 rule to ...").
_LIST_ORDINAL = re.compile(
    r"(?:first|second|third|fourth|fifth|sixth|finally|lastly|last thing|one more thing)\s*[,:-]\s*"
)
