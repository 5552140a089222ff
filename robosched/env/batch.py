"""The vector env's observations: one array per observation key for all its envs, kept up to date
in place (see :class:`BatchObserver`).

The values are those of :class:`~robosched.env.observation.Observer`, the single env's builder,
bit for bit: every column is computed by the same float64 expression, then stored as float32.
Sums over tasks run in the single env's order (task after task), which is why the task-indexed
state is kept task-major (``[task, env, type]``): numpy then adds whole rows of all envs at once
instead of five numbers at a time.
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

Rows = tuple[list[int], list[int]]  # (envs, row indices)


class BatchObserver:
    """The observations of ``num_envs`` episodes, one array per key with the env first.

    Each env's slot holds a copy of its episode's tables (:meth:`load`, once per episode) and a
    mirror of its robots', depots' and tasks' state as numpy arrays. After a step of every env,
    :meth:`update` is told which robots acted and which depot and task rows their actions
    touched; it finds the robots whose status changed (arrivals, sleep, wake-ups) by comparing
    the status lists of all envs at once, and re-reads only those rows from the simulators'
    state. :meth:`refresh` then recomputes, for all envs in one pass, the columns that depend on
    the deciding robot or the clock (offsets, travel times, positions of moving robots, busy
    times, the time columns).

    Robot-indexed arrays are flat (``env * max_robots + robot``), as are depot rows.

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
        self.n, self.MR, self.MD, self.MT, self.K, self.MN = n, MR, MD, MT, K, MN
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
        self._robots_f = self.robots.reshape(n * MR, -1)
        self._depots_f = self.depots.reshape(n * MD, -1)
        self._tasks_f = self.tasks.reshape(n * MT, -1)
        # each episode's tables; nodes in the padded layout (depots, then tasks)
        self._here = np.zeros((n, MN, 4, MN), f32)  # [env, from node, column, to node]
        self._x = np.zeros(n * MN)  # node coordinates, [env * MN + node]
        self._y = np.zeros(n * MN)
        self._caps = np.zeros((n, MR, K))
        self._inv_cap = np.zeros((n * MR, K))
        self._inv_stock0 = np.zeros((n * MD, K))
        self._inv_need0 = np.zeros((n, K))
        # the mirror of each episode's state; nodes are padded indices
        self._at = np.zeros(n * MR, np.intp)
        self._origin = np.zeros(n * MR, np.intp)
        self._depart = np.zeros(n * MR)
        self._busy = np.zeros(n * MR)
        self._ctype = np.full(n * MR, -1, np.intp)
        self._amount = np.zeros(n * MR, np.int64)
        self._status = np.full((n, MR), PAD_STATUS, np.uint8)
        self._depots_of = np.zeros(n * MR, np.intp)  # per robot row, its env's depot count
        self._stock = np.zeros((n * MD, K))  # float64: the products are the single env's
        self._rem = np.zeros((MT, n, K), np.int64)  # task-major, see the module docstring
        self._positive = np.zeros((MT, n, K), np.int64)  # max(effective need, 0)
        self._ego = np.zeros(n, np.intp)
        #: each env's clock (read it)
        self.time = np.zeros(n)
        self._done = np.zeros(n)  # fraction of tasks done
        self._tmp = np.zeros((n, MR))
        self._frac = np.zeros((n, MR))  # the share of its move a robot has done (finite)
        # index helpers
        self._envs = np.arange(n)
        self._robot_base = self._envs * MR
        self._node_base = self._envs * MN
        self._here_base = self._envs * (4 * MN)
        self._robot_env = np.repeat(self._envs, MR)
        self._pad_rows = np.zeros(0, np.intp)  # robot rows past each env's robots
        self._onehot = np.eye(K + 1, K)  # row k one-hot, row -1 (no cargo) all zero
        # per env, in Python: its episode state, node map, sizes, padding of the status bytes
        self._states: list[EpisodeState] = []
        self._status_lists: list[list[int]] = []  # each state's status list (changed in place)
        self._pad: list[list[int]] = [[] for _ in range(n)]
        self._D = [0] * n
        self._T = np.ones(n)  # tasks per env (a float: done / T divides as Python does)
        self._tail = [b""] * n

    # -- a new episode in one slot -------------------------------------------------------------

    def load(self, i: int, ob: Observer, ego: int, *, tables: bool = True) -> None:
        """Slot ``i`` starts the episode of ``ob`` (its simulator just reset) with robot
        ``ego`` deciding; ``tables=False`` keeps the tables (the same instance again). Call
        :meth:`refresh` before reading the observation."""
        K, MR, MD, MN = self.K, self.MR, self.MD, self.MN
        R, D, T = ob.R, ob.D, ob.T
        rows = slice(i * MR, i * MR + MR)
        if tables:
            pad = ob.node_pad
            here = self._here[i]
            if ob.N == MN:  # no padding: the padded layout is the instance's
                here[...] = ob.here.transpose(0, 2, 1)
            else:
                here[...] = 0.0
                here[np.ix_(pad, np.arange(4), pad)] = ob.here.transpose(0, 2, 1)
            nodes = slice(i * MN, i * MN + MN)
            self._x[nodes] = 0.0
            self._y[nodes] = 0.0
            self._x[i * MN + pad] = ob.xy[:, 0]
            self._y[i * MN + pad] = ob.xy[:, 1]
            self._caps[i] = 0.0
            self._caps[i, :R] = ob.caps
            self._inv_cap[rows] = 0.0
            self._inv_cap[i * MR : i * MR + R] = ob.inv_cap
            self._inv_stock0[i * MD : i * MD + MD] = 0.0
            self._inv_stock0[i * MD : i * MD + D] = ob.inv_stock0
            self._inv_need0[i] = ob.inv_need0
            self._depots_of[rows] = D
            self._pad[i] = pad.tolist()
            self._D[i], self._T[i] = D, T
            self.depot_valid[i] = ob.depot_valid
            self.task_valid[i] = ob.task_valid
            if len(self._tail[i]) != MR - R or not self.robot_valid[i].any():
                self._tail[i] = bytes([PAD_STATUS]) * (MR - R)
                self.robot_valid[i] = ob.robot_valid
                self._pad_rows = np.flatnonzero(self.robot_valid == 0)
        self.robots[i] = ob.static_robots
        self.depots[i] = ob.static_depots
        self.tasks[i] = ob.static_tasks
        self.glob[i] = ob.static_global
        s = ob.sim.state
        if len(self._states) <= i:
            self._states.extend([s] * (i + 1 - len(self._states)))
            self._status_lists.extend([s.status] * (i + 1 - len(self._status_lists)))
        self._states[i] = s
        self._status_lists[i] = s.status
        pm = self._pad[i]
        real = slice(i * MR, i * MR + R)
        for mirror, fill, value in (
            (self._at, 0, [pm[x] for x in s.at]),
            (self._origin, 0, [pm[x] for x in s.origin]),
            (self._depart, 0.0, s.depart),
            (self._busy, 0.0, s.busy_until),
            (self._ctype, -1, s.ctype),
            (self._amount, 0, s.amount),
        ):
            mirror[rows] = fill
            mirror[real] = value
        self._status[i] = PAD_STATUS
        self._status[i, :R] = s.status
        self._robot_rows(np.arange(i * MR, i * MR + R))
        self._active(np.array([i]))
        self._stock[i * MD : i * MD + MD] = 0.0
        self._depot_rows([i] * D, list(range(D)))
        self._rem[:, i] = 0
        self._positive[:, i] = 0
        self._task_rows([i] * T, list(range(T)))
        self._ego[i] = ego
        self.robots[i, ego, 2 * K + 10] = 1.0
        self.time[i] = s.time
        self._done[i] = s.tasks_done / T

    # -- after a step of every env --------------------------------------------------------------

    def update(
        self,
        egos: Sequence[int],
        actors: Rows,
        depots: Rows,
        tasks: Rows,
        pending: list[list[int]],
    ) -> None:
        """Bring every slot's mirror and changed rows up to date after its simulator stepped
        (then call :meth:`refresh`).

        Args:
            egos: per env, the robot the observation is for (the deciding robot, or the last
                one when the episode is over).
            actors: ``(envs, robots)`` of the robots that acted.
            depots / tasks: ``(envs, rows)`` whose stock or remaining or effective need the
                actions may have changed.
            pending: per env and robot, the task whose effective need its move in progress
                took cargo off (-1 if none); a robot that decides gives it back. Robots that
                went to sleep or became inactive are settled here (their entries set to -1);
                the env settles the deciding robot.
        """
        states = self._states
        MR = self.MR
        if self._pad_rows.size:
            tails = self._tail
            raw = b"".join([bytes(s.status) + tails[i] for i, s in enumerate(states)])
        else:
            raw = b"".join(map(bytes, self._status_lists))
        status = np.frombuffer(raw, np.uint8).reshape(self.n, MR)
        old = self._status
        changed = np.flatnonzero(status != old)  # arrivals, sleep, wake-ups, inactivity, actors
        if changed.size:
            old_status = old.reshape(-1)[changed]
            new_status = status.reshape(-1)[changed]
            old[...] = status
            # (an arrival's origin stays stale: origins are read only while a robot moves, and
            # it moves again only by acting, which re-reads it)
            at = self._at[changed]
            # an arrival at a depot with cargo returns the cargo to its stock: re-read both
            drop = changed[
                (old_status == BUSY) & (self._amount[changed] > 0) & (at < self._depots_of[changed])
            ]
            for f in drop.tolist():
                i, j = divmod(f, MR)
                s = states[i]
                self._ctype[f] = s.ctype[j]
                self._amount[f] = s.amount[j]
                depots[0].append(i)
                depots[1].append(int(self._at[f]))
            # robots decided without acting give back what their move reserved
            asleep = changed[(new_status == SLEEPING) | (new_status == INACTIVE)]
            for f in asleep.tolist():
                i, j = divmod(f, MR)
                t = pending[i][j]
                if t >= 0:
                    pending[i][j] = -1
                    tasks[0].append(i)
                    tasks[1].append(t)
            inactive = (new_status == INACTIVE) | (old_status == INACTIVE)
            if inactive.any():
                self._active(np.unique(self._robot_env[changed[inactive]]))
        ai, aj = actors
        if ai:
            acted = self._read_actors(ai, aj)
            self._robot_rows(np.concatenate([changed, acted]))
        elif changed.size:
            self._robot_rows(changed)
        if depots[0]:
            self._depot_rows(*depots)
        if tasks[0]:
            self._task_rows(*tasks)
        ego = np.asarray(egos, np.intp)
        c = 2 * self.K + 10
        rf = self._robots_f
        rf[self._robot_base + self._ego, c] = 0.0
        rf[self._robot_base + ego, c] = 1.0
        self._ego = ego
        clock = np.array([(s.time, s.tasks_done) for s in states])
        self.time[:] = clock[:, 0]
        np.divide(clock[:, 1], self._T, out=self._done)

    def refresh(self) -> None:
        """Recompute, for every env, the columns that depend on the deciding robot or the clock
        (call after :meth:`update` and any :meth:`load`)."""
        n, K, MR, MD, MN = self.n, self.K, self.MR, self.MD, self.MN
        E = self._envs
        t = self.time
        clock = np.minimum(np.maximum(t / self.params.t_max, 0.0), 1.0)
        ego = self._ego
        at = self._at.reshape(n, MR)
        p = at[E, ego]
        # every node seen from the ego's node, (n, 4, MN): offsets, travel time, here flag
        hp = self._here[E, p]
        flat = hp.reshape(-1)
        idx = self._here_base[:, None] + at
        dx, dy = flat[idx], flat[idx + MN]  # the robots' nodes, (n, MR) each
        robots = self.robots
        c = 2 * K
        robots[:, :, c + 2] = dx
        robots[:, :, c + 3] = dy
        busy = self._busy.reshape(n, MR)
        origin = self._origin.reshape(n, MR)
        moving = (origin != at) & (busy > (t + _EPS)[:, None])
        robots[:, :, c + 4] = moving
        if moving.any():  # where a moving robot is now, interpolated (most robots move)
            depart = self._depart.reshape(n, MR)
            f = np.divide(t[:, None] - depart, busy - depart, out=self._frac, where=moving)
            np.minimum(np.maximum(f, 0, out=f), 1, out=f)
            nb = self._node_base[:, None]
            a, o, e = nb + at, nb + origin, self._node_base + p
            for col, xy, node in ((c, self._x, dx), (c + 1, self._y, dy)):
                start = xy[o]
                pos = start + f * (xy[a] - start) - xy[e][:, None]
                np.minimum(np.maximum(pos, -1.0, out=pos), 1.0, out=pos)
                robots[:, :, col] = np.where(moving, pos, node)
        else:
            robots[:, :, c] = dx
            robots[:, :, c + 1] = dy
        left = np.subtract(busy, t[:, None], out=self._tmp)
        np.maximum(left, 0.0, out=left)
        np.multiply(left, 1.0 / self.params.t_max, out=left)
        robots[:, :, c + 5] = np.minimum(left, 1.0, out=left)
        robots[:, :, c + 11] = clock[:, None]
        robots[:, :, c + 12] = (1.0 - clock)[:, None]
        if self._pad_rows.size:
            rf = self._robots_f
            rf[self._pad_rows, c : c + 4] = 0.0
            rf[self._pad_rows, c + 11 : c + 13] = 0.0

        depots = self.depots
        depots[:, :, 0] = hp[:, 0, :MD]
        depots[:, :, 1] = hp[:, 1, :MD]
        load = self._stock * self._inv_cap[self._robot_base + ego].repeat(MD, axis=0)
        self._depots_f[:, 2 : 2 + K] = np.minimum(load, 1.0, out=load)
        depots[:, :, 3 + 2 * K] = hp[:, 2, :MD]
        depots[:, :, 4 + 2 * K] = hp[:, 3, :MD]

        tasks = self.tasks
        tasks[:, :, 0] = hp[:, 0, MD:]
        tasks[:, :, 1] = hp[:, 1, MD:]
        tasks[:, :, 3 + 3 * K] = hp[:, 2, MD:]
        tasks[:, :, 5 + 3 * K] = hp[:, 3, MD:]

        glob = self.glob
        glob[:, 0] = clock
        glob[:, 1] = 1.0 - clock
        glob[:, 2] = self._done

    # -- rows re-read from the simulators -------------------------------------------------------

    def _read_actors(self, ai: list[int], aj: list[int]) -> np.ndarray:
        """Re-read the robots that acted; their flat rows."""
        states, pads = self._states, self._pad
        rows: list[float] = []
        for i, j in zip(ai, aj, strict=True):
            s = states[i]
            pm = pads[i]
            rows += (
                pm[s.at[j]],
                pm[s.origin[j]],
                s.depart[j],
                s.busy_until[j],
                s.ctype[j],
                s.amount[j],
            )
        v = np.array(rows).reshape(len(ai), 6)
        f = np.asarray(ai, np.intp) * self.MR + np.asarray(aj, np.intp)
        self._at[f] = v[:, 0]
        self._origin[f] = v[:, 1]
        self._depart[f] = v[:, 2]
        self._busy[f] = v[:, 3]
        self._ctype[f] = v[:, 4]
        self._amount[f] = v[:, 5]
        return f

    def _robot_rows(self, rows: np.ndarray) -> None:
        """Cargo and status columns of these flat robot rows, from the mirror."""
        K = self.K
        inv = self._onehot[self._ctype[rows]] * (self._amount[rows][:, None] * (1.0 / UNIT))
        rf = self._robots_f
        rf[rows, :K] = np.minimum(inv, 1.0)
        rf[rows, 2 * K + 6 : 2 * K + 10] = _STATUS_HOT[self._status.reshape(-1)[rows]]

    def _depot_rows(self, di: list[int], dj: list[int]) -> None:
        """Stock and stock ratio of these depot rows, re-read."""
        K = self.K
        states = self._states
        f = np.asarray(di, np.intp) * self.MD + np.asarray(dj, np.intp)
        stock = np.array([states[i].stock[d] for i, d in zip(di, dj, strict=True)], np.float64)
        self._stock[f] = stock
        self._depots_f[f, 2 + K : 2 + 2 * K] = np.minimum(
            stock * self._inv_stock0[f], _STOCK_RATIO_MAX
        )

    def _task_rows(self, ti: list[int], tj: list[int]) -> None:
        """Remaining and effective need and the done flag of these task rows, re-read, and the
        need parts of every env's global vector."""
        n, K, MT = self.n, self.K, self.MT
        states = self._states
        both = np.array(
            [states[i].rem[t] + states[i].eff[t] for i, t in zip(ti, tj, strict=True)], np.int64
        ).reshape(len(ti), 2 * K)
        rem, eff = both[:, :K], both[:, K:]
        i_, t_ = np.asarray(ti, np.intp), np.asarray(tj, np.intp)
        tm = t_ * n + i_  # task-major rows
        rem_rows = self._rem.reshape(MT * n, K)
        unloaded = not np.array_equal(rem_rows[tm], rem)  # only an UNLOAD changes the need
        rem_rows[tm] = rem
        positive = np.maximum(eff, 0)
        self._positive.reshape(MT * n, K)[tm] = positive
        eff_f = positive * (1.0 / UNIT)
        tf = self._tasks_f
        rows = i_ * MT + t_
        tf[rows, 2 : 2 + K] = np.minimum(rem.astype(np.float64) / UNIT, 1.0)
        tf[rows, 2 + 2 * K : 2 + 3 * K] = np.minimum(eff_f, 1.0)
        tf[rows, 4 + 3 * K] = rem.sum(axis=1) == 0
        glob = self.glob
        if unloaded:
            need = self._rem.sum(axis=0).astype(np.float64)
            glob[:, 6 : 6 + K] = np.minimum(need / (UNIT * MT), 1.0)
            glob[:, 6 + 2 * K : 6 + 3 * K] = np.minimum(need * self._inv_need0, 1.0)
        total = self._positive.sum(axis=0)  # integers: the single env's sum in any order
        glob[:, 6 + K : 6 + 2 * K] = np.minimum(total / MT, 1.0)

    def _active(self, envs: np.ndarray) -> None:
        """The active fleet's capacity in the global vector of these envs."""
        K = self.K
        active = (self._caps[envs] * (self._status[envs] != INACTIVE)[:, :, None]).sum(axis=1)
        self.glob[envs, 6 + 4 * K :] = np.minimum(active / (UNIT * self.MR), 1.0)
