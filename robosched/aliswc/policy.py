"""The trained ALIS-WC policy: checkpoints, decisions and episodes.

A checkpoint is two files side by side: ``NAME.safetensors`` (the weights, read without pickle)
and ``NAME.json`` (the :class:`~robosched.aliswc.model.ModelConfig`, the training configuration
and what the run measured). Two ship with the package: :data:`DEFAULT_CHECKPOINT`, the network
deciding alone (``robosched run --method aliswc``), and :data:`HINTED_CHECKPOINT`, which reads
greedy+'s ranking (``--method aliswc-hinted``).

Only decisions with a choice reach the network: a robot with a single allowed action takes it
(most UNLOADs, for instance), which is also what the training data holds.

Greedy decisions run the numpy copy of the network (:mod:`robosched.aliswc.infer`), so playing a
checkpoint needs no torch: :func:`load_network` reads one with numpy, and importing this module
does not import torch. Sampled decisions (``greedy=False``, which PPO's rollouts use) run the
torch network itself, so a training run draws the same actions from its seed as before.
"""

from __future__ import annotations

import contextlib
import json
import os
import time
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from robosched.aliswc.config import ModelConfig, join_action
from robosched.aliswc.hints import action_hints
from robosched.aliswc.infer import (
    NumpyActorCritic,
    masked_log_softmax,
    observation,
    weight_shapes,
)
from robosched.errors import RoboschedError
from robosched.instance import Instance
from robosched.sim import EpisodeResult, Params

if TYPE_CHECKING:
    from robosched.aliswc.model import ActorCritic

__all__ = [
    "DEFAULT_CHECKPOINT",
    "HINTED_CHECKPOINT",
    "AliswcPolicy",
    "CheckpointError",
    "load_checkpoint",
    "load_network",
    "save_checkpoint",
    "with_hint",
]

#: The shipped checkpoint (without suffix): ``aliswc.safetensors`` and ``aliswc.json``, the
#: network deciding alone (``ModelConfig.hint`` ``"none"``; ``--method aliswc``).
DEFAULT_CHECKPOINT = Path(__file__).with_name("weights") / "aliswc"
#: The shipped hinted checkpoint: the network reads greedy+'s ranking by its searched scorer
#: (``ModelConfig.hint`` ``"rank"``; ``--method aliswc-hinted``).
HINTED_CHECKPOINT = Path(__file__).with_name("weights") / "aliswc_hinted"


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


def _checkpoint_files(path: str | os.PathLike[str]) -> tuple[Path, dict[str, Any]]:
    """A checkpoint's weights file and its JSON metadata (both checked to exist)."""
    stem = _stem(path)
    weights, meta_file = stem.with_suffix(".safetensors"), stem.with_suffix(".json")
    for f in (weights, meta_file):
        if not f.exists():
            raise CheckpointError(
                f"checkpoint file {f} is missing: a checkpoint is NAME.safetensors plus "
                "NAME.json (train one with python -m robosched.aliswc.train)"
            )
    return weights, json.loads(meta_file.read_text())


def load_checkpoint(path: str | os.PathLike[str]) -> tuple[ActorCritic, dict[str, Any]]:
    """The torch network of a checkpoint (in eval mode) and its JSON metadata."""
    from safetensors.torch import load_file

    from robosched.aliswc.model import ActorCritic

    weights, meta = _checkpoint_files(path)
    try:
        cfg = ModelConfig.from_dict(meta["model"])
        model = ActorCritic(cfg)
        model.load_state_dict(load_file(str(weights)))
    except (KeyError, ValueError, RuntimeError) as err:
        raise CheckpointError(f"checkpoint {_stem(path)} does not fit the network: {err}") from err
    model.eval()
    return model, meta


def load_network(path: str | os.PathLike[str]) -> tuple[NumpyActorCritic, dict[str, Any]]:
    """The numpy network of a checkpoint (:mod:`robosched.aliswc.infer`; no torch needed) and
    its JSON metadata."""
    from safetensors.numpy import load_file

    weights, meta = _checkpoint_files(path)
    try:
        cfg = ModelConfig.from_dict(meta["model"])
        arrays = load_file(str(weights))
        want = weight_shapes(cfg)
        got = {k: tuple(v.shape) for k, v in arrays.items()}
        if got != want:
            wrong = sorted(k for k in set(want) | set(got) if want.get(k) != got.get(k))
            raise ValueError(f"weights missing, extra or of another shape: {wrong[:5]}")
        net = NumpyActorCritic(arrays, cfg)
    except (KeyError, ValueError) as err:
        raise CheckpointError(f"checkpoint {_stem(path)} does not fit the network: {err}") from err
    return net, meta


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
        model: the network: a :class:`~robosched.aliswc.infer.NumpyActorCritic`
            (:func:`load_network`) or a torch ``ActorCritic`` (:func:`load_checkpoint`, needed
            to sample); default: the shipped checkpoint, read with numpy.
        greedy: take the most likely action (in numpy, on a copy of the weights made now);
            False samples with the torch network (with ``seed``).
        threads: BLAS (and, to sample, torch) threads for inference (1: the latency the docs
            quote; None: leave them as they are).
        deviate: greedy decisions only: greedy+'s own first choice counts with its probability
            times this factor against the other hinted candidates (below 1: leave greedy+ more
            readily; 1: plain argmax). Chosen on validation instances, never on tier seeds.
    """

    def __init__(
        self,
        model: ActorCritic | NumpyActorCritic | None = None,
        *,
        greedy: bool = True,
        seed: int = 0,
        threads: int | None = 1,
        deviate: float = 1.0,
    ) -> None:
        if not deviate > 0:
            raise ValueError(f"AliswcPolicy: deviate must be > 0, got {deviate!r}")
        if threads is not None and (isinstance(threads, bool) or not threads >= 1):
            raise ValueError(f"AliswcPolicy: threads must be None or >= 1, got {threads!r}")
        if model is None:
            model, _ = load_network(DEFAULT_CHECKPOINT)
        self.model: ActorCritic | None = None
        if isinstance(model, NumpyActorCritic):
            if not greedy:
                raise ValueError(
                    "AliswcPolicy: sampling (greedy=False) runs the torch network; pass the "
                    "ActorCritic of load_checkpoint instead of a NumpyActorCritic"
                )
            self.net = model
        else:
            import torch

            self.model = model.eval()
            self.net = NumpyActorCritic.from_model(model)
            self._gen = torch.Generator().manual_seed(int(seed))
        self.cfg = self.net.cfg
        self.greedy = greedy
        self.threads = threads
        self.deviate = float(deviate)
        self._blas: Any = None

    def decide(self, obs: dict[str, np.ndarray]) -> tuple[int, float, float]:
        """``(flat action, its log-probability, the value)`` for one observation with a choice
        (and its ``"hint"``: :func:`with_hint`)."""
        if not self.greedy:
            return self._sample(obs)
        o = observation(obs, self.cfg)
        with self._limit():
            op_l, dest_l, cargo_l, value = self.net.forward(o)
        lop = masked_log_softmax(op_l, o.op_mask)
        ldest = masked_log_softmax(dest_l, o.dest_mask)
        lcargo = masked_log_softmax(cargo_l, o.cargo_mask)
        op, dest, cargo = int(lop.argmax()), int(ldest.argmax()), int(lcargo.argmax())
        logp = _joint_logp((lop, ldest, lcargo), op, dest, cargo)
        action = join_action(op, dest, cargo, self.cfg)
        if self.deviate != 1.0:
            action, logp = self._reweigh(o.hint, (lop, ldest, lcargo), action, logp)
        return action, logp, value

    def _limit(self) -> Any:
        """BLAS limited to ``threads`` (a threadpoolctl controller, made on first use)."""
        if self.threads is None:
            return contextlib.nullcontext()
        if self._blas is None:
            from threadpoolctl import ThreadpoolController

            self._blas = ThreadpoolController()
        return self._blas.limit(limits=self.threads, user_api="blas")

    def _sample(self, obs: dict[str, np.ndarray]) -> tuple[int, float, float]:
        """A sampled decision of the torch network (PPO's rollouts)."""
        import torch

        from robosched.aliswc.data import obs_batch
        from robosched.aliswc.model import masked_log_probs

        assert self.model is not None  # __init__ refuses to sample without it
        b = obs_batch(obs, self.cfg)
        with torch.inference_mode():
            logits = self.model(*b.inputs())
            lop, ldest, lcargo = masked_log_probs(logits[:3], b.mask)
            value = float(logits[3][0])
            op = int(torch.multinomial(lop[0].exp(), 1, generator=self._gen))
            dest = int(torch.multinomial(ldest[0].exp(), 1, generator=self._gen))
            cargo = int(torch.multinomial(lcargo[0].exp(), 1, generator=self._gen))
        logp = _joint_logp((lop[0], ldest[0], lcargo[0]), op, dest, cargo)
        return join_action(op, dest, cargo, self.cfg), logp, value

    def _reweigh(
        self,
        hint: np.ndarray,
        logps: tuple[np.ndarray, np.ndarray, np.ndarray],
        action: int,
        logp: float,
    ) -> tuple[int, float]:
        """The hinted candidate with the best probability, greedy+'s first choice weighed by
        ``deviate``; the argmax ``action`` if it is not a hinted candidate. ``hint`` is in the
        cut layout (:class:`~robosched.aliswc.infer.Observation`); the result is a flat action."""
        cfg = self.cfg
        lop, ldest, lcargo = logps
        k, dn = cfg.num_types, ldest.shape[0]
        best, best_score = action, -np.inf
        for a in np.flatnonzero(hint > 0).tolist():
            if a < dn:
                lp, flat = float(lop[0] + ldest[a]), a
            elif a < dn + k:
                lp, flat = float(lop[1] + lcargo[a - dn]), cfg.max_nodes + a - dn
            else:
                lp, flat = float(lop[2]), cfg.max_nodes + k
            score = lp + (np.log(self.deviate) if hint[a] >= 1.0 else 0.0)
            if score > best_score:
                best, best_score, logp = flat, score, lp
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
        with _torch_threads(self.threads) if not self.greedy else contextlib.nullcontext():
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


def _joint_logp(logps: tuple[Any, Any, Any], op: int, dest: int, cargo: int) -> float:
    """The log-probability of a head choice from the heads' log-probability vectors (numpy
    arrays or torch rows): the operation's, plus the destination's for a MOVE or the cargo
    type's for a LOAD."""
    lop, ldest, lcargo = logps
    out = float(lop[op])
    if op == 0:
        out += float(ldest[dest])
    elif op == 1:
        out += float(lcargo[cargo])
    return out


class _torch_threads:
    """Temporarily set torch's intra-op threads (sampled decisions run the torch network)."""

    def __init__(self, n: int | None) -> None:
        self.n = n
        self.old = 0

    def __enter__(self) -> None:
        import torch

        self.old = torch.get_num_threads()
        if self.n:
            torch.set_num_threads(self.n)

    def __exit__(self, *exc: object) -> None:
        import torch

        torch.set_num_threads(self.old)
