"""greedy+ and the rollout over it: completeness, consistency of the candidate ranking, and the
rollout's guarantee of never doing worse than its base."""

from __future__ import annotations

import dataclasses

import pytest
from hypothesis import HealthCheck, given, settings

from robosched import Simulator, generate_instance, run_episode, tier_seeds
from robosched.methods import GreedyPlus, get_method
from robosched.methods.greedyplus import COORDINATED
from robosched.methods.rollout import RolloutStats, rollout_episode
from robosched.sim.masks import bits
from tests.strategies import small_instances

#: greedy+ and greedy+c (its coordination terms on): every property below holds for both.
BOTH = pytest.mark.parametrize(
    "make", [GreedyPlus, lambda: GreedyPlus(**COORDINATED)], ids=["greedy+", "greedy+c"]
)


@BOTH
@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(inst=small_instances(formulas=False))
def test_greedy_plus_completes_small_instances_with_paper_clauses(make, inst):
    """Like Greedy, greedy+ completes every small instance with safety and sequential clauses
    and ample stock, satisfying every clause."""
    ample = tuple((50,) * inst.num_types for _ in range(inst.num_depots))
    res = run_episode(dataclasses.replace(inst, depot_stock=ample), make())
    assert res.success, res


@BOTH
@pytest.mark.parametrize("tier", ["1", "4", "stress"])
def test_greedy_plus_succeeds_on_tier_seeds_with_clauses(make, tier):
    """100% success and LTL satisfaction on the first 10 tier seeds with the tier's clauses."""
    for seed in tier_seeds()[:10]:
        res = run_episode(generate_instance(seed, tier, ltl=True), make())
        assert res.success and res.ltl_satisfied == res.ltl_clauses, (tier, seed)


@BOTH
@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(inst=small_instances())
def test_ranked_is_the_mask_best_first_and_starts_with_the_policys_choice(make, inst):
    """At every decision, ``ranked`` lists exactly the allowed actions and its first is the
    action ``__call__`` takes (the rollout's candidates include the base's own choice)."""
    policy = make()
    sim = Simulator(inst)
    robot = sim.reset()
    while robot is not None:
        ranked = policy.ranked(sim, robot, sim.mask)
        choice = policy(sim, robot, sim.mask)
        assert ranked[0] == choice
        assert sorted(ranked) == sorted(sim.mask.actions())
        robot = sim.step(choice)


def test_greedy_plus_options_are_validated():
    with pytest.raises(ValueError, match="eps must be a number >= 0"):
        GreedyPlus(eps=-1)
    with pytest.raises(ValueError, match="lead"):
        GreedyPlus(lead=True)
    with pytest.raises(ValueError, match="supply must be a number >= 0"):
        GreedyPlus(supply=-0.5)
    with pytest.raises(ValueError, match="rivalry"):
        GreedyPlus(rivalry=float("inf"))


def _decisions(inst, policy):
    """Every decision of ``policy``'s episode on ``inst``: (simulator, robot, mask), live."""
    sim = Simulator(inst)
    robot = sim.reset()
    while robot is not None:
        yield sim, robot, sim.mask
        robot = sim.step(policy(sim, robot, sim.mask))


def test_reserved_cargo_is_what_a_move_to_a_task_set_aside():
    """A robot's reserved amount is part of its cargo, and only a robot on its way to a task
    holds one (so free cargo, ``cargo - reserved``, is never negative)."""
    inst = generate_instance(tier_seeds()[0], "2")
    seen = 0
    for sim, _, _ in _decisions(inst, GreedyPlus(**COORDINATED)):
        for o in range(sim.num_robots):
            kind, amount = sim.cargo(o)
            assert 0 <= sim.reserved(o) <= amount
            if sim.reserved(o):
                assert sim.node_of(o) >= sim.num_depots and kind >= 0
                seen += 1
    assert seen > 0


def test_supply_only_lowers_the_load_scores_of_types_other_robots_carry_free():
    """With ``supply`` on, a load score is never above greedy+'s, and equals it for every type
    that no other robot carries unreserved."""
    plain, coord = GreedyPlus(), GreedyPlus(supply=1.0)
    inst = generate_instance(tier_seeds()[1], "3")
    lowered = 0
    for sim, r, mask in _decisions(inst, plain):
        for k in bits(mask.load):
            free = sum(
                sim.cargo(o)[1] - sim.reserved(o)
                for o in range(sim.num_robots)
                if o != r and sim.cargo(o)[0] == k
            )
            p = sim.node_of(r)
            a, b = plain.load_score(sim, r, p, k), coord.load_score(sim, r, p, k)
            assert b <= a
            if free == 0:
                assert b == a
            lowered += b < a
    assert lowered > 0


def test_rivalry_changes_no_delivery_that_no_other_robot_could_make():
    """A loaded robot whose cargo type no other robot carries delivers where greedy+ would."""
    plain, coord = GreedyPlus(), GreedyPlus(rivalry=1.0)
    inst = generate_instance(tier_seeds()[2], "4")
    alone = rivals = 0
    for sim, r, mask in _decisions(inst, coord):
        k, amount = sim.cargo(r)
        if not amount or mask.unload or not mask.move >> sim.num_depots:
            continue
        if any(o != r and sim.cargo(o)[0] == k for o in range(sim.num_robots)):
            rivals += 1
        else:
            assert coord(sim, r, mask) == plain(sim, r, mask)
            alone += 1
    assert alone > 0 and rivals > 0


@pytest.mark.parametrize("ltl", [False, True])
def test_rollout_is_never_worse_than_its_base(ltl):
    """The fortified rollout's makespan is at most greedy+'s on every instance."""
    for seed in range(4):
        inst = generate_instance(seed, "1", ltl=ltl)
        base = run_episode(inst, GreedyPlus())
        stats: list[RolloutStats] = []
        res = rollout_episode(inst, base=GreedyPlus(), k=3, budget=30.0, stats=stats)
        assert res.success
        assert res.makespan <= base.makespan + 1e-9
        assert stats[0].base_score == pytest.approx(base.makespan)
        assert stats[0].simulations > 0 and not stats[0].budget_exhausted


def test_rollout_with_one_candidate_is_its_base():
    """k=1 tries only the base's action: the episode is the base's, decision for decision."""
    inst = generate_instance(5, "1", ltl=True)
    base = run_episode(inst, GreedyPlus())
    res = rollout_episode(inst, base=GreedyPlus(), k=1, budget=30.0)
    assert (res.makespan, res.travel_distance, res.decisions) == (
        base.makespan,
        base.travel_distance,
        base.decisions,
    )


def test_rollout_out_of_budget_still_finishes_with_the_base_episode():
    """With no time to look ahead it follows the best episode known, the base's own."""
    inst = generate_instance(tier_seeds()[0], "4", ltl=True)
    base = run_episode(inst, GreedyPlus())
    stats: list[RolloutStats] = []
    res = rollout_episode(inst, base=GreedyPlus(), budget=1e-6, stats=stats)
    assert stats[0].budget_exhausted and res.success
    assert res.makespan == pytest.approx(base.makespan)


def test_registered_heuristics_run_through_the_registry():
    inst = generate_instance(1, "1")
    for name in ("greedy+", "greedy+c", "rollout", "rollout-lite"):
        res = get_method(name).solve(inst, params=Simulator(inst).params, seed=None, budget=5.0)
        assert res.success, name


def test_rollout_k_is_validated():
    with pytest.raises(ValueError, match="k must be an int >= 1"):
        rollout_episode(generate_instance(1, "1"), base=GreedyPlus(), k=0)


@pytest.mark.parametrize("share", [0, -0.1, 1.5, True, "half"])
def test_rollout_share_is_validated(share):
    with pytest.raises(ValueError, match=r"share must be a number in \(0, 1\]"):
        rollout_episode(generate_instance(1, "1"), base=GreedyPlus(), share=share)


@pytest.mark.parametrize("ltl", [False, True])
def test_searching_a_share_of_decisions_is_still_never_worse_than_the_base(ltl):
    """With ``share`` < 1 it searches about that share of its choices, stays fortified (never
    worse than greedy+), is a function of ``share_seed``, and with share 1 is the full rollout."""
    for seed in range(3):
        inst = generate_instance(seed, "2", ltl=ltl)
        base = run_episode(inst, GreedyPlus())
        stats: list[RolloutStats] = []
        part = rollout_episode(inst, base=GreedyPlus(), budget=60.0, share=0.2, stats=stats)
        again = rollout_episode(inst, base=GreedyPlus(), budget=60.0, share=0.2)
        assert part.success and part.makespan <= base.makespan + 1e-9
        assert (part.makespan, part.decisions) == (again.makespan, again.decisions)
        s = stats[0]
        assert 0 < s.searched < s.choices and 0.05 < s.searched / s.choices < 0.4, s
        full: list[RolloutStats] = []
        rollout_episode(inst, base=GreedyPlus(), budget=60.0, share=1.0, stats=full)
        assert full[0].searched == full[0].choices


@pytest.mark.parametrize("value", [-0.1, 1, 1.5, True, "late"])
def test_rollout_search_from_is_validated(value):
    with pytest.raises(ValueError, match=r"search_from must be a number in \[0, 1\)"):
        rollout_episode(generate_instance(1, "1"), base=GreedyPlus(), search_from=value)


def test_searching_only_the_end_game_searches_fewer_decisions_and_stays_fortified():
    """The later the end game starts, the fewer decisions are searched; every such episode is
    never worse than greedy+'s, and ``search_from`` 0 is the full rollout."""
    inst = generate_instance(2, "2", ltl=True)
    base = run_episode(inst, GreedyPlus())
    runs = []
    for start in (0.0, 0.5, 0.9):
        stats: list[RolloutStats] = []
        res = rollout_episode(inst, base=GreedyPlus(), budget=60.0, search_from=start, stats=stats)
        assert res.success and res.makespan <= base.makespan + 1e-9
        runs.append((res.makespan, stats[0]))
    assert runs[0][1].searched == runs[0][1].choices
    assert runs[0][1].searched > runs[1][1].searched > runs[2][1].searched > 0
    assert rollout_episode(inst, base=GreedyPlus(), budget=60.0).makespan == runs[0][0]


def test_parallel_candidates_give_the_same_episode_as_serial():
    """Helpers that mirror the episode try candidates in parallel; the result is identical."""
    inst = generate_instance(3, "1", ltl=True)
    serial = rollout_episode(inst, base=GreedyPlus(), k=3, budget=60.0)
    parallel = rollout_episode(inst, base=GreedyPlus(), k=3, budget=60.0, workers=2)
    assert (parallel.makespan, parallel.travel_distance, parallel.decisions) == (
        serial.makespan,
        serial.travel_distance,
        serial.decisions,
    )
