"""How much greedy+'s coordination terms (``supply``, ``rivalry``) buy, and which strengths.

``greedy+c`` is greedy+ with two terms that look at the other robots (``GreedyPlus`` docstring):
unreserved cargo in transit counts as supply for the load score, and a delivery is weighted by
how much farther the other carriers of the same type are from the task. This script chooses
their strengths and checks the choice, on training-range instances only (never tier seeds):

1. **Selection**: every pair of a grid over ``--supply`` x ``--rivalry`` plays ``--instances``
   instances per tier (tier sizes), with and without the tier's clauses. Each cell is the mean
   of makespan / greedy+'s on the same instances, +- its standard error. The pair with the best
   mean over all cells is chosen (the rule was fixed before the confirmation was run).
2. **Confirmation**: the chosen pair and greedy+ on a second, disjoint block of instances.
3. **Speed**: wall seconds per episode of both, alternating, on the confirmation instances.

Run:  python benchmarks/greedy_coord.py [--instances 100] [--tiers 1 2 3 4]
"""

from __future__ import annotations

import argparse
import itertools
import time

import numpy as np

from robosched import generate_instance, run_episode
from robosched.aliswc.expert import training_seeds
from robosched.methods import GreedyPlus

SELECT_SEEDS, CONFIRM_SEEDS = 4_400_000, 4_500_000  # blocks no training stream or bench uses


def ratios(
    seeds: list[int], tier: str, ltl: bool, policies: list[GreedyPlus]
) -> tuple[np.ndarray, np.ndarray]:
    """Per policy and instance, makespan / greedy+'s (rows: policies); and per policy the mean
    wall seconds of an episode."""
    out = np.zeros((len(policies), len(seeds)))
    secs = np.zeros(len(policies))
    base = GreedyPlus()
    for j, seed in enumerate(seeds):
        inst = generate_instance(seed, tier, ltl=ltl)
        ref = run_episode(inst, base)
        if not ref.success:
            raise RuntimeError(f"greedy+ failed on seed {seed}, tier {tier}")
        for i, pol in enumerate(policies):
            start = time.perf_counter()
            res = run_episode(inst, pol)
            secs[i] += time.perf_counter() - start
            if not res.success:
                raise RuntimeError(f"{pol!r} failed on seed {seed}, tier {tier}, clauses {ltl}")
            out[i, j] = res.makespan / ref.makespan
    return out, secs / len(seeds)


def cell(x: np.ndarray) -> str:
    return f"{x.mean():.3f} ± {x.std(ddof=1) / np.sqrt(len(x)):.3f}"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--instances", type=int, default=100)
    ap.add_argument("--tiers", nargs="+", default=["1", "2", "3", "4"])
    ap.add_argument("--supply", type=float, nargs="+", default=[0.0, 0.5, 1.0, 1.5])
    ap.add_argument("--rivalry", type=float, nargs="+", default=[0.0, 0.5, 1.0, 2.0])
    args = ap.parse_args()
    grid = [(s, r) for s, r in itertools.product(args.supply, args.rivalry) if s or r]
    policies = [GreedyPlus(supply=s, rivalry=r) for s, r in grid]
    cells = [(t, ltl) for t in args.tiers for ltl in (False, True)]
    heads = " | ".join(f"tier {t}{' +LTL' if ltl else ''}" for t, ltl in cells)
    print("Selection: makespan / greedy+'s, mean ± standard error\n")
    print(f"| supply | rivalry | {heads} | mean |")
    print("|---:|---:|" + "---:|" * (len(cells) + 1))
    found = np.zeros((len(policies), len(cells)))
    table: list[list[str]] = [[] for _ in policies]
    for c, (tier, ltl) in enumerate(cells):
        seeds = training_seeds(SELECT_SEEDS + 10_000 * int(tier), args.instances)
        x, _ = ratios(seeds, tier, ltl, policies)
        found[:, c] = x.mean(axis=1)
        for i in range(len(policies)):
            table[i].append(cell(x[i]))
    for i, (s, r) in enumerate(grid):
        print(f"| {s:g} | {r:g} | " + " | ".join(table[i]) + f" | {found[i].mean():.3f} |")
    best = int(np.argmin(found.mean(axis=1)))
    s, r = grid[best]
    print(f"\nchosen: supply {s:g}, rivalry {r:g}\n")
    print("Confirmation on a disjoint block: makespan / greedy+'s; s / episode of both\n")
    print("| tier | clauses | makespan / greedy+ | s / episode | greedy+ s / episode |")
    print("|---|---|---:|---:|---:|")
    for tier, ltl in cells:
        seeds = training_seeds(CONFIRM_SEEDS + 10_000 * int(tier), args.instances)
        x, secs = ratios(seeds, tier, ltl, [GreedyPlus(supply=s, rivalry=r), GreedyPlus()])
        print(
            f"| {tier} | {'yes' if ltl else 'no'} | {cell(x[0])} | {secs[0]:.4f} | {secs[1]:.4f} |",
            flush=True,
        )


if __name__ == "__main__":
    main()
