"""Problem instances: immutable values that hold everything a run needs; they round-trip via JSON.

Node ids follow the paper: depot ``d`` is node ``d``, task ``t`` is node ``D + t``. Clauses are
ltlshield's :data:`~ltlshield.Clause`: clause objects (:class:`~ltlshield.SafetyClause`,
:class:`~ltlshield.SequentialClause`) or any LTL formula over ``visit(rI, nJ)`` and ``done(tK)``
atoms.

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
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from ltlshield import Clause, Formula, LTLShieldError, SafetyClause, SequentialClause
from ltlshield.clauses import clause_from_dict
from ltlshield.parse import as_formula
from ltlshield.printer import to_string
from robosched.errors import InvalidInstanceError
from robosched.validate import validate

__all__ = [
    "OPTIONAL_FIELDS",
    "REQUIRED_FIELDS",
    "Clause",
    "Instance",
    "clause_to_dict",
    "load_instance",
    "parse_clause",
    "resolve_seed",
]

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
                raise InvalidInstanceError(
                    name, f"must have {n} entries ({key} is {n}), got {length}"
                )


def parse_clause(obj: Any, where: str = "clause") -> Clause:
    """A clause from its JSON form: a paper clause object, ``{"type": "ltl", "formula": ...}``,
    or a formula's text."""
    try:
        if isinstance(obj, str):
            return as_formula(obj)
        if isinstance(obj, Mapping) and obj.get("type") == "ltl":
            if set(obj) != {"type", "formula"} or not isinstance(obj["formula"], str):
                raise InvalidInstanceError(
                    where, 'an \'ltl\' clause is {"type": "ltl", "formula": TEXT}'
                )
            return as_formula(obj["formula"])
        if isinstance(obj, SafetyClause | SequentialClause | Formula):
            return obj
        return clause_from_dict(obj)
    except LTLShieldError as err:
        raise InvalidInstanceError(where, str(err)) from err


def _parse_clauses(value: Any) -> tuple[Clause, ...]:
    """The ``clauses`` field, a list of clauses in any form :func:`parse_clause` reads."""
    if isinstance(value, str | bytes) or not isinstance(value, Sequence):
        raise InvalidInstanceError("clauses", f"must be a list, got {type(value).__name__}")
    return tuple(parse_clause(c, f"clauses[{i}]") for i, c in enumerate(value))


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
        norm = validate(self, parse_clauses=_parse_clauses)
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
        dx = xy[:, None, 0] - xy[None, :, 0]
        dy = xy[:, None, 1] - xy[None, :, 1]
        # dx * dx + dy * dy: the sum of squares in the order a sum over the pair adds it
        out: np.ndarray = np.sqrt(dx * dx + dy * dy)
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
            raise InvalidInstanceError(
                "<instance>", f"must be a JSON object, got {type(data).__name__}"
            )
        for key in REQUIRED_FIELDS:
            if key not in data:
                raise InvalidInstanceError(key, "is missing")
        unknown = set(data) - set(REQUIRED_FIELDS) - set(OPTIONAL_FIELDS)
        if unknown:
            raise InvalidInstanceError(
                sorted(unknown)[0], f"unknown field (known: {', '.join(REQUIRED_FIELDS)}, ...)"
            )
        _check_counted_lists(data)
        clauses = _parse_clauses(data.get("clauses") or [])
        kwargs: dict[str, Any] = {k: data[k] for k in REQUIRED_FIELDS}
        kwargs["task_durations"] = data.get("task_durations") or ()
        kwargs["clauses"] = clauses
        kwargs["seed"] = data.get("seed")
        kwargs["tier"] = data.get("tier")
        inst = cls(**kwargs)
        for key in _COUNTED:
            if key in data and data[key] != getattr(inst, key):
                raise InvalidInstanceError(
                    key, f"says {data[key]!r}, but the instance has {getattr(inst, key)}"
                )
        return inst

    def to_json(self, *, indent: int | None = None) -> str:
        return json.dumps(self.to_dict(), indent=indent)

    @classmethod
    def from_json(cls, text: str) -> Instance:
        try:
            data = json.loads(text)
        except json.JSONDecodeError as err:
            raise InvalidInstanceError("<json>", f"not valid JSON: {err}") from err
        return cls.from_dict(data)


def load_instance(path: str | Path) -> Instance:
    """Read an instance file written by ``robosched gen`` (or :meth:`Instance.to_json`)."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except OSError as err:
        raise InvalidInstanceError(str(p), f"cannot read: {err.strerror or err}") from err
    try:
        return Instance.from_json(text)
    except InvalidInstanceError as err:
        raise InvalidInstanceError(f"{p}: {err.field}", err.reason) from err


def resolve_seed(seed: int | None, instance: Instance) -> int:
    """The seed of a run on ``instance``: ``seed``, else the instance's own seed, else 0 (the
    simulator's order of simultaneous decisions and the searching methods' generators)."""
    return int(seed if seed is not None else (instance.seed or 0))
