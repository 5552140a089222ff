"""benchmarks/bench_vec_env.py, run as a script at tiny settings: its table and JSON have every
setting, each timed and with steps, the ratio line says whether the goal was met (the timings
themselves are not checked)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("gymnasium")

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "benchmarks" / "bench_vec_env.py"
PROFILE = ROOT / "benchmarks" / "profile_vec_env.py"


def _run(*args: str, script: Path = SCRIPT) -> subprocess.CompletedProcess[str]:
    env = {
        **os.environ,
        "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]),
    }
    return subprocess.run(
        [sys.executable, str(script), *args],
        capture_output=True,
        text=True,
        cwd=ROOT,
        env=env,
        timeout=120,
    )


def test_a_tiny_run_reports_every_setting(tmp_path: Path) -> None:
    """Five settings in the table and the JSON, each with steps, CPU time and its ratio to the
    single env (1 for itself); the vector settings count every env's steps."""
    out = tmp_path / "vec.json"
    done = _run(
        "--envs", "3", "--tier", "1", "--seconds", "0.3", "--round", "0.1", "--json", str(out)
    )
    assert done.returncode == 0, done.stdout + done.stderr
    payload = json.loads(out.read_text(encoding="utf-8"))
    assert (payload["tier"], payload["envs"], payload["goal_ratio"]) == ("1", 3, 20.0)
    rows = payload["settings"]
    assert list(rows) == [
        "single",
        "vector",
        "vector (copy)",
        "simulators",
        "simulators, no draws",
    ]
    for name, row in rows.items():
        assert row["steps"] > 0 and row["cpu_s"] >= 0.3 and row["steps_per_s"] > 0, name
    assert rows["single"]["ratio_to_single"] == pytest.approx(1.0)
    assert rows["vector"]["steps"] % 3 == 0 and rows["simulators"]["steps"] % 3 == 0
    assert payload["ratio"] == rows["vector"]["ratio_to_single"]
    table = [line for line in done.stdout.splitlines() if line.startswith("| ")]
    assert table[0] == "| setting (tier 1, 3 envs) | steps/s | us/step | / single |"
    assert len(table) == 1 + 5
    verdict = "met" if payload["ratio"] >= 20 else "not met"
    assert f"(goal >= 20x: {verdict})" in done.stdout


def test_bad_options_are_refused() -> None:
    """A non-positive number of envs is a usage error (exit 2)."""
    done = _run("--envs", "0")
    assert done.returncode == 2
    assert "must be positive" in done.stderr


def _pieces(*args: str) -> tuple[dict[str, float], str]:
    done = _run("--envs", "2", "--tier", "1", "--steps", "20", *args, script=PROFILE)
    assert done.returncode == 0, done.stdout + done.stderr
    rows = [line.split(" | ") for line in done.stdout.splitlines() if line.startswith("| ")]
    assert rows[1][2].startswith("100.0%")  # the step itself
    return {r[0].lstrip("| .").strip(): float(r[1]) for r in rows[1:]}, done.stdout


def test_the_profile_times_every_piece_of_a_step() -> None:
    """profile_vec_env.py at tiny settings: one row per timed piece, each a share of ``step``
    (itself 100%), a piece's parts inside its time; compiled episodes without clauses, the
    simulator objects with them."""
    pieces, out = _pieces()
    assert "as compiled arrays" in out and len(pieces) == 8
    assert 0 < pieces["kernel.step_all"] <= pieces["step"]
    assert pieces["generate_instance"] <= pieces["_start"]
    pieces, out = _pieces("--ltl")
    assert "as simulator objects" in out and len(pieces) == 12
    assert 0 < pieces["Simulator.step"] <= pieces["lockstep.advance"] <= pieces["step"]
    assert pieces["BatchObserver._task_rows"] <= pieces["BatchObserver.update"]
