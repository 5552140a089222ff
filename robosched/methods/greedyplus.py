"""``greedy+``: Greedy with the load and the destination chosen by need, scarcity and distance.

Greedy loads the lowest-index type still needed anywhere, so robots haul full loads for a unit or
two of need while the types few robots can carry pile up at the end. ``greedy+`` keeps Greedy's
structure (unload when allowed; move empty robots to the nearest allowed node) and changes two
choices:

- **Load**: among the allowed types ``k``, the one with the best

  ``scarcity(k) * useful(k) / time_to_first_delivery(k)``

  where ``scarcity(k) = W_k / C_k`` is the effective need of ``k`` left in the whole instance
  divided by the fleet's capacity for it (how many full fleet-loads of ``k`` are still to go:
  the types that will finish last come first), ``useful(k) = min(capacity_k, W_k)`` is what this
  load can contribute, and ``time_to_first_delivery(k)`` is the travel time to the nearest task
  that needs ``k`` plus a small lead time.
- **Move while loaded**: to the allowed task with the most cargo delivered per distance,
  ``min(carried, effective need) * urgency(t) / (distance + eps)``.
- **Precedence**: ``urgency(t) = 1 + urgency * height(t)``, where ``height(t)`` is the length of
  the longest chain of sequential clauses that waits on task ``t`` (0 for a task nothing waits
  on). It weights both the delivery choice and the need ``W_k`` behind the load choice, so the
  tasks that gate long chains are served first. Without clauses every weight is 1.

- **Coordination** (two keyword constants, off by default; ``greedy+c`` turns both on). In
  the end game greedy+ loses most of what a rollout over it gains: robots carry leftover cargo
  to far tasks while others were better placed (``docs/baselines.md``). Two terms look at the
  other robots:

  - ``supply``: the cargo of type ``k`` that other robots carry and have not yet reserved for a
    task is counted, times ``supply``, as already on its way, so the load score sees only the
    need it leaves uncovered (``W_k`` and ``useful(k)`` shrink by it);
  - ``rivalry``: a loaded robot's delivery score is multiplied by ``((d' + eps) / (d +
    eps)) ** rivalry``, where ``d`` is its distance to the task and ``d'`` the distance to it
    from the nearest other robot carrying the same type (from where that robot is, or is
    travelling to). A task this robot is better placed for than the other carriers wins over
    one they will reach anyway.

  Both look at every other robot once per load or delivery decision: ``greedy+c`` takes
  1.1-1.7x greedy+'s time per episode, for 0.94-0.98x its makespan on every tier
  (``docs/experiments.md``).

- **Tunable shape** (keyword constants whose defaults are the rule above): the exponents of
  the load score's factors (``need_power``, ``useful_power``, ``time_power``, and
  ``fill_power`` on ``useful(k) / capacity_k``), the exponent of the delivery distance
  (``distance_power``) and ``depot_lookahead``: with it above 0, an empty robot does not go to
  the nearest depot but to the one whose best load scores best with the time to the first
  delivery counted as ``depot_lookahead * (nearest needing task from the depot) + (the leg to
  the depot)``. ALIS-WC's hint scorer searches over these (``robosched.aliswc.search``).

Same speed class as Greedy (a few microseconds per decision). Shape constants off their
defaults cost more: about 1.25x per tier-4 episode for the exponents and 2x with the depot
look-ahead (0.029 and 0.045 s against 0.023 s, measured on one instance). Measured at about
0.71 x Greedy's tier-4 makespan (``docs/results.md``); the constants were chosen on seeds 0-19,
not on the tier seeds.

>>> from robosched.generate import generate_instance
>>> from robosched.run import run_episode
>>> from robosched.methods.greedy import greedy
>>> inst = generate_instance(437485271, "4")
>>> plus = run_episode(inst, GreedyPlus())
>>> plus.success, plus.makespan < run_episode(inst, greedy).makespan
(True, True)
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from types import MappingProxyType
from typing import TYPE_CHECKING, ClassVar

from robosched.instance import Instance
from robosched.sim.masks import LOAD, MOVE, UNLOAD, Action, Mask, bits

if TYPE_CHECKING:
    from robosched.sim import Simulator

__all__ = ["COORDINATED", "GreedyPlus", "greedy_plus", "precedence_heights"]

_UNLOAD = Action(UNLOAD)
#: The least uncovered need ``supply`` leaves a type (its load score stays finite and ordered).
_COVERED = 1e-3


def precedence_heights(instance: Instance) -> list[int]:
    """Per task, the length of the longest chain of sequential clauses that starts at it.

    >>> from ltlshield import SequentialClause
    >>> from robosched.generate import generate_instance
    >>> inst = generate_instance(437485271, "1").with_clauses(
    ...     (SequentialClause(0, 1), SequentialClause(1, 2), SequentialClause(0, 3)))
    >>> precedence_heights(inst)[:5]
    [2, 1, 0, 0, 0]
    """
    succ: list[list[int]] = [[] for _ in range(instance.num_tasks)]
    for a, b in instance.precedences:
        succ[a].append(b)
    height = [-1] * instance.num_tasks
    for root in range(instance.num_tasks):  # iterative DFS: chains may be long
        stack = [(root, 0)]
        while stack:
            t, i = stack.pop()
            if height[t] >= 0:
                continue
            if i < len(succ[t]):
                stack.append((t, i + 1))
                u = succ[t][i]
                if height[u] < 0:
                    stack.append((u, 0))
                continue
            height[t] = max((1 + height[u] for u in succ[t]), default=0)
    return height


class GreedyPlus:
    """The ``greedy+`` policy (stateless apart from a per-instance cache; reusable across
    episodes and simulator copies).

    Args:
        lead: time added to the travel time to the first delivery when scoring a load.
        eps: distance added to every destination's distance when a loaded robot picks where to
            deliver (keeps a very near task with little need from always winning).
        urgency: weight per level of precedence height (0: ignore the clauses' structure).
    """

    __slots__ = (
        "_fleet",
        "_for",
        "_plain",
        "_weight",
        "depot_lookahead",
        "distance_power",
        "eps",
        "fill_power",
        "lead",
        "need_power",
        "rivalry",
        "supply",
        "time_power",
        "urgency",
        "useful_power",
    )

    #: The keyword constants and their defaults (the rule of the module docstring).
    DEFAULTS: ClassVar[Mapping[str, float]] = MappingProxyType(
        {
            "lead": 0.04,
            "eps": 0.04,
            "urgency": 1.0,
            "need_power": 1.0,
            "useful_power": 1.0,
            "time_power": 1.0,
            "fill_power": 0.0,
            "distance_power": 1.0,
            "depot_lookahead": 0.0,
            "supply": 0.0,
            "rivalry": 0.0,
        }
    )

    def __init__(
        self,
        *,
        lead: float = 0.04,
        eps: float = 0.04,
        urgency: float = 1.0,
        need_power: float = 1.0,
        useful_power: float = 1.0,
        time_power: float = 1.0,
        fill_power: float = 0.0,
        distance_power: float = 1.0,
        depot_lookahead: float = 0.0,
        supply: float = 0.0,
        rivalry: float = 0.0,
    ) -> None:
        given = {
            "lead": lead,
            "eps": eps,
            "urgency": urgency,
            "need_power": need_power,
            "useful_power": useful_power,
            "time_power": time_power,
            "fill_power": fill_power,
            "distance_power": distance_power,
            "depot_lookahead": depot_lookahead,
            "supply": supply,
            "rivalry": rivalry,
        }
        signed = ("fill_power",)  # the one constant that may be negative
        for name, v in given.items():
            if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
                raise ValueError(f"GreedyPlus: {name} must be a finite number, got {v!r}")
            if name not in signed and not v >= 0:
                raise ValueError(f"GreedyPlus: {name} must be a number >= 0, got {v!r}")
        if not (eps > 0 and lead > 0):
            raise ValueError(f"GreedyPlus: lead and eps must be > 0, got {lead!r}, {eps!r}")
        self.lead = float(lead)
        self.eps = float(eps)
        self.urgency = float(urgency)
        self.need_power = float(need_power)
        self.useful_power = float(useful_power)
        self.time_power = float(time_power)
        self.fill_power = float(fill_power)
        self.distance_power = float(distance_power)
        self.depot_lookahead = float(depot_lookahead)
        self.supply = float(supply)
        self.rivalry = float(rivalry)
        # the score exponents at their defaults: the plain formulas (no pow calls)
        powers = ("need_power", "useful_power", "time_power", "fill_power", "distance_power")
        self._plain = all(given[k] == self.DEFAULTS[k] for k in powers)
        self._fleet: list[int] = []
        self._weight: list[float] = []  # per node: 1 + urgency * height; [] without clauses
        self._for: object = None

    def constants(self) -> dict[str, float]:
        """The keyword constants, as ``GreedyPlus(**constants())`` takes them."""
        return {name: getattr(self, name) for name in self.DEFAULTS}

    def __repr__(self) -> str:
        changed = {k: v for k, v in self.constants().items() if v != self.DEFAULTS[k]}
        return "GreedyPlus(" + ", ".join(f"{k}={v!r}" for k, v in changed.items()) + ")"

    def _prepare(self, sim: Simulator) -> None:
        inst = sim.instance
        if self._for is inst:
            return
        caps = inst.robot_capacities
        self._fleet = [sum(c[k] for c in caps) for k in range(sim.num_types)]
        heights = precedence_heights(inst)
        self._weight = []
        if any(heights) and self.urgency:
            self._weight = [1.0] * sim.num_depots + [1.0 + self.urgency * h for h in heights]
        self._for = inst

    def load_score(
        self,
        sim: Simulator,
        r: int,
        depot: int,
        k: int,
        *,
        leg: float | None = None,
        free: Sequence[int] | None = None,
    ) -> float:
        """How good loading type ``k`` at ``depot`` is for robot ``r`` now (higher is better);
        ``leg``: a distance still to travel before the load (``depot_lookahead``'s depot choice);
        ``free``: :func:`_free_cargo` of this decision, if already computed (``supply`` on)."""
        total = sim.effective_total(k)
        nodes = sim.needing(k)
        if total <= 0 or not nodes:
            return -math.inf
        self._prepare(sim)
        need = float(total)
        if self._weight:
            w, D = self._weight, sim.num_depots
            need = sum(sim.effective(n - D, k) * w[n] for n in bits(nodes))
        row = sim.distance_row(depot)
        nearest = min(row[n] for n in bits(nodes))
        cap = sim.capacity(r)[k]
        useful: float = min(cap, total)
        if self.supply:
            # what other robots carry unreserved is on its way: only the rest is this load's
            if free is None:
                free = _free_cargo(sim, r)
            uncovered = max(total - self.supply * free[k], _COVERED)
            need *= uncovered / total
            useful = min(cap, uncovered)
        if leg is not None:
            nearest = self.depot_lookahead * nearest + leg
        time = self.lead + nearest / sim.params.speed
        if self._plain:
            return (need / self._fleet[k]) * useful / time
        return (
            (need / self._fleet[k]) ** self.need_power
            * useful**self.useful_power
            * (useful / cap) ** self.fill_power
            / time**self.time_power
        )

    def depot_score(
        self, sim: Simulator, r: int, d: int, leg: float, *, free: Sequence[int] | None = None
    ) -> float:
        """An empty robot's score for going to depot ``d`` (``leg`` away) with
        ``depot_lookahead`` on: its best load there, the whole trip counted."""
        cap = sim.capacity(r)
        return max(
            (
                self.load_score(sim, r, d, k, leg=leg, free=free)
                for k in range(sim.num_types)
                if cap[k] and sim.stock_of(d, k)
            ),
            default=-math.inf,
        )

    def _deliver_score(
        self,
        sim: Simulator,
        n: int,
        k: int,
        amount: int,
        dist: float,
        rivals: list[Sequence[float]] | None = None,
    ) -> float:
        q: float = min(amount, sim.effective(n - sim.num_depots, k))
        if self._weight:
            q *= self._weight[n]
        if self._plain:
            score = q / (dist + self.eps)
        else:
            score = q / (dist + self.eps) ** self.distance_power
        if rivals:
            other = min(row[n] for row in rivals)
            score *= ((other + self.eps) / (dist + self.eps)) ** self.rivalry
        return score

    def _free(self, sim: Simulator, r: int) -> list[int] | None:
        """:func:`_free_cargo` for a decision whose load scores need it (``supply`` on)."""
        return _free_cargo(sim, r) if self.supply else None

    def _rivals(self, sim: Simulator, r: int, k: int) -> list[Sequence[float]] | None:
        """The distance rows of the other robots carrying type ``k`` (``rivalry`` on)."""
        if not self.rivalry:
            return None
        return [
            sim.distance_row(sim.node_of(o))
            for o in range(sim.num_robots)
            if o != r and sim.cargo(o)[0] == k and sim.cargo(o)[1] > 0
        ]

    def __call__(self, sim: Simulator, r: int, mask: Mask) -> Action:
        if mask.unload:
            return _UNLOAD
        p = sim.node_of(r)
        if mask.load:
            if mask.load & (mask.load - 1) == 0:  # a single type: nothing to choose
                return Action(LOAD, mask.load.bit_length() - 1)
            free = self._free(sim, r)
            best = max(bits(mask.load), key=lambda k: self.load_score(sim, r, p, k, free=free))
            return Action(LOAD, best)
        k, amount = sim.cargo(r)
        D = sim.num_depots
        if amount and mask.move >> D:
            self._prepare(sim)
            row = sim.distance_row(p)
            rivals = self._rivals(sim, r, k)
            best, best_score = -1, -1.0
            for n in bits(mask.move >> D << D):
                score = self._deliver_score(sim, n, k, amount, row[n], rivals)
                if score > best_score:
                    best, best_score = n, score
            return Action(MOVE, best)
        if self.depot_lookahead and not amount and not mask.move >> D:
            row = sim.distance_row(p)
            free = self._free(sim, r)
            best, best_score = -1, -math.inf
            for d in bits(mask.move):
                score = self.depot_score(sim, r, d, row[d], free=free)
                if score > best_score:
                    best, best_score = d, score
            if best >= 0:
                return Action(MOVE, best)
        return Action(MOVE, sim.nearest(p, mask.move))

    def ranked(self, sim: Simulator, r: int, mask: Mask) -> list[Action]:
        """Every allowed action, best first by this policy's own scores; the first is the one
        :meth:`__call__` takes (the candidates of a rollout over ``greedy+``)."""
        return [a for a, _ in self.scored(sim, r, mask)]

    def scored(self, sim: Simulator, r: int, mask: Mask) -> list[tuple[Action, float]]:
        """:meth:`ranked` with each action's score, higher is better: the load score, the
        delivery score of a loaded move, minus the distance of any other move; an UNLOAD
        (always first when allowed) scores +inf and the moves after it -inf."""
        if mask.unload:
            return [(_UNLOAD, math.inf), *((a, -math.inf) for a in mask.actions()[1:])]
        p = sim.node_of(r)
        if mask.load:
            free = self._free(sim, r)
            scores = [(-self.load_score(sim, r, p, k, free=free), k) for k in bits(mask.load)]
            return [(Action(LOAD, k), -sc) for sc, k in sorted(scores)]
        k, amount = sim.cargo(r)
        D = sim.num_depots
        row = sim.distance_row(p)
        if amount and mask.move >> D:
            self._prepare(sim)
            rivals = self._rivals(sim, r, k)
            moves = [
                (-self._deliver_score(sim, n, k, amount, row[n], rivals), n)
                for n in bits(mask.move >> D << D)
            ]
        elif self.depot_lookahead and not amount and not mask.move >> D:
            free = self._free(sim, r)
            moves = [(-self.depot_score(sim, r, n, row[n], free=free), n) for n in bits(mask.move)]
            if moves and min(moves)[0] == math.inf:  # no depot scores: the nearest, as __call__
                moves = [(row[n], n) for n in bits(mask.move)]
        else:
            moves = [(row[n], n) for n in bits(mask.move)]
        return [(Action(MOVE, n), -sc) for sc, n in sorted(moves)]


def _free_cargo(sim: Simulator, r: int) -> list[int]:
    """Per cargo type, what the robots other than ``r`` carry and have not reserved for a task
    (one pass over the fleet, once per decision)."""
    free = [0] * sim.num_types
    for o in range(sim.num_robots):
        kind, amount = sim.cargo(o)
        if o != r and kind >= 0:
            free[kind] += amount - sim.reserved(o)
    return free


#: ``greedy+c``'s constants: greedy+ with both coordination terms on, at the strengths chosen on
#: training-range instances (never tier seeds); the study is in ``docs/experiments.md``.
COORDINATED: Mapping[str, float] = MappingProxyType({"supply": 1.0, "rivalry": 1.0})

#: A shared instance with the default constants.
greedy_plus = GreedyPlus()
