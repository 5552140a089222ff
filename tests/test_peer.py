"""Differential tests against the peer tool, ltlf2dfa + MONA (see tests/peer.py for how).

Same language on non-empty words, and the same minimal state count, for random and hand-picked
formulas, every node type of the syntax included (Spot's bounded operators are given to the peer
as the chains of nexts they abbreviate). Each comparison is made twice, letter by letter and over
cubes (the benchmarks' way for many atoms), so the two checks also check each other.
"""

from __future__ import annotations

import inspect
import itertools
import shutil
from typing import Any

import pytest
from hypothesis import Phase, example, given, settings

import ltlshield
from ltlshield import parse, syntax
from ltlshield.syntax import (
    FALSE,
    And,
    Atom,
    BoundedFinally,
    BoundedGlobally,
    Finally,
    Formula,
    Globally,
    Implies,
    Not,
    Or,
    StrongNext,
    Until,
    WeakUntil,
)
from tests.operators import F_, G_
from tests.peer import peer_automaton, peer_names, to_peer
from tests.peer_compare import (
    bounded_disagreements,
    compare,
    first_disagreement,
    first_disagreement_cubes,
    letters_of,
    peer_states_nonempty,
    peer_states_nonempty_cubes,
)
from tests.strategies import formulas

pytest.importorskip("ltlf2dfa.parser.ltlf")  # peer_parser, from conftest.py
ltlf_base = pytest.importorskip("ltlf2dfa.base")

pytestmark = pytest.mark.skipif(shutil.which("mona") is None, reason="MONA is not installed")

MAX_WORD_LENGTH = 4


def peer_dfa(parser: Any, text: str) -> Any:
    """The peer's automaton for ``text`` (peer syntax)."""
    return peer_automaton(parser, ltlf_base, text)


def check_against_peer(parser: Any, f: Formula) -> None:
    """Same language on non-empty words (bounded words, then exactly) and the same size."""
    ours = ltlshield.compile(f)
    names = peer_names(ours.atoms)
    text = to_peer(f, names)
    peer = peer_dfa(parser, text)
    assert set(peer.variables) == set(names.values()), (text, peer.variables)
    letters = letters_of(ours.atoms, names)
    where = f"ltlshield {f} | peer {text} | atoms {names}"
    bad = bounded_disagreements(ours, peer, letters, MAX_WORD_LENGTH)
    assert not bad, (where, f"{len(bad)} words differ, e.g.", bad[:5])
    expected, word = compare(ours, peer, names, cubes=False)
    assert word is None, (where, [sorted(map(str, e)) for e in word])
    assert ours.num_states == expected, (where, ours.num_states, expected)
    cube_states, cube_word = compare(ours, peer, names, cubes=True)
    assert cube_word is None, where
    assert cube_states == expected, where


a, b, c = Atom("a"), Atom("b"), Atom("c")


#: Spot's bounded operators, built as nodes (so the table does not depend on the grammar).
BOUNDED = [
    F_(3, 3, a),  # X[3] a
    F_(2, 2, a, True),  # X[2!] a
    F_(1, 3, a),
    F_(1, 3, a, True),
    F_(0, 0, a),
    F_(0, 2, a),
    F_(2, None, a),
    F_(2, None, a, True),
    G_(0, 2, a),
    G_(0, 2, a, True),
    G_(1, None, a),
    G_(1, None, a, True),  # G[1..!] a
    G_(3, 3, a),
    G_(2, 4, a, True),
    F_(2, 2, FALSE),  # the trace is shorter than 3 steps
    F_(2, 2, FALSE, True),
    Globally(Implies(a, F_(0, 2, b, True))),  # G(a -> F[0..2!] b)
    Globally(Implies(a, F_(0, 2, b))),
    Globally(Implies(a, F_(1, 3, b, True))),
    Not(F_(1, 2, a)),
    Not(G_(1, 2, a, True)),
    Until(F_(1, 3, a), b),
    WeakUntil(G_(0, 2, a), b),
    G_(1, 3, Implies(a, StrongNext(b))),
    F_(1, 2, G_(0, 1, a, True)),
    G_(0, 2, F_(0, 1, a), True),
    Or((F_(2, 4, And((a, b))), G_(1, 2, Not(c)))),
    And((F_(2, 5, a), G_(0, 2, b), Finally(c))),
]


# ---------------------------------------------------------------------------------------------
# Tests


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("X a", "WX(p0)"),
        ("X[!] a", "X(p0)"),
        ("a W b", "((p0 U p1) | G(p0))"),
        ("a M b", "(p1 U (p0 & p1))"),
        ("a xor b", "((p0 & !(p1)) | (!(p0) & p1))"),
        ("a & b U c", "(p0 & (p1 U p2))"),
        ("a -> b -> c", "(p0 -> (p1 -> p2))"),
    ],
)
def test_translation_text(text: str, expected: str) -> None:
    """The translation maps next operators as documented and parenthesises every operator."""
    f = parse(text)
    assert to_peer(f, peer_names(sorted(f.atoms(), key=str))) == expected


@pytest.mark.parametrize(
    ("f", "expected"),
    [
        (F_(3, 3, a), "WX(WX(WX(p0)))"),
        (F_(2, 2, a, True), "X(X(p0))"),
        (F_(1, 3, a), "WX((p0 | WX((p0 | WX(p0)))))"),
        (F_(1, 3, a, True), "X((p0 | X((p0 | X(p0)))))"),
        (G_(0, 2, a, True), "(p0 & X((p0 & X(p0))))"),
        (G_(1, None, a, True), "X(G(p0))"),
        (F_(2, None, a), "WX(WX(F(p0)))"),
    ],
    ids=str,
)
def test_translation_of_bounded_operators(f: Formula, expected: str) -> None:
    """A bounded operator reaches the peer as its chain of nexts: weak ``WX``, strong ``X``."""
    assert to_peer(f, {a: "p0"}) == expected


@pytest.mark.parametrize(
    "text",
    [
        "true",
        "false",
        "X[!] true",
        "a",
        "G a",
        "a R b",
        "a W b",
        "a M b",
        "G (a -> X b)",
        "G (a -> X[!] b)",
        "G b | F b",
        "G X a",
        "X false",
        "!X[!] true",
        "F (a & X false)",
        "a xor X[!] b",
        "(a U b) W (c M !a)",
        "F a & F b & F c",
    ],
)
def test_hand_picked_formulas_match_peer(peer_parser: Any, text: str) -> None:
    """Hand-picked formulas (including ones where the peer accepts the empty trace) match."""
    check_against_peer(peer_parser, parse(text))


@pytest.mark.parametrize("f", BOUNDED, ids=str)
def test_bounded_operators_match_peer(peer_parser: Any, f: Formula) -> None:
    """Spot's bounded operators, weak and strong, open and closed, alone and nested, match."""
    check_against_peer(peer_parser, f)


@pytest.mark.parametrize(
    "text",
    [
        "X[3] a",
        "X[2!] a",
        "F[1..3] a",
        "F[1..3!] a",
        "G[0..2] a",
        "G[1..!] a",
        "F[2..] a",
        "G[2..4!] a",
        "G(a -> F[0..2!] b)",
        "!X[2] false",
        "a U F[1..2!] b",
        "G[0..3] (a -> X[!] b) & F[1..2] c",
    ],
)
def test_bounded_operators_from_text_match_peer(peer_parser: Any, text: str) -> None:
    """The same written in Spot's syntax, as the grammar reads it."""
    check_against_peer(peer_parser, parse(text))


def _node_classes() -> list[type[Formula]]:
    """Every concrete node class of ``ltlshield.syntax`` (the ones no other class extends)."""
    classes = [
        cls
        for _, cls in inspect.getmembers(syntax, inspect.isclass)
        if issubclass(cls, Formula) and cls.__module__ == syntax.__name__
    ]
    return [cls for cls in classes if not any(o is not cls and issubclass(o, cls) for o in classes)]


def test_random_formulas_reach_every_node_type() -> None:
    """The formulas the agreement test below draws contain every node type of the syntax, and
    every form of the bounded operators (weak or strong, closed or open range).

    A fixed stream of draws, without shrinking, so the check is quick and always the same.
    """
    seen: set[tuple[object, ...]] = set()

    @settings(max_examples=400, derandomize=True, database=None, phases=[Phase.generate])
    @given(f=formulas())
    def draw(f: Formula) -> None:
        for n in f.walk():
            seen.add((type(n),))
            if isinstance(n, BoundedFinally | BoundedGlobally):
                seen.add((type(n), n.hi is None, n.strong))

    draw()
    wanted = {(cls,) for cls in _node_classes()} | {
        (cls, open_range, strong)
        for cls in (BoundedFinally, BoundedGlobally)
        for open_range in (False, True)
        for strong in (False, True)
    }
    assert not wanted - seen, sorted(map(str, wanted - seen))


def test_cube_comparison_finds_a_difference(peer_parser: Any) -> None:
    """The cube comparison reports a shortest word where the languages differ, as the letter one
    does, and the peer's size from cubes is the one from letters."""
    ours = ltlshield.compile("F a & G b")
    names = peer_names(ours.atoms)
    peer = peer_dfa(peer_parser, f"(F({names[a]}) & F({names[b]}))")
    letters = letters_of(ours.atoms, names)
    word = first_disagreement(ours, peer, letters)
    assert word is not None
    got = first_disagreement_cubes(ours, peer, names)
    assert got is not None and len(got) == len(word)
    assert ours.accepts(got) != (peer_run(peer, names, got) in peer.accepting)
    expected = peer_states_nonempty(peer, [p for _, _, p in letters])
    assert peer_states_nonempty_cubes(ours, peer, names) == expected


def test_cube_comparison_on_many_atoms(peer_parser: Any) -> None:
    """Sixty atoms (2^60 letters, beyond the letter-by-letter check): ``G !p1 & ... & G !p60``
    and ``G !p1 & ... & F p60`` against the peer."""
    atoms = [Atom(f"p{i}") for i in range(1, 61)]
    safety = And(tuple(Globally(Not(p)) for p in atoms))
    ours = ltlshield.compile(safety)
    names = peer_names(ours.atoms)
    peer = peer_dfa(peer_parser, to_peer(safety, names))
    assert first_disagreement_cubes(ours, peer, names) is None
    assert ours.num_states == peer_states_nonempty_cubes(ours, peer, names) == 3
    other = And((*safety.args[:-1], Finally(atoms[-1])))
    peer = peer_dfa(peer_parser, to_peer(other, names))
    word = first_disagreement_cubes(ours, peer, names)
    assert word is not None and len(word) == 1
    assert ours.accepts(word) != (peer_run(peer, names, word) in peer.accepting)


def peer_run(peer: Any, names: dict[Atom, str], word: list[frozenset[Atom]]) -> int:
    """The peer's state after ``word``."""
    q = peer.initial
    for event in word:
        q = peer.step(q, frozenset(names[x] for x in event))
    return q


@settings(
    max_examples=400,
    deadline=None,
)
@given(f=formulas())
@example(f=parse("(a M b) W !c"))
@example(f=parse("!(X[!] a <-> (b R X c))"))
@example(f=G_(1, None, Implies(a, F_(0, 2, b, True))))
@example(f=Not(F_(1, 3, G_(2, None, a, True))))
def test_random_formulas_match_peer(peer_parser: Any, f: Formula) -> None:
    """A random formula has the peer's language on non-empty words and the same minimal size."""
    check_against_peer(peer_parser, f)


@pytest.mark.slow
@settings(max_examples=3000, deadline=None)
@given(f=formulas(max_leaves=14))
def test_random_larger_formulas_match_peer(peer_parser: Any, f: Formula) -> None:
    """The same for more and larger random formulas (half a minute; run with -m slow)."""
    check_against_peer(peer_parser, f)


def test_peer_reader_on_known_automata(peer_parser: Any) -> None:
    """The MONA reader gives the documented automata for a few formulas (empty trace included)."""
    g = peer_dfa(peer_parser, "G(p0)")
    assert g.initial in g.accepting  # the peer accepts the empty trace for G
    assert peer_states_nonempty(g, [frozenset(), frozenset({"p0"})]) == 3
    fa = peer_dfa(peer_parser, "F(p0)")
    assert fa.initial not in fa.accepting
    ff = peer_dfa(peer_parser, "false")
    assert ff.accepting == frozenset() and peer_states_nonempty(ff, [frozenset()]) == 1
    words = [w for k in range(1, 4) for w in itertools.product([frozenset(), {"p0"}], repeat=k)]
    wx = peer_dfa(peer_parser, "WX(p0)")
    for w in words:
        q = wx.initial
        for letter in w:
            q = wx.step(q, frozenset(letter))
        assert (q in wx.accepting) == (len(w) == 1 or "p0" in w[1])
