"""GA: the paper's genetic-algorithm baseline (after Kabadurmus and Erdogan 2023).

A :class:`Chromosome` is one ordered task list per robot plus, per robot, a priority order of the
cargo types. A task appears in a robot's list once per trip that robot is meant to make to it;
each entry becomes a :class:`~robosched.methods.plan.Stop` ``(task, cargo=-1)``, so the robot
brings whichever type the task still needs first in its priority order. Every chromosome is
*covering*: for each task and each type it needs, entries of the task in the lists of robots that
can carry that type and may visit the task (safety clauses, a depot with stock they may visit)
add up, by a greedy one-type-per-entry matching, to at least the demand. :func:`_repair` restores
this after crossover by inserting missing entries into random capable robots at random places; a
random individual is the repair of empty lists (so the initial population is random, as in the
paper). Surplus entries cost nothing: the plan's replay skips stops whose need is met.

Fitness is the makespan of the chromosome's plan replayed in the shielded simulator
(:func:`~robosched.methods.plan.replay_plan`, Greedy when a route runs out) plus ``penalty`` per
unfinished task and per violated clause; every evaluation uses the same instance (start depots
included) and the same decision-order seed, and equal chromosomes are evaluated once. Evolution:
tournament selection (3), one-point route crossover (rate 0.8: the robots before a cut point come
from one parent, the rest from the other, with their priorities), mutation (rate 0.2: block
insertion, block swap or 2-opt on the routes; with the same rate, a swap of two types in one
robot's priorities), 10% elitism, population 50/100/150/200 for tiers 1-4.

The budget is checked before every fitness evaluation: evaluation stops while twice the slowest
replay so far (one more evaluation and the final replay) still fits.

>>> from robosched.generate import generate_instance
>>> inst = generate_instance(437485271, "1")
>>> out = evolve(inst, seed=3, config=GAConfig(population=10, max_generations=2))
>>> out.generations, len(out.history), out.history[-1] <= out.history[0]
(2, 3, True)
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass, replace

from robosched.instance import Instance, resolve_seed
from robosched.methods.budget import Deadline, resolve_budget
from robosched.methods.plan import Plan, Stop, replay_plan
from robosched.methods.spec import Method
from robosched.sim import EpisodeResult, Params

__all__ = ["GA", "Chromosome", "GAConfig", "GAResult", "evolve", "paper_population", "solve"]

#: Population size of the paper per tier.
PAPER_POPULATION: dict[str, int] = {"1": 50, "2": 100, "3": 150, "4": 200, "stress": 200}


def paper_population(instance: Instance) -> int:
    """50/100/150/200 for tiers 1-4; untiered instances go by task count (as the budgets do)."""
    if instance.tier in PAPER_POPULATION:
        return PAPER_POPULATION[instance.tier]
    t = instance.num_tasks
    return 50 if t <= 15 else 100 if t <= 40 else 150 if t <= 65 else 200


def _check_rate(name: str, v: object) -> None:
    if isinstance(v, bool) or not isinstance(v, int | float) or not 0.0 <= v <= 1.0:
        raise ValueError(f"GAConfig.{name} must be a number in [0, 1], got {v!r}")


@dataclass(frozen=True, slots=True)
class GAConfig:
    """Options of the GA (defaults: the paper's).

    Attributes:
        population: individuals per generation (None: 50/100/150/200 by tier).
        tournament: individuals drawn per tournament.
        crossover_rate: chance that two selected parents are crossed (else copied).
        mutation_rate: chance that a child's routes are mutated (and, independently, its
            priorities).
        elite_fraction: share of the population copied unchanged into the next generation
            (at least one individual).
        penalty: time units added per unfinished task and per violated clause.
        max_generations: stop after this many generations (None: only the budget stops it).
    """

    population: int | None = None
    tournament: int = 3
    crossover_rate: float = 0.8
    mutation_rate: float = 0.2
    elite_fraction: float = 0.1
    penalty: float = 100.0
    max_generations: int | None = None

    def __post_init__(self) -> None:
        p = self.population
        if p is not None and (isinstance(p, bool) or not isinstance(p, int) or p < 2):
            raise ValueError(f"GAConfig.population must be None or an int >= 2, got {p!r}")
        t = self.tournament
        if isinstance(t, bool) or not isinstance(t, int) or t < 1:
            raise ValueError(f"GAConfig.tournament must be a positive int, got {t!r}")
        for name in ("crossover_rate", "mutation_rate", "elite_fraction"):
            _check_rate(name, getattr(self, name))
        pen = self.penalty
        if isinstance(pen, bool) or not isinstance(pen, int | float) or not pen >= 0:
            raise ValueError(f"GAConfig.penalty must be a number >= 0, got {pen!r}")
        g = self.max_generations
        if g is not None and (isinstance(g, bool) or not isinstance(g, int) or g < 0):
            raise ValueError(f"GAConfig.max_generations must be None or an int >= 0, got {g!r}")


@dataclass(frozen=True, slots=True)
class Chromosome:
    """Per robot an ordered task list (a task once per planned trip) and a type priority."""

    routes: tuple[tuple[int, ...], ...]
    priorities: tuple[tuple[int, ...], ...]

    def plan(self) -> Plan:
        return Plan(tuple(tuple(Stop(t) for t in route) for route in self.routes), self.priorities)


@dataclass(frozen=True, slots=True)
class GAResult:
    """The best chromosome and its fitness; ``history[g]`` is the best fitness after
    generation ``g`` (0: the initial population), never worse than the one before."""

    best: Chromosome
    fitness: float
    history: tuple[float, ...]
    generations: int
    evaluations: int


class _Space:
    """Which robot may serve what, and the covering repair."""

    def __init__(self, instance: Instance) -> None:
        D, T, K, R = (
            instance.num_depots,
            instance.num_tasks,
            instance.num_types,
            instance.num_agents,
        )
        self.R, self.K, self.T = R, K, T
        self.caps = instance.robot_capacities
        banned: list[set[int]] = [set() for _ in range(R)]
        for r, node in instance.forbidden_visits:
            banned[r].add(node)
        stock = instance.depot_stock

        def can(r: int, t: int, k: int) -> bool:
            return (
                self.caps[r][k] > 0
                and D + t not in banned[r]
                and any(d not in banned[r] and stock[d][k] > 0 for d in range(D))
            )

        #: needs[t]: (type, demand, capable robots), scarcest type first
        self.needs: list[list[tuple[int, int, list[int]]]] = []
        for t in range(T):
            row = []
            for k, need in enumerate(instance.task_demands[t]):
                if need > 0:
                    who = [r for r in range(R) if can(r, t, k)]
                    if not who:
                        raise ValueError(f"GA: no robot may bring cargo type {k} to task {t}")
                    row.append((k, need, who))
            row.sort(key=lambda x: (len(x[2]), x[0]))
            self.needs.append(row)
        self.serves = [
            {t for t in range(T) if any(r in who for _, _, who in self.needs[t])} for r in range(R)
        ]

    def repair(self, routes: list[list[int]], rng: random.Random) -> None:
        """Insert entries until every demand is covered (see the module docstring)."""
        holders: list[list[int]] = [[] for _ in range(self.T)]
        for r, route in enumerate(routes):
            for t in route:
                holders[t].append(r)
        for t in range(self.T):
            free = holders[t]
            for k, need, who in self.needs[t]:
                rest = []
                for r in free:
                    if need > 0 and self.caps[r][k] > 0 and r in who:
                        need -= self.caps[r][k]
                    else:
                        rest.append(r)
                free = rest
                while need > 0:
                    r = rng.choice(who)
                    routes[r].insert(rng.randint(0, len(routes[r])), t)
                    need -= self.caps[r][k]

    def sample(self, rng: random.Random) -> Chromosome:
        routes: list[list[int]] = [[] for _ in range(self.R)]
        self.repair(routes, rng)
        for route in routes:
            rng.shuffle(route)
        prios = tuple(tuple(rng.sample(range(self.K), self.K)) for _ in range(self.R))
        return Chromosome(tuple(tuple(r) for r in routes), prios)

    # -- mutations ----------------------------------------------------------------------------

    def _block_insert(self, routes: list[list[int]], rng: random.Random) -> None:
        ok = [r for r in range(self.R) if routes[r]]
        if not ok:
            return
        a = rng.choice(ok)
        n = len(routes[a])
        size = rng.randint(1, min(3, n))
        i = rng.randrange(n - size + 1)
        block = routes[a][i : i + size]
        b = rng.choice([r for r in range(self.R) if all(t in self.serves[r] for t in block)])
        del routes[a][i : i + size]
        j = rng.randint(0, len(routes[b]))
        routes[b][j:j] = block

    def _block_swap(self, routes: list[list[int]], rng: random.Random) -> None:
        ok = [r for r in range(self.R) if routes[r]]
        if not ok:
            return
        a, b = rng.choice(ok), rng.choice(ok)
        la = rng.randint(1, min(3, len(routes[a])))
        lb = rng.randint(1, min(3, len(routes[b])))
        if a == b:
            n = len(routes[a])
            if n < la + lb:
                return
            i = rng.randint(0, n - la - lb)
            j = rng.randint(i + la, n - lb)
            r = routes[a]
            routes[a] = r[:i] + r[j : j + lb] + r[i + la : j] + r[i : i + la] + r[j + lb :]
            return
        i = rng.randrange(len(routes[a]) - la + 1)
        j = rng.randrange(len(routes[b]) - lb + 1)
        sa, sb = routes[a][i : i + la], routes[b][j : j + lb]
        if all(t in self.serves[b] for t in sa) and all(t in self.serves[a] for t in sb):
            routes[a][i : i + la] = sb
            routes[b][j : j + lb] = sa

    def _two_opt(self, routes: list[list[int]], rng: random.Random) -> None:
        ok = [r for r in range(self.R) if len(routes[r]) >= 2]
        if ok:
            a = rng.choice(ok)
            i, j = sorted(rng.sample(range(len(routes[a])), 2))
            routes[a][i : j + 1] = routes[a][i : j + 1][::-1]

    def child(
        self, routes: list[list[int]], prios: list[list[int]], rng: random.Random, rate: float
    ) -> Chromosome:
        """Mutate (each with chance ``rate``), repair, freeze."""
        if rng.random() < rate:
            rng.choice((self._block_insert, self._block_swap, self._two_opt))(routes, rng)
        if rng.random() < rate and self.K > 1:
            p = prios[rng.randrange(self.R)]
            i, j = rng.sample(range(self.K), 2)
            p[i], p[j] = p[j], p[i]
        self.repair(routes, rng)
        return Chromosome(tuple(tuple(r) for r in routes), tuple(tuple(p) for p in prios))


class _OutOfTime(Exception):
    pass


def evolve(
    instance: Instance,
    *,
    params: Params | None = None,
    seed: int | None = None,
    budget: float | Deadline | None = None,
    config: GAConfig | None = None,
) -> GAResult:
    """Evolve until ``budget`` (seconds, or a running
    :class:`~robosched.methods.budget.Deadline`; None: the paper's budget) leaves room only for
    one more replay, or ``config.max_generations`` generations are done."""
    params = params if params is not None else Params()
    cfg = config if config is not None else GAConfig()
    if not isinstance(cfg, GAConfig):
        raise TypeError(f"config must be a GAConfig, got {type(cfg).__name__}")
    clock = budget if isinstance(budget, Deadline) else Deadline(resolve_budget(budget, instance))
    rng = random.Random(resolve_seed(seed, instance))
    space = _Space(instance)
    size = cfg.population if cfg.population is not None else paper_population(instance)
    n_elite = max(1, math.ceil(cfg.elite_fraction * size))
    T = instance.num_tasks
    cache: dict[Chromosome, float] = {}
    slowest = 0.0
    evaluations = 0

    def fitness(ch: Chromosome) -> float:
        nonlocal slowest, evaluations
        if ch in cache:
            return cache[ch]
        if evaluations and clock.left() < 2.0 * slowest + 0.005:
            raise _OutOfTime
        start = clock.now()
        res = replay_plan(instance, ch.plan(), params=params, seed=seed)
        slowest = max(slowest, clock.now() - start)
        evaluations += 1
        f = res.makespan + cfg.penalty * (T - res.tasks_done + res.violations)
        cache[ch] = f
        return f

    pop: list[tuple[float, Chromosome]] = []

    def pick() -> Chromosome:
        drawn = [rng.randrange(len(pop)) for _ in range(cfg.tournament)]
        return pop[min(drawn)][1]  # pop is sorted: the lowest index is the fittest

    history: list[float] = []
    generations = 0
    try:
        for _ in range(size):
            ch = space.sample(rng)
            pop.append((fitness(ch), ch))
        history.append(min(f for f, _ in pop))
        while cfg.max_generations is None or generations < cfg.max_generations:
            pop.sort(key=lambda x: x[0])
            nxt = pop[:n_elite]
            try:
                while len(nxt) < size:
                    a, b = pick(), pick()
                    ra, rb = [list(r) for r in a.routes], [list(r) for r in b.routes]
                    pa, pb = [list(p) for p in a.priorities], [list(p) for p in b.priorities]
                    if space.R > 1 and rng.random() < cfg.crossover_rate:
                        cut = rng.randrange(1, space.R)
                        ra, rb = ra[:cut] + rb[cut:], rb[:cut] + ra[cut:]
                        pa, pb = pa[:cut] + pb[cut:], pb[:cut] + pa[cut:]
                    for routes, prios in ((ra, pa), (rb, pb)):
                        if len(nxt) < size:
                            ch = space.child(routes, prios, rng, cfg.mutation_rate)
                            nxt.append((fitness(ch), ch))
            finally:  # a generation cut short by the budget still counts what it evaluated
                pop = nxt
                generations += 1
                history.append(min(f for f, _ in pop))
    except _OutOfTime:
        if not pop:  # not even one evaluation fits: take a random individual unscored
            ch = space.sample(rng)
            return GAResult(ch, math.inf, (math.inf,), 0, evaluations)
        if not history:
            history.append(min(f for f, _ in pop))
    best_f, best = min(pop, key=lambda x: x[0])
    return GAResult(best, best_f, tuple(history), generations, evaluations)


def solve(
    instance: Instance,
    *,
    params: Params | None = None,
    seed: int | None = None,
    budget: float | None = None,
    record: bool = False,
    config: GAConfig | None = None,
) -> EpisodeResult:
    """Evolve within ``budget`` seconds (None: the paper's 30/60/120/240 s by tier), then replay
    the best chromosome's plan; ``solve_time`` is the whole wall time."""
    clock = Deadline(resolve_budget(budget, instance))
    params = params if params is not None else Params()
    found = evolve(instance, params=params, seed=seed, budget=clock, config=config)
    res = replay_plan(instance, found.best.plan(), params=params, seed=seed, record=record)
    return replace(res, solve_time=clock.elapsed())


GA = Method(
    name="ga",
    solve=solve,
    description="genetic algorithm over per-robot task lists with cargo priorities, fitness "
    "= makespan in the shielded simulator (after Kabadurmus and Erdogan 2023)",
    online=False,
)
