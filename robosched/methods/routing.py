"""OR-Tools routing baseline: the instance as a vehicle routing model, warm-started from Greedy.

The model (built by :func:`build_model`):

* nodes: one start node per robot (at its start depot), capacity-sized *chunk nodes* per task and
  demanded cargo type (mandatory; a chunk is delivered whole, by one robot), optional *depot
  copies* (reload visits, sized from Greedy's trips) and one end node where every route ends at
  no cost;
* a time dimension (integer time, ``time_scale`` per time unit): travel / speed plus LOAD when a
  trip starts (a start or a depot copy followed by a chunk) and UNLOAD when a task is left
  (consecutive chunks of one task share one UNLOAD, as in the simulator, where one UNLOAD delivers
  all the carried units the task still needs). A chunk's cumul is its UNLOAD decision, so the
  global span of the time dimension is the makespan; a small arc cost on distance breaks ties;
* one capacity dimension per demanded cargo type (vehicle capacity = the robot's capacity of that
  type), emptied at starts and depot copies (negative transit plus slack: the reload trick);
* a *cargo-type* dimension that makes every trip carry one type only: its cumul is fixed to the
  chunk's type at a chunk, kept from chunk to chunk (zero transit, zero slack) and free after a
  start or a depot copy;
* safety clauses ``G !visit(r, v)`` as the allowed vehicles of the chunks of task ``v`` (or of the
  copies of depot ``v``); robots without the capacity for a chunk are not allowed on it either;
* sequential clauses ``A before B``: every chunk of B is unloaded no earlier than the last chunk
  of A plus the shortest travel into B (no robot may move to B before A is completed; the model
  does not know where that robot comes from, so this is a relaxation, and the replay enforces the
  clause exactly). Other formulas are not modelled; the replay's shield enforces them.

:func:`solve` runs Greedy (recorded), turns its deliveries into routes of the model as the first
solution, improves it with guided local search until the budget (minus the replay) is spent, and
replays the solver's routes as a :class:`~robosched.methods.plan.Plan` in the shielded simulator.
OR-Tools is an optional dependency (``pip install '.[baselines]'`` in the ltlshield checkout),
imported lazily.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from robosched.errors import MissingDependencyError
from robosched.instance import Instance
from robosched.masks import LOAD, UNLOAD
from robosched.methods.budget import Deadline, resolve_budget
from robosched.methods.greedy import greedy
from robosched.methods.plan import Plan, Stop, replay_plan
from robosched.methods.spec import Method
from robosched.run import run_episode
from robosched.sim import EpisodeResult, Params, Simulator

__all__ = [
    "ORTOOLS",
    "MissingDependencyError",
    "RoutingConfig",
    "RoutingModelData",
    "RoutingOutcome",
    "build_model",
    "plan_routes",
    "solve",
]

#: Node kinds of the model.
START, CHUNK, COPY, END = 0, 1, 2, 3

_SKIP_PENALTY = 10**9
_METAHEURISTICS = ("guided_local_search", "simulated_annealing", "tabu_search", "greedy_descent")
_INSTALL = (
    "pip install '.[baselines]' in the ltlshield checkout (or: pip install ortools==9.15.6755)"
)


def _ortools() -> tuple[Any, Any]:
    try:
        from ortools.constraint_solver import (  # type: ignore[import-untyped]
            pywrapcp,
            routing_enums_pb2,
        )
    except ImportError as err:
        raise MissingDependencyError(
            f"the 'ortools' method needs OR-Tools, which is not installed: {_INSTALL}"
        ) from err
    return pywrapcp, routing_enums_pb2


@dataclass(frozen=True, slots=True, kw_only=True)
class RoutingConfig:
    """Options of the OR-Tools method (keyword-only, validated).

    Attributes:
        time_scale: integer time steps per simulator time unit.
        chunk: at most this many demand units per chunk node; 0 (the default): capacity-sized
            chunks, as large as the largest capacity of a robot allowed at the task. A chunk is
            always delivered by one robot in one UNLOAD: the simulator's UNLOAD delivers all
            the task still needs of the carried type, so smaller chunks served by different
            robots make the first one deliver more than its share (and run short later).
        spare_copies: depot copies per depot beyond Greedy's trips there, as a fraction of
            Greedy's trips per depot (at least 2 more per depot).
        span_cost: objective weight of the makespan (the time dimension's global span).
        route_span_cost: objective weight of the sum of the robots' route durations.
        distance_cost: objective weight of the travel distance (in time steps; tie-break).
        unused_cost: objective weight, in simulator time units (times ``time_scale``), of each
            unit of capacity a trip starts with (the units it delivers are fixed, so this
            penalises capacity left unused: leftovers make the replay leave the plan).
        metaheuristic: ``guided_local_search`` (the default), ``simulated_annealing``,
            ``tabu_search`` or ``greedy_descent``.
        warm_start: start from Greedy's plan (else from a first-solution strategy).
        keep_best: if Greedy's own episode has a shorter makespan than the replayed plan, return
            Greedy's episode (the method is then never worse than its warm start).
        replay_margin: seconds kept for the replay, on top of twice Greedy's episode time.
        log_search: let OR-Tools log its search (to stderr).
    """

    time_scale: int = 1000
    chunk: int = 0
    spare_copies: float = 0.5
    span_cost: int = 100
    route_span_cost: int = 5
    distance_cost: int = 1
    unused_cost: float = 0.0
    metaheuristic: str = "guided_local_search"
    warm_start: bool = True
    keep_best: bool = True
    replay_margin: float = 0.05
    log_search: bool = False

    def __post_init__(self) -> None:
        for name in ("time_scale", "chunk", "span_cost", "route_span_cost", "distance_cost"):
            v = getattr(self, name)
            lo = 0 if name in ("distance_cost", "chunk", "route_span_cost") else 1
            if isinstance(v, bool) or not isinstance(v, int) or v < lo:
                raise ValueError(f"RoutingConfig.{name} must be an int >= {lo}, got {v!r}")
        for name in ("spare_copies", "replay_margin", "unused_cost"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int | float) or not 0 <= v < math.inf:
                raise ValueError(f"RoutingConfig.{name} must be a number >= 0, got {v!r}")
        if self.metaheuristic not in _METAHEURISTICS:
            raise ValueError(
                f"RoutingConfig.metaheuristic must be one of {', '.join(_METAHEURISTICS)}, "
                f"got {self.metaheuristic!r}"
            )
        for name in ("warm_start", "keep_best", "log_search"):
            if not isinstance(getattr(self, name), bool):
                raise ValueError(f"RoutingConfig.{name} must be a bool")


@dataclass(slots=True, eq=False)
class RoutingModelData:
    """A built model and what its nodes stand for.

    Attributes:
        manager / routing: the OR-Tools index manager and routing model (not closed yet).
        kind: per node START, CHUNK, COPY or END.
        task / cargo / depot: per node its task, cargo type and depot (-1 where none).
        time_dim: the time dimension (its cumul at a chunk is the UNLOAD decision, scaled).
        scale: time steps per time unit.
        copies: per depot, the nodes of its copies.
        chunks: per (task, type), its chunk nodes.
        size: per node, the units a chunk delivers (0 elsewhere).
    """

    manager: Any
    routing: Any
    kind: list[int]
    task: list[int]
    cargo: list[int]
    depot: list[int]
    time_dim: Any
    scale: int
    copies: list[list[int]]
    chunks: dict[tuple[int, int], list[int]] = field(default_factory=dict)
    size: list[int] = field(default_factory=list)

    def vehicle_allowed(self, node: int, vehicle: int) -> bool:
        """Whether ``vehicle`` may visit ``node`` (the model's allowed vehicles)."""
        return bool(self.routing.VehicleVar(self.manager.NodeToIndex(node)).Contains(vehicle))


def build_model(
    instance: Instance,
    *,
    params: Params | None = None,
    config: RoutingConfig | None = None,
    copies_per_depot: Sequence[int] | None = None,
) -> RoutingModelData:
    """The routing model of ``instance`` (see the module docstring).

    Args:
        copies_per_depot: depot copies per depot (default: as many as there are chunks of the
            instance divided by the depots, plus 2).
    """
    pywrapcp, _ = _ortools()
    params = params if params is not None else Params()
    config = config if config is not None else RoutingConfig()
    D, K, R = instance.num_depots, instance.num_types, instance.num_agents
    caps = instance.robot_capacities
    forbidden = instance.forbidden_visits
    kind: list[int] = []
    task: list[int] = []
    cargo: list[int] = []
    depot: list[int] = []
    where: list[int] = []  # simulator node of each model node (-1: the end)
    size: list[int] = []

    def add(k: int, t: int, c: int, d: int, at: int, s: int = 0) -> int:
        for column, value in ((kind, k), (task, t), (cargo, c), (depot, d), (where, at), (size, s)):
            column.append(value)
        return len(kind) - 1

    for r in range(R):
        d = instance.robot_start_depot[r]
        add(START, -1, -1, d, d)
    chunks: dict[tuple[int, int], list[int]] = {}
    for t, row in enumerate(instance.task_demands):
        for k, need in enumerate(row):
            if need <= 0:
                continue
            able = [caps[r][k] for r in range(R) if (r, D + t) not in forbidden and caps[r][k]]
            piece = (
                min(config.chunk, max(able, default=1)) if config.chunk else max(able, default=1)
            )
            left = need
            while left > 0:
                s = min(piece, left)
                chunks.setdefault((t, k), []).append(add(CHUNK, t, k, -1, D + t, s))
                left -= s
    n_chunks = sum(len(v) for v in chunks.values())
    if copies_per_depot is None:
        copies_per_depot = [math.ceil(n_chunks / D) + 2] * D
    copies: list[list[int]] = [
        [add(COPY, -1, -1, d, d) for _ in range(copies_per_depot[d])] for d in range(D)
    ]
    end = add(END, -1, -1, -1, -1)
    n = len(kind)

    manager = pywrapcp.RoutingIndexManager(n, R, list(range(R)), [end] * R)
    routing = pywrapcp.RoutingModel(manager)
    solver = routing.solver()

    # matrices over model nodes, in model-node order (index -> node is the identity but for the
    # starts/ends, which the callbacks map themselves)
    sim = Simulator(instance, params=params)
    at = np.array(where)
    dist = sim.distance[np.maximum(at, 0)][:, np.maximum(at, 0)]
    dist[at < 0, :] = 0.0
    dist[:, at < 0] = 0.0
    scale = config.time_scale
    travel = np.rint(dist / params.speed * scale).astype(np.int64)
    kinds = np.array(kind)
    tasks = np.array(task)
    service = np.zeros((n, n), dtype=np.int64)
    is_chunk = kinds == CHUNK
    trip_start = (kinds == START) | (kinds == COPY)
    service[np.ix_(trip_start, is_chunk)] = round(params.load_time * scale)
    leave = np.outer(is_chunk, np.ones(n, dtype=bool)) & (tasks[:, None] != tasks[None, :])
    service[leave] = round(params.unload_time * scale)
    service[:, kinds == END] = 0
    time_matrix = travel + service
    time_cb = routing.RegisterTransitMatrix(time_matrix.tolist())
    horizon = math.ceil(params.t_max * scale)
    routing.AddDimension(time_cb, horizon, horizon, True, "time")
    time_dim = routing.GetDimensionOrDie("time")
    time_dim.SetGlobalSpanCostCoefficient(config.span_cost)
    if config.route_span_cost:  # a gradient for the search: the makespan alone is flat
        time_dim.SetSpanCostCoefficientForAllVehicles(config.route_span_cost)
    # arc costs: distance, plus the capacity of each trip a vehicle starts (the units it could
    # have carried: the simulator makes a robot deliver its leftovers before it reloads, so a
    # trip that does not use its load sends the replay off the plan)
    arc = np.rint(dist * scale).astype(np.int64) * config.distance_cost
    first = np.outer(trip_start, is_chunk)
    classes: dict[tuple[int, ...], int] = {}
    cargos = np.array(cargo)
    for r in range(R):
        cap = tuple(caps[r]) if config.unused_cost else ()
        if cap not in classes:
            per_unit = round(config.unused_cost * scale)
            trip = np.array(caps[r])[np.maximum(cargos, 0)][None, :] * per_unit
            cost = arc + np.where(first, trip, 0) if config.unused_cost else arc
            classes[cap] = routing.RegisterTransitMatrix(cost.tolist())
        routing.SetArcCostEvaluatorOfVehicle(classes[cap], r)

    chunk_nodes = [i for i in range(n) if kind[i] == CHUNK]
    chunk_index = [manager.NodeToIndex(i) for i in chunk_nodes]
    # chunks are "optional" at a prohibitive price, so that a warm start may leave out those it
    # cannot place and the search inserts them (a solution leaving one out is never returned)
    for idx in chunk_index:
        routing.AddDisjunction([idx], _SKIP_PENALTY)
    # one capacity dimension per demanded type: units delivered since the trip started
    demanded = sorted({k for (_, k) in chunks})
    for k in demanded:
        cap_max = max(c[k] for c in caps)
        vec = [
            size[i] if kind[i] == CHUNK and cargo[i] == k else -cap_max if kind[i] in (START, COPY)
            else 0
            for i in range(n)
        ]  # fmt: skip
        cb = routing.RegisterUnaryTransitVector(vec)
        routing.AddDimensionWithVehicleCapacity(
            cb, cap_max, [int(c[k]) for c in caps], False, f"load{k}"
        )
        dim = routing.GetDimensionOrDie(f"load{k}")
        for idx in chunk_index:
            dim.SlackVar(idx).SetValue(0)
    # the type carried: fixed at a chunk, unchanged between chunks, free after a trip start
    if K > 1:
        vec = [-(K - 1) if kind[i] in (START, COPY) else 0 for i in range(n)]
        cb = routing.RegisterUnaryTransitVector(vec)
        routing.AddDimension(cb, 2 * (K - 1), K - 1, False, "cargo_type")
        tdim = routing.GetDimensionOrDie("cargo_type")
        for i, idx in zip(chunk_nodes, chunk_index, strict=True):
            tdim.SlackVar(idx).SetValue(0)
            tdim.CumulVar(idx).SetValue(cargo[i])

    # allowed vehicles: capacity and safety clauses
    for i, idx in zip(chunk_nodes, chunk_index, strict=True):
        ok = [
            r
            for r in range(R)
            if caps[r][cargo[i]] >= size[i] and (r, D + task[i]) not in forbidden
        ]
        if len(ok) < R:  # SetAllowedVehiclesForIndex's Span argument is unusable from Python
            routing.VehicleVar(idx).SetValues([-1, *ok])
    for d in range(D):
        ok = [r for r in range(R) if (r, d) not in forbidden]
        for i in copies[d]:
            idx = manager.NodeToIndex(i)
            routing.AddDisjunction([idx], 0)
            if len(ok) < R:
                routing.VehicleVar(idx).SetValues([-1, *ok])

    # sequential clauses: B's chunks after A's last chunk plus the shortest way into B
    positions = sim.distance
    for pred_task, succ_task in instance.precedences:
        a_nodes = [i for k in range(K) for i in chunks.get((pred_task, k), [])]
        b_nodes = [i for k in range(K) for i in chunks.get((succ_task, k), [])]
        if not a_nodes or not b_nodes:
            continue
        into = np.delete(positions[:, D + succ_task], D + succ_task)
        lag = math.floor(float(into.min()) / params.speed * scale)
        cumuls = [time_dim.CumulVar(manager.NodeToIndex(i)) for i in a_nodes]
        done_a = solver.Max(cumuls) if len(cumuls) > 1 else cumuls[0]
        for i in b_nodes:
            solver.Add(time_dim.CumulVar(manager.NodeToIndex(i)) >= done_a + lag)

    return RoutingModelData(
        manager=manager,
        routing=routing,
        kind=kind,
        task=task,
        cargo=cargo,
        depot=depot,
        time_dim=time_dim,
        scale=scale,
        copies=copies,
        chunks=chunks,
        size=size,
    )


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
    dist = Simulator(instance).distance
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
    pywrapcp, enums = _ortools()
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
