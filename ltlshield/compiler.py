"""LTLf to a minimal DFA: formula progression over a monotone DNF, then Moore minimisation.

How it works (see ``docs/design.md`` for the longer story):

1. The formula is simplified, put in negation normal form and rewritten by the finite-trace laws
   of :mod:`ltlshield.finite` (``G F f`` and ``F G f`` are conditions on the last step). Every
   subformula gets an integer id.
2. ``unfold(f)`` rewrites ``f`` by the expansion laws (``a U b = b | (a & X[!](a U b))``,
   ``G a = a & X(G a)`` ...) as a multi-terminal BDD over the formula's atoms (a fixed order). Its
   terminals are *leaves* ``(next, end)``: what the rest of the trace must satisfy if it goes on,
   and whether it may end here. ``&`` and ``|`` are BDD ``apply`` operations that combine leaves.
3. ``next`` is a positive Boolean combination of obligations (subformulas), kept as a DNF: a set
   of obligation sets without supersets (:mod:`ltlshield.obligations`). Where obligations nest,
   syntactic implication (:mod:`ltlshield.implication`) also removes the sets and obligations
   others imply, so ``F(p & F q) | F q`` is kept as ``F q``. The construction terminates because
   obligations are subformulas. A leaf is exactly a DFA state.
4. The transition BDD of a state is the disjunction, over its obligation sets, of the conjunction
   of their unfoldings; its terminals are the successor states. Only states reachable from the
   initial one are explored. Edge labels are symbolic: nothing is enumerated over atoms a state
   does not test.
5. Moore's partition refinement, with BDD signatures, gives the minimal complete DFA
   (:mod:`ltlshield.dfa`).

The strategy (:func:`_build`): directly while the automaton stays small; with pruning by
implication once it passes ``PLAIN_STATES``; a conjunction or disjunction that passes
``DIRECT_STATES`` as the product of its operands' minimal DFAs. BDD operations recurse one frame
per variable up to ``RECURSION_ATOMS`` atoms and are iterative past it, and long conjunctions are
combined as balanced trees, so thousands of conjoined clauses compile in time close to linear.
``max_states`` and ``timeout`` bound the work; exceeding either raises an error that names it.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence

from ltlshield.bdd import BDD
from ltlshield.dfa import RawDFA, TooManyStates, explore, minimise, product
from ltlshield.errors import AutomatonTooLargeError, CompileTimeoutError
from ltlshield.finite import finite_rewrite
from ltlshield.normal import nnf, simplify
from ltlshield.obligations import Obligations, StateKey
from ltlshield.printer import to_string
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

__all__ = ["build_minimal_dfa", "prepare"]

Leaf = tuple[StateKey, bool]

_CHECK_EVERY = 256  # leaf combinations between two looks at the clock
RECURSION_ATOMS = 200  # formulas with more atoms use the iterative BDD operations


class _Budget:
    """The bounds of one compilation: explored states and wall-clock time."""

    __slots__ = ("deadline", "formula", "limit", "max_states", "timeout")

    def __init__(self, formula: Formula, max_states: int | None, timeout: float | None) -> None:
        self.formula = formula
        self.max_states = max_states
        self.limit = max_states if max_states is not None else float("inf")
        self.timeout = timeout
        self.deadline = None if timeout is None else time.monotonic() + timeout

    def _name(self) -> str:
        text = to_string(self.formula)
        return text if len(text) <= 80 else text[:77] + "..."

    def states(self, explored: int) -> None:
        if explored > self.limit:
            raise AutomatonTooLargeError(
                f"compiling {self._name()} explored more than {self.max_states:,} states; "
                "raise max_states (ltlshield check --max-states), or split the formula into "
                "several clauses"
            )

    def clock(self) -> None:
        if self.deadline is not None and time.monotonic() > self.deadline:
            raise CompileTimeoutError(
                f"compiling {self._name()} took longer than {self.timeout:g} s; raise timeout "
                "(ltlshield check --timeout), or split the formula into several clauses"
            )


class _Builder:
    """Progression of one formula. All state lives here, for the duration of one compile.

    ``unfold(f)`` is a multi-terminal BDD over the atoms whose terminals are *leaves*: a leaf
    ``(next, end)`` says what the rest of the trace must satisfy if it goes on (``next``, a DNF
    of obligation sets) and whether the trace may end here (``end``). A leaf is exactly a DFA
    state, so the terminals of a state's transition BDD are its successors.
    """

    def __init__(
        self, formula: Formula, atoms: tuple[Atom, ...], bdd: BDD, budget: _Budget, *, prune: bool
    ) -> None:
        self.var_of = {a: i for i, a in enumerate(atoms)}
        # Recursion in BDD operations goes one frame per variable: past this many atoms the
        # iterative versions are used, whatever Python's recursion limit.
        self._apply = self._apply_iter if len(atoms) > RECURSION_ATOMS else self._apply_rec
        self.bdd = bdd
        self.budget = budget
        self.steps = 0
        self.ids: dict[Formula, int] = {}
        self.nodes: list[Formula] = []
        self.leaves: list[Leaf] = []
        self._leaf_ids: dict[Leaf, int] = {}
        self._unfold: dict[int, int] = {}
        self._conj: dict[frozenset[int], int] = {}
        self._transitions: dict[StateKey, int] = {}
        self._and: dict[tuple[int, int], int] = {}
        self._or: dict[tuple[int, int], int] = {}
        self.true_id = self.intern(Const(True))
        self.bottom = self.leaf((frozenset(), False))  # no continuation, may not end: false
        self.top = self.leaf((frozenset({frozenset()}), True))  # anything goes: true
        self.obligations = Obligations(self.nodes, self.ids, prune=prune)
        self.root = self.intern(formula)
        self.obligations.register(self.root)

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

    def _combine(self, u: int, v: int, conj: bool) -> int:
        """Two leaves (``u < v < 0``) combined: the product (``conj``) or union of their DNFs."""
        self.steps += 1
        if self.steps % _CHECK_EVERY == 0:
            self.budget.clock()
        (n1, e1), (n2, e2) = self.leaves[~u], self.leaves[~v]
        if conj:
            return self.leaf((self.obligations.dnf([a | b for a in n1 for b in n2]), e1 and e2))
        return self.leaf((self.obligations.dnf(n1 | n2), e1 or e2))

    def _apply_rec(self, u: int, v: int, conj: bool) -> int:
        """``u & v`` (``conj``) or ``u | v``, combining leaves; recursive, one frame per
        variable (used while the formula has few atoms: it is the faster of the two)."""
        zero, one = (self.bottom, self.top) if conj else (self.top, self.bottom)
        if u == zero or v == zero:
            return zero
        if u == one:
            return v
        if v == one or u == v:
            return u
        if u > v:
            u, v = v, u
        memo = self._and if conj else self._or
        got = memo.get((u, v))
        if got is not None:
            return got
        if v < 0:
            got = self._combine(u, v, conj)
        else:
            bdd = self.bdd
            vu = bdd.var[u] if u >= 0 else 1 << 30
            vv = bdd.var[v]
            x = min(vu, vv)
            ulo, uhi = (bdd.lo[u], bdd.hi[u]) if vu == x else (u, u)
            vlo, vhi = (bdd.lo[v], bdd.hi[v]) if vv == x else (v, v)
            got = bdd.mk(x, self._apply_rec(ulo, vlo, conj), self._apply_rec(uhi, vhi, conj))
        memo[(u, v)] = got
        return got

    def _apply_iter(self, u0: int, v0: int, conj: bool) -> int:
        """``u & v`` (``conj``) or ``u | v``, combining leaves; iterative, for any number of
        variables."""
        zero, one = (self.bottom, self.top) if conj else (self.top, self.bottom)
        memo = self._and if conj else self._or
        bdd = self.bdd
        var, lo, hi = bdd.var, bdd.lo, bdd.hi
        tasks: list[tuple[int, int, int]] = [(u0, v0, -1)]  # (u, v, -1) to do, (u, v, var) to join
        results: list[int] = []
        push, pop, emit = tasks.append, tasks.pop, results.append
        while tasks:
            u, v, x = pop()
            if x >= 0:
                h = results.pop()
                got = bdd.mk(x, results.pop(), h)
                memo[(u, v)] = got
                emit(got)
                continue
            if u == zero or v == zero:
                emit(zero)
                continue
            if u == one:
                emit(v)
                continue
            if v == one or u == v:
                emit(u)
                continue
            if u > v:
                u, v = v, u
            cached = memo.get((u, v))
            if cached is not None:
                emit(cached)
                continue
            if v < 0:  # both leaves (u < v < 0)
                got = self._combine(u, v, conj)
                memo[(u, v)] = got
                emit(got)
                continue
            if u < 0:  # a leaf and a node: split on the node's variable
                x = var[v]
                push((u, v, x))
                push((u, hi[v], -1))
                push((u, lo[v], -1))
                continue
            vu, vv = var[u], var[v]
            x = vu if vu < vv else vv
            push((u, v, x))
            push((hi[u] if vu == x else u, hi[v] if vv == x else v, -1))
            push((lo[u] if vu == x else u, lo[v] if vv == x else v, -1))
        return results[-1]

    def conj(self, u: int, v: int) -> int:
        return self._apply(u, v, True)

    def disj(self, u: int, v: int) -> int:
        return self._apply(u, v, False)

    def _fold(self, refs: Sequence[int], op: Callable[[int, int], int], unit: int) -> int:
        """``op`` over ``refs`` as a balanced tree: n operands cost n log n, not n squared."""
        if len(refs) <= 8:  # a short list: in order (combining with the unit is free)
            out = unit
            for r in refs:
                out = op(out, r)
            return out
        layer = list(refs)
        while len(layer) > 1:
            nxt = [op(layer[k], layer[k + 1]) for k in range(0, len(layer) - 1, 2)]
            if len(layer) % 2:
                nxt.append(layer[-1])
            layer = nxt
        return layer[0]

    def obligation(self, f: Formula, strong: bool) -> int:
        """``X f`` (``strong=False``) or ``X[!] f`` as a leaf."""
        i = self.intern(f)
        self.obligations.register(i)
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
            return self._fold([self._u(a) for a in f.args], self.conj, self.top)
        if isinstance(f, Or):
            return self._fold([self._u(a) for a in f.args], self.disj, self.bottom)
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
        conjunctions. Its terminals are the successor states (leaves). Memoised: leaves that
        differ only in acceptance move alike."""
        got = self._transitions.get(state)
        if got is None:
            parts = []
            for obligations in state:
                conj = self._conj.get(obligations)
                if conj is None:
                    conj = self._fold(
                        [self.unfold(i) for i in sorted(obligations)], self.conj, self.top
                    )
                    self._conj[obligations] = conj
                parts.append(conj)
            got = self._transitions[state] = self._fold(parts, self.disj, self.bottom)
        return got


def prepare(formula: Formula) -> tuple[Formula, bool]:
    """The formula the construction starts from: simplified, in negation normal form, and,
    where it holds several ``G F g`` / ``F G g``, rewritten by the finite-trace laws of
    :mod:`ltlshield.finite`; and whether a temporal operator of it has another below it."""
    normal = nnf(simplify(formula))
    _, nests, recurrences = _shape(normal)
    if recurrences < 2:  # one G F g alone is two obligations: nothing to merge
        return normal, nests
    rewritten = finite_rewrite(normal)
    if rewritten is normal:
        return normal, nests
    rewritten = simplify(rewritten)
    return rewritten, _shape(rewritten)[1]


#: A formula whose construction passes this many states is built again, relating its
#: obligations by implication (small automata are faster to build without).
PLAIN_STATES = 32
#: A conjunction (disjunction) whose construction passes this many states even so is built
#: instead as the product of its operands' minimal DFAs, minimised after each product.
DIRECT_STATES = 400


def build_minimal_dfa(
    formula: Formula, *, max_states: int | None = None, timeout: float | None = None
) -> RawDFA:
    """Compile ``formula`` to its minimal complete DFA over its atoms (finite non-empty traces).

    Raises:
        AutomatonTooLargeError: more than ``max_states`` states were explored (before
            minimisation), by one construction or product.
        CompileTimeoutError: the compilation took longer than ``timeout`` seconds.
    """
    budget = _Budget(formula, max_states, timeout)
    atoms = tuple(sorted(formula.atoms(), key=str))
    prepared, nests = prepare(formula)
    return _build(prepared, atoms, budget, nests=nests)


def _build(
    f: Formula, atoms: tuple[Atom, ...], budget: _Budget, *, nests: bool | None = None
) -> RawDFA:
    """``f`` directly while that stays small, then with pruning by implication, and an
    ``&``/``|`` by products once even that grows large.

    Most formulas need a few dozen states, where relating obligations costs more than it saves,
    and a formula without a temporal operator inside another has nothing to relate. For large
    automata a state of a conjunction holds every combination of its operands' pending
    obligations, while the product pairs the operands' minimal states, each pair one BDD apply.
    """
    prune = _shape(f)[1] if nests is None else nests
    if prune:
        try:
            return _explore(f, atoms, budget, cap=PLAIN_STATES, prune=False)
        except TooManyStates:
            pass
    if not isinstance(f, And | Or):
        return _explore(f, atoms, budget, cap=None, prune=prune)
    try:
        return _explore(f, atoms, budget, cap=DIRECT_STATES, prune=prune)
    except TooManyStates:
        pass
    # smallest first: the early products, which later ones multiply, stay small
    parts = sorted((_build(a, atoms, budget) for a in f.args), key=lambda d: len(d.roots))
    out = parts[0]
    for part in parts[1:]:
        out = product(out, part, conj=isinstance(f, And), budget=budget)
    return out


_OBLIGING = (Next, StrongNext, Bounded, Finally, Globally, Until, WeakUntil, Release, StrongRelease)


def _shape(f: Formula) -> tuple[bool, bool, int]:
    """One pass over ``f``: whether it holds a temporal operator, whether one has another below
    it, and how many ``G F g`` / ``F G g`` it holds."""
    below = False
    nests = False
    recurrences = 0
    for c in f.children():
        c_below, c_nests, c_rec = _shape(c)
        below = below or c_below
        nests = nests or c_nests
        recurrences += c_rec
    here = isinstance(f, _OBLIGING)
    if here and isinstance(f, Finally | Globally):
        other = Globally if isinstance(f, Finally) else Finally
        recurrences += isinstance(f.arg, other)
    return here or below, nests or (here and below), recurrences


def _explore(
    f: Formula, atoms: tuple[Atom, ...], budget: _Budget, *, cap: int | None, prune: bool
) -> RawDFA:
    """The direct construction: progression from ``f`` (pruning the obligation sets by
    implication, with ``prune``), then minimisation."""
    bdd = BDD()
    builder = _Builder(f, atoms, bdd, budget, prune=prune)
    # DFA states are leaves; explore those reachable from the initial one (the other leaves
    # are partial results of BDD operations).
    initial = ~builder.leaf((frozenset({frozenset({builder.root})}), False))
    states, roots, succ = explore(
        initial, lambda q: builder.transitions(builder.leaves[q][0]), bdd, budget, cap=cap
    )
    accepting = [end for _, end in builder.leaves]
    return minimise(atoms, states, accepting, roots, succ, bdd, budget)
