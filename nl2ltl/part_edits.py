"""Edits of one rule of a sentence that joins several, and of two bans at once, which
:mod:`nl2ltl.amend` applies: "the second one should be task 11 before task 14" after "task 10
before task 11, task 11 before task 12" (:func:`restate_part`), and "swap those two" after two
bans of one robot and one place each (:func:`places_traded`).
"""

from __future__ import annotations

import re
from dataclasses import replace

from nl2ltl.cancel_targets import ids_of
from nl2ltl.directive import Directive
from nl2ltl.edits import replace_ids, rule_spans
from nl2ltl.mentions import mentions
from nl2ltl.number_words import digits_for_number_words
from nl2ltl.reading import Correction
from nl2ltl.slot import Slot
from nl2ltl.statements import Statement

__all__ = [
    "THE_TWO",
    "order_spans",
    "orders_only",
    "places_traded",
    "replace_in_part",
    "restate_part",
]


def orders_only(text: str) -> bool:
    """Whether ``text`` names tasks and no robots: a statement of precedences."""
    ms = mentions(digits_for_number_words(text))
    return bool(ms) and all(m.kind == "task" for m in ms)


def restated_in_its_part(text: str, body: str, ids: set[tuple[bool, int]]) -> str | None:
    """``text`` with a restated rule ``body`` in the place of the one rule of the sentence it
    restates ("task 8 must precede task 14, and keep robot 9 away from depot 2. Sorry, the
    precedence should be task 8 before task 15": the ban stays), where the sentence joins
    several rules and one of them shares ids with ``body`` (else the one of its kind); else
    None. ``ids``: those of ``body``, robots told from places."""
    spans = rule_spans(text)
    if len(spans) < 2:
        return None
    fit = [ab for ab in spans if ids & ids_of(text[ab[0] : ab[1]])]
    if len(fit) != 1:
        fit = [ab for ab in spans if orders_only(text[ab[0] : ab[1]]) == orders_only(body)]
    if len(fit) != 1:
        return None
    a, b = fit[0]
    new = text[:a] + " " + body.strip(" .") + " " + text[b:]
    return re.sub(r"\s+([,.;])", r"\1", re.sub(r"\s+", " ", new)).strip()


def restate_part(
    d: Directive, s: Statement, slots: list[Slot], rules: list[int]
) -> Correction | None:
    """ "the second one should be task 11 before task 14" after one sentence that joins two
    precedences: that rule of the latest rule statement rewritten, where the statement joins at
    least that many rules and the rule is of the restatement's kind; else None."""
    if not rules or d.target is None:
        return None
    k = rules[-1]
    old = slots[k]
    spans = rule_spans(old.text)
    if len(spans) < 2 and orders_only(old.text):
        spans = order_spans(old.text)
    at = d.target - 1 if d.target > 0 else len(spans) + d.target
    if len(spans) < 2 or not 0 <= at < len(spans):
        return None
    a, b = spans[at]
    if orders_only(old.text[a:b]) != orders_only(d.body):
        return None  # a ban does not stand in for a precedence
    new = old.text[:a] + " " + d.body.strip(" .") + " " + old.text[b:]
    new = re.sub(r"\s+", " ", new).strip()
    slots[k] = replace(old, text=new, changed_by=(*old.changed_by, s))
    return Correction(s, "restate", (old.statement,), f"now reads: {new}")


def replace_in_part(
    d: Directive, s: Statement, slots: list[Slot], rules: list[int]
) -> Correction | None:
    """ "the first one should say task 13" after one sentence that joins two bans: the ids
    replaced in that rule of the latest rule statement, where the statement joins at least that
    many rules; else None."""
    if not rules or d.target is None:
        return None
    k = rules[-1]
    old = slots[k]
    spans = rule_spans(old.text)
    at = d.target - 1 if d.target > 0 else len(spans) + d.target
    if len(spans) < 2 or not 0 <= at < len(spans):
        return None
    a, b = spans[at]
    piece = replace_ids(old.text[a:b], d.new, d.body, d.old, whole=d.whole)
    if piece is None:
        return None
    new = old.text[:a] + piece + old.text[b:]
    slots[k] = replace(old, text=new, changed_by=(*old.changed_by, s))
    return Correction(s, "replace", (old.statement,), f"now reads: {new}")


#: Where one precedence of a sentence ends and the next begins: ", ", "; ", ", and ".
_ORDER_JOIN = re.compile(r"\s*(?:[,;]\s*(?:and\s+)?|\s+and\s+(?=(?:the\s+)?tasks?\b))")


def order_spans(text: str) -> list[tuple[int, int]]:
    """The spans of the precedences a sentence joins ("task 10 before task 11, task 11 before
    task 12"), where each piece names two tasks or more; else the whole text."""
    spans, at = [], 0
    for m in _ORDER_JOIN.finditer(text):
        spans.append((at, m.start()))
        at = m.end()
    spans.append((at, len(text)))
    pieces = [text[a:b] for a, b in spans]
    if len(spans) < 2 or any(sum(len(x.ids) for x in mentions(p)) < 2 for p in pieces):
        return [(0, len(text))]
    return spans


#: "swap those two", "switch them": the two rules just stated trade something.
THE_TWO = re.compile(r"\b(?:swap|switch|exchange|trade)\s+(?:those|these|them|the two)\b")


def places_traded(s: Statement, slots: list[Slot], rules: list[int]) -> Correction | None:
    """ "Robot 7 is not to go to task 20. Robot 8 is not to go to task 21. Swap those two.": the
    last two rule statements, bans of one robot and one place each, trade their places; None
    where they are not such bans (a precedence is turned around instead)."""
    if len(rules) < 2:
        return None
    picked = rules[-2:]
    spots = []
    for k in picked:
        found = mentions(slots[k].text)
        robots = [m for m in found if m.kind == "robot"]
        places = [m for m in found if m.is_place]
        if len(robots) != 1 or len(places) != 1 or len(places[0].ids) != 1:
            return None
        spots.append(places[0])
    (a, b), (pa, pb) = picked, spots
    if pa.kind == pb.kind and pa.ids == pb.ids:
        return None
    words = (slots[a].text[pa.start : pa.end], slots[b].text[pb.start : pb.end])
    for k, mine, word in ((a, pa, words[1]), (b, pb, words[0])):
        old = slots[k]
        new = old.text[: mine.start] + word + old.text[mine.end :]
        slots[k] = replace(old, text=new, changed_by=(*old.changed_by, s))
    return Correction(s, "swap", (slots[a].statement, slots[b].statement), "places exchanged")
