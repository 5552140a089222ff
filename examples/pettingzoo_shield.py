"""Random agents in two PettingZoo environments, shielded and (as a baseline) only monitored.

Tic-tac-toe (AEC: the players take turns; actions 0-8 are the cells, 4 the centre) with two rules
over player_2's marks:

    p2-no-centre      G !mark(player_2, centre)
    p2-corner-first   !mark(player_2, edge) W mark(player_2, corner)

Cooperative pong (Parallel: both paddles move at once; actions 0 stay, 1 up, 2 down) with two
rules over the paddles' joint moves:

    one-up-at-a-time  G !(up(paddle_0) & up(paddle_1))
    no-echo-down      G(down(paddle_0) -> X !down(paddle_1))  (paddle_1 does not follow down)

The agents sample each action from the mask PettingZoo hands them (the observation's
``action_mask`` in tic-tac-toe, ``info["action_mask"]`` in pong). Shielded, that mask is the
env's legality ANDed with the rules'; monitored, it is the env's own, and the shield only counts.

Run: ``python examples/pettingzoo_shield.py [--episodes N] [--seed S] [--pong-steps T]``
"""

from __future__ import annotations

import argparse
import warnings
from typing import Any

import numpy as np

with warnings.catch_warnings():  # PettingZoo >= 1.28 prefers pettingzoo.make; 1.24 lacks it
    warnings.simplefilter("ignore", DeprecationWarning)
    from pettingzoo.butterfly import cooperative_pong_v6
    from pettingzoo.classic import tictactoe_v3

from ltlshield.pettingzoo import ShieldAECWrapper, ShieldParallelWrapper

CELL = ("corner", "edge", "corner", "edge", "centre", "edge", "corner", "edge", "corner")
TICTACTOE = {
    "p2-no-centre": "G !mark(player_2, centre)",
    "p2-corner-first": "!mark(player_2, edge) W mark(player_2, corner)",
}
PONG = {
    "one-up-at-a-time": "G !(up(paddle_0) & up(paddle_1))",
    "no-echo-down": "G(down(paddle_0) -> X !down(paddle_1))",
}


def mark(env: Any, agent: str, action: int) -> str:
    """The event of ``agent`` marking cell ``action`` (the board does not matter to the rules)."""
    return f"mark({agent}, {CELL[action]})"


def move(env: Any, agent: str) -> list[str]:
    """The events of a paddle's three actions: stay, up, down."""
    return ["", f"up({agent})", f"down({agent})"]


def play_tictactoe(episodes: int, seed: int, mode: str) -> dict[str, Any]:
    """Random games; the counters' totals and the number of steps."""
    env = ShieldAECWrapper(tictactoe_v3.env(), TICTACTOE, mark, mode=mode)
    rng = np.random.default_rng(seed)
    steps = 0
    for episode in range(episodes):
        env.reset(seed=seed + episode)
        for _agent in env.agent_iter():
            obs, _, terminated, truncated, _ = env.last()
            if terminated or truncated:
                env.step(None)
                continue
            env.step(int(rng.choice(np.flatnonzero(obs["action_mask"]))))
            steps += 1
    return {"steps": steps, "total": env.counts()["total"]}


def play_pong(episodes: int, seed: int, mode: str, max_steps: int) -> dict[str, Any]:
    """Random episodes of at most ``max_steps`` steps; the counters' totals and the steps."""
    env = ShieldParallelWrapper(
        cooperative_pong_v6.parallel_env(max_cycles=max_steps, render_mode="rgb_array"),
        PONG,
        labels=move,
        mode=mode,
    )
    rng = np.random.default_rng(seed)
    steps = 0
    for episode in range(episodes):
        _, infos = env.reset(seed=seed + episode)
        while env.agents:
            actions = {
                a: int(rng.choice(np.flatnonzero(infos[a]["action_mask"]))) for a in env.agents
            }
            _, _, _, _, infos = env.step(actions)
            steps += 1
    return {"steps": steps, "total": env.counts()["total"]}


def summary(name: str, run: dict[str, Any]) -> str:
    total = run["total"]
    broken = ", ".join(f"{cid} in {c.violated}" for cid, c in total.items() if c.violated)
    blocked = sum(c.blocked for c in total.values())
    return (
        f"  {name + ':':<10} {run['steps']:>5} steps, {blocked:>4} actions blocked, "
        f"rules broken: {broken + ' episodes' if broken else 'none'}"
    )


def main(argv: list[str] | None = None) -> int:
    """Print both environments' summaries; exit 1 if a shielded run broke a rule."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=20)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--pong-steps", type=int, default=100, help="pong's max_cycles")
    args = parser.parse_args(argv)
    failed = False
    games = {
        f"tic-tac-toe (AEC), {args.episodes} games": lambda mode: play_tictactoe(
            args.episodes, args.seed, mode
        ),
        f"cooperative pong (Parallel), {args.episodes} episodes": lambda mode: play_pong(
            args.episodes, args.seed, mode, args.pong_steps
        ),
    }
    for title, play in games.items():
        print(title)
        shielded, monitored = play("enforce"), play("monitor")
        print(summary("shielded", shielded))
        print(summary("monitor", monitored))
        failed |= any(c.violated for c in shielded["total"].values())
    return 1 if failed else 0


if __name__ == "__main__":
    raise SystemExit(main())
