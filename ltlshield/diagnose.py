"""Lark's parse errors as :class:`~ltlshield.errors.FormulaSyntaxError`, named as Spot sees them.

:func:`syntax_error` reads the text where lark stopped: a PSL or SERE construct, Spot's ``S``
operator, a constant glued to an operator letter, an unclosed quote or a comment between ``X``,
``F`` or ``G`` and its ``[`` is reported as such, with what to write instead; inside the bounds of
an ``X[n]``, ``F[n..m]`` or ``G[n..m]`` the message lists the forms they take
(:data:`BOUNDS_HELP`). Lines and columns are those of the text as written.
"""

from __future__ import annotations

from collections.abc import Collection

import lark
from lark import Token

from ltlshield.comments import _STRING_REST, _position, _re
from ltlshield.errors import FormulaSyntaxError

__all__ = ["BOUNDS_HELP", "syntax_error", "token_error"]

_TOKEN_NAMES = {
    "IMPLIES": "'->'",
    "EQUIV": "'<->'",
    "_OR": "'|'",
    "_XOR": "'xor'",
    "_AND": "'&'",
    "_UNTIL": "'U'",
    "_WEAK_UNTIL": "'W'",
    "_RELEASE": "'R'",
    "_STRONG_RELEASE": "'M'",
    "_NOT": "'!'",
    "_NEXT": "'X'",
    "_STRONG_NEXT": "'Ⓧ'",
    "_FINALLY": "'F'",
    "_GLOBALLY": "'G'",
    "XREP": "'X['",
    "FREP": "'F['",
    "GREP": "'G['",
    "BNUM": "a number",
    "BSEP": "'..'",
    "BINF": "'$'",
    "BCLOSE": "']'",
    "BSTRONG": "'!]'",
    "_POST_NEG": "'=0'",
    "_POST_POS": "'=1'",
    "TRUE": "'true'",
    "FALSE": "'false'",
    "NAME": "an atom",
    "STRING": "a quoted atom",
    "ARG": "an argument",
    "WILDCARD": "'*'",
    "LPAR": "'('",
    "RPAR": "')'",
    "COMMA": "','",
    "$END": "end of input",
}
_WINDOW_TERMINALS = frozenset({"BNUM", "BSEP", "BINF", "BCLOSE", "BSTRONG"})
_ARG_TERMINALS = frozenset({"ARG", "WILDCARD", "COMMA"})
_CONSTANTS = frozenset({"TRUE", "FALSE"})
#: The forms of the bounded operators, for a message about a malformed bracket.
BOUNDS_HELP = (
    "write X[n] f, X[n!] f, X[!] f, F[n..m] f or G[n..m] f (the separator may be .. : , or "
    "to; F[n..] f, F[n..$] f and F[n..inf] f have no upper bound; ! before ] makes it strong)"
)

# The patterns below are compiled on first use (_re): most texts have no error.
_ARROW = r"(?:-?->|\u2192|\u27f6|=>|\u21d2|\u27f9)"
#: Spot's PSL and SERE tokens (scantl.ll), each with what it is; matched where lark stopped.
_PSL = [
    (r"\{|\}", "a SERE brace"),
    (r"first_match(?![a-zA-Z0-9_.])", "a SERE operator"),
    (r"##", "an SVA delay"),
    (r"(?:\[\]|[\u25a1\u2b1c\u25fb]|\|)" + _ARROW + r"|[\u21a6\u2907]", "a PSL suffix"),
    (r"(?:<>|[\u25c7\u22c4\u2662])" + _ARROW, "a PSL suffix"),
    (r";", "SERE concatenation"),
    (r":", "SERE fusion"),
    (r"\[(?:\*|\+\]|:\*|:\+\]|=|-?->|\u2192|\u27f6)", "a SERE repetition"),
]
_LONE_S = r"S(?![a-zA-Z0-9_.])"
_CONSTANT_THEN_WORD = (
    r"(?:1|0|[tT][rR][uU][eE]|[fF][aA][lL][sS][eE])[ \t\n\r\f]*([UWRVMS][a-zA-Z0-9_.]*)"
)
_LETTER_BEFORE = r"(?:^|[^a-zA-Z0-9_.])([XFG])([ \t\n\r\f]*)\Z"


def _expected(names: Collection[str] | None) -> tuple[str, ...]:
    if not names:
        return ()
    return tuple(sorted({_TOKEN_NAMES.get(n, repr(n)) for n in names}))


def _describe(token: Token) -> str:
    if token.type == "$END":
        return "unexpected end of input"
    if token.type in ("NAME", "STRING"):
        return f"unexpected atom {str(token)!r}"
    return f"unexpected {str(token)!r}"


def token_error(text: str, token: Token, reason: str) -> FormulaSyntaxError:
    """The error for a token the tree builder refused, at that token."""
    return FormulaSyntaxError(reason, text=text, line=token.line or 1, column=token.column or 1)


def syntax_error(
    text: str, source: str, err: lark.exceptions.UnexpectedInput
) -> FormulaSyntaxError:
    """The error for where lark stopped, named as Spot's syntax sees it (``source`` is ``text``
    with its comments blanked, what lark read)."""
    if isinstance(err, lark.exceptions.UnexpectedCharacters):
        pos: int = err.pos_in_stream or 0
        expected: Collection[str] = err.allowed or ()
        ch = text[pos] if pos < len(text) else ""
        reason = f"unexpected character {ch!r}"
    elif isinstance(err, lark.exceptions.UnexpectedToken) and err.token.type != "$END":
        pos = err.token.start_pos or 0
        expected = err.expected or ()
        reason = _describe(err.token)
    else:  # the end of the input (UnexpectedEOF, or the $END token)
        expected = getattr(err, "expected", None) or ()
        line, column = _position(text, len(text))
        empty = not source.strip(" \t\n\r\f")
        reason = "empty formula" if empty else "unexpected end of input"
        if set(expected) & _WINDOW_TERMINALS:
            reason += f": the bracket is not closed; {BOUNDS_HELP}"
        return FormulaSyntaxError(
            reason, text=text, line=line, column=column, expected=_expected(expected)
        )
    accepted = set(expected)
    line, column = _position(source, pos)
    if accepted & _WINDOW_TERMINALS:
        reason += f" in the bounds of an X, F or G: {BOUNDS_HELP}"
    elif psl := (not accepted & _ARG_TERMINALS) and _psl_at(source, pos):
        reason = f"PSL/SERE is not supported (ltlshield reads LTL only): {psl}"
        expected = ()
    elif _re(_LONE_S).match(source, pos):
        reason = (
            "Spot's strict-until operator 'S' is not supported: it has no meaning in LTL over "
            "finite traces (ltlshield reads U, W, R and M)"
        )
        expected = ()
    elif (accepted & _CONSTANTS) and (glued := _re(_CONSTANT_THEN_WORD).match(source, pos)):
        word = glued.group(1)
        line, column = _position(source, glued.start(1))
        reason = (
            f"unexpected atom {word!r}: after a constant, Spot's lexer reads {word!r} as one "
            f"atom; write {word[0] + ' ' + word[1:]!r} for the operator {word[0]}"
        )
        expected = ()
    elif source.startswith('"', pos) and _re(_STRING_REST).match(source, pos + 1) is None:
        reason = "unclosed quoted atom: this '\"' has no closing '\"'"
        expected = ()
    elif source.startswith("[", pos) and (
        (letter := _re(_LETTER_BEFORE).search(source, 0, pos)) and "\f" in letter.group(2)
    ):
        op = letter.group(1)
        reason = (
            f"unexpected '[': a comment cannot come between {op} and its '[' (Spot reads "
            f"{op} and then a stray '['): write {op}[...] or {op} [...]"
        )
    return FormulaSyntaxError(
        reason, text=text, line=line, column=column, expected=_expected(expected)
    )


def _psl_at(source: str, pos: int) -> str:
    """What the PSL or SERE token at ``source[pos]`` is, quoted; empty if there is none."""
    for pattern, what in _PSL:
        if found := _re(pattern).match(source, pos):
            return f"{found.group()!r} is {what}"
    return ""
