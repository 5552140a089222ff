"""benchmarks/nl2ltl_draws.py, run as a script: a translator's exact matches and missed rules on
a fresh draw, with a 95% interval that holds the observed rate."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("scipy")
ROOT = Path(__file__).resolve().parents[1]
ARGS = ("--translator", "rules", "--seed", "1", "--split", "simple")


def test_the_rule_baseline_on_one_draw_reports_its_rate_inside_its_interval() -> None:
    env = {
        **os.environ,
        "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]),
    }
    done = subprocess.run(
        [sys.executable, "benchmarks/nl2ltl_draws.py", *ARGS],
        capture_output=True,
        text=True,
        cwd=ROOT,
        env=env,
        timeout=300,
    )
    assert done.returncode == 0, done.stderr
    total = done.stdout.splitlines()[-1]
    m = re.fullmatch(
        r"\| rules \| simple \| (\d+) \| (\d+) \(([\d.]+)%\) \| ([\d.]+)%-([\d.]+)% \| (\d+) \|",
        total,
    )
    assert m, total
    rows, exact, rate, low, high, missed = m.groups()
    assert int(rows) == 2000
    assert float(low) <= float(rate) <= float(high)
    assert 0 < float(high) - float(low) < 5  # a Wilson interval on 2,000 rows
    assert int(missed) <= int(rows) - int(exact)  # only an error can miss a rule
