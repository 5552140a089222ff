"""Where RoboschedVectorEnv's step goes, on the random masked actions of ``bench_vec_env.py``.

Timers around the vector env's main pieces, in CPU time of the process
(``time.process_time_ns``): the stepping loop (``lockstep.advance``) and, inside it, each
simulator's ``step``; the batch's ``update`` and, inside it, the re-reading of the robots that
acted and of the depot and task rows they touched; ``refresh`` (the columns that follow the
deciding robot and the clock); starting episodes (``_start``: drawing the instance, building its
simulator and observer, the batch's copy of its tables); the masks and the infos. Each piece's
mean microseconds per env step and its share of ``step`` are printed; a piece's time includes
the pieces it calls (indented below it). The timers cost what reading the clock twice costs,
once per piece and call (most for ``Simulator.step``, timed once per env step): read the shares.

Run:  taskset -c 0 python benchmarks/profile_vec_env.py [--envs 64] [--steps 2000]
(needs the ``gym`` extra)
"""

from __future__ import annotations

import argparse
import functools
import sys
import time
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

import robosched.env.vector as vector
from robosched.env import RoboschedVectorEnv
from robosched.env.batch import BatchObserver
from robosched.sim import Simulator

#: (label, depth) of each timed piece, in the order printed
PIECES = (
    ("step", 0),
    ("lockstep.advance", 1),
    ("Simulator.step", 2),
    ("BatchObserver.update", 1),
    ("BatchObserver._read_actors", 2),
    ("BatchObserver._depot_rows", 2),
    ("BatchObserver._task_rows", 2),
    ("BatchObserver._robot_rows", 2),
    ("BatchObserver.refresh", 1),
    ("_start", 1),
    ("_unpack_masks", 1),
    ("_infos", 1),
)


def _timed(f: Callable[..., Any], label: str, spent: dict[str, int]) -> Callable[..., Any]:
    clock = time.process_time_ns

    @functools.wraps(f)
    def g(*args: Any, **kwargs: Any) -> Any:
        t0 = clock()
        try:
            return f(*args, **kwargs)
        finally:
            spent[label] = spent.get(label, 0) + clock() - t0

    return g


def hook(spent: dict[str, int]) -> None:
    """Put the timers around the pieces (for this process: the classes are patched)."""
    for cls, name in (
        (RoboschedVectorEnv, "step"),
        (RoboschedVectorEnv, "_start"),
        (RoboschedVectorEnv, "_unpack_masks"),
        (RoboschedVectorEnv, "_infos"),
        (Simulator, "step"),
        (BatchObserver, "update"),
        (BatchObserver, "refresh"),
        (BatchObserver, "_read_actors"),
        (BatchObserver, "_depot_rows"),
        (BatchObserver, "_task_rows"),
        (BatchObserver, "_robot_rows"),
    ):
        label = name if cls is RoboschedVectorEnv else f"{cls.__name__}.{name}"
        setattr(cls, name, _timed(getattr(cls, name), label, spent))
    vector.advance = _timed(vector.advance, "lockstep.advance", spent)  # type: ignore[attr-defined]


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--envs", type=int, default=64)
    ap.add_argument("--tier", default="4")
    ap.add_argument("--steps", type=int, default=2000, help="vector env steps timed")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    if args.envs < 1 or args.steps < 1:
        ap.error("--envs and --steps must be positive")
    spent: dict[str, int] = {}
    hook(spent)
    env = RoboschedVectorEnv(args.envs, tier=args.tier, copy=False)
    rng = np.random.default_rng(args.seed)
    _, info = env.reset(seed=args.seed)
    for warm in (True, False):
        spent.clear()
        for _ in range(100 if warm else args.steps):
            mask = info["action_mask"]
            actions = np.argmax(np.where(mask, rng.random(mask.shape), -1.0), axis=1)
            _, _, _, _, info = env.step(actions)
    env_steps = args.steps * args.envs
    probe: dict[str, int] = {}
    empty = _timed(lambda: None, "empty", probe)
    clock = time.process_time_ns()
    for _ in range(20_000):
        empty()
    hooked = (time.process_time_ns() - clock) / 20_000
    total = spent["step"]
    print(
        f"RoboschedVectorEnv, tier {args.tier}, {args.envs} envs, {args.steps} steps; an empty "
        f"timed call costs {hooked / 1e3:.2f} us"
    )
    print("| piece | us an env step | share of step |")
    print("|---|---:|---:|")
    for label, depth in PIECES:
        ns = spent.get(label, 0)
        name = ". " * depth + label
        print(f"| {name} | {ns / env_steps / 1e3:.2f} | {ns / total:.1%} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
