"""Speed of the heuristics and the rollout on tier-4 instances, side by side in one run.

Per instance (the first N tier-4 seeds, with the tier's clauses): wall seconds of one Greedy, one
greedy+ and one rollout episode (k = 3, serial and with ``workers=2``), the rollout's number of
simulated continuations and the cost of one snapshot + restore. Ratios are against Greedy's
episode in the same run. The serial and parallel rollout episodes must be identical.

Run:  python benchmarks/bench_rollout.py [--seeds N]
"""

from __future__ import annotations

import argparse
import statistics
import time

from robosched import Simulator, generate_instance, greedy, run_episode, tier_seeds
from robosched.methods import GreedyPlus
from robosched.methods.rollout import RolloutStats, rollout_episode


def _timed(fn, *args, **kwargs):
    start = time.perf_counter()
    out = fn(*args, **kwargs)
    return out, time.perf_counter() - start


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=3)
    args = ap.parse_args()
    rows = []
    for seed in tier_seeds(args.seeds):
        inst = generate_instance(seed, "4", ltl=True)
        g, tg = _timed(run_episode, inst, greedy)
        p, tp = _timed(run_episode, inst, GreedyPlus())
        stats: list[RolloutStats] = []
        r1, t1 = _timed(rollout_episode, inst, base=GreedyPlus(), budget=1e9, stats=stats)
        r2, t2 = _timed(rollout_episode, inst, base=GreedyPlus(), budget=1e9, workers=2)
        assert (r1.makespan, r1.decisions) == (r2.makespan, r2.decisions), "parallel differs"
        sim = Simulator(inst)
        robot = sim.reset()
        policy = GreedyPlus()
        for _ in range(300):
            robot = sim.step(policy(sim, robot, sim.mask))
        start = time.perf_counter()
        for _ in range(200):
            sim.restore(sim.snapshot())
        snap_us = (time.perf_counter() - start) / 200 * 1e6
        rows.append((g.makespan, p.makespan, r1.makespan, tg, tp, t1, t2, stats[0].simulations,
                     snap_us))  # fmt: skip
        print(
            f"seed {seed}: makespan greedy {g.makespan:.2f} greedy+ {p.makespan:.2f} "
            f"rollout {r1.makespan:.2f} | seconds greedy {tg:.3f} greedy+ {tp:.3f} "
            f"rollout {t1:.1f} (workers=2: {t2:.1f}) | {stats[0].simulations} continuations, "
            f"snapshot+restore {snap_us:.0f} us",
            flush=True,
        )
    mean = [statistics.fmean(c) for c in zip(*rows, strict=True)]
    print(
        f"\nmean over {len(rows)} tier-4 instances with clauses:\n"
        f"  makespan x Greedy: greedy+ {mean[1] / mean[0]:.3f}, rollout {mean[2] / mean[0]:.3f}\n"
        f"  time x Greedy: greedy+ {mean[4] / mean[3]:.2f}, rollout {mean[5] / mean[3]:.0f} "
        f"({mean[5]:.1f} s), rollout workers=2 {mean[6] / mean[3]:.0f} ({mean[6]:.1f} s, "
        f"{mean[5] / mean[6]:.2f}x faster)\n"
        f"  per continuation: {mean[5] / mean[7] * 1e3:.1f} ms; snapshot+restore {mean[8]:.0f} us"
    )


if __name__ == "__main__":
    main()
