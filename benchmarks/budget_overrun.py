"""How well the search methods keep to ``--budget``: whole solve time over the budget.

No search method should overrun its budget by more than 5%. Wall time depends on
how loaded the machine is, so this is measured here and not in the unit tests (those check each
stopping rule on a simulated clock, ``tests/test_ga_avnr.py``).

Two sources, both printed as one row per method and budget (count, mean and worst ratio, and how
many jobs passed 1.05):

- the records of a ``robosched bench`` results file (default ``docs/bench/results.jsonl``): every
  job the benchmark ran, at the paper's budgets and at 5% of them;
- with ``--run N``, fresh solves now, on N instances per tier generated from seeds 0..N-1 (not
  the tier seeds), at ``--budget`` seconds each.

Run:  python benchmarks/budget_overrun.py [--results docs/bench/results.jsonl]
      python benchmarks/budget_overrun.py --run 3 --budget 1 --tiers 1 4
"""

from __future__ import annotations

import argparse
import statistics
from collections import defaultdict
from collections.abc import Iterable

from robosched import generate_instance
from robosched.bench import load_results
from robosched.methods import get_method
from robosched.sim import Params

SEARCHERS = ("ga", "avnr", "ortools", "rollout", "rollout-lite")
LIMIT = 1.05


def table(ratios: dict[tuple[str, float], list[float]]) -> Iterable[str]:
    yield "| method | budget (s) | jobs | mean solve / budget | worst | over 1.05 |"
    yield "|---|---:|---:|---:|---:|---:|"
    for (method, budget), got in sorted(ratios.items()):
        over = sum(r > LIMIT for r in got)
        yield (
            f"| {method} | {budget:g} | {len(got)} | {statistics.fmean(got):.4f} "
            f"| {max(got):.4f} | {over} |"
        )


def from_results(path: str) -> dict[tuple[str, float], list[float]]:
    ratios: dict[tuple[str, float], list[float]] = defaultdict(list)
    for rec in load_results(path).values():
        budget = rec.get("budget")
        if rec.get("method") in SEARCHERS and budget and "solve_time" in rec:
            ratios[(rec["method"], float(budget))].append(rec["solve_time"] / budget)
    return ratios


def fresh(
    methods: list[str], tiers: list[str], n: int, budget: float
) -> dict[tuple[str, float], list[float]]:
    ratios: dict[tuple[str, float], list[float]] = defaultdict(list)
    params = Params()
    for tier in tiers:
        for seed in range(n):
            inst = generate_instance(seed, tier=tier, ltl=True)
            for m in methods:
                res = get_method(m).solve(inst, params=params, seed=None, budget=budget)
                ratios[(f"{m} (tier {tier})", budget)].append(res.solve_time / budget)
                print(f"  tier {tier} seed {seed} {m}: {res.solve_time:.3f} s", flush=True)
    return ratios


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--results", default="docs/bench/results.jsonl", help="bench results file")
    ap.add_argument("--run", type=int, default=0, metavar="N", help="fresh instances per tier")
    ap.add_argument("--budget", type=float, default=1.0, help="seconds per fresh solve")
    ap.add_argument("--tiers", nargs="*", default=["1", "4"], help="tiers of the fresh solves")
    ap.add_argument("--methods", nargs="*", default=["ga", "avnr", "ortools"], help="searchers")
    args = ap.parse_args(argv)
    if args.run < 0 or not args.budget > 0:
        ap.error("--run must be at least 0 and --budget positive")
    if args.run:
        print(f"fresh solves, {args.budget:g} s each, clauses on:")
        print("\n".join(table(fresh(args.methods, args.tiers, args.run, args.budget))))
    else:
        ratios = from_results(args.results)
        if not ratios:
            ap.error(f"no search-method records in {args.results}; run `robosched bench` first")
        print(f"from {args.results}:")
        print("\n".join(table(ratios)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
