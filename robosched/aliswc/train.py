"""Training ALIS-WC on a CPU: imitation of the rollout expert, DAgger, PPO, then the scorer search.

:func:`train` runs five phases in order, each in its own module of
:mod:`robosched.aliswc.training`:

1. **Demonstrations** (:mod:`~robosched.aliswc.training.demos`): fortified ``rollout`` over
   ``greedy+`` on instances drawn over the paper's training ranges without clauses, in
   parallel workers.
2. **Behaviour cloning** (:mod:`~robosched.aliswc.training.imitation`): cross-entropy against
   the expert's scored candidates under the masked factorised heads, plus the value head
   regressed on the (normalised) return-to-go of the expert's episodes.
3. **DAgger** (:mod:`~robosched.aliswc.training.dagger`): the current policy plays fresh
   instances; the expert (one-step lookahead over ``greedy+``) labels a share of the states it
   reaches; the union is trained on.
4. **PPO** (:mod:`~robosched.aliswc.training.ppo`, the paper's algorithm): clipped surrogate,
   GAE, entropy bonus, value loss on normalised returns, gradient-norm clip, a linear
   learning-rate decay, the potential-based progress shaping.
5. **Scorer search** (:mod:`~robosched.aliswc.training.scorer_search`): the cross-entropy
   method over the constants of the greedy+ that ranks the hints; validation instances pick
   the constants the checkpoint keeps. The network follows its hints, so this is where the
   shipped policy gets below greedy+ (``docs/aliswc.md``).

``--demos 0`` starts at phase 4 from a random network (the paper's PPO from scratch).
``--init CHECKPOINT`` starts at phase 4 from a checkpoint (``--ppo-updates 0`` runs only the
search). ``after_bc`` and ``after_dagger`` keep the network at the end of those phases. Every
phase is resumable (:mod:`~robosched.aliswc.training.run`): ``--resume`` continues a killed run
where it stopped (a PPO update or BC epoch in progress is redone), and a finished run resumed
with more ``--ppo-updates`` or ``--search-generations`` goes on with them (with more
``--dagger-rounds`` too, while it has made no PPO update).

Seeds live in one place: ``--seed`` seeds torch, the shuffles and the instance streams.

    python -m robosched.aliswc.train --run-dir runs/aliswc --workers 2
    python -m robosched.aliswc.train --run-dir runs/aliswc --resume
"""

from __future__ import annotations

import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import torch

from robosched.aliswc.model import ActorCritic
from robosched.aliswc.policy import load_checkpoint
from robosched.aliswc.training.config import TrainConfig
from robosched.aliswc.training.dagger import dagger
from robosched.aliswc.training.demos import collect_demos, greedy_plus_demos, imitation_data
from robosched.aliswc.training.imitation import behaviour_cloning
from robosched.aliswc.training.ppo import ppo
from robosched.aliswc.training.run import Run, RunStateError
from robosched.aliswc.training.scorer_search import search_scorer
from robosched.aliswc.training.workers import Executor

__all__ = ["TrainConfig", "main", "train"]


def train(cfg: TrainConfig) -> Path:
    """Run (or resume) training; returns the final checkpoint's path (without suffix)."""
    torch.manual_seed(cfg.seed)
    torch.set_num_threads(cfg.threads)
    run = Run(cfg)
    st = run.state
    rng = np.random.default_rng([cfg.seed, st["bc_epoch"], st["ppo_update"]])
    mcfg = cfg.model_config()
    model = ActorCritic(mcfg)
    latest = run.dir / "latest"
    if cfg.resume and latest.with_suffix(".safetensors").exists():
        model, _ = load_checkpoint(latest)
    elif cfg.init:
        model, meta = load_checkpoint(cfg.init)
        st.update(phase="ppo", ret_mean=meta.get("ret_mean", 0.0), ret_std=meta.get("ret_std", 1.0))
    ex = Executor(cfg.workers)
    try:
        if st["phase"] == "demos" and cfg.demos == 0:
            # PPO from a random network: no demonstrations, so no labels, BC or DAgger; the
            # return normalisation is the first PPO batch's (there are no expert returns)
            st.update(phase="ppo", ret_fresh=True)
            run.save_state()
        if st["phase"] == "demos":
            if cfg.teacher != "rollout":
                run.record(phase="demos", **greedy_plus_demos(run, mcfg))
            else:
                demos = collect_demos(run, ex)
                ratio = float(np.mean([d.makespan / d.base_makespan for d in demos]))
                run.record(phase="demos", episodes=len(demos), expert_vs_greedy_plus=ratio)
            st["phase"] = "bc"
            run.save_state()
        if st["phase"] in ("bc", "dagger"):
            imitation = imitation_data(run, mcfg, ex)
            if st["phase"] == "bc":
                behaviour_cloning(model, run, ex, imitation, rng)  # moves on to "dagger"
            if st["phase"] == "dagger":
                dagger(model, run, ex, imitation, rng)
        if st["phase"] == "ppo":
            ppo(model, run, ex, rng)
        if st["phase"] == "search":
            if cfg.search_generations and model.cfg.hint != "none":  # no hints, no scorer
                model = search_scorer(model, run, ex)
            st["phase"] = "done"
            run.checkpoint(model, None)
        return latest
    finally:
        ex.close()
        run.save_state()
        run.close()


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m robosched.aliswc.train``: 0 when the run finished, 2 on a bad option or run
    directory."""
    cfg = TrainConfig.from_argv(argv)
    try:
        path = train(cfg)
    except RunStateError as err:
        print(f"python -m robosched.aliswc.train: error: {err}", file=sys.stderr)
        return 2
    print(f"checkpoint: {path}.safetensors (+ .json)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
