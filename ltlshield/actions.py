"""The actions of a Gymnasium action space, enumerated, and the masks each consumer expects.

A ``Discrete(n, start)`` space has the actions ``start .. start + n - 1``. A one-dimensional
``MultiDiscrete(nvec, start)`` space has every combination of its dimensions' values, in C order
(the last dimension fastest); a label sees each as a tuple of ints. Its masks are per dimension,
as SB3-contrib's ``MaskablePPO`` and ``MultiDiscrete.sample(mask=...)`` expect, and describe a
box inside the allowed combinations (:func:`ltlshield.box.safe_box`): whatever is sampled from
them is allowed.
"""

from __future__ import annotations

import itertools
from typing import Any

import numpy as np
from gymnasium.spaces import Discrete, MultiDiscrete, Space

from ltlshield.box import safe_box

__all__ = ["ActionSet"]

#: The most joint actions a MultiDiscrete space may have: each is labelled at every step.
MAX_ACTIONS = 4096
_INTS = (int, np.int64, np.int32, np.intp)


class ActionSet:
    """Every action of a ``Discrete`` or one-dimensional ``MultiDiscrete`` space, by index."""

    def __init__(self, space: Space[Any], *, max_actions: int = MAX_ACTIONS) -> None:
        self.space = space
        if isinstance(space, Discrete):
            self.shape: tuple[int, ...] = (int(space.n),)
            self.start: np.ndarray | int = int(space.start)
            self.actions: list[Any] = list(range(int(space.start), int(space.start + space.n)))
            self.multi = False
        elif isinstance(space, MultiDiscrete):
            if space.nvec.ndim != 1:
                raise TypeError(
                    f"a MultiDiscrete action space must be one-dimensional, got nvec of shape "
                    f"{space.nvec.shape}; flatten it with a wrapper inside the shield"
                )
            self.shape = tuple(int(n) for n in space.nvec)
            size = int(np.prod(self.shape))
            if size > max_actions:
                raise ValueError(
                    f"{space} has {size} joint actions, more than the {max_actions} the shield "
                    "labels at each step; shield a smaller space (one agent's or one robot's "
                    "choice at a time)"
                )
            self.start = np.asarray(space.start, dtype=np.int64)
            starts = [int(s) for s in self.start]
            self.actions = [
                tuple(s + v for s, v in zip(starts, combo, strict=True))
                for combo in itertools.product(*(range(n) for n in self.shape))
            ]
            self.multi = True
        else:
            raise TypeError(
                f"the shield needs a Discrete or MultiDiscrete action space, got {space}"
            )

    def __len__(self) -> int:
        return len(self.actions)

    def find(self, action: Any) -> int | None:
        """The index of ``action``, or None when it is not an action of the space."""
        if not self.multi and type(action) in _INTS:  # the common case, without space.contains
            index = int(action) - self.start  # type: ignore[operator]
            return index if 0 <= index < self.shape[0] else None
        if isinstance(action, tuple):
            action = np.asarray(action, dtype=np.int64)
        try:
            inside = bool(self.space.contains(action))
        except (TypeError, ValueError):
            return None
        return self.index(action) if inside else None

    def index(self, action: Any) -> int:
        """The index of an action of the space (which the caller checked it contains)."""
        if not self.multi:
            return int(action) - int(self.start)
        offsets = np.asarray(action, dtype=np.int64) - self.start
        return int(np.ravel_multi_index(tuple(offsets.tolist()), self.shape))

    def env_action(self, index: int) -> Any:
        """The action to give the environment: an int, or an int64 array for MultiDiscrete."""
        action = self.actions[index]
        return np.asarray(action, dtype=np.int64) if self.multi else action

    def masks(self, allowed: np.ndarray) -> tuple[np.ndarray, np.ndarray | tuple[np.ndarray, ...]]:
        """The two forms of the mask over ``allowed`` (bool, one per action): what
        ``action_masks()`` returns (bool; for ``MultiDiscrete`` the per-dimension masks of a
        box inside ``allowed``, concatenated) and what ``info["action_mask"]`` holds (the int8
        form ``space.sample(mask=...)`` takes; a tuple of per-dimension arrays)."""
        if not self.multi:
            return allowed, allowed.astype(np.int8)
        box = safe_box(allowed.reshape(self.shape))
        return np.concatenate(box), tuple(m.astype(np.int8) for m in box)

    def in_box(self, sb3_mask: np.ndarray) -> np.ndarray:
        """For ``MultiDiscrete``: which joint actions (bool, one per action) the per-dimension
        masks concatenated in ``sb3_mask`` keep."""
        if not self.multi:
            return sb3_mask
        parts = np.split(sb3_mask, np.cumsum(self.shape)[:-1])
        out = parts[0]
        for part in parts[1:]:
            out = np.logical_and.outer(out, part)
        return out.reshape(-1)
