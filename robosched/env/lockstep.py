"""The vector env's step of its simulators: every env's episode stepped with its action, and a
record of what the step changed that the batched observation must re-read (see
:mod:`robosched.env.vector` and :class:`~robosched.env.batch.BatchObserver`)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from robosched.env.batch import BatchObserver
from robosched.env.observation import Observer
from robosched.env.slots import ALL_FORCED, Episode, action_table, forced, mask_bytes
from robosched.errors import SimulationError
from robosched.instance import Instance
from robosched.sim import BUSY, MOVE, Action, EpisodeResult, Mask, Simulator

__all__ = ["ObjectEpisodes", "Rules", "Touched", "advance"]


@dataclass(frozen=True, slots=True)
class Rules:
    """What every step of the vector env's episodes follows: the reward (``shaping``, the
    ``penalty`` of an action outside the mask, ``t_max``), ``skip_forced``, and the padded
    layout of the flat masks (``max_depots``, ``max_nodes``, ``num_actions``)."""

    shaping: float
    penalty: float
    t_max: float
    skip_forced: bool
    max_depots: int
    max_nodes: int
    num_actions: int


@dataclass(slots=True)
class Touched:
    """What one step changed, as ``(envs, indices)`` column lists: the robots that acted, and
    the depot and task rows their actions may have changed (a row may repeat)."""

    actor_envs: list[int] = field(default_factory=list)
    actors: list[int] = field(default_factory=list)
    depot_envs: list[int] = field(default_factory=list)
    depots: list[int] = field(default_factory=list)
    task_envs: list[int] = field(default_factory=list)
    tasks: list[int] = field(default_factory=list)


def advance(
    eps: list[Episode],
    acts: list[int],
    allowed: list[bool],
    rules: Rules,
    *,
    robots: list[int],
    masks: list[bytes],
    results: dict[int, EpisodeResult],
    touched: Touched,
) -> tuple[list[float], list[int]]:
    """Step env ``i``'s simulator with flat action ``acts[i]`` where ``allowed[i]`` (else
    nothing happens and its reward is ``-rules.penalty``); with ``skip_forced`` also the forced
    decisions that follow.

    Updates, per env that stepped: ``robots[i]`` (the robot deciding next; kept at the last one
    when the episode ended), ``masks[i]`` (the next decision's flat mask as bit bytes),
    ``results[i]`` (the result of an episode that ended) and the episode's ``pending`` moves;
    records in ``touched`` the robots that acted and the rows they touched. Returns each env's
    reward and the envs whose episode ended, in order.
    """
    ai, ar = touched.actor_envs, touched.actors
    di, dr = touched.depot_envs, touched.depots
    ti, tr = touched.task_envs, touched.tasks
    shaping, penalty, t_max = rules.shaping, rules.penalty, rules.t_max
    skip_forced = rules.skip_forced
    md, mn, unload_bit = rules.max_depots, rules.max_nodes, rules.num_actions - 1
    nbytes = (rules.num_actions + 7) // 8
    rewards: list[float] = []
    ended: list[int] = []
    for i, a in enumerate(acts):
        if not allowed[i]:
            rewards.append(-penalty)
            continue
        s, step, nd, T, pend, table = eps[i].fast
        act = table[a]
        total = more = 0.0
        first = True
        while True:
            r: int = s.robot  # type: ignore[assignment]
            p = s.at[r]
            before = s.tasks_done
            nxt = step(act)  # type: ignore[arg-type]
            reward = shaping * (s.tasks_done - before) / T
            ai.append(i)
            ar.append(r)
            op, arg = act  # type: ignore[misc]
            res = s.reserve[r]
            pend[r] = -1 if res is None else res[0]
            if op == MOVE:
                if res is not None:  # the cargo it carries is taken off the task's need
                    ti.append(i)
                    tr.append(arg - nd)
                elif arg < nd and (skip_forced or s.status[r] != BUSY):
                    # it arrived (at once, or during the forced decisions that follow) and
                    # returned its cargo there
                    di.append(i)
                    dr.append(arg)
            elif p >= nd:  # an UNLOAD at a task
                ti.append(i)
                tr.append(p - nd)
            else:  # a LOAD or UNLOAD at a depot
                di.append(i)
                dr.append(p)
            if skip_forced and p < nd and op == MOVE:
                # it may have arrived here with cargo earlier in this step, unseen
                di.append(i)
                dr.append(p)
            if nxt is None:
                result = results[i] = eps[i].sim.result()
                reward += -result.makespan if result.success else -t_max
                ended.append(i)
            else:
                t = pend[nxt]
                if t >= 0:  # deciding gives back the need its move took
                    pend[nxt] = -1
                    ti.append(i)
                    tr.append(t)
                robots[i] = nxt
            if first:
                total, first = float(reward), False
            else:
                more += float(reward)
            if nxt is None or not skip_forced:
                break
            act = forced(s.mask)  # type: ignore[arg-type]
            if act is None:
                break
        if nxt is not None:
            m: Mask = s.mask  # type: ignore[assignment]
            move = m.move
            if nd != md:
                move = (move & ((1 << nd) - 1)) | ((move >> nd) << md)
            bits = move | (m.load << mn) | (m.unload << unload_bit)
            masks[i] = bits.to_bytes(nbytes, "little")  # slots.mask_bytes, inlined
        # the single env adds the forced decisions' rewards up first, then to the choice's
        rewards.append(total + more if skip_forced else total)
    return rewards, ended


class ObjectEpisodes:
    """The vector env's episodes as :class:`~robosched.sim.Simulator` objects, stepped one by
    one (:func:`advance`) and observed in one batch (:class:`~robosched.env.batch.BatchObserver`):
    the episodes that may have clauses (the shield is Python's).

    The same interface as :class:`~robosched.env.arrays.EpisodeArrays`: :meth:`begin` an
    episode in a slot, :meth:`step` them all, :meth:`final` for the ones that ended; the
    observation arrays, ``mask``, ``robot``, ``time``, ``tasks_done``.
    """

    def __init__(self, num_envs: int, *, rules: Rules, num_types: int, **sizes: Any) -> None:
        n = num_envs
        self.n = n
        self.rules = rules
        self.num_types = num_types
        self.max_robots, self.max_depots = sizes["max_robots"], sizes["max_depots"]
        self.max_tasks, self.params = sizes["max_tasks"], sizes["params"]
        self.batch = b = BatchObserver(n, num_types=num_types, **sizes)
        self.robots, self.depots, self.tasks, self.glob = b.robots, b.depots, b.tasks, b.glob
        self.robot_valid, self.depot_valid, self.task_valid = (
            b.robot_valid,
            b.depot_valid,
            b.task_valid,
        )
        self.time = b.time
        self.mask = np.zeros((n, rules.num_actions), np.int8)
        #: the deciding robot per env (the last one when its episode ended)
        self.robot = [0] * n
        self._eps: list[Episode | None] = [None] * n
        self._pending: list[list[int]] = [[] for _ in range(n)]
        self._mask_bytes = [b""] * n
        self._results: dict[int, EpisodeResult] = {}
        self._tables: dict[tuple[int, int], list[Action | None]] = {}

    @property
    def tasks_done(self) -> np.ndarray:
        return np.array([ep.state.tasks_done for ep in self._episodes()], dtype=np.int64)

    def sim(self, i: int) -> Simulator:
        return self._episode(i).sim

    def instance(self, i: int) -> Instance:
        return self._episode(i).ob.instance

    def deciding(self, i: int) -> int:
        """The robot deciding in slot ``i``, -1 when its episode is over."""
        robot = self._episode(i).state.robot
        return -1 if robot is None else robot

    def begin(self, i: int, instance: Instance, *, same: bool) -> bool:
        """Start an episode of ``instance`` in slot ``i`` (``same``: the slot's last instance
        again) and run it to its first decision; False if it ended before any.

        Raises:
            SimulationError: with ``skip_forced``, every decision of the episode is forced.
        """
        ep = self._eps[i] if same else None
        if ep is None:
            ep = self._episode_of(instance)
        robot = ep.sim.reset()
        if robot is None:
            return False
        ep.start()  # (the observer's own caches are filled only for the final observation)
        if self.rules.skip_forced:
            robot = self._apply_forced(ep, robot)
        self._eps[i] = ep
        self.robot[i] = robot
        self._pending[i] = ep.pending
        self._mask_bytes[i] = mask_bytes(
            ep.state.mask,  # type: ignore[arg-type]
            ep.depots,
            max_depots=self.max_depots,
            max_nodes=self.rules.max_nodes,
            num_types=self.num_types,
        )
        self.batch.load(i, ep.ob, robot, tables=not same)
        return True

    def step(self, acts: np.ndarray, allowed: np.ndarray) -> tuple[np.ndarray, list[int]]:
        """Step every slot's episode; the rewards and the slots whose episode ended."""
        touched = Touched()
        rewards, ended = advance(
            self._episodes(),
            acts.tolist(),
            allowed.tolist(),
            self.rules,
            robots=self.robot,
            masks=self._mask_bytes,
            results=self._results,
            touched=touched,
        )
        t = touched
        self.batch.update(
            self.robot,
            (t.actor_envs, t.actors),
            (t.depot_envs, t.depots),
            (t.task_envs, t.tasks),
            self._pending,
        )
        return np.array(rewards), ended

    def final(self, i: int) -> tuple[dict[str, np.ndarray], EpisodeResult]:
        """The final observation and the result of slot ``i``'s ended episode."""
        ob = self._episode(i).ob
        ob.start()
        nothing = np.zeros(self.rules.num_actions, dtype=bool)
        return ob.observe(self.robot[i], nothing), self._results.pop(i)

    def refresh(self) -> None:
        """Bring the observations and masks up to date after the steps and starts."""
        self.batch.refresh()
        raw = np.frombuffer(b"".join(self._mask_bytes), np.uint8).reshape(self.n, -1)
        self.mask[...] = np.unpackbits(raw, axis=1, bitorder="little")[:, : self.rules.num_actions]

    def _episodes(self) -> list[Episode]:
        return [self._episode(i) for i in range(self.n)]

    def _episode(self, i: int) -> Episode:
        ep = self._eps[i]
        if ep is None:
            raise SimulationError("no episode yet: call reset()")
        return ep

    def _episode_of(self, inst: Instance) -> Episode:
        sim = Simulator(inst, params=self.params)
        ob = Observer(
            inst,
            sim,
            params=self.params,
            max_robots=self.max_robots,
            max_depots=self.max_depots,
            max_tasks=self.max_tasks,
            num_types=self.num_types,
        )
        key = (ob.D, ob.T)
        table = self._tables.get(key)
        if table is None:
            table = self._tables[key] = action_table(
                ob.D,
                ob.T,
                max_depots=self.max_depots,
                max_tasks=self.max_tasks,
                num_types=self.num_types,
            )
        return Episode(ob, table)

    def _apply_forced(self, ep: Episode, robot: int) -> int:
        """Apply the forced decisions at the start of an episode (their rewards are not the
        agent's, as in the single env's reset)."""
        s = ep.state
        while True:
            act = forced(s.mask)  # type: ignore[arg-type]
            if act is None:
                return robot
            nxt = ep.sim.step(act)
            if nxt is None:
                raise SimulationError(ALL_FORCED)
            robot = nxt
