"""Plans and their replay: how offline methods (GA, AVNR, OR-Tools) are scored in the simulator.

A :class:`Plan` gives each robot an ordered list of :class:`Stop` s: deliver cargo type ``cargo``
(or, with ``cargo=-1``, whatever the task needs, in the robot's type priority) to task ``task``.
Depot visits are implicit: an empty robot goes to the depot that is best on its way to its next
stop. :class:`PlanPolicy` follows a plan inside the shielded simulator, so a plan never breaks a
clause or a physical rule: a stop the masks forbid now is put off, a stop whose need is already
met is skipped, and when a robot's route is used up it falls back to a base policy (Greedy by
default) so that the episode still completes. :func:`plan_from_result` reads a recorded episode
back into a plan (the warm start of a search).

>>> from robosched.generate import generate_instance
>>> inst = generate_instance(437485271, "1")
>>> from robosched.methods.greedy import greedy
>>> from robosched.run import run_episode
>>> res = run_episode(inst, greedy, record=True)
>>> plan = plan_from_result(res, inst)
>>> replay = replay_plan(inst, plan)
>>> replay.success, plan.stops == sum(s.kind == 2 and s.node >= 3 for s in res.segments)
(True, True)
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

from robosched.instance import Instance
from robosched.methods.greedy import greedy
from robosched.run import run_episode
from robosched.sim import EpisodeResult, Params
from robosched.sim.masks import LOAD, MOVE, UNLOAD, Action, Mask, bits

if TYPE_CHECKING:
    from robosched.sim import Simulator

__all__ = ["Plan", "PlanPolicy", "Stop", "plan_from_result", "replay_plan"]

_UNLOAD = Action(UNLOAD)


@dataclass(frozen=True, slots=True)
class Stop:
    """Deliver cargo type ``cargo`` (-1: any type the task needs) to task index ``task``."""

    task: int
    cargo: int = -1


@dataclass(frozen=True, slots=True)
class Plan:
    """One route of stops per robot, plus optional per-robot cargo priorities (best first) used
    for stops with ``cargo=-1``."""

    routes: tuple[tuple[Stop, ...], ...]
    priorities: tuple[tuple[int, ...], ...] = ()

    def __post_init__(self) -> None:
        if self.priorities and len(self.priorities) != len(self.routes):
            raise ValueError(
                f"Plan: {len(self.priorities)} priority lists for {len(self.routes)} routes"
            )

    def check(self, instance: Instance) -> None:
        """Raise ValueError naming the first route or stop that does not fit ``instance``."""
        if len(self.routes) != instance.num_agents:
            raise ValueError(
                f"Plan has {len(self.routes)} routes; the instance has {instance.num_agents} robots"
            )
        for r, route in enumerate(self.routes):
            for i, s in enumerate(route):
                if not 0 <= s.task < instance.num_tasks:
                    raise ValueError(f"Plan.routes[{r}][{i}]: task {s.task} does not exist")
                if not -1 <= s.cargo < instance.num_types:
                    raise ValueError(f"Plan.routes[{r}][{i}]: cargo type {s.cargo} does not exist")

    @property
    def stops(self) -> int:
        return sum(len(r) for r in self.routes)


Policy = Callable[["Simulator", int, Mask], Action]


class PlanPolicy:
    """Follows a :class:`Plan` in the simulator (a fresh one per episode: it keeps route state)."""

    def __init__(self, plan: Plan, *, fallback: Policy = greedy) -> None:
        self.plan = plan
        self.fallback = fallback
        self._pending = [list(route) for route in plan.routes]

    def _wanted(self, sim: Simulator, r: int, s: Stop) -> list[int]:
        """The types robot ``r`` could still usefully bring to stop ``s``, best first."""
        cap = sim.capacity(r)
        t = s.task
        if s.cargo >= 0:
            ok = cap[s.cargo] > 0 and sim.effective(t, s.cargo) > 0
            return [s.cargo] if ok else []
        order = self.plan.priorities[r] if self.plan.priorities else range(len(cap))
        return [k for k in order if cap[k] > 0 and sim.effective(t, k) > 0]

    def _prune(self, sim: Simulator, r: int) -> list[Stop]:
        """Drop the stops at the head of the route whose need is already met."""
        pending = self._pending[r]
        while pending and not self._wanted(sim, r, pending[0]):
            pending.pop(0)
        return pending

    def __call__(self, sim: Simulator, r: int, mask: Mask) -> Action:
        D = sim.num_depots
        p = sim.node_of(r)
        pending = self._pending[r]
        if mask.unload:
            if p >= D:  # a delivery: the first stop at this task is served
                for i, s in enumerate(pending):
                    if s.task == p - D:
                        del pending[i]
                        break
            return _UNLOAD
        pending = self._prune(sim, r)
        k, amount = sim.cargo(r)
        if amount and mask.move:  # loaded: the first stop this cargo serves that may be visited
            for s in pending:
                serves = s.cargo == k or s.cargo < 0
                if serves and mask.move >> (D + s.task) & 1 and sim.effective(s.task, k) > 0:
                    return Action(MOVE, D + s.task)
            return self.fallback(sim, r, mask)
        if mask.load:  # at a depot, empty: load for the next stops, in route order
            for s in pending:
                for want in self._wanted(sim, r, s):
                    if mask.load >> want & 1:
                        return Action(LOAD, want)
            return self.fallback(sim, r, mask)
        if mask.move and not amount and pending:  # empty: the depot best on the way there
            depots = mask.move & ((1 << D) - 1)
            if depots:
                s = pending[0]
                types = self._wanted(sim, r, s)
                goal = D + s.task
                best, best_cost = -1, float("inf")
                for d in bits(depots):
                    if any(sim.stock_of(d, t) > 0 for t in types):
                        cost = sim.dist(p, d) + sim.dist(d, goal)
                        if cost < best_cost:
                            best, best_cost = d, cost
                if best >= 0:
                    return Action(MOVE, best)
        return self.fallback(sim, r, mask)


def replay_plan(
    instance: Instance,
    plan: Plan,
    *,
    params: Params | None = None,
    seed: int | None = None,
    record: bool = False,
    fallback: Policy = greedy,
) -> EpisodeResult:
    """Score ``plan`` in the shielded simulator (see :class:`PlanPolicy`)."""
    plan.check(instance)
    return run_episode(
        instance,
        PlanPolicy(plan, fallback=fallback),
        params=params,
        seed=seed,
        record=record,
    )


def plan_from_result(result: EpisodeResult, instance: Instance) -> Plan:
    """The deliveries of a recorded episode (``record=True``) as a plan, in the order made."""
    if not result.segments and result.decisions:
        raise ValueError("plan_from_result needs an episode run with record=True")
    D = instance.num_depots
    routes: list[list[Stop]] = [[] for _ in range(instance.num_agents)]
    for seg in result.segments:
        if seg.kind == UNLOAD and seg.node >= D and seg.amount > 0:
            routes[seg.robot].append(Stop(seg.node - D, seg.cargo))
    return Plan(tuple(tuple(r) for r in routes))
