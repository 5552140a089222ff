"""Tests of robosched.env.RoboschedVectorEnv: every array it returns is the single env's.

The reference is Gymnasium's own ``SyncVectorEnv`` over ``RoboschedEnv``s in the same autoreset
mode (``SAME_STEP``), reset with the same seeds and stepped with the same random masked actions:
observations, masks, rewards, terminations, truncations and infos (final observations and final
infos included) must be equal, episode after episode across auto-resets. Equal means
``np.array_equal``, bit for bit, not a tolerance: the vector env computes every column with the
single env's float64 expression and sums in its order, so any difference is a bug (a tolerance
would hide, say, a sum taken in another order, which moves the last bit of float32 values).
"""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")

from gymnasium.vector import AutoresetMode, SyncVectorEnv  # noqa: E402
from hypothesis import HealthCheck, assume, given, settings  # noqa: E402

from ltlshield import done  # noqa: E402
from robosched.env import ENV_ID, RoboschedEnv, RoboschedVectorEnv  # noqa: E402
from robosched.errors import InvalidActionError, SimulationError  # noqa: E402
from robosched.generate import generate_instance, tier_seeds  # noqa: E402
from robosched.instance import Instance  # noqa: E402
from robosched.sim import Params  # noqa: E402
from tests.strategies import small_instances  # noqa: E402


def _one_type(inst: Instance) -> Instance:
    """``inst`` with its cargo types merged into one (numpy sums one column pairwise, not row
    after row: the vector env must sum the way the single env does)."""
    return Instance(
        species_capacities=[[max(row)] for row in inst.species_capacities],
        robot_species=inst.robot_species,
        robot_start_depot=inst.robot_start_depot,
        depot_positions=inst.depot_positions,
        depot_stock=[[sum(row)] for row in inst.depot_stock],
        task_positions=inst.task_positions,
        task_demands=[[min(sum(row), 5)] for row in inst.task_demands],
        task_durations=inst.task_durations,
    )


#: a tier-1 instance whose clauses hold an UNLOAD back: a robot that would complete an odd task
#: before the even one before it sleeps at the task with its cargo (having given back the need
#: its move had taken)
COMPLETION_ORDER = dataclasses.replace(
    generate_instance(tier_seeds()[2], tier=1),
    clauses=[f"!{done(b)} W {done(a)}" for a, b in ((0, 1), (2, 3), (4, 5), (6, 7), (8, 9))],
)


def _same(a: Any, b: Any, where: str) -> None:
    """``a`` and ``b`` are equal: dicts key by key, arrays in dtype, shape and every element."""
    if isinstance(a, dict):
        assert isinstance(b, dict) and set(a) == set(b), (where, sorted(set(a) ^ set(b)))
        for key in a:
            _same(a[key], b[key], f"{where}/{key}")
    elif isinstance(a, tuple):
        assert isinstance(b, tuple) and len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            _same(x, y, f"{where}[{i}]")
    elif isinstance(a, np.ndarray) and a.dtype == object:
        assert isinstance(b, np.ndarray) and b.dtype == object and a.shape == b.shape, where
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            if x is None or y is None:
                assert x is None and y is None, f"{where}[{i}]"
            else:
                _same(x, y, f"{where}[{i}]")
    elif isinstance(a, np.ndarray):
        assert isinstance(b, np.ndarray), where
        assert (a.dtype, a.shape) == (b.dtype, b.shape), (where, a.dtype, b.dtype, a.shape, b.shape)
        if not np.array_equal(a, b):
            first = tuple(np.argwhere(a != b)[0])
            raise AssertionError(f"{where}{list(first)}: {a[first]!r} != {b[first]!r}")
    else:
        assert type(a) is type(b) and a == b, (where, a, b)


def _lockstep(
    n: int, steps: int, *, seed: int = 0, invalid: float = 0.0, **options: Any
) -> tuple[int, RoboschedVectorEnv]:
    """Step the vector env and the reference side by side with random masked actions (a share
    ``invalid`` of them drawn among all actions); check every output; return the episodes that
    ended and the vector env."""
    ref = SyncVectorEnv(
        [lambda: RoboschedEnv(**options) for _ in range(n)],
        autoreset_mode=AutoresetMode.SAME_STEP,
    )
    vec = RoboschedVectorEnv(n, **options)
    _same(vec.reset(seed=seed), ref.reset(seed=seed), "reset")
    rng = np.random.default_rng(seed)
    ended = 0
    for step in range(steps):
        masks = vec.action_masks()
        _same(masks, np.stack([env.action_masks() for env in ref.envs]), f"step {step} masks")
        actions = np.array([rng.choice(np.flatnonzero(m)) for m in masks])
        wild = rng.random(n) < invalid
        actions[wild] = rng.integers(0, vec.num_actions, int(wild.sum()))
        got, want = vec.step(actions), ref.step(actions)
        names = ("obs", "reward", "terminated", "truncated", "info")
        for name, x, y in zip(names, got, want, strict=True):
            _same(x, y, f"step {step} {name}")
        ended += int(got[2].sum())
    return ended, vec


@pytest.mark.parametrize(
    ("n", "steps", "options"),
    [
        (4, 700, {"tier": 1}),
        (3, 900, {"tier": 2, "ltl": True, "shaping": 0.0}),  # robots sleep on the clauses
        (3, 700, {"tier": 1, "skip_forced": True}),
        (3, 1200, {"tier": None}),  # the training ranges: sizes differ, rows are padded
        (2, 1400, {"tier": 3, "ltl": True, "invalid_action": "raise"}),
        (3, 900, {"instance": COMPLETION_ORDER}),
        (3, 900, {"tier": 1, "params": Params(load_time=0.0, unload_time=0.0)}),
        (3, 600, {"tier": 2, "params": Params(load_time=0.0), "skip_forced": True}),
        (2, 900, {"instance": _one_type(generate_instance(tier_seeds()[0], tier=2))}),
        (3, 700, {"instance": generate_instance(tier_seeds()[0], tier=2, ltl=True)}),
        (
            3,
            800,
            {
                "instance": generate_instance(tier_seeds()[1], tier=1),
                "max_robots": 9,
                "max_depots": 5,
                "max_tasks": 20,
            },
        ),
    ],
    ids=[
        "tier1",
        "tier2-ltl-sparse",
        "skip-forced",
        "training-ranges",
        "raise",
        "completion-order",
        "instant-load",
        "instant-load-skip-forced",
        "one-type",
        "fixed",
        "padded",
    ],
)
def test_every_output_is_the_single_envs_across_resets(n: int, steps: int, options: dict) -> None:
    """Observations, masks, rewards and infos (final ones included) equal the single envs',
    bit for bit, through several episodes of every env."""
    ended, _ = _lockstep(n, steps, **options)
    assert ended >= n  # every env went through at least one auto-reset on average


def test_ignored_actions_cost_the_penalty_and_change_nothing() -> None:
    """With ``invalid_action="penalize"``, an action outside the mask gives the single env's
    penalty, info and unchanged observation."""
    ended, _ = _lockstep(3, 600, tier=1, invalid=0.2, invalid_penalty=2.5, seed=4)
    assert ended >= 3


@pytest.mark.parametrize(
    "options",
    [
        {"tier": 4},
        {"tier": 4, "ltl": True},
        {"tier": "stress", "skip_forced": True, "shaping": 3.0},
    ],
    ids=["tier4", "tier4-ltl", "stress-skip-forced"],
)
def test_tier_4_episodes_match_the_single_envs(options: dict) -> None:
    """Whole tier-4 episodes, without clauses (the compiled simulator) and with 10 and 60
    clauses (the simulator objects), equal the single envs'."""
    ended, _ = _lockstep(2, 2000, **options)
    assert ended >= 2


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(small_instances())
def test_small_instances_with_any_clauses_match(inst) -> None:
    """Random small instances (one to three cargo types, padding on every axis, safety,
    sequential and free LTL clauses, nodes that may coincide) give the single envs' outputs,
    also with forced decisions skipped and loads that take no time."""
    pad = {"max_robots": 5, "max_depots": 3, "max_tasks": 6}
    try:
        RoboschedEnv(instance=inst, **pad).reset()
    except SimulationError:
        assume(False)  # an instance whose episode ends before any decision
    _lockstep(2, 60, instance=inst, invalid=0.1, **pad)
    instant = {"skip_forced": True, "params": Params(load_time=0.0), **pad}
    try:
        RoboschedEnv(instance=inst, **instant).reset()
    except SimulationError:
        return  # every decision of the episode is forced
    _lockstep(2, 40, instance=inst, **instant)


def test_an_action_outside_the_mask_raises_before_any_env_steps() -> None:
    """``invalid_action="raise"``: the error names the env, the action and the allowed ones,
    and no env has stepped (the next valid step equals the reference's first)."""
    ref = RoboschedVectorEnv(3, tier=1)
    vec = RoboschedVectorEnv(3, tier=1, invalid_action="raise")
    ref.reset(seed=1)
    vec.reset(seed=1)
    masks = vec.action_masks()
    good = masks.argmax(axis=1)
    bad = good.copy()
    bad[2] = int(np.flatnonzero(~masks[2])[0])
    with pytest.raises(InvalidActionError, match=rf"env 2: action {bad[2]} is not allowed"):
        vec.step(bad)
    _same(vec.step(good)[0], ref.step(good)[0], "after the refused step")


@pytest.mark.parametrize(
    ("actions", "message"),
    [
        (
            np.zeros(2, dtype=np.int64),
            r"3 int indices \(one per env\), got an array of shape \(2,\)",
        ),
        (np.zeros(3), r"dtype float64"),
        (np.array([0, 0, 10_000]), r"env 2: action 10000 is out of range 0\.\.111"),
    ],
)
def test_actions_are_one_int_index_per_env(actions: np.ndarray, message: str) -> None:
    """A batch of the wrong shape or type, or an index out of range, is refused."""
    vec = RoboschedVectorEnv(3, tier=1)
    vec.reset(seed=0)
    with pytest.raises(InvalidActionError, match=message):
        vec.step(actions)


def test_options_are_checked() -> None:
    """The single env's options are checked as it checks them; the vector env's own too."""
    with pytest.raises(ValueError, match="num_envs must be a positive int"):
        RoboschedVectorEnv(0, tier=1)
    with pytest.raises(ValueError, match="copy must be a bool"):
        RoboschedVectorEnv(2, tier=1, copy="yes")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="invalid_action must be 'raise' or 'penalize'"):
        RoboschedVectorEnv(2, tier=1, invalid_action="ignore")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="max_robots=36 or more"):
        RoboschedVectorEnv(2, tier=4, max_robots=10)
    vec = RoboschedVectorEnv(2, tier=1)
    with pytest.raises(SimulationError, match="call reset"):
        vec.step(np.zeros(2, dtype=np.int64))
    with pytest.raises(ValueError, match="takes no options"):
        vec.reset(options={"instance_seed": 3})
    with pytest.raises(ValueError, match="reset needs 2 seeds"):
        vec.reset(seed=[1, 2, 3])


def test_copy_false_returns_the_buffers() -> None:
    """``copy=True`` returns fresh arrays at every step; ``copy=False`` the same buffers,
    overwritten in place."""
    for copy in (True, False):
        vec = RoboschedVectorEnv(2, tier=1, copy=copy)
        first, _ = vec.reset(seed=0)
        before = {k: v.copy() for k, v in first.items()}
        second = vec.step(vec.action_masks().argmax(axis=1))[0]
        same = all(first[k] is second[k] for k in first)
        assert same is not copy
        assert (not copy) or all(np.array_equal(first[k], before[k]) for k in first)


def test_the_spaces_and_make_vec() -> None:
    """``gymnasium.make_vec`` builds the vector env (``"sync"`` Gymnasium's own); its batched
    spaces hold what it returns; its autoreset mode is SAME_STEP."""
    vec = gymnasium.make_vec(ENV_ID, num_envs=3, tier=1)
    assert isinstance(vec.unwrapped, RoboschedVectorEnv)
    assert vec.metadata["autoreset_mode"] is AutoresetMode.SAME_STEP
    obs, _ = vec.reset(seed=0)
    assert vec.observation_space.contains(obs)
    assert vec.single_observation_space == RoboschedEnv(tier=1).observation_space
    actions = vec.action_space.sample(mask=tuple(m.astype(np.int8) for m in vec.action_masks()))
    obs = vec.step(actions)[0]
    assert vec.observation_space.contains(obs)
    sync = gymnasium.make_vec(ENV_ID, num_envs=2, vectorization_mode="sync", tier=1)
    assert isinstance(sync, SyncVectorEnv)
    vec.close()
    sync.close()


def _started(n: int, *, tier: int, seed: int) -> tuple[RoboschedVectorEnv, list[RoboschedEnv]]:
    """A vector env of ``n`` envs skipping forced decisions and its ``n`` single envs, reset
    with the seeds the vector env gives its envs."""
    vec = RoboschedVectorEnv(n, tier=tier, skip_forced=True)
    refs = [RoboschedEnv(tier=tier, skip_forced=True) for _ in range(n)]
    vec.reset(seed=seed)
    for i, env in enumerate(refs):
        env.reset(seed=seed + i)
    return vec, refs


def _step_both(vec: RoboschedVectorEnv, refs: list[RoboschedEnv], rng) -> None:
    """One step of random masked actions in the vector env and the same actions in the single
    envs (reset when their episodes end)."""
    actions = np.array([rng.choice(np.flatnonzero(m)) for m in vec.action_masks()])
    vec.step(actions)
    for env, a in zip(refs, actions.tolist(), strict=True):
        if env.step(a)[2]:
            env.reset()


def _assert_same_state(sim, want) -> None:
    for name in ("time", "at", "amount", "status", "rem", "eff", "stock", "decisions"):
        assert getattr(sim.state, name) == getattr(want.state, name), name


def test_the_simulators_of_compiled_episodes_are_the_single_envs() -> None:
    """Without clauses the episodes run compiled; ``sims`` still gives each env's simulator, in
    the state the single env's simulator has after the same actions (and it plays on the same
    way: the greedy method's next decisions are the same)."""
    from robosched.methods import greedy

    vec, refs = _started(3, tier=2, seed=5)
    rng = np.random.default_rng(0)
    for _ in range(250):
        _step_both(vec, refs, rng)
    for sim, env in zip(vec.sims, refs, strict=True):
        want = env.sim
        _assert_same_state(sim, want)
        assert sim.snapshot().rng == want.snapshot().rng
        for _ in range(20):  # both play on alike
            robot = want.robot
            if robot is None:
                break
            assert sim.robot == robot and sim.mask == want.mask
            action = greedy(want, robot, want.mask)
            sim.step(action)
            want.step(action)


def test_the_simulators_of_compiled_episodes_follow_every_step() -> None:
    """Asked for after each step, an env's simulator is in the single env's state again, even
    after its reader stepped it: it is one object per instance, restored from the arrays."""
    from robosched.methods import greedy

    vec, refs = _started(2, tier=1, seed=11)
    rng = np.random.default_rng(1)
    for _ in range(120):
        _step_both(vec, refs, rng)
        for sim, env in zip(vec.sims, refs, strict=True):
            _assert_same_state(sim, env.sim)
            if sim.robot is not None:  # the reader plays on: the next step must undo it
                sim.step(greedy(sim, sim.robot, sim.mask))
