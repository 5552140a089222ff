"""benchmarks/bench_aliswc_train.py, run as a script at tiny settings: its table and JSON have a
row per tier and size with every rate measured and positive (the rates themselves are not
checked)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("torch")
pytest.importorskip("gymnasium")

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "benchmarks" / "bench_aliswc_train.py"


@pytest.mark.slow
def test_a_tiny_run_reports_every_tier_and_size(tmp_path: Path) -> None:
    out = tmp_path / "train.json"
    env = {
        **os.environ,
        "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]),
    }
    done = subprocess.run(
        [
            sys.executable,
            str(SCRIPT),
            "--tiers",
            "1",
            "--sizes",
            "8:1",
            "16:1",
            "--envs",
            "1",
            "--run-dir",
            str(tmp_path / "run"),
            "--json",
            str(out),
        ],
        capture_output=True,
        text=True,
        cwd=ROOT,
        env=env,
        timeout=300,
    )
    assert done.returncode == 0, done.stderr
    rows = json.loads(out.read_text())
    assert [(r["tier"], r["d_model"], r["layers"]) for r in rows] == [("1", 8, 1), ("1", 16, 1)]
    for r in rows:
        assert r["transitions"] > 0 and r["per_env_transitions"] > 0
        rates = ("batched_per_s", "per_env_per_s", "update_per_s", "end_to_end_batched_per_s")
        assert all(r[k] > 0 for k in rates)
        assert r["end_to_end_batched_per_s"] < min(r["batched_per_s"], r["update_per_s"])
    assert done.stdout.count("\n| 1 |") == 2
    bad = subprocess.run(
        [sys.executable, str(SCRIPT), "--sizes", "7:1"], capture_output=True, text=True, env=env
    )
    assert bad.returncode == 2 and "multiple of 4" in bad.stderr
