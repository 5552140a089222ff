"""One statement that makes several corrections: "Remove robot 1, add robot 3", "Drop robot 5 and
add robot 6", "Forget the first rule and make the second one robot 2".

:func:`parse_directives` reads a statement as the corrections it makes, in order: one
:class:`~nl2ltl.corrections.Directive` where the whole statement is one, else the pieces it
falls into at a comma, a semicolon, a spaced dash or "and" (never inside a list of ids), where
every piece is a correction of its own; else none. A withdrawal that goes on to a correction of
another kind is two ("forget the first rule and make the second one robot 2"). All of them
apply to the rules as they stood before the statement, so a withdrawal among them goes last:
"the second one" still names the rule that was second when the operator wrote it.

>>> [d.kind for d in parse_directives("Remove robot 1, add robot 3.")]
['narrow', 'widen']
>>> parse_directives("Robot 5 must avoid depot 2, and robot 6 too.")
()
"""

from __future__ import annotations

import re
from dataclasses import replace

from nl2ltl import which_rule_cues as which
from nl2ltl.correction_rewrites import WRONG_SHOULD
from nl2ltl.corrections import Directive, parse_directive
from nl2ltl.mentions import mentions

__all__ = ["parse_directives"]

#: Where a statement of several corrections falls into pieces.
_CUT = re.compile(r"\s*[,;]\s*(?:and\s+)?(?:then\s+)?|\s+[-\u2013\u2014]+\s+|\s+and\s+(?:then\s+)?")

#: The words a correction after the first opens with ("add robot 3", "make the second one ...").
_OPENS = re.compile(
    r"(?:please\s+)?(?:remove|drop|add|delete|forget|scratch|scrap|make|change|swap|replace|include"
    r"|plus|undo|ignore|cancel|disregard|take|leave|strike|put|also|but not|not|except|and"
    r"|in (?=(?:rule|item|line|point) ?#?\d|the (?:first|second|third|last) (?:rule|one))"
    r"|(?:for|on) (?=the (?:first|second|third|fourth|last|depot|task|order\w*)\b"
    r"|(?:robots?|tasks?|depots?) ?#?\d))\b",
    re.IGNORECASE,
)

#: At most this many corrections in one statement.
_MOST = 3


def parse_directives(text: str) -> tuple[Directive, ...]:
    """The corrections ``text`` makes, in the order they apply (see the module); () if it is
    not a correction."""
    text = WRONG_SHOULD.sub(" is wrong, make it ", text)  # "item 2 is wrong, it should be ..."
    whole = parse_directive(text)
    if whole is not None and whole.kind != "cancel":
        return (whole,)
    cuts = [c for c in _CUT.finditer(text) if _OPENS.match(text, c.end())]
    if not cuts:
        return (whole,) if whole else ()  # no piece opens as a correction: one statement
    inside = [(m.start, m.end) for m in mentions(text)]
    cuts = [c for c in cuts if not any(a < c.start() < b for a, b in inside)]
    found = _pieces(text, tuple((c.start(), c.end()) for c in cuts), 0, _MOST)
    if found is None or len(found) < 2 or (whole and all(d.kind == "cancel" for d in found)):
        return (whole,) if whole else ()  # "forget the first rule and robot 3": one withdrawal
    fixed = _said_wrong_then_fixed(found) or _struck_then_fixed(found)
    if fixed is not None:
        return (fixed,)
    return tuple(sorted(found, key=lambda d: d.kind == "cancel"))  # a withdrawal last


#: A withdrawal that only says a rule is wrong ("the second one is wrong").
_SAID_WRONG = re.compile(
    r"\b(?:is|was|are|were)\s+(?:wrong|incorrect|a mistake|a typo|not right)\b"
)
#: The rule a withdrawal names by its place or number ("the second rule", "rule 2").
_PLACE = {"first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "last": -1}


def _said_wrong_then_fixed(found: tuple[Directive, ...]) -> Directive | None:
    """ "The second rule is wrong, make it task 15 before task 17": not a withdrawal and a new
    rule but one correction of the rule said to be wrong (aimed at it where it names it by its
    place or number); None for other corrections."""
    if len(found) != 2 or found[0].kind != "cancel" or not _SAID_WRONG.search(found[0].body):
        return None
    fix = found[1]
    if fix.kind not in ("restate", "replace") or fix.target is not None:
        return None
    ref = which.RULE_REF.search(found[0].body)
    if ref is None or (ref["ord"] and not re.search(r"\b(?:rule|one|item|line)\b", ref[0])):
        return fix  # "the second ordering is wrong, ...": the rule the fix shares ids with
    return replace(fix, target=int(ref["n"]) if ref["n"] else _PLACE.get(ref["ord"], -1))


def _struck_then_fixed(found: tuple[Directive, ...]) -> Directive | None:
    """ "Scratch that - make it off-limits for robots 2 and 3 both": a bare withdrawal, then the
    rule or ids meant: one correction, the fix; None for other corrections."""
    if len(found) != 2 or found[1].kind not in ("restate", "replace"):
        return None
    d = found[0]
    named = d.new or d.item is not None or d.items or d.part or d.family or d.place_kinds
    if d.kind != "cancel" or named or d.words or d.every:
        return None
    return found[1]


def _piece(text: str) -> Directive | None:
    return parse_directive(text) if mentions(text) or text.strip(" .!") else None


def _pieces(
    text: str, cuts: tuple[tuple[int, int], ...], at: int, most: int
) -> tuple[Directive, ...] | None:
    """The directives of ``text[at:]`` cut at some of ``cuts``, each piece a directive, with the
    fewest pieces (at most ``most``); None if there are none."""
    rest = parse_directive(text[at:]) if at and text[at:].strip(" .!") else None
    if rest is not None:
        return (rest,)
    if most < 2:
        return None
    for a, b in cuts:
        if a <= at:
            continue
        head = _piece(text[at:a])
        if head is None:
            continue
        tail = _pieces(text, cuts, b, most - 1)
        if tail is not None:
            return (head, *tail)
    return None
