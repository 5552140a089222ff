"""The GA and AVNR search baselines: results, budgets, determinism and their search invariants."""

from __future__ import annotations

from collections import Counter

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ltlshield import SafetyClause
from robosched.generate import generate_instance, tier_seeds
from robosched.methods import avnr, ga
from robosched.methods.avnr import AVNR, NEIGHBOURHOODS, AVNRConfig, analytic_makespan, search
from robosched.methods.budget import Deadline
from robosched.methods.ga import GA, GAConfig, evolve
from robosched.methods.plan import replay_plan
from robosched.sim import Params

SEED = tier_seeds()[0]


def _forbidden(inst):
    return {(c.agent_id, c.node_id) for c in inst.clauses if isinstance(c, SafetyClause)}


class _SimulatedClock:
    """A clock that moves only as the search works: ``tick`` seconds per reading, ``replay``
    more per replay of a plan in the simulator (the searchers' one costly step)."""

    def __init__(self, *, tick: float, replay: float) -> None:
        self.now, self.tick, self.replay = 0.0, tick, replay

    def __call__(self) -> float:
        self.now += self.tick
        return self.now


@pytest.fixture
def simulated_clock(monkeypatch):
    """Deadlines read a simulated clock, and every replay by GA or AVNR advances it."""
    clock = _SimulatedClock(tick=1e-3, replay=0.02)
    monkeypatch.setattr(Deadline, "clock", staticmethod(clock))

    def timed_replay(*args, **kwargs):
        clock.now += clock.replay
        return replay_plan(*args, **kwargs)

    monkeypatch.setattr(ga, "replay_plan", timed_replay)
    monkeypatch.setattr(avnr, "replay_plan", timed_replay)
    return clock


@pytest.mark.parametrize("module", [ga, avnr], ids=["ga", "avnr"])
@pytest.mark.parametrize("ltl", [False, True], ids=["plain", "ltl"])
def test_solve_keeps_to_the_budget_when_replays_cost_the_same(module, ltl, simulated_clock):
    """The stopping rule, on a clock that moves only with the search's own work: the whole solve
    (final replay included) never passes a 1 s budget and leaves no more of it unused than the
    room kept for two replays. (Wall-clock overruns on real machines are measured by
    benchmarks/budget_overrun.py, not here: a loaded machine would make such a test flaky.)"""
    inst = generate_instance(SEED, "1", ltl=ltl)
    res = module.solve(inst, params=Params(), seed=None, budget=1.0)
    assert res.success and res.violations == 0
    assert 1.0 - 3 * simulated_clock.replay < res.solve_time <= 1.0


@pytest.mark.parametrize("module", [ga, avnr], ids=["ga", "avnr"])
def test_solve_on_the_real_clock_stops_near_the_budget(module):
    """On the wall clock, solve uses its budget and ends in the same second. (A method that
    ignored the budget would run the paper's 30 s.)"""
    inst = generate_instance(SEED, "1", ltl=True)
    res = module.solve(inst, params=Params(), seed=None, budget=1.0)
    assert res.success and res.violations == 0
    assert 0.5 < res.solve_time < 2.0


@pytest.mark.parametrize("module", [ga, avnr], ids=["ga", "avnr"])
def test_solve_records_the_schedule(module):
    """record=True keeps the replayed schedule."""
    inst = generate_instance(SEED, "1")
    res = module.solve(inst, params=Params(), seed=1, budget=0.3, record=True)
    assert res.success and res.segments


def test_methods_are_offline():
    """Both are offline methods under their registry names."""
    assert (GA.name, GA.online, AVNR.name, AVNR.online) == ("ga", False, "avnr", False)


@pytest.mark.parametrize("ltl", [False, True], ids=["plain", "ltl"])
def test_ga_is_deterministic_given_seed(ltl):
    """With a generation cap (not the clock) stopping it, the GA gives the same result twice."""
    inst = generate_instance(SEED, "1", ltl=ltl)
    cfg = GAConfig(population=8, max_generations=2)
    a = ga.solve(inst, params=Params(), seed=5, budget=60.0, config=cfg)
    b = ga.solve(inst, params=Params(), seed=5, budget=60.0, config=cfg)
    assert a.makespan == b.makespan and a.travel_distance == b.travel_distance
    ea = evolve(inst, seed=5, budget=60.0, config=cfg)
    eb = evolve(inst, seed=5, budget=60.0, config=cfg)
    assert ea.best == eb.best and ea.history == eb.history and ea.evaluations == eb.evaluations


@pytest.mark.parametrize("ltl", [False, True], ids=["plain", "ltl"])
def test_avnr_is_deterministic_given_seed(ltl):
    """With an iteration cap stopping it, AVNR gives the same routes and episode twice."""
    inst = generate_instance(SEED, "1", ltl=ltl)
    cfg = AVNRConfig(max_iterations=300)
    a = search(inst, seed=7, budget=60.0, config=cfg)
    b = search(inst, seed=7, budget=60.0, config=cfg)
    assert a.routes == b.routes and a.stats.uses == b.stats.uses
    ra = avnr.solve(inst, params=Params(), seed=7, budget=60.0, config=cfg)
    rb = avnr.solve(inst, params=Params(), seed=7, budget=60.0, config=cfg)
    assert ra.makespan == rb.makespan and ra.travel_distance == rb.travel_distance


@pytest.mark.parametrize("ltl", [False, True], ids=["plain", "ltl"])
def test_ga_elitism_never_loses_the_best(ltl):
    """The best fitness never gets worse from one generation to the next (10% elitism)."""
    inst = generate_instance(tier_seeds()[1], "1", ltl=ltl)
    out = evolve(inst, seed=2, budget=60.0, config=GAConfig(population=10, max_generations=6))
    assert out.generations == 6 and len(out.history) == 7
    assert all(b <= a for a, b in zip(out.history, out.history[1:], strict=False))
    assert out.fitness == out.history[-1]


@pytest.mark.parametrize("ltl", [False, True], ids=["plain", "ltl"])
def test_avnr_uses_every_neighbourhood(ltl):
    """Every neighbourhood is drawn and the roulette weights are re-weighted away from 1."""
    inst = generate_instance(SEED, "1", ltl=ltl)
    res = search(inst, seed=3, budget=60.0, config=AVNRConfig(max_iterations=600, segment=100))
    assert set(res.stats.uses) == set(NEIGHBOURHOODS)
    assert all(res.stats.uses[n] > 0 for n in NEIGHBOURHOODS)
    assert sum(res.stats.successes.values()) > 0
    assert any(w != 1.0 for w in res.stats.weights.values())
    assert res.stats.best_objective <= res.stats.initial_objective


@pytest.mark.parametrize("seed", tier_seeds()[:3])
@pytest.mark.parametrize("ltl", [False, True], ids=["plain", "ltl"])
def test_avnr_analytic_makespan_is_sane(seed, ltl):
    """On tier 1 the analytic makespan of AVNR's plan is within a factor 2 of the simulated one."""
    inst = generate_instance(seed, "1", ltl=ltl)
    res = search(inst, seed=0, budget=60.0, config=AVNRConfig(max_iterations=300))
    sim = replay_plan(inst, res.plan)
    assert sim.success
    assert res.makespan == pytest.approx(analytic_makespan(inst, res.routes))
    assert 0.5 <= res.makespan / sim.makespan <= 2.0


@settings(max_examples=15, deadline=None)
@given(st.integers(0, 2**31 - 2))
def test_avnr_requests_cover_demand_and_respect_safety(seed):
    """AVNR's requests add up to every demand exactly, fit the robot's capacity, and never send a
    robot to a node a safety clause forbids it."""
    inst = generate_instance(seed, "1", ltl=True)
    res = search(inst, seed=seed, budget=60.0, config=AVNRConfig(max_iterations=50))
    got: Counter[tuple[int, int]] = Counter()
    banned = _forbidden(inst)
    D = inst.num_depots
    for r, route in enumerate(res.routes):
        for q in route:
            got[q.task, q.cargo] += q.amount
            assert 0 < q.amount <= inst.robot_capacities[r][q.cargo]
            assert (r, D + q.task) not in banned
    want = {
        (t, k): d for t, row in enumerate(inst.task_demands) for k, d in enumerate(row) if d > 0
    }
    assert dict(got) == want


@settings(max_examples=15, deadline=None)
@given(st.integers(0, 2**31 - 2))
def test_ga_chromosomes_cover_demand_and_respect_safety(seed):
    """Every GA chromosome lists each task for robots that may visit it and can carry a type it
    needs, with enough capacity per needed type."""
    inst = generate_instance(seed, "1", ltl=True)
    out = evolve(inst, seed=seed, budget=60.0, config=GAConfig(population=4, max_generations=1))
    banned = _forbidden(inst)
    D, caps = inst.num_depots, inst.robot_capacities
    for r, route in enumerate(out.best.routes):
        for t in route:
            assert (r, D + t) not in banned
            assert any(caps[r][k] and d for k, d in enumerate(inst.task_demands[t]))
    for t, row in enumerate(inst.task_demands):
        for k, d in enumerate(row):
            carried = sum(caps[r][k] * route.count(t) for r, route in enumerate(out.best.routes))
            assert carried >= d


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (lambda: GAConfig(population=1), "GAConfig.population must be None or an int >= 2, got 1"),
        (lambda: GAConfig(crossover_rate=1.5), "GAConfig.crossover_rate must be a number in"),
        (lambda: GAConfig(tournament=0), "GAConfig.tournament must be a positive int, got 0"),
        (lambda: AVNRConfig(shake_after=0), "AVNRConfig.shake_after must be a positive int"),
        (lambda: AVNRConfig(reaction=0.0), "AVNRConfig.reaction must be in (0, 1], got 0.0"),
        (lambda: AVNRConfig(max_iterations=-1), "AVNRConfig.max_iterations must be None or"),
    ],
)
def test_configs_reject_bad_options(make, message):
    """Options are validated with a message naming the field."""
    with pytest.raises(ValueError) as err:
        make()
    assert str(err.value).startswith(message)


@pytest.mark.parametrize("module", [ga, avnr], ids=["ga", "avnr"])
def test_solve_rejects_a_bad_budget(module):
    """A non-positive budget is refused before any work."""
    inst = generate_instance(SEED, "1")
    with pytest.raises(ValueError, match="budget must be a positive number"):
        module.solve(inst, params=Params(), seed=0, budget=0.0)
