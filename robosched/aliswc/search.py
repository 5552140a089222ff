"""Policy search for the hint scorer: the cross-entropy method over greedy+'s constants.

Imitating the rollout expert teaches the network to copy greedy+ (``docs/aliswc.md``): the
expert's gain lies in deviations that nothing in the state predicts. What *can* be learned from
the makespan alone is a better heuristic to read hints from. The scorer behind the hints is
:class:`~robosched.methods.greedyplus.GreedyPlus`, whose shape constants (the exponents of its
load and delivery scores, its lead and distance offsets, how far an empty robot looks past
the depot it picks, and the strengths of its two coordination terms, ``supply`` and
``rivalry``) this module searches, with the makespan of whole episodes as the only
signal:

- a search vector ``x`` maps to constants by :func:`constants_of` (``x = 0`` is greedy+'s
  defaults; the offsets move on a log scale, the exponents additively);
- every generation, :func:`propose` draws antithetic pairs around the mean, plus the mean and
  ``x = 0`` themselves; each candidate plays the same fresh training-range instances; its score
  is the mean of ``makespan / greedy+'s makespan`` over them (common random numbers: candidates
  are compared on the same instances);
- :func:`update` moves the mean and spread to the elite's (with smoothing and a floor);
- the caller picks, on separate validation instances, the best of the means the search
  visited and of greedy+'s defaults, so a search that finds nothing ships greedy+.

Pure functions of numpy arrays; :func:`scorer_task` is the worker task (what
the training run sends to its worker processes; the phase itself is
:mod:`robosched.aliswc.training.scorer_search`).

>>> constants_of(np.zeros(len(SEARCHED))) == {k: GreedyPlus.DEFAULTS[k] for k in SEARCHED}
True
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from robosched.methods.greedyplus import GreedyPlus

__all__ = [
    "SEARCHED",
    "constants_of",
    "propose",
    "scorer_task",
    "update",
    "vector_of",
]

#: The constants searched, in the order of the search vector. ``urgency`` is not among them: the
#: policy trains without clauses, where it has no effect.
SEARCHED = (
    "lead",
    "eps",
    "need_power",
    "useful_power",
    "time_power",
    "fill_power",
    "distance_power",
    "depot_lookahead",
    "supply",
    "rivalry",
)
_LOG_SCALED = ("lead", "eps")
_SHIFTED = ("need_power", "useful_power", "time_power", "distance_power")
_CLIPPED = ("depot_lookahead", "supply", "rivalry")  # 0 is off; the vector's x <= 0 too


def constants_of(x: Sequence[float] | np.ndarray) -> dict[str, float]:
    """The greedy+ constants of search vector ``x`` (``x = 0``: the defaults)."""
    if len(x) != len(SEARCHED):
        raise ValueError(f"constants_of: x has {len(x)} entries, expected {len(SEARCHED)}")
    out: dict[str, float] = {}
    for name, v in zip(SEARCHED, (float(v) for v in x), strict=True):
        if not math.isfinite(v):
            raise ValueError(f"constants_of: {name}'s entry is {v!r}")
        d = GreedyPlus.DEFAULTS[name]
        if name in _LOG_SCALED:
            out[name] = d * math.exp(v)
        elif name in _SHIFTED:
            out[name] = max(0.0, d + v)
        elif name in _CLIPPED:
            out[name] = max(0.0, v)  # below 0: off (the nearest depot, no coordination)
        else:
            out[name] = d + v
    return out


def vector_of(constants: Mapping[str, float]) -> np.ndarray:
    """The search vector of ``constants`` (missing ones at their defaults); inverts
    :func:`constants_of` wherever that is one-to-one."""
    unknown = set(constants) - set(SEARCHED)
    if unknown:
        raise ValueError(f"vector_of: not searched: {sorted(unknown)} (searched: {SEARCHED})")
    x = np.zeros(len(SEARCHED))
    for i, name in enumerate(SEARCHED):
        d = GreedyPlus.DEFAULTS[name]
        v = float(constants.get(name, d))
        if name in _LOG_SCALED:
            if not v > 0:
                raise ValueError(f"vector_of: {name} must be > 0, got {v!r}")
            x[i] = math.log(v / d)
        elif name in _CLIPPED:
            x[i] = v
        else:
            x[i] = v - d
    return x


def propose(
    mean: np.ndarray, std: np.ndarray, *, pairs: int, rng: np.random.Generator
) -> np.ndarray:
    """A generation's candidates: ``x = 0`` (greedy+, the reference), the mean, then ``pairs``
    antithetic pairs ``mean +- std * z``. Shape ``(2 + 2 * pairs, len(SEARCHED))``."""
    if pairs < 1:
        raise ValueError(f"propose: pairs must be >= 1, got {pairs}")
    mean, std = np.asarray(mean, float), np.asarray(std, float)
    if mean.shape != (len(SEARCHED),) or std.shape != mean.shape or not (std >= 0).all():
        raise ValueError("propose: mean and std must be vectors of len(SEARCHED), std >= 0")
    z = rng.standard_normal((pairs, len(SEARCHED))) * std
    return np.vstack([np.zeros_like(mean), mean, mean + z, mean - z])


def update(
    mean: np.ndarray,
    std: np.ndarray,
    candidates: np.ndarray,
    scores: Sequence[float],
    *,
    elite: int,
    smoothing: float = 0.5,
    min_std: float = 0.02,
) -> tuple[np.ndarray, np.ndarray]:
    """The cross-entropy step: mean and spread moved toward the ``elite`` best candidates'
    (lower scores are better), ``smoothing`` of the way kept at the old values, the spread
    never below ``min_std``."""
    score = np.asarray(scores, float)
    if len(score) != len(candidates) or not 1 <= elite <= len(score):
        raise ValueError(
            f"update: {len(score)} scores for {len(candidates)} candidates, elite {elite}"
        )
    if not 0 <= smoothing < 1:
        raise ValueError(f"update: smoothing must be in [0, 1), got {smoothing}")
    best = candidates[np.argsort(score, kind="stable")[:elite]]
    new_mean = smoothing * mean + (1 - smoothing) * best.mean(axis=0)
    new_std = smoothing * std + (1 - smoothing) * best.std(axis=0)
    return new_mean, np.maximum(new_std, min_std)


def scorer_task(task: dict[str, Any]) -> dict[str, Any]:
    """Worker task: greedy+ with ``task["constants"]`` on the instances of ``task["seeds"]``
    (``task["tier"]``'s ranges); returns their makespans in order (a failure counts as
    ``inf``, so a candidate that fails anywhere is never chosen)."""
    from robosched.generate import generate_instance
    from robosched.run import run_episode

    policy = GreedyPlus(**task["constants"])
    out = []
    for s in task["seeds"]:
        res = run_episode(generate_instance(int(s), task["tier"]), policy)
        out.append(float(res.makespan) if res.success else float("inf"))
    return {"index": task["index"], "makespans": out}
