"""The three MiniGrid cases ``bench_gym.py`` and ``profile_gym.py`` time: each environment's
rule, its ``label`` and ``labels`` functions, and the hand-written mask of the same rule (what a
careful user writes without ltlshield), which the bench checks the shield's masks against.

The rules: ``G !at(lava)`` on LavaGapS5 and LavaCrossingS9N1 (moving forward into lava is
blocked); on DoorKey-5x5, which has no lava, ``!toggle(door) W has(key)``: no toggling the door
until the key has been held, which the hand mask keeps with a flag of its own.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import gymnasium
import minigrid  # noqa: F401 (registers the MiniGrid environments)
import numpy as np
from minigrid.core.actions import Actions

LEFT, RIGHT, FORWARD, PICKUP, DROP, TOGGLE, DONE = (int(a) for a in Actions)
N_ACTIONS = len(Actions)

LAVA_RULE = "G !at(lava)"
KEY_RULE = "!toggle(door) W has(key)"
AT_LAVA, HAS_KEY, TOGGLE_DOOR = "at(lava)", "has(key)", "toggle(door)"


# -- the lava rule ------------------------------------------------------------------------------


def lava_label(env: Any, action: int) -> str:
    """``at(lava)`` when ``action`` moves the agent into lava."""
    if action == FORWARD:
        front = env.grid.get(*env.front_pos)
        if front is not None and front.type == "lava":
            return AT_LAVA
    return ""


_NO_EVENTS = ("",) * N_ACTIONS
_LAVA_AHEAD = tuple(AT_LAVA if a == FORWARD else "" for a in range(N_ACTIONS))


def lava_labels(env: Any) -> tuple[str, ...]:
    """The event of every action at once (the cell in front is looked up once)."""
    front = env.grid.get(*env.front_pos)
    return _LAVA_AHEAD if front is not None and front.type == "lava" else _NO_EVENTS


# -- the key rule -------------------------------------------------------------------------------


def holds_key(env: Any) -> bool:
    return env.carrying is not None and env.carrying.type == "key"


def key_label(env: Any, action: int) -> str:
    """``toggle(door)`` when ``action`` toggles the door in front; ``has(key)`` when the agent
    holds the key after ``action`` (it held it and did not drop it, or picks it up)."""
    held = holds_key(env)
    if action == TOGGLE:
        front = env.grid.get(*env.front_pos)
        if front is not None and front.type == "door":
            return f"{TOGGLE_DOOR}, {HAS_KEY}" if held else TOGGLE_DOOR
    elif action == PICKUP and env.carrying is None:
        front = env.grid.get(*env.front_pos)
        if front is not None and front.type == "key":
            return HAS_KEY
    elif action == DROP and held and env.grid.get(*env.front_pos) is None:
        return ""
    return HAS_KEY if held else ""


def key_labels(env: Any) -> list[str]:
    """The event of every action at once."""
    held = holds_key(env)
    front = env.grid.get(*env.front_pos)
    base = HAS_KEY if held else ""
    events = [base] * N_ACTIONS
    if front is None:
        if held:
            events[DROP] = ""
    elif front.type == "door":
        events[TOGGLE] = f"{TOGGLE_DOOR}, {HAS_KEY}" if held else TOGGLE_DOOR
    elif front.type == "key" and env.carrying is None:
        events[PICKUP] = HAS_KEY
    return events


# -- the hand-written masks ---------------------------------------------------------------------


class HandMask(gymnasium.Wrapper):
    """A mask computed by hand after each step, in ``info["action_mask"]`` and ``action_masks()``.

    Subclasses write :meth:`compute`, the int8 mask of the current state; :meth:`observe` sees
    each step's outcome first (for a rule with a memory)."""

    def __init__(self, env: gymnasium.Env) -> None:
        super().__init__(env)
        self._mask = np.ones(N_ACTIONS, dtype=np.int8)
        self._base = env.unwrapped  # looked up once, as ShieldWrapper does

    def reset(self, **kwargs: Any) -> tuple[Any, dict[str, Any]]:
        obs, info = self.env.reset(**kwargs)
        self.restart()
        self._mask = mask = self.compute(self._base)
        info["action_mask"] = mask
        return obs, info

    def step(self, action: Any) -> tuple[Any, Any, bool, bool, dict[str, Any]]:
        obs, reward, terminated, truncated, info = self.env.step(action)
        env = self._base
        self.observe(env)
        self._mask = mask = self.compute(env)
        info["action_mask"] = mask
        return obs, reward, terminated, truncated, info

    def action_masks(self) -> np.ndarray:
        return self._mask.astype(bool)

    def restart(self) -> None:
        """Forget the last episode."""

    def observe(self, env: Any) -> None:
        """Take note of the state a step led to."""

    def compute(self, env: Any) -> np.ndarray:
        raise NotImplementedError


class HandLava(HandMask):
    """``G !at(lava)``: forward is blocked when lava is in front."""

    def compute(self, env: Any) -> np.ndarray:
        mask = np.ones(N_ACTIONS, dtype=np.int8)
        front = env.grid.get(*env.front_pos)
        if front is not None and front.type == "lava":
            mask[FORWARD] = 0
        return mask


class HandKey(HandMask):
    """``!toggle(door) W has(key)``: toggle is blocked in front of the door until the agent has
    held the key (after which the rule is met for good)."""

    def restart(self) -> None:
        self.had_key = False

    def observe(self, env: Any) -> None:
        self.had_key = self.had_key or holds_key(env)

    def compute(self, env: Any) -> np.ndarray:
        mask = np.ones(N_ACTIONS, dtype=np.int8)
        if not self.had_key and not holds_key(env):
            front = env.grid.get(*env.front_pos)
            if front is not None and front.type == "door":
                mask[TOGGLE] = 0
        return mask


@dataclass(frozen=True)
class Case:
    """One environment of the bench, its rule and the three ways to label it."""

    name: str
    env_id: str
    rule: str
    label: Callable[[Any, int], str]
    labels: Callable[[Any], Sequence[str]]
    hand: type[HandMask]
    note: str = ""


CASES = (
    Case("LavaGapS5", "MiniGrid-LavaGapS5-v0", LAVA_RULE, lava_label, lava_labels, HandLava),
    Case(
        "DoorKey-5x5",
        "MiniGrid-DoorKey-5x5-v0",
        KEY_RULE,
        key_label,
        key_labels,
        HandKey,
        note="no lava in DoorKey: G !at(lava) would block nothing, so the key rule instead",
    ),
    Case(
        "LavaCrossingS9N1",
        "MiniGrid-LavaCrossingS9N1-v0",
        LAVA_RULE,
        lava_label,
        lava_labels,
        HandLava,
    ),
)
