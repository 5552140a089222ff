"""Training ALIS-WC on a CPU: imitation of the rollout expert, DAgger, then PPO.

One module, read top to bottom (in the spirit of a single-file PPO):

1. **Demonstrations**: fortified ``rollout`` over ``greedy+`` on instances drawn over the paper's
   training ranges without clauses (:mod:`robosched.aliswc.expert`), in parallel workers.
2. **Behaviour cloning**: cross-entropy of the expert's action under the masked factorised heads,
   plus the value head regressed on the (normalised) return-to-go of the expert's episodes.
3. **DAgger**: the current policy plays fresh instances; the expert (one-step lookahead over
   ``greedy+``) labels a share of the states it reaches; the union is trained on.
4. **PPO** (the paper's algorithm, section 8 of the reference problem): clipped surrogate, GAE,
   entropy bonus, value loss on normalised returns, gradient-norm clip, a linear learning-rate
   decay; the potential-based progress shaping (``--shaping 10``; ``--shaping 0`` is the sparse
   ablation).
5. **Scorer search** (:mod:`robosched.aliswc.search`, ``--search-generations 20`` by default;
   0 skips it): the cross-entropy method over the constants of the greedy+ that ranks the
   hints, its coordination terms included, scored by the makespan of whole episodes;
   validation instances pick the constants the checkpoint keeps (``ModelConfig.scorer``;
   greedy+'s defaults if nothing beats them). The network follows its hints, so this is where
   the shipped policy gets below greedy+ (``docs/aliswc.md``). Skipped with ``--hint none``,
   where the network never sees a scorer.

``after_bc`` and ``after_dagger`` keep the network at the end of those phases (what PPO starts
from, and what each phase buys). Every phase is resumable: ``run_dir/state.json`` says where the
run is, ``latest.safetensors`` with ``latest.json`` hold the network and ``optim.safetensors``
the optimiser, the data sets are files in ``run_dir``; ``--resume`` continues a killed run
where it stopped (a PPO update or BC epoch in progress is redone). TensorBoard logs go to
``run_dir/tb``.

Rollouts run in worker processes (``--workers``); ``--ray ADDRESS`` sends the same tasks to a
Ray cluster instead (``--ray local`` starts a local Ray instance).

Seeds live in one place: ``--seed`` seeds torch, the shuffles and the instance streams below.

    python -m robosched.aliswc.train --run-dir runs/aliswc --workers 2
    python -m robosched.aliswc.train --run-dir runs/aliswc --resume
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import multiprocessing
import os
import sys
import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import nn

from robosched.aliswc.data import StateBuffer
from robosched.aliswc.expert import (
    Demonstration,
    best_candidate,
    candidate_scores,
    load_demonstrations,
    training_seeds,
)
from robosched.aliswc.model import (
    ActorCritic,
    ModelConfig,
    action_log_prob,
    entropy,
    masked_log_probs,
    split_action,
)
from robosched.aliswc.policy import AliswcPolicy, load_checkpoint, save_checkpoint, with_hint
from robosched.aliswc.search import SEARCHED, constants_of, propose, scorer_task, update

__all__ = ["TrainConfig", "dagger_tasks", "main", "play_task", "train"]

# instance streams (generator seeds over the training ranges; tier seeds are always skipped)
DEMO_SEEDS = 0
DAGGER_SEEDS = 1_000_000
PPO_SEEDS = 2_000_000
SEARCH_SEEDS = 3_000_000
SEARCH_VALID_SEEDS = 8_000_000
VALID_SEEDS = 9_000_000


def _opt(default: Any, help: str, **kw: Any) -> Any:
    return field(default=default, metadata={"help": help, **kw})


@dataclass(frozen=True, slots=True)
class TrainConfig:
    """Everything a training run depends on; also the command line (``--run-dir`` ...)."""

    run_dir: str = _opt("runs/aliswc", "where checkpoints, data, logs and state go")
    seed: int = _opt(0, "seeds torch, shuffles and the instance streams")
    workers: int = _opt(2, "rollout worker processes")
    ray: str | None = _opt(None, "a Ray cluster address for the rollouts ('local': start one)")
    resume: bool = _opt(False, "continue the run in run_dir where it stopped")
    init: str | None = _opt(None, "start from this checkpoint (skips demos/BC/DAgger)")
    tier: str | None = _opt(
        None,
        "draw instances with this tier's sizes (default: the paper's "
        "training ranges); never tier seeds, never clauses",
    )
    # network (reference problem, section 8: d 128, 8 heads; smaller by default for CPU speed)
    d_model: int = _opt(64, "embedding size")
    heads: int = _opt(4, "attention heads")
    layers: int = _opt(2, "encoder layers over the joint robot and destination set")
    ff: int = _opt(128, "feed-forward width")
    hint: str = _opt(
        "rank", "greedy+ hint features: 'rank', 'margin' or 'none' (robosched.aliswc.hints)"
    )
    threads: int = _opt(2, "torch threads for the gradient steps")
    # imitation
    demos: int = _opt(
        400, "expert episodes (rollout over greedy+, k=3); 0: PPO from scratch, no BC or DAgger"
    )
    bc_epochs: int = _opt(4, "behaviour-cloning epochs over the demonstrations")
    label_temperature: float = _opt(
        0.1, "soft labels: candidate c gets weight exp(-regret(c) / T), regret in time units"
    )
    deviation_weight: float = _opt(
        10.0, "extra loss weight of the states where greedy+'s first choice is not the best"
    )
    bc_lr: float = _opt(1e-3, "behaviour-cloning learning rate (Adam)")
    batch_size: int = _opt(256, "behaviour-cloning minibatch")
    dagger_rounds: int = _opt(1, "DAgger rounds after BC")
    dagger_episodes: int = _opt(16, "learner episodes per DAgger round")
    dagger_fraction: float = _opt(0.25, "share of the learner's choice states the expert labels")
    dagger_epochs: int = _opt(1, "epochs over all imitation data per DAgger round")
    # PPO (the paper's values where the CPU allows)
    ppo_updates: int = _opt(5, "PPO updates")
    ppo_steps: int = _opt(1024, "choice transitions per worker per update")
    lr: float = _opt(1e-4, "PPO learning rate at the start (the paper: 5e-4 from scratch)")
    lr_final: float = _opt(1e-5, "PPO learning rate after lr_decay_updates")
    lr_decay_updates: int = _opt(100, "updates over which the learning rate decays linearly")
    clip: float = _opt(0.2, "PPO clip range")
    epochs: int = _opt(4, "PPO epochs per update")
    minibatch: int = _opt(512, "PPO minibatch")
    gae_lambda: float = _opt(0.95, "GAE lambda")
    gamma: float = _opt(1.0, "discount")
    ent_coef: float = _opt(0.005, "entropy bonus")
    vf_coef: float = _opt(0.5, "value loss weight")
    max_grad_norm: float = _opt(40.0, "gradient-norm clip")
    shaping: float = _opt(10.0, "lambda of the progress shaping (0: the sparse-reward ablation)")
    # evaluation and checkpoints
    eval_episodes: int = _opt(16, "validation episodes (training-range seeds, not tier seeds)")
    checkpoint_every: int = _opt(5, "PPO updates between checkpoints (and evaluations)")
    # scorer search (robosched.aliswc.search)
    search_generations: int = _opt(
        20, "generations of the hint scorer's search (0: keep greedy+'s constants)"
    )
    search_pairs: int = _opt(8, "antithetic pairs per generation (plus the mean and greedy+)")
    search_elite: int = _opt(5, "elite candidates per cross-entropy step")
    search_instances: int = _opt(128, "training-range instances per generation (fresh each one)")
    search_valid: int = _opt(256, "validation instances that pick the constants kept")
    search_std: float = _opt(0.2, "initial spread of the search vector")

    def __post_init__(self) -> None:
        for f in fields(self):
            v = getattr(self, f.name)
            if f.type in ("int", "float") and (isinstance(v, bool) or v < 0):
                raise ValueError(f"--{f.name.replace('_', '-')} must be >= 0, got {v!r}")
        if self.workers < 1 or self.batch_size < 1 or self.minibatch < 1 or self.threads < 1:
            raise ValueError("--workers, --batch-size, --minibatch and --threads must be >= 1")
        if not 0 < self.dagger_fraction <= 1:
            raise ValueError(f"--dagger-fraction must be in (0, 1], got {self.dagger_fraction}")
        if self.search_generations and not (
            self.search_pairs >= 1
            and 1 <= self.search_elite <= 2 * self.search_pairs + 2
            and self.search_instances >= 1
            and self.search_valid >= 1
        ):
            raise ValueError(
                "the scorer search needs --search-pairs >= 1, --search-elite between 1 and "
                "2 * pairs + 2, and --search-instances, --search-valid >= 1 "
                "(or --search-generations 0 to skip it)"
            )

    def model_config(self) -> ModelConfig:
        return ModelConfig(
            d_model=self.d_model, heads=self.heads, layers=self.layers, ff=self.ff, hint=self.hint
        )

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)

    @classmethod
    def parser(cls) -> argparse.ArgumentParser:
        ap = argparse.ArgumentParser(
            prog="python -m robosched.aliswc.train",
            description="Train the ALIS-WC policy: demonstrations, BC, DAgger, PPO.",
        )
        for f in fields(cls):
            flag = "--" + f.name.replace("_", "-")
            help_ = f"{f.metadata['help']} (default: {f.default})"
            if f.type == "bool":
                ap.add_argument(flag, action="store_true", help=help_)
            else:
                kind = {"int": int, "float": float}.get(str(f.type), str)
                ap.add_argument(flag, type=kind, default=f.default, help=help_)
        return ap

    @classmethod
    def from_argv(cls, argv: Sequence[str] | None = None) -> TrainConfig:
        """The configuration of a command line; a bad value exits 2 with its message."""
        ap = cls.parser()
        ns = ap.parse_args(argv)
        try:
            return cls(**vars(ns))
        except ValueError as err:
            ap.error(str(err))


# -- the run's state on disk -----------------------------------------------------------------


class Run:
    """A run directory: state, checkpoints, optimiser, logs."""

    def __init__(self, cfg: TrainConfig) -> None:
        self.cfg = cfg
        self.dir = Path(cfg.run_dir)
        self.dir.mkdir(parents=True, exist_ok=True)
        self.state_file = self.dir / "state.json"
        self.state: dict[str, Any] = {
            "phase": "demos",
            "bc_epoch": 0,
            "dagger_round": 0,
            "ppo_update": 0,
            "env_steps": 0,
            "wall": 0.0,
            "ret_mean": 0.0,
            "ret_std": 1.0,
            "history": [],
        }
        self._t0 = time.perf_counter()
        self._wall0 = 0.0
        if cfg.resume:
            if not self.state_file.exists():
                raise SystemExit(f"--resume: no run to resume in {self.dir} (no state.json)")
            self.state.update(json.loads(self.state_file.read_text()))
            self._wall0 = float(self.state["wall"])
            if self.state["phase"] == "done" and self.state["ppo_update"] < cfg.ppo_updates:
                self.state["phase"] = "ppo"  # resumed with more updates: go on
            searched = self.state.get("search", {}).get("generation", 0)
            if self.state["phase"] == "done" and searched < cfg.search_generations:
                self.state["phase"] = "search"  # resumed with more generations
        self._writer: Any = None

    @property
    def wall(self) -> float:
        return self._wall0 + time.perf_counter() - self._t0

    def save_state(self) -> None:
        self.state["wall"] = self.wall
        self.state["config"] = self.cfg.to_dict()
        tmp = self.state_file.with_suffix(".tmp")
        tmp.write_text(json.dumps(self.state, indent=1) + "\n")
        os.replace(tmp, self.state_file)

    def log(self, tag: str, value: float, step: int) -> None:
        if self._writer is None:
            try:
                from torch.utils.tensorboard import SummaryWriter
            except ImportError:  # tensorboard is optional: the history in state.json remains
                self._writer = False
            else:
                self._writer = SummaryWriter(str(self.dir / "tb"))
        if self._writer:
            self._writer.add_scalar(tag, value, step)

    def record(self, **entry: Any) -> None:
        entry["wall"] = round(self.wall, 1)
        self.state["history"].append(entry)
        step = int(entry.get("env_steps", self.state["env_steps"]))
        for k, v in entry.items():
            if k not in ("phase", "wall") and isinstance(v, int | float):
                self.log(f"{entry.get('phase', 'run')}/{k}", float(v), step)

    def checkpoint(self, model: ActorCritic, opt: torch.optim.Optimizer | None) -> None:
        meta = {
            "train": self.cfg.to_dict(),
            "ret_mean": self.state["ret_mean"],
            "ret_std": self.state["ret_std"],
            "phase": self.state["phase"],
            "ppo_update": self.state["ppo_update"],
            "env_steps": self.state["env_steps"],
            "wall": round(self.wall, 1),
        }
        save_checkpoint(self.dir / "latest", model, meta)
        if opt is not None:
            _save_optimizer(self.dir / "optim.safetensors", opt)
        self.save_state()

    def close(self) -> None:
        if self._writer:
            self._writer.close()


def _save_optimizer(path: Path, opt: torch.optim.Optimizer) -> None:
    from safetensors.torch import save_file

    sd = opt.state_dict()
    tensors = {
        f"{i}.{name}": t.detach().clone().contiguous()
        for i, st in sd["state"].items()
        for name, t in st.items()
        if isinstance(t, torch.Tensor)
    }
    tmp = path.with_suffix(".tmp")
    save_file(tensors, str(tmp), metadata={"param_groups": json.dumps(sd["param_groups"])})
    os.replace(tmp, path)


def _load_optimizer(path: Path, opt: torch.optim.Optimizer) -> bool:
    from safetensors import safe_open

    if not path.exists():
        return False
    state: dict[int, dict[str, torch.Tensor]] = {}
    with safe_open(str(path), framework="pt") as f:
        groups = json.loads((f.metadata() or {})["param_groups"])
        for key in f.keys():  # noqa: SIM118 - safe_open is not a mapping
            i, name = key.split(".", 1)
            state.setdefault(int(i), {})[name] = f.get_tensor(key)
    opt.load_state_dict({"state": state, "param_groups": groups})
    return True


# -- workers ---------------------------------------------------------------------------------


def _worker_init() -> None:
    torch.set_num_threads(1)


def _model_from(weights: dict[str, np.ndarray], mcfg: dict[str, Any]) -> ActorCritic:
    model = ActorCritic(ModelConfig.from_dict(mcfg))
    model.load_state_dict({k: torch.from_numpy(v) for k, v in weights.items()})
    return model.eval()


def play_task(task: dict[str, Any]) -> dict[str, Any]:
    """One worker task (also what a Ray worker runs): ``kind`` is ``"demo"`` (an expert
    episode), ``"play"`` (learner episodes; ``mode`` ``"ppo"`` samples and records
    log-probabilities and values, ``"dagger"`` acts greedily and asks the expert for labels,
    ``"eval"`` acts greedily and records nothing but the results)."""
    torch.set_num_threads(1)
    if task["kind"] == "scorer":
        return scorer_task(task)
    if task["kind"] == "demo":
        from robosched.aliswc.expert import expert_demonstration

        return {"demo": expert_demonstration(task["seed"], tier=task["tier"]).to_json()}
    if task["kind"] == "states":
        demo = Demonstration.from_json(task["demo"])
        mcfg = ModelConfig.from_dict(task["model"])
        buf = demo_states([demo], mcfg, task["shaping"], task["tier"], episode=task["episode"])
        return {"states": buf.arrays()}
    from robosched.generate import generate_instance

    model = _model_from(task["weights"], task["model"])
    mode = task["mode"]
    policy = AliswcPolicy(model, greedy=mode != "ppo", seed=task["seed"])
    cfg = model.cfg
    buf = StateBuffer(cfg, capacity=2048)
    rng = np.random.default_rng(task["seed"])
    results: list[dict[str, Any]] = []
    steps = 0
    for j, s in enumerate(task["instances"]):
        if mode == "ppo" and len(buf) >= task["min_states"]:
            break
        inst = generate_instance(int(s), task["tier"])
        env = policy.make_env(inst)
        env.shaping = task["shaping"]
        obs, _ = env.reset(options={"instance": inst})
        # DAgger labels only the end game when label_from > 0: the states once that share of
        # the demand is delivered (benchmarks/aliswc_onpolicy.py --label-from)
        end_game = env.sim.remaining_total() * (1.0 - task.get("label_from", 0.0))
        done = False
        reward_acc = 0.0
        last = -1
        start = time.perf_counter()
        while not done:
            mask = obs["action_mask"]
            if mask.sum() == 1:
                action = int(np.flatnonzero(mask)[0])
            elif mode == "dagger":
                action = policy.decide(with_hint(env, obs, cfg.hint, scorer=cfg.scorer))[0]
                if env.sim.remaining_total() <= end_game and rng.random() < task["fraction"]:
                    scored = candidate_scores(env.sim, _deciding(env))
                    label = best_candidate(scored)
                    cands = [(env.encode_action(a), sc) for a, sc in scored]
                    buf.add(obs, env.encode_action(label), episode=j, candidates=cands)
            else:
                action, logp, value = policy.decide(
                    with_hint(env, obs, cfg.hint, scorer=cfg.scorer)
                )
                if mode == "ppo":
                    if last >= 0:
                        buf["ret"][last] = reward_acc  # reward until this choice
                    last = buf.add(obs, action, episode=j, logp=logp, value=value)
                    reward_acc = 0.0
            obs, reward, done, _, info = env.step(action)
            reward_acc += reward
            steps += 1
        if mode == "ppo" and last >= 0:
            buf["ret"][last] = reward_acc
        ep = info["episode"]
        results.append(
            {
                "seed": int(s),
                "success": ep["success"],
                "makespan": ep["makespan"],
                "time": time.perf_counter() - start,
                "decisions": env.sim.decisions,
            }
        )
    return {"states": buf.arrays(), "results": results, "steps": steps}


def _deciding(env: Any) -> int:
    """The robot deciding now in a running episode of ``env``."""
    robot = env.robot
    if robot is None:
        raise RuntimeError("the episode is over: no robot decides")
    return int(robot)


class Executor:
    """Runs worker tasks in local processes or on a Ray cluster (same tasks, same results)."""

    def __init__(self, workers: int, ray_address: str | None) -> None:
        self.ray: Any = None
        self.pool: Any = None
        if ray_address:
            try:
                import ray
            except ImportError as err:
                raise SystemExit(
                    "--ray needs Ray: pip install '.[ray]' in the ltlshield checkout (ray[default])"
                ) from err
            if not ray.is_initialized():
                if ray_address == "local":
                    ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False)
                else:
                    ray.init(address=ray_address, log_to_driver=False)
            self.ray = ray
            self._remote = ray.remote(num_cpus=1)(play_task)
        elif workers > 1:
            ctx = multiprocessing.get_context("spawn")  # torch's threads do not survive fork
            self.pool = ctx.Pool(workers, initializer=_worker_init)

    def map(self, tasks: list[dict[str, Any]]) -> Iterable[dict[str, Any]]:
        """The tasks' results, in completion order."""
        if self.ray is not None:
            pending = [self._remote.remote(t) for t in tasks]
            while pending:
                done, pending = self.ray.wait(pending, num_returns=1)
                yield self.ray.get(done[0])
        elif self.pool is not None:
            yield from self.pool.imap_unordered(play_task, tasks)
        else:
            yield from map(play_task, tasks)

    def close(self) -> None:
        if self.pool is not None:
            self.pool.terminate()
        if self.ray is not None:
            self.ray.shutdown()


def _weights(model: ActorCritic) -> dict[str, np.ndarray]:
    return {k: v.detach().cpu().numpy().copy() for k, v in model.state_dict().items()}


# -- phases ----------------------------------------------------------------------------------


def _progress(total: int, desc: str, *, unit: str = "ep", initial: int = 0) -> Any:
    from tqdm import tqdm

    return tqdm(
        total=total, initial=initial, desc=desc, unit=unit, file=sys.stderr, dynamic_ncols=True
    )


def _demo_seeds(cfg: TrainConfig) -> list[int]:
    """The demonstrations' instance seeds of a run."""
    return training_seeds(DEMO_SEEDS + 10_000 * cfg.seed, cfg.demos)


def collect_demos(run: Run, ex: Executor) -> list[Demonstration]:
    cfg = run.cfg
    path = run.dir / "demos.jsonl"
    seeds = _demo_seeds(cfg)
    have = {d.seed for d in load_demonstrations(path)}
    todo = [s for s in seeds if s not in have]
    if todo:
        bar = _progress(len(seeds), "demonstrations")
        bar.update(len(seeds) - len(todo))
        with path.open("a") as out:
            for res in ex.map([{"kind": "demo", "seed": s, "tier": cfg.tier} for s in todo]):
                out.write(res["demo"] + "\n")
                out.flush()
                bar.update()
        bar.close()
    wanted = set(seeds)
    return [d for d in load_demonstrations(path) if d.seed in wanted]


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
                    for a, sc in candidate_scores(env.sim, _deciding(env))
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


def _forward(model: ActorCritic, buf: StateBuffer, idx: np.ndarray) -> tuple[Any, ...]:
    batch, action = buf.batch(idx)
    logits = model(*batch.inputs())
    logp = masked_log_probs(logits[:3], batch.mask)
    return logp, action, logits[3]


def _imitation_loss(
    logp: tuple[torch.Tensor, torch.Tensor, torch.Tensor],
    action: tuple[torch.Tensor, torch.Tensor, torch.Tensor],
    buf: StateBuffer,
    idx: np.ndarray,
    temperature: float,
    deviation_weight: float,
    mcfg: ModelConfig,
) -> torch.Tensor:
    """Cross-entropy against soft labels over the expert's scored candidates (weight
    ``exp(-regret / temperature)``), or against the action where a state has none.

    The states where greedy+'s first choice is not the best (under 3% of them, but they are
    all the expert knows beyond greedy+) weigh ``1 + deviation_weight``; without that the
    network learns to copy greedy+ (docs/aliswc.md)."""
    cand = torch.from_numpy(buf["cand"][idx].astype(np.int64))
    regret = torch.from_numpy(buf["regret"][idx])
    has = cand >= 0
    weight = torch.where(has, -regret / max(temperature, 1e-6), -torch.inf)
    target = torch.softmax(weight, dim=1).nan_to_num(0.0)
    soft = torch.zeros(len(idx))
    for j in range(cand.shape[1]):
        lp = action_log_prob(logp, split_action(cand[:, j].clamp(min=0), mcfg))
        soft = soft - torch.where(has[:, j], target[:, j] * lp, 0.0)
    hard = -action_log_prob(logp, action)
    # candidates are in greedy+'s order, except that an expert action outside its top k comes
    # first: the hint's top entry marks greedy+'s own choice
    hint = torch.from_numpy(buf["hint"][idx].astype(np.float32))
    top = hint.argmax(1, keepdim=True)
    top_regret = torch.where(cand == top, regret, 0.0).sum(1)
    weight_state = 1.0 + deviation_weight * (top_regret > 0.05).float()
    loss = torch.where(has[:, 0], soft, hard) * weight_state
    return loss.sum() / weight_state.sum()


def imitation_epoch(
    model: ActorCritic,
    opt: torch.optim.Optimizer,
    buf: StateBuffer,
    run: Run,
    rng: np.random.Generator,
    desc: str,
) -> dict[str, float]:
    """One epoch of cross-entropy on the expert's actions (+ value regression where the buffer
    has returns: the demonstrations)."""
    from tqdm import tqdm

    cfg = run.cfg
    mean, std = run.state["ret_mean"], run.state["ret_std"]
    batches = list(buf.buckets(cfg.batch_size, rng))
    tot = acc = vl = best = 0.0
    n = n_scored = 0
    model.train()
    for idx in tqdm(batches, desc=desc, unit="batch", file=sys.stderr, dynamic_ncols=True):
        logp, action, value = _forward(model, buf, idx)
        loss = _imitation_loss(
            logp, action, buf, idx, cfg.label_temperature, cfg.deviation_weight, model.cfg
        )
        has_ret = torch.from_numpy(buf["episode"][idx] >= 0)
        target = (buf.extra("ret", idx) - mean) / std
        v_loss = ((value - target) ** 2 * has_ret).sum() / has_ret.sum().clamp(min=1)
        opt.zero_grad()
        (loss + cfg.vf_coef * v_loss).backward()
        nn.utils.clip_grad_norm_(model.parameters(), cfg.max_grad_norm)
        opt.step()
        with torch.no_grad():
            lop, ldest, lcargo = logp
            op, dest, cargo = action
            hit = lop.argmax(1) == op
            hit &= torch.where(op == 0, ldest.argmax(1) == dest, True)
            hit &= torch.where(op == 1, lcargo.argmax(1) == cargo, True)
            nodes, k = model.cfg.max_nodes, model.cfg.num_types
            pop = lop.argmax(1)
            pred = torch.where(
                pop == 0,
                ldest.argmax(1),
                torch.where(pop == 1, nodes + lcargo.argmax(1), nodes + k),
            )
            cand = torch.from_numpy(buf["cand"][idx].astype(np.int64))
            scored = cand[:, 0] >= 0
            match = cand == pred.unsqueeze(1)
            reg = torch.from_numpy(buf["regret"][idx])
            best += float((match & (reg <= 1e-6)).any(1)[scored].float().sum())
            n_scored += int(scored.sum())
        tot += float(loss.detach()) * len(idx)
        acc += float(hit.float().sum())
        vl += float(v_loss.detach()) * len(idx)
        n += len(idx)
    model.eval()
    return {
        "loss": tot / max(n, 1),
        "accuracy": acc / max(n, 1),  # the expert's own action
        "best_candidate": best / max(n_scored, 1),  # a candidate with zero regret
        "value_loss": vl / max(n, 1),
    }


def evaluate(model: ActorCritic, run: Run, ex: Executor) -> dict[str, float]:
    """Greedy episodes on the validation seeds: makespan / greedy+'s, the success rate (named
    apart from the PPO episodes' ``success`` of the same history entry) and the decision time."""
    from robosched.generate import generate_instance
    from robosched.methods.greedyplus import GreedyPlus
    from robosched.run import run_episode

    cfg = run.cfg
    seeds = training_seeds(VALID_SEEDS, cfg.eval_episodes)
    # greedy+'s makespans, cached per tier (a resumed run may validate on another tier)
    ref = run.state.setdefault("valid_greedy_plus_by_tier", {}).setdefault(str(cfg.tier), {})
    for s in seeds:
        if str(s) not in ref:
            ref[str(s)] = run_episode(generate_instance(s, cfg.tier), GreedyPlus()).makespan
    w, m = _weights(model), model.cfg.to_dict()
    chunks = [seeds[i :: cfg.workers] for i in range(cfg.workers)]
    tasks = [
        {
            "kind": "play",
            "mode": "eval",
            "weights": w,
            "model": m,
            "seed": i,
            "instances": c,
            "shaping": cfg.shaping,
            "tier": cfg.tier,
        }
        for i, c in enumerate(chunks)
        if c
    ]
    res = [r for out in ex.map(tasks) for r in out["results"]]
    ratios = [r["makespan"] / ref[str(r["seed"])] for r in res]
    dec = sum(r["time"] for r in res) / max(sum(r["decisions"] for r in res), 1)
    return {
        "ratio_greedy_plus": float(np.mean(ratios)),
        "valid_success": float(np.mean([r["success"] for r in res])),
        "ms_per_decision": 1e3 * dec,
    }


def _gae(buf: StateBuffer, gamma: float, lam: float) -> None:
    """Advantages and returns over each episode's choice states (``ret`` holds the reward
    from a state to the next choice; the episode ends after its last one)."""
    ep, rew, val = buf["episode"], buf["ret"].astype(np.float64), buf["value"]
    adv = np.zeros(len(buf))
    nxt_v, gae = 0.0, 0.0
    for i in range(len(buf) - 1, -1, -1):
        if i == len(buf) - 1 or ep[i + 1] != ep[i]:
            nxt_v, gae = 0.0, 0.0
        delta = rew[i] + gamma * nxt_v - val[i]
        gae = delta + gamma * lam * gae
        adv[i] = gae
        nxt_v = val[i]
    buf["adv"][:] = adv


def ppo_update(
    model: ActorCritic,
    opt: torch.optim.Optimizer,
    buf: StateBuffer,
    run: Run,
    rng: np.random.Generator,
) -> dict[str, float]:
    cfg = run.cfg
    mean, std = run.state["ret_mean"], run.state["ret_std"]
    # values were predicted normalised: bring them to reward units for GAE
    buf["value"][:] = buf["value"] * std + mean
    _gae(buf, cfg.gamma, cfg.gae_lambda)
    returns = buf["adv"] + buf["value"]
    ep = buf["episode"]
    _, per_episode = np.unique(ep, return_inverse=True)
    rewards = np.bincount(per_episode, weights=buf["ret"].astype(np.float64))
    episode_return = float(rewards.mean()) if len(rewards) else 0.0  # summed raw rewards
    # return normalisation: a slow running estimate (from scratch: the first batch's)
    keep = 0.0 if run.state.pop("ret_fresh", False) else 0.9
    run.state["ret_mean"] = mean = keep * mean + (1 - keep) * float(returns.mean())
    run.state["ret_std"] = std = keep * std + (1 - keep) * float(returns.std() + 1e-6)
    buf["ret"][:] = (returns - mean) / std
    adv_all = buf["adv"]
    buf["adv"][:] = (adv_all - adv_all.mean()) / (adv_all.std() + 1e-8)
    stats = {
        "ret": episode_return,
        "policy_loss": 0.0,
        "value_loss": 0.0,
        "entropy": 0.0,
        "clip_frac": 0.0,
        "approx_kl": 0.0,
    }
    n = 0
    model.train()
    for _ in range(cfg.epochs):
        for idx in buf.buckets(cfg.minibatch, rng):
            logp, action, value = _forward(model, buf, idx)
            new = action_log_prob(logp, action)
            old = buf.extra("logp", idx)
            adv = buf.extra("adv", idx)
            ratio = (new - old).exp()
            pg = -torch.min(ratio * adv, ratio.clamp(1 - cfg.clip, 1 + cfg.clip) * adv).mean()
            v_loss = ((value - buf.extra("ret", idx)) ** 2).mean()
            ent = entropy(logp).mean()
            loss = pg + cfg.vf_coef * v_loss - cfg.ent_coef * ent
            opt.zero_grad()
            loss.backward()
            nn.utils.clip_grad_norm_(model.parameters(), cfg.max_grad_norm)
            opt.step()
            with torch.no_grad():
                stats["policy_loss"] += float(pg)
                stats["value_loss"] += float(v_loss)
                stats["entropy"] += float(ent)
                stats["clip_frac"] += float(((ratio - 1).abs() > cfg.clip).float().mean())
                stats["approx_kl"] += float((old - new).mean())
            n += 1
    model.eval()
    out = {k: v / max(n, 1) for k, v in stats.items()}
    out["ret"] = episode_return
    return out


def _lr(cfg: TrainConfig, update: int) -> float:
    f = min(update / max(cfg.lr_decay_updates, 1), 1.0)
    return cfg.lr + f * (cfg.lr_final - cfg.lr)


# -- the run -----------------------------------------------------------------------------------


def train(cfg: TrainConfig, *, on_eval: Callable[[dict[str, Any]], None] | None = None) -> Path:
    """Run (or resume) training; returns the final checkpoint's path (without suffix)."""
    torch.manual_seed(cfg.seed)
    torch.set_num_threads(cfg.threads)
    run = Run(cfg)
    rng = np.random.default_rng([cfg.seed, run.state["bc_epoch"], run.state["ppo_update"]])
    mcfg = cfg.model_config()
    model = ActorCritic(mcfg)
    latest = run.dir / "latest"
    if cfg.resume and latest.with_suffix(".safetensors").exists():
        model, _ = load_checkpoint(latest)
    elif cfg.init:
        model, meta = load_checkpoint(cfg.init)
        run.state.update(
            phase="ppo", ret_mean=meta.get("ret_mean", 0.0), ret_std=meta.get("ret_std", 1.0)
        )
    ex = Executor(cfg.workers, cfg.ray)
    try:
        st = run.state
        if st["phase"] == "demos" and cfg.demos == 0:
            # PPO from scratch: no demonstrations, so no BC or DAgger either; the return
            # normalisation starts from the first batch instead of the demonstrations' returns
            st.update(phase="ppo", ret_fresh=True)
            run.save_state()
        if st["phase"] == "demos":
            demos = collect_demos(run, ex)
            st["phase"] = "bc"
            run.record(
                phase="demos",
                episodes=len(demos),
                expert_vs_greedy_plus=float(np.mean([d.makespan / d.base_makespan for d in demos])),
            )
            run.save_state()
        imitation: StateBuffer | None = None
        if st["phase"] in ("bc", "dagger"):
            imitation = _imitation_data(run, mcfg, ex)
        if st["phase"] == "bc":
            opt = torch.optim.Adam(model.parameters(), lr=cfg.bc_lr)
            if cfg.resume and st["bc_epoch"]:
                _load_optimizer(run.dir / "optim.safetensors", opt)
            assert imitation is not None
            while st["bc_epoch"] < cfg.bc_epochs:
                stats = imitation_epoch(
                    model,
                    opt,
                    imitation,
                    run,
                    rng,
                    f"BC epoch {st['bc_epoch'] + 1}/{cfg.bc_epochs}",
                )
                st["bc_epoch"] += 1
                _round_done(run, model, opt, ex, stats, phase="bc", epoch=st["bc_epoch"])
            _phase_done(run, model, opt, done="bc", next_phase="dagger")
        if st["phase"] == "dagger":
            assert imitation is not None
            opt = torch.optim.Adam(model.parameters(), lr=cfg.bc_lr * 0.3)
            while st["dagger_round"] < cfg.dagger_rounds:
                rnd = st["dagger_round"]
                labels = _dagger_round(model, run, ex, rnd)
                imitation.extend(labels)
                np.savez(run.dir / "dagger_states.npz", **_dagger_only(imitation))  # type: ignore[arg-type]
                for e in range(cfg.dagger_epochs):
                    stats = imitation_epoch(
                        model, opt, imitation, run, rng, f"DAgger {rnd + 1} epoch {e + 1}"
                    )
                st["dagger_round"] += 1
                stats["labels"] = len(labels)
                _round_done(run, model, None, ex, stats, phase="dagger", round=st["dagger_round"])
            _phase_done(run, model, None, done="dagger", next_phase="ppo")
        if st["phase"] == "ppo":
            opt = torch.optim.Adam(model.parameters(), lr=cfg.lr)
            if cfg.resume and st["ppo_update"]:
                _load_optimizer(run.dir / "optim.safetensors", opt)
            bar = None
            if cfg.ppo_updates:
                bar = _progress(cfg.ppo_updates, "PPO", unit="update", initial=st["ppo_update"])
            while st["ppo_update"] < cfg.ppo_updates:
                u = st["ppo_update"]
                for g in opt.param_groups:
                    g["lr"] = _lr(cfg, u)
                buf, results, steps = _ppo_rollouts(model, run, ex, u)
                stats = ppo_update(model, opt, buf, run, rng)
                st["ppo_update"] += 1
                st["env_steps"] += steps
                stats.update(
                    lr=_lr(cfg, u),
                    transitions=len(buf),
                    makespan=float(np.mean([r["makespan"] for r in results])),
                    success=float(np.mean([r["success"] for r in results])),
                )
                if (
                    st["ppo_update"] % cfg.checkpoint_every == 0
                    or st["ppo_update"] == cfg.ppo_updates
                ):
                    stats.update(evaluate(model, run, ex))
                    run.checkpoint(model, opt)
                    if on_eval is not None:
                        on_eval(stats)
                run.record(phase="ppo", update=st["ppo_update"], env_steps=st["env_steps"], **stats)
                if bar is not None:
                    bar.update()
                    bar.set_postfix(makespan=f"{stats['makespan']:.2f}")
            if bar is not None:
                bar.close()
            st["phase"] = "search"
            run.checkpoint(model, opt)
        if st["phase"] == "search":
            if cfg.search_generations and cfg.hint != "none":  # no hints: a scorer changes nothing
                model = _search_scorer(model, run, ex)
            st["phase"] = "done"
            run.checkpoint(model, None)
        return latest
    finally:
        ex.close()
        run.save_state()
        run.close()


def _round_done(
    run: Run,
    model: ActorCritic,
    opt: torch.optim.Optimizer | None,
    ex: Executor,
    stats: dict[str, Any],
    **where: Any,
) -> None:
    """After a BC epoch or DAgger round: validate, log, checkpoint, say so."""
    stats.update(evaluate(model, run, ex))
    run.record(**where, **stats)
    run.checkpoint(model, opt)
    _say(run, where["phase"], stats)


def _phase_done(
    run: Run, model: ActorCritic, opt: torch.optim.Optimizer | None, *, done: str, next_phase: str
) -> None:
    """Move on to the next phase, keeping the network as ``after_<done>``."""
    import shutil

    run.state["phase"] = next_phase
    run.checkpoint(model, opt)
    for suffix in (".safetensors", ".json"):
        shutil.copyfile(
            (run.dir / "latest").with_suffix(suffix),
            (run.dir / f"after_{done}").with_suffix(suffix),
        )


def _say(run: Run, phase: str, stats: dict[str, Any]) -> None:
    shown = ", ".join(f"{k} {v:.4g}" for k, v in stats.items() if isinstance(v, float | int))
    print(f"[{run.wall:7.0f} s] {phase}: {shown}", file=sys.stderr, flush=True)


def _imitation_data(run: Run, mcfg: ModelConfig, ex: Executor) -> StateBuffer:
    """The demonstrations' states (cached in ``bc_states.npz``) plus any DAgger labels."""
    cfg = run.cfg
    cache = run.dir / "bc_states.npz"
    if cache.exists():
        with np.load(cache) as z:
            buf = StateBuffer.from_arrays(mcfg, {k: z[k] for k in z.files})
    else:
        seeds = _demo_seeds(cfg)
        wanted = set(seeds)
        demos = [d for d in load_demonstrations(run.dir / "demos.jsonl") if d.seed in wanted]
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
        bar = _progress(len(tasks), "expert labels (demonstrations)")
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


def _dagger_only(buf: StateBuffer) -> dict[str, np.ndarray]:
    keep = buf["episode"] < 0
    return {k: v[keep] for k, v in buf.arrays().items()}


def dagger_tasks(
    model: ActorCritic,
    seeds: Sequence[int],
    *,
    shaping: float,
    fraction: float,
    tier: str | None,
    first_seed: int = 0,
    label_from: float = 0.0,
) -> list[dict[str, Any]]:
    """One :func:`play_task` per instance: the network plays it greedily and the expert labels
    ``fraction`` of its choice states (a DAgger round's work); with ``label_from`` > 0, only
    of those made once that share of the demand has been delivered."""
    if not 0 <= label_from < 1:
        raise ValueError(f"dagger_tasks: label_from must be in [0, 1), got {label_from!r}")
    w, m = _weights(model), model.cfg.to_dict()
    return [
        {
            "kind": "play",
            "mode": "dagger",
            "weights": w,
            "model": m,
            "seed": first_seed + i,
            "instances": [s],
            "shaping": shaping,
            "fraction": fraction,
            "tier": tier,
            "label_from": label_from,
        }
        for i, s in enumerate(seeds)
    ]


def _dagger_round(model: ActorCritic, run: Run, ex: Executor, rnd: int) -> StateBuffer:
    cfg = run.cfg
    seeds = training_seeds(DAGGER_SEEDS + 10_000 * cfg.seed + 1_000 * rnd, cfg.dagger_episodes)
    tasks = dagger_tasks(
        model,
        seeds,
        shaping=cfg.shaping,
        fraction=cfg.dagger_fraction,
        tier=cfg.tier,
        first_seed=1000 * rnd,
    )
    out = StateBuffer(model.cfg, capacity=4096)
    bar = _progress(len(tasks), f"DAgger {rnd + 1} (expert labels)")
    for res in ex.map(tasks):
        part = StateBuffer.from_arrays(model.cfg, res["states"])
        part["episode"][:] = -1  # labels only: no returns to regress
        out.extend(part)
        bar.update()
    bar.close()
    return out


def _ppo_rollouts(
    model: ActorCritic, run: Run, ex: Executor, update: int
) -> tuple[StateBuffer, list[dict[str, Any]], int]:
    cfg = run.cfg
    w, m = _weights(model), model.cfg.to_dict()
    base = PPO_SEEDS + 100_000 * cfg.seed + 1_000 * update
    tasks = [
        {
            "kind": "play",
            "mode": "ppo",
            "weights": w,
            "model": m,
            "seed": cfg.seed * 1_000_003 + 97 * update + i,
            "instances": training_seeds(base + 100 * i, 100),
            "shaping": cfg.shaping,
            "min_states": cfg.ppo_steps,
            "tier": cfg.tier,
        }
        for i in range(cfg.workers)
    ]
    buf = StateBuffer(model.cfg, capacity=cfg.ppo_steps * cfg.workers + 4096)
    results: list[dict[str, Any]] = []
    steps = 0
    offset = 0
    for res in ex.map(tasks):
        part = StateBuffer.from_arrays(model.cfg, res["states"])
        part["episode"][:] += offset
        offset += 1000
        buf.extend(part)
        results.extend(res["results"])
        steps += res["steps"]
    return buf, results, steps


def _scorer_makespans(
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


def _search_scorer(model: ActorCritic, run: Run, ex: Executor) -> ActorCritic:
    """Phase 5: the cross-entropy search over the hint scorer's constants (resumable per
    generation); returns the network with the constants validation picked."""
    cfg, st = run.cfg, run.state
    n = len(SEARCHED)
    srch = st.setdefault(
        "search", {"generation": 0, "mean": [0.0] * n, "std": [cfg.search_std] * n, "track": []}
    )
    if len(srch["mean"]) != n:
        raise ValueError(
            f"{run.dir}/state.json holds a scorer search over {len(srch['mean'])} constants, "
            f"this version searches {n} ({', '.join(SEARCHED)}): start the search in a new "
            "--run-dir (--init the checkpoint to search from)"
        )
    mean, std = np.array(srch["mean"]), np.array(srch["std"])
    bar = _progress(cfg.search_generations, "scorer search", unit="gen", initial=srch["generation"])
    while srch["generation"] < cfg.search_generations:
        g = srch["generation"]
        rng = np.random.default_rng([cfg.seed, SEARCH_SEEDS, g])
        seeds = training_seeds(SEARCH_SEEDS + g * cfg.search_instances, cfg.search_instances)
        cands = propose(mean, std, pairs=cfg.search_pairs, rng=rng)
        spans = _scorer_makespans(ex, cands, seeds, cfg.tier)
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
    spans = _scorer_makespans(ex, picks, seeds, cfg.tier)
    ratios = (spans / spans[0]).mean(axis=1)
    best = int(np.argmin(ratios))
    constants = constants_of(picks[best]) if best else {}
    srch.update(valid_ratios=ratios.tolist(), picked=best, constants=constants)
    mcfg = dataclasses.replace(model.cfg, scorer=tuple(constants.items()))
    tuned = ActorCritic(mcfg)
    tuned.load_state_dict(model.state_dict())
    stats = {"scorer_valid_ratio": float(ratios[best]), **evaluate(tuned.eval(), run, ex)}
    run.record(phase="search", picked=best, **stats)
    _say(run, "scorer search", stats)
    return tuned.eval()


def main(argv: Sequence[str] | None = None) -> int:
    cfg = TrainConfig.from_argv(argv)
    path = train(cfg)
    print(f"checkpoint: {path}.safetensors (+ .json)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
