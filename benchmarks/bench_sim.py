"""Simulator speed on the paper's tier-4 instances (36 robots, 100 tasks, 6 depots).

Measured side by side in one run, on the 30 tier seeds:

* Greedy episodes without clauses, with the tier's 10 clauses (5 safety + 5 sequential) and in
  the stress setting (60 clauses): wall seconds per episode, simulator construction included
  (shields, automata, distance tables), so this is what ``robosched run`` pays per instance;
* a trivial policy (the first allowed action: UNLOAD, else the lowest LOAD type, else the
  lowest-id MOVE) without clauses: decisions per second of the simulator itself, masks included.

Goals: a 10-clause episode in at most 0.05 s (the paper reports 4.08 s), the stress
setting at most 1.5x that, and at least 50,000 decisions per second.

Run:  python benchmarks/bench_sim.py [--repeats N] [--json OUT]
"""

from __future__ import annotations

import argparse
import json
import statistics
import time

from robosched import Action, Simulator, generate_instance, greedy, tier_seeds
from robosched.sim.masks import LOAD, MOVE, UNLOAD

PAPER_GREEDY_TIER4_S = 4.08  # Table IV, Greedy solving time at tier 4 with clauses


def first_allowed(sim: Simulator, robot: int, mask) -> Action:
    """The trivial policy: the first allowed action, decided with two bit operations."""
    if mask.unload:
        return Action(UNLOAD)
    if mask.load:
        return Action(LOAD, (mask.load & -mask.load).bit_length() - 1)
    return Action(MOVE, (mask.move & -mask.move).bit_length() - 1)


def run_once(inst, policy) -> tuple[float, int]:
    """Wall time of one episode, simulator construction included, and its decisions."""
    start = time.perf_counter()
    sim = Simulator(inst)
    robot = sim.reset()
    while robot is not None:
        robot = sim.step(policy(sim, robot, sim.mask))
    return time.perf_counter() - start, sim.decisions


def interleaved(sets, policies, repeats: int) -> dict[str, tuple[list[float], float]]:
    """Best-of-``repeats`` time per instance for every setting, measured side by side: each
    repeat runs every setting on instance i before moving to i + 1, so a slow spell of the
    shared machine hits all settings alike."""
    n = len(next(iter(sets.values())))
    best = {name: [float("inf")] * n for name in sets}
    decisions = {name: 0 for name in sets}
    for _ in range(repeats):
        for i in range(n):
            for name, insts in sets.items():
                t, d = run_once(insts[i], policies[name])
                best[name][i] = min(best[name][i], t)
                decisions[name] += d
    return {name: (best[name], decisions[name] / repeats / n) for name in sets}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3, help="runs per instance (best is kept)")
    ap.add_argument("--json", help="write the figures here")
    args = ap.parse_args()
    seeds = tier_seeds()
    sets = {
        "greedy, no clauses": [generate_instance(s, tier=4) for s in seeds],
        "greedy, 10 clauses": [generate_instance(s, tier=4, ltl=True) for s in seeds],
        "greedy, stress (60 clauses)": [generate_instance(s, tier="stress") for s in seeds],
    }
    sets["trivial policy, no clauses"] = sets["greedy, no clauses"]
    policies = {name: greedy for name in sets}
    policies["trivial policy, no clauses"] = first_allowed
    measured = interleaved(sets, policies, args.repeats)
    rows = {}
    for name, (times, decisions) in measured.items():
        rows[name] = {
            "episode_s_mean": statistics.fmean(times),
            "episode_s_median": statistics.median(times),
            "episode_s_max": max(times),
            "decisions_per_episode": decisions,
        }
    trivial_row = rows.pop("trivial policy, no clauses")
    trivial = trivial_row["decisions_per_episode"] / trivial_row["episode_s_mean"]
    ten = rows["greedy, 10 clauses"]["episode_s_mean"]
    stress = rows["greedy, stress (60 clauses)"]["episode_s_mean"]
    head = ("mean s", "median s", "max s", "decisions")
    print(f"{'setting (tier 4, 30 seeds)':32} {head[0]:>8} {head[1]:>9} {head[2]:>8} {head[3]:>9}")
    for name, r in rows.items():
        print(
            f"{name:32} {r['episode_s_mean']:8.4f} {r['episode_s_median']:9.4f} "
            f"{r['episode_s_max']:8.4f} {r['decisions_per_episode']:9.0f}"
        )
    print(f"stress / 10 clauses: {stress / ten:.2f}x (goal <= 1.5x of 0.05 s, i.e. <= 0.075 s)")
    print(f"paper's Greedy (4.08 s) / ours with 10 clauses: {PAPER_GREEDY_TIER4_S / ten:.0f}x")
    print(f"trivial policy, no clauses: {trivial:,.0f} decisions/s (goal >= 50,000)")
    if args.json:
        out = {
            "episodes": rows,
            "stress_over_ten_clauses": stress / ten,
            "paper_over_ours_ten_clauses": PAPER_GREEDY_TIER4_S / ten,
            "trivial_decisions_per_s": trivial,
            "repeats": args.repeats,
        }
        with open(args.json, "w", encoding="utf-8") as fh:
            json.dump(out, fh, indent=1)


if __name__ == "__main__":
    main()
