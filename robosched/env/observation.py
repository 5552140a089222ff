"""The env's observations: their columns, their spaces, and how one is built from the
simulator's state (see "Observation" in the :mod:`robosched.env` docstring)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from gymnasium import spaces

from robosched.instance import Instance
from robosched.sim import INACTIVE, Params, Simulator

__all__ = ["DURATION_SCALE", "UNIT", "Observer", "Tables", "feature_names", "observation_box"]

#: Quantities in observations are divided by this (the paper's largest capacity).
UNIT = 5.0
#: Task durations are divided by this (the generator draws them in [0, 5)).
DURATION_SCALE = 5.0

_EPS = 1e-9
_STOCK_RATIO_MAX = 2.0


def feature_names(k: int) -> dict[str, list[str]]:
    """The columns of each observation array, by key, for ``k`` cargo types."""
    ks = range(k)
    return {
        "robots": [f"inv_{i}" for i in ks]
        + [f"cap_{i}" for i in ks]
        + ["dx", "dy", "dest_dx", "dest_dy", "moving", "busy"]
        + ["status_ready", "status_busy", "status_sleeping", "status_inactive"]
        + ["is_self", "t", "t_left"],
        "depots": ["dx", "dy"]
        + [f"load_{i}" for i in ks]
        + [f"stock_ratio_{i}" for i in ks]
        + ["id", "travel", "here"],
        "tasks": ["dx", "dy"]
        + [f"remaining_{i}" for i in ks]
        + [f"demand_{i}" for i in ks]
        + [f"effective_{i}" for i in ks]
        + ["duration", "travel", "done", "here"],
        "global": ["t", "t_left", "done_fraction", "robots", "depots", "tasks"]
        + [f"need_{i}" for i in ks]
        + [f"effective_need_{i}" for i in ks]
        + [f"need_ratio_{i}" for i in ks]
        + [f"fleet_cap_{i}" for i in ks]
        + [f"active_cap_{i}" for i in ks],
    }


def observation_box(names: list[str], rows: int | None) -> spaces.Box:
    """A float32 Box over columns ``names``: offsets in [-1, 1], stock ratios in [0, 2], the rest
    in [0, 1]."""
    low = np.array([-1.0 if n.endswith(("dx", "dy")) else 0.0 for n in names], dtype=np.float32)
    high = np.array(
        [_STOCK_RATIO_MAX if n.startswith("stock_ratio") else 1.0 for n in names], dtype=np.float32
    )
    if rows is not None:
        low = np.tile(low, (rows, 1))
        high = np.tile(high, (rows, 1))
    return spaces.Box(low=low, high=high, dtype=np.float32)


def _valid(n: int, size: int) -> np.ndarray:
    out = np.zeros(size, dtype=np.int8)
    out[:n] = 1
    return out


@dataclass(frozen=True, slots=True, eq=False)
class Tables:
    """What the observations of one instance's episodes share: the padding maps and the
    columns that never change (read the arrays, never write them).

    Attributes:
        R / D / T / N: robots, depots, tasks, nodes; ``seed`` the instance's seed (-1: none).
        node_pad: real node -> padded index; ``pad_node`` padded index -> real node (-1:
            padding).
        xy: ``N x 2`` node coordinates (float64); ``travel``: ``N x N``, the travel time from
            node to node over ``t_max``, clipped to [0, 1] (float32).
        caps / inv_cap: ``R x K`` capacities and their inverses (0 where the capacity is 0).
        inv_stock0: ``D x K``, 1 / max(initial stock, 1); ``inv_need0``: per type, 1 / initial
            total need (0 where none).
        static_robots / static_depots / static_tasks / static_global: the padded arrays with
            only the columns that never change filled.
        robot_valid / depot_valid / task_valid: the padding masks.
        small: capacities and demands are at most ``UNIT`` (quantities need no clipping).
    """

    R: int
    D: int
    T: int
    N: int
    seed: int
    node_pad: np.ndarray
    pad_node: np.ndarray
    xy: np.ndarray
    travel: np.ndarray
    caps: np.ndarray
    inv_cap: np.ndarray
    inv_stock0: np.ndarray
    inv_need0: np.ndarray
    static_robots: np.ndarray
    static_depots: np.ndarray
    static_tasks: np.ndarray
    static_global: np.ndarray
    robot_valid: np.ndarray
    depot_valid: np.ndarray
    task_valid: np.ndarray
    small: bool

    @classmethod
    def of(
        cls,
        instance: Instance,
        *,
        xy: np.ndarray,
        distance: np.ndarray,
        params: Params,
        max_robots: int,
        max_depots: int,
        max_tasks: int,
        num_types: int,
    ) -> Tables:
        """The tables of ``instance`` (``xy`` / ``distance``: its node coordinates and
        distances) in the padding ``max_*`` with ``num_types`` cargo types."""
        inst, K = instance, num_types
        R, D, T, N = inst.num_agents, inst.num_depots, inst.num_tasks, inst.num_nodes
        node_pad = np.concatenate([np.arange(D), max_depots + np.arange(T)])
        pad_node = np.full(max_depots + max_tasks, -1, dtype=np.int64)
        pad_node[node_pad] = np.arange(N)
        travel = np.clip(distance / params.speed / params.t_max, 0.0, 1.0).astype(np.float32)
        caps = np.asarray(inst.robot_capacities, dtype=np.float64).reshape(R, K)
        inv_cap = np.divide(1.0, caps, out=np.zeros_like(caps), where=caps > 0)
        demand = np.asarray(inst.task_demands, dtype=np.float64).reshape(T, K)
        durations = np.asarray(inst.task_durations or (0.0,) * T, dtype=np.float64)
        stock0 = np.asarray(inst.depot_stock, dtype=np.float64).reshape(D, K)
        need0 = demand.sum(axis=0)
        names = feature_names(K)
        robots = np.zeros((max_robots, len(names["robots"])), dtype=np.float32)
        robots[:R, K : 2 * K] = np.minimum(caps / UNIT, 1.0)
        depots = np.zeros((max_depots, len(names["depots"])), dtype=np.float32)
        depots[:D, 2 + 2 * K] = np.arange(D) / max(max_depots - 1, 1)
        tasks = np.zeros((max_tasks, len(names["tasks"])), dtype=np.float32)
        tasks[:T, 2 + K : 2 + 2 * K] = np.minimum(demand / UNIT, 1.0)
        tasks[:T, 2 + 3 * K] = np.clip(durations / DURATION_SCALE, 0.0, 1.0)
        glob = np.zeros(len(names["global"]), dtype=np.float32)
        glob[3:6] = (R / max_robots, D / max_depots, T / max_tasks)
        glob[6 + 3 * K : 6 + 4 * K] = np.minimum(caps.sum(axis=0) / (UNIT * max_robots), 1)
        return cls(
            R=R,
            D=D,
            T=T,
            N=N,
            seed=-1 if inst.seed is None else int(inst.seed),
            node_pad=node_pad,
            pad_node=pad_node,
            xy=xy,
            travel=travel,
            caps=caps,
            inv_cap=inv_cap,
            inv_stock0=1.0 / np.maximum(stock0, 1.0),
            inv_need0=np.divide(1.0, need0, out=np.zeros_like(need0), where=need0 > 0),
            static_robots=robots,
            static_depots=depots,
            static_tasks=tasks,
            static_global=glob,
            robot_valid=_valid(R, max_robots),
            depot_valid=_valid(D, max_depots),
            task_valid=_valid(T, max_tasks),
            small=bool(caps.max(initial=0) <= UNIT and demand.max(initial=0) <= UNIT),
        )


class Observer:
    """One episode's simulator and the observations of its decisions.

    Built once per instance: the sizes, its :class:`Tables` (the padded layout maps and the
    parts of the observation that never change, whose arrays are also its attributes of the
    same names, shared with the vector env's batched builders) and ``here`` (``N x N x 4``:
    offset, travel time / t_max and here flag of each node from each node). The parts that
    change only on an UNLOAD (remaining need) or when a robot becomes inactive (the active
    fleet's capacity) are cached: :meth:`refresh_need` after an UNLOAD, :meth:`start` at the
    start of each episode.

    Args:
        instance: the episode's instance; ``sim`` its simulator.
        params: the simulator's physical constants.
        max_robots / max_depots / max_tasks: the padding; ``num_types`` the env's cargo types.
    """

    def __init__(
        self,
        instance: Instance,
        sim: Simulator,
        *,
        params: Params,
        max_robots: int,
        max_depots: int,
        max_tasks: int,
        num_types: int,
    ) -> None:
        self.instance = instance
        self.sim = sim
        self.params = params
        self.max_robots, self.max_depots, self.max_tasks = max_robots, max_depots, max_tasks
        self.K = K = num_types
        self.tables = tb = Tables.of(
            instance,
            xy=sim.node_xy,
            distance=sim.distance,
            params=params,
            max_robots=max_robots,
            max_depots=max_depots,
            max_tasks=max_tasks,
            num_types=num_types,
        )
        R = tb.R
        self.R, self.D, self.T, self.N = R, tb.D, tb.T, tb.N
        self.seed = tb.seed
        self.node_pad, self.pad_node, self.xy = tb.node_pad, tb.pad_node, tb.xy
        # N x N x 2: clipped offset of node n from node p (float32)
        self._rel = rel = np.clip(tb.xy[None, :, :] - tb.xy[:, None, :], -1.0, 1.0).astype(
            np.float32
        )
        # N x N x 4: offset dx, dy, travel time / t_max, here flag (float32)
        self.here = here = np.zeros((self.N, self.N, 4), dtype=np.float32)
        here[:, :, 0:2] = rel
        here[:, :, 2] = tb.travel
        here[:, :, 3] = np.eye(self.N)
        self.caps, self.inv_cap = tb.caps, tb.inv_cap
        self.inv_stock0, self.inv_need0 = tb.inv_stock0, tb.inv_need0
        self.static_robots, self.static_depots = tb.static_robots, tb.static_depots
        self.static_tasks, self.static_global = tb.static_tasks, tb.static_global
        self.robot_valid, self.depot_valid, self.task_valid = (
            tb.robot_valid,
            tb.depot_valid,
            tb.task_valid,
        )
        self._onehot = np.eye(K + 1, K)  # row k one-hot, row -1 (empty) all zero
        self._small = tb.small
        self._inv_tmax = 1.0 / params.t_max
        self._arange = np.arange(R)
        self._inactive = -1
        self._active_f = np.zeros(K)
        self._rem_f = self._done_f = self._need_f = np.zeros(0, dtype=np.float32)

    def start(self) -> None:
        """Fill the cached parts anew: the simulator has started a new episode."""
        self._inactive = -1  # the active fleet's capacity is recomputed when this changes
        self._active_f = np.zeros(self.K)
        self.refresh_need()

    def refresh_need(self) -> None:
        """Cache the remaining-need parts of the observation (only an UNLOAD changes them)."""
        rem = self.sim.remaining_need().astype(np.float64)
        self._rem_f = np.minimum(rem / UNIT, 1.0).astype(np.float32)
        self._done_f = (rem.sum(axis=1) == 0).astype(np.float32)
        need = rem.sum(axis=0)
        self._need_f = np.concatenate(
            [
                np.minimum(need / (UNIT * self.max_tasks), 1.0),
                np.minimum(need * self.inv_need0, 1.0),
            ]
        )

    def observe(self, ego: int, mask: np.ndarray) -> dict[str, np.ndarray]:
        """The observation for robot ``ego``, whose flat action mask is ``mask``."""
        sim = self.sim
        s = sim.state
        K, R, D, T = self.K, self.R, self.D, self.T
        t = s.time
        p = s.at[ego]
        nodes = np.fromiter(s.at, np.int64, R)
        ctype = np.fromiter(s.ctype, np.int64, R)
        amount = np.fromiter(s.amount, np.int64, R)
        status_list = list(s.status)
        busy = np.fromiter(s.busy_until, np.float64, R)
        positive = np.maximum(sim.effective_need(), 0)
        eff = positive * (1.0 / UNIT)
        clock = min(max(t / self.params.t_max, 0.0), 1.0)
        rel = self._rel[p]
        small = self._small

        robots = self.static_robots.copy()
        inv = self._onehot[ctype] * (amount[:, None] * (1.0 / UNIT))
        robots[:R, :K] = inv if small else np.minimum(inv, 1.0)
        dest = rel[nodes]
        robots[:R, 2 * K + 2 : 2 * K + 4] = dest
        origin = np.fromiter(s.origin, np.int64, R)
        m = np.flatnonzero((origin != nodes) & (busy > t + _EPS))  # moving: interpolate
        if m.size:
            depart = np.fromiter(map(s.depart.__getitem__, m.tolist()), np.float64, m.size)
            xy = self.xy
            start, end = xy[origin[m]], xy[nodes[m]]
            f = np.minimum(np.maximum((t - depart) / (busy[m] - depart), 0), 1)
            pos = start + f[:, None] * (end - start) - xy[p]
            dest = dest.copy()
            dest[m] = np.minimum(np.maximum(pos, -1.0), 1.0)
            robots[m, 2 * K + 4] = 1.0
        robots[:R, 2 * K : 2 * K + 2] = dest
        robots[:R, 2 * K + 5] = np.minimum(np.maximum(busy - t, 0.0) * self._inv_tmax, 1.0)
        robots[self._arange, np.add(status_list, 2 * K + 6)] = 1.0
        robots[ego, 2 * K + 10] = 1.0
        robots[:R, 2 * K + 11 : 2 * K + 13] = (clock, 1.0 - clock)

        stock = sim.stock()
        depots = self.static_depots.copy()
        depots[:D, 2 : 2 + K] = np.minimum(stock * self.inv_cap[ego], 1.0)
        depots[:D, 2 + K : 2 + 2 * K] = np.minimum(stock * self.inv_stock0, _STOCK_RATIO_MAX)

        tasks = self.static_tasks.copy()
        tasks[:T, 2 : 2 + K] = self._rem_f
        tasks[:T, 2 + 2 * K : 2 + 3 * K] = eff if small else np.minimum(eff, 1.0)
        tasks[:T, 4 + 3 * K] = self._done_f
        # offsets and travel times from the ego's node, one gather for depots and tasks
        here = self.here[p]
        depots[:D, 0:2] = here[:D, 0:2]
        depots[:D, 3 + 2 * K] = here[:D, 2]
        depots[:D, 4 + 2 * K] = here[:D, 3]
        tasks[:T, 0:2] = here[D:, 0:2]
        tasks[:T, 3 + 3 * K] = here[D:, 2]
        tasks[:T, 5 + 3 * K] = here[D:, 3]

        glob = self.static_global.copy()
        glob[0:3] = (clock, 1.0 - clock, s.tasks_done / T)
        glob[6 : 6 + K] = self._need_f[:K]
        glob[6 + K : 6 + 2 * K] = np.minimum(positive.sum(axis=0) / self.max_tasks, 1.0)
        glob[6 + 2 * K : 6 + 3 * K] = self._need_f[K:]
        inactive = status_list.count(INACTIVE)
        if inactive != self._inactive:
            self._inactive = inactive
            active = self.caps[np.not_equal(status_list, INACTIVE)].sum(axis=0)
            self._active_f = np.minimum(active / (UNIT * self.max_robots), 1.0)
        glob[6 + 4 * K :] = self._active_f

        return {
            "robots": robots,
            "depots": depots,
            "tasks": tasks,
            "global": glob,
            "robot_valid": self.robot_valid.copy(),
            "depot_valid": self.depot_valid.copy(),
            "task_valid": self.task_valid.copy(),
            "action_mask": mask.astype(np.int8),
        }
