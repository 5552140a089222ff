"""The obligation sets of a state, kept without redundancy.

A state of the construction is a DNF of obligations (subformulas, by integer id): a set of
obligation sets, the state's continuations. :meth:`Obligations.dnf` keeps no set that is a
superset of another and, once some obligation is known to imply another (syntactic implication,
:mod:`ltlshield.implication`), no set whose conjunction implies another set's and no obligation
implied by another of its set. Which obligations are compared is decided here too: only those
nested in one another, and windows of one operand (:meth:`Obligations.register`).
"""

from __future__ import annotations

from collections.abc import Iterable

from ltlshield.implication import Implication
from ltlshield.syntax import Bounded, Const, Formula

__all__ = ["Obligations", "StateKey"]

#: A state: a DNF of obligations (a frozenset of frozensets of subformula ids).
StateKey = frozenset[frozenset[int]]


class Obligations:
    """The obligations of one compilation and what is known of their implications.

    ``nodes`` and ``ids`` are the compilation's interned subformulas (id to formula and back);
    they are shared with the builder, which adds to them. With ``prune=False`` nothing is
    compared and :meth:`dnf` only drops supersets.
    """

    def __init__(self, nodes: list[Formula], ids: dict[Formula, int], *, prune: bool) -> None:
        self.nodes = nodes
        self.ids = ids
        self.implies = Implication()
        self._prune = prune
        # obligation id -> the obligations it implies (itself included)
        self._up: dict[int, frozenset[int]] = {}
        self._up_of: dict[frozenset[int], frozenset[int]] = {}
        self._reduced: dict[frozenset[int], frozenset[int]] = {}
        self._inside_of: dict[int, frozenset[Formula]] = {}  # obligation -> subformulas
        self._windows: dict[tuple[type, Formula], list[int]] = {}  # bounded ones, by operand
        self._implied = False  # whether any obligation implies another

    def register(self, i: int) -> None:
        """Note obligation ``i`` (and, when pruning, compare it with the known ones)."""
        if i in self._up:
            return
        self._up[i] = frozenset((i,))
        if self._prune:
            self._relate(i)

    def _relate(self, i: int) -> None:
        """Record which known obligations obligation ``i`` implies, and which imply it.

        Only an obligation and the obligations inside it are compared: redundancy comes from
        nesting. Unfolding ``F(p & F q)`` leaves it and ``F q`` pending as two disjuncts, and the
        first implies the second; ``p R (q R r)`` leaves it and ``q R r`` pending together, and
        the first implies the second, which is then dropped from the set; so do the positions of
        a chain of nexts, ``ack | X[!](ack | X[!] ack)`` and ``ack | X[!] ack``.
        """
        f = self.nodes[i]
        if isinstance(f, Bounded):
            self._relate_window(i, f)
            return
        if isinstance(f, Const):
            return
        ids = self.ids
        below = frozenset(g for c in f.children() for g in c.walk())
        pairs = [(i, ids[g]) for g in below if ids.get(g) in self._inside_of]
        pairs += [(j, i) for j, inner in self._inside_of.items() if f in inner]
        self._inside_of[i] = below
        for outer, inner_id in pairs:
            self._compare(outer, inner_id)
            self._compare(inner_id, outer)

    def _relate_window(self, i: int, f: Bounded) -> None:
        """A window (``F[lo..hi] a``) against the other windows of the same operator over the
        same ``a``: unfolding ``G(req -> F[0..9] ack)`` leaves one shifted window pending per
        request, and the tightest makes the others redundant."""
        same = self._windows.setdefault((type(f), f.arg), [])
        for j in same:
            self._compare(i, j)
            self._compare(j, i)
        same.append(i)

    def _compare(self, a: int, b: int) -> None:
        """Record ``a -> b`` when the implication test shows it (caches that read it reset)."""
        if self.implies(self.nodes[a], self.nodes[b]):
            self._up[a] = self._up[a] | {b}
            self._implied = True
            self._up_of.clear()
            self._reduced.clear()

    def _up_set(self, t: frozenset[int]) -> frozenset[int]:
        """Every obligation the conjunction of ``t`` is known to imply."""
        got = self._up_of.get(t)
        if got is None:
            up = self._up
            got = frozenset().union(*(up.get(f, (f,)) for f in t)) if t else t
            self._up_of[t] = got
        return got

    def _reduce(self, s: frozenset[int]) -> frozenset[int]:
        """``s`` without the obligations another of ``s`` implies (the same conjunction)."""
        if len(s) < 2:
            return s
        got = self._reduced.get(s)
        if got is None:
            up = self._up
            kept = [
                g
                for g in s
                if not any(f != g and g in up[f] and (f < g or f not in up[g]) for f in s)
            ]
            got = self._reduced[s] = s if len(kept) == len(s) else frozenset(kept)
        return got

    def dnf(self, sets: Iterable[frozenset[int]]) -> StateKey:
        """The DNF of ``sets`` without redundant sets (and, once some obligation is known to
        imply another, without redundant obligations)."""
        if not self._implied:
            return frozenset(_without_supersets(sorted(set(sets), key=len)))
        kept = _without_supersets(
            sorted({self._reduce(s) for s in sets}, key=lambda s: (len(s), sorted(s)))
        )
        if len(kept) < 2:
            return frozenset(kept)
        # t goes if its conjunction implies another set's; of two equivalent sets the first stays
        ups = [self._up_set(t) for t in kept]
        return frozenset(
            t
            for i, t in enumerate(kept)
            if not any(
                j != i and s <= ups[i] and (j < i or not t <= ups[j]) for j, s in enumerate(kept)
            )
        )


def _without_supersets(ordered: Iterable[frozenset[int]]) -> list[frozenset[int]]:
    """The sets of ``ordered`` (shortest first) that contain no set kept before them."""
    kept: list[frozenset[int]] = []
    for t in ordered:
        if not any(k <= t for k in kept):
            kept.append(t)
    return kept
