"""``rollout``: one-step lookahead over a base heuristic, never worse than the base.

At every decision with a choice, the deciding robot tries the base's top ``k`` actions; for each
one the rest of the episode is simulated with the base policy from a snapshot of the simulator
(:meth:`~robosched.Simulator.snapshot`: no re-parsing, no new shields), and the action whose
completed episode ends first is taken. The rollout is *fortified*: it keeps the best complete
episode found so far as an action sequence and keeps following it unless a candidate beats it,
so its makespan is never worse than the base's from the start (the base's own episode is the
first best-known one). When the budget runs out, it follows the best-known sequence to the end.

``share`` < 1 searches only a random share of the decisions with a choice (drawn from
``share_seed``) and follows the best-known sequence at the others. The lookahead's gain is not
concentrated where greedy+ hesitates: searching a random 15% of decisions gains as much as
searching the 15% where greedy+'s two best scores are closest (``docs/experiments.md``), so the
share trades time for makespan smoothly (``rollout-lite`` searches 5%). ``search_from`` > 0
searches only the end game, the decisions made once that share of the instance's demand has been
delivered: its continuations are short, so it costs a small part of the full rollout's time
(``docs/experiments.md``).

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

import contextlib
import multiprocessing
import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from multiprocessing.connection import Connection

from robosched.instance import Instance
from robosched.methods.budget import Deadline, resolve_budget
from robosched.methods.greedyplus import GreedyPlus
from robosched.methods.spec import Method, Solver
from robosched.sim import EpisodeResult, Params, Simulator
from robosched.sim.masks import Action, Mask

__all__ = ["LITE_SHARE", "ROLLOUT", "ROLLOUT_LITE", "RolloutStats", "rollout_episode"]

#: The share of decisions ``rollout-lite`` searches (chosen on training-range instances, never
#: on tier seeds; the study is in ``docs/experiments.md``).
LITE_SHARE = 0.05

Policy = Callable[[Simulator, int, Mask], Action]
Ranker = Callable[[Simulator, int, Mask], list[Action]]


@dataclass(frozen=True, slots=True)
class RolloutStats:
    """What a rollout episode did: decisions, those with a choice, simulated continuations,
    decisions where the lookahead changed the action, whether the budget ran out, and the
    decisions with a choice that were searched (all of them unless ``share`` < 1)."""

    decisions: int
    choices: int
    simulations: int
    improvements: int
    base_score: float
    budget_exhausted: bool
    searched: int


def _score(sim: Simulator) -> float:
    t_max = sim.params.t_max
    if sim.tasks_done == sim.num_tasks:
        res = sim.result()
        return res.makespan if res.success else t_max * 2
    return t_max + t_max * (sim.num_tasks - sim.tasks_done)


def finish(sim: Simulator, base: Policy, robot: int | None) -> tuple[float, list[Action]]:
    """Run ``base`` to the end from the current state; its score and the actions it took."""
    actions: list[Action] = []
    while robot is not None:
        a = base(sim, robot, sim.mask)
        actions.append(a)
        robot = sim.step(a)
    return _score(sim), actions


class _Mirrors:
    """Helper processes that each keep a copy of the episode in step with the main one.

    A simulator snapshot only fits the simulator that made it (the shields intern events as they
    first see them), so a candidate cannot be shipped to another process as a snapshot. Each
    helper instead replays the actions the main episode took (sent in a batch when needed), and
    tries candidates from its own copy.
    """

    def __init__(
        self, n: int, instance: Instance, params: Params | None, seed: int | None, base: Policy
    ) -> None:
        ctx = multiprocessing.get_context("fork")
        self.conns: list[Connection] = []
        self.procs = []
        for _ in range(n):
            mine, theirs = ctx.Pipe()
            proc = ctx.Process(
                target=_serve, args=(theirs, instance, params, seed, base), daemon=True
            )
            proc.start()
            theirs.close()
            self.conns.append(mine)
            self.procs.append(proc)
        self.sent = [0] * n

    def send(self, taken: list[Action], chunks: list[list[Action]]) -> None:
        """Catch helper ``i`` up with ``taken`` and have it try ``chunks[i]``."""
        for i, chunk in enumerate(chunks):
            self.conns[i].send((taken[self.sent[i] :], chunk))
            self.sent[i] = len(taken)

    def receive(self, n: int) -> list[list[tuple[float, list[Action]]]]:
        """The outcomes of the first ``n`` helpers, in order."""
        return [self.conns[i].recv() for i in range(n)]

    def close(self) -> None:
        for conn in self.conns:
            with contextlib.suppress(OSError):
                conn.send(None)
        for proc in self.procs:
            proc.join(timeout=1.0)
            if proc.is_alive():
                proc.terminate()


def _serve(
    conn: Connection, instance: Instance, params: Params | None, seed: int | None, base: Policy
) -> None:
    sim = Simulator(instance, params=params, seed=seed)
    sim.reset()
    while (msg := conn.recv()) is not None:
        catch_up, candidates = msg
        for a in catch_up:
            sim.step(a)
        snap = sim.snapshot()
        out = []
        for a in candidates:
            out.append(finish(sim, base, sim.step(a)))
            sim.restore(snap)
        conn.send(out)


def _default_ranker(base: Policy) -> Ranker:
    ranked = getattr(base, "ranked", None)
    if callable(ranked):
        return ranked  # type: ignore[no-any-return]

    def rank(sim: Simulator, r: int, mask: Mask) -> list[Action]:
        first = base(sim, r, mask)
        return [first, *(a for a in mask.actions() if a != first)]

    return rank


class _Draw:
    """Whether to search the next decision with a choice: true with probability ``share``."""

    def __init__(self, share: float, seed: int) -> None:
        import random

        self.share = share
        self.rng = random.Random(seed)

    def __call__(self) -> bool:
        return self.rng.random() < self.share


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
    workers: int = 1,
    trace: list[Action] | None = None,
    share: float = 1.0,
    share_seed: int = 0,
    search_from: float = 0.0,
) -> EpisodeResult:
    """One episode of the fortified rollout over ``base`` (see the module docstring).

    Args:
        base: a deterministic policy (given the simulator state).
        k: candidates per decision (the base's top ``k``; 1 is the base itself).
        budget: wall seconds for the episode (default: the paper's budget of its tier).
        ranker: ``ranker(sim, robot, mask)`` -> allowed actions best first, the base's choice
            first; defaults to ``base.ranked`` or the base's choice then the mask's order.
        stats: if given, a :class:`RolloutStats` is appended to it.
        workers: processes that simulate the candidates of a decision in parallel (the base
            must be picklable); the episode is the same as with 1.
        trace: if given, every action the episode took is appended to it, in order (what the
            learned policy imitates: :mod:`robosched.aliswc`).
        share: the share of decisions with a choice that are searched, in (0, 1]; the others
            follow the best-known sequence.
        share_seed: seeds the draw of the searched decisions (the episode is a function of it).
        search_from: search only once this share of the instance's total demand has been
            delivered, in [0, 1) (0: from the first decision); the decisions before follow the
            best-known sequence. With ``share`` < 1, a random share of the decisions after it.
    """
    if isinstance(k, bool) or not isinstance(k, int) or k < 1:
        raise ValueError(f"rollout: k must be an int >= 1, got {k!r}")
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ValueError(f"rollout: workers must be an int >= 1, got {workers!r}")
    if isinstance(share, bool) or not isinstance(share, int | float) or not 0 < share <= 1:
        raise ValueError(f"rollout: share must be a number in (0, 1], got {share!r}")
    if (
        isinstance(search_from, bool)
        or not isinstance(search_from, int | float)
        or not 0 <= search_from < 1
    ):
        raise ValueError(f"rollout: search_from must be a number in [0, 1), got {search_from!r}")
    mirrors = None
    if workers > 1 and k > 2:  # the main process tries one candidate, each helper another
        mirrors = _Mirrors(min(workers, k - 1) - 1, instance, params, seed, base)
    try:
        draw = None if share >= 1 else _Draw(float(share), share_seed)
        return _rollout(
            instance,
            base,
            k,
            budget,
            params,
            seed,
            record,
            ranker,
            stats,
            mirrors,
            trace,
            draw,
            float(search_from),
        )
    finally:
        if mirrors is not None:
            mirrors.close()


def _rollout(
    instance: Instance,
    base: Policy,
    k: int,
    budget: float | None,
    params: Params | None,
    seed: int | None,
    record: bool,
    ranker: Ranker | None,
    stats: list[RolloutStats] | None,
    mirrors: _Mirrors | None,
    trace: list[Action] | None = None,
    draw: _Draw | None = None,
    search_from: float = 0.0,
) -> EpisodeResult:
    deadline = Deadline(resolve_budget(budget, instance))
    rank = ranker if ranker is not None else _default_ranker(base)
    start = time.perf_counter()
    sim = Simulator(instance, params=params, seed=seed, record=record)
    robot = sim.reset()
    # the end game starts once the remaining demand is at most this much
    end_game = sim.remaining_total() * (1.0 - search_from)
    snap = sim.snapshot()
    best_score, best_plan = finish(sim, base, robot)  # the base's own episode
    base_score = best_score
    sim.restore(snap)
    decisions = choices = simulations = improvements = searched = 0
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
            if (search_from and sim.remaining_total() > end_game) or (
                draw is not None and not draw()
            ):
                robot = sim.step(follow)
                pos += 1
                continue
            searched += 1
            snap = sim.snapshot()
            chosen = follow
            others = [a for a in candidates if a != follow]
            n = 1 + (len(mirrors.conns) if mirrors is not None else 0)
            remote = [others[i::n] for i in range(1, n) if others[i::n]]
            if mirrors is not None and remote:  # the helpers work while this process does
                mirrors.send(best_plan[:pos], remote)
            tried: list[tuple[Action, tuple[float, list[Action]]]] = []
            for a in others[::n]:
                if deadline.expired():
                    exhausted = True
                    break
                tried.append((a, finish(sim, base, sim.step(a))))
                sim.restore(snap)
            if mirrors is not None and remote:
                for chunk, outs in zip(remote, mirrors.receive(len(remote)), strict=True):
                    tried.extend(zip(chunk, outs, strict=True))
            simulations += len(tried)
            tried.sort(key=lambda pair: others.index(pair[0]))  # serial order: same ties
            for a, (score, tail) in tried:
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
    if trace is not None:
        trace.extend(best_plan[:pos])  # the best-known plan always starts with what was taken
    if stats is not None:
        stats.append(
            RolloutStats(
                decisions, choices, simulations, improvements, base_score, exhausted, searched
            )
        )
    return result


def _solver(share: float) -> Solver:
    """The registry's solve function of the rollout over greedy+ searching ``share`` of its
    decisions (drawn from the episode's seed)."""

    def solve(
        instance: Instance,
        *,
        params: Params,
        seed: int | None,
        budget: float | None,
        record: bool = False,
    ) -> EpisodeResult:
        return rollout_episode(
            instance,
            base=GreedyPlus(),
            k=3,
            budget=budget,
            params=params,
            seed=seed,
            record=record,
            share=share,
            share_seed=seed if seed is not None else 0,
        )

    return solve


ROLLOUT = Method(
    name="rollout",
    solve=_solver(1.0),
    description="one-step lookahead over greedy+ (top 3 actions, fortified), within --budget",
    online=True,
)

ROLLOUT_LITE = Method(
    name="rollout-lite",
    solve=_solver(LITE_SHARE),
    description=(
        f"rollout's lookahead at a random {LITE_SHARE:.0%} of decisions (seeded), "
        "the best-known plan elsewhere: a fraction of rollout's time"
    ),
    online=True,
)
