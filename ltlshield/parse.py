"""Text to formulas, with the grammar of ``grammar/ltl.lark``.

The parser is made once, on first use. Lark's analysis of the grammar takes a few tenths of a
second, more than the rest of ``ltlshield check``, so its result ships beside the grammar as
``ltl.lalr`` (a wheel carries both in ``ltlshield/_grammar/``). The table records the SHA-256 of
the grammar text and the lark version it was made with; when either differs, the parser is
built from the grammar instead, as before. ``python grammar/build_parser.py`` remakes the
table, and a test fails while it is stale. Parsing is LALR(1) with the tree built during the
parse, so neither long inputs nor deeply nested parentheses recurse.
"""

from __future__ import annotations

import functools
import hashlib
import io
import json
from importlib import resources
from importlib.resources.abc import Traversable
from pathlib import Path
from typing import Any

import lark
from lark import Lark, Token, Transformer

from ltlshield.errors import FormulaSyntaxError, FormulaTooDeepError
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

__all__ = ["MAX_DEPTH", "as_formula", "grammar_text", "parse", "parse_atom", "parser_table"]

#: Deepest operator nesting accepted. Deeper formulas are rejected with a clear error rather than
#: risking Python's recursion limit in the passes that walk them.
MAX_DEPTH = 200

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
    "_STRONG_NEXT": "'X[!]'",
    "_NEXT": "'X'",
    "_FINALLY": "'F'",
    "_GLOBALLY": "'G'",
    "TRUE": "'true'",
    "ONE": "'1'",
    "ZERO": "'0'",
    "_CARET": "'^'",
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


def _grammar_file(name: str) -> Traversable | None:
    """``name`` from the installed package's ``_grammar/`` or the checkout's ``grammar/``."""
    packaged = resources.files("ltlshield").joinpath("_grammar", name)
    if packaged.is_file():
        return packaged
    checkout = Path(__file__).resolve().parent.parent / "grammar" / name
    return checkout if checkout.is_file() else None


def grammar_text() -> str:
    """The text of ``ltl.lark``, from the installed package or from the checkout."""
    found = _grammar_file("ltl.lark")
    if found is None:
        raise FileNotFoundError(
            "ltl.lark not found: neither in the installed package (ltlshield/_grammar/) nor in "
            "the checkout's grammar/ folder; reinstall ltlshield"
        )
    return found.read_text(encoding="utf-8")


_LARK_OPTIONS: dict[str, Any] = {
    "parser": "lalr",
    "lexer": "contextual",
    "maybe_placeholders": False,
    "propagate_positions": False,
}


def _table_header(grammar: str) -> bytes:
    """What a parser table must have been made from: this grammar text and this lark."""
    digest = hashlib.sha256(grammar.encode("utf-8")).hexdigest()
    return json.dumps({"grammar_sha256": digest, "lark": lark.__version__}).encode() + b"\n"


def parser_table() -> bytes:
    """The parser of the current grammar, serialised for ``ltl.lalr`` (a header line, then
    lark's own :meth:`lark.Lark.save` of it)."""
    grammar = grammar_text()
    out = io.BytesIO()
    Lark(grammar, start="start", transformer=_Build(), **_LARK_OPTIONS).save(out)
    return _table_header(grammar) + out.getvalue()


class _Build(Transformer[Token, Formula]):
    """Builds formula nodes while the parser reduces (no recursion over the tree)."""

    def implies(self, c: list[Any]) -> Formula:
        return Implies(c[0], c[2])

    def equiv(self, c: list[Any]) -> Formula:
        return Equiv(c[0], c[2])

    def disjunction(self, c: list[Formula]) -> Formula:
        return Or(tuple(c))

    def exclusive(self, c: list[Formula]) -> Formula:
        out = c[0]
        for nxt in c[1:]:
            out = Xor(out, nxt)
        return out

    def conjunction(self, c: list[Formula]) -> Formula:
        return And(tuple(c))

    def until(self, c: list[Formula]) -> Formula:
        return Until(c[0], c[1])

    def weak_until(self, c: list[Formula]) -> Formula:
        return WeakUntil(c[0], c[1])

    def release(self, c: list[Formula]) -> Formula:
        return Release(c[0], c[1])

    def strong_release(self, c: list[Formula]) -> Formula:
        return StrongRelease(c[0], c[1])

    def not_(self, c: list[Formula]) -> Formula:
        return Not(c[0])

    def next_(self, c: list[Formula]) -> Formula:
        return Next(c[0])

    def strong_next(self, c: list[Formula]) -> Formula:
        return StrongNext(c[0])

    def finally_(self, c: list[Formula]) -> Formula:
        return Finally(c[0])

    def globally(self, c: list[Formula]) -> Formula:
        return Globally(c[0])

    def constant(self, c: list[Token]) -> Formula:
        return TRUE if c[0].type in ("TRUE", "ONE") else FALSE

    def plain_atom(self, c: list[Token]) -> Formula:
        return Atom(str(c[0]))

    def quoted_atom(self, c: list[Token]) -> Formula:
        tok = c[0]
        body = _unescape(str(tok)[1:-1])
        if not body:
            raise _BadToken(tok, "an atom between quotes must not be empty")
        return Atom(body)

    def domain_atom(self, c: list[Any]) -> Formula:
        return Atom(str(c[0]), tuple(str(a) for a in c[1:]))

    def arg(self, c: list[Token]) -> str:
        return str(c[0])


def _unescape(body: str) -> str:
    out: list[str] = []
    it = iter(body)
    for ch in it:
        out.append(next(it, "\\") if ch == "\\" else ch)
    return "".join(out)


class _BadToken(Exception):
    def __init__(self, token: Token, reason: str) -> None:
        super().__init__(reason)
        self.token = token
        self.reason = reason


@functools.cache
def _parser() -> Lark:
    # Cached per process: the grammar is immutable, so this is a compiled constant, not state.
    grammar = grammar_text()
    table = _grammar_file("ltl.lalr")
    if table is not None:
        data = table.read_bytes()
        header, _, body = data.partition(b"\n")
        if header + b"\n" == _table_header(grammar):
            return Lark.load(io.BytesIO(body))
    return Lark(grammar, start="start", transformer=_Build(), **_LARK_OPTIONS)


def _expected(names: set[str] | frozenset[str] | None) -> tuple[str, ...]:
    if not names:
        return ()
    return tuple(sorted({_TOKEN_NAMES.get(n, repr(n)) for n in names}))


def _describe(token: Token) -> str:
    if token.type == "$END":
        return "unexpected end of input"
    if token.type == "ARG":  # a word that is no atom: it starts with a digit or upper-case letter
        return (
            f"unexpected {str(token)!r}: atoms start with a lower-case letter or '_' "
            "(upper-case letters are operators: X F G U W R V M)"
        )
    if token.type in ("NAME", "STRING"):
        return f"unexpected atom {str(token)!r}"
    return f"unexpected {_TOKEN_NAMES.get(token.type, repr(str(token)))}"


def parse(text: str) -> Formula:
    """Parse one formula.

    Raises:
        FormulaSyntaxError: the text is not a formula; the error has line, column and a caret.

    >>> str(parse("[] ! visit(r3, n12)"))
    'G !visit(r3,n12)'
    """
    if not isinstance(text, str):
        raise TypeError(f"parse() takes a str, got {type(text).__name__}")
    try:
        formula: Formula = _parser().parse(text)  # type: ignore[assignment]
    except lark.exceptions.UnexpectedCharacters as err:
        pos = err.pos_in_stream or 0
        ch = text[pos] if pos < len(text) else ""
        raise FormulaSyntaxError(
            f"unexpected character {ch!r}",
            text=text,
            line=err.line,
            column=err.column,
            expected=_expected(err.allowed),
        ) from None
    except lark.exceptions.UnexpectedEOF as err:
        line, col = _end_position(text)
        reason = "empty formula" if not text.strip() else "unexpected end of input"
        raise FormulaSyntaxError(
            reason, text=text, line=line, column=col, expected=_expected(set(err.expected))
        ) from None
    except lark.exceptions.UnexpectedToken as err:
        tok = err.token
        if tok.type == "$END":
            line, col = _end_position(text)
        else:
            line, col = tok.line or 1, tok.column or 1
        reason = "empty formula" if not text.strip() else _describe(tok)
        raise FormulaSyntaxError(
            reason, text=text, line=line, column=col, expected=_expected(err.expected)
        ) from None
    except _BadToken as err:
        raise FormulaSyntaxError(
            err.reason, text=text, line=err.token.line or 1, column=err.token.column or 1
        ) from None
    except lark.exceptions.VisitError as err:  # pragma: no cover - defensive
        inner = err.orig_exc
        if isinstance(inner, _BadToken):
            raise FormulaSyntaxError(
                inner.reason, text=text, line=inner.token.line or 1, column=inner.token.column or 1
            ) from None
        raise
    depth = formula.depth()
    if depth > MAX_DEPTH:
        raise FormulaTooDeepError(
            f"operators nest {depth} levels deep; at most {MAX_DEPTH} are supported "
            "(split the formula into several clauses of a spec file)",
            text=text,
            line=1,
            column=1,
        )
    return formula


def _end_position(text: str) -> tuple[int, int]:
    lines = text.split("\n")
    return len(lines), len(lines[-1]) + 1


def parse_atom(text: str) -> Atom:
    """Parse one atom, e.g. ``visit(r3, n12)``.

    Raises:
        FormulaSyntaxError: the text is not a single atom.
    """
    formula = parse(text)
    if not isinstance(formula, Atom):
        raise FormulaSyntaxError(
            f"expected a single atom, got the formula {formula}", text=text, line=1, column=1
        )
    return formula


def as_formula(value: str | Formula) -> Formula:
    """Accept a formula or its text (the conversion every public function applies at its edge)."""
    if isinstance(value, Formula):
        return value
    if isinstance(value, str):
        return parse(value)
    to_formula = getattr(value, "to_formula", None)
    if callable(to_formula):
        result = to_formula()
        if isinstance(result, Formula):
            return result
    raise TypeError(f"expected a formula or its text, got {type(value).__name__}")
