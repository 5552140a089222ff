"""The joint shield against a brute-force oracle (:mod:`tests.joint_oracle`): an event is allowed
iff some finite continuation satisfies every enforced clause together; ``blocked_by`` is minimal,
``permanent`` holds in every state the blocking clauses reach, a shield is refused exactly when
its clauses have no common trace, and a recorded blocked event sets aside the clauses that can
no longer be met with those added before them."""

from __future__ import annotations

import itertools
import re

import pytest
from hypothesis import HealthCheck, assume, example, given, settings
from hypothesis import strategies as st

from ltlshield import Shield, ShieldError, Verdict, check_spec, classify, parse
from ltlshield.syntax import Atom, Formula
from tests.joint_oracle import Model, Oracle, TooLarge, no_short_witness, universe
from tests.strategies import formulas

#: atom renamings: plain atoms, a pattern and an instance of it, two overlapping patterns
VARIANTS: tuple[dict[str, Atom], ...] = (
    {},
    {"a": parse("v(*,n1)"), "b": parse("v(r1,n1)")},
    {"a": parse("v(*,n1)"), "b": parse("v(r1,*)"), "c": parse("v(r1,n1)")},
)


def _rename(f: Formula, mapping: dict[str, Atom]) -> Formula:
    if isinstance(f, Atom):
        return mapping.get(f.name, f) if not f.args else f
    return f.with_children(tuple(_rename(c, mapping) for c in f.children()))


#: clause shapes that constrain the future of other clauses: response, absence after a trigger,
#: the end of the trace, bounded windows ({0} and {1} are literals or small formulas)
SHAPES = (
    "G({0} -> G !{1})",
    "G({0} -> X false)",
    "G({0} -> X[!] {1})",
    "G({0} -> X {1})",
    "G({0} -> F {1})",
    "F {0}",
    "G !{0} | F {1}",
    "!{0} U {1}",
    "!{0} W {1}",
    "X[!] {0}",
    "F[0..2] {0}",
    "F[1..2!] {0}",
    "G[0..2] {0}",
    "G[0..1!] {0}",
    "F({0} & X false)",
    "X[!] X[!] true",
    "X X false",
)


def _literal(names: tuple[str, ...]) -> st.SearchStrategy[Formula]:
    atom = st.sampled_from([Atom(n) for n in names])
    return st.one_of(atom, atom.map(lambda a: parse(f"!{a}")))


@st.composite
def clauses(draw, names: tuple[str, ...], max_leaves: int) -> Formula:
    """A random formula, or a constraining shape filled with literals or random formulas."""
    if draw(st.integers(0, 2)) == 0:
        return draw(formulas(names, max_leaves=max_leaves))
    parts = st.one_of(_literal(names), formulas(names, max_leaves=2, constants=False))
    shape = draw(st.sampled_from(SHAPES))
    return parse(shape.format(*(f"({draw(parts)})" for _ in range(2))))


@st.composite
def clause_sets(draw, *, min_clauses: int = 1, max_clauses: int = 3, max_leaves: int = 5):
    """A list of 1..``max_clauses`` individually satisfiable formulas over 2 or 3 atoms, in one
    of :data:`VARIANTS`."""
    names = draw(st.sampled_from((("a", "b"), ("a", "b", "c"))))
    mapping = draw(st.sampled_from(VARIANTS))
    sat = clauses(names, max_leaves).filter(lambda f: classify(f).satisfiable)
    raw = draw(st.lists(sat, min_size=min_clauses, max_size=max_clauses))
    return [_rename(f, mapping) for f in raw]


def _self_implying(f: Formula) -> bool:
    """Some atom of ``f`` implies another (a pattern and an atom or narrower pattern it
    matches)."""
    atoms = f.atoms()
    return any(p.is_pattern and p != a and p.matches(a) for p in atoms for a in atoms)


def _oracle(clauses) -> Oracle:
    fs = tuple(parse(c) if isinstance(c, str) else c for c in clauses)
    return Oracle(fs, universe(fs))


def check_answers(shield: Shield, model: Model, *, upto: int) -> None:
    """Every answer of ``shield`` in its current state against the oracle: allows, check, mask,
    blocked_by (each blocking alone, or a minimal joint set), permanent, the planner API; witness
    continuations re-judged by the reference evaluator, refusals searched there up to ``upto``."""
    o = model.oracle
    enforced = model.enforced
    mask = shield.mask(o.events).tolist()
    assert shield.mask(shield.batch(o.events)).tolist() == mask
    state = shield.state
    dist = model.distance()
    assert shield.distance(state) == dist
    assert shield.dead(state) == (dist is None)
    assert shield.satisfied(state) == (dist == 0)
    for k, e in enumerate(o.events):
        want = model.allows(e)
        dec = shield.check(e)
        got = (shield.allows(e), dec.allowed, mask[k])
        assert got == (want,) * 3, f"event {sorted(map(str, e))}: shield {got}, oracle {want}"
        assert shield.dead(shield.successor(state, e)) == (not want)
        after = o.step(model.states, e)
        if want:
            assert not dec.blocked_by
            w = o.witness(enforced, after)
            assert w is not None and o.satisfies(enforced, [*model.trace, e, *w], model.starts)
            continue
        assert no_short_witness(o, enforced, [*model.trace, e], upto, model.starts)
        alone = model.alone(e)
        blocked = list(dec.blocked_by)
        if alone and any(_self_implying(o.formulas[i]) for i in enforced):
            # per-clause answers read a clause's own atoms as independent (see
            # test_a_clause_whose_atoms_imply_each_other_blocks_alone): only a subset is named
            assert blocked and set(blocked) <= set(alone)
            continue
        if alone:
            assert blocked == alone
            assert dec.permanent == any(o.permanent([i], model.states, e) for i in alone)
            continue
        assert len(blocked) >= 2 and blocked == sorted(blocked)
        assert set(blocked) <= set(enforced)
        assert not o.allows(blocked, model.states, e), "blocked_by does not block"
        for i in blocked:
            rest = [j for j in blocked if j != i]
            assert o.allows(rest, model.states, e), f"blocked_by {blocked} is not minimal"
        assert dec.permanent == o.permanent(blocked, model.states, e)


def record(shield: Shield, model: Model, event) -> None:
    """Step both; the step result, verdicts, violations and state agree."""
    expected_states = shield.successor(shield.state, event).states
    res = shield.step(event)
    violated, newly = model.record(event)
    assert list(res.violated) == violated
    assert list(res.jointly) == newly
    assert shield.state.states == expected_states
    assert shield.state.ignored == frozenset(model.dead | model.excluded)
    assert shield.verdicts() == model.verdicts()
    assert list(shield.violations) == model.violations


def run_against_oracle(clauses, trace_codes, *, upto: int) -> None:
    """A shield on ``clauses`` is refused iff the oracle finds no common trace; otherwise its
    answers match the oracle before and after each event of the trace (blocked ones included)."""
    try:
        o = _oracle(clauses)
        consistent = o.distance(range(len(clauses)), o.initial) is not None
    except TooLarge:
        assume(False)
        return
    try:
        shield = Shield(clauses)
    except ShieldError:
        assert not consistent, "refused a consistent clause set"
        assert not check_spec(clauses, exclusive=False).consistent
        return
    assert consistent, "accepted a clause set no trace satisfies"
    assert check_spec(clauses, exclusive=False).consistent
    model = Model(o)
    try:
        for code in [*trace_codes, None]:
            if code is None or code < 48:  # else no queries: cached answers must stay right
                check_answers(shield, model, upto=upto)
            if code is not None:
                record(shield, model, o.events[code % len(o.events)])
    except TooLarge:
        assume(False)


TRACE_CODES = st.lists(st.integers(0, 63), max_size=5)
_P = 1  # the code of the event {p} over the atoms p, q
_HEALTH = [HealthCheck.filter_too_much, HealthCheck.too_slow]


@settings(max_examples=100, deadline=None, suppress_health_check=_HEALTH)
@given(clause_sets(), TRACE_CODES)
def test_joint_answers_match_the_oracle(clauses, codes):
    """At every step of a random trace (blocked events recorded too) every answer of the joint
    shield agrees with the brute-force oracle; construction is refused exactly when no trace
    satisfies all clauses, and check_spec(exclusive=False) agrees."""
    run_against_oracle(clauses, codes, upto=1)


@settings(max_examples=30, deadline=None, suppress_health_check=_HEALTH)
@given(clause_sets(max_clauses=2), TRACE_CODES, clause_sets(max_clauses=1))
def test_add_is_refused_exactly_when_the_oracle_finds_no_continuation(clauses, codes, extra):
    """add() after a trace refuses a clause (monitored from now on) iff no continuation
    satisfies it with the clauses enforced now, and leaves the shield as it was; an accepted
    clause is enforced jointly from then on."""
    try:
        shield = Shield(clauses)
        o = _oracle([*clauses, *extra])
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
    before = (shield.verdicts(), shield.mask(o.events).tolist(), shield.violations)
    try:
        shield.add(extra[0], id=n)
    except ShieldError:
        assert not fits, "refused a clause that can be met with the others"
        assert (shield.verdicts(), shield.mask(o.events).tolist(), shield.violations) == before
        return
    assert fits, "added a clause that cannot be met with the others"
    check_answers(shield, model, upto=1)


@pytest.mark.xfail(strict=True, reason="remove() does not readmit clauses set aside jointly")
@example(["G(p -> G !q)", "F q"], [_P], 0, [])
@settings(max_examples=30, deadline=None, suppress_health_check=_HEALTH)
@given(clause_sets(min_clauses=2), TRACE_CODES, st.integers(0, 3), TRACE_CODES)
def test_remove_readmits_what_it_was_set_aside_for(clauses, before, which, after):
    """After remove(), the clauses left are decided again as after a step (greedy in the order
    added): one set aside only because of the removed clause rejoins at once. Every answer
    agrees with the oracle before and after removing, and on the events that follow."""
    try:
        shield = Shield(clauses)
        o = _oracle(clauses)
        model = Model(o)
        for c in before:
            record(shield, model, o.events[c % len(o.events)])
        which %= len(clauses)
        shield.remove(which)
        model.remove(which)
        for c in [*after, None]:
            assert shield.verdicts() == model.verdicts()
            assert shield.state.ignored == frozenset(model.dead | model.excluded)
            check_answers(shield, model, upto=1)
            if c is not None:
                record(shield, model, o.events[c % len(o.events)])
    except ShieldError:
        assume(False)
    except TooLarge:
        assume(False)


@pytest.mark.xfail(strict=True, reason="remove() does not readmit clauses set aside jointly")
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


@pytest.mark.slow
@settings(max_examples=1500, deadline=None, suppress_health_check=_HEALTH)
@given(clause_sets(max_clauses=4, max_leaves=6), st.lists(st.integers(0, 63), max_size=7))
def test_joint_answers_match_the_oracle_long(clauses, codes):
    """The sweep of test_joint_answers_match_the_oracle, larger, refusals searched deeper."""
    run_against_oracle(clauses, codes, upto=2)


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
    o = _oracle(clauses)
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
    o = _oracle(clauses)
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
    """G(p -> G !q) with F q: p is blocked by both together, not for good; recorded anyway, F q
    is jointly violated, reported, and ignored afterwards; q brings it back."""
    shield = Shield(["G(p -> G !q)", "F q"])
    d = shield.check("p")
    assert (d.allowed, d.blocked_by, d.permanent) == (False, (0, 1), False)
    assert shield.allows("q") and shield.allows("")
    res = shield.step("p")
    assert res.jointly == (1,) and res.violated == () and not res.ok
    assert shield.verdicts()[1] is Verdict.JOINTLY_VIOLATED
    assert shield.violations == ((0, 1),)
    assert shield.allows("p") and not shield.allows("q")  # q would kill clause 0 alone
    assert shield.check("q").blocked_by == (0,)


def _event(text: str) -> frozenset[Atom]:
    return frozenset(parse(a) for a in text.split(",") if a.strip())


def test_jointly_violated_clause_rejoins_when_it_can_be_met():
    """After a, G(a -> X false) says the trace ends now, which F b (added after it) cannot
    meet: F b is set aside. Recording b anyway kills the first clause and satisfies F b, which
    rejoins. Added in the other order, the later clause G(a -> X false) is the one set aside."""
    shield = Shield(["G(a -> X false)", "F b"])
    model = Model(_oracle(shield.formula(i) for i in shield.ids))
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


@settings(max_examples=40, deadline=None, suppress_health_check=_HEALTH)
@given(clause_sets(), TRACE_CODES, TRACE_CODES)
def test_snapshot_restore_and_reset_round_trip(clauses, before, after):
    """restore() returns the shield to the snapshot, jointly violated clauses included: every
    answer matches the oracle's copy taken then (also for events first asked about after the
    snapshot), and it goes on as the oracle does; reset() is a fresh shield's start."""
    try:
        o = _oracle(clauses)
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
        for _ in range(2):  # the second time from the restored shield
            for c in after:
                check_answers(shield, model, upto=0)
                record(shield, model, o.events[c % len(o.events)])
            shield.restore(snap)
            model = saved.copy()
            assert shield.verdicts() == model.verdicts()
            assert list(shield.violations) == model.violations and shield.steps == len(before)
            check_answers(shield, model, upto=0)
        shield.reset()
        model = Model(o)
        assert shield.violations == () and shield.steps == 0
        assert shield.verdicts() == model.verdicts()
        check_answers(shield, model, upto=0)
    except TooLarge:
        assume(False)


@settings(max_examples=40, deadline=None, suppress_health_check=_HEALTH)
@given(clause_sets(), TRACE_CODES)
def test_successor_equals_stepping(clauses, codes):
    """successor() of the shield's state is the state stepping reaches, for every event the
    shield allows; dead() of it is the refusal; the shield does not move."""
    try:
        shield = Shield(clauses)
        o = _oracle(clauses)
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


@settings(max_examples=40, deadline=None, suppress_health_check=_HEALTH)
@given(clause_sets(), TRACE_CODES)
def test_joint_answers_are_stricter_than_per_clause_ones(clauses, codes):
    """Whatever the joint shield allows, the per-clause shield allows, while no clause is set
    aside jointly; a single clause (its atoms independent) gets the same answers from both."""
    try:
        joint = Shield(clauses)
        o = _oracle(clauses)
    except ShieldError:
        assume(False)
        return
    alone = Shield(clauses, joint=False)
    same = len(clauses) == 1 and not _self_implying(o.formulas[0])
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


@settings(max_examples=30, deadline=None, suppress_health_check=_HEALTH)
@given(clause_sets(min_clauses=2), TRACE_CODES, st.booleans())
def test_affected_names_every_clause_whose_answers_changed(clauses, codes, joint):
    """An event whose answer changes at a step mentions an atom of a clause in
    StepResult.affected, or was or is blocked by one, or affected is every clause: a caller
    that re-asks those events keeps a cache of answers right."""
    try:
        shield = Shield(clauses, joint=joint)
        o = _oracle(clauses)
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


# -- a clause whose own atoms imply each other ------------------------------------------------
# ``v(r1,n1)`` makes ``v(*,n1)`` true. The joint products honour that; the per-clause answers
# (which atoms kill a clause alone, permanence, wake-up atoms, joint=False) read one clause's
# atoms as independent, so they miss what the implication forbids.


@pytest.mark.xfail(strict=True, reason="per-clause permanence ignores v(r1,n1) => v(*,n1)")
def test_a_clause_whose_atoms_imply_each_other_blocks_for_good():
    """After an event without v(r1,n1), G(!v(r1,n1) -> X !v(*,n1)) forbids v(*,n1), hence
    v(r1,n1), at every later step: v(r1,n1) is blocked for good and nothing wakes it."""
    clauses = ["G(!v(r1,n1) -> X !v(*,n1))"]
    shield = Shield(clauses)
    shield.step("")
    model = Model(_oracle(clauses))
    model.record(frozenset())
    e = frozenset({parse("v(r1,n1)")})
    assert not model.allows(e) and model.oracle.permanent([0], model.states, e)
    d = shield.check(e)
    assert (d.allowed, d.blocked_by, d.permanent, d.wake_on) == (False, (0,), True, frozenset())


@pytest.mark.xfail(strict=True, reason="blocking alone is decided on the clause's automaton only")
def test_a_clause_whose_atoms_imply_each_other_blocks_alone():
    """v(r1,n1) now makes each clause unsatisfiable alone (each then needs v(*,n1) at every
    later step, so the trace can never end), so both are named."""
    clauses = ["G(v(*,n1) -> X[!] v(r1,n1))", "G(v(*,n1) -> X[!] v(*,n1))"]
    model = Model(_oracle(clauses))
    assert model.alone(frozenset({parse("v(r1,n1)")})) == [0, 1]
    assert Shield(clauses).check("v(r1,n1)").blocked_by == (0, 1)


@pytest.mark.xfail(strict=True, reason="joint=False reads a clause's atoms as independent")
def test_per_clause_shield_refuses_what_a_clause_alone_cannot_survive():
    """After the empty event, G(!v(r1,n1) -> X[!] !v(*,n1)) needs a step without v(*,n1),
    hence without v(r1,n1), which needs another: no finite trace, so even per clause the
    empty event is blocked ("allowed iff no clause alone is then unsatisfiable")."""
    clauses = ["G(!v(r1,n1) -> X[!] !v(*,n1))"]
    assert not Model(_oracle(clauses)).allows(frozenset())
    assert Shield(clauses).check("").allowed is False  # the joint shield refuses it
    assert not Shield(clauses, joint=False).allows("")
