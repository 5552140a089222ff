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

The solution and its analytic schedule are :mod:`robosched.methods.avnrmodel`'s, the
neighbourhoods :mod:`robosched.methods.avnrmoves`'.

>>> from robosched.generate import generate_instance
>>> inst = generate_instance(437485271, "1", ltl=True)
>>> res = search(inst, seed=1, config=AVNRConfig(max_iterations=200))
>>> res.stats.iterations, all(n > 0 for n in res.stats.uses.values())
(200, True)
>>> solve(inst, params=Params(), seed=1, budget=0.5).success
True
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass, field, replace

from robosched.instance import Instance, resolve_seed
from robosched.methods.avnrmodel import AVNRConfig, Model, Request, Routes, analytic_makespan
from robosched.methods.avnrmoves import MOVES, NEIGHBOURHOODS, Move
from robosched.methods.budget import Deadline, resolve_budget
from robosched.methods.plan import Plan, Stop, replay_plan
from robosched.methods.spec import Method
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


def _requests(model: Model, instance: Instance, rng: random.Random) -> list[Request]:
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


def _construct(model: Model, requests: list[Request]) -> Routes:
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


def _plan(model: Model, routes: Routes) -> Plan:
    _, _, order = model.schedule(routes)
    return Plan(
        tuple(
            tuple(Stop(routes[r][i].task, routes[r][i].cargo) for i in order[r])
            for r in range(model.R)
        )
    )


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
    model = Model(instance, params)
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
            move = MOVES[n](model, cur, rng, focus)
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
                shake = MOVES[rng.randrange(2)](model, cur, rng, -1)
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
