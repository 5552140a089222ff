"""ALIS-WC checkpoints against greedy+ on validation instances, never tier seeds.

For each checkpoint, the mean makespan / greedy+'s over ``--instances`` instances at tier-2
sizes and as many at tier-4 sizes (generator seeds from ``--first``, 5,000,000 by default:
never tier seeds), with the tier's clause sets and without. The network decides alone (greedy
decisions in numpy); a failed episode counts ``t_max``.

Run:  taskset -c 1 python benchmarks/aliswc_validate.py \\
          --checkpoint robosched/aliswc/weights/aliswc --checkpoint runs/aliswc/latest
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

import numpy as np

from robosched.aliswc.policy import AliswcPolicy, load_network
from robosched.generate import generate_instance
from robosched.methods import GreedyPlus
from robosched.run import run_episode
from robosched.sim import Params


def makespan(instance, policy) -> float:
    """The episode's makespan (``t_max`` if it failed): greedy+ a policy, a network played."""
    if isinstance(policy, AliswcPolicy):
        result = policy.play(instance)
    else:
        result = run_episode(instance, policy)
    return float(result.makespan) if result.success else Params().t_max


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--checkpoint", action="append", required=True, help="a checkpoint path")
    ap.add_argument("--instances", type=int, default=30, help="instances per size (default 30)")
    ap.add_argument("--first", type=int, default=5_000_000, help="the first generator seed")
    args = ap.parse_args(argv)
    greedy_plus = GreedyPlus()
    policies = {path: AliswcPolicy(load_network(path)[0]) for path in args.checkpoint}
    print("| checkpoint | clauses | tier-2 sizes | tier-4 sizes | all |")
    print("|---|---|---:|---:|---:|")
    for ltl in (True, False):
        seeds = range(args.first, args.first + args.instances)
        cells = {tier: [generate_instance(s, tier, ltl=ltl) for s in seeds] for tier in ("2", "4")}
        base = {t: [makespan(i, greedy_plus) for i in insts] for t, insts in cells.items()}
        for path, policy in policies.items():
            ratios = {
                t: np.array([makespan(i, policy) for i in insts]) / np.array(base[t])
                for t, insts in cells.items()
            }
            both = np.concatenate(list(ratios.values()))
            print(
                f"| {path} | {'yes' if ltl else 'no'} | {ratios['2'].mean():.4f} | "
                f"{ratios['4'].mean():.4f} | {both.mean():.4f} |",
                flush=True,
            )
    return 0


if __name__ == "__main__":
    sys.exit(main())
