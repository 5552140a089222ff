"""The OR-Tools routing baseline's model: the instance as a vehicle routing problem.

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

OR-Tools is an optional dependency (``pip install '.[baselines]'`` in the ltlshield checkout),
imported lazily (:func:`load_ortools`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from robosched.errors import MissingDependencyError
from robosched.instance import Instance
from robosched.sim import Params

__all__ = [
    "CHUNK",
    "COPY",
    "END",
    "START",
    "MissingDependencyError",
    "RoutingConfig",
    "RoutingModelData",
    "build_model",
]


#: Node kinds of the model.
START, CHUNK, COPY, END = 0, 1, 2, 3

_SKIP_PENALTY = 10**9
_METAHEURISTICS = ("guided_local_search", "simulated_annealing", "tabu_search", "greedy_descent")
_INSTALL = (
    "pip install '.[baselines]' in the ltlshield checkout (or: pip install ortools==9.15.6755)"
)


def load_ortools() -> tuple[Any, Any]:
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
    pywrapcp, _ = load_ortools()
    params = params if params is not None else Params()
    if not isinstance(params, Params):
        raise TypeError("params must be a robosched.Params")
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
    distance = instance.node_distances()
    at = np.array(where)
    dist = distance[np.maximum(at, 0)][:, np.maximum(at, 0)]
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
    positions = distance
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
