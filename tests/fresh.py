"""Run code in a fresh interpreter and see which modules it loaded (the start-up tests)."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap

__all__ = ["modules_loaded_by"]


def modules_loaded_by(code: str) -> set[str]:
    """Every module in ``sys.modules`` after ``code`` (dedented) ran in a new interpreter; an
    exception in ``code`` fails the calling test with its traceback."""
    script = (
        textwrap.dedent(code)
        + "\nimport json as _j, sys as _s\nprint(_j.dumps(sorted(_s.modules)))\n"
    )
    proc = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, timeout=120, check=False
    )
    assert proc.returncode == 0, proc.stderr
    return set(json.loads(proc.stdout.splitlines()[-1]))
