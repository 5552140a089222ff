"""The ALIS-WC attention actor-critic (reference problem, section 8), in PyTorch.

Input: one observation of :class:`robosched.env.RoboschedEnv` per row of a batch (ego-centric
robot, depot and task rows with their validity, the global vector, the flat action mask).

- Each kind of row gets its own linear embedding (``d_model``); the global vector becomes one
  more token.
- ``layers`` transformer encoder layers attend over the joint set of robot, destination and
  global tokens: one attention over the union is self-attention within robots and within
  destinations plus cross-attention destinations-to-robots and robots-to-destinations, in one
  fused kernel call (the paper runs the four as separate blocks). Padding rows are masked out.
- Decoder: the deciding robot's token and the global token form the query, which attends once
  over all tokens (a glimpse) to give the context.
- Heads, factorised as in the paper: operation {MOVE, LOAD, UNLOAD}; destination, a pointer over
  depot and task tokens with logits clipped by ``clip * tanh``; cargo type, from the context and
  the per-type global features (remaining need, effective need, fleet capacity); value, from the
  context and the pooled tokens.

Masks come from robosched's pipeline: an action outside the mask gets probability exactly zero
(:class:`FactoredMask`), so the policy never proposes an infeasible or clause-violating action.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch
from torch import Tensor, nn

from robosched.aliswc.config import ModelConfig, join_action

__all__ = [
    "OPS",
    "ActorCritic",
    "FactoredMask",
    "ModelConfig",
    "action_log_prob",
    "entropy",
    "join_action",
    "join_actions",
    "masked_log_probs",
    "split_action",
    "split_mask",
]

#: The operation head's order: MOVE, LOAD, UNLOAD (robosched.sim.masks' op codes are the same).
OPS = 3
_NEG = -1e9


@dataclass(frozen=True, slots=True)
class FactoredMask:
    """The flat action mask split per head: ``op`` (B, 3), ``dest`` (B, depot rows + task
    rows), ``cargo`` (B, K)."""

    op: Tensor
    dest: Tensor
    cargo: Tensor


def split_mask(flat: Tensor, cfg: ModelConfig, *, tasks: int | None = None) -> FactoredMask:
    """Split a flat ``(B, num_actions)`` bool mask (the env's padded layout) into the heads'
    masks; ``tasks`` keeps only the first task rows (a batch cut to its largest instance)."""
    n, k, d = cfg.max_nodes, cfg.num_types, cfg.max_depots
    t = cfg.max_tasks if tasks is None else tasks
    dest = flat[:, : d + t]
    cargo = flat[:, n : n + k]
    op = torch.stack([flat[:, :n].any(1), cargo.any(1), flat[:, n + k]], dim=1)
    return FactoredMask(op=op, dest=dest, cargo=cargo)


def split_action(flat: Tensor, cfg: ModelConfig) -> tuple[Tensor, Tensor, Tensor]:
    """Flat actions (the env's layout) as ``(op, destination row, cargo type)``; the entries
    a head does not use are 0."""
    n, k = cfg.max_nodes, cfg.num_types
    op = torch.where(flat < n, 0, torch.where(flat < n + k, 1, 2))
    dest = torch.where(op == 0, flat, 0)
    cargo = torch.where(op == 1, flat - n, 0)
    return op, dest, cargo


def join_actions(op: Tensor, dest: Tensor, cargo: Tensor, cfg: ModelConfig) -> Tensor:
    """Head choices as flat actions (the env's layout): :func:`join_action` on tensors, the
    inverse of :func:`split_action`."""
    n, k = cfg.max_nodes, cfg.num_types
    return torch.where(op == 0, dest, torch.where(op == 1, n + cargo, n + k))


def _mlp(i: int, h: int, o: int) -> nn.Sequential:
    return nn.Sequential(nn.Linear(i, h), nn.ReLU(), nn.Linear(h, o))


class _Block(nn.Module):
    """A pre-norm transformer layer over a padded set (``keep``: (B, 1, 1, L) bool, True for
    real rows). Written out rather than ``nn.TransformerEncoderLayer``, whose CPU fast path
    spends milliseconds in a masked softmax at batch size 1."""

    def __init__(self, d: int, heads: int, ff: int) -> None:
        super().__init__()
        self.heads = heads
        self.norm1 = nn.LayerNorm(d)
        self.qkv = nn.Linear(d, 3 * d)
        self.out = nn.Linear(d, d)
        self.norm2 = nn.LayerNorm(d)
        self.ff = _mlp(d, ff, d)

    def forward(self, x: Tensor, keep: Tensor) -> Tensor:
        B, L, d = x.shape
        q, k, v = (
            self.qkv(self.norm1(x))
            .view(B, L, 3, self.heads, d // self.heads)
            .permute(2, 0, 3, 1, 4)
            .unbind(0)
        )
        a = nn.functional.scaled_dot_product_attention(q, k, v, attn_mask=keep)
        x = x + self.out(a.transpose(1, 2).reshape(B, L, d))
        return x + self.ff(self.norm2(x))


class ActorCritic(nn.Module):
    """The policy and value network; see the module docstring."""

    def __init__(self, cfg: ModelConfig) -> None:
        super().__init__()
        self.cfg = cfg
        d, K = cfg.d_model, cfg.num_types
        self.robot_in = nn.Linear(cfg.robot_features, d)
        self.depot_in = nn.Linear(cfg.depot_features, d)
        self.task_in = nn.Linear(cfg.task_features, d)
        self.global_in = nn.Linear(cfg.global_features, d)
        self.blocks = nn.ModuleList(_Block(d, cfg.heads, cfg.ff) for _ in range(cfg.layers))
        self.norm = nn.LayerNorm(d)
        self.query = _mlp(2 * d, d, d)
        self.glimpse_q = nn.Linear(d, d)
        self.glimpse_kv = nn.Linear(d, 2 * d)
        self.ptr_q = nn.Linear(2 * d, d, bias=False)
        self.ptr_k = nn.Linear(d, d, bias=False)
        self.op_head = _mlp(2 * d, d, OPS)
        # the cargo head sees the per-type global features directly (need, effective need,
        # remaining/initial need, fleet and active capacity: 5 per type) and the ego's row
        self.cargo_head = _mlp(2 * d + 5 * K + cfg.robot_features, d, K)
        self.value_head = _mlp(3 * d, d, 1)
        # greedy+'s ranking (robosched.aliswc.hints): embedded into the destination tokens and
        # added to each head's logits with a learned weight, which starts so that an untrained
        # network already leans towards greedy+'s choice
        self.hint_in = nn.Linear(1, d)
        self.hint_w = nn.Parameter(torch.full((3,), 3.0))

    def forward(
        self,
        robots: Tensor,
        depots: Tensor,
        tasks: Tensor,
        glob: Tensor,
        robot_valid: Tensor,
        depot_valid: Tensor,
        task_valid: Tensor,
        ego: Tensor,
        hint: Tensor,
    ) -> tuple[Tensor, Tensor, Tensor, Tensor]:
        """Unmasked logits ``(op (B,3), dest (B,nodes), cargo (B,K))`` and the value ``(B,)``.

        ``ego`` is the deciding robot's row index per batch element (LongTensor ``(B,)``);
        ``hint`` is greedy+'s ranking over the (cut) layout: destination rows, then the K
        cargo types, then UNLOAD (``(B, depots + tasks + K + 1)``). The
        row counts may be cut below the padding (to a batch's largest instance): the result on
        the real rows is the same.
        """
        cfg = self.cfg
        B = robots.shape[0]
        R, Dn = robots.shape[1], depots.shape[1] + tasks.shape[1]
        K = cfg.num_types
        hint_dest, hint_cargo, hint_unload = hint[:, :Dn], hint[:, Dn : Dn + K], hint[:, -1]
        dest_x = torch.cat([self.depot_in(depots), self.task_in(tasks)], dim=1)
        dest_x = dest_x + self.hint_in(hint_dest.unsqueeze(2))
        x = torch.cat([self.robot_in(robots), dest_x, self.global_in(glob).unsqueeze(1)], dim=1)
        valid = torch.cat(
            [robot_valid, depot_valid, task_valid, torch.ones_like(robot_valid[:, :1])], dim=1
        ).bool()
        keep = valid[:, None, None, :]
        h = x
        for block in self.blocks:
            h = block(h, keep)
        h = self.norm(h)
        idx = torch.arange(B, device=h.device)
        me = h[idx, ego]
        g = h[:, -1]
        L, d, nh = h.shape[1], cfg.d_model, cfg.heads
        q = self.glimpse_q(self.query(torch.cat([me, g], dim=1))).view(B, nh, 1, d // nh)
        k, v = self.glimpse_kv(h).view(B, L, 2, nh, d // nh).permute(2, 0, 3, 1, 4).unbind(0)
        glimpse = nn.functional.scaled_dot_product_attention(q, k, v, attn_mask=keep)
        ctx = torch.cat([glimpse.reshape(B, d), me], dim=1)
        dest_tokens = h[:, R : R + Dn]
        scores = (self.ptr_k(dest_tokens) @ self.ptr_q(ctx).unsqueeze(2)).squeeze(2)
        w = self.hint_w
        dest = cfg.clip * torch.tanh(scores / math.sqrt(cfg.d_model)) + w[0] * hint_dest
        hint_op = torch.stack(
            [hint_dest.max(1).values, hint_cargo.max(1).values, hint_unload], dim=1
        )
        op = self.op_head(ctx) + w[2] * hint_op
        per_type = glob[:, 6 : 6 + 5 * K]
        cargo = self.cargo_head(torch.cat([ctx, per_type, robots[idx, ego]], dim=1))
        cargo = cargo + w[1] * hint_cargo
        pooled = (h * valid.unsqueeze(2)).sum(1) / valid.sum(1, keepdim=True)
        value = self.value_head(torch.cat([pooled, g, me], dim=1)).squeeze(1)
        return op, dest, cargo, value


def masked_log_probs(
    logits: tuple[Tensor, Tensor, Tensor], mask: FactoredMask
) -> tuple[Tensor, Tensor, Tensor]:
    """Log-softmax of each head with the masked entries at (effectively) minus infinity."""
    op, dest, cargo = logits
    return (
        torch.log_softmax(op.masked_fill(~mask.op, _NEG), dim=1),
        torch.log_softmax(dest.masked_fill(~mask.dest, _NEG), dim=1),
        torch.log_softmax(cargo.masked_fill(~mask.cargo, _NEG), dim=1),
    )


def action_log_prob(
    logp: tuple[Tensor, Tensor, Tensor], action: tuple[Tensor, Tensor, Tensor]
) -> Tensor:
    """Log-probability of ``(op, dest, cargo)`` actions (:func:`split_action`)."""
    lop, ldest, lcargo = logp
    op, dest, cargo = action
    out = lop.gather(1, op.unsqueeze(1)).squeeze(1)
    out = out + torch.where(op == 0, ldest.gather(1, dest.unsqueeze(1)).squeeze(1), 0.0)
    return out + torch.where(op == 1, lcargo.gather(1, cargo.unsqueeze(1)).squeeze(1), 0.0)


def entropy(logp: tuple[Tensor, Tensor, Tensor]) -> Tensor:
    """Entropy of the factorised distribution: H(op) + sum_o p(o) H(head | o)."""
    lop, ldest, lcargo = logp

    def h(lp: Tensor) -> Tensor:
        p = lp.exp()
        return -(p * lp).sum(1)

    pop = lop.exp()
    return h(lop) + pop[:, 0] * h(ldest) + pop[:, 1] * h(lcargo)
