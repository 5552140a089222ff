"""Table VI of the paper from the runs of ``benchmarks/aliswc_shaping.sh``: PPO from scratch with
the progress shaping against the sparse reward, each arm over its training seeds.

Plays every run's final checkpoint greedily on the first ``--seeds`` tier seeds of ``--tier``,
without clauses and with the tier's clause set (shield and sleep-wake), and prints one markdown
row per arm and setting: success, makespan and travel distance as the mean +- the standard
deviation over the training seeds (each seed's value a mean over the instances, as the paper),
and the makespan as a multiple of Greedy's. The ``untrained`` row is each seed's network before
its first update (the same initialisation ``train`` draws), for scale. A second table gives the
last validation each run recorded (makespan / greedy+'s, what the report plots), and the
untrained networks' on the same instances.

    python benchmarks/aliswc_shaping.py runs/t6 --arms shaped sparse --tier 1
"""

from __future__ import annotations

import argparse
import json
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
from robosched.run import run_episode


def _state(run_dir: Path) -> dict:
    return json.loads((run_dir / "state.json").read_text())


def _untrained(state: dict, seed: int) -> ActorCritic:
    """The network ``train`` starts from with a run's config (its ``state``) and ``seed``."""
    cfg = TrainConfig(**{k: v for k, v in state["config"].items() if k != "resume"})
    torch.manual_seed(seed)
    return ActorCritic(cfg.model_config()).eval()


def _last_validation(state: dict) -> float:
    """The run's last validation: makespan / greedy+'s on its validation instances."""
    return [h for h in state["history"] if "ratio_greedy_plus" in h][-1]["ratio_greedy_plus"]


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
    first = _state(root / f"{args.arms[0]}_s{args.train_seeds[0]}")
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
    # training's validation (the left panel of the report's figure), per seed: the runs' own
    # last checkpoint from their histories; the untrained networks on the same instances,
    # against the greedy+ makespans the runs cached for them
    refs = first["valid_greedy_plus_by_tier"][str(first["config"]["tier"])]
    seeds = training_seeds(VALID_SEEDS, first["config"]["eval_episodes"])
    insts = [generate_instance(s, first["config"]["tier"]) for s in seeds]
    print("\n| variant | " + " | ".join(f"seed {s}" for s in args.train_seeds) + " |")
    print("|---|" + "---:|" * len(args.train_seeds))
    for name in args.arms:
        cells = [_last_validation(_state(root / f"{name}_s{s}")) for s in args.train_seeds]
        print(f"| {name}: validation / greedy+ | " + " | ".join(f"{c:.3f}" for c in cells) + " |")
    pairs = list(zip(insts, (refs[str(seed)] for seed in seeds), strict=True))
    cells = [
        np.mean([AliswcPolicy(m).play(i).makespan / r for i, r in pairs])
        for _, m in rows["untrained"]
    ]
    print("| untrained: validation / greedy+ | " + " | ".join(f"{c:.3f}" for c in cells) + " |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
