"""Running episodes: one (:func:`run_episode`) or many with a summary (:func:`evaluate`).

What ``robosched run`` reports, and the schema of its ``--json``, is a :class:`Report`: the
source, one :class:`Summary` per method (its aggregate metrics and its :class:`Episode` list) and
whether a stop cut the run short. Its shape is the same for one method as for several::

    {"source": "tier 1 ...", "methods": [{"method": "greedy", "instances": 30, ...,
      "unmet": {}, "per_instance": [{"seed": 437485271, "success": true, ...}, ...]}],
     "interrupted": false}
"""

from __future__ import annotations

import json
import math
import time
from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any

import numpy as np

from robosched.instance import Instance
from robosched.sim import EpisodeResult, Params, Simulator

if TYPE_CHECKING:
    from robosched.methods.spec import Method, Policy

__all__ = [
    "Episode",
    "Report",
    "Summary",
    "evaluate",
    "mean_std",
    "run_episode",
    "summarize",
    "unmet_labels",
]


def run_episode(
    instance: Instance,
    policy: Policy,
    *,
    params: Params | None = None,
    seed: int | None = None,
    record: bool = False,
) -> EpisodeResult:
    """Run ``policy`` on ``instance`` to the end; ``solve_time`` is the episode's wall time."""
    start = time.perf_counter()
    sim = Simulator(instance, params=params, seed=seed, record=record)
    robot = sim.reset()
    while robot is not None:
        robot = sim.step(policy(sim, robot, sim.mask))
    return replace(sim.result(), solve_time=time.perf_counter() - start)


@dataclass(frozen=True, slots=True)
class Episode:
    """One instance's episode as a :class:`Summary` lists it: the instance's seed, the result,
    and the labels of the clauses it left unmet (see :func:`unmet_labels`)."""

    seed: int | None
    result: EpisodeResult
    unmet: tuple[str, ...] = ()

    def to_dict(self) -> dict[str, Any]:
        return {"seed": self.seed, **self.result.to_dict(), "unmet": list(self.unmet)}


@dataclass(frozen=True, slots=True)
class Summary:
    """Aggregate metrics over episodes (reference problem, section 6).

    ``makespan_mean``/``makespan_std`` are over successful episodes (nan if none);
    ``makespan_all_mean`` counts a failure as ``t_max``, as the paper's RL rows do.
    ``unmet`` holds ``(label, episodes)`` for every clause some episode left unsatisfied, the
    most frequent first (labels as :func:`unmet_labels` gives them). ``episodes`` are the
    episodes summarized, in order (``per_instance`` in :meth:`to_dict`).
    """

    method: str
    instances: int
    success_rate: float
    task_completion_rate: float
    makespan_mean: float
    makespan_std: float
    makespan_all_mean: float
    travel_distance_mean: float
    travel_distance_std: float
    solve_time_mean: float
    solve_time_std: float
    ltl_satisfaction_rate: float
    violations: int
    decisions_mean: float
    unmet: tuple[tuple[str, int], ...] = ()
    episodes: tuple[Episode, ...] = field(default=(), repr=False)

    def to_dict(self) -> dict[str, Any]:
        """The metrics (nan as None), ``unmet`` as a mapping, and ``per_instance``: each
        episode's :meth:`Episode.to_dict`."""
        out: dict[str, Any] = {}
        for name in self.__dataclass_fields__:
            if name == "episodes":
                continue
            v = getattr(self, name)
            out[name] = None if isinstance(v, float) and math.isnan(v) else v
        out["unmet"] = dict(self.unmet)
        out["per_instance"] = [e.to_dict() for e in self.episodes]
        return out


@dataclass(frozen=True, slots=True)
class Report:
    """What ``robosched run`` reports: the instances' ``source`` (a label), one summary per
    method run, and whether a stop (Ctrl-C, SIGTERM) ``interrupted`` the run, in which case the
    summaries hold only the finished episodes. :meth:`to_json` is the ``--json`` file."""

    source: str
    summaries: tuple[Summary, ...]
    interrupted: bool = False

    def to_dict(self) -> dict[str, Any]:
        return {
            "source": self.source,
            "methods": [s.to_dict() for s in self.summaries],
            "interrupted": self.interrupted,
        }

    def to_json(self, *, indent: int | None = 1) -> str:
        return json.dumps(self.to_dict(), indent=indent)


def mean_std(xs: Sequence[float]) -> tuple[float, float]:
    """Mean and (population) standard deviation; nan, nan for no values."""
    if not xs:
        return math.nan, math.nan
    a = np.asarray(xs, dtype=float)
    return float(a.mean()), float(a.std())


def unmet_labels(result: EpisodeResult, labels: Sequence[str] = ()) -> tuple[str, ...]:
    """The labels of the clauses ``result`` left unsatisfied: ``labels[i]`` names clause ``i``
    of its instance (a spec file's ``name:``), and a clause past the end of ``labels`` is named
    by its position, ``clauses[i]``."""
    return tuple(labels[i] if i < len(labels) else f"clauses[{i}]" for i in result.unmet_clauses)


def summarize(
    method: str,
    results: Sequence[EpisodeResult],
    *,
    clause_labels: Sequence[Sequence[str]] | None = None,
    seeds: Sequence[int | None] | None = None,
) -> Summary:
    """Aggregate episode results. Travel distance, like makespan, is over successful episodes.

    ``clause_labels[j]``, if given, names the clauses of episode ``j``'s instance (see
    :func:`unmet_labels`); ``Summary.unmet`` counts the episodes that leave each label unmet.
    ``seeds[j]``, if given, is the seed of episode ``j``'s instance (its :class:`Episode`).
    """
    ok = [r for r in results if r.success]
    ms, ms_sd = mean_std([r.makespan for r in ok])
    td, td_sd = mean_std([r.travel_distance for r in ok])
    st, st_sd = mean_std([r.solve_time for r in results])
    clauses = sum(r.ltl_clauses for r in results)
    n = len(results)
    unmet: Counter[str] = Counter()
    episodes = []
    for j, r in enumerate(results):
        labels = unmet_labels(r, clause_labels[j] if clause_labels else ())
        unmet.update(set(labels))
        episodes.append(Episode(seeds[j] if seeds else None, r, labels))
    return Summary(
        method=method,
        instances=n,
        success_rate=len(ok) / n if n else math.nan,
        task_completion_rate=float(np.mean([r.task_completion_rate for r in results]))
        if n
        else math.nan,
        makespan_mean=ms,
        makespan_std=ms_sd,
        makespan_all_mean=mean_std([r.makespan for r in results])[0],
        travel_distance_mean=td,
        travel_distance_std=td_sd,
        solve_time_mean=st,
        solve_time_std=st_sd,
        ltl_satisfaction_rate=sum(r.ltl_satisfied for r in results) / clauses if clauses else 1.0,
        violations=sum(r.violations for r in results),
        decisions_mean=float(np.mean([r.decisions for r in results])) if n else math.nan,
        unmet=tuple(sorted(unmet.items(), key=lambda item: (-item[1], item[0]))),
        episodes=tuple(episodes),
    )


def evaluate(
    method: Method,
    instances: Sequence[Instance],
    *,
    params: Params | None = None,
    seed: int | None = None,
    budget: float | None = None,
    progress: Callable[[int, int, EpisodeResult], None] | None = None,
) -> tuple[Summary, list[EpisodeResult]]:
    """Run ``method`` on every instance; ``progress(i, n, result)`` after each (no I/O here)."""
    params = params if params is not None else Params()
    results = []
    for i, inst in enumerate(instances):
        start = time.perf_counter()
        res = method.solve(inst, params=params, seed=seed, budget=budget)
        if not method.online or res.solve_time == 0.0:
            res = replace(res, solve_time=time.perf_counter() - start)
        results.append(res)
        if progress is not None:
            progress(i + 1, len(instances), res)
    return summarize(method.name, results, seeds=[i.seed for i in instances]), results
