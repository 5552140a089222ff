"""Corrections that move ids within a rule rather than replace them: "swap the depots", "swap
robots 2 and 3" (two ids of a kind exchange places), "no - task 2 comes first" (a task put
first in the precedences that name it) and "swap the second pair" (one precedence of a
statement turned around).

:func:`parse_reorder` reads one (lower-cased) statement as such a
:class:`~nl2ltl.directive.Directive`, or None. :mod:`nl2ltl.amend` applies them: a swap edits
the text of the latest rule statement that holds both ids (or two mentions of the kind), and the
others mark the target's clauses to be turned around once the translator has read it.

>>> parse_reorder("swap the depots.").place_kinds
('depot',)
>>> d = parse_reorder("task 2 comes first.")
>>> d.kind, d.put, d.new[0].ids
('reverse', 'first', (2,))
>>> parse_reorder("swap the second pair").pair
2
"""

from __future__ import annotations

import re

from nl2ltl.directive import Directive
from nl2ltl.edits import rewrite, write_mention
from nl2ltl.mentions import Mention, mentions

__all__ = ["end_pair", "parse_reorder", "swap_ids"]

#: "swap the depots", "switch robots 2 and 3 round": the kind, or the ids, that trade places.
_SWAP = re.compile(
    r"^(?:please\s+)?(?:swap|switch|exchange|trade|flip)\s+(?:the\s+)?(?:(?P<kind>robots|depots"
    r"|tasks|places)|(?P<ids>.+?))(?:\s+(?:round|around|over|places|between\s+them|(?:in|on|of)\s+"
    r"(?:those|these|the|both)(?:\s+two)?(?:\s+(?:bans|rules|ones))?|in\s+them))?[\s.!]*$"
)

#: "swap the last two", "switch the first two tasks round": two tasks at one end of a chain.
_SWAP_END = re.compile(
    r"^(?:please\s+)?(?:swap|switch|exchange|flip|reverse)\s+the\s+(?P<end>first|last|final)"
    r"\s+two(?:\s+(?:tasks|steps|jobs|ones))?(?:\s+(?:round|around|over))?[\s.!]*$"
)

#: "task 2 comes first", "task 9 should go last": a task moved to one end of its precedences.
_PUT = re.compile(
    r"^(?P<ids>.+?)\s+(?:(?:comes?|goes?|is|happens?|(?:should|must|has to|needs to|ought to)"
    r"\s+(?:(?:actually|really|instead)\s+)?(?:come|go|be|happen))\s+)?(?P<end>first|last)(?:\s+(?:actually|though|instead))?[\s.!]*$"
)

#: "swap the second pair", "the last pair is the wrong way round": one precedence turned round.
_PAIR = re.compile(
    r"\bthe (?P<ord>first|second|third|fourth|last) (?:pair|precedence|ordering)\b"
    r"|\bthe (?P<one>second|third|fourth) one\b"
)
_TURN = re.compile(
    r"\b(?:swap|switch|flip|reverse|turn|backwards?|(?:other|wrong) way (?:round|around)"
    r"|the opposite)\b"
)
_ORDINALS = {"first": 1, "second": 2, "third": 3, "fourth": 4, "last": -1}

_KINDS = {"robots": "robot", "depots": "depot", "tasks": "task", "places": "place"}


def parse_reorder(low: str) -> Directive | None:
    """The reordering ``low`` asks for (see the module), or None."""
    end = _SWAP_END.match(low)
    if end:  # "swap the last two": the tasks are those of the chain it follows
        part = "first" if end["end"] == "first" else "last"
        return Directive("swap", body=low, part=part, place_kinds=("task",))
    swap = _SWAP.match(low)
    if swap and swap["kind"]:
        return Directive("swap", body=low, place_kinds=(_KINDS[swap["kind"]],))
    if swap:
        found = mentions(swap["ids"])
        ids = [(m.kind == "robot", i) for m in found for i in m.ids]
        glue = re.sub(r"\b(?:and|with|&)\b|[\s,]", "", _without(swap["ids"], found))
        if len(ids) == 2 and ids[0][0] == ids[1][0] and not glue:
            return Directive("swap", body=low, new=_shifted(found, swap.start("ids")))
    put = _PUT.match(low)
    bare = re.fullmatch(r"(?:(?:task|job)s?\s*)?#?(\d{1,3})\s*", put["ids"]) if put else None
    if put and bare and not mentions(put["ids"]):  # "no, 11 has to come first": a task
        found = (Mention("task", (int(bare[1]),), put.start("ids"), put.end("ids")),)
        return Directive("reverse", body=low, new=found, put=put["end"], family="sequential")
    if put:
        found = mentions(put["ids"])
        if (
            found
            and all(m.kind == "task" for m in found)
            and not _without(put["ids"], found).strip(" ,")
        ):
            return Directive("reverse", body=low, new=found, put=put["end"], family="sequential")
    pair = _PAIR.search(low)
    if pair and _TURN.search(low) and not mentions(low):
        n = _ORDINALS[pair["ord"] or pair["one"]]  # "the second one is the wrong way round"
        return Directive("reverse", body=low, pair=n, family="sequential")
    return None


def swap_ids(text: str, d: Directive, *, both: bool = True) -> str | None:
    """``text`` with the two ids of a swap exchanged (its two mentions of the kind it names,
    each of one id), or None where it does not hold them (with ``both`` false, where it holds
    neither: the other is in another statement)."""
    found = mentions(text)
    if d.new:
        a, b = (i for m in d.new for i in m.ids)
        robots = d.new[0].kind == "robot"
        spots = [m for m in found if (m.kind == "robot") == robots and {a, b} & set(m.ids)]
        held = {i for m in spots for i in m.ids} & {a, b}
        if held != {a, b} and (both or not held):
            return None
        edits = []
        for m in spots:
            ids = tuple(b if i == a else a if i == b else i for i in m.ids)
            edits.append((m.start, m.end, _written(m.kind, ids, text[m.start : m.end])))
        return rewrite(text, edits)
    kind = d.place_kinds[0]
    spots = [m for m in found if m.kind == kind or (kind == "place" and m.is_place)]
    if len(spots) != 2 or any(len(m.ids) != 1 for m in spots):
        return None
    one, two = spots
    return rewrite(
        text,
        [
            (one.start, one.end, text[two.start : two.end]),
            (two.start, two.end, text[one.start : one.end]),
        ],
    )


def end_pair(text: str, d: Directive) -> Directive | None:
    """For "swap the last two" (``d.part`` ``"first"`` or ``"last"``), the swap of the two
    tasks at that end of the chain ``text`` states (its tasks in the order first named), where it
    names three or more tasks and nothing else; else None."""
    found = mentions(text)
    if not found or any(m.kind != "task" for m in found):
        return None
    order = list(dict.fromkeys(i for m in found for i in m.ids))
    if len(order) < 3:
        return None
    a, b = order[:2] if d.part == "first" else order[-2:]
    pair = (Mention("task", (a,), 0, 0), Mention("task", (b,), 0, 0))
    return Directive("swap", body=d.body, new=pair)


def _written(kind: str, ids: tuple[int, ...], was: str) -> str:
    """The mention of ``ids`` in the words it was written in, where it names one id."""
    if len(ids) == 1:
        return re.sub(r"\d+", str(ids[0]), was, count=1)
    return write_mention(kind, ids)


def _without(text: str, found: tuple[Mention, ...]) -> str:
    for m in reversed(found):
        text = text[: m.start] + " " + text[m.end :]
    return text


def _shifted(found: tuple[Mention, ...], by: int) -> tuple[Mention, ...]:
    return tuple(Mention(m.kind, m.ids, m.start + by, m.end + by) for m in found)
