"""Phase 1, the demonstrations, and the imitation data set they give.

The expert is fortified ``rollout`` over ``greedy+``
(:func:`~robosched.aliswc.expert.expert_demonstration`), on instances drawn over the paper's
training ranges without clauses, from seeds that are never tier seeds. Each episode is a line
of ``run_dir/demos.jsonl`` (its seed and actions), written as it arrives, so a killed run keeps
what it collected.

The imitation data set replays them: every choice state with the expert's action, greedy+'s
scored candidates (the soft labels of behaviour cloning) and the return-to-go (the value
head's target). It is cached in ``run_dir/bc_states.npz``; DAgger's labels join it from
``run_dir/dagger_states.npz``.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from robosched.aliswc.config import ModelConfig
from robosched.aliswc.data import StateBuffer
from robosched.aliswc.expert import (
    Demonstration,
    candidate_scores,
    deciding_robot,
    load_demonstrations,
    training_seeds,
)
from robosched.aliswc.policy import with_hint
from robosched.aliswc.training.run import Run, progress

if TYPE_CHECKING:
    from robosched.aliswc.training.workers import Executor

__all__ = ["collect_demos", "demo_states", "greedy_plus_demos", "imitation_data"]

#: The first generator seed of the demonstrations' instances (tier seeds are skipped).
DEMO_SEEDS = 0


def _demo_seeds(run: Run) -> list[int]:
    """The demonstrations' instance seeds of a run."""
    return training_seeds(DEMO_SEEDS + 10_000 * run.cfg.seed, run.cfg.demos)


def _held_demos(run: Run) -> list[Demonstration]:
    """The demonstrations of the run's seeds that ``demos.jsonl`` holds, in file order."""
    wanted = set(_demo_seeds(run))
    return [d for d in load_demonstrations(run.dir / "demos.jsonl") if d.seed in wanted]


def collect_demos(run: Run, ex: Executor) -> list[Demonstration]:
    """The run's demonstrations, collecting those ``demos.jsonl`` does not hold yet."""
    cfg = run.cfg
    path = run.dir / "demos.jsonl"
    seeds = _demo_seeds(run)
    have = {d.seed for d in load_demonstrations(path)}
    todo = [s for s in seeds if s not in have]
    if todo:
        bar = progress(len(seeds), "demonstrations")
        bar.update(len(seeds) - len(todo))
        with path.open("a") as out:
            for res in ex.map([{"kind": "demo", "seed": s, "tier": cfg.tier} for s in todo]):
                out.write(res["demo"] + "\n")
                out.flush()
                bar.update()
        bar.close()
    return _held_demos(run)


def greedy_plus_demos(run: Run, mcfg: ModelConfig) -> dict[str, float]:
    """Phase 1 with ``--teacher greedy+``: greedy+ plays the run's demonstration seeds in the
    batched vector env (:func:`~robosched.aliswc.training.collect.collect`, mode
    ``"teacher"``); every choice state, its action and return-to-go go straight to
    ``bc_states.npz`` (which also sets the run's return normalisation). Returns what the
    history records."""
    from robosched.aliswc.training.collect import collect, make_envs, seed_stream

    cfg = run.cfg
    seeds = _demo_seeds(run)
    # the envs that finish after the last recorded episode starts draw further seeds: the
    # stream goes on past the run's seeds (never tier seeds), unrecorded
    stream = seed_stream(DEMO_SEEDS + 10_000 * cfg.seed)
    envs = make_envs(
        mcfg, envs=min(cfg.envs, cfg.demos), seeds=stream, tier=cfg.tier, shaping=cfg.shaping
    )
    got = collect(
        None, envs, mode="teacher", cfg=mcfg, episodes=len(seeds), teacher=cfg.teacher_constants()
    )
    buf = got.states
    rets = buf["ret"]
    run.state["ret_mean"] = float(rets.mean())
    run.state["ret_std"] = float(rets.std() + 1e-6)
    np.savez(run.dir / "bc_states.npz", **buf.arrays())  # type: ignore[arg-type]
    return {
        "episodes": len(got.results),
        "states": len(buf),
        "makespan": float(np.mean([r["makespan"] for r in got.results])),
        "success": float(np.mean([r["success"] for r in got.results])),
        "seconds": got.seconds,
    }


def demo_states(
    demos: Sequence[Demonstration],
    mcfg: ModelConfig,
    shaping: float,
    tier: str | None = None,
    *,
    episode: int = 0,
) -> StateBuffer:
    """Replay the demonstrations and keep their choice states, with the return-to-go and the
    scored candidates (:func:`~robosched.aliswc.expert.candidate_scores`; the expert's own
    action scores the better of its continuation and the demonstration's final makespan,
    which the expert's plan reaches from there)."""
    from robosched.env import RoboschedEnv
    from robosched.generate import generate_instance

    buf = StateBuffer(mcfg, capacity=1 << 12)
    for j, d in enumerate(demos, start=episode):
        inst = generate_instance(d.seed, tier)
        env = RoboschedEnv(instance=inst, shaping=shaping, invalid_action="raise")
        obs, _ = env.reset()
        first = len(buf)
        rewards: list[float] = []  # per stored state: the reward from it to the next one
        for op, arg in d.actions:
            action = env.encode_action((op, arg))
            if obs["action_mask"].sum() > 1:
                cands = [
                    (
                        env.encode_action(a),
                        min(sc, d.makespan) if (a.op, a.arg) == (op, arg) else sc,
                    )
                    for a, sc in candidate_scores(env.sim, deciding_robot(env))
                ]
                if action not in {c for c, _ in cands}:
                    cands = [(action, d.makespan), *cands[:-1]]
                buf.add(
                    with_hint(env, obs, mcfg.hint, scorer=mcfg.scorer),
                    action,
                    episode=j,
                    candidates=cands,
                )
                rewards.append(0.0)
            obs, reward, _done, _, _ = env.step(action)
            if rewards:
                rewards[-1] += reward
        rtg = np.cumsum(np.asarray(rewards, dtype=np.float64)[::-1])[::-1]
        buf["ret"][first:] = rtg
    return buf


def imitation_data(run: Run, mcfg: ModelConfig, ex: Executor) -> StateBuffer:
    """The demonstrations' states (cached in ``bc_states.npz``) plus any DAgger labels.

    Building the cache also sets the run's return normalisation (``ret_mean``, ``ret_std``)
    from the demonstrations' returns."""
    cfg = run.cfg
    cache = run.dir / "bc_states.npz"
    if cache.exists():
        with np.load(cache) as z:
            buf = StateBuffer.from_arrays(mcfg, {k: z[k] for k in z.files})
    else:
        demos = _held_demos(run)
        buf = StateBuffer(mcfg, capacity=1 << 16)
        tasks = [
            {
                "kind": "states",
                "demo": d.to_json(),
                "model": mcfg.to_dict(),
                "shaping": cfg.shaping,
                "tier": cfg.tier,
                "episode": j,
            }
            for j, d in enumerate(demos)
        ]
        bar = progress(len(tasks), "expert labels (demonstrations)")
        for res in ex.map(tasks):
            buf.extend(StateBuffer.from_arrays(mcfg, res["states"]))
            bar.update()
        bar.close()
        rets = buf["ret"]
        run.state["ret_mean"] = float(rets.mean())
        run.state["ret_std"] = float(rets.std() + 1e-6)
        np.savez(cache, **buf.arrays())  # type: ignore[arg-type]
    dagger = run.dir / "dagger_states.npz"
    if dagger.exists() and run.state["dagger_round"]:
        with np.load(dagger) as z:
            buf.extend(StateBuffer.from_arrays(mcfg, {k: z[k] for k in z.files}))
    return buf
