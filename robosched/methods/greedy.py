"""The paper's Greedy baseline (reference problem, section 7)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from robosched.sim.masks import LOAD, MOVE, UNLOAD, Action, Mask

if TYPE_CHECKING:
    from robosched.sim import Simulator

__all__ = ["greedy"]

_UNLOAD = Action(UNLOAD)


def greedy(sim: Simulator, robot: int, mask: Mask) -> Action:
    """UNLOAD if allowed; else LOAD the lowest-index allowed type (full capacity); else MOVE to the
    nearest allowed node (ties to the lowest id). Deterministic given the decision order."""
    if mask.unload:
        return _UNLOAD
    if mask.load:
        return Action(LOAD, (mask.load & -mask.load).bit_length() - 1)
    return Action(MOVE, sim.nearest(sim.node_of(robot), mask.move))
