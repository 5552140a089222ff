"""greedy+'s ranking of the allowed actions, as input features of the network.

The rollout expert picks among ``greedy+``'s top three actions, so telling the network which
actions those are turns imitation into learning *when to deviate from greedy+*, instead of
rediscovering greedy+'s scores from the raw features. The hint of a flat action (the env's
layout) is, for greedy+'s top :data:`HINT_DEPTH` and 0 for every other action:

- ``"rank"`` (what the shipped checkpoint reads): ``1 / (1 + rank)``;
- ``"margin"``: 1 for greedy+'s choice and ``0.5 * closeness`` for the others (closeness: the
  alternative's greedy+ score relative to the first choice's, 1 for a tie; near ties are where
  a lookahead pays);
- ``"none"``: all zeros, greedy+ is not consulted. The paper's observation, for PPO from
  scratch (the shaping ablation of Table VI).

The scorer is greedy+ with the constants of the checkpoint (``ModelConfig.scorer``, found by
:mod:`robosched.aliswc.search`; greedy+'s defaults when empty). It costs a few microseconds per
decision.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence

import numpy as np

from robosched.methods.greedyplus import GreedyPlus
from robosched.sim import Simulator
from robosched.sim.masks import LOAD, MOVE, Mask

__all__ = ["HINT_DEPTH", "HINT_KINDS", "action_hints", "hint_scorer"]

#: How many of greedy+'s ranked actions are marked (the rollout's k).
HINT_DEPTH = 3


@functools.lru_cache(maxsize=8)
def _scorer(constants: tuple[tuple[str, float], ...]) -> GreedyPlus:
    return GreedyPlus(**dict(constants))


def hint_scorer(constants: Sequence[tuple[str, float]] = ()) -> GreedyPlus:
    """The greedy+ whose ranking the hints show (one shared object per set of constants, so its
    per-instance cache is reused across decisions)."""
    return _scorer(tuple(sorted((str(k), float(v)) for k, v in constants)))


#: The hint kinds: ``"rank"`` (1, 1/2, 1/3 by rank), ``"margin"`` (1, then
#: ``0.5 * closeness``) and ``"none"`` (zeros: no greedy+ in the observation).
HINT_KINDS = ("rank", "margin", "none")


def action_hints(
    sim: Simulator,
    robot: int,
    mask: Mask,
    *,
    max_depots: int,
    max_tasks: int,
    kind: str = "rank",
    scorer: Sequence[tuple[str, float]] = (),
) -> np.ndarray:
    """The hint vector (float32, the env's flat layout) of ``robot``'s decision now, ranked by
    greedy+ with the constants ``scorer`` (:func:`hint_scorer`)."""
    if kind not in HINT_KINDS:
        raise ValueError(f"action_hints: kind must be one of {HINT_KINDS}, got {kind!r}")
    K = sim.num_types
    n_nodes = max_depots + max_tasks
    out = np.zeros(n_nodes + K + 1, dtype=np.float32)
    if kind == "none":
        return out
    D = sim.num_depots
    scored = hint_scorer(scorer).scored(sim, robot, mask)[:HINT_DEPTH]
    top = scored[0][1]
    for rank, (a, score) in enumerate(scored):
        if a.op == MOVE:
            i = a.arg if a.arg < D else max_depots + a.arg - D
        elif a.op == LOAD:
            i = n_nodes + a.arg
        else:
            i = n_nodes + K
        if kind == "rank":
            out[i] = 1.0 / (1 + rank)
        else:
            out[i] = 1.0 if rank == 0 else 0.5 * _closeness(score, top)
    return out


def _closeness(score: float, top: float) -> float:
    """How near an alternative's greedy+ score is to the first choice's, in [0, 1] (1: a tie).
    Scores are positive (loads, deliveries) or minus a distance (other moves)."""
    if not (math.isfinite(score) and math.isfinite(top)):
        return 0.0
    if top > 0:
        return max(0.0, min(1.0, score / top))
    if score < 0:  # both minus distances: the nearer, the closer to 1
        return max(0.0, min(1.0, top / score))
    return 1.0
