"""The shield against brute force: every answer recomputed from per-clause automata."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ltlshield import (
    Atom,
    Shield,
    ShieldError,
    Verdict,
    check_spec,
    classify,
    compile,
    parse,
    visit,
)
from ltlshield.clauses import enforced_precedence
from ltlshield.errors import UnknownClauseError
from tests.strategies import ATOM_NAMES, formulas, traces

ALL_EVENTS = [
    frozenset(Atom(n) for n, on in zip(ATOM_NAMES, bits, strict=True) if on)
    for bits in itertools.product((0, 1), repeat=len(ATOM_NAMES))
]


def _letters(dfa):
    return [
        frozenset(a for i, a in enumerate(dfa.atoms) if m >> i & 1)
        for m in range(1 << len(dfa.atoms))
    ]


def _steps_to_allowed(dfa, q, event, limit=12):
    """Fewest events after which ``event`` is allowed from ``q`` (None: never), by search."""
    frontier, seen = {q}, {q}
    for k in range(limit):
        if any(not dfa.is_dead(s) and not dfa.is_dead(dfa.step(s, event)) for s in frontier):
            return k
        frontier = {
            t
            for s in frontier
            if not dfa.is_dead(s)
            for ev in _letters(dfa)
            for t in [dfa.step(s, ev)]
            if t not in seen
        }
        seen |= frontier
        if not frontier:
            return None
    return None


def _brute_decision(dfas, states, event):
    """(blocked_by, permanent, wake_on, wake_any) from the definitions, by enumeration."""
    blocked = [
        i
        for i, (d, q) in enumerate(zip(dfas, states, strict=True))
        if not d.is_dead(q) and d.is_dead(d.step(q, event))
    ]
    permanent = False
    wake: set[Atom] = set()
    wake_any = False
    for i in blocked:
        d, q = dfas[i], states[i]
        here = _steps_to_allowed(d, q, event)
        if here is None:
            permanent = True
            continue

        def closer(letter, d=d, q=q, here=here):
            there = _steps_to_allowed(d, d.step(q, letter), event)
            return there is not None and there < here

        for letter in _letters(d):
            if closer(letter):
                wake.update(a for a in letter if not closer(letter - {a}))
        wake_any = wake_any or closer(frozenset())
    if permanent:
        wake, wake_any = set(), False
    return blocked, permanent, wake, wake_any


satisfiable_formulas = formulas(max_leaves=6).filter(lambda f: classify(f).satisfiable)
#: clause sets some trace satisfies together (a joint shield refuses the others)
satisfiable_sets = st.lists(satisfiable_formulas, min_size=1, max_size=3).filter(
    lambda cs: check_spec(cs, exclusive=False).consistent
)


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.filter_too_much])
@given(st.lists(satisfiable_formulas, min_size=1, max_size=3), traces(max_size=5))
def test_shield_answers_match_brute_force(clauses, trace):
    """With joint=False, allows/check/mask agree with the per-clause automata at every step
    of a random trace."""
    shield = Shield(clauses, joint=False)
    dfas = [compile(f) for f in clauses]
    states = [d.initial for d in dfas]
    for event in trace:
        mask = shield.mask(ALL_EVENTS)
        for k, e in enumerate(ALL_EVENTS):
            blocked, permanent, wake, wake_any = _brute_decision(dfas, states, e)
            dec = shield.check(e)
            assert dec.allowed == (not blocked) == shield.allows(e) == bool(mask[k])
            assert list(dec.blocked_by) == blocked
            assert dec.permanent == permanent
            assert dec.wake_on == frozenset(wake)
            assert dec.wake_on_any == wake_any
        result = shield.step(event)
        new_states = [d.step(q, event) for d, q in zip(dfas, states, strict=True)]
        newly_dead = [
            i
            for i, (d, q, n) in enumerate(zip(dfas, states, new_states, strict=True))
            if not d.is_dead(q) and d.is_dead(n)
        ]
        assert list(result.violated) == newly_dead
        states = [
            q if d.is_dead(q) else n for d, q, n in zip(dfas, states, new_states, strict=True)
        ]
        assert [shield.verdicts()[i] for i in range(len(clauses))] == [
            d.verdict(q) for d, q in zip(dfas, states, strict=True)
        ]


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.filter_too_much])
@given(satisfiable_sets, traces(), traces())
def test_restore_returns_to_the_snapshot(clauses, before, after):
    """After restore(), every verdict and mask is as it was at snapshot()."""
    shield = Shield(clauses)
    for e in before:
        shield.step(e)
    snap = shield.snapshot()
    expected = (shield.verdicts(), shield.mask(ALL_EVENTS).tolist(), shield.violations)
    for e in after:
        shield.step(e)
    shield.restore(snap)
    assert (shield.verdicts(), shield.mask(ALL_EVENTS).tolist(), shield.violations) == expected


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.filter_too_much])
@given(st.lists(satisfiable_formulas, min_size=2, max_size=4), traces(), satisfiable_formulas)
def test_add_and_remove_leave_other_monitors_alone(clauses, trace, extra):
    """Adding then removing a clause at run time changes no other clause's verdict or mask; per
    clause, the mask with the new clause is the old mask and the new clause's own."""
    for joint in (False, True):
        try:
            shield = Shield(clauses, joint=joint)
        except ShieldError:  # jointly unsatisfiable: refused (checked elsewhere)
            assert joint
            continue
        for e in trace:
            shield.step(e)
        before = (shield.verdicts(), shield.mask(ALL_EVENTS).tolist())
        try:
            cid = shield.add(extra, id="extra")
        except ShieldError:  # cannot hold with the others now: nothing was added
            assert joint and "extra" not in shield
            assert (shield.verdicts(), shield.mask(ALL_EVENTS).tolist()) == before
            continue
        assert shield.verdicts()["extra"] is compile(extra).verdict(compile(extra).initial)
        if not joint:
            alone = Shield([extra]).mask(ALL_EVENTS)
            assert shield.mask(ALL_EVENTS).tolist() == (np.array(before[1]) & alone).tolist()
        shield.remove(cid)
        assert (shield.verdicts(), shield.mask(ALL_EVENTS).tolist()) == before


@settings(max_examples=60, deadline=None)
@given(st.lists(st.sampled_from(["", "a", "b", "a, b", "c"]), max_size=8))
def test_a_text_that_moved_nothing_is_judged_anew_by_a_clause_added_later(before):
    """Texts recorded while no clause watched them are remembered as moving nothing; once a
    clause on their atoms is added, the same text moves it (a violation is reported), and once
    it is removed again, the text moves nothing."""
    shield = Shield({"c-never": "G !c"})
    for text in before:
        if text != "c":
            shield.step(text)
    shield.step("a")
    assert shield.step("a").violated == ()
    shield.add("G !a", id="no-a")
    shield.step("b")  # the new monitor leaves its initial state
    got = shield.step("a")
    assert got.violated == ("no-a",) and got.changed == ("no-a",)
    shield.remove("no-a")
    assert shield.step("a").changed == ()
    assert shield.step("c").violated == ("c-never",)


def test_precedence_blocks_until_its_predecessor_is_done():
    """The scheduler's enforced precedence: moves to B sleep until done(A), then wake."""
    shield = Shield({"t1<t2": enforced_precedence(1, 7), "no r3 at n12": "G !visit(r3, n12)"})
    d = shield.check(visit(4, 7))
    assert (d.allowed, d.blocked_by, d.permanent) == (False, ("t1<t2",), False)
    assert d.wake_on == {parse("done(t1)")} and not d.wake_on_any
    d = shield.check(visit(3, 12))
    assert (d.allowed, d.blocked_by, d.permanent, d.wake_on) == (
        False,
        ("no r3 at n12",),
        True,
        set(),
    )
    # the first step moves every monitor off its initial state (the empty trace is not accepted)
    assert shield.step("done(t1)").changed == ("t1<t2", "no r3 at n12")
    assert shield.step("done(t1)").changed == ()
    assert shield.allows(visit(4, 7))
    assert shield.mask([visit(4, 7), visit(3, 12), visit(3, 11)]).tolist() == [True, False, True]


def test_a_violating_step_is_reported_and_recorded():
    """Stepping a blocked event reports the violation; the clause stops blocking afterwards."""
    shield = Shield(["G !a", "G !b"])
    result = shield.step("a")
    assert result.violated == (0,) and not result.ok
    assert shield.violations == ((0, 0),)
    assert shield.verdicts()[0] is Verdict.PERMANENTLY_VIOLATED
    assert shield.allows("a") and not shield.allows("b")


def test_wildcard_atoms_match_every_robot():
    """visit(*, n5) in a clause is touched by visit(r, n5) for every r, and by nothing else."""
    shield = Shield(["G !visit(*, n5)"])
    assert shield.mask([visit(r, 5) for r in range(4)]).tolist() == [False] * 4
    assert shield.allows(visit(0, 6)) and shield.allows("visit(r0, n5, x)")


def test_event_batches_are_bound_to_their_shield():
    """A batch made by one shield is refused by another."""
    a, b = Shield(["G !x"]), Shield(["G !x"])
    with pytest.raises(ShieldError, match="another shield"):
        b.mask(a.batch(["x"]))


def test_unknown_and_duplicate_ids_and_unsatisfiable_clauses_are_errors():
    """remove() of an unknown id, a duplicate id, and an unsatisfiable clause raise clearly."""
    shield = Shield({"c": "G !x"})
    with pytest.raises(UnknownClauseError, match="no clause with id 'd'"):
        shield.remove("d")
    with pytest.raises(ShieldError, match="already exists"):
        shield.add("F y", id="c")
    with pytest.raises(ShieldError, match="unsatisfiable"):
        shield.add("a & !a")


def test_clauses_of_one_shape_share_one_automaton():
    """Never-visit clauses for many robot-node pairs compile one automaton between them."""
    shield = Shield([f"G !{visit(r, n)}" for r in range(5) for n in range(5)])
    assert len({id(shield.automaton(i)) for i in shield.ids}) == 1
    assert shield.mask([visit(r, 0) for r in range(6)]).tolist() == [False] * 5 + [True]
