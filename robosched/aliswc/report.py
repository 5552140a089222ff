"""Learning curves of training runs (the paper's Fig. 6), from their ``state.json`` histories.

    python -m robosched.aliswc.report RUN_DIR [RUN_DIR ...] --out docs/aliswc_learning.png

Left: the validation makespan as a multiple of ``greedy+``'s against training wall time, through
every phase (BC epochs, DAgger rounds, PPO checkpoints). Right: PPO's mean episode return and
makespan against environment steps, or, for a run without PPO, how often the network took the
expert's action in each BC epoch and DAgger round. With several runs (training seeds), the
mean and the min-max band; ``--x checkpoint`` puts the validation against the checkpoint (BC
epoch, DAgger round, PPO checkpoint) instead of the wall time, for runs timed on differently
loaded machines.

    python -m robosched.aliswc.report --arm shaped RUN [RUN ...] --arm sparse RUN [RUN ...]

draws an ablation instead (Table VI's runs, one run directory per seed): per arm, the
mean and standard deviation over its seeds of the validation makespan and of the training
episodes' sparse return, against environment steps.
"""

from __future__ import annotations

import argparse
import json
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["load_history", "main", "plot_arms", "plot_runs"]


def load_history(run_dir: str | Path) -> list[dict[str, Any]]:
    """The history of a run (one entry per epoch, round or PPO update)."""
    f = Path(run_dir) / "state.json"
    if not f.exists():
        raise SystemExit(f"{run_dir}: no state.json (is it a training run directory?)")
    history: list[dict[str, Any]] = json.loads(f.read_text())["history"]
    return history


def _band(
    ax: Any,
    xs: list[np.ndarray],
    ys: list[np.ndarray],
    label: str,
    color: str,
    *,
    spread: str = "range",
    marker: str | None = "o",
) -> None:
    """The mean of ``ys`` over runs against the mean of ``xs``, cut to the shortest run, with a
    band: the min-max ``"range"`` or mean +- one standard deviation (``"std"``)."""
    n = min(len(x) for x in xs)
    if n == 0:
        return
    x = np.mean([x[:n] for x in xs], axis=0)
    y = np.array([y[:n] for y in ys])
    ax.plot(x, y.mean(axis=0), color=color, label=label, marker=marker, ms=3)
    if len(ys) > 1:
        lo, hi = (
            (y.min(axis=0), y.max(axis=0))
            if spread == "range"
            else (y.mean(axis=0) - y.std(axis=0), y.mean(axis=0) + y.std(axis=0))
        )
        ax.fill_between(x, lo, hi, color=color, alpha=0.2)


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
    hists = [load_history(d) for d in run_dirs]
    fig, (left, right) = _two_panels()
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
        left.set_xlabel("training wall time (min)")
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
    else:  # imitation only: how often the network took the expert's action while it trained
        fit = [[h for h in e if "accuracy" in h] for e in evals]
        _band(
            right,
            [at(e) for e in fit],
            [np.array([h["accuracy"] for h in e]) for e in fit],
            "the expert's action (training batches)",
            "tab:purple",
        )
        right.set_ylabel("agreement with the expert")
        right.set_xlabel(left.get_xlabel())
        right.legend(fontsize=8)
    fig.suptitle("ALIS-WC training: imitation, DAgger, PPO")
    return _save(fig, out)


def _two_panels() -> tuple[Any, tuple[Any, Any]]:
    """A figure of two panels side by side, drawn without a display."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt.subplots(1, 2, figsize=(11, 4))


def _save(fig: Any, out: str | Path) -> Path:
    """Write ``fig`` as the PNG ``out`` (making its folder) and close it."""
    import matplotlib.pyplot as plt

    fig.tight_layout()
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def _smooth(y: np.ndarray, window: int) -> np.ndarray:
    """The trailing mean over ``window`` points (fewer at the start)."""
    c = np.cumsum(np.insert(y.astype(np.float64), 0, 0.0))
    i = np.arange(1, len(y) + 1)
    lo = np.maximum(i - window, 0)
    return (c[i] - c[lo]) / (i - lo)


def plot_arms(
    arms: Mapping[str, Sequence[str | Path]], out: str | Path, *, smooth: int = 10
) -> Path:
    """The paper's Fig. 6 for PPO runs: one curve per arm (label -> its seeds' run directories),
    mean +- one standard deviation over the seeds, against environment steps. Left: the
    validation makespan / greedy+'s at the checkpoints. Right: the sparse return (-makespan
    on success, -T_max otherwise) of the sampled training episodes, a trailing mean over
    ``smooth`` updates (the shaping is left out, so both arms are on one scale)."""
    if not arms or any(not dirs for dirs in arms.values()):
        raise ValueError("plot_arms: give every arm at least one run directory")
    fig, (left, right) = _two_panels()
    colors = ("tab:blue", "tab:orange", "tab:green", "tab:red")
    for (label, dirs), color in zip(arms.items(), colors * len(arms), strict=False):
        ppo = [[h for h in load_history(d) if h["phase"] == "ppo"] for d in dirs]
        if not all(ppo):
            raise ValueError(f"plot_arms: a run of arm {label!r} has no PPO update yet")
        evals = [[h for h in p if "ratio_greedy_plus" in h] for p in ppo]
        n = f"{label} ({len(dirs)} seed{'s' if len(dirs) > 1 else ''})"
        _band(
            left,
            [np.array([h["env_steps"] for h in e]) for e in evals],
            [np.array([h["ratio_greedy_plus"] for h in e]) for e in evals],
            n,
            color,
            spread="std",
        )
        _band(
            right,
            [np.array([h["env_steps"] for h in p]) for p in ppo],
            [_smooth(-np.array([h["makespan"] for h in p]), smooth) for p in ppo],
            n,
            color,
            spread="std",
            marker=None,
        )
    left.axhline(1.0, color="grey", ls="--", lw=1, label="greedy+")
    left.set_ylabel("makespan / greedy+ (validation)")
    right.set_ylabel("sparse return of the training episodes")
    right.set_title(f"trailing mean over {smooth} updates", fontsize=9)
    left.set_title("greedy decisions on the validation instances", fontsize=9)
    for ax in (left, right):
        ax.set_xlabel("environment steps")
        ax.legend(fontsize=8)
    fig.suptitle("PPO from scratch: progress shaping against the sparse reward (mean +- std)")
    return _save(fig, out)


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m robosched.aliswc.report", description=__doc__)
    ap.add_argument("runs", nargs="*", help="training run directories")
    ap.add_argument(
        "--arm",
        nargs="+",
        action="append",
        metavar=("LABEL", "RUN_DIR"),
        help="an arm of an ablation: its label, then its seeds' run directories (repeat per "
        "arm; draws the PPO curves of each arm instead, as the paper's Fig. 6)",
    )
    ap.add_argument("--out", default="docs/aliswc_learning.png")
    ap.add_argument(
        "--x",
        choices=("wall", "checkpoint"),
        default="wall",
        help="validation against wall time, or against the checkpoint (runs timed apart)",
    )
    args = ap.parse_args(argv)
    if args.arm:
        if args.runs or any(len(a) < 2 for a in args.arm):
            ap.error("--arm takes a label and at least one run directory, and no bare runs")
        print(f"wrote {plot_arms({a[0]: a[1:] for a in args.arm}, args.out)}")
        return 0
    if not args.runs:
        ap.error("give training run directories, or --arm LABEL RUN_DIR ...")
    print(f"wrote {plot_runs(args.runs, args.out, x=args.x)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
