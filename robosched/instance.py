"""Problem instances: immutable values that hold everything a run needs; they round-trip via JSON.

Node ids follow the paper: depot ``d`` is node ``d``, task ``t`` is node ``D + t``. Clauses are
ltlshield clause objects (:class:`~ltlshield.SafetyClause`, :class:`~ltlshield.SequentialClause`)
or any LTL formula over ``visit(rI, nJ)`` and ``done(tK)`` atoms.

>>> inst = Instance(
...     species_capacities=((2, 0),), robot_species=(0,), robot_start_depot=(0,),
...     depot_positions=((0.0, 0.0),), depot_stock=((9, 9),),
...     task_positions=((0.5, 0.0),), task_demands=((1, 0),))
>>> inst.num_nodes, inst.robot_capacities
(2, ((2, 0),))
>>> Instance.from_json(inst.to_json()) == inst
True
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from ltlshield import (
    Atom,
    Formula,
    LTLShieldError,
    SafetyClause,
    SequentialClause,
    as_formula,
    clause_from_dict,
    to_string,
)
from robosched.errors import InvalidInstanceError

__all__ = [
    "OPTIONAL_FIELDS",
    "REQUIRED_FIELDS",
    "Clause",
    "Instance",
    "clause_to_dict",
    "load_instance",
    "parse_clause",
]

#: A clause of an instance: one of the paper's two families, or any formula over its atoms.
Clause = SafetyClause | SequentialClause | Formula

_INT_TABLES = ("species_capacities", "task_demands", "depot_stock")


def _fail(where: str, reason: str) -> InvalidInstanceError:
    return InvalidInstanceError(where, reason)


def _int(value: Any, where: str, *, lo: int = 0, hi: int | None = None) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise _fail(where, f"must be an int, got {type(value).__name__} {value!r}")
    if value < lo or (hi is not None and value > hi):
        rng = f"{lo}..{hi}" if hi is not None else f">= {lo}"
        raise _fail(where, f"must be {rng}, got {value}")
    return value


def _float(value: Any, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise _fail(where, f"must be a finite number, got {value!r}")
    return float(value)


def _rows(value: Any, where: str, *, width: int | None, length: int | None = None) -> list[Any]:
    if isinstance(value, str | bytes) or not isinstance(value, Sequence):
        raise _fail(where, f"must be a list, got {type(value).__name__}")
    if length is not None and len(value) != length:
        raise _fail(where, f"must have {length} entries, got {len(value)}")
    if width is not None:
        for i, row in enumerate(value):
            if isinstance(row, str | bytes) or not isinstance(row, Sequence):
                raise _fail(f"{where}[{i}]", f"must be a list, got {type(row).__name__}")
            if len(row) != width:
                raise _fail(f"{where}[{i}]", f"must have {width} entries, got {len(row)}")
    return list(value)


def _one_each(
    value: Any, where: str, *, width: int | None, counted_by: str, count: int, item: str
) -> list[Any]:
    """A list with one entry per ``item``, of which the list ``counted_by`` has ``count``. The
    shorter of the two lacks entries, so the error names it."""
    rows = _rows(value, where, width=None)
    if len(rows) > count:
        raise _fail(
            counted_by,
            f"has {count} entries, but {where} has {len(rows)}: both need one entry per {item}; "
            f"give every {item} its entry in {counted_by} (or drop the extra ones from {where})",
        )
    if len(rows) < count:
        raise _fail(
            where, f"must have {count} entries, one per {item} of {counted_by}, got {len(rows)}"
        )
    return _rows(rows, where, width=width)


#: The fields an instance file must have, and those it may have (docs/robosched.md describes
#: them all: a test checks it).
REQUIRED_FIELDS = (
    "species_capacities",
    "robot_species",
    "robot_start_depot",
    "depot_positions",
    "depot_stock",
    "task_positions",
    "task_demands",
)
OPTIONAL_FIELDS = (
    "task_durations",
    "clauses",
    "seed",
    "tier",
    "num_agents",
    "num_species",
    "num_tasks",
    "num_depots",
)
#: The count fields of an instance file and the lists that have one entry per counted item.
_COUNTED = {
    "num_agents": ("robot_species", "robot_start_depot"),
    "num_species": ("species_capacities",),
    "num_tasks": ("task_positions", "task_demands"),
    "num_depots": ("depot_positions", "depot_stock"),
}


def _check_counted_lists(data: Mapping[str, Any]) -> None:
    """Where the lists of a count field disagree in length, the count says which one is wrong."""
    for key, names in _COUNTED.items():
        n = data.get(key)
        if isinstance(n, bool) or not isinstance(n, int):
            continue
        lengths = {name: len(data[name]) for name in names if isinstance(data[name], list)}
        if n not in lengths.values():
            continue  # no list agrees with the count: the count itself is blamed, later
        for name, length in lengths.items():
            if length != n:
                raise _fail(name, f"must have {n} entries ({key} is {n}), got {length}")


def parse_clause(obj: Any, where: str = "clause") -> Clause:
    """A clause from its JSON form: a paper clause object, ``{"type": "ltl", "formula": ...}``,
    or a formula's text."""
    try:
        if isinstance(obj, str):
            return as_formula(obj)
        if isinstance(obj, Mapping) and obj.get("type") == "ltl":
            if set(obj) != {"type", "formula"} or not isinstance(obj["formula"], str):
                raise _fail(where, 'an \'ltl\' clause is {"type": "ltl", "formula": TEXT}')
            return as_formula(obj["formula"])
        if isinstance(obj, SafetyClause | SequentialClause | Formula):
            return obj
        return clause_from_dict(obj)
    except LTLShieldError as err:
        raise _fail(where, str(err)) from err


def clause_to_dict(clause: Clause) -> dict[str, Any]:
    """The JSON form of a clause (the paper's schema for its two families)."""
    if isinstance(clause, SafetyClause | SequentialClause):
        return clause.to_dict()
    return {"type": "ltl", "formula": to_string(clause)}


@dataclass(frozen=True, slots=True)
class Instance:
    """One problem instance. Build it with :func:`robosched.generate_instance`,
    :meth:`from_dict` / :meth:`from_json`, or directly (it is validated either way).

    Attributes:
        species_capacities: ``S x K`` capacity per species and cargo type.
        robot_species: species of each robot (``R``).
        robot_start_depot: depot each robot starts at (``R``).
        depot_positions: ``D`` points of the workspace.
        depot_stock: ``D x K`` initial stock.
        task_positions: ``T`` points.
        task_demands: ``T x K`` demand; no row is all zero.
        task_durations: ``T`` per-task feature shown to policies (the simulator ignores it).
        clauses: safety / sequential clauses and formulas the schedule must satisfy.
        seed: the generator seed, if generated; also seeds the decision order of simulations.
        tier: ``"1"``..``"4"``, ``"stress"`` or None (training ranges / loaded).
    """

    species_capacities: tuple[tuple[int, ...], ...]
    robot_species: tuple[int, ...]
    robot_start_depot: tuple[int, ...]
    depot_positions: tuple[tuple[float, float], ...]
    depot_stock: tuple[tuple[int, ...], ...]
    task_positions: tuple[tuple[float, float], ...]
    task_demands: tuple[tuple[int, ...], ...]
    task_durations: tuple[float, ...] = ()
    clauses: tuple[Clause, ...] = ()
    seed: int | None = None
    tier: str | None = None

    def __post_init__(self) -> None:
        norm = _validate(self)
        for name, value in norm.items():
            object.__setattr__(self, name, value)

    # -- sizes ------------------------------------------------------------------------------

    @property
    def num_agents(self) -> int:
        return len(self.robot_species)

    @property
    def num_species(self) -> int:
        return len(self.species_capacities)

    @property
    def num_tasks(self) -> int:
        return len(self.task_positions)

    @property
    def num_depots(self) -> int:
        return len(self.depot_positions)

    @property
    def num_types(self) -> int:
        return len(self.species_capacities[0])

    @property
    def num_nodes(self) -> int:
        return self.num_depots + self.num_tasks

    @property
    def robot_capacities(self) -> tuple[tuple[int, ...], ...]:
        """``R x K`` capacity of each robot (its species' row)."""
        return tuple(self.species_capacities[s] for s in self.robot_species)

    def task_node(self, task: int) -> int:
        """The node id of a task."""
        return self.num_depots + task

    def node_positions(self) -> np.ndarray:
        """``N x 2`` coordinates of every node: the depots, then the tasks."""
        return np.array(self.depot_positions + self.task_positions, dtype=float)

    def node_distances(self) -> np.ndarray:
        """``N x N`` Euclidean distances between nodes (straight-line travel)."""
        xy = self.node_positions()
        out: np.ndarray = np.sqrt(((xy[:, None, :] - xy[None, :, :]) ** 2).sum(-1))
        return out

    # -- the paper's two clause families, for planners ----------------------------------------

    @property
    def forbidden_visits(self) -> frozenset[tuple[int, int]]:
        """``(robot, node)`` pairs that a safety clause forbids (other formulas not included)."""
        return frozenset(
            (c.agent_id, c.node_id) for c in self.clauses if isinstance(c, SafetyClause)
        )

    @property
    def precedences(self) -> tuple[tuple[int, int], ...]:
        """``(predecessor task, successor task)`` of every sequential clause, in clause order."""
        return tuple(
            (c.predecessor_task_id, c.successor_task_id)
            for c in self.clauses
            if isinstance(c, SequentialClause)
        )

    def with_clauses(self, clauses: Sequence[Any]) -> Instance:
        """The same instance with another clause set (validated)."""
        return replace(self, clauses=tuple(clauses))

    # -- JSON -------------------------------------------------------------------------------

    def to_dict(self) -> dict[str, Any]:
        """A JSON-ready dict; :meth:`from_dict` reads it back to an equal instance."""
        return {
            "num_agents": self.num_agents,
            "num_species": self.num_species,
            "num_tasks": self.num_tasks,
            "num_depots": self.num_depots,
            "species_capacities": [list(r) for r in self.species_capacities],
            "robot_species": list(self.robot_species),
            "robot_start_depot": list(self.robot_start_depot),
            "depot_positions": [list(p) for p in self.depot_positions],
            "depot_stock": [list(r) for r in self.depot_stock],
            "task_positions": [list(p) for p in self.task_positions],
            "task_demands": [list(r) for r in self.task_demands],
            "task_durations": list(self.task_durations),
            "clauses": [clause_to_dict(c) for c in self.clauses],
            "seed": self.seed,
            "tier": self.tier,
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Instance:
        """Read an instance; every field is checked, and an error names the first bad one."""
        if not isinstance(data, Mapping):
            raise _fail("<instance>", f"must be a JSON object, got {type(data).__name__}")
        for key in REQUIRED_FIELDS:
            if key not in data:
                raise _fail(key, "is missing")
        unknown = set(data) - set(REQUIRED_FIELDS) - set(OPTIONAL_FIELDS)
        if unknown:
            raise _fail(
                sorted(unknown)[0], f"unknown field (known: {', '.join(REQUIRED_FIELDS)}, ...)"
            )
        _check_counted_lists(data)
        clauses = data.get("clauses") or []
        clauses = _rows(clauses, "clauses", width=None)
        kwargs: dict[str, Any] = {k: data[k] for k in REQUIRED_FIELDS}
        kwargs["task_durations"] = data.get("task_durations") or ()
        kwargs["clauses"] = tuple(parse_clause(c, f"clauses[{i}]") for i, c in enumerate(clauses))
        kwargs["seed"] = data.get("seed")
        kwargs["tier"] = data.get("tier")
        inst = cls(**kwargs)
        for key in _COUNTED:
            if key in data and data[key] != getattr(inst, key):
                raise _fail(key, f"says {data[key]!r}, but the instance has {getattr(inst, key)}")
        return inst

    def to_json(self, *, indent: int | None = None) -> str:
        return json.dumps(self.to_dict(), indent=indent)

    @classmethod
    def from_json(cls, text: str) -> Instance:
        try:
            data = json.loads(text)
        except json.JSONDecodeError as err:
            raise _fail("<json>", f"not valid JSON: {err}") from err
        return cls.from_dict(data)


def load_instance(path: str | Path) -> Instance:
    """Read an instance file written by ``robosched gen`` (or :meth:`Instance.to_json`)."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except OSError as err:
        raise _fail(str(p), f"cannot read: {err.strerror or err}") from err
    try:
        return Instance.from_json(text)
    except InvalidInstanceError as err:
        raise InvalidInstanceError(f"{p}: {err.field}", err.reason) from err


# -- validation -----------------------------------------------------------------------------


def _validate(inst: Instance) -> dict[str, Any]:
    """Check every field; return the normalised (tuple) values."""
    out: dict[str, Any] = {}
    caps = _rows(inst.species_capacities, "species_capacities", width=None)
    if not caps:
        raise _fail("species_capacities", "needs at least one species")
    k = len(_rows(caps[0], "species_capacities[0]", width=None))
    if k == 0:
        raise _fail("species_capacities[0]", "needs at least one cargo type")
    caps = _rows(caps, "species_capacities", width=k)
    out["species_capacities"] = tuple(
        tuple(_int(v, f"species_capacities[{s}][{j}]") for j, v in enumerate(row))
        for s, row in enumerate(caps)
    )
    for s, row in enumerate(out["species_capacities"]):
        if not any(row):
            raise _fail(f"species_capacities[{s}]", "a species must carry something")
    n_species = len(caps)
    species = _rows(inst.robot_species, "robot_species", width=None)
    if not species:
        raise _fail("robot_species", "needs at least one robot")
    out["robot_species"] = tuple(
        _int(v, f"robot_species[{i}]", hi=n_species - 1) for i, v in enumerate(species)
    )
    n_robots = len(species)
    depots = _rows(inst.depot_positions, "depot_positions", width=2)
    if not depots:
        raise _fail("depot_positions", "needs at least one depot")
    out["depot_positions"] = tuple(
        (_float(p[0], f"depot_positions[{i}][0]"), _float(p[1], f"depot_positions[{i}][1]"))
        for i, p in enumerate(depots)
    )
    n_depots = len(depots)
    start = _one_each(
        inst.robot_start_depot,
        "robot_start_depot",
        width=None,
        counted_by="robot_species",
        count=n_robots,
        item="robot",
    )
    out["robot_start_depot"] = tuple(
        _int(v, f"robot_start_depot[{i}]", hi=n_depots - 1) for i, v in enumerate(start)
    )
    stock = _one_each(
        inst.depot_stock,
        "depot_stock",
        width=k,
        counted_by="depot_positions",
        count=n_depots,
        item="depot",
    )
    out["depot_stock"] = tuple(
        tuple(_int(v, f"depot_stock[{d}][{j}]") for j, v in enumerate(row))
        for d, row in enumerate(stock)
    )
    tasks = _rows(inst.task_positions, "task_positions", width=2)
    if not tasks:
        raise _fail("task_positions", "needs at least one task")
    out["task_positions"] = tuple(
        (_float(p[0], f"task_positions[{i}][0]"), _float(p[1], f"task_positions[{i}][1]"))
        for i, p in enumerate(tasks)
    )
    n_tasks = len(tasks)
    demands = _one_each(
        inst.task_demands,
        "task_demands",
        width=k,
        counted_by="task_positions",
        count=n_tasks,
        item="task",
    )
    out["task_demands"] = tuple(
        tuple(_int(v, f"task_demands[{t}][{j}]") for j, v in enumerate(row))
        for t, row in enumerate(demands)
    )
    for t, row in enumerate(out["task_demands"]):
        if not any(row):
            raise _fail(f"task_demands[{t}]", "a task must demand something")
    if inst.task_durations:
        durations = _rows(inst.task_durations, "task_durations", width=None, length=n_tasks)
        out["task_durations"] = tuple(
            _float(v, f"task_durations[{t}]") for t, v in enumerate(durations)
        )
    else:
        out["task_durations"] = (0.0,) * n_tasks
    if inst.seed is not None:
        _int(inst.seed, "seed")
    if inst.tier is not None and not isinstance(inst.tier, str):
        raise _fail("tier", f"must be a string or null, got {inst.tier!r}")
    clauses = _rows(inst.clauses, "clauses", width=None)
    out["clauses"] = tuple(parse_clause(c, f"clauses[{i}]") for i, c in enumerate(clauses))
    _check_clauses(
        out["clauses"],
        robots=n_robots,
        depots=n_depots,
        tasks=n_tasks,
        start=out["robot_start_depot"],
    )
    caps_of_robot = [out["species_capacities"][s] for s in out["robot_species"]]
    _check_servable(
        out["task_demands"],
        caps_of_robot,
        out["depot_stock"],
        [c for c in out["clauses"] if isinstance(c, SafetyClause)],
        depots=n_depots,
    )
    return out


def _atom_ids(atom: Atom, where: str, *, robots: int, nodes: int, tasks: int) -> None:
    spec = {"visit": (("r", robots), ("n", nodes)), "done": (("t", tasks),)}
    if atom.name not in spec or len(atom.args) != len(spec[atom.name]):
        raise _fail(
            where,
            f"atom {atom} is not a scheduler atom; use visit(rI, nJ) (robot I moves to node J) "
            "or done(tK) (task K is completed), '*' for any",
        )
    for arg, (prefix, limit) in zip(atom.args, spec[atom.name], strict=True):
        if arg == "*":
            continue
        digits = arg[1:] if arg[:1] == prefix else arg
        if not digits.isdigit():
            raise _fail(where, f"atom {atom}: argument {arg!r} is not an id like {prefix}3")
        if int(digits) >= limit:
            what = {"r": "robot", "n": "node", "t": "task"}[prefix]
            raise _fail(where, f"atom {atom}: {what} {int(digits)} does not exist (0..{limit - 1})")


def _check_clauses(
    clauses: tuple[Clause, ...], *, robots: int, depots: int, tasks: int, start: tuple[int, ...]
) -> None:
    nodes = depots + tasks
    succ: dict[int, list[int]] = {}
    for i, c in enumerate(clauses):
        where = f"clauses[{i}]"
        if isinstance(c, SafetyClause):
            if c.agent_id >= robots:
                raise _fail(
                    f"{where}.agent_id", f"robot {c.agent_id} does not exist (0..{robots - 1})"
                )
            if c.node_id >= nodes:
                raise _fail(f"{where}.node_id", f"node {c.node_id} does not exist (0..{nodes - 1})")
            if c.node_id == start[c.agent_id]:
                raise _fail(
                    where,
                    f"robot {c.agent_id} starts at depot {c.node_id}, which this clause forbids",
                )
        elif isinstance(c, SequentialClause):
            a, b = c.predecessor_task_id, c.successor_task_id
            for key, t in (("predecessor_task_id", a), ("successor_task_id", b)):
                if t >= tasks:
                    raise _fail(f"{where}.{key}", f"task {t} does not exist (0..{tasks - 1})")
            if a == b:
                raise _fail(where, f"task {a} cannot precede itself")
            succ.setdefault(a, []).append(b)
        else:
            for atom in sorted(c.atoms(), key=str):
                _atom_ids(atom, where, robots=robots, nodes=nodes, tasks=tasks)
    cycle = _find_cycle(succ)
    if cycle:
        path = " before ".join(f"task {t}" for t in cycle)
        raise _fail(
            "clauses", f"the sequential clauses form a cycle ({path}): no order satisfies it"
        )


def _find_cycle(succ: dict[int, list[int]]) -> list[int]:
    """A cycle of the precedence graph as a closed path, or []."""
    colour: dict[int, int] = {}
    for root in succ:
        if colour.get(root):
            continue
        stack = [(root, iter(succ.get(root, ())))]
        path = [root]
        colour[root] = 1
        while stack:
            node, it = stack[-1]
            nxt = next(it, None)
            if nxt is None:
                colour[node] = 2
                stack.pop()
                path.pop()
            elif colour.get(nxt) == 1:
                return [*path[path.index(nxt) :], nxt]
            elif not colour.get(nxt):
                colour[nxt] = 1
                stack.append((nxt, iter(succ.get(nxt, ()))))
                path.append(nxt)
    return []


def _check_servable(
    demands: Sequence[Sequence[int]],
    caps: Sequence[Sequence[int]],
    stock: Sequence[Sequence[int]],
    safety: Sequence[SafetyClause],
    *,
    depots: int,
) -> None:
    """Every demanded unit must have a robot that can carry its type, load it somewhere, and visit
    the task (safety clauses only; formulas are not analysed here)."""
    banned: dict[int, set[int]] = {}
    for c in safety:
        banned.setdefault(c.agent_id, set()).add(c.node_id)
    for t, row in enumerate(demands):
        for k, need in enumerate(row):
            if not need:
                continue
            ok = any(
                cap[k] > 0
                and depots + t not in banned.get(r, ())
                and any(stock[d][k] > 0 and d not in banned.get(r, ()) for d in range(depots))
                for r, cap in enumerate(caps)
            )
            if not ok:
                raise _fail(
                    f"task_demands[{t}][{k}]",
                    f"task {t} needs cargo type {k}, but no robot that carries type {k} may "
                    "visit it and load that type at some depot (check capacities, stock and "
                    "safety clauses)",
                )
