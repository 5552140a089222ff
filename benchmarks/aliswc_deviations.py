"""Can the states where the rollout expert leaves greedy+ be told apart from the others?

Reads a training run's scored demonstration states (``RUN/bc_states.npz`` and
``RUN/demos.jsonl``, written by ``python -m robosched.aliswc.train``; they are not in the
repository, the shipped run's are 0.9 GB). A *deviation state* is one where greedy+'s first
choice has a positive regret (another of its top three, followed by greedy+, finishes sooner).
Reported:

- for thresholds on greedy+'s own closeness (its second score relative to its first, 1 for a
  tie; ``robosched.aliswc.hints``): the share of states above it and the share of deviation
  states (and of total regret) above it. A useful signal catches more deviations than states;
- the area under the ROC curve with which a network (default: the shipped checkpoint) tells
  deviation states from the others by ``1 - p(greedy+'s first choice)``, on the last
  ``--states`` states (0.5: no better than chance).

Run:  python benchmarks/aliswc_deviations.py --run-dir runs/ship [--checkpoint PATH] [--states N]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import torch

from robosched.aliswc.data import StateBuffer
from robosched.aliswc.expert import load_demonstrations
from robosched.aliswc.hints import _closeness
from robosched.aliswc.model import masked_log_probs
from robosched.aliswc.policy import DEFAULT_CHECKPOINT, load_checkpoint
from robosched.generate import generate_instance
from robosched.methods import GreedyPlus
from robosched.sim import Simulator
from robosched.sim.masks import Action


def closeness_per_state(demos_file: Path, n_states: int) -> np.ndarray:
    """greedy+'s closeness at every choice state of the demonstrations, in the states' order."""
    base = GreedyPlus()
    out: list[float] = []
    for d in load_demonstrations(demos_file):
        sim = Simulator(generate_instance(d.seed))
        r = sim.reset()
        for op, arg in d.actions:
            if r is not None and len(sim.mask.actions()) > 1:
                scored = base.scored(sim, r, sim.mask)
                out.append(_closeness(scored[1][1], scored[0][1]))
            r = sim.step(Action(op, arg))
        if len(out) >= n_states:
            break
    return np.asarray(out[:n_states])


def auc(score: np.ndarray, positive: np.ndarray) -> float:
    """The probability that a random positive scores above a random negative (ties: half)."""
    order = np.argsort(score, kind="stable")
    ranks = np.empty(len(score))
    ranks[order] = np.arange(1, len(score) + 1)
    _, tie, counts = np.unique(score, return_inverse=True, return_counts=True)
    ranks = (np.bincount(tie, weights=ranks) / counts)[tie]  # average ranks over ties
    pos = int(positive.sum())
    neg = len(score) - pos
    return float((ranks[positive].sum() - pos * (pos + 1) / 2) / (pos * neg))


def first_choice_prob(model, buf: StateBuffer, cand0: np.ndarray) -> np.ndarray:  # type: ignore[no-untyped-def]
    """The network's probability of greedy+'s first choice at each state of ``buf``."""
    cfg = model.cfg
    n, k = cfg.max_nodes, cfg.num_types
    out = np.empty(len(buf))
    with torch.inference_mode():
        for s in range(0, len(buf), 512):
            idx = np.arange(s, min(s + 512, len(buf)))
            batch, _ = buf.batch(idx)
            lop, ldest, lcargo = masked_log_probs(model(*batch.inputs())[:3], batch.mask)
            for row, i in enumerate(idx):
                a = int(cand0[i])
                if a < n:  # a move; destination columns are the cut layout (depots, tasks)
                    lp = lop[row, 0] + ldest[row, a] if a < ldest.shape[1] else -np.inf
                elif a < n + k:
                    lp = lop[row, 1] + lcargo[row, a - n]
                else:
                    lp = lop[row, 2]
                out[row + s] = float(np.exp(float(lp)))
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--run-dir", type=Path, required=True)
    ap.add_argument("--checkpoint", default=str(DEFAULT_CHECKPOINT))
    ap.add_argument("--states", type=int, default=30_000, help="states for the network's AUC")
    args = ap.parse_args()
    torch.set_num_threads(1)
    z = np.load(args.run_dir / "bc_states.npz")
    regret = z["regret"]
    dev = regret[:, 0] > 1e-9
    close = closeness_per_state(args.run_dir / "demos.jsonl", len(regret))
    print(f"{len(regret)} choice states, {int(dev.sum())} deviation states ({dev.mean():.2%})\n")
    print(
        "| greedy+ closeness >= | share of states | share of deviation states | share of regret |"
    )
    print("|---:|---:|---:|---:|")
    for th in (0.99, 0.95, 0.9, 0.8, 0.5):
        g = close >= th
        print(
            f"| {th} | {g.mean():.3f} | {dev[g].sum() / dev.sum():.3f} | "
            f"{regret[g, 0].sum() / regret[:, 0].sum():.3f} |"
        )
    print(f"\nAUC of greedy+'s closeness: {auc(close, dev):.3f}")
    model, _ = load_checkpoint(args.checkpoint)
    idx = np.arange(len(regret) - args.states, len(regret))
    buf = StateBuffer.from_arrays(model.cfg, {k: z[k][idx] for k in z.files})
    p = first_choice_prob(model, buf, z["cand"][idx, 0])
    print(
        f"AUC of the network's 1 - p(greedy+'s first choice), last {args.states} states: "
        f"{auc(1 - p, dev[idx]):.3f}"
    )


if __name__ == "__main__":
    main()
