"""The unary and binary operators of ltlshield's syntax (n-ary ``&``/``|`` and the bounded ones
aside), in the order the random formula generators of the tests and benchmarks pick them from.
Plain constructors only, so a benchmark can import them without hypothesis."""

from __future__ import annotations

from collections.abc import Callable

from ltlshield.syntax import (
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
