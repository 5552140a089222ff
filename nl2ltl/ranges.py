"""Id ranges in an operator's text ("robots 0 through 4", "R9-R12"), written out as lists.

Operators name runs of ids by their ends. The corpus generator never does, so a tagger trained
on it has no role for the ids in between: they are not in the text. Writing the range out as the
list it stands for ("robots 0, 1, 2, 3 and 4") turns it into a construction the tagger knows, and
the rest of the translator is unchanged. (Sets named by what they leave out, "every robot
except 2", are :mod:`nl2ltl.sets`.)

A range is written out only where it cannot be a quantity or a time (:func:`write_out_ranges`):

- a plural noun of robots, tasks, depots or nodes, then ``A to|through|thru|-|– B``
  ("robots 9 to 12", "jobs 40 through 45", "depots #1-#3"), or ``from A to B`` and ``between A
  and B`` ("robots from 3 to 5");
- the noun at both ends, ``from robot A to robot B``, ``robot A through robot B``, and ``robot
  A to robot B`` leading its sentence or clause, before its verb;
- or one prefix letter on both ends: ``R9-R12``, ``T40 to T45``;
- ``A < B``, at most :data:`MAX_RANGE` ids, and no unit after ``B`` ("tasks 3-4 hours" stays).

A list of more than :data:`MAX_COMMA_LIST` ids is written with "and" between each two
(:func:`listed`).

>>> write_out_ranges("Robots 0 through 4 must avoid depot 2.")
'Robots 0, 1, 2, 3 and 4 must avoid depot 2.'
>>> write_out_ranges("T40-T42 in sequence; R3 to task 5 is fine.")
'T40, T41 and T42 in sequence; R3 to task 5 is fine.'
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from types import MappingProxyType

__all__ = ["ID_NOUNS", "MAX_COMMA_LIST", "MAX_RANGE", "listed", "write_out_ranges"]

#: The longest range or set written out; a longer one is left as it is.
MAX_RANGE = 50

#: The nouns that head ids, per kind of id (regular expressions, singular and plural).
ID_NOUNS: Mapping[str, str] = MappingProxyType(
    {
        "robot": r"robots?|bots?|units?|vehicles?|agvs?|amrs?|agents?|carts?",
        "task": r"tasks?|jobs?|orders?|delivery points?|deliver(?:y|ies)|pick-?ups?",
        "depot": r"depots?|warehouses?|bases?|hubs?",
        "node": r"nodes?",
    }
)

_PLURALS = (
    r"robots|bots|units|vehicles|agvs|amrs|agents|carts"
    r"|tasks|jobs|orders|deliveries|delivery points|pick-?ups"
    r"|depots|warehouses|bases|hubs|nodes"
)
_TO = r"\s*(?:-|–|\.\.\.?|\b(?:up\s+)?to\b|\bthrough\b|\bthru\b)\s*"
_UNIT = (
    r"(?!\s*(?::\d|%|(?:am|pm|h|hrs?|hours?|mins?|minutes?|s|secs?|seconds?|kg|m|km"
    r"|pallets?|boxes|crates|items|units|times|percent)\b))"
)
_NOUN_RANGE = re.compile(
    rf"\b(?P<noun>{_PLURALS})(?P<sep>\s+(?:number\s+|numbered\s+|nos?\.\s*)?)"
    rf"(?:(?P<from>from|between)\s+)?(?P<hash>#?)(?P<a>\d+)"
    rf"(?(from)\s*(?:-|–|\b(?:up\s+)?to\b|\bthrough\b|\bthru\b|\band\b)\s*|{_TO})#?(?P<b>\d+)\b"
    rf"{_UNIT}",
    re.IGNORECASE,
)
#: "from robot 3 to robot 6", "robot 3 through robot 6": a range with its noun at both ends.
_TWO_NOUN_RANGE = re.compile(
    r"\b(?:(?P<from>from)\s+)?(?P<noun>robot|bot|unit|vehicle|agv|amr|agent|cart|task|job|order"
    r"|delivery|delivery point|pick-?up"
    r"|depot|warehouse|base|hub|node)s?\s+(?P<hash>#?)(?P<a>\d+)"
    r"(?(from)\s*(?:-|–|\b(?:up\s+)?to\b|\bthrough\b|\bthru\b)\s*"
    r"|\s*(?:-|–|\bup\s+to\b|\bthrough\b|\bthru\b)\s*)"
    rf"(?P=noun)s?\s+#?(?P<b>\d+)\b{_UNIT}",
    re.IGNORECASE,
)
#: "Robot 0 to robot 3 must ...": the same with a bare "to", where it leads its sentence or
#: clause (elsewhere "robot 3 to robot 6" can be a handover).
_LEADING_TWO_NOUN_RANGE = re.compile(
    r"(?:^|(?<=[.;:!?,(]))(?P<lead>\s*)(?P<from>)(?P<noun>robot|bot|unit|vehicle|agv|amr"
    r"|agent|cart|task|job|depot|node)\s+(?P<hash>#?)(?P<a>\d+)\s+to\s+(?P=noun)\s+#?(?P<b>\d+)"
    rf"\b{_UNIT}(?=\s+(?:must|should|may|can|cannot|can't|mustn't|shall|will|need|needs|have|has"
    r"|are|is|never|all|both|each|have|keep|stay|avoid)\b)",
    re.IGNORECASE,
)
#: "except 2 through 4", "other than 5-7": a range that an exception leaves out, its noun
#: before the exception.
_EXCEPT_RANGE = re.compile(
    r"\b(?P<word>except(?:\s+for)?|other\s+than|apart\s+from|aside\s+from|excluding|but\s+not"
    r"|save\s+for|minus|not\s+including)\s+(?P<hash>#?)(?P<a>\d+)"
    rf"(?:{_TO})#?(?P<b>\d+)\b{_UNIT}",
    re.IGNORECASE,
)
_LETTER_RANGE = re.compile(
    rf"\b(?P<letter>[rtd])(?P<dash>-?)(?P<a>\d+){_TO}(?P=letter)-?(?P<b>\d+)\b", re.IGNORECASE
)


#: The longest list written with commas ("robots 0, 1, 2 and 3"); a longer one is written with
#: "and" between each two ids, which the tagger reads as one list however long (with commas,
#: it reads a long run of tasks as a chain).
MAX_COMMA_LIST = 8


def listed(items: Sequence[str]) -> str:
    """``items`` written as an English list: "0, 1 and 2", or "0 and 1 and ... and 9" when
    there are more than :data:`MAX_COMMA_LIST`.

    >>> listed(["R1", "R2", "R4"])
    'R1, R2 and R4'
    """
    if not items:
        raise ValueError("listed() needs at least one item")
    if len(items) > MAX_COMMA_LIST:
        return " and ".join(items)
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]


def _ids(m: re.Match[str]) -> range | None:
    a, b = int(m["a"]), int(m["b"])
    return range(a, b + 1) if a < b and b - a < MAX_RANGE else None


def _noun(m: re.Match[str]) -> str:
    ids = _ids(m)
    if ids is None:
        return m[0]
    return m["noun"] + m["sep"] + listed([m["hash"] + str(i) for i in ids])


def _letter(m: re.Match[str]) -> str:
    ids = _ids(m)
    if ids is None:
        return m[0]
    return listed([m["letter"] + m["dash"] + str(i) for i in ids])


def _two_nouns(m: re.Match[str]) -> str:
    ids = _ids(m)
    if ids is None:
        return m[0]
    noun = m["noun"]
    plural = noun if noun.lower().endswith("s") else noun + "s"
    start = (m["from"] + " ") if m["from"] and m["from"][0].isupper() else ""
    if start:  # "From robot 3 to robot 6, ...": the sentence's capital goes with the noun
        plural, start = plural[0].upper() + plural[1:], ""
    return start + plural + " " + listed([m["hash"] + str(i) for i in ids])


def _exception(m: re.Match[str]) -> str:
    ids = _ids(m)
    if ids is None:
        return m[0]
    return m["word"] + " " + listed([m["hash"] + str(i) for i in ids])


#: "every robot from 5 up to 9": as "robots from 5 up to 9".
_EVERY_ONE_FROM = re.compile(
    r"\b(?:every|each|any)\s+(robot|bot|task|job|depot)\s+(?=from\s+#?\d+\s*(?:-|–|(?:up\s+)?to"
    r"|through|thru)\s*#?\d)",
    re.IGNORECASE,
)


def write_out_ranges(text: str) -> str:
    """``text`` with every range of ids written out as the list of its ids (see the module)."""
    if "from" in text:
        text = _EVERY_ONE_FROM.sub(
            lambda m: (m[1].capitalize() if m[0][0].isupper() else m[1].lower()) + "s ", text
        )
    text = _TWO_NOUN_RANGE.sub(_two_nouns, text)
    text = _LEADING_TWO_NOUN_RANGE.sub(lambda m: m["lead"] + _two_nouns(m), text)
    text = _EXCEPT_RANGE.sub(_exception, text)
    text = _LETTER_RANGE.sub(_letter, _NOUN_RANGE.sub(_noun, text))
    return _later_ranges(text)


#: A range after another id of a list ("robots 0-2 and 9-11": the second range, its noun
#: before the first).
_LATER_RANGE = re.compile(
    rf"(?<=\d)(?P<glue>\s*,\s*(?:and\s+|or\s+)?|\s+(?:and|or)\s+)(?P<hash>#?)(?P<a>\d+)"
    rf"\s*(?:-|–|\bto\b|\bthrough\b|\bthru\b)\s*#?(?P<b>\d+)\b{_UNIT}",
    re.IGNORECASE,
)
#: A list of ids after a plural noun, up to where a later range starts.
_LIST_SO_FAR = re.compile(rf"\b(?:{_PLURALS})\s+#?\d+(?:\s*,\s*(?:and\s+|or\s+)?#?\d+|\s+(?:and|or)"
                          r"\s+#?\d+)*$", re.IGNORECASE)  # fmt: skip


def _later_ranges(text: str) -> str:
    """``text`` with each range that goes on a list of ids after a plural noun written out."""
    for _ in range(text.count("-") + text.lower().count(" to ") + text.count("through") + 1):
        for m in _LATER_RANGE.finditer(text):
            ids = _ids(m)
            if ids is not None and _LIST_SO_FAR.search(text, 0, m.start()):
                listed_ids = listed([m["hash"] + str(i) for i in ids])
                text = text[: m.start()] + m["glue"] + listed_ids + text[m.end() :]
                break
        else:
            break
    return text
