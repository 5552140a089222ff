"""The cost of the lookahead per step of ShieldWrapper on MiniGrid DoorKey-5x5, against its depth.

The wrapper shields DoorKey with the deadline of ``examples/doorkey_deadline.py``
(``G(pick(key) -> (X toggle(door) | X X toggle(door) | X X X toggle(door)))``) and a random agent
takes allowed actions. For each depth ``k`` (0: the shield alone) and each model form it times
``env.step`` (the environment's step, the labels, the shield's mask and the lookahead), over
``--episodes`` seeded episodes from a fresh wrapper (so the memo starts empty), and reports the
median over ``--repeats`` of the mean microseconds per step. Times are the thread's CPU time,
which other jobs on a shared machine disturb less than wall time does, and the repeats take the
settings in turn, so that a busy spell touches them all. The forms:

* ``world``: the DoorKey world model without a clock (its worlds recur: the memo and the loop
  prune work across steps and episodes of one layout);
* ``world+clock``: the same with the steps left to truncation in the world (nothing recurs);
* ``copies``: ``EnvCopies(label, key=world_of)``, deep copies of the env stepped for real.

``bare`` is the unwrapped environment's own step. ``cornered`` counts the episodes (of one repeat)
in which every action was blocked at some step; there the wrapper warns and allows all
(``on_all_blocked="warn"``), so every run takes full episodes.

Run:  python benchmarks/bench_lookahead.py [--depths 0 1 2 3 4] [--episodes 10] [--repeats 3]
(needs the ``dev`` extra's minigrid)
"""

from __future__ import annotations

import argparse
import importlib.util
import statistics
import sys
import time
import warnings
from pathlib import Path

import gymnasium
import numpy as np

from ltlshield.gym import AllActionsBlockedWarning, ShieldWrapper
from ltlshield.lookahead import EnvCopies, WorldModel

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "doorkey_deadline.py"
FORMS = ("world", "world+clock", "copies")


def load_example():
    spec = importlib.util.spec_from_file_location("doorkey_deadline", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


def make(dk, depth: int, form: str) -> ShieldWrapper:
    env = gymnasium.make(dk.ENV_ID)
    if not depth:
        return ShieldWrapper(env, [dk.DEADLINE], dk.label, on_all_blocked="warn")
    if form == "world":
        model = dk.doorkey_model()
    elif form == "world+clock":
        model = WorldModel(dk.outcomes, world_of=lambda e: dk.world_of(e, clock=True))
    else:
        model = EnvCopies(dk.label, key=dk.world_of)
    return ShieldWrapper(
        env, [dk.DEADLINE], dk.label, lookahead=depth, model=model, on_all_blocked="warn"
    )


def run(env, episodes: int) -> tuple[float, int]:
    """Mean microseconds per ``env.step`` over ``episodes`` seeded random masked episodes, and
    how many of them were cornered."""
    spent, steps, cornered = 0, 0, 0
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", AllActionsBlockedWarning)
        for seed in range(episodes):
            rng = np.random.default_rng(seed)
            before = len(caught)
            _, info = env.reset(seed=seed)
            done = False
            while not done:
                mask = info.get("action_mask") if isinstance(env, ShieldWrapper) else None
                action = int(rng.integers(7) if mask is None else rng.choice(np.flatnonzero(mask)))
                t0 = time.thread_time_ns()
                _, _, terminated, truncated, info = env.step(action)
                spent += time.thread_time_ns() - t0
                steps += 1
                done = terminated or truncated
            cornered += len(caught) > before
    return spent / steps / 1000, cornered


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--depths", type=int, nargs="+", default=[0, 1, 2, 3, 4])
    parser.add_argument("--episodes", type=int, default=10, help="episodes per timed run")
    parser.add_argument("--repeats", type=int, default=3, help="timed runs; the median is shown")
    args = parser.parse_args(argv)
    dk = load_example()
    settings = [(0, "bare"), (0, FORMS[0])]
    settings += [(k, form) for k in args.depths if k for form in FORMS]
    times: dict[tuple[int, str], list[float]] = {s: [] for s in settings}
    cornered: dict[tuple[int, str], int] = {}
    for _ in range(args.repeats):
        for depth, form in settings:
            env = gymnasium.make(dk.ENV_ID) if form == "bare" else make(dk, depth, form)
            us, cornered[depth, form] = run(env, args.episodes)
            times[depth, form].append(us)
    med = {s: statistics.median(v) for s, v in times.items()}
    print(f"DoorKey-5x5, {args.episodes} episodes, median of {args.repeats}: CPU us per step")
    print(f"bare env step: {med[0, 'bare']:.0f} us\n")
    print("| k | " + " | ".join(f"{f} (us)" for f in FORMS) + " | cornered |")
    print("|---|" + "---|" * len(FORMS) + "---|")
    for depth in args.depths:
        forms = FORMS if depth else FORMS[:1]
        cells = [f"{med[depth, f]:.0f}" for f in forms] + ["(same)"] * (len(FORMS) - len(forms))
        shown = cornered[depth, forms[0]]
        print(f"| {depth} | " + " | ".join(cells) + f" | {shown}/{args.episodes} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
