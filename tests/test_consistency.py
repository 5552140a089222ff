"""check_spec: consistency of clause sets and minimal conflicts."""

from __future__ import annotations

import itertools

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ltlshield import check_spec, compile, done, visit
from ltlshield.consistency import _check_search
from ltlshield.errors import SpecTooLargeError
from ltlshield.parse import as_formula
from tests.strategies import formulas

ATOMS = ("a", "b", "c")


def _brute_consistent(fs, exclusive, max_len=4):
    """Some word of length <= max_len is accepted by every automaton (plain enumeration)."""
    dfas = [compile(f) for f in fs]
    letters = [frozenset()] + [frozenset({x}) for x in ATOMS]
    if not exclusive:
        letters = [frozenset(c) for n in range(4) for c in itertools.combinations(ATOMS, n)]
    table = [[d.letter(ev) for ev in letters] for d in dfas]

    def extend(states, depth):
        for k in range(len(letters)):
            nxt = [
                d.step_letter(q, table[i][k])
                for i, (d, q) in enumerate(zip(dfas, states, strict=True))
            ]
            if all(d.accepting[q] for d, q in zip(dfas, nxt, strict=True)):
                return True
            if depth + 1 < max_len and extend(nxt, depth + 1):
                return True
        return False

    return extend([d.initial for d in dfas], 0)


def test_precedence_cycle_is_the_minimal_conflict():
    """A<B<C<A conflicts; the conflict is exactly the cycle, not the unrelated clauses."""
    spec = {
        "s1": "G !visit(r1, n3)",
        "ab": "!done(t2) U done(t1)",
        "bc": "!done(t3) U done(t2)",
        "ca": "!done(t1) U done(t3)",
        "de": "!done(t5) U done(t4)",
    }
    result = check_spec(spec)
    assert not result.consistent
    assert result.conflict == ("ab", "bc", "ca")
    assert "cycle" in result.reason
    assert check_spec(spec, exclusive=False).consistent  # all three at once


def test_required_and_forbidden_atom_conflict():
    """A precedence needs done(t1) to happen; a safety clause forbids it."""
    result = check_spec(["G !visit(r0,n0)", "!done(t2) U done(t1)", "G !done(t1)"])
    assert (result.consistent, result.conflict) == (False, (1, 2))


def test_sixty_tier_clauses_are_checked_at_once():
    """The stress tier's 60 clauses are decided by the graph, not a product search."""
    spec = [f"G !{visit(i, i + 6)}" for i in range(30)]
    spec += [f"!{done(i + 1)} U {done(i)}" for i in range(30)]
    assert check_spec(spec).consistent


def test_general_formulas_get_a_witness_and_a_minimal_core():
    """For other formulas a product search finds a witness, or a core that is minimal."""
    ok = check_spec(["F a", "G (a -> X[!] b)", "G !c"])
    assert ok.consistent and ok.witness is not None
    assert all(compile(f).accepts(ok.witness) for f in ["F a", "G (a -> X[!] b)", "G !c"])
    bad = check_spec(["F a", "G !c", "G (a -> X[!] b)", "G !b"])
    assert (bad.consistent, bad.conflict) == (False, (0, 2, 3))


def test_exclusive_steps_make_simultaneity_unsatisfiable():
    """F(a & b) needs two atoms at one step: inconsistent when steps carry one atom."""
    assert not check_spec(["F (a & b)"]).consistent
    assert check_spec(["F (a & b)"], exclusive=False).consistent


def test_budget_is_enforced():
    """A search larger than max_states raises SpecTooLargeError."""
    spec = [f"F p{i}" for i in range(12)]
    with pytest.raises(SpecTooLargeError, match="max_states"):
        check_spec([*spec, "G !q", "F q"], max_states=100)


small_sets = st.lists(formulas(ATOMS, max_leaves=5), min_size=1, max_size=3)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(small_sets, st.booleans())
def test_search_agrees_with_brute_force(fs, exclusive):
    """The product search agrees with enumeration of short words (when a short witness exists)."""
    result = check_spec(fs, exclusive=exclusive)
    if _brute_consistent(fs, exclusive):
        assert result.consistent
    if not result.consistent:
        assert not _brute_consistent(fs, exclusive)
        core = [fs[i] for i in result.conflict]
        assert not check_spec(core, exclusive=exclusive).consistent
        for k in range(len(core)):  # minimal: dropping any member makes it consistent
            rest = core[:k] + core[k + 1 :]
            assert not rest or check_spec(rest, exclusive=exclusive).consistent


@settings(max_examples=60, deadline=None)
@given(
    st.lists(
        st.one_of(
            st.builds(lambda x: f"G !{x}", st.sampled_from(ATOMS)),
            st.builds(
                lambda p: f"!{p[1]} U {p[0]}",
                st.permutations(ATOMS).map(lambda p: p[:2]),
            ),
        ),
        min_size=1,
        max_size=5,
    ),
    st.booleans(),
)
def test_graph_path_agrees_with_product_search(texts, exclusive):
    """Safety+precedence sets: the precedence-graph answer equals the general search's."""
    entries = [(i, as_formula(t)) for i, t in enumerate(texts)]
    assert (
        check_spec(texts, exclusive=exclusive).consistent
        == _check_search(entries, exclusive=exclusive, max_states=10**5).consistent
    )
