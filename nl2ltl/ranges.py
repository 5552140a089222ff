"""Id ranges in an operator's text ("robots 0 through 4", "R9-R12"), written out as lists.

Operators name runs of ids by their ends. The corpus generator never does, so a tagger trained
on it has no role for the ids in between: they are not in the text. Writing the range out as the
list it stands for ("robots 0, 1, 2, 3 and 4") turns it into a construction the tagger knows, and
the rest of the translator is unchanged.

A range is written out only where it cannot be a quantity or a time:

- a plural noun of robots, tasks, depots or nodes, then ``A to|through|thru|-|– B``
  ("robots 9 to 12", "jobs 40 through 45", "depots #1-#3");
- or one prefix letter on both ends: ``R9-R12``, ``T40 to T45``;
- ``A < B``, at most :data:`MAX_RANGE` ids, and no unit after ``B`` ("tasks 3-4 hours" stays).

>>> write_out_ranges("Robots 0 through 4 must avoid depot 2.")
'Robots 0, 1, 2, 3 and 4 must avoid depot 2.'
>>> write_out_ranges("T40-T42 in sequence; R3 to task 5 is fine.")
'T40, T41 and T42 in sequence; R3 to task 5 is fine.'
"""

from __future__ import annotations

import re

__all__ = ["MAX_RANGE", "write_out_ranges"]

#: The longest range written out; a longer one is left as it is (more likely not a range of ids).
MAX_RANGE = 50

_PLURALS = (
    r"robots|bots|units|vehicles|agvs|amrs|agents|carts"
    r"|tasks|jobs|orders|deliveries|delivery points|pick-?ups"
    r"|depots|warehouses|bases|hubs|nodes"
)
_TO = r"\s*(?:-|–|\bto\b|\bthrough\b|\bthru\b)\s*"
_UNIT = (
    r"(?!\s*(?::\d|%|(?:am|pm|h|hrs?|hours?|mins?|minutes?|s|secs?|seconds?|kg|m|km"
    r"|pallets?|boxes|crates|items|units|times|percent)\b))"
)
_NOUN_RANGE = re.compile(
    rf"\b(?P<noun>{_PLURALS})(?P<sep>\s+(?:number\s+|nos?\.\s*)?)(?P<hash>#?)(?P<a>\d+)"
    rf"{_TO}#?(?P<b>\d+)\b{_UNIT}",
    re.IGNORECASE,
)
_LETTER_RANGE = re.compile(
    rf"\b(?P<letter>[rtd])(?P<dash>-?)(?P<a>\d+){_TO}(?P=letter)-?(?P<b>\d+)\b", re.IGNORECASE
)


def _listed(items: list[str]) -> str:
    return ", ".join(items[:-1]) + " and " + items[-1]


def _ids(m: re.Match[str]) -> range | None:
    a, b = int(m["a"]), int(m["b"])
    return range(a, b + 1) if a < b and b - a < MAX_RANGE else None


def _noun(m: re.Match[str]) -> str:
    ids = _ids(m)
    if ids is None:
        return m[0]
    return m["noun"] + m["sep"] + _listed([m["hash"] + str(i) for i in ids])


def _letter(m: re.Match[str]) -> str:
    ids = _ids(m)
    if ids is None:
        return m[0]
    return _listed([m["letter"] + m["dash"] + str(i) for i in ids])


def write_out_ranges(text: str) -> str:
    """``text`` with every range of ids written out as the list of its ids (see the module)."""
    return _LETTER_RANGE.sub(_letter, _NOUN_RANGE.sub(_noun, text))
