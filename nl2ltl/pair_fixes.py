"""Corrections that give each robot named its place again, after words that say the rules were
mixed up: "wrong way round, 12 gets 31 and 13 gets 30", "swap those: robot 2 from 11 and robot
3 from 10", "I had them backwards: robot 2 gets task 11, robot 3 gets task 10".

:func:`parse_pairs` reads such a (lower-cased) statement as a ``swap`` directive with ``part``
``"pairs"``: ``new`` holds the robots, ``more`` their places in the same order (of kind
:data:`~nl2ltl.directive.BARE_KIND` where the number is bare). :func:`apply_pairs` puts each
place in the latest rule of its robot, in the place it names there (a bare number takes that
place's kind); where a robot has no such rule, nothing is changed.

>>> d = parse_pairs("wrong way round, 12 gets 31 and 13 gets 30")
>>> [(r.ids, p.ids) for r, p in zip(d.new, d.more)]
[((12,), (31,)), ((13,), (30,))]
"""

from __future__ import annotations

import re
from dataclasses import replace

from nl2ltl.directive import BARE_KIND, Directive
from nl2ltl.edits import rule_spans, write_mention
from nl2ltl.mentions import Mention, mentions
from nl2ltl.number_words import digits_for_number_words
from nl2ltl.reading import Correction
from nl2ltl.slot import Slot
from nl2ltl.statements import Statement

__all__ = ["apply_pairs", "parse_pairs"]

#: The words that say rules were mixed up, then a colon, comma or dash before the pairs.
_MIXED = re.compile(
    r"^\W*(?:(?:hmm+|oh|oops|sorry|no|wait|actually|ok|okay)\b[\s,.!-]*)*"
    r"(?:(?:i\s+(?:had|got)\s+(?:them|those|these|it|that|the\s+\w+)\s+)?(?:backwards?"
    r"|the\s+wrong\s+way\s+(?:round|around)|wrong\s+way\s+(?:round|around)|the\s+other\s+way"
    r"(?:\s+(?:round|around))?|mixed\s+up)|(?:swap|switch|flip)\s+(?:those|them|these|the\s+two"
    r"|those\s+two|it|that)(?:\s+(?:round|around))?|i\s+(?:mixed|swapped|switched)\s+(?:them"
    r"|those)(?:\s+up)?)\s*(?:[:;,]|\s[-\u2013\u2014]+)\s*"
)
#: One robot and its place: "12 gets 31", "robot 2 from 11", "robot 4 on depot 1".
_PAIR = re.compile(
    r"(?:(?:robot|bot|unit|r)\s*)?#?(?P<r>\d{1,3})\s+(?:gets|from|on|to|off|out\s+of|avoids"
    r"|stays\s+off|away\s+from|->|:|=|with|for)\s+(?:(?P<k>task|depot|job)s?\s*#?)?(?P<p>\d{1,3})"
)
_JOIN = re.compile(r"\s*(?:,\s*and|,|and|&|;)\s*")


def parse_pairs(low: str) -> Directive | None:
    """The pairs of robots and places ``low`` gives after words that say the rules were mixed up
    (see the module), as a ``swap`` with ``part`` ``"pairs"``; None for any other text."""
    lead = _MIXED.match(low)
    if lead is None:
        return None
    rest, at = low[lead.end() :].rstrip(" .!"), 0
    robots: list[Mention] = []
    places: list[Mention] = []
    while at < len(rest):
        if robots:
            join = _JOIN.match(rest, at)
            if join is None or not join.end() > at:
                return None
            at = join.end()
        pair = _PAIR.match(rest, at)
        if pair is None:
            return None
        kind = {"job": "task"}.get(pair["k"] or "", pair["k"] or BARE_KIND)
        robots.append(Mention("robot", (int(pair["r"]),), 0, 0))
        places.append(Mention(kind, (int(pair["p"]),), 0, 0))
        at = pair.end()
    if len(robots) < 2 or len({m.ids for m in robots}) != len(robots):
        return None
    return Directive("swap", body=low, part="pairs", new=tuple(robots), more=tuple(places))


def apply_pairs(d: Directive, s: Statement, slots: list[Slot]) -> Correction | None:
    """Put each place of ``d`` (from :func:`parse_pairs`) in the latest rule of its robot (in
    place); None, with ``slots`` unchanged, where a robot has no rule that names it with one
    place of one id."""
    texts = {k: digits_for_number_words(t.text) for k, t in enumerate(slots)}
    edits: dict[int, list[tuple[int, int, str]]] = {}
    for robot, place in zip(d.new, d.more, strict=True):
        r = robot.ids[0]
        spot = None
        for k in reversed(range(len(slots))):
            spot = _place_of(texts[k], r)
            if spot is not None:
                break
        if spot is None:
            return None
        kind = spot.kind if place.kind == BARE_KIND else place.kind
        edits.setdefault(k, []).append((spot.start, spot.end, write_mention(kind, place.ids)))
    changed = []
    for k, found in sorted(edits.items()):
        text = texts[k]
        for a, b, words in sorted(found, reverse=True):
            text = text[:a] + words + text[b:]
        slots[k] = replace(slots[k], text=text, changed_by=(*slots[k].changed_by, s))
        changed.append(slots[k].statement)
    return Correction(s, "swap", tuple(changed), "places given again: " + d.body)


def _place_of(text: str, robot: int) -> Mention | None:
    """The one place of one id of the rule of ``text`` that names ``robot`` alone, or None."""
    for a, b in rule_spans(text):
        found = [Mention(m.kind, m.ids, m.start + a, m.end + a) for m in mentions(text[a:b])]
        robots = [m for m in found if m.kind == "robot"]
        places = [m for m in found if m.is_place]
        alone = len(robots) == 1 and robots[0].ids == (robot,)
        if alone and len(places) == 1 and len(places[0].ids) == 1:
            return places[0]
    return None
