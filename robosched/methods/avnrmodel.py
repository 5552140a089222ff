"""AVNR's solutions and their analytic schedule (:mod:`robosched.methods.avnr`).

A solution gives each robot an ordered list of single-request trips (:class:`Request`);
:class:`Model` computes, with the simulator's constants, when each robot serves its requests and
the objective the search minimises (options in :class:`AVNRConfig`); :func:`analytic_makespan`
is its makespan.
"""

from __future__ import annotations

import heapq
from dataclasses import dataclass

from robosched.instance import Instance
from robosched.sim import Params

__all__ = ["AVNRConfig", "Request", "analytic_makespan"]


Routes = list[list["Request"]]


@dataclass(frozen=True, slots=True)
class Request:
    """Bring ``amount`` units of cargo type ``cargo`` to task ``task`` (one trip)."""

    task: int
    cargo: int
    amount: int


@dataclass(frozen=True, slots=True)
class AVNRConfig:
    """Options of the search (defaults: the paper's shaking after 50 non-improving iterations).

    Attributes:
        shake_after: non-improving iterations before shaking.
        shake_moves: random moves per shaking level (levels 1-3 grow while no new best is found).
        segment: iterations between two re-weightings of the roulette wheel.
        reaction: how far a re-weighting moves a weight towards its segment's mean score (0-1].
        scores: score of a move that gives a new best, improves the current solution, is
            accepted without improving, is rejected.
        min_weight: floor of every weight, so that no neighbourhood is ever switched off.
        balance: weight of the mean robot finish time added to the makespan in the objective
            (breaks the makespan's plateaus).
        deadlock_penalty: time units added per precedence wait the analytic schedule must break.
        max_iterations: stop after this many iterations (None: only the budget stops it).
    """

    shake_after: int = 50
    shake_moves: int = 3
    segment: int = 100
    reaction: float = 0.2
    scores: tuple[float, float, float, float] = (33.0, 9.0, 3.0, 0.0)
    min_weight: float = 0.05
    balance: float = 0.1
    deadlock_penalty: float = 50.0
    max_iterations: int | None = None

    def __post_init__(self) -> None:
        for name in ("shake_after", "shake_moves", "segment"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                raise ValueError(f"AVNRConfig.{name} must be a positive int, got {v!r}")
        m = self.max_iterations
        if m is not None and (isinstance(m, bool) or not isinstance(m, int) or m < 0):
            raise ValueError(f"AVNRConfig.max_iterations must be None or an int >= 0, got {m!r}")
        if not 0.0 < self.reaction <= 1.0:
            raise ValueError(f"AVNRConfig.reaction must be in (0, 1], got {self.reaction!r}")
        if len(self.scores) != 4 or any(not s >= 0 for s in self.scores):
            raise ValueError(f"AVNRConfig.scores must be 4 numbers >= 0, got {self.scores!r}")
        for name in ("min_weight", "balance", "deadlock_penalty"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int | float) or not v >= 0:
                raise ValueError(f"AVNRConfig.{name} must be a number >= 0, got {v!r}")
        if self.min_weight <= 0:
            raise ValueError(f"AVNRConfig.min_weight must be positive, got {self.min_weight!r}")


class Model:
    """Analytic schedule of request routes on one instance (the simulator's constants)."""

    def __init__(self, instance: Instance, params: Params) -> None:
        D, T, K, R = (
            instance.num_depots,
            instance.num_tasks,
            instance.num_types,
            instance.num_agents,
        )
        self.D, self.T, self.K, self.R = D, T, K, R
        self.speed, self.lt, self.ut = params.speed, params.load_time, params.unload_time
        dist = instance.node_distances()
        self.travel: list[list[float]] = (dist / params.speed).tolist()
        self.caps = [list(c) for c in instance.robot_capacities]
        self.start = list(instance.robot_start_depot)
        forbidden: list[set[int]] = [set() for _ in range(R)]
        pred: list[list[int]] = [[] for _ in range(T)]
        for r, node in instance.forbidden_visits:
            forbidden[r].add(node)
        for a, b in instance.precedences:
            pred[b].append(a)
        self.forbidden = forbidden
        self.pred = pred
        self.has_prec = any(pred)
        stock = instance.depot_stock
        # leg[r][k][p][t]: from node p, via the best allowed depot with stock of k, LOAD, to task t
        # reach[r][k][t]: from the nearest such depot, LOAD, to task t (used after a wait)
        cache: dict[tuple[int, ...], tuple[list[list[float]], list[float]]] = {}
        self.leg: list[list[list[list[float]] | None]] = []
        self.reach: list[list[list[float] | None]] = []
        tt = dist[:, D:] / params.speed
        for r in range(R):
            legs: list[list[list[float]] | None] = []
            reaches: list[list[float] | None] = []
            for k in range(K):
                ds = tuple(d for d in range(D) if d not in forbidden[r] and stock[d][k] > 0)
                if not ds or self.caps[r][k] <= 0:
                    legs.append(None)
                    reaches.append(None)
                    continue
                if ds not in cache:
                    idx = list(ds)
                    via = dist[:, idx][:, :, None] / params.speed + tt[idx][None, :, :]
                    cache[ds] = (
                        (via.min(axis=1) + params.load_time).tolist(),
                        (tt[idx].min(axis=0) + params.load_time).tolist(),
                    )
                legs.append(cache[ds][0])
                reaches.append(cache[ds][1])
            self.leg.append(legs)
            self.reach.append(reaches)

    def eligible(self, r: int, q: Request) -> bool:
        return (
            self.caps[r][q.cargo] >= q.amount
            and self.leg[r][q.cargo] is not None
            and self.D + q.task not in self.forbidden[r]
        )

    # -- one robot ----------------------------------------------------------------------------

    def _pick(self, route: list[Request], todo: list[int], k: int, left: int) -> int:
        """Position in ``todo`` of the next request served: the first one the carried cargo
        covers, else the first one."""
        if left > 0:
            for j, i in enumerate(todo):
                q = route[i]
                if q.cargo == k and q.amount <= left:
                    return j
        return 0

    def robot(self, r: int, route: list[Request]) -> tuple[float, list[int]]:
        """Last delivery time of robot ``r`` on ``route`` (no precedence), and the serving order."""
        travel, ut = self.travel, self.ut
        legs, cap, D = self.leg[r], self.caps[r], self.D
        now, pos, k, left = 0.0, self.start[r], -1, 0
        last = 0.0
        todo = list(range(len(route)))
        order: list[int] = []
        while todo:
            i = todo.pop(self._pick(route, todo, k, left))
            q = route[i]
            node = D + q.task
            if q.cargo == k and q.amount <= left:
                now += travel[pos][node]
            else:
                leg = legs[q.cargo]
                assert leg is not None
                now += leg[pos][q.task]
                k, left = q.cargo, cap[q.cargo]
            left -= q.amount
            last = now
            now += ut
            pos = node
            order.append(i)
        return last, order

    # -- all robots -----------------------------------------------------------------------------

    def schedule(self, routes: Routes) -> tuple[list[float], int, list[list[int]]]:
        """Per robot its last delivery time, the number of broken precedence waits, and each
        robot's serving order (positions in its route)."""
        if not self.has_prec:
            out = [self.robot(r, route) for r, route in enumerate(routes)]
            return [f for f, _ in out], 0, [o for _, o in out]
        travel, ut, D = self.travel, self.ut, self.D
        R = len(routes)
        left_of = [0] * self.T
        for route in routes:
            for q in route:
                left_of[q.task] += 1
        comp = [0.0] * self.T  # latest delivery so far; final once left_of[t] == 0
        now = [0.0] * R
        pos = list(self.start)
        kind = [-1] * R
        left = [0] * R
        last = [0.0] * R
        todo = [list(range(len(route))) for route in routes]
        order: list[list[int]] = [[] for _ in range(R)]
        heap = [(0.0, r) for r in range(R) if todo[r]]
        heapq.heapify(heap)
        waiting: dict[int, list[int]] = {}
        parked: set[int] = set()
        forced = -1
        broken = 0
        while heap or parked:
            if heap:
                _, r = heapq.heappop(heap)
            else:  # every robot waits for a task whose requests come later: break the cycle
                r = min(parked, key=lambda x: (now[x], x))
                parked.discard(r)
                forced, broken = r, broken + 1
            route = routes[r]
            j = self._pick(route, todo[r], kind[r], left[r])
            i = todo[r][j]
            q = route[i]
            gate = 0.0
            blocked = -1
            for a in self.pred[q.task]:
                if left_of[a] > 0:
                    blocked = a
                else:
                    gate = max(gate, comp[a])
            if blocked >= 0 and forced != r:
                waiting.setdefault(blocked, []).append(r)
                parked.add(r)
                continue
            if forced == r:
                forced = -1
            todo[r].pop(j)
            node = D + q.task
            if q.cargo == kind[r] and q.amount <= left[r]:
                arrive = max(now[r], gate) + travel[pos[r]][node]
            else:
                leg, reach = self.leg[r][q.cargo], self.reach[r][q.cargo]
                assert leg is not None and reach is not None
                arrive = max(now[r] + leg[pos[r]][q.task], gate + reach[q.task])
                kind[r], left[r] = q.cargo, self.caps[r][q.cargo]
            left[r] -= q.amount
            last[r] = arrive
            now[r] = arrive + ut
            pos[r] = node
            order[r].append(i)
            t = q.task
            comp[t] = max(comp[t], arrive)
            left_of[t] -= 1
            if left_of[t] == 0:
                for w in waiting.pop(t, ()):
                    if w in parked:
                        parked.discard(w)
                        heapq.heappush(heap, (now[w], w))
            if todo[r]:
                heapq.heappush(heap, (now[r], r))
        return last, broken, order

    def objective(self, finish: list[float], broken: int, cfg: AVNRConfig) -> float:
        return (
            max(finish, default=0.0)
            + cfg.balance * sum(finish) / max(len(finish), 1)
            + cfg.deadlock_penalty * broken
        )


def analytic_makespan(
    instance: Instance,
    routes: Routes | tuple[tuple[Request, ...], ...],
    *,
    params: Params | None = None,
) -> float:
    """The analytic makespan (last delivery) of request ``routes`` (one list per robot)."""
    model = Model(instance, params if params is not None else Params())
    if len(routes) != model.R:
        raise ValueError(f"analytic_makespan: {len(routes)} routes for {model.R} robots")
    finish, _, _ = model.schedule([list(r) for r in routes])
    return max(finish, default=0.0)
