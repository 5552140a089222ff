"""Text to formulas, with the grammar of ``grammar/ltl.lark`` (Spot's LTL syntax).

The parser is made once, on first use. Lark's analysis of the grammar takes a few tenths of a
second, more than the rest of ``ltlshield check``, so its result ships beside the grammar as
``ltl.lalr`` (a wheel carries both in ``ltlshield/_grammar/``). The table records the SHA-256 of
the grammar text and the lark version it was made with; when either differs, the parser is
built from the grammar instead. ``python grammar/build_parser.py`` remakes the table, and a
test fails while it is stale. Parsing is LALR(1) with the tree built during the parse, so
neither long inputs nor deeply nested parentheses recurse.

Before lark sees a text, :func:`~ltlshield.comments.blank_comments` turns its
``/* comments */`` into form feeds; lines and columns do not move. The tree builder checks the
bounds of ``X[n]``, ``F[n..m]`` and ``G[n..m]`` as Spot does; where lark stops,
:mod:`ltlshield.diagnose` names what Spot's syntax would have wanted.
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

from ltlshield.comments import blank_comments
from ltlshield.diagnose import BOUNDS_HELP, syntax_error, token_error
from ltlshield.errors import FormulaSyntaxError, FormulaTooDeepError
from ltlshield.syntax import (
    FALSE,
    TRUE,
    And,
    Atom,
    BoundedFinally,
    BoundedGlobally,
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

__all__ = [
    "MAX_DEPTH",
    "as_formula",
    "grammar_text",
    "parse",
    "parse_atom",
    "parser_table",
]

#: Deepest operator nesting accepted. Deeper formulas are rejected with a clear error rather than
#: risking Python's recursion limit in the passes that walk them.
MAX_DEPTH = 200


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
    _lark(grammar).save(out)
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

    def window(self, c: list[Token]) -> _Window:
        return _window(c)

    def bounded(self, c: list[Any]) -> Formula:
        window: _Window = c[0]
        return window.over(c[1])

    def constant(self, c: list[Token]) -> Formula:
        return TRUE if c[0].type == "TRUE" else FALSE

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


class _Window:
    """The bounds of ``X[n]``, ``F[n..m]``, ``G[n..m]`` or ``X[!]``, checked."""

    __slots__ = ("hi", "kind", "lo", "strong")

    def __init__(self, kind: str, lo: int, hi: int | None, strong: bool) -> None:
        self.kind, self.lo, self.hi, self.strong = kind, lo, hi, strong

    def over(self, f: Formula) -> Formula:
        if self.kind == "X!":
            return StrongNext(f)
        cls = BoundedGlobally if self.kind == "G" else BoundedFinally
        return cls(f, self.lo, self.hi, self.strong)


def _window(c: list[Token]) -> _Window:
    """Spot's rules for the bracket after X, F or G (parsetl.yy), built exactly as written:
    ``X[n]`` is ``F[n..n]``, a reversed range is swapped, ``X[!]`` is the strong next."""
    opener, op = c[0], str(c[0])[0]
    lo: int | None = None
    hi: int | None = None
    sep = unbounded = False
    strong = c[-1].type == "BSTRONG"
    for tok in c[1:-1]:  # the grammar takes any sequence: [n] [sep [m | $]] is checked here
        if tok.type == "BNUM" and not sep and lo is None:
            lo = int(tok)
        elif tok.type == "BSEP" and not sep:
            sep = True
        elif tok.type == "BNUM" and sep and hi is None and not unbounded:
            hi = int(tok)
        elif tok.type == "BINF" and sep and hi is None and not unbounded:
            unbounded = True
        else:
            raise _BadToken(tok, f"unexpected {str(tok)!r} in the bounds of {op}: {BOUNDS_HELP}")
    bang = "!" if strong else ""
    if op == "X":
        if not sep and lo is not None:
            return _Window("F", lo, lo, strong)
        if not sep and strong:
            return _Window("X!", 0, 0, True)
        if sep:
            span = f"{'n' if lo is None else lo}..{'m' if hi is None else hi}"
            reason = (
                f"X[n] takes one number, not a range: for some step of {span} write "
                f"F[{span}{bang}] f, for every step of it G[{span}{bang}] f"
            )
        else:
            reason = (
                "X[n] needs a number: write X[3] f (f three steps later), X[3!] f (and the "
                "trace lasts that long) or X[!] f (the strong next)"
            )
        raise _BadToken(opener, reason)
    if lo is None and sep:
        upper = "" if hi is None else str(hi)
        raise _BadToken(opener, f"{op}[..m] needs its first bound: write {op}[0..{upper}{bang}] f")
    if lo is None:
        raise _BadToken(
            opener,
            f"{op}[n:m{bang}] expects two parameters: write {op}[n..m{bang}] f, "
            f"e.g. {op}[0..3{bang}] f",
        )
    if not sep:
        same = f" (X[{lo}{bang}] f is the same)" if op == "F" else ""
        raise _BadToken(
            opener,
            f"{op}[n:m{bang}] expects two parameters: write {op}[{lo}..{lo}{bang}] f for step "
            f"{lo} alone{same}, or {op}[{lo}..{bang}] f for step {lo} and every later one",
        )
    if hi is not None and hi < lo:  # Spot swaps a reversed range
        lo, hi = hi, lo
    return _Window(op, lo, None if unbounded else hi, strong)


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
    return _lark(grammar)


def _lark(grammar: str) -> Lark:
    """The parser the shipped table is made from, and the one built when the table is stale."""
    return Lark(grammar, start="start", transformer=_Build(), **_LARK_OPTIONS)


def parse(text: str) -> Formula:
    """Parse one formula.

    Raises:
        FormulaSyntaxError: the text is not a formula; the error has line, column and a caret.

    >>> str(parse("[] ! visit(r3, n12)"))
    'G !visit(r3,n12)'
    >>> str(parse("F[2..5] p=0 * X[3!] q /* Spot's syntax */"))
    'F[2..5] !p & X[3!] q'
    """
    if not isinstance(text, str):
        raise TypeError(f"parse() takes a str, got {type(text).__name__}")
    source = blank_comments(text)
    try:
        formula: Formula = _parser().parse(source)  # type: ignore[assignment]
    except lark.exceptions.UnexpectedInput as err:
        raise syntax_error(text, source, err) from None
    except _BadToken as err:
        raise token_error(text, err.token, err.reason) from None
    except lark.exceptions.VisitError as err:  # pragma: no cover - defensive
        if isinstance(err.orig_exc, _BadToken):
            raise token_error(text, err.orig_exc.token, err.orig_exc.reason) from None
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
