"""How long the three command lines take to answer, from process start to exit.

    python benchmarks/startup.py                      # this checkout
    python benchmarks/startup.py --against HEAD~5     # side by side with another revision

Each command runs ``--runs`` times (default 15) as ``python -m PACKAGE ...``; the table gives the
median wall time and, with ``--against``, the other revision's median and the ratio. Runs of the
two checkouts alternate, so load on the machine hits both alike. ``python -c pass`` is the floor:
the interpreter's own start with this environment's site packages.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

COMMANDS: list[tuple[str, list[str]]] = [
    ("python -c pass", ["-c", "pass"]),
    ("ltlshield check 'G !a'", ["-m", "ltlshield", "check", "G !a"]),
    (
        "ltlshield check --trace",
        ["-m", "ltlshield", "check", "G !visit(r3,n12)", "--trace", "visit(r1,n2); visit(r3,n12)"],
    ),
    ("ltlshield --help", ["-m", "ltlshield", "--help"]),
    ("nl2ltl --help", ["-m", "nl2ltl", "--help"]),
    (
        "nl2ltl translate (tier 1's sizes)",
        [
            "-m",
            "nl2ltl",
            "translate",
            *("--agents", "9", "--tasks", "15", "--depots", "3"),
            "Robot 3 must never enter task 5.",
        ],
    ),
    ("robosched --help", ["-m", "robosched", "--help"]),
]


def _time_once(argv: list[str], checkout: Path) -> float:
    env = dict(os.environ, PYTHONPATH=str(checkout))  # this checkout's packages come first
    start = time.perf_counter()
    subprocess.run(
        [sys.executable, *argv],
        cwd=checkout,
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        check=False,
    )
    return time.perf_counter() - start


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=15, help="runs of each command (default 15)")
    parser.add_argument("--against", metavar="REV", help="a git revision to time side by side")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        checkouts = {"this": ROOT}
        if args.against:
            other = Path(tmp) / "other"
            subprocess.run(
                ["git", "-C", str(ROOT), "worktree", "add", "--detach", str(other), args.against],
                check=True,
                capture_output=True,
            )
            checkouts[args.against] = other
        try:
            _report(checkouts, args.runs)
        finally:
            if args.against:
                subprocess.run(
                    ["git", "-C", str(ROOT), "worktree", "remove", "--force", str(other)],
                    check=False,
                    capture_output=True,
                )
    return 0


def _report(checkouts: dict[str, Path], runs: int) -> None:
    names = list(checkouts)
    width = max(len(label) for label, _ in COMMANDS) + 2
    head = f"{'command':<{width}}" + "".join(f"{name + ' (s)':>14}" for name in names)
    print(head + (f"{'ratio':>8}" if len(names) == 2 else ""))
    for label, argv in COMMANDS:
        times: dict[str, list[float]] = {name: [] for name in names}
        for path in checkouts.values():  # warm the file cache and .pyc files once
            _time_once(argv, path)
        for _ in range(runs):
            for name, path in checkouts.items():
                times[name].append(_time_once(argv, path))
        medians = [statistics.median(times[name]) for name in names]
        row = f"{label:<{width}}" + "".join(f"{m:>14.3f}" for m in medians)
        if len(names) == 2:
            row += f"{medians[0] / medians[1]:>8.2f}"
        print(row, flush=True)


if __name__ == "__main__":
    raise SystemExit(main())
