"""Tests of ltlshield.lookahead through Gymnasium: the MiniGrid DoorKey example's world model
against the real env, its episodes with and without lookahead, and the ShieldWrapper's
lookahead options on a small corridor."""

from __future__ import annotations

import copy
from pathlib import Path

import numpy as np
import pytest

from ltlshield.lookahead import (
    LOOKAHEAD,
    EnvCopies,
    Lookahead,
    WorldModel,
    WorldModelError,
)
from tests.scripts import script_module

# -- MiniGrid DoorKey, through the Gymnasium wrapper ----------------------------------------

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "doorkey_deadline.py"
SHORT = 150  # steps in the episodes of the fast tests (MiniGrid's own limit is 250)


@pytest.fixture(scope="module")
def doorkey():
    pytest.importorskip("gymnasium")
    pytest.importorskip("minigrid")
    with script_module(EXAMPLE, "doorkey_deadline") as module:
        yield module


def random_states(doorkey, count, seed):
    """``count`` unwrapped DoorKey envs, each after a random walk (over all seven actions) from
    a seeded reset, in a 30-step episode so that some walks reach the step limit."""
    import gymnasium

    rng = np.random.default_rng(seed)
    out = []
    while len(out) < count:
        env = gymnasium.make(doorkey.ENV_ID, max_steps=30)
        env.reset(seed=int(rng.integers(2**31)))
        for _ in range(int(rng.integers(0, 30))):
            _, _, terminated, truncated, _ = env.step(int(rng.integers(7)))
            if terminated or truncated:
                break
        else:
            out.append(env.unwrapped)
    return out


def test_world_model_is_minigrids_step(doorkey):
    """Over random DoorKey states and every action, the world model's event, next world and end
    are what a deep copy of the env stepped for real gives (with and without the clock), and
    the walks cover carrying the key, an opened door and the last step before truncation."""
    seen = set()
    for env in random_states(doorkey, 150, seed=1):
        for clock in (True, False):
            world = doorkey.world_of(env, clock=clock)
            for action, outcome in doorkey.outcomes(world).items():
                twin = copy.deepcopy(env)
                _, _, terminated, truncated, _ = twin.step(action)
                assert outcome.event == doorkey.label(env, action)
                assert outcome.world == doorkey.world_of(twin, clock=clock)
                assert outcome.done == (terminated or truncated if clock else terminated)
                seen.add(outcome.event)
                seen.add("truncated" if truncated else "carrying" if twin.carrying else "")
    assert {doorkey.PICK, doorkey.TOGGLE, "truncated", "carrying"} <= seen


def test_shield_alone_is_cornered_in_most_runs(doorkey):
    """Without lookahead, most random masked DoorKey episodes end with every action blocked
    (the same episodes as the next test's)."""
    env = doorkey.make_env(0, max_steps=SHORT)
    runs = [doorkey.masked_episode(env, seed) for seed in range(20)]
    assert sum(r.cornered for r in runs) >= 14


def test_lookahead_3_is_never_cornered(doorkey):
    """With lookahead 3 (the deadline's length), no random masked episode is cornered, the
    episode breaks no rule, and the shield stays jointly satisfiable."""
    env = doorkey.make_env(3, max_steps=SHORT)
    for seed in range(20):
        run = doorkey.masked_episode(env, seed)
        assert not run.cornered and run.steps > 0
        assert env.shield.violations == ()


@pytest.mark.slow
@pytest.mark.parametrize("form", ["world", "copies"])
def test_lookahead_3_is_never_cornered_over_200_full_episodes(doorkey, form):
    """Over 200 full-length random masked episodes, lookahead 3 with either model form is never
    cornered, while lookahead 2 (short of the deadline) is, in some."""
    env = doorkey.make_env(3, form)
    assert not any(doorkey.masked_episode(env, seed).cornered for seed in range(200))
    short = doorkey.make_env(2, form)
    assert any(doorkey.masked_episode(short, seed).cornered for seed in range(200))


def test_both_model_forms_give_the_same_masks(doorkey):
    """Along random masked DoorKey episodes the world model's masks are those of deep copies of
    the env (memoised by key), and for the first steps those of unmemoised copies."""
    env = doorkey.make_env(3)
    keyed = Lookahead(
        env.shield, EnvCopies(doorkey.label, key=doorkey.world_of), depth=3, actions=range(7)
    )
    plain = Lookahead(env.shield, EnvCopies(doorkey.label), depth=3, actions=range(7))
    for seed in range(5):
        rng = np.random.default_rng(seed)
        env.reset(seed=seed)
        for t in range(40):
            mask = env.action_masks()
            assert keyed.mask(env.env).tolist() == mask.tolist()
            if seed == 0 and t < 3:
                assert plain.mask(env.env).tolist() == mask.tolist()
            _, _, terminated, truncated, _ = env.step(int(rng.choice(np.flatnonzero(mask))))
            if terminated or truncated:
                break


def test_info_names_lookahead_blocks(doorkey):
    """In the wrapper's info, an action the shield allows and the lookahead blocks is blocked by
    (LOOKAHEAD,), any other blocked action by the shield's clauses; pickups far from the door
    are among the former."""
    env = doorkey.make_env(3, max_steps=60)
    marked = 0
    for seed in range(10):
        rng = np.random.default_rng(seed)
        _, info = env.reset(seed=seed)
        done = False
        while not done:
            for action, by in env.blocked().items():
                decision = env.shield.check(doorkey.label(env.unwrapped, action))
                assert by == ((LOOKAHEAD,) if decision.allowed else decision.blocked_by)
                marked += by == (LOOKAHEAD,) and action == 3  # pickup
            action = int(rng.choice(np.flatnonzero(info["action_mask"])))
            _, _, terminated, truncated, info = env.step(action)
            done = terminated or truncated
    assert marked > 0


def test_example_runs(doorkey, capsys):
    """The example runs and prints one line for each of its three settings."""
    assert doorkey.main(["--episodes", "2", "--depth", "3"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert [line.split("  ")[0] for line in lines[1:]] == [
        "shield only",
        "lookahead 3 (world model)",
        "lookahead 3 (env copies)",
    ]


@pytest.fixture(scope="module")
def corridor():
    """A factory of the corridor of the module's doctest as a shielded Gymnasium env: cells
    0..3, actions left, right, use; use picks the key at 0 and opens the door at 3."""
    gymnasium = pytest.importorskip("gymnasium")
    from ltlshield.gym import ShieldWrapper

    moves = (-1, 1, 0)

    class CorridorEnv(gymnasium.Env):
        metadata = {"render_modes": []}  # noqa: RUF012

        def __init__(self):
            self.action_space = gymnasium.spaces.Discrete(3)
            self.observation_space = gymnasium.spaces.Discrete(4)
            self.cell = 1

        def reset(self, *, seed=None, options=None):
            super().reset(seed=seed)
            self.cell = 1
            return self.cell, {}

        def step(self, action):
            self.cell = min(max(self.cell + moves[action], 0), 3)
            return self.cell, 0.0, False, False, {}

    def event(cell, action):
        return ("pick" if cell == 0 else "open" if cell == 3 else "") if action == 2 else ""

    def outcomes(cell):
        return {a: (event(cell, a), min(max(cell + moves[a], 0), 3), False) for a in range(3)}

    def make(**kwargs):
        kwargs.setdefault("model", WorldModel(outcomes, world_of=lambda env: env.cell))
        label = kwargs.pop("label", lambda env, action: event(env.cell, action))
        return ShieldWrapper(CorridorEnv(), ["G(pick -> (X open | X X open))"], label, **kwargs)

    make.outcomes = outcomes
    return make


def test_wrapper_masks_with_the_lookahead(corridor):
    """At the key, depth 1 allows the pickup, depth 2 blocks it as (LOOKAHEAD,); both forms of
    model agree, and the agent is never cornered walking to the door after all."""
    near = corridor(lookahead=1)
    near.reset(seed=0)
    _, _, _, _, info = near.step(0)  # to the key
    assert info["action_mask"].tolist() == [1, 1, 1] and near.blocked() == {}
    for model in (None, EnvCopies(lambda env, a: "pick" if env.cell == 0 and a == 2 else "")):
        kwargs = {} if model is None else {"model": model}
        far = corridor(lookahead=2, **kwargs)
        far.reset(seed=0)
        _, _, _, _, info = far.step(0)
        assert info["action_mask"].tolist() == [1, 1, 0]
        assert far.blocked() == {2: (LOOKAHEAD,)}
        assert far.lookahead is not None and far.lookahead.depth == 2


@pytest.mark.parametrize(
    ("kwargs", "error", "message"),
    [
        ({"lookahead": -1}, ValueError, "lookahead must be an int >= 0, got -1"),
        ({"lookahead": 2, "model": None}, ValueError,
         "lookahead needs a model of what actions cause: model=WorldModel(...) or "
         "model=EnvCopies(label)"),
        ({}, ValueError, "model is only used with lookahead >= 1"),
        ({"lookahead": 1, "model": "copies"}, TypeError,
         "model must be a WorldModel or EnvCopies, got 'copies'"),
        ({"lookahead": 1, "model": WorldModel(len)}, ValueError,
         "a WorldModel in ShieldWrapper needs world_of, the world value of the env: "
         "WorldModel(outcomes, world_of=...)"),
    ],
)  # fmt: skip
def test_wrapper_rejects_bad_lookahead_options(corridor, kwargs, error, message):
    """The wrapper's lookahead options are validated with a message naming the option."""
    with pytest.raises(error) as caught:
        corridor(**kwargs)
    assert str(caught.value) == message


def test_wrapper_rejects_a_model_that_disagrees_with_label(corridor):
    """A model that leaves out an action, or gives one an event that moves the shield otherwise
    than label's, is a WorldModelError at reset."""
    partial = WorldModel(lambda cell: {0: ("", cell, False)}, world_of=lambda env: env.cell)
    with pytest.raises(WorldModelError, match=r"^the model offers no outcome for action 1 in "):
        corridor(lookahead=1, model=partial).reset(seed=0)
    wrong = corridor(lookahead=1, label=lambda env, action: "pick" if action == 2 else "")
    with pytest.raises(WorldModelError) as caught:
        wrong.reset(seed=0)
    assert str(caught.value) == (
        "the model and label disagree about action 2: the model says '', label says 'pick'; "
        "make them agree"
    )
