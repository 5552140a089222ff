"""Formulas to text in Spot's syntax (``grammar/ltl.lark``) that parses back to the same formula.

The printer writes the fewest parentheses the grammar's precedence allows, and always parenthesises
an ``And``/``Or`` operand that is itself the same n-ary operator (otherwise it would flatten).
"""

from __future__ import annotations

from ltlshield.syntax import (
    And,
    Atom,
    Binary,
    Bounded,
    BoundedFinally,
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
    Unary,
    Until,
    WeakUntil,
    Xor,
)

__all__ = ["to_string"]

# Binding strength, loosest first (as in grammar/ltl.lark).
_IMPL, _OR, _XOR, _AND, _TEMPORAL, _UNARY, _ATOM = range(7)

_UNARY_OPS: dict[type[Unary], str] = {
    Not: "!",
    Next: "X ",
    StrongNext: "X[!] ",
    Finally: "F ",
    Globally: "G ",
}
_BINARY_OPS: dict[type[Binary], tuple[str, int]] = {
    Implies: ("->", _IMPL),
    Equiv: ("<->", _IMPL),
    Xor: ("xor", _XOR),
    Until: ("U", _TEMPORAL),
    WeakUntil: ("W", _TEMPORAL),
    Release: ("R", _TEMPORAL),
    StrongRelease: ("M", _TEMPORAL),
}


def _level(f: Formula) -> int:
    if isinstance(f, Atom | Const):
        return _ATOM
    if isinstance(f, Unary | Bounded):
        return _UNARY
    if isinstance(f, And):
        return _AND
    if isinstance(f, Or):
        return _OR
    if isinstance(f, Binary):
        return _BINARY_OPS[type(f)][1]
    raise TypeError(f"not a formula node: {f!r}")


def to_string(formula: Formula) -> str:
    """The text of ``formula`` in Spot's syntax; atoms the lexer would misread (``"F"``,
    ``"true"``, ``"a b"``) are quoted.

    >>> from ltlshield.parse import parse
    >>> to_string(parse("(a U b) U c"))
    '(a U b) U c'
    >>> to_string(parse("a U (b U c)"))
    'a U b U c'
    """
    return _fmt(formula)


def _bounds(f: Bounded) -> str:
    """``X[3]``, ``X[3!]``, ``F[2..5]``, ``G[2..!]`` ... (Spot's spelling)."""
    bang = "!" if f.strong else ""
    if isinstance(f, BoundedFinally) and f.lo == f.hi:
        return f"X[{f.lo}{bang}]"
    op = "F" if isinstance(f, BoundedFinally) else "G"
    hi = "" if f.hi is None else str(f.hi)
    return f"{op}[{f.lo}..{hi}{bang}]"


def _wrap(text: str, inner: int, need: int) -> str:
    return text if inner >= need else f"({text})"


def _fmt(f: Formula) -> str:
    if isinstance(f, Const):
        return "true" if f.value else "false"
    if isinstance(f, Atom):
        return str(f)
    if isinstance(f, Unary):
        op = _UNARY_OPS[type(f)]
        arg = _fmt(f.arg)
        return op + _wrap(arg, _level(f.arg), _UNARY)
    if isinstance(f, Bounded):
        arg = _wrap(_fmt(f.arg), _level(f.arg), _UNARY)
        return f"{_bounds(f)} {arg}"
    if isinstance(f, And | Or):
        level = _level(f)
        sep = " & " if isinstance(f, And) else " | "
        parts = []
        for a in f.args:
            text = _fmt(a)
            # A nested And in an And must keep its parentheses, or it would flatten.
            parts.append(f"({text})" if type(a) is type(f) else _wrap(text, _level(a), level + 1))
        return sep.join(parts)
    if isinstance(f, Binary):
        op, level = _BINARY_OPS[type(f)]
        left, right = _fmt(f.left), _fmt(f.right)
        if level == _XOR:
            # left-associative: the left operand may be a xor, the right may not
            left = _wrap(left, _level(f.left), level)
            right = _wrap(right, _level(f.right), level + 1)
        else:
            # right-associative levels: the right operand may sit at the same level
            left = _wrap(left, _level(f.left), level + 1)
            right = _wrap(right, _level(f.right), level)
        return f"{left} {op} {right}"
    raise TypeError(f"not a formula node: {f!r}")
