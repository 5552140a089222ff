"""The shield's view of its clauses as one conjunction: which groups interact, whether a state
of all the clauses can still be satisfied, and what blocks an event jointly.

:class:`Conjunction` reads the shield's monitors and states (the same lists, never copied) and
keeps what depends only on them: the groups of interacting clauses for each set of clauses still
enforced, one :class:`~ltlshield.joint.Product` per group shape, and, per state of the shield,
what the empty event does to every group. The shield tells it when its states change.
"""

from __future__ import annotations

import warnings
from collections import deque
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from ltlshield.errors import JointBudgetWarning
from ltlshield.joint import (
    FAR,
    JointBudgetError,
    Lengths,
    Product,
    State,
    first_common,
    groups,
    shape_of,
)
from ltlshield.monitor import Monitor
from ltlshield.syntax import Atom

__all__ = ["Conjunction"]

#: Blocking sets over at most this many atoms get exact wake-up sets (all letters are tried).
_EXACT_WAKE_ATOMS = 12


@dataclass(frozen=True, slots=True)
class Structure:
    """The groups of interacting clauses among some enforced slots."""

    comps: tuple[tuple[tuple[int, ...], Product], ...]
    comp_of: dict[int, int]
    #: some group can be stranded by the end of the trace: lengths must be intersected
    rigid: bool


@dataclass(frozen=True, slots=True)
class _Idle:
    """What the empty event does to every group of a structure, in the shield's current state."""

    bad: frozenset[int]  # groups the empty event leaves unsatisfiable
    # groups whose lengths are every length from some d on: the largest d first (a few)
    top: tuple[tuple[int, int], ...]
    # groups whose lengths are not of that form, and their lengths
    rigid: dict[int, Lengths]
    complete: bool  # top holds every such group


_TOP = 4


class Conjunction:
    """Joint answers over the shield's monitors (see the module docstring)."""

    def __init__(
        self,
        monitors: list[Monitor | None],
        states: list[int],
        *,
        budget: int = 100_000,
        per_clause: bool = False,
    ) -> None:
        self._monitors = monitors
        # every clause its own group, never tied by the end of the trace: each judged alone
        self._per_clause = per_clause
        self._states = states
        self._budget = budget
        self._products: dict[object, Product] = {}
        self._structs: dict[frozenset[int], Structure] = {}
        self._idle: dict[frozenset[int], _Idle] = {}
        self._warned = False

    # -- invalidation -----------------------------------------------------------------------

    def clauses_changed(self) -> None:
        """A clause was added or removed."""
        self._structs.clear()
        self._idle.clear()

    def states_changed(self) -> None:
        """Some monitor changed state."""
        self._idle.clear()

    # -- structure --------------------------------------------------------------------------

    def product(self, slots: Sequence[int]) -> Product:
        """The (memoised) product of these clauses, whether or not they interact."""
        mons = [self._monitor(s) for s in slots]
        key, _ = shape_of([m.template for m in mons], [m.atoms for m in mons])
        got = self._products.get(key)
        if got is None:
            _, varmaps, implied = key
            got = Product([m.template for m in mons], varmaps, implied, budget=self._budget)
            self._products[key] = got
        return got

    def structure(self, ignored: frozenset[int]) -> Structure:
        """The groups of the clauses not in ``ignored``."""
        got = self._structs.get(ignored)
        if got is None:
            slots = [s for s, m in enumerate(self._monitors) if m is not None and s not in ignored]
            got = self._structure_of(slots)
            if len(self._structs) > 64:
                self._structs.clear()
            self._structs[ignored] = got
        return got

    def _structure_of(self, slots: Sequence[int]) -> Structure:
        if self._per_clause:
            parts = [[i] for i in range(len(slots))]
        else:
            parts = groups([self._monitor(s).atoms for s in slots])
        comps: list[tuple[tuple[int, ...], Product]] = []
        comp_of: dict[int, int] = {}
        for part in sorted(parts):
            members = tuple(slots[i] for i in part)
            for s in members:
                comp_of[s] = len(comps)
            comps.append((members, self.product(members)))
        rigid = not self._per_clause and any(not p.elastic for _, p in comps)
        return Structure(tuple(comps), comp_of, rigid)

    # -- questions about states ---------------------------------------------------------------

    def first(self, states: Sequence[int], ignored: frozenset[int]) -> int:
        """The fewest further events after which every clause not ignored accepts (FAR: none).

        Exact when every group's product fits the budget; otherwise, for such a group, its
        farthest clause's own distance (a lower bound), with a warning."""
        return self._first(self.structure(ignored), states, {})

    def distance(self, states: Sequence[int], ignored: frozenset[int]) -> int | None:
        """:meth:`first`, but ``None`` when there is none; per clause, the farthest clause's own
        distance."""
        live = [(s, m) for s, m in enumerate(self._monitors) if m is not None and s not in ignored]
        if any(m.template.dfa.is_dead(states[s]) for s, m in live):
            return None
        if self._per_clause:  # each clause alone: the farthest one
            far = 0
            for s, m in live:
                far = max(far, m.template.accept_distance[states[s]])
            return far
        got = self.first(states, ignored)
        return None if got >= FAR else got

    def accepting(self, states: Sequence[int], ignored: frozenset[int]) -> bool:
        """Whether every clause not ignored accepts in these states."""
        return all(
            m.template.dfa.accepting[states[s]]
            for s, m in enumerate(self._monitors)
            if m is not None and s not in ignored
        )

    def successor(self, states: Sequence[int], touch: dict[int, int]) -> tuple[int, ...]:
        """Every clause's state after an event with these letters (slot -> letter), by slot."""
        out = list(states)
        for slot, mon in enumerate(self._monitors):
            if mon is None:
                continue
            q = out[slot]
            letter = touch.get(slot, 0)
            if letter or not mon.template.stable[q]:
                out[slot] = mon.template.dfa.step_letter(q, letter)
        return tuple(out)

    def live(self, states: Sequence[int], ignored: frozenset[int]) -> bool:
        """Whether some continuation makes every clause not ignored accept."""
        return self._live(self.structure(ignored), states)

    def _live(self, struct: Structure, states: Sequence[int]) -> bool:
        if struct.rigid:
            return self._first(struct, states, {}) < FAR
        for slots, prod in struct.comps:
            if not self._group_live(prod, tuple(states[s] for s in slots)):
                return False
        return True

    def _group_live(self, prod: Product, u: State) -> bool:
        try:
            return prod.live(u)
        except JointBudgetError as err:
            self._warn(err)
            return True

    def _group_lengths(self, prod: Product, u: State) -> tuple[int | None, Lengths | None]:
        """A group's lengths as (d, None) for every length from d on (FAR: none), or
        (None, the set)."""
        try:
            d = prod.distance(u)
            if d >= FAR:
                return FAR, None
            lengths = None if prod.elastic else prod.lengths(u)
        except JointBudgetError as err:
            self._warn(err)
            return (prod.lower_bound(u) if prod.live(u) else FAR), None
        up = d if lengths is None else lengths.upward
        return (up, None) if up is not None else (None, lengths)

    def _first(self, struct: Structure, states: Sequence[int], override: dict[int, State]) -> int:
        at_least = 0
        sets: list[Lengths] = []
        for ci, (slots, prod) in enumerate(struct.comps):
            u = override.get(ci)
            if u is None:
                u = tuple(states[s] for s in slots)
            up, lengths = self._group_lengths(prod, u)
            if up is not None and up >= FAR:
                return FAR
            if lengths is not None:
                sets.append(lengths)
            elif up is not None:
                at_least = max(at_least, up)
        return first_common(sets, at_least=at_least) if sets else at_least

    def event_ok(self, touch: dict[int, int], ignored: frozenset[int]) -> bool:
        """After an event with these letters (slot -> letter), can every clause still be met?"""
        try:
            return self._event_ok(self.structure(ignored), touch, ignored)
        except JointBudgetError as err:  # a period too long to intersect
            self._warn(err)
            return True

    def _event_ok(self, struct: Structure, touch: dict[int, int], ignored: frozenset[int]) -> bool:
        touched = {struct.comp_of[s] for s in touch if s in struct.comp_of}
        idle = self._idle_of(struct, ignored)
        if any(c not in touched for c in idle.bad):
            return False
        comps = struct.comps
        if not struct.rigid:
            return all(
                self._group_live(comps[c][1], self._after(comps[c][0], touch)) for c in touched
            )
        # groups tied by the end of the trace: the untouched ones take the empty event
        rest = [d for d, c in idle.top if c not in touched]
        if not rest and not idle.complete:
            after = {c: self._after(comps[c][0], touch) for c in touched}
            for ci, (slots, _) in enumerate(comps):
                if ci not in after:
                    after[ci] = self._after(slots, {})
            return self._first(struct, self._states, after) < FAR
        at_least = rest[0] if rest else 0
        sets = [lengths for c, lengths in idle.rigid.items() if c not in touched]
        for c in touched:
            slots, prod = comps[c]
            up, lengths = self._group_lengths(prod, self._after(slots, touch))
            if up is not None and up >= FAR:
                return False
            if lengths is not None:
                sets.append(lengths)
            elif up is not None:
                at_least = max(at_least, up)
        return not sets or first_common(sets, at_least=at_least) < FAR

    def _after(self, slots: Sequence[int], touch: dict[int, int]) -> State:
        states = self._states
        out = []
        for s in slots:
            mon = self._monitors[s]
            assert mon is not None
            out.append(mon.template.dfa.step_letter(states[s], touch.get(s, 0)))
        return tuple(out)

    def _idle_of(self, struct: Structure, ignored: frozenset[int]) -> _Idle:
        got = self._idle.get(ignored)
        if got is not None:
            return got
        bad = set()
        ups: list[tuple[int, int]] = []
        rigid: dict[int, Lengths] = {}
        for ci, (slots, prod) in enumerate(struct.comps):
            u = self._after(slots, {})
            if not struct.rigid:
                if not self._group_live(prod, u):
                    bad.add(ci)
                continue
            up, lengths = self._group_lengths(prod, u)
            if up is not None and up >= FAR:
                bad.add(ci)
            elif lengths is not None:
                rigid[ci] = lengths
            elif up is not None:
                ups.append((up, ci))
        ups.sort(reverse=True)
        got = _Idle(frozenset(bad), tuple(ups[:_TOP]), rigid, len(ups) <= _TOP)
        self._idle[ignored] = got
        return got

    # -- subsets: minimal conflicts, what to drop ------------------------------------------------

    def subset_live(self, slots: Sequence[int], states: Sequence[int] | dict[int, int]) -> bool:
        """:meth:`live` for just these clauses, in these states (indexed by slot)."""
        return self._live(self._structure_of(sorted(slots)), states)  # type: ignore[arg-type]

    def states_after(self, touch: dict[int, int]) -> dict[int, int]:
        """Every clause's state after an event with these letters, by slot."""
        out = {}
        for s, mon in enumerate(self._monitors):
            if mon is not None:
                out[s] = mon.template.dfa.step_letter(self._states[s], touch.get(s, 0))
        return out

    def blocking_set(self, touch: dict[int, int], ignored: frozenset[int]) -> list[int]:
        """A minimal set of enforced clauses that, after the event, cannot all be met."""
        struct = self.structure(ignored)
        after_states = self.states_after(touch)
        touched = {struct.comp_of[s] for s in touch if s in struct.comp_of}
        idle = self._idle_of(struct, ignored)
        failing = [c for c in idle.bad if c not in touched]
        failing += [
            c
            for c in sorted(touched)
            if not self._group_live(
                struct.comps[c][1], tuple(after_states[s] for s in struct.comps[c][0])
            )
        ]
        if failing:
            candidates = sorted(struct.comps[failing[0]][0])
        else:  # a tie through the end of the trace
            candidates = sorted(s for s in struct.comp_of)
        alone = [s for s in candidates if not self.subset_live([s], after_states)]
        if alone:  # each blocks it by itself: name them all
            return alone
        return self.minimise(candidates, after_states)

    def minimise(self, candidates: list[int], states: Sequence[int] | dict[int, int]) -> list[int]:
        """Drop clauses from an unsatisfiable set while it stays unsatisfiable; the clauses
        added last are tried first, so the set keeps the earliest it can."""
        keep = list(candidates)
        for s in reversed(candidates):
            trial = [x for x in keep if x != s]
            if trial and not self.subset_live(trial, states):
                keep = trial
        return keep

    def keepable(self, order: Iterable[int]) -> tuple[list[int], list[int]]:
        """Greedy in ``order``: keep each clause that can still be met with those kept before it.

        Returns (kept, dropped)."""
        kept: list[int] = []
        dropped: list[int] = []
        for s in order:
            if self.subset_live([*kept, s], self._states):
                kept.append(s)
            else:
                dropped.append(s)
        return kept, dropped

    # -- what blocks, for how long, until what ---------------------------------------------------

    def explain(
        self, blocking: Sequence[int], touch: dict[int, int]
    ) -> tuple[bool, set[Atom], bool]:
        """For an event the clauses ``blocking`` block jointly: (permanent, wake atoms, wake on
        any event), with the meaning of :class:`~ltlshield.results.Decision`."""
        try:
            return self._explain(blocking, touch)
        except JointBudgetError:
            return False, set(), True

    def _explain(
        self, blocking: Sequence[int], touch: dict[int, int]
    ) -> tuple[bool, set[Atom], bool]:
        slots = list(blocking)
        prod = self.product(slots)
        mons = [self._monitor(s) for s in slots]
        letters = [touch.get(s, 0) for s in slots]
        cur = tuple(self._states[s] for s in slots)

        def allowed_from(u: State) -> bool:
            v = tuple(
                m.template.dfa.step_letter(q, lt) for m, q, lt in zip(mons, u, letters, strict=True)
            )
            return not prod.has_dead(v) and prod.live(v)

        reach = prod.reachable(cur)
        ok = [u for u in reach if allowed_from(u)]
        if not ok:
            return True, set(), False
        # fewest events from each reachable state to one that allows the event
        pred: dict[State, list[State]] = {u: [] for u in reach}
        for u in reach:
            for v in prod.successors(u):
                pred[v].append(u)
        dist = {u: 0 for u in ok}
        queue = deque(ok)
        while queue:
            u = queue.popleft()
            for p in pred[u]:
                if p not in dist:
                    dist[p] = dist[u] + 1
                    queue.append(p)
        here = dist.get(cur, FAR)
        _, order = shape_of([m.template for m in mons], [m.atoms for m in mons])
        if len(order) > _EXACT_WAKE_ATOMS:
            return False, set(order), True
        varmaps = prod.varmaps
        implied = shape_of([m.template for m in mons], [m.atoms for m in mons])[0][2]

        def consistent(assign: int) -> bool:
            return all(
                not (assign >> a & 1) or implied[a] & ~assign == 0 for a in range(len(order))
            )

        def progresses(assign: int) -> bool:
            if not consistent(assign):
                return False
            v = []
            for m, q, vm in zip(mons, cur, varmaps, strict=True):
                lt = sum(1 << i for i, a in enumerate(vm) if assign >> a & 1)
                v.append(m.template.dfa.step_letter(q, lt))
            return dist.get(tuple(v), FAR) < here

        needed = 0
        for assign in range(1, 1 << len(order)):
            if progresses(assign):
                for a in range(len(order)):
                    bit = 1 << a
                    if assign & bit and not progresses(assign & ~bit):
                        needed |= bit
        return False, {order[a] for a in range(len(order)) if needed >> a & 1}, progresses(0)

    # -- internals ----------------------------------------------------------------------------

    def _monitor(self, slot: int) -> Monitor:
        mon = self._monitors[slot]
        assert mon is not None
        return mon

    def _warn(self, err: JointBudgetError) -> None:
        if not self._warned:
            self._warned = True
            warnings.warn(
                f"{err}; the shield answers per clause for such groups (weaker: it may allow an "
                "event after which the clauses cannot all be met). Split the clauses, or raise "
                "the shield's joint_budget",
                JointBudgetWarning,
                stacklevel=4,
            )
