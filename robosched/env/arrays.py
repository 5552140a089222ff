"""The vector env's episodes as arrays, stepped and observed by the compiled kernels
(:mod:`robosched.env.kernel`, :mod:`robosched.env.kernel_obs`).

Used when no instance the vector env can play has clauses. Each env still has its
:class:`~robosched.sim.Simulator` and :class:`~robosched.env.observation.Observer`: the simulator
starts the episode (its ``reset`` runs to the first decision, and the arrays copy its state), and
is brought to the arrays' state when someone reads it (:meth:`EpisodeArrays.sim`) or when the
episode ends (its :class:`~robosched.sim.EpisodeResult`); the observer gives the columns that
never change.
"""

from __future__ import annotations

import math
from collections import deque

import numpy as np

from robosched.env.kernel import COMPLETED, REASONS, step_all
from robosched.env.kernel_obs import observe_all
from robosched.env.observation import Observer
from robosched.sim import BUSY, EpisodeState, Mask, Params, SimSnapshot, Simulator
from robosched.sim.masks import LOAD, MOVE, UNLOAD, bits
from robosched.sim.sleep import Sleepers

__all__ = ["EpisodeArrays"]

_MASK64 = (1 << 64) - 1


class EpisodeArrays:
    """The state and observations of ``num_envs`` episodes without clauses, one array per field
    with the env first.

    Args:
        num_envs: the number of episodes.
        max_robots / max_depots / max_tasks: the padding; ``num_types`` the cargo types.
        params: the simulators' physical constants.
    """

    def __init__(
        self,
        num_envs: int,
        *,
        max_robots: int,
        max_depots: int,
        max_tasks: int,
        num_types: int,
        params: Params,
        feature_sizes: tuple[int, int, int, int],
    ) -> None:
        n, MR, MD, MT, K = num_envs, max_robots, max_depots, max_tasks, num_types
        MN = MD + MT
        self.n, self.MR, self.MD, self.MT, self.K, self.MN = n, MR, MD, MT, K, MN
        self.num_actions = MN + K + 1
        self.params = params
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
        self.need = np.zeros((n, K), i8)  # per type, the tasks whose effective need is > 0
        self.stock = np.zeros((n, MD, K), i8)
        # each episode's tables
        self.dist = np.zeros((n, MN, MN), f8)
        self.flat_op = np.full((n, self.num_actions), -1, i8)
        self.flat_arg = np.full((n, self.num_actions), -1, i8)
        self.xy = np.zeros((n, MN, 2), f8)
        self.here = np.zeros((n, MN, MN, 4), np.float32)
        self.inv_cap = np.zeros((n, MR, K), f8)
        self.inv_stock0 = np.zeros((n, MD, K), f8)
        self.inv_need0 = np.zeros((n, K), f8)
        p = params
        self.consts = np.array([p.speed, p.load_time, p.unload_time, p.t_max, 0.0, 0.0])
        # the observation arrays
        nr, nd, nt, ng = feature_sizes
        f4 = np.float32
        self.robots = np.zeros((n, MR, nr), f4)
        self.depots = np.zeros((n, MD, nd), f4)
        self.tasks = np.zeros((n, MT, nt), f4)
        self.glob = np.zeros((n, ng), f4)
        self.robot_valid = np.zeros((n, MR), np.int8)
        self.depot_valid = np.zeros((n, MD), np.int8)
        self.task_valid = np.zeros((n, MT), np.int8)
        self.mask = np.zeros((n, self.num_actions), np.int8)
        self._effcol = np.zeros(MT)
        self._sims: list[Simulator | None] = [None] * n
        self._synced = np.zeros(n, np.bool_)  # the simulator holds the arrays' state

    # -- episodes ------------------------------------------------------------------------------

    def load(self, e: int, ob: Observer, *, tables: bool = True) -> None:
        """Slot ``e`` takes over the episode of ``ob``'s simulator, which has just reset (or
        applied the forced decisions of its start): a robot is deciding. ``tables=False``: the
        same instance as the slot's last episode."""
        sim = ob.sim
        s = sim.state
        R, D, T, N, K = ob.R, ob.D, ob.T, ob.N, self.K
        if tables:
            self.sizes[e] = (R, D, T)
            layout = sim.layout
            self.dist[e] = 0.0
            self.dist[e, :N, :N] = layout.distance
            self.xy[e] = 0.0
            self.xy[e, :N] = ob.xy
            self.here[e] = 0.0
            self.here[e, :N, :N] = ob.here
            self.caps[e] = 0
            self.caps[e, :R] = layout.caps
            self.inv_cap[e] = 0.0
            self.inv_cap[e, :R] = ob.inv_cap
            self.inv_stock0[e] = 0.0
            self.inv_stock0[e, :D] = ob.inv_stock0
            self.inv_need0[e] = ob.inv_need0
            pad = ob.node_pad
            op, arg = self.flat_op[e], self.flat_arg[e]
            op[:] = -1
            arg[:] = -1
            op[pad] = MOVE
            arg[pad] = np.arange(N)
            op[self.MN : self.MN + K] = LOAD
            arg[self.MN : self.MN + K] = np.arange(K)
            op[self.MN + K] = UNLOAD
            self.robot_valid[e] = ob.robot_valid
            self.depot_valid[e] = ob.depot_valid
            self.task_valid[e] = ob.task_valid
        self.robots[e] = ob.static_robots
        self.depots[e] = ob.static_depots
        self.tasks[e] = ob.static_tasks
        self.glob[e] = ob.static_global
        self.time[e] = s.time
        self.travel[e] = s.travel
        self.tasks_done[e] = s.tasks_done
        self.decisions[e] = s.decisions
        self.ended[e] = s.ended
        self.reason[e] = REASONS.index(s.reason)
        assert s.robot is not None and s.mask is not None and not s.sleepers
        self.robot[e] = s.robot
        q = list(s.queue)
        self.queue[e, : len(q)] = q
        self.qhead[e], self.qlen[e] = 0, len(q)
        self.rng[e] = _pack(sim.snapshot().rng)
        for name in ("at", "origin", "depart", "amount", "ctype", "status"):
            getattr(self, name)[e, :R] = getattr(s, name)
        self.busy[e, :R] = s.busy_until
        self.rtravel[e, :R] = s.robot_travel
        self.res[e] = -1
        for r, x in enumerate(s.reserve):
            if x is not None:
                self.res[e, r] = x
        self.rem[e] = 0
        self.rem[e, :T] = s.rem
        self.rem_total[e] = 0
        self.rem_total[e, :T] = s.rem_total
        self.completion[e] = math.nan
        self.completion[e, :T] = s.completion
        self.eff[e] = 0
        self.eff[e, :T] = s.eff
        self.need[e] = (self.eff[e] > 0).sum(axis=0)
        self.stock[e] = 0
        self.stock[e, :D] = s.stock
        m = self.mask[e]
        m[:] = 0
        m[ob.node_pad[list(bits(s.mask.move))]] = 1
        m[[self.MN + k for k in bits(s.mask.load)]] = 1
        m[self.MN + K] = s.mask.unload
        self._sims[e] = sim
        self._synced[e] = True

    def step(
        self,
        acts: np.ndarray,
        allowed: np.ndarray,
        *,
        shaping: float,
        penalty: float,
        skip_forced: bool,
    ) -> np.ndarray:
        """Step every episode (see :func:`robosched.env.kernel.step_all`); each env's reward."""
        self.consts[4], self.consts[5] = shaping, penalty
        rewards = np.zeros(self.n)
        step_all(
            acts, allowed, self.flat_op, self.flat_arg, self.sizes[:, 1:], self.consts,
            skip_forced, rewards, self.time, self.travel, self.tasks_done, self.decisions,
            self.ended, self.reason, self.robot, self.queue, self.qhead, self.qlen, self.rng,
            self.at, self.origin, self.depart, self.amount, self.ctype, self.busy, self.status,
            self.rtravel, self.res, self.caps, self.rem, self.rem_total, self.completion,
            self.eff, self.need, self.stock, self.dist, self.mask,
        )  # fmt: skip
        self._synced[allowed] = False
        return rewards

    def observe(self, envs: np.ndarray) -> None:
        """Write the changing columns of these envs' observations."""
        observe_all(
            envs, self.sizes, self.params.t_max, self.MT, self.MR, self.time, self.tasks_done,
            self.robot, self.at, self.origin, self.depart, self.amount, self.ctype, self.busy,
            self.status, self.caps, self.rem, self.rem_total, self.eff, self.stock, self.xy,
            self.here, self.inv_cap, self.inv_stock0, self.inv_need0, self.robots,
            self.depots, self.tasks, self.glob, self._effcol,
        )  # fmt: skip

    # -- the simulators ------------------------------------------------------------------------

    def sim(self, e: int) -> Simulator:
        """Slot ``e``'s simulator, brought to the arrays' state."""
        sim = self._sims[e]
        assert sim is not None
        if not self._synced[e]:
            sim.restore(
                SimSnapshot(self.state(e), sim.shield_view.snapshot(), self._unpack(e), 0)
            )
            self._synced[e] = True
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

    def completed(self, e: int) -> bool:
        return int(self.reason[e]) == COMPLETED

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

    def _unpack(self, e: int) -> dict[str, object]:
        hi, lo, ihi, ilo, has32, word = (int(x) for x in self.rng[e])
        return {
            "bit_generator": "PCG64",
            "state": {"state": hi << 64 | lo, "inc": ihi << 64 | ilo},
            "has_uint32": has32,
            "uinteger": word,
        }


def _pack(state: dict[str, object]) -> list[int]:
    """A PCG64 generator's state as the kernel's six words."""
    if state.get("bit_generator") != "PCG64":
        raise ValueError(f"the simulators' generators are PCG64, got {state.get('bit_generator')}")
    inner = state["state"]
    assert isinstance(inner, dict)
    st, inc = int(inner["state"]), int(inner["inc"])
    return [
        st >> 64,
        st & _MASK64,
        inc >> 64,
        inc & _MASK64,
        int(state["has_uint32"]),  # type: ignore[call-overload]
        int(state["uinteger"]),  # type: ignore[call-overload]
    ]
