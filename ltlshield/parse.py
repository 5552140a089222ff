"""Text to formulas, with the grammar of ``grammar/ltl.lark`` (Spot's LTL syntax).

The parser is made once, on first use. Lark's analysis of the grammar takes a few tenths of a
second, more than the rest of ``ltlshield check``, so its result ships beside the grammar as
``ltl.lalr`` (a wheel carries both in ``ltlshield/_grammar/``). The table records the SHA-256 of
the grammar text and the lark version it was made with; when either differs, the parser is
built from the grammar instead, as before. ``python grammar/build_parser.py`` remakes the
table, and a test fails while it is stale. Parsing is LALR(1) with the tree built during the
parse, so neither long inputs nor deeply nested parentheses recurse.

Before lark sees a text, :func:`blank_comments` turns its ``/* comments */`` into form feeds
(comments nest, which no regular expression matches); lines and columns do not move. Errors
name what Spot's syntax would have wanted: a PSL or SERE construct, Spot's ``S`` operator or a
malformed ``F[n..m]`` is reported as such, with what to write instead.
"""

from __future__ import annotations

import functools
import hashlib
import io
import json
import re
from collections.abc import Collection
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
    "blank_comments",
    "grammar_text",
    "parse",
    "parse_atom",
    "parser_table",
]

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
_BOUNDS_HELP = (
    "write X[n] f, X[n!] f, X[!] f, F[n..m] f or G[n..m] f (the separator may be .. : , or "
    "to; F[n..] f, F[n..$] f and F[n..inf] f have no upper bound; ! before ] makes it strong)"
)

# The patterns below are compiled on first use (_re): most texts have no comment and no error.
_re = functools.cache(re.compile)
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


# What the comment scanner looks for outside comments: a quoted atom, the two operators that
# contain a '/' (so "\/*" is "or" then "*", as in Spot), a stray form feed, a comment.
_OUTSIDE = r'"|/\\|\\/|\f|/\*+'
_STRING_REST = r'(?:[^"\\]|\\[\s\S])*"'
# Inside a comment, Spot's lexer rules in their order of precedence (flex's longest match): a
# nested opening, a closing, a '/' with what follows it on its line, stars with what follows
# them, anything else.
_INSIDE = r"(/\*+)|(\*+/)|/[^*\n\r]*|\*+[^*/\n\r]*|[^*/]+"


def blank_comments(text: str) -> str:
    """``text`` with every ``/* comment */`` (they nest) replaced by form feeds, character for
    character, newlines kept: the text lark lexes, with the same lines and columns.

    A form feed already in the text outside a quoted atom becomes a NUL, which no terminal
    accepts: Spot does not take it for whitespace either.

    Raises:
        FormulaSyntaxError: a comment is not closed.

    >>> blank_comments("a /* b /* c */ */ & d").replace("\\f", "~")
    'a ~~~~~~~~~~~~~~~ & d'
    """
    if "/*" not in text and "\f" not in text:
        return text
    out: list[str] = []
    pos = 0
    while (found := _re(_OUTSIDE).search(text, pos)) is not None:
        lexeme = found.group()
        out.append(text[pos : found.start()])
        pos = found.end()
        if lexeme == '"':
            rest = _re(_STRING_REST).match(text, pos)
            if rest is None:  # unclosed: the parser reports it at the quote
                pos = found.start()
                break
            out.append(text[found.start() : rest.end()])
            pos = rest.end()
        elif lexeme == "\f":
            out.append("\0")
        elif lexeme.startswith("/*"):
            pos = _skip_comment(text, found.start(), found.end())
            out.append(re.sub(r"[^\n\r]", "\f", text[found.start() : pos]))
        else:
            out.append(lexeme)
    out.append(text[pos:])
    return "".join(out)


def _skip_comment(text: str, start: int, pos: int) -> int:
    """Where the comment opened at ``start`` (its opening ends at ``pos``) ends."""
    level = 1
    while pos < len(text):
        m = _re(_INSIDE).match(text, pos)
        assert m is not None  # the last alternative matches any character but '*' and '/'
        if m.group(1):
            level += 1
        elif m.group(2):
            level -= 1
            if level == 0:
                return m.end()
        pos = m.end()
    stuck = re.search(r"/\*+/", text[start:])  # an opening that looks like a comment
    hint = (
        f" (as in Spot, the stars right after '/' all belong to the opening, so "
        f"{stuck.group()!r} opens a comment and does not close it: write '/* */')"
        if stuck is not None
        else ""
    )
    line, column = _position(text, start)
    raise FormulaSyntaxError(
        f"unclosed comment: this '/*' has no matching '*/'{hint}",
        text=text,
        line=line,
        column=column,
    )


def _position(text: str, offset: int) -> tuple[int, int]:
    """1-based line and column of ``text[offset]``."""
    line = text.count("\n", 0, offset) + 1
    return line, offset - (text.rfind("\n", 0, offset) + 1) + 1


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
            raise _BadToken(tok, f"unexpected {str(tok)!r} in the bounds of {op}: {_BOUNDS_HELP}")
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
    return Lark(grammar, start="start", transformer=_Build(), **_LARK_OPTIONS)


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
        raise _syntax_error(text, source, err) from None
    except _BadToken as err:
        raise _token_error(text, err) from None
    except lark.exceptions.VisitError as err:  # pragma: no cover - defensive
        if isinstance(err.orig_exc, _BadToken):
            raise _token_error(text, err.orig_exc) from None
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


def _token_error(text: str, err: _BadToken) -> FormulaSyntaxError:
    return FormulaSyntaxError(
        err.reason, text=text, line=err.token.line or 1, column=err.token.column or 1
    )


def _syntax_error(
    text: str, source: str, err: lark.exceptions.UnexpectedInput
) -> FormulaSyntaxError:
    """The error for where lark stopped, named as Spot's syntax sees it."""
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
        line, column = _end_position(text)
        empty = not source.strip(" \t\n\r\f")
        reason = "empty formula" if empty else "unexpected end of input"
        if set(expected) & _WINDOW_TERMINALS:
            reason += f": the bracket is not closed; {_BOUNDS_HELP}"
        return FormulaSyntaxError(
            reason, text=text, line=line, column=column, expected=_expected(expected)
        )
    accepted = set(expected)
    line, column = _position(source, pos)
    if accepted & _WINDOW_TERMINALS:
        reason += f" in the bounds of an X, F or G: {_BOUNDS_HELP}"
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
