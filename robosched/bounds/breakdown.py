"""Where a makespan bound is slack: the fleet's work by kind in the work LP's optimum
(:func:`work_breakdown`) and in a recorded schedule (:func:`schedule_work`).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

import numpy as np

from robosched.bounds.data import Data, groups
from robosched.bounds.work import solve_mp
from robosched.instance import Instance
from robosched.sim import Params, Segment
from robosched.sim.masks import LOAD, MOVE, UNLOAD

__all__ = ["WorkBreakdown", "schedule_work", "work_breakdown"]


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
    d = Data(instance, params)
    if not d.triples:
        return WorkBreakdown(0.0, 0.0, 0.0, 0.0)
    solver = pywraplp.Solver.CreateSolver("GLOP")
    if solver is None:
        return None
    v: dict[str, Any] = {}
    if solve_mp(d, solver, integer=False, groups=groups(d), variables=v)[0] is None:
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
