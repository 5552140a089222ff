"""The work bounds of :mod:`robosched.bounds`: ``work_pure`` (no solver), ``work_lp`` (the
fractional work model, GLOP) and ``mip`` (the integer model, SCIP), all built by
:func:`solve_mp`.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from robosched.bounds.data import Data, costs, groups

__all__: list[str] = []


# The LP's optimum is a floating-point number within the solver's tolerances; it is lowered by
# this much (relative) so that round-off never makes it exceed the true optimum.
_LP_SLACK = 1e-6
# SCIP solves the root of the per-robot MIP of a tier-1 instance (about 400 triples) in about a
# second, and of a tier-2 instance (about 1700) not within 5 s: larger models are skipped.
_MIP_MAX_TRIPLES = 1000


def work_pure_bound(d: Data) -> float:
    """Per-unit costs summed over every subset of types, shared out over the robots that can
    carry one of them: ``M * |R'| >= work(K') - sum_{r in R'} (unload_time + max back_r)``."""
    if not d.triples:
        return 0.0
    c = costs(d)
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


def work_lp_bound(d: Data) -> float | None:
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
    return solve_mp(d, solver, integer=False, groups=groups(d))[0]


def solve_mp(
    d: Data,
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
    :func:`costs`) is one robot with ``n`` times the time: any per-robot solution summed over
    the group satisfies the group's constraints. ``variables``, if given, receives the costs
    (``costs``) and the variables by name (``f``, ``g``, ``h``, ``e``, ``b``: lists per triple;
    ``L``: the loads), so that a caller can read the solution.
    """
    c = costs(d, groups)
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


def mip_bound(d: Data, *, time_limit: float) -> tuple[float, bool] | None:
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
    value, optimal = solve_mp(d, solver, integer=True)
    return None if value is None else (value, optimal)
