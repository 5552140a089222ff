"""The reference LTLf evaluator the differential tests hold the compiler to: the textbook
finite-trace semantics (Spot's LTLf reading, as in De Giacomo and Vardi, IJCAI 2013), written
quantifier by quantifier from the definitions. It shares nothing with the compiler, which works by
expansion laws and progression: neither ``normal`` nor ``compiler`` is used to compute a truth
value here.

A trace has ``n >= 1`` steps, positions ``0 .. n-1``; an event is a set of atoms.
"""

from __future__ import annotations

from collections.abc import Sequence

from ltlshield.syntax import (
    And,
    Atom,
    BoundedFinally,
    BoundedGlobally,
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
    Until,
    WeakUntil,
    Xor,
)

Trace = Sequence[frozenset[Atom]]


def holds(formula: Formula, trace: Trace, i: int = 0) -> bool:
    """Whether ``formula`` holds at position ``i`` of the non-empty finite ``trace``."""
    if not trace:
        raise ValueError("LTLf traces are non-empty")
    if not 0 <= i < len(trace):
        raise ValueError(f"position {i} outside a trace of {len(trace)} steps")
    return truths(formula, trace, {})[i]


def truths(f: Formula, trace: Trace, memo: dict[Formula, tuple[bool, ...]]) -> tuple[bool, ...]:
    """The truth value of ``f`` at every position of ``trace`` (memoised per subformula)."""
    got = memo.get(f)
    if got is not None:
        return got
    n = len(trace)
    pos = range(n)

    def sub(g: Formula) -> tuple[bool, ...]:
        return truths(g, trace, memo)

    if isinstance(f, Const):
        out = tuple(f.value for _ in pos)
    elif isinstance(f, Atom):
        out = tuple(f in trace[i] for i in pos)
    elif isinstance(f, Not):
        a = sub(f.arg)
        out = tuple(not a[i] for i in pos)
    elif isinstance(f, And):
        parts = [sub(g) for g in f.args]
        out = tuple(all(p[i] for p in parts) for i in pos)
    elif isinstance(f, Or):
        parts = [sub(g) for g in f.args]
        out = tuple(any(p[i] for p in parts) for i in pos)
    elif isinstance(f, Implies | Equiv | Xor):
        a, b = sub(f.left), sub(f.right)
        if isinstance(f, Implies):
            out = tuple((not a[i]) or b[i] for i in pos)
        elif isinstance(f, Equiv):
            out = tuple(a[i] == b[i] for i in pos)
        else:
            out = tuple(a[i] != b[i] for i in pos)
    elif isinstance(f, Next):  # weak: true at the last position
        a = sub(f.arg)
        out = tuple(i == n - 1 or a[i + 1] for i in pos)
    elif isinstance(f, StrongNext):  # strong: false at the last position
        a = sub(f.arg)
        out = tuple(i < n - 1 and a[i + 1] for i in pos)
    elif isinstance(f, Finally):
        a = sub(f.arg)
        out = tuple(any(a[j] for j in range(i, n)) for i in pos)
    elif isinstance(f, Globally):
        a = sub(f.arg)
        out = tuple(all(a[j] for j in range(i, n)) for i in pos)
    elif isinstance(f, Until | WeakUntil):
        # exists j >= i: right at j and left at every k in [i, j); W also allows left forever
        a, b = sub(f.left), sub(f.right)
        strong = tuple(
            any(b[j] and all(a[k] for k in range(i, j)) for j in range(i, n)) for i in pos
        )
        if isinstance(f, Until):
            out = strong
        else:
            out = tuple(strong[i] or all(a[j] for j in range(i, n)) for i in pos)
    elif isinstance(f, Release | StrongRelease):
        # R: for all j >= i, right at j unless left held at some k in [i, j)
        # M: exists j >= i with left and right at j, and right at every k in [i, j]
        a, b = sub(f.left), sub(f.right)
        if isinstance(f, Release):
            out = tuple(
                all(b[j] or any(a[k] for k in range(i, j)) for j in range(i, n)) for i in pos
            )
        else:
            out = tuple(
                any(a[j] and all(b[k] for k in range(i, j + 1)) for j in range(i, n)) for i in pos
            )
    elif isinstance(f, BoundedFinally | BoundedGlobally):
        # the window [i+lo, i+hi] (hi None: to the end), cut at the last step n-1; weak: the
        # trace may end before the window does (F) or its steps are all that count (G); strong:
        # F needs a witness inside the trace, G needs the trace to last to i+hi (i+lo if open)
        a = sub(f.arg)
        lo, hi, strong = f.lo, f.hi, f.strong
        reach = [i + (lo if hi is None else hi) for i in pos]  # the step the window closes at
        inside = [range(i + lo, n if hi is None else min(i + hi + 1, n)) for i in pos]
        if isinstance(f, BoundedFinally):
            found = [any(a[j] for j in inside[i]) for i in pos]
            if hi is None:  # X[lo] F a: weak also holds when step i+lo does not exist
                out = tuple(found[i] or (not strong and i + lo > n - 1) for i in pos)
            else:
                out = tuple(found[i] or (not strong and reach[i] > n - 1) for i in pos)
        else:
            every = [all(a[j] for j in inside[i]) for i in pos]
            out = tuple(every[i] and (not strong or reach[i] <= n - 1) for i in pos)
    else:
        raise TypeError(f"unknown formula node {f!r}")
    memo[f] = out
    return out
