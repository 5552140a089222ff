"""Expert demonstrations for the learned policy: fortified rollout episodes, recorded as actions.

The strongest expert robosched has is ``rollout`` over ``greedy+``
(:mod:`robosched.methods.rollout`). An expert episode is stored as the instance's generator seed
and the list of actions it took, one JSON line per episode; the observations are rebuilt by
replaying those actions in :class:`~robosched.env.RoboschedEnv` (deterministic), so the file stays
small (a few kB per episode) and survives changes of the observation.

:func:`candidate_scores` scores ``greedy+``'s top ``k`` actions at a state, each continued to
the end with ``greedy+`` (a one-step lookahead, as the rollout does); they label the states of the
demonstrations and, in DAgger, the states the *learner* reaches (:func:`lookahead_label` is the
best of them).

Expert instances are drawn over the paper's training ranges, without clauses (as the paper
trains), from seeds that are never tier seeds.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from robosched.generate import generate_instance, tier_seeds
from robosched.methods.greedyplus import GreedyPlus
from robosched.methods.rollout import rollout_episode
from robosched.sim import Simulator
from robosched.sim.masks import Action

if TYPE_CHECKING:
    from robosched.env import RoboschedEnv

__all__ = [
    "Demonstration",
    "best_candidate",
    "candidate_scores",
    "deciding_robot",
    "expert_demonstration",
    "load_demonstrations",
    "lookahead_label",
    "training_seeds",
]


@dataclass(frozen=True, slots=True)
class Demonstration:
    """One expert episode: the instance's seed (drawn over the training ranges, no clauses),
    the actions as ``(op, arg)`` pairs, and the makespans of the expert and of ``greedy+``."""

    seed: int
    actions: tuple[tuple[int, int], ...]
    makespan: float
    base_makespan: float

    def to_json(self) -> str:
        return json.dumps(
            {
                "seed": self.seed,
                "actions": [list(a) for a in self.actions],
                "makespan": self.makespan,
                "base_makespan": self.base_makespan,
            }
        )

    @classmethod
    def from_json(cls, line: str) -> Demonstration:
        d = json.loads(line)
        return cls(
            seed=int(d["seed"]),
            actions=tuple((int(op), int(arg)) for op, arg in d["actions"]),
            makespan=float(d["makespan"]),
            base_makespan=float(d["base_makespan"]),
        )


def training_seeds(start: int, count: int) -> list[int]:
    """``count`` generator seeds from ``start`` on, skipping the 30 tier seeds."""
    if start < 0 or count < 0:
        raise ValueError(f"training_seeds: start and count must be >= 0, got {start}, {count}")
    banned = set(tier_seeds())
    out: list[int] = []
    s = start
    while len(out) < count:
        if s not in banned:
            out.append(s)
        s += 1
    return out


def expert_demonstration(seed: int, *, k: int = 3, tier: str | None = None) -> Demonstration:
    """The fortified rollout's episode on the instance of ``seed`` (drawn over the training
    ranges, or with ``tier``'s sizes; never with clauses)."""
    inst = generate_instance(seed, tier)
    trace: list[Action] = []
    stats: list = []
    res = rollout_episode(inst, base=GreedyPlus(), k=k, budget=1e9, trace=trace, stats=stats)
    return Demonstration(
        seed=seed,
        actions=tuple((a.op, a.arg) for a in trace),
        makespan=float(res.makespan),
        base_makespan=float(stats[0].base_score),
    )


def candidate_scores(
    sim: Simulator, robot: int, *, k: int = 3, base: GreedyPlus | None = None
) -> list[tuple[Action, float]]:
    """``base``'s top ``k`` actions at the simulator's current state, each with the score of
    taking it and following ``base`` to the end (the makespan on success; the rollout's
    penalty otherwise). The simulator is left as it was. These are the labels the policy
    learns from: which candidate is best, and by how much."""
    from robosched.methods.rollout import finish  # the rollout's own continuation

    base = base if base is not None else GreedyPlus()
    candidates = base.ranked(sim, robot, sim.mask)[:k]
    if len(candidates) == 1:
        return [(candidates[0], 0.0)]
    snap = sim.snapshot()
    out = []
    for a in candidates:
        score, _ = finish(sim, base, sim.step(a))
        sim.restore(snap)
        out.append((a, score))
    return out


def deciding_robot(env: RoboschedEnv) -> int:
    """The robot deciding now in a running episode of ``env`` (whose candidates are scored)."""
    robot = env.robot
    if robot is None:
        raise RuntimeError("the episode is over: no robot decides")
    return int(robot)


def lookahead_label(
    sim: Simulator, robot: int, *, k: int = 3, base: GreedyPlus | None = None
) -> Action:
    """The expert's action at the simulator's current state (the DAgger query): the best of
    :func:`candidate_scores` (ties go to the higher-ranked action)."""
    return best_candidate(candidate_scores(sim, robot, k=k, base=base))


def best_candidate(scored: list[tuple[Action, float]]) -> Action:
    """The lowest-scoring of :func:`candidate_scores` (ties go to the higher-ranked action)."""
    best = min(s for _, s in scored)
    return next(a for a, s in scored if s <= best + 1e-9)


def load_demonstrations(path: str | os.PathLike[str]) -> list[Demonstration]:
    """Every demonstration in a JSONL file (missing file: none); a torn last line is skipped."""
    p = Path(path)
    if not p.exists():
        return []
    out = []
    for line in p.read_text().splitlines():
        try:
            out.append(Demonstration.from_json(line))
        except (json.JSONDecodeError, KeyError, TypeError):
            continue  # a line cut short by a kill
    return out
