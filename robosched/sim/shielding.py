"""The simulator's view of its shields: which events touch a clause, the atoms it asks about
(interned), and what each robot may reach, cached between shield changes.

The *enforcement* shield holds each clause in the form the scheduler enforces (a sequential
clause ``A before B`` as ``!visit(*, nB) W done(tA)``); the *monitor* holds the user-level
formulas of the sequential clauses and gives their verdicts at the end. An event no clause
mentions is given to a shield as the empty event, so it is never interned.
"""

from __future__ import annotations

import functools
from typing import Any

from ltlshield import Atom, Formula, SafetyClause, SequentialClause, Shield, Vocabulary, done, visit
from ltlshield.clauses import atom_ids, enforced_precedence
from ltlshield.parse import as_formula
from robosched.instance import Instance
from robosched.sim.layout import Layout
from robosched.sim.masks import bits
from robosched.sim.state import EpisodeState

__all__ = ["ShieldView"]

EMPTY: frozenset[Atom] = frozenset()


@functools.lru_cache(maxsize=16)
def _vocabulary(robots: int, nodes: int, tasks: int) -> Vocabulary:
    """Every event atom an instance of these sizes can produce: each robot's move to each node
    and each task's completion (built once per size, about 15 ms at tier 4)."""
    moves = (visit(r, n) for r in range(robots) for n in range(nodes))
    return Vocabulary([*moves, *(done(t) for t in range(tasks))])


@functools.lru_cache(maxsize=16)
def _done_atoms(tasks: int) -> tuple[Atom, ...]:
    """Each task's completion atom, built once per task count: building them was a quarter of a
    tier-4 simulator's construction (1.0 ms), which a drawing environment pays every episode."""
    return tuple(done(t) for t in range(tasks))


def _enforced(clause: SafetyClause | SequentialClause | Formula, depots: int) -> Any:
    if isinstance(clause, SequentialClause):
        return enforced_precedence(clause.predecessor_task_id, depots + clause.successor_task_id)
    return clause


def _formula(f: Any) -> Formula:
    formula: Formula = f.to_formula() if hasattr(f, "to_formula") else as_formula(f)
    return formula


def _bitset(nodes: Any) -> int:
    x = 0
    for n in nodes:
        x |= 1 << n
    return x


def _touch_sets(
    layout: Layout, atom_sets: list[frozenset[Atom]]
) -> tuple[list[set[int]], set[int], set[int]]:
    """The nodes whose visit atoms name each robot, those a robot wildcard touches, and the
    tasks whose done atoms some clause mentions."""
    own: list[set[int]] = [set() for _ in range(layout.R)]
    shared: set[int] = set()
    done_: set[int] = set()
    for clause_atoms in atom_sets:
        for atom in clause_atoms:
            if atom.name == "visit":
                r, n = atom_ids(atom)
                nodes = set(range(layout.N)) if n is None else {n}
                if r is None:
                    shared |= nodes
                else:
                    own[r] |= nodes
            elif atom.name == "done":
                (t,) = atom_ids(atom)
                done_ |= set(range(layout.T)) if t is None else {t}
    return own, shared, done_


class ShieldView:
    """The enforcement shield and the monitor of one instance's clauses, as the simulator asks
    them (ids are positions in ``instance.clauses``).

    Which (robot, node) moves and which completions can touch a clause is worked out once: any
    other event moves no shield. Nodes touched only by robot-wildcard atoms (``visit(*, nB)``)
    get the same answer for every robot: they are asked once, for a robot id no clause can name
    (the *virtual* robot ``R``). The reach caches are keyed by a counter of the enforcement
    shield's changes; after a change only the nodes of the clauses that changed are asked again.
    """

    def __init__(self, instance: Instance, layout: Layout) -> None:
        self._layout = layout
        R = layout.R
        # a clause on an atom no event of this instance carries warns (UnknownAtomWarning)
        vocabulary = _vocabulary(R, layout.N, layout.T)
        enforced: list[Formula] = []
        monitored: dict[int, Formula] = {}
        for i, c in enumerate(instance.clauses):
            enforced.append(_formula(_enforced(c, layout.D)))
            if isinstance(c, SequentialClause):  # others are enforced as written: read the shield
                monitored[i] = c.to_formula()
        self.shield = Shield(dict(enumerate(enforced)), vocabulary=vocabulary)
        self.monitor = Shield(monitored, vocabulary=vocabulary)
        #: some clause is enforced
        self.shielded = len(self.shield) > 0
        own: list[set[int]] = [set() for _ in range(R)]
        shared: set[int] = set()
        done_touched: set[int] = set()
        self._clause_nodes = []  # per clause, the nodes of its visit atoms
        for f in enforced:
            c_own, c_shared, c_done = _touch_sets(layout, [f.atoms()])
            self._clause_nodes.append(set().union(c_shared, *c_own))
            for r in range(R):
                own[r] |= c_own[r]
            shared |= c_shared
            done_touched |= c_done
        #: the tasks whose completion some enforced clause mentions
        self.done_touched = done_touched
        self._own = [sorted(x) for x in own]
        self._own_bits = [_bitset(x) for x in own]
        self._shared = sorted(shared)
        self._shared_bits = _bitset(shared)
        #: per robot, the nodes whose visit some enforced clause mentions
        self.touch_bits = [b | self._shared_bits for b in self._own_bits]
        mon_own, mon_shared, mon_done = _touch_sets(layout, [f.atoms() for f in monitored.values()])
        #: per robot, the nodes whose visit some monitored clause mentions
        self.monitor_bits = [_bitset(x) | _bitset(mon_shared) for x in mon_own]
        #: the tasks whose completion some monitored clause mentions
        self.monitor_done = mon_done
        self._visit_atoms: dict[tuple[int, int], Atom] = {}
        self._batches: list[Any] = [None] * (R + 1)  # index R: the virtual robot
        #: per task, its completion atom
        self.done_atoms = _done_atoms(layout.T)
        self._drop_caches()

    # -- the trace --------------------------------------------------------------------------

    def reset(self) -> None:
        """Back to the empty trace."""
        self.shield.reset()
        self.monitor.reset()
        self._drop_caches()

    def snapshot(self) -> tuple[Any, Any]:
        return self.shield.snapshot(), self.monitor.snapshot()

    def restore(self, snap: tuple[Any, Any]) -> None:
        self.shield.restore(snap[0])
        self.monitor.restore(snap[1])
        # the caches are keyed by a change counter that restore rewinds: drop them
        self._drop_caches()

    def _drop_caches(self) -> None:
        R = self._layout.R
        self._gen = 0  # bumped whenever the enforcement shield changes state
        self._changes: list[set[int]] = []  # per shield change: the nodes of changed clauses
        self._reach_gen = [-1] * R
        self._reach_bits = [0] * R
        self._own_gen = [-1] * R
        self._own_cache = [0] * R
        self._own_empty_ok = [False] * R
        self._shared_gen = -1
        self._shared_cache = 0

    def visit(self, r: int, n: int) -> Atom:
        """The atom ``visit(rR, nN)`` (interned)."""
        atom = self._visit_atoms.get((r, n))
        if atom is None:
            atom = self._visit_atoms[(r, n)] = visit(r, n)
        return atom

    def step(self, enforced: Atom | None, monitored: Atom | None) -> None:
        """Append one event to the trace; each shield sees the atom if one of its clauses
        mentions it and the empty event otherwise (the same letter for every monitor)."""
        res = self.shield.step(EMPTY if enforced is None else enforced)
        if res.changed:
            self._gen += 1
            nodes: set[int] = set()
            for cid in res.affected:  # the changed clauses and those decided with them
                nodes |= self._clause_nodes[cid]  # type: ignore[call-overload]  # ids: positions
            self._changes.append(nodes)
        self.monitor.step(EMPTY if monitored is None else monitored)

    def verdicts(self) -> dict[Any, Any]:
        """Every clause's verdict by id; a sequential clause's monitor (its user-level formula)
        overrides its enforced form."""
        return {**self.shield.verdicts(), **self.monitor.verdicts()}

    # -- what a robot may do ----------------------------------------------------------------

    def reach(self, r: int) -> int:
        """Nodes robot ``r`` may move to now (cached; after a shield change only the nodes of the
        clauses that changed are asked again)."""
        gen = self._gen
        if self._reach_gen[r] == gen:
            return self._reach_bits[r]
        empty_ok = self.shield.allows(EMPTY)
        x = self._layout.all_bits if empty_ok else 0
        if self._shared:
            x = (x & ~self._shared_bits) | self._shared_ok()
        if self._own[r]:
            x = (x & ~self._own_bits[r]) | self._own_ok(r, empty_ok)
        self._reach_gen[r] = gen
        self._reach_bits[r] = x
        return x

    def _allowed_bits(self, r: int, nodes: list[int], batch_slot: int) -> int:
        """The nodes of ``nodes`` robot ``r`` (or the virtual robot) may move to, in one mask."""
        sh = self.shield
        batch = self._batches[batch_slot]
        if batch is None:
            batch = self._batches[batch_slot] = sh.batch(self.visit(r, n) for n in nodes)
        x = 0
        for n, ok in zip(nodes, sh.mask(batch).tolist(), strict=True):
            if ok:
                x |= 1 << n
        return x

    def _shared_ok(self) -> int:
        if self._shared_gen != self._gen:
            self._shared_gen = self._gen
            R = self._layout.R
            self._shared_cache = self._allowed_bits(R, self._shared, R)
        return self._shared_cache

    def _own_ok(self, r: int, empty_ok: bool) -> int:
        seen = self._own_gen[r]
        if seen >= 0 and empty_ok and self._own_empty_ok[r]:
            dirty: set[int] = set()
            for nodes in self._changes[seen : self._gen]:
                dirty |= nodes
            x = self._own_cache[r]
            for n in dirty.intersection(self._own[r]):
                if self.shield.allows(self.visit(r, n)):
                    x |= 1 << n
                else:
                    x &= ~(1 << n)
        else:
            x = self._allowed_bits(r, self._own[r], r)
        self._own_gen[r] = self._gen
        self._own_cache[r] = x
        self._own_empty_ok[r] = empty_ok
        return x

    def _query(self, r: int, n: int) -> Atom:
        """The event to ask the shield about robot ``r`` moving to ``n``."""
        return self.visit(r if self._own_bits[r] >> n & 1 else self._layout.R, n)

    def reach_cap(self, s: EpisodeState, r: int) -> tuple[int, set[Atom], bool]:
        """Nodes not blocked for good, what would unblock the others that matter, and whether
        robot ``r`` must wake on any event (the shield cannot say which)."""
        sh = self.shield
        layout = self._layout
        now = self.reach(r)
        x = now
        wake: dict[int, frozenset[Atom]] = {}
        wake_any = False
        touched = self.touch_bits[r]
        base = sh.check(EMPTY)
        if not base.allowed and not base.permanent:
            untouched = layout.all_bits & ~touched
            x |= untouched
            wake_any = wake_any or base.wake_on_any or not base.wake_on
            for n in bits(untouched):
                wake[n] = base.wake_on
        for n in bits(touched & ~now):
            d = sh.check(self._query(r, n))
            if not d.permanent:
                x |= 1 << n
                wake[n] = d.wake_on
                wake_any = wake_any or d.wake_on_any
        # wake on what unblocks tasks the robot could serve; if none, on anything that helps
        if s.amount[r]:
            serve = s.need_bits[s.ctype[r]]
        else:
            serve = 0
            for k in layout.types[r]:
                serve |= s.need_bits[k]
        atoms: set[Atom] = set()
        relevant = [n for n in wake if serve >> n & 1] or list(wake)
        for n in relevant:
            atoms |= wake[n]
        p = s.at[r]
        D = layout.D
        if p >= D and s.amount[r] and (p - D) in self.done_touched:
            d = sh.check(self.done_atoms[p - D])
            if not d.allowed and not d.permanent:
                atoms |= d.wake_on
                wake_any = wake_any or d.wake_on_any
        return x, atoms, wake_any or not atoms

    def unload_blocked(self, s: EpisodeState, r: int, p: int, k: int, *, strict: bool) -> bool:
        """Would robot ``r``'s UNLOAD of type ``k`` at node ``p`` complete a task whose
        completion the shield blocks (``strict``: now; otherwise: for good)?"""
        t = p - self._layout.D
        if t not in self.done_touched:
            return False
        if s.rem_total[t] > min(s.amount[r], s.rem[t][k]):
            return False
        atom = self.done_atoms[t]
        if strict:
            return not self.shield.allows(atom)
        return self.shield.check(atom).permanent
