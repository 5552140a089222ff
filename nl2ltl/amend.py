"""Corrections and withdrawals applied to the rule statements before them in a message.

A :class:`~nl2ltl.slot.Slot` is a rule statement on its way to the translator, with its text as
corrected so far. :func:`apply_directive` applies one statement's
:class:`~nl2ltl.corrections.Directive` to the slots before it: a cancel withdraws the statements
it names (or only the ids or the rule of a sentence it names), a replace, narrow or widen edits
the ids of the latest statement it fits (:mod:`nl2ltl.edits`), a restate puts its rule in the
target's place and a reverse marks the target's precedences to be turned around
(:func:`reorder_clauses` turns them once the translator has read it), and a swap exchanges two
ids. The bans a permission stated later takes back are found by :mod:`nl2ltl.lifts`.
"""

from __future__ import annotations

import re
from dataclasses import replace
from typing import Any

from nl2ltl.bare_edits import as_swap, narrow_bare, replace_bare, widen_bare, with_relation
from nl2ltl.cancel_targets import cancel_targets, ids_of, narrowed_by_cancel, part_cancelled
from nl2ltl.corrections import BARE_KIND, Directive
from nl2ltl.edits import (
    narrow_ids,
    replace_exception,
    replace_ids,
    rule_spans,
    widen_ids,
    without_exception,
    write_mention,
)
from nl2ltl.keep_only import just_these, keep_only
from nl2ltl.mentions import Mention, mentions
from nl2ltl.number_words import digits_for_number_words
from nl2ltl.old_ids import after_order_word, beside_about, tasks_named, unknown_ids
from nl2ltl.pair_fixes import apply_pairs
from nl2ltl.part_edits import (
    THE_TWO,
    orders_only,
    places_traded,
    replace_in_part,
    restate_part,
    restated_in_its_part,
)
from nl2ltl.ranges import write_out_ranges
from nl2ltl.reading import Correction, Skipped
from nl2ltl.reorders import end_pair, swap_ids
from nl2ltl.rules import WORD_CLASSES
from nl2ltl.schema import Environment
from nl2ltl.sets import write_out_sets
from nl2ltl.slot import Slot
from nl2ltl.statements import Reason, Statement

__all__ = [
    "apply_directive",
    "clause_key",
    "no_clause_reason",
    "reorder_clauses",
    "with_ids_written_out",
]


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
        return keep_only(d, s, slots, skipped)
    if d.kind == "cancel" and d.part == "exception":  # "scratch the exception": the rule whole
        for k in reversed(range(len(slots))):
            whole = without_exception(digits_for_number_words(slots[k].text), d.new)
            if whole is not None:
                old = slots[k]
                slots[k] = replace(old, text=whole, changed_by=(*old.changed_by, s))
                return Correction(s, "widen", (old.statement,), f"now reads: {whole}")
        return None
    if d.kind == "cancel":
        targets = cancel_targets(d, slots)
        if not targets:
            return None
        narrowed = narrowed_by_cancel(d, targets) or part_cancelled(d, targets, slots)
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
    if d.kind == "swap" and d.part == "pairs":  # "wrong way round, 12 gets 31 and 13 gets 30"
        return apply_pairs(d, s, slots)
    if d.kind == "swap" and d.part and not d.new:  # "swap the last two" of the latest chain
        for k in reversed(rules):
            pair = end_pair(digits_for_number_words(slots[k].text), d)
            new = swap_ids(digits_for_number_words(slots[k].text), pair) if pair else None
            if new is not None:
                old = slots[k]
                slots[k] = replace(old, text=new, changed_by=(*old.changed_by, s))
                return Correction(s, "swap", (old.statement,), f"now reads: {new}")
        return None
    if d.kind == "swap":  # "swap the depots": in the latest statement that holds both
        for k in reversed(rules):
            new = swap_ids(digits_for_number_words(slots[k].text), d)
            if new is not None:
                old = slots[k]
                slots[k] = replace(old, text=new, changed_by=(*old.changed_by, s))
                return Correction(s, "swap", (old.statement,), f"now reads: {new}")
        picked = []  # "swap robots 2 and 9" of two statements: the latest holding each
        for kin in ({(m.kind == "robot", i)} for m in d.new for i in m.ids):
            picked += [next((k for k in reversed(rules) if kin <= ids_of(slots[k].text)), -1)]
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
        holding = [k for k in rules if named <= ids_of(slots[k].text)]
        if not holding:
            return None
        k = holding[-1]
        t = slots[k]
        if d.put == "first":
            slots[k] = replace(t, first=(*t.first, *tasks))
        else:
            slots[k] = replace(t, last=(*t.last, *tasks))
        return Correction(s, "reverse", (slots[k].statement,), f"task {tasks[0]} put {d.put}")
    if d.kind == "reverse" and THE_TWO.search(d.body) and not d.new and not d.put:
        traded = places_traded(s, slots, rules)  # "swap those two" after two bans
        if traded is not None:
            return traded
    if d.kind == "reverse" and d.pair is not None:  # "swap the second pair"
        orders = [k for k in rules if orders_only(slots[k].text)] or rules
        if not orders:
            return None
        k = orders[-1]
        one = re.search(r"\bone\b", d.body) and len(rule_spans(slots[k].text)) < 2
        counted = rules if len(orders) < d.pair <= len(rules) else orders  # of all the rules
        if one and 0 < d.pair <= len(counted) and orders_only(slots[counted[d.pair - 1]].text):
            k = counted[d.pair - 1]  # "the second one": the second rule stated
            slots[k] = replace(slots[k], reversed=not slots[k].reversed)
            return Correction(s, "reverse", (slots[k].statement,), "precedences turned around")
        slots[k] = replace(slots[k], turn=(*slots[k].turn, d.pair))
        return Correction(s, "reverse", (slots[k].statement,), f"precedence {d.pair} turned around")
    if d.kind == "reverse" and d.every:  # "both are the wrong way round": the last two, or all
        orders = [k for k in rules if orders_only(slots[k].text)]
        picked = orders[-2:] if re.search(r"\bboth\b", d.body) else orders
        if not picked:
            return None
        for k in picked:
            slots[k] = replace(slots[k], reversed=not slots[k].reversed)
        gone = tuple(slots[k].statement for k in picked)
        return Correction(s, "reverse", gone, "precedences turned around")
    if d.kind == "reverse" and d.new:  # "the task 3 / task 4 order is backwards"
        named = {(False, i) for m in d.new for i in m.ids}
        holding = [k for k in rules if named <= ids_of(slots[k].text)]
        if not holding:
            return None
        k = holding[-1]
        slots[k] = replace(slots[k], reversed=not slots[k].reversed)
        return Correction(s, "reverse", (slots[k].statement,), "precedences turned around")
    if d.kind == "reverse":  # "reverse the chain": the latest statement of precedences
        orders = [k for k in rules if d.family == "sequential" and orders_only(slots[k].text)]
        if d.first:  # "reverse the first one": of the statements of precedences, if any
            stated = [k for k in rules if orders_only(slots[k].text)]
            if len(stated) == 1 and len(_PRECEDENCE_WORD.findall(slots[stated[0]].text)) > 1:
                k = stated[0]  # "task 1 before task 2, task 2 before task 3. flip the first one"
                slots[k] = replace(slots[k], turn=(*slots[k].turn, 1))
                return Correction(s, "reverse", (slots[k].statement,), "precedence 1 turned around")
            orders = stated[:1] or rules[:1]
        k = orders[-1] if orders else rules[-1] if rules else len(slots) - 1
        slots[k] = replace(slots[k], reversed=not slots[k].reversed)
        return Correction(s, "reverse", (slots[k].statement,), "precedences turned around")
    aimed = _aimed(d, slots, rules)
    if d.kind == "restate" and d.target is not None and (aimed is None or len(rules) == 1):
        done = restate_part(d, s, slots, rules)  # "the second one should be ..." of one sentence
        if done is not None:
            return done
    if d.kind == "replace" and d.target is not None and (aimed is None or len(rules) == 1):
        done = replace_in_part(d, s, slots, rules)  # "the first one should say task 13"
        if done is not None:
            return done
    if d.target is not None and aimed is None:
        return None  # "rule 4: ..." with no rule 4
    if d.kind == "restate" and d.old:  # "task 11 before task 12, not task 10"
        return _restate_in_place(d, s, slots)
    if d.kind == "restate":
        ids = {(m.kind == "robot", i) for m in d.new for i in m.ids}
        sharing = [k for k, t in enumerate(slots) if ids & ids_of(t.text)]
        if d.about:  # a rule restated by the ids it is about: a rule naming those, of their kind
            about = {(m.kind, i) for m in d.new for i in m.ids}
            sharing = [k for k in sharing if about & _kinded_ids(slots[k].text)]
        if d.about and not sharing:
            return None  # "wait, <a rule>" sharing no id: a rule of its own
        k = sharing[-1] if sharing else rules[-1] if rules else len(slots) - 1
        k = aimed if aimed is not None else k
        old = slots[k]
        body = _with_robot_of(d, old.text)
        body = restated_in_its_part(old.text, body, ids) or body
        slots[k] = replace(old, text=body, changed_by=(*old.changed_by, s))
        return Correction(s, "restate", (old.statement,), f"now reads: {body}")
    if aimed is None:  # "Robot 7 ... Robot 8 ... Actually, just robot 8": robot 8's rules alone
        kept = just_these(d, s, slots, skipped)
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
        if named and not named <= ids_of(old.text):
            continue  # "robot 10, same rule as robot 11": the rule that names robot 11
        if d.kind == "narrow" and d.about and not _names_each(old.text, d.about):
            continue  # "robot 4 is exempt from the depot 1 ban": not the task 1 ban
        if d.kind in ("replace", "widen") and _depots_only(d.new) and orders_only(old.text):
            continue  # "make it depot 3": never into a precedence, which holds no depot
        if d.kind == "replace" and d.place_kinds and not d.about:
            places = [m for m in mentions(old.text) if m.kind in d.place_kinds]
            if len(places) != 1:
                continue  # "move the depot ban to robot 11": the rule with one depot
            d_here = replace(d, about=(places[0],))
        else:
            d_here = d
        kinds = {m.kind for m in mentions(old.text)}
        if d.kind == "widen" and d.place_kinds and not kinds & set(d.place_kinds):
            continue  # "add robot 8 to the depot ban": a rule with a depot
        if (
            d.kind in ("replace", "widen")
            and d.family == "sequential"
            and not orders_only(old.text)
        ):
            continue  # "in the order, make it task 5": a precedence
        plain = digits_for_number_words(old.text)  # the ids as digits, where the edit finds them
        for base in dict.fromkeys((plain, with_ids_written_out(old.text, env))):
            if d.kind == "replace" and any(m.kind == BARE_KIND for m in d.new):
                new = replace_bare(base, d, env)  # "make it 13"
            elif d.kind == "narrow" and any(m.kind == BARE_KIND for m in d.new):
                swap = as_swap(base, d)  # "depot 4 - not 4, 5": depot 5 in its place
                new = (
                    replace_bare(base, swap, env) if swap else narrow_bare(base, d)
                )  # "- except 2"
            elif d.kind == "replace":  # ("every robot except 2" only as the ids it names)
                if d.relation in ("before", "after"):
                    base = tasks_named(base)  # "task 2 before 5. No wait, before 7."
                olds = d.old or beside_about(base, d_here)  # "it's task 41 for robot 15"
                olds = olds or unknown_ids(base, d.new, env)  # "task 45 ... oops, task 25"
                olds = olds or after_order_word(base, d)  # "only after task 7 ...: after task 6"
                new = replace_ids(base, d.new, d.body, olds, whole=d.whole and not olds)
                if new is not None and d.more:  # "make that depot 1 and robot 6 too"
                    new = widen_ids(new, d.more) or new
                if new is not None and d.relation:  # "task 8 after task 4. Sorry, before task 4."
                    new = with_relation(new, d)
            elif d.kind == "widen" and any(m.kind == BARE_KIND for m in d.new):
                new = widen_bare(base, d)  # "also 4 and 5"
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


def _names_each(text: str, about: tuple[Mention, ...]) -> bool:
    """Whether ``text`` names each id of ``about`` as an id of the same kind."""
    named = _kinded_ids(text)
    return all((m.kind, i) in named for m in about for i in m.ids)


def _depots_only(found: tuple[Mention, ...]) -> bool:
    return bool(found) and all(m.kind == "depot" for m in found)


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


_PRONOUN = re.compile(r"\b(?:it|they|them)\b", re.I)


def _kinded_ids(text: str) -> set[tuple[str, int]]:
    """The ``(kind, id)`` that ``text`` names (number words read as digits)."""
    return {(m.kind, i) for m in mentions(digits_for_number_words(text)) for i in m.ids}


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
        have = ids_of(old.text)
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
    naming = [k for k, t in enumerate(slots) if gone <= ids_of(t.text)]
    if not naming:
        return None
    old = slots[naming[-1]]  # the rule restated whole in the place of the one naming the old ids
    slots[naming[-1]] = replace(old, text=d.body, changed_by=(*old.changed_by, s))
    return Correction(s, "restate", (old.statement,), f"now reads: {d.body}")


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
