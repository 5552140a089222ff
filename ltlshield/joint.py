"""Joint reasoning: can one finite continuation satisfy several clauses at once?

A shield that checks each clause alone can walk into a dead end of the conjunction: after ``p``,
``G(p -> G !q)`` forbids the ``q`` that ``F q`` needs. This module decides the conjunction without
building the product of every clause:

* clauses are grouped by the atoms they share (:func:`groups`); atoms interact when they are equal
  or when one pattern (``visit(*, n5)``) can match the other. Clauses in different groups can pick
  their letters independently, so only a group's product is explored (:class:`Product`), on the
  fly and memoised by the group's shape: groups that differ only in their atoms share one table.
* groups are still tied by the end of the trace: every clause must accept at the same step. Each
  group state has a set of continuation lengths after which it can be accepted (:class:`Lengths`);
  the conjunction is satisfiable iff those sets meet. For most clauses the set is every length from
  the shortest one on (the empty event keeps an accepted group accepted), and the test is free.

Events are arbitrary sets of atoms. A pattern is true when some atom of the event matches it, so an
atom implies every pattern that matches it, and a pattern implies every pattern containing it; a
pattern can always be made true by an atom no clause mentions. Letters that break an implication
are never tried.
"""

from __future__ import annotations

import heapq
from collections import deque
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass
from math import lcm
from typing import TYPE_CHECKING

from ltlshield.errors import ShieldError
from ltlshield.syntax import WILDCARD, Atom

if TYPE_CHECKING:
    from ltlshield.automaton import Cube
    from ltlshield.monitor import Template

__all__ = ["JointBudgetError", "Lengths", "Product", "first_common", "groups", "shape_of"]

FAR = 1 << 30  # the distance of a state from which no continuation is accepted
_WITNESS_BUDGET = 4000  # states a witness search visits before exploring the whole product

State = tuple[int, ...]


class JointBudgetError(ShieldError):
    """A group's product grew past the budget of states (the shield then falls back to
    per-clause answers for it, with a warning)."""


@dataclass(frozen=True, slots=True)
class Lengths:
    """A set of continuation lengths, ultimately periodic.

    ``n`` is in the set iff ``head[n]`` (for ``n < len(head)``), or else
    ``cycle[(n - len(head)) % len(cycle)]``.
    """

    head: tuple[bool, ...]
    cycle: tuple[bool, ...]

    @classmethod
    def from_(cls, first: int) -> Lengths:
        """Every length from ``first`` on (none when ``first`` is :data:`FAR`)."""
        if first >= FAR:
            return cls((), (False,))
        return cls((False,) * first, (True,))

    def __contains__(self, n: object) -> bool:
        assert isinstance(n, int)
        h = len(self.head)
        if n < h:
            return self.head[n]
        return self.cycle[(n - h) % len(self.cycle)]

    @property
    def upward(self) -> int | None:
        """``d`` when the set is every length from ``d`` on (:data:`FAR` when empty), else None."""
        d = self.first()
        if d >= FAR:
            return FAR
        if all(self.head[d:]) and all(self.cycle):
            return d
        return None

    def first(self) -> int:
        """The smallest length, :data:`FAR` for the empty set."""
        for n, ok in enumerate(self.head):
            if ok:
                return n
        for k, ok in enumerate(self.cycle):
            if ok:
                return len(self.head) + k
        return FAR


def first_common(sets: Iterable[Lengths], *, at_least: int = 0, limit: int = 1 << 16) -> int:
    """The smallest length ``>= at_least`` in every set, :data:`FAR` when they do not meet."""
    sets = list(sets)
    if not sets:
        return at_least
    start = max(len(s.head) for s in sets)
    period = 1
    for s in sets:
        period = lcm(period, len(s.cycle))
        if period > limit:
            raise JointBudgetError(f"the clauses' length periods combine to more than {limit}")
    for n in range(at_least, max(start, at_least) + period):
        if all(n in s for s in sets):
            return n
    return FAR


def interacts(a: Atom, b: Atom) -> bool:
    """Some event atom can make both true (they are equal, or one pattern can match the other)."""
    if a == b:
        return True
    if not (a.is_pattern or b.is_pattern) or a.name != b.name or len(a.args) != len(b.args):
        return False
    return all(x == y or WILDCARD in (x, y) for x, y in zip(a.args, b.args, strict=True))


def implies(a: Atom, b: Atom) -> bool:
    """Every event in which ``a`` holds has ``b`` hold too (``b`` is a pattern containing ``a``)."""
    if a == b or not b.is_pattern or a.name != b.name or len(a.args) != len(b.args):
        return False
    return all(y == WILDCARD or x == y for x, y in zip(a.args, b.args, strict=True))


def groups(atom_sets: Sequence[Iterable[Atom]]) -> list[list[int]]:
    """Partition the indices of ``atom_sets`` into groups whose atoms interact, transitively."""
    parent = list(range(len(atom_sets)))

    def find(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    def union(i: int, j: int) -> None:
        ri, rj = find(i), find(j)
        if ri != rj:
            parent[max(ri, rj)] = min(ri, rj)

    owner: dict[Atom, int] = {}
    # atoms by (name, arity), position and value, to find what a pattern can match
    by_value: dict[tuple[str, int, int, str], list[int]] = {}
    by_kind: dict[tuple[str, int], list[tuple[Atom, int]]] = {}
    patterns: list[tuple[Atom, int]] = []
    for i, atoms in enumerate(atom_sets):
        for a in atoms:
            if a in owner:
                union(i, owner[a])
                continue
            owner[a] = i
            by_kind.setdefault((a.name, len(a.args)), []).append((a, i))
            for pos, v in enumerate(a.args):
                by_value.setdefault((a.name, len(a.args), pos, v), []).append(i)
            if a.is_pattern:
                patterns.append((a, i))
    for p, i in patterns:
        key = (p.name, len(p.args))
        concrete = [(pos, v) for pos, v in enumerate(p.args) if v != WILDCARD]
        if concrete:  # candidates share its first fixed argument or have a wildcard there
            pos, v = concrete[0]
            cands = set(by_value.get((*key, pos, v), ())) | set(
                by_value.get((*key, pos, WILDCARD), ())
            )
            for a, j in by_kind[key]:
                if j in cands and find(i) != find(j) and interacts(p, a):
                    union(i, j)
        else:
            for _, j in by_kind[key]:
                union(i, j)
    out: dict[int, list[int]] = {}
    for i in range(len(atom_sets)):
        out.setdefault(find(i), []).append(i)
    return list(out.values())


Shape = tuple[tuple[int, ...], tuple[tuple[int, ...], ...], tuple[int, ...]]


def shape_of(
    templates: Sequence[Template], atoms: Sequence[Sequence[Atom]]
) -> tuple[Shape, list[Atom]]:
    """A group's shape: its templates, each template variable's index among the group's atoms
    (numbered by first occurrence) and, per atom, the bitmask of the atoms it implies. Groups of
    one shape have the same product; :class:`Product` is built once per shape."""
    index: dict[Atom, int] = {}
    varmaps = []
    for real in atoms:
        varmaps.append(tuple(index.setdefault(a, len(index)) for a in real))
    order = list(index)
    imp = [0] * len(order)
    patterns = [(j, b) for j, b in enumerate(order) if b.is_pattern]
    if patterns:
        # atoms by (name, arity, position, value), to find what each pattern contains
        by_value: dict[tuple[str, int, int, str], list[int]] = {}
        by_kind: dict[tuple[str, int], list[int]] = {}
        for i, a in enumerate(order):
            by_kind.setdefault((a.name, len(a.args)), []).append(i)
            for pos, v in enumerate(a.args):
                by_value.setdefault((a.name, len(a.args), pos, v), []).append(i)
        for j, b in patterns:
            fixed = [(pos, v) for pos, v in enumerate(b.args) if v != WILDCARD]
            key = (b.name, len(b.args))
            cands = by_value.get((*key, *fixed[0]), []) if fixed else by_kind.get(key, [])
            for i in cands:
                if implies(order[i], b):
                    imp[i] |= 1 << j
    return (tuple(id(t) for t in templates), tuple(varmaps), tuple(imp)), order


class Product:
    """The product of some clauses' automata over their joint letters, explored on demand.

    States are tuples of the clauses' states; a state in which some clause is dead is never
    entered. For each state explored it knows the fewest events to a state that accepts every
    clause (:meth:`distance`) and, for clauses that can be stranded by the end of the trace, the
    exact set of such lengths (:meth:`lengths`).
    """

    def __init__(
        self,
        templates: Sequence[Template],
        varmaps: Sequence[tuple[int, ...]],
        implied: Sequence[int],
        *,
        budget: int,
    ) -> None:
        self.templates = tuple(templates)
        self.varmaps = tuple(varmaps)
        self._imp = tuple(implied)
        imp_by = [0] * len(implied)
        for a, mask in enumerate(implied):
            while mask:
                low = mask & -mask
                imp_by[low.bit_length() - 1] |= 1 << a
                mask ^= low
        self._imp_by = tuple(imp_by)
        self._budget = budget
        #: every accepted state stays accepted on the empty event, so a state's lengths are every
        #: length from its distance on
        self.elastic = all(t.idle_closed for t in self.templates)
        self._succ: dict[State, tuple[State, ...]] = {}
        self._dist: dict[State, int] = {}
        self._live: dict[State, bool] = {}
        self._lengths: dict[State, Lengths] = {}

    # -- the graph --------------------------------------------------------------------------

    def accepting(self, st: State) -> bool:
        return all(t.dfa.accepting[q] for t, q in zip(self.templates, st, strict=True))

    def settled(self, st: State) -> bool:
        """Every clause accepts and stays accepted on the empty event: nothing is owed."""
        return all(t.settled[q] for t, q in zip(self.templates, st, strict=True))

    def has_dead(self, st: State) -> bool:
        return any(t.dfa.is_dead(q) for t, q in zip(self.templates, st, strict=True))

    def successors(self, st: State) -> tuple[State, ...]:
        """The states one joint letter leads to, without those where a clause is dead."""
        got = self._succ.get(st)
        if got is not None:
            return got
        parts = [t.live_edges(q) for t, q in zip(self.templates, st, strict=True)]
        out: set[State] = set()
        vm, imp, imp_by, k = self.varmaps, self._imp, self._imp_by, len(parts)

        def rec(i: int, true: int, false: int, acc: State) -> None:
            if i == k:
                out.add(acc)
                return
            m = vm[i]
            for target, cubes in parts[i]:
                nxt = (*acc, target)
                for cube in cubes:
                    t, f = true, false
                    for var, val in cube:
                        a = m[var]
                        b = 1 << a
                        if val:
                            if f & b or imp[a] & f:
                                break
                            t |= b
                        else:
                            if t & b or imp_by[a] & t:
                                break
                            f |= b
                    else:
                        rec(i + 1, t, f, nxt)

        rec(0, 0, 0, ())
        got = self._succ[st] = tuple(sorted(out))
        return got

    def _lazy_successors(self, st: State) -> Iterator[State]:
        """The successors of ``st``, the most promising first: each clause tries its edges
        nearest to acceptance first. Lazy, so a witness is found without listing them all."""
        parts = [t.live_edges(q) for t, q in zip(self.templates, st, strict=True)]
        vm, imp, imp_by, k = self.varmaps, self._imp, self._imp_by, len(parts)
        seen: set[State] = set()
        stack: list[tuple[int, int, int, State, Iterator[tuple[int, Cube]]]] = []

        def options(i: int) -> Iterator[tuple[int, Cube]]:
            for target, cubes in parts[i]:
                for cube in cubes:
                    yield target, cube

        stack.append((0, 0, 0, (), options(0)))
        while stack:
            i, true, false, acc, it = stack[-1]
            for target, cube in it:
                m = vm[i]
                t, f = true, false
                for var, val in cube:
                    a = m[var]
                    b = 1 << a
                    if val:
                        if f & b or imp[a] & f:
                            break
                        t |= b
                    else:
                        if t & b or imp_by[a] & t:
                            break
                        f |= b
                else:
                    nxt = (*acc, target)
                    if i + 1 == k:
                        if nxt not in seen:
                            seen.add(nxt)
                            yield nxt
                        continue
                    stack.append((i + 1, t, f, nxt, options(i + 1)))
                    break
            else:
                stack.pop()

    def live(self, st: State) -> bool:
        """Some continuation from ``st`` makes every clause accept.

        A depth-first search for a witness, the most promising successors first, decides the
        common cases without listing the product; past a few thousand states it gives way to the
        full exploration of :meth:`distance`."""
        known = self._dist.get(st)
        if known is not None:
            return known < FAR
        got = self._live.get(st)
        if got is not None:
            return got
        if self.has_dead(st):
            return False
        if self.settled(st) or self.accepting(st):
            return True
        visited = {st}
        path = [st]
        gens = [self._lazy_successors(st)]
        while gens:
            if len(visited) > _WITNESS_BUDGET:
                return self.distance(st) < FAR
            nxt = next(gens[-1], None)
            if nxt is None:
                gens.pop()
                path.pop()
                continue
            if nxt in visited:
                continue
            known_live = self._live.get(nxt)
            if known_live is None and nxt in self._dist:
                known_live = self._dist[nxt] < FAR
            if known_live is False:
                continue
            visited.add(nxt)
            if known_live or self.accepting(nxt):
                for u in path:
                    self._live[u] = True
                self._live[nxt] = True
                return True
            path.append(nxt)
            gens.append(self._lazy_successors(nxt))
        for u in visited:  # everything reachable was seen: none accepts
            self._live[u] = False
        return False

    def _explore(self, st: State) -> None:
        """Explore everything reachable from ``st``; record each state's distance."""
        seen = {st}
        order = [st]
        queue = deque([st])
        while queue:
            u = queue.popleft()
            if u in self._dist:
                continue  # its distance, and its successors', are known
            for v in self.successors(u):
                if v not in seen:
                    seen.add(v)
                    order.append(v)
                    queue.append(v)
                    if len(seen) > self._budget:
                        raise JointBudgetError(
                            f"the product of {len(self.templates)} interacting clauses passed "
                            f"{self._budget} states"
                        )
        new = [u for u in order if u not in self._dist]
        pred: dict[State, list[State]] = {u: [] for u in order}
        for u in new:
            for v in self.successors(u):
                pred[v].append(u)
        # shortest paths back from the accepting states and from states of known distance
        heap = [(0, u) for u in new if self.accepting(u)]
        heap += [(d, u) for u in order if (d := self._dist.get(u, FAR)) < FAR]
        heapq.heapify(heap)
        best: dict[State, int] = {}
        while heap:
            d, u = heapq.heappop(heap)
            if u in best:
                continue
            best[u] = d
            for p in pred[u]:
                if p not in best and p not in self._dist:
                    heapq.heappush(heap, (d + 1, p))
        for u in new:
            self._dist[u] = best.get(u, FAR)

    def distance(self, st: State) -> int:
        """The fewest events after which every clause accepts (:data:`FAR`: never)."""
        got = self._dist.get(st)
        if got is None:
            if self.has_dead(st):
                return FAR
            if self.settled(st):
                return 0
            self._explore(st)
            got = self._dist[st]
        return got

    def lower_bound(self, st: State) -> int:
        """The farthest clause's own distance to acceptance: no continuation is shorter."""
        return max(t.accept_distance[q] for t, q in zip(self.templates, st, strict=True))

    def lengths(self, st: State) -> Lengths:
        """Every continuation length after which every clause accepts."""
        got = self._lengths.get(st)
        if got is not None:
            return got
        d = self.distance(st)
        if self.elastic or d >= FAR or self.settled(st):
            got = Lengths.from_(d)
        else:
            seen: dict[frozenset[State], int] = {}
            bits: list[bool] = []
            layer = frozenset((st,))
            while layer not in seen:
                if len(seen) > self._budget:
                    raise JointBudgetError("the lengths of a group's continuations did not repeat")
                seen[layer] = len(bits)
                bits.append(any(self.accepting(u) for u in layer))
                layer = frozenset(v for u in layer for v in self.successors(u))
            j = seen[layer]
            got = Lengths(tuple(bits[:j]), tuple(bits[j:]))
        self._lengths[st] = got
        return got

    def reachable(self, st: State) -> list[State]:
        """Every state reachable from ``st`` (``st`` first)."""
        seen = {st}
        order = [st]
        queue = deque([st])
        while queue:
            for v in self.successors(queue.popleft()):
                if v not in seen:
                    seen.add(v)
                    order.append(v)
                    queue.append(v)
                    if len(seen) > self._budget:
                        raise JointBudgetError("a group's reachable states passed the budget")
        return order
