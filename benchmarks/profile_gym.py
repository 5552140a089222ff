"""Where ShieldWrapper's time per step goes, on the streams of ``bench_gym.py``.

Two views of the same replayed steps (``bench_gym.py``'s recorded random masked actions):

* ``--hooks`` (the default): timers around the wrapper's main pieces only (the inner env's step,
  ``LabelledMasks.update``, the ``labels`` function, ``Shield.mask``, ``Shield.check``,
  ``Counters.block``, ``ActionSet.masks``, ``Shield.step``, ``ActionSet.find``, ``_info``), in wall
  nanoseconds (``time.perf_counter_ns``), each piece's mean microseconds per step. A piece's time
  includes the pieces it calls (indented below it); "own lines" is what is left of its parent. The
  hooks cost what one empty hooked call costs (printed), once per piece and call. The pieces run as
  they do in a real loop, right after MiniGrid's step, which leaves the caches cold: each takes two
  to three times what it takes in a tight ``timeit`` loop.
* ``--cprofile``: cProfile over the same steps, the wrapper's calls (not MiniGrid's) by total
  time. cProfile hooks every call, so MiniGrid's several hundred calls a step and the wrapper's
  few dozen are all inflated; read the shares, not the microseconds.

Run:  python benchmarks/profile_gym.py [--setting labels] [--steps 20000] [--cprofile]
"""

from __future__ import annotations

import argparse
import cProfile
import functools
import pstats
import time
from collections.abc import Callable
from typing import Any

import bench_gym as bg
import gymnasium

import ltlshield.gym as lgym
from ltlshield.actions import ActionSet
from ltlshield.counters import Counters
from ltlshield.masking import LabelledMasks
from ltlshield.shield import Shield

# (owner, attribute, parent): the parent's time includes the piece's; None: the inner env's step
PIECES: tuple[tuple[Any, str, str | None], ...] = (
    (lgym.ShieldWrapper, "step", None),
    (None, "inner env.step", "ShieldWrapper.step"),
    (ActionSet, "find", "ShieldWrapper.step"),
    (Shield, "step", "ShieldWrapper.step"),
    (LabelledMasks, "update", "ShieldWrapper.step"),
    (None, "labels(env)", "LabelledMasks.update"),
    (Shield, "mask", "LabelledMasks.update"),
    (Shield, "check", "LabelledMasks.update"),
    (Counters, "block", "LabelledMasks.update"),
    (ActionSet, "masks", "LabelledMasks.update"),
    (lgym.ShieldWrapper, "_info", "ShieldWrapper.step"),
)
TOP = "ShieldWrapper.step"


def _key(owner: Any, attr: str) -> str:
    if owner is None:
        return attr
    return f"{owner.__name__}.{attr}" if isinstance(owner, type) else attr


class Spent:
    """Nanoseconds per piece, counted only inside the wrapper's step (not in reset)."""

    def __init__(self, keys: list[str]) -> None:
        self.ns = dict.fromkeys(keys, 0)
        self.inside = False

    def hook(self, fn: Callable[..., Any], key: str) -> Callable[..., Any]:
        clock, ns, top = time.perf_counter_ns, self.ns, key == TOP

        @functools.wraps(fn)
        def timed(*args: Any, **kwargs: Any) -> Any:
            if top:
                self.inside = True
            elif not self.inside:
                return fn(*args, **kwargs)
            t0 = clock()
            try:
                return fn(*args, **kwargs)
            finally:
                ns[key] += clock() - t0
                if top:
                    self.inside = False

        return timed


class Inner(gymnasium.Wrapper):
    """Times the step of the env the shield wraps."""

    def __init__(self, env: gymnasium.Env, spent: Spent) -> None:
        super().__init__(env)
        self._spent = spent

    def step(self, action: Any) -> Any:
        t0 = time.perf_counter_ns()
        out = self.env.step(action)
        self._spent.ns["inner env.step"] += time.perf_counter_ns() - t0
        return out


def hook_cost_ns(samples: int = 100_000) -> float:
    """What a hook adds to a call, in nanoseconds (an empty function, hooked and not)."""
    spent = Spent(["x"])
    spent.inside = True

    def empty() -> None:
        pass

    hooked = spent.hook(empty, "x")
    clock = time.perf_counter_ns
    t0 = clock()
    for _ in range(samples):
        hooked()
    t1 = clock()
    for _ in range(samples):
        empty()
    return ((t1 - t0) - (clock() - t1)) / samples


def make(case: bg.Case, setting: str, spent: Spent) -> lgym.ShieldWrapper:
    env = Inner(bg.InnerClock(gymnasium.make(case.env_id)), spent)  # bg.Replay needs the clock
    if setting == "label":
        return lgym.ShieldWrapper(env, [case.rule], case.label)
    full = "full" if setting == "full" else "counts"
    labels = spent.hook(case.labels, "labels(env)")
    return lgym.ShieldWrapper(env, [case.rule], labels=labels, info=full)


def hooks(case: bg.Case, setting: str, stream: bg.Stream) -> dict[str, float]:
    """Mean microseconds per step of each piece; prints them as a tree."""
    keys = [_key(o, a) for o, a, _ in PIECES]
    spent = Spent(keys)
    saved = []
    try:
        for (owner, attr, _), key in zip(PIECES, keys, strict=True):
            if owner is not None:
                saved.append((owner, attr, getattr(owner, attr)))
                setattr(owner, attr, spent.hook(getattr(owner, attr), key))
        env = make(case, setting, spent)
        bg.Replay(case, setting, env, stream).advance(len(stream.actions))
    finally:
        for owner, attr, fn in reversed(saved):
            setattr(owner, attr, fn)
    n = len(stream.actions)
    us = {k: v / n / 1000 for k, v in spent.ns.items()}
    children: dict[str, list[str]] = {}
    for (_, _, parent), key in zip(PIECES, keys, strict=True):
        if parent is not None:
            children.setdefault(parent, []).append(key)
    print(f"\n{case.name}, {setting}: {n} steps, mean us per step (hooks included)")
    print(
        f"  the wrapper's own work (its step minus the inner env's): "
        f"{us[TOP] - us['inner env.step']:.1f} us\n"
    )

    def show(key: str, depth: int) -> None:
        print(f"  {'  ' * depth}{key:<{36 - 2 * depth}} {us[key]:7.1f}")
        kids = children.get(key, [])
        for kid in kids:
            show(kid, depth + 1)
        if kids:
            own = us[key] - sum(us[k] for k in kids)
            print(f"  {'  ' * (depth + 1)}{'own lines':<{34 - 2 * depth}} {own:7.1f}")

    show(TOP, 0)
    return us


def cprofile(case: bg.Case, setting: str, stream: bg.Stream, top: int) -> None:
    """cProfile inside the wrapper's step only; prints the heaviest functions by total time."""
    profile = cProfile.Profile()
    step = lgym.ShieldWrapper.step

    def profiled(self: lgym.ShieldWrapper, action: Any) -> Any:
        return profile.runcall(step, self, action)

    lgym.ShieldWrapper.step = profiled  # type: ignore[method-assign]
    try:
        bg.Replay(case, setting, bg.make(case, setting), stream).advance(len(stream.actions))
    finally:
        lgym.ShieldWrapper.step = step  # type: ignore[method-assign]
    stats = pstats.Stats(profile)
    n = len(stream.actions)
    rows, inner, total = [], 0.0, 0.0
    for (path, line, fn), (_, calls, tot, cum, callers) in stats.stats.items():  # type: ignore[attr-defined]
        where = path.rsplit("site-packages/", 1)[-1].rsplit("/ltlshield/", 1)[-1]
        if fn == "step" and where.startswith("gym.py"):
            total = cum
        if fn == "step" and where.startswith("gymnasium/wrappers/common.py"):
            # the inner env's step: the one ShieldWrapper.step calls
            inner += sum(c[3] for k, c in callers.items() if k[0].endswith("ltlshield/gym.py"))
        if "minigrid" in path:
            continue
        if path == "~":  # a builtin: count only its calls from outside MiniGrid
            outside = [c for k, c in callers.items() if "minigrid" not in k[0]]
            calls, tot, cum = (sum(c[i] for c in outside) for i in (1, 2, 3))
        if calls:
            rows.append((tot, cum, calls, f"{where}:{line}({fn})"))
    print(f"\n{case.name}, {setting}: cProfile of ShieldWrapper.step over {n} steps")
    print(
        f"  per step: {total / n * 1e6:.0f} us in all, {inner / n * 1e6:.0f} us in the inner "
        f"env's step, {(total - inner) / n * 1e6:.0f} us the wrapper's (inflated by the "
        "profiler; MiniGrid's functions are left out below)\n"
    )
    print(f"  {'tottime us/step':>15} {'cumtime us/step':>15} {'calls/step':>10}  function")
    for tot, cum, calls, where in sorted(rows, reverse=True)[:top]:
        print(f"  {tot / n * 1e6:15.1f} {cum / n * 1e6:15.1f} {calls / n:10.1f}  {where}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--setting", choices=bg.SETTINGS[2:], default="labels")
    parser.add_argument("--steps", type=int, default=20000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument(
        "--envs", nargs="+", choices=[c.name for c in bg.CASES], default=[c.name for c in bg.CASES]
    )
    parser.add_argument("--cprofile", action="store_true", help="cProfile instead of the hooks")
    parser.add_argument("--top", type=int, default=25, help="cProfile rows to show")
    args = parser.parse_args(argv)
    if not args.cprofile:
        print(f"a hook adds {hook_cost_ns():.0f} ns to each call it times")
    for case in bg.CASES:
        if case.name not in args.envs:
            continue
        stream = bg.record(case, steps=args.steps, seed=args.seed)
        warm = bg.record(case, steps=200, seed=args.seed + 99_999_999)
        bg.Replay(case, args.setting, bg.make(case, args.setting), warm).advance(200)
        if args.cprofile:
            cprofile(case, args.setting, stream, args.top)
        else:
            hooks(case, args.setting, stream)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
