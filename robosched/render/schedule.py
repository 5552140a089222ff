"""A recorded run indexed for queries at any time (:class:`Schedule`): where each robot is, the
routes travelled so far, which tasks are done or blocked; and the arrowheads along a route.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ltlshield import SafetyClause, SequentialClause
from ltlshield.printer import to_string
from robosched.instance import Instance
from robosched.sim import EpisodeResult
from robosched.sim.masks import MOVE

__all__: list[str] = []


EPS = 1e-9


class Schedule:
    """A recorded run, indexed for queries at any time: positions, routes, task states."""

    def __init__(self, instance: Instance, result: EpisodeResult) -> None:
        self.instance = instance
        self.result = result
        self.D, self.T, self.R = instance.num_depots, instance.num_tasks, instance.num_agents
        self.xy = instance.node_positions()
        # SLEEP segments are logged when the robot wakes: order by start here
        segs = sorted(result.segments, key=lambda s: (s.start, s.end, s.robot))
        self.segments = segs
        self.by_robot: list[list[Any]] = [[] for _ in range(self.R)]
        for s in segs:
            self.by_robot[s.robot].append(s)
        self.starts = [np.array([s.start for s in rs], dtype=float) for rs in self.by_robot]
        moves = [s for s in segs if s.kind == MOVE]
        self.mv_robot = np.array([s.robot for s in moves], dtype=int)
        self.mv_start = np.array([s.start for s in moves], dtype=float)
        self.mv_end = np.array([s.end for s in moves], dtype=float)
        self.mv_a = self.xy[np.array([s.origin for s in moves], dtype=int)].reshape(-1, 2)
        self.mv_b = self.xy[np.array([s.node for s in moves], dtype=int)].reshape(-1, 2)
        self.completion = np.array(result.completion_times, dtype=float)
        self.end_time = float(result.end_time)
        self.horizon = max(self.end_time, max(s.end for s in segs))
        self.forbidden: dict[int, list[int]] = {}
        self.precedence = instance.precedences
        self.formulas: list[str] = []
        for c in instance.clauses:
            if isinstance(c, SafetyClause):
                self.forbidden.setdefault(c.node_id, []).append(c.agent_id)
            elif not isinstance(c, SequentialClause):
                self.formulas.append(to_string(c))
        D = self.D
        self.clause_tasks = sorted(
            {t for pair in self.precedence for t in pair}
            | {n - D for n in self.forbidden if n >= D}
        )

    def positions(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """Every robot's point at time ``t`` and the node it stands at (-1 while moving)."""
        xy = np.empty((self.R, 2))
        at = np.full(self.R, -1, dtype=int)
        for r in range(self.R):
            i = int(np.searchsorted(self.starts[r], t, side="right")) - 1
            if i < 0:
                at[r] = self.instance.robot_start_depot[r]
                xy[r] = self.xy[at[r]]
                continue
            s = self.by_robot[r][i]
            if s.kind == MOVE and t < s.end and s.end > s.start:
                f = (t - s.start) / (s.end - s.start)
                xy[r] = self.xy[s.origin] + f * (self.xy[s.node] - self.xy[s.origin])
            else:
                at[r] = s.node
                xy[r] = self.xy[s.node]
        return xy, at

    def routes(self, t: float | None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The moves begun by time ``t`` (all when None), cut at ``t``: ``(M, 2, 2)`` lines,
        their robots, and whether each has passed the point where its arrowhead is drawn."""
        if t is None:
            keep = np.ones(len(self.mv_start), dtype=bool)
            frac = np.ones(len(self.mv_start))
        else:
            keep = self.mv_start < t
            dur = np.maximum(self.mv_end - self.mv_start, EPS)
            frac = np.clip((t - self.mv_start) / dur, 0.0, 1.0)
        a, b, f = self.mv_a[keep], self.mv_b[keep], frac[keep]
        lines = np.stack([a, a + f[:, None] * (b - a)], axis=1)
        return lines, self.mv_robot[keep], f >= _ARROW_AT

    def done(self, t: float) -> np.ndarray:
        """Per task: completed by time ``t``."""
        with np.errstate(invalid="ignore"):
            out: np.ndarray = self.completion <= t + EPS
        return out

    def waiting(self, done: np.ndarray) -> dict[int, list[int]]:
        """Pending tasks blocked by a precedence clause, with the predecessors not done yet."""
        out: dict[int, list[int]] = {}
        for a, b in self.precedence:
            if not done[a] and not done[b]:
                out.setdefault(b, []).append(a)
        return out


#: Where along a move its arrowhead sits (off the middle, so that the two directions of an edge
#: travelled both ways do not overlap).
_ARROW_AT = 0.6


def arrowheads(a: np.ndarray, b: np.ndarray, size: float) -> np.ndarray:
    """Triangles ``(M, 3, 2)`` pointing from ``a`` to ``b``, at ``_ARROW_AT`` of the way."""
    d = b - a
    n = np.linalg.norm(d, axis=1, keepdims=True)
    u = np.divide(d, n, out=np.zeros_like(d), where=n > 0)
    v = np.stack([-u[:, 1], u[:, 0]], axis=1)
    p = a + _ARROW_AT * d
    tip = p + u * size * 0.6
    back = p - u * size * 0.4
    tri: np.ndarray = np.stack([tip, back + v * size * 0.4, back - v * size * 0.4], axis=1)
    return tri.reshape(-1, 3, 2)
