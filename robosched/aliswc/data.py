"""Decision states as arrays, and batches of them as tensors cut to their largest instance.

A :class:`StateBuffer` keeps the observations of :class:`robosched.env.RoboschedEnv` at the
decisions that have a choice (more than one allowed action; the others teach nothing), with the
action taken and per-state extras (return-to-go, log-probability, value, advantage). Row blocks
are stored at the env's padding in float16 (halves the memory; the features are in [-2, 2]).

:meth:`StateBuffer.batch` cuts the robot and task rows to the largest instance in the batch:
the network is set-equivariant and masks padding, so that gives the same outputs faster.
:meth:`StateBuffer.buckets` orders indices by instance size so that batches are homogeneous.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
import torch
from torch import Tensor

from robosched.aliswc.config import ModelConfig
from robosched.aliswc.infer import cut_hint, ego_index
from robosched.aliswc.model import FactoredMask, masked_log_probs, split_action, split_mask

if TYPE_CHECKING:
    from robosched.aliswc.model import ActorCritic

__all__ = [
    "Batch",
    "StateBuffer",
    "ego_index",
    "ego_indices",
    "obs_batch",
    "policy_outputs",
    "vector_batch",
]

#: Scored expert candidates kept per state (greedy+'s top k, the rollout's k).
CANDIDATES = 3
#: The per-state extras a buffer keeps, all float32.
EXTRAS = ("ret", "logp", "value", "adv")


@dataclass(frozen=True, slots=True)
class Batch:
    """Tensors of a batch of states, rows cut to the batch's largest instance."""

    robots: Tensor
    depots: Tensor
    tasks: Tensor
    glob: Tensor
    robot_valid: Tensor
    depot_valid: Tensor
    task_valid: Tensor
    ego: Tensor
    hint: Tensor
    mask: FactoredMask

    def inputs(self) -> tuple[Tensor, ...]:
        return (
            self.robots,
            self.depots,
            self.tasks,
            self.glob,
            self.robot_valid,
            self.depot_valid,
            self.task_valid,
            self.ego,
            self.hint,
        )


def obs_batch(obs: dict[str, np.ndarray], cfg: ModelConfig) -> Batch:
    """One observation (with its ``"hint"``: :func:`robosched.aliswc.hints.action_hints`) as a
    batch of one, cut to its instance's real rows."""
    r = int(obs["robot_valid"].sum())
    t = int(obs["task_valid"].sum())
    f = torch.from_numpy
    return Batch(
        robots=f(obs["robots"][None, :r]),
        depots=f(obs["depots"][None]),
        tasks=f(obs["tasks"][None, :t]),
        glob=f(obs["global"][None]),
        robot_valid=f(obs["robot_valid"][None, :r]),
        depot_valid=f(obs["depot_valid"][None]),
        task_valid=f(obs["task_valid"][None, :t]),
        ego=torch.tensor([ego_index(obs, cfg.num_types)]),
        hint=f(cut_hint(obs["hint"][None].astype(np.float32), cfg, t)),
        mask=split_mask(f(obs["action_mask"][None].astype(bool)), cfg, tasks=t),
    )


def ego_indices(robots: np.ndarray, num_types: int) -> np.ndarray:
    """The deciding robot's row of each observation of a batch (``robots``: ``(B, rows, F)``)."""
    return np.argmax(robots[:, :, 2 * num_types + 10], axis=1)


def vector_batch(
    obs: dict[str, np.ndarray], rows: np.ndarray, hint: np.ndarray, cfg: ModelConfig
) -> Batch:
    """The observations ``rows`` of a :class:`~robosched.env.RoboschedVectorEnv` batch (with
    their ``hint`` rows, the flat layout) as one :class:`Batch` cut to their largest instance:
    row ``j`` gives the network the same input as :func:`obs_batch` of env ``rows[j]``'s
    observation alone."""
    rv, dv, tv = obs["robot_valid"][rows], obs["depot_valid"][rows], obs["task_valid"][rows]
    r, t = int(rv.sum(1).max()), int(tv.sum(1).max())
    robots = obs["robots"][rows, :r]
    f = torch.from_numpy
    return Batch(
        robots=f(np.ascontiguousarray(robots, dtype=np.float32)),
        depots=f(np.ascontiguousarray(obs["depots"][rows], dtype=np.float32)),
        tasks=f(np.ascontiguousarray(obs["tasks"][rows, :t], dtype=np.float32)),
        glob=f(np.ascontiguousarray(obs["global"][rows], dtype=np.float32)),
        robot_valid=f(np.ascontiguousarray(rv[:, :r])),
        depot_valid=f(np.ascontiguousarray(dv)),
        task_valid=f(np.ascontiguousarray(tv[:, :t])),
        ego=f(ego_indices(robots, cfg.num_types).astype(np.int64)),
        hint=f(cut_hint(hint.astype(np.float32), cfg, t)),
        mask=split_mask(f(obs["action_mask"][rows].astype(bool)), cfg, tasks=t),
    )


class StateBuffer:
    """A growable store of decision states (see the module docstring)."""

    def __init__(self, cfg: ModelConfig, capacity: int = 1024) -> None:
        self.cfg = cfg
        self.n = 0
        self._cap = 0
        self._arrays: dict[str, np.ndarray] = {}
        self._grow(max(capacity, 16))

    def _spec(self) -> dict[str, tuple[tuple[int, ...], Any]]:
        c = self.cfg
        spec: dict[str, tuple[tuple[int, ...], Any]] = {
            "robots": ((c.max_robots, c.robot_features), np.float16),
            "depots": ((c.max_depots, c.depot_features), np.float16),
            "tasks": ((c.max_tasks, c.task_features), np.float16),
            "glob": ((c.global_features,), np.float32),
            "rows": ((3,), np.int16),  # robots, depots, tasks of the instance
            "ego": ((), np.int16),
            "mask": ((c.num_actions,), np.bool_),
            "hint": ((c.num_actions,), np.float16),
            # the expert's scored candidates (flat actions, -1 when absent) and each one's
            # regret: its score minus the best candidate's (robosched.aliswc.expert)
            "cand": ((CANDIDATES,), np.int16),
            "regret": ((CANDIDATES,), np.float32),
            "action": ((), np.int16),
            "episode": ((), np.int32),
        }
        for name in EXTRAS:
            spec[name] = ((), np.float32)
        return spec

    def _grow(self, cap: int) -> None:
        new = {k: np.zeros((cap, *shape), dtype) for k, (shape, dtype) in self._spec().items()}
        for k, a in self._arrays.items():
            new[k][: self.n] = a[: self.n]
        self._arrays, self._cap = new, cap

    def __len__(self) -> int:
        return self.n

    def __getitem__(self, name: str) -> np.ndarray:
        """The filled part of array ``name``: a view, so writing into it writes the buffer."""
        return self._arrays[name][: self.n]

    def add(
        self,
        obs: dict[str, np.ndarray],
        action: int,
        episode: int = 0,
        candidates: list[tuple[int, float]] | None = None,
        **extras: float,
    ) -> int:
        """Append a state; returns its index. ``candidates``: the expert's scored flat actions
        (stored as regrets; none: the action alone is the label)."""
        if self.n == self._cap:
            self._grow(2 * self._cap)
        i, a = self.n, self._arrays
        a["robots"][i] = obs["robots"]
        a["depots"][i] = obs["depots"]
        a["tasks"][i] = obs["tasks"]
        a["glob"][i] = obs["global"]
        a["rows"][i] = (obs["robot_valid"].sum(), obs["depot_valid"].sum(), obs["task_valid"].sum())
        a["ego"][i] = ego_index(obs, self.cfg.num_types)
        a["mask"][i] = obs["action_mask"].astype(bool)
        a["hint"][i] = obs["hint"]
        a["action"][i] = action
        a["episode"][i] = episode
        a["cand"][i] = -1
        a["regret"][i] = 0.0
        if candidates:
            best = min(sc for _, sc in candidates)
            for j, (c, sc) in enumerate(candidates[:CANDIDATES]):
                a["cand"][i, j] = c
                a["regret"][i, j] = sc - best
        for k, v in extras.items():
            a[k][i] = v
        self.n += 1
        return i

    def add_rows(
        self,
        obs: dict[str, np.ndarray],
        rows: np.ndarray,
        actions: np.ndarray,
        hint: np.ndarray,
        episode: np.ndarray,
        **extras: np.ndarray,
    ) -> np.ndarray:
        """Append the observations ``rows`` of a vector env's batch ``obs`` (their ``hint``,
        ``actions``, ``episode`` and ``extras`` rows given in the same order); returns their
        indices. No candidates: the action is the label."""
        m = len(rows)
        while self.n + m > self._cap:
            self._grow(2 * self._cap)
        i = np.arange(self.n, self.n + m)
        a = self._arrays
        a["robots"][i] = obs["robots"][rows]
        a["depots"][i] = obs["depots"][rows]
        a["tasks"][i] = obs["tasks"][rows]
        a["glob"][i] = obs["global"][rows]
        a["rows"][i] = np.stack(
            [obs[k][rows].sum(1) for k in ("robot_valid", "depot_valid", "task_valid")], axis=1
        )
        a["ego"][i] = ego_indices(obs["robots"][rows], self.cfg.num_types)
        a["mask"][i] = obs["action_mask"][rows].astype(bool)
        a["hint"][i] = hint
        a["action"][i] = actions
        a["episode"][i] = episode
        a["cand"][i] = -1
        a["regret"][i] = 0.0
        for k, v in extras.items():
            a[k][i] = v
        self.n += m
        return i

    def take(self, idx: np.ndarray) -> StateBuffer:
        """A new buffer of the states ``idx``, in that order."""
        return StateBuffer.from_arrays(
            self.cfg, {k: a[: self.n][idx] for k, a in self._arrays.items()}
        )

    def extend(self, other: StateBuffer) -> None:
        """Append every state of ``other``."""
        need = self.n + other.n
        if need > self._cap:
            self._grow(max(need, 2 * self._cap))
        for k, a in self._arrays.items():
            a[self.n : need] = other._arrays[k][: other.n]
        self.n = need

    def arrays(self) -> dict[str, np.ndarray]:
        """The filled part of every array (for saving)."""
        return {k: a[: self.n] for k, a in self._arrays.items()}

    @classmethod
    def from_arrays(cls, cfg: ModelConfig, arrays: dict[str, np.ndarray]) -> StateBuffer:
        n = len(arrays["action"])
        buf = cls(cfg, capacity=max(n, 16))
        for k, a in arrays.items():
            buf._arrays[k][:n] = a
        buf.n = n
        return buf

    def batch(self, idx: np.ndarray) -> tuple[Batch, tuple[Tensor, Tensor, Tensor]]:
        """The states ``idx`` as a :class:`Batch` and their actions split per head."""
        a = self._arrays
        rows = a["rows"][idx]
        r, t = int(rows[:, 0].max()), int(rows[:, 2].max())
        f = torch.from_numpy
        valid_r = np.arange(r)[None, :] < rows[:, :1]
        valid_d = np.arange(self.cfg.max_depots)[None, :] < rows[:, 1:2]
        valid_t = np.arange(t)[None, :] < rows[:, 2:3]
        batch = Batch(
            robots=f(a["robots"][idx, :r].astype(np.float32)),
            depots=f(a["depots"][idx].astype(np.float32)),
            tasks=f(a["tasks"][idx, :t].astype(np.float32)),
            glob=f(a["glob"][idx]),
            robot_valid=f(valid_r),
            depot_valid=f(valid_d),
            task_valid=f(valid_t),
            ego=f(a["ego"][idx].astype(np.int64)),
            hint=f(cut_hint(a["hint"][idx].astype(np.float32), self.cfg, t)),
            mask=split_mask(f(a["mask"][idx]), self.cfg, tasks=t),
        )
        return batch, split_action(f(a["action"][idx].astype(np.int64)), self.cfg)

    def extra(self, name: str, idx: np.ndarray) -> Tensor:
        return torch.from_numpy(self._arrays[name][idx])

    def buckets(self, batch_size: int, rng: np.random.Generator) -> Iterator[np.ndarray]:
        """Shuffled minibatches of similar instance sizes: indices sorted by (tasks, robots)
        with random tie order, cut into batches, batches shuffled."""
        if self.n == 0:
            return
        rows = self["rows"]
        key = rows[:, 2].astype(np.float64) * 64 + rows[:, 0] + rng.random(self.n)
        order = np.argsort(key)
        chunks = [order[i : i + batch_size] for i in range(0, self.n, batch_size)]
        for j in rng.permutation(len(chunks)):
            yield chunks[j]


_Heads = tuple[Tensor, Tensor, Tensor]


def policy_outputs(
    model: ActorCritic, buf: StateBuffer, idx: np.ndarray
) -> tuple[_Heads, _Heads, Tensor]:
    """The network on the states ``idx`` of ``buf``: the masked log-probabilities of its three
    heads, the actions taken (split per head) and the values."""
    batch, action = buf.batch(idx)
    logits = model(*batch.inputs())
    logp = masked_log_probs(logits[:3], batch.mask)
    return logp, action, logits[3]
