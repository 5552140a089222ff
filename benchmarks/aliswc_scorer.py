"""Does a searched hint scorer beat greedy+ outside the search's own instances?

Reads the scorer constants of ALIS-WC checkpoints (``ModelConfig.scorer``, set by the scorer
search of ``python -m robosched.aliswc.train --search-generations N``) and plays greedy+ with
them on fresh tier-sized instances (training seeds from 7,000,000 on, never tier seeds), with
and without the tier's clauses. Prints, per tier, the mean of ``makespan / greedy+'s makespan``
with its standard error (so a difference within noise reads as one), and with ``--network``
how many of the network's own episodes (which read the hints) are the scorer's.

    python benchmarks/aliswc_scorer.py runs/ship_search/latest runs/ship_search4/latest \
        --instances 30 --network
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from robosched.aliswc.expert import training_seeds
from robosched.aliswc.hints import hint_scorer
from robosched.aliswc.policy import AliswcPolicy, load_checkpoint
from robosched.generate import generate_instance
from robosched.methods.greedyplus import GreedyPlus
from robosched.run import run_episode

SEEDS = 7_000_000


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("checkpoints", nargs="+", help="checkpoint stems (NAME without suffix)")
    ap.add_argument("--instances", type=int, default=30, help="instances per tier and setting")
    ap.add_argument("--tiers", nargs="+", default=["1", "2", "3", "4"])
    ap.add_argument("--network", action="store_true", help="also play the network")
    args = ap.parse_args(argv)
    if args.instances < 2:
        ap.error("--instances must be >= 2 (a standard error needs two)")
    print("| checkpoint | clauses | tier | scorer / greedy+ | +- s.e. | network = scorer |")
    print("|---|---|---:|---:|---:|---:|")
    for ckpt in args.checkpoints:
        model, _ = load_checkpoint(ckpt)
        scorer = hint_scorer(model.cfg.scorer)
        policy = AliswcPolicy(model) if args.network else None
        print(f"<!-- {ckpt}: {scorer!r} -->", file=sys.stderr)
        for ltl in (False, True):
            for tier in args.tiers:
                ratios, same = [], 0
                for s in training_seeds(SEEDS + 1000 * int(tier), args.instances):
                    inst = generate_instance(s, tier, ltl=ltl)
                    tuned = run_episode(inst, scorer).makespan
                    ratios.append(tuned / run_episode(inst, GreedyPlus()).makespan)
                    if policy is not None:
                        same += policy.play(inst).makespan == tuned
                r = np.array(ratios)
                se = r.std(ddof=1) / math.sqrt(len(r))
                net = f"{same}/{len(r)}" if policy is not None else "-"
                print(
                    f"| {ckpt} | {'yes' if ltl else 'no'} | {tier} | {r.mean():.4f} | "
                    f"{se:.4f} | {net} |",
                    flush=True,
                )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
