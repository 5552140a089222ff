"""Formula nodes: immutable, hashable values.

A formula is a tree of the node classes below. Nodes compare and hash by structure, so they can be
used as dictionary keys and set members. ``And`` and ``Or`` are n-ary (at least two operands, in the
order written); every other operator has fixed arity.

>>> f = Globally(Not(Atom("visit", ("r3", "n12"))))
>>> f.atoms() == frozenset({Atom("visit", ("r3", "n12"))})
True
"""

from __future__ import annotations

import re
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

__all__ = [
    "FALSE",
    "ID_PREFIXES",
    "TRUE",
    "WILDCARD",
    "And",
    "Atom",
    "Binary",
    "Bounded",
    "BoundedFinally",
    "BoundedGlobally",
    "Const",
    "Equiv",
    "Finally",
    "Formula",
    "Globally",
    "Implies",
    "NAry",
    "Next",
    "Not",
    "Or",
    "Release",
    "StrongNext",
    "StrongRelease",
    "Unary",
    "Until",
    "WeakUntil",
    "Xor",
    "bounded",
]

WILDCARD = "*"
#: A bare atom, as Spot's lexer reads one (grammar/ltl.lark's NAME): it may not start with F, G
#: or X unless a digit follows ("X1" is an atom, "Xa" is X a), and a whole word that is a keyword
#: (true and false in any case, xor, first_match, the lone letters U W R V M S) is no atom.
_IDENT = re.compile(
    r"(?!(?:[tT][rR][uU][eE]|[fF][aA][lL][sS][eE]|xor|first_match|[USRVWM])\Z)"
    r"(?:[a-zA-EH-WYZ_.]|[FGX][0-9])[a-zA-Z0-9_.]*\Z"
)
_ARG = re.compile(r"[A-Za-z0-9_.\-]+\Z")
#: The scheduler's domain atoms and the kind of id each argument names: ``visit(rI, nJ)`` (robot,
#: node) and ``done(tK)`` (task). A bare number there is that kind's id, so ``visit(3, 12)`` *is*
#: ``visit(r3, n12)`` in every function: formulas, events, shields and clause objects agree.
ID_PREFIXES: Mapping[tuple[str, int], tuple[str, ...]] = MappingProxyType(
    {("visit", 2): ("r", "n"), ("done", 1): ("t",)}
)


class Formula:
    """Base class of every formula node."""

    __slots__ = ()

    def children(self) -> tuple[Formula, ...]:
        """The direct operands, in order."""
        return ()

    def with_children(self, children: tuple[Formula, ...]) -> Formula:
        """The same operator over other operands (``children()`` order); leaves return self."""
        return self

    def walk(self) -> Iterator[Formula]:
        """Every node of the tree, parents before children (iterative: safe for deep trees)."""
        stack: list[Formula] = [self]
        while stack:
            node = stack.pop()
            yield node
            stack.extend(reversed(node.children()))

    def atoms(self) -> frozenset[Atom]:
        """The atoms the formula mentions."""
        return frozenset(n for n in self.walk() if isinstance(n, Atom))

    def size(self) -> int:
        """Number of nodes."""
        return sum(1 for _ in self.walk())

    def depth(self) -> int:
        """Height of the tree (an atom has depth 1); computed without recursion."""
        best = 0
        stack: list[tuple[Formula, int]] = [(self, 1)]
        while stack:
            node, d = stack.pop()
            best = max(best, d)
            stack.extend((c, d + 1) for c in node.children())
        return best

    def __and__(self, other: Formula) -> Formula:
        return And((self, other))

    def __or__(self, other: Formula) -> Formula:
        return Or((self, other))

    def __invert__(self) -> Formula:
        return Not(self)

    def __str__(self) -> str:
        from ltlshield.printer import to_string

        return to_string(self)


@dataclass(frozen=True, slots=True, repr=False)
class Const(Formula):
    """The constant ``true`` or ``false``."""

    value: bool

    def __repr__(self) -> str:
        return "TRUE" if self.value else "FALSE"


TRUE = Const(True)
FALSE = Const(False)


def _prefixed(args: tuple[str, ...], prefixes: tuple[str, ...]) -> tuple[str, ...]:
    return tuple(
        p + a if isinstance(a, str) and a.isascii() and a.isdecimal() else a
        for a, p in zip(args, prefixes, strict=True)
    )


@dataclass(frozen=True, slots=True)
class Atom(Formula):
    """An atomic proposition: ``a``, ``"any text"`` or a domain atom ``visit(r3, n12)``.

    ``args`` is empty for a plain atom. An argument ``*`` is a wildcard: the atom is then a
    *pattern* that matches every atom of the same name and arity whose other arguments agree.
    In the domain atoms ``visit`` and ``done`` a bare number is an id (:data:`ID_PREFIXES`):

    >>> Atom("visit", ("3", "12"))
    Atom(name='visit', args=('r3', 'n12'))
    """

    name: str
    args: tuple[str, ...] = ()
    _hash: int = field(default=0, init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        prefixes = ID_PREFIXES.get((self.name, len(self.args))) if self.args else None
        if prefixes is not None:
            object.__setattr__(self, "args", _prefixed(self.args, prefixes))
        object.__setattr__(self, "_hash", hash(("Atom", self.name, self.args)))
        if not isinstance(self.name, str) or not self.name:
            raise ValueError(f"atom name must be a non-empty string, got {self.name!r}")
        if not isinstance(self.args, tuple) or not all(isinstance(a, str) for a in self.args):
            raise ValueError(f"atom arguments must be a tuple of strings, got {self.args!r}")
        for a in self.args:
            if not _ARG.match(a) and a != WILDCARD:
                raise ValueError(
                    f"atom argument {a!r} of {self.name!r} must be letters, digits, '_', '.', '-'"
                    " or the wildcard '*'"
                )
        if self.args and not _IDENT.match(self.name):
            raise ValueError(f"a domain atom's name must be an identifier, got {self.name!r}")

    def __hash__(self) -> int:  # cached: atoms are dictionary keys on every shield query
        return self._hash

    def __reduce__(self) -> tuple[type, tuple[str, tuple[str, ...]]]:
        # rebuild on unpickling: the cached hash is only valid in the process that made it
        return (Atom, (self.name, self.args))

    @property
    def is_pattern(self) -> bool:
        """True when some argument is the wildcard ``*``."""
        return WILDCARD in self.args

    def matches(self, other: Atom) -> bool:
        """Whether ``other`` is an instance of this atom (equal, or equal where not ``*``)."""
        if self.name != other.name or len(self.args) != len(other.args):
            return False
        return all(a == WILDCARD or a == b for a, b in zip(self.args, other.args, strict=True))

    @property
    def needs_quotes(self) -> bool:
        """Whether the printer must write this plain atom between double quotes: when its name
        is no bare atom of the syntax (``Abc``, ``a.b`` and ``X1`` are; ``F``, ``U``, ``TRUE``,
        ``xor``, ``first_match``, ``1a`` and ``a b`` are not)."""
        return not self.args and not _IDENT.match(self.name)

    def __str__(self) -> str:
        if self.args:
            return f"{self.name}({','.join(self.args)})"
        if self.needs_quotes:
            escaped = self.name.replace("\\", "\\\\").replace('"', '\\"')
            return f'"{escaped}"'
        return self.name


@dataclass(frozen=True, slots=True)
class Unary(Formula):
    """Base of the one-operand operators."""

    arg: Formula
    _hash: int = field(default=0, init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "_hash", hash((type(self).__name__, self.arg)))

    def children(self) -> tuple[Formula, ...]:
        return (self.arg,)

    def with_children(self, children: tuple[Formula, ...]) -> Formula:
        return type(self)(*children)

    def __hash__(self) -> int:  # cached: children's hashes are computed once
        return self._hash

    def __reduce__(self) -> tuple[type, tuple[Formula]]:
        return (type(self), (self.arg,))  # rebuilt, so the hash is recomputed


@dataclass(frozen=True, slots=True)
class Binary(Formula):
    """Base of the two-operand operators."""

    left: Formula
    right: Formula
    _hash: int = field(default=0, init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "_hash", hash((type(self).__name__, self.left, self.right)))

    def children(self) -> tuple[Formula, ...]:
        return (self.left, self.right)

    def with_children(self, children: tuple[Formula, ...]) -> Formula:
        return type(self)(*children)

    def __hash__(self) -> int:
        return self._hash

    def __reduce__(self) -> tuple[type, tuple[Formula, Formula]]:
        return (type(self), (self.left, self.right))


@dataclass(frozen=True, slots=True)
class NAry(Formula):
    """Base of ``And`` and ``Or``: two or more operands, in order."""

    args: tuple[Formula, ...]
    _hash: int = field(default=0, init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        if not isinstance(self.args, tuple) or len(self.args) < 2:
            raise ValueError(f"{type(self).__name__} needs a tuple of at least two operands")
        object.__setattr__(self, "_hash", hash((type(self).__name__, self.args)))

    def children(self) -> tuple[Formula, ...]:
        return self.args

    def with_children(self, children: tuple[Formula, ...]) -> Formula:
        return type(self)(tuple(children))

    def __hash__(self) -> int:
        return self._hash

    def __reduce__(self) -> tuple[type, tuple[tuple[Formula, ...]]]:
        return (type(self), (self.args,))


class Not(Unary):
    """``!f``"""

    __slots__ = ()


class Next(Unary):
    """``X f``: weak next (true at the last step of a trace)."""

    __slots__ = ()


class StrongNext(Unary):
    """``X[!] f``: strong next (false at the last step of a trace)."""

    __slots__ = ()


class Finally(Unary):
    """``F f``: at some step from now on."""

    __slots__ = ()


class Globally(Unary):
    """``G f``: at every step from now on."""

    __slots__ = ()


class And(NAry):
    """``f1 & f2 & ...``"""

    __slots__ = ()


class Or(NAry):
    """``f1 | f2 | ...``"""

    __slots__ = ()


class Implies(Binary):
    """``f -> g``"""

    __slots__ = ()


class Equiv(Binary):
    """``f <-> g``"""

    __slots__ = ()


class Xor(Binary):
    """``f xor g``"""

    __slots__ = ()


class Until(Binary):
    """``f U g``: g at some step, f at every step before."""

    __slots__ = ()


class WeakUntil(Binary):
    """``f W g``: f until g, or f forever."""

    __slots__ = ()


class Release(Binary):
    """``f R g``: g up to and including the first step where f holds (g forever if never)."""

    __slots__ = ()


class StrongRelease(Binary):
    """``f M g``: f R g, and f does hold at some step."""

    __slots__ = ()


@dataclass(frozen=True, slots=True)
class Bounded(Formula):
    """Base of Spot's bounded operators ``F[lo..hi]`` and ``G[lo..hi]`` (``X[n]`` is ``F[n..n]``).

    ``hi`` is ``None`` for an open range (``F[2..] f``). They abbreviate chains of next operators,
    exactly as Spot defines them; ``strong`` (written ``!]``) makes every one of those nexts
    strong. :meth:`expanded` gives the chain. Read at step ``i`` of a trace whose last step is
    ``n``:

    * ``F[lo..hi] f``: ``f`` holds at some step of ``[i+lo, i+hi]``, or the trace ends before
      ``i+hi``. Strong ``F[lo..hi!] f``: ``f`` holds at some step of ``[i+lo, min(i+hi, n)]``.
    * ``G[lo..hi] f``: ``f`` holds at every step of ``[i+lo, min(i+hi, n)]``. Strong
      ``G[lo..hi!] f``: the same, and the trace lasts until ``i+hi``.
    * ``X[k] f`` = ``F[k..k] f`` = ``G[k..k] f``: ``f`` at step ``i+k``, or (weak) the trace ends
      before it; ``X[k!] f`` requires step ``i+k``.
    * An open range: ``F[lo..] f`` = ``X[lo] F f``, ``G[lo..] f`` = ``X[lo] G f`` (weak or
      strong nexts, as above).
    """

    arg: Formula
    lo: int
    hi: int | None = None
    strong: bool = False
    _hash: int = field(default=0, init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        lo, hi = self.lo, self.hi
        if isinstance(lo, bool) or not isinstance(lo, int) or lo < 0:
            raise ValueError(f"{type(self).__name__}: lo must be an int >= 0, got {lo!r}")
        if hi is not None and (isinstance(hi, bool) or not isinstance(hi, int) or hi < lo):
            raise ValueError(
                f"{type(self).__name__}: hi must be None or an int >= lo ({lo}), got {hi!r}"
            )
        if not isinstance(self.strong, bool):
            raise ValueError(f"{type(self).__name__}: strong must be a bool")
        object.__setattr__(
            self, "_hash", hash((type(self).__name__, self.arg, lo, hi, self.strong))
        )

    def children(self) -> tuple[Formula, ...]:
        return (self.arg,)

    def with_children(self, children: tuple[Formula, ...]) -> Formula:
        (arg,) = children
        return type(self)(arg, self.lo, self.hi, self.strong)

    def __hash__(self) -> int:
        return self._hash

    def __reduce__(self) -> tuple[type, tuple[Formula, int, int | None, bool]]:
        return (type(self), (self.arg, self.lo, self.hi, self.strong))

    def shifted(self) -> Formula:
        """What must hold one step later when ``lo > 0``: the same window, one step closer."""
        if self.lo == 0:
            raise ValueError("shifted() needs lo > 0")
        hi = None if self.hi is None else self.hi - 1
        return bounded(type(self), self.arg, self.lo - 1, hi, strong=self.strong)

    def expanded(self) -> Formula:
        """The chain of nexts this operator abbreviates (Spot's definition)."""
        nxt: type[Unary] = StrongNext if self.strong else Next
        whole: type[Unary] = Finally if isinstance(self, BoundedFinally) else Globally
        join: type[NAry] = Or if isinstance(self, BoundedFinally) else And
        if self.hi is None:
            out: Formula = whole(self.arg)
        else:
            out = self.arg
            for _ in range(self.hi - self.lo):
                out = join((self.arg, nxt(out)))
        for _ in range(self.lo):
            out = nxt(out)
        return out


class BoundedFinally(Bounded):
    """``F[lo..hi] f`` (and ``X[n] f``, which is ``F[n..n] f``): see :class:`Bounded`."""

    __slots__ = ()


class BoundedGlobally(Bounded):
    """``G[lo..hi] f``: see :class:`Bounded`."""

    __slots__ = ()


def bounded(
    cls: type[Bounded], arg: Formula, lo: int, hi: int | None, *, strong: bool = False
) -> Formula:
    """``cls(arg, lo, hi, strong)`` in its simplest spelling: ``F[0..0] f`` is ``f``,
    ``F[0..] f`` is ``F f``, ``X[1] f`` is ``X f``, and ``G[k..k]`` is ``X[k]`` (``F[k..k]``)."""
    if hi == 0:
        return arg
    if lo == 0 and hi is None:
        return Finally(arg) if cls is BoundedFinally else Globally(arg)
    if lo == hi:
        if lo == 1:
            return StrongNext(arg) if strong else Next(arg)
        cls = BoundedFinally
    return cls(arg, lo, hi, strong)
