"""The whole of Spot's LTL syntax (not PSL): every spelling, read with Spot's meaning.

The expectations follow Spot's lexer (spot/parsetl/scantl.ll) and grammar (parsetl.yy) as
ltlshield reads them; ``render`` writes random formulas in random Spot spellings (unicode, Wring,
comments, odd whitespace, redundant parentheses, every bracket separator) and each must parse
back to the formula it was written from.
"""

from __future__ import annotations

import random
import re
import time

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ltlshield import FormulaSyntaxError, parse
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

a, b, c, d, p, q = (Atom(n) for n in "abcdpq")


def F_(lo: int, hi: int | None, f: Formula, strong: bool = False) -> Formula:
    return BoundedFinally(f, lo, hi, strong)


def G_(lo: int, hi: int | None, f: Formula, strong: bool = False) -> Formula:
    return BoundedGlobally(f, lo, hi, strong)


# --------------------------------------------------------------------------------------------
# (1) the table: each input and the formula it must give
# --------------------------------------------------------------------------------------------

TABLE: list[tuple[str, Formula]] = [
    # atoms: Spot's rule, [a-zA-EH-WYZ_.][a-zA-Z0-9_.]* or [FGX][0-9][a-zA-Z0-9_.]*
    ("A", Atom("A")),
    ("Abc & d", And((Atom("Abc"), d))),
    ("P_0", Atom("P_0")),
    ("Exp", Atom("Exp")),
    ("a.b", Atom("a.b")),
    (".b", Atom(".b")),
    ("_", Atom("_")),
    ("X1", Atom("X1")),
    ("F0", Atom("F0")),
    ("G1", Atom("G1")),
    ("X1a & F0.b", And((Atom("X1a"), Atom("F0.b")))),
    ("GFa", Globally(Finally(a))),
    ("XFGa", Next(Finally(Globally(a)))),
    ("Xa", Next(a)),
    ("X 1", Next(TRUE)),
    ("F 0", Finally(FALSE)),
    ("G(1)", Globally(TRUE)),
    ("to & inf", And((Atom("to"), Atom("inf")))),
    # keywords win only as whole words
    ("TRUE", TRUE),
    ("tRuE", TRUE),
    ("True", TRUE),
    ("FALSE", FALSE),
    ("FaLsE", FALSE),
    ("false", FALSE),
    ("trueish", Atom("trueish")),
    ("TRUEX", Atom("TRUEX")),
    ("falsely", Atom("falsely")),
    ("xorx", Atom("xorx")),
    ("a xor b", Xor(a, b)),
    ("Ua", Atom("Ua")),
    ("Wb U Mc", Until(Atom("Wb"), Atom("Mc"))),
    ("Sa", Atom("Sa")),
    ("first_matchx", Atom("first_matchx")),
    ("aUb", Atom("aUb")),
    # after an operand, Spot's lexer reads "Ub" as U b (no atom starts with U there)
    ("a Ub", Until(a, b)),
    ("(a)Ub", Until(a, b)),
    ("p=0Uq=1", Until(Not(p), q)),
    ("a Mb", StrongRelease(a, b)),
    ("a Vb", Release(a, b)),
    # Wring
    ("p=1", p),
    ("p=0", Not(p)),
    ("p =0", Not(p)),
    ("!p=0", Not(Not(p))),
    ('"a b"=0', Not(Atom("a b"))),
    ("visit(r3, n12)=0", Not(Atom("visit", ("r3", "n12")))),
    ("p\u0305", Not(p)),
    ("p\u0304 & q", And((Not(p), q))),
    ("a * b", And((a, b))),
    ("a + b", Or((a, b))),
    ("a * b & c * d", And((a, b, c, d))),
    ("a + b * c", Or((a, And((b, c))))),
    ("p=0 * q=1 + r", Or((And((Not(p), q)), Atom("r")))),
    # Goal, Spin, unicode
    ("a --> b", Implies(a, b)),
    ("a <--> b", Equiv(a, b)),
    ("a => b", Implies(a, b)),
    ("a <=> b", Equiv(a, b)),
    ("() a", Next(a)),
    ("()a", Next(a)),
    ("(()a)", Next(a)),
    ("\u25a1 a", Globally(a)),
    ("\u2b1c a", Globally(a)),
    ("\u25fb a", Globally(a)),
    ("\u25c7 a", Finally(a)),
    ("\u22c4 a", Finally(a)),
    ("\u2662 a", Finally(a)),
    ("a \u2192 b", Implies(a, b)),
    ("a \u27f6 b", Implies(a, b)),
    ("a \u21d2 b", Implies(a, b)),
    ("a \u27f9 b", Implies(a, b)),
    ("a \u2194 b", Equiv(a, b)),
    ("a \u21d4 b", Equiv(a, b)),
    ("\u25cb a", Next(a)),
    ("\u25ef a", Next(a)),
    ("\u24cd a", StrongNext(a)),
    ("\u00aca", Not(a)),
    ("a \u2228 b \u222a c", Or((a, b, c))),
    ("a \u2227 b \u2229 c", And((a, b, c))),
    ("a \u2295 b", Xor(a, b)),
    ("\u25a1\u25c7a", Globally(Finally(a))),
    # Spot's bounded operators, built as written
    ("X[3] a", F_(3, 3, a)),
    ("X[3!] a", F_(3, 3, a, True)),
    ("X[1] a", F_(1, 1, a)),
    ("X[0] a", F_(0, 0, a)),
    ("X[!] a", StrongNext(a)),
    ("X [ !] a", StrongNext(a)),
    ("X[] a", Next(Globally(a))),
    ("X [] a", Next(Globally(a))),
    ("F[] a", Finally(Globally(a))),
    ("G[] a", Globally(Globally(a))),
    ("F[2..5] a", F_(2, 5, a)),
    ("F[2:5] a", F_(2, 5, a)),
    ("F[2,5] a", F_(2, 5, a)),
    ("F[2 to 5] a", F_(2, 5, a)),
    ("F[2to5] a", F_(2, 5, a)),
    ("F[2..] a", F_(2, None, a)),
    ("F[2..$] a", F_(2, None, a)),
    ("F[2:inf] a", F_(2, None, a)),
    ("F[2..5!] a", F_(2, 5, a, True)),
    ("F[2..5 !] a", F_(2, 5, a, True)),
    ("F[2..!] a", F_(2, None, a, True)),
    ("F[2..$!] a", F_(2, None, a, True)),
    ("F[0..0] a", F_(0, 0, a)),
    ("F[3..3] a", F_(3, 3, a)),
    ("G[1..4] a", G_(1, 4, a)),
    ("G[2..!] a", G_(2, None, a, True)),
    ("G[3..3] a", G_(3, 3, a)),
    ("G[0..] a", G_(0, None, a)),
    ("X [3] a", F_(3, 3, a)),
    ("X\n[3] a", F_(3, 3, a)),
    ("F[ 2 .. 5 ] a", F_(2, 5, a)),
    ("F[/* from */ 2 .. /* to */ 5] a", F_(2, 5, a)),
    ("F[5..2] a", F_(2, 5, a)),
    ("G[7:1!] a", G_(1, 7, a, True)),
    ("X[300] a", F_(300, 300, a)),
    ("F[2..5] a U b", Until(F_(2, 5, a), b)),
    ("X[2] X[3!] a", F_(2, 2, F_(3, 3, a, True))),
    ("G[0..3] !a | F[1..2] b", Or((G_(0, 3, Not(a)), F_(1, 2, b)))),
    # comments, anywhere whitespace may go
    ("/* c */ a", a),
    ("a /* a /* b */ c */ & b", And((a, b))),
    ("a/* c */&/* c */b", And((a, b))),
    ("a & /* multi\nline */ b", And((a, b))),
    ("a /* ** / * // */ | b", Or((a, b))),
    ('"a /* b */"', Atom("a /* b */")),
    ("a \\/ b", Or((a, b))),
    ("a /\\/* c */ b", And((a, b))),
    ("X/* c */[] a", Next(Globally(a))),
    # ltlshield's own extensions
    ('"any text"', Atom("any text")),
    ('"say \\"hi\\""', Atom('say "hi"')),
    ('"F"', Atom("F")),
    ('"true"', Atom("true")),
    ("visit(r3, n12)", Atom("visit", ("r3", "n12"))),
    ("done(t5)", Atom("done", ("t5",))),
    ("visit(*, n5)", Atom("visit", ("*", "n5"))),
    ("P.q(x)", Atom("P.q", ("x",))),
    # precedence, as parsetl.yy
    ("a -> b -> c", Implies(a, Implies(b, c))),
    ("a -> b <-> c", Implies(a, Equiv(b, c))),
    ("a <-> b -> c", Equiv(a, Implies(b, c))),
    ("a | b -> c", Implies(Or((a, b)), c)),
    ("a xor b | c", Or((Xor(a, b), c))),
    ("a & b xor c", Xor(And((a, b)), c)),
    ("a xor b xor c", Xor(Xor(a, b), c)),
    ("a & b U c", And((a, Until(b, c)))),
    ("a * b U c", And((a, Until(b, c)))),
    ("a U b R c", Until(a, Release(b, c))),
    ("a M b W c", StrongRelease(a, WeakUntil(b, c))),
    ("F a U b", Until(Finally(a), b)),
    ("X a U b", Until(Next(a), b)),
    ("!a U b", Until(Not(a), b)),
    ("G[1..2] a U b", Until(G_(1, 2, a), b)),
]


@pytest.mark.parametrize(("text", "expected"), TABLE)
def test_each_spelling_gives_its_formula(text, expected):
    """Spot's spellings, each with the formula Spot reads."""
    assert parse(text) == expected


def test_the_misreadings_are_fixed():
    """X1, F0, G1 are atoms (not X true, F false, G true); any case of true is the constant;
    first_match is PSL, not an atom."""
    assert parse("X1 & F0 & G1") == And((Atom("X1"), Atom("F0"), Atom("G1")))
    assert parse("tRuE") == TRUE and parse("FaLsE") == FALSE
    with pytest.raises(FormulaSyntaxError, match="PSL/SERE is not supported"):
        parse("first_match")


# --------------------------------------------------------------------------------------------
# refused: PSL/SERE, S, malformed brackets, and what Spot's lexer rejects
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "construct", "column"),
    [
        ("{a;b}", "'{'", 1),
        ("{a}[]-> b", "'{'", 1),
        ("a & {b}", "'{'", 5),
        ("a[*]", "'[*'", 2),
        ("a[*2..3]", "'[*'", 2),
        ("a[+]", "'[+]'", 2),
        ("a[=2]", "'[='", 2),
        ("a[->]", "'[->'", 2),
        ("a[:*]", "'[:*'", 2),
        ("a <>-> b", "'<>->'", 3),
        ("a []-> b", "'[]->'", 3),
        ("a |-> b", "'|->'", 3),
        ("a |--> b", "'|-->'", 3),
        ("a <>=> b", "'<>=>'", 3),
        ("a []=> b", "'[]=>'", 3),
        ("a |=> b", "'|=>'", 3),
        ("a \u25a1\u2192 b", "'\u25a1\u2192'", 3),
        ("a \u21a6 b", "'\u21a6'", 3),
        ("a ##1 b", "'##'", 3),
        ("##[+] a", "'##'", 1),
        ("a ; b", "';'", 3),
        ("a : b", "':'", 3),
        ("first_match(a ; b)", "'first_match'", 1),
        ("G (a -> first_match(b))", "'first_match'", 9),
        ("X []-> a", "'[]->'", 3),
    ],
)
def test_psl_and_sere_are_refused_at_the_construct(text, construct, column):
    """PSL/SERE gives an error that says so and points at the construct."""
    with pytest.raises(FormulaSyntaxError) as info:
        parse(text)
    err = info.value
    assert "PSL/SERE is not supported (ltlshield reads LTL only)" in err.reason
    assert construct in err.reason
    assert err.column == column


@pytest.mark.parametrize("text", ["a S b", "S", "(a) S b", "G (a S b)"])
def test_spots_strict_until_is_refused_not_read_as_an_atom(text):
    """S is Spot's strict-until token (op::S, absent from LTLf): refused with a clear error."""
    with pytest.raises(FormulaSyntaxError, match="strict-until operator 'S' is not supported"):
        parse(text)


@pytest.mark.parametrize(
    ("text", "fragment", "column"),
    [
        ("F[3] a", "F[n:m] expects two parameters: write F[3..3] f", 1),
        ("F[3!] a", "F[n:m!] expects two parameters: write F[3..3!] f", 1),
        ("G[3] a", "G[n:m] expects two parameters: write G[3..3] f", 1),
        ("F[..5] a", "needs its first bound: write F[0..5] f", 1),
        ("G[:] a", "needs its first bound: write G[0..] f", 1),
        ("X[2..3] a", "X[n] takes one number, not a range: for some step of 2..3 write F[2..3]", 1),
        ("X[ ] a", "X[n] needs a number: write X[3] f", 1),
        ("F[!] a", "F[n:m!] expects two parameters", 1),
        ("a & F [3] b", "F[n:m] expects two parameters", 5),
        ("F[2 $] a", "unexpected '$' in the bounds of F", 5),
        ("F[2..5..6] a", "unexpected '..' in the bounds of F", 7),
        ("F[2..5! ] a", "in the bounds of an X, F or G", 7),
        ("F[2..5", "the bracket is not closed", 7),
        ("F[a] b", "in the bounds of an X, F or G", 3),
    ],
)
def test_malformed_brackets_say_what_to_write(text, fragment, column):
    """A malformed bracket is an error that names the right form (Spot: "F[n:m] expects two
    parameters")."""
    with pytest.raises(FormulaSyntaxError) as info:
        parse(text)
    assert fragment in info.value.reason
    assert info.value.column == column


@pytest.mark.parametrize(
    ("text", "fragment", "column"),
    [
        ("U", "unexpected 'U'", 1),
        ("W & a", "unexpected 'W'", 1),
        ("a U", "unexpected end of input", 4),
        ("true Ub", "after a constant, Spot's lexer reads 'Ub' as one atom", 6),
        ("1 Wa", "write 'W a'", 3),
        ("a xorb", "unexpected atom 'xorb'", 3),
        ("Falsey", "unexpected atom 'y'", 6),
        ("a=0=0", "unexpected '=0'", 4),
        ("(a)=0", "unexpected '=0'", 4),
        ("true=1", "unexpected '=1'", 5),
        ("/* open", "unclosed comment", 1),
        ("a & /* a /* b */", "unclosed comment", 5),
        ("a /**/ b", "'/**/' opens a comment and does not close it", 3),
        ("/* a /**/ b */ c", "'/**/' opens a comment", 1),
        ('"open', "unclosed quoted atom", 1),
        ("X/* c */[3] a", "a comment cannot come between X and its '['", 9),
        ("a\f& b", "unexpected character '\\x0c'", 2),
        ("a\u00a0& b", "unexpected character '\\xa0'", 2),
        ("/* only a comment */", "empty formula", 21),
        ("a \\/* b */ c", "unexpected '*'", 5),
    ],
)
def test_what_spots_lexer_rejects_is_an_error(text, fragment, column):
    """Lone operator letters, a word glued after a constant, stray suffixes, unclosed comments
    and strings, whitespace Spot does not know: each an error with a reason and a column."""
    with pytest.raises(FormulaSyntaxError) as info:
        parse(text)
    assert fragment in info.value.reason
    assert info.value.column == column


def test_errors_after_a_multiline_comment_keep_their_line_and_column():
    """Comments are blanked character for character, so positions are those of the text."""
    with pytest.raises(FormulaSyntaxError) as info:
        parse("a & /* one\ntwo */ b &\n  )")
    assert (info.value.line, info.value.column) == (3, 3)


# --------------------------------------------------------------------------------------------
# (2) random formulas written in random Spot spellings parse back to themselves
# --------------------------------------------------------------------------------------------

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


# --------------------------------------------------------------------------------------------
# (3) the printer writes Spot's syntax back
# --------------------------------------------------------------------------------------------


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


# --------------------------------------------------------------------------------------------
# (5) long conjunctions
# --------------------------------------------------------------------------------------------


def test_a_thousand_clause_conjunction_parses_and_prints_back_quickly():
    """1,000 clauses in one n-ary And, in Spot's spellings, parse and print back in well under a
    second."""
    text = " && ".join(f"G !p{i} /* clause {i} */" for i in range(1000))
    start = time.perf_counter()
    f = parse(text)
    assert isinstance(f, And) and len(f.args) == 1000
    assert parse(to_string(f)) == f
    assert time.perf_counter() - start < 2.0
