"""Rewrites that hold over finite traces only, applied before compiling.

Over a finite trace, ``G F f`` and ``F G f`` both say one thing: ``f`` holds at the last step.
At the last step every temporal operator collapses (``X f`` is true, ``X[!] f`` false, ``F f``,
``G f``, ``a U b`` are ``f``, ``f``, ``b`` ...), so "``f`` at the last step" is a Boolean formula
over the atoms, :func:`at_end`. The compiler reads ``G F f`` as ``F(X false & at_end(f))``, one
obligation that never changes, and merges every such conjunct (and disjunct) of an ``&`` (``|``)
into one: ``(G F p1 | F G p2) & (G F p2 | F G p3) & ...`` is a single condition on the last
step, where a construction by obligation sets would enumerate their combinations.

Every function here takes and returns formulas in negation normal form, equivalent over finite
non-empty traces.
"""

from __future__ import annotations

from ltlshield.syntax import (
    FALSE,
    TRUE,
    And,
    Atom,
    Bounded,
    BoundedFinally,
    Const,
    Finally,
    Formula,
    Globally,
    Next,
    Not,
    Or,
    Release,
    StrongNext,
    StrongRelease,
    Until,
    WeakUntil,
)

__all__ = ["LAST", "at_end", "ending", "finite_rewrite"]

#: ``X false``: true exactly at the last step of a trace.
LAST: Formula = Next(FALSE)


def at_end(f: Formula) -> Formula:
    """The Boolean formula that says ``f`` holds on a one-step trace (``f`` in NNF)."""
    if isinstance(f, Const | Atom | Not):
        return f
    if isinstance(f, And | Or):
        return type(f)(tuple(at_end(a) for a in f.args))
    if isinstance(f, Next):
        return TRUE
    if isinstance(f, StrongNext):
        return FALSE
    if isinstance(f, Finally | Globally):
        return at_end(f.arg)
    if isinstance(f, Until | Release):
        return at_end(f.right)  # a U b = b | (a & X[!] ...), a R b = b & (a | X ...)
    if isinstance(f, WeakUntil):
        return Or((at_end(f.right), at_end(f.left)))  # b | (a & X ...), the weak next is true
    if isinstance(f, StrongRelease):
        return And((at_end(f.left), at_end(f.right)))
    if isinstance(f, Bounded):
        if f.lo > 0:  # a first next: weak holds, strong fails
            return FALSE if f.strong else TRUE
        now = at_end(f.arg)
        if f.hi == 0 or f.hi is None:
            return now
        if isinstance(f, BoundedFinally):
            return now if f.strong else TRUE  # f | X(...)
        return FALSE if f.strong else now  # f & X(...)
    raise TypeError(f"not a formula in negation normal form: {f!r}")


def ending(f: Formula) -> Formula | None:
    """``b`` when ``f`` is ``F(X false & b)`` ("``b`` at the last step"), else None."""
    if isinstance(f, Finally):
        g = f.arg
        if g == LAST:
            return TRUE
        if isinstance(g, And) and LAST in g.args:
            rest = tuple(a for a in g.args if a != LAST)
            return rest[0] if len(rest) == 1 else And(rest)
    return None


def _at_last(b: Formula) -> Formula:
    if isinstance(b, Const):
        return b  # F(X false) holds on every trace: its last step exists
    return Finally(And((LAST, b)))


def finite_rewrite(f: Formula) -> Formula:
    """``f`` with ``G F g`` and ``F G g`` read as conditions on the last step, merged per
    ``&``/``|`` (``f`` in NNF; the result too). A formula with nothing to rewrite is returned
    as it is (the same object)."""
    if isinstance(f, Const | Atom | Not):
        return f
    if isinstance(f, And | Or):
        args = [finite_rewrite(a) for a in f.args]
        found = [(a, ending(a)) for a in args]
        ends = [b for _, b in found if b is not None]
        if len(ends) < 2:
            return _same(f, args)
        merged = _at_last(type(f)(tuple(ends)))
        rest = [a for a, b in found if b is None]
        return merged if not rest else type(f)((*rest, merged))
    if isinstance(f, Finally | Globally):
        inner = finite_rewrite(f.arg)
        other = Globally if isinstance(f, Finally) else Finally
        if isinstance(inner, other) or ending(inner) is not None:
            return _at_last(at_end(inner))  # G F g, F G g, G(g at the end), F(g at the end)
        # G(F a & b) = G F a & G b, F(G a | b) = F G a | F b: split out the parts that collapse
        split = And if isinstance(f, Globally) else Or
        if isinstance(inner, split) and any(isinstance(a, other) for a in inner.args):
            return finite_rewrite(split(tuple(type(f)(a) for a in inner.args)))
        return _same(f, [inner])
    return _same(f, [finite_rewrite(c) for c in f.children()])


def _same(f: Formula, children: list[Formula]) -> Formula:
    """``f`` itself when no child changed, else ``f`` over the new children."""
    if all(c is d for c, d in zip(children, f.children(), strict=True)):
        return f
    return f.with_children(tuple(children))
