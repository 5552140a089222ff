"""examples/ppo_vector_env.py: a short run trains with finite losses on tier 1, its command line
works, and the loop docs/robosched.md shows is the example's own code."""

from __future__ import annotations

import math
import re
from pathlib import Path

import pytest

torch = pytest.importorskip("torch")
pytest.importorskip("gymnasium")

from tests.scripts import load_script  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "examples" / "ppo_vector_env.py"
DOC = ROOT / "docs" / "robosched.md"

ppo = load_script(EXAMPLE, "ppo_vector_env_example")


def test_a_short_run_trains_with_finite_losses() -> None:
    """Three iterations of 4 envs x 32 steps (384 steps): one row each, every loss finite,
    the tier-1 episodes that ended have a positive makespan."""
    cfg = ppo.Config(num_envs=4, num_steps=32, iterations=3, minibatches=2, epochs=2, seed=3)
    history = list(ppo.train(cfg))
    assert len(history) == 3
    assert all(math.isfinite(row["loss"]) for row in history)
    ended = [row for row in history if row["episodes"] > 0]
    assert all(row["makespan"] > 0 for row in ended)


def test_the_command_line_prints_one_line_per_iteration(capsys: pytest.CaptureFixture) -> None:
    """``main`` takes every Config field as an option and prints each iteration's loss."""
    assert ppo.main(["--num-envs", "2", "--num-steps", "16", "--iterations", "2"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert [line.split(":")[0] for line in lines] == ["iteration 0", "iteration 1"]


def test_the_docs_show_the_examples_code() -> None:
    """Every Python block of the docs' PPO section is part of the example, line for line."""
    text = DOC.read_text(encoding="utf-8")
    section = text[text.index("### A PPO loop") :]
    section = section[: section.index("\n## ")] if "\n## " in section else section
    blocks = re.findall(r"```python\n(.*?)```", section, flags=re.S)
    assert blocks
    source = EXAMPLE.read_text(encoding="utf-8")
    for block in blocks:
        assert block in source
