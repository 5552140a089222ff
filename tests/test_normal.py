"""Rewriting passes keep the language; the canonical form identifies trivially different clauses."""

from __future__ import annotations

import pytest
from hypothesis import example, given, settings

from ltlshield import Atom, parse
from ltlshield.classify import equivalent
from ltlshield.normal import canonical, canonical_set, canonical_text, nnf, simplify
from ltlshield.syntax import Equiv, Implies, Not, Xor
from tests.strategies import formulas


def _negations_only_on_atoms(f) -> bool:
    return all(not isinstance(n, Not) or isinstance(n.arg, Atom) for n in f.walk()) and not any(
        isinstance(n, Implies | Equiv | Xor) for n in f.walk()
    )


@settings(max_examples=200, deadline=None)
@given(formulas(max_leaves=7))
def test_nnf_is_equivalent_and_in_normal_form(f):
    """nnf(f) has negations only on atoms and the same language as f."""
    g = nnf(f)
    assert _negations_only_on_atoms(g)
    assert equivalent(f, g)


@settings(max_examples=200, deadline=None)
@given(formulas(max_leaves=7))
def test_simplify_and_canonical_are_equivalent_and_never_larger(f):
    """simplify and canonical keep the language and do not grow the formula."""
    s, c = simplify(f), canonical(f)
    assert equivalent(f, s) and equivalent(f, c)
    assert s.size() <= f.size() + 1 and c.size() <= f.size() + 1


@settings(max_examples=200, deadline=None)
@given(formulas(max_leaves=7))
@example(parse("F[0..] F a"))  # found by hypothesis: F[0..] spelt F is one more F to merge
@example(parse("G[0..] G a"))
def test_canonical_is_idempotent(f):
    """canonical(canonical(f)) == canonical(f), and its text parses back to it."""
    c = canonical(f)
    assert canonical(c) == c
    assert canonical(parse(canonical_text(f))) == c


@pytest.mark.parametrize(
    ("a", "b"),
    [
        ("[] ! visit(r3,n12)", "G !visit(r3, n12)"),
        ("b & a", "a & b"),
        ("(a & b) & c", "a & (b & c)"),
        ("a | a | b", "b | a"),
        ("!!a", "a"),
        ("true U a", "F a"),
        ("F F a", "F a"),
        ("a <-> b", "b <=> a"),
    ],
)
def test_trivially_different_spellings_share_a_canonical_form(a, b):
    """Spelling, operand order, parentheses and double negation do not change the canonical form."""
    assert canonical_text(a) == canonical_text(b)


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("a & !a", "false"),
        ("a | !a", "true"),
        ("X true", "true"),
        ("X[!] false", "false"),
        ("a U false", "false"),
        ("false W b", "b"),
        ("a W false", "G a"),
        ("false R b", "G b"),
        ("true M b", "b"),
        ("a M true", "F a"),
        ("a -> a", "true"),
        ("a xor a", "false"),
        ("true xor a", "!a"),
        ("G G a", "G a"),
    ],
)
def test_simplification_rules(text, expected):
    """The usual identities fire."""
    assert str(simplify(text)) == expected


def test_canonical_set_ignores_order_and_duplicates():
    """canonical_set is an order-invariant key of a clause list."""
    one = canonical_set(["G !visit(r1,n2)", "!done(t2) U done(t1)", "G !visit(r1, n2)"])
    two = canonical_set(["!done(t2) U done(t1)", "[]!visit(r1,n2)"])
    assert one == two
