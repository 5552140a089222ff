"""Withdrawals of one order between two tasks: "ignore the bit about 20 and 21", "scratch the
41-42 bit", "task 14 doesn't depend on 12 after all", "tasks 6 and 7 are independent now",
"scrap the second link", "strike the second half of that", "drop the part about task 13" (the
last task of a chain).

Such a statement takes back the precedence between those two tasks (either way round) that a
statement before it gave, and nothing else: the rest of a chain it belonged to stands. Its
numbers are tasks, bare or not. :func:`unlink_of` reads the statement; :func:`unlink_orders`
withdraws the clauses once the rules before it are read (where none links the tasks, the
statement resolves nothing).

>>> unlink_of("Hmm, scratch the 41-42 bit, 42 got cancelled.")
Unlink(tasks=(41, 42), ordinal=None, half=False)
>>> unlink_of("Scrap the second link; task 11 can go whenever.")
Unlink(tasks=None, ordinal=2, half=False)
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

from nl2ltl.amend import clause_key
from nl2ltl.mentions import mentions
from nl2ltl.reading import Correction
from nl2ltl.slot import Slot

__all__ = ["Unlink", "unlink_of", "unlink_orders"]


@dataclass(frozen=True, slots=True)
class Unlink:
    """The order a statement withdraws: between two tasks, the one order of one task at the end
    of a chain ("drop the part about task 13"), or the ``ordinal``-th pair (1 on;
    -1 the last) of the latest statement that gave several (with ``half``, "the second half":
    of one that gave two)."""

    tasks: tuple[int, ...] | None
    ordinal: int | None
    half: bool = False


_CANCEL = r"(?:ignore|scratch|scrap|drop|forget|strike|remove|delete|cancel|disregard|lose|bin)"
_TASK = r"(?:tasks?\s+|t)?#?(\d{1,3})"
_PIECE = r"(?:bit|part|one|order|ordering|link|pair|rule|step|constraint|precedence)"

_PAIR_WORDS = [
    # "ignore the bit about 20 and 21", "drop the order between task 6 and task 7"
    rf"\b{_CANCEL}\s+(?:the|that)\s+{_PIECE}\s+(?:about|between|of|on|for|with)\s+{_TASK}\s*"
    rf"(?:and|&|-|\u2013|to)\s*{_TASK}\b",
    # "scratch the 41-42 bit"
    rf"\b{_CANCEL}\s+the\s+{_TASK}\s*(?:-|\u2013|/|to)\s*{_TASK}\s+{_PIECE}\b",
    # "task 14 doesn't depend on 12 after all"
    rf"\b{_TASK}\s+(?:does\s*n[o']t|doesn'?t|no\s+longer|won'?t|need\s*n'?t|needn'?t|does\s+not)"
    rf"\s+(?:depend|wait|need\s+to\s+wait)\s+(?:on|for)\s+{_TASK}\b",
    # "tasks 6 and 7 are independent now"
    rf"\b{_TASK}\s+and\s+{_TASK}\s+are\s+(?:now\s+|actually\s+|in\s+fact\s+)?(?:independent"
    r"|unconstrained|unrelated|not\s+linked|decoupled|free\s+of\s+each\s+other)\b",
    # "there's no order between task 3 and task 5 any more"
    rf"\b(?:no\s+(?:longer\s+an?\s+)?|not\s+an?\s+)(?:order|link|rule|constraint|dependency)\s+"
    rf"between\s+{_TASK}\s+and\s+{_TASK}\b",
]
_PAIR = re.compile("|".join(f"(?:{p})" for p in _PAIR_WORDS), re.IGNORECASE)

#: "drop the pharmacy part about task 13": the one order of a task at a chain's end.
_ONE_TASK = re.compile(
    rf"\b{_CANCEL}\s+the\s+(?:[a-z]+\s+)?(?:bit|part)\s+(?:about|with|for|on)\s+(?:tasks?\s+|t)#?"
    r"(\d{1,3})\b(?!\s*(?:and|&|-|\u2013|to|,)\s*(?:tasks?\s+)?#?\d)",
    re.IGNORECASE,
)

#: "scrap the second link", "drop the last pair".
_ORDINAL = re.compile(
    rf"\b{_CANCEL}\s+the\s+(first|second|third|fourth|last)\s+(?:link|pair|step|precedence)\b",
    re.IGNORECASE,
)
_ORDINALS = {"first": 1, "second": 2, "third": 3, "fourth": 4, "last": -1}
#: "ignore the second half of item 3", "strike the second half of that".
_HALF = re.compile(
    rf"\b{_CANCEL}\s+the\s+(first|second|last|latter|former)\s+half\b", re.IGNORECASE
)


def unlink_of(text: str) -> Unlink | None:
    """The order between two tasks ``text`` withdraws, or None where it withdraws none (or
    makes another edit first: "take task 4 out of the first rule, and drop the bit about ...")."""
    m = next((m for p in (_PAIR, _ONE_TASK, _ORDINAL, _HALF) if (m := p.search(text))), None)
    if m is None or mentions(text[: m.start()]):
        return None
    if m.re is _PAIR:
        a, b = (int(g) for g in m.groups() if g is not None)
        return Unlink(tasks=(a, b), ordinal=None) if a != b else None
    if m.re is _ONE_TASK:
        return Unlink(tasks=(int(m[1]),), ordinal=None)
    if m.re is _ORDINAL:
        return Unlink(tasks=None, ordinal=_ORDINALS[m[1].lower()])
    return Unlink(tasks=None, ordinal=1 if m[1].lower() in ("first", "former") else -1, half=True)


def unlink_orders(
    slot: Slot, unlink: Unlink, out: list[tuple[dict[str, Any], Slot]]
) -> tuple[set[tuple[Any, ...]], Correction] | None:
    """The clauses before ``slot`` that its unlink withdraws, and the correction; None where
    no clause before it links its tasks (or has its ordinal)."""
    n = slot.statement.number
    orders = [(c, o) for c, o in out if o.statement.number < n and c["type"] == "sequential"]
    if unlink.tasks is not None and len(unlink.tasks) == 1:
        holding = [(c, o) for c, o in orders if unlink.tasks[0] in _ends(c)]
        gone = holding if len(holding) == 1 else []  # at a chain's end: its one order
    elif unlink.tasks is not None:
        gone = [(c, o) for c, o in orders if _ends(c) == set(unlink.tasks)]
    else:
        several = [o for _, o in orders if sum(1 for _, p in orders if p is o) > 1]
        if not several or unlink.ordinal is None:
            return None
        latest = several[-1]
        own = [(c, o) for c, o in orders if o is latest]
        if unlink.half and len(own) != 2:
            return None  # the half of a chain of three orders or more is no one order
        k = unlink.ordinal - 1 if unlink.ordinal > 0 else len(own) + unlink.ordinal
        gone = own[k : k + 1] if 0 <= k < len(own) else []
    if not gone:
        return None
    targets = tuple(dict.fromkeys(o.statement for _, o in gone))
    n_gone = len(gone)
    detail = f"{n_gone} order{'s' * (n_gone > 1)} withdrawn"
    return {clause_key(c) for c, _ in gone}, Correction(slot.statement, "cancel", targets, detail)


def _ends(c: dict[str, Any]) -> set[int]:
    """The two tasks of a precedence clause."""
    return {c["predecessor_task_id"], c["successor_task_id"]}
