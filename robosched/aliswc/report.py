"""Learning curves of training runs (the paper's Fig. 6), from their ``state.json`` histories.

    python -m robosched.aliswc.report RUN_DIR [RUN_DIR ...] --out docs/aliswc_learning.png

Left: the validation makespan as a multiple of ``greedy+``'s against training wall time, through
every phase (BC epochs, DAgger rounds, PPO checkpoints). Right: PPO's mean episode return and
makespan against environment steps. With several runs (training seeds), the mean and the
min-max band; ``--x checkpoint`` puts the validation against the checkpoint (BC epoch, DAgger
round, PPO checkpoint) instead of the wall time, for runs timed on differently loaded machines.
"""

from __future__ import annotations

import argparse
import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["load_history", "main", "plot_runs"]


def load_history(run_dir: str | Path) -> list[dict[str, Any]]:
    """The history of a run (one entry per epoch, round or PPO update)."""
    f = Path(run_dir) / "state.json"
    if not f.exists():
        raise SystemExit(f"{run_dir}: no state.json (is it a training run directory?)")
    history: list[dict[str, Any]] = json.loads(f.read_text())["history"]
    return history


def _band(ax: Any, xs: list[np.ndarray], ys: list[np.ndarray], label: str, color: str) -> None:
    n = min(len(x) for x in xs)
    if n == 0:
        return
    x = np.mean([x[:n] for x in xs], axis=0)
    y = np.array([y[:n] for y in ys])
    ax.plot(x, y.mean(axis=0), color=color, label=label, marker="o", ms=3)
    if len(ys) > 1:
        ax.fill_between(x, y.min(axis=0), y.max(axis=0), color=color, alpha=0.2)


def _label(h: dict[str, Any]) -> str:
    """A validation point's name: ``BC 2``, ``DAgger 1``, ``PPO 5``."""
    n = h.get("epoch", h.get("round", h.get("update", "")))
    return {"bc": "BC", "dagger": "DAgger", "ppo": "PPO"}.get(h["phase"], h["phase"]) + f" {n}"


def plot_runs(run_dirs: Sequence[str | Path], out: str | Path, *, x: str = "wall") -> Path:
    """Draw the learning curves of ``run_dirs`` into the PNG ``out``. ``x``: the validation
    curve against training wall time (``"wall"``) or against the checkpoint (``"checkpoint"``:
    BC epochs, DAgger rounds, PPO checkpoints in order; for runs timed on different machines)."""
    if x not in ("wall", "checkpoint"):
        raise ValueError(f"plot_runs: x must be 'wall' or 'checkpoint', got {x!r}")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    hists = [load_history(d) for d in run_dirs]
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4))
    phases = ("bc", "dagger", "ppo")
    evals = [
        [h for h in hist if "ratio_greedy_plus" in h and h["phase"] in phases] for hist in hists
    ]

    def at(e: list[dict[str, Any]]) -> np.ndarray:
        return np.array([h["wall"] / 60 for h in e]) if x == "wall" else np.arange(len(e)) + 1.0

    _band(
        left,
        [at(e) for e in evals],
        [np.array([h["ratio_greedy_plus"] for h in e]) for e in evals],
        f"validation ({len(hists)} run{'s' if len(hists) > 1 else ''})",
        "tab:blue",
    )
    xs0 = at(evals[0])
    for phase, marker in (("bc", "s"), ("dagger", "^"), ("ppo", "o")):
        pts = [
            (xs0[i], h["ratio_greedy_plus"]) for i, h in enumerate(evals[0]) if h["phase"] == phase
        ]
        if pts:
            left.scatter(*zip(*pts, strict=True), marker=marker, s=30, zorder=3, label=phase)
    left.axhline(1.0, color="grey", ls="--", lw=1, label="greedy+")
    if x == "checkpoint":
        left.set_xticks(xs0, [_label(h) for h in evals[0]], rotation=45, fontsize=7)
        left.set_xlabel("checkpoint")
    else:
        left.set_xlabel("training wall time (min, 2 CPU cores)")
    left.set_ylabel("makespan / greedy+ (validation)")
    left.legend(fontsize=8)
    ppo = [[h for h in hist if h["phase"] == "ppo"] for hist in hists]
    if any(ppo):
        steps = [np.array([h["env_steps"] for h in p]) for p in ppo]
        _band(right, steps, [np.array([h["ret"] for h in p]) for p in ppo], "return", "tab:green")
        right.set_ylabel("mean episode return")
        twin = right.twinx()
        _band(
            twin, steps, [np.array([h["makespan"] for h in p]) for p in ppo], "makespan", "tab:red"
        )
        twin.set_ylabel("mean makespan (PPO episodes)")
        right.legend(loc="upper left", fontsize=8)
        twin.legend(loc="lower right", fontsize=8)
    right.set_xlabel("environment steps (PPO)")
    fig.suptitle("ALIS-WC training: imitation, DAgger, PPO")
    fig.tight_layout()
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m robosched.aliswc.report", description=__doc__)
    ap.add_argument("runs", nargs="+", help="training run directories")
    ap.add_argument("--out", default="docs/aliswc_learning.png")
    ap.add_argument(
        "--x",
        choices=("wall", "checkpoint"),
        default="wall",
        help="validation against wall time, or against the checkpoint (runs timed apart)",
    )
    args = ap.parse_args(argv)
    print(f"wrote {plot_runs(args.runs, args.out, x=args.x)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
