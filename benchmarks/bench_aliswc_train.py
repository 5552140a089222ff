"""ALIS-WC training throughput end to end, for a few network sizes side by side in one run.

For each tier (``--tiers``) and network size (``--sizes``, ``D:L`` for ``d_model`` D with L
encoder layers, feed-forward 2D, 4 heads) one PPO iteration of the training code runs, as
``python -m robosched.aliswc.train`` runs it, on fresh drawn instances of the tier without
clauses:

* ``batched``: the rollouts of :func:`robosched.aliswc.training.collect.collect` (mode
  ``"ppo"``): ``--envs`` envs of a ``RoboschedVectorEnv``, one sampled forward pass per step for
  all of them, one whole episode per env;
* ``per-env``: the same number of episodes in the per-env worker task
  (:func:`robosched.aliswc.training.workers.play_task`, mode ``"ppo"``, in this process: one
  decision per forward pass);
* ``update``: :func:`robosched.aliswc.training.ppo.ppo_update` on the batched rollouts
  (``TrainConfig``'s 4 epochs, minibatch 512);
* ``decision``: one tier episode played greedily by the numpy network at batch size 1
  (``AliswcPolicy``, what ``robosched run --method aliswc`` spends per decision).

The figures are transitions (choice decisions) per second of wall time. End to end is
``1 / (1 / collect + 1 / update)``: the rate of an iteration that collects and then updates on
the same transitions, with the collection batched or per env. Every number is measured in
this run, with torch and BLAS on one thread: run it on one core (``taskset -c 1``).

Run:  taskset -c 1 python benchmarks/bench_aliswc_train.py [--tiers 1 4] [--sizes 32:1 64:2]
      [--envs 16] [--json PATH]          (needs the ``rl`` extra)
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import torch

from robosched.aliswc.config import ModelConfig
from robosched.aliswc.expert import training_seeds
from robosched.aliswc.model import ActorCritic
from robosched.aliswc.policy import AliswcPolicy
from robosched.aliswc.training.collect import collect, make_envs, seed_stream
from robosched.aliswc.training.config import TrainConfig
from robosched.aliswc.training.ppo import ppo_update
from robosched.aliswc.training.run import Run
from robosched.aliswc.training.workers import play_task, play_tasks
from robosched.generate import generate_instance

#: The first generator seed of the benchmark's instances (tier seeds are skipped).
BENCH_SEEDS = 7_000_000


def _size(text: str) -> tuple[int, int]:
    try:
        d, layers = (int(x) for x in text.split(":"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"a size is D:L (d_model:layers), got {text!r}") from None
    if d < 4 or d % 4 or layers < 1:
        raise argparse.ArgumentTypeError(f"D must be a multiple of 4 and L >= 1, got {text!r}")
    return d, layers


def measure(tier: str, d: int, layers: int, envs: int, run_dir: Path) -> dict[str, Any]:
    """One row: the batched and per-env collection, the update and the decision time."""
    torch.manual_seed(0)
    mcfg = ModelConfig(d_model=d, layers=layers, ff=2 * d, hint="none")
    model = ActorCritic(mcfg).eval()
    seeds = training_seeds(BENCH_SEEDS, envs)
    vec = make_envs(mcfg, envs=envs, seeds=seed_stream(BENCH_SEEDS), tier=tier)
    # one whole episode per env: min_states 1 starts one in every env at the reset only
    got = collect(model, vec, mode="ppo", min_states=1, seed=0)
    batched = len(got.states) / got.seconds
    # the same instances, one decision per forward pass
    task = play_tasks(
        model,
        mode="ppo",
        jobs=[(0, seeds[:envs])],
        shaping=10.0,
        tier=tier,
        min_states=10**9,
    )[0]
    t0 = time.perf_counter()
    res = play_task(task)
    per_env_s = time.perf_counter() - t0
    per_env = len(res["states"]["action"]) / per_env_s
    torch.set_num_threads(1)  # play_task sets it too
    cfg = TrainConfig(run_dir=str(run_dir), seed=0, d_model=d, layers=layers, ff=2 * d)
    run = Run(cfg)
    opt = torch.optim.Adam(model.parameters(), lr=cfg.lr)
    t0 = time.perf_counter()
    ppo_update(model, opt, got.states, run, np.random.default_rng(0))
    update_s = time.perf_counter() - t0
    update = len(got.states) / update_s
    # decision time: the numpy network at batch size 1 on one tier episode
    policy = AliswcPolicy(model.eval(), greedy=True)
    inst = generate_instance(seeds[0], tier)
    t0 = time.perf_counter()
    ep = policy.play(inst)
    play_s = time.perf_counter() - t0
    return {
        "tier": tier,
        "d_model": d,
        "layers": layers,
        "parameters": sum(p.numel() for p in model.parameters()),
        "envs": envs,
        "transitions": len(got.states),
        "batched_per_s": batched,
        "per_env_per_s": per_env,
        "per_env_transitions": len(res["states"]["action"]),
        "update_per_s": update,
        "end_to_end_batched_per_s": 1 / (1 / batched + 1 / update),
        "end_to_end_per_env_per_s": 1 / (1 / per_env + 1 / update),
        "ms_per_decision": 1e3 * play_s / max(ep.decisions, 1),
    }


def table(rows: Sequence[dict[str, Any]]) -> str:
    head = (
        "| tier | d_model:layers | parameters | collect batched /s | collect per-env /s | "
        "update /s | end to end batched /s | end to end per-env /s | speed-up | ms/decision |"
    )
    out = [head, "|" + "---|" * 10]
    for r in rows:
        out.append(
            f"| {r['tier']} | {r['d_model']}:{r['layers']} | {r['parameters']:,} "
            f"| {r['batched_per_s']:,.0f} | {r['per_env_per_s']:,.0f} | {r['update_per_s']:,.0f} "
            f"| {r['end_to_end_batched_per_s']:,.0f} | {r['end_to_end_per_env_per_s']:,.0f} "
            f"| {r['end_to_end_batched_per_s'] / r['end_to_end_per_env_per_s']:.2f}x "
            f"| {r['ms_per_decision']:.2f} |"
        )
    return "\n".join(out)


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--tiers", nargs="+", default=["1", "4"], choices=["1", "2", "3", "4"])
    ap.add_argument("--sizes", nargs="+", type=_size, default=[(32, 1), (64, 1), (64, 2), (128, 1)])
    ap.add_argument("--envs", type=int, default=16, help="envs (and episodes) per measurement")
    ap.add_argument("--run-dir", default="/tmp/bench_aliswc_train", help="scratch run directory")
    ap.add_argument("--json", help="write the rows here")
    args = ap.parse_args(argv)
    if args.envs < 1:
        ap.error("--envs must be >= 1")
    torch.set_num_threads(1)
    try:
        from threadpoolctl import threadpool_limits

        threadpool_limits(1)
    except ImportError:  # numpy's BLAS keeps its threads
        pass
    # the vector env loads its compiled kernels (compiling them once after an install) on its
    # first use: not part of any row
    make_envs(ModelConfig(), envs=1, seeds=seed_stream(BENCH_SEEDS), tier=args.tiers[0]).reset()
    rows = []
    for tier in args.tiers:
        for d, layers in args.sizes:
            row = measure(tier, d, layers, args.envs, Path(args.run_dir))
            rows.append(row)
            print(
                f"tier {tier} {d}:{layers}: end to end {row['end_to_end_batched_per_s']:,.0f}/s "
                f"batched, {row['end_to_end_per_env_per_s']:,.0f}/s per env",
                file=sys.stderr,
                flush=True,
            )
    print(table(rows))
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
