"""ALIS-WC: the learned scheduling policy (attention actor-critic; imitation, DAgger, PPO).

- :mod:`robosched.aliswc.model`: the network and its masked factorised heads.
- :mod:`robosched.aliswc.policy`: checkpoints and :class:`AliswcPolicy` (decisions, episodes).
- :mod:`robosched.aliswc.infer`: the network's forward pass in numpy (decisions without torch).
- :mod:`robosched.aliswc.train`: :func:`~robosched.aliswc.train.train` and
  ``python -m robosched.aliswc.train`` (resumable); one module per phase in
  :mod:`robosched.aliswc.training`.
- :mod:`robosched.aliswc.expert`: rollout demonstrations and scored candidates.
- :mod:`robosched.aliswc.report`: learning curves.
- :mod:`robosched.aliswc.method`: ``robosched run --method aliswc`` (and ``aliswc-hinted``).

Importing this package does not import torch, and playing a checkpoint greedily does not need
it; the names below load their module on first use.
See ``docs/aliswc.md``.
"""

from __future__ import annotations

from typing import Any

__all__ = [
    "DEFAULT_CHECKPOINT",
    "HINTED_CHECKPOINT",
    "ActorCritic",
    "AliswcPolicy",
    "CheckpointError",
    "ModelConfig",
    "NumpyActorCritic",
    "load_checkpoint",
    "load_network",
    "save_checkpoint",
]

_LAZY = {
    "ActorCritic": "robosched.aliswc.model",
    "ModelConfig": "robosched.aliswc.config",
    "NumpyActorCritic": "robosched.aliswc.infer",
    "AliswcPolicy": "robosched.aliswc.policy",
    "CheckpointError": "robosched.aliswc.policy",
    "DEFAULT_CHECKPOINT": "robosched.aliswc.policy",
    "HINTED_CHECKPOINT": "robosched.aliswc.policy",
    "load_checkpoint": "robosched.aliswc.policy",
    "load_network": "robosched.aliswc.policy",
    "save_checkpoint": "robosched.aliswc.policy",
}


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        import importlib

        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'robosched.aliswc' has no attribute {name!r}")
