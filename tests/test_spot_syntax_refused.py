"""What ltlshield refuses of Spot's input: PSL/SERE, the strict-until S, malformed brackets
of bounded operators and what Spot's lexer rejects, each an error that says what, where
(line and column) and what to write instead."""

from __future__ import annotations

import pytest

from ltlshield import FormulaSyntaxError, parse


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
        ("first_match", "'first_match'", 1),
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
