"""Strategies and checks shared by the joint-shield tests: random clause sets (plain atoms, a
pattern with an instance of it, overlapping patterns), and the comparison of a shield's every
answer with :class:`tests.joint_oracle.Model` at one step."""

from __future__ import annotations

from hypothesis import HealthCheck, assume
from hypothesis import strategies as st

from ltlshield import Shield, ShieldError, check_spec, classify, parse
from ltlshield.results import EventBatch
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
    "G({0} -> X X false)",
    "{0} & G({0} -> X[!] !{0}) & G(!{0} -> X {0})",  # even lengths, from {0} on
    "G({0} -> X false | X[!] X[!] {1})",  # lengths fixed modulo 2 after {0}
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
    """A list of ``min_clauses``..``max_clauses`` formulas over 2 or 3 atoms, each satisfiable
    with its atoms read as independent, renamed by one of :data:`VARIANTS` (so a pattern and its
    instance may then make one of them unsatisfiable over events)."""
    names = draw(st.sampled_from((("a", "b"), ("a", "b", "c"))))
    mapping = draw(st.sampled_from(VARIANTS))
    sat = clauses(names, max_leaves).filter(lambda f: classify(f).satisfiable)
    raw = draw(st.lists(sat, min_size=min_clauses, max_size=max_clauses))
    return [_rename(f, mapping) for f in raw]


def oracle_for(clauses) -> Oracle:
    fs = tuple(parse(c) if isinstance(c, str) else c for c in clauses)
    return Oracle(fs, universe(fs))


def check_answers(
    shield: Shield, model: Model, *, upto: int, first: int = 0, batch: EventBatch | None = None
) -> None:
    """Every answer of ``shield`` in its current state against the oracle: allows, check, mask,
    blocked_by (each blocking alone, or a minimal joint set), permanent, wake_on, the planner
    API; witness continuations re-judged by the reference evaluator, refusals searched there up
    to ``upto`` events. ``first`` picks what is asked first (0: mask, 1: allows, 2: check), so
    each can fill the shield's caches for the others; ``batch`` (the oracle's events, interned
    once for the shield's life) is masked too, so answers kept for it must stay right."""
    o = model.oracle
    enforced = model.enforced
    if first == 1:
        early = [shield.allows(e) for e in o.events]
    elif first == 2:
        early = [shield.check(e).allowed for e in o.events]
    mask = shield.mask(o.events).tolist()
    if first:
        assert early == mask
    assert shield.mask(shield.batch(o.events)).tolist() == mask
    if batch is not None:
        assert shield.mask(batch).tolist() == mask == shield.mask(batch).tolist()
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
        if alone:
            assert blocked == alone
            assert dec.permanent == any(o.permanent([i], model.states, e) for i in alone)
            if not dec.permanent:
                wakes = [o.wake([i], model.states, e) for i in alone]
                assert dec.wake_on == {a for w, _ in wakes for a in w}
                assert dec.wake_on_any == any(x for _, x in wakes)
            continue
        assert len(blocked) >= 2 and blocked == sorted(blocked)
        assert set(blocked) <= set(enforced)
        assert not o.allows(blocked, model.states, e), "blocked_by does not block"
        for i in blocked:
            rest = [j for j in blocked if j != i]
            assert o.allows(rest, model.states, e), f"blocked_by {blocked} is not minimal"
        assert dec.permanent == o.permanent(blocked, model.states, e)
        wake, wake_any = (set(), False) if dec.permanent else o.wake(blocked, model.states, e)
        assert (dec.wake_on, dec.wake_on_any) == (wake, wake_any)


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
        o = oracle_for(clauses)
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
    batch = shield.batch(o.events)
    try:
        for code in [*trace_codes, None]:
            if code is None or code < 48:  # else no queries: cached answers must stay right
                check_answers(shield, model, upto=upto, first=(code or 0) // 16, batch=batch)
            if code is not None:
                record(shield, model, o.events[code % len(o.events)])
    except TooLarge:
        assume(False)


TRACE_CODES = st.lists(st.integers(0, 63), max_size=5)
HEALTH = [HealthCheck.filter_too_much, HealthCheck.too_slow]
