"""The ``earliest`` bound of :mod:`robosched.bounds`: each task's earliest first delivery,
propagated along the sequential clauses (the longest path of the precedence DAG).
"""

from __future__ import annotations

import math

import numpy as np

from robosched.bounds.data import Data

__all__: list[str] = []


def earliest_bound(d: Data) -> float:
    """Earliest first-delivery times, propagated along the sequential clauses."""
    p, D = d.params, d.D
    release = np.zeros(d.T)  # lower bound on each task's completion without precedence
    entry = np.zeros(d.T)  # time into the task from the closest node a carrier may come from
    for t in range(d.T):
        worst_entry = 0.0
        for k in np.flatnonzero(d.dem[t] > 0):
            rs = d.carriers(t, int(k))
            release[t] = max(release[t], min(d.first_time[r, t] for r in rs) + p.load_time)
            # a robot carrying k comes to t from a depot or a task demanding k it may visit
            best = math.inf
            for r in rs:
                origin = d.allowed[r].copy()
                origin[D:] &= d.dem[:, k] > 0
                origin[D + t] = False
                best = min(best, float(d.time[origin, D + t].min()))
            worst_entry = max(worst_entry, best)
        entry[t] = worst_entry
    completion = release.copy()
    for t in _topological(d.T, d.preds):
        for a in d.preds.get(t, ()):
            completion[t] = max(completion[t], completion[a] + entry[t])
    return float(completion.max())


def _topological(n: int, preds: dict[int, list[int]]) -> list[int]:
    order: list[int] = []
    state = [0] * n
    for root in range(n):
        stack = [(root, False)]
        while stack:
            v, done = stack.pop()
            if done:
                state[v] = 2
                order.append(v)
                continue
            if state[v]:
                continue
            state[v] = 1
            stack.append((v, True))
            stack.extend((a, False) for a in preds.get(v, ()) if not state[a])
    return order
