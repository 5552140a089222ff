"""The checks an instance must pass, and the normal form of its fields.

:func:`validate` is what :class:`~robosched.instance.Instance` runs when it is built. It checks
the fields in this order and raises :class:`~robosched.errors.InvalidInstanceError` naming the
first bad one (``task_demands[3][2]``, ``clauses[1].node_id``, ...):

- ``species_capacities``: at least one species and one cargo type, rows of equal width, ints
  ``>= 0``, every species able to carry something;
- ``robot_species``: at least one robot, each of an existing species;
- ``depot_positions``: at least one depot, each a point of two finite numbers;
- ``robot_start_depot`` and ``depot_stock``: one entry per robot and per depot (of two lists that
  disagree, the shorter is blamed), existing depots, one int ``>= 0`` per cargo type;
- ``task_positions`` and ``task_demands``: at least one task, points as above, one int ``>= 0``
  per cargo type, every task demanding something;
- ``task_durations`` (one finite number per task), ``seed`` (an int ``>= 0``) and ``tier`` (a
  string), each where given;
- the clauses: existing robots, nodes and tasks; no robot forbidden its start depot; no task
  before itself and no cycle of sequential clauses; formulas only over ``visit(rI, nJ)`` and
  ``done(tK)`` atoms;
- that every demanded unit can be served: some robot carries its type, may load it at a depot
  that stocks it, and may visit the task (safety clauses only; formulas are not analysed).

:func:`check_servable` also serves the generator, which draws only clause sets that pass it (and
:func:`ltlshield.clauses.precedence_cycle`, which finds the cycles here).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from itertools import chain
from typing import TYPE_CHECKING, Any

from ltlshield import ClauseError, Environment, SafetyClause, SequentialClause
from ltlshield.clauses import UnknownId, atom_ids, precedence_cycle
from robosched.errors import InvalidInstanceError

if TYPE_CHECKING:  # the instance module imports this one
    from robosched.instance import Clause, Instance

__all__ = ["check_servable", "validate"]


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


def _int_rows(rows: list[Any], where: str) -> tuple[tuple[int, ...], ...]:
    """Rows of ints ``>= 0`` (``where[i][j]`` names item ``j`` of row ``i``): a table of plain
    ints passes in one test, any other goes row by row, for the message."""
    items = list(chain.from_iterable(rows))
    if set(map(type, items)) <= {int} and min(items, default=0) >= 0:
        return tuple(map(tuple, rows))
    return tuple(_ints(row, f"{where}[{i}]") for i, row in enumerate(rows))


def _ints(row: Any, where: str, *, hi: int | None = None) -> tuple[int, ...]:
    """``row``'s items checked by :func:`_int` (``where[j]`` names item ``j``). A row of plain
    ints in range passes in one test; any other goes item by item, for the message."""
    if all(type(v) is int and v >= 0 for v in row) and (hi is None or max(row, default=0) <= hi):
        return tuple(row)
    return tuple(_int(v, f"{where}[{j}]", hi=hi) for j, v in enumerate(row))


def _rows(value: Any, where: str, *, width: int | None, length: int | None = None) -> list[Any]:
    if isinstance(value, str | bytes) or not isinstance(value, Sequence):
        raise _fail(where, f"must be a list, got {type(value).__name__}")
    if length is not None and len(value) != length:
        raise _fail(where, f"must have {length} entries, got {len(value)}")
    if width is not None and not all(type(row) is tuple and len(row) == width for row in value):
        for i, row in enumerate(value):
            if isinstance(row, str | bytes) or not isinstance(row, Sequence):
                raise _fail(f"{where}[{i}]", f"must be a list, got {type(row).__name__}")
            if len(row) != width:
                raise _fail(f"{where}[{i}]", f"must have {width} entries, got {len(row)}")
    return list(value)


def _points(value: Any, where: str, *, item: str) -> tuple[tuple[float, float], ...]:
    """At least one point of two finite numbers per ``item`` (a depot or a task)."""
    rows = _rows(value, where, width=2)
    if not rows:
        raise _fail(where, f"needs at least one {item}")
    finite = math.isfinite
    if all(
        type(p) is tuple
        and type(p[0]) is float
        and type(p[1]) is float
        and finite(p[0])
        and finite(p[1])
        for p in rows
    ):
        return tuple(rows)
    return tuple(
        (_float(p[0], f"{where}[{i}][0]"), _float(p[1], f"{where}[{i}][1]"))
        for i, p in enumerate(rows)
    )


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


def validate(
    inst: Instance, *, parse_clauses: Callable[[Any], tuple[Clause, ...]]
) -> dict[str, Any]:
    """Check every field of ``inst``; return the normalised (tuple) values by field name.

    Args:
        inst: the instance as built, its fields as given (lists, dicts, text clauses, ...).
        parse_clauses: reads the ``clauses`` field into clause objects, raising
            :class:`~robosched.errors.InvalidInstanceError` for a bad one; the instance module
            passes its own, so that this module does not import it.

    Raises:
        InvalidInstanceError: naming the first bad field, in the order the module lists.
    """
    out: dict[str, Any] = {}
    caps = _rows(inst.species_capacities, "species_capacities", width=None)
    if not caps:
        raise _fail("species_capacities", "needs at least one species")
    k = len(_rows(caps[0], "species_capacities[0]", width=None))
    if k == 0:
        raise _fail("species_capacities[0]", "needs at least one cargo type")
    caps = _rows(caps, "species_capacities", width=k)
    out["species_capacities"] = _int_rows(caps, "species_capacities")
    for s, row in enumerate(out["species_capacities"]):
        if not any(row):
            raise _fail(f"species_capacities[{s}]", "a species must carry something")
    n_species = len(caps)
    species = _rows(inst.robot_species, "robot_species", width=None)
    if not species:
        raise _fail("robot_species", "needs at least one robot")
    out["robot_species"] = _ints(species, "robot_species", hi=n_species - 1)
    n_robots = len(species)
    out["depot_positions"] = _points(inst.depot_positions, "depot_positions", item="depot")
    n_depots = len(out["depot_positions"])
    start = _one_each(
        inst.robot_start_depot,
        "robot_start_depot",
        width=None,
        counted_by="robot_species",
        count=n_robots,
        item="robot",
    )
    out["robot_start_depot"] = _ints(start, "robot_start_depot", hi=n_depots - 1)
    stock = _one_each(
        inst.depot_stock,
        "depot_stock",
        width=k,
        counted_by="depot_positions",
        count=n_depots,
        item="depot",
    )
    out["depot_stock"] = _int_rows(stock, "depot_stock")
    out["task_positions"] = _points(inst.task_positions, "task_positions", item="task")
    n_tasks = len(out["task_positions"])
    demands = _one_each(
        inst.task_demands,
        "task_demands",
        width=k,
        counted_by="task_positions",
        count=n_tasks,
        item="task",
    )
    out["task_demands"] = _int_rows(demands, "task_demands")
    for t, row in enumerate(out["task_demands"]):
        if not any(row):
            raise _fail(f"task_demands[{t}]", "a task must demand something")
    if inst.task_durations:
        durations = _rows(inst.task_durations, "task_durations", width=None, length=n_tasks)
        if all(type(v) is float for v in durations) and all(map(math.isfinite, durations)):
            out["task_durations"] = tuple(durations)
        else:
            out["task_durations"] = tuple(
                _float(v, f"task_durations[{t}]") for t, v in enumerate(durations)
            )
    else:
        out["task_durations"] = (0.0,) * n_tasks
    if inst.seed is not None:
        _int(inst.seed, "seed")
    if inst.tier is not None and not isinstance(inst.tier, str):
        raise _fail("tier", f"must be a string or null, got {inst.tier!r}")
    out["clauses"] = parse_clauses(inst.clauses)
    _check_clauses(
        out["clauses"],
        robots=n_robots,
        depots=n_depots,
        tasks=n_tasks,
        start=out["robot_start_depot"],
    )
    caps_of_robot = [out["species_capacities"][s] for s in out["robot_species"]]
    check_servable(
        out["task_demands"],
        caps_of_robot,
        out["depot_stock"],
        [c for c in out["clauses"] if isinstance(c, SafetyClause)],
        depots=n_depots,
    )
    return out


def _check_clauses(
    clauses: tuple[Clause, ...], *, robots: int, depots: int, tasks: int, start: tuple[int, ...]
) -> None:
    env = Environment(num_agents=robots, num_tasks=tasks, num_depots=depots)
    pairs: list[tuple[int, int]] = []
    for i, c in enumerate(clauses):
        where = f"clauses[{i}]"
        if isinstance(c, SafetyClause | SequentialClause) and (unknown := env.unknown_ids(c)):
            raise _fail(f"{where}.{unknown[0].field}", _missing(unknown[0]))
        if isinstance(c, SafetyClause):
            if c.node_id == start[c.agent_id]:
                raise _fail(
                    where,
                    f"robot {c.agent_id} starts at depot {c.node_id}, which this clause forbids",
                )
        elif isinstance(c, SequentialClause):
            a, b = c.predecessor_task_id, c.successor_task_id
            if a == b:
                raise _fail(where, f"task {a} cannot precede itself")
            pairs.append((a, b))
        else:
            for atom in sorted(c.atoms(), key=str):
                try:
                    atom_ids(atom)
                except ClauseError as err:
                    raise _fail(where, f"atom {err}") from None
                if unknown := env.unknown_ids(atom):
                    raise _fail(where, f"atom {atom}: {_missing(unknown[0])}")
    cycle = precedence_cycle(pairs)
    if cycle:
        path = " before ".join(f"task {t}" for t in cycle)
        raise _fail(
            "clauses", f"the sequential clauses form a cycle ({path}): no order satisfies it"
        )


def _missing(unknown: UnknownId) -> str:
    return f"{unknown.kind} {unknown.id} does not exist (0..{unknown.limit - 1})"


def check_servable(
    demands: Sequence[Sequence[int]],
    caps: Sequence[Sequence[int]],
    stock: Sequence[Sequence[int]],
    safety: Sequence[SafetyClause],
    *,
    depots: int,
) -> None:
    """Every demanded unit must have a robot that can carry its type, load it somewhere, and visit
    the task (safety clauses only; formulas are not analysed here).

    Raises:
        InvalidInstanceError: naming ``task_demands[t][k]``, the first unit no robot can serve.
    """
    banned: dict[int, set[int]] = {}
    for c in safety:
        banned.setdefault(c.agent_id, set()).add(c.node_id)
    # the types each robot can load at some depot it may visit; robots without a ban serve
    # every task alike, so their types are pooled
    stocked = [{d for d in range(depots) if stock[d][k] > 0} for k in range(len(stock[0]))]
    free: set[int] = set()
    limited: list[tuple[set[int], set[int]]] = []  # (types, banned nodes) of banned robots
    for r, cap in enumerate(caps):
        ban = banned.get(r)
        if ban is None:
            free.update(k for k, c in enumerate(cap) if c > 0 and stocked[k])
        else:
            limited.append(({k for k, c in enumerate(cap) if c > 0 and stocked[k] - ban}, ban))
    for t, row in enumerate(demands):
        for k, need in enumerate(row):
            if not need or k in free:
                continue
            node = depots + t
            ok = any(k in types and node not in ban for types, ban in limited)
            if not ok:
                raise _fail(
                    f"task_demands[{t}][{k}]",
                    f"task {t} needs cargo type {k}, but no robot that carries type {k} may "
                    "visit it and load that type at some depot (check capacities, stock and "
                    "safety clauses)",
                )
