"""The simulator: invariants under random masked policies, shielding, sleep-wake, determinism."""

from __future__ import annotations

import dataclasses
import math

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ltlshield import SafetyClause, SequentialClause
from robosched import (
    LOAD,
    MOVE,
    UNLOAD,
    Action,
    EpisodeResult,
    Instance,
    Params,
    Simulator,
    generate_instance,
    greedy,
    run_episode,
    tier_seeds,
)
from robosched.errors import InvalidActionError, SimulationError
from robosched.methods import RandomPolicy
from robosched.sim import INACTIVE, SLEEPING
from tests.strategies import small_instances as instances


def _cargo_totals(sim: Simulator) -> list[int]:
    """Per type: stock + carried + delivered."""
    inst = sim.instance
    stock = sim.stock().sum(axis=0)
    delivered = [sum(row[j] for row in inst.task_demands) for j in range(inst.num_types)]
    rem = sim.remaining_need().sum(axis=0)
    out = []
    for j in range(inst.num_types):
        carried = sum(a for r in range(sim.num_robots) for (t, a) in [sim.cargo(r)] if t == j)
        out.append(int(stock[j]) + carried + int(delivered[j] - rem[j]))
    return out


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(inst=instances(), policy_seed=st.integers(0, 2**32 - 1), order_seed=st.integers(0, 99))
def test_random_masked_policies_keep_every_invariant(inst, policy_seed, order_seed):
    """Under the shield no clause is ever broken by an event; cargo is conserved; stock never goes
    negative; time never goes back; every chosen action is in the mask; the episode ends."""
    sim = Simulator(inst, params=Params(t_max=150.0), seed=order_seed)
    policy = RandomPolicy(seed=policy_seed)
    robot = sim.reset()
    start = _cargo_totals(sim)
    last = sim.time
    steps = 0
    while robot is not None:
        mask = sim.mask
        assert mask, "a deciding robot always has an action"
        action = policy(sim, robot, mask)
        assert action in mask
        robot = sim.step(action)
        steps += 1
        assert sim.time >= last - 1e-12
        last = sim.time
        assert (sim.stock() >= 0).all()
        assert _cargo_totals(sim) == start
        assert steps < 20_000
    res = sim.result()
    shield = sim.shield()
    assert shield.violations == ()  # the enforced forms are never broken
    # the user-level clauses can only be left unmet at the end (a predecessor never done, an F
    # goal), never broken: so a completed episode satisfies every clause but those F goals
    if res.reason == "completed":
        assert res.ltl_satisfied == res.ltl_clauses
        assert res.success
    assert res.reason in ("completed", "clauses unmet", "time limit", "deadlock")
    assert len(res.unmet_clauses) == res.violations
    assert 0 <= res.tasks_done <= res.num_tasks


@settings(max_examples=60, deadline=None)
@given(inst=instances(formulas=False))
def test_greedy_completes_small_instances_with_paper_clauses(inst):
    """With safety and sequential clauses only (servable, acyclic) and ample stock at every
    depot, as the paper's generator makes it, Greedy always completes every task and satisfies
    every clause: sleep-wake never deadlocks."""
    ample = tuple((50,) * inst.num_types for _ in range(inst.num_depots))
    res = run_episode(dataclasses.replace(inst, depot_stock=ample), greedy)
    assert res.success, res


@pytest.mark.parametrize("tier", ["1", "2", "3", "4", "stress"])
def test_greedy_on_tiers_with_clauses_succeeds_everywhere(tier):
    """Greedy on the 30 tier seeds with the tier's clauses: 100% success, 100% satisfaction."""
    for seed in tier_seeds():
        res = run_episode(generate_instance(seed, tier=tier, ltl=True), greedy)
        assert res.success and res.ltl_satisfied == res.ltl_clauses, (tier, seed, res)


def test_greedy_tier_means_match_the_independent_reimplementation():
    """Without clauses, Greedy's mean makespan and distance per tier equal those an independent
    re-implementation of the spec reported (22.63/31.00, 28.30/65.79, 25.41/89.27, 24.58/124.17)."""
    want = {"1": (22.63, 31.00), "2": (28.30, 65.79), "3": (25.41, 89.27), "4": (24.58, 124.17)}
    for tier, (ms, dist) in want.items():
        res = [run_episode(generate_instance(s, tier=tier), greedy) for s in tier_seeds()]
        assert abs(sum(r.makespan for r in res) / 30 - ms) < 0.006, tier
        assert abs(sum(r.travel_distance for r in res) / 30 - dist) < 0.006, tier


def test_episodes_are_deterministic_given_instance_and_seed():
    """The same instance and seed give the same schedule; the seed changes the decision order."""
    inst = generate_instance(tier_seeds()[1], tier=2, ltl=True)
    a = run_episode(inst, greedy, record=True)
    b = run_episode(inst, greedy, record=True)
    assert a.segments == b.segments and a.makespan == b.makespan
    c = run_episode(inst, greedy, seed=12345, record=True)
    assert c.segments != a.segments


def test_invalid_actions_and_misuse_are_errors():
    """An action outside the mask, and stepping a finished episode, raise clear errors."""
    sim = Simulator(generate_instance(tier_seeds()[0], tier=1))
    robot = sim.reset()
    assert robot is not None
    assert sim.mask.load and not sim.mask.unload  # empty at a depot: load
    with pytest.raises(InvalidActionError, match="cannot take"):
        sim.step(Action(UNLOAD))
    while robot is not None:
        robot = sim.step(greedy(sim, robot, sim.mask))
    with pytest.raises(SimulationError):
        sim.step(Action(MOVE, 0))
    with pytest.raises(SimulationError):
        _ = sim.mask
    with pytest.raises(SimulationError, match="still running"):
        Simulator(generate_instance(1, tier=1)).result()


def test_precedence_blocks_moves_and_sleepers_wake_on_completion():
    """A robot whose only work is a blocked task sleeps and is woken by the predecessor's
    completion; no robot moves to B before A is done."""
    inst = Instance(
        species_capacities=((1,), (1,)),
        robot_species=(0, 1),
        robot_start_depot=(0, 0),
        depot_positions=((0.0, 0.0),),
        depot_stock=((10,),),
        task_positions=((0.9, 0.0), (0.1, 0.0)),
        task_demands=((1,), (1,)),
        clauses=(SequentialClause(0, 1), SafetyClause(1, 1)),  # robot 1 may not serve task 1
    )
    res = run_episode(inst, greedy, record=True)
    assert res.success
    moves_to_b = [s for s in res.segments if s.kind == MOVE and s.node == 2]
    done_a = res.completion_times[0]
    assert moves_to_b and all(s.start >= done_a for s in moves_to_b)
    sleeps = [s for s in res.segments if s.kind == 3]
    assert sleeps and math.isclose(sleeps[0].end, done_a)


def test_unservable_robots_become_inactive_and_deadlock_is_reported():
    """A robot that can never help goes inactive; with nothing left to do the episode fails as a
    deadlock (not a hang)."""
    inst = Instance(
        species_capacities=((1, 0), (0, 1)),
        robot_species=(0, 1),
        robot_start_depot=(0, 0),
        depot_positions=((0.0, 0.0),),
        depot_stock=((1, 0),),  # type 1 is demanded nowhere; type 0 stock runs out
        task_positions=((0.5, 0.0),),
        task_demands=((2, 0),),
    )
    sim = Simulator(inst)
    robot = sim.reset()
    while robot is not None:
        robot = sim.step(greedy(sim, robot, sim.mask))
    res = sim.result()
    assert not res.success and res.reason == "deadlock" and res.makespan == sim.params.t_max
    assert sim.status(1) == INACTIVE


def test_a_goal_left_unmet_is_named_and_the_episode_is_not_completed():
    """Every task done but an F goal never reached: the result says "clauses unmet", not
    "completed", and lists the goal's position among the instance's clauses; it survives
    to_dict/from_dict."""
    inst = Instance(
        species_capacities=((1,),),
        robot_species=(0,),
        robot_start_depot=(0,),
        depot_positions=((0.0, 0.0), (1.0, 1.0)),
        depot_stock=((5,), (5,)),
        task_positions=((0.3, 0.0),),
        task_demands=((1,),),
        clauses=("F done(t0)", "F visit(r0, n1)"),  # met; never: greedy has no reason to go
    )
    res = run_episode(inst, greedy)
    assert (res.tasks_done, res.success, res.reason) == (1, False, "clauses unmet")
    assert (res.unmet_clauses, res.violations, res.ltl_satisfied) == ((1,), 1, 1)
    assert EpisodeResult.from_dict(res.to_dict()).unmet_clauses == (1,)


def _near_task_waits_for_far() -> Instance:
    """Two robots, one depot, a near and a far task; the near one may only be completed after
    the far one (``!done(t0) W done(t1)``), so a robot has to wait."""
    return Instance(
        species_capacities=((1,),),
        robot_species=(0, 0),
        robot_start_depot=(0, 0),
        depot_positions=((0.0, 0.0),),
        depot_stock=((10,),),
        task_positions=((0.1, 0.0), (0.9, 0.0)),
        task_demands=((1,), (1,)),
        clauses=("!done(t0) W done(t1)",),
    )


def test_done_atoms_can_be_shielded():
    """A formula may forbid completing a task for a while: the UNLOAD that would complete it
    waits (the robot sleeps) until the formula allows it."""
    inst = _near_task_waits_for_far()
    res = run_episode(inst, greedy, record=True)
    assert res.success
    assert res.completion_times[0] >= res.completion_times[1]
    assert any(s.kind == 3 for s in res.segments)  # someone waited


def test_status_and_views():
    """Read-only views have the documented shapes; statuses are valid codes."""
    sim = Simulator(generate_instance(tier_seeds()[0], tier=1, ltl=True))
    sim.reset()
    assert sim.remaining_need().shape == (15, 5)
    assert sim.effective_need().shape == (15, 5)
    assert sim.stock().shape == (3, 5)
    assert sim.position(0).shape == (2,)
    assert all(sim.status(r) in (0, 1, SLEEPING, INACTIVE) for r in range(sim.num_robots))
    assert {LOAD, MOVE, UNLOAD} == {1, 0, 2}


def test_params_are_validated():
    """Physical constants must be finite and positive where it matters."""
    with pytest.raises(ValueError, match="speed"):
        Params(speed=0)
    with pytest.raises(ValueError, match="load_time"):
        Params(load_time=-1)


def test_a_robot_unloads_where_it_stands_even_if_it_may_not_come_back():
    """A 'visit at most once' formula blocks moves back to a task, not the UNLOAD on arrival
    (found by hypothesis: the robot was made inactive at the task it was serving)."""
    inst = Instance(
        species_capacities=((1,),),
        robot_species=(0,),
        robot_start_depot=(0,),
        depot_positions=((0.0, 0.0),),
        depot_stock=((5,),),
        task_positions=((0.3, 0.0),),
        task_demands=((1,),),
        clauses=("G(visit(r0, n1) -> X G !visit(r0, n1))",),
    )
    res = run_episode(inst, greedy)
    assert res.success and res.ltl_satisfied == 1


@pytest.mark.parametrize("tier", ["1", "stress"])
def test_snapshot_restore_replays_exactly(tier):
    """Restoring a mid-episode snapshot and finishing gives the same schedule as finishing
    directly, even after a detour down another branch (what a rollout search does)."""
    inst = generate_instance(tier_seeds()[2], tier=tier, ltl=True)
    sim = Simulator(inst, record=True)
    robot = sim.reset()
    for _ in range(150):
        robot = sim.step(greedy(sim, robot, sim.mask))
    snap = sim.snapshot()

    def finish(policy):
        r = sim.robot
        while r is not None:
            r = sim.step(policy(sim, r, sim.mask))
        return sim.result()

    first = finish(greedy)
    sim.restore(snap)
    detour = finish(RandomPolicy(seed=3))
    sim.restore(snap)
    again = finish(greedy)
    assert again.segments == first.segments and again.makespan == first.makespan
    assert detour.segments != first.segments
    assert again.ltl_satisfied == again.ltl_clauses


def test_result_can_be_read_twice():
    """result() does not change the episode: read twice, a robot still asleep at the end has
    one closing SLEEP segment, not two."""
    inst = _near_task_waits_for_far()
    sim = Simulator(inst, params=Params(t_max=2.0), record=True)
    robot = sim.reset()
    while robot is not None:
        robot = sim.step(greedy(sim, robot, sim.mask))
    assert any(sim.status(r) == SLEEPING for r in range(sim.num_robots))
    first, second = sim.result(), sim.result()
    assert first.segments == second.segments
    assert sum(seg.kind == 3 and seg.end == sim.time for seg in second.segments) == 1


def test_result_dict_round_trip():
    """EpisodeResult.from_dict reads back to_dict (the schedule is not part of the dict)."""
    res = run_episode(generate_instance(tier_seeds()[0], tier="1", ltl=True), greedy)
    back = EpisodeResult.from_dict(res.to_dict())
    assert back == dataclasses.replace(res, completion_times=())


def test_the_shields_know_the_instances_vocabulary():
    """Both shields of a simulator hold the instance's vocabulary (every robot-node move and task
    completion), and every atom an episode shows them lies inside it, but for the moves of the
    virtual robot R the simulator asks about nodes that only robot wildcards name."""
    inst = generate_instance(tier_seeds()[0], tier=1, ltl=True)
    sim = Simulator(inst)
    robot = sim.reset()
    while robot is not None:
        robot = sim.step(greedy(sim, robot, sim.mask))
    for shield in (sim.shield_view.shield, sim.shield_view.monitor):
        vocab = shield.vocabulary
        assert vocab is not None
        assert len(vocab) == inst.num_agents * (inst.num_depots + inst.num_tasks) + inst.num_tasks
        virtual = f"r{inst.num_agents}"
        seen = [a for a in shield.atoms_seen() if a.args[0] != virtual]
        assert seen and all(vocab.covers(atom) for atom in seen)
