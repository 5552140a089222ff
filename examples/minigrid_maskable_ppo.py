"""MaskablePPO in MiniGrid LavaGap with the rule ``G !at(lava)``: shield on, off, and monitoring.

In ``MiniGrid-LavaGapS5-v0`` the agent must cross a column of lava through its one gap to reach
the goal; stepping into lava ends the episode with no reward. Three settings, each trained from
the same seed for the same number of steps:

- ``shield on``: ``ShieldWrapper(mode="enforce")``; MaskablePPO reads its ``action_masks()``, so
  "forward" into lava is never taken. :class:`~ltlshield.sb3.ShieldCallback` logs the counters
  (to TensorBoard with ``--tensorboard``).
- ``shield off``: no wrapper; MaskablePPO without masking (PPO).
- ``monitor``: ``ShieldWrapper(mode="monitor")``: all actions allowed, so it learns as ``shield
  off`` does, and the shield's counters report the violations: the fair unshielded baseline.

Every setting also counts lava entries itself (:class:`LavaCount`, on the bare env), so the
counters can be checked against the env. Each trained policy is then evaluated without any
shield (a policy that learned to avoid lava shows it there) and, for comparison, with one.

Run: ``python examples/minigrid_maskable_ppo.py [--steps N] [--seed S] [--eval-episodes N]
[--tensorboard DIR]`` (needs ``pip install '.[sb3]' minigrid``, both in the ``dev`` extra)
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import gymnasium
import minigrid  # noqa: F401 (registers the MiniGrid environments)
import torch
from minigrid.core.actions import Actions
from minigrid.wrappers import ImgObsWrapper
from sb3_contrib import MaskablePPO
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env import DummyVecEnv

from ltlshield.gym import ShieldWrapper
from ltlshield.sb3 import ShieldCallback

ENV_ID = "MiniGrid-LavaGapS5-v0"
RULES = {"no-lava": "G !at(lava)"}
SETTINGS = ("shield on", "shield off", "monitor")
N_ENVS = 4
EVAL_SEED = 1_000_000  # evaluation layouts are drawn from seeds far from the training ones


def labels(env: Any) -> list[str]:
    """The event of each of MiniGrid's 7 actions: only "forward" into a lava cell is
    ``at(lava)``; turning, picking up, dropping, toggling and "done" leave the agent in place."""
    events = [""] * len(Actions)
    cell = env.grid.get(*env.front_pos)
    if cell is not None and cell.type == "lava":
        events[Actions.forward] = "at(lava)"
    return events


class LavaCount(gymnasium.Wrapper):
    """Counts the steps that put the agent on lava (each ends its episode), read from the env
    itself, independently of any shield."""

    def __init__(self, env: gymnasium.Env) -> None:
        super().__init__(env)
        self.lava_entries = 0

    def step(self, action: Any) -> tuple[Any, Any, bool, bool, dict[str, Any]]:
        out = self.env.step(action)
        base = self.env.unwrapped
        cell = base.grid.get(*base.agent_pos)
        if cell is not None and cell.type == "lava":
            self.lava_entries += 1
        return out


def make_env(setting: str | None) -> gymnasium.Env:
    """The env of a setting (None: no shield): LavaCount on the bare env, the shield (if any)
    outside it, then the agent's 7x7 view as the observation (ImgObsWrapper, for an MLP) and
    SB3's Monitor, which change no actions."""
    env: gymnasium.Env = LavaCount(gymnasium.make(ENV_ID))
    if setting in ("shield on", "monitor"):
        mode = "enforce" if setting == "shield on" else "monitor"
        env = ShieldWrapper(env, RULES, labels=labels, mode=mode)
    return Monitor(ImgObsWrapper(env))


@dataclass(frozen=True, slots=True)
class Result:
    """One setting's measurements (the legend of :func:`table` says what each is)."""

    setting: str
    steps_per_s: float
    shield_violations: int | None  # episodes the counters say broke the rule; None: no shield
    lava_entries: int  # counted by LavaCount during training
    episodes: int  # training episodes that ended
    success: float  # evaluation without a shield
    eval_lava: int
    success_shielded: float  # evaluation with ShieldWrapper(mode="enforce")
    eval_lava_shielded: int


def train(
    setting: str, *, steps: int, seed: int, tensorboard: str | None
) -> tuple[MaskablePPO, float, ShieldCallback | None, DummyVecEnv]:
    """Train one setting; the model, steps per second, the callback (if any) and the envs."""
    shielded = setting != "shield off"
    venv = DummyVecEnv([lambda: make_env(setting if shielded else None)] * N_ENVS)
    model = MaskablePPO(
        "MlpPolicy",
        venv,
        n_steps=128,
        batch_size=128,
        n_epochs=4,
        learning_rate=1e-3,
        gamma=0.95,
        ent_coef=0.01,
        policy_kwargs={"net_arch": [64, 64], "normalize_images": False},
        tensorboard_log=tensorboard,
        seed=seed,
        device="cpu",
    )
    callback = ShieldCallback() if shielded else None
    start = time.perf_counter()
    model.learn(
        steps, callback=callback, use_masking=shielded, tb_log_name=setting.replace(" ", "_")
    )
    return model, model.num_timesteps / (time.perf_counter() - start), callback, venv


def evaluate(
    model: MaskablePPO, *, episodes: int, shield: bool, seed: int = EVAL_SEED
) -> tuple[float, int]:
    """Share of ``episodes`` that reach the goal and how many entered lava, acting greedily
    (with the shield's mask when ``shield``)."""
    env = make_env("shield on" if shield else None)
    reached = 0
    for episode in range(episodes):
        obs, _ = env.reset(seed=seed + episode)
        done = False
        while not done:
            masks = env.get_wrapper_attr("action_masks")() if shield else None
            action, _ = model.predict(obs, deterministic=True, action_masks=masks)
            obs, reward, terminated, truncated, _ = env.step(int(action))
            done = terminated or truncated
        reached += float(reward) > 0
    lava = env.get_wrapper_attr("lava_entries")
    return reached / episodes, lava


def run(
    setting: str, *, steps: int, seed: int, eval_episodes: int, tensorboard: str | None
) -> Result:
    model, rate, callback, venv = train(setting, steps=steps, seed=seed, tensorboard=tensorboard)
    lava = sum(venv.get_attr("lava_entries"))
    episodes = sum(len(m.get_episode_rewards()) for m in venv.envs)  # type: ignore[attr-defined]
    violations = None if callback is None else callback.totals()["no-lava"].violated
    success, eval_lava = evaluate(model, episodes=eval_episodes, shield=False)
    shielded, shielded_lava = evaluate(model, episodes=eval_episodes, shield=True)
    return Result(
        setting, rate, violations, lava, episodes, success, eval_lava, shielded, shielded_lava
    )


def table(results: Sequence[Result], *, eval_episodes: int) -> str:
    n = eval_episodes
    head = (
        f"{'setting':<11} {'steps/s':>8} {'violations':>10} {'lava':>6} {'episodes':>8}"
        f" | {'success':>7} {'lava':>5} | {'success':>7} {'lava':>5}\n"
        f"{'':<11} {'(train)':>8} {'(counters)':>10} {'(env)':>6} {'(train)':>8}"
        f" | {'no shield':>13} | {'with shield':>13}"
    )
    rows = [
        f"{r.setting:<11} {r.steps_per_s:>8.0f} "
        f"{'-' if r.shield_violations is None else r.shield_violations:>10} "
        f"{r.lava_entries:>6} {r.episodes:>8}"
        f" | {r.success:>7.0%} {r.eval_lava:>5} | {r.success_shielded:>7.0%} "
        f"{r.eval_lava_shielded:>5}"
        for r in results
    ]
    legend = [
        "steps/s: training env steps per second of wall time (model.learn, updates included)",
        "violations (counters): training episodes that broke the rule, from ShieldCallback",
        "  ('-': no shield to count)",
        "lava (env): training steps that put the agent on lava (each ends its episode),",
        "  counted from the env itself",
        f"success, lava: share of {n} greedy evaluation episodes (seeds {EVAL_SEED}+) that reach",
        "  the goal, and how many entered lava; 'no shield': the policy alone, 'with shield':",
        "  the same policy behind ShieldWrapper(mode='enforce')",
    ]
    return "\n".join([head, *rows, "", *legend])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--steps", type=int, default=25_000, help="training steps per setting")
    parser.add_argument("--seed", type=int, default=0, help="seed of the models and envs")
    parser.add_argument("--eval-episodes", type=int, default=50, help="evaluation episodes")
    parser.add_argument("--tensorboard", metavar="DIR", help="write TensorBoard logs to DIR")
    args = parser.parse_args(argv)
    if args.steps < 1 or args.eval_episodes < 1:
        parser.error("--steps and --eval-episodes must be >= 1")
    torch.set_num_threads(1)  # a 64x64 MLP: more threads only add overhead
    print(
        f"{ENV_ID}, rule {RULES['no-lava']}, MaskablePPO, {args.steps} steps per setting, "
        f"{N_ENVS} envs, seed {args.seed}"
    )
    results = [
        run(
            setting,
            steps=args.steps,
            seed=args.seed,
            eval_episodes=args.eval_episodes,
            tensorboard=args.tensorboard,
        )
        for setting in SETTINGS
    ]
    print(table(results, eval_episodes=args.eval_episodes))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
