"""Table VI of the paper from the runs of ``benchmarks/aliswc_shaping.sh``: PPO from scratch with
the progress shaping against the sparse reward, each arm over its training seeds.

Plays every run's final checkpoint greedily on the first ``--seeds`` tier seeds of ``--tier``,
without clauses and with the tier's clause set (shield and sleep-wake), and prints one markdown
row per arm and setting: success, makespan and travel distance as the mean +- the standard
deviation over the training seeds (each seed's value a mean over the instances, as the paper),
and the makespan as a multiple of Greedy's. The ``untrained`` row is each seed's network before
its first update (the same initialisation ``train`` draws), for scale. A second table gives each
run's makespan / greedy+'s on training's 16 validation instances (what the report plots).

    python benchmarks/aliswc_shaping.py runs/t6 --arms shaped sparse --tier 1
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import torch

from robosched.aliswc.expert import training_seeds
from robosched.aliswc.model import ActorCritic
from robosched.aliswc.policy import AliswcPolicy, load_checkpoint
from robosched.aliswc.train import VALID_SEEDS, TrainConfig
from robosched.generate import generate_instance, tier_seeds
from robosched.methods.greedy import greedy
from robosched.methods.greedyplus import GreedyPlus
from robosched.run import run_episode


def _untrained(run_dir: Path, seed: int) -> ActorCritic:
    """The network ``train`` starts from with this run's config and seed."""
    import json

    conf = json.loads((run_dir / "state.json").read_text())["config"]
    cfg = TrainConfig(**{k: v for k, v in conf.items() if k != "resume"})
    torch.manual_seed(seed)
    return ActorCritic(cfg.model_config()).eval()


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", help="the folder of the runs (ARM_sSEED each)")
    ap.add_argument("--arms", nargs="+", default=["shaped", "sparse"])
    ap.add_argument("--train-seeds", type=int, nargs="+", default=[0, 1, 2])
    ap.add_argument("--tier", default="1")
    ap.add_argument("--seeds", type=int, default=30, help="first N tier seeds")
    args = ap.parse_args(argv)
    if not 1 <= args.seeds <= 30:
        ap.error("--seeds must be between 1 and 30")
    root = Path(args.runs)
    rows: dict[str, list[tuple[int, ActorCritic]]] = {}
    for arm in args.arms:
        for s in args.train_seeds:
            d = root / f"{arm}_s{s}"
            if not (d / "latest.safetensors").exists():
                ap.error(f"{d}: no checkpoint (run benchmarks/aliswc_shaping.sh first)")
            rows.setdefault(arm, []).append((s, load_checkpoint(d / "latest")[0]))
    first = root / f"{args.arms[0]}_s{args.train_seeds[0]}"
    rows["untrained"] = [(s, _untrained(first, s)) for s in args.train_seeds]
    print("| setting | variant | seeds | success | makespan | travel distance | / Greedy |")
    print("|---|---|---:|---:|---:|---:|---:|")
    for ltl in (False, True):
        insts = [generate_instance(s, args.tier, ltl=ltl) for s in tier_seeds(args.seeds)]
        base = np.mean([run_episode(i, greedy).makespan for i in insts])
        setting = f"tier {args.tier}, {'with LTL' if ltl else 'no LTL'}"
        for name, models in rows.items():
            sr, ms, td = [], [], []
            for _, model in models:
                res = [AliswcPolicy(model).play(i) for i in insts]
                sr.append(np.mean([r.success for r in res]))
                ms.append(np.mean([r.makespan for r in res]))
                td.append(np.mean([r.travel_distance for r in res]))
            print(
                f"| {setting} | {name} | {len(models)} | {np.mean(sr):.0%} "
                f"| {np.mean(ms):.2f} ± {np.std(ms):.2f} | {np.mean(td):.2f} ± {np.std(td):.2f} "
                f"| {np.mean(ms) / base:.3f} |",
                flush=True,
            )
    # the validation instances of training (the left panel of the report's figure), per seed
    insts = [generate_instance(s, args.tier) for s in training_seeds(VALID_SEEDS, 16)]
    ref = [run_episode(i, GreedyPlus()).makespan for i in insts]
    print("\n| variant | " + " | ".join(f"seed {s}" for s in args.train_seeds) + " |")
    print("|---|" + "---:|" * len(args.train_seeds))
    for name, models in rows.items():
        cells = [
            np.mean([AliswcPolicy(m).play(i).makespan / r for i, r in zip(insts, ref, strict=True)])
            for _, m in models
        ]
        print(f"| {name}: validation / greedy+ | " + " | ".join(f"{c:.3f}" for c in cells) + " |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
