"""The joint shield on explicit cases, each held to the brute-force oracle: clause sets tied by
the end of the trace, refused sets, the jointly violated clause of the issue example and its
readmission (after a step or a removal), and clauses whose own atoms imply each other."""

from __future__ import annotations

import itertools
import re

import pytest

from ltlshield import Shield, ShieldError, Verdict, check_spec, parse
from ltlshield.syntax import Atom
from tests.joint_check import check_answers, oracle_for, run_against_oracle
from tests.joint_oracle import Model


def test_remove_readmits_the_clause_it_conflicted_with():
    """G(p -> G !q) and F q: recording p sets F q aside; removing the first clause leaves F q
    alone, which can be met again, so it is enforced at once (q is owed, G !q cannot be added)."""
    shield = Shield(["G(p -> G !q)", "F q"])
    assert shield.step("p").jointly == (1,)
    shield.remove(0)
    assert shield.verdicts() == {1: Verdict.CURRENTLY_VIOLATED}
    assert shield.state.ignored == frozenset()
    assert (shield.distance(shield.state), shield.satisfied(shield.state)) == (1, False)
    with pytest.raises(ShieldError, match="cannot all hold"):
        shield.add("G !q")


#: clause sets whose answers hinge on the end of the trace
END_OF_TRACE = [
    ["X false", "F a"],
    ["X false", "X[!] a"],
    ["X[!] a", "G(a -> X false)"],
    ["X X false", "F[0..2] a", "G !b"],
    ["F[0..2] a", "G[0..2] !a"],
    ["F[0..2!] a", "G[0..2] !a"],
    ["F[0..2] a", "X[!] X[!] true", "G !a"],
    ["G[0..2!] a", "F(b & X false)", "G(b -> !a)"],
    ["G[0..2] a", "X[!] X[!] X[!] true", "F !a"],
    ["G(a -> X[!] b)", "G(b -> X false)", "F a | X false"],
    ["X[!] X[!] true", "G(a -> X false)", "F a"],
    ["F a", "F b", "G(a -> X false)", "G(b -> X false)"],
    ["X[2] a", "X X X false", "G(a -> !b)", "F[1..2] b"],
    ["G(p -> G !q)", "F q"],
    ["F v(*,n1)", "G !v(r1,n1)", "G(v(*,n1) -> X false)"],
    ["G(v(*,n1) -> X[!] v(r1,n1))", "G(v(r1,n1) -> X false)", "F v(*,n1)"],
    # clauses sharing no atom, tied only by the end of the trace
    ["X[!] a", "G(b -> X false)"],
    ["F[0..2!] a", "G(b -> X false)", "X[!] true"],
    ["a & G(a -> X[!] !a) & G(!a -> X a)", "G(c -> X false)"],  # even lengths, then c ends
    ["a & G(a -> X[!] !a) & G(!a -> X a)", "b & G(b -> X false | X[!] (!b & X[!] (!b & X b)))"],
    ["X[!] X[!] X[!] b", "G(a -> X X false)"],  # an elastic group's distance bounds the end
    # patterns and their instances in different clauses
    ["G !v(r1,n1)", "F v(*,n1)", "G(v(*,n1) -> X false)"],
    ["G !v(r1,n1)", "F(v(*,n1) & v(r1,*))"],
    ["G(v(r1,*) -> G !v(*,n1))", "F v(*,n1)"],
]

#: clause sets, each satisfiable, that no trace satisfies together
REFUSED = [
    ["X[!] a", "X false"],
    ["F[0..2] a", "X[!] X[!] true", "G !a"],
    ["X[!] a", "X false | X[!] X false", "G(a -> X[!] true)"],
    ["a & G(a -> X[!] !a) & G(!a -> X a)", "b & G(b -> X !b) & G(!b -> X[!] b)"],  # even, odd
    ["G !v(*,n1)", "F v(r1,n1)"],
    ["G(v(r1,n1) -> X false)", "v(r1,n1)", "X[!] v(*,n1)", "G !v(zz9,n1)", "G !v(r2,n1)"],
]


def _exhaustive(clauses, length: int, upto: int) -> None:
    o = oracle_for(clauses)
    for n in range(length + 1):
        for trace in itertools.product(range(len(o.events)), repeat=n):
            run_against_oracle(clauses, list(trace), upto=upto)


@pytest.mark.parametrize("clauses", END_OF_TRACE, ids=" ; ".join)
def test_end_of_trace_cases_match_the_oracle(clauses):
    """Clause sets tied by the end of the trace (weak and strong next, bounded F and G, groups
    sharing no atom) or by patterns: every answer agrees with the oracle after each trace of at
    most one event."""
    _exhaustive(clauses, 1, 2)


@pytest.mark.slow
@pytest.mark.parametrize("clauses", END_OF_TRACE, ids=" ; ".join)
def test_end_of_trace_cases_match_the_oracle_long(clauses):
    """test_end_of_trace_cases_match_the_oracle after every trace of at most three events."""
    _exhaustive(clauses, 3, 2)


@pytest.mark.parametrize("clauses", REFUSED, ids=" ; ".join)
def test_refused_sets_are_refused(clauses):
    """Clause sets with no common trace, whose clauses are each satisfiable, are refused at
    construction, naming a minimal conflict; the oracle and check_spec agree that no trace
    satisfies them, and without any one clause of the conflict the rest are accepted."""
    o = oracle_for(clauses)
    assert all(o.distance([i], o.initial) is not None for i in range(len(clauses)))
    assert o.distance(range(len(clauses)), o.initial) is None
    with pytest.raises(ShieldError, match="cannot all hold") as err:
        Shield(clauses)
    assert not check_spec(clauses, exclusive=False).consistent
    named = [int(i) for i in re.search(r"clauses \(([^)]*)\)", str(err.value))[1].split(",") if i]
    assert named and o.distance(named, o.initial) is None
    for i in named:
        Shield([c for j, c in enumerate(clauses) if j in named and j != i])


def test_the_issue_example():
    """G(p -> G !q) with F q: p is blocked by both together, not for good, until q; recorded
    anyway, F q is jointly violated, reported, and ignored afterwards; q, recorded though the
    first clause forbids it alone, kills that clause and satisfies F q, which rejoins."""
    shield = Shield(["G(p -> G !q)", "F q"])
    d = shield.check("p")
    assert (d.allowed, d.blocked_by, d.permanent) == (False, (0, 1), False)
    assert d.wake_on == {parse("q")} and not d.wake_on_any
    assert shield.allows("q") and shield.allows("")
    res = shield.step("p")
    assert res.jointly == (1,) and res.violated == () and not res.ok
    assert shield.verdicts()[1] is Verdict.JOINTLY_VIOLATED
    assert shield.violations == ((0, 1),)
    assert shield.allows("p") and not shield.allows("q")  # q would kill clause 0 alone
    d = shield.check("q")
    assert (d.blocked_by, d.permanent) == ((0,), True)
    res = shield.step("q")
    assert (res.violated, res.jointly) == ((0,), ())
    assert shield.verdicts() == {0: Verdict.PERMANENTLY_VIOLATED, 1: Verdict.PERMANENTLY_SATISFIED}
    assert shield.violations == ((0, 1), (1, 0))


def _event(text: str) -> frozenset[Atom]:
    return frozenset(parse(a) for a in text.split(",") if a.strip())


def test_jointly_violated_clause_rejoins_when_it_can_be_met():
    """After a, G(a -> X false) says the trace ends now, which F b (added after it) cannot
    meet: F b is set aside. Recording b anyway kills the first clause and satisfies F b, which
    rejoins. Added in the other order, the later clause G(a -> X false) is the one set aside."""
    shield = Shield(["G(a -> X false)", "F b"])
    model = Model(oracle_for(shield.formula(i) for i in shield.ids))
    for text, violated, jointly in [("a", (), (1,)), ("b", (0,), ())]:
        check_answers(shield, model, upto=2)
        assert not shield.allows(text)
        res = shield.step(text)
        assert (res.violated, res.jointly) == (violated, jointly)
        model.record(_event(text))
        if text == "a":
            assert shield.verdicts()[1] is Verdict.JOINTLY_VIOLATED
    check_answers(shield, model, upto=2)
    assert shield.verdicts() == {0: Verdict.PERMANENTLY_VIOLATED, 1: Verdict.PERMANENTLY_SATISFIED}
    assert shield.state.ignored == {0}

    shield = Shield(["F b", "G(a -> X false)"])
    res = shield.step("a")
    assert res.jointly == (1,)
    assert shield.verdicts()[1] is Verdict.CURRENTLY_SATISFIED  # the trace a satisfies it
    assert shield.allows("b") and shield.check("b").allowed  # only F b is enforced
    res = shield.step("b")
    assert (res.violated, res.jointly) == ((1,), ())


def test_per_clause_shield_allows_the_joint_dead_end():
    """joint=False answers each clause alone: p is allowed (each of the two clauses can still
    hold), and recording it sets nothing aside."""
    shield = Shield(["G(p -> G !q)", "F q"], joint=False)
    assert not shield.joint
    assert shield.allows("p") and shield.check("p").allowed
    res = shield.step("p")
    assert res.jointly == () and res.ok
    assert Verdict.JOINTLY_VIOLATED not in shield.verdicts().values()
    # the joint refusal of construction is not made either
    Shield(["X[!] a", "X false"], joint=False)


# -- a clause whose own atoms imply each other ------------------------------------------------
# ``v(r1,n1)`` makes ``v(*,n1)`` true, so a letter with the instance and without the pattern is
# no event. Which clauses block alone, permanence, wake-up atoms and joint=False answers must
# leave such letters out, as the joint products do.


def test_a_clause_whose_atoms_imply_each_other_blocks_for_good():
    """After an event without v(r1,n1), G(!v(r1,n1) -> X !v(*,n1)) forbids v(*,n1), hence
    v(r1,n1), at every later step: v(r1,n1) is blocked for good and nothing wakes it."""
    clauses = ["G(!v(r1,n1) -> X !v(*,n1))"]
    shield = Shield(clauses)
    shield.step("")
    model = Model(oracle_for(clauses))
    model.record(frozenset())
    e = frozenset({parse("v(r1,n1)")})
    assert not model.allows(e) and model.oracle.permanent([0], model.states, e)
    d = shield.check(e)
    assert (d.allowed, d.blocked_by, d.permanent, d.wake_on) == (False, (0,), True, frozenset())


def test_a_clause_whose_atoms_imply_each_other_blocks_alone():
    """v(r1,n1) now makes each clause unsatisfiable alone (each then needs v(*,n1) at every
    later step, so the trace can never end), so both are named."""
    clauses = ["G(v(*,n1) -> X[!] v(r1,n1))", "G(v(*,n1) -> X[!] v(*,n1))"]
    model = Model(oracle_for(clauses))
    assert model.alone(frozenset({parse("v(r1,n1)")})) == [0, 1]
    assert Shield(clauses).check("v(r1,n1)").blocked_by == (0, 1)


def test_per_clause_shield_refuses_what_a_clause_alone_cannot_survive():
    """After the empty event, G(!v(r1,n1) -> X[!] !v(*,n1)) needs a step without v(*,n1),
    hence without v(r1,n1), which needs another: no finite trace, so even per clause the
    empty event is blocked ("allowed iff no clause alone is then unsatisfiable")."""
    clauses = ["G(!v(r1,n1) -> X[!] !v(*,n1))"]
    assert not Model(oracle_for(clauses)).allows(frozenset())
    assert Shield(clauses).check("").allowed is False  # the joint shield refuses it
    assert not Shield(clauses, joint=False).allows("")


def test_an_untouched_clause_whose_atoms_imply_each_other_blocks_alone_too():
    """The empty event kills b alone, and leaves G(!v(r1,n1) -> X[!] !v(*,n1)) owing steps
    without v(*,n1) for ever (no finite trace): both block it alone, though it makes no atom of
    the first clause true."""
    clauses = ["G(!v(r1,n1) -> X[!] !v(*,n1))", "b"]
    assert Model(oracle_for(clauses)).alone(frozenset()) == [0, 1]
    shield = Shield(clauses)
    assert shield.check("b").blocked_by == (0,)  # b leaves only the first clause blocking
    assert shield.check("").blocked_by == (0, 1)


def test_ids_are_named_in_the_order_the_clauses_were_added():
    """With the caller's own ids, blocked_by and jointly name clauses in the order they were
    added, not sorted; the clause set aside is the later one of the conflict."""
    shield = Shield({"z": "G(p -> G !q)", "m": "G !r", "a": "F q"})
    assert shield.check("p").blocked_by == ("z", "a")
    assert shield.step("p").jointly == ("a",)
    assert shield.verdicts() == {
        "z": Verdict.CURRENTLY_SATISFIED,
        "m": Verdict.CURRENTLY_SATISFIED,
        "a": Verdict.JOINTLY_VIOLATED,
    }
    shield = Shield({"z": "F q", "a": "G(p -> G !q)"})
    assert shield.check("p").blocked_by == ("z", "a")
    assert shield.step("p").jointly == ("a",)
    assert shield.verdicts()["a"] is Verdict.CURRENTLY_SATISFIED  # the trace p satisfies it
    assert shield.allows("q")  # only F q is enforced
