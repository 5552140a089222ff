"""Phase 2, behaviour cloning: the network learns the expert's choices from its scored candidates.

The loss is a cross-entropy against soft labels over the expert's scored candidates (candidate
``c`` weighs ``exp(-regret(c) / label_temperature)``) under the masked factorised heads, with
the states where greedy+'s first choice is not the best weighted up (``deviation_weight``),
plus the value head regressed on the normalised return-to-go of the expert's episodes. DAgger
(:mod:`robosched.aliswc.training.dagger`) trains with the same epochs.
"""

from __future__ import annotations

import sys
from typing import TYPE_CHECKING

import numpy as np
import torch
from torch import nn

from robosched.aliswc.config import ModelConfig
from robosched.aliswc.data import StateBuffer, policy_outputs
from robosched.aliswc.model import ActorCritic, action_log_prob, join_actions, split_action
from robosched.aliswc.training.evaluate import checkpoint_round
from robosched.aliswc.training.run import Run, load_optimizer

if TYPE_CHECKING:
    from robosched.aliswc.training.workers import Executor

__all__ = ["behaviour_cloning", "imitation_epoch", "imitation_loss"]


def imitation_loss(
    logp: tuple[torch.Tensor, torch.Tensor, torch.Tensor],
    action: tuple[torch.Tensor, torch.Tensor, torch.Tensor],
    cand: torch.Tensor,
    regret: torch.Tensor,
    hint: torch.Tensor,
    *,
    temperature: float,
    deviation_weight: float,
    mcfg: ModelConfig,
) -> torch.Tensor:
    """Cross-entropy against soft labels over the expert's scored candidates (weight
    ``exp(-regret / temperature)``), or against the action where a state has none.

    ``cand``, ``regret`` and ``hint`` are the batch's rows of the buffer's columns of those
    names (``cand`` as int64, ``hint`` as float32).

    The states where greedy+'s first choice is not the best (under 3% of them, but they are
    all the expert knows beyond greedy+) weigh ``1 + deviation_weight``; without that the
    network learns to copy greedy+ (docs/aliswc.md)."""
    has = cand >= 0
    weight = torch.where(has, -regret / max(temperature, 1e-6), -torch.inf)
    target = torch.softmax(weight, dim=1).nan_to_num(0.0)
    soft = torch.zeros(len(cand))
    for j in range(cand.shape[1]):
        lp = action_log_prob(logp, split_action(cand[:, j].clamp(min=0), mcfg))
        soft = soft - torch.where(has[:, j], target[:, j] * lp, 0.0)
    hard = -action_log_prob(logp, action)
    # candidates are in greedy+'s order, except that an expert action outside its top k comes
    # first: the hint's top entry marks greedy+'s own choice
    top = hint.argmax(1, keepdim=True)
    top_regret = torch.where(cand == top, regret, 0.0).sum(1)
    weight_state = 1.0 + deviation_weight * (top_regret > 0.05).float()
    loss = torch.where(has[:, 0], soft, hard) * weight_state
    return loss.sum() / weight_state.sum()


def imitation_epoch(
    model: ActorCritic,
    opt: torch.optim.Optimizer,
    buf: StateBuffer,
    run: Run,
    rng: np.random.Generator,
    desc: str,
) -> dict[str, float]:
    """One epoch of cross-entropy on the expert's actions (+ value regression where the buffer
    has returns: the demonstrations)."""
    from tqdm import tqdm

    cfg = run.cfg
    mean, std = run.state["ret_mean"], run.state["ret_std"]
    batches = list(buf.buckets(cfg.batch_size, rng))
    tot = acc = vl = best = 0.0
    n = n_scored = 0
    model.train()
    for idx in tqdm(batches, desc=desc, unit="batch", file=sys.stderr, dynamic_ncols=True):
        logp, action, value = policy_outputs(model, buf, idx)
        cand = torch.from_numpy(buf["cand"][idx].astype(np.int64))
        regret = torch.from_numpy(buf["regret"][idx])
        hint = torch.from_numpy(buf["hint"][idx].astype(np.float32))
        loss = imitation_loss(
            logp,
            action,
            cand,
            regret,
            hint,
            temperature=cfg.label_temperature,
            deviation_weight=cfg.deviation_weight,
            mcfg=model.cfg,
        )
        has_ret = torch.from_numpy(buf["episode"][idx] >= 0)
        target = (buf.extra("ret", idx) - mean) / std
        v_loss = ((value - target) ** 2 * has_ret).sum() / has_ret.sum().clamp(min=1)
        opt.zero_grad()
        (loss + cfg.vf_coef * v_loss).backward()
        nn.utils.clip_grad_norm_(model.parameters(), cfg.max_grad_norm)
        opt.step()
        with torch.no_grad():
            lop, ldest, lcargo = logp
            op, dest, cargo = action
            hit = lop.argmax(1) == op
            hit &= torch.where(op == 0, ldest.argmax(1) == dest, True)
            hit &= torch.where(op == 1, lcargo.argmax(1) == cargo, True)
            pred = join_actions(lop.argmax(1), ldest.argmax(1), lcargo.argmax(1), model.cfg)
            scored = cand[:, 0] >= 0
            match = cand == pred.unsqueeze(1)
            best += float((match & (regret <= 1e-6)).any(1)[scored].float().sum())
            n_scored += int(scored.sum())
        tot += float(loss.detach()) * len(idx)
        acc += float(hit.float().sum())
        vl += float(v_loss.detach()) * len(idx)
        n += len(idx)
    model.eval()
    return {
        "loss": tot / max(n, 1),
        "accuracy": acc / max(n, 1),  # the expert's own action
        "best_candidate": best / max(n_scored, 1),  # a candidate with zero regret
        "value_loss": vl / max(n, 1),
    }


def behaviour_cloning(
    model: ActorCritic,
    run: Run,
    ex: Executor,
    imitation: StateBuffer,
    rng: np.random.Generator,
) -> None:
    """The BC epochs the run has left (validated and checkpointed after each), then on to
    DAgger with the network kept as ``after_bc``."""
    cfg, st = run.cfg, run.state
    opt = torch.optim.Adam(model.parameters(), lr=cfg.bc_lr)
    if cfg.resume and st["bc_epoch"]:
        load_optimizer(run.dir / "optim.safetensors", opt)
    while st["bc_epoch"] < cfg.bc_epochs:
        desc = f"BC epoch {st['bc_epoch'] + 1}/{cfg.bc_epochs}"
        stats = imitation_epoch(model, opt, imitation, run, rng, desc)
        st["bc_epoch"] += 1
        checkpoint_round(run, model, opt, ex, stats, phase="bc", epoch=st["bc_epoch"])
    run.finish_phase(model, opt, done="bc", next_phase="dagger")
