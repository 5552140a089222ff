"""ALIS-WC checkpoints of several training seeds on the paper's tier seeds (Table V by default).

Plays each checkpoint greedily on the first ``--seeds`` tier seeds of the chosen settings
(``stress``: Table V, tier 4 with 30 + 30 clauses; ``1``-``4`` with or without clauses:
Tables IV and III), beside Greedy and greedy+ on the same instances, and prints one markdown
row per checkpoint: mean makespan / Greedy's mean makespan (the ratio the bench tables give),
success and LTL satisfaction, and on how many instances the episode is greedy+'s exactly and
its own hint scorer's exactly (greedy+ with the checkpoint's ``ModelConfig.scorer``).

    python benchmarks/aliswc_seeds.py robosched/aliswc/weights/aliswc runs/seed1/latest \
        runs/seed2/latest
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from robosched.aliswc.policy import AliswcPolicy, load_checkpoint
from robosched.generate import generate_instance, tier_seeds
from robosched.methods.greedy import greedy
from robosched.methods.greedyplus import GreedyPlus
from robosched.run import run_episode

SETTINGS = {
    "stress": ("stress", True),
    "III-4": ("4", False),
    "IV-4": ("4", True),
    "III-1": ("1", False),
    "IV-1": ("1", True),
}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("checkpoints", nargs="+", help="checkpoint stems (NAME without suffix)")
    ap.add_argument("--settings", nargs="+", default=["stress"], choices=sorted(SETTINGS))
    ap.add_argument("--seeds", type=int, default=30, help="first N tier seeds")
    args = ap.parse_args(argv)
    if not 1 <= args.seeds <= 30:
        ap.error("--seeds must be between 1 and 30")
    models = {c: load_checkpoint(c)[0] for c in args.checkpoints}
    policies = {c: AliswcPolicy(m) for c, m in models.items()}
    scorers = {c: GreedyPlus(**dict(m.cfg.scorer)) for c, m in models.items()}
    print("| setting | checkpoint | makespan / Greedy | success | LTL | = greedy+ | = its scorer |")
    print("|---|---|---:|---:|---:|---:|---:|")
    for name in args.settings:
        tier, ltl = SETTINGS[name]
        insts = [generate_instance(s, tier, ltl=ltl) for s in tier_seeds(args.seeds)]
        base = [run_episode(i, greedy).makespan for i in insts]
        plus = [run_episode(i, GreedyPlus()).makespan for i in insts]
        print(f"| {name} | greedy+ | {np.mean(plus) / np.mean(base):.3f} | | | | |", flush=True)
        for ckpt, policy in policies.items():
            res = [policy.play(i) for i in insts]
            ratio = np.mean([r.makespan for r in res]) / np.mean(base)
            ok = np.mean([r.success for r in res])
            sat = np.mean([r.ltl_satisfaction_rate for r in res])
            same = sum(r.makespan == p for r, p in zip(res, plus, strict=True))
            own = sum(
                r.makespan == run_episode(i, scorers[ckpt]).makespan
                for r, i in zip(res, insts, strict=True)
            )
            n = len(res)
            cells = f"{ratio:.3f} | {ok:.0%} | {sat:.0%} | {same}/{n} | {own}/{n}"
            print(f"| {name} | {ckpt} | {cells} |", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
