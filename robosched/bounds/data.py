"""The quantities every makespan bound of :mod:`robosched.bounds` is built from (:class:`Data`),
and the per-triple costs of the work models, with robots grouped by all but their start depot.
"""

from __future__ import annotations

import math

import numpy as np

from robosched.instance import Instance
from robosched.sim import Params

__all__: list[str] = []


class Data:
    """The per-robot, per-(task, type) quantities every bound is built from (times, not
    distances)."""

    def __init__(self, inst: Instance, params: Params) -> None:
        D, T, R, K = inst.num_depots, inst.num_tasks, inst.num_agents, inst.num_types
        self.D, self.T, self.R, self.K = D, T, R, K
        self.params = params
        self.time = inst.node_distances() / params.speed
        self.cap = np.array(inst.robot_capacities, dtype=np.int64).reshape(R, K)
        self.dem = np.array(inst.task_demands, dtype=np.int64).reshape(T, K)
        self.start = np.array(inst.robot_start_depot, dtype=np.int64)
        allowed = np.ones((R, D + T), dtype=bool)
        self.preds: dict[int, list[int]] = {}
        for r, node in inst.forbidden_visits:
            allowed[r, node] = False
        for a, b in inst.precedences:
            self.preds.setdefault(b, []).append(a)
        self.allowed = allowed
        inf = math.inf
        tt = self.time[D:, D:].copy()
        np.fill_diagonal(tt, inf)
        # per robot: time from each task to the nearest depot it may visit, and from the start
        # depot through a depot it may visit to each task
        self.depot_time = np.full((R, T), inf)  # nearest allowed depot <-> task
        self.first_time = np.full((R, T), inf)  # start depot -> allowed depot -> task
        for r in range(R):
            deps = np.flatnonzero(allowed[r, :D])
            dt = self.time[deps][:, D:]  # |deps| x T
            self.depot_time[r] = dt.min(axis=0)
            self.first_time[r] = (self.time[self.start[r], deps][:, None] + dt).min(axis=0)
        # (r, t, k) triples: r carries k, may visit t, and t demands k
        self.triples: list[tuple[int, int, int]] = []
        self.chain_time: list[float] = []  # previous useful UNLOAD of the trip -> t
        for r in range(R):
            for k in range(K):
                if self.cap[r, k] <= 0:
                    continue
                tasks = np.flatnonzero((self.dem[:, k] > 0) & allowed[r, D:])
                for t in tasks:
                    self.triples.append((r, int(t), k))
                    self.chain_time.append(float(tt[tasks, t].min()) if len(tasks) > 1 else inf)

    def carriers(self, t: int, k: int) -> list[int]:
        return [r for r in range(self.R) if self.cap[r, k] > 0 and self.allowed[r, self.D + t]]


def costs(d: Data, groups: list[list[int]] | None = None) -> dict[str, np.ndarray]:
    """Per triple: the cost of a trip's first useful UNLOAD there (``first``), of a later one
    (``chain``), of the return to a depot after the trip's last (``back``), the extra way of the
    robot's very first trip (``lead``), and how many units one UNLOAD delivers at most (``per``).

    ``groups``: robots with the same capacities and the same allowed nodes, each group's
    triples standing for all its members (``lead`` is the least over them); ``grp`` is the
    triple's group and ``size`` the group's size. Default: one group per robot.
    """
    p = d.params
    if groups is None:
        groups = [[r] for r in range(d.R)]
    head = {g[0]: i for i, g in enumerate(groups)}
    keep = [i for i, (r, _, _) in enumerate(d.triples) if r in head]
    r, t, k = (np.array(x, dtype=np.int64) for x in zip(*(d.triples[i] for i in keep), strict=True))
    grp = np.array([head[int(x)] for x in r], dtype=np.int64)
    first = np.array([d.first_time[groups[int(gi)]].min(axis=0) for gi in range(len(groups))])
    depot = d.depot_time[r, t]
    return {
        "grp": grp,
        "size": np.array([len(g) for g in groups], dtype=np.int64),
        "t": t,
        "k": k,
        "first": depot + p.unload_time,
        "chain": np.array(d.chain_time)[keep] + p.unload_time,
        "back": depot,
        "lead": first[grp, t] - depot,
        "per": np.minimum(d.cap[r, k], d.dem[t, k]),
        "cap": d.cap[r, k],
    }


def groups(d: Data) -> list[list[int]]:
    """Robots that differ only in their start depot, grouped."""
    by: dict[bytes, list[int]] = {}
    for r in range(d.R):
        by.setdefault(d.cap[r].tobytes() + d.allowed[r].tobytes(), []).append(r)
    return list(by.values())
