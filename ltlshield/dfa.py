"""Raw DFA tables and the operations on them: Moore minimisation and the synchronous product.

A raw DFA is the compiler's output before :class:`~ltlshield.automaton.Automaton` wraps it:
states ``0 .. n-1``, one multi-terminal BDD per state over the atoms (terminals are successor
states), and an acceptance bit per state. Two raw DFAs over the same atom tuple share variable
numbers, so their product is a BDD ``apply`` per pair of states.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable
from typing import Protocol

from ltlshield.bdd import BDD, copy, terminals
from ltlshield.syntax import Atom

__all__ = ["Budget", "RawDFA", "TooManyStates", "explore", "minimise", "product"]


class Budget(Protocol):
    """What the operations report their work to (the compiler's bounds)."""

    limit: float  # the most states one exploration may reach

    def states(self, explored: int) -> None: ...

    def clock(self) -> None: ...


class RawDFA:
    """The minimal DFA as plain tables (the :class:`~ltlshield.automaton.Automaton` wraps it)."""

    __slots__ = ("accepting", "atoms", "bdd", "initial", "roots")

    def __init__(
        self,
        atoms: tuple[Atom, ...],
        initial: int,
        accepting: list[bool],
        roots: list[int],
        bdd: BDD,
    ) -> None:
        self.atoms = atoms
        self.initial = initial
        self.accepting = accepting
        self.roots = roots
        self.bdd = bdd


class TooManyStates(Exception):
    """An exploration passed its cap (the caller then tries another construction)."""


def explore(
    initial: int,
    transitions: Callable[[int], int],
    bdd: BDD,
    budget: Budget,
    *,
    cap: int | None = None,
) -> tuple[list[int], dict[int, int], dict[int, list[int]]]:
    """The states reachable from ``initial``, breadth-first: ``transitions(q)`` is the root of
    state ``q``'s transition BDD in ``bdd``, whose terminals are its successors.

    Returns the states (``initial`` first), each one's root and its sorted successors. Past
    ``cap`` states, or the budget's ``max_states`` if lower, raises :class:`TooManyStates`: a
    capped exploration is a first try, and only an uncapped one reports the budget.
    """
    limit = float("inf") if cap is None else min(cap, budget.limit)
    states = [initial]
    roots: dict[int, int] = {}
    succ: dict[int, list[int]] = {}
    succ_of: dict[int, list[int]] = {}  # by root: states of equal transitions share it
    seen = {initial}
    for q in states:  # states grow while we explore
        if len(states) % 64 == 0:
            budget.clock()
        root = roots[q] = transitions(q)
        got = succ_of.get(root)
        if got is None:
            got = succ_of[root] = terminals(bdd, root)
        succ[q] = got
        for t in got:
            if t not in seen:
                seen.add(t)
                states.append(t)
                if len(states) > limit:
                    raise TooManyStates
                if cap is None:
                    budget.states(len(states))
    return states, roots, succ


def product(a: RawDFA, b: RawDFA, *, conj: bool, budget: Budget) -> RawDFA:
    """The minimal DFA of the intersection (``conj``) or union of two DFAs over the same atoms.

    Only pairs reachable from the initial pair are built; a pair's transition BDD is the apply
    of its two states' BDDs, its terminals are pairs.
    """
    bdd = BDD()
    pair_id: dict[tuple[int, int], int] = {}
    pairs: list[tuple[int, int]] = []
    memo: dict[tuple[int, int], int] = {}
    av, alo, ahi = a.bdd.var, a.bdd.lo, a.bdd.hi
    bv, blo, bhi = b.bdd.var, b.bdd.lo, b.bdd.hi
    none = 1 << 30

    def pid(p: int, q: int) -> int:
        got = pair_id.get((p, q))
        if got is None:
            got = pair_id[(p, q)] = len(pairs)
            pairs.append((p, q))
        return got

    def apply(ra: int, rb: int) -> int:  # iterative: one frame per variable could be too deep
        tasks = [(ra, rb, -1)]
        out: list[int] = []
        while tasks:
            u, v, x = tasks.pop()
            if x >= 0:
                h = out.pop()
                got = memo[(u, v)] = bdd.mk(x, out.pop(), h)
                out.append(got)
                continue
            if u < 0 and v < 0:
                out.append(~pid(~u, ~v))
                continue
            known = memo.get((u, v))
            if known is not None:
                out.append(known)
                continue
            xu = av[u] if u >= 0 else none
            xv = bv[v] if v >= 0 else none
            x = xu if xu < xv else xv
            tasks.append((u, v, x))
            tasks.append((ahi[u] if xu == x else u, bhi[v] if xv == x else v, -1))
            tasks.append((alo[u] if xu == x else u, blo[v] if xv == x else v, -1))
        return out[-1]

    def transitions(s: int) -> int:
        p, q = pairs[s]
        return apply(a.roots[p], b.roots[q])

    states, roots, succ = explore(pid(a.initial, b.initial), transitions, bdd, budget)
    both = [(a.accepting[p], b.accepting[q]) for p, q in pairs]
    accepting = [x and y if conj else x or y for x, y in both]
    return minimise(a.atoms, states, accepting, roots, succ, bdd, budget)


def minimise(
    atoms: tuple[Atom, ...],
    states: list[int],
    accepting: list[bool],
    roots: dict[int, int],
    succ: dict[int, list[int]],
    bdd: BDD,
    budget: Budget,
) -> RawDFA:
    """Moore refinement over ``states`` (leaf ids; the first is initial), then the quotient
    renumbered breadth-first from the initial state."""
    block = [1 if a else 0 for a in accepting]  # by leaf id; only those of states are read
    num_blocks = len({block[q] for q in states})
    while True:
        budget.clock()
        memo: dict[int, int] = {}
        sig_index: dict[tuple[int, int], int] = {}
        new_block = list(block)
        for k, q in enumerate(states):
            if k % 1024 == 1023:
                budget.clock()
            sig = (block[q], bdd.relabel(roots[q], block, memo))
            new_block[q] = sig_index.setdefault(sig, len(sig_index))
        block = new_block
        if len(sig_index) == num_blocks:
            break
        num_blocks = len(sig_index)

    # Renumber blocks in breadth-first order from the initial state, for stable output.
    initial = states[0]
    order: dict[int, int] = {block[initial]: 0}
    rep: dict[int, int] = {block[initial]: initial}
    queue = deque([initial])
    while queue:
        q = queue.popleft()
        for t in succ[q]:
            b = block[t]
            if b not in order:
                order[b] = len(order)
                rep[b] = t
                queue.append(t)
    leaf = [order.get(b, 0) for b in block]
    out = BDD()
    copy_memo: dict[int, int] = {}
    new_roots: list[int] = [0] * len(order)
    new_acc: list[bool] = [False] * len(order)
    for b, new_id in order.items():
        q = rep[b]
        new_roots[new_id] = copy(bdd, out, roots[q], leaf, copy_memo)
        new_acc[new_id] = accepting[q]
    return RawDFA(atoms, 0, new_acc, new_roots, out)
