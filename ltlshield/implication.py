"""Syntactic implication between formulas in negation normal form.

``Implication()(f, g)`` is True only when ``f`` implies ``g`` at every step of every finite
trace; False means "not shown", never "does not imply". The rules are the classic syntactic ones
(Somenzi and Bloem, CAV 2000, as Spot uses them), read over finite non-empty traces: an operand of
a conjunction implies it, ``G f`` implies ``f``, ``f`` implies ``F f`` and ``f U g`` implies
``F g``, and so on. The compiler asks it which obligations and which disjuncts of a state are
redundant: ``F(p & F q)`` makes ``F q`` redundant, so a chain of eventualities is a chain of
states, not the set of its subsets.
"""

from __future__ import annotations

from ltlshield.syntax import (
    And,
    Binary,
    Bounded,
    BoundedFinally,
    BoundedGlobally,
    Const,
    Finally,
    Formula,
    Globally,
    Next,
    Or,
    Release,
    StrongNext,
    StrongRelease,
    Until,
    WeakUntil,
)

__all__ = ["Implication"]

#: ``(type of f, type of g)`` whose operators are monotone in both operands, so that ``f``
#: implies ``g`` when each operand of ``f`` implies the same operand of ``g``.
_MONOTONE: frozenset[tuple[type[Binary], type[Binary]]] = frozenset(
    {
        (Until, Until),
        (WeakUntil, WeakUntil),
        (Release, Release),
        (StrongRelease, StrongRelease),
        (Until, WeakUntil),
        (StrongRelease, Release),
    }
)


class Implication:
    """A memoised syntactic implication test (one per compilation: the memo is its only state)."""

    __slots__ = ("_memo",)

    def __init__(self) -> None:
        self._memo: dict[tuple[Formula, Formula], bool] = {}

    def __call__(self, f: Formula, g: Formula) -> bool:
        """Whether ``f`` is shown to imply ``g``."""
        if f == g:
            return True
        key = (f, g)
        got = self._memo.get(key)
        if got is None:
            self._memo[key] = False  # a cycle (none is expected) must not recurse forever
            got = self._memo[key] = self._implies(f, g)
        return got

    def _implies(self, f: Formula, g: Formula) -> bool:
        if isinstance(g, Const):
            return g.value or (isinstance(f, Const) and not f.value)
        if isinstance(f, Const):
            return not f.value
        # exact decompositions first
        if isinstance(g, And):
            return all(self(f, x) for x in g.args)
        if isinstance(f, Or):
            return all(self(x, g) for x in f.args)
        if isinstance(f, And) and any(self(x, g) for x in f.args):
            return True
        if isinstance(g, Or) and any(self(f, x) for x in g.args):
            return True
        return self._temporal(f, g)

    def _temporal(self, f: Formula, g: Formula) -> bool:
        # what f says about the current step
        if isinstance(f, Globally) and self(f.arg, g):
            return True
        if isinstance(f, Release | StrongRelease) and self(f.right, g):
            return True  # a R b and a M b: b holds now
        if isinstance(f, Until | WeakUntil) and self(f.left, g) and self(f.right, g):
            return True  # a U b: a or b holds now
        # g holds once something f guarantees holds now
        if isinstance(g, Finally | Until | WeakUntil) and self(f, _goal(g)):
            return True
        if isinstance(g, Release | StrongRelease) and self(f, g.left) and self(f, g.right):
            return True
        # g = F h holds once f guarantees F h at some later step
        if isinstance(g, Finally):
            if isinstance(f, Finally | StrongNext) and self(f.arg, g):
                return True
            if isinstance(f, Until | StrongRelease) and self(_goal(f), g):
                return True
        if isinstance(g, Globally) and isinstance(f, Globally) and self(f, g.arg):
            return True
        if isinstance(g, WeakUntil | Release) and isinstance(f, Globally):
            kept = g.left if isinstance(g, WeakUntil) else g.right
            if self(f.arg, kept):
                return True  # G a implies a W b and b R a
        # operators monotone in both operands, compared operand by operand
        if isinstance(f, Binary) and isinstance(g, Binary) and (type(f), type(g)) in _MONOTONE:
            return self(f.left, g.left) and self(f.right, g.right)
        if isinstance(g, Next | StrongNext) and isinstance(f, Next | StrongNext):
            if isinstance(g, StrongNext) and isinstance(f, Next):
                return False  # a weak next holds at the last step, a strong one does not
            return self(f.arg, g.arg)
        if isinstance(f, Finally) and isinstance(g, Finally):
            return self(f.arg, g.arg)
        if isinstance(f, Bounded) or isinstance(g, Bounded):
            return self._windows(f, g)
        return False

    def _windows(self, f: Formula, g: Formula) -> bool:
        """Bounded operators (:class:`~ltlshield.syntax.Bounded`), read by their windows."""
        if isinstance(f, BoundedFinally) and isinstance(g, BoundedFinally):
            # a witness in a smaller window is one in the larger; a weak F also holds when the
            # trace ends before its window does (before its start, when open): then g must too
            return (
                (f.strong or (not g.strong and _last(f) <= _last(g)))
                and g.lo <= f.lo
                and _ends_by(f.hi, g.hi)
                and self(f.arg, g.arg)
            )
        if isinstance(f, BoundedGlobally) and isinstance(g, BoundedGlobally):
            # every step of a larger window covers a smaller one; a strong G needs the trace to
            # reach the end of its window (its start, when open)
            return (
                f.lo <= g.lo
                and _ends_by(g.hi, f.hi)
                and (not g.strong or (f.strong and _last(g) <= _last(f)))
                and self(f.arg, g.arg)
            )
        if isinstance(f, BoundedFinally) and isinstance(g, Finally):
            return f.strong and self(f.arg, g)  # a witness in the window is a witness
        if isinstance(f, Globally) and isinstance(g, BoundedGlobally):
            return not g.strong and self(f.arg, g.arg)
        return False


def _last(f: Bounded) -> int:
    """The last next of the chain ``f`` abbreviates: its window's end, or start when open.
    A weak ``f`` holds when the trace ends before it, a strong one needs the trace to reach it
    (G) or a witness (F)."""
    return f.lo if f.hi is None else f.hi


def _ends_by(hi: int | None, other: int | None) -> bool:
    """Whether a window ending at ``hi`` ends no later than one ending at ``other`` (None:
    open)."""
    return other is None or (hi is not None and hi <= other)


def _goal(f: Finally | Until | WeakUntil | StrongRelease) -> Formula:
    """What, holding now, makes ``f`` hold now: ``h`` for ``F h``, ``b`` for ``a U b``."""
    if isinstance(f, Finally):
        return f.arg
    if isinstance(f, StrongRelease):
        return And((f.left, f.right))
    return f.right
