"""Tests of robosched.env: the Gymnasium environment over the event-driven simulator."""

from __future__ import annotations

import warnings
from typing import Any

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")

from gymnasium.utils.env_checker import check_env  # noqa: E402

from ltlshield.parse import as_formula  # noqa: E402
from robosched.env import ENV_ID, RoboschedEnv  # noqa: E402
from robosched.errors import InvalidActionError, SimulationError  # noqa: E402
from robosched.generate import generate_instance, tier_seeds  # noqa: E402
from robosched.instance import Instance  # noqa: E402
from robosched.methods import greedy  # noqa: E402
from robosched.run import run_episode  # noqa: E402
from robosched.sim import SLEEPING  # noqa: E402
from robosched.sim.masks import LOAD, MOVE, UNLOAD, Action  # noqa: E402

SEEDS = tier_seeds(3)


@pytest.fixture(scope="module")
def tier1() -> Instance:
    return generate_instance(SEEDS[0], tier=1)


def _checked(**kwargs: object) -> list[str]:
    """Run check_env on a made env's unwrapped env; return the warnings it gave."""
    env = gymnasium.make(ENV_ID, **kwargs)  # the defaults: what a user runs check_env on
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env.unwrapped)
    env.close()
    return [str(w.message) for w in caught]


def _play(env: RoboschedEnv, rng: np.random.Generator, *, check: bool = False) -> tuple:
    """Play one episode with a uniformly random masked agent; return (reward sum, info)."""
    total, done = 0.0, False
    info: dict[str, Any] = {}
    K = env.num_types
    while not done:
        mask = env.action_masks()
        assert mask.any()
        obs, reward, done, truncated, info = env.step(int(rng.choice(np.flatnonzero(mask))))
        assert truncated is False
        total += reward
        if check:
            _check_obs(env, obs, K)
    return total, info


def _check_obs(env: RoboschedEnv, obs: dict, K: int) -> None:
    """The cached parts of the observation agree with the simulator's views."""
    sim, D, T = env.sim, env.sim.num_depots, env.sim.num_tasks
    assert obs in env.observation_space
    rem = np.minimum(sim.remaining_need() / 5.0, 1.0)
    eff = np.minimum(np.maximum(sim.effective_need(), 0) / 5.0, 1.0)
    tasks = obs["tasks"][:T]
    np.testing.assert_allclose(tasks[:, 2 : 2 + K], rem, atol=1e-7)
    np.testing.assert_allclose(tasks[:, 2 + 2 * K : 2 + 3 * K], eff, atol=1e-7)
    ego = int(np.flatnonzero(obs["robots"][:, 2 * K + 10])[0])
    here = sim.node_xy[sim.node_of(ego)]
    for r in range(sim.num_robots):
        want = np.clip(sim.position(r) - here, -1, 1)
        np.testing.assert_allclose(obs["robots"][r, 2 * K : 2 * K + 2], want, atol=1e-6)
    assert obs["depots"][:D, 2 * K + 4].sum() + tasks[:, 3 * K + 5].sum() == 1.0


def test_check_env_fixed_instance(tier1: Instance) -> None:
    """check_env passes without warnings for a fixed tier-1 instance."""
    assert _checked(instance=tier1) == []


def test_check_env_tier_draws() -> None:
    """check_env passes without warnings for tier-1 draws, with and without clauses."""
    assert _checked(tier=1) == []
    assert _checked(tier=1, ltl=True) == []


def test_random_masked_agent_telescopes() -> None:
    """A random masked agent finishes; its return is -makespan + shaping on success."""
    rng = np.random.default_rng(7)
    for ltl, shaping in ((False, 10.0), (True, 10.0), (True, 0.0)):
        env = RoboschedEnv(tier=1, ltl=ltl, shaping=shaping)
        env.reset(seed=3)
        total, info = _play(env, rng, check=True)
        episode = info["episode"]
        assert episode["success"]
        assert total == pytest.approx(-episode["makespan"] + shaping, abs=1e-9)
        assert info["robot"] == -1 and not info["action_mask"].any()


def test_cached_features_track_sleeping_robots() -> None:
    """Observation caches stay exact on a tier-2 clause episode where robots sleep."""
    env = RoboschedEnv(tier=2, ltl=True)
    env.reset(seed=11)
    rng = np.random.default_rng(0)
    slept, done = False, False
    while not done:
        action = int(rng.choice(np.flatnonzero(env.action_masks())))
        obs, _, done, _, info = env.step(action)
        _check_obs(env, obs, env.num_types)
        slept |= any(env.sim.status(r) == SLEEPING for r in range(env.sim.num_robots))
    assert info["episode"]["success"] and slept


@pytest.mark.parametrize(("tier", "ltl"), [(1, False), (2, True), (4, True)])
def test_greedy_through_env_matches_run_episode(tier: int, ltl: bool) -> None:
    """Greedy mapped through the flat actions reproduces run_episode's makespan exactly."""
    inst = generate_instance(SEEDS[1], tier=tier, ltl=ltl)
    want = run_episode(inst, greedy)
    env = RoboschedEnv(instance=inst)
    _, info = env.reset()
    done = False
    while not done:
        action = env.encode_action(greedy(env.sim, info["robot"], env.sim.mask))
        assert env.action_masks()[action]
        _, _, done, _, info = env.step(action)
    got = info["episode"]
    assert got["makespan"] == want.makespan
    assert got["travel_distance"] == want.travel_distance
    assert got["decisions"] == want.decisions


def test_reset_seed_reproducible() -> None:
    """reset(seed=s) gives identical observations and instances, in one env and across envs."""
    a, b = RoboschedEnv(tier=1), RoboschedEnv(tier=1)
    obs1, info1 = a.reset(seed=5)
    obs2, info2 = a.reset(seed=5)
    obs3, info3 = b.reset(seed=5)
    for key in obs1:
        np.testing.assert_array_equal(obs1[key], obs2[key])
        np.testing.assert_array_equal(obs1[key], obs3[key])
    assert info1["instance_seed"] == info2["instance_seed"] == info3["instance_seed"]
    assert a.reset(seed=6)[1]["instance_seed"] != info1["instance_seed"]
    # the sequence of draws after a seeded reset is reproducible too
    a.reset(seed=5)
    seq = [a.reset()[1]["instance_seed"] for _ in range(3)]
    b.reset(seed=5)
    assert [b.reset()[1]["instance_seed"] for _ in range(3)] == seq


def test_observation_in_space_and_padding_is_zero(tier1: Instance) -> None:
    """Observations lie in the space; padded rows are zero, invalid and never actionable."""
    env = RoboschedEnv(instance=tier1)
    obs, info = env.reset(seed=0)
    assert obs in env.observation_space
    R, D, T = tier1.num_agents, tier1.num_depots, tier1.num_tasks
    for key, n, size in (("robot", R, 36), ("depot", D, 6), ("task", T, 100)):
        valid = obs[f"{key}_valid"]
        assert valid.dtype == np.int8 and valid.tolist() == [1] * n + [0] * (size - n)
        rows = obs[f"{key}s"]
        assert rows.dtype == np.float32 and not rows[n:].any() and rows[:n].any()
    mask = obs["action_mask"].astype(bool)
    np.testing.assert_array_equal(mask, env.action_masks())
    np.testing.assert_array_equal(mask, info["action_mask"])
    assert not mask[D:6].any() and not mask[6 + T : 106].any()
    assert isinstance(env.observation_space, gymnasium.spaces.Dict)
    assert set(obs) == set(env.observation_space.spaces)
    for key, names in env.feature_names.items():
        assert obs[key].shape[-1] == len(names)
    K = env.num_types
    glob = dict(zip(env.feature_names["global"], obs["global"].tolist(), strict=True))
    need = np.asarray(tier1.task_demands).sum(axis=0)
    fleet = np.asarray(tier1.robot_capacities).sum(axis=0)
    for k in range(K):
        assert glob[f"need_{k}"] == pytest.approx(need[k] / 500, abs=1e-6)
        assert glob[f"fleet_cap_{k}"] == pytest.approx(fleet[k] / 180, abs=1e-6)
    # returned arrays are fresh: changing them does not change the env
    env.action_masks()[:] = True
    assert not env.action_masks()[D:6].any()


def test_instance_larger_than_padding_raises() -> None:
    """An instance or tier that does not fit the padding raises ValueError naming the size."""
    inst = generate_instance(SEEDS[0], tier=2)  # 16 robots, 4 depots, 40 tasks
    with pytest.raises(ValueError, match="40 tasks, more than max_tasks=30"):
        RoboschedEnv(instance=inst, max_tasks=30)
    with pytest.raises(ValueError, match="max_robots=10"):
        RoboschedEnv(instance=inst, max_robots=10)
    with pytest.raises(ValueError, match="max_depots=3"):
        RoboschedEnv(tier=4, max_depots=3)
    env = RoboschedEnv(tier=1, max_robots=9, max_depots=3, max_tasks=15)
    assert env.action_space.n == 3 + 15 + 5 + 1
    with pytest.raises(ValueError, match="16 robots, more than max_robots=9"):
        env.reset(options={"instance": inst})


def test_invalid_action_raises_or_is_penalized(tier1: Instance) -> None:
    """An action outside the mask costs the penalty and changes nothing (the default,
    'penalize'), or raises InvalidActionError with 'raise'; a value outside the action space
    raises either way."""
    env = RoboschedEnv(instance=tier1, invalid_action="raise")
    obs, info = env.reset()
    bad = int(np.flatnonzero(~env.action_masks())[0])
    with pytest.raises(InvalidActionError, match=f"robot {info['robot']}"):
        env.step(bad)
    env = RoboschedEnv(instance=tier1, invalid_penalty=2.0)
    obs, info = env.reset()
    for action in (-1, env.action_space.n, 1.5, True):
        with pytest.raises(InvalidActionError):
            env.step(action)  # type: ignore[arg-type]
    obs2, reward, done, _, info2 = env.step(bad)
    assert reward == -2.0 and not done and info2["invalid_action"]
    assert info2["robot"] == info["robot"] and info2["time"] == info["time"]
    for key in obs:
        np.testing.assert_array_equal(obs[key], obs2[key])


def test_encode_decode_round_trip(tier1: Instance) -> None:
    """Flat indices and simulator actions convert both ways; padding slots are rejected."""
    env = RoboschedEnv(instance=tier1)
    env.reset()
    D, N, K = tier1.num_depots, tier1.num_nodes, env.num_types
    actions = [Action(MOVE, n) for n in range(N)]
    actions += [Action(LOAD, k) for k in range(K)] + [Action(UNLOAD)]
    for action in actions:
        assert env.decode_action(env.encode_action(action)) == action
    assert env.encode_action(Action(MOVE, D)) == 6  # the first task follows the padded depots
    assert env.encode_action(Action(UNLOAD)) == 106 + K
    with pytest.raises(ValueError, match="padding"):
        env.decode_action(D)
    with pytest.raises(ValueError):
        env.encode_action(Action(MOVE, N))


def test_options_are_validated(tier1: Instance) -> None:
    """Bad constructor and reset options raise ValueError with the option's name."""
    bad: list[tuple[dict[str, Any], str]] = [
        ({"instance": tier1, "tier": 1}, "not both"),
        ({"tier": 7}, "tier"),
        ({"shaping": -1.0}, "shaping"),
        ({"max_tasks": 0}, "max_tasks"),
        ({"invalid_action": "ignore"}, "invalid_action"),
        ({"render_mode": "human"}, "render_mode"),
        ({"instance": "x"}, "instance"),
    ]
    for kwargs, match in bad:
        with pytest.raises(ValueError, match=match):
            RoboschedEnv(**kwargs)
    env = RoboschedEnv(instance=tier1)
    with pytest.raises(ValueError, match="unknown reset option"):
        env.reset(options={"seed": 1})
    with pytest.raises(ValueError, match="drawing env"):
        env.reset(options={"instance_seed": 1})
    with pytest.raises(SimulationError, match="reset"):
        RoboschedEnv(instance=tier1).step(0)


def test_reset_options_choose_the_instance(tier1: Instance) -> None:
    """reset(options=...) plays a given instance or a given draw of the env's tier."""
    env = RoboschedEnv(tier=1)
    _, info = env.reset(options={"instance_seed": SEEDS[0]})
    assert env.instance == tier1 and info["instance_seed"] == SEEDS[0]
    other = generate_instance(SEEDS[2], tier=1)
    env.reset(options={"instance": other})
    assert env.instance == other


def _one_task() -> Instance:
    """One robot, one depot, one task: every decision of its episode is forced."""
    return Instance(
        species_capacities=((2, 0),),
        robot_species=(0,),
        robot_start_depot=(0,),
        depot_positions=((0.0, 0.0),),
        depot_stock=((9, 9),),
        task_positions=((0.5, 0.0),),
        task_demands=((1, 0),),
    )


def test_episode_end_and_instance_without_decisions() -> None:
    """Stepping after the end raises; a fixed instance whose episode ends at once raises."""
    inst = _one_task()
    env = RoboschedEnv(instance=inst, max_robots=1, max_depots=1, max_tasks=1)
    _, info = env.reset()
    total, info = _play(env, np.random.default_rng(0))
    assert info["episode"]["success"] and total == pytest.approx(10.0 - 2.7)
    with pytest.raises(SimulationError, match="over"):
        env.step(0)
    blocked = inst.with_clauses([as_formula("G !visit(r0, n1)")])
    with pytest.raises(SimulationError, match="before any robot decides"):
        RoboschedEnv(instance=blocked).reset()


@pytest.mark.parametrize(("tier", "ltl"), [(1, False), (4, True)])
def test_skip_forced_plays_the_same_episode_without_forced_observations(
    tier: int, ltl: bool
) -> None:
    """With skip_forced, every observation has a choice, and greedy+ played through it gives
    the episode and the total reward of stepping every decision, forced ones included."""
    from robosched.methods import GreedyPlus

    policy = GreedyPlus()
    inst = generate_instance(SEEDS[2], tier=tier, ltl=ltl)
    outcomes = []
    for skip in (False, True):
        env = RoboschedEnv(instance=inst, skip_forced=skip)
        obs, info = env.reset()
        done, total, steps, forced_seen = False, 0.0, 0, 0
        while not done:
            forced_seen += int(obs["action_mask"].sum() == 1)
            action = env.encode_action(policy(env.sim, info["robot"], env.sim.mask))
            obs, reward, done, _, info = env.step(action)
            total += reward
            steps += 1
        outcomes.append((info["episode"], total, steps, forced_seen))
    (plain, plain_total, plain_steps, plain_forced), (skip_ep, skip_total, steps, forced) = outcomes
    assert skip_ep == plain and skip_total == pytest.approx(plain_total)
    assert forced == 0 and plain_forced > 0 and steps == plain_steps - plain_forced


def test_skip_forced_is_validated_and_an_episode_without_choices_raises() -> None:
    with pytest.raises(ValueError, match="skip_forced must be a bool"):
        RoboschedEnv(tier=1, skip_forced=1)  # type: ignore[arg-type]
    inst = _one_task()
    env = RoboschedEnv(instance=inst, max_robots=1, max_depots=1, max_tasks=1, skip_forced=True)
    with pytest.raises(SimulationError, match="no decision with a choice"):
        env.reset()
