"""The compiler's reductions: finite-trace rewrites, syntactic implication, and the bounds.

The rewrites and the implication test are checked against the reference evaluator of
``tests/test_differential.py`` (the textbook semantics, sharing no code with the compiler). The
hard families are checked by the number of states the construction may explore (``max_states``
bounds the states explored before minimisation), which does not depend on the machine's speed.
"""

from __future__ import annotations

import itertools
from unittest import mock

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import ltlshield
from ltlshield import compiler, parse
from ltlshield.cli import main
from ltlshield.errors import AutomatonTooLargeError, CompileTimeoutError
from ltlshield.finite import at_end, finite_rewrite
from ltlshield.implication import Implication
from ltlshield.normal import nnf
from ltlshield.syntax import (
    And,
    Atom,
    BoundedFinally,
    BoundedGlobally,
    Finally,
    Formula,
    Globally,
    Or,
    StrongRelease,
    Until,
)
from tests.reference import holds, truths
from tests.strategies import formulas, traces


def _every_position(f: Formula, g: Formula, trace: list[frozenset[Atom]]) -> bool:
    return all(holds(f, trace, i) == holds(g, trace, i) for i in range(len(trace)))


@settings(max_examples=200, deadline=None)
@given(formulas(max_leaves=6), st.sets(st.sampled_from([Atom("a"), Atom("b"), Atom("c")])))
def test_at_end_is_the_formula_on_a_one_step_trace(f: Formula, event: set[Atom]) -> None:
    g = nnf(f)
    assert holds(at_end(g), [frozenset(event)]) == holds(g, [frozenset(event)])


@st.composite
def _with_recurrences(draw: st.DrawFn) -> Formula:
    """Random formulas with G F / F G parts, where the finite-trace rewrites apply."""
    parts = draw(st.lists(formulas(max_leaves=4), min_size=1, max_size=3))
    wrapped = [
        draw(st.sampled_from([lambda x: Globally(Finally(x)), lambda x: Finally(Globally(x))]))(p)
        for p in parts
    ]
    rest = draw(formulas(max_leaves=4))
    op = draw(st.sampled_from([And, Or]))
    return op((*wrapped, rest))


@settings(max_examples=200, deadline=None)
@given(_with_recurrences(), traces(max_size=5))
def test_finite_rewrite_keeps_the_meaning(f: Formula, trace: list[frozenset[Atom]]) -> None:
    g = nnf(f)
    assert _every_position(g, finite_rewrite(g), trace)


@settings(max_examples=300, deadline=None)
@given(
    formulas(max_leaves=5),
    formulas(max_leaves=5),
    st.lists(traces(max_size=4), min_size=6, max_size=6),
)
def test_implication_is_sound(f: Formula, g: Formula, words: list[list[frozenset[Atom]]]) -> None:
    """When the test says f implies g, g holds wherever f does."""
    f, g = nnf(f), nnf(g)
    implies = Implication()
    pairs = [(f, g), (f, Or((f, g))), (Finally(f), Finally(Or((f, g))))]
    # what the compiler asks: an eventuality against the eventualities inside it
    inner = [h for h in f.walk() if isinstance(h, Finally | Until | StrongRelease) and h != f]
    pairs += [p for h in inner for p in ((f, h), (h, f))]
    for pair in pairs:
        if implies(*pair):
            for word in words:
                here, there = truths(pair[0], word, {}), truths(pair[1], word, {})
                assert all(there[i] for i in range(len(word)) if here[i]), (pair, word)


def test_implication_knows_the_chain_of_eventualities() -> None:
    implies = Implication()
    outer, inner = nnf(parse("F(p1 & F(p2 & F p3))")), nnf(parse("F(p2 & F p3)"))
    assert implies(outer, inner)
    assert not implies(inner, outer)


def _gh_r(n: int) -> str:
    return " & ".join(f"(G F p{i} | F G p{i + 1})" for i in range(1, n + 1))


def _ccj_alpha(n: int) -> str:
    def chain(c: str) -> str:
        text = f"{c}{n}"
        for i in range(n - 1, 0, -1):
            text = f"{c}{i} & F({text})"
        return f"F({text})"

    return f"{chain('p')} & {chain('q')}"


@pytest.mark.parametrize(
    ("text", "states", "explored"),
    [
        (_gh_r(10), 2, 10),  # one condition on the last step, not the 2^10 combinations
        (_ccj_alpha(8), 81, 200),  # (n + 1)^2 states: two chains, not their subsets
        ("(G F p1 & G F p2 & G F p3) -> (G F q1 & G F q2 & G F q3)", 2, 10),
        ("G(a -> F b) & (c U d) & (F G p10 -> G F p11)", 0, 40),
    ],
)
def test_hard_families_explore_few_states(text: str, states: int, explored: int) -> None:
    dfa = ltlshield.compile(text, max_states=explored)
    if states:
        assert dfa.num_states == states


def test_a_thousand_clauses_compile() -> None:
    text = " & ".join(f"G !p{i}" for i in range(1000))
    dfa = ltlshield.compile(text, max_states=10)
    assert dfa.num_states == 3
    assert len(dfa.atoms) == 1000


def test_a_thousand_clauses_on_the_command_line(capsys: pytest.CaptureFixture[str]) -> None:
    text = " & ".join(f"G !p{i}" for i in range(1000))
    assert main(["check", text, "--json"]) == 0
    assert '"states": 3' in capsys.readouterr().out


def test_the_state_bound_names_itself() -> None:
    with pytest.raises(AutomatonTooLargeError, match=r"more than 20 states.*--max-states"):
        ltlshield.compile(" & ".join(f"F p{i}" for i in range(8)), max_states=20)


def test_the_time_bound_names_itself() -> None:
    text = " & ".join(f"F p{i}" for i in range(14))  # 2^14 states: far more than 1 ms of work
    with pytest.raises(CompileTimeoutError, match=r"longer than 0\.001 s.*--timeout"):
        ltlshield.compile(text, timeout=0.001)


def test_the_time_bound_on_the_command_line(capsys: pytest.CaptureFixture[str]) -> None:
    text = " & ".join(f"F p{i}" for i in range(14))
    assert main(["check", text, "--timeout", "0.001"]) == 2
    assert "took longer than 0.001 s" in capsys.readouterr().err


@pytest.mark.parametrize("bad", [0, -1, float("nan"), True, "5"])
def test_a_bad_time_bound_is_refused(bad: object) -> None:
    with pytest.raises(ValueError, match="timeout must be a positive number"):
        ltlshield.compile("a", timeout=bad)  # type: ignore[arg-type]


@settings(max_examples=100, deadline=None)
@given(formulas(max_leaves=7), st.lists(traces(max_size=5), min_size=1, max_size=4))
def test_the_iterative_bdd_operations_agree_with_the_reference(
    f: Formula, words: list[list[frozenset[Atom]]]
) -> None:
    """Formulas past RECURSION_ATOMS atoms take the iterative apply: forced here on small ones."""
    with mock.patch.object(compiler, "RECURSION_ATOMS", 0):
        dfa = ltlshield.compile(f)
    for word in words:
        assert dfa.accepts(word) == holds(f, word)


@settings(max_examples=150, deadline=None)
@given(formulas(max_leaves=8), st.lists(traces(max_size=5), min_size=1, max_size=4))
def test_products_agree_with_the_reference(f: Formula, words: list[list[frozenset[Atom]]]) -> None:
    """Large conjunctions and disjunctions are built as products: forced here on small ones."""
    with mock.patch.object(compiler, "DIRECT_STATES", 1):
        dfa = ltlshield.compile(f)
    for word in words:
        assert dfa.accepts(word) == holds(f, word)
    assert dfa.num_states == ltlshield.compile(f).num_states  # minimal either way


def test_a_large_conjunction_is_built_as_a_product() -> None:
    gh_q = " & ".join(f"(F p{i} | G p{i + 1})" for i in range(1, 9))
    with mock.patch.object(compiler, "product", wraps=compiler.product) as spy:
        assert ltlshield.compile(gh_q).num_states == 1394
    assert spy.call_count == 7


def test_implication_between_windows_is_sound() -> None:
    """Every pair of windows over one atom (lo 0..3, span 0..3 or open, weak or strong), on
    every trace of up to 6 steps."""
    a = Atom("a")
    windows = [
        cls(a, lo, None if span < 0 else lo + span, strong)
        for cls in (BoundedFinally, BoundedGlobally)
        for lo in range(4)
        for span in range(-1, 4)
        for strong in (False, True)
    ]
    words = [
        [frozenset({a}) if bit else frozenset() for bit in bits]
        for n in range(1, 7)
        for bits in itertools.product((0, 1), repeat=n)
    ]
    truth = {w: [truths(w, word, {}) for word in words] for w in windows}
    implies = Implication()
    for f, g in itertools.product(windows, windows):
        if implies(f, g):
            for here, there in zip(truth[f], truth[g], strict=True):
                assert all(t for h, t in zip(here, there, strict=True) if h), (f, g)


def test_a_deadline_per_request_keeps_only_the_tightest() -> None:
    # one pending window per request would be 2^n states; the tightest one is all that counts
    assert ltlshield.compile("G(req -> F[0..30!] ack)", max_states=40).num_states == 33


def test_the_state_bound_is_held_by_the_construction_that_finishes() -> None:
    """Without pruning this explores 66 states; with it, 10: a bound of 20 holds, since the
    first attempt gives way instead of failing."""
    assert ltlshield.compile("G(req -> F[0..6!] ack)", max_states=20).num_states == 9
