"""Reading Spot's LTL syntax (not PSL): every spelling of atoms, keywords, Wring, Goal, Spin
and unicode operators, bounded operators, comments and precedence gives the formula Spot
reads.

The expectations follow Spot's lexer (spot/parsetl/scantl.ll) and grammar (parsetl.yy) as
ltlshield reads them.
"""

from __future__ import annotations

import pytest

from ltlshield import parse
from ltlshield.syntax import (
    FALSE,
    TRUE,
    And,
    Atom,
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
from tests.operators import F_, G_

a, b, c, d, p, q = (Atom(n) for n in "abcdpq")


# --------------------------------------------------------------------------------------------
# the table: each input and the formula it must give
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
    ("X1 & F0 & G1", And((Atom("X1"), Atom("F0"), Atom("G1")))),
]


@pytest.mark.parametrize(("text", "expected"), TABLE)
def test_each_spelling_gives_its_formula(text, expected):
    """Spot's spellings, each with the formula Spot reads."""
    assert parse(text) == expected
