"""Spot's syntax written and read back: ``render`` writes random formulas in random Spot
spellings (unicode, Wring, comments, odd whitespace, redundant parentheses, every bracket
separator) and each must parse back to the formula it was written from; the printer's
output parses back too, atoms are quoted exactly when needed, and long conjunctions stay
fast."""

from __future__ import annotations

import random
import re
import time

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ltlshield import parse
from ltlshield.printer import to_string
from ltlshield.syntax import (
    _IDENT,
    FALSE,
    TRUE,
    And,
    Atom,
    Binary,
    BoundedFinally,
    BoundedGlobally,
    Const,
    Equiv,
    Finally,
    Formula,
    Globally,
    Implies,
    Next,
    Not,
    Or,
    Release,
    StrongNext,
    StrongRelease,
    Until,
    WeakUntil,
    Xor,
)
from tests.strategies import formulas
from tests.test_spot_syntax import a, b

# -- random formulas written in random Spot spellings parse back to themselves ---------------

_IMPL, _OR, _XOR, _AND, _TEMPORAL, _UNARY, _ATOM = range(7)
_WORD = re.compile(r"[A-Za-z0-9_.]")

SPELLINGS: dict[type, list[str]] = {
    Not: ["!", "~", "\u00ac"],
    Next: ["X", "()", "\u25cb", "\u25ef"],
    StrongNext: ["X[!]", "X [!]", "X[ !]", "X\n[!]", "\u24cd"],
    Finally: ["F", "<>", "\u25c7", "\u22c4", "\u2662"],
    Globally: ["G", "[]", "\u25a1", "\u2b1c", "\u25fb"],
    And: ["&", "&&", "/\\", "*", "\u2227", "\u2229"],
    Or: ["|", "||", "\\/", "+", "\u2228", "\u222a"],
    Xor: ["xor", "^", "\u2295"],
    Implies: ["->", "-->", "=>", "\u2192", "\u27f6", "\u21d2", "\u27f9"],
    Equiv: ["<->", "<-->", "<=>", "\u2194", "\u21d4"],
    Until: ["U"],
    WeakUntil: ["W"],
    Release: ["R", "V"],
    StrongRelease: ["M"],
}
_LEVEL = {Implies: _IMPL, Equiv: _IMPL, Xor: _XOR, Until: _TEMPORAL, WeakUntil: _TEMPORAL}
_LEVEL |= {Release: _TEMPORAL, StrongRelease: _TEMPORAL}
CONSTANTS = {True: ["true", "TRUE", "True", "tRuE", "1"], False: ["false", "FALSE", "FaLsE", "0"]}
SEPARATORS = ["..", ":", ",", "to", " to "]
UNBOUNDED = ["", "$", "inf", " $ ", " inf"]
BLANKS = [" ", "  ", "\t", "\n", "\r\n", " \r "]
COMMENTS = [
    "/* c */",
    "/* a /* nested */ comment */",
    '/*\n two lines -> ( [*] "\n*/',
    "/* / and * alone, *) (/ */",
]
NAMES = (
    "a",
    "b",
    "Abc",
    "P_0",
    "a.b",
    ".x",
    "X1",
    "F0",
    "G1z",
    "Ua",
    "trueish",
    "xorx",
    "to",
    "F",
    "TRUE",
    "U",
    "a b",
    "a/*b",
    'q"x',
)


def _blank(r: random.Random, needed: bool = False) -> str:
    """Whitespace, comments or nothing (something when ``needed``)."""
    roll = r.random()
    if roll < 0.45 and not needed:
        return ""
    if roll < 0.8:
        return r.choice(BLANKS)
    return r.choice(["", " "]) + r.choice(COMMENTS) + r.choice(["", " ", "\n"])


def _join(r: random.Random, *parts: str) -> str:
    """The parts with random blanks between them; a blank where two words would touch."""
    out = parts[0]
    for part in parts[1:]:
        touching = bool(out) and bool(part) and _WORD.match(out[-1]) and _WORD.match(part[0])
        out += _blank(r, needed=bool(touching)) + part
    return out


def _atom(f: Atom, r: random.Random) -> str:
    if f.args:
        args = [part for arg in f.args for part in (",", arg)][1:]
        return _join(r, f.name, "(", *args, ")")
    if _IDENT.match(f.name) and r.random() < 0.7:
        return f.name
    return '"' + f.name.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _bracket(r: random.Random, lo: int, hi: int | None, strong: bool, letter: str) -> str:
    """The bracket of a bounded operator: the letter, optional plain whitespace (no comment may
    come between the letter and '['), then the bounds with anything between them."""
    gap = r.choice(["", "", " ", "\n", "\t "])
    if letter == "X":
        body = [str(lo)]
    else:
        first, second = (hi, lo) if hi is not None and hi > lo and r.random() < 0.2 else (lo, hi)
        last = r.choice(UNBOUNDED) if second is None else str(second)
        body = [str(first), r.choice(SEPARATORS), last]
    close = "!]" if strong else "]"
    return letter + gap + _join(r, "[", *[x for x in body if x], close)


def _render(f: Formula, r: random.Random) -> tuple[str, int]:
    """(text, binding level) of ``f`` in a random Spot spelling."""
    text, level = _spell(f, r)
    if r.random() < 0.12:  # redundant parentheses
        return _join(r, "(", text, ")"), _ATOM
    return text, level


def _operand(f: Formula, r: random.Random, need: int) -> str:
    text, level = _render(f, r)
    return text if level >= need else _join(r, "(", text, ")")


def _spell(f: Formula, r: random.Random) -> tuple[str, int]:
    if isinstance(f, Const):
        return r.choice(CONSTANTS[f.value]), _ATOM
    if isinstance(f, Atom):
        text = _atom(f, r)
        if r.random() < 0.15:
            text = _join(r, text, "=1")  # Wring: p=1 is p
        return text, _ATOM
    if isinstance(f, Not) and isinstance(f.arg, Atom) and r.random() < 0.4:
        return _join(r, _atom(f.arg, r), r.choice(["=0", "\u0305", "\u0304"])), _ATOM
    if (
        isinstance(f, Next | Finally | Globally)
        and isinstance(f.arg, Globally)
        and r.random() < 0.3
    ):
        # X[] f is X G f, F[] f is F G f, G[] f is G G f
        letter = {Next: "X", Finally: "F", Globally: "G"}[type(f)] + r.choice(["", " "])
        return _join(r, letter + "[]", _operand(f.arg.arg, r, _UNARY)), _UNARY
    if isinstance(f, Not | Next | StrongNext | Finally | Globally):
        return _join(r, r.choice(SPELLINGS[type(f)]), _operand(f.arg, r, _UNARY)), _UNARY
    if isinstance(f, BoundedFinally | BoundedGlobally):
        letter = "G" if isinstance(f, BoundedGlobally) else "F"
        if letter == "F" and f.lo == f.hi and r.random() < 0.6:
            letter = "X"
        opener = _bracket(r, f.lo, f.hi, f.strong, letter)
        return _join(r, opener, _operand(f.arg, r, _UNARY)), _UNARY
    if isinstance(f, And | Or):
        level = _AND if isinstance(f, And) else _OR
        parts = []
        for i, arg in enumerate(f.args):
            if i:
                parts.append(r.choice(SPELLINGS[type(f)]))
            if type(arg) is type(f):  # a nested And in an And keeps its parentheses
                parts.append(_join(r, "(", _render(arg, r)[0], ")"))
            else:
                parts.append(_operand(arg, r, level + 1))
        return _join(r, *parts), level
    if isinstance(f, Binary):
        level = _LEVEL[type(f)]
        if level == _XOR:  # left-associative
            left, right = _operand(f.left, r, level), _operand(f.right, r, level + 1)
        else:  # right-associative
            left, right = _operand(f.left, r, level + 1), _operand(f.right, r, level)
        return _join(r, left, r.choice(SPELLINGS[type(f)]), right), level
    raise TypeError(f)


def render(f: Formula, r: random.Random) -> str:
    return _join(r, "", _render(f, r)[0], "")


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
        return r.choice([Not, Next, StrongNext, Finally, Globally])(sub[0])
    if kind == 1:
        lo = r.randrange(4)
        hi = r.choice([None, lo, lo + r.randrange(4)])
        cls = r.choice([BoundedFinally, BoundedGlobally])
        return cls(sub[0], lo, hi, r.random() < 0.5)
    if kind == 2:
        return r.choice([And, Or])(tuple(sub[: r.randrange(2, 4)]))
    ops = [Implies, Equiv, Xor, Until, WeakUntil, Release, StrongRelease]
    return r.choice(ops)(sub[0], sub[1])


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
