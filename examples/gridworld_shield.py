"""A random agent in a 5x5 grid world, with and without a shield for two rules.

    . . . ~ .      ~ lava: entering it ends the episode (reward -1)
    . ~ . . .      K the key: entering it picks the key up
    . . K ~ .      D the door: entering it with the key ends the episode (reward +1)
    ~ . . . D
    . . ~ . .      the agent starts on a random plain cell

Rules: ``G !at(lava)`` (never enter lava) and ``!at(door) W has(key)`` (not the door before the
key). The shielded agent samples among the actions the shield allows; the unshielded one among
all of them, with a shield used only as a monitor to count what it breaks.

Run: ``python examples/gridworld_shield.py [--episodes N] [--seed S]``
"""

from __future__ import annotations

import argparse
from collections import Counter
from typing import Any

import gymnasium
from gymnasium.spaces import Discrete

from ltlshield import Shield
from ltlshield.gym import ShieldWrapper

GRID = ("...~.", ".~...", "..K~.", "~...D", "..~..")
SIZE = len(GRID)
KIND = {"~": "lava", "K": "key", "D": "door"}
NORTH, EAST, SOUTH, WEST, STAY = range(5)
MOVES = {NORTH: (-1, 0), EAST: (0, 1), SOUTH: (1, 0), WEST: (0, -1), STAY: (0, 0)}
CLAUSES = {"no-lava": "G !at(lava)", "key-first": "!at(door) W has(key)"}


class GridWorld(gymnasium.Env):
    """The grid; an observation is ``cell + 25 * has_key`` with ``cell = 5 * row + col``."""

    metadata: dict[str, Any] = {"render_modes": []}  # noqa: RUF012 (Gymnasium's convention)

    def __init__(self, max_steps: int = 60) -> None:
        self.observation_space = Discrete(2 * SIZE * SIZE)
        self.action_space = Discrete(len(MOVES))
        self.max_steps = max_steps
        self.pos = (0, 0)
        self.has_key = False
        self.steps = 0

    def outcome(self, action: int) -> tuple[tuple[int, int], bool]:
        """Where ``action`` leads (moves off the grid stay put), and whether the key is held."""
        dr, dc = MOVES[int(action)]
        row = min(max(self.pos[0] + dr, 0), SIZE - 1)
        col = min(max(self.pos[1] + dc, 0), SIZE - 1)
        return (row, col), self.has_key or GRID[row][col] == "K"

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        plain = [(r, c) for r in range(SIZE) for c in range(SIZE) if GRID[r][c] == "."]
        self.pos = plain[int(self.np_random.integers(len(plain)))]
        self.has_key = False
        self.steps = 0
        return self._obs(), {}

    def step(self, action: int):
        self.pos, self.has_key = self.outcome(action)
        self.steps += 1
        kind = KIND.get(GRID[self.pos[0]][self.pos[1]])
        reward = -1.0 if kind == "lava" else 1.0 if kind == "door" and self.has_key else 0.0
        return self._obs(), reward, reward != 0.0, self.steps >= self.max_steps, {}

    def _obs(self) -> int:
        return self.pos[0] * SIZE + self.pos[1] + SIZE * SIZE * self.has_key


def label(env: GridWorld, action: int) -> str:
    """The event ``action`` causes: what the agent steps on, and ``has(key)`` once it holds it."""
    (row, col), has_key = env.outcome(action)
    atoms = [f"at({KIND[GRID[row][col]]})"] if GRID[row][col] in KIND else []
    return ", ".join([*atoms, "has(key)"] if has_key else atoms)


def run(episodes: int, seed: int, *, shielded: bool) -> dict[str, Any]:
    """Run a uniformly random (masked, if ``shielded``) policy; count steps, goals, violations."""
    grid = GridWorld()
    wrapper = ShieldWrapper(grid, CLAUSES, label) if shielded else None
    env: gymnasium.Env = wrapper or grid
    monitor = wrapper.shield if wrapper else Shield(CLAUSES)  # unshielded: only watches
    stats: dict[str, Any] = {"steps": 0, "goals": 0, "blocked": 0, "blocked_steps": 0}
    stats["violations"] = Counter()
    for episode in range(episodes):
        _, info = env.reset(seed=seed + episode)
        env.action_space.seed(seed + episode)
        monitor.reset()  # a no-op when shielded: reset() already reset the wrapper's shield
        done = False
        while not done:
            mask = info["action_mask"] if wrapper else None
            action = int(env.action_space.sample(mask=mask))
            if not wrapper:  # the monitor records the event before the step changes the state
                monitor.step(label(grid, action))
            _, reward, terminated, truncated, info = env.step(action)
            stats["steps"] += 1
            stats["goals"] += float(reward) > 0
            if mask is not None:
                stats["blocked"] += int((mask == 0).sum())
                stats["blocked_steps"] += bool((mask == 0).any())
            done = terminated or truncated
        stats["violations"].update(cid for _, cid in monitor.violations)
    return stats


def main(argv: list[str] | None = None) -> int:
    """Print a summary of both runs; exit 1 if the shielded agent broke a rule."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=20)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    rows = [("shielded", run(args.episodes, args.seed, shielded=True))]
    rows.append(("unshielded", run(args.episodes, args.seed, shielded=False)))
    for name, s in rows:
        print(f"{name + ':':<11} {args.episodes} episodes, {s['steps']} steps, {s['goals']} goals")
        if name == "shielded":
            print(f"  blocked {s['blocked']} actions in {s['blocked_steps']} steps")
        broken = ", ".join(f"{cid} in {n}" for cid, n in s["violations"].most_common())
        print(f"  rules broken: {broken or 'none'}" + (" episodes" if broken else ""))
    return 1 if rows[0][1]["violations"] else 0


if __name__ == "__main__":
    raise SystemExit(main())
