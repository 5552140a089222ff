"""The paper's instance generator, draw for draw, and its tiers and clause sets.

``generate_instance(seed)`` consumes one ``numpy.random.default_rng(seed)`` in exactly the order of
the reference implementation, so it rebuilds the instances of the paper's benchmark file from
their seeds (``load_benchmark``). Clause sets are drawn from ``default_rng(seed + 1000)``;
unlike the reference, duplicates, cycles and clauses that leave some demand unservable are
rejected and drawn again.

>>> inst = generate_instance(tier_seeds()[0], tier=1, ltl=True)
>>> inst.num_agents, inst.num_tasks, inst.num_depots, len(inst.clauses)
(9, 15, 3, 4)
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ltlshield import SafetyClause, SequentialClause
from ltlshield.clauses import precedence_cycle
from robosched.errors import InvalidInstanceError
from robosched.instance import Instance
from robosched.validate import check_servable

__all__ = [
    "NUM_TYPES",
    "TIERS",
    "TRAINING_RANGES",
    "Ranges",
    "clause_counts",
    "generate_instance",
    "load_benchmark",
    "tier_clauses",
    "tier_ranges",
    "tier_seeds",
]

#: Cargo types of the paper.
NUM_TYPES = 5


@dataclass(frozen=True, slots=True)
class Ranges:
    """Inclusive ranges of the generator, and the clause counts of a tier."""

    tasks: tuple[int, int]
    species: tuple[int, int]
    depots: tuple[int, int]
    robots_per_species: tuple[int, int]
    safety: int = 0
    sequential: int = 0


#: Paper Table I.
TRAINING_RANGES = Ranges(tasks=(15, 100), species=(3, 6), depots=(3, 6), robots_per_species=(3, 6))

#: Paper Tables III-V: tiers 1-4 and the stress test (tier-4 sizes, 30 + 30 clauses).
TIERS: dict[str, Ranges] = {
    "1": Ranges((15, 15), (3, 3), (3, 3), (3, 3), safety=2, sequential=2),
    "2": Ranges((40, 40), (4, 4), (4, 4), (4, 4), safety=3, sequential=3),
    "3": Ranges((65, 65), (5, 5), (5, 5), (5, 5), safety=4, sequential=4),
    "4": Ranges((100, 100), (6, 6), (6, 6), (6, 6), safety=5, sequential=5),
    "stress": Ranges((100, 100), (6, 6), (6, 6), (6, 6), safety=30, sequential=30),
}


def clause_counts(ranges: Ranges, tasks: int) -> tuple[int, int]:
    """The safety and sequential clause counts of an instance with ``tasks`` tasks drawn with
    ``ranges``: a tier's own counts, or over the training ranges the tiers' counts as a function
    of the task count, ``1 + round(tasks / 25)`` each (15 tasks: 2, 40: 3, 65: 4, 100: 5, as
    tiers 1-4 have).

    >>> clause_counts(TRAINING_RANGES, 40), clause_counts(TIERS["4"], 100)
    ((3, 3), (5, 5))
    """
    if ranges.safety or ranges.sequential:
        return ranges.safety, ranges.sequential
    n = 1 + round(tasks / 25)
    return n, n


def tier_seeds(count: int = 30) -> tuple[int, ...]:
    """The paper's evaluation seeds: ``default_rng(1000)``, then ``count`` draws in [0, 2^31 - 1).

    >>> tier_seeds(2)[0]
    437485271
    """
    rng = np.random.default_rng(1000)
    return tuple(int(rng.integers(0, 2**31 - 1)) for _ in range(count))


def tier_ranges(tier: int | str | None) -> Ranges:
    """The generator's ranges for a tier (1-4, ``"stress"``) or the training ranges (None)."""
    key = tier_key(tier)
    return TRAINING_RANGES if key is None else TIERS[key]


def tier_key(tier: int | str | None) -> str | None:
    if tier is None:
        return None
    key = str(tier)
    if key not in TIERS:
        raise ValueError(f"tier must be 1, 2, 3, 4, 'stress' or None, got {tier!r}")
    return key


def generate_instance(seed: int, tier: int | str | None = None, *, ltl: bool = False) -> Instance:
    """The instance of ``seed``: training ranges (``tier=None``) or a tier's sizes.

    Args:
        seed: the instance seed (also seeds the simulator's decision order).
        tier: 1-4, ``"stress"`` or None for the paper's training ranges.
        ltl: attach a clause set, of the tier's counts or, over the training ranges, of
            :func:`clause_counts` (always attached for ``"stress"``).
    """
    if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
        raise ValueError(f"seed must be a non-negative int, got {seed!r}")
    seed = int(seed)
    key = tier_key(tier)
    ranges = TRAINING_RANGES if key is None else TIERS[key]
    rng = np.random.default_rng(seed)
    while True:
        n_tasks = int(rng.integers(ranges.tasks[0], ranges.tasks[1] + 1))
        n_species = int(rng.integers(ranges.species[0], ranges.species[1] + 1))
        n_depots = int(rng.integers(ranges.depots[0], ranges.depots[1] + 1))
        lo, hi = ranges.robots_per_species
        per_species = [int(rng.integers(lo, hi + 1)) for _ in range(n_species)]
        cap = rng.integers(0, 6, (n_species, NUM_TYPES))
        while (cap.sum(axis=1) == 0).any():
            cap = rng.integers(0, 6, (n_species, NUM_TYPES))
        for k in range(NUM_TYPES):
            if not cap[:, k].any():
                i = rng.integers(0, n_species)
                cap[i, k] = rng.integers(1, 6)
        demand = rng.integers(0, 3, (n_tasks, NUM_TYPES))
        while (demand.sum(axis=1) == 0).any():
            # the reference redraws from {0, 1}, not {0, 1, 2}: kept to reproduce its instances
            demand = rng.integers(0, 2, (n_tasks, NUM_TYPES))
        demanded = demand.sum(axis=0) > 0
        if np.all(cap.sum(axis=0)[demanded] > 0):
            break
    depot_xy = rng.random((n_depots, 2))
    totals = demand.sum(axis=0)
    stock = np.zeros((n_depots, NUM_TYPES), dtype=np.int64)
    for d in range(n_depots):
        for k in range(NUM_TYPES):
            stock[d, k] = int(totals[k] * 100 / n_depots) + rng.integers(5, 10)
    task_xy = rng.random((n_tasks, 2))
    durations = rng.random((n_tasks, 1)) * 5
    species = [s for s in range(n_species) for _ in range(per_species[s])]
    start = [int(rng.integers(0, n_depots)) for _ in species]
    inst = Instance(
        # (tolist: the numbers as Python ints and floats)
        species_capacities=tuple(map(tuple, cap.tolist())),
        robot_species=tuple(species),
        robot_start_depot=tuple(start),
        depot_positions=tuple(map(tuple, depot_xy.tolist())),
        depot_stock=tuple(map(tuple, stock.tolist())),
        task_positions=tuple(map(tuple, task_xy.tolist())),
        task_demands=tuple(map(tuple, demand.tolist())),
        task_durations=tuple(durations[:, 0].tolist()),
        seed=seed,
        tier=key,
    )
    if key == "stress" or ltl:
        safety, sequential = clause_counts(ranges, n_tasks)
        inst = inst.with_clauses(tier_clauses(inst, safety=safety, sequential=sequential))
    return inst


def tier_clauses(
    inst: Instance, *, safety: int, sequential: int, seed: int | None = None
) -> tuple[SafetyClause | SequentialClause, ...]:
    """Draw a clause set for ``inst`` as the reference does, rejecting bad clauses.

    Safety clauses come first, each ``(rng.integers(0, R), D + rng.integers(0, T))``; then
    sequential pairs ``rng.choice(T, 2, replace=False)``, oriented by ``rng.random() < 0.5``. A
    duplicate, an unordered pair already used, a clause closing a precedence cycle and a safety
    clause that leaves some demand unservable are dropped and drawn again, at most ten times the
    requested count of draws per family (the result can then be short; check its length).

    Args:
        seed: defaults to ``inst.seed + 1000``, the reference's choice.
    """
    if seed is None:
        if inst.seed is None:
            raise ValueError("the instance has no seed; pass seed= to draw its clauses")
        seed = inst.seed + 1000
    rng = np.random.default_rng(seed)
    R, D, T = inst.num_agents, inst.num_depots, inst.num_tasks
    caps = inst.robot_capacities
    chosen: list[SafetyClause] = []
    tries = 0
    while len(chosen) < safety and tries < 10 * safety:
        tries += 1
        c = SafetyClause(int(rng.integers(0, R)), D + int(rng.integers(0, T)))
        if c in chosen:
            continue
        try:
            check_servable(inst.task_demands, caps, inst.depot_stock, [*chosen, c], depots=D)
        except InvalidInstanceError:
            continue
        chosen.append(c)
    order: list[SequentialClause] = []
    used: set[frozenset[int]] = set()
    pairs: list[tuple[int, int]] = []
    tries = 0
    while len(order) < sequential and tries < 10 * sequential:
        tries += 1
        ids = rng.choice(T, 2, replace=False)
        pair = frozenset(int(i) for i in ids)
        if pair in used:
            continue
        a, b = (int(ids[0]), int(ids[1])) if rng.random() < 0.5 else (int(ids[1]), int(ids[0]))
        pairs.append((a, b))
        if precedence_cycle(pairs):
            pairs.pop()
            continue
        used.add(pair)
        order.append(SequentialClause(a, b))
    return (*chosen, *order)


def load_benchmark(path: str | Path) -> list[Instance]:
    """The instances of a benchmark file in the paper's format (seeds + ``ltl_clauses``).

    Each entry is rebuilt from its seed over the training ranges; its ``env_info`` is checked
    against the rebuilt instance and its clauses (``[0, robot, node]`` safety, ``[1, a, b]``
    sequential) are attached as given.
    """
    p = Path(path)
    try:
        data = json.loads(p.read_text(encoding="utf-8"))
    except (OSError, json.JSONDecodeError) as err:
        raise InvalidInstanceError(str(p), f"cannot read benchmark file: {err}") from err
    entries = data.get("benchmarks") if isinstance(data, dict) else None
    if not isinstance(entries, list):
        raise InvalidInstanceError(
            f"{p}: benchmarks", "must be a list of {seed, env_info, ltl_clauses}"
        )
    out = []
    for i, entry in enumerate(entries):
        where = f"{p}: benchmarks[{i}]"
        if not isinstance(entry, dict) or "seed" not in entry:
            raise InvalidInstanceError(where, "needs a 'seed'")
        inst = generate_instance(entry["seed"])
        info = entry.get("env_info") or {}
        mine = inst.to_dict()
        for key, value in info.items():
            if key in mine and mine[key] != value:
                raise InvalidInstanceError(
                    f"{where}.env_info.{key}",
                    f"the generator gives {mine[key]!r}, the file says {value!r}",
                )
        clauses = [
            _benchmark_clause(c, f"{where}.ltl_clauses[{j}]")
            for j, c in enumerate(entry.get("ltl_clauses") or [])
        ]
        try:
            out.append(inst.with_clauses(clauses))
        except InvalidInstanceError as err:
            raise InvalidInstanceError(f"{where}: {err.field}", err.reason) from err
    return out


def _benchmark_clause(row: Any, where: str) -> SafetyClause | SequentialClause:
    if not isinstance(row, Sequence) or len(row) != 3 or row[0] not in (0, 1):
        raise InvalidInstanceError(where, f"must be [0, robot, node] or [1, a, b], got {row!r}")
    kind, a, b = row
    return SafetyClause(a, b) if kind == 0 else SequentialClause(a, b)
