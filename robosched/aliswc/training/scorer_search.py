"""Phase 5, the scorer search: the constants of the greedy+ whose ranking the network reads.

The cross-entropy method of :mod:`robosched.aliswc.search` runs over greedy+'s constants, its
coordination terms included, scored by the makespan of whole episodes: each generation plays
its candidates on fresh training-range instances (``search_instances``), one generation at a
time (resumable: the search's mean, spread and visited means are in the run's state). Then
``search_valid`` validation instances pick among greedy+'s defaults and every mean the search
visited; the checkpoint keeps the constants picked (``ModelConfig.scorer``). The network follows
its hints, so this is where the shipped policy gets below greedy+ (``docs/aliswc.md``).
"""

from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING

import numpy as np

from robosched.aliswc.expert import training_seeds
from robosched.aliswc.model import ActorCritic
from robosched.aliswc.search import SEARCHED, constants_of, propose, update
from robosched.aliswc.training.evaluate import evaluate
from robosched.aliswc.training.run import Run, RunStateError, progress

if TYPE_CHECKING:
    from robosched.aliswc.training.workers import Executor

__all__ = ["scorer_makespans", "search_scorer"]

#: The first generator seeds of the search's instances and of its validation instances.
SEARCH_SEEDS = 3_000_000
SEARCH_VALID_SEEDS = 8_000_000


def scorer_makespans(
    ex: Executor, candidates: np.ndarray, seeds: list[int], tier: str | None
) -> np.ndarray:
    """Makespans (candidates x seeds) of greedy+ with each candidate's constants; a candidate
    repeated (generation 0's mean is greedy+ itself, and so is the track's first mean) is
    played once, since its episodes are the same."""
    unique, row = np.unique(candidates, axis=0, return_inverse=True)
    tasks = [
        {"kind": "scorer", "index": i, "constants": constants_of(c), "seeds": seeds, "tier": tier}
        for i, c in enumerate(unique)
    ]
    out = np.empty((len(unique), len(seeds)))
    for res in ex.map(tasks):
        out[res["index"]] = res["makespans"]
    return out[row.reshape(-1)]


def search_scorer(model: ActorCritic, run: Run, ex: Executor) -> ActorCritic:
    """The generations the run has left, then validation's pick: the network with the
    constants picked (greedy+'s defaults if nothing beats them)."""
    cfg, st = run.cfg, run.state
    n = len(SEARCHED)
    srch = st.setdefault(
        "search", {"generation": 0, "mean": [0.0] * n, "std": [cfg.search_std] * n, "track": []}
    )
    if len(srch["mean"]) != n:
        raise RunStateError(
            f"{run.dir}/state.json holds a scorer search over {len(srch['mean'])} constants, "
            f"this version searches {n} ({', '.join(SEARCHED)}): start the search in a new "
            "--run-dir (--init the checkpoint to search from)"
        )
    mean, std = np.array(srch["mean"]), np.array(srch["std"])
    bar = progress(cfg.search_generations, "scorer search", unit="gen", initial=srch["generation"])
    while srch["generation"] < cfg.search_generations:
        g = srch["generation"]
        rng = np.random.default_rng([cfg.seed, SEARCH_SEEDS, g])
        seeds = training_seeds(SEARCH_SEEDS + g * cfg.search_instances, cfg.search_instances)
        cands = propose(mean, std, pairs=cfg.search_pairs, rng=rng)
        spans = scorer_makespans(ex, cands, seeds, cfg.tier)
        ratios = (spans / spans[0]).mean(axis=1)  # row 0 is greedy+ itself
        mean, std = update(mean, std, cands, ratios, elite=cfg.search_elite)
        srch["track"].append([float(v) for v in cands[1]])  # the mean this generation scored
        srch.update(generation=g + 1, mean=mean.tolist(), std=std.tolist())
        stats = {"mean_ratio": float(ratios[1]), "best_ratio": float(ratios.min())}
        run.record(phase="search", generation=g + 1, **stats)
        run.save_state()
        bar.update()
        bar.set_postfix(mean=f"{ratios[1]:.4f}", best=f"{ratios.min():.4f}")
    bar.close()
    # validation picks among greedy+'s defaults and every mean the search visited
    picks = np.array([np.zeros(n), *srch["track"], mean])
    seeds = training_seeds(SEARCH_VALID_SEEDS, cfg.search_valid)
    spans = scorer_makespans(ex, picks, seeds, cfg.tier)
    ratios = (spans / spans[0]).mean(axis=1)
    best = int(np.argmin(ratios))
    constants = constants_of(picks[best]) if best else {}
    srch.update(valid_ratios=ratios.tolist(), picked=best, constants=constants)
    mcfg = dataclasses.replace(model.cfg, scorer=tuple(constants.items()))
    tuned = ActorCritic(mcfg)
    tuned.load_state_dict(model.state_dict())
    stats = {"scorer_valid_ratio": float(ratios[best]), **evaluate(tuned.eval(), run, ex)}
    run.record(phase="search", picked=best, **stats)
    run.say("scorer search", stats)
    return tuned.eval()
