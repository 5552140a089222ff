"""Where a text names robots, tasks, depots and nodes: "robot 3", "R3", "tasks 4 and 5",
"depots 0-2", "delivery point 7", with ranges written out; quantities and times ("3 pallets",
"14:00") are not mentions.

The message reading (:mod:`nl2ltl.statements`, :mod:`nl2ltl.corrections`,
:mod:`nl2ltl.discourse`) uses them to tell statements that name ids from chatter, to find the
ids a correction replaces and to credit clauses to statements; the translator never reads them.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache

from nl2ltl.rules import TASK_WORDS

__all__ = ["Mention", "mentions"]

_NOUNS = {
    "robot": r"robots?|bots?|units?|vehicles?|agvs?|amrs?|carts?|agents?",
    "task": rf"delivery points?|{TASK_WORDS}",
    "depot": r"depots?|warehouses?|bases?|hubs?",
    "node": r"nodes?",
}
_NOT_QTY = r"(?!\s*(?::\d|%|(?:am|pm|h|hrs?|hours?|mins?|minutes?|kg|pallets?|boxes|items)\b))"
_ONE_ID = rf"#?\d+\b(?:\s*(?:-|to|through|thru)\s*#?\d+\b)?{_NOT_QTY}"
_IDS = rf"{_ONE_ID}(?:(?:\s*,\s*(?:and\s+|or\s+)?|\s+(?:and|or)\s+){_ONE_ID})*"
_MENTION = re.compile(
    r"\b(?:" + "|".join(f"(?P<{k}>{v})" for k, v in _NOUNS.items()) + r")"
    rf"\s*(?:number\s+|no\.\s*|-\s*)?(?P<ids>{_IDS})"
    r"|\b(?P<letter>[rtd])[-#]?(?P<lid>\d+)\b(?:\s*(?:-|to|through)\s*(?P=letter)?-?(?P<lend>\d+)\b)?",
    re.IGNORECASE,
)
_LETTER_KIND = {"r": "robot", "t": "task", "d": "depot"}
_ID_PART = re.compile(r"(\d+)(?:\s*(?:-|to|through|thru)\s*#?(\d+))?")


@dataclass(frozen=True, slots=True)
class Mention:
    """Ids of one kind named together ("robots 3 and 4", "D2", "tasks 1-3").

    Attributes:
        kind: ``"robot"``, ``"task"``, ``"depot"`` or ``"node"``.
        ids: the ids, ranges written out.
        start, end: the span in the text it was found in.
    """

    kind: str
    ids: tuple[int, ...]
    start: int
    end: int

    @property
    def is_place(self) -> bool:
        return self.kind != "robot"


@lru_cache(maxsize=4096)
def mentions(text: str) -> tuple[Mention, ...]:
    """The mentions of ``text`` in order ("robot 3", "R3", "tasks 4 and 5", "depots 0-2").

    Memoised: the message reading asks it of the same statement and its pieces many times, and
    the answer (immutable) depends on the text alone.

    >>> [(m.kind, m.ids) for m in mentions("Keep R3 and robot 4 out of depots 0-2.")]
    [('robot', (3,)), ('robot', (4,)), ('depot', (0, 1, 2))]
    """
    out = []
    for m in _MENTION.finditer(text):
        if m.group("letter"):
            lo, hi = int(m.group("lid")), int(m.group("lend") or m.group("lid"))
            ids = tuple(range(lo, hi + 1)) if hi > lo else (lo,)
            kind = _LETTER_KIND[m.group("letter").lower()]
        else:
            kind = next(k for k in _NOUNS if m.group(k))
            ids = _ids(m.group("ids"))
        out.append(Mention(kind, ids, m.start(), m.end()))
    return tuple(out)


def _ids(text: str) -> tuple[int, ...]:
    out: list[int] = []
    for a, b in _ID_PART.findall(text):
        lo, hi = int(a), int(b) if b else int(a)
        out.extend(range(lo, hi + 1) if hi > lo else (lo,))
    return tuple(out)
