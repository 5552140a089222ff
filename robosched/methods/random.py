"""A uniformly random masked policy: a sanity baseline and the property tests' adversary."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from robosched.sim.masks import Action, Mask

if TYPE_CHECKING:
    from robosched.sim import Simulator

__all__ = ["RandomPolicy"]


class RandomPolicy:
    """Picks one allowed action uniformly at random, from its own seeded generator."""

    def __init__(self, *, seed: int | None = None) -> None:
        self._rng = np.random.default_rng(seed)

    def __call__(self, sim: Simulator, robot: int, mask: Mask) -> Action:
        actions = mask.actions()
        return actions[int(self._rng.integers(len(actions)))]
