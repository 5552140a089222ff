"""LTLf to a minimal DFA: formula progression over a monotone DNF, then Moore minimisation.

How it works (see ``docs/design.md`` for the longer story):

1. The formula is simplified and put in negation normal form. Every subformula gets an integer id.
2. ``unfold(f)`` rewrites ``f`` by the expansion laws (``a U b = b | (a & X[!](a U b))``,
   ``G a = a & X(G a)`` ...) as a multi-terminal BDD over the formula's atoms (a fixed order). Its
   terminals are *leaves* ``(next, end)``: what the rest of the trace must satisfy if it goes on,
   and whether it may end here. ``&`` and ``|`` are BDD ``apply`` operations that combine leaves.
3. ``next`` is a positive Boolean combination of obligations (subformulas), kept as the antichain
   of its minimal true sets. In negation normal form every such combination is monotone, and a
   monotone function has exactly one such antichain, so equal states get equal keys and the
   construction terminates. A leaf is exactly a DFA state: the state after a letter.
4. The transition BDD of a state is the disjunction, over its obligation sets, of the conjunction
   of their unfoldings; its terminals are the successor states. Edge labels are therefore
   symbolic: nothing is enumerated over atoms a state does not test.
5. Moore's partition refinement, with BDD signatures, gives the minimal complete DFA.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable

from ltlshield.errors import AutomatonTooLargeError
from ltlshield.normal import nnf, simplify
from ltlshield.syntax import (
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
    bounded,
)

__all__ = ["BDD", "RawDFA", "build_minimal_dfa"]

# A state: antichain of obligation sets (frozenset of frozensets of subformula ids)
StateKey = frozenset[frozenset[int]]


class BDD:
    """A table of hash-consed multi-terminal BDD nodes.

    A reference is an ``int``: ``r >= 0`` is an internal node (``var[r]``, ``lo[r]``, ``hi[r]``),
    ``r < 0`` is the terminal ``~r``. Structurally equal functions get the same reference.
    """

    __slots__ = ("_unique", "hi", "lo", "var")

    def __init__(self) -> None:
        self.var: list[int] = []
        self.lo: list[int] = []
        self.hi: list[int] = []
        self._unique: dict[tuple[int, int, int], int] = {}

    def mk(self, var: int, lo: int, hi: int) -> int:
        if lo == hi:
            return lo
        key = (var, lo, hi)
        ref = self._unique.get(key)
        if ref is None:
            ref = len(self.var)
            self.var.append(var)
            self.lo.append(lo)
            self.hi.append(hi)
            self._unique[key] = ref
        return ref

    def relabel(self, root: int, leaf: list[int], memo: dict[int, int]) -> int:
        """The BDD of ``root`` with terminal ``t`` replaced by terminal ``leaf[t]``."""
        if root < 0:
            return ~leaf[~root]
        got = memo.get(root)
        if got is None:
            got = self.mk(
                self.var[root],
                self.relabel(self.lo[root], leaf, memo),
                self.relabel(self.hi[root], leaf, memo),
            )
            memo[root] = got
        return got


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


Leaf = tuple[StateKey, bool]


class _Builder:
    """Progression of one formula. All state lives here, for the duration of one compile.

    ``unfold(f)`` is a multi-terminal BDD over the atoms whose terminals are *leaves*: a leaf
    ``(next, end)`` says what the rest of the trace must satisfy if it goes on (``next``, an
    antichain of obligation sets) and whether the trace may end here (``end``). A leaf is exactly a
    DFA state, so the terminals of a state's transition BDD are its successors.
    """

    def __init__(self, formula: Formula, atoms: tuple[Atom, ...], bdd: BDD) -> None:
        self.var_of = {a: i for i, a in enumerate(atoms)}
        self.bdd = bdd
        self.ids: dict[Formula, int] = {}
        self.nodes: list[Formula] = []
        self.leaves: list[Leaf] = []
        self._leaf_ids: dict[Leaf, int] = {}
        self._unfold: dict[int, int] = {}
        self._conj: dict[frozenset[int], int] = {}
        self._and: dict[tuple[int, int], int] = {}
        self._or: dict[tuple[int, int], int] = {}
        self.true_id = self.intern(Const(True))
        self.bottom = self.leaf((frozenset(), False))  # no continuation, may not end: false
        self.top = self.leaf((frozenset({frozenset()}), True))  # anything goes: true
        self.root = self.intern(formula)

    def intern(self, f: Formula) -> int:
        got = self.ids.get(f)
        if got is None:
            got = len(self.nodes)
            self.ids[f] = got
            self.nodes.append(f)
        return got

    def leaf(self, value: Leaf) -> int:
        """The BDD reference of a terminal (interned: equal leaves, equal references)."""
        got = self._leaf_ids.get(value)
        if got is None:
            got = len(self.leaves)
            self._leaf_ids[value] = got
            self.leaves.append(value)
        return ~got

    # -- BDD operations ---------------------------------------------------------------------

    def _apply(self, u: int, v: int, conj: bool) -> int:
        zero, one = (self.bottom, self.top) if conj else (self.top, self.bottom)
        if u == zero or v == zero:
            return zero
        if u == one:
            return v
        if v == one or u == v:
            return u
        if u > v:
            u, v = v, u  # commutative: one memo entry per pair
        memo = self._and if conj else self._or
        got = memo.get((u, v))
        if got is not None:
            return got
        bdd = self.bdd
        if u < 0 and v < 0:
            (n1, e1), (n2, e2) = self.leaves[~u], self.leaves[~v]
            if conj:
                got = self.leaf((_antichain(a | b for a in n1 for b in n2), e1 and e2))
            else:
                got = self.leaf((_antichain(n1 | n2), e1 or e2))
        else:
            vu = bdd.var[u] if u >= 0 else 1 << 30
            vv = bdd.var[v] if v >= 0 else 1 << 30
            var = min(vu, vv)
            ulo, uhi = (bdd.lo[u], bdd.hi[u]) if vu == var else (u, u)
            vlo, vhi = (bdd.lo[v], bdd.hi[v]) if vv == var else (v, v)
            got = bdd.mk(var, self._apply(ulo, vlo, conj), self._apply(uhi, vhi, conj))
        memo[(u, v)] = got
        return got

    def conj(self, u: int, v: int) -> int:
        return self._apply(u, v, True)

    def disj(self, u: int, v: int) -> int:
        return self._apply(u, v, False)

    def obligation(self, f: Formula, strong: bool) -> int:
        """``X f`` (``strong=False``) or ``X[!] f`` as a leaf."""
        i = self.intern(f)
        # X[!] true only says "a next step exists": no obligation needed. X false is kept: it
        # holds exactly at the last step, and its obligation leads to the dead state.
        nxt = frozenset() if i == self.true_id else frozenset((i,))
        return self.leaf((frozenset((nxt,)), not strong))

    def unfold(self, i: int) -> int:
        got = self._unfold.get(i)
        if got is None:
            got = self._unfold_node(self.nodes[i])
            self._unfold[i] = got
        return got

    def _u(self, f: Formula) -> int:
        return self.unfold(self.intern(f))

    def _unfold_node(self, f: Formula) -> int:
        if isinstance(f, Const):
            return self.top if f.value else self.bottom
        if isinstance(f, Atom):
            return self.bdd.mk(self.var_of[f], self.bottom, self.top)
        if isinstance(f, Not):  # NNF: only atoms are negated
            assert isinstance(f.arg, Atom)
            return self.bdd.mk(self.var_of[f.arg], self.top, self.bottom)
        if isinstance(f, And):
            out = self.top
            for a in f.args:
                out = self.conj(out, self._u(a))
            return out
        if isinstance(f, Or):
            out = self.bottom
            for a in f.args:
                out = self.disj(out, self._u(a))
            return out
        if isinstance(f, Next):
            return self.obligation(f.arg, False)
        if isinstance(f, StrongNext):
            return self.obligation(f.arg, True)
        if isinstance(f, Bounded):  # F[lo..hi] a = X[lo] (a | X F[0..hi-lo-1] a), nexts as f's
            if f.lo > 0:
                return self.obligation(f.shifted(), f.strong)
            if f.hi is None:
                return self._u(bounded(type(f), f.arg, 0, None))
            now = self._u(f.arg)
            if f.hi == 0:
                return now
            rest = self.obligation(bounded(type(f), f.arg, 0, f.hi - 1, strong=f.strong), f.strong)
            return self.disj(now, rest) if isinstance(f, BoundedFinally) else self.conj(now, rest)
        if isinstance(f, Finally):  # F a = a | X[!] F a
            return self.disj(self._u(f.arg), self.obligation(f, True))
        if isinstance(f, Globally):  # G a = a & X G a
            return self.conj(self._u(f.arg), self.obligation(f, False))
        if isinstance(f, Until):  # a U b = b | (a & X[!](a U b))
            return self.disj(self._u(f.right), self.conj(self._u(f.left), self.obligation(f, True)))
        if isinstance(f, WeakUntil):  # a W b = b | (a & X(a W b))
            return self.disj(
                self._u(f.right), self.conj(self._u(f.left), self.obligation(f, False))
            )
        if isinstance(f, Release):  # a R b = b & (a | X(a R b))
            return self.conj(
                self._u(f.right), self.disj(self._u(f.left), self.obligation(f, False))
            )
        if isinstance(f, StrongRelease):  # a M b = b & (a | X[!](a M b))
            return self.conj(self._u(f.right), self.disj(self._u(f.left), self.obligation(f, True)))
        raise TypeError(f"unexpected node in negation normal form: {f!r}")

    def transitions(self, state: StateKey) -> int:
        """The transition BDD of a state: the disjunction over its obligation sets of their
        conjunctions. Its terminals are the successor states (leaves)."""
        out = self.bottom
        for obligations in state:
            got = self._conj.get(obligations)
            if got is None:
                got = self.top
                for i in sorted(obligations):
                    got = self.conj(got, self.unfold(i))
                self._conj[obligations] = got
            out = self.disj(out, got)
        return out


def _antichain(sets: Iterable[frozenset[int]]) -> StateKey:
    ordered = sorted(set(sets), key=len)
    kept: list[frozenset[int]] = []
    for s in ordered:
        if not any(k <= s for k in kept):
            kept.append(s)
    return frozenset(kept)


def build_minimal_dfa(formula: Formula, *, max_states: int | None = None) -> RawDFA:
    """Compile ``formula`` to its minimal complete DFA over its atoms (finite non-empty traces).

    Raises:
        AutomatonTooLargeError: more than ``max_states`` states were explored (before
            minimisation).
    """
    prepared = nnf(simplify(formula))
    atoms = tuple(sorted(formula.atoms(), key=str))
    bdd = BDD()
    builder = _Builder(prepared, atoms, bdd)
    # DFA states are leaves; explore them breadth-first from the initial one.
    initial = ~builder.leaf((frozenset({frozenset({builder.root})}), False))
    roots: list[int] = []
    by_next: dict[StateKey, int] = {}
    q = 0
    while q < len(builder.leaves):  # leaves grow while we explore
        if max_states is not None and q >= max_states:
            raise AutomatonTooLargeError(
                f"compiling {formula} explored more than {max_states:,} states; "
                "raise max_states, or split the formula into several clauses"
            )
        nxt, _ = builder.leaves[q]
        root = by_next.get(nxt)
        if root is None:
            root = builder.transitions(nxt)
            by_next[nxt] = root
        roots.append(root)
        q += 1
    accepting = [end for _, end in builder.leaves]
    return _minimise(atoms, initial, accepting, roots, bdd)


def _minimise(
    atoms: tuple[Atom, ...], initial: int, accepting: list[bool], roots: list[int], bdd: BDD
) -> RawDFA:
    n = len(roots)
    block = [1 if a else 0 for a in accepting]
    num_blocks = len(set(block))
    while True:
        memo: dict[int, int] = {}
        sig_index: dict[tuple[int, int], int] = {}
        new_block = []
        for q in range(n):
            sig = (block[q], bdd.relabel(roots[q], block, memo))
            new_block.append(sig_index.setdefault(sig, len(sig_index)))
        block = new_block
        if len(sig_index) == num_blocks:
            break
        num_blocks = len(sig_index)

    # Renumber blocks in breadth-first order from the initial state, for stable output.
    order: dict[int, int] = {block[initial]: 0}
    rep: dict[int, int] = {block[initial]: initial}
    queue = deque([initial])
    while queue:
        q = queue.popleft()
        for t in terminals(bdd, roots[q]):
            b = block[t]
            if b not in order:
                order[b] = len(order)
                rep[b] = t
                queue.append(t)
    leaf = [order.get(block[q], 0) for q in range(n)]
    out = BDD()
    copy_memo: dict[int, int] = {}
    new_roots: list[int] = [0] * len(order)
    new_acc: list[bool] = [False] * len(order)
    for b, new_id in order.items():
        q = rep[b]
        new_roots[new_id] = _copy(bdd, out, roots[q], leaf, copy_memo)
        new_acc[new_id] = accepting[q]
    return RawDFA(atoms, 0, new_acc, new_roots, out)


def terminals(bdd: BDD, root: int) -> list[int]:
    """The terminals reachable from ``root`` (a state's successors), sorted."""
    seen: set[int] = set()
    out: list[int] = []
    stack = [root]
    while stack:
        r = stack.pop()
        if r in seen:
            continue
        seen.add(r)
        if r < 0:
            out.append(~r)
        else:
            stack.append(bdd.hi[r])
            stack.append(bdd.lo[r])
    return sorted(out)


def _copy(src: BDD, dst: BDD, root: int, leaf: list[int], memo: dict[int, int]) -> int:
    if root < 0:
        return ~leaf[~root]
    got = memo.get(root)
    if got is None:
        got = dst.mk(
            src.var[root],
            _copy(src, dst, src.lo[root], leaf, memo),
            _copy(src, dst, src.hi[root], leaf, memo),
        )
        memo[root] = got
    return got
