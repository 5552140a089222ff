"""The vector env's episodes as arrays, started, stepped and observed by the compiled kernels
(:mod:`robosched.env.kernel`, :mod:`robosched.env.kernel_obs`).

Used when no instance the vector env can play has clauses. An episode is its instance, the
instance's observation :class:`~robosched.env.observation.Tables` (the columns that never
change) and a slot of every array; no :class:`~robosched.sim.Simulator` runs it. One is made,
in the arrays' state, only when someone asks for it (:meth:`EpisodeArrays.sim`); the state
itself is :meth:`EpisodeArrays.state`, the same value the simulator would hold.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Mapping
from typing import Any

import numpy as np

from robosched.env.kernel import begin_all, step_all
from robosched.env.kernel_obs import observe_all
from robosched.env.kernel_sim import REASONS, RUNNING
from robosched.env.lockstep import Rules
from robosched.env.observation import Tables, feature_names
from robosched.env.slots import ALL_FORCED
from robosched.errors import SimulationError
from robosched.instance import Instance, resolve_seed
from robosched.sim import (
    BUSY,
    READY,
    EpisodeResult,
    EpisodeState,
    Mask,
    Params,
    SimSnapshot,
    Simulator,
)
from robosched.sim.masks import LOAD, MOVE, UNLOAD
from robosched.sim.sleep import Sleepers

__all__ = ["EpisodeArrays"]

_MASK64 = (1 << 64) - 1


class EpisodeArrays:
    """The state and observations of ``num_envs`` episodes without clauses, one array per field
    with the env first.

    The interface of :class:`~robosched.env.lockstep.ObjectEpisodes`: :meth:`begin` an episode
    in a slot, :meth:`step` them all, :meth:`final` for the ones that ended; the observation
    arrays, ``mask``, ``robot``, ``time``, ``tasks_done``.

    Args:
        num_envs: the number of episodes.
        rules: what every step follows (reward, ``skip_forced``, the flat layout).
        max_robots / max_depots / max_tasks: the padding; ``num_types`` the cargo types.
        params: the simulators' physical constants.
    """

    def __init__(
        self,
        num_envs: int,
        *,
        rules: Rules,
        num_types: int,
        max_robots: int,
        max_depots: int,
        max_tasks: int,
        params: Params,
    ) -> None:
        n, MR, MD, MT, K = num_envs, max_robots, max_depots, max_tasks, num_types
        MN = MD + MT
        self.n, self.MR, self.MD, self.MT, self.K, self.MN = n, MR, MD, MT, K, MN
        self.num_actions = MN + K + 1
        self.params = params
        self.rules = rules
        self._size = dict(params=params, max_robots=MR, max_depots=MD, max_tasks=MT, num_types=K)
        i8, f8 = np.int64, np.float64
        # per env
        self.sizes = np.zeros((n, 3), i8)  # R, D, T
        self.time = np.zeros(n)
        self.travel = np.zeros(n)
        self.tasks_done = np.zeros(n, i8)
        self.decisions = np.zeros(n, i8)
        self.ended = np.zeros(n, np.bool_)
        self.reason = np.zeros(n, i8)
        self.robot = np.zeros(n, i8)
        self.queue = np.zeros((n, MR), i8)
        self.qhead = np.zeros(n, i8)
        self.qlen = np.zeros(n, i8)
        self.rng = np.zeros((n, 6), np.uint64)
        # per robot
        self.at = np.zeros((n, MR), i8)
        self.origin = np.zeros((n, MR), i8)
        self.depart = np.zeros((n, MR), f8)
        self.amount = np.zeros((n, MR), i8)
        self.ctype = np.full((n, MR), -1, i8)
        self.busy = np.zeros((n, MR), f8)
        self.status = np.zeros((n, MR), i8)
        self.rtravel = np.zeros((n, MR), f8)
        self.res = np.full((n, MR, 3), -1, i8)  # task, type, amount of a move's reservation
        self.caps = np.zeros((n, MR, K), i8)
        # per task and depot
        self.rem = np.zeros((n, MT, K), i8)
        self.rem_total = np.zeros((n, MT), i8)
        self.completion = np.full((n, MT), math.nan)
        self.eff = np.zeros((n, MT, K), i8)
        # per type, over the tasks: [0] how many have an effective need > 0, [1] the remaining
        # need, [2] the effective need's positive part (kept as the kernels change them)
        self.need = np.zeros((n, 3, K), i8)
        self.dirty = np.zeros((n, MT), np.uint8)  # task rows the observation must re-read
        self.seen = np.zeros((n, MR, 3), i8)  # what each robot row was last written with
        self.stock = np.zeros((n, MD, K), i8)
        # each episode's tables
        self.dist = np.zeros((n, MN, MN), f8)
        self.flat_op = np.full((n, self.num_actions), -1, i8)
        self.flat_arg = np.full((n, self.num_actions), -1, i8)
        self.xy = np.zeros((n, MN, 2), f8)
        self.travel_time = np.zeros((n, MN, MN), np.float32)  # / t_max, node to node
        self.inv_cap = np.zeros((n, MR, K), f8)
        self.inv_stock0 = np.zeros((n, MD, K), f8)
        self.inv_need0 = np.zeros((n, K), f8)
        p = params
        self.consts = np.array(
            [p.speed, p.load_time, p.unload_time, p.t_max, rules.shaping, rules.penalty]
        )
        # the observation arrays
        names = feature_names(K)
        nr, nd, nt, ng = (len(names[k]) for k in ("robots", "depots", "tasks", "global"))
        f4 = np.float32
        self.robots = np.zeros((n, MR, nr), f4)
        self.depots = np.zeros((n, MD, nd), f4)
        self.tasks = np.zeros((n, MT, nt), f4)
        self.glob = np.zeros((n, ng), f4)
        self.robot_valid = np.zeros((n, MR), np.int8)
        self.depot_valid = np.zeros((n, MD), np.int8)
        self.task_valid = np.zeros((n, MT), np.int8)
        self.mask = np.zeros((n, self.num_actions), np.int8)
        #: each slot's instance
        self.instances: list[Instance | None] = [None] * n
        self._tables: list[Tables | None] = [None] * n
        # each slot's simulator of its instance (made when first asked for), and whether it is
        # in the arrays' state (restored since the last step)
        self._sims: list[Simulator | None] = [None] * n
        self._restored = np.zeros(n, np.bool_)
        #: what the step kernel reads and writes, after the actions and the rewards
        self._step_args = (
            self.flat_op, self.flat_arg, self.sizes, self.consts, rules.skip_forced, self.time,
            self.travel, self.tasks_done, self.decisions, self.ended, self.reason, self.robot,
            self.queue, self.qhead, self.qlen, self.rng, self.at, self.origin, self.depart,
            self.amount, self.ctype, self.busy, self.status, self.rtravel, self.res, self.caps,
            self.rem, self.rem_total, self.completion, self.eff, self.need, self.dirty,
            self.stock, self.dist, self.mask,
        )  # fmt: skip

    # -- episodes ------------------------------------------------------------------------------

    def load(self, e: int, instance: Instance, tables: Tables, distance: np.ndarray) -> None:
        """Slot ``e`` holds a new episode of ``instance`` (whose observation tables are
        ``tables`` and node distances ``distance``) at time 0, before anything happened: call
        :meth:`start` next."""
        R, D, T, N, K = tables.R, tables.D, tables.T, tables.N, self.K
        if self._tables[e] is not tables:
            self._tables[e] = tables
            self.sizes[e] = (R, D, T)
            self.dist[e] = 0.0
            self.dist[e, :N, :N] = distance
            self.xy[e] = 0.0
            self.xy[e, :N] = tables.xy
            self.travel_time[e] = 0.0
            self.travel_time[e, :N, :N] = tables.travel
            self.caps[e] = 0
            self.caps[e, :R] = instance.robot_capacities
            self.inv_cap[e] = 0.0
            self.inv_cap[e, :R] = tables.inv_cap
            self.inv_stock0[e] = 0.0
            self.inv_stock0[e, :D] = tables.inv_stock0
            self.inv_need0[e] = tables.inv_need0
            op, arg = self.flat_op[e], self.flat_arg[e]
            op[:] = -1
            arg[:] = -1
            op[tables.node_pad] = MOVE
            arg[tables.node_pad] = np.arange(N)
            op[self.MN : self.MN + K] = LOAD
            arg[self.MN : self.MN + K] = np.arange(K)
            op[self.MN + K] = UNLOAD
            self.robot_valid[e] = tables.robot_valid
            self.depot_valid[e] = tables.depot_valid
            self.task_valid[e] = tables.task_valid
        if self.instances[e] is not instance:
            self._sims[e] = None
        self.instances[e] = instance
        self.robots[e] = tables.static_robots
        self.depots[e] = tables.static_depots
        self.tasks[e] = tables.static_tasks
        self.glob[e] = tables.static_global
        self.time[e] = self.travel[e] = 0.0
        self.tasks_done[e] = self.decisions[e] = 0
        self.ended[e] = False
        self.reason[e] = RUNNING
        self.robot[e] = -1
        self.rng[e] = _pack(np.random.default_rng(resolve_seed(None, instance)).bit_generator.state)
        start = instance.robot_start_depot
        self.at[e, :R] = start
        self.origin[e, :R] = start
        self.depart[e] = 0.0
        self.amount[e] = 0
        self.ctype[e] = -1
        self.busy[e] = 0.0
        self.status[e] = READY
        self.rtravel[e] = 0.0
        self.res[e] = -1
        self.rem[e] = 0
        self.rem[e, :T] = instance.task_demands
        self.rem_total[e] = self.rem[e].sum(axis=1)
        self.completion[e] = math.nan
        self.eff[e] = self.rem[e]
        self.need[e, 0] = (self.eff[e] > 0).sum(axis=0)
        self.need[e, 1] = self.need[e, 2] = self.rem[e].sum(axis=0)
        self.dirty[e] = 1
        self.seen[e] = -9
        self.stock[e] = 0
        self.stock[e, :D] = instance.depot_stock
        self.mask[e] = 0
        self._restored[e] = False

    def start(self, envs: np.ndarray, *, skip_forced: bool) -> np.ndarray:
        """Run the episodes just loaded into slots ``envs`` to their first decision (see
        :func:`robosched.env.kernel.begin_all`); per env, 0: a robot decides, 1: the episode
        ended before any decision, 2: it ended within the forced decisions of its start."""
        outcome = np.zeros(self.n, np.int64)
        begin_all(
            envs, self.flat_op, self.flat_arg, self.sizes, self.consts, skip_forced, outcome,
            self.time, self.travel, self.tasks_done, self.decisions, self.ended, self.reason,
            self.robot, self.queue, self.qhead, self.qlen, self.rng, self.at, self.origin,
            self.depart, self.amount, self.ctype, self.busy, self.status, self.rtravel,
            self.res, self.caps, self.rem, self.rem_total, self.completion, self.eff,
            self.need, self.dirty, self.stock, self.dist, self.mask,
        )  # fmt: skip
        return outcome[envs]

    def begin(self, i: int, instance: Instance, *, same: bool) -> bool:
        """Start an episode of ``instance`` in slot ``i`` (``same``: the slot's last instance
        again) and run it to its first decision; False if it ended before any.

        Raises:
            SimulationError: with ``skip_forced``, every decision of the episode is forced.
        """
        tables = self._tables[i]
        distance = self.dist[i]
        if not same or tables is None:
            distance = instance.node_distances()
            tables = Tables.of(
                instance,
                xy=instance.node_positions(),
                distance=distance,
                **self._size,  # type: ignore[arg-type]
            )
        self.load(i, instance, tables, distance)
        envs = np.array([i])
        outcome = int(self.start(envs, skip_forced=self.rules.skip_forced)[0])
        if outcome == 1:
            return False
        if outcome == 2:
            raise SimulationError(ALL_FORCED)
        self.observe(envs)
        return True

    def step(self, acts: np.ndarray, allowed: np.ndarray) -> tuple[np.ndarray, list[int]]:
        """Step every slot's episode (see :func:`robosched.env.kernel.step_all`) and observe
        it; the rewards and the slots whose episode ended."""
        rewards = np.zeros(self.n)
        step_all(acts, allowed, rewards, *self._step_args)
        stepped = allowed.nonzero()[0]  # (a refused action changed nothing)
        self._restored[stepped] = False
        self.observe(stepped)
        return rewards, self.ended.nonzero()[0].tolist()

    def final(self, i: int) -> tuple[dict[str, np.ndarray], EpisodeResult]:
        """The final observation and the result of slot ``i``'s ended episode."""
        obs = {
            "robots": self.robots[i].copy(),
            "depots": self.depots[i].copy(),
            "tasks": self.tasks[i].copy(),
            "global": self.glob[i].copy(),
            "robot_valid": self.robot_valid[i].copy(),
            "depot_valid": self.depot_valid[i].copy(),
            "task_valid": self.task_valid[i].copy(),
            "action_mask": np.zeros(self.num_actions, np.int8),
        }
        return obs, EpisodeResult.of_episode(self.state(i), {}, t_max=self.params.t_max)

    def refresh(self) -> None:
        """Nothing to do: every step and start observes its episodes."""

    def instance(self, i: int) -> Instance:
        inst = self.instances[i]
        if inst is None:
            raise SimulationError("no episode yet: call reset()")
        return inst

    def deciding(self, i: int) -> int:
        """The robot deciding in slot ``i``, -1 when its episode is over."""
        return -1 if self.ended[i] else int(self.robot[i])

    def observe(self, envs: np.ndarray) -> None:
        """Write the changing columns of these envs' observations."""
        observe_all(
            envs, self.sizes, self.params.t_max, self.MT, self.MR, self.time, self.tasks_done,
            self.robot, self.at, self.origin, self.depart, self.amount, self.ctype, self.busy,
            self.status, self.caps, self.rem, self.rem_total, self.eff, self.need, self.stock,
            self.xy, self.travel_time, self.inv_cap, self.inv_stock0, self.inv_need0, self.dirty,
            self.seen, self.robots, self.depots, self.tasks, self.glob,
        )  # fmt: skip

    # -- the simulators ------------------------------------------------------------------------

    def sim(self, e: int) -> Simulator:
        """A simulator of slot ``e``'s episode in the arrays' state: one per instance, made when
        first asked for and restored to the arrays' state when asked for after a step (a
        restore costs an eighth of making one at tier 4). Read it; the arrays never do."""
        sim = self._sims[e]
        if sim is None:
            sim = self._sims[e] = Simulator(self.instance(e), params=self.params)
        if not self._restored[e]:
            sim.restore(SimSnapshot(self.state(e), sim.shield_view.snapshot(), self._unpack(e), 0))
            self._restored[e] = True
        return sim

    def state(self, e: int) -> EpisodeState:
        """Slot ``e``'s episode as the simulator's state value."""
        R, D, T = (int(x) for x in self.sizes[e])
        K = self.K
        status = self.status[e, :R].tolist()
        busy = self.busy[e, :R].tolist()
        eff = self.eff[e, :T].tolist()
        need_bits = [0] * K
        for t, row in enumerate(eff):
            for k, v in enumerate(row):
                if v > 0:
                    need_bits[k] |= 1 << (D + t)
        res = self.res[e, :R].tolist()
        ended = bool(self.ended[e])
        robot = None if ended else int(self.robot[e])
        qh, ql = int(self.qhead[e]), int(self.qlen[e])
        queue = deque(int(self.queue[e, (qh + i) % self.MR]) for i in range(ql))
        return EpisodeState(
            time=float(self.time[e]),
            at=self.at[e, :R].tolist(),
            origin=self.origin[e, :R].tolist(),
            depart=self.depart[e, :R].tolist(),
            ctype=self.ctype[e, :R].tolist(),
            amount=self.amount[e, :R].tolist(),
            busy_until=busy,
            status=status,
            reserve=[None if x[0] < 0 else (x[0], x[1], x[2]) for x in res],
            rem=self.rem[e, :T].tolist(),
            rem_total=self.rem_total[e, :T].tolist(),
            eff=eff,
            eff_total=self.eff[e, :T].sum(axis=0).tolist(),
            need_bits=need_bits,
            stock=self.stock[e, :D].tolist(),
            completion=self.completion[e, :T].tolist(),
            tasks_done=int(self.tasks_done[e]),
            travel=float(self.travel[e]),
            robot_travel=self.rtravel[e, :R].tolist(),
            decisions=int(self.decisions[e]),
            sleepers=Sleepers(R),
            heap=sorted((busy[r], r) for r in range(R) if status[r] == BUSY),
            queue=queue,
            robot=robot,
            mask=None if ended else self._mask_of(e, D),
            ended=ended,
            reason=REASONS[int(self.reason[e])],
        )

    def _mask_of(self, e: int, D: int) -> Mask:
        m = self.mask[e]
        MD, MN, K = self.MD, self.MN, self.K
        move = 0
        for i in np.flatnonzero(m[:MN]).tolist():
            move |= 1 << (i if i < MD else D + i - MD)
        load = 0
        for k in np.flatnonzero(m[MN : MN + K]).tolist():
            load |= 1 << k
        return Mask(unload=bool(m[MN + K]), load=load, move=move)

    def _unpack(self, e: int) -> dict[str, Any]:
        hi, lo, ihi, ilo, has32, word = (int(x) for x in self.rng[e])
        return {
            "bit_generator": "PCG64",
            "state": {"state": hi << 64 | lo, "inc": ihi << 64 | ilo},
            "has_uint32": has32,
            "uinteger": word,
        }


def _pack(state: Mapping[str, Any]) -> list[int]:
    """A PCG64 generator's state as the kernel's six words."""
    st, inc = int(state["state"]["state"]), int(state["state"]["inc"])
    return [
        st >> 64,
        st & _MASK64,
        inc >> 64,
        inc & _MASK64,
        int(state["has_uint32"]),
        int(state["uinteger"]),
    ]
