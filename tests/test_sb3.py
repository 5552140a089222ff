"""Tests of ltlshield.sb3: the Stable-Baselines3 callback that logs the shield's counters and
checks its masks against the training env's action space."""

from __future__ import annotations

import importlib
import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest

from tests.scripts import script_module

gymnasium = pytest.importorskip("gymnasium")
pytest.importorskip("stable_baselines3")
sb3_contrib = pytest.importorskip("sb3_contrib")

from gymnasium.spaces import Box, Discrete, MultiDiscrete  # noqa: E402
from stable_baselines3.common.callbacks import BaseCallback, CallbackList  # noqa: E402
from stable_baselines3.common.logger import (  # noqa: E402
    KVWriter,
    Logger,
    TensorBoardOutputFormat,
)
from stable_baselines3.common.vec_env import DummyVecEnv  # noqa: E402

from ltlshield.errors import ShieldError  # noqa: E402
from ltlshield.gym import ShieldWrapper  # noqa: E402
from ltlshield.sb3 import ShieldCallback, check_action_masks  # noqa: E402

MaskablePPO = sb3_contrib.MaskablePPO
EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "minigrid_maskable_ppo.py"
# action k of Walk causes the atoms in EVENTS[k]
EVENTS = ((), ("a",), ("pit",), ("a", "pit"))
RULES = {"no-pit": "G !pit", "no-aa": "G(a -> X !a)"}
FIELDS = ("blocked", "replaced", "violated")


class Walk(gymnasium.Env):
    """Four actions, each an event over a and pit (EVENTS); episodes of ``horizon`` steps."""

    metadata = {"render_modes": []}  # noqa: RUF012

    def __init__(self, horizon: int = 6) -> None:
        self.action_space = Discrete(len(EVENTS))
        self.observation_space = Box(0.0, 1.0, (1,), np.float32)
        self.horizon = horizon
        self.t = 0

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        self.t = 0
        return np.zeros(1, np.float32), {}

    def step(self, action):
        self.t += 1
        obs = np.full(1, self.t / self.horizon, np.float32)
        return obs, float(action == 1), False, self.t >= self.horizon, {}


def walk_events(env: Walk) -> list[tuple[str, ...]]:
    return list(EVENTS)


class FirstTwo(gymnasium.ActionWrapper):
    """An outer wrapper that changes the action space: Discrete(2), meaning actions 0 and 1."""

    def __init__(self, env: gymnasium.Env) -> None:
        super().__init__(env)
        self.action_space = Discrete(2)

    def action(self, action):
        return int(action)


class Capture(KVWriter):
    """A logger output that keeps every dump."""

    def __init__(self) -> None:
        self.dumps: list[dict] = []

    def write(self, key_values, key_excluded, step=0) -> None:
        self.dumps.append(dict(key_values))

    def close(self) -> None:
        pass


class Episodes(BaseCallback):
    """Collects each rollout's ended episodes' counts, as the wrappers put them in the infos."""

    def __init__(self) -> None:
        super().__init__()
        self.rollouts: list[list[dict]] = [[]]

    def _on_step(self) -> bool:
        for info in self.locals["infos"]:
            if "episode" in info["shield"]:
                self.rollouts[-1].append(info["shield"]["episode"])
        return True

    def _on_rollout_end(self) -> None:
        self.rollouts.append([])


def walk_venv(mode: str, n: int = 2) -> DummyVecEnv:
    return DummyVecEnv([lambda: ShieldWrapper(Walk(), RULES, labels=walk_events, mode=mode)] * n)


@pytest.fixture(scope="module", autouse=True)
def one_torch_thread():
    """Tiny networks train several times faster on one thread when the cores are shared."""
    import torch

    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(threads)


@pytest.fixture(scope="module", params=["enforce", "monitor"])
def trained(request, tmp_path_factory):
    """A 256-step MaskablePPO run on Walk, logging to a Capture and to TensorBoard."""
    venv = walk_venv(request.param)
    model = MaskablePPO("MlpPolicy", venv, n_steps=32, batch_size=32, n_epochs=1, seed=0)
    capture = Capture()
    folder = tmp_path_factory.mktemp("tb")
    model.set_logger(Logger(None, [capture, TensorBoardOutputFormat(str(folder))]))
    callback, spy = ShieldCallback(), Episodes()
    model.learn(256, callback=CallbackList([callback, spy]))
    model.logger.close()
    return venv, callback, spy, capture, folder


def completed(env: ShieldWrapper) -> dict:
    """Per rule, the counts of the env's ended episodes (the total minus the one under way)."""
    counts = env.counts()
    return {
        cid: tuple(getattr(t, f) - getattr(counts["episode"][cid], f) for f in FIELDS)
        for cid, t in counts["total"].items()
    }


def test_logged_totals_equal_the_wrappers_counts(trained):
    """The last dump's shield_total/<rule>/<field> is the sum over the envs of their ended
    episodes' counts, and shield_total/episodes the number of episodes that ended."""
    venv, callback, _, capture, _ = trained
    last = capture.dumps[-1]
    for cid in RULES:
        expected = [sum(completed(env)[cid][k] for env in venv.envs) for k in range(3)]
        assert [last[f"shield_total/{cid}/{f}"] for f in FIELDS] == expected
        assert tuple(getattr(callback.totals()[cid], f) for f in FIELDS) == tuple(expected)
    assert last["shield_total/episodes"] == callback.episodes == 2 * (128 // 6)


def test_logged_episode_values_are_the_means_of_the_episodes_that_ended(trained):
    """Each dump's shield/<rule>/<field> is the mean of that field over the episodes that ended
    in the rollout before it; a rollout in which none ended logs no such key."""
    _, _, spy, capture, _ = trained
    rollouts = spy.rollouts[: len(capture.dumps)]
    assert len(rollouts) == len(capture.dumps) == 256 // 64
    for episodes, dump in zip(rollouts, capture.dumps, strict=True):
        for cid in RULES:
            for f in FIELDS:
                key = f"shield/{cid}/{f}"
                if episodes:
                    mean = np.mean([getattr(e[cid], f) for e in episodes])
                    assert dump[key] == pytest.approx(mean)
                else:
                    assert key not in dump


def test_counts_show_the_mode(trained):
    """Enforcing, nothing is violated and blocked actions were masked (not replaced); in monitor
    mode the random early policy breaks both rules, and nothing is replaced."""
    venv, callback, _, _, _ = trained
    totals = callback.totals()
    assert all(totals[cid].replaced == 0 and totals[cid].blocked > 0 for cid in RULES)
    if venv.envs[0].mode == "enforce":
        assert all(totals[cid].violated == 0 for cid in RULES)
    else:
        assert all(totals[cid].violated > 0 for cid in RULES)


def test_counters_reach_tensorboard(trained):
    """With a TensorBoard output the shield's keys are in the event file."""
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    _, _, _, capture, folder = trained
    (events,) = folder.glob("events.out.tfevents.*")
    acc = EventAccumulator(str(events))
    acc.Reload()
    tags = set(acc.Tags()["scalars"])
    assert {f"shield_total/{cid}/{f}" for cid in RULES for f in FIELDS} <= tags
    last = acc.Scalars("shield_total/no-pit/blocked")[-1].value
    assert last == capture.dumps[-1]["shield_total/no-pit/blocked"]


def test_outer_action_wrapper_is_caught_at_training_start():
    """An ActionWrapper outside the shield makes the mask the wrong size: the callback raises a
    ShieldError saying where the shield belongs, before MaskablePPO takes a step."""
    venv = DummyVecEnv([lambda: FirstTwo(ShieldWrapper(Walk(), RULES, labels=walk_events))] * 2)
    model = MaskablePPO("MlpPolicy", venv, n_steps=8, batch_size=8, n_epochs=1, seed=0)
    with pytest.raises(
        ShieldError,
        match=r"^env 0 of the training env masks 4 actions, but its action space Discrete\(2\) "
        r"has 2: a wrapper outside ShieldWrapper changed the action space; put ShieldWrapper "
        r"outside every wrapper that changes actions",
    ):
        model.learn(16, callback=ShieldCallback())
    assert model.num_timesteps == 0


def test_outer_action_wrapper_without_the_check_fails_inside_sb3_contrib():
    """Without the callback the same stack fails deep in MaskablePPO (what the check prevents)."""
    venv = DummyVecEnv([lambda: FirstTwo(ShieldWrapper(Walk(), RULES, labels=walk_events))] * 2)
    model = MaskablePPO("MlpPolicy", venv, n_steps=8, batch_size=8, n_epochs=1, seed=0)
    with pytest.raises(RuntimeError, match=r"shape '\[2, 2\]' is invalid for input of size 8"):
        model.learn(16)


def test_action_masker_with_mask_fn_is_the_checked_alternative():
    """ActionMasker(env, mask_fn) outermost trains through a stack whose actions are the
    shield's, and refuses one whose ActionWrapper changed them, naming the wrapper."""
    from sb3_contrib.common.wrappers import ActionMasker

    from ltlshield.gym import mask_fn

    good = DummyVecEnv(
        [lambda: ActionMasker(ShieldWrapper(Walk(), RULES, labels=walk_events), mask_fn)]
    )
    model = MaskablePPO("MlpPolicy", good, n_steps=16, batch_size=16, n_epochs=1, seed=0)
    callback = ShieldCallback()
    model.learn(32, callback=callback)
    assert callback.totals()["no-pit"].violated == 0 and callback.episodes == 32 // 6
    bad = ActionMasker(FirstTwo(ShieldWrapper(Walk(), RULES, labels=walk_events)), mask_fn)
    bad.reset(seed=0)
    with pytest.raises(ShieldError, match=r"FirstTwo changed the action space; put ShieldWrapper"):
        bad.action_masks()


def test_check_accepts_multidiscrete_masks_per_dimension():
    """A MultiDiscrete shield's mask is sum(nvec) long, which the check accepts."""

    class Pair(Walk):
        def __init__(self) -> None:
            super().__init__()
            self.action_space = MultiDiscrete([2, 3])

    def pair_events(env):
        return [("pit",) if (i, j) == (1, 2) else () for i in range(2) for j in range(3)]

    venv = DummyVecEnv([lambda: ShieldWrapper(Pair(), RULES, labels=pair_events)])
    venv.reset()
    check_action_masks(venv)
    assert venv.env_method("action_masks")[0].shape == (5,)


def test_check_without_a_shield_says_to_wrap():
    """A training env without action_masks() is refused with what to do."""
    venv = DummyVecEnv([Walk])
    venv.reset()
    with pytest.raises(ShieldError, match=r"^the training env has no action_masks\(\): wrap"):
        check_action_masks(venv)


def test_callback_options_are_checked():
    """prefix must be a nonempty str without '/'; it is keyword-only."""
    with pytest.raises(ValueError, match=r"^prefix must be a nonempty str without '/', got 'a/b'$"):
        ShieldCallback(prefix="a/b")
    with pytest.raises(TypeError):
        ShieldCallback("shield")  # type: ignore[misc]


def test_missing_sb3_says_how_to_install(monkeypatch):
    """Without Stable-Baselines3, importing ltlshield.sb3 says to install the sb3 extra."""
    for name in [m for m in sys.modules if m.split(".")[0] == "stable_baselines3"]:
        monkeypatch.setitem(sys.modules, name, None)
    monkeypatch.delitem(sys.modules, "ltlshield.sb3")
    with pytest.raises(
        ImportError,
        match=r"^ltlshield.sb3 needs Stable-Baselines3, an optional extra: pip "
        r"install '\.\[sb3\]' in the ltlshield checkout",
    ):
        importlib.import_module("ltlshield.sb3")


@pytest.fixture(scope="module")
def example():
    pytest.importorskip("minigrid")
    with script_module(EXAMPLE, "minigrid_maskable_ppo") as module:
        yield module


def test_example_main_runs(example, capsys):
    """The example runs its three settings for a few steps and prints one row for each."""
    assert example.main(["--steps", "64", "--eval-episodes", "1", "--seed", "1"]) == 0
    lines = capsys.readouterr().out.splitlines()
    rows = {}
    for setting in example.SETTINGS:
        (row,) = [line for line in lines if line.startswith(setting + " ")]
        rows[setting] = row[len(setting) :].split()  # steps/s, violations, lava, episodes, ...
    assert rows["shield off"][1] == "-"
    assert rows["shield on"][1:3] == ["0", "0"]  # no violations, no lava entries
    assert rows["monitor"][1] == rows["monitor"][2]  # the counters agree with the env


@pytest.mark.slow
def test_minigrid_training_shield_on_never_violates_and_monitor_does(example):
    """Trained briefly on LavaGap, the shielded agent never enters lava while training; the
    monitored one does, and the counters agree with the env's own lava count."""
    on = example.run("shield on", steps=4096, seed=0, eval_episodes=5, tensorboard=None)
    monitor = example.run("monitor", steps=4096, seed=0, eval_episodes=5, tensorboard=None)
    assert on.shield_violations == on.lava_entries == 0
    assert monitor.shield_violations == monitor.lava_entries > 0
