"""The trained ALIS-WC policy: checkpoints, decisions and episodes.

A checkpoint is two files side by side: ``NAME.safetensors`` (the weights, read without pickle)
and ``NAME.json`` (the :class:`~robosched.aliswc.model.ModelConfig`, the training configuration
and what the run measured). The checkpoint that ships with the package
(:data:`DEFAULT_CHECKPOINT`) is what ``robosched run --method aliswc`` uses.

Only decisions with a choice reach the network: a robot with a single allowed action takes it
(most UNLOADs, for instance), which is also what the training data holds.
"""

from __future__ import annotations

import json
import os
import time
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import torch

from robosched.aliswc.data import obs_batch
from robosched.aliswc.hints import action_hints
from robosched.aliswc.model import (
    ActorCritic,
    ModelConfig,
    join_action,
    masked_log_probs,
)
from robosched.errors import RoboschedError
from robosched.instance import Instance
from robosched.sim import EpisodeResult, Params

__all__ = [
    "DEFAULT_CHECKPOINT",
    "AliswcPolicy",
    "CheckpointError",
    "load_checkpoint",
    "save_checkpoint",
    "with_hint",
]

#: The shipped checkpoint (without suffix): ``aliswc.safetensors`` and ``aliswc.json``.
DEFAULT_CHECKPOINT = Path(__file__).with_name("weights") / "aliswc"


class CheckpointError(RoboschedError):
    """A checkpoint is missing or does not fit the network."""


def _stem(path: str | os.PathLike[str]) -> Path:
    p = Path(path)
    return p.with_suffix("") if p.suffix in (".safetensors", ".json") else p


def save_checkpoint(
    path: str | os.PathLike[str], model: ActorCritic, meta: dict[str, Any] | None = None
) -> Path:
    """Write ``PATH.safetensors`` and ``PATH.json`` (atomically: a kill leaves the old pair)."""
    from safetensors.torch import save_file

    stem = _stem(path)
    stem.parent.mkdir(parents=True, exist_ok=True)
    state = {k: v.detach().contiguous() for k, v in model.state_dict().items()}
    # temporaries beside the pair (".tmp" then with_suffix would name the final files)
    tmp_weights = stem.with_name(stem.name + ".tmp.safetensors")
    tmp_meta = stem.with_name(stem.name + ".tmp.json")
    save_file(state, str(tmp_weights))
    info = {"model": model.cfg.to_dict(), **(meta or {})}
    tmp_meta.write_text(json.dumps(info, indent=1, sort_keys=True) + "\n")
    os.replace(tmp_weights, stem.with_suffix(".safetensors"))
    os.replace(tmp_meta, stem.with_suffix(".json"))
    return stem


def load_checkpoint(path: str | os.PathLike[str]) -> tuple[ActorCritic, dict[str, Any]]:
    """The network of a checkpoint (in eval mode) and its JSON metadata."""
    from safetensors.torch import load_file

    stem = _stem(path)
    weights, meta_file = stem.with_suffix(".safetensors"), stem.with_suffix(".json")
    for f in (weights, meta_file):
        if not f.exists():
            raise CheckpointError(
                f"checkpoint file {f} is missing: a checkpoint is NAME.safetensors plus "
                "NAME.json (train one with python -m robosched.aliswc.train)"
            )
    meta = json.loads(meta_file.read_text())
    try:
        cfg = ModelConfig.from_dict(meta["model"])
        model = ActorCritic(cfg)
        model.load_state_dict(load_file(str(weights)))
    except (KeyError, ValueError, RuntimeError) as err:
        raise CheckpointError(f"checkpoint {stem} does not fit the network: {err}") from err
    model.eval()
    return model, meta


def with_hint(
    env: Any,
    obs: dict[str, np.ndarray],
    kind: str = "rank",
    *,
    scorer: Sequence[tuple[str, float]] = (),
) -> dict[str, np.ndarray]:
    """``obs`` of ``env`` (a :class:`~robosched.env.RoboschedEnv`) with the ``"hint"`` of the
    decision it shows (:func:`robosched.aliswc.hints.action_hints`; ``scorer``: the hint
    scorer's constants, a checkpoint's ``ModelConfig.scorer``)."""
    obs["hint"] = action_hints(
        env.sim,
        env.robot,
        env.sim.mask,
        max_depots=env.max_depots,
        max_tasks=env.max_tasks,
        kind=kind,
        scorer=scorer,
    )
    return obs


class AliswcPolicy:
    """Decisions of a trained network (greedy: the most likely allowed action, or sampled).

    Args:
        model: the network (:func:`load_checkpoint`); default: the shipped checkpoint.
        greedy: take the most likely action; False samples (with ``seed``).
        threads: torch threads for inference (1: the latency the docs quote).
        deviate: greedy decisions only: greedy+'s own first choice counts with its probability
            times this factor against the other hinted candidates (below 1: leave greedy+ more
            readily; 1: plain argmax). Chosen on validation instances, never on tier seeds.
    """

    def __init__(
        self,
        model: ActorCritic | None = None,
        *,
        greedy: bool = True,
        seed: int = 0,
        threads: int | None = 1,
        deviate: float = 1.0,
    ) -> None:
        if model is None:
            model, _ = load_checkpoint(DEFAULT_CHECKPOINT)
        self.model = model.eval()
        self.cfg = model.cfg
        self.greedy = greedy
        self.threads = threads
        if not deviate > 0:
            raise ValueError(f"AliswcPolicy: deviate must be > 0, got {deviate!r}")
        self.deviate = float(deviate)
        self._gen = torch.Generator().manual_seed(int(seed))

    def decide(self, obs: dict[str, np.ndarray]) -> tuple[int, float, float]:
        """``(flat action, its log-probability, the value)`` for one observation with a choice
        (and its ``"hint"``: :func:`with_hint`)."""
        b = obs_batch(obs, self.cfg)
        with torch.inference_mode():
            logits = self.model(*b.inputs())
            lop, ldest, lcargo = masked_log_probs(logits[:3], b.mask)
            value = float(logits[3][0])
            if self.greedy:
                op = int(lop[0].argmax())
                dest, cargo = int(ldest[0].argmax()), int(lcargo[0].argmax())
            else:
                op = int(torch.multinomial(lop[0].exp(), 1, generator=self._gen))
                dest = int(torch.multinomial(ldest[0].exp(), 1, generator=self._gen))
                cargo = int(torch.multinomial(lcargo[0].exp(), 1, generator=self._gen))
        logp = float(lop[0, op]) + (float(ldest[0, dest]) if op == 0 else 0.0)
        logp += float(lcargo[0, cargo]) if op == 1 else 0.0
        action = join_action(op, dest, cargo, self.cfg)
        if self.greedy and self.deviate != 1.0:
            action, logp = self._reweigh(obs["hint"], (lop, ldest, lcargo), action, logp)
        return action, logp, value

    def _reweigh(
        self, hint: np.ndarray, logps: tuple[torch.Tensor, ...], action: int, logp: float
    ) -> tuple[int, float]:
        """The hinted candidate with the best probability, greedy+'s first choice weighed by
        ``deviate``; the argmax ``action`` if it is not a hinted candidate."""
        cfg = self.cfg
        lop, ldest, lcargo = logps
        n, k, d = cfg.max_nodes, cfg.num_types, cfg.max_depots
        t = ldest.shape[1] - d  # task rows of the cut layout
        best, best_score = action, -np.inf
        for a in np.flatnonzero(hint > 0).tolist():
            if a < n:
                if a >= d + t:
                    continue
                lp = float(lop[0, 0] + ldest[0, a])
            elif a < n + k:
                lp = float(lop[0, 1] + lcargo[0, a - n])
            else:
                lp = float(lop[0, 2])
            score = lp + (np.log(self.deviate) if hint[a] >= 1.0 else 0.0)
            if score > best_score:
                best, best_score, logp = a, score, lp
        return best, logp

    def play(
        self,
        instance: Instance,
        *,
        params: Params | None = None,
        seed: int | None = None,
        record: bool = False,
    ) -> EpisodeResult:
        """One episode on ``instance``; ``solve_time`` is the episode's wall time."""
        from robosched.env import RoboschedEnv

        env = self.make_env(instance, params, skip_forced=True)
        start = time.perf_counter()
        with _threads(self.threads):
            obs, _ = env.reset(options={"instance": instance, "order_seed": seed, "record": record})
            done = False
            while not done:
                mask = obs["action_mask"]
                if mask.sum() == 1:
                    action = int(np.flatnonzero(mask)[0])
                else:
                    action = self.decide(
                        with_hint(env, obs, self.cfg.hint, scorer=self.cfg.scorer)
                    )[0]
                obs, _, done, _, _ = env.step(action)
        assert isinstance(env, RoboschedEnv)
        return replace(env.sim.result(), solve_time=time.perf_counter() - start)

    def make_env(
        self, instance: Instance | None, params: Params | None = None, *, skip_forced: bool = False
    ) -> Any:
        """A :class:`~robosched.env.RoboschedEnv` with this network's padding (``skip_forced``:
        decisions without a choice are applied inside the env, as :meth:`play` does)."""
        from robosched.env import RoboschedEnv

        c = self.cfg
        kw: dict[str, Any] = {
            "max_robots": c.max_robots,
            "max_depots": c.max_depots,
            "max_tasks": c.max_tasks,
            "invalid_action": "raise",
            "skip_forced": skip_forced,
        }
        if params is not None:
            kw["params"] = params
        if instance is not None:
            need = (instance.num_agents, instance.num_depots, instance.num_tasks)
            if need[0] > c.max_robots or need[1] > c.max_depots or need[2] > c.max_tasks:
                raise CheckpointError(
                    f"the instance has {need[0]} robots, {need[1]} depots and {need[2]} tasks; "
                    f"this network reads at most {c.max_robots}, {c.max_depots} and "
                    f"{c.max_tasks} (its padding): retrain with a larger padding"
                )
        return RoboschedEnv(**kw)


class _threads:
    """Temporarily set torch's intra-op threads."""

    def __init__(self, n: int | None) -> None:
        self.n = n
        self.old = 0

    def __enter__(self) -> None:
        self.old = torch.get_num_threads()
        if self.n:
            torch.set_num_threads(self.n)

    def __exit__(self, *exc: object) -> None:
        torch.set_num_threads(self.old)
