"""Parsing: the syntax table, Spot's precedence, and the messages of malformed inputs."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ltlshield import Atom, FormulaSyntaxError, parse
from ltlshield.errors import FormulaTooDeepError
from ltlshield.parse import parse_atom
from ltlshield.printer import to_string
from ltlshield.syntax import (
    FALSE,
    TRUE,
    And,
    Equiv,
    Finally,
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

a, b, c = Atom("a"), Atom("b"), Atom("c")


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("true", TRUE),
        ("1", TRUE),
        ("false", FALSE),
        ("0", FALSE),
        ("a", a),
        ('"a b"', Atom("a b")),
        ('"say \\"hi\\""', Atom('say "hi"')),
        ("_x1", Atom("_x1")),
        ("trueish", Atom("trueish")),
        ("xorx", Atom("xorx")),
        ("aUb", Atom("aUb")),
        ("visit(r3, n12)", Atom("visit", ("r3", "n12"))),
        ("visit(*,n5)", Atom("visit", ("*", "n5"))),
        ("done(t5)", Atom("done", ("t5",))),
        ("!a", Not(a)),
        ("~a", Not(a)),
        ("X a", Next(a)),
        ("X[!] a", StrongNext(a)),
        ("F a", Finally(a)),
        ("<> a", Finally(a)),
        ("G a", Globally(a)),
        ("[] a", Globally(a)),
        ("GFa", Globally(Finally(a))),
        ("a & b", And((a, b))),
        ("a && b", And((a, b))),
        ("a /\\ b", And((a, b))),
        ("a | b", Or((a, b))),
        ("a || b", Or((a, b))),
        ("a \\/ b", Or((a, b))),
        ("a -> b", Implies(a, b)),
        ("a => b", Implies(a, b)),
        ("a <-> b", Equiv(a, b)),
        ("a <=> b", Equiv(a, b)),
        ("a xor b", Xor(a, b)),
        ("a ^ b", Xor(a, b)),
        ("a U b", Until(a, b)),
        ("a W b", WeakUntil(a, b)),
        ("a R b", Release(a, b)),
        ("a V b", Release(a, b)),
        ("a M b", StrongRelease(a, b)),
    ],
)
def test_every_spelling_of_the_syntax(text, expected):
    """Each spelling of the syntax table parses to its node."""
    assert parse(text) == expected


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # binary operators, loosest first: -> <-> | xor & U...
        ("a -> b -> c", Implies(a, Implies(b, c))),
        ("a -> b <-> c", Implies(a, Equiv(b, c))),
        ("a | b -> c", Implies(Or((a, b)), c)),
        ("a & b | c", Or((And((a, b)), c))),
        ("a xor b | c", Or((Xor(a, b), c))),
        ("a & b xor c", Xor(And((a, b)), c)),
        ("a xor b xor c", Xor(Xor(a, b), c)),
        ("a | b | c", Or((a, b, c))),
        ("(a | b) | c", Or((Or((a, b)), c))),
        ("a & b U c", And((a, Until(b, c)))),
        ("a U b U c", Until(a, Until(b, c))),
        ("a U b W c", Until(a, WeakUntil(b, c))),
        # prefix operators bind tighter than every binary one
        ("F a U b", Until(Finally(a), b)),
        ("!a U b", Until(Not(a), b)),
        ("X a & b", And((Next(a), b))),
        ("G !visit(r3,n12)", Globally(Not(Atom("visit", ("r3", "n12"))))),
    ],
)
def test_precedence_and_associativity_follow_spot(text, expected):
    """Operators group as Spot documents."""
    assert parse(text) == expected


@pytest.mark.parametrize(
    ("text", "fragments", "column"),
    [
        ("", ["empty formula"], 1),
        ("   ", ["empty formula"], 4),
        ("a &", ["unexpected end of input", "expected one of"], 4),
        ("a U (b", ["unexpected end of input", "')'"], 7),
        ("(a", ["unexpected end of input", "')'"], 3),
        ("a)", ["unexpected ')'"], 2),
        ("a b", ["unexpected atom 'b'"], 3),
        ("& a", ["unexpected '&'"], 1),
        ("a @ b", ["unexpected character '@'"], 3),
        ("visit(r3,)", ["unexpected ')'"], 10),
        ("visit()", ["unexpected ')'"], 7),
        ('""', ["must not be empty"], 1),
        ('"open', ["unclosed quoted atom"], 1),
        ("a Ab", ["unexpected atom 'Ab'"], 3),
        ("a U", ["unexpected end of input"], 4),
        ("X[!]", ["unexpected end of input"], 5),
    ],
)
def test_malformed_inputs_say_what_and_where(text, fragments, column):
    """A syntax error names the problem, the expected tokens and the column, with a caret."""
    with pytest.raises(FormulaSyntaxError) as info:
        parse(text)
    err = info.value
    for fragment in fragments:
        assert fragment in str(err)
    assert err.column == column
    assert "^" in str(err)


def test_errors_on_later_lines_report_the_line():
    """Multi-line input: the error's line and column point into the right line."""
    with pytest.raises(FormulaSyntaxError) as info:
        parse("a &\n  b &\n  )")
    assert (info.value.line, info.value.column) == (3, 3)


def test_ten_thousand_parentheses_parse_without_recursion():
    """Deep parentheses are fine: they create no nodes."""
    assert parse("(" * 10_000 + "a" + ")" * 10_000) == a


def test_deep_operator_nesting_is_refused_cleanly():
    """Operator nesting beyond the limit is a FormulaTooDeepError, not a RecursionError."""
    with pytest.raises(FormulaTooDeepError, match="nest 10001 levels"):
        parse("!" * 10_000 + "a")


def test_long_flat_input_parses():
    """A long conjunction (about 100 kB) parses to one n-ary node."""
    f = parse(" & ".join(f"p{i}" for i in range(15_000)))
    assert isinstance(f, And) and len(f.args) == 15_000


def test_parse_atom_rejects_formulas():
    """parse_atom accepts exactly one atom."""
    assert parse_atom("visit(r1, n2)") == Atom("visit", ("r1", "n2"))
    with pytest.raises(FormulaSyntaxError, match="expected a single atom"):
        parse_atom("a & b")


@settings(max_examples=300, deadline=None)
@given(st.text(alphabet="ab()!&|-<>XFGUWRM[] *\"',~^01xortuefls", max_size=40))
def test_arbitrary_text_never_raises_anything_else(text):
    """Any text either parses or raises FormulaSyntaxError: no other exception escapes."""
    try:
        f = parse(text)
    except FormulaSyntaxError as err:
        assert err.line >= 1 and err.column >= 1
    else:
        assert parse(to_string(f)) == f


def test_formulas_survive_pickling_into_another_process():
    """A pickled formula is rebuilt in the other process, so its (cached) hash is valid there."""
    import pickle
    import subprocess
    import sys

    data = pickle.dumps([parse("G !visit(r3, n12) & (a U X[!] b)"), Atom("x")])
    code = (
        "import pickle, sys; from ltlshield import parse, Atom; "
        "fs = pickle.loads(sys.stdin.buffer.read()); "
        "assert {fs[0]: 1}[parse('G !visit(r3, n12) & (a U X[!] b)')] == 1; "
        "assert Atom('x') in {fs[1]}"
    )
    proc = subprocess.run(
        [sys.executable, "-c", code], input=data, capture_output=True, check=False
    )
    assert proc.returncode == 0, proc.stderr.decode()
