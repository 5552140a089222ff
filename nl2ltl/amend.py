"""Corrections and withdrawals applied to the rule statements before them in a message.

A :class:`Slot` is a rule statement on its way to the translator, with its text as corrected so
far. :func:`apply_directive` applies one statement's :class:`~nl2ltl.corrections.Directive`
to the slots before it: a cancel withdraws the statements it names (or only the ids or the
rule of a sentence it names), a replace, narrow or widen edits the ids of the latest statement
it fits (:mod:`nl2ltl.edits`), a restate puts its rule in the target's place and a reverse marks
the target's precedences to be turned around (:func:`reorder_clauses` turns them once the
translator has read it), and a swap exchanges two ids. The bans a permission stated later
takes back are found by :mod:`nl2ltl.lifts`.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field, replace
from typing import Any

from nl2ltl.correction_cues import ONLY
from nl2ltl.corrections import BARE_KIND, Directive
from nl2ltl.edits import (
    narrow_ids,
    replace_exception,
    replace_ids,
    rule_spans,
    widen_ids,
    write_mention,
)
from nl2ltl.mentions import Mention, mentions
from nl2ltl.number_words import digits_for_number_words
from nl2ltl.old_ids import after_order_word, beside_about, unknown_ids
from nl2ltl.ranges import write_out_ranges
from nl2ltl.reading import Correction, Skipped
from nl2ltl.reorders import swap_ids
from nl2ltl.rules import WORD_CLASSES
from nl2ltl.schema import Environment
from nl2ltl.sets import write_out_sets
from nl2ltl.statements import Reason, Statement

__all__ = [
    "Slot",
    "apply_directive",
    "clause_key",
    "no_clause_reason",
    "reorder_clauses",
    "with_ids_written_out",
]


@dataclass(frozen=True, slots=True)
class Slot:
    """A rule statement on its way to the translator: its text as corrected so far."""

    statement: Statement
    text: str
    reversed: bool = False
    changed_by: tuple[Statement, ...] = field(default=())
    #: ``text`` with its ids as digits and lists (:func:`with_ids_written_out`)
    normal: str = ""
    #: its number in a numbered list of the message ("2. Task 5 before task 6."), if any
    item: int | None = None
    #: tasks put first, and last, in its precedences ("no - task 2 comes first")
    first: tuple[int, ...] = ()
    last: tuple[int, ...] = ()
    #: the numbers of its precedences to turn around, -1 the last ("swap the second pair")
    turn: tuple[int, ...] = ()

    @property
    def reordered(self) -> bool:
        """Whether some of its precedences are to be turned around."""
        return self.reversed or bool(self.first or self.last or self.turn)


def with_ids_written_out(text: str, env: Environment) -> str:
    """``text`` with the ids it names in words or as a set written as digits and lists ("robot
    twelve", "every robot except 2"), the rewrites of :mod:`nl2ltl.normalise` that change ids
    (the others need no word list, so a translator without one loads none)."""
    return write_out_sets(write_out_ranges(digits_for_number_words(text)), env)


def clause_key(clause: dict[str, Any]) -> tuple[Any, ...]:
    return tuple(sorted(clause.items()))


#: The word of a precedence, counted to tell a statement of two or more of them.
_PRECEDENCE_WORD = re.compile(r"\b(?:before|precedes?|then)\b", re.IGNORECASE)


def apply_directive(
    d: Directive, s: Statement, slots: list[Slot], skipped: list[Skipped], env: Environment
) -> Correction | None:
    """Apply a directive to the rule statements before it (in place); None if it finds none."""
    if not slots:
        return None
    if d.kind == "cancel" and d.part.startswith("only "):
        return _keep_only(d, s, slots, skipped)
    if d.kind == "cancel":
        targets = _cancel_targets(d, slots)
        if not targets:
            return None
        narrowed = _narrowed_by_cancel(d, targets) or _part_cancelled(d, targets, slots)
        narrowed = None if d.spare else narrowed  # the description names what stays
        if narrowed is not None:  # "scratch the part about robot 16" of "robots 15 and 16 ..."
            k = slots.index(targets[0])
            old = slots[k]
            slots[k] = replace(old, text=narrowed, changed_by=(*old.changed_by, s))
            return Correction(s, "narrow", (old.statement,), f"now reads: {narrowed}")
        if d.every and d.new and len({m.kind == "robot" for m in d.new}) == 1 and not d.spare:
            for t in list(targets):  # "everything about robot 3": out of a list, else withdrawn
                rest = narrow_ids(digits_for_number_words(t.text), d.new)
                if rest:
                    k = slots.index(t)
                    slots[k] = replace(t, text=rest, changed_by=(*t.changed_by, s))
                    targets.remove(t)
            if not targets:
                return Correction(s, "narrow", (), "ids taken out")
        for t in targets:
            slots.remove(t)
            skipped.append(Skipped(t.statement, Reason.CANCELLED))
        return Correction(s, "cancel", tuple(t.statement for t in targets), "withdrawn")
    rules = [k for k, t in enumerate(slots) if mentions(digits_for_number_words(t.text))]
    if d.kind == "swap":  # "swap the depots": in the latest statement that holds both
        for k in reversed(rules):
            new = swap_ids(digits_for_number_words(slots[k].text), d)
            if new is not None:
                old = slots[k]
                slots[k] = replace(old, text=new, changed_by=(*old.changed_by, s))
                return Correction(s, "swap", (old.statement,), f"now reads: {new}")
        picked = []  # "swap robots 2 and 9" of two statements: the latest holding each
        for kin in ({(m.kind == "robot", i)} for m in d.new for i in m.ids):
            picked += [next((k for k in reversed(rules) if kin <= _ids_of(slots[k].text)), -1)]
        if len(picked) != 2 or -1 in picked or picked[0] == picked[1]:
            return None
        for k in picked:
            old = slots[k]
            new = swap_ids(digits_for_number_words(old.text), d, both=False) or old.text
            slots[k] = replace(old, text=new, changed_by=(*old.changed_by, s))
        gone = tuple(slots[k].statement for k in sorted(picked))
        return Correction(s, "swap", gone, "ids exchanged")
    if d.kind == "reverse" and d.put:  # "task 2 comes first": the latest order that names it
        tasks = tuple(i for m in d.new for i in m.ids)
        named = {(False, i) for i in tasks}
        holding = [k for k in rules if named <= _ids_of(slots[k].text)]
        if not holding:
            return None
        k = holding[-1]
        t = slots[k]
        if d.put == "first":
            slots[k] = replace(t, first=(*t.first, *tasks))
        else:
            slots[k] = replace(t, last=(*t.last, *tasks))
        return Correction(s, "reverse", (slots[k].statement,), f"task {tasks[0]} put {d.put}")
    if d.kind == "reverse" and d.pair is not None:  # "swap the second pair"
        orders = [k for k in rules if _orders_only(slots[k].text)] or rules
        if not orders:
            return None
        k = orders[-1]
        one = re.search(r"\bone\b", d.body) and len(rule_spans(slots[k].text)) < 2
        if one and 0 < d.pair <= len(orders):  # "the second one": the second rule stated
            k = orders[d.pair - 1]
            slots[k] = replace(slots[k], reversed=not slots[k].reversed)
            return Correction(s, "reverse", (slots[k].statement,), "precedences turned around")
        slots[k] = replace(slots[k], turn=(*slots[k].turn, d.pair))
        return Correction(s, "reverse", (slots[k].statement,), f"precedence {d.pair} turned around")
    if d.kind == "reverse" and d.every:  # "both are the wrong way round": the last two, or all
        orders = [k for k in rules if _orders_only(slots[k].text)]
        picked = orders[-2:] if re.search(r"\bboth\b", d.body) else orders
        if not picked:
            return None
        for k in picked:
            slots[k] = replace(slots[k], reversed=not slots[k].reversed)
        gone = tuple(slots[k].statement for k in picked)
        return Correction(s, "reverse", gone, "precedences turned around")
    if d.kind == "reverse" and d.new:  # "the task 3 / task 4 order is backwards"
        named = {(False, i) for m in d.new for i in m.ids}
        holding = [k for k in rules if named <= _ids_of(slots[k].text)]
        if not holding:
            return None
        k = holding[-1]
        slots[k] = replace(slots[k], reversed=not slots[k].reversed)
        return Correction(s, "reverse", (slots[k].statement,), "precedences turned around")
    if d.kind == "reverse":  # "reverse the chain": the latest statement of precedences
        orders = [k for k in rules if d.family == "sequential" and _orders_only(slots[k].text)]
        if d.first:  # "reverse the first one": of the statements of precedences, if any
            stated = [k for k in rules if _orders_only(slots[k].text)]
            if len(stated) == 1 and len(_PRECEDENCE_WORD.findall(slots[stated[0]].text)) > 1:
                k = stated[0]  # "task 1 before task 2, task 2 before task 3. flip the first one"
                slots[k] = replace(slots[k], turn=(*slots[k].turn, 1))
                return Correction(s, "reverse", (slots[k].statement,), "precedence 1 turned around")
            orders = stated[:1] or rules[:1]
        k = orders[-1] if orders else rules[-1] if rules else len(slots) - 1
        slots[k] = replace(slots[k], reversed=not slots[k].reversed)
        return Correction(s, "reverse", (slots[k].statement,), "precedences turned around")
    aimed = _aimed(d, slots, rules)
    if d.target is not None and aimed is None:
        return None  # "rule 4: ..." with no rule 4
    if d.kind == "restate" and d.old:  # "task 11 before task 12, not task 10"
        return _restate_in_place(d, s, slots)
    if d.kind == "restate":
        ids = {(m.kind == "robot", i) for m in d.new for i in m.ids}
        sharing = [k for k, t in enumerate(slots) if ids & _ids_of(t.text)]
        if d.about and not sharing:
            return None  # "wait, <a rule>" sharing no id: a rule of its own
        k = sharing[-1] if sharing else rules[-1] if rules else len(slots) - 1
        k = aimed if aimed is not None else k
        old = slots[k]
        body = _with_robot_of(d, old.text)
        slots[k] = replace(old, text=body, changed_by=(*old.changed_by, s))
        return Correction(s, "restate", (old.statement,), f"now reads: {body}")
    if aimed is None:  # "Robot 7 ... Robot 8 ... Actually, just robot 8": robot 8's rules alone
        kept = _just_these(d, s, slots, skipped)
        if kept is not None:
            return kept
    named = {(m.kind == "robot", i) for m in d.old for i in m.ids} if d.kind == "widen" else set()
    named |= {(m.kind == "robot", i) for m in d.about for i in m.ids}  # "the ban on robot 3 ..."
    edited: list[Statement] = []  # with ``every``: each statement that holds the old ids
    for k in range(len(slots) - 1, -1, -1):
        old = slots[k]
        new = None
        if aimed is not None and k != aimed:
            continue  # "correction on the first rule: ..."
        if named and not named <= _ids_of(old.text):
            continue  # "robot 10, same rule as robot 11": the rule that names robot 11
        if d.kind in ("replace", "widen") and _depots_only(d.new) and _orders_only(old.text):
            continue  # "make it depot 3": never into a precedence, which holds no depot
        plain = digits_for_number_words(old.text)  # the ids as digits, where the edit finds them
        for base in dict.fromkeys((plain, with_ids_written_out(old.text, env))):
            if d.kind == "replace" and any(m.kind == BARE_KIND for m in d.new):
                new = _replace_bare(base, d, env)  # "make it 13"
            elif d.kind == "narrow" and any(m.kind == BARE_KIND for m in d.new):
                new = _narrow_bare(base, d)  # "- except 2"
            elif d.kind == "replace":  # ("every robot except 2" only as the ids it names)
                olds = d.old or beside_about(base, d)  # "it's task 41 for robot 15"
                olds = olds or unknown_ids(base, d.new, env)  # "task 45 ... oops, task 25"
                olds = olds or after_order_word(base, d)  # "only after task 7 ...: after task 6"
                new = replace_ids(base, d.new, d.body, olds, whole=d.whole and not olds)
                if new is not None and d.more:  # "make that depot 1 and robot 6 too"
                    new = widen_ids(new, d.more) or new
                if new is not None and d.relation:  # "task 8 after task 4. Sorry, before task 4."
                    new = _with_relation(new, d)
            elif d.kind == "widen" and any(m.kind == BARE_KIND for m in d.new):
                new = _widen_bare(base, d)  # "also 4 and 5"
            elif d.kind == "widen":
                new = widen_ids(base, d.new)
            else:  # "sorry, except robot 3" in place of the exception, where it has one
                new = (replace_exception(base, d.new) if d.exception else None) or narrow_ids(
                    base, d.new
                )
            if new is not None:
                break
        if new is None:
            continue
        if new == "":
            del slots[k]
            skipped.append(Skipped(old.statement, Reason.CANCELLED))
            return Correction(s, "narrow", (old.statement,), "no ids left: withdrawn")
        slots[k] = replace(old, text=new, changed_by=(*old.changed_by, s))
        if not (d.every and d.kind == "replace"):
            return Correction(s, d.kind, (old.statement,), f"now reads: {new}")
        edited.insert(0, old.statement)
    if edited:
        return Correction(s, d.kind, tuple(edited), f"{len(edited)} statements edited")
    return None


def _just_these(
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


def _depots_only(found: tuple[Mention, ...]) -> bool:
    return bool(found) and all(m.kind == "depot" for m in found)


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


def reorder_clauses(
    clauses: list[dict[str, Any]], owners: list[Slot]
) -> list[dict[str, Any] | None]:
    """Each clause as its statement's reversal, reordering or swap of a pair asks (a task put
    first, the n-th precedence turned around); None for a safety clause of a reversed
    statement, which has no other way round."""
    counts: dict[int, int] = {}
    for owner in owners:
        counts[id(owner)] = 0
    totals = dict.fromkeys(counts, 0)
    for c, owner in zip(clauses, owners, strict=True):
        totals[id(owner)] += c["type"] == "sequential"
    out: list[dict[str, Any] | None] = []
    for c, owner in zip(clauses, owners, strict=True):
        if c["type"] != "sequential":
            out.append(None if owner.reversed else c)
            continue
        n = counts[id(owner)] = counts[id(owner)] + 1
        a, b = c["predecessor_task_id"], c["successor_task_id"]
        turn = owner.reversed or n in owner.turn or (-1 in owner.turn and n == totals[id(owner)])
        turn = turn or b in owner.first or a in owner.last
        if turn:
            c = {**c, "predecessor_task_id": b, "successor_task_id": a}
        out.append(c)
    return out


def _keep_only(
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


_PRONOUN = re.compile(r"\b(?:it|they|them)\b", re.I)


def _with_robot_of(d: Directive, text: str) -> str:
    """A restated rule that names no robot but a pronoun ("keep it out of task 3 instead"), with
    the robots of the rule it replaces in the pronoun's place; one that opens with "it" in place
    of a precedence ("it needs task 6 first"), with the task the replaced rule opens with; else
    the rule as written."""
    found = mentions(digits_for_number_words(text))
    robots = [m for m in found if m.kind == "robot"]
    pronoun = _PRONOUN.search(d.body)
    first = found[0] if found and all(m.kind == "task" for m in found) else None
    fresh = first is not None and not set(first.ids) & {i for m in d.new for i in m.ids}
    if pronoun is not None and pronoun.start() == 0 and first is not None and fresh:
        words = write_mention("task", first.ids)  # "it needs task 6 first" of "task 8 needs ..."
        return words + d.body[pronoun.end() :]
    if any(m.kind == "robot" for m in d.new) or not robots or pronoun is None:
        return d.body
    ids = tuple(i for m in robots for i in m.ids)
    return d.body[: pronoun.start()] + write_mention("robot", ids) + d.body[pronoun.end() :]


def _restate_in_place(d: Directive, s: Statement, slots: list[Slot]) -> Correction | None:
    """A rule restated with the ids it is not about ("task 11 before task 12, not task 10"),
    applied to the latest rule statement that names those ids and shares another with it: the
    restated rule's ids that statement lacks take the place of the old ones there, so the other
    rules of its sentence stay; else the rule replaces the latest statement naming the old ids;
    None where none names them (it is then a rule of its own)."""
    gone = {(m.kind == "robot", i) for m in d.old for i in m.ids}
    for k in range(len(slots) - 1, -1, -1):
        old = slots[k]
        have = _ids_of(old.text)
        lacking = tuple(m for m in d.new if not {(m.kind == "robot", i) for i in m.ids} <= have)
        shared = any({(m.kind == "robot", i) for i in m.ids} <= have for m in d.new)
        if not gone <= have or not lacking or not shared:
            continue
        plain = digits_for_number_words(old.text)
        new = replace_ids(plain, lacking, d.body, d.old)
        if new is None:
            continue
        slots[k] = replace(old, text=new, changed_by=(*old.changed_by, s))
        return Correction(s, "restate", (old.statement,), f"now reads: {new}")
    naming = [k for k, t in enumerate(slots) if gone <= _ids_of(t.text)]
    if not naming:
        return None
    old = slots[naming[-1]]  # the rule restated whole in the place of the one naming the old ids
    slots[naming[-1]] = replace(old, text=d.body, changed_by=(*old.changed_by, s))
    return Correction(s, "restate", (old.statement,), f"now reads: {d.body}")


#: The order word right before a task's mention ("after task 4"), and which side it names.
_ORDER_WORD = re.compile(r"\b(before|after|prior to|ahead of|following)(\s+)$", re.I)
_SIDE = {"before": "before", "prior to": "before", "ahead of": "before"}


def _with_relation(text: str, d: Directive) -> str:
    """``text`` with the order word before the new ids of ``d`` made ``d.relation`` ("after
    task 4" as "before task 4"), where an order word of the other side stands there."""
    ids = {i for m in d.new for i in m.ids}
    spots = [m for m in mentions(text) if m.kind == "task" and ids <= set(m.ids)]
    if not spots:
        return text
    word = _ORDER_WORD.search(text, 0, spots[-1].start)
    if word is None or _SIDE.get(word[1].lower(), "after") == d.relation:
        return text
    return text[: word.start(1)] + d.relation + text[word.end(1) :]


def _replace_bare(text: str, d: Directive, env: Environment) -> str | None:
    """``text`` with the bare numbers of ``d`` ("make it 13", "13, not 3") in place of the ids of
    the mention that holds the old one, else of its last mention, as ids of that mention's kind;
    None where it has no such mention."""
    found = mentions(text)
    if d.relation == "through":  # "through 4": the last range of ids ends there
        runs = [
            m
            for m in found
            if len(m.ids) > 1 and list(m.ids) == list(range(m.ids[0], m.ids[-1] + 1))
        ]
        end = d.new[0].ids[0]
        if not runs or end <= runs[-1].ids[0]:
            return None
        m = runs[-1]
        ids = tuple(range(m.ids[0], end + 1))
        return replace_ids(
            text,
            mentions(write_mention(m.kind, ids)),
            write_mention(m.kind, ids),
            (Mention(m.kind, m.ids, 0, 0),),
        )
    gone = {i for m in d.old for i in m.ids}
    if not gone:  # "oops, 25" after "task 45" of an environment of 30 tasks
        limits = {"robot": env.num_agents, "task": env.num_tasks, "depot": env.num_depots}
        bad = [m for m in found if any(i >= limits.get(m.kind, 10**9) for i in m.ids)]
        gone = set(bad[0].ids) if len(bad) == 1 else set()
    coming = {i for m in d.new for i in m.ids}
    sharing = [m for m in found if coming & set(m.ids)] if d.whole else []
    sharing.sort(key=lambda m: len(coming & set(m.ids)))  # the list it overlaps most, else last
    told = {m.kind == "robot" for m in d.old if m.kind != BARE_KIND}  # old ids of a known kind
    held = [m for m in found if gone & set(m.ids) and (not told or (m.kind == "robot") in told)]
    spots = held if gone else sharing[-1:] or found[-1:]
    if not spots:
        return None
    kind = spots[-1].kind
    words = write_mention(kind, tuple(i for m in d.new for i in m.ids))
    new = mentions(words)
    old = tuple(Mention(kind, m.ids, 0, 0) for m in d.old) or (
        (Mention(kind, tuple(sorted(gone)), 0, 0),) if gone else ()
    )
    return replace_ids(text, new, words, old)


def _widen_bare(text: str, d: Directive) -> str | None:
    """``text`` with the bare numbers of ``d`` ("also 4 and 5") added to its last list of ids
    (a mention of several), else to its last mention of robots; None where it has neither."""
    found = mentions(text)
    spots = [m for m in found if len(m.ids) > 1] or [m for m in found if m.kind == "robot"]
    if not spots:
        return None
    ids = tuple(i for m in d.new for i in m.ids)
    return widen_ids(text, (Mention(spots[-1].kind, ids, 0, 0),))


def _aimed(d: Directive, slots: list[Slot], rules: list[int]) -> int | None:
    """The index of the slot a correction names by number ("rule 1: ...", "the first rule"),
    the item so numbered where the message numbers its rules; None if it names none."""
    if d.target is None:
        return None
    listed = [k for k, t in enumerate(slots) if t.item is not None]
    if listed and d.target > 0:
        return next((k for k in listed if slots[k].item == d.target), None)
    n = d.target - 1 if d.target > 0 else d.target
    return rules[n] if -len(rules) <= n < len(rules) else None


def _narrow_bare(text: str, d: Directive) -> str | None:
    """``text`` less the bare numbers of ``d`` ("except 2"), as ids of the first mention that
    holds them all, robots before places; None where no mention holds them."""
    ids = {i for m in d.new for i in m.ids}
    found = sorted(mentions(text), key=lambda m: m.kind != "robot")
    holder = next((m for m in found if ids <= set(m.ids)), None)
    if holder is None:
        return None
    return narrow_ids(text, (Mention(holder.kind, tuple(sorted(ids)), 0, 0),))


def _ids_of(text: str) -> set[tuple[bool, int]]:
    """The ids ``text`` names, robots told from places (number words read as digits)."""
    return {(m.kind == "robot", i) for m in mentions(digits_for_number_words(text)) for i in m.ids}


def _narrowed_by_cancel(d: Directive, targets: list[Slot]) -> str | None:
    """The text of the one target of a cancel whose ids (all robots, or all places) are only
    some of those of the target's mention that holds them: the target without them; None
    where the cancel withdraws its targets whole."""
    if len(targets) != 1 or d.every or not d.new:
        return None
    if len({m.kind == "robot" for m in d.new}) != 1:
        return None
    out = narrow_ids(digits_for_number_words(targets[0].text), d.new)
    return out or None


def _orders_only(text: str) -> bool:
    """Whether ``text`` names tasks and no robots: a statement of precedences."""
    ms = mentions(digits_for_number_words(text))
    return bool(ms) and all(m.kind == "task" for m in ms)


def _part_cancelled(d: Directive, targets: list[Slot], slots: list[Slot]) -> str | None:
    """The text of a cancel's one target without one of its rules, where the cancel names "the
    first rule" / "the last one" (or "the second one" with fewer rule statements than that) and
    the target joins several; else None."""
    if d.new or len(targets) != 1:
        return None
    text = targets[0].text
    spans = rule_spans(text)
    at = {"first": 0, "last": len(spans) - 1}.get(d.part)
    if d.part == "middle" and len(spans) % 2:
        at = len(spans) // 2  # "delete the middle one" of three
    if at is None and d.item is not None and d.item > _rule_count(slots):
        at = d.item - 1  # "delete the second one" of "robot 3 must ..., and robot 9 must ..."
    if at is None and (d.place_kinds or d.family) and len(spans) > 1:
        fits = [k for k, (a, b) in enumerate(spans) if _fits(d, text[a:b])]
        at = fits[0] if len(fits) == 1 else None  # "scratch the depot part" of two rules
    if len(spans) < 2 or at is None or at >= len(spans):
        return None
    keep = spans[:at] + spans[at + 1 :]
    out = ", and ".join(text[a:b].strip(" ,.") for a, b in keep)
    return out[0].upper() + out[1:] + "."


def _fits(d: Directive, text: str) -> bool:
    """Whether the rule ``text`` fits a cancel's description (its kinds of place and of rule)."""
    ms = mentions(digits_for_number_words(text))
    robots = any(m.kind == "robot" for m in ms)
    if d.place_kinds and not any(m.kind in d.place_kinds for m in ms):
        return False
    if d.family == "safety" and not robots:
        return False
    return not (d.family == "sequential" and robots)


def _rule_count(slots: list[Slot]) -> int:
    """How many of ``slots`` name ids (the rule statements a cancel can count)."""
    return sum(1 for t in slots if mentions(digits_for_number_words(t.text)))


def _cancel_targets(d: Directive, slots: list[Slot]) -> list[Slot]:
    """The statements a cancel names (see :mod:`nl2ltl.corrections`)."""
    if d.items:  # "delete rules 1 and 3", "forget the last two rules"
        listed = [t for t in slots if t.item is not None]
        if listed and all(n > 0 for n in d.items):
            return [t for t in listed if t.item in d.items]
        rules = [t for t in slots if mentions(digits_for_number_words(t.text))]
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
        ms = mentions(digits_for_number_words(t.text))
        if not ms:
            continue  # "Good morning!": no rule to withdraw
        if named and not named <= _ids_of(t.text) and not (several and named & _ids_of(t.text)):
            continue  # ("the bans for robots 1 and 2": each statement naming one of them)
        if not places <= {(m.kind, i) for m in ms for i in m.ids}:
            continue  # "everything about depot 2": not "task 2"
        plain = digits_for_number_words(t.text)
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


def no_clause_reason(text: str) -> Reason:
    """Why a statement the translator read gave no clause."""
    low = text.lower()
    if not mentions(text):
        return Reason.NO_IDS
    if WORD_CLASSES["lift"].search(low):
        return Reason.LIFTED
    if WORD_CLASSES["permit"].search(low) and not WORD_CLASSES["neg"].search(low):
        return Reason.PERMISSION
    return Reason.NO_RULE
