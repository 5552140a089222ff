"""Lower bounds on the makespan of an instance, valid for every schedule the simulator allows.

A bound here holds for *any* policy: it is derived from the simulator's rules (reference problem,
sections 3-5), never from a method's behaviour. The rules it rests on:

- every robot starts, empty, at its start depot at time 0; it moves at ``speed`` along straight
  lines (so a path is never shorter than the straight line between its ends);
- LOAD (``load_time``) happens only at a depot with an empty inventory and loads at most
  ``capacity[k]`` units of one type ``k``; a robot that arrives at a depot with cargo gives it back;
- a loaded robot moves only to tasks that need its type (or to a depot), an empty one only to a
  depot; so a *trip* is: LOAD of ``k`` at a depot, then a path through tasks that demand ``k``,
  then (unless the robot is done) a path to a depot;
- an UNLOAD (``unload_time``) at a task delivers ``min(carried, remaining)`` units, at least one
  (the mask offers it only where the task still needs the cargo), and leaves the robot either
  empty or the task satisfied in that type: two useful UNLOADs at one task are separated by a move;
- a safety clause ``G !visit(r, v)`` keeps robot ``r`` off node ``v`` (its start depot is never
  forbidden); a sequential clause ``A before B`` keeps every robot from *starting* a move to ``B``
  before ``A`` is completed;
- the makespan is the instant of the last task's final UNLOAD decision (that UNLOAD's duration is
  not part of it). A robot's activities are sequential, so its last useful UNLOAD decision comes
  after all its earlier activities.

Clauses that are general formulas (neither safety nor sequential) are ignored: dropping a
constraint relaxes the problem, so the bounds stay valid (only weaker).

The parts (each a valid bound; :func:`lower_bound` returns their maximum):

``earliest``
    Task ``t`` needs type ``k``: some robot ``r`` that carries ``k`` and may visit ``t`` must
    travel from its start depot to a depot ``d`` it may visit, LOAD there and travel on to ``t``:
    ``E(t, k) = min_r min_d (dist(s_r, d) + dist(d, t)) / speed + load_time`` (triangle
    inequality for any detour). With sequential clauses, every delivery to ``B`` follows a move
    that starts after ``A``'s completion, from a node other than ``B``, so
    ``C(B) >= C(A) + max_k min_r min_u dist(u, B) / speed`` (``u`` ranging over the nodes a robot
    carrying ``k`` may come from), propagated along the precedence DAG (longest path).
``work_lp``
    A fractional assignment of the demand to robots (a linear program, solved with GLOP through
    OR-Tools). For robot ``r`` delivering to ``(t, k)``: each useful UNLOAD costs ``unload_time``
    plus the path that leads to it: from the trip's depot if it is the trip's first useful UNLOAD
    (at least the distance from ``t`` to the nearest depot ``r`` may visit), else from the task of
    the previous useful UNLOAD of the same trip (which demands ``k`` and ``r`` may visit); each
    trip but the robot's last pays the path from its last useful UNLOAD to a depot; each trip
    (useful load) costs ``load_time`` and carries at most ``capacity[k]`` units; the robot's first
    trip also pays the way from its start depot to the load depot. The makespan is at least every
    robot's total (less its last UNLOAD and last return, which need not finish before it).
    Robots that differ only in their start depot are merged into one with ``n`` times the time
    (the per-robot LP's solutions, summed per group, satisfy it; the start is then the group's
    nearest), which keeps the LP small (tier 4: 2-3 s).
``work_pure``
    Without OR-Tools: the same per-unit costs, summed over the demand of every subset of cargo
    types and shared out over the robots that can carry one of them (weaker than ``work_lp``).
``mip``
    The ``work_lp`` model, one robot per group, with integer loads, UNLOADs and deliveries (the
    makespan stays continuous), solved by SCIP (through OR-Tools) within ``time_limit``; its
    proven dual bound (``BestBound``) is valid even when the search stops early. Only for small
    models (tier 1): on larger ones SCIP does not finish its root LP in seconds.

A fractional bound is lowered by ``1e-6`` (relative) against the solvers' tolerances.

How tight: on the paper's tiers the combined bound is about a third of Greedy's makespan (run
``benchmarks/bound_tightness.py``). :func:`work_breakdown` says what the work LP's optimum
assumes the fleet does, and :func:`schedule_work` the same for a recorded schedule
(``benchmarks/bound_slack.py`` compares them). The LP's trips and useful UNLOADs are close to
real schedules', but it charges every move only its shortest possible length (to the nearest
admissible node), and real schedules move 2-3 times as much; how that gap splits between the
bound and the schedules is not known.

>>> from robosched.generate import generate_instance, tier_seeds
>>> b = lower_bound(generate_instance(tier_seeds()[0], tier=1), time_limit=1.0)
>>> sorted(b.parts), b.value == max(b.parts.values()), b.value <= 26.67
(['earliest', 'mip', 'work_lp'], True, True)
"""

from __future__ import annotations

import math
import time
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

import numpy as np

from robosched.instance import Instance
from robosched.sim import Params, Segment
from robosched.sim.masks import LOAD, MOVE, UNLOAD

__all__ = ["Bound", "WorkBreakdown", "lower_bound", "schedule_work", "work_breakdown"]

# The LP's optimum is a floating-point number within the solver's tolerances; it is lowered by
# this much (relative) so that round-off never makes it exceed the true optimum.
_LP_SLACK = 1e-6
# SCIP solves the root of the per-robot MIP of a tier-1 instance (about 400 triples) in about a
# second, and of a tier-2 instance (about 1700) not within 5 s: larger models are skipped.
_MIP_MAX_TRIPLES = 1000


@dataclass(frozen=True, slots=True)
class Bound:
    """A lower bound on the makespan of every successful episode of an instance.

    Attributes:
        value: the bound, the maximum of ``parts``.
        parts: each bound computed, by name (``earliest``, ``work_lp`` or ``work_pure``,
            ``mip``); every one is valid on its own.
        best: the name of the part that gives ``value``.
        mip_optimal: the MIP was solved to optimality (a longer run cannot raise its part);
            False if it stopped at the time limit or did not run.
        seconds: wall time of the computation.
    """

    value: float
    parts: Mapping[str, float] = field(repr=False)
    best: str
    mip_optimal: bool = False
    seconds: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "parts", MappingProxyType(dict(self.parts)))


def lower_bound(
    instance: Instance,
    *,
    params: Params | None = None,
    time_limit: float = 5.0,
    mip: bool = True,
) -> Bound:
    """Lower bounds on the makespan of ``instance``, valid for every policy (see the module).

    Args:
        instance: the instance; its safety and sequential clauses tighten the bound, other
            formulas are ignored.
        params: physical constants (default :class:`~robosched.sim.Params`).
        time_limit: seconds the MIP may search (its proven bound at that point is used).
        mip: run the MIP part (needs OR-Tools with SCIP; skipped without it).

    Returns:
        a :class:`Bound`.

    Raises:
        TypeError: ``instance`` or ``params`` has the wrong type.
        ValueError: an option is out of range.
    """
    if not isinstance(instance, Instance):
        raise TypeError(f"instance must be a robosched.Instance, got {type(instance).__name__}")
    params = params if params is not None else Params()
    if not isinstance(params, Params):
        raise TypeError(f"params must be a robosched.Params, got {type(params).__name__}")
    if (
        isinstance(time_limit, bool)
        or not isinstance(time_limit, int | float)
        or not math.isfinite(time_limit)
        or time_limit <= 0
    ):
        raise ValueError(f"time_limit must be a positive number of seconds, got {time_limit!r}")
    if not isinstance(mip, bool):
        raise TypeError(f"mip must be a bool, got {mip!r}")
    start = time.perf_counter()
    data = _Data(instance, params)
    parts = {"earliest": _earliest(data)}
    lp = _work_lp(data)
    parts["work_lp" if lp is not None else "work_pure"] = lp if lp is not None else _work_pure(data)
    optimal = False
    if mip:
        res = _mip(data, time_limit=float(time_limit))
        if res is not None:
            parts["mip"], optimal = res
    best = max(parts, key=lambda n: parts[n])
    return Bound(
        value=parts[best],
        parts=parts,
        best=best,
        mip_optimal=optimal,
        seconds=time.perf_counter() - start,
    )


class _Data:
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


def _earliest(d: _Data) -> float:
    """Earliest first-delivery times, propagated along the sequential clauses."""
    p, D = d.params, d.D
    release = np.zeros(d.T)  # lower bound on each task's completion without precedence
    entry = np.zeros(d.T)  # time into the task from the closest node a carrier may come from
    for t in range(d.T):
        worst_entry = 0.0
        for k in np.flatnonzero(d.dem[t] > 0):
            rs = d.carriers(t, int(k))
            release[t] = max(release[t], min(d.first_time[r, t] for r in rs) + p.load_time)
            # a robot carrying k comes to t from a depot or a task demanding k it may visit
            best = math.inf
            for r in rs:
                origin = d.allowed[r].copy()
                origin[D:] &= d.dem[:, k] > 0
                origin[D + t] = False
                best = min(best, float(d.time[origin, D + t].min()))
            worst_entry = max(worst_entry, best)
        entry[t] = worst_entry
    completion = release.copy()
    for t in _topological(d.T, d.preds):
        for a in d.preds.get(t, ()):
            completion[t] = max(completion[t], completion[a] + entry[t])
    return float(completion.max())


def _topological(n: int, preds: dict[int, list[int]]) -> list[int]:
    order: list[int] = []
    state = [0] * n
    for root in range(n):
        stack = [(root, False)]
        while stack:
            v, done = stack.pop()
            if done:
                state[v] = 2
                order.append(v)
                continue
            if state[v]:
                continue
            state[v] = 1
            stack.append((v, True))
            stack.extend((a, False) for a in preds.get(v, ()) if not state[a])
    return order


def _costs(d: _Data, groups: list[list[int]] | None = None) -> dict[str, np.ndarray]:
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


def _groups(d: _Data) -> list[list[int]]:
    """Robots that differ only in their start depot, grouped."""
    by: dict[bytes, list[int]] = {}
    for r in range(d.R):
        by.setdefault(d.cap[r].tobytes() + d.allowed[r].tobytes(), []).append(r)
    return list(by.values())


def _work_pure(d: _Data) -> float:
    """Per-unit costs summed over every subset of types, shared out over the robots that can
    carry one of them: ``M * |R'| >= work(K') - sum_{r in R'} (unload_time + max back_r)``."""
    if not d.triples:
        return 0.0
    c = _costs(d)
    p = d.params
    unit = np.minimum(c["first"], c["chain"]) / c["per"] + p.load_time / c["cap"]
    best_unit = np.full((d.T, d.K), math.inf)
    np.minimum.at(best_unit, (c["t"], c["k"]), unit)
    slack = np.zeros(d.R)
    np.maximum.at(slack, c["grp"], c["back"] + p.unload_time)
    out = 0.0
    for mask in range(1, 1 << d.K):
        types = [k for k in range(d.K) if mask >> k & 1]
        robots = np.flatnonzero(d.cap[:, types].sum(axis=1) > 0)
        dem = d.dem[:, types]
        work = float((np.where(dem > 0, best_unit[:, types], 0.0) * dem).sum())
        if len(robots):
            out = max(out, (work - float(slack[robots].sum())) / len(robots))
    return out


def _work_lp(d: _Data) -> float | None:
    """The fractional work bound (GLOP), or None when OR-Tools is not installed."""
    try:
        from ortools.linear_solver import pywraplp
    except ImportError:
        return None
    if not d.triples:
        return 0.0
    solver = pywraplp.Solver.CreateSolver("GLOP")
    if solver is None:
        return None
    return _solve_mp(d, solver, integer=False, groups=_groups(d))[0]


def _solve_mp(
    d: _Data,
    solver: Any,
    *,
    integer: bool,
    groups: list[list[int]] | None = None,
    variables: dict[str, Any] | None = None,
) -> tuple[float | None, bool]:
    """Build the work model on a pywraplp solver and solve it: the optimum (the proven bound for
    a MIP), slightly lowered, and whether it is optimal.

    Variables per triple ``i = (r, t, k)``: ``x`` units delivered, ``f`` / ``g`` useful UNLOADs
    that are the first of their trip / a later one, ``h`` trips whose last useful UNLOAD is
    here, ``e`` / ``b``: the robot's last trip ends / first trip starts here; per ``(r, k)``:
    ``L`` useful loads. ``M`` is at least each robot's work. A group of ``n`` robots (see
    :func:`_costs`) is one robot with ``n`` times the time: any per-robot solution summed over
    the group satisfies the group's constraints. ``variables``, if given, receives the costs
    (``costs``) and the variables by name (``f``, ``g``, ``h``, ``e``, ``b``: lists per triple;
    ``L``: the loads), so that a caller can read the solution.
    """
    c = _costs(d, groups)
    p = d.params
    inf = solver.infinity()
    n = len(c["t"])
    var = solver.IntVar if integer else solver.NumVar

    def row(lo: float, hi: float, *terms: tuple[Any, float]) -> None:
        ct = solver.Constraint(lo, hi)
        for v, coef in terms:
            ct.SetCoefficient(v, coef)

    x, f, g, h, e, b = [], [], [], [], [], []
    for i in range(n):
        dem = float(d.dem[c["t"][i], c["k"][i]])
        x.append(var(0, dem, ""))
        f.append(var(0, dem, ""))
        g.append(var(0, dem if math.isfinite(c["chain"][i]) else 0, ""))
        h.append(var(0, dem, ""))
        size = float(c["size"][c["grp"][i]])
        e.append(var(0, size, ""))
        b.append(var(0, size, ""))
        row(-inf, 0, (x[i], 1), (f[i], -float(c["per"][i])), (g[i], -float(c["per"][i])))
        row(-inf, 0, (f[i], 1), (g[i], 1), (x[i], -1))  # a useful UNLOAD delivers >= 1 unit
        row(-inf, 0, (h[i], 1), (f[i], -1), (g[i], -1))
        row(-inf, 0, (e[i], 1), (h[i], -1))
        row(-inf, 0, (b[i], 1), (f[i], -1))
    by_rk: dict[tuple[int, int], list[int]] = {}
    by_tk: dict[tuple[int, int], list[int]] = {}
    by_r: dict[int, list[int]] = {}
    keys = zip(c["grp"].tolist(), c["t"].tolist(), c["k"].tolist(), strict=True)
    for i, (r, t, k) in enumerate(keys):
        by_rk.setdefault((r, k), []).append(i)
        by_tk.setdefault((t, k), []).append(i)
        by_r.setdefault(r, []).append(i)
    for (t, k), idx in by_tk.items():
        dem = float(d.dem[t, k])
        row(dem, dem, *((x[i], 1.0) for i in idx))
    loads: dict[int, list[Any]] = {}
    for (r, _), idx in by_rk.items():
        L = var(0, inf, "")
        loads.setdefault(r, []).append(L)
        row(0, inf, (L, float(c["cap"][idx[0]])), *((x[i], -1.0) for i in idx))
        row(0, 0, (L, -1.0), *((f[i], 1.0) for i in idx))
        row(0, 0, (L, -1.0), *((h[i], 1.0) for i in idx))
    M = solver.NumVar(0, inf, "M")  # the makespan is not an integer
    for r, idx in by_r.items():
        row(0, 0, *((e[i], 1.0) for i in idx), *((b[i], -1.0) for i in idx))
        size = float(c["size"][r])
        row(-inf, size, *((e[i], 1.0) for i in idx))
        ct = solver.Constraint(0, inf)  # size * M - work_r >= 0
        ct.SetCoefficient(M, size)
        for i in idx:
            ct.SetCoefficient(f[i], -float(c["first"][i]))
            if math.isfinite(c["chain"][i]):
                ct.SetCoefficient(g[i], -float(c["chain"][i]))
            ct.SetCoefficient(h[i], -float(c["back"][i]))
            ct.SetCoefficient(e[i], float(c["back"][i] + p.unload_time))
            ct.SetCoefficient(b[i], -float(c["lead"][i]))
        for L in loads[r]:
            ct.SetCoefficient(L, -p.load_time)
    solver.Objective().SetCoefficient(M, 1.0)
    solver.Objective().SetMinimization()
    if variables is not None:
        variables.update(
            costs=c, f=f, g=g, h=h, e=e, b=b, L=[v for vs in loads.values() for v in vs]
        )
    status = solver.Solve()
    if integer:
        if status not in (solver.OPTIMAL, solver.FEASIBLE, solver.NOT_SOLVED):
            return None, False
        value = float(solver.Objective().BestBound())
    elif status != solver.OPTIMAL:
        return None, False
    else:
        value = float(solver.Objective().Value())
    if not math.isfinite(value):
        return None, False
    return max(0.0, value - _LP_SLACK * (1.0 + abs(value))), status == solver.OPTIMAL


@dataclass(frozen=True, slots=True)
class WorkBreakdown:
    """The fleet's total work in one schedule, or in the work LP's optimum, by kind.

    Comparing the two says where the bound is slack: the LP charges every move only its
    shortest admissible length, so a schedule's ``travel`` can be far above the LP's while its
    ``trips`` and ``unloads`` are close.

    Attributes:
        trips: useful loads (a schedule: its LOADs).
        unloads: useful UNLOADs.
        travel: time spent moving, summed over robots.
        handling: time spent loading and unloading, summed over robots.
    """

    trips: float
    unloads: float
    travel: float
    handling: float

    @property
    def total(self) -> float:
        return self.travel + self.handling


def work_breakdown(instance: Instance, *, params: Params | None = None) -> WorkBreakdown | None:
    """What the work LP's optimum (the ``work_lp`` part, robots grouped as there) assumes the
    fleet does; None without OR-Tools. As in a schedule, a robot's last trip does not return
    to a depot; the LP's other credit (the last UNLOAD's own duration, which need not end
    before the makespan) is not taken off ``handling``."""
    if not isinstance(instance, Instance):
        raise TypeError(f"instance must be a robosched.Instance, got {type(instance).__name__}")
    params = params if params is not None else Params()
    try:
        from ortools.linear_solver import pywraplp
    except ImportError:
        return None
    d = _Data(instance, params)
    if not d.triples:
        return WorkBreakdown(0.0, 0.0, 0.0, 0.0)
    solver = pywraplp.Solver.CreateSolver("GLOP")
    if solver is None:
        return None
    v: dict[str, Any] = {}
    if _solve_mp(d, solver, integer=False, groups=_groups(d), variables=v)[0] is None:
        return None
    c = v["costs"]

    def values(name: str) -> np.ndarray:
        return np.array([x.solution_value() for x in v[name]])

    f, g, h, e, b = (values(n) for n in ("f", "g", "h", "e", "b"))
    trips, unloads = float(values("L").sum()), float((f + g).sum())
    chain = np.where(np.isfinite(c["chain"]), c["chain"] - params.unload_time, 0.0)
    travel = f @ (c["first"] - params.unload_time) + g @ chain + (h - e) @ c["back"] + b @ c["lead"]
    handling = trips * params.load_time + unloads * params.unload_time
    return WorkBreakdown(trips, unloads, float(travel), float(handling))


def schedule_work(
    instance: Instance, segments: Iterable[Segment], *, params: Params | None = None
) -> WorkBreakdown:
    """The same breakdown for a recorded schedule of ``instance`` (``EpisodeResult.segments``):
    its LOADs, its UNLOADs at tasks that delivered something, and the time its robots spent
    moving and handling (drop-offs at depots are handling but not useful UNLOADs)."""
    params = params if params is not None else Params()
    trips = unloads = drops = 0
    travel = 0.0
    for s in segments:
        if s.kind == MOVE:
            travel += s.end - s.start
        elif s.kind == LOAD:
            trips += 1
        elif s.kind == UNLOAD and s.node >= instance.num_depots and s.amount > 0:
            unloads += 1
        elif s.kind == UNLOAD:
            drops += 1
    handling = trips * params.load_time + (unloads + drops) * params.unload_time
    return WorkBreakdown(float(trips), float(unloads), travel, handling)


def _mip(d: _Data, *, time_limit: float) -> tuple[float, bool] | None:
    """The integer work model, one robot per group; None without SCIP or when it is too big to
    solve its root LP within seconds (it would then only prove 0)."""
    if len(d.triples) > _MIP_MAX_TRIPLES:
        return None
    try:
        from ortools.linear_solver import pywraplp
    except ImportError:
        return None
    solver = pywraplp.Solver.CreateSolver("SCIP")
    if solver is None:
        return None
    solver.SetTimeLimit(int(time_limit * 1000))
    # SCIP catches Ctrl-C by default and swallows it (the solve just stops early): leave it to
    # Python, so that an interrupted bench or script really stops
    solver.SetSolverSpecificParametersAsString("misc/catchctrlc = FALSE\n")
    value, optimal = _solve_mp(d, solver, integer=True)
    return None if value is None else (value, optimal)
