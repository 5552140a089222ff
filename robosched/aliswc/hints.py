"""greedy+'s ranking of the allowed actions, as input features of the network.

The rollout expert picks among ``greedy+``'s top three actions, so telling the network which
actions those are (and in which order) turns imitation into learning *when to deviate from
greedy+*, instead of rediscovering greedy+'s scores from the raw features. The hint of a flat
action (the env's layout) is ``1 / (1 + rank)`` for ``greedy+``'s top :data:`HINT_DEPTH` and 0
for every other action; it costs a few microseconds per decision.
"""

from __future__ import annotations

import numpy as np

from robosched.masks import LOAD, MOVE, Mask
from robosched.methods.greedyplus import GreedyPlus
from robosched.sim import Simulator

__all__ = ["HINT_DEPTH", "action_hints"]

#: How many of greedy+'s ranked actions are marked (the rollout's k).
HINT_DEPTH = 3
_BASE = GreedyPlus()


def action_hints(
    sim: Simulator, robot: int, mask: Mask, *, max_depots: int, max_tasks: int
) -> np.ndarray:
    """The hint vector (float32, the env's flat layout) of ``robot``'s decision now."""
    K = sim.num_types
    n_nodes = max_depots + max_tasks
    out = np.zeros(n_nodes + K + 1, dtype=np.float32)
    D = sim.num_depots
    for rank, a in enumerate(_BASE.ranked(sim, robot, mask)[:HINT_DEPTH]):
        if a.op == MOVE:
            i = a.arg if a.arg < D else max_depots + a.arg - D
        elif a.op == LOAD:
            i = n_nodes + a.arg
        else:
            i = n_nodes + K
        out[i] = 1.0 / (1 + rank)
    return out
