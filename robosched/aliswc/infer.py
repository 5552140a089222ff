"""The ALIS-WC network's forward pass for one observation, in numpy: decisions without torch.

Training runs :class:`~robosched.aliswc.model.ActorCritic` in torch on batches. A decision is
one observation, and :class:`NumpyActorCritic` runs the same layers on a float32 copy of the
weights with numpy alone, so that playing a checkpoint (``robosched run --method aliswc``)
needs neither torch nor its import time. It computes what ``ActorCritic.forward`` computes for
a batch of one: the three heads' logits and the value. A test checks that the two agree to 1e-4
on random weights and observations, and that the shipped checkpoint makes the same decisions
through a whole episode either way.

The copy is taken when the network is built (:meth:`NumpyActorCritic.from_model`): after the
torch weights change, build a new one.

>>> from robosched.aliswc.config import ModelConfig
>>> net = NumpyActorCritic.random(ModelConfig(), seed=0)
>>> net.cfg.d_model, len(net.blocks)
(64, 2)
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from robosched.aliswc.config import ModelConfig

if TYPE_CHECKING:
    from robosched.aliswc.model import ActorCritic

__all__ = [
    "NumpyActorCritic",
    "Observation",
    "cut_hint",
    "ego_index",
    "masked_log_softmax",
    "observation",
    "weight_shapes",
]

_NEG = np.float32(-1e9)  # the torch heads' fill value for masked entries
_EPS = np.float32(1e-5)  # nn.LayerNorm's default
_Linear = tuple[np.ndarray, np.ndarray | None]  # (weight transposed: x @ W, bias)


def ego_index(obs: Mapping[str, np.ndarray], num_types: int) -> int:
    """The deciding robot's row in an observation (its ``is_self`` column)."""
    return int(np.argmax(obs["robots"][:, 2 * num_types + 10]))


def cut_hint(hint: np.ndarray, cfg: ModelConfig, tasks: int) -> np.ndarray:
    """A flat-layout hint (``(..., num_actions)``) cut to ``tasks`` task rows."""
    d, n = cfg.max_depots, cfg.max_nodes
    return np.concatenate([hint[..., : d + tasks], hint[..., n:]], axis=-1)


@dataclass(frozen=True, slots=True)
class _Block:
    """One transformer layer's weights."""

    norm1: tuple[np.ndarray, np.ndarray]
    qkv: _Linear
    out: _Linear
    norm2: tuple[np.ndarray, np.ndarray]
    ff: tuple[_Linear, _Linear]


@dataclass(frozen=True, slots=True)
class Observation:
    """One decision state as the network reads it, float32: the robot and task rows cut to the
    instance's real ones, every depot row (``depot_valid`` marks the real ones), ``hint`` in
    the cut layout (destination rows, the K cargo types, UNLOAD) and each head's mask."""

    robots: np.ndarray  # (R, robot_features)
    depots: np.ndarray  # (max_depots, depot_features)
    tasks: np.ndarray  # (T, task_features)
    glob: np.ndarray  # (global_features,)
    depot_valid: np.ndarray  # (max_depots,) bool
    ego: int
    hint: np.ndarray  # (max_depots + T + K + 1,)
    op_mask: np.ndarray  # (3,) bool: MOVE, LOAD, UNLOAD
    dest_mask: np.ndarray  # (max_depots + T,) bool
    cargo_mask: np.ndarray  # (K,) bool


def observation(obs: Mapping[str, np.ndarray], cfg: ModelConfig) -> Observation:
    """An observation of :class:`robosched.env.RoboschedEnv` (with its ``"hint"``:
    :func:`robosched.aliswc.hints.action_hints`) as the network reads it."""
    r = int(obs["robot_valid"].sum())
    t = int(obs["task_valid"].sum())
    n, k, d = cfg.max_nodes, cfg.num_types, cfg.max_depots
    flat = np.asarray(obs["action_mask"], dtype=bool)
    cargo = flat[n : n + k]
    f32 = np.float32
    return Observation(
        robots=np.asarray(obs["robots"][:r], dtype=f32),
        depots=np.asarray(obs["depots"], dtype=f32),
        tasks=np.asarray(obs["tasks"][:t], dtype=f32),
        glob=np.asarray(obs["global"], dtype=f32),
        depot_valid=np.asarray(obs["depot_valid"], dtype=bool),
        ego=ego_index(obs, k),
        hint=cut_hint(np.asarray(obs["hint"], dtype=f32), cfg, t),
        op_mask=np.array([flat[:n].any(), cargo.any(), flat[n + k]]),
        dest_mask=flat[: d + t],
        cargo_mask=cargo,
    )


def masked_log_softmax(x: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """``log_softmax`` of a vector with the entries outside ``mask`` at -1e9, as the torch
    heads do (:func:`robosched.aliswc.model.masked_log_probs`)."""
    x = np.where(mask, x, _NEG)
    z = x - x.max()  # in this order, as torch: at -1e9, float32 cannot hold the log-sum
    out: np.ndarray = z - np.log(np.exp(z).sum())
    return out


class NumpyActorCritic:
    """A float32 copy of an :class:`~robosched.aliswc.model.ActorCritic` that reads one
    :class:`Observation` at a time (see the module docstring).

    Args:
        weights: the network's ``state_dict`` as arrays (a checkpoint's safetensors file).
        cfg: its configuration.
    """

    def __init__(self, weights: Mapping[str, np.ndarray], cfg: ModelConfig) -> None:
        def w(name: str) -> np.ndarray:
            if name not in weights:
                raise KeyError(f"NumpyActorCritic: the weights have no {name!r}")
            return np.ascontiguousarray(weights[name], dtype=np.float32)

        def lin(name: str, *, bias: bool = True) -> _Linear:
            return np.ascontiguousarray(w(name + ".weight").T), w(name + ".bias") if bias else None

        def norm(name: str) -> tuple[np.ndarray, np.ndarray]:
            return w(name + ".weight"), w(name + ".bias")

        self.cfg = cfg
        self.robot_in, self.depot_in = lin("robot_in"), lin("depot_in")
        self.task_in, self.global_in = lin("task_in"), lin("global_in")
        self.blocks = [
            _Block(
                norm1=norm(f"blocks.{i}.norm1"),
                qkv=lin(f"blocks.{i}.qkv"),
                out=lin(f"blocks.{i}.out"),
                norm2=norm(f"blocks.{i}.norm2"),
                ff=(lin(f"blocks.{i}.ff.0"), lin(f"blocks.{i}.ff.2")),
            )
            for i in range(cfg.layers)
        ]
        self.norm = norm("norm")
        self.query = (lin("query.0"), lin("query.2"))
        self.glimpse_q, self.glimpse_kv = lin("glimpse_q"), lin("glimpse_kv")
        self.ptr_q, self.ptr_k = lin("ptr_q", bias=False), lin("ptr_k", bias=False)
        self.op_head = (lin("op_head.0"), lin("op_head.2"))
        self.cargo_head = (lin("cargo_head.0"), lin("cargo_head.2"))
        self.value_head = (lin("value_head.0"), lin("value_head.2"))
        hint_w, hint_b = lin("hint_in")  # Linear(1, d)
        self.hint_in = (hint_w[0], hint_b)
        self.hint_w = w("hint_w")
        d = cfg.d_model
        self._mean = np.full((d, 1), 1.0 / d, dtype=np.float32)  # row means as one matmul
        self._scale = np.float32(1.0 / math.sqrt(d // cfg.heads))

    @classmethod
    def from_model(cls, model: ActorCritic) -> NumpyActorCritic:
        """A copy of a torch network's current weights."""
        state = {k: v.detach().cpu().float().numpy() for k, v in model.state_dict().items()}
        return cls(state, model.cfg)

    @classmethod
    def random(cls, cfg: ModelConfig, *, seed: int = 0) -> NumpyActorCritic:
        """A network with random weights of the right shapes (for tests and examples)."""
        rng = np.random.default_rng(seed)
        return cls({k: rng.normal(0, 0.3, s) for k, s in weight_shapes(cfg).items()}, cfg)

    # -- layers ----------------------------------------------------------------------------

    @staticmethod
    def _lin(x: np.ndarray, layer: _Linear) -> np.ndarray:
        y = x @ layer[0]
        return y if layer[1] is None else y + layer[1]

    def _mlp(self, x: np.ndarray, layers: tuple[_Linear, _Linear]) -> np.ndarray:
        return self._lin(np.maximum(self._lin(x, layers[0]), 0.0), layers[1])

    def _layer_norm(self, x: np.ndarray, p: tuple[np.ndarray, np.ndarray]) -> np.ndarray:
        xc = x - x @ self._mean
        inv = 1.0 / np.sqrt((xc * xc) @ self._mean + _EPS)
        return xc * inv * p[0] + p[1]

    def _attend(self, qkv: np.ndarray, bias: np.ndarray | None) -> np.ndarray:
        """Multi-head self-attention over the rows of ``qkv`` (L, 3d: queries, keys, values);
        ``bias`` (L,): minus infinity on padding rows, or None when there are none."""
        h, d = self.cfg.heads, self.cfg.d_model
        t = np.ascontiguousarray(qkv.reshape(-1, 3, h, d // h).transpose(1, 2, 0, 3))
        return self._softmax_mix(t[0] * self._scale, t[1], t[2], bias)

    def _softmax_mix(
        self, q: np.ndarray, k: np.ndarray, v: np.ndarray, bias: np.ndarray | None
    ) -> np.ndarray:
        """Per head (axis 0): softmax(q k^T + bias) v, heads joined into rows of d."""
        s = q @ k.transpose(0, 2, 1)  # (h, Lq, L)
        if bias is not None:
            s += bias
        s -= s.max(-1, keepdims=True)
        np.exp(s, out=s)
        s /= s.sum(-1, keepdims=True)
        out: np.ndarray = (s @ v).transpose(1, 0, 2)
        return out.reshape(-1, self.cfg.d_model)

    # -- the network -----------------------------------------------------------------------

    def forward(self, obs: Observation) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
        """Unmasked logits ``(op (3,), dest (depots + T,), cargo (K,))`` and the value."""
        cfg = self.cfg
        d, K, R = cfg.d_model, cfg.num_types, obs.robots.shape[0]
        dn = obs.depots.shape[0] + obs.tasks.shape[0]
        hint_dest, hint_cargo = obs.hint[:dn], obs.hint[dn : dn + K]
        dest_x = np.concatenate(
            [self._lin(obs.depots, self.depot_in), self._lin(obs.tasks, self.task_in)]
        )
        dest_x += hint_dest[:, None] * self.hint_in[0] + self.hint_in[1]
        robots_x = self._lin(obs.robots, self.robot_in)
        x = np.concatenate([robots_x, dest_x, self._lin(obs.glob[None], self.global_in)])
        valid = None  # every row real but, maybe, some depots (robots and tasks are cut)
        bias = None
        if not obs.depot_valid.all():
            valid = np.ones(x.shape[0], dtype=bool)
            valid[R : R + obs.depots.shape[0]] = obs.depot_valid
            bias = np.where(valid, np.float32(0), np.float32(-np.inf))
        h = x
        for blk in self.blocks:
            qkv = self._lin(self._layer_norm(h, blk.norm1), blk.qkv)
            h = h + self._lin(self._attend(qkv, bias), blk.out)
            h = h + self._mlp(self._layer_norm(h, blk.norm2), blk.ff)
        h = self._layer_norm(h, self.norm)
        me, g = h[obs.ego], h[-1]
        q = self._lin(self._mlp(np.concatenate([me, g])[None], self.query), self.glimpse_q)
        heads, dh = cfg.heads, d // cfg.heads
        kv = self._lin(h, self.glimpse_kv).reshape(-1, 2, heads, dh).transpose(1, 2, 0, 3)
        qh = (q * self._scale).reshape(1, heads, dh).transpose(1, 0, 2)
        ctx = np.concatenate([self._softmax_mix(qh, kv[0], kv[1], bias)[0], me])
        scores = self._lin(h[R : R + dn], self.ptr_k) @ self._lin(ctx, self.ptr_q)
        hw = self.hint_w
        dest = cfg.clip * np.tanh(scores * np.float32(1 / math.sqrt(d))) + hw[0] * hint_dest
        hint_op = np.array([hint_dest.max(), hint_cargo.max(), obs.hint[-1]], dtype=np.float32)
        op = self._mlp(ctx, self.op_head) + hw[2] * hint_op
        per_type = obs.glob[6 : 6 + 5 * K]
        cargo = self._mlp(np.concatenate([ctx, per_type, obs.robots[obs.ego]]), self.cargo_head)
        cargo = cargo + hw[1] * hint_cargo
        pooled = (h if valid is None else h[valid]).mean(0)
        value = float(self._mlp(np.concatenate([pooled, g, me]), self.value_head)[0])
        return op, dest, cargo, value


def weight_shapes(cfg: ModelConfig) -> dict[str, tuple[int, ...]]:
    """The shape of every weight of the network of ``cfg``, by the names of
    ``ActorCritic.state_dict()`` (a test checks the two agree)."""
    d, K, ff = cfg.d_model, cfg.num_types, cfg.ff
    out: dict[str, tuple[int, ...]] = {}

    def lin(name: str, i: int, o: int, *, bias: bool = True) -> None:
        out[name + ".weight"] = (o, i)
        if bias:
            out[name + ".bias"] = (o,)

    def mlp(name: str, i: int, hidden: int, o: int) -> None:
        lin(name + ".0", i, hidden)
        lin(name + ".2", hidden, o)

    def norm(name: str) -> None:
        out[name + ".weight"], out[name + ".bias"] = (d,), (d,)

    lin("robot_in", cfg.robot_features, d)
    lin("depot_in", cfg.depot_features, d)
    lin("task_in", cfg.task_features, d)
    lin("global_in", cfg.global_features, d)
    for i in range(cfg.layers):
        norm(f"blocks.{i}.norm1")
        lin(f"blocks.{i}.qkv", d, 3 * d)
        lin(f"blocks.{i}.out", d, d)
        norm(f"blocks.{i}.norm2")
        mlp(f"blocks.{i}.ff", d, ff, d)
    norm("norm")
    mlp("query", 2 * d, d, d)
    lin("glimpse_q", d, d)
    lin("glimpse_kv", d, 2 * d)
    lin("ptr_q", 2 * d, d, bias=False)
    lin("ptr_k", d, d, bias=False)
    mlp("op_head", 2 * d, d, 3)
    mlp("cargo_head", 2 * d + 5 * K + cfg.robot_features, d, K)
    mlp("value_head", 3 * d, d, 1)
    lin("hint_in", 1, d)
    out["hint_w"] = (3,)
    return out
