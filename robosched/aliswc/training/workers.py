"""The rollouts of a training run, as tasks for worker processes.

A task is a plain dict (what a worker process receives); :func:`play_task` runs one
(:func:`play_tasks` builds the ``"play"`` ones):

- ``"demo"``: an expert episode (:func:`~robosched.aliswc.expert.expert_demonstration`);
- ``"states"``: a demonstration replayed into labelled states
  (:func:`~robosched.aliswc.training.demos.demo_states`);
- ``"scorer"``: greedy+ episodes with a candidate's constants
  (:func:`~robosched.aliswc.search.scorer_task`);
- ``"play"``: learner episodes, one decision per forward pass. Mode ``"ppo"`` samples and
  records log-probabilities and values (training's PPO runs the batched rollouts of
  :mod:`~robosched.aliswc.training.collect`; this is the per-env reference of
  ``benchmarks/bench_aliswc_train.py``), ``"dagger"`` acts greedily and asks the rollout expert
  for labels (``--teacher rollout``), ``"eval"`` acts greedily and records nothing but the
  results (validation, whose time per decision is that of a batch of one).

:class:`Executor` runs tasks in spawned processes (torch's threads do not survive a fork), or
in this process with one worker; the same tasks give the same results either way.
"""

from __future__ import annotations

import multiprocessing
import time
from collections.abc import Iterable, Sequence
from typing import Any

import numpy as np
import torch

from robosched.aliswc.config import ModelConfig
from robosched.aliswc.data import StateBuffer
from robosched.aliswc.expert import (
    Demonstration,
    best_candidate,
    candidate_scores,
    deciding_robot,
)
from robosched.aliswc.model import ActorCritic
from robosched.aliswc.policy import AliswcPolicy, with_hint
from robosched.aliswc.search import scorer_task

__all__ = ["Executor", "play_task", "play_tasks", "weights_of"]

_PLAY_MODES = ("ppo", "dagger", "eval")


def weights_of(model: ActorCritic) -> dict[str, np.ndarray]:
    """The network's weights as numpy arrays (what a task carries to a worker)."""
    return {k: v.detach().cpu().numpy().copy() for k, v in model.state_dict().items()}


def _model_from(weights: dict[str, np.ndarray], mcfg: dict[str, Any]) -> ActorCritic:
    model = ActorCritic(ModelConfig.from_dict(mcfg))
    model.load_state_dict({k: torch.from_numpy(v) for k, v in weights.items()})
    return model.eval()


def play_tasks(
    model: ActorCritic,
    *,
    mode: str,
    jobs: Iterable[tuple[int, Sequence[int]]],
    shaping: float,
    tier: str | None,
    ltl: bool = False,
    min_states: int | None = None,
    fraction: float | None = None,
) -> list[dict[str, Any]]:
    """One ``"play"`` task per ``(seed, instances)`` job, all with the network's current weights.

    ``min_states`` (mode ``"ppo"``: choice states to record) and ``fraction`` (mode
    ``"dagger"``: the share of choice states the expert labels) are given in their mode only.

    Raises:
        ValueError: an unknown mode, or ``min_states`` / ``fraction`` given or missing against
            the mode.
    """
    if mode not in _PLAY_MODES:
        raise ValueError(f"play_tasks: mode must be one of {_PLAY_MODES}, got {mode!r}")
    if (min_states is None) == (mode == "ppo"):
        raise ValueError(f"play_tasks: min_states is given in mode 'ppo' only (mode {mode!r})")
    if (fraction is None) == (mode == "dagger"):
        raise ValueError(f"play_tasks: fraction is given in mode 'dagger' only (mode {mode!r})")
    own: dict[str, Any] = {}
    if mode == "ppo":
        own["min_states"] = min_states
    if mode == "dagger":
        own["fraction"] = fraction
    w, m = weights_of(model), model.cfg.to_dict()
    return [
        {
            "kind": "play",
            "mode": mode,
            "weights": w,
            "model": m,
            "seed": seed,
            "instances": instances,
            "shaping": shaping,
            **own,
            "tier": tier,
            "ltl": ltl,
        }
        for seed, instances in jobs
    ]


def play_task(task: dict[str, Any]) -> dict[str, Any]:
    """Run one worker task (its ``kind`` says which; see the module's docstring)."""
    torch.set_num_threads(1)
    if task["kind"] == "scorer":
        return scorer_task(task)
    if task["kind"] == "demo":
        from robosched.aliswc.expert import expert_demonstration

        return {"demo": expert_demonstration(task["seed"], tier=task["tier"]).to_json()}
    if task["kind"] == "states":
        from robosched.aliswc.training.demos import demo_states

        demo = Demonstration.from_json(task["demo"])
        mcfg = ModelConfig.from_dict(task["model"])
        buf = demo_states([demo], mcfg, task["shaping"], task["tier"], episode=task["episode"])
        return {"states": buf.arrays()}
    return _play(task)


def _play(task: dict[str, Any]) -> dict[str, Any]:
    """Learner episodes on ``task["instances"]``; in mode ``"ppo"`` until ``min_states``
    choice states are recorded."""
    from robosched.generate import generate_instance

    model = _model_from(task["weights"], task["model"])
    mode = task["mode"]
    policy = AliswcPolicy(model, greedy=mode != "ppo", seed=task["seed"])
    cfg = model.cfg
    buf = StateBuffer(cfg, capacity=2048)
    rng = np.random.default_rng(task["seed"])
    results: list[dict[str, Any]] = []
    steps = 0
    for j, s in enumerate(task["instances"]):
        if mode == "ppo" and len(buf) >= task["min_states"]:
            break
        inst = generate_instance(int(s), task["tier"], ltl=task["ltl"])
        env = policy.make_env(inst)
        env.shaping = task["shaping"]
        obs, _ = env.reset(options={"instance": inst})
        done = False
        reward_acc = 0.0
        last = -1
        start = time.perf_counter()
        while not done:
            mask = obs["action_mask"]
            if mask.sum() == 1:
                action = int(np.flatnonzero(mask)[0])
            elif mode == "dagger":
                action = policy.decide(with_hint(env, obs, cfg.hint, scorer=cfg.scorer))[0]
                if rng.random() < task["fraction"]:
                    scored = candidate_scores(env.sim, deciding_robot(env))
                    label = best_candidate(scored)
                    cands = [(env.encode_action(a), sc) for a, sc in scored]
                    buf.add(obs, env.encode_action(label), episode=j, candidates=cands)
            else:
                action, logp, value = policy.decide(
                    with_hint(env, obs, cfg.hint, scorer=cfg.scorer)
                )
                if mode == "ppo":
                    if last >= 0:
                        buf["ret"][last] = reward_acc  # reward until this choice
                    last = buf.add(obs, action, episode=j, logp=logp, value=value)
                    reward_acc = 0.0
            obs, reward, done, _, info = env.step(action)
            reward_acc += reward
            steps += 1
        if mode == "ppo" and last >= 0:
            buf["ret"][last] = reward_acc
        ep = info["episode"]
        results.append(
            {
                "seed": int(s),
                "success": ep["success"],
                "makespan": ep["makespan"],
                "time": time.perf_counter() - start,
                "decisions": env.sim.decisions,
            }
        )
    return {"states": buf.arrays(), "results": results, "steps": steps}


class Executor:
    """Runs worker tasks in local processes (in this process with one worker)."""

    def __init__(self, workers: int) -> None:
        self.pool: Any = None
        if workers > 1:
            ctx = multiprocessing.get_context("spawn")  # torch's threads do not survive fork
            self.pool = ctx.Pool(workers)

    def map(self, tasks: list[dict[str, Any]]) -> Iterable[dict[str, Any]]:
        """The tasks' results, in completion order."""
        if self.pool is not None:
            yield from self.pool.imap_unordered(play_task, tasks)
        else:
            yield from map(play_task, tasks)

    def close(self) -> None:
        if self.pool is not None:
            self.pool.terminate()
