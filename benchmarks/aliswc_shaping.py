"""The paper's Table VI and Fig. 6 on this machine: PPO from scratch, the progress shaping
(lambda = 10) against the sparse reward, three training seeds each, at tier 1.

Every run is ``python -m robosched.aliswc.train`` from a random network (``--demos 0``) with the
paper's observation (``--hint none``), PPO's learning rate from the paper (5e-4, decaying
linearly to 5e-5 over the run's updates), the batched rollouts of ``--envs`` envs, one torch
thread. The runs go two at a time side by side (``--cores``: one run per core, ``taskset -c``),
each for ``--updates`` PPO updates or ``--minutes`` of wall time, whichever comes first (a run
stopped by the clock is interrupted, saves its history and keeps its last checkpoint). A run
directory that already holds a finished run is not run again (``--report`` only reads them).

Then, from the runs' ``state.json`` histories (one entry per PPO update: environment steps, the
training episodes' return and makespan, losses; the validation at every checkpoint):

- the figure (``--figure``): per arm, the validation makespan / greedy+'s and the sparse return
  (-makespan) of the training episodes against environment steps, each seed thin, the mean
  over seeds thick;
- Table VI in markdown (``--table``, and printed): per arm, the last checkpoint's validation
  makespan against Greedy's and greedy+'s on the 16 validation instances, and on the 30 tier-1
  seeds without and with the tier's clauses (``robosched run --method aliswc --checkpoint``),
  mean +- std over the seeds, with the environment steps, updates and wall time reached; the
  untrained networks (each seed's initialisation) for scale.

    PYTHONPATH=$PWD python benchmarks/aliswc_shaping.py --out runs/shaping --cores 0 1 \\
        --updates 36 --minutes 10
    PYTHONPATH=$PWD python benchmarks/aliswc_shaping.py --out runs/shaping --report
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

#: The arms: label -> the ``--shaping`` lambda.
ARMS = {"shaped": 10.0, "sparse": 0.0}


def train_command(run_dir: Path, *, seed: int, shaping: float, updates: int, args: Any) -> list:
    """The project's train command of one run."""
    return [
        sys.executable,
        "-m",
        "robosched.aliswc.train",
        "--run-dir",
        str(run_dir),
        "--seed",
        str(seed),
        "--demos",
        "0",
        "--hint",
        "none",
        "--shaping",
        str(shaping),
        "--tier",
        "1",
        "--envs",
        str(args.envs),
        "--lr",
        "5e-4",
        "--lr-final",
        "5e-5",
        "--lr-decay-updates",
        str(updates),
        "--ppo-updates",
        str(updates),
        "--ppo-steps",
        "512",
        "--checkpoint-every",
        str(args.checkpoint_every),
        "--eval-episodes",
        "16",
        "--workers",
        "1",
        "--threads",
        "1",
    ]


def _finished(run_dir: Path) -> bool:
    f = run_dir / "state.json"
    return f.exists() and json.loads(f.read_text()).get("phase") == "done"


def run_all(args: argparse.Namespace) -> list[dict[str, Any]]:
    """The runs, one per core at a time; returns what each run was (command, core, wall
    time, how it ended), also written to ``OUT/runs.json``."""
    root = Path(args.out)
    root.mkdir(parents=True, exist_ok=True)
    # a shell's background job ignores SIGINT, and so would the runs: give them the default
    signal.signal(signal.SIGINT, signal.default_int_handler)
    jobs = [(arm, s) for s in args.seeds for arm in ARMS]
    pending = [j for j in jobs if not _finished(root / f"{j[0]}_s{j[1]}")]
    log_file = root / "runs.json"
    done: list[dict[str, Any]] = json.loads(log_file.read_text()) if log_file.exists() else []
    running: dict[str, tuple[subprocess.Popen, dict[str, Any], Any]] = {}
    env = dict(os.environ, OMP_NUM_THREADS="1", MKL_NUM_THREADS="1")
    while pending or running:
        for core in args.cores:
            if core in running or not pending:
                continue
            arm, seed = pending.pop(0)
            d = root / f"{arm}_s{seed}"
            cmd = train_command(d, seed=seed, shaping=ARMS[arm], updates=args.updates, args=args)
            cmd = ["taskset", "-c", core, *cmd]
            log = open(root / f"{arm}_s{seed}.log", "w")  # noqa: SIM115 - closed when it ends
            proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=env)
            info = {"arm": arm, "seed": seed, "core": core, "command": " ".join(cmd)}
            info["start"] = time.time()
            running[core] = (proc, info, log)
            print(f"{time.strftime('%H:%M:%S')} core {core}: {arm} seed {seed}", flush=True)
        time.sleep(2)
        for core, (proc, info, log) in list(running.items()):
            age = time.time() - info["start"]
            if proc.poll() is None and age > 60 * args.minutes and "stopped" not in info:
                proc.send_signal(signal.SIGINT)  # train saves its state in its finally
                info["stopped"] = f"interrupted after {args.minutes} min"
            if proc.poll() is None and age > 60 * args.minutes + 60:
                proc.kill()
            if proc.poll() is not None:
                log.close()
                info.update(rc=proc.returncode, seconds=round(age, 1))
                if _finished(root / f"{info['arm']}_s{info['seed']}"):
                    info.pop("stopped", None)  # it finished its updates all the same
                done.append(info)
                log_file.write_text(json.dumps(done, indent=1) + "\n")
                del running[core]
                print(
                    f"{time.strftime('%H:%M:%S')} core {core}: {info['arm']} seed "
                    f"{info['seed']} ended (rc {proc.returncode}, {age:.0f} s"
                    f"{', ' + info['stopped'] if 'stopped' in info else ''})",
                    flush=True,
                )
    return done


# --- reading the runs ------------------------------------------------------------------------


def _state(run_dir: Path) -> dict[str, Any]:
    return json.loads((run_dir / "state.json").read_text())


def _ppo(state: dict[str, Any]) -> list[dict[str, Any]]:
    return [h for h in state["history"] if h["phase"] == "ppo"]


def _validation_vs_greedy(model: Any, state: dict[str, Any]) -> tuple[float, float]:
    """The network's greedy makespans on the run's validation instances against Greedy's and
    greedy+'s (mean of the per-instance ratios)."""
    from robosched.aliswc.expert import training_seeds
    from robosched.aliswc.policy import AliswcPolicy
    from robosched.aliswc.training.evaluate import VALID_SEEDS
    from robosched.generate import generate_instance
    from robosched.methods.greedy import greedy
    from robosched.methods.greedyplus import GreedyPlus
    from robosched.run import run_episode

    cfg = state["config"]
    insts = [generate_instance(s, cfg["tier"]) for s in training_seeds(VALID_SEEDS, 16)]
    ms = np.array([AliswcPolicy(model).play(i).makespan for i in insts])
    g = np.array([run_episode(i, greedy).makespan for i in insts])
    gp = np.array([run_episode(i, GreedyPlus()).makespan for i in insts])
    return float(np.mean(ms / g)), float(np.mean(ms / gp))


def _tier_makespans(checkpoint: Path | None, *, ltl: bool) -> dict[str, float]:
    """Mean makespan (a failure counts as T_max, as the paper's RL rows) and success rate of
    the checkpoint (the method ``aliswc`` with it), or of Greedy without one, on the 30 tier-1
    seeds, through robosched's run path (``robosched run --tier 1 [--ltl] --method aliswc
    --checkpoint``, in this process)."""
    from robosched.aliswc.method import aliswc_method
    from robosched.generate import generate_instance, tier_seeds
    from robosched.methods import get_method
    from robosched.run import evaluate

    method = get_method("greedy") if checkpoint is None else aliswc_method(checkpoint)
    insts = [generate_instance(s, "1", ltl=ltl) for s in tier_seeds(30)]
    got, _ = evaluate(method, insts)
    return {"makespan": got.makespan_all_mean, "success": got.success_rate}


def _untrained(state: dict[str, Any], seed: int, root: Path) -> Path:
    """The network a run started from (``train`` seeds torch with ``--seed`` first), saved as
    a checkpoint."""
    import torch

    from robosched.aliswc.model import ActorCritic
    from robosched.aliswc.policy import save_checkpoint
    from robosched.aliswc.train import TrainConfig

    cfg = TrainConfig(**{k: v for k, v in state["config"].items() if k != "resume"})
    torch.manual_seed(seed)
    stem = root / f"untrained_s{seed}"
    save_checkpoint(stem, ActorCritic(cfg.model_config()).eval(), {"train": cfg.to_dict()})
    return stem


def _pm(xs: list[float], fmt: str = "{:.3f}") -> str:
    return f"{fmt.format(np.mean(xs))} ± {fmt.format(np.std(xs))}"


def report(args: argparse.Namespace) -> str:
    """Table VI (markdown) from the runs in ``OUT``; also draws the figure."""
    from robosched.aliswc.policy import load_checkpoint

    root = Path(args.out)
    runs = {arm: {s: root / f"{arm}_s{s}" for s in args.seeds} for arm in ARMS}
    for dirs in runs.values():
        for d in dirs.values():
            if not (d / "latest.safetensors").exists():
                raise SystemExit(f"{d}: no checkpoint (run this script without --report first)")
    plot(runs, args.figure)
    greedy_ms = {ltl: _tier_makespans(None, ltl=bool(ltl))["makespan"] for ltl in (0, 1)}
    rows = []
    cells: dict[str, dict[str, list[float]]] = {}
    first = _state(next(iter(runs["shaped"].values())))
    candidates = {
        arm: {s: (d / "latest", _state(d)) for s, d in dirs.items()} for arm, dirs in runs.items()
    }
    candidates["untrained"] = {s: (_untrained(first, s, root), first) for s in args.seeds}
    for arm, seeds in candidates.items():
        c = cells.setdefault(arm, {})
        for stem, state in seeds.values():
            model, meta = load_checkpoint(stem)
            vg, vgp = _validation_vs_greedy(model, state)
            c.setdefault("valid_greedy", []).append(vg)
            c.setdefault("valid_greedy_plus", []).append(vgp)
            for ltl in (0, 1):
                got = _tier_makespans(stem, ltl=bool(ltl))
                c.setdefault(f"tier_{ltl}", []).append(got["makespan"] / greedy_ms[ltl])
                c.setdefault(f"success_{ltl}", []).append(got["success"])
            if arm != "untrained":
                ppo = _ppo(state)
                c.setdefault("steps", []).append(meta["env_steps"])
                c.setdefault("updates", []).append(meta["ppo_update"])
                c.setdefault("wall", []).append(state["wall"])
                c.setdefault("recorded", []).append(ppo[-1]["update"])
    head = (
        "| arm | seeds | validation / Greedy | validation / greedy+ | tier 1 / Greedy, "
        "no clauses | tier 1 / Greedy, with clauses | success (with clauses) | env steps "
        "| PPO updates | wall time (min) |"
    )
    rows = [head, "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for arm, c in cells.items():
        trained = arm != "untrained"
        steps = "0"
        if trained:
            steps = f"{int(np.mean(c['steps'])):,} ({min(c['steps']):,}-{max(c['steps']):,})"
        rows.append(
            f"| {arm} | {len(args.seeds)} | {_pm(c['valid_greedy'])} "
            f"| {_pm(c['valid_greedy_plus'])} | {_pm(c['tier_0'])} | {_pm(c['tier_1'])} "
            f"| {np.mean(c['success_1']):.0%} | {steps} "
            f"| {'-'.join(map(str, sorted(set(c['updates'])))) if trained else 0} "
            f"| {_pm([w / 60 for w in c['wall']], '{:.1f}') if trained else '-'} |"
        )
    per_seed = ["", "| arm | " + " | ".join(f"seed {s}" for s in args.seeds) + " |"]
    per_seed.append("|---|" + "---:|" * len(args.seeds))
    for arm, c in cells.items():
        per_seed.append(
            f"| {arm}: validation / Greedy | "
            + " | ".join(f"{v:.3f}" for v in c["valid_greedy"])
            + " |"
        )
    table = "\n".join(rows + per_seed) + "\n"
    if args.table:
        Path(args.table).write_text(table)
    return table


def plot(runs: dict[str, dict[int, Path]], out: str) -> None:
    """Fig. 6: validation makespan / greedy+'s and the training episodes' sparse return
    against environment steps, each seed thin, the mean over seeds thick."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    for (arm, dirs), color in zip(runs.items(), ("tab:blue", "tab:orange"), strict=False):
        hists = [_ppo(_state(d)) for d in dirs.values()]
        for side, key in ((left, "ratio_greedy_plus"), (right, "makespan")):
            xs, ys = [], []
            for h in hists:
                e = [x for x in h if key in x]
                x = np.array([p["env_steps"] for p in e])
                y = np.array([p[key] for p in e]) * (-1 if key == "makespan" else 1)
                side.plot(x, y, color=color, lw=0.7, alpha=0.45)
                xs.append(x)
                ys.append(y)
            n = min(len(x) for x in xs)
            side.plot(
                np.mean([x[:n] for x in xs], axis=0),
                np.mean([y[:n] for y in ys], axis=0),
                color=color,
                lw=2.2,
                label=f"{arm} ({len(hists)} seeds: mean thick, seeds thin)",
            )
    left.axhline(1.0, color="grey", ls="--", lw=1, label="greedy+")
    left.set_ylabel("validation makespan / greedy+ (16 instances)")
    right.set_ylabel("sparse return (-makespan) of the training episodes")
    for ax in (left, right):
        ax.xaxis.set_major_formatter(lambda v, _: f"{v / 1e3:.0f}k")
        ax.set_xlabel("environment steps (choice decisions)")
        ax.legend(fontsize=8)
    fig.suptitle("PPO from scratch at tier 1: progress shaping (lambda 10) against sparse")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    print(f"wrote {out}", file=sys.stderr)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="runs/shaping", help="the runs' folder (ARM_sSEED each)")
    ap.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    ap.add_argument("--cores", nargs="+", default=["0", "1"], help="one run per core at a time")
    ap.add_argument("--updates", type=int, default=36, help="PPO updates per run")
    ap.add_argument("--minutes", type=float, default=10.0, help="wall time per run, at most")
    ap.add_argument("--envs", type=int, default=64, help="envs of the batched rollouts")
    ap.add_argument("--checkpoint-every", type=int, default=3)
    ap.add_argument("--report", action="store_true", help="only read the runs in --out")
    ap.add_argument("--figure", default="docs/aliswc_shaping.png")
    ap.add_argument("--table", default=None, help="also write Table VI (markdown) here")
    args = ap.parse_args(argv)
    if args.updates < 1 or args.minutes <= 0 or args.envs < 1:
        ap.error("--updates and --envs must be >= 1 and --minutes > 0")
    if not args.report:
        run_all(args)
    print(report(args))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
