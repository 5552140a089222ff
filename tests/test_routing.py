"""The OR-Tools routing baseline: a valid schedule within budget, clauses kept, no worse than
its Greedy warm start, and the model's allowed vehicles."""

from __future__ import annotations

import pytest

pytest.importorskip("ortools")

from ltlshield import SafetyClause
from robosched.generate import generate_instance, tier_seeds
from robosched.methods.greedy import greedy
from robosched.methods.routing import ORTOOLS, plan_routes
from robosched.methods.vrp import CHUNK, COPY, RoutingConfig, build_model
from robosched.run import run_episode
from robosched.sim import Params

SEED = tier_seeds(1)[0]


@pytest.mark.parametrize("ltl", [False, True])
def test_solves_tier1_and_ends_by_the_budget(ltl: bool) -> None:
    """A success that satisfies every clause, not worse than Greedy, and ended by the budget (a
    solve that ignored it would run the paper's 30 s; the overrun itself is measured by
    benchmarks/budget_overrun.py)."""
    inst = generate_instance(SEED, "1", ltl=ltl)
    res = ORTOOLS.solve(inst, params=Params(), seed=None, budget=3.0)
    g = run_episode(inst, greedy)
    assert res.success and res.ltl_satisfied == res.ltl_clauses == len(inst.clauses)
    assert res.solve_time < 6.0
    assert res.makespan <= g.makespan + 1e-9  # keep_best: never worse than the warm start


def test_solver_improves_on_its_warm_start() -> None:
    """The warm start is read into the model, and the search does not make the model worse."""
    inst = generate_instance(SEED, "1", ltl=True)
    out = plan_routes(inst, budget=2.0)
    assert out.warm_started
    assert out.solver_makespan <= out.warm_makespan + 1e-9
    assert out.plan.stops > 0


def test_safety_clauses_are_allowed_vehicles() -> None:
    """A robot a safety clause keeps off a task (or depot) is not allowed on its chunks (copies),
    nor is a robot without the capacity for a chunk."""
    base = generate_instance(SEED, "1")
    D = base.num_depots
    clauses = (SafetyClause(0, D + 3), SafetyClause(4, D + 3), SafetyClause(2, 1))
    inst = base.with_clauses(clauses)
    model = build_model(inst, config=RoutingConfig(), copies_per_depot=[2] * D)
    caps = inst.robot_capacities
    for node, kind in enumerate(model.kind):
        for r in range(inst.num_agents):
            if kind == CHUNK:
                banned = (r, D + model.task[node]) in {(0, D + 3), (4, D + 3)}
                able = caps[r][model.cargo[node]] >= model.size[node]
                assert model.vehicle_allowed(node, r) == (able and not banned)
            elif kind == COPY:
                assert model.vehicle_allowed(node, r) == ((r, model.depot[node]) != (2, 1))


def test_config_is_validated() -> None:
    """Unknown metaheuristics and bad numbers are rejected, naming the option."""
    with pytest.raises(ValueError, match="metaheuristic"):
        RoutingConfig(metaheuristic="magic")
    with pytest.raises(ValueError, match="time_scale"):
        RoutingConfig(time_scale=0)
    with pytest.raises(TypeError):
        RoutingConfig(1000)  # type: ignore[misc]
