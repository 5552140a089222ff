"""Corrections that keep only some of the rule statements before them and withdraw the rest.

:func:`keep_only` reads "just the first one": of the latest statement that joins rules, that
rule alone, else the first (second, third or last) rule statement alone. :func:`just_these`
reads "actually, just robot 8" after a run of statements about robots: the statements of the run
that name none of the new ids are withdrawn, and those that name others besides lose them.
:func:`nl2ltl.amend.apply_directive` applies both.
"""

from __future__ import annotations

import re
from dataclasses import replace

from nl2ltl.correction_cues import ONLY
from nl2ltl.corrections import BARE_KIND, Directive
from nl2ltl.edits import narrow_ids, rule_spans, widen_ids
from nl2ltl.mentions import Mention, mentions
from nl2ltl.number_words import digits_for_number_words
from nl2ltl.reading import Correction, Skipped
from nl2ltl.slot import Slot
from nl2ltl.statements import Reason, Statement

__all__ = ["just_these", "keep_only"]


def just_these(
    d: Directive, s: Statement, slots: list[Slot], skipped: list[Skipped]
) -> Correction | None:
    """ "Actually, just robot 8" (or "only depot 2") after statements of the same kind of ids
    right before it: the statements of that run that name none of the new ids are withdrawn,
    those that name others besides lose them, and a new id no statement names joins the latest
    one where every statement of the run states the same rule ("Robot 1 avoids depot 0. Robot
    2 avoids depot 0. Actually, only robots 2 and 3"); None where the run has no statement to
    withdraw (the correction then edits the latest statement) or for any other correction."""
    if d.kind != "replace" or not d.whole or d.old or d.about or d.more or d.relation:
        return None
    kinds = {m.kind for m in d.new}
    if len(kinds) != 1 or BARE_KIND in kinds or not ONLY.search(d.body):
        return None
    (kind,) = kinds
    wanted = {i for m in d.new for i in m.ids}
    run: list[int] = []  # the statements naming ids of the kind, right before the correction
    for k in range(len(slots) - 1, -1, -1):
        if not _ids_of_kind(slots[k].text, kind):
            if run:
                break
            continue
        run.insert(0, k)
    named = [_ids_of_kind(slots[k].text, kind) for k in run]
    gone = [k for k, ids in zip(run, named, strict=True) if not ids & wanted]
    kept = [k for k, ids in zip(run, named, strict=True) if ids & wanted]
    if not gone or not kept:
        return None
    missing = wanted - {i for k in kept for i in _ids_of_kind(slots[k].text, kind)}
    shapes = {_without_ids(slots[k].text) for k in run}
    if missing and len(shapes) != 1:
        return None  # "only robots 2 and 3" of rules that differ: no telling which robot 3 gets
    for k in kept:
        old = slots[k]
        text = digits_for_number_words(old.text)
        extra = _ids_of_kind(text, kind) - wanted
        if extra:
            text = narrow_ids(text, (Mention(kind, tuple(sorted(extra)), 0, 0),)) or text
        if missing and k == kept[-1]:
            text = widen_ids(text, (Mention(kind, tuple(sorted(missing)), 0, 0),)) or text
        if text != digits_for_number_words(old.text):
            slots[k] = replace(old, text=text, changed_by=(*old.changed_by, s))
    withdrawn = [slots[k] for k in gone]
    for t in withdrawn:
        slots.remove(t)
        skipped.append(Skipped(t.statement, Reason.CANCELLED))
    return Correction(s, "cancel", tuple(t.statement for t in withdrawn), "withdrawn (others)")


def _ids_of_kind(text: str, kind: str) -> set[int]:
    """The ids of one kind of mention (robot, depot, task, node) that ``text`` names."""
    return {i for m in mentions(digits_for_number_words(text)) if m.kind == kind for i in m.ids}


def _without_ids(text: str) -> str:
    """``text`` less its robots' mentions, lower-cased: the rule it states for them."""
    plain = digits_for_number_words(text).lower()
    for m in reversed(mentions(plain)):
        if m.kind == "robot":
            plain = plain[: m.start] + plain[m.end :]
    return re.sub(r"\W+", " ", re.sub(r"\b(?:too|also|as well|either)\b", " ", plain)).strip()


def keep_only(
    d: Directive, s: Statement, slots: list[Slot], skipped: list[Skipped]
) -> Correction | None:
    """ "Just the first one": of the latest statement that joins rules, that rule alone; else of
    the rule statements, the first (second, third or last) alone."""
    rules = [t for t in slots if mentions(digits_for_number_words(t.text))]
    if not rules:
        return None
    last = rules[-1]
    spans = rule_spans(last.text)
    at = {"only first": 0, "only second": 1, "only third": 2}.get(d.part, -1)
    if len(spans) > 1 and at < len(spans):
        a, b = spans[at]
        kept = last.text[a:b].strip(" ,.")
        kept = kept[0].upper() + kept[1:] + "."
        slots[slots.index(last)] = replace(last, text=kept, changed_by=(*last.changed_by, s))
        return Correction(s, "narrow", (last.statement,), f"now reads: {kept}")
    if at >= len(rules):
        return None
    keep = rules[at]  # "just the second one": the second rule stated
    gone = [t for t in rules if t is not keep]
    if not gone:
        return None
    for t in gone:
        slots.remove(t)
        skipped.append(Skipped(t.statement, Reason.CANCELLED))
    return Correction(s, "cancel", tuple(t.statement for t in gone), "withdrawn")
