"""Differential tests against the peer tool, ltlf2dfa + MONA (see tests/peer.py for how).

Same language on non-empty words, and the same minimal state count, for random and hand-picked
formulas.
"""

from __future__ import annotations

import itertools
import shutil
from typing import Any

import pytest
from hypothesis import example, given, settings

import ltlshield
from ltlshield import parse
from ltlshield.syntax import Formula
from tests.peer import (
    bounded_disagreements,
    first_disagreement,
    letters_of,
    peer_automaton,
    peer_names,
    peer_states_nonempty,
    to_peer,
)
from tests.strategies import formulas

ltlf_parser = pytest.importorskip("ltlf2dfa.parser.ltlf")
ltlf_base = pytest.importorskip("ltlf2dfa.base")

pytestmark = pytest.mark.skipif(shutil.which("mona") is None, reason="MONA is not installed")

MAX_WORD_LENGTH = 4


@pytest.fixture(scope="module")
def peer_parser() -> Any:
    """ltlf2dfa's parser (building it takes tens of milliseconds, so once per module)."""
    return ltlf_parser.LTLfParser()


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
    word = first_disagreement(ours, peer, letters)
    assert word is None, (where, [sorted(map(str, e)) for e in word])
    expected = peer_states_nonempty(peer, [p for _, _, p in letters])
    assert ours.num_states == expected, (where, ours.num_states, expected)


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


@settings(
    max_examples=400,
    deadline=None,
)
@given(f=formulas())
@example(f=parse("(a M b) W !c"))
@example(f=parse("!(X[!] a <-> (b R X c))"))
def test_random_formulas_match_peer(peer_parser: Any, f: Formula) -> None:
    """A random formula has the peer's language on non-empty words and the same minimal size."""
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
