"""The vector env's observations: one array per observation key for all its envs, kept up to date
in place (see :class:`BatchObserver`).

The values are those of :class:`~robosched.env.observation.Observer`, the single env's builder,
bit for bit: every column is computed by the same float64 expression, then stored as float32.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from robosched.env.observation import UNIT, Observer, feature_names
from robosched.sim import BUSY, INACTIVE, SLEEPING, EpisodeState, Params

__all__ = ["BatchObserver"]

_EPS = 1e-9  # as the single env's builder: a robot busy past now + _EPS is moving
_STOCK_RATIO_MAX = 2.0
#: the status code of a padding robot row (its status columns stay 0)
PAD_STATUS = 4
_STATUS_HOT = np.eye(PAD_STATUS + 1, PAD_STATUS, dtype=np.float32)  # row PAD_STATUS: all 0


class BatchObserver:
    """The observations of ``num_envs`` episodes, one array per key with the env first.

    Each env's slot holds a copy of its episode's tables (:meth:`load`, once per episode) and a
    mirror of the robots' and tasks' state as numpy arrays. After a step of every env,
    :meth:`update` is told which robots acted and which depot and task rows their actions
    touched; it finds the robots whose status changed (arrivals, sleep, wake-ups) by comparing
    the status lists at once, re-reads only those rows from the simulators' state, and then
    recomputes, for all envs in one pass, the columns that depend on the deciding robot or the
    clock (offsets, travel times, positions of moving robots, busy times, the time columns).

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
    ) -> None:
        n, MR, MD, MT, K = num_envs, max_robots, max_depots, max_tasks, num_types
        MN = MD + MT
        self.n, self.MR, self.MD, self.MT, self.K = n, MR, MD, MT, K
        self.params = params
        names = feature_names(K)
        f32 = np.float32
        #: the observation arrays (what the vector env returns)
        self.robots = np.zeros((n, MR, len(names["robots"])), f32)
        self.depots = np.zeros((n, MD, len(names["depots"])), f32)
        self.tasks = np.zeros((n, MT, len(names["tasks"])), f32)
        self.glob = np.zeros((n, len(names["global"])), f32)
        self.robot_valid = np.zeros((n, MR), np.int8)
        self.depot_valid = np.zeros((n, MD), np.int8)
        self.task_valid = np.zeros((n, MT), np.int8)
        # each episode's tables, nodes in the padded layout (depots, then tasks)
        self._here = np.zeros((n, MN, MN, 4), f32)
        self._xy = np.zeros((n, MN, 2))
        self._caps = np.zeros((n, MR, K))
        self._inv_cap = np.zeros((n, MR, K))
        self._inv_stock0 = np.zeros((n, MD, K))
        self._inv_need0 = np.zeros((n, K))
        # the mirror of each episode's state; nodes are padded indices
        self._at = np.zeros((n, MR), np.intp)
        self._origin = np.zeros((n, MR), np.intp)
        self._depart = np.zeros((n, MR))
        self._busy = np.zeros((n, MR))
        self._status = np.full((n, MR), PAD_STATUS, np.uint8)
        self._ctype = np.full((n, MR), -1, np.intp)
        self._amount = np.zeros((n, MR), np.int64)
        self._stock = np.zeros((n, MD, K), np.int64)
        self._rem = np.zeros((n, MT, K), np.int64)
        self._eff = np.zeros((n, MT, K))  # max(effective need, 0) / UNIT, float64
        self._ego = np.zeros(n, np.intp)
        self._time = np.zeros(n)
        self._done = np.zeros(n)  # fraction of tasks done
        # per env, in Python: its episode state, node map, depot count, padding of the status
        self._states: list[EpisodeState | None] = [None] * n
        self._pad: list[list[int]] = [[] for _ in range(n)]
        self._D = [0] * n
        self._T = [1] * n
        self._tail = [b""] * n
        self._onehot = np.eye(K + 1, K)  # row k one-hot, row -1 (no cargo) all zero
        self._envs = np.arange(n)
        self._pad_rows: tuple[np.ndarray, np.ndarray] = (np.zeros(0, np.intp),) * 2

    # -- a new episode in one slot -------------------------------------------------------------

    def load(self, i: int, ob: Observer, ego: int, *, tables: bool = True) -> None:
        """Slot ``i`` starts the episode of ``ob`` (its simulator just reset) with robot
        ``ego`` deciding; ``tables=False`` keeps the tables (the same instance again)."""
        K = self.K
        R, D, T = ob.R, ob.D, ob.T
        pad = ob.node_pad
        if tables:
            here = self._here[i]
            here[...] = 0.0
            here[np.ix_(pad, pad)] = ob.here
            self._xy[i] = 0.0
            self._xy[i, pad] = ob.xy
            for table, value in (
                (self._caps[i], ob.caps),
                (self._inv_cap[i], ob.inv_cap),
                (self._inv_stock0[i], ob.inv_stock0),
            ):
                table[...] = 0.0
                table[: len(value)] = value
            self._inv_need0[i] = ob.inv_need0
            self._pad[i] = pad.tolist()
            self._D[i], self._T[i] = D, T
            self.depot_valid[i] = ob.depot_valid
            self.task_valid[i] = ob.task_valid
            if len(self._tail[i]) != self.MR - R or not self.robot_valid[i].any():
                self._tail[i] = bytes([PAD_STATUS]) * (self.MR - R)
                self.robot_valid[i] = ob.robot_valid
                pi, pj = np.nonzero(self.robot_valid == 0)
                self._pad_rows = (pi, pj)
        self.robots[i] = ob.static_robots
        self.depots[i] = ob.static_depots
        self.tasks[i] = ob.static_tasks
        self.glob[i] = ob.static_global
        s = ob.sim.state
        self._states[i] = s
        pm = self._pad[i]
        self._at[i] = 0
        self._at[i, :R] = [pm[x] for x in s.at]
        self._origin[i] = 0
        self._origin[i, :R] = [pm[x] for x in s.origin]
        self._depart[i] = 0.0
        self._depart[i, :R] = s.depart
        self._busy[i] = 0.0
        self._busy[i, :R] = s.busy_until
        self._status[i] = PAD_STATUS
        self._status[i, :R] = s.status
        self._ctype[i] = -1
        self._ctype[i, :R] = s.ctype
        self._amount[i] = 0
        self._amount[i, :R] = s.amount
        self._stock[i] = 0
        self._stock[i, :D] = s.stock
        self._rem[i] = 0
        self._eff[i] = 0.0
        rows = np.arange(R)
        self._robot_rows(np.full(R, i), rows)
        self._active(np.array([i]))
        self._task_rows([i] * T, list(range(T)))
        self._need(np.array([i]))
        self._effective_need(np.array([i]))
        self._ego[i] = ego
        self.robots[i, ego, 2 * K + 10] = 1.0
        self._time[i] = s.time
        self._done[i] = s.tasks_done / T

    # -- after a step of every env --------------------------------------------------------------

    def update(
        self,
        egos: Sequence[int],
        actors: tuple[list[int], list[int]],
        depots: tuple[list[int], list[int]],
        tasks: tuple[list[int], list[int]],
        need: Sequence[int],
        pending: list[list[int]],
    ) -> None:
        """Bring every slot up to date after its simulator stepped.

        Args:
            egos: per env, the robot the observation is for (the deciding robot, or the last
                one when the episode is over).
            actors: ``(envs, robots)`` of the robots that acted.
            depots / tasks: ``(envs, rows)`` the actions touched (stock; remaining or
                effective need).
            need: the envs whose remaining need may have changed (an UNLOAD at a task).
            pending: per env and robot, the task whose effective need its move in progress
                has reserved cargo of (-1 if none); a robot that decides releases it. Robots
                that went to sleep or became inactive are settled here (their entries set to
                -1); the env settles the deciding robot itself.
        """
        states = self._states
        K = self.K
        # robots whose status changed: arrivals, robots put to sleep or made inactive, wake-ups
        tails = self._tail
        status = np.frombuffer(
            b"".join([bytes(s.status) + tails[i] for i, s in enumerate(states)]),  # type: ignore[union-attr]
            np.uint8,
        ).reshape(self.n, self.MR)
        old = self._status
        ci, cj = np.nonzero(status != old)
        ai, aj = actors
        if ci.size:
            old_status = old[ci, cj]
            new_status = status[ci, cj]
            old[...] = status
            # a robot that arrived or never moved stands where it was going
            self._origin[ci, cj] = self._at[ci, cj]
            # an arrival at a depot with cargo returns the cargo to its stock
            at = self._at[ci, cj]
            drop = np.flatnonzero(
                (old_status == BUSY) & (self._amount[ci, cj] > 0) & (at < np.take(self._D, ci))
            )
            di, dj = ci[drop].tolist(), cj[drop].tolist()
            for i, j in zip(di, dj, strict=True):
                s = states[i]
                self._ctype[i, j] = s.ctype[j]  # type: ignore[union-attr]
                self._amount[i, j] = s.amount[j]  # type: ignore[union-attr]
            depots[0].extend(di)
            depots[1].extend(at[drop].tolist())
            # robots decided without acting release what their move reserved
            asleep = np.flatnonzero((new_status == SLEEPING) | (new_status == INACTIVE))
            for i, j in zip(ci[asleep].tolist(), cj[asleep].tolist(), strict=True):
                t = pending[i][j]
                if t >= 0:
                    pending[i][j] = -1
                    tasks[0].append(i)
                    tasks[1].append(t)
            inactive = np.unique(ci[(new_status == INACTIVE) | (old_status == INACTIVE)])
            if inactive.size:
                self._active(inactive)
        if ai:
            self._read_actors(ai, aj)
        if ci.size or ai:
            ri = np.concatenate([ci, np.asarray(ai, np.intp)])
            rj = np.concatenate([cj, np.asarray(aj, np.intp)])
            self._robot_rows(ri, rj)
        if depots[0]:
            di, dj = depots
            self._stock[di, dj] = [states[i].stock[d] for i, d in zip(di, dj, strict=True)]  # type: ignore[union-attr]
        if tasks[0]:
            ti, tj = tasks
            self._task_rows(ti, tj)
            self._effective_need(np.unique(ti))
        if need:
            self._need(np.unique(need))
        ego = np.asarray(egos, np.intp)
        c = 2 * K + 10
        self.robots[self._envs, self._ego, c] = 0.0
        self.robots[self._envs, ego, c] = 1.0
        self._ego = ego
        self._time[:] = [s.time for s in states]  # type: ignore[union-attr]
        self._done[:] = [s.tasks_done / T for s, T in zip(states, self._T, strict=True)]  # type: ignore[union-attr]

    def refresh(self) -> None:
        """Recompute, for every env, the columns that depend on the deciding robot or the clock
        (call after :meth:`update` and any :meth:`load`)."""
        K, MD = self.K, self.MD
        E = self._envs
        t = self._time
        clock = np.minimum(np.maximum(t / self.params.t_max, 0.0), 1.0)
        ego = self._ego
        at = self._at
        p = at[E, ego]
        hp = self._here[E, p]  # (n, MN, 4): every node seen from the ego's node
        dest = hp[E[:, None], at, :2]  # (n, MR, 2)
        busy = self._busy
        robots = self.robots
        c = 2 * K
        robots[:, :, c + 2 : c + 4] = dest
        moving = (self._origin != at) & (busy > (t + _EPS)[:, None])
        mi, mj = np.nonzero(moving)
        if mi.size:
            depart = self._depart[mi, mj]
            xy = self._xy
            start, end = xy[mi, self._origin[mi, mj]], xy[mi, at[mi, mj]]
            f = np.minimum(np.maximum((t[mi] - depart) / (busy[mi, mj] - depart), 0), 1)
            pos = start + f[:, None] * (end - start) - xy[mi, p[mi]]
            dest[mi, mj] = np.minimum(np.maximum(pos, -1.0), 1.0)
        robots[:, :, c : c + 2] = dest
        robots[:, :, c + 4] = moving
        robots[:, :, c + 5] = np.minimum(
            np.maximum(busy - t[:, None], 0.0) * (1.0 / self.params.t_max), 1.0
        )
        robots[:, :, c + 11] = clock[:, None]
        robots[:, :, c + 12] = (1.0 - clock)[:, None]
        pi, pj = self._pad_rows
        if pi.size:
            robots[pi, pj, c : c + 4] = 0.0
            robots[pi, pj, c + 11 : c + 13] = 0.0

        depots = self.depots
        stock = self._stock
        depots[:, :, 0:2] = hp[:, :MD, 0:2]
        depots[:, :, 2 : 2 + K] = np.minimum(stock * self._inv_cap[E, ego][:, None, :], 1.0)
        depots[:, :, 2 + K : 2 + 2 * K] = np.minimum(stock * self._inv_stock0, _STOCK_RATIO_MAX)
        depots[:, :, 3 + 2 * K] = hp[:, :MD, 2]
        depots[:, :, 4 + 2 * K] = hp[:, :MD, 3]

        tasks = self.tasks
        tasks[:, :, 0:2] = hp[:, MD:, 0:2]
        tasks[:, :, 3 + 3 * K] = hp[:, MD:, 2]
        tasks[:, :, 5 + 3 * K] = hp[:, MD:, 3]

        glob = self.glob
        glob[:, 0] = clock
        glob[:, 1] = 1.0 - clock
        glob[:, 2] = self._done

    # -- rows re-read from the simulators -------------------------------------------------------

    def _read_actors(self, ai: list[int], aj: list[int]) -> None:
        states, pads = self._states, self._pad
        at, origin, depart, busy, ctype, amount = [], [], [], [], [], []
        for i, j in zip(ai, aj, strict=True):
            s = states[i]
            pm = pads[i]
            at.append(pm[s.at[j]])  # type: ignore[union-attr]
            origin.append(pm[s.origin[j]])  # type: ignore[union-attr]
            depart.append(s.depart[j])  # type: ignore[union-attr]
            busy.append(s.busy_until[j])  # type: ignore[union-attr]
            ctype.append(s.ctype[j])  # type: ignore[union-attr]
            amount.append(s.amount[j])  # type: ignore[union-attr]
        self._at[ai, aj] = at
        self._origin[ai, aj] = origin
        self._depart[ai, aj] = depart
        self._busy[ai, aj] = busy
        self._ctype[ai, aj] = ctype
        self._amount[ai, aj] = amount

    def _robot_rows(self, ri: np.ndarray, rj: np.ndarray) -> None:
        """Cargo and status columns of these robot rows, from the mirror."""
        K = self.K
        inv = self._onehot[self._ctype[ri, rj]] * (self._amount[ri, rj][:, None] * (1.0 / UNIT))
        self.robots[ri, rj, :K] = np.minimum(inv, 1.0)
        self.robots[ri, rj, 2 * K + 6 : 2 * K + 10] = _STATUS_HOT[self._status[ri, rj]]

    def _task_rows(self, ti: list[int], tj: list[int]) -> None:
        """Remaining and effective need and the done flag of these task rows, re-read."""
        K = self.K
        states = self._states
        rem = np.array(
            [states[i].rem[t] for i, t in zip(ti, tj, strict=True)],  # type: ignore[union-attr]
            dtype=np.int64,
        ).reshape(len(ti), K)
        eff = np.array(
            [states[i].eff[t] for i, t in zip(ti, tj, strict=True)],  # type: ignore[union-attr]
            dtype=np.int64,
        ).reshape(len(ti), K)
        self._rem[ti, tj] = rem
        eff_f = np.maximum(eff, 0) * (1.0 / UNIT)
        self._eff[ti, tj] = eff_f
        tasks = self.tasks
        tasks[ti, tj, 2 : 2 + K] = np.minimum(rem.astype(np.float64) / UNIT, 1.0)
        tasks[ti, tj, 2 + 2 * K : 2 + 3 * K] = np.minimum(eff_f, 1.0)
        tasks[ti, tj, 4 + 3 * K] = rem.sum(axis=1) == 0

    def _need(self, envs: np.ndarray) -> None:
        """The remaining-need parts of the global vector of these envs."""
        K = self.K
        need = self._rem[envs].sum(axis=1).astype(np.float64)
        self.glob[envs, 6 : 6 + K] = np.minimum(need / (UNIT * self.MT), 1.0)
        self.glob[envs, 6 + 2 * K : 6 + 3 * K] = np.minimum(need * self._inv_need0[envs], 1.0)

    def _effective_need(self, envs: np.ndarray) -> None:
        """The effective-need part of the global vector of these envs."""
        K = self.K
        if K > 1:  # summed along a non-contiguous axis: row after row, as the single env does
            total = self._eff[envs].sum(axis=1)
        else:  # one type: summed as the single env sums its own (T, 1) array
            total = np.array(
                [self._eff[i, : len(self._states[i].rem)].sum(axis=0) for i in envs.tolist()]  # type: ignore[union-attr]
            ).reshape(len(envs), K)
        self.glob[envs, 6 + K : 6 + 2 * K] = np.minimum(total * (UNIT / self.MT), 1.0)

    def _active(self, envs: np.ndarray) -> None:
        """The active fleet's capacity in the global vector of these envs."""
        K = self.K
        active = (self._caps[envs] * (self._status[envs] != INACTIVE)[:, :, None]).sum(axis=1)
        self.glob[envs, 6 + 4 * K :] = np.minimum(active / (UNIT * self.MR), 1.0)
