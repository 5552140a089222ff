"""The cost of ShieldWrapper per step against a hand-written mask, on three MiniGrid environments.

For each environment five settings step the same ``gymnasium.make`` environment:

* ``bare``: the environment alone, actions drawn uniformly among all seven;
* ``hand``: :class:`HandMask`, a minimal ``gymnasium.Wrapper`` that computes the rule's mask by
  hand in Python after each step, puts it in ``info["action_mask"]`` (int8) and offers
  ``action_masks()`` (bool): what a careful user writes without ltlshield;
* ``label``: ``ShieldWrapper(env, rules, label)``, one ``label(env, action)`` call per action;
* ``labels``: ``ShieldWrapper(env, rules, labels=labels)``, every action's event in one call;
* ``full``: as ``labels``, with ``info="full"`` (blocked actions, violations and verdicts in
  ``info["shield"]`` at every step).

The rules: ``G !at(lava)`` on LavaGapS5 and LavaCrossingS9N1 (moving forward into lava is
blocked); on DoorKey-5x5, which has no lava (the lava rule would block nothing there),
``!toggle(door) W has(key)``: no toggling the door until the key has been held, which the hand
mask keeps with a flag of its own.

Every setting replays one stream of actions per repeat: recorded beforehand (untimed) with the
hand mask, drawing an allowed action uniformly at random with a seeded generator, with the same
reset seeds. ``bare`` replays it too, so that its steps cross the same cells as the others'
(drawn among all seven actions instead, its steps took 5 to 9 us longer here than replaying, as
much as the hand mask's whole overhead: the difference would have measured the trajectories).
Before each step the bench checks that the mask of every masked setting (``info["action_mask"]``
and ``action_masks()``) is the recorded hand mask, and exits with an error naming the first step
where one differs; and after it, that the episode ends where the recording's did.

What is timed is ``env.step`` alone (not ``reset``, nor the checks), in CPU nanoseconds of the
process (``time.process_time_ns``), summed over ``--steps`` steps per setting and repeat. The
settings take turns in rounds of ``--chunk`` steps (bare, hand, label, labels, full, bare, ...),
so a busy spell of the machine touches them all. Every setting's environment is
``InnerClock(gymnasium.make(...))`` under its wrapper (``bare``: alone), which also times
MiniGrid's own step inside each step.

The table gives, per setting, the median over ``--repeats`` of the microseconds per step, and
two measures of what the setting adds to ``bare``, each with its ratio to the hand mask's (the
goal for ``labels``: at most 1.5):

* *own work*: the step's time minus MiniGrid's step inside it, less the same for ``bare`` (what
  the clock layer itself costs), the median over repeats. This is the work the wrapper does, free
  of MiniGrid's variance; it leaves out any slowing of MiniGrid's own step by the wrapper's use
  of the caches. The goal is judged on it.
* *difference*: the step's time minus ``bare``'s (the median over repeats of the difference
  within a repeat). It includes that slowing too, but it is the difference of two numbers near
  100 us whose spread on a shared machine is several microseconds, as large as the overheads.

The timer's own cost per reading is printed; it cancels in both measures.
``profile_gym.py`` shows where the wrapper's time goes.

Run:  python benchmarks/bench_gym.py [--steps 3000] [--repeats 5] [--json PATH]
(needs the ``dev`` extra's minigrid)
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import gymnasium
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))  # gym_cases, however this is run
from gym_cases import CASES, N_ACTIONS, Case

from ltlshield.gym import ShieldWrapper

SETTINGS = ("bare", "hand", "label", "labels", "full")
GOAL = 1.5  # the most the labels form's overhead should be, in multiples of the hand mask's


class InnerClock(gymnasium.Wrapper):
    """Times the step of the environment it wraps (MiniGrid's, below every setting's wrapper)."""

    def __init__(self, env: gymnasium.Env) -> None:
        super().__init__(env)
        self.ns = 0

    def step(self, action: Any) -> tuple[Any, Any, bool, bool, dict[str, Any]]:
        clock = time.process_time_ns
        t0 = clock()
        out = self.env.step(action)
        self.ns += clock() - t0
        return out


def make(case: Case, setting: str) -> gymnasium.Env:
    env = InnerClock(gymnasium.make(case.env_id))
    if setting == "bare":
        return env
    if setting == "hand":
        return case.hand(env)
    if setting == "label":
        return ShieldWrapper(env, [case.rule], case.label)
    return ShieldWrapper(
        env, [case.rule], labels=case.labels, info="full" if setting == "full" else "counts"
    )


class MaskMismatch(AssertionError):
    """The shield's mask and the hand-written one differ: the timings compare different work."""


@dataclass(frozen=True)
class Stream:
    """A recorded run of random masked actions that every setting replays."""

    seed: int  # the first episode's reset seed; the next ones count up from it
    actions: tuple[int, ...]
    ends: frozenset[int]  # the steps after which an episode ended
    masks: tuple[bytes, ...]  # the hand mask before each step: info["action_mask"], action_masks()
    blocking: int  # steps at which the mask blocked some action


def _masks(env: gymnasium.Env, info: dict[str, Any]) -> bytes:
    return info["action_mask"].tobytes() + env.action_masks().tobytes()


def record(case: Case, *, steps: int, seed: int) -> Stream:
    """``steps`` actions drawn uniformly among those the hand mask allows (untimed)."""
    env = case.hand(gymnasium.make(case.env_id))
    rng = np.random.default_rng(seed)
    _, info = env.reset(seed=seed)
    actions, ends, masks, blocking, episode = [], set(), [], 0, 0
    for i in range(steps):
        masks.append(_masks(env, info))
        allowed = np.flatnonzero(info["action_mask"])
        blocking += len(allowed) < N_ACTIONS
        actions.append(int(allowed[rng.integers(len(allowed))]))
        _, _, terminated, truncated, info = env.step(actions[-1])
        if terminated or truncated:
            ends.add(i)
            episode += 1
            _, info = env.reset(seed=seed + episode)
    env.close()
    return Stream(seed, tuple(actions), frozenset(ends), tuple(masks), blocking)


class Replay:
    """One setting replaying a stream, a chunk at a time, timing ``env.step`` alone."""

    def __init__(self, case: Case, setting: str, env: gymnasium.Env, stream: Stream) -> None:
        self.case, self.setting, self.env, self.stream = case, setting, env, stream
        self.masked = setting != "bare"
        self.ns = 0  # in env.step
        inner = env
        while not isinstance(inner, InnerClock):
            inner = inner.env  # type: ignore[attr-defined]
        self.clock = inner
        self.inner_ns0 = inner.ns  # its count when this replay began
        self.done = 0
        self.episode = 0
        _, self.info = env.reset(seed=stream.seed)

    def advance(self, n: int) -> None:
        env, stream, clock = self.env, self.stream, time.process_time_ns
        info = self.info
        for i in range(self.done, min(self.done + n, len(stream.actions))):
            if self.masked and _masks(env, info) != stream.masks[i]:
                self._mismatch(i, _masks(env, info))
            t0 = clock()
            _, _, terminated, truncated, info = env.step(stream.actions[i])
            self.ns += clock() - t0
            if bool(terminated or truncated) != (i in stream.ends):
                raise RuntimeError(
                    f"{self.case.name}: {self.setting!r} did not replay the recorded episode at "
                    f"step {i} (it ended where the recording did not, or the other way round)"
                )
            if terminated or truncated:
                self.episode += 1
                _, info = env.reset(seed=stream.seed + self.episode)
            self.done = i + 1
        self.info = info

    def _mismatch(self, step: int, got: bytes) -> None:
        n = N_ACTIONS
        show = lambda b: (list(b[:n]), [bool(v) for v in b[n:]])  # noqa: E731
        raise MaskMismatch(
            f"{self.case.name}, episode seed {self.stream.seed + self.episode}, step {step}: the "
            f"hand mask is {show(self.stream.masks[step])} (info, action_masks()), "
            f"{self.setting!r} gives {show(got)}; the settings would not do the same work: fix "
            "the label or the hand mask"
        )


def timer_cost_ns(samples: int = 20000) -> float:
    """What one pair of ``process_time_ns`` calls around a step adds, in nanoseconds."""
    clock = time.process_time_ns
    spent = 0
    for _ in range(samples):
        t0 = clock()
        spent += clock() - t0
    return spent / samples


def bench(case: Case, *, steps: int, repeats: int, chunk: int, seed: int) -> dict[str, Any]:
    envs = {s: make(case, s) for s in SETTINGS}
    warm = record(case, steps=min(steps, 50), seed=seed + 99_999_999)
    for s, env in envs.items():  # first-step checks, caches
        Replay(case, s, env, warm).advance(len(warm.actions))
    us: dict[str, list[float]] = {s: [] for s in SETTINGS}
    own: dict[str, list[float]] = {s: [] for s in SETTINGS}  # us/step outside MiniGrid's step
    blocking, episodes = 0, 0
    for repeat in range(repeats):
        stream = record(case, steps=steps, seed=seed + 100_000 * repeat)
        replays = [Replay(case, s, envs[s], stream) for s in SETTINGS]
        for _ in range(0, steps, chunk):  # rounds: bare, hand, label, labels, full, bare, ...
            for r in replays:
                r.advance(chunk)
        for r in replays:
            us[r.setting].append(r.ns / steps / 1000)
            own[r.setting].append((r.ns - (r.clock.ns - r.inner_ns0)) / steps / 1000)
        blocking += stream.blocking
        episodes += len(stream.ends)
    rows = {}

    def added(times: dict[str, list[float]], s: str) -> float:
        return statistics.median(x - b for x, b in zip(times[s], times["bare"], strict=True))

    hand_over, hand_own = added(us, "hand"), added(own, "hand")
    for s in SETTINGS:
        over, work = added(us, s), added(own, s)
        rows[s] = {
            "us_per_step": statistics.median(us[s]),
            "own_us": None if s == "bare" else work,
            "own_ratio_to_hand": None if s == "bare" or hand_own <= 0 else work / hand_own,
            "overhead_us": None if s == "bare" else over,
            "ratio_to_hand": None if s == "bare" or hand_over <= 0 else over / hand_over,
            "runs_us": us[s],
            "runs_own_us": own[s],
        }
    for env in envs.values():
        env.close()
    return {
        "env_id": case.env_id,
        "rule": case.rule,
        "note": case.note,
        "settings": rows,
        "masks_checked": steps * repeats,
        "blocking_steps": blocking,
        "episodes": episodes,
    }


def table(results: dict[str, dict[str, Any]]) -> str:
    lines = [
        "| env | setting | us/step | own work us/step | / hand's | difference us/step | / hand's |",
        "|---|---|---:|---:|---:|---:|---:|",
    ]

    def show(value: float | None, digits: int) -> str:
        return "" if value is None else f"{value:.{digits}f}"

    for name, res in results.items():
        for s, row in res["settings"].items():
            cells = (
                f"{row['us_per_step']:.1f}",
                show(row["own_us"], 1),
                show(row["own_ratio_to_hand"], 2),
                show(row["overhead_us"], 1),
                show(row["ratio_to_hand"], 2),
            )
            lines.append(f"| {name} | {s} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--steps", type=int, default=3000, help="timed steps per setting a repeat")
    parser.add_argument("--repeats", type=int, default=5, help="rounds; medians are shown")
    parser.add_argument("--chunk", type=int, default=100, help="steps per setting a round")
    parser.add_argument("--seed", type=int, default=0, help="the first repeat's first reset seed")
    parser.add_argument(
        "--envs", nargs="+", choices=[c.name for c in CASES], default=[c.name for c in CASES]
    )
    parser.add_argument("--json", type=Path, help="also write the results here")
    args = parser.parse_args(argv)
    if min(args.steps, args.repeats, args.chunk) < 1:
        parser.error("--steps, --repeats and --chunk must be at least 1")
    timer = timer_cost_ns()
    results = {}
    for case in CASES:
        if case.name in args.envs:
            try:
                results[case.name] = bench(
                    case, steps=args.steps, repeats=args.repeats, chunk=args.chunk, seed=args.seed
                )
            except MaskMismatch as err:
                print(f"bench_gym: masks differ: {err}", file=sys.stderr)
                return 1
    print(
        f"CPU time (process_time_ns) in env.step, {args.steps} steps per setting, median of "
        f"{args.repeats} repeats; one timer reading costs {timer / 1000:.2f} us (it cancels in "
        "both measures of what a setting adds)"
    )
    for name, res in results.items():
        print(
            f"{name}: {res['rule']}; the masks of {', '.join(SETTINGS[1:])} identical at all "
            f"{res['masks_checked']} steps "
            f"({res['blocking_steps']} blocking an action)"
            + (f"; {res['note']}" if res["note"] else "")
        )
    print()
    print(table(results))
    print()
    for name, res in results.items():
        labels = res["settings"]["labels"]
        ratio, diff = labels["own_ratio_to_hand"], labels["ratio_to_hand"]
        shown = "n/a (the hand mask's own work is not above 0)" if ratio is None else f"{ratio:.2f}"
        met = ratio is not None and ratio <= GOAL
        print(
            f"{name}: labels' own work / hand's {shown}, goal <= {GOAL}: "
            + ("met" if met else "not met")
            + ("" if diff is None else f" (difference of step times / hand's: {diff:.2f})")
        )
    if args.json:
        payload = {
            "timer": "time.process_time_ns",
            "timer_ns": timer,
            "steps": args.steps,
            "repeats": args.repeats,
            "seed": args.seed,
            "settings": list(SETTINGS),
            "goal_ratio": GOAL,
            "envs": results,
        }
        args.json.write_text(json.dumps(payload, indent=1) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
