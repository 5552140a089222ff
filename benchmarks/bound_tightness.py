"""How tight the makespan lower bounds are: bound / Greedy on the paper's tier seeds.

For tiers 1-4 (without and with their clauses) and the stress test, over the first ``--seeds``
tier seeds: the mean of each part of :func:`robosched.bounds.lower_bound`, the mean combined
bound, the mean Greedy makespan, the mean per-instance ratio bound / Greedy (and its range), and
the mean time to compute the bound. Every Greedy episode is also checked against the bound (a
bound above a makespan would be a bug: the script then exits 1). Single-threaded.

Run:  python benchmarks/bound_tightness.py [--seeds 30] [--time-limit 5] [--no-mip]
"""

from __future__ import annotations

import argparse
import statistics
import sys

from robosched import generate_instance, tier_seeds
from robosched.bounds import lower_bound
from robosched.methods.greedy import greedy
from robosched.run import run_episode

SETTINGS = [(t, ltl) for ltl in (False, True) for t in ("1", "2", "3", "4")] + [("stress", True)]
PARTS = ("earliest", "work_lp", "work_pure", "mip")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=30, help="tier seeds per setting (default 30)")
    ap.add_argument("--time-limit", type=float, default=5.0, help="MIP seconds (default 5)")
    ap.add_argument("--no-mip", action="store_true", help="skip the MIP part")
    ap.add_argument("--tiers", nargs="*", default=None, help="only these tiers (1-4, stress)")
    args = ap.parse_args(argv)
    if args.seeds < 1:
        ap.error("--seeds must be at least 1")
    seeds = tier_seeds(args.seeds)
    print(
        f"{args.seeds} tier seeds per row; MIP "
        + ("off" if args.no_mip else f"{args.time_limit:g} s")
        + "; times in simulator time units, computation in wall seconds\n"
    )
    print(
        "| tier | clauses | earliest | work LP | MIP | bound | Greedy | bound / Greedy (min-max) "
        "| bound time (s) | MIP optimal |"
    )
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    bad = 0
    for tier, ltl in SETTINGS:
        if args.tiers and tier not in args.tiers:
            continue
        parts: dict[str, list[float]] = {p: [] for p in PARTS}
        values, makespans, ratios, secs, optimal = [], [], [], [], 0
        for s in seeds:
            inst = generate_instance(s, tier=tier, ltl=ltl)
            b = lower_bound(inst, time_limit=args.time_limit, mip=not args.no_mip)
            res = run_episode(inst, greedy)
            for name, v in b.parts.items():
                parts[name].append(v)
            values.append(b.value)
            secs.append(b.seconds)
            optimal += b.mip_optimal
            if res.success:
                makespans.append(res.makespan)
                ratios.append(b.value / res.makespan)
                if b.value > res.makespan + 1e-9:
                    bad += 1
                    print(f"INVALID: tier {tier} seed {s}: {b} > {res.makespan}", file=sys.stderr)

        def mean(xs: list[float]) -> str:
            return f"{statistics.fmean(xs):.2f}" if xs else "-"

        work = parts["work_lp"] or parts["work_pure"]
        print(
            f"| {tier} | {'yes' if ltl else 'no'} | {mean(parts['earliest'])} | {mean(work)} "
            f"| {mean(parts['mip'])} | {mean(values)} | {mean(makespans)} "
            f"| {statistics.fmean(ratios):.3f} ({min(ratios):.2f}-{max(ratios):.2f}) "
            f"| {statistics.fmean(secs):.2f} | {optimal}/{len(seeds)} |",
            flush=True,
        )
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main())
