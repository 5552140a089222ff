"""Batched rollouts: the network decides for every env of a vector env in one forward pass.

:func:`collect` steps a :class:`~robosched.env.RoboschedVectorEnv` (``skip_forced``: every
observation has a choice) and calls the torch network once per step on the rows of all the envs
whose episodes it records. The modes:

- ``"ppo"``: sampled decisions, with their log-probabilities and the values; a state's ``ret``
  is the reward from it to the next choice (the forced decisions' rewards included). Envs start
  recorded episodes while fewer than ``min_states`` states are recorded, and every recorded
  episode is played to its end, so the buffer holds whole episodes (what
  :func:`~robosched.aliswc.training.ppo.gae` reads).
- ``"dagger"``: greedy decisions (the argmax of each head, as
  :class:`~robosched.aliswc.policy.AliswcPolicy` takes them); a ``fraction`` of the choice
  states is stored with the teacher's action as the label (``episode`` -1: no returns).
- ``"teacher"``: the teacher plays (no network); every choice state is stored with its action
  and ``ret`` the return-to-go of its episode (the value head's target): demonstrations.
- ``"eval"``: greedy decisions, only the episodes' results.

The teacher is greedy+ (:class:`~robosched.methods.greedyplus.GreedyPlus`), whose choice at a
state is cheap and reads the env's simulator without stepping it. The rollout expert's labels
continue each candidate to the end from a snapshot, which a vector env's episodes cannot host
(a restore replaces the state the env reads): its DAgger rounds label in worker processes.

In the episode modes (all but ``"ppo"``) the first ``episodes`` episodes started are recorded;
envs whose recorded episode ended step on with their first allowed action, outside the network,
until the last recorded episode ends. States are returned grouped by episode, in time order.
"""

from __future__ import annotations

import time
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import torch

from robosched.aliswc.config import ModelConfig
from robosched.aliswc.data import StateBuffer, vector_batch
from robosched.aliswc.hints import action_hints
from robosched.aliswc.model import (
    ActorCritic,
    action_log_prob,
    join_actions,
    masked_log_probs,
)
from robosched.env import RoboschedVectorEnv
from robosched.generate import tier_seeds
from robosched.methods.greedyplus import GreedyPlus
from robosched.sim import LOAD, MOVE, Action

__all__ = [
    "MODES",
    "Rollouts",
    "collect",
    "flat_action",
    "greedy_actions",
    "make_envs",
    "seed_stream",
]

#: The collection modes (see the module docstring).
MODES = ("ppo", "dagger", "teacher", "eval")


@dataclass(frozen=True, slots=True)
class Rollouts:
    """What :func:`collect` gathered: the stored states (grouped by episode, in time order),
    one result per recorded episode that ended (``seed``, ``success``, ``makespan``,
    ``decisions``), the choice decisions stepped in all envs and the wall time."""

    states: StateBuffer
    results: tuple[dict[str, Any], ...]
    steps: int
    seconds: float


def seed_stream(start: int) -> Iterator[int]:
    """Generator seeds from ``start`` on, skipping the tier seeds, without end (the envs that
    step on after their recorded episode start more episodes than are recorded)."""
    banned = set(tier_seeds())
    s = start
    while True:
        if s not in banned:
            yield s
        s += 1


def make_envs(
    cfg: ModelConfig,
    *,
    envs: int,
    seeds: Any,
    tier: str | None = None,
    ltl: bool = False,
    shaping: float = 10.0,
) -> RoboschedVectorEnv:
    """A vector env with the network's padding that skips forced decisions and draws its
    instances from ``seeds`` (an iterator of generator seeds, endless or long enough), with
    clause sets when ``ltl``."""
    return RoboschedVectorEnv(
        envs,
        tier=tier,
        ltl=ltl,
        shaping=shaping,
        max_robots=cfg.max_robots,
        max_depots=cfg.max_depots,
        max_tasks=cfg.max_tasks,
        invalid_action="raise",
        skip_forced=True,
        copy=False,
        seeds=seeds,
    )


def flat_action(a: Action, depots: int, cfg: ModelConfig) -> int:
    """A simulator action of an instance with ``depots`` depots as a flat index (the env's
    padded layout)."""
    if a.op == MOVE:
        return a.arg if a.arg < depots else cfg.max_depots + a.arg - depots
    if a.op == LOAD:
        return cfg.max_nodes + a.arg
    return cfg.max_nodes + cfg.num_types


def greedy_actions(model: ActorCritic, obs: dict[str, np.ndarray], hint: np.ndarray) -> np.ndarray:
    """The network's greedy flat action for every row of a vector env's observation batch
    (``hint``: the rows' hints, the flat layout), from one forward pass."""
    rows = np.arange(len(obs["action_mask"]))
    with torch.inference_mode():
        act, _, _ = _decide(model, obs, rows, hint, greedy=True, gen=None)
    return act


def _decide(
    model: ActorCritic,
    obs: dict[str, np.ndarray],
    rows: np.ndarray,
    hint: np.ndarray,
    *,
    greedy: bool,
    gen: torch.Generator | None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Flat actions, their log-probabilities and the values of ``rows``: one forward pass."""
    b = vector_batch(obs, rows, hint, model.cfg)
    logits = model(*b.inputs())
    logp = masked_log_probs(logits[:3], b.mask)
    if greedy:
        heads = tuple(lp.argmax(1) for lp in logp)
    else:
        heads = tuple(torch.multinomial(lp.exp(), 1, generator=gen).squeeze(1) for lp in logp)
    op, dest, cargo = heads
    lp = action_log_prob(logp, (op, dest, cargo))
    # a destination index past the depot rows is a task row of the cut layout: the flat
    # layout's task rows start at the same place, so the index is already flat
    flat = join_actions(op, dest, cargo, model.cfg)
    return flat.numpy(), lp.numpy(), logits[3].numpy()


def _hints(envs: RoboschedVectorEnv, rows: np.ndarray, robots: np.ndarray, cfg: ModelConfig) -> Any:
    out = np.zeros((len(rows), cfg.num_actions), np.float32)
    if cfg.hint == "none":
        return out
    sims = envs.sims
    for j, i in enumerate(rows.tolist()):
        sim = sims[i]
        out[j] = action_hints(
            sim,
            int(robots[i]),
            sim.mask,
            max_depots=cfg.max_depots,
            max_tasks=cfg.max_tasks,
            kind=cfg.hint,
            scorer=cfg.scorer,
        )
    return out


def collect(
    model: ActorCritic | None,
    envs: RoboschedVectorEnv,
    *,
    mode: str,
    cfg: ModelConfig | None = None,
    episodes: int | None = None,
    min_states: int | None = None,
    fraction: float = 1.0,
    seed: int = 0,
    teacher: Sequence[tuple[str, float]] = (),
    first_episode: int = 0,
) -> Rollouts:
    """Play ``envs`` in mode ``mode`` (see the module docstring) and gather what it records.

    Args:
        model: the torch network (None in mode ``"teacher"``).
        envs: a vector env of :func:`make_envs` (``skip_forced``, the network's padding); it is
            reset here.
        cfg: the layout (default: the model's); mode ``"teacher"`` without a model needs it.
        episodes: the episodes to record (every mode but ``"ppo"``).
        min_states: mode ``"ppo"``: record episodes until this many states are stored.
        fraction: mode ``"dagger"``: the share of choice states the teacher labels.
        seed: seeds the sampling and the choice of the labelled states.
        teacher: the teacher's greedy+ constants (``GreedyPlus`` keyword arguments; default:
            greedy+ itself).
        first_episode: the number of the first recorded episode (its ``episode`` column).

    Raises:
        ValueError: an unknown mode, or ``episodes`` / ``min_states`` / ``model`` missing or
            given against the mode.
    """
    if mode not in MODES:
        raise ValueError(f"collect: mode must be one of {MODES}, got {mode!r}")
    if (min_states is None) != (mode != "ppo") or (episodes is None) != (mode == "ppo"):
        raise ValueError(
            "collect: give min_states in mode 'ppo' and episodes in every other mode, "
            f"got mode {mode!r}, episodes {episodes!r}, min_states {min_states!r}"
        )
    if (model is None) != (mode == "teacher"):
        raise ValueError(
            f"collect: mode {mode!r} needs a model"
            if model is None
            else "collect: mode 'teacher' plays without a model"
        )
    if cfg is None:
        if model is None:
            raise ValueError("collect: mode 'teacher' without a model needs cfg")
        cfg = model.cfg
    if not 0 < fraction <= 1:
        raise ValueError(f"collect: fraction must be in (0, 1], got {fraction}")
    n = envs.num_envs
    teachers = [GreedyPlus(**dict(teacher)) for _ in range(n)]  # one per env: their caches
    gen = torch.Generator().manual_seed(int(seed))
    rng = np.random.default_rng(seed)
    start = time.perf_counter()
    buf = StateBuffer(cfg, capacity=4096)
    store_ret = mode in ("ppo", "teacher")
    obs, infos = envs.reset()
    recording = np.zeros(n, dtype=bool)
    episode = np.full(n, -1, dtype=np.int64)
    last = np.full(n, -1, dtype=np.int64)  # each env's last stored state (its reward goes there)
    started = 0
    results: list[dict[str, Any]] = []

    def may_start() -> bool:
        if mode == "ppo":
            assert min_states is not None
            return len(buf) < min_states
        assert episodes is not None
        return started < episodes

    for i in range(n):
        if may_start():
            recording[i], episode[i] = True, first_episode + started
            started += 1
    steps = 0
    mask_of = obs["action_mask"]
    was_model = model.training if model is not None else False
    if model is not None:
        model.eval()
    try:
        while recording.any():
            rows = np.flatnonzero(recording)
            actions = np.argmax(mask_of, axis=1)  # the first allowed action (idle envs)
            robots = infos["robot"]
            hint = _hints(envs, rows, robots, cfg)
            extras: dict[str, np.ndarray] = {}
            if mode == "teacher" or mode == "dagger":
                sims = envs.sims
                labels = np.array(
                    [
                        flat_action(
                            teachers[i](sims[i], int(robots[i]), sims[i].mask),
                            sims[i].num_depots,
                            cfg,
                        )
                        for i in rows.tolist()
                    ],
                    dtype=np.int64,
                )
            if mode != "teacher":
                assert model is not None
                with torch.inference_mode():
                    act, logp, value = _decide(
                        model, obs, rows, hint, greedy=mode != "ppo", gen=gen
                    )
                actions[rows] = act
                if mode == "ppo":
                    extras = {"logp": logp, "value": value}
            else:
                actions[rows] = labels
            if mode == "ppo" or mode == "teacher":
                idx = buf.add_rows(obs, rows, actions[rows], hint, episode[rows], **extras)
                last[rows] = idx
            elif mode == "dagger":
                keep = rng.random(len(rows)) < fraction
                if keep.any():
                    buf.add_rows(
                        obs,
                        rows[keep],
                        labels[keep],
                        hint[keep],
                        np.full(int(keep.sum()), -1, dtype=np.int64),
                    )
            obs, rewards, terminated, truncated, infos = envs.step(actions)
            mask_of = obs["action_mask"]
            steps += n
            if store_ret:
                got = recording & (last >= 0)
                buf["ret"][last[got]] += rewards[got].astype(np.float32)
            for i in np.flatnonzero(terminated | truncated).tolist():
                if recording[i]:
                    fin = infos["final_info"]
                    ep = fin["episode"]
                    results.append(
                        {
                            "seed": int(fin["instance_seed"][i]),
                            "success": bool(ep["success"][i]),
                            "makespan": float(ep["makespan"][i]),
                            "decisions": int(ep["decisions"][i]),
                            "episode": int(episode[i]),
                        }
                    )
                last[i] = -1
                recording[i] = may_start()
                if recording[i]:
                    episode[i] = first_episode + started
                    started += 1
                else:
                    episode[i] = -1
    finally:
        if model is not None:
            model.train(was_model)
    order = np.argsort(buf["episode"], kind="stable")
    states = buf.take(order)
    if mode == "teacher":
        _returns_to_go(states)
    return Rollouts(
        states=states,
        results=tuple(results),
        steps=steps,
        seconds=time.perf_counter() - start,
    )


def _returns_to_go(buf: StateBuffer) -> None:
    """Turn each state's reward-to-the-next-choice (``ret``) into its episode's return-to-go
    (the states are grouped by episode, in time order)."""
    ep, ret = buf["episode"], buf["ret"]
    acc = 0.0
    for i in range(len(buf) - 1, -1, -1):
        if i == len(buf) - 1 or ep[i + 1] != ep[i]:
            acc = 0.0
        acc += float(ret[i])
        ret[i] = acc
