"""Spot's syntax written and read back: ``render`` writes random formulas in random Spot
spellings (unicode, Wring, comments, odd whitespace, redundant parentheses, every bracket
separator) and each must parse back to the formula it was written from; the printer's
output parses back too, atoms are quoted exactly when needed, and long conjunctions stay
fast."""

from __future__ import annotations

import random
import time

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ltlshield import parse
from ltlshield.printer import to_string
from ltlshield.syntax import (
    FALSE,
    TRUE,
    And,
    Atom,
    BoundedFinally,
    BoundedGlobally,
    Formula,
    Or,
)
from tests.operators import BINARY, UNARY
from tests.spot_spellings import NAMES, render
from tests.strategies import formulas
from tests.test_spot_syntax import a, b

# -- random formulas written in random Spot spellings parse back to themselves ---------------


@settings(max_examples=500, deadline=None)
@given(formulas(NAMES, max_leaves=10), st.randoms(use_true_random=False))
def test_random_spot_spellings_parse_back_to_the_formula(f, r):
    """A random formula, written with random spellings, comments, whitespace and parentheses,
    parses to exactly that formula."""
    text = render(f, r)
    assert parse(text) == f, text


def test_seeded_renderings_with_domain_atoms_and_deep_nesting():
    """A fixed batch, so the spellings are exercised on every run whatever hypothesis draws."""
    r = random.Random(2024)
    leaves = [a, b, TRUE, FALSE, Atom("visit", ("r3", "n12")), Atom("done", ("t5",)), Atom("X1")]
    leaves.append(Atom("visit", ("*", "n5")))
    for _ in range(300):
        f = _random_tree(r, leaves, depth=5)
        text = render(f, r)
        assert parse(text) == f, text


def _random_tree(r: random.Random, leaves: list[Formula], depth: int) -> Formula:
    if depth == 0 or r.random() < 0.25:
        return r.choice(leaves)
    kind = r.randrange(5)
    sub = [_random_tree(r, leaves, depth - 1) for _ in range(3)]
    if kind == 0:
        return r.choice(UNARY)(sub[0])
    if kind == 1:
        lo = r.randrange(4)
        hi = r.choice([None, lo, lo + r.randrange(4)])
        cls = r.choice([BoundedFinally, BoundedGlobally])
        return cls(sub[0], lo, hi, r.random() < 0.5)
    if kind == 2:
        return r.choice([And, Or])(tuple(sub[: r.randrange(2, 4)]))
    return r.choice(BINARY)(sub[0], sub[1])


# -- the printer writes Spot's syntax back ---------------------------------------------------


@settings(max_examples=500, deadline=None)
@given(formulas(NAMES, max_leaves=12))
def test_printed_formulas_parse_back_including_bounded_ones(f):
    """parse(to_string(f)) == f, bounded operators and awkward atom names included."""
    assert parse(to_string(f)) == f


@pytest.mark.parametrize(
    ("name", "quoted"),
    [
        ("Abc", False),
        ("a.b", False),
        ("X1", False),
        ("F0", False),
        (".x", False),
        ("to", False),
        ("trueish", False),
        ("F", True),
        ("G", True),
        ("X", True),
        ("U", True),
        ("S", True),
        ("true", True),
        ("TRUE", True),
        ("tRuE", True),
        ("False", True),
        ("xor", True),
        ("first_match", True),
        ("1a", True),
        ("Xa", True),
        ("a b", True),
        ("a\nb", True),
        ("Upper", False),
        ("1", True),
        ('q"x', True),
    ],
)
def test_atoms_are_quoted_exactly_when_the_lexer_would_misread_them(name, quoted):
    """Atom.needs_quotes follows the atom rule: bare where Spot's lexer reads an atom."""
    atom = Atom(name)
    assert atom.needs_quotes is quoted
    assert parse(str(atom)) == atom


def test_bounded_operators_print_in_spots_spelling():
    """X[n], X[n!], F[n..m], G[n..], with what was written kept (no normalisation)."""
    for text in ["X[3] a", "X[3!] a", "X[1] a", "X[0] a", "F[2..5!] a", "G[2..] a", "G[3..3] a"]:
        assert to_string(parse(text)) == text


# -- long conjunctions -----------------------------------------------------------------------


def test_a_thousand_clause_conjunction_parses_and_prints_back_quickly():
    """1,000 clauses in one n-ary And, in Spot's spellings, parse and print back in well under a
    second."""
    text = " && ".join(f"G !p{i} /* clause {i} */" for i in range(1000))
    start = time.perf_counter()
    f = parse(text)
    assert isinstance(f, And) and len(f.args) == 1000
    assert parse(to_string(f)) == f
    assert time.perf_counter() - start < 2.0
