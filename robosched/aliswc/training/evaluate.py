"""Validation: the network's greedy episodes on instances it never trains on.

Every BC epoch, DAgger round and checkpointed PPO update is validated on the same
``--eval-episodes`` training-range instances (never tier seeds), against greedy+'s makespans
on them (computed once per run and kept in its state).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import torch

from robosched.aliswc.expert import training_seeds
from robosched.aliswc.model import ActorCritic
from robosched.aliswc.training.run import Run
from robosched.aliswc.training.workers import Executor, play_tasks

__all__ = ["VALID_SEEDS", "checkpoint_round", "evaluate"]

#: The first generator seed of the validation instances (tier seeds are skipped).
VALID_SEEDS = 9_000_000


def evaluate(model: ActorCritic, run: Run, ex: Executor) -> dict[str, float]:
    """Greedy episodes on the validation seeds: makespan / greedy+'s, the success rate (named
    apart from the PPO episodes' ``success`` of the same history entry) and the decision time."""
    from robosched.generate import generate_instance
    from robosched.methods.greedyplus import GreedyPlus
    from robosched.run import run_episode

    cfg = run.cfg
    seeds = training_seeds(VALID_SEEDS, cfg.eval_episodes)
    # greedy+'s makespans, cached per tier (a resumed run may validate on another tier)
    ref = run.state.setdefault("valid_greedy_plus_by_tier", {}).setdefault(str(cfg.tier), {})
    for s in seeds:
        if str(s) not in ref:
            ref[str(s)] = run_episode(generate_instance(s, cfg.tier), GreedyPlus()).makespan
    chunks = [seeds[i :: cfg.workers] for i in range(cfg.workers)]
    tasks = play_tasks(
        model,
        mode="eval",
        jobs=[(i, c) for i, c in enumerate(chunks) if c],
        shaping=cfg.shaping,
        tier=cfg.tier,
    )
    res = [r for out in ex.map(tasks) for r in out["results"]]
    ratios = [r["makespan"] / ref[str(r["seed"])] for r in res]
    dec = sum(r["time"] for r in res) / max(sum(r["decisions"] for r in res), 1)
    return {
        "ratio_greedy_plus": float(np.mean(ratios)),
        "valid_success": float(np.mean([r["success"] for r in res])),
        "ms_per_decision": 1e3 * dec,
    }


def checkpoint_round(
    run: Run,
    model: ActorCritic,
    opt: torch.optim.Optimizer | None,
    ex: Executor,
    stats: dict[str, Any],
    **where: Any,
) -> None:
    """After a BC epoch or DAgger round: validate, record, checkpoint, say so."""
    stats.update(evaluate(model, run, ex))
    run.record(**where, **stats)
    run.checkpoint(model, opt)
    run.say(where["phase"], stats)
