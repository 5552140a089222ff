"""OR-Tools routing baseline: the instance as a vehicle routing model, warm-started from Greedy.

The model is :mod:`robosched.methods.vrp`'s (:func:`~robosched.methods.vrp.build_model`).
:func:`solve` runs Greedy (recorded), turns its deliveries into routes of the model as the first
solution, improves it with guided local search until the budget (minus the replay) is spent, and
replays the solver's routes as a :class:`~robosched.methods.plan.Plan` in the shielded simulator.
OR-Tools is an optional dependency (``pip install '.[baselines]'`` in the ltlshield checkout),
imported lazily.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, replace
from typing import Any

from robosched.instance import Instance
from robosched.methods.budget import Deadline, resolve_budget
from robosched.methods.greedy import greedy
from robosched.methods.plan import Plan, Stop, replay_plan
from robosched.methods.spec import Method
from robosched.methods.vrp import CHUNK, RoutingConfig, RoutingModelData, build_model, load_ortools
from robosched.run import run_episode
from robosched.sim import EpisodeResult, Params
from robosched.sim.masks import LOAD, UNLOAD

__all__ = ["ORTOOLS", "RoutingOutcome", "plan_routes", "solve"]


#: A trip of Greedy: the depot it loaded at (-1: at the start, before any other trip) and its
#: deliveries (task, type, amount).
_Trip = tuple[int, list[tuple[int, int, int]]]


def _greedy_trips(result: EpisodeResult, instance: Instance) -> list[list[_Trip]]:
    """Per robot, Greedy's trips: (depot, [(task, type, amount), ...]); depot -1 for a first trip
    loaded at the start depot."""
    trips: list[list[_Trip]] = [[] for _ in range(instance.num_agents)]
    D = instance.num_depots
    for seg in result.segments:
        r = seg.robot
        if seg.kind == LOAD:
            first = not trips[r] and seg.node == instance.robot_start_depot[r]
            trips[r].append((-1 if first else seg.node, []))
        elif seg.kind == UNLOAD and seg.node >= D and seg.amount > 0 and trips[r]:
            trips[r][-1][1].append((seg.node - D, seg.cargo, seg.amount))
    return [[trip for trip in robot if trip[1]] for robot in trips]


def _warm_routes(
    model: RoutingModelData, trips: list[list[_Trip]], instance: Instance
) -> list[list[int]] | None:
    """Greedy's trips as routes of model indices (None if they do not fit the model's nodes).

    A chunk goes to the first trip that delivered all of it, else to the first trip that
    delivered some of it and has room, else to a trip of its own. Trips left without a chunk
    are dropped."""
    caps = instance.robot_capacities
    size = model.size
    free = {key: list(nodes) for key, nodes in model.chunks.items()}
    # per robot, per trip: its slots [(task, type), chunk nodes placed there] and its room left
    slots: list[list[list[tuple[tuple[int, int], list[int]]]]] = []
    room: list[list[int]] = []
    for r, robot in enumerate(trips):
        slots.append([[((t, k), []) for t, k, _ in trip[1]] for trip in robot])
        room.append([caps[r][trip[1][0][1]] for trip in robot])
    for whole in (True, False):
        for r, robot in enumerate(trips):
            for j, (_, deliveries) in enumerate(robot):
                for (t, k, amount), (_, placed) in zip(deliveries, slots[r][j], strict=True):
                    pool = free[(t, k)]
                    while pool:
                        node = pool[0]
                        fits = size[node] <= room[r][j] and model.vehicle_allowed(node, r)
                        if not fits or (whole and amount < size[node]):
                            break
                        placed.append(pool.pop(0))
                        room[r][j] -= size[node]
                        amount -= size[node]
                        if amount <= 0 and whole:
                            break
    # a chunk no trip had room for gets a trip of its own (a depot copy and the chunk), right
    # after a trip that delivered some of it, else at the end of the least busy robot allowed
    extra: dict[tuple[int, int], list[int]] = {}  # (robot, trip) -> chunks after it
    for (t, k), pool in free.items():
        for node in pool:
            spots = [
                (r, j)
                for r, robot in enumerate(trips)
                for j, (_, deliveries) in enumerate(robot)
                if any(d[:2] == (t, k) for d in deliveries) and model.vehicle_allowed(node, r)
            ]
            if not spots:
                able = [r for r in range(len(trips)) if model.vehicle_allowed(node, r)]
                if not able:
                    return None
                r = min(able, key=lambda v: sum(len(x[1]) for x in trips[v]))
                spots = [(r, len(trips[r]) - 1)]
            extra.setdefault(spots[0], []).append(node)
    dist = instance.node_distances()
    D = instance.num_depots
    free_copies = [list(c) for c in model.copies]

    def copy_for(r: int, near: int) -> int | None:
        depots = [
            d for d in range(D) if free_copies[d] and model.vehicle_allowed(free_copies[d][0], r)
        ]
        if not depots:
            return None
        return free_copies[min(depots, key=lambda e: dist[e, near])].pop(0)

    routes: list[list[int]] = []
    for r, robot in enumerate(trips):
        route: list[int] = []
        for j in range(-1, len(robot)):
            if j >= 0:
                d = robot[j][0]
                nodes = [i for _, placed in slots[r][j] for i in placed]
                if nodes:
                    if d >= 0 or route:  # a first trip loaded at the start needs no copy
                        d = d if d >= 0 else instance.robot_start_depot[r]
                        if not free_copies[d]:
                            return None
                        route.append(free_copies[d].pop(0))
                    route.extend(nodes)
            for node in extra.get((r, j), []):
                c = copy_for(r, D + model.task[node])
                if c is None:
                    return None
                route.extend([c, node])
        routes.append(route)
    return [[model.manager.NodeToIndex(i) for i in route] for route in routes]


@dataclass(frozen=True, slots=True)
class RoutingOutcome:
    """What :func:`plan_routes` found.

    Attributes:
        plan: the solver's routes as a plan (Greedy's deliveries if the solver found nothing).
        greedy: Greedy's recorded episode (the warm start).
        warm_started: the solver started from Greedy's routes.
        warm_makespan / solver_makespan: the model's makespan of Greedy's routes and of the
            solver's (nan where not known).
        build_time / search_time: seconds spent building the model and searching.
        status: the routing model's status name after the search.
    """

    plan: Plan
    greedy: EpisodeResult
    warm_started: bool
    warm_makespan: float
    solver_makespan: float
    build_time: float
    search_time: float
    status: str


def _makespan(model: RoutingModelData, assignment: Any) -> float:
    ends = [
        assignment.Value(model.time_dim.CumulVar(model.routing.End(v)))
        for v in range(model.routing.vehicles())
    ]
    return max(ends) / model.scale


def _skipped(model: RoutingModelData, assignment: Any) -> bool:
    routing, manager = model.routing, model.manager
    return any(
        assignment.Value(routing.NextVar(manager.NodeToIndex(i))) == manager.NodeToIndex(i)
        for i, k in enumerate(model.kind)
        if k == CHUNK
    )


def _plan_of(model: RoutingModelData, assignment: Any) -> Plan:
    routing, manager = model.routing, model.manager
    routes: list[tuple[Stop, ...]] = []
    for v in range(routing.vehicles()):
        stops: list[Stop] = []
        index = assignment.Value(routing.NextVar(routing.Start(v)))
        while not routing.IsEnd(index):
            node = manager.IndexToNode(index)
            if model.kind[node] == CHUNK:
                stop = Stop(model.task[node], model.cargo[node])
                if not stops or stops[-1] != stop:
                    stops.append(stop)
            index = assignment.Value(routing.NextVar(index))
        routes.append(tuple(stops))
    return Plan(tuple(routes))


def plan_routes(
    instance: Instance,
    *,
    params: Params | None = None,
    seed: int | None = None,
    budget: float | None = None,
    config: RoutingConfig | None = None,
    deadline: Deadline | None = None,
) -> RoutingOutcome:
    """Run Greedy, build the model, search until ``budget`` seconds (or ``deadline``) minus the
    time kept for the replay, and return the solver's plan."""
    pywrapcp, enums = load_ortools()
    config = config if config is not None else RoutingConfig()
    params = params if params is not None else Params()
    if deadline is None:
        deadline = Deadline(resolve_budget(budget, instance))
    greedy_res = run_episode(instance, greedy, params=params, seed=seed, record=True)
    trips = _greedy_trips(greedy_res, instance)
    D = instance.num_depots
    used = [0] * D
    for robot in trips:
        for d, _ in robot:
            if d >= 0:
                used[d] += 1
    total = sum(used)
    extra = max(2, math.ceil(config.spare_copies * total / D))
    t0 = time.perf_counter()
    model = build_model(
        instance, params=params, config=config, copies_per_depot=[u + extra for u in used]
    )
    search = pywrapcp.DefaultRoutingSearchParameters()
    search.local_search_metaheuristic = getattr(
        enums.LocalSearchMetaheuristic, config.metaheuristic.upper()
    )
    search.first_solution_strategy = enums.FirstSolutionStrategy.PARALLEL_CHEAPEST_INSERTION
    search.log_search = config.log_search
    # a time limit before closing, or OR-Tools warns that guided local search may run forever
    search.time_limit.FromMilliseconds(max(1, int(deadline.left() * 1000)))
    routing = model.routing
    routing.CloseModelWithParameters(search)
    build_time = time.perf_counter() - t0
    warm = None
    warm_makespan = math.nan
    if config.warm_start:
        routes = _warm_routes(model, trips, instance)
        if routes is not None:
            warm = routing.ReadAssignmentFromRoutes(routes, True)
        if warm is not None:
            warm_makespan = _makespan(model, warm)  # with the chunks it left out, if any
    keep = 2.0 * greedy_res.solve_time + config.replay_margin
    left = deadline.left() - keep
    t1 = time.perf_counter()
    solution = None
    if left > 0.05:
        search.time_limit.FromMilliseconds(max(1, int(left * 1000)))
        if warm is not None:
            solution = routing.SolveFromAssignmentWithParameters(warm, search)
        else:
            solution = routing.SolveWithParameters(search)
    search_time = time.perf_counter() - t1
    if solution is None or _skipped(model, solution):
        solution = None
    status_names = {
        getattr(routing, name): name for name in dir(routing) if name.startswith("ROUTING_")
    }
    status = str(status_names.get(routing.status(), routing.status()))
    if solution is None:
        from robosched.methods.plan import plan_from_result

        plan = plan_from_result(greedy_res, instance)
        solver_makespan = math.nan
    else:
        plan = _plan_of(model, solution)
        solver_makespan = _makespan(model, solution)
    return RoutingOutcome(
        plan=plan,
        greedy=greedy_res,
        warm_started=warm is not None,
        warm_makespan=warm_makespan,
        solver_makespan=solver_makespan,
        build_time=build_time,
        search_time=search_time,
        status=status,
    )


def solve(
    instance: Instance,
    *,
    params: Params,
    seed: int | None,
    budget: float | None,
    record: bool = False,
    config: RoutingConfig | None = None,
) -> EpisodeResult:
    """Plan with OR-Tools (:func:`plan_routes`) and score the plan in the shielded simulator;
    ``solve_time`` is the whole wall time, model building and Greedy's warm start included."""
    config = config if config is not None else RoutingConfig()
    deadline = Deadline(resolve_budget(budget, instance))
    out = plan_routes(instance, params=params, seed=seed, config=config, deadline=deadline)
    result = replay_plan(instance, out.plan, params=params, seed=seed, record=record)
    g = out.greedy
    if config.keep_best and g.success and (not result.success or g.makespan < result.makespan):
        result = g if record else replace(g, segments=())
    return replace(result, solve_time=deadline.elapsed())


ORTOOLS = Method(
    name="ortools",
    solve=solve,
    description="OR-Tools routing (guided local search from Greedy's plan), replayed",
    online=False,
)
