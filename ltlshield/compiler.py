"""LTLf to a minimal DFA: formula progression over a monotone DNF, then Moore minimisation.

How it works (see ``docs/design.md`` for the longer story):

1. The formula is simplified and put in negation normal form. Every subformula gets an integer id.
2. ``unfold(f)`` rewrites ``f`` as a disjunction of *terms*: a term is a conjunction of literals
   about the current step and of *obligations* about the next step, plus a flag saying whether some
   obligation is a strong next (``X[!]``). The usual expansion laws do this, e.g.
   ``a U b = b | (a & X[!](a U b))`` and ``G a = a & X(G a)``.
3. A DFA state is a positive Boolean combination of obligations, kept as the antichain of its
   minimal true sets. In negation normal form every state is monotone in its obligations, and a
   monotone function has exactly one such antichain, so equal states get equal keys and the
   construction terminates. A state also carries one bit: whether the prefix read so far is
   accepted (the trace may end after any step).
4. The transition function of a state is a multi-terminal BDD over the formula's atoms (a fixed
   order), built by Shannon expansion on the atoms that its terms actually test. Edge labels are
   therefore symbolic: nothing is enumerated over atoms a state does not look at.
5. Moore's partition refinement, with BDD signatures, gives the minimal complete DFA.
"""

from __future__ import annotations

from collections.abc import Iterable

from ltlshield.normal import nnf, simplify
from ltlshield.syntax import (
    And,
    Atom,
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

__all__ = ["BDD", "RawDFA", "build_minimal_dfa"]

# A term: (positive literals bitmask, negative literals bitmask, next obligations, strong flag)
Term = tuple[int, int, frozenset[int], bool]
Dnf = tuple[Term, ...]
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


class _Builder:
    """Progression of one formula. All state lives here, for the duration of one compile."""

    def __init__(self, formula: Formula, atoms: tuple[Atom, ...]) -> None:
        self.var_of = {a: i for i, a in enumerate(atoms)}
        self.ids: dict[Formula, int] = {}
        self.nodes: list[Formula] = []
        self._unfold: dict[int, Dnf] = {}
        self._conj: dict[frozenset[int], Dnf] = {}
        self.true_id = self.intern(Const(True))
        self.root = self.intern(formula)

    def intern(self, f: Formula) -> int:
        got = self.ids.get(f)
        if got is None:
            got = len(self.nodes)
            self.ids[f] = got
            self.nodes.append(f)
        return got

    # -- DNF algebra ------------------------------------------------------------------------

    @staticmethod
    def reduce(terms: Iterable[Term]) -> Dnf:
        """Drop inconsistent terms and terms absorbed by weaker ones."""
        uniq = sorted(
            {t for t in terms if not (t[0] & t[1])},
            key=lambda t: (bin(t[0]).count("1") + bin(t[1]).count("1") + len(t[2]), t[3]),
        )
        kept: list[Term] = []
        for t in uniq:
            pos, neg, nxt, strong = t
            if any(
                (k[0] & ~pos) == 0 and (k[1] & ~neg) == 0 and k[2] <= nxt and (strong or not k[3])
                for k in kept
            ):
                continue
            kept.append(t)
        return tuple(kept)

    def product(self, a: Dnf, b: Dnf) -> Dnf:
        return self.reduce(
            (x[0] | y[0], x[1] | y[1], x[2] | y[2], x[3] or y[3]) for x in a for y in b
        )

    def obligation(self, f: Formula, strong: bool) -> Dnf:
        # X[!] true only says "a next step exists": the flag carries it, no obligation is needed.
        # X false is kept: it holds exactly at the last step, and its obligation is the dead state.
        i = self.intern(f)
        nxt = frozenset() if i == self.true_id else frozenset((i,))
        return ((0, 0, nxt, strong),)

    def unfold(self, i: int) -> Dnf:
        got = self._unfold.get(i)
        if got is None:
            got = self._unfold_node(self.nodes[i])
            self._unfold[i] = got
        return got

    def _u(self, f: Formula) -> Dnf:
        return self.unfold(self.intern(f))

    def _unfold_node(self, f: Formula) -> Dnf:
        if isinstance(f, Const):
            return ((0, 0, frozenset(), False),) if f.value else ()
        if isinstance(f, Atom):
            return ((1 << self.var_of[f], 0, frozenset(), False),)
        if isinstance(f, Not):  # NNF: only atoms are negated
            assert isinstance(f.arg, Atom)
            return ((0, 1 << self.var_of[f.arg], frozenset(), False),)
        if isinstance(f, And):
            out: Dnf = ((0, 0, frozenset(), False),)
            for a in f.args:
                out = self.product(out, self._u(a))
            return out
        if isinstance(f, Or):
            return self.reduce(t for a in f.args for t in self._u(a))
        if isinstance(f, Next):
            return self.obligation(f.arg, False)
        if isinstance(f, StrongNext):
            return self.obligation(f.arg, True)
        if isinstance(f, Finally):  # F a = a | X[!] F a
            return self.reduce(self._u(f.arg) + self.obligation(f, True))
        if isinstance(f, Globally):  # G a = a & X G a
            return self.product(self._u(f.arg), self.obligation(f, False))
        if isinstance(f, Until):  # a U b = b | (a & X[!](a U b))
            return self.reduce(
                self._u(f.right) + self.product(self._u(f.left), self.obligation(f, True))
            )
        if isinstance(f, WeakUntil):  # a W b = b | (a & X(a W b))
            return self.reduce(
                self._u(f.right) + self.product(self._u(f.left), self.obligation(f, False))
            )
        if isinstance(f, Release):  # a R b = b & (a | X(a R b))
            return self.product(
                self._u(f.right), self.reduce(self._u(f.left) + self.obligation(f, False))
            )
        if isinstance(f, StrongRelease):  # a M b = b & (a | X[!](a M b))
            return self.product(
                self._u(f.right), self.reduce(self._u(f.left) + self.obligation(f, True))
            )
        raise TypeError(f"unexpected node in negation normal form: {f!r}")

    def state_terms(self, state: StateKey) -> Dnf:
        """The DNF of a state: the union over its obligation sets of their conjunctions."""
        terms: list[Term] = []
        for conj in state:
            got = self._conj.get(conj)
            if got is None:
                got = ((0, 0, frozenset(), False),)
                for i in sorted(conj):
                    got = self.product(got, self.unfold(i))
                self._conj[conj] = got
            terms.extend(got)
        return self.reduce(terms)


def _antichain(sets: Iterable[frozenset[int]]) -> StateKey:
    ordered = sorted(set(sets), key=len)
    kept: list[frozenset[int]] = []
    for s in ordered:
        if not any(k <= s for k in kept):
            kept.append(s)
    return frozenset(kept)


def build_minimal_dfa(formula: Formula) -> RawDFA:
    """Compile ``formula`` to its minimal complete DFA over its atoms (finite non-empty traces)."""
    prepared = nnf(simplify(formula))
    atoms = tuple(sorted(formula.atoms(), key=str))
    builder = _Builder(prepared, atoms)
    bdd = BDD()

    # ---- subset-free progression: explore (state, accepted-so-far) pairs -------------------
    index: dict[tuple[StateKey, bool], int] = {}
    keys: list[tuple[StateKey, bool]] = []
    roots_by_state: dict[StateKey, int] = {}

    def state_id(key: tuple[StateKey, bool]) -> int:
        got = index.get(key)
        if got is None:
            got = len(keys)
            index[key] = got
            keys.append(key)
        return got

    initial = state_id((frozenset({frozenset({builder.root})}), False))
    root_of: list[int] = []
    todo = 0
    while todo < len(keys):
        skey, _ = keys[todo]
        todo += 1
        root = roots_by_state.get(skey)
        if root is None:
            root = _transition_bdd(builder, bdd, builder.state_terms(skey), state_id)
            roots_by_state[skey] = root
        root_of.append(root)
    accepting = [acc for _, acc in keys]
    return _minimise(atoms, initial, accepting, root_of, bdd)


def _transition_bdd(builder: _Builder, bdd: BDD, terms: Dnf, state_id) -> int:  # type: ignore[no-untyped-def]
    memo: dict[tuple[tuple[int, ...], int], int] = {}

    def leaf(chosen: tuple[int, ...]) -> int:
        nexts = _antichain(terms[i][2] for i in chosen)
        end = any(not terms[i][3] for i in chosen)
        return ~state_id((nexts, end))

    def build(chosen: tuple[int, ...], level: int) -> int:
        key = (chosen, level)
        got = memo.get(key)
        if got is not None:
            return got
        tested = 0
        for i in chosen:
            tested |= terms[i][0] | terms[i][1]
        tested &= ~((1 << level) - 1)
        if not tested:
            got = leaf(chosen)
        else:
            var = (tested & -tested).bit_length() - 1
            bit = 1 << var
            hi = tuple(i for i in chosen if not terms[i][1] & bit)
            lo = tuple(i for i in chosen if not terms[i][0] & bit)
            got = bdd.mk(var, build(lo, var + 1), build(hi, var + 1))
        memo[key] = got
        return got

    return build(tuple(range(len(terms))), 0)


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
    queue = [initial]
    while queue:
        q = queue.pop(0)
        for t in _terminals(bdd, roots[q]):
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


def _terminals(bdd: BDD, root: int) -> list[int]:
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
