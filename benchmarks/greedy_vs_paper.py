"""Greedy on the paper's 30 tier seeds, next to the paper's Greedy rows (Tables III-V).

Prints a markdown table (the one in docs/results.md): success, makespan and distance (mean ± std
over the 30 seeds; all episodes succeed), solve time per episode, LTL satisfaction, and our
makespan relative to the paper's.

Run:  python benchmarks/greedy_vs_paper.py
"""

from __future__ import annotations

import statistics

from robosched import generate_instance, get_method, tier_seeds
from robosched.run import evaluate

# paper, Greedy: makespan, distance (Tables III, IV, V)
PAPER = {
    ("1", False): (22.75, 32.63),
    ("2", False): (29.64, 74.42),
    ("3", False): (25.58, 98.53),
    ("4", False): (24.78, 156.57),
    ("1", True): (23.15, 36.74),
    ("2", True): (31.54, 86.51),
    ("3", True): (25.99, 109.32),
    ("4", True): (25.84, 156.57),
    ("stress", True): (29.96, 185.51),
}


def main() -> None:
    greedy = get_method("greedy")
    print(
        "| tier | clauses | success | makespan | paper | ours / paper | distance | paper "
        "| solve time (s) | LTL sat. |"
    )
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for (tier, ltl), (p_ms, p_dist) in PAPER.items():
        insts = [generate_instance(s, tier=tier, ltl=ltl) for s in tier_seeds()]
        s, _ = evaluate(greedy, insts)
        n_clauses = statistics.mean(len(i.clauses) for i in insts)
        label = "stress (4)" if tier == "stress" else tier
        print(
            f"| {label} | {n_clauses:.0f} | {100 * s.success_rate:.0f}% "
            f"| {s.makespan_mean:.2f} ± {s.makespan_std:.2f} | {p_ms:.2f} "
            f"| {s.makespan_mean / p_ms:.3f} "
            f"| {s.travel_distance_mean:.2f} ± {s.travel_distance_std:.2f} | {p_dist:.2f} "
            f"| {s.solve_time_mean:.3f} | {100 * s.ltl_satisfaction_rate:.0f}% |"
        )


if __name__ == "__main__":
    main()
