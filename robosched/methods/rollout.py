"""``rollout``: one-step lookahead over a base heuristic, never worse than the base.

At every decision with a choice, the deciding robot tries the base's top ``k`` actions; for each
one the rest of the episode is simulated with the base policy from a snapshot of the simulator
(:meth:`~robosched.Simulator.snapshot`: no re-parsing, no new shields), and the action whose
completed episode ends first is taken. The rollout is *fortified*: it keeps the best complete
episode found so far as an action sequence and keeps following it unless a candidate beats it,
so its makespan is never worse than the base's from the start (the base's own episode is the
first best-known one). When the budget runs out, it follows the best-known sequence to the end.

Scoring a finished rollout: the makespan on success; otherwise ``t_max`` plus ``t_max`` per task
left undone (so a completed episode always beats a failed one, and a failure that finishes more
tasks beats one that finishes fewer).

>>> from robosched.generate import generate_instance
>>> from robosched.methods.greedyplus import GreedyPlus
>>> from robosched.run import run_episode
>>> inst = generate_instance(437485271, "1", ltl=True)
>>> res = rollout_episode(inst, base=GreedyPlus(), k=3, budget=20.0)
>>> base = run_episode(inst, GreedyPlus())
>>> res.success, res.makespan <= base.makespan
(True, True)
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, replace

from robosched.instance import Instance
from robosched.masks import Action, Mask
from robosched.methods.budget import Deadline, resolve_budget
from robosched.sim import EpisodeResult, Params, Simulator

__all__ = ["RolloutStats", "rollout_episode"]

Policy = Callable[[Simulator, int, Mask], Action]
Ranker = Callable[[Simulator, int, Mask], list[Action]]


@dataclass(frozen=True, slots=True)
class RolloutStats:
    """What a rollout episode did: decisions, those with a choice, simulated continuations,
    decisions where the lookahead changed the action, and whether the budget ran out."""

    decisions: int
    choices: int
    simulations: int
    improvements: int
    base_score: float
    budget_exhausted: bool


def _score(sim: Simulator) -> float:
    t_max = sim.params.t_max
    if sim.tasks_done == sim.num_tasks:
        res = sim.result()
        return res.makespan if res.success else t_max * 2
    return t_max + t_max * (sim.num_tasks - sim.tasks_done)


def _finish(sim: Simulator, base: Policy, robot: int | None) -> tuple[float, list[Action]]:
    """Run ``base`` to the end from the current state; its score and the actions it took."""
    actions: list[Action] = []
    while robot is not None:
        a = base(sim, robot, sim.mask)
        actions.append(a)
        robot = sim.step(a)
    return _score(sim), actions


def _default_ranker(base: Policy) -> Ranker:
    ranked = getattr(base, "ranked", None)
    if callable(ranked):
        return ranked  # type: ignore[no-any-return]

    def rank(sim: Simulator, r: int, mask: Mask) -> list[Action]:
        first = base(sim, r, mask)
        return [first, *(a for a in mask.actions() if a != first)]

    return rank


def rollout_episode(
    instance: Instance,
    *,
    base: Policy,
    k: int = 3,
    budget: float | None = None,
    params: Params | None = None,
    seed: int | None = None,
    record: bool = False,
    ranker: Ranker | None = None,
    stats: list[RolloutStats] | None = None,
) -> EpisodeResult:
    """One episode of the fortified rollout over ``base`` (see the module docstring).

    Args:
        base: a deterministic policy (given the simulator state).
        k: candidates per decision (the base's top ``k``; 1 is the base itself).
        budget: wall seconds for the episode (default: the paper's budget of its tier).
        ranker: ``ranker(sim, robot, mask)`` -> allowed actions best first, the base's choice
            first; defaults to ``base.ranked`` or the base's choice then the mask's order.
        stats: if given, a :class:`RolloutStats` is appended to it.
    """
    if isinstance(k, bool) or not isinstance(k, int) or k < 1:
        raise ValueError(f"rollout: k must be an int >= 1, got {k!r}")
    deadline = Deadline(resolve_budget(budget, instance))
    rank = ranker if ranker is not None else _default_ranker(base)
    start = time.perf_counter()
    sim = Simulator(instance, params=params, seed=seed, record=record)
    robot = sim.reset()
    snap = sim.snapshot()
    best_score, best_plan = _finish(sim, base, robot)  # the base's own episode
    base_score = best_score
    sim.restore(snap)
    decisions = choices = simulations = improvements = 0
    pos = 0  # position in best_plan of the next action
    exhausted = False
    while robot is not None:
        mask = sim.mask
        follow = best_plan[pos]
        decisions += 1
        if not exhausted and deadline.expired():
            exhausted = True
        if exhausted:
            robot = sim.step(follow)
            pos += 1
            continue
        candidates = rank(sim, robot, mask)[:k]
        if len(candidates) > 1 or candidates[0] != follow:
            choices += 1
            snap = sim.snapshot()
            chosen = follow
            for a in candidates:
                if a == follow:
                    continue
                if deadline.expired():
                    exhausted = True
                    break
                nxt = sim.step(a)
                score, tail = _finish(sim, base, nxt)
                simulations += 1
                sim.restore(snap)
                if score < best_score - 1e-9:
                    best_score, chosen = score, a
                    best_plan = [*best_plan[:pos], a, *tail]
            if chosen != follow:
                improvements += 1
            robot = sim.step(chosen)
        else:
            robot = sim.step(follow)
        pos += 1
    result = replace(sim.result(), solve_time=time.perf_counter() - start)
    if stats is not None:
        stats.append(
            RolloutStats(decisions, choices, simulations, improvements, base_score, exhausted)
        )
    return result
