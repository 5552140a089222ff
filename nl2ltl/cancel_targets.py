"""Which statements a cancel withdraws: the rule statements it names by number ("delete rule
2", "forget the last two rules"), by place in the message ("the middle one") or by description
(its ids, its kind of place, its kind of rule), and a cancel that takes out only some ids of
its target or one rule of a sentence that joins several.

:func:`cancel_targets` picks the targets; :func:`narrowed_by_cancel` and
:func:`part_cancelled` give a target's text with part of it withdrawn, or None where the cancel
withdraws it whole; :func:`ids_of` is the ids a statement names, robots told from places.
"""

from __future__ import annotations

import re

from nl2ltl.directive import Directive
from nl2ltl.edits import joined_rules, narrow_ids, rule_spans
from nl2ltl.mentions import mentions
from nl2ltl.number_words import digits_for_number_words
from nl2ltl.slot import Slot

__all__ = ["cancel_targets", "ids_of", "narrowed_by_cancel", "part_cancelled"]


def ids_of(text: str) -> set[tuple[bool, int]]:
    """The ids ``text`` names, robots told from places (number words read as digits)."""
    return {(m.kind == "robot", i) for m in mentions(digits_for_number_words(text)) for i in m.ids}


def narrowed_by_cancel(d: Directive, targets: list[Slot]) -> str | None:
    """The text of the one target of a cancel whose ids (all robots, or all places) are only
    some of those of the target's mention that holds them: the target without them; None
    where the cancel withdraws its targets whole."""
    if len(targets) != 1 or d.every or not d.new:
        return None
    if len({m.kind == "robot" for m in d.new}) != 1:
        return None
    text = digits_for_number_words(targets[0].text)
    spans = rule_spans(text)
    named = {(m.kind == "robot", i) for m in d.new for i in m.ids}
    holding = [(a, b) for a, b in spans if named <= ids_of(text[a:b])]
    if len(spans) > 1 and len(holding) == 1:  # each rule of the sentence on its own ("task 1
        a, b = holding[0]  # waits for task 0, and task 9 for task 1": not the list "0, and 9")
        part = narrow_ids(text[a:b], d.new)
        if part is None:
            return None
        keep = [text[x:y] for x, y in spans if (x, y) != (a, b)]
        if part.strip(" ,."):
            keep.insert(spans.index((a, b)), part)
        return joined_rules(keep)
    return narrow_ids(text, d.new) or None


def part_cancelled(d: Directive, targets: list[Slot], slots: list[Slot]) -> str | None:
    """The text of a cancel's one target without one of its rules, where the cancel names "the
    first rule" / "the last one" (or "the second one" with fewer rule statements than that) and
    the target joins several; else None."""
    if d.new or len(targets) != 1:
        return None
    text = targets[0].text
    spans = rule_spans(text)
    rules = [t for t in slots if mentions(digits_for_number_words(t.text))]
    if d.items and rules and _items_of_one(d, rules) and len(d.items) < len(spans):
        return joined_rules(text[a:b] for k, (a, b) in enumerate(spans, 1) if k not in d.items)
    at = {"first": 0, "last": len(spans) - 1}.get(d.part)
    if d.part == "middle" and len(spans) % 2:
        at = len(spans) // 2  # "delete the middle one" of three
    if at is None and d.item is not None and d.item > _rule_count(slots):
        at = d.item - 1  # "delete the second one" of "robot 3 must ..., and robot 9 must ..."
    if at is None and (d.place_kinds or d.family) and len(spans) > 1:
        fits = [k for k, (a, b) in enumerate(spans) if _fits(d, text[a:b])]
        at = fits[0] if len(fits) == 1 else None  # "scratch the depot part" of two rules
    if at is None and d.place_kinds and len(spans) == 1:
        plain = digits_for_number_words(text)
        places = [m for m in mentions(plain) if m.is_place]
        gone = tuple(m for m in places if m.kind in d.place_kinds)
        if gone and len(gone) < len(places):  # "scratch the depot part" of one robot's bans
            return narrow_ids(plain, gone) or None
    if len(spans) < 2 or at is None or at >= len(spans):
        return None
    return joined_rules(text[a:b] for a, b in spans[:at] + spans[at + 1 :])


def _items_of_one(d: Directive, rules: list[Slot]) -> bool:
    """Whether a cancel's numbered rules ("rules 1 and 3") are more than the rule statements
    and all among the rules the last of them joins."""
    most = max(d.items)
    return min(d.items) > 0 and len(rules) < most <= len(rule_spans(rules[-1].text))


def _fits(d: Directive, text: str) -> bool:
    """Whether the rule ``text`` fits a cancel's description (its kinds of place and of rule)."""
    ms = mentions(digits_for_number_words(text))
    robots = any(m.kind == "robot" for m in ms)
    if d.place_kinds and not any(m.kind in d.place_kinds for m in ms):
        return False
    if d.family == "safety" and not robots:
        return False
    return not (d.family == "sequential" and robots)


def _words_of(text: str) -> set[str]:
    """The words of ``text``, lower case, hyphenated words also apart ("loading-bay")."""
    return set(re.findall(r"[a-z]+", text.lower()))


def _rule_count(slots: list[Slot]) -> int:
    """How many of ``slots`` name ids (the rule statements a cancel can count)."""
    return sum(1 for t in slots if mentions(digits_for_number_words(t.text)))


def cancel_targets(d: Directive, slots: list[Slot]) -> list[Slot]:
    """The statements a cancel names (see :mod:`nl2ltl.corrections`)."""
    if d.items:  # "delete rules 1 and 3", "forget the last two rules"
        listed = [t for t in slots if t.item is not None]
        if listed and all(n > 0 for n in d.items):
            return [t for t in listed if t.item in d.items]
        rules = [t for t in slots if mentions(digits_for_number_words(t.text))]
        if rules and _items_of_one(d, rules):
            return rules[-1:]  # "strike rules 1 and 3" of one sentence that joins three
        picked = [rules[n - 1 if n > 0 else n] for n in d.items if -len(rules) <= n <= len(rules)]
        return list(dict.fromkeys(t for n, t in zip(d.items, picked, strict=False) if n))
    if d.item is not None:  # "delete rule 2": the list's item 2, else the second rule stated
        listed = [t for t in slots if t.item is not None]
        if listed:
            return [t for t in listed if t.item == d.item][:1]
        rules = [t for t in slots if mentions(digits_for_number_words(t.text))]
        if len(rules) < d.item and rules and len(rule_spans(rules[-1].text)) >= d.item:
            return rules[-1:]  # "delete the second one": the second rule of the last sentence
        return [rules[d.item - 1]] if 0 < d.item <= len(rules) else []
    if d.part == "middle":  # "delete the middle one": of an odd number of rule statements
        rules = [t for t in slots if mentions(digits_for_number_words(t.text))]
        return rules[len(rules) // 2 : len(rules) // 2 + 1] if len(rules) % 2 else []
    named = {(m.kind == "robot", i) for m in d.new for i in m.ids}
    places = {(m.kind, i) for m in d.new if m.kind in ("depot", "task") for i in m.ids}
    several = len({i for m in d.new if m.kind == "robot" for i in m.ids}) > 1 and len(d.new) == 1
    found = []
    for t in slots:
        plain = digits_for_number_words(t.text)
        ms = mentions(plain)
        if not ms:
            continue  # "Good morning!": no rule to withdraw
        if named and not named <= ids_of(t.text) and not (several and named & ids_of(t.text)):
            continue  # ("the bans for robots 1 and 2": each statement naming one of them)
        if not places <= {(m.kind, i) for m in ms for i in m.ids}:
            continue  # "everything about depot 2": not "task 2"
        if d.words and not set(d.words) <= _words_of(plain):
            continue  # "strike the crane bot rule": the statement that says "crane bot"
        if not any(_fits(d, plain[a:b]) for a, b in rule_spans(plain)):
            continue  # (one rule of a sentence that joins two fits: "ignore the ordering part")
        if d.family == "sequential" and sum(len(m.ids) for m in ms) < 2:
            continue
        found.append(t)
    if d.spare:  # "everything except the depot rule": the rules it does not name
        return [t for t in slots if mentions(digits_for_number_words(t.text)) and t not in found]
    if d.every or several or not found:
        return found
    return [found[0] if d.first else found[-1]]
