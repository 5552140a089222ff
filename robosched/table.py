"""The results table that ``robosched run`` prints: one row per method, the paper's columns.

>>> from robosched.run import summarize
>>> from robosched.sim import EpisodeResult
>>> done = EpisodeResult(success=True, makespan=20.0, travel_distance=30.0, solve_time=0.01,
...                      tasks_done=15, num_tasks=15, ltl_clauses=0, ltl_satisfied=0,
...                      violations=0, decisions=100, end_time=20.0, reason="completed")
>>> print(format_table("tier 1", [summarize("greedy", [done])]))
tier 1
Method  Succ. rate  Task fini. rate  Makespan      Trav. dist.   Solv. time (s)  LTL sat.
------  ----------  ---------------  ------------  ------------  --------------  --------
greedy  100.00%     100.00%          20.00 ± 0.00  30.00 ± 0.00  0.010 ± 0.000   100.00%
1 instances; makespan and distance over successful episodes; solve time = wall seconds per episode
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from robosched.run import Summary

__all__ = ["format_table"]


def format_table(label: str, summaries: Sequence[Summary]) -> str:
    """The table of ``summaries`` under the line ``label``: rates as percentages, means ± sd
    (``-`` where there is none), then a line for each method whose episodes left clauses unmet,
    naming them, since the success rate alone does not say which goal failed."""
    head = (
        "Method",
        "Succ. rate",
        "Task fini. rate",
        "Makespan",
        "Trav. dist.",
        "Solv. time (s)",
        "LTL sat.",
    )
    rows = [
        (
            s.method,
            _pct(s.success_rate),
            _pct(s.task_completion_rate),
            _pm(s.makespan_mean, s.makespan_std),
            _pm(s.travel_distance_mean, s.travel_distance_std),
            _pm(s.solve_time_mean, s.solve_time_std, 3),
            _pct(s.ltl_satisfaction_rate),
        )
        for s in summaries
    ]
    widths = [max(len(r[i]) for r in (head, *rows)) for i in range(len(head))]
    lines = [label, "  ".join(h.ljust(w) for h, w in zip(head, widths, strict=True))]
    lines.append("  ".join("-" * w for w in widths))
    lines.extend(
        "  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)).rstrip() for r in rows
    )
    n = summaries[0].instances if summaries else 0
    lines.append(
        f"{n} instances; makespan and distance over successful episodes; "
        "solve time = wall seconds per episode"
    )
    for s in summaries:
        if s.unmet:
            counts = ", ".join(f"{name} in {k} of {s.instances}" for name, k in s.unmet)
            lines.append(f"{s.method}: clauses unmet: {counts} episodes")
    return "\n".join(lines)


def _pct(x: float) -> str:
    return "-" if math.isnan(x) else f"{100 * x:.2f}%"


def _pm(mean: float, std: float, digits: int = 2) -> str:
    return "-" if math.isnan(mean) else f"{mean:.{digits}f} ± {std:.{digits}f}"
