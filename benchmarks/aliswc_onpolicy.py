"""Imitation on the policy's own states: can the network learn where greedy+ should deviate?

The shipped network learned from the rollout expert's states, where greedy+'s first choice is
the expert's at 97% of decisions, plus one small DAgger round. Along greedy+'s *own* episode it
is a different picture (`benchmarks/aliswc_value_rank.py`): at 35-53% of decisions another of
its top three, followed by greedy+, finishes sooner. This asks whether those states teach the
network something that carries to instances it has not seen.

1. The shipped policy (which plays greedy+'s episodes) plays ``--instances`` training-range
   instances; every decision with a choice is labelled by the expert (greedy+'s top three,
   each followed by greedy+ to the end: the DAgger labels of training, ``dagger_fraction`` 1).
   ``--test`` more instances are labelled the same way and kept apart.
2. The network is fine-tuned on the first set with the training's imitation loss (soft labels,
   temperature 0.1, deviation weight 10) for ``--epochs`` epochs at ``--lr`` (BC's 1e-3).
3. Offline, on the held-out instances' states: the regret of the network's pick among the
   candidates, before and after, against greedy+'s first choice and a random candidate.
4. Online: greedy episodes of the fine-tuned network on ``--episodes`` fresh training-range
   instances, makespan over greedy+'s.

``--label-from X`` labels (and so trains and tests on) only the end game: the states once a share
X of the demand is delivered, where most of the rollout's gain over greedy+ lies
(``benchmarks/rollout_tail.py``).

``--hide-hints`` takes greedy+'s ranking out of the network's input (all zeros, in training
and in play), so the network must rank the candidates itself; greedy+'s first choice is still
known to the report. ``--labels FILE`` keeps the labelled states (``.npz``) and reuses them.

Run:  python benchmarks/aliswc_onpolicy.py [--instances 64] [--test 16] [--episodes 32]
      [--hide-hints] [--labels FILE] [--label-from X]
"""

from __future__ import annotations

import argparse
import copy
import dataclasses
import multiprocessing
import sys
import time
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import torch

from robosched.aliswc.data import StateBuffer
from robosched.aliswc.expert import training_seeds
from robosched.aliswc.model import action_log_prob, split_action
from robosched.aliswc.policy import DEFAULT_CHECKPOINT, AliswcPolicy, load_checkpoint
from robosched.aliswc.train import (
    TrainConfig,
    _forward,
    _worker_init,
    dagger_tasks,
    imitation_epoch,
    play_task,
)
from robosched.generate import generate_instance
from robosched.methods.greedyplus import GreedyPlus
from robosched.run import run_episode

TRAIN_SEEDS, TEST_SEEDS, PLAY_SEEDS = 5_000_000, 5_100_000, 5_200_000


def labelled_states(pool, model, seeds: list[int], label_from: float = 0.0) -> StateBuffer:  # type: ignore[no-untyped-def]
    tasks = dagger_tasks(model, seeds, shaping=10.0, fraction=1.0, tier=None, label_from=label_from)
    out = StateBuffer(model.cfg, capacity=8192)
    for res in pool.imap_unordered(play_task, tasks):
        part = StateBuffer.from_arrays(model.cfg, res["states"])
        part["episode"][:] = -1
        out.extend(part)
    return out


def pick_regrets(model, buf: StateBuffer, first_of: np.ndarray) -> dict[str, float]:  # type: ignore[no-untyped-def]
    """Mean regret of the network's pick among the candidates, of greedy+'s first (the flat
    action ``first_of`` names per state), of a random candidate."""
    idx = np.arange(len(buf))
    cand = torch.from_numpy(buf["cand"].astype(np.int64))
    regret = torch.from_numpy(buf["regret"])
    has = cand >= 0
    scored = has.sum(1) > 1
    with torch.inference_mode():
        lps = []
        for chunk in np.array_split(idx, max(1, len(idx) // 512)):
            logp, _, _ = _forward(model, buf, chunk)
            c = cand[chunk]
            lps.append(
                torch.stack(
                    [
                        torch.where(
                            has[chunk, j],
                            action_log_prob(logp, split_action(c[:, j].clamp(min=0), model.cfg)),
                            -torch.inf,
                        )
                        for j in range(c.shape[1])
                    ],
                    1,
                )
            )
        lp = torch.cat(lps)
    chosen = lp.argmax(1)
    pick = regret.gather(1, chosen.unsqueeze(1)).squeeze(1)
    is_first = cand == torch.from_numpy(first_of.astype(np.int64)).unsqueeze(1)
    first = torch.where(is_first, regret, 0.0).sum(1)
    rand = (regret * has).sum(1) / has.sum(1).clamp(min=1)
    s = scored
    return {
        "states": int(s.sum()),
        "first_not_best": float((first[s] > 1e-6).float().mean()),
        "network": float(pick[s].mean()),
        "greedy_plus_first": float(first[s].mean()),
        "random": float(rand[s].mean()),
        "network_leaves_first": float((chosen[s] != is_first.float().argmax(1)[s]).float().mean()),
    }


def fine_tune(model, buf: StateBuffer, epochs: int, lr: float, seed: int):  # type: ignore[no-untyped-def]
    """A copy of ``model`` after ``epochs`` of training's own imitation epoch (its defaults:
    soft labels at T 0.1, deviation weight 10, batch 256; no returns, so no value loss)."""
    model = copy.deepcopy(model)
    opt = torch.optim.Adam(model.parameters(), lr=lr)
    rng = np.random.default_rng(seed)
    run = SimpleNamespace(cfg=TrainConfig(), state={"ret_mean": 0.0, "ret_std": 1.0})
    for epoch in range(epochs):
        stats = imitation_epoch(model, opt, buf, run, rng, f"epoch {epoch + 1}")
        print(f"  epoch {epoch + 1}: loss {stats['loss']:.4f}", file=sys.stderr, flush=True)
    return model.eval()


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--instances", type=int, default=64)
    p.add_argument("--test", type=int, default=16)
    p.add_argument("--episodes", type=int, default=32)
    p.add_argument("--epochs", type=int, default=4)
    p.add_argument("--lr", type=float, default=1e-3)
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--checkpoint", default=str(DEFAULT_CHECKPOINT))
    p.add_argument("--hide-hints", action="store_true", help="no greedy+ ranking in the input")
    p.add_argument("--labels", help=".npz file that keeps (and, if present, gives) the labels")
    p.add_argument(
        "--label-from", type=float, default=0.0, help="label only the end game (see above)"
    )
    args = p.parse_args(argv)
    torch.set_num_threads(args.workers)
    model, _ = load_checkpoint(args.checkpoint)
    ctx = multiprocessing.get_context("spawn")
    t0 = time.perf_counter()
    saved = Path(args.labels) if args.labels else None
    if saved is not None and saved.exists():
        with np.load(saved) as z:
            split = {k.partition("/")[0]: {} for k in z.files}
            for k in z.files:
                name, _, field = k.partition("/")
                split[name][field] = z[k]
        train = StateBuffer.from_arrays(model.cfg, split["train"])
        test = StateBuffer.from_arrays(model.cfg, split["test"])
    else:
        with ctx.Pool(args.workers, initializer=_worker_init) as pool:
            seeds = training_seeds(TRAIN_SEEDS, args.instances)
            train = labelled_states(pool, model, seeds, args.label_from)
            test_seeds = training_seeds(TEST_SEEDS, args.test)
            test = labelled_states(pool, model, test_seeds, args.label_from)
        if saved is not None:
            np.savez(
                saved,
                **{f"train/{k}": a for k, a in train.arrays().items()},
                **{f"test/{k}": a for k, a in test.arrays().items()},
            )
    print(f"labels: {len(train)} + {len(test)} states in {time.perf_counter() - t0:.0f} s")
    parts = [("train", train, train["hint"].argmax(1)), ("held out", test, test["hint"].argmax(1))]
    if args.hide_hints:
        for _, b, _ in parts:
            b["hint"][:] = 0
    tuned = fine_tune(model, train, args.epochs, args.lr, 0)
    if args.hide_hints:
        tuned.cfg = dataclasses.replace(tuned.cfg, hint="none")
    print(
        "| network | states | greedy+'s first not best | regret: network's pick "
        "| greedy+'s first | random | network leaves greedy+ |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|")
    for name, net in (("shipped", model), ("fine-tuned", tuned)):
        for part, buf, first in parts:
            r = pick_regrets(net, buf, first)
            print(
                f"| {name}, {part} | {r['states']} | {r['first_not_best']:.3f} "
                f"| {r['network']:.3f} | {r['greedy_plus_first']:.3f} | {r['random']:.3f} "
                f"| {r['network_leaves_first']:.3f} |",
                flush=True,
            )
    torch.set_num_threads(1)
    policy = AliswcPolicy(tuned)
    ratios = []
    for s in training_seeds(PLAY_SEEDS, args.episodes):
        inst = generate_instance(s, None)
        ratios.append(policy.play(inst).makespan / run_episode(inst, GreedyPlus()).makespan)
    r = np.array(ratios)
    print(
        f"fine-tuned, {len(r)} fresh episodes: makespan / greedy+ {r.mean():.4f} "
        f"± {r.std(ddof=1) / np.sqrt(len(r)):.4f} (min {r.min():.3f}, max {r.max():.3f}); "
        f"{time.perf_counter() - t0:.0f} s in all"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
