"""Steps per second of RoboschedVectorEnv against RoboschedEnv, side by side in one run.

Three settings play tier-4 episodes (drawn instances, no clauses unless ``--ltl``) with
uniformly random masked actions:

* ``single``: one ``RoboschedEnv``, reset when its episode ends;
* ``vector``: one ``RoboschedVectorEnv`` of ``--envs`` envs (auto-reset), ``copy=False`` (a
  training loop copies the arrays into its own buffers) and, as ``vector (copy)``, the default
  ``copy=True``;
* ``simulators``: ``--envs`` bare ``Simulator`` episodes, drawn and started as the envs draw
  theirs, stepped with no observation at all: what any env over these simulator objects must
  spend, whose ratio to ``single`` bounds the vector env's with clauses (without clauses its
  episodes are compiled arrays and no ``Simulator`` steps);
* ``simulators, no draws``: the same with the instances drawn and their simulators built
  beforehand (an episode's end resets its simulator): the simulator's steps alone, so that the
  difference to ``simulators`` is what drawing and building an episode costs per step.

What is timed is the env's own work, in CPU time of the process (``time.process_time_ns``):
``step`` and ``reset`` (and, for ``simulators``, drawing the instance, building the simulator,
``reset`` and ``step``). Drawing the random actions is not timed in any setting (for the vector
env a masked argmax of uniform noise over all envs, for the others a choice among the allowed
indices). The settings take turns in rounds of about ``--round`` CPU seconds each, so a busy
spell of the machine touches them all; each keeps its episodes going from round to round, and
every setting runs ``--seconds`` CPU seconds in all. A step of the vector env counts
``--envs`` steps. Run it on one core (``taskset -c 0``): the ratio is the speed-up per core.

Run:  taskset -c 0 python benchmarks/bench_vec_env.py [--envs 64] [--seconds 20] [--json PATH]
(needs the ``gym`` extra)
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from robosched.env import RoboschedEnv, RoboschedVectorEnv
from robosched.generate import generate_instance, tier_key
from robosched.sim import Simulator
from robosched.sim.masks import bits

GOAL = 20.0  # vector env steps/s over the single env's, with 64 envs at tier 4
SETTINGS = ("single", "vector", "vector (copy)", "simulators", "simulators, no draws")


class Runner:
    """One setting: ``run(budget_ns)`` steps until it has spent ``budget_ns`` of timed CPU
    time; ``steps`` and ``ns`` add up what it did, ``episodes`` the episodes it finished."""

    def __init__(self) -> None:
        self.steps = 0
        self.ns = 0
        self.episodes = 0

    def run(self, budget_ns: int) -> None:
        raise NotImplementedError


class Single(Runner):
    def __init__(self, tier: Any, ltl: bool, seed: int) -> None:
        super().__init__()
        self.env = RoboschedEnv(tier=tier, ltl=ltl)
        self.rng = np.random.default_rng(seed)
        clock = time.process_time_ns()
        _, info = self.env.reset(seed=seed)
        self.ns += time.process_time_ns() - clock
        self.mask = info["action_mask"]

    def run(self, budget_ns: int) -> None:
        env, rng, spent = self.env, self.rng, 0
        clock = time.process_time_ns
        while spent < budget_ns:
            action = int(rng.choice(np.flatnonzero(self.mask)))
            t0 = clock()
            _, _, done, _, info = env.step(action)
            if done:
                _, info = env.reset()
            spent += clock() - t0
            self.episodes += done
            self.mask = info["action_mask"]
            self.steps += 1
        self.ns += spent


class Vector(Runner):
    def __init__(self, envs: int, tier: Any, ltl: bool, seed: int, *, copy: bool) -> None:
        super().__init__()
        self.env = RoboschedVectorEnv(envs, tier=tier, ltl=ltl, copy=copy)
        self.rng = np.random.default_rng(seed)
        self.n = envs
        clock = time.process_time_ns()
        _, info = self.env.reset(seed=seed)
        self.ns += time.process_time_ns() - clock
        self.mask = info["action_mask"]

    def run(self, budget_ns: int) -> None:
        env, rng, spent = self.env, self.rng, 0
        clock = time.process_time_ns
        while spent < budget_ns:
            noise = rng.random(self.mask.shape)
            actions = np.argmax(np.where(self.mask, noise, -1.0), axis=1)
            t0 = clock()
            _, _, done, _, info = env.step(actions)
            spent += clock() - t0
            self.episodes += int(done.sum())
            self.mask = info["action_mask"]
            self.steps += self.n
        self.ns += spent


class Simulators(Runner):
    """Bare simulators: drawn as the envs draw their instances, no observations."""

    def __init__(self, envs: int, tier: Any, ltl: bool, seed: int, *, draw: bool = True) -> None:
        super().__init__()
        self.tier, self.ltl, self.draw = tier_key(tier), ltl, draw
        self.draws = np.random.default_rng(seed)
        self.rng = np.random.default_rng(seed + 1)
        clock = time.process_time_ns()
        self.sims = [self._start() for _ in range(envs)]
        self.ns += time.process_time_ns() - clock

    def _restart(self, sim: Simulator) -> Simulator:
        if not self.draw and sim.reset() is not None:
            return sim
        return self._start()

    def _start(self) -> Simulator:
        while True:
            inst = generate_instance(
                int(self.draws.integers(0, 2**31 - 1)), self.tier, ltl=self.ltl
            )
            sim = Simulator(inst)
            if sim.reset() is not None:
                return sim

    def run(self, budget_ns: int) -> None:
        sims, rng, spent = self.sims, self.rng, 0
        clock = time.process_time_ns
        while spent < budget_ns:
            actions = [_random_action(sim, rng) for sim in sims]
            t0 = clock()
            for i, sim in enumerate(sims):
                if sim.step(actions[i]) is None:
                    sims[i] = self._restart(sim)
                    self.episodes += 1
            spent += clock() - t0
            self.steps += len(sims)
        self.ns += spent


def _random_action(sim: Simulator, rng: np.random.Generator) -> tuple[int, int]:
    """A uniformly random allowed action, as the envs' random agents draw them."""
    m = sim.mask
    actions = [(2, -1)] if m.unload else []
    actions += [(1, k) for k in bits(m.load)]
    actions += [(0, n) for n in bits(m.move)]
    return actions[int(rng.integers(len(actions)))]


def interleaved(runners: dict[str, Runner], seconds: float, round_s: float) -> None:
    """Give each runner ``round_s`` CPU seconds in turn until each has had ``seconds``."""
    budget = int(round_s * 1e9)
    while min(r.ns for r in runners.values()) < seconds * 1e9:
        for r in runners.values():
            r.run(budget)


def report(runners: dict[str, Runner], envs: int, tier: str) -> dict[str, Any]:
    rate = {name: r.steps / (r.ns / 1e9) for name, r in runners.items()}
    single = rate["single"]
    rows = {
        name: {
            "steps": r.steps,
            "cpu_s": r.ns / 1e9,
            "episodes": r.episodes,
            "steps_per_s": rate[name],
            "us_per_step": 1e6 / rate[name],
            "ratio_to_single": rate[name] / single,
        }
        for name, r in runners.items()
    }
    print(f"| setting (tier {tier}, {envs} envs) | steps/s | us/step | / single |")
    print("|---|---:|---:|---:|")
    for name, row in rows.items():
        print(
            f"| {name} | {row['steps_per_s']:,.0f} | {row['us_per_step']:.2f} | "
            f"{row['ratio_to_single']:.1f}x |"
        )
    ratio = rows["vector"]["ratio_to_single"]
    verdict = "met" if ratio >= GOAL else "not met"
    print(f"vector / single: {ratio:.1f}x (goal >= {GOAL:g}x: {verdict})")
    sims, steps_only = rows["simulators"], rows["simulators, no draws"]
    print(
        f"bare simulators / single: {sims['ratio_to_single']:.1f}x (the most an env over "
        f"Simulator objects can reach): {steps_only['us_per_step']:.2f} us a step, "
        f"{sims['us_per_step'] - steps_only['us_per_step']:.2f} us a step to draw and build "
        "episodes"
    )
    return rows


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--envs", type=int, default=64, help="envs of the vector env (default 64)")
    ap.add_argument("--tier", default="4", help="tier of the drawn instances (default 4)")
    ap.add_argument("--ltl", action="store_true", help="attach the tier's clauses")
    ap.add_argument("--seconds", type=float, default=20.0, help="CPU seconds per setting")
    ap.add_argument("--round", type=float, default=0.5, help="CPU seconds per turn")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--json", type=Path, help="write the figures here")
    args = ap.parse_args(argv)
    if args.envs < 1 or args.seconds <= 0 or args.round <= 0:
        ap.error("--envs, --seconds and --round must be positive")
    tier = tier_key(args.tier)
    make: dict[str, Callable[[], Runner]] = {
        "single": lambda: Single(tier, args.ltl, args.seed),
        "vector": lambda: Vector(args.envs, tier, args.ltl, args.seed, copy=False),
        "vector (copy)": lambda: Vector(args.envs, tier, args.ltl, args.seed, copy=True),
        "simulators": lambda: Simulators(args.envs, tier, args.ltl, args.seed),
        "simulators, no draws": lambda: Simulators(
            args.envs, tier, args.ltl, args.seed, draw=False
        ),
    }
    runners = {name: make[name]() for name in SETTINGS}
    interleaved(runners, args.seconds, args.round)
    rows = report(runners, args.envs, str(tier))
    if args.json:
        payload = {
            "tier": str(tier),
            "ltl": args.ltl,
            "envs": args.envs,
            "timer": "time.process_time_ns",
            "goal_ratio": GOAL,
            "settings": rows,
            "ratio": rows["vector"]["ratio_to_single"],
        }
        args.json.write_text(json.dumps(payload, indent=1) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
