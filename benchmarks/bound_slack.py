"""Where the makespan lower bound is slack: the work LP's assumed work against real schedules'.

For each tier (no clauses) over the first ``--seeds`` tier seeds: the fleet's total trips,
useful UNLOADs, travel time and handling time in the optimum of the work LP
(:func:`robosched.bounds.work_breakdown`) and in the recorded schedules of each method
(:func:`robosched.bounds.schedule_work`), as means, with each method's ratio to the LP. A ratio
near 1 says the LP counts that kind of work about right; a large one says the bound is slack
there (or the schedules waste it). Single-threaded; rollout takes about 20 s per tier-4 episode.

Run:  python benchmarks/bound_slack.py [--seeds 3] [--tiers 1 4] [--methods greedy+ rollout]
"""

from __future__ import annotations

import argparse
import statistics

from robosched import generate_instance, tier_seeds
from robosched.bounds import WorkBreakdown, lower_bound, schedule_work, work_breakdown
from robosched.methods import get_method
from robosched.sim import Params

KINDS = ("trips", "unloads", "travel", "handling")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=3, help="tier seeds per tier (default 3)")
    ap.add_argument("--tiers", nargs="*", default=["1", "2", "3", "4"], help="tiers (1-4)")
    ap.add_argument("--methods", nargs="*", default=["greedy+", "rollout"], help="schedules")
    args = ap.parse_args(argv)
    if args.seeds < 1:
        ap.error("--seeds must be at least 1")
    params = Params()
    print(f"{args.seeds} tier seeds per tier, no clauses; fleet totals (time units), means\n")
    print(
        "| tier | work of | makespan (LP: its bound) | trips | useful UNLOADs | travel | handling "
        "| travel / LP's |"
    )
    print("|---|---|---:|---:|---:|---:|---:|---:|")
    for tier in args.tiers:
        rows: dict[str, list[WorkBreakdown]] = {"work LP": []}
        makespans: dict[str, list[float]] = {"work LP": []}
        for seed in tier_seeds(args.seeds):
            inst = generate_instance(seed, tier=tier)
            lp = work_breakdown(inst, params=params)
            if lp is None:
                ap.error("the work LP needs OR-Tools: pip install -e '.[baselines]'")
            rows["work LP"].append(lp)
            makespans["work LP"].append(
                lower_bound(inst, params=params, mip=False).parts["work_lp"]
            )
            for m in args.methods:
                res = get_method(m).solve(inst, params=params, seed=None, budget=None, record=True)
                rows.setdefault(m, []).append(schedule_work(inst, res.segments, params=params))
                makespans.setdefault(m, []).append(res.makespan)
        lp_travel = statistics.fmean(b.travel for b in rows["work LP"])
        for name, got in rows.items():
            means = [statistics.fmean(getattr(b, k) for b in got) for k in KINDS]
            span = f"{statistics.fmean(makespans[name]):.2f}" if makespans[name] else "-"
            print(
                f"| {tier} | {name} | {span} | "
                + " | ".join(f"{x:.1f}" for x in means)
                + f" | {means[2] / lp_travel:.2f} |",
                flush=True,
            )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
