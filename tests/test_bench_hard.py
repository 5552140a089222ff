"""benchmarks/bench_hard.py, run as a script: its smoke run agrees with ltlf2dfa + MONA on every
family, the families have their published shapes, and a compile that hangs is cut off at the
timeout and ends its family."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

pytest.importorskip("ltlf2dfa.parser.ltlf")
pytestmark = pytest.mark.skipif(shutil.which("mona") is None, reason="MONA is not installed")

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "benchmarks" / "bench_hard.py"

# Runs the script with ltlshield.compile hanging in the forked children that time ours (the
# parent's warm-up compile still works), as a compile that never ends would.
HANGING = """
import os, runpy, sys, time
import ltlshield
parent, real = os.getpid(), ltlshield.compile
def compile(formula, **kw):
    if os.getpid() != parent:
        time.sleep(60)
    return real(formula, **kw)
ltlshield.compile = compile
sys.argv = [sys.argv[1], *sys.argv[2:]]
runpy.run_path(sys.argv[0], run_name="__main__")
"""


def _run(*args: str, hanging: bool = False) -> subprocess.CompletedProcess[str]:
    head = ["-c", HANGING] if hanging else []
    env = {
        **os.environ,
        "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]),
    }
    return subprocess.run(
        [sys.executable, *head, str(SCRIPT), *args],
        capture_output=True,
        text=True,
        cwd=ROOT,
        env=env,
        timeout=300,
    )


def _families() -> dict[str, str]:
    """Family name -> the line ``--list`` prints for it."""
    listed = _run("--list")
    assert listed.returncode == 0, listed.stderr
    return {line.split()[0]: line for line in listed.stdout.splitlines() if line.strip()}


def test_smoke_run_agrees_with_the_peer_on_every_family(tmp_path: Path) -> None:
    """``--smoke``: every family at tiny n, in a few seconds; every row compared, and agreeing."""
    out = tmp_path / "rows.json"
    t0 = time.perf_counter()
    done = _run("--smoke", "--json", str(out))
    elapsed = time.perf_counter() - t0
    assert done.returncode == 0, done.stdout + done.stderr
    payload = json.loads(out.read_text(encoding="utf-8"))
    rows = payload["rows"]
    families = _families()
    assert {r["family"] for r in rows} == set(families)
    bad = [(r["family"], r["n"], r["ours_status"], r["peer_status"], r["check"]) for r in rows]
    bad = [b for b, r in zip(bad, rows, strict=True) if r["agree"] is not True]
    assert not bad, bad
    assert all(r["ours_states"] == r["peer_states"] for r in rows)
    assert all(r["ours_ms"] > 0 and r["mona_ms"] > 0 and r["gen_ms"] > 0 for r in rows)
    assert set(payload["summary"]) == set(families)
    assert "gh-r" in done.stdout and "worst ratio" in done.stdout
    assert elapsed < 90, elapsed  # a few seconds on an idle machine, plus the interpreter's start

    formula = {(r["family"], r["n"]): r["formula"] for r in rows}
    assert formula["gh-r", 2] == "(G F p1 | F G p2) & (G F p2 | F G p3)"
    assert formula["ccj-alpha", 2] == "F (p1 & F p2) & F (q1 & F q2)"
    assert formula["u-left", 3] == "(p1 U p2) U p3"
    assert formula["gf-implies", 2] == "G F p1 & G F p2 -> G F q1 & G F q2"
    assert formula["safety", 5].count("G !p") == 5


def test_families_are_listed_with_their_range_of_n() -> None:
    """``--list``: each family with its first and largest n and its published shape."""
    families = _families()
    assert "n = 1..1000" in families["safety"]
    assert "n = 2..12" in families["u-left"]
    assert "(((p1 U p2) U p3) ... U pn)" in families["u-left"]


def test_a_hanging_compile_is_cut_off_and_ends_its_family(tmp_path: Path) -> None:
    """Ours killed at ``--timeout``, the row says so, and two in a row end the family."""
    out = tmp_path / "rows.json"
    t0 = time.perf_counter()
    done = _run(
        "--families",
        "and-f",
        "--timeout",
        "0.3",
        "--repeats",
        "1",
        "--json",
        str(out),
        hanging=True,
    )
    assert time.perf_counter() - t0 < 60
    assert done.returncode == 0, done.stdout + done.stderr
    rows = json.loads(out.read_text(encoding="utf-8"))["rows"]
    assert [(r["n"], r["ours_status"]) for r in rows] == [(1, "timeout"), (2, "timeout")]
    assert rows[0]["mona_ms"] is not None and rows[0]["agree"] is None
    assert any("stopped" in note for note in rows[-1]["notes"])
    assert "family stopped" in done.stdout
