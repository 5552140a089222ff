"""Phase 3, DAgger: the expert labels the states the network itself reaches.

Each round the current network plays fresh training-range instances greedily (with clause
sets under ``--dagger-clauses``); the expert
labels a share (``dagger_fraction``) of its choice states: with ``--teacher greedy+``,
greedy+'s choice, in the batched rollouts of :mod:`~robosched.aliswc.training.collect` (one
forward pass per step for all envs); with ``--teacher rollout``, the one-step lookahead over
greedy+ (:func:`~robosched.aliswc.expert.candidate_scores`), in worker processes, since it
continues each candidate from a snapshot of the episode; the labels join the imitation data
(``run_dir/dagger_states.npz``) and the network trains on the union
(:func:`~robosched.aliswc.training.imitation.imitation_epoch`). Labels carry no return, so the
value head does not train on them.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import torch

from robosched.aliswc.data import StateBuffer
from robosched.aliswc.expert import training_seeds
from robosched.aliswc.model import ActorCritic
from robosched.aliswc.training.collect import collect, make_envs, seed_stream
from robosched.aliswc.training.evaluate import checkpoint_round
from robosched.aliswc.training.imitation import imitation_epoch
from robosched.aliswc.training.run import Run, progress
from robosched.aliswc.training.workers import Executor, play_tasks

__all__ = ["dagger"]

#: The first generator seed of DAgger's instances (tier seeds are skipped).
DAGGER_SEEDS = 1_000_000


def _dagger_round(model: ActorCritic, run: Run, ex: Executor, rnd: int) -> StateBuffer:
    """Round ``rnd``'s labelled states."""
    cfg = run.cfg
    base = DAGGER_SEEDS + 10_000 * cfg.seed + 1_000 * rnd
    if cfg.teacher != "rollout":  # greedy+(c), batched: one forward pass per step for all envs
        envs = make_envs(
            model.cfg,
            envs=min(cfg.envs, cfg.dagger_episodes),
            seeds=seed_stream(base),
            tier=cfg.tier,
            ltl=cfg.dagger_clauses,
            shaping=cfg.shaping,
        )
        got = collect(
            model,
            envs,
            mode="dagger",
            episodes=cfg.dagger_episodes,
            fraction=cfg.dagger_fraction,
            seed=cfg.seed * 1_000_003 + rnd,
            teacher=cfg.teacher_constants(),
        )
        run.say(
            f"DAgger {rnd + 1} rollouts",
            {
                "labels": len(got.states),
                "makespan": float(np.mean([r["makespan"] for r in got.results])),
                "states_per_s": len(got.states) / max(got.seconds, 1e-9),
            },
        )
        return got.states
    seeds = training_seeds(base, cfg.dagger_episodes)
    # one task per instance: the network plays it greedily, the expert labels a share
    tasks = play_tasks(
        model,
        mode="dagger",
        jobs=[(1000 * rnd + i, [s]) for i, s in enumerate(seeds)],
        shaping=cfg.shaping,
        tier=cfg.tier,
        ltl=cfg.dagger_clauses,
        fraction=cfg.dagger_fraction,
    )
    out = StateBuffer(model.cfg, capacity=4096)
    bar = progress(len(tasks), f"DAgger {rnd + 1} (expert labels)")
    for res in ex.map(tasks):
        part = StateBuffer.from_arrays(model.cfg, res["states"])
        part["episode"][:] = -1  # labels only: no returns to regress
        out.extend(part)
        bar.update()
    bar.close()
    return out


def _labels_only(buf: StateBuffer) -> dict[str, np.ndarray]:
    keep = buf["episode"] < 0
    return {k: v[keep] for k, v in buf.arrays().items()}


def dagger(
    model: ActorCritic,
    run: Run,
    ex: Executor,
    imitation: StateBuffer,
    rng: np.random.Generator,
) -> None:
    """The DAgger rounds the run has left (validated and checkpointed after each), then on to
    PPO with the network kept as ``after_dagger``."""
    cfg, st = run.cfg, run.state
    opt = torch.optim.Adam(model.parameters(), lr=cfg.bc_lr * 0.3)
    while st["dagger_round"] < cfg.dagger_rounds:
        rnd = st["dagger_round"]
        labels = _dagger_round(model, run, ex, rnd)
        imitation.extend(labels)
        np.savez(run.dir / "dagger_states.npz", **_labels_only(imitation))  # type: ignore[arg-type]
        stats: dict[str, Any] = {}
        for e in range(cfg.dagger_epochs):
            stats = imitation_epoch(
                model, opt, imitation, run, rng, f"DAgger {rnd + 1} epoch {e + 1}"
            )
        st["dagger_round"] += 1
        stats["labels"] = len(labels)
        checkpoint_round(run, model, None, ex, stats, phase="dagger", round=st["dagger_round"])
    run.finish_phase(model, None, done="dagger", next_phase="ppo")
