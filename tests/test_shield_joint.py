"""The joint shield against a brute-force oracle (:mod:`tests.joint_oracle`), on random clause
sets and traces: an event is allowed iff some finite continuation satisfies every enforced clause
together; ``blocked_by`` is minimal and ``permanent`` holds in every state the blocking clauses
reach; a shield (or an added clause) is refused exactly when no continuation satisfies the
clauses; a recorded blocked event sets aside the clauses that can no longer be met with those
added before them; snapshots, reset, successor and StepResult.affected keep to the same answers.
Explicit cases are in tests/test_shield_joint_cases.py."""

from __future__ import annotations

import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from ltlshield import Shield, ShieldError
from tests.joint_check import (
    HEALTH,
    TRACE_CODES,
    check_answers,
    clause_sets,
    oracle_for,
    record,
    run_against_oracle,
)
from tests.joint_oracle import Model, TooLarge

_P = 1  # the code of the event {p} over the atoms p, q


@settings(max_examples=100, deadline=None, suppress_health_check=HEALTH)
@given(clause_sets(), TRACE_CODES)
def test_joint_answers_match_the_oracle(clauses, codes):
    """At every step of a random trace (blocked events recorded too) every answer of the joint
    shield agrees with the brute-force oracle; construction is refused exactly when no trace
    satisfies all clauses, and check_spec(exclusive=False) agrees."""
    run_against_oracle(clauses, codes, upto=1)


@settings(max_examples=30, deadline=None, suppress_health_check=HEALTH)
@given(clause_sets(max_clauses=2), TRACE_CODES, clause_sets(max_clauses=1))
def test_add_is_refused_exactly_when_the_oracle_finds_no_continuation(clauses, codes, extra):
    """add() after a trace refuses a clause (monitored from now on) iff no continuation
    satisfies it with the clauses enforced now, and leaves the shield as it was; an accepted
    clause is enforced jointly from then on."""
    try:
        shield = Shield(clauses)
        o = oracle_for([*clauses, *extra])
        model = Model(o)
        for c in codes:
            ev = o.events[c % len(o.events)]
            shield.step(ev)
            model.record(ev)  # the extra clause reads these too; it is put back below
        n = len(clauses)
        model.states = (*model.states[:n], o.dfas[n].initial)
        model.dead.discard(n)
        model.excluded.discard(n)
        model.starts = [0] * n + [len(model.trace)]
        assert shield.state.ignored == frozenset(model.dead | model.excluded)
        fits = o.distance([*model.enforced], model.states) is not None
    except (ShieldError, TooLarge):
        assume(False)
        return
    batch = shield.batch(o.events)
    before = (shield.verdicts(), shield.mask(batch).tolist(), shield.violations)
    try:
        shield.add(extra[0], id=n)
    except ShieldError:
        assert not fits, "refused a clause that can be met with the others"
        assert (shield.verdicts(), shield.mask(batch).tolist(), shield.violations) == before
        return
    assert fits, "added a clause that cannot be met with the others"
    check_answers(shield, model, upto=1, batch=batch)


def _remove_after(clauses, before, which, after, *, skip_if_set_aside: bool = False) -> Model:
    """Record ``before``, remove clause ``which``, record ``after``: every answer agrees with
    the oracle, which decides the clauses left again as after a step (greedy in the order
    added). Returns the oracle's model as it was just before the removal."""
    shield = Shield(clauses)
    o = oracle_for(clauses)
    model = Model(o)
    for c in before:
        record(shield, model, o.events[c % len(o.events)])
    if skip_if_set_aside:
        assume(not model.excluded)
    then = model.copy()
    which %= len(clauses)
    batch = shield.batch(o.events)
    check_answers(shield, model, upto=0, batch=batch)
    shield.remove(which)
    model.remove(which)
    for c in [*after, None]:
        assert shield.verdicts() == model.verdicts()
        assert shield.state.ignored == frozenset(model.dead | model.excluded)
        check_answers(shield, model, upto=1, batch=batch)
        if c is not None:
            record(shield, model, o.events[c % len(o.events)])
    return then


@settings(max_examples=30, deadline=None, suppress_health_check=HEALTH)
@given(clause_sets(min_clauses=2), TRACE_CODES, st.integers(0, 3), TRACE_CODES)
def test_remove_keeps_the_other_answers(clauses, before, which, after):
    """With no clause set aside, remove() leaves the others' answers as the oracle has them
    without the removed clause, then and on the events that follow."""
    try:
        _remove_after(clauses, before, which, after, skip_if_set_aside=True)
    except (ShieldError, TooLarge):
        assume(False)


#: (clauses, events before, clause removed, events after) that set a clause aside, then remove
#: the clause it conflicts with (or another one)
REMOVALS = [
    (["G(p -> G !q)", "F q"], [_P], 0, []),
    (["G(p -> G !q)", "F q"], [_P], 0, [_P, 0, 2]),
    (["G[0..1!] c", "G(!a -> X[!] c)", "F[0..2] !c"], [3, 2], 1, [1, 1, 0, 0]),
    (["G[0..2] v(r1,*)", "G(v(r1,n1) -> X v(r1,n1))", "F !v(r1,n1)"], [3], 1, []),
    (["F b", "G(a -> X false)", "G(a -> X[!] c)"], [1], 0, [0, 2]),
]


@pytest.mark.parametrize(("clauses", "before", "which", "after"), REMOVALS)
def test_remove_readmits_what_it_was_set_aside_for(clauses, before, which, after):
    """After remove(), a clause set aside only because of the removed clause rejoins at once;
    every answer agrees with the oracle then and on the events that follow."""
    assert _remove_after(clauses, before, which, after).excluded


@pytest.mark.slow
@settings(max_examples=1500, deadline=None, suppress_health_check=HEALTH)
@given(clause_sets(max_clauses=4, max_leaves=6), st.lists(st.integers(0, 63), max_size=7))
def test_joint_answers_match_the_oracle_long(clauses, codes):
    """The sweep of test_joint_answers_match_the_oracle, larger, refusals searched deeper."""
    run_against_oracle(clauses, codes, upto=2)


@settings(max_examples=40, deadline=None, suppress_health_check=HEALTH)
@given(clause_sets(), TRACE_CODES, TRACE_CODES)
def test_snapshot_restore_and_reset_round_trip(clauses, before, after):
    """restore() returns the shield to the snapshot, jointly violated clauses included: every
    answer matches the oracle's copy taken then (also for events first asked about after the
    snapshot), and it goes on as the oracle does; reset() is a fresh shield's start."""
    try:
        o = oracle_for(clauses)
        shield = Shield(clauses)
    except (ShieldError, TooLarge):
        assume(False)
        return
    model = Model(o)
    try:
        for c in before:  # no queries: the events asked about below are interned later
            ev = o.events[c % len(o.events)]
            shield.step(ev)
            model.record(ev)
        snap, saved = shield.snapshot(), model.copy()
        batch = shield.batch(o.events)  # interned after the snapshot, masked across restores
        for _ in range(2):  # the second time from the restored shield
            for c in after:
                check_answers(shield, model, upto=0, batch=batch)
                record(shield, model, o.events[c % len(o.events)])
            shield.restore(snap)
            model = saved.copy()
            assert shield.verdicts() == model.verdicts()
            assert list(shield.violations) == model.violations and shield.steps == len(before)
            check_answers(shield, model, upto=0, batch=batch)
        shield.reset()
        model = Model(o)
        assert shield.violations == () and shield.steps == 0
        assert shield.verdicts() == model.verdicts()
        check_answers(shield, model, upto=0, batch=batch)
    except TooLarge:
        assume(False)


@settings(max_examples=40, deadline=None, suppress_health_check=HEALTH)
@given(clause_sets(), TRACE_CODES)
def test_successor_equals_stepping(clauses, codes):
    """successor() of the shield's state is the state stepping reaches, for every event the
    shield allows; dead() of it is the refusal; the shield does not move."""
    try:
        shield = Shield(clauses)
        o = oracle_for(clauses)
    except ShieldError:
        assume(False)
        return
    for c in codes:
        state = shield.state
        snap = shield.snapshot()
        for e in o.events:
            succ = shield.successor(state, e)
            assert shield.state == state
            assert shield.dead(succ) == (not shield.allows(e))
            if shield.allows(e):
                shield.step(e)
                assert shield.state == succ
                shield.restore(snap)
        shield.step(o.events[c % len(o.events)])


@settings(max_examples=40, deadline=None, suppress_health_check=HEALTH)
@given(clause_sets(), TRACE_CODES)
def test_joint_answers_are_stricter_than_per_clause_ones(clauses, codes):
    """Whatever the joint shield allows, the per-clause shield allows, while no clause is set
    aside jointly; a single clause gets the same answers from both."""
    try:
        joint = Shield(clauses)
        o = oracle_for(clauses)
    except ShieldError:
        assume(False)
        return
    alone = Shield(clauses, joint=False)
    same = len(clauses) == 1
    for c in [*codes, None]:
        if joint.state.ignored - {i for i, v in joint.verdicts().items() if v.final}:
            break  # a clause was set aside: the joint shield no longer enforces it
        mj, ma = joint.mask(o.events).tolist(), alone.mask(o.events).tolist()
        assert all(a or not j for j, a in zip(mj, ma, strict=True))
        if same:
            assert mj == ma
        if c is not None:
            joint.step(o.events[c % len(o.events)])
            alone.step(o.events[c % len(o.events)])


def _mentions(shield: Shield, cid, event) -> bool:
    return any(a == x or a.matches(x) for a in shield.formula(cid).atoms() for x in event)


@settings(max_examples=30, deadline=None, suppress_health_check=HEALTH)
@given(clause_sets(min_clauses=2), TRACE_CODES, st.booleans())
def test_affected_names_every_clause_whose_answers_changed(clauses, codes, joint):
    """An event whose answer changes at a step mentions an atom of a clause in
    StepResult.affected, or was or is blocked by one, or affected is every clause: a caller
    that re-asks those events keeps a cache of answers right."""
    try:
        shield = Shield(clauses, joint=joint)
        o = oracle_for(clauses)
    except (ShieldError, TooLarge):
        assume(False)
        return
    for c in codes:
        before = [shield.check(e) for e in o.events]
        res = shield.step(o.events[c % len(o.events)])
        aff = set(res.affected)
        for e, old in zip(o.events, before, strict=True):
            new = shield.check(e)
            if old.allowed == new.allowed or aff == set(shield.ids):
                continue
            assert any(_mentions(shield, i, e) for i in aff) or aff & {
                *old.blocked_by,
                *new.blocked_by,
            }, f"{sorted(map(str, e))} changed, affected {res.affected}"
