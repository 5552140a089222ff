"""The event-driven simulator of the reference problem (sections 3-5), shielded by ltlshield.

Each robot has a time at which it is next ready; the clock jumps to the earliest. Arrivals are
processed first, then every ready robot decides once, in an order shuffled by a generator seeded
per instance, each seeing the changes of those before it. A decision asks the robot's
:class:`~robosched.masks.Mask`; an empty mask puts the robot to sleep (the shield blocks it only
for now: it is woken when an atom of the blocking clauses' ``wake_on`` occurs) or makes it
inactive (nothing it could ever do helps).

Events of the LTL trace, one atom per step: ``visit(rI, nJ)`` when robot I starts a move to node J,
``done(tK)`` when task K's last unit is unloaded. The *enforcement* shield holds each clause in the
form the scheduler enforces (a sequential clause ``A before B`` as ``!visit(*, nB) W done(tA)``);
the *monitor* holds the user-level formulas and gives the satisfaction rate at the end.

>>> from robosched.generate import generate_instance, tier_seeds
>>> from robosched.methods import greedy
>>> sim = Simulator(generate_instance(tier_seeds()[0], tier=1, ltl=True))
>>> robot = sim.reset()
>>> while robot is not None:
...     robot = sim.step(greedy(sim, robot, sim.mask))
>>> r = sim.result()
>>> r.success, r.ltl_satisfied == r.ltl_clauses, round(r.makespan, 2) > 0
(True, True, True)
"""

from __future__ import annotations

import functools
import heapq
import math
from collections import deque
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ltlshield import Atom, Formula, SafetyClause, SequentialClause, Shield, Vocabulary, done, visit
from ltlshield.clauses import enforced_precedence
from ltlshield.parse import as_formula
from robosched.errors import InvalidActionError, SimulationError
from robosched.instance import Instance
from robosched.masks import LOAD, MOVE, UNLOAD, Action, Mask, bits, has_work, options

__all__ = [
    "BUSY",
    "INACTIVE",
    "READY",
    "SLEEPING",
    "EpisodeResult",
    "Params",
    "Segment",
    "SimSnapshot",
    "Simulator",
]

#: Robot status codes.
READY, BUSY, SLEEPING, INACTIVE = 0, 1, 2, 3
#: Segment kinds in a recorded schedule (MOVE, LOAD, UNLOAD are the op codes).
SLEEP = 3

_EPS = 1e-9
_EMPTY: frozenset[Atom] = frozenset()


@dataclass(frozen=True, slots=True)
class Params:
    """Physical constants (paper Table I). All methods must use the same.

    Attributes:
        speed: distance per time unit, all robots.
        load_time: duration of LOAD.
        unload_time: duration of UNLOAD.
        t_max: time limit; an episode still running then fails.
    """

    speed: float = 0.2
    load_time: float = 0.2
    unload_time: float = 0.2
    t_max: float = 500.0

    def __post_init__(self) -> None:
        for name in ("speed", "load_time", "unload_time", "t_max"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
                raise ValueError(f"Params.{name} must be a finite number, got {v!r}")
            if v < 0 or (name in ("speed", "t_max") and v == 0):
                raise ValueError(f"Params.{name} must be positive, got {v!r}")
            object.__setattr__(self, name, float(v))


@dataclass(frozen=True, slots=True)
class Segment:
    """One stretch of a robot's schedule (recorded with ``record=True``).

    ``kind`` is MOVE, LOAD, UNLOAD or SLEEP; ``node`` the node it happens at (the destination of a
    MOVE, whose origin is ``origin``); ``cargo``/``amount`` what was loaded, delivered or carried.
    """

    robot: int
    kind: int
    start: float
    end: float
    node: int
    origin: int = -1
    cargo: int = -1
    amount: int = 0


@dataclass(frozen=True, slots=True)
class EpisodeResult:
    """The outcome of one episode.

    Attributes:
        success: every task completed within ``t_max`` and every clause satisfied.
        reason: ``"completed"`` (the success), ``"clauses unmet"`` (every task completed, but
            ``unmet_clauses`` are not satisfied), ``"time limit"`` or ``"deadlock"`` (no robot
            can ever act again).
        makespan: completion time of the last task when every task is completed, ``t_max``
            otherwise.
        end_time: the clock when the episode ended.
        tasks_done / num_tasks: tasks completed.
        travel_distance: summed over robots (counted when a move is decided).
        decisions: policy decisions taken.
        solve_time: wall seconds spent (filled by :func:`robosched.run_episode`).
        ltl_clauses / ltl_satisfied: the instance's clauses and how many the trace satisfies.
        violations: clauses the trace violates (broken by some event, or left unmet at the end,
            such as an ``F`` goal); ``ltl_clauses - ltl_satisfied``.
        unmet_clauses: the positions in the instance's ``clauses`` of those violated clauses.
        completion_times: per task, the time it was completed (nan if never).
        segments: the schedule, if recorded, sorted by start time (then robot). Segments still
            running when the episode ends (the last UNLOAD, robots on their way) extend past
            the makespan, which is the instant of the last task's final UNLOAD decision.
    """

    success: bool
    reason: str
    makespan: float
    end_time: float
    tasks_done: int
    num_tasks: int
    travel_distance: float
    decisions: int
    ltl_clauses: int
    ltl_satisfied: int
    violations: int
    unmet_clauses: tuple[int, ...] = ()
    completion_times: tuple[float, ...] = field(repr=False, default=())
    segments: tuple[Segment, ...] = field(repr=False, default=())
    solve_time: float = 0.0

    @property
    def task_completion_rate(self) -> float:
        return self.tasks_done / self.num_tasks if self.num_tasks else 1.0

    @property
    def ltl_satisfaction_rate(self) -> float:
        return self.ltl_satisfied / self.ltl_clauses if self.ltl_clauses else 1.0

    def to_dict(self) -> dict[str, Any]:
        return {
            "success": self.success,
            "reason": self.reason,
            "makespan": self.makespan,
            "end_time": self.end_time,
            "tasks_done": self.tasks_done,
            "num_tasks": self.num_tasks,
            "task_completion_rate": self.task_completion_rate,
            "travel_distance": self.travel_distance,
            "decisions": self.decisions,
            "solve_time": self.solve_time,
            "ltl_clauses": self.ltl_clauses,
            "ltl_satisfied": self.ltl_satisfied,
            "ltl_satisfaction_rate": self.ltl_satisfaction_rate,
            "violations": self.violations,
            "unmet_clauses": list(self.unmet_clauses),
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> EpisodeResult:
        """The result back from :meth:`to_dict` (without the schedule and completion times,
        which it does not hold); extra keys are ignored."""
        return cls(
            **{name: data[name] for name in _RESULT_FIELDS},
            unmet_clauses=tuple(data.get("unmet_clauses", ())),
            solve_time=float(data.get("solve_time", 0.0)),
        )


#: The fields :meth:`EpisodeResult.to_dict` writes that the constructor takes back.
_RESULT_FIELDS = (
    "success", "reason", "makespan", "end_time", "tasks_done", "num_tasks", "travel_distance",
    "decisions", "ltl_clauses", "ltl_satisfied", "violations",
)  # fmt: skip


@dataclass(frozen=True, slots=True, eq=False)
class SimSnapshot:
    """An opaque copy of a simulator's state (see :meth:`Simulator.snapshot`)."""

    shield: Any = field(repr=False)
    monitor: Any = field(repr=False)
    state: dict[str, Any] = field(repr=False)


#: The attributes that make up an episode's state (everything else is derived or fixed).
_STATE = (
    "time", "_at", "_origin", "_depart", "_ctype", "_amount", "_busy_until", "_status",
    "_reserve", "_rem", "_eff", "_eff_total", "_rem_total", "_stock", "_need_bits",
    "_completion",
    "_tasks_done", "_travel", "_robot_travel", "_decisions", "_sleep_on", "_sleep_every",
    "_sleep_patterns", "_sleep_atoms", "_sleep_since", "_heap", "_queue", "_robot", "_mask",
    "_ended", "_reason",
)  # fmt: skip


def _copy(value: Any) -> Any:
    """A copy deep enough for the simulator's state: containers of immutable values."""
    if isinstance(value, list):
        return [list(v) if isinstance(v, list) else v for v in value]
    if isinstance(value, dict):
        return {k: set(v) for k, v in value.items()}
    if isinstance(value, set | deque):
        return type(value)(value)
    return value


def _enforced(clause: SafetyClause | SequentialClause | Formula, depots: int) -> Any:
    if isinstance(clause, SequentialClause):
        return enforced_precedence(clause.predecessor_task_id, depots + clause.successor_task_id)
    return clause


@functools.lru_cache(maxsize=16)
def _vocabulary(robots: int, nodes: int, tasks: int) -> Vocabulary:
    """Every event atom an instance of these sizes can produce: each robot's move to each node
    and each task's completion (built once per size, about 15 ms at tier 4)."""
    moves = (visit(r, n) for r in range(robots) for n in range(nodes))
    return Vocabulary([*moves, *(done(t) for t in range(tasks))])


def _arg_id(arg: str) -> int | None:
    return None if arg == "*" else int(arg.lstrip("rnt"))


class Simulator:
    """One episode of an instance. Drive it with :meth:`reset` and :meth:`step`.

    Args:
        instance: the instance (its clauses are enforced and monitored).
        params: physical constants.
        seed: seeds the order of simultaneous decisions; defaults to the instance's seed.
        record: keep the schedule (:class:`Segment` list) for rendering.
    """

    def __init__(
        self,
        instance: Instance,
        *,
        params: Params | None = None,
        seed: int | None = None,
        record: bool = False,
    ) -> None:
        if not isinstance(instance, Instance):
            raise TypeError(f"instance must be a robosched.Instance, got {type(instance).__name__}")
        self.instance = instance
        self.params = params if params is not None else Params()
        if not isinstance(self.params, Params):
            raise TypeError("params must be a robosched.Params")
        self.seed = int(seed if seed is not None else (instance.seed or 0))
        self.record = bool(record)
        D, T = instance.num_depots, instance.num_tasks
        self._D, self._T, self._N = D, T, D + T
        self._K = instance.num_types
        self._R = instance.num_agents
        self.node_xy = instance.node_positions()
        dist = instance.node_distances()
        self.distance = dist
        self._dist: list[list[float]] = dist.tolist()
        # nodes by distance from each node, ties to the lowest id (a stable sort)
        self._order: list[list[int]] = np.argsort(dist, axis=1, kind="stable").tolist()
        self._caps = [list(c) for c in instance.robot_capacities]
        self._types = [[k for k, c in enumerate(cap) if c > 0] for cap in self._caps]
        self._depot_bits = (1 << D) - 1
        self._all_bits = (1 << self._N) - 1
        self._build_shields()
        self._started = False
        self._ended = False
        self._robot: int | None = None
        self._mask: Mask | None = None

    # -- set-up -----------------------------------------------------------------------------

    def _build_shields(self) -> None:
        inst = self.instance
        # a clause on an atom no event of this instance carries warns (UnknownAtomWarning)
        vocabulary = _vocabulary(self._R, self._N, self._T)
        self._shield = Shield(vocabulary=vocabulary)
        self._monitor = Shield(vocabulary=vocabulary)
        enforced: list[Formula] = []
        monitored: list[Formula] = []
        for i, c in enumerate(inst.clauses):
            f = _formula(_enforced(c, self._D))
            enforced.append(f)
            self._shield.add(f, id=i)  # ids: positions in instance.clauses
            if isinstance(c, SequentialClause):  # others are enforced as written: read the shield
                user = c.to_formula()
                monitored.append(user)
                self._monitor.add(user, id=i)
        self._shielded = len(self._shield) > 0
        # which (robot, node) moves and which completions can touch a clause: any other event
        # moves no monitor, so it is recorded as the empty event and never interned. Nodes
        # touched only by robot-wildcard atoms (visit(*, nB)) get the same answer for every
        # robot: they are asked once, for a robot id no clause can name (the "virtual" robot R)
        atoms = [f.atoms() for f in enforced]
        own, shared, self._done_touched = self._touch_sets(atoms)
        self._own = [sorted(x) for x in own]
        self._own_bits = [_bitset(x) for x in own]
        self._shared = sorted(shared)
        self._shared_bits = _bitset(shared)
        self._touch_bits = [b | self._shared_bits for b in self._own_bits]
        self._clause_nodes = []  # per clause, the nodes of its visit atoms
        for clause_atoms in atoms:
            c_own, c_shared, _ = self._touch_sets([clause_atoms])
            self._clause_nodes.append(set().union(c_shared, *c_own))
        mon_own, mon_shared, self._mon_done = self._touch_sets([f.atoms() for f in monitored])
        self._mon_bits = [_bitset(x) | _bitset(mon_shared) for x in mon_own]
        self._visit_atoms: dict[tuple[int, int], Atom] = {}
        self._batches: list[Any] = [None] * (self._R + 1)  # index R: the virtual robot
        self._done_atoms = [Atom("done", (f"t{t}",)) for t in range(self._T)]

    def _touch_sets(
        self, atom_sets: list[frozenset[Atom]]
    ) -> tuple[list[set[int]], set[int], set[int]]:
        """The nodes whose visit atoms name each robot, those a robot wildcard touches, and the
        tasks whose done atoms some clause mentions."""
        own: list[set[int]] = [set() for _ in range(self._R)]
        shared: set[int] = set()
        done: set[int] = set()
        for clause_atoms in atom_sets:
            for atom in clause_atoms:
                if atom.name == "visit":
                    r, n = (_arg_id(a) for a in atom.args)
                    nodes = set(range(self._N)) if n is None else {n}
                    if r is None:
                        shared |= nodes
                    else:
                        own[r] |= nodes
                elif atom.name == "done":
                    t = _arg_id(atom.args[0])
                    done |= set(range(self._T)) if t is None else {t}
        return own, shared, done

    def _visit(self, r: int, n: int) -> Atom:
        atom = self._visit_atoms.get((r, n))
        if atom is None:
            atom = self._visit_atoms[(r, n)] = Atom("visit", (f"r{r}", f"n{n}"))
        return atom

    # -- episode ----------------------------------------------------------------------------

    def reset(self) -> int | None:
        """Start the episode; return the first robot to decide (None if it ended at once)."""
        inst, R = self.instance, self._R
        self._shield.reset()
        self._monitor.reset()
        self.time = 0.0
        self._rng = np.random.default_rng(self.seed)
        self._at = [int(d) for d in inst.robot_start_depot]
        self._origin = list(self._at)
        self._depart = [0.0] * R
        self._ctype = [-1] * R
        self._amount = [0] * R
        self._busy_until = [0.0] * R
        self._status = [READY] * R
        self._reserve: list[tuple[int, int, int] | None] = [None] * R
        self._rem = [list(row) for row in inst.task_demands]
        self._eff = [list(row) for row in inst.task_demands]
        self._eff_total = [sum(row[k] for row in self._eff) for k in range(self._K)]
        self._rem_total = [sum(row) for row in inst.task_demands]
        self._stock = [list(row) for row in inst.depot_stock]
        D = self._D
        self._need_bits = [0] * self._K
        for t, row in enumerate(self._rem):
            for k, v in enumerate(row):
                if v > 0:
                    self._need_bits[k] |= 1 << (D + t)
        self._completion = [math.nan] * self._T
        self._tasks_done = 0
        self._travel = 0.0
        self._robot_travel = [0.0] * R
        self._decisions = 0
        self._gen = 0  # bumped whenever the enforcement shield changes state
        self._reach_gen = [-1] * R
        self._reach_bits = [0] * R
        self._own_gen = [-1] * R
        self._own_cache = [0] * R
        self._own_empty_ok = [False] * R
        self._shared_gen = -1
        self._shared_cache = 0
        self._changes: list[set[int]] = []  # per shield change: the nodes of changed clauses
        self._sleep_on: dict[Atom, set[int]] = {}
        self._sleep_every: set[int] = set()
        self._sleep_patterns: list[tuple[Atom, int]] = []
        self._sleep_atoms: list[tuple[Atom, ...]] = [()] * R
        self._sleep_since = [0.0] * R
        self._segments: list[Segment] = []
        self._heap: list[tuple[float, int]] = []
        self._queue: deque[int] = deque(range(R))
        if R > 1:
            self._queue = deque(int(i) for i in self._rng.permutation(R))
        self._robot = None
        self._mask = None
        self._ended = False
        self._reason = ""
        self._started = True
        self._advance()
        return self._robot

    @property
    def robot(self) -> int | None:
        """The robot that must decide now (None when the episode is over)."""
        return self._robot

    @property
    def mask(self) -> Mask:
        """The actions the deciding robot may take."""
        if self._mask is None:
            raise SimulationError("no robot is deciding: call reset(), or the episode is over")
        return self._mask

    @property
    def done(self) -> bool:
        return self._ended

    def step(self, action: Action | tuple[int, int]) -> int | None:
        """Execute the deciding robot's action; return the next robot to decide, or None."""
        r, mask = self._robot, self._mask
        if r is None or mask is None:
            raise SimulationError("the episode is over (or not started): call reset()")
        if action not in mask:
            raise InvalidActionError(
                f"robot {r} cannot take {action!r} now; allowed: "
                f"{', '.join(map(str, mask.actions()))}"
            )
        op, arg = action
        self._robot = self._mask = None
        self._decisions += 1
        self._execute(r, int(op), int(arg))
        if not self._ended:
            self._advance()
        return self._robot

    def result(self) -> EpisodeResult:
        """The outcome; the episode must be over."""
        if not self._ended:
            raise SimulationError(
                "the episode is still running (or not started): reset(), then step until step() "
                "returns None"
            )
        # ids are positions in instance.clauses; a sequential clause's monitor (its user-level
        # formula) overrides its enforced form
        verdicts = {**self._shield.verdicts(), **self._monitor.verdicts()}
        unmet = tuple(i for i in range(len(verdicts)) if not verdicts[i].satisfied)
        completed = self._reason == "completed"
        success = completed and not unmet
        reason = "clauses unmet" if completed and unmet else self._reason
        segments = list(self._segments)
        if self.record:  # robots still asleep: their sleep lasts to the end (not logged twice)
            segments += [
                Segment(r, SLEEP, self._sleep_since[r], self.time, self._at[r])
                for r in range(self._R)
                if self._status[r] == SLEEPING
            ]
        return EpisodeResult(
            success=success,
            reason=reason,
            makespan=self.time if completed else self.params.t_max,
            end_time=self.time,
            tasks_done=self._tasks_done,
            num_tasks=self._T,
            travel_distance=self._travel,
            decisions=self._decisions,
            ltl_clauses=len(verdicts),
            ltl_satisfied=len(verdicts) - len(unmet),
            violations=len(unmet),
            unmet_clauses=unmet,
            completion_times=tuple(self._completion),
            segments=tuple(sorted(segments, key=lambda s: (s.start, s.robot, s.end))),
        )

    # -- search support ---------------------------------------------------------------------

    def snapshot(self) -> SimSnapshot:
        """The whole episode state, for :meth:`restore` (lookahead search, rollouts).

        Cheap: flat list copies, two shield snapshots and the generator state; the recorded
        schedule is append-only, so only its length is kept.
        """
        if not self._started:
            raise SimulationError("call reset() before snapshot()")
        state = {name: _copy(getattr(self, name)) for name in _STATE}
        state["_rng_state"] = self._rng.bit_generator.state
        state["_segments_len"] = len(self._segments)
        return SimSnapshot(self._shield.snapshot(), self._monitor.snapshot(), state)

    def restore(self, snap: SimSnapshot) -> None:
        """Return to a snapshot of this simulator (any number of times)."""
        if not isinstance(snap, SimSnapshot):
            raise TypeError("restore() takes a snapshot made by Simulator.snapshot()")
        self._shield.restore(snap.shield)
        self._monitor.restore(snap.monitor)
        for name in _STATE:
            setattr(self, name, _copy(snap.state[name]))
        self._rng.bit_generator.state = snap.state["_rng_state"]
        del self._segments[snap.state["_segments_len"] :]
        # shield-derived caches are keyed by a change counter that restore rewinds: drop them
        R = self._R
        self._gen = 0
        self._changes = []
        self._reach_gen = [-1] * R
        self._own_gen = [-1] * R
        self._shared_gen = -1

    # -- the event loop ---------------------------------------------------------------------

    def _advance(self) -> None:
        """Run until some robot must decide (sets ``_robot``/``_mask``) or the episode ends."""
        heap, queue = self._heap, self._queue
        while True:
            while queue:
                r = queue.popleft()
                mask = self._decide(r)
                if mask is not None:
                    self._robot, self._mask = r, mask
                    return
            if not heap:
                self._end("deadlock")
                return
            t = heap[0][0]
            if t > self.params.t_max:
                self.time = self.params.t_max
                self._end("time limit")
                return
            self.time = t
            batch = []
            while heap and heap[0][0] <= t + _EPS:
                batch.append(heapq.heappop(heap)[1])
            D = self._D
            for r in batch:  # arrivals before decisions
                if self._amount[r] and self._at[r] < D and self._origin[r] != self._at[r]:
                    self._stock[self._at[r]][self._ctype[r]] += self._amount[r]
                    self._amount[r] = 0
                    self._ctype[r] = -1
                self._origin[r] = self._at[r]
                self._status[r] = READY
            if len(batch) > 1:
                batch.sort()
                queue.extend(batch[i] for i in self._rng.permutation(len(batch)))
            else:
                queue.extend(batch)

    def _end(self, reason: str) -> None:
        self._ended = True
        self._reason = reason
        self._robot = self._mask = None

    def _decide(self, r: int) -> Mask | None:
        """The mask of robot ``r``, or None after putting it to sleep or making it inactive."""
        res = self._reserve[r]
        if res is not None:
            self._reserve[r] = None
            self._add_eff(res[0], res[1], res[2])
        if not self._shielded:
            if not has_work(self, r, self._all_bits):
                self._deactivate(r)
                return None
            return options(self, r, self._all_bits, strict=True)
        here = 1 << self._at[r]  # where it stands needs no visit: it may unload there
        reach = self._reach(r) | here
        work_now = has_work(self, r, reach)
        if work_now:
            mask = options(self, r, reach, strict=True)
            if mask is not None:
                return mask
        reach_cap, wake, wake_any = self._reach_cap(r)
        reach_cap |= here
        if not has_work(self, r, reach_cap):
            self._deactivate(r)
            return None
        if not work_now:  # its work is all behind blocks: take cargo back, go to a depot
            mask = options(self, r, reach, strict=True)
            if mask is not None:
                return mask
        if options(self, r, reach_cap, strict=False) is None:
            self._deactivate(r)
        else:
            self._sleep(r, wake, wake_any)
        return None

    def _execute(self, r: int, op: int, arg: int) -> None:
        now = self.time
        p = self._at[r]
        if op == MOVE:
            d = self._dist[p][arg]
            self._travel += d
            self._robot_travel[r] += d
            dur = d / self.params.speed
            a = self._amount[r]
            if a and arg >= self._D:
                t, k = arg - self._D, self._ctype[r]
                q = min(a, self._eff[t][k])
                if q > 0:
                    self._reserve[r] = (t, k, q)
                    self._add_eff(t, k, -q)
            self._at[r] = arg
            self._origin[r] = p
            self._depart[r] = now
            self._finish_op(r, now + dur, MOVE, arg, p)
            if self._shielded:
                bit = 1 << arg
                atom = (
                    self._visit(r, arg) if (self._touch_bits[r] | self._mon_bits[r]) & bit else None
                )
                self._record(
                    atom if self._touch_bits[r] & bit else None,
                    atom if self._mon_bits[r] & bit else None,
                )
            return
        if op == LOAD:
            stock = self._stock[p]
            amount = min(self._caps[r][arg], stock[arg])
            stock[arg] -= amount
            self._ctype[r] = arg
            self._amount[r] = amount
            self._finish_op(r, now + self.params.load_time, LOAD, p, p, arg, amount)
            return
        k, a = self._ctype[r], self._amount[r]
        if p < self._D:  # drop-off back to stock
            self._stock[p][k] += a
            self._amount[r], self._ctype[r] = 0, -1
            self._finish_op(r, now + self.params.unload_time, UNLOAD, p, p, k, a)
            return
        t = p - self._D
        q = min(a, self._rem[t][k])
        self._rem[t][k] -= q
        self._rem_total[t] -= q
        self._add_eff(t, k, -q)
        self._amount[r] = a - q
        if a == q:
            self._ctype[r] = -1
        self._finish_op(r, now + self.params.unload_time, UNLOAD, p, p, k, q)
        if self._rem_total[t] == 0:
            self._completion[t] = now
            self._tasks_done += 1
            if self._shielded:
                atom = self._done_atoms[t]
                self._record(
                    atom if t in self._done_touched else None,
                    atom if t in self._mon_done else None,
                )
            if self._tasks_done == self._T:
                self._end("completed")

    def _finish_op(
        self,
        r: int,
        until: float,
        kind: int,
        node: int,
        origin: int,
        cargo: int = -1,
        amount: int = 0,
    ) -> None:
        self._busy_until[r] = until
        self._status[r] = BUSY
        heapq.heappush(self._heap, (until, r))
        if self.record:
            if kind == MOVE:
                cargo, amount = self._ctype[r], self._amount[r]
            self._log(r, kind, self.time, until, node, origin, cargo, amount)

    def _log(self, r: int, kind: int, start: float, end: float, node: int, *rest: int) -> None:
        self._segments.append(Segment(r, kind, start, end, node, *rest))

    def _add_eff(self, t: int, k: int, delta: int) -> None:
        row = self._eff[t]
        before = row[k] > 0
        row[k] += delta
        self._eff_total[k] += delta
        after = row[k] > 0
        if before != after:
            self._need_bits[k] ^= 1 << (self._D + t)

    # -- shield -----------------------------------------------------------------------------

    def _record(self, enforced: Atom | None, monitored: Atom | None) -> None:
        """Append one event to the trace; each shield sees the atom if one of its clauses
        mentions it and the empty event otherwise (the same letter for every monitor). Sleepers
        waiting for it wake up."""
        res = self._shield.step(_EMPTY if enforced is None else enforced)
        if res.changed:
            self._gen += 1
            nodes: set[int] = set()
            for cid in res.changed:
                nodes |= self._clause_nodes[cid]  # type: ignore[call-overload]  # ids: positions
            self._changes.append(nodes)
        self._monitor.step(_EMPTY if monitored is None else monitored)
        if self._sleep_every or self._sleep_on or self._sleep_patterns:
            woken = set(self._sleep_every)
            if enforced is not None:
                woken |= self._sleep_on.get(enforced, set())
                for pattern, r in self._sleep_patterns:
                    if pattern.matches(enforced):
                        woken.add(r)
            for r in sorted(woken):
                self._wake(r)

    def _reach(self, r: int) -> int:
        """Nodes robot ``r`` may move to now (cached; after a shield change only the nodes of the
        clauses that changed are asked again)."""
        gen = self._gen
        if self._reach_gen[r] == gen:
            return self._reach_bits[r]
        empty_ok = self._shield.allows(_EMPTY)
        x = self._all_bits if empty_ok else 0
        if self._shared:
            x = (x & ~self._shared_bits) | self._shared_ok()
        if self._own[r]:
            x = (x & ~self._own_bits[r]) | self._own_ok(r, empty_ok)
        self._reach_gen[r] = gen
        self._reach_bits[r] = x
        return x

    def _allowed_bits(self, r: int, nodes: list[int], batch_slot: int) -> int:
        """The nodes of ``nodes`` robot ``r`` (or the virtual robot) may move to, in one mask."""
        sh = self._shield
        batch = self._batches[batch_slot]
        if batch is None:
            batch = self._batches[batch_slot] = sh.batch(self._visit(r, n) for n in nodes)
        x = 0
        for n, ok in zip(nodes, sh.mask(batch).tolist(), strict=True):
            if ok:
                x |= 1 << n
        return x

    def _shared_ok(self) -> int:
        if self._shared_gen != self._gen:
            self._shared_gen = self._gen
            self._shared_cache = self._allowed_bits(self._R, self._shared, self._R)
        return self._shared_cache

    def _own_ok(self, r: int, empty_ok: bool) -> int:
        seen = self._own_gen[r]
        if seen >= 0 and empty_ok and self._own_empty_ok[r]:
            dirty: set[int] = set()
            for nodes in self._changes[seen : self._gen]:
                dirty |= nodes
            x = self._own_cache[r]
            for n in dirty.intersection(self._own[r]):
                if self._shield.allows(self._visit(r, n)):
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
        return self._visit(r if self._own_bits[r] >> n & 1 else self._R, n)

    def _reach_cap(self, r: int) -> tuple[int, set[Atom], bool]:
        """Nodes not blocked for good, and what would unblock the others that matter."""
        sh = self._shield
        now = self._reach(r)
        x = now
        wake: dict[int, frozenset[Atom]] = {}
        wake_any = False
        touched = self._touch_bits[r]
        base = sh.check(_EMPTY)
        if not base.allowed and not base.permanent:
            untouched = self._all_bits & ~touched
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
        if self._amount[r]:
            serve = self._need_bits[self._ctype[r]]
        else:
            serve = 0
            for k in self._types[r]:
                serve |= self._need_bits[k]
        atoms: set[Atom] = set()
        relevant = [n for n in wake if serve >> n & 1] or list(wake)
        for n in relevant:
            atoms |= wake[n]
        p = self._at[r]
        if p >= self._D and self._amount[r] and (p - self._D) in self._done_touched:
            d = sh.check(self._done_atoms[p - self._D])
            if not d.allowed and not d.permanent:
                atoms |= d.wake_on
                wake_any = wake_any or d.wake_on_any
        return x, atoms, wake_any or not atoms

    def _unload_blocked(self, r: int, p: int, k: int, *, strict: bool) -> bool:
        """Would this UNLOAD complete a task whose completion the shield blocks?"""
        t = p - self._D
        if t not in self._done_touched:
            return False
        if self._rem_total[t] > min(self._amount[r], self._rem[t][k]):
            return False
        atom = self._done_atoms[t]
        if strict:
            return not self._shield.allows(atom)
        return self._shield.check(atom).permanent

    def _sleep(self, r: int, wake: Iterable[Atom], wake_any: bool) -> None:
        self._status[r] = SLEEPING
        self._sleep_since[r] = self.time
        atoms = tuple(wake)
        self._sleep_atoms[r] = atoms
        for a in atoms:
            if a.is_pattern:
                self._sleep_patterns.append((a, r))
            else:
                self._sleep_on.setdefault(a, set()).add(r)
        if wake_any:
            self._sleep_every.add(r)

    def _wake(self, r: int) -> None:
        for a in self._sleep_atoms[r]:
            group = self._sleep_on.get(a)
            if group is not None:
                group.discard(r)
                if not group:
                    del self._sleep_on[a]
        self._sleep_atoms[r] = ()
        self._sleep_every.discard(r)
        if self._sleep_patterns:
            self._sleep_patterns = [x for x in self._sleep_patterns if x[1] != r]
        if self.record:
            self._log(r, SLEEP, self._sleep_since[r], self.time, self._at[r])
        self._status[r] = READY
        self._queue.append(r)

    def _deactivate(self, r: int) -> None:
        self._status[r] = INACTIVE

    # -- read-only views (for policies, observations and rendering) -------------------------

    @property
    def num_robots(self) -> int:
        return self._R

    @property
    def num_nodes(self) -> int:
        return self._N

    @property
    def num_depots(self) -> int:
        return self._D

    @property
    def num_tasks(self) -> int:
        return self._T

    @property
    def num_types(self) -> int:
        return self._K

    @property
    def decisions(self) -> int:
        return self._decisions

    @property
    def tasks_done(self) -> int:
        return self._tasks_done

    def node_of(self, r: int) -> int:
        """The node robot ``r`` is at, or travelling to."""
        return self._at[r]

    def origin(self, r: int) -> int:
        """The node robot ``r`` set out from on the move in progress (its node when not moving)."""
        return self._origin[r]

    def departed(self, r: int) -> float:
        """When robot ``r`` started its last move."""
        return self._depart[r]

    def cargo(self, r: int) -> tuple[int, int]:
        """``(type, amount)`` robot ``r`` carries; ``(-1, 0)`` when empty."""
        return self._ctype[r], self._amount[r]

    def reserved(self, r: int) -> int:
        """How much of robot ``r``'s cargo its move in progress has reserved for the task it is
        travelling to (0 when it is not moving to a task that needs its cargo); the rest of
        its cargo is still free for other tasks."""
        res = self._reserve[r]
        return res[2] if res is not None else 0

    def status(self, r: int) -> int:
        """READY, BUSY, SLEEPING or INACTIVE."""
        return self._status[r]

    def busy_until(self, r: int) -> float:
        return self._busy_until[r]

    def position(self, r: int) -> np.ndarray:
        """Robot ``r``'s point in the workspace now (interpolated while it travels)."""
        a, b = self._origin[r], self._at[r]
        if a == b or self._busy_until[r] <= self._depart[r]:
            return self.node_xy[b].copy()
        f = (self.time - self._depart[r]) / (self._busy_until[r] - self._depart[r])
        f = min(max(f, 0.0), 1.0)
        out: np.ndarray = self.node_xy[a] + f * (self.node_xy[b] - self.node_xy[a])
        return out

    def remaining_need(self) -> np.ndarray:
        """``T x K`` remaining demand."""
        return np.array(self._rem, dtype=np.int64).reshape(self._T, self._K)

    def effective_need(self) -> np.ndarray:
        """``T x K`` remaining demand minus the cargo robots carry toward each task."""
        return np.array(self._eff, dtype=np.int64).reshape(self._T, self._K)

    def stock(self) -> np.ndarray:
        """``D x K`` depot stock."""
        return np.array(self._stock, dtype=np.int64).reshape(self._D, self._K)

    def completed(self, t: int) -> bool:
        return self._rem_total[t] == 0

    # scalar views: cheap enough to call inside a policy at every decision

    def remaining(self, t: int, k: int) -> int:
        """Remaining demand of task ``t`` (a task index, not a node) for cargo type ``k``."""
        return self._rem[t][k]

    def effective(self, t: int, k: int) -> int:
        """Remaining demand of task ``t`` for type ``k`` minus the cargo on its way there."""
        return self._eff[t][k]

    def remaining_total(self) -> int:
        """Remaining demand summed over all tasks and types."""
        return sum(self._rem_total)

    def effective_total(self, k: int) -> int:
        """Effective need of type ``k`` summed over all tasks."""
        return self._eff_total[k]

    def needing(self, k: int) -> int:
        """The task *nodes* (a bit set) whose effective need of type ``k`` is positive."""
        return self._need_bits[k]

    def stock_of(self, d: int, k: int) -> int:
        """Stock of type ``k`` at depot ``d``."""
        return self._stock[d][k]

    def capacity(self, r: int) -> Sequence[int]:
        """Robot ``r``'s capacity per cargo type (read only)."""
        return self._caps[r]

    def dist(self, a: int, b: int) -> float:
        """Euclidean distance between nodes ``a`` and ``b``."""
        return self._dist[a][b]

    def distance_row(self, a: int) -> Sequence[float]:
        """Distances from node ``a`` to every node (read only)."""
        return self._dist[a]

    def nearest(self, p: int, candidates: int) -> int:
        """The node of ``candidates`` (a bit set) nearest to node ``p``; ties to the lowest id."""
        if candidates.bit_count() <= 8:
            row = self._dist[p]
            return min(bits(candidates), key=lambda n: (row[n], n))
        for n in self._order[p]:
            if candidates >> n & 1:
                return n
        raise ValueError("no candidate node")

    def shield(self) -> Shield:
        """The enforcement shield (read it; stepping it yourself breaks the episode)."""
        return self._shield


def _bitset(nodes: Any) -> int:
    x = 0
    for n in nodes:
        x |= 1 << n
    return x


def _formula(f: Any) -> Formula:
    formula: Formula = f.to_formula() if hasattr(f, "to_formula") else as_formula(f)
    return formula
