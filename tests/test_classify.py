"""Family, temporal class, satisfiability and validity, and the automaton exports."""

from __future__ import annotations

import json

import pytest

from ltlshield import Verdict, classify, compile
from ltlshield.classify import equivalent


@pytest.mark.parametrize(
    ("text", "family", "klass", "sat", "valid", "states"),
    [
        ("G !visit(r3,n12)", "safety", "safety", True, False, 3),
        ("!done(t2) U done(t1)", "precedence", "guarantee", True, False, 3),
        ("!visit(*,n7) W done(t1)", "precedence", "safety", True, False, 4),
        ("F a", "other", "guarantee", True, False, 2),
        ("a", "other", "safety-guarantee", True, False, 3),
        ("true", "other", "safety-guarantee", True, True, 2),
        ("false", "other", "safety-guarantee", False, False, 1),
        ("a | !a", "other", "safety-guarantee", True, True, 2),
        ("F a & G b", "other", "obligation", True, False, 3),
        ("G F a", "other", "reactivity", True, False, 2),
        ("G (a -> F b)", "other", "reactivity", True, False, 3),
        ("X[!] true", "other", "guarantee", True, False, 3),
        ("X false", "other", "safety", True, False, 3),
    ],
)
def test_classification_table(text, family, klass, sat, valid, states):
    """A table of known formulas and their facts."""
    info = classify(text)
    assert (info.family, info.temporal_class, info.satisfiable, info.valid, info.states) == (
        family,
        klass,
        sat,
        valid,
        states,
    )


def test_verdicts_of_a_precedence_monitor():
    """The four verdicts along a precedence clause's run."""
    dfa = compile("!done(t2) U done(t1)")
    assert dfa.verdict(dfa.initial) is Verdict.CURRENTLY_VIOLATED
    (q,) = dfa.run([{"done(t1)"}])
    assert dfa.verdict(q) is Verdict.PERMANENTLY_SATISFIED
    (q,) = dfa.run([{"done(t2)"}])
    assert dfa.verdict(q) is Verdict.PERMANENTLY_VIOLATED
    dfa = compile("G !a")
    (q,) = dfa.run([set()])
    assert dfa.verdict(q) is Verdict.CURRENTLY_SATISFIED


def test_weak_and_strong_next_differ_only_at_the_end():
    """X a holds on a one-step trace, X[!] a does not; on longer traces both need a next."""
    assert compile("X a").accepts([set()]) and not compile("X[!] a").accepts([set()])
    assert not compile("X a").accepts([set(), set()])
    assert equivalent("X a & X[!] true", "X[!] a")


def test_exports_describe_the_same_automaton():
    """DOT, HOA and JSON list the same states and edges; labels are symbolic."""
    dfa = compile("!visit(*, n7) W done(t1) & F x")
    data = json.loads(dfa.to_json())
    assert data["num_states"] == dfa.num_states == len(data["states"])
    n_edges = sum(len(s["edges"]) for s in data["states"])
    dot = dfa.to_dot()
    assert dot.count(" -> ") - 1 == n_edges  # minus the initial arrow
    assert dot.count("doublecircle") == sum(dfa.accepting)
    hoa = dfa.to_hoa()
    assert f"States: {dfa.num_states}" in hoa and "deterministic complete" in hoa
    assert hoa.count("State: ") == dfa.num_states
    assert 'AP: 3 "done(t1)" "visit(*,n7)" "x"' in hoa


def test_edge_labels_never_enumerate_unmentioned_atoms():
    """A state that tests one atom has two edges, however many atoms the formula has."""
    dfa = compile("G !p0 & F p1 & F p2 & F p3 & F p4 & F p5 & F p6 & F p7")
    assert dfa.num_states == 2**7 + 1  # subsets of p1..p7 seen, and the dead sink
    dead = next(q for q in range(dfa.num_states) if dfa.is_dead(q))
    assert len(dfa.edges(dead)) == 1 and dfa.label(dfa.edges(dead)[0].cubes) == "true"


def _hoa_label(node, letter):
    """Evaluate a label of hoa-utils' AST on a letter (a bitmask over the AP indices)."""
    kind = type(node).__name__
    if kind == "TrueFormula":
        return True
    if kind == "FalseFormula":
        return False
    if kind == "LabelAtom":
        return bool(letter >> node.proposition & 1)
    if kind == "_Not":
        return not _hoa_label(node.argument, letter)
    if kind in ("_And", "_Or"):
        values = [_hoa_label(a, letter) for a in node.operands]
        return all(values) if kind == "_And" else any(values)
    raise AssertionError(f"unexpected HOA label node {kind}")


@pytest.mark.parametrize(
    "text", ["G !visit(r3,n12)", "!visit(*,n7) W done(t1) & F x", "true", "false", "a U (b M c)"]
)
def test_hoa_export_parses_with_an_independent_reader(text):
    """hoa-utils reads our HOA, and the automaton it describes is ours, edge for edge."""
    parsers = pytest.importorskip("hoa.parsers")
    dfa = compile(text)
    hoa = parsers.HOAParser()(dfa.to_hoa())
    assert hoa.header.nb_states == dfa.num_states
    assert [str(p) for p in hoa.header.propositions] == [str(a) for a in dfa.atoms]
    for state, edges in hoa.body.state2edges.items():
        assert (state.acc_sig == frozenset({0})) == dfa.accepting[state.index]
        for letter in range(1 << len(dfa.atoms)):
            targets = [e.state_conj[0] for e in edges if _hoa_label(e.label, letter)]
            assert targets == [dfa.step_letter(state.index, letter)]


def test_compile_budget():
    """compile(max_states=N) raises AutomatonTooLargeError past N; bad budgets are rejected."""
    from ltlshield.errors import AutomatonTooLargeError

    with pytest.raises(AutomatonTooLargeError, match="more than 10 states"):
        compile("F a & F b & F c & F d", max_states=10)
    assert compile("F a & F b & F c & F d", max_states=100).num_states == 16
    with pytest.raises(ValueError, match="positive int"):
        compile("a", max_states=0)
