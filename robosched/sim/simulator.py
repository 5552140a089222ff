"""The event-driven simulator of the reference problem (sections 3-5), shielded by ltlshield.

Each robot has a time at which it is next ready; the clock jumps to the earliest. Arrivals are
processed first, then every ready robot decides once, in an order shuffled by a generator seeded
per instance, each seeing the changes of those before it. A decision asks the robot's
:class:`~robosched.sim.masks.Mask`; an empty mask puts the robot to sleep (the shield blocks it
only for now: it is woken when an atom of the blocking clauses' ``wake_on`` occurs) or makes it
inactive (nothing it could ever do helps).

Events of the LTL trace, one atom per step: ``visit(rI, nJ)`` when robot I starts a move to node J,
``done(tK)`` when task K's last unit is unloaded (see :mod:`robosched.sim.shielding`).

The episode's state is one value, :class:`~robosched.sim.state.EpisodeState`; the simulator
drives it with the instance's :class:`~robosched.sim.layout.Layout` and its
:class:`~robosched.sim.shielding.ShieldView`.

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

import heapq
from collections.abc import Iterable

import numpy as np

from ltlshield import Atom
from robosched.errors import InvalidActionError, SimulationError
from robosched.instance import Instance, resolve_seed
from robosched.sim.layout import Layout
from robosched.sim.masks import LOAD, MOVE, UNLOAD, Action, Mask, has_work, options
from robosched.sim.params import Params
from robosched.sim.results import SLEEP, EpisodeResult, Segment
from robosched.sim.shielding import ShieldView
from robosched.sim.state import BUSY, INACTIVE, READY, SLEEPING, EpisodeState, SimSnapshot
from robosched.sim.views import SimulatorViews

__all__ = ["Simulator"]

_EPS = 1e-9


class Simulator(SimulatorViews):
    """One episode of an instance. Drive it with :meth:`reset` and :meth:`step`.

    Args:
        instance: the instance (its clauses are enforced and monitored).
        params: physical constants.
        seed: seeds the order of simultaneous decisions; defaults to the instance's seed.
        record: keep the schedule (:class:`Segment` list) for rendering.

    Attributes:
        layout: the instance's fixed tables (:class:`~robosched.sim.layout.Layout`).
        shield_view: its shields as the simulator asks them
            (:class:`~robosched.sim.shielding.ShieldView`).
        state: the episode's :class:`~robosched.sim.state.EpisodeState` (a property).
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
        self.seed = resolve_seed(seed, instance)
        self.record = bool(record)
        self.layout = layout = Layout.of(instance)
        self.node_xy = layout.node_xy
        self.distance = layout.distance
        self._dist = layout.dist  # policies ask for distances at every decision: one lookup away
        self.shield_view = ShieldView(instance, layout)
        # what every step reads, one attribute away
        self._D = layout.D
        self._speed = self.params.speed
        self._t_max = self.params.t_max
        self._shielded = self.shield_view.shielded
        self._rng = np.random.default_rng(self.seed)
        self._segments: list[Segment] = []
        self._state = EpisodeState.start(instance, np.random.default_rng(self.seed))

    # -- episode ----------------------------------------------------------------------------

    def reset(self) -> int | None:
        """Start the episode; return the first robot to decide (None if it ended at once)."""
        self.shield_view.reset()
        self._rng = np.random.default_rng(self.seed)
        self._segments = []
        self._state = s = EpisodeState.start(self.instance, self._rng)
        self._advance(s)
        return s.robot

    @property
    def state(self) -> EpisodeState:
        """The episode's state (read it; changing it breaks the episode)."""
        return self._state

    @property
    def time(self) -> float:
        """The clock."""
        return self._state.time

    @property
    def robot(self) -> int | None:
        """The robot that must decide now (None when the episode is over)."""
        return self._state.robot

    @property
    def mask(self) -> Mask:
        """The actions the deciding robot may take."""
        s = self._state
        if s.mask is None:
            raise SimulationError("no robot is deciding: call reset(), or the episode is over")
        return s.mask

    @property
    def done(self) -> bool:
        return self._state.ended

    def step(self, action: Action | tuple[int, int]) -> int | None:
        """Execute the deciding robot's action; return the next robot to decide, or None."""
        s = self._state
        if s.robot is None or s.mask is None:
            raise SimulationError("the episode is over (or not started): call reset()")
        r, mask = s.robot, s.mask
        if action not in mask:
            raise InvalidActionError(
                f"robot {r} cannot take {action!r} now; allowed: "
                f"{', '.join(map(str, mask.actions()))}"
            )
        op, arg = action
        s.robot = s.mask = None
        s.decisions += 1
        self._execute(s, r, int(op), int(arg))
        if not s.ended:
            self._advance(s)
        return s.robot

    def result(self) -> EpisodeResult:
        """The outcome; the episode must be over."""
        s = self._state
        if not s.ended:
            raise SimulationError(
                "the episode is still running (or not started): reset(), then step until step() "
                "returns None"
            )
        segments = list(self._segments)
        if self.record:  # robots still asleep: their sleep lasts to the end (not logged twice)
            segments += [
                self._sleep_segment(s, r) for r in range(self.layout.R) if s.status[r] == SLEEPING
            ]
        return EpisodeResult.of_episode(
            s, self.shield_view.verdicts(), t_max=self.params.t_max, segments=segments
        )

    # -- search support ---------------------------------------------------------------------

    def snapshot(self) -> SimSnapshot:
        """The whole episode, for :meth:`restore` (lookahead search, rollouts).

        Cheap: a copy of the state (flat lists), two shield snapshots and the generator state;
        the recorded schedule is append-only, so only its length is kept.
        """
        s = self._state
        if s.robot is None and not s.ended:  # reset() leaves a robot deciding or the end
            raise SimulationError("call reset() before snapshot()")
        return SimSnapshot(
            s.copy(),
            self.shield_view.snapshot(),
            self._rng.bit_generator.state,
            len(self._segments),
        )

    def restore(self, snap: SimSnapshot) -> None:
        """Return to a snapshot of this simulator (any number of times)."""
        if not isinstance(snap, SimSnapshot):
            raise TypeError("restore() takes a snapshot made by Simulator.snapshot()")
        self.shield_view.restore(snap.shields)
        self._state = snap.state.copy()
        self._rng.bit_generator.state = snap.rng
        del self._segments[snap.segments :]

    # -- the event loop ---------------------------------------------------------------------

    def _advance(self, s: EpisodeState) -> None:
        """Run until some robot must decide (sets ``robot``/``mask``) or the episode ends."""
        heap, queue = s.heap, s.queue
        t_max, D, decide = self._t_max, self._D, self._decide
        while True:
            while queue:
                r = queue.popleft()
                mask = decide(s, r)
                if mask is not None:
                    s.robot, s.mask = r, mask
                    return
            if not heap:
                self._end(s, "deadlock")
                return
            t = heap[0][0]
            if t > t_max:
                s.time = t_max
                self._end(s, "time limit")
                return
            s.time = t
            batch = []
            while heap and heap[0][0] <= t + _EPS:
                batch.append(heapq.heappop(heap)[1])
            at, amount = s.at, s.amount
            for r in batch:  # arrivals before decisions
                if amount[r] and at[r] < D and s.origin[r] != at[r]:
                    s.stock[at[r]][s.ctype[r]] += amount[r]
                    amount[r] = 0
                    s.ctype[r] = -1
                s.origin[r] = at[r]
                s.status[r] = READY
            if len(batch) > 1:
                batch.sort()
                queue.extend(batch[i] for i in self._rng.permutation(len(batch)))
            else:
                queue.extend(batch)

    def _end(self, s: EpisodeState, reason: str) -> None:
        s.ended = True
        s.reason = reason
        s.robot = s.mask = None

    def _decide(self, s: EpisodeState, r: int) -> Mask | None:
        """The mask of robot ``r``, or None after putting it to sleep or making it inactive."""
        layout, view = self.layout, self.shield_view
        res = s.reserve[r]
        if res is not None:
            s.reserve[r] = None
            s.add_effective(res[0], res[1], res[2], layout.D)
        if not self._shielded:  # every node reachable: has_work is a type with some need
            need = s.need_bits
            for k in layout.types[r]:
                if need[k]:
                    return options(s, layout, view, r, layout.all_bits, strict=True)
            s.status[r] = INACTIVE
            return None
        here = 1 << s.at[r]  # where it stands needs no visit: it may unload there
        reach = view.reach(r) | here
        work_now = has_work(s, layout, r, reach)
        if work_now:
            mask = options(s, layout, view, r, reach, strict=True)
            if mask is not None:
                return mask
        reach_cap, wake, wake_any = view.reach_cap(s, r)
        reach_cap |= here
        if not has_work(s, layout, r, reach_cap):
            s.status[r] = INACTIVE
            return None
        if not work_now:  # its work is all behind blocks: take cargo back, go to a depot
            mask = options(s, layout, view, r, reach, strict=True)
            if mask is not None:
                return mask
        if options(s, layout, view, r, reach_cap, strict=False) is None:
            s.status[r] = INACTIVE
        else:
            self._sleep(s, r, wake, wake_any)
        return None

    def _execute(self, s: EpisodeState, r: int, op: int, arg: int) -> None:
        now = s.time
        p = s.at[r]
        D = self._D
        if op == MOVE:
            d = self._dist[p][arg]
            s.travel += d
            s.robot_travel[r] += d
            until = now + d / self._speed
            a = s.amount[r]
            if a and arg >= D:
                t, k = arg - D, s.ctype[r]
                q = min(a, s.eff[t][k])
                if q > 0:
                    s.reserve[r] = (t, k, q)
                    s.add_effective(t, k, -q, D)
            s.at[r] = arg
            s.origin[r] = p
            s.depart[r] = now
            self._finish_op(s, r, until, MOVE, arg, p, s.ctype[r], s.amount[r])
            if self._shielded:
                view = self.shield_view
                bit = 1 << arg
                touch, mon = view.touch_bits[r], view.monitor_bits[r]
                atom = view.visit(r, arg) if (touch | mon) & bit else None
                self._record(s, atom if touch & bit else None, atom if mon & bit else None)
            return
        if op == LOAD:
            stock = s.stock[p]
            amount = min(self.layout.caps[r][arg], stock[arg])
            stock[arg] -= amount
            s.ctype[r] = arg
            s.amount[r] = amount
            self._finish_op(s, r, now + self.params.load_time, LOAD, p, p, arg, amount)
            return
        k, a = s.ctype[r], s.amount[r]
        if p < D:  # drop-off back to stock
            s.stock[p][k] += a
            s.amount[r], s.ctype[r] = 0, -1
            self._finish_op(s, r, now + self.params.unload_time, UNLOAD, p, p, k, a)
            return
        t = p - D
        q = min(a, s.rem[t][k])
        s.rem[t][k] -= q
        s.rem_total[t] -= q
        s.add_effective(t, k, -q, D)
        s.amount[r] = a - q
        if a == q:
            s.ctype[r] = -1
        self._finish_op(s, r, now + self.params.unload_time, UNLOAD, p, p, k, q)
        if s.rem_total[t] == 0:
            s.completion[t] = now
            s.tasks_done += 1
            if self._shielded:
                view = self.shield_view
                atom = view.done_atoms[t]
                self._record(
                    s,
                    atom if t in view.done_touched else None,
                    atom if t in view.monitor_done else None,
                )
            if s.tasks_done == self.layout.T:
                self._end(s, "completed")

    def _finish_op(
        self,
        s: EpisodeState,
        r: int,
        until: float,
        kind: int,
        node: int,
        origin: int,
        cargo: int,
        amount: int,
    ) -> None:
        """Robot ``r`` is busy with a MOVE, LOAD or UNLOAD (to ``node`` from ``origin``) until
        ``until``."""
        s.busy_until[r] = until
        s.status[r] = BUSY
        heapq.heappush(s.heap, (until, r))
        if self.record:
            self._segments.append(Segment(r, kind, s.time, until, node, origin, cargo, amount))

    # -- sleep-wake -------------------------------------------------------------------------

    def _record(self, s: EpisodeState, enforced: Atom | None, monitored: Atom | None) -> None:
        """Append one event to the trace; sleepers waiting for it wake up."""
        self.shield_view.step(enforced, monitored)
        if s.sleepers:
            for r in s.sleepers.woken_by(enforced):
                self._wake(s, r)

    def _sleep(self, s: EpisodeState, r: int, wake: Iterable[Atom], wake_any: bool) -> None:
        s.status[r] = SLEEPING
        s.sleepers.add(r, wake, wake_any, s.time)

    def _wake(self, s: EpisodeState, r: int) -> None:
        s.sleepers.remove(r)
        if self.record:
            self._segments.append(self._sleep_segment(s, r))
        s.status[r] = READY
        s.queue.append(r)

    @staticmethod
    def _sleep_segment(s: EpisodeState, r: int) -> Segment:
        """Robot ``r``'s sleep, from when it fell asleep to now."""
        return Segment(r, SLEEP, s.sleepers.since[r], s.time, s.at[r])
