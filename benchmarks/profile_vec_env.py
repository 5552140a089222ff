"""Where RoboschedVectorEnv's step goes, on the random masked actions of ``bench_vec_env.py``.

Timers around the vector env's main pieces, in CPU time of the process
(``time.process_time_ns``). Without clauses (the default) the episodes are compiled arrays:
the step kernel (``kernel.step_all``), the observation kernel (``kernel_obs.observe_all``),
starting episodes (``_start``: drawing the instance, its observation ``Tables``, loading and
running it to its first decision), the final observations and results of the episodes that
ended, the infos. With ``--ltl`` they are simulator objects: the stepping loop
(``lockstep.advance``) and, inside it, each simulator's ``step``; the batch's ``update`` and,
inside it, the re-reading of the robots that acted and of the depot and task rows they touched;
``refresh`` (the columns that follow the deciding robot and the clock); starting episodes; the
infos. Each piece's mean microseconds per env step and its share of ``step`` are printed; a
piece's time includes the pieces it calls (indented below it). The timers cost what reading
the clock twice costs, once per piece and call (most for ``Simulator.step``, timed once per
env step): read the shares.

Run:  taskset -c 0 python benchmarks/profile_vec_env.py [--envs 64] [--steps 2000] [--ltl]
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

import robosched.env.arrays as arrays
import robosched.env.lockstep as lockstep
import robosched.env.vector as vector
from robosched.env import RoboschedVectorEnv
from robosched.env.batch import BatchObserver
from robosched.env.observation import Tables
from robosched.sim import Simulator

#: (label, depth) of each timed piece, in the order printed, for each kind of episodes
PIECES = {
    "compiled arrays": (
        ("step", 0),
        ("kernel.step_all", 1),
        ("kernel_obs.observe_all", 1),
        ("_start", 1),
        ("generate_instance", 2),
        ("Tables.of", 2),
        ("EpisodeArrays.final", 1),
        ("_infos", 1),
    ),
    "simulator objects": (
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
        ("generate_instance", 2),
        ("_infos", 1),
    ),
}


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
        (RoboschedVectorEnv, "_infos"),
        (arrays.EpisodeArrays, "final"),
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
    of = Tables.of.__func__  # type: ignore[attr-defined]
    Tables.of = classmethod(_timed(of, "Tables.of", spent))  # type: ignore[method-assign,assignment]
    arrays.step_all = _timed(arrays.step_all, "kernel.step_all", spent)
    arrays.observe_all = _timed(arrays.observe_all, "kernel_obs.observe_all", spent)
    lockstep.advance = _timed(lockstep.advance, "lockstep.advance", spent)
    vector.generate_instance = _timed(vector.generate_instance, "generate_instance", spent)


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--envs", type=int, default=64)
    ap.add_argument("--tier", default="4")
    ap.add_argument("--steps", type=int, default=2000, help="vector env steps timed")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--ltl", action="store_true", help="clauses: the simulator objects' pieces")
    args = ap.parse_args(argv)
    if args.envs < 1 or args.steps < 1:
        ap.error("--envs and --steps must be positive")
    spent: dict[str, int] = {}
    hook(spent)
    env = RoboschedVectorEnv(args.envs, tier=args.tier, ltl=args.ltl, copy=False)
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
    kind = "simulator objects" if args.ltl else "compiled arrays"
    print(
        f"RoboschedVectorEnv, tier {args.tier}, {args.envs} envs, {args.steps} steps, episodes "
        f"as {kind}; an empty timed call costs {hooked / 1e3:.2f} us"
    )
    print("| piece | us an env step | share of step |")
    print("|---|---:|---:|")
    for label, depth in PIECES[kind]:
        ns = spent.get(label, 0)
        name = ". " * depth + label
        print(f"| {name} | {ns / env_steps / 1e3:.2f} | {ns / total:.1%} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
