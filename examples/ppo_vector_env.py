"""PPO on RoboschedVectorEnv, CleanRL style: one file, top to bottom (docs/robosched.md).

The policy scores every flat action of the env: a context vector from the global features and
the deciding robot's row; each depot and task row, embedded, is scored against it (the MOVE
actions) and a linear head gives the LOAD and UNLOAD logits; masked actions get -1e9. The env
auto-resets in the same step (SAME_STEP), so ``terminated`` marks the step whose reward ends an
episode, as CleanRL's loop expects. Rewards are scaled by ``reward_scale`` (a makespan is tens
of time units).

Run:  python examples/ppo_vector_env.py [--tier 1] [--iterations 50] [--num-envs 64]
(needs torch: ``pip install -e '.[rl]'``)
"""

from __future__ import annotations

import argparse
import dataclasses
from collections.abc import Iterator, Sequence
from dataclasses import dataclass

import numpy as np
import torch
from torch import nn
from torch.distributions import Categorical

from robosched.env import RoboschedVectorEnv


@dataclass(frozen=True)
class Config:
    tier: int = 1
    num_envs: int = 64
    num_steps: int = 128  # steps per env and rollout
    iterations: int = 50
    lr: float = 1e-3
    gamma: float = 0.99
    gae_lambda: float = 0.95
    epochs: int = 4
    minibatches: int = 8
    clip: float = 0.2
    ent_coef: float = 0.01
    vf_coef: float = 0.5
    reward_scale: float = 0.05
    hidden: int = 64
    seed: int = 0


ROWS = ("global", "robots", "depots", "tasks")


class Agent(nn.Module):
    def __init__(self, envs: RoboschedVectorEnv, hidden: int, obs: dict[str, np.ndarray]) -> None:
        super().__init__()
        space, h = envs.single_observation_space, hidden
        self.self_col = envs.feature_names["robots"].index("is_self")
        width = {k: space[k].shape[-1] for k in ROWS}
        # each input column divided by its spread over the first observations' real rows
        # (travel times are fractions of t_max, a few thousandths); constant ones are kept
        valid = {"robots": "robot_valid", "depots": "depot_valid", "tasks": "task_valid"}
        for k in ROWS:
            std = (obs[k] if k == "global" else obs[k][obs[valid[k]].astype(bool)]).std(0)
            scale = np.where(std > 1e-6, 1 / np.maximum(std, 1e-6), 1.0).astype(np.float32)
            self.register_buffer(f"scale_{k}", torch.from_numpy(scale))
        self.ctx = nn.Sequential(
            nn.Linear(width["global"] + width["robots"], h), nn.Tanh(), nn.Linear(h, h), nn.Tanh()
        )
        self.depot, self.task = nn.Linear(width["depots"], h), nn.Linear(width["tasks"], h)
        self.score, self.value = nn.Linear(h, 1), nn.Linear(h, 1)
        self.ops = nn.Linear(h, envs.num_types + 1)  # LOAD each type, UNLOAD

    def forward(self, obs: dict[str, torch.Tensor]) -> tuple[torch.Tensor, torch.Tensor]:
        x = {k: obs[k] * getattr(self, f"scale_{k}") for k in ROWS}
        ego = (x["robots"] * obs["robots"][..., self.self_col : self.self_col + 1]).sum(1)
        c = self.ctx(torch.cat([x["global"], ego], -1))
        nodes = torch.cat([self.depot(x["depots"]), self.task(x["tasks"])], 1)
        moves = self.score(torch.tanh(nodes + c[:, None])).squeeze(-1)
        logits = torch.cat([moves, self.ops(c)], -1).masked_fill(obs["action_mask"] == 0, -1e9)
        return logits, self.value(c).squeeze(-1)


def train(cfg: Config) -> Iterator[dict[str, float]]:
    """Train, yielding after each iteration its mean loss and the episodes that ended in it."""
    torch.manual_seed(cfg.seed)
    envs = RoboschedVectorEnv(cfg.num_envs, tier=cfg.tier, copy=False)
    obs_np, _ = envs.reset(seed=cfg.seed)
    agent = Agent(envs, cfg.hidden, obs_np)
    opt = torch.optim.Adam(agent.parameters(), lr=cfg.lr, eps=1e-5)
    S, N = cfg.num_steps, cfg.num_envs
    buf = {k: torch.zeros((S, N, *v.shape[1:])) for k, v in obs_np.items()}
    actions, logps, rewards, dones, values = (torch.zeros(S, N) for _ in range(5))
    next_done = torch.zeros(N)
    for _ in range(cfg.iterations):
        makespans: list[float] = []
        for step in range(S):  # the rollout: one forward pass for all envs per step
            for k in buf:
                buf[k][step] = torch.from_numpy(obs_np[k])
            dones[step] = next_done
            with torch.no_grad():
                logits, values[step] = agent({k: v[step] for k, v in buf.items()})
            dist = Categorical(logits=logits)
            actions[step] = a = dist.sample()
            logps[step] = dist.log_prob(a)
            obs_np, r, term, trunc, info = envs.step(a.numpy())
            rewards[step] = torch.as_tensor(r * cfg.reward_scale, dtype=torch.float32)
            next_done = torch.as_tensor(term | trunc, dtype=torch.float32)
            if "final_info" in info:
                ep = info["final_info"]["episode"]
                makespans += ep["makespan"][info["_final_info"]].tolist()
        with torch.no_grad():  # generalised advantage estimation
            next_value = agent({k: torch.from_numpy(v) for k, v in obs_np.items()})[1]
            adv, last = torch.zeros(S, N), torch.zeros(N)
            for t in reversed(range(S)):
                alive = 1.0 - (next_done if t == S - 1 else dones[t + 1])
                nv = next_value if t == S - 1 else values[t + 1]
                delta = rewards[t] + cfg.gamma * nv * alive - values[t]
                adv[t] = last = delta + cfg.gamma * cfg.gae_lambda * alive * last
            returns = adv + values
        flat = {k: v.reshape(S * N, *v.shape[2:]) for k, v in buf.items()}
        b_a, b_logp, b_adv, b_ret = (x.reshape(-1) for x in (actions, logps, adv, returns))
        losses = []
        for _ in range(cfg.epochs):  # the PPO update, clipped surrogate
            for mb in torch.randperm(S * N).chunk(cfg.minibatches):
                logits, v = agent({k: x[mb] for k, x in flat.items()})
                dist = Categorical(logits=logits)
                ratio = (dist.log_prob(b_a[mb]) - b_logp[mb]).exp()
                a_mb = (b_adv[mb] - b_adv[mb].mean()) / (b_adv[mb].std() + 1e-8)
                pg = torch.max(-a_mb * ratio, -a_mb * ratio.clamp(1 - cfg.clip, 1 + cfg.clip))
                loss = (
                    pg.mean()
                    + cfg.vf_coef * 0.5 * ((v - b_ret[mb]) ** 2).mean()
                    - cfg.ent_coef * dist.entropy().mean()
                )
                opt.zero_grad()
                loss.backward()
                nn.utils.clip_grad_norm_(agent.parameters(), 0.5)
                opt.step()
                losses.append(loss.item())
        yield {
            "loss": float(np.mean(losses)),
            "makespan": float(np.mean(makespans)) if makespans else float("nan"),
            "episodes": float(len(makespans)),
        }


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    for f in dataclasses.fields(Config):
        ap.add_argument(f"--{f.name.replace('_', '-')}", type=type(f.default), default=f.default)
    cfg = Config(**vars(ap.parse_args(argv)))
    for i, row in enumerate(train(cfg)):
        print(
            f"iteration {i}: loss {row['loss']:.4f}, {row['episodes']:.0f} episodes, "
            f"mean makespan {row['makespan']:.2f}",
            flush=True,
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
