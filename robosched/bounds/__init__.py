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

The parts are computed in :mod:`~robosched.bounds.data` (the quantities every bound is built
from), :mod:`~robosched.bounds.earliest` and :mod:`~robosched.bounds.work` (the work bounds, LP and
MIP); :mod:`~robosched.bounds.breakdown` holds :func:`work_breakdown` and :func:`schedule_work`.

>>> from robosched.generate import generate_instance, tier_seeds
>>> b = lower_bound(generate_instance(tier_seeds()[0], tier=1), time_limit=1.0)
>>> sorted(b.parts), b.value == max(b.parts.values()), b.value <= 26.67
(['earliest', 'mip', 'work_lp'], True, True)
"""

from __future__ import annotations

import math
import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

from robosched.bounds.breakdown import WorkBreakdown, schedule_work, work_breakdown
from robosched.bounds.data import Data
from robosched.bounds.earliest import earliest_bound
from robosched.bounds.work import mip_bound, work_lp_bound, work_pure_bound
from robosched.instance import Instance
from robosched.sim import Params

__all__ = ["Bound", "WorkBreakdown", "lower_bound", "schedule_work", "work_breakdown"]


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
    data = Data(instance, params)
    parts = {"earliest": earliest_bound(data)}
    lp = work_lp_bound(data)
    parts["work_lp" if lp is not None else "work_pure"] = (
        lp if lp is not None else work_pure_bound(data)
    )
    optimal = False
    if mip:
        res = mip_bound(data, time_limit=float(time_limit))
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
