"""A deadline in MiniGrid DoorKey-5x5 that only a lookahead against the world can keep.

The rule ``G(pick(key) -> (X toggle(door) | X X toggle(door) | X X X toggle(door)))``: once the
agent picks up the key it must toggle the door within three steps. The shield alone allows every
pickup (toggling next would satisfy the rule), so a random masked agent that picks the key up far
from the door is cornered a few steps later: every action is blocked and the wrapper raises
:class:`~ltlshield.gym.AllActionsBlockedError`. With ``lookahead=3`` and a model of DoorKey the
wrapper sees that and blocks such pickups.

Two models give the same masks: :func:`doorkey_model`, a re-implementation of MiniGrid's step on
a hashable :class:`DoorKeyWorld`, and ``EnvCopies(label, key=world_of)``, deep copies of the
environment stepped for real.

Run: ``python examples/doorkey_deadline.py [--episodes N] [--seed S] [--depth K]``
(needs ``pip install minigrid``, in the ``dev`` extra)
"""

from __future__ import annotations

import argparse
import statistics
from dataclasses import dataclass
from typing import Any

import gymnasium
import minigrid  # noqa: F401 (registers the MiniGrid environments)
import numpy as np
from minigrid.core.actions import Actions
from minigrid.core.constants import COLOR_TO_IDX, DIR_TO_VEC, OBJECT_TO_IDX

from ltlshield.gym import AllActionsBlockedError, ShieldWrapper
from ltlshield.lookahead import EnvCopies, Outcome, WorldModel

ENV_ID = "MiniGrid-DoorKey-5x5-v0"
DEADLINE = "G(pick(key) -> (X toggle(door) | X X toggle(door) | X X X toggle(door)))"
DEPTH = 3  # the deadline leaves an obligation open for at most three steps
PICK, TOGGLE = "pick(key)", "toggle(door)"

EMPTY, WALL, DOOR, KEY, GOAL = (OBJECT_TO_IDX[n] for n in ("empty", "wall", "door", "key", "goal"))
OPEN, CLOSED, LOCKED = 0, 1, 2  # MiniGrid's door states
_KNOWN = {EMPTY, WALL, DOOR, KEY, GOAL}
_NO_CELL = bytes((EMPTY, 0, 0))


@dataclass(frozen=True, slots=True)
class DoorKeyWorld:
    """Everything MiniGrid's ``step`` reads in a DoorKey grid, as a hashable value.

    Attributes:
        cells: ``grid.encode()`` as bytes: ``(object, colour, state)`` of cell ``(x, y)`` at
            ``3 * (x * height + y)``.
        height: the grid's height.
        agent: the agent's ``(x, y)``.
        direction: 0 east, 1 south, 2 west, 3 north.
        carrying: ``(object, colour)`` of what the agent holds, or None.
        steps_left: steps until the episode is truncated, or None for a world without a clock
            (whose model never predicts truncation, and whose states recur, which the
            lookahead's memo and loop prune feed on).
    """

    cells: bytes
    height: int
    agent: tuple[int, int]
    direction: int
    carrying: tuple[int, int] | None
    steps_left: int | None = None

    def cell(self, x: int, y: int) -> bytes:
        i = 3 * (x * self.height + y)
        return self.cells[i : i + 3]

    def with_cell(self, x: int, y: int, value: bytes) -> bytes:
        i = 3 * (x * self.height + y)
        return self.cells[:i] + value + self.cells[i + 3 :]


def world_of(env: Any, *, clock: bool = False) -> DoorKeyWorld:
    """The :class:`DoorKeyWorld` of an unwrapped MiniGrid environment's current state; with
    ``clock``, the steps left until truncation too."""
    carrying = env.carrying
    return DoorKeyWorld(
        cells=env.grid.encode().tobytes(),
        height=env.grid.height,
        agent=(int(env.agent_pos[0]), int(env.agent_pos[1])),
        direction=int(env.agent_dir),
        carrying=None
        if carrying is None
        else (OBJECT_TO_IDX[carrying.type], COLOR_TO_IDX[carrying.color]),
        steps_left=int(env.max_steps - env.step_count) if clock else None,
    )


def outcomes(world: DoorKeyWorld) -> dict[int, Outcome]:
    """What each of the seven actions does in ``world``: MiniGrid's ``step`` for DoorKey's objects
    (the event, the next world, and whether the episode then ends)."""
    return {int(a): _outcome(world, a) for a in Actions}


def _outcome(w: DoorKeyWorld, action: Actions) -> Outcome:
    dx, dy = DIR_TO_VEC[w.direction].tolist()
    fx, fy = w.agent[0] + dx, w.agent[1] + dy
    kind, colour, state = w.cell(fx, fy)
    if kind not in _KNOWN:
        raise ValueError(f"DoorKeyWorld models DoorKey's objects only, found object {kind}")
    cells, agent, direction, carrying = w.cells, w.agent, w.direction, w.carrying
    event, terminated = "", False
    if action == Actions.left:
        direction = (direction - 1) % 4
    elif action == Actions.right:
        direction = (direction + 1) % 4
    elif action == Actions.forward:
        if kind in (EMPTY, GOAL) or (kind == DOOR and state == OPEN):
            agent = (fx, fy)
        terminated = kind == GOAL
    elif action == Actions.pickup:
        if kind == KEY and carrying is None:
            carrying, cells, event = (kind, colour), w.with_cell(fx, fy, _NO_CELL), PICK
    elif action == Actions.drop:
        if kind == EMPTY and carrying is not None:
            cells, carrying = w.with_cell(fx, fy, bytes((*carrying, 0))), None
    elif (
        action == Actions.toggle and kind == DOOR and (state != LOCKED or carrying == (KEY, colour))
    ):
        cells = w.with_cell(fx, fy, bytes((kind, colour, CLOSED if state == OPEN else OPEN)))
        event = TOGGLE
    left = None if w.steps_left is None else w.steps_left - 1
    after = DoorKeyWorld(cells, w.height, agent, direction, carrying, left)
    return Outcome(event, after, terminated or left == 0)


def doorkey_model() -> WorldModel:
    """The DoorKey world model for :class:`~ltlshield.gym.ShieldWrapper` (form: world value)."""
    return WorldModel(outcomes, world_of=world_of)


def label(env: Any, action: int) -> str:
    """``pick(key)`` when ``action`` picks up the key in front, ``toggle(door)`` when it opens or
    closes the door in front (a locked door opens only for its key); nothing otherwise."""
    front = env.grid.get(*env.front_pos)
    if front is None:
        return ""
    if action == Actions.pickup and front.type == "key" and env.carrying is None:
        return PICK
    if action == Actions.toggle and front.type == "door":
        held = env.carrying
        if not front.is_locked or (
            held is not None and held.type == "key" and held.color == front.color
        ):
            return TOGGLE
    return ""


def make_env(depth: int = 0, form: str = "world", **kwargs: Any) -> ShieldWrapper:
    """DoorKey-5x5 shielded by the deadline; ``depth`` >= 1 looks ahead with the model ``form``
    (``"world"``: :func:`doorkey_model`, ``"copies"``: deep copies of the environment);
    ``kwargs`` go to ``gymnasium.make`` (``max_steps=...``)."""
    if form not in ("world", "copies"):
        raise ValueError(f"form must be 'world' or 'copies', got {form!r}")
    env = gymnasium.make(ENV_ID, **kwargs)
    if not depth:
        return ShieldWrapper(env, [DEADLINE], label)
    model = doorkey_model() if form == "world" else EnvCopies(label, key=world_of)
    return ShieldWrapper(env, [DEADLINE], label, lookahead=depth, model=model)


@dataclass(frozen=True, slots=True)
class Episode:
    """One random masked episode: cornered (all actions blocked), its steps, whether it won."""

    cornered: bool
    steps: int
    success: bool


def masked_episode(env: ShieldWrapper, seed: int) -> Episode:
    """Play one episode choosing uniformly among the allowed actions."""
    rng = np.random.default_rng(seed)
    steps, reward = 0, 0.0
    try:
        env.reset(seed=seed)
        done = False
        while not done:
            action = int(rng.choice(np.flatnonzero(env.action_masks())))
            _, r, terminated, truncated, _ = env.step(action)
            steps, reward = steps + 1, float(r)
            done = terminated or truncated
    except AllActionsBlockedError:
        return Episode(True, steps, False)
    return Episode(False, steps, reward > 0)


def summary(name: str, episodes: list[Episode]) -> str:
    n = len(episodes)
    cornered = sum(e.cornered for e in episodes)
    won = sum(e.success for e in episodes)
    lengths = [e.steps for e in episodes]
    return (
        f"{name:<28} all blocked {cornered:>3}/{n}   reached the goal {won:>3}/{n}   "
        f"steps median {statistics.median(lengths):>5.1f} (min {min(lengths)}, max {max(lengths)})"
    )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--episodes", type=int, default=50, help="episodes per setting")
    parser.add_argument("--seed", type=int, default=0, help="seed of the first episode")
    parser.add_argument("--depth", type=int, default=DEPTH, help="lookahead depth (>= 1)")
    args = parser.parse_args(argv)
    if args.episodes < 1 or args.depth < 1:
        parser.error("--episodes and --depth must be >= 1")
    seeds = range(args.seed, args.seed + args.episodes)
    settings = [
        ("shield only", make_env()),
        (f"lookahead {args.depth} (world model)", make_env(args.depth, "world")),
        (f"lookahead {args.depth} (env copies)", make_env(args.depth, "copies")),
    ]
    print(f"{ENV_ID}, rule {DEADLINE}, a random agent among the allowed actions")
    for name, env in settings:
        print(summary(name, [masked_episode(env, seed) for seed in seeds]))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
