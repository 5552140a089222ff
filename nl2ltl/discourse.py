"""An operator's message read as a whole: which statements are rules, what later ones correct.

:func:`read_message` is the path every caller of :func:`nl2ltl.translate` takes:

1. The message is cut into statements and each is classified
   (:func:`nl2ltl.statements.split_statements`): a question, a hypothetical, a preference, a
   report, a time window or a manner remark is set aside with its reason and never reaches the
   translator.
2. A statement that corrects or withdraws an earlier one (:mod:`nl2ltl.corrections`) is
   applied to the rule statements before it: it cancels them, replaces, narrows or widens their
   ids, restates them, or turns their precedences around.
3. The rule statements that are left are read by the translator together, once, in their order
   and with their own words between them, so a follow-up ("Same for unit 7", "keep it away from
   task 5 too") still reads the statement it follows. Each clause is credited to the last
   statement that names all of its ids (else any of them). Where the credit decides clauses (a
   reversal, a lifted ban that names a clause) or the translator refuses the text, the
   statements are read run by run instead (the first, the first two, ...): a clause then
   belongs to the first statement from which on every run gives it, and a statement the
   translator refuses (an id the environment lacks) is left out of the runs after it, with its
   error, which names it.
4. Clause-level corrections follow: a reversed statement's precedences are swapped, a
   statement that lifts a ban stated earlier in the message ("robot 3 may enter depot 1 again")
   withdraws those clauses, and one that withdraws the order between two tasks ("ignore the bit
   about 20 and 21", :mod:`nl2ltl.unlinks`) withdraws that precedence alone.

Every statement ends up in exactly one place of the :class:`Reading`: it gave clauses
(``sources``), it was set aside (``skipped``, with a :class:`~nl2ltl.statements.Reason`), it
corrected another (``corrections``) or it could not be read (``errors``).

>>> from nl2ltl.rules import RuleTranslator
>>> env = Environment(num_agents=12, num_tasks=30, num_depots=4)
>>> r = read_message("Robot 6 must stay out of depot 2 - no, depot 3. Is task 4 done?", env,
...                  translator=RuleTranslator())
>>> r.clauses, [(s.statement.number, str(s.reason)) for s in r.skipped]
(({'type': 'safety', 'agent_id': 6, 'node_id': 3},), [(3, 'question')])
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import replace
from typing import Any

from nl2ltl.amend import (
    apply_directive,
    clause_key,
    no_clause_reason,
    reorder_clauses,
    with_ids_written_out,
)
from nl2ltl.bare_edits import unread_numbers
from nl2ltl.both_ids import both_kept
from nl2ltl.correction_lists import parse_directives
from nl2ltl.corrections import BARE_KIND, Directive
from nl2ltl.demotions import demoted, promoted, unhedged
from nl2ltl.edits import without_inline_old
from nl2ltl.item_marks import item_mark
from nl2ltl.lifts import (
    STAYS,
    lift_bans,
    lift_of_cancel,
    lifted_in_parts,
    with_subject_after_lift,
)
from nl2ltl.mentions import mentions
from nl2ltl.message_marks import plain_message
from nl2ltl.number_words import NUMBER_WORD, digits_for_number_words
from nl2ltl.numbered_steps import chain_numbered_steps
from nl2ltl.only_places import write_only_places
from nl2ltl.order_steps import bare_chain_as_tasks
from nl2ltl.reading import Correction, Misread, Reading, Skipped
from nl2ltl.reasons import names_ids
from nl2ltl.references import resolve_references
from nl2ltl.rules import WORD_CLASSES
from nl2ltl.schema import Environment
from nl2ltl.set_references import written_out_set
from nl2ltl.sets import write_out_sets
from nl2ltl.slot import Slot
from nl2ltl.slot_reading import Translator, kept_slots, read_slots
from nl2ltl.spelling import fix_spelling
from nl2ltl.state_cues import LET_IN, MAY_ENTER
from nl2ltl.statements import Reason, Statement, split_statements
from nl2ltl.unlinks import Unlink, unlink_of, unlink_orders
from nl2ltl.withdrawals import UNCANCEL

__all__ = ["Correction", "Misread", "Reading", "Skipped", "read_message"]


#: A word before a number that may be a misspelt id noun or shorthand ("dep 3", "robto 5"),
#: which :func:`nl2ltl.spelling.fix_spelling` respells (a cheap test first).
_NOT_SPELT = re.compile(
    r"\b(?!(?:robots?|tasks?|depots?|nodes?|jobs?|orders?|units?|bots?|agvs?|and|or|to)\b)"
    r"[a-z]{2,9}\s*#?\d",
    re.IGNORECASE,
)

#: The word classes of a rule (:data:`nl2ltl.rules.WORD_CLASSES`): a statement that names no
#: ids and holds none of them is no rule for the tagger to read ("Crane QC5 has a 40-tonne
#: limit today."), while "47 comes later than 69" is.
_RULE_WORDS = tuple(
    WORD_CLASSES[k] for k in ("neg", "chain", "chain_idiom", "fwd", "rev", "wait", "marker")
)

#: A number, in digits or words: a statement without one names ids only by a set.
_NUMBER = re.compile(rf"\d|\b(?:{NUMBER_WORD})\b", re.IGNORECASE)

#: A line of a list that opens with a bullet ("- ", "* ", "• ").
_BULLET = re.compile(r"^\s*(?:[-*+\u2022\u25aa\u25cf]|\u2013|\u2014)\s+")


def _no_rule_for_the_tagger(body: str) -> bool:
    """Whether a statement names no ids and holds no word of a rule ("(c) Crane QC5 has a
    40-tonne limit today.", "Control to all units."): its numbers and sets are no ids."""
    low = body.lower()
    return not names_ids(body) and "->" not in low and not any(w.search(low) for w in _RULE_WORDS)


#: "make that all of them" after a ban: every robot.
_ALL_OF_THEM = re.compile(r"\b(make (?:that|it)\s+)all of them\b", re.IGNORECASE)


#: The words of a set of ids ("all robots", "every robot except 2") a correction may name.
_SET_WORD = re.compile(r"\b(?:all|every|each|any|both)\b", re.IGNORECASE)


def read_message(text: str, env: Environment, *, translator: Translator) -> Reading:
    """Read an operator's message (see the module's docstring).

    Args:
        text: the message.
        env: the environment its ids refer to.
        translator: what reads the rule statements: anything with ``translate(text, env)``,
            such as ``nl2ltl.get_translator("default")``; its ``translate_with_confidence``,
            where it has one, gives the reading's confidence.

    Returns:
        The :class:`Reading`. A statement the translator refuses is in ``errors``; nothing is
        raised for it (:meth:`Reading.raise_errors` does).
    """
    if not isinstance(env, Environment):
        raise TypeError(f"env must be an Environment, got {type(env).__name__}")
    reader = translator
    if not callable(getattr(reader, "translate", None)):
        raise TypeError(f"{type(reader).__name__} has no translate(text, env): not a translator")
    text = plain_message(text)  # "Sam: ...", "Update 2:", "s/10/11/": frames and shorthand
    text = write_only_places(text, env)  # "robot 7 may only use depot 1": the others banned
    statements = split_statements(text)
    slots: list[Slot] = []
    skipped: list[Skipped] = []
    corrections: list[Correction] = []
    permits: list[Slot] = []
    lifts: list[Slot] = []  # withdrawals of one robot's ban on a place, read as lifts
    lifted_bans: list[Slot] = []  # statements that a ban is lifted
    unlinks: list[tuple[Slot, Unlink]] = []  # withdrawals of one order between two tasks
    undo: tuple[list[Slot], list[Skipped]] | None = None  # before the last edit of ids
    history: list[tuple[list[Slot], list[Skipped], Correction]] = []  # before each edit of ids
    withdrew: tuple[list[Slot], list[Skipped], Correction] | None = None  # before the last cancel
    item: int | None = None  # the number of a list item written as a statement of its own
    widened: tuple[int, Directive] | None = None  # the statement just before, if it widened
    for s in statements:
        mark = item_mark(s.text)
        if mark and mark.end == len(s.text):
            skipped.append(Skipped(s, Reason.NO_IDS))  # "2.": the number of the next item
            item = mark.number
            continue
        own, item = (mark.number if mark else item), None
        body = s.text[mark.end :] if mark else s.text
        if _NOT_SPELT.search(body):  # "no, dep 3", "make that robto 5": the ids as spelt right
            body = fix_spelling(body)
        if not mentions(body) and _how_hard(s, body, slots, skipped, corrections):
            continue  # "Only between 9 and 5 though.", "Actually make that a hard rule."
        said = [t.text for t in statements[: s.number - 1]]  # "all of them except 3"
        body = written_out_set(body, [t.text for t in slots], said=said)
        asked = digits_for_number_words(body)  # "make that robot twelve"
        asked = _ALL_OF_THEM.sub(r"\1all robots", asked)  # "make that all of them"
        if _SET_WORD.search(asked):  # "actually make that all robots": the ids they stand for
            asked = write_out_sets(asked, env)
        if withdrew is not None and UNCANCEL.search(asked):  # "actually no, un-cancel it"
            slots[:], skipped[:], cancel = withdrew
            corrections.append(Correction(s, "cancel", (cancel.statement,), "withdrawal undone"))
            withdrew = None
            continue
        unlink = unlink_of(asked) if slots else None
        if unlink is not None:  # "ignore the bit about 20 and 21": that one order
            unlinks.append((Slot(s, body), unlink))
            continue
        directives = parse_directives(asked)
        just = [u.statement for u, _ in unlinks[-1:]] + [p.statement for p in permits[-1:]]
        echoed = next((t for t in just if t.number == s.number - 1), None)
        if (
            echoed is not None  # (in a sentence of its own, a withdrawal withdraws a rule)
            and not re.search(r"[.!?\n]", text[echoed.end : s.start])
            and len(directives) == 1
            and _bare_cancel(directives[0])
        ):
            # "task 14 doesn't depend on 12 - drop that part", "robot 21 is fine, ignore that"
            corrections.append(
                Correction(s, "cancel", (echoed,), "the withdrawal before, said again")
            )
            continue
        if len(directives) > 1:  # "Remove robot 1, add robot 3": each in turn
            before = (list(slots), list(skipped))
            done_all = [apply_directive(d, s, slots, skipped, env) for d in directives]
            made = [c for c in done_all if c is not None]
            if made:  # one entry for the statement: "narrow+widen"
                joined = Correction(
                    s,
                    "+".join(c.action for c in made),
                    tuple(dict.fromkeys(t for c in made for t in c.targets)),
                    "; ".join(c.detail for c in made),
                )
                corrections.append(joined)
                history.append((*before, joined))
            undo = before if made else None
            if not made:
                skipped.append(Skipped(s, Reason.UNRESOLVED))
            continue
        directive = directives[0] if directives else None
        if directive is not None and directive.kind == "restate" and s.reason in _ASKED:
            directive = None  # "Question: can robot 5 do task 15 instead?": asked, not a fix
        if directive is not None and directive.kind == "restate" and _permits(directive.body):
            permits.append(Slot(s, body, normal=with_ids_written_out(body, env)))
            continue  # "Correction: robot 2 can enter depot 0": a lift, not the rule restated
        if directive is not None and widened is not None and widened[0] == s.number - 1:
            directive = _of_the_widening(directive, widened[1])  # "Robot 5 too. No wait, 6."
        widened = (
            (s.number, directive) if directive is not None and directive.kind == "widen" else None
        )
        if directive is not None and directive.kind == "undo":  # "forget the change"
            if history:
                slots[:], skipped[:], undone = history.pop()
                both = both_kept(s, undone, slots, skipped, env) if directive.every else None
                corrections.append(  # "make that both": the ids replaced come back beside
                    both or Correction(s, "cancel", (undone.statement,), "correction undone")
                )
            else:
                skipped.append(Skipped(s, Reason.UNRESOLVED))
            undo = None
            continue
        aside = skipped[-1].statement if skipped and skipped[-1].reason in _ASIDE else None
        right_after = aside is not None and aside.number == s.number - 1
        if right_after and directive is not None and _bare_cancel(directive):
            assert aside is not None  # "Can robot 6 use depot 1? Scratch that.": the question
            corrections.append(Correction(s, "cancel", (aside,), "withdrawn (no rule)"))
            continue
        last = corrections[-1] if corrections else None
        just_corrected = last is not None and last.statement.number == s.number - 1
        if just_corrected and undo is not None and directive and _bare_cancel(directive):
            assert last is not None  # "Robot 8 too. Scratch that.": the correction goes
            slots[:], skipped[:] = undo
            if history and history[-1][2] is last:
                history.pop()
            corrections.append(Correction(s, "cancel", (last.statement,), "correction undone"))
            undo = None
            continue
        if _said_again(directive, s, corrections):  # "That's the wrong way round. Flip it."
            corrections.append(
                Correction(s, "reverse", corrections[-1].targets, "the same reversal, said again")
            )
            continue
        if directive is None:  # "robot 7 must avoid it too": the place of the rule before
            body = resolve_references(body, [t.text for t in slots], said=said)
        lift = lift_of_cancel(directive) if directive is not None else None
        if lift is not None:  # "cancel the task 18 part for robot 12": that ban alone
            lifts.append(Slot(s, body, normal=lift))
            continue
        if directive is not None:
            before = (list(slots), list(skipped))
            done = apply_directive(directive, s, slots, skipped, env)
            undo = before if done is not None and done.action in _UNDOABLE else None
            if done is not None and done.action in _UNDOABLE:
                history.append((*before, done))
            if done is not None and done.action == "cancel":
                withdrew = (*before, done)
            if done is not None:
                corrections.append(done)
            elif (directive.kind == "restate" or directive.put) and s.reason is None:
                kept = directive.body if directive.kind == "restate" and directive.old else body
                # "scratch that - make it off-limits for ...": the place of the rule withdrawn
                kept = resolve_references(kept, [t.text for t in slots], said=said)
                slots.append(Slot(s, kept, item=own))  # "Correction: ..." with nothing before
            else:
                skipped.append(Skipped(s, Reason.UNRESOLVED))
        elif s.reason is Reason.PERMISSION:  # it may lift a ban stated before it
            permits.append(Slot(s, body, normal=with_ids_written_out(body, env)))
        elif s.reason is Reason.LIFTED:  # "the ban on robot 18 is lifted": of a ban before it
            lifted_bans.append(Slot(s, body, normal=with_ids_written_out(body, env)))
        elif s.reason is not None:
            skipped.append(Skipped(s, s.reason))
        elif (slots and unread_numbers(body, statements[s.number - 2].text)) or (
            _no_rule_for_the_tagger(body)
            and (
                mark or _BULLET.match(s.text) or not _NUMBER.search(body) or _SET_WORD.search(body)
            )
        ):  # "cross 6 and 7 out", "- 3 reefer plugs are out", "Control to all units.": no ids
            skipped.append(Skipped(s, Reason.NO_IDS))
        else:  # "Robot 9, not robot 8, must ...": as "Robot 9 must ..."
            slots.append(Slot(s, bare_chain_as_tasks(without_inline_old(body)), item=own))

    slots = chain_numbered_steps(slots, statements)  # "Steps:" "1. task 6" "2. task 8"
    slots = [replace(slot, text=with_subject_after_lift(slot.text, env)) for slot in slots]
    slots = [replace(slot, normal=with_ids_written_out(slot.text, env)) for slot in slots]
    clauses, owners, errors, confidence = read_slots(
        slots, text, len(statements), env, reader, exact=any(slot.reordered for slot in slots)
    )
    if any(lifted_in_parts(slot.normal, env) & {clause_key(c) for c in clauses} for slot in slots):
        clauses, owners, errors, confidence = read_slots(
            slots, text, len(statements), env, reader, exact=True
        )  # which ban came first decides what the lift withdraws

    out: list[tuple[dict[str, Any], Slot]] = []
    withdrawn: set[int] = set()
    for c, owner in zip(reorder_clauses(clauses, owners), owners, strict=True):
        if c is None:
            withdrawn.add(id(owner))
            continue  # a safety rule has no other way round: withdrawn
        out.append((c, owner))
    gave = {id(o) for _, o in out}
    for slot in kept_slots(slots, errors):
        if id(slot) in gave:  # a part of its own may lift a ban stated before it
            pairs = lifted_in_parts(slot.normal, env)
            n = slot.statement.number
            out = [(c, o) for c, o in out if o.statement.number >= n or clause_key(c) not in pairs]
            continue
        lifted = lift_bans(slot, out, env)
        if id(slot) in withdrawn:
            skipped.append(Skipped(slot.statement, Reason.CANCELLED))
        elif lifted is not None:
            out = [(c, o) for c, o in out if clause_key(c) not in lifted[0]]
            corrections.append(lifted[1])
        else:
            skipped.append(Skipped(slot.statement, no_clause_reason(slot.normal)))
    # "Actually, depot 3 is fine for it": a lift, else a permission (a withdrawal: unresolved)
    asides = [(p, Reason.PERMISSION) for p in permits] + [(p, Reason.UNRESOLVED) for p in lifts]
    asides += [(p, Reason.LIFTED) for p in lifted_bans]
    takes: list[tuple[Slot, Reason, Callable[[list[tuple[dict[str, Any], Slot]]], Any]]] = [
        *((p, why, lambda out, p=p: lift_bans(p, out, env)) for p, why in asides),
        *(
            (u, Reason.UNRESOLVED, lambda out, u=u, k=k: unlink_orders(u, k, out))
            for u, k in unlinks
        ),
    ]  # each takes back clauses stated before it, else is set aside with its reason
    for slot, why, take in takes:
        taken = take(out)
        if taken is not None:
            out = [(c, o) for c, o in out if clause_key(c) not in taken[0]]
            corrections.append(taken[1])
        else:
            skipped.append(Skipped(slot.statement, why))
    left = {id(o) for _, o in out}
    for slot in slots:  # a statement whose every ban was lifted is withdrawn
        if id(slot) in gave and id(slot) not in left:
            skipped.append(Skipped(slot.statement, Reason.CANCELLED))
    seen: set[tuple[Any, ...]] = set()
    final: list[tuple[dict[str, Any], Slot]] = []
    for c, o in out:
        if clause_key(c) not in seen and c.get("predecessor_task_id", -1) != c.get(
            "successor_task_id"
        ):
            seen.add(clause_key(c))
            final.append((c, o))
    final = _later_order_stands(final)
    return Reading(
        clauses=tuple(c for c, _ in final),
        sources=tuple(o.statement for _, o in final),
        statements=statements,
        skipped=tuple(sorted(skipped, key=lambda k: k.statement.number)),
        corrections=tuple(sorted(corrections, key=lambda k: k.statement.number)),
        errors=tuple(errors),
        confidence=confidence,
    )


def _said_again(d: Directive | None, s: Statement, corrections: list[Correction]) -> bool:
    """Whether ``d`` is a bare reversal right after another ("That's the wrong way round. Flip
    it."): the same instruction said again, not a second turn back."""
    if d is None or d.kind != "reverse" or d.new or d.pair is not None or d.put or d.every:
        return False
    if re.match(r"\W*(?:no|nope|wait,?\s+no|actually,?\s+no)\b", d.body):
        return False  # "No, the other way round": the reversal taken back
    last = corrections[-1] if corrections else None
    return last is not None and last.action == "reverse" and last.statement.number == s.number - 1


def _permits(text: str) -> bool:
    """Whether ``text`` is a plain permission ("robot 2 can enter depot 0", "robot 8 can visit
    depot 0 now, just not task 2")."""
    plain = STAYS.sub("", text).strip(" .!") + "."
    return MAY_ENTER.match(plain) is not None or LET_IN.match(plain) is not None


#: The reasons of a statement that asks or supposes: a rule in it is never a correction.
_ASKED = frozenset({Reason.QUESTION, Reason.HYPOTHETICAL})

#: The reasons of a statement set aside that a bare "scratch that" right after it withdraws.
_ASIDE = frozenset(
    {
        Reason.QUESTION,
        Reason.HYPOTHETICAL,
        Reason.PREFERENCE,
        Reason.REPORT,
        Reason.TIME_WINDOW,
        Reason.MANNER,
        Reason.PERMISSION,
    }
)


#: The corrections a bare "scratch that" right after them undoes.
_UNDOABLE = frozenset({"replace", "narrow", "widen", "restate"})


def _how_hard(
    s: Statement,
    body: str,
    slots: list[Slot],
    skipped: list[Skipped],
    corrections: list[Correction],
) -> bool:
    """Apply a statement that says how hard the statement just before it is
    (:mod:`nl2ltl.demotions`): the rule just stated set aside with the reason it gives, or the
    hedged statement just set aside read as a rule without its hedge; whether it was one."""
    why = demoted(body, s.reason)
    if why is not None and slots and slots[-1].statement.number == s.number - 1:
        gone = slots.pop()  # "Robot 3 must avoid depot 1. Only between 9 and 5 though."
        skipped.append(Skipped(gone.statement, why))
        corrections.append(Correction(s, "cancel", (gone.statement,), f"no hard rule: {why}"))
        return True
    if promoted(body) and slots and slots[-1].statement.number == s.number - 1:
        kept = slots[-1].statement  # 'Scratch "for now" - permanently.' of a rule: it stays
        corrections.append(Correction(s, "restate", (kept,), "a hard rule"))
        return True
    hedged = skipped[-1] if skipped else None
    if hedged is None or hedged.statement.number != s.number - 1 or not promoted(body):
        return False
    if hedged.reason not in (Reason.PREFERENCE, Reason.HYPOTHETICAL, Reason.TIME_WINDOW):
        return False
    skipped.pop()  # "Robot 3 should ideally avoid depot 1. Actually make that a hard rule."
    slots.append(Slot(hedged.statement, unhedged(hedged.statement.text)))
    corrections.append(Correction(s, "restate", (hedged.statement,), "a hard rule after all"))
    return True


def _of_the_widening(d: Directive, widening: Directive) -> Directive:
    """A replace right after a widening ("Same goes for robot 5 - no wait, robot 6") with no old
    ids of its own: the ids the widening added are the old ones; any other directive as it is."""
    if d.kind != "replace" or d.old or d.about or d.target is not None or not widening.new:
        return d
    robots = {m.kind == "robot" for m in widening.new}
    if len(robots) != 1 or {m.kind == "robot" for m in d.new if m.kind != BARE_KIND} - robots:
        return d
    return replace(d, old=widening.new, whole=False)


def _bare_cancel(d: Directive) -> bool:
    """Whether a cancel names nothing but "that" ("scratch that", "forget it")."""
    described = d.new or d.item is not None or d.items or d.family or d.place_kinds
    return d.kind == "cancel" and not (described or d.every or d.first or d.part)


def _later_order_stands(
    clauses: list[tuple[dict[str, Any], Slot]],
) -> list[tuple[dict[str, Any], Slot]]:
    """``clauses`` where a later statement orders two tasks the other way round from an earlier
    one (both cannot hold: the later is the correction) with the later order, and its statement
    as its source, in the earlier one's place."""
    out: list[tuple[dict[str, Any], Slot]] = []
    for c, o in clauses:
        pair = (c.get("successor_task_id"), c.get("predecessor_task_id"))
        k = next(
            (
                k
                for k, (e, _) in enumerate(out)
                if c["type"] == "sequential"
                and (e.get("predecessor_task_id"), e.get("successor_task_id")) == pair
            ),
            None,
        )
        if k is None:
            out.append((c, o))
        else:
            out[k] = (c, o)
    return out
