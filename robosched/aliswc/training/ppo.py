"""Phase 4, PPO: the network improves on its own episodes (the paper's algorithm, section 8).

One update, top to bottom:

1. **Rollouts.** ``envs`` envs of a vector env play fresh training-range instances, the
   network sampling for all of them in one forward pass per step
   (:mod:`~robosched.aliswc.training.collect`), until ``ppo_steps`` choice states are held
   (whole episodes, one per env at least); a state keeps the reward until the next choice
   (the env's progress shaping, ``shaping``, included), the action's log-probability and the
   value the network predicted.
2. **Advantages.** GAE over each episode's choice states (``gamma``, ``gae_lambda``), on values
   brought back to reward units; the returns feed a slow running estimate of their mean and
   spread, which normalises the value targets; advantages are normalised per batch.
3. **Optimisation.** ``epochs`` passes of minibatches (``minibatch``, grouped by instance size)
   over the clipped surrogate (``clip``), the value loss (``vf_coef``) and the entropy bonus
   (``ent_coef``), the gradient norm clipped to ``max_grad_norm``.
4. **Schedule.** The learning rate decays linearly from ``lr`` to ``lr_final`` over
   ``lr_decay_updates`` updates; every ``checkpoint_every`` updates (and after the last) the
   network is validated and checkpointed with its optimiser.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import torch
from torch import nn

from robosched.aliswc.data import StateBuffer, policy_outputs
from robosched.aliswc.model import ActorCritic, action_log_prob, entropy
from robosched.aliswc.training.collect import collect, make_envs, seed_stream
from robosched.aliswc.training.config import TrainConfig
from robosched.aliswc.training.evaluate import evaluate
from robosched.aliswc.training.run import Run, RunStateError, load_optimizer, progress
from robosched.aliswc.training.workers import Executor

__all__ = ["gae", "learning_rate", "ppo", "ppo_update", "rollouts"]

#: The first generator seed of PPO's instances (tier seeds are skipped).
PPO_SEEDS = 2_000_000


def rollouts(
    model: ActorCritic, run: Run, update: int
) -> tuple[StateBuffer, list[dict[str, Any]], int]:
    """Update ``update``'s sampled episodes, from the batched rollouts of
    :func:`~robosched.aliswc.training.collect.collect` (one forward pass per step for all
    ``--envs``): their choice states grouped by episode, the episodes' results and the number
    of choice decisions stepped."""
    cfg = run.cfg
    base = PPO_SEEDS + 100_000 * cfg.seed + 1_000 * update
    envs = make_envs(
        model.cfg,
        envs=cfg.envs,
        seeds=seed_stream(base),
        tier=cfg.tier,
        shaping=cfg.shaping,
    )
    got = collect(
        model, envs, mode="ppo", min_states=cfg.ppo_steps, seed=cfg.seed * 1_000_003 + 97 * update
    )
    return got.states, list(got.results), got.steps


def gae(buf: StateBuffer, gamma: float, lam: float) -> None:
    """Advantages (into ``adv``) over each episode's choice states: ``ret`` holds the reward
    from a state to the next choice, ``value`` the predicted value, and the episode ends after
    its last state (value 0 beyond it)."""
    ep, rew, val = buf["episode"], buf["ret"].astype(np.float64), buf["value"]
    adv = np.zeros(len(buf))
    nxt_v, acc = 0.0, 0.0
    for i in range(len(buf) - 1, -1, -1):
        if i == len(buf) - 1 or ep[i + 1] != ep[i]:
            nxt_v, acc = 0.0, 0.0
        delta = rew[i] + gamma * nxt_v - val[i]
        acc = delta + gamma * lam * acc
        adv[i] = acc
        nxt_v = val[i]
    buf["adv"][:] = adv


def ppo_update(
    model: ActorCritic,
    opt: torch.optim.Optimizer,
    buf: StateBuffer,
    run: Run,
    rng: np.random.Generator,
) -> dict[str, float]:
    """One PPO update on the rollouts in ``buf`` (their values normalised by the run's
    ``ret_mean`` and ``ret_std``, which it moves towards this batch's returns)."""
    cfg = run.cfg
    mean, std = run.state["ret_mean"], run.state["ret_std"]
    # values were predicted normalised: bring them to reward units for GAE
    buf["value"][:] = buf["value"] * std + mean
    gae(buf, cfg.gamma, cfg.gae_lambda)
    returns = buf["adv"] + buf["value"]
    _, per_episode = np.unique(buf["episode"], return_inverse=True)
    rewards = np.bincount(per_episode, weights=buf["ret"].astype(np.float64))
    episode_return = float(rewards.mean()) if len(rewards) else 0.0  # summed raw rewards
    # return normalisation: a slow running estimate; from a random network (``ret_fresh``,
    # no demonstrations' returns to start from) the first batch's own
    keep = 0.0 if run.state.pop("ret_fresh", False) else 0.9
    run.state["ret_mean"] = mean = keep * mean + (1 - keep) * float(returns.mean())
    run.state["ret_std"] = std = keep * std + (1 - keep) * float(returns.std() + 1e-6)
    if not (np.isfinite(mean) and np.isfinite(std) and std > 0):
        raise RunStateError(
            f"PPO update {run.state['ppo_update']}: the return scale is not finite and positive "
            f"(mean {mean}, std {std}); the run's state.json holds it: start the run afresh"
        )
    buf["ret"][:] = (returns - mean) / std
    adv_all = buf["adv"]
    buf["adv"][:] = (adv_all - adv_all.mean()) / (adv_all.std() + 1e-8)

    sums = dict.fromkeys(("policy_loss", "value_loss", "entropy", "clip_frac", "approx_kl"), 0.0)
    n = 0
    model.train()
    for _ in range(cfg.epochs):
        for idx in buf.buckets(cfg.minibatch, rng):
            logp, action, value = policy_outputs(model, buf, idx)
            new = action_log_prob(logp, action)
            old = buf.extra("logp", idx)
            adv = buf.extra("adv", idx)
            ratio = (new - old).exp()
            pg = -torch.min(ratio * adv, ratio.clamp(1 - cfg.clip, 1 + cfg.clip) * adv).mean()
            v_loss = ((value - buf.extra("ret", idx)) ** 2).mean()
            ent = entropy(logp).mean()
            loss = pg + cfg.vf_coef * v_loss - cfg.ent_coef * ent
            opt.zero_grad()
            loss.backward()
            nn.utils.clip_grad_norm_(model.parameters(), cfg.max_grad_norm)
            opt.step()
            with torch.no_grad():
                sums["policy_loss"] += float(pg)
                sums["value_loss"] += float(v_loss)
                sums["entropy"] += float(ent)
                sums["clip_frac"] += float(((ratio - 1).abs() > cfg.clip).float().mean())
                sums["approx_kl"] += float((old - new).mean())
            n += 1
    model.eval()
    return {"ret": episode_return, **{k: v / max(n, 1) for k, v in sums.items()}}


def learning_rate(cfg: TrainConfig, update: int) -> float:
    """The learning rate of update ``update`` (0-based): linear from ``lr`` to ``lr_final``."""
    f = min(update / max(cfg.lr_decay_updates, 1), 1.0)
    return cfg.lr + f * (cfg.lr_final - cfg.lr)


def ppo(model: ActorCritic, run: Run, ex: Executor, rng: np.random.Generator) -> None:
    """The PPO updates the run has left, then on to the scorer search."""
    cfg, st = run.cfg, run.state
    opt = torch.optim.Adam(model.parameters(), lr=cfg.lr)
    if cfg.resume and st["ppo_update"]:
        load_optimizer(run.dir / "optim.safetensors", opt)
    bar = None
    if cfg.ppo_updates:
        bar = progress(cfg.ppo_updates, "PPO", unit="update", initial=st["ppo_update"])
    while st["ppo_update"] < cfg.ppo_updates:
        u = st["ppo_update"]
        for g in opt.param_groups:
            g["lr"] = learning_rate(cfg, u)
        buf, results, steps = rollouts(model, run, u)
        stats = ppo_update(model, opt, buf, run, rng)
        st["ppo_update"] += 1
        st["env_steps"] += steps
        stats.update(
            lr=learning_rate(cfg, u),
            transitions=len(buf),
            makespan=float(np.mean([r["makespan"] for r in results])),
            success=float(np.mean([r["success"] for r in results])),
        )
        if st["ppo_update"] % cfg.checkpoint_every == 0 or st["ppo_update"] == cfg.ppo_updates:
            stats.update(evaluate(model, run, ex))
            run.checkpoint(model, opt)
        run.record(phase="ppo", update=st["ppo_update"], env_steps=st["env_steps"], **stats)
        if bar is not None:
            bar.update()
            bar.set_postfix(makespan=f"{stats['makespan']:.2f}")
    if bar is not None:
        bar.close()
    st["phase"] = "search"
    run.checkpoint(model, opt)
