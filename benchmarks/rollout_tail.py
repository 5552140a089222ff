"""Where in time the rollout beats greedy+: the tail of the episode, after 90% of the tasks.

Per tier, on ``--instances`` training-range instances of the tier's sizes (seeds of their own
block, never tier seeds), one greedy+ episode and one full rollout over greedy+ (k = 3, no
budget). Reported, as means over the instances:

- the rollout's makespan as a multiple of greedy+'s;
- the time by which half and 90% of the tasks are complete, rollout over greedy+;
- the *tail*: the share of each method's makespan spent after 90% of its tasks are complete.

A second table searches only the end game (``rollout_episode(search_from=X)``: the decisions
once X of the demand is delivered), next to ``rollout-lite`` (a random 5% of the decisions),
on the same instances: makespan / greedy+'s, the share of decisions with a choice that were
searched, and the wall time as a share of the full rollout's, measured in the same run.

Run:  python benchmarks/rollout_tail.py [--instances 8] [--tiers 1 2 3 4] [--search-from 0.8 ...]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from robosched import generate_instance, run_episode
from robosched.aliswc.expert import training_seeds
from robosched.methods import GreedyPlus
from robosched.methods.rollout import LITE_SHARE, RolloutStats, rollout_episode

SEEDS = 7_770_000  # a block of training seeds no training stream or other benchmark uses


def done_by(completion_times: np.ndarray, share: float) -> float:
    """The time by which ``share`` of the tasks are complete."""
    c = np.sort(completion_times)
    return float(c[max(int(np.ceil(share * len(c))) - 1, 0)])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--instances", type=int, default=8)
    ap.add_argument("--tiers", nargs="+", default=["1", "2", "3", "4"])
    ap.add_argument("--search-from", type=float, nargs="*", default=[0.7, 0.8, 0.9])
    args = ap.parse_args()
    variants = [(f"end game from {x:g}", {"search_from": x}) for x in args.search_from]
    variants.append(("rollout-lite (random 5%)", {"share": LITE_SHARE}))
    searches: list[str] = []
    print(
        "| tier | instances | rollout / greedy+ | half done, rollout / greedy+ "
        "| 90% done, rollout / greedy+ | tail share, greedy+ | tail share, rollout |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|")
    for tier in args.tiers:
        rows = []
        found: dict[str, list[tuple[float, float, float]]] = {name: [] for name, _ in variants}
        for seed in training_seeds(SEEDS + 1000 * int(tier), args.instances):
            inst = generate_instance(seed, tier)
            g = run_episode(inst, GreedyPlus())
            start = time.perf_counter()
            r = rollout_episode(inst, base=GreedyPlus(), budget=1e9)
            full_s = time.perf_counter() - start
            for name, kw in variants:
                stats: list[RolloutStats] = []
                start = time.perf_counter()
                v = rollout_episode(inst, base=GreedyPlus(), budget=1e9, stats=stats, **kw)
                share = stats[0].searched / max(stats[0].choices, 1)
                found[name].append(
                    (v.makespan / g.makespan, share, (time.perf_counter() - start) / full_s)
                )
            assert g.success and r.success
            cg, cr = np.asarray(g.completion_times), np.asarray(r.completion_times)
            rows.append(
                (
                    r.makespan / g.makespan,
                    done_by(cr, 0.5) / done_by(cg, 0.5),
                    done_by(cr, 0.9) / done_by(cg, 0.9),
                    1 - done_by(cg, 0.9) / g.makespan,
                    1 - done_by(cr, 0.9) / r.makespan,
                )
            )
        m = np.mean(rows, axis=0)
        print(
            f"| {tier} | {len(rows)} | {m[0]:.3f} | {m[1]:.3f} | {m[2]:.3f} | {m[3]:.3f} "
            f"| {m[4]:.3f} |",
            flush=True,
        )
        searches.append(f"| {tier} | full rollout | {m[0]:.3f} | 1 | 1 |")
        for name, vals in found.items():
            a = np.mean(vals, axis=0)
            searches.append(f"| {tier} | {name} | {a[0]:.3f} | {a[1]:.3f} | {a[2]:.3f} |")
    print()
    print("| tier | search | makespan / greedy+ | decisions searched | time / full rollout |")
    print("|---|---|---:|---:|---:|")
    print("\n".join(searches))


if __name__ == "__main__":
    main()
