"""Rewriting passes: negation normal form, simplification and the canonical form.

Each pass returns an equivalent formula (under the finite-trace semantics that
``tests/test_differential.py`` writes out); none changes the language.

* :func:`nnf` pushes negations down to atoms, eliminating ``->``, ``<->`` and ``xor``.
* :func:`simplify` folds constants and applies the usual identities (``F F a = F a``,
  ``a U true = true`` ...), flattens and de-duplicates ``&``/``|``.
* :func:`canonical` is ``simplify`` plus a fixed order of the operands of commutative operators:
  two formulas that differ only in such order, in spelling (``[]`` vs ``G``) or in parentheses get
  the same canonical form, so clause sets can be compared for exact match.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable

from ltlshield.parse import as_formula
from ltlshield.printer import to_string
from ltlshield.syntax import (
    FALSE,
    TRUE,
    And,
    Atom,
    Bounded,
    BoundedFinally,
    BoundedGlobally,
    Const,
    Equiv,
    Finally,
    Formula,
    Globally,
    Implies,
    NAry,
    Next,
    Not,
    Or,
    Release,
    StrongNext,
    StrongRelease,
    Until,
    WeakUntil,
    Xor,
    bounded,
)

__all__ = ["canonical", "canonical_set", "canonical_text", "conjunction", "nnf", "simplify"]


def conjunction(formulas: Iterable[Formula]) -> Formula:
    """``f1 & f2 & ...`` (``true`` for none, the formula itself for one)."""
    fs = tuple(formulas)
    if not fs:
        return TRUE
    return fs[0] if len(fs) == 1 else And(fs)


# ---------------------------------------------------------------------------------------------
# Negation normal form


def nnf(formula: str | Formula) -> Formula:
    """Negation normal form: ``!`` only in front of atoms; no ``->``, ``<->`` or ``xor``.

    >>> str(nnf("!(a U X b)"))
    '!a R X[!] !b'
    """
    return _nnf(as_formula(formula), False)


def _nnf(f: Formula, neg: bool) -> Formula:
    if isinstance(f, Const):
        return Const(f.value != neg)
    if isinstance(f, Atom):
        return Not(f) if neg else f
    if isinstance(f, Not):
        return _nnf(f.arg, not neg)
    if isinstance(f, And | Or):
        args = tuple(_nnf(a, neg) for a in f.args)
        return (
            (Or(args) if neg else And(args))
            if isinstance(f, And)
            else (And(args) if neg else Or(args))
        )
    if isinstance(f, Implies):
        # a -> b  ==  !a | b
        return _nnf(Or((Not(f.left), f.right)), neg)
    if isinstance(f, Equiv):
        a, b = f.left, f.right
        if neg:  # !(a <-> b) == a xor b
            return _nnf(Xor(a, b), False)
        return Or((And((_nnf(a, False), _nnf(b, False))), And((_nnf(a, True), _nnf(b, True)))))
    if isinstance(f, Xor):
        a, b = f.left, f.right
        if neg:
            return _nnf(Equiv(a, b), False)
        return Or((And((_nnf(a, False), _nnf(b, True))), And((_nnf(a, True), _nnf(b, False)))))
    if isinstance(f, Next):
        return StrongNext(_nnf(f.arg, True)) if neg else Next(_nnf(f.arg, False))
    if isinstance(f, StrongNext):
        return Next(_nnf(f.arg, True)) if neg else StrongNext(_nnf(f.arg, False))
    if isinstance(f, Bounded):
        if not neg:
            return f.with_children((_nnf(f.arg, False),))
        # !F[lo..hi] f = G[lo..hi!] !f: each weak next of the chain turns strong, and back
        flip: type[Bounded] = BoundedGlobally if isinstance(f, BoundedFinally) else BoundedFinally
        return flip(_nnf(f.arg, True), f.lo, f.hi, not f.strong)
    if isinstance(f, Finally):
        return Globally(_nnf(f.arg, True)) if neg else Finally(_nnf(f.arg, False))
    if isinstance(f, Globally):
        return Finally(_nnf(f.arg, True)) if neg else Globally(_nnf(f.arg, False))
    duals: dict[type, type] = {
        Until: Release,
        Release: Until,
        WeakUntil: StrongRelease,
        StrongRelease: WeakUntil,
    }
    for cls, dual in duals.items():
        if isinstance(f, cls):
            left, right = _nnf(f.left, neg), _nnf(f.right, neg)  # type: ignore[attr-defined]
            return dual(left, right) if neg else cls(left, right)
    raise TypeError(f"not a formula node: {f!r}")


# ---------------------------------------------------------------------------------------------
# Simplification


def simplify(formula: str | Formula) -> Formula:
    """Constant folding and the usual identities; the result is equivalent and never larger.

    >>> str(simplify("true U (a & a & true)"))
    'F a'
    """
    return _simp(as_formula(formula), sort=False)


def canonical(formula: str | Formula) -> Formula:
    """The canonical form: :func:`simplify` with commutative operands in a fixed order.

    >>> canonical("b & [](a)") == canonical("G a & b")
    True
    """
    return _simp(as_formula(formula), sort=True)


def canonical_text(formula: str | Formula) -> str:
    """The text of the canonical form."""
    return to_string(canonical(formula))


def canonical_set(formulas: Iterable[str | Formula]) -> tuple[str, ...]:
    """Canonical texts of a clause list, sorted and without duplicates (order-invariant key)."""
    return tuple(sorted({canonical_text(f) for f in formulas}))


def _key(f: Formula) -> str:
    return to_string(f)


def _simp(f: Formula, *, sort: bool) -> Formula:
    if isinstance(f, Const | Atom):
        return f
    rec: Callable[[Formula], Formula] = lambda g: _simp(g, sort=sort)  # noqa: E731
    if isinstance(f, Not):
        a = rec(f.arg)
        if isinstance(a, Const):
            return Const(not a.value)
        if isinstance(a, Not):
            return a.arg
        return Not(a)
    if isinstance(f, And | Or):
        return _simp_nary(type(f), [rec(a) for a in f.args], sort=sort)
    if isinstance(f, Implies):
        a, b = rec(f.left), rec(f.right)
        if a == FALSE or b == TRUE or a == b:
            return TRUE
        if a == TRUE:
            return b
        if b == FALSE:
            return rec(Not(a))
        return Implies(a, b)
    if isinstance(f, Equiv | Xor):
        a, b = rec(f.left), rec(f.right)
        is_xor = isinstance(f, Xor)
        if a == b:
            return FALSE if is_xor else TRUE
        for x, y in ((a, b), (b, a)):
            if isinstance(x, Const):
                keep = x.value != is_xor  # Equiv(true, y) = y; Xor(true, y) = !y
                return y if keep else rec(Not(y))
        if sort and _key(b) < _key(a):
            a, b = b, a
        return Xor(a, b) if is_xor else Equiv(a, b)
    if isinstance(f, Next | StrongNext):
        a = rec(f.arg)
        if isinstance(f, Next) and a == TRUE:
            return TRUE  # weak next of true holds everywhere
        if isinstance(f, StrongNext) and a == FALSE:
            return FALSE
        return type(f)(a)
    if isinstance(f, Finally | Globally):
        return _simp_eventually_always(type(f), rec(f.arg))
    if isinstance(f, Until | WeakUntil | Release | StrongRelease):
        return _simp_temporal(f, rec(f.left), rec(f.right))
    if isinstance(f, Bounded):
        g = _simp_bounded(f, rec(f.arg))
        if isinstance(g, Finally | Globally):  # F[0..] f is F f: F's own rules apply to it
            return _simp_eventually_always(type(g), g.arg)
        return g
    raise TypeError(f"not a formula node: {f!r}")


def _simp_eventually_always(cls: type[Finally | Globally], a: Formula) -> Formula:
    """``F a`` or ``G a`` (``cls``) over a simplified ``a``: ``F true`` is true, ``F F a`` is
    ``F a``, and the same for ``G``."""
    if isinstance(a, Const) or type(a) is cls:
        return a
    return cls(a)


def _simp_temporal(f: Formula, a: Formula, b: Formula) -> Formula:
    if a == b:
        return a  # a U a = a W a = a R a = a M a = a
    if isinstance(f, Until):
        if b == TRUE or b == FALSE:
            return b
        if a == FALSE:
            return b
        if a == TRUE:
            return Finally(b) if not isinstance(b, Finally) else b
        return Until(a, b)
    if isinstance(f, WeakUntil):
        if b == TRUE or a == TRUE:
            return TRUE
        if b == FALSE:
            return Globally(a) if not isinstance(a, Globally) else a
        if a == FALSE:
            return b
        return WeakUntil(a, b)
    if isinstance(f, Release):
        if b == TRUE or b == FALSE:
            return b
        if a == TRUE:
            return b
        if a == FALSE:
            return Globally(b) if not isinstance(b, Globally) else b
        return Release(a, b)
    # StrongRelease: a M b = b U (a & b)
    if b == FALSE or a == FALSE:
        return FALSE
    if a == TRUE:
        return b
    if b == TRUE:
        return Finally(a) if not isinstance(a, Finally) else a
    return StrongRelease(a, b)


def _simp_bounded(f: Bounded, a: Formula) -> Formula:
    lo, hi, strong = f.lo, f.hi, f.strong
    if not isinstance(a, Const):
        return bounded(type(f), a, lo, hi, strong=strong)
    # Over a constant only the chain of nexts is left: whether the trace is long enough.
    # X[k] c (weak) holds if the trace ends before step k; X[k!] c needs step k.
    last = lo if hi is None else hi
    finally_ = isinstance(f, BoundedFinally)
    if a.value == finally_:  # F[..] true, G[..] false: settled at step lo
        if strong:
            return bounded(BoundedFinally, TRUE, lo, lo, strong=True) if finally_ else FALSE
        return TRUE if finally_ else bounded(BoundedFinally, FALSE, lo, lo)
    # F[..] false, G[..] true: the whole window counts
    if strong:
        return FALSE if finally_ else bounded(BoundedFinally, TRUE, last, last, strong=True)
    return bounded(BoundedFinally, FALSE, last, last) if finally_ else TRUE


def _simp_nary(cls: type[NAry], args: list[Formula], *, sort: bool) -> Formula:
    unit, zero = (TRUE, FALSE) if cls is And else (FALSE, TRUE)
    flat: list[Formula] = []
    stack = list(reversed(args))
    while stack:  # flatten nested operands of the same operator, keeping their order
        a = stack.pop()
        if type(a) is cls:
            stack.extend(reversed(a.args))  # type: ignore[attr-defined]
        else:
            flat.append(a)
    seen: dict[Formula, None] = {}
    for a in flat:
        if a == zero:
            return zero
        if a != unit:
            seen.setdefault(a, None)
    operands = list(seen)
    present = set(operands)
    if any(isinstance(a, Not) and a.arg in present for a in operands):
        return zero  # a & !a = false, a | !a = true
    if sort:
        operands.sort(key=_key)
    if not operands:
        return unit
    if len(operands) == 1:
        return operands[0]
    return cls(tuple(operands))
