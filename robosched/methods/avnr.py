"""AVNR: the paper's adaptive variable-neighbourhood search baseline (after ALNS for dynamic VRP).

A solution gives each robot an ordered list of single-request trips. A :class:`Request` is
``(task, cargo type, amount)`` with ``amount`` at most the serving robot's capacity for that type;
a trip goes to the depot best on the way (one with stock that the robot may visit), LOADs
(``load_time``), travels to the task and UNLOADs (``unload_time``). Because the simulator's masks
make a robot that still carries useful cargo deliver it before it may go back to a depot, the
analytic schedule (like :class:`~robosched.methods.plan.PlanPolicy`) serves, while the robot still
carries ``left`` units of type ``k``, its first pending request of type ``k`` and amount at most
``left`` directly, without a depot visit.

The search (:func:`search`) starts from a constructive solution (each request, tasks in precedence
order, goes to the capable robot whose analytic finish time ends lowest) and then, each iteration,
draws a neighbourhood by roulette wheel over adaptive weights (relocate, swap, 2-opt, or-opt,
cross-exchange), applies one random move of it and keeps it if the analytic objective does not get
worse. Scores per neighbourhood (new best, improvement, accepted, rejected) re-weight the wheel
every ``segment`` iterations; after ``shake_after`` iterations without improvement the best
solution is shaken by random relocations and swaps. Only the final plan is run, once, in the
shielded simulator (:func:`solve`).

The analytic makespan uses the simulator's constants (:class:`~robosched.Params`), never gives a
robot a request at a node a safety clause forbids it, and approximates precedence: a trip to task
B of a clause "A before B" leaves no earlier than A's last analytic delivery (a robot waits for it;
a cyclic wait is broken with a penalty of ``deadlock_penalty`` time units).

>>> from robosched.generate import generate_instance
>>> inst = generate_instance(437485271, "1", ltl=True)
>>> res = search(inst, seed=1, config=AVNRConfig(max_iterations=200))
>>> res.stats.iterations, all(n > 0 for n in res.stats.uses.values())
(200, True)
>>> solve(inst, params=Params(), seed=1, budget=0.5).success
True
"""

from __future__ import annotations

import heapq
import math
import random
from dataclasses import dataclass, field, replace

from robosched.instance import Instance
from robosched.methods.budget import Deadline, resolve_budget
from robosched.methods.plan import Plan, Stop, replay_plan
from robosched.methods.spec import Method, resolve_seed
from robosched.sim import EpisodeResult, Params

__all__ = [
    "AVNR",
    "NEIGHBOURHOODS",
    "AVNRConfig",
    "AVNRResult",
    "AVNRStats",
    "Request",
    "analytic_makespan",
    "search",
    "solve",
]

#: The neighbourhoods, in the order of the roulette wheel.
NEIGHBOURHOODS = ("relocate", "swap", "2-opt", "or-opt", "cross-exchange")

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


@dataclass(frozen=True, slots=True)
class AVNRStats:
    """What the search did: per neighbourhood, moves tried (``uses``), moves kept
    (``successes``: accepted, not worse) and ``improvements`` (strictly better); final weights."""

    iterations: int
    shakes: int
    uses: dict[str, int] = field(default_factory=dict)
    successes: dict[str, int] = field(default_factory=dict)
    improvements: dict[str, int] = field(default_factory=dict)
    weights: dict[str, float] = field(default_factory=dict)
    initial_objective: float = math.nan
    best_objective: float = math.nan
    seconds: float = 0.0


@dataclass(frozen=True, slots=True)
class AVNRResult:
    """The best solution found: its routes, the plan (routes in analytic serving order) and
    its analytic makespan."""

    routes: tuple[tuple[Request, ...], ...]
    plan: Plan
    makespan: float
    stats: AVNRStats


class _Model:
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


# -- construction ---------------------------------------------------------------------------------


def _requests(model: _Model, instance: Instance, rng: random.Random) -> list[Request]:
    """Every request of the instance, tasks in precedence order (shuffled within a level).

    A demand ``(t, k)`` is one request when some robot that may serve it carries it whole,
    else it is split into requests of the largest capacity such a robot has."""
    level = [0] * model.T

    def depth(t: int, seen: frozenset[int]) -> int:
        if level[t] or not model.pred[t]:
            return level[t]
        level[t] = 1 + max(depth(a, seen | {t}) for a in model.pred[t] if a not in seen)
        return level[t]

    for t in range(model.T):
        depth(t, frozenset())
    tasks = list(range(model.T))
    rng.shuffle(tasks)
    tasks.sort(key=lambda t: level[t])
    out: list[Request] = []
    for t in tasks:
        for k, need in enumerate(instance.task_demands[t]):
            if need <= 0:
                continue
            caps = [model.caps[r][k] for r in range(model.R) if model.eligible(r, Request(t, k, 1))]
            if not caps:
                raise ValueError(f"AVNR: no robot may bring cargo type {k} to task {t}")
            most = max(caps)
            while need > 0:
                out.append(Request(t, k, min(most, need)))
                need -= most
    return out


def _construct(model: _Model, requests: list[Request]) -> Routes:
    """Each request, in order, to the capable robot whose analytic finish time ends lowest
    (ties: the smallest growth, then the lowest robot id)."""
    routes: Routes = [[] for _ in range(model.R)]
    finish = [0.0] * model.R
    for q in requests:
        best: tuple[float, float, int] | None = None
        for r in range(model.R):
            if model.eligible(r, q):
                f, _ = model.robot(r, [*routes[r], q])
                key = (f, f - finish[r], r)
                if best is None or key < best:
                    best = key
        assert best is not None
        routes[best[2]].append(q)
        finish[best[2]] = best[0]
    return routes


# -- neighbourhoods -----------------------------------------------------------------------------

Move = dict[int, list[Request]]


def _robot(routes: Routes, rng: random.Random, focus: int, least: int) -> int:
    """The critical robot (half the time, if its route is long enough) or a random one."""
    if focus >= 0 and len(routes[focus]) >= least and rng.random() < 0.5:
        return focus
    ok = [r for r, route in enumerate(routes) if len(route) >= least]
    return rng.choice(ok) if ok else -1


def _fits(model: _Model, r: int, qs: list[Request]) -> bool:
    return all(model.eligible(r, q) for q in qs)


def _relocate(model: _Model, routes: Routes, rng: random.Random, focus: int) -> Move | None:
    """Move one request to another position, in its route or another robot's."""
    a = _robot(routes, rng, focus, 1)
    if a < 0:
        return None
    i = rng.randrange(len(routes[a]))
    q = routes[a][i]
    b = rng.choice([r for r in range(model.R) if model.eligible(r, q)])
    rest = routes[a][:i] + routes[a][i + 1 :]
    if b == a:
        j = rng.randrange(len(rest) + 1)
        return None if j == i else {a: [*rest[:j], q, *rest[j:]]}
    j = rng.randrange(len(routes[b]) + 1)
    return {a: rest, b: [*routes[b][:j], q, *routes[b][j:]]}


def _swap(model: _Model, routes: Routes, rng: random.Random, focus: int) -> Move | None:
    """Exchange two requests (of one route or of two)."""
    a = _robot(routes, rng, focus, 1)
    if a < 0:
        return None
    i = rng.randrange(len(routes[a]))
    q = routes[a][i]
    others = [r for r in range(model.R) if routes[r] and model.eligible(r, q)]
    b = rng.choice(others)
    j = rng.randrange(len(routes[b]))
    p = routes[b][j]
    if p == q or not model.eligible(a, p):
        return None
    if a == b:
        new = list(routes[a])
        new[i], new[j] = p, q
        return {a: new}
    ra, rb = list(routes[a]), list(routes[b])
    ra[i], rb[j] = p, q
    return {a: ra, b: rb}


def _two_opt(model: _Model, routes: Routes, rng: random.Random, focus: int) -> Move | None:
    """Reverse a stretch of one route."""
    a = _robot(routes, rng, focus, 2)
    if a < 0:
        return None
    i, j = sorted(rng.sample(range(len(routes[a])), 2))
    route = routes[a]
    new = route[:i] + route[i : j + 1][::-1] + route[j + 1 :]
    return None if new == route else {a: new}


def _or_opt(model: _Model, routes: Routes, rng: random.Random, focus: int) -> Move | None:
    """Move a chain of 2-3 consecutive requests elsewhere, in its route or another robot's."""
    a = _robot(routes, rng, focus, 2)
    if a < 0:
        return None
    n = len(routes[a])
    size = rng.randint(2, min(3, n))
    i = rng.randrange(n - size + 1)
    chain = routes[a][i : i + size]
    rest = routes[a][:i] + routes[a][i + size :]
    b = rng.choice([r for r in range(model.R) if _fits(model, r, chain)])
    if b == a:
        j = rng.randrange(len(rest) + 1)
        return None if j == i else {a: rest[:j] + chain + rest[j:]}
    j = rng.randrange(len(routes[b]) + 1)
    return {a: rest, b: routes[b][:j] + chain + routes[b][j:]}


def _cross(model: _Model, routes: Routes, rng: random.Random, focus: int) -> Move | None:
    """Exchange a stretch of 1-3 requests of one route with a stretch of 1-3 of another."""
    a = _robot(routes, rng, focus, 1)
    others = [r for r in range(model.R) if routes[r] and r != a]
    if a < 0 or not others:
        return None
    b = rng.choice(others)
    ra, rb = routes[a], routes[b]
    la, lb = rng.randint(1, min(3, len(ra))), rng.randint(1, min(3, len(rb)))
    i, j = rng.randrange(len(ra) - la + 1), rng.randrange(len(rb) - lb + 1)
    sa, sb = ra[i : i + la], rb[j : j + lb]
    if not (_fits(model, b, sa) and _fits(model, a, sb)):
        return None
    return {a: ra[:i] + sb + ra[i + la :], b: rb[:j] + sa + rb[j + lb :]}


_MOVES = (_relocate, _swap, _two_opt, _or_opt, _cross)


# -- search -------------------------------------------------------------------------------------


def _plan(model: _Model, routes: Routes) -> Plan:
    _, _, order = model.schedule(routes)
    return Plan(
        tuple(
            tuple(Stop(routes[r][i].task, routes[r][i].cargo) for i in order[r])
            for r in range(model.R)
        )
    )


def analytic_makespan(
    instance: Instance,
    routes: Routes | tuple[tuple[Request, ...], ...],
    *,
    params: Params | None = None,
) -> float:
    """The analytic makespan (last delivery) of request ``routes`` (one list per robot)."""
    model = _Model(instance, params if params is not None else Params())
    if len(routes) != model.R:
        raise ValueError(f"analytic_makespan: {len(routes)} routes for {model.R} robots")
    finish, _, _ = model.schedule([list(r) for r in routes])
    return max(finish, default=0.0)


def search(
    instance: Instance,
    *,
    params: Params | None = None,
    seed: int | None = None,
    budget: float | Deadline | None = None,
    config: AVNRConfig | None = None,
    reserve: float = 0.0,
) -> AVNRResult:
    """Run the search (no simulation) until ``budget`` (seconds, or a running
    :class:`~robosched.methods.budget.Deadline`; None: the paper's budget) has less than
    ``reserve`` seconds left, or ``config.max_iterations`` iterations are done."""
    params = params if params is not None else Params()
    cfg = config if config is not None else AVNRConfig()
    if not isinstance(cfg, AVNRConfig):
        raise TypeError(f"config must be an AVNRConfig, got {type(cfg).__name__}")
    clock = budget if isinstance(budget, Deadline) else Deadline(resolve_budget(budget, instance))
    rng = random.Random(resolve_seed(seed, instance))
    model = _Model(instance, params)
    cur = _construct(model, _requests(model, instance, rng))
    fin, broken, _ = model.schedule(cur)
    cur_obj = model.objective(fin, broken, cfg)
    best, best_obj, initial = [list(r) for r in cur], cur_obj, cur_obj
    names = NEIGHBOURHOODS
    n_moves = len(names)
    uses, kept, better = [0] * n_moves, [0] * n_moves, [0] * n_moves
    weights = [1.0] * n_moves
    seg_score, seg_use = [0.0] * n_moves, [0] * n_moves
    s_best, s_better, s_kept, s_bad = cfg.scores
    it = stale = shakes = 0
    level = 1
    cap = cfg.max_iterations

    def evaluate(routes: Routes, move: Move, old: list[float]) -> tuple[list[float], int]:
        if model.has_prec:
            f, b, _ = model.schedule(routes)
            return f, b
        f = list(old)
        for r, route in move.items():
            f[r] = model.robot(r, route)[0]
        return f, 0

    while (cap is None or it < cap) and clock.left() > reserve:
        it += 1
        n = rng.choices(range(n_moves), weights)[0]
        focus = max(range(model.R), key=fin.__getitem__)
        move = None
        for _ in range(5):
            move = _MOVES[n](model, cur, rng, focus)
            if move is not None:
                break
        if move is None:
            continue
        uses[n] += 1
        seg_use[n] += 1
        trial = list(cur)
        for r, route in move.items():
            trial[r] = route
        t_fin, t_broken = evaluate(trial, move, fin)
        obj = model.objective(t_fin, t_broken, cfg)
        if obj <= cur_obj + 1e-9:
            kept[n] += 1
            if obj < cur_obj - 1e-9:
                better[n] += 1
                stale = 0
            else:
                stale += 1
            if obj < best_obj - 1e-9:
                seg_score[n] += s_best
                best, best_obj, level = [list(r) for r in trial], obj, 1
            else:
                seg_score[n] += s_better if obj < cur_obj - 1e-9 else s_kept
            cur, fin, cur_obj = trial, t_fin, obj
        else:
            seg_score[n] += s_bad
            stale += 1
        if it % cfg.segment == 0:  # re-weight the wheel from this segment's mean scores
            for m in range(n_moves):
                if seg_use[m]:
                    w = (1 - cfg.reaction) * weights[m] + cfg.reaction * seg_score[m] / seg_use[m]
                    weights[m] = max(w, cfg.min_weight)
            seg_score, seg_use = [0.0] * n_moves, [0] * n_moves
        if stale >= cfg.shake_after:  # shaking: random moves away from the best solution
            cur = [list(r) for r in best]
            for _ in range(cfg.shake_moves * level):
                shake = _MOVES[rng.randrange(2)](model, cur, rng, -1)
                for r, route in (shake or {}).items():
                    cur[r] = route
            fin, broken, _ = model.schedule(cur)
            cur_obj = model.objective(fin, broken, cfg)
            stale, level, shakes = 0, min(level + 1, 3), shakes + 1
    finish, _, _ = model.schedule(best)
    stats = AVNRStats(
        iterations=it,
        shakes=shakes,
        uses=dict(zip(names, uses, strict=True)),
        successes=dict(zip(names, kept, strict=True)),
        improvements=dict(zip(names, better, strict=True)),
        weights=dict(zip(names, weights, strict=True)),
        initial_objective=initial,
        best_objective=best_obj,
        seconds=clock.elapsed(),
    )
    return AVNRResult(
        routes=tuple(tuple(r) for r in best),
        plan=_plan(model, best),
        makespan=max(finish, default=0.0),
        stats=stats,
    )


def _replay_seconds(instance: Instance, params: Params, seed: int | None, clock: Deadline) -> float:
    """Wall time of one replay of an empty plan (Greedy throughout): the final replay's cost."""
    start = clock.now()
    replay_plan(instance, Plan(((),) * instance.num_agents), params=params, seed=seed)
    return clock.now() - start


def solve(
    instance: Instance,
    *,
    params: Params | None = None,
    seed: int | None = None,
    budget: float | None = None,
    record: bool = False,
    config: AVNRConfig | None = None,
) -> EpisodeResult:
    """Search within ``budget`` seconds (None: the paper's 30/60/120/240 s by tier), then replay
    the best plan once in the shielded simulator. ``solve_time`` is the whole wall time; the
    search stops early enough (twice a measured replay) for the final replay to fit."""
    clock = Deadline(resolve_budget(budget, instance))
    params = params if params is not None else Params()
    reserve = 2.0 * _replay_seconds(instance, params, seed, clock) + 0.005
    found = search(instance, params=params, seed=seed, budget=clock, config=config, reserve=reserve)
    res = replay_plan(instance, found.plan, params=params, seed=seed, record=record)
    return replace(res, solve_time=clock.elapsed())


AVNR = Method(
    name="avnr",
    solve=solve,
    description="adaptive variable-neighbourhood search over single-request trips (analytic "
    "makespan), the final plan replayed in the shielded simulator",
    online=False,
)
