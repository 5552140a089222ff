"""benchmarks/bench_gym.py, run as a script at tiny settings: its table and JSON have every
environment and setting, its mask guard fails loudly on a wrong hand mask, and its labels say what
MiniGrid's step then does (the timings themselves are not checked)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tests.scripts import load_script

pytest.importorskip("minigrid")
gymnasium = pytest.importorskip("gymnasium")

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "benchmarks" / "bench_gym.py"
TINY = ("--steps", "24", "--repeats", "2", "--chunk", "10")

# Runs the script's main with the lava hand mask allowing everything, as a buggy one would.
BROKEN_HAND = """
import os, sys
sys.path.insert(0, os.path.dirname(sys.argv[1]))
import bench_gym, gym_cases
gym_cases.HandLava.compute = lambda self, env: gym_cases.np.ones(7, dtype=gym_cases.np.int8)
raise SystemExit(bench_gym.main(sys.argv[2:]))
"""


def _run(*args: str, head: tuple[str, ...] = ()) -> subprocess.CompletedProcess[str]:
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
        timeout=120,
    )


def _cases_module():
    return load_script(SCRIPT.parent / "gym_cases.py", "gym_cases")


def test_a_tiny_run_reports_every_setting_of_every_env(tmp_path: Path) -> None:
    """Three envs, five settings each, in the table and in the JSON: bare has no overhead, the
    hand mask's ratio to itself is 1, every run timed; the masks were checked at every step."""
    out = tmp_path / "gym.json"
    done = _run(*TINY, "--json", str(out))
    assert done.returncode == 0, done.stdout + done.stderr
    payload = json.loads(out.read_text(encoding="utf-8"))
    settings = ["bare", "hand", "label", "labels", "full"]
    assert payload["settings"] == settings
    assert payload["timer"] == "time.process_time_ns" and payload["goal_ratio"] == 1.5
    envs = payload["envs"]
    assert list(envs) == ["LavaGapS5", "DoorKey-5x5", "LavaCrossingS9N1"]
    assert envs["DoorKey-5x5"]["rule"] == "!toggle(door) W has(key)"
    assert envs["LavaGapS5"]["rule"] == envs["LavaCrossingS9N1"]["rule"] == "G !at(lava)"
    for name, res in envs.items():
        assert list(res["settings"]) == settings, name
        assert res["masks_checked"] == 48
        rows = res["settings"]
        for key in ("overhead_us", "ratio_to_hand", "own_us", "own_ratio_to_hand"):
            assert rows["bare"][key] is None, key
        for s, row in rows.items():
            assert len(row["runs_us"]) == 2 and all(us > 0 for us in row["runs_us"]), (name, s)
            # MiniGrid's step is inside the setting's step: what is left of it is smaller
            assert all(
                0 < own < us for own, us in zip(row["runs_own_us"], row["runs_us"], strict=True)
            ), (name, s)
            assert row["us_per_step"] > 0
        for key in ("ratio_to_hand", "own_ratio_to_hand"):
            if rows["hand"][key] is not None:  # None when noise leaves it <= 0
                assert rows["hand"][key] == pytest.approx(1.0)
    table = [line for line in done.stdout.splitlines() if line.startswith("| ")]
    assert len(table) == 1 + 3 * 5  # the header and a row per env and setting
    assert table[0].startswith("| env | setting | us/step | own work us/step | / hand's |")
    assert done.stdout.count("goal <= 1.5") == 3


def test_a_hand_mask_that_differs_from_the_shield_stops_the_bench() -> None:
    """A hand mask that never blocks forward into lava: the bench exits 1 naming the step and
    both masks, instead of timing settings that do different work."""
    done = _run(*TINY, "--envs", "LavaGapS5", head=("-c", BROKEN_HAND))
    assert done.returncode == 1, done.stdout + done.stderr
    assert "masks differ" in done.stderr and "LavaGapS5" in done.stderr
    assert "'label' gives" in done.stderr
    assert "| env |" not in done.stdout


@pytest.mark.parametrize("case_index", [0, 1, 2])
def test_the_labels_predict_what_minigrid_does(case_index: int) -> None:
    """On random walks over every action, label(env, a) is labels(env)[a] for every action, and
    the atoms of the action taken are what MiniGrid's step then did: at(lava) iff the agent
    stands in lava, has(key) iff it holds the key, toggle(door) iff it toggled the door."""
    bg = _cases_module()
    case = bg.CASES[case_index]
    env = gymnasium.make(case.env_id)
    rng = np.random.default_rng(case_index)
    seen: set[str] = set()
    for episode in range(4):
        env.reset(seed=episode)
        u = env.unwrapped
        for _ in range(150):
            events = list(case.labels(u))
            assert events == [case.label(u, a) for a in range(bg.N_ACTIONS)]
            action = int(rng.integers(bg.N_ACTIONS))
            front = u.grid.get(*u.front_pos)
            toggled = action == bg.TOGGLE and front is not None and front.type == "door"
            atoms = {a.strip() for a in events[action].split(",") if a.strip()}
            seen |= atoms
            _, _, terminated, truncated, _ = env.step(action)
            here = u.grid.get(*u.agent_pos)
            assert ("at(lava)" in atoms) == (here is not None and here.type == "lava")
            assert ("has(key)" in atoms) == bg.holds_key(u)
            assert ("toggle(door)" in atoms) == toggled
            if terminated or truncated:
                break
    rule_atoms = {
        "G !at(lava)": {"at(lava)"},
        "!toggle(door) W has(key)": {"toggle(door)", "has(key)"},
    }
    assert seen == rule_atoms[case.rule]  # every atom of the rule was predicted, and checked
