"""The unary and binary operators of ltlshield's syntax (n-ary ``&``/``|`` and the bounded ones
aside), in the order the random formula generators of the tests and benchmarks pick them from,
and Spot's bounded operators built as nodes in the order their text reads. Plain constructors
only, so a benchmark can import them without hypothesis."""

from __future__ import annotations

from collections.abc import Callable

from ltlshield.syntax import (
    BoundedFinally,
    BoundedGlobally,
    Equiv,
    Finally,
    Formula,
    Globally,
    Implies,
    Next,
    Not,
    Release,
    StrongNext,
    StrongRelease,
    Until,
    WeakUntil,
    Xor,
)

UNARY: tuple[Callable[[Formula], Formula], ...] = (Not, Next, StrongNext, Finally, Globally)
BINARY: tuple[Callable[[Formula, Formula], Formula], ...] = (
    Implies,
    Equiv,
    Xor,
    Until,
    WeakUntil,
    Release,
    StrongRelease,
)


def F_(lo: int, hi: int | None, f: Formula, strong: bool = False) -> Formula:
    """``F[lo..hi] f`` (``X[lo] f`` when ``lo == hi``; ``hi`` None: unbounded), exactly this node,
    so a table of them does not depend on the grammar."""
    return BoundedFinally(f, lo, hi, strong)


def G_(lo: int, hi: int | None, f: Formula, strong: bool = False) -> Formula:
    """``G[lo..hi] f``, exactly this node."""
    return BoundedGlobally(f, lo, hi, strong)
