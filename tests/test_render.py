"""Tests of robosched.render: PNG pictures (map + Gantt chart) and GIFs of recorded runs."""

from __future__ import annotations

import math
import subprocess
import sys
import textwrap
from dataclasses import replace
from pathlib import Path

import pytest

pytest.importorskip("matplotlib")

from PIL import Image

from ltlshield.parse import as_formula
from robosched.generate import generate_instance, tier_seeds
from robosched.instance import Instance
from robosched.methods import greedy
from robosched.render import render_gif, render_schedule
from robosched.render.schedule import Schedule
from robosched.run import run_episode
from robosched.sim import EpisodeResult, Params
from robosched.sim.masks import MOVE

ROOT = Path(__file__).resolve().parents[1]
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def tier1() -> tuple[Instance, EpisodeResult]:
    inst = generate_instance(tier_seeds()[0], tier=1, ltl=True)
    return inst, run_episode(inst, greedy, record=True)


def _png(path: Path) -> tuple[int, int]:
    assert path.read_bytes()[:8] == PNG_MAGIC
    with Image.open(path) as im:
        im.verify()
    with Image.open(path) as im:
        return im.size


@pytest.mark.parametrize("when", ["end", "mid"])
def test_png_is_written(tier1, tmp_path, when):
    """A tier-1 run with clauses renders to a valid PNG, at the end and mid-episode."""
    inst, res = tier1
    assert inst.clauses and res.segments
    time = None if when == "end" else res.makespan / 2
    out = render_schedule(inst, res, tmp_path / "schedule.png", time=time, dpi=60)
    assert out == tmp_path / "schedule.png"
    w, h = _png(out)
    assert w > 400 and h > 200


def test_png_depends_on_time(tier1, tmp_path):
    """The picture changes with the rendered time (robots, routes and tasks move on)."""
    inst, res = tier1
    a = render_schedule(inst, res, tmp_path / "a.png", time=1.0, dpi=50)
    b = render_schedule(inst, res, tmp_path / "b.png", time=res.makespan * 0.8, dpi=50)
    with Image.open(a) as ia, Image.open(b) as ib:
        assert ia.size == ib.size
        assert ia.tobytes() != ib.tobytes()


def test_gif_has_frames(tier1, tmp_path):
    """render_gif writes an animated GIF with one frame per requested time step, at the fps."""
    inst, res = tier1
    out = render_gif(inst, res, tmp_path / "run.gif", frames=4, fps=5, dpi=40)
    assert out.read_bytes()[:6] in (b"GIF87a", b"GIF89a")
    with Image.open(out) as im:
        assert getattr(im, "n_frames", 1) == 4
        assert im.info["duration"] == 200
        assert im.size[0] > 100 and im.size[1] > 100


@pytest.mark.parametrize("render", [render_schedule, render_gif])
def test_empty_segments_is_a_clear_error(tier1, tmp_path, render):
    """A result without a recorded schedule raises ValueError that says to use record=True."""
    inst, res = tier1
    suffix = ".png" if render is render_schedule else ".gif"
    with pytest.raises(ValueError, match="record=True"):
        render(inst, replace(res, segments=()), tmp_path / f"x{suffix}")
    unrecorded = run_episode(inst, greedy)
    with pytest.raises(ValueError, match="record=True"):
        render(inst, unrecorded, tmp_path / f"x{suffix}")
    assert not list(tmp_path.iterdir())


@pytest.mark.parametrize(
    ("kwargs", "error"),
    [
        ({"time": -1.0}, ValueError),
        ({"time": 1e6}, ValueError),
        ({"time": math.nan}, ValueError),
        ({"time": "5"}, TypeError),
        ({"time": True}, TypeError),
        ({"dpi": 0}, ValueError),
        ({"dpi": 10_000}, ValueError),
        ({"title": 3}, TypeError),
    ],
)
def test_schedule_options_are_validated(tier1, tmp_path, kwargs, error):
    """Out-of-range or mistyped keyword options of render_schedule raise before any drawing."""
    inst, res = tier1
    with pytest.raises(error):
        render_schedule(inst, res, tmp_path / "x.png", **kwargs)


@pytest.mark.parametrize(
    ("kwargs", "error"),
    [
        ({"frames": 1}, ValueError),
        ({"frames": 2.5}, TypeError),
        ({"fps": 0}, ValueError),
        ({"fps": 1000}, ValueError),
        ({"dpi": -5}, ValueError),
    ],
)
def test_gif_options_are_validated(tier1, tmp_path, kwargs, error):
    """Out-of-range or mistyped keyword options of render_gif raise before any drawing."""
    inst, res = tier1
    with pytest.raises(error):
        render_gif(inst, res, tmp_path / "x.gif", **kwargs)


def test_paths_and_inputs_are_validated(tier1, tmp_path):
    """A wrong file suffix, a non-path, or a result of another instance is refused."""
    inst, res = tier1
    with pytest.raises(ValueError, match=r"\.png"):
        render_schedule(inst, res, tmp_path / "x.jpg")
    with pytest.raises(ValueError, match=r"\.gif"):
        render_gif(inst, res, tmp_path / "x.png")
    with pytest.raises(TypeError):
        render_schedule(inst, res, 42)  # type: ignore[arg-type]
    with pytest.raises(TypeError):
        render_schedule(res, res, tmp_path / "x.png")  # type: ignore[arg-type]
    other = generate_instance(tier_seeds()[0], tier=2, ltl=True)
    with pytest.raises(ValueError, match="another instance"):
        render_schedule(other, res, tmp_path / "x.png")


def test_missing_matplotlib_names_the_extra(tier1, tmp_path, monkeypatch):
    """Without matplotlib, both functions raise ImportError saying to install the viz extra."""
    inst, res = tier1
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    for render, name in ((render_schedule, "x.png"), (render_gif, "x.gif")):
        with pytest.raises(ImportError, match=r"pip install '\.\[viz\]' in the ltlshield checkout"):
            render(inst, res, tmp_path / name)


def test_no_pyplot_and_no_import_time_matplotlib(tmp_path):
    """Importing robosched.render loads no matplotlib; rendering never touches pyplot."""
    script = textwrap.dedent(
        f"""
        import sys
        import robosched.render as render
        assert "matplotlib" not in sys.modules, "matplotlib imported with the package"
        from robosched.generate import generate_instance, tier_seeds
        from robosched.methods import greedy
        from robosched.run import run_episode
        inst = generate_instance(tier_seeds()[0], tier=1, ltl=True)
        res = run_episode(inst, greedy, record=True)
        render.render_schedule(inst, res, {str(tmp_path / "p.png")!r}, dpi=30)
        assert "matplotlib.pyplot" not in sys.modules, "pyplot was imported"
        """
    )
    proc = subprocess.run(
        [sys.executable, "-c", script], cwd=ROOT, capture_output=True, text=True, timeout=60
    )
    assert proc.returncode == 0, proc.stderr
    assert (tmp_path / "p.png").read_bytes()[:8] == PNG_MAGIC


def test_failed_runs_and_formula_clauses_render(tier1, tmp_path):
    """A run stopped by the time limit, with general formulas among the clauses, still renders."""
    inst, _ = tier1
    extra = (as_formula("F done(t1)"), as_formula("G(visit(r0, n5) -> F done(t4))"))
    inst = replace(inst, clauses=inst.clauses + extra)
    res = run_episode(inst, greedy, record=True, params=Params(t_max=8.0))
    assert not res.success and res.reason == "time limit"
    _png(render_schedule(inst, res, tmp_path / "fail.png", time=4.0, dpi=50))
    with Image.open(render_gif(inst, res, tmp_path / "fail.gif", frames=2, dpi=30)) as im:
        assert getattr(im, "n_frames", 1) == 2


def test_large_instance_renders(tmp_path):
    """A tier-4 run (36 robots, 100 tasks: task labels left out) renders to a PNG."""
    inst = generate_instance(tier_seeds()[0], tier=4, ltl=True)
    res = run_episode(inst, greedy, record=True)
    w, h = _png(render_schedule(inst, res, tmp_path / "t4.png", time=res.makespan / 3, dpi=40))
    assert w > 300 and h > 200


def test_positions_interpolate_moves(tier1):
    """A robot halfway through a MOVE is drawn halfway between its origin and destination."""
    inst, res = tier1
    sch = Schedule(inst, res)
    move = next(s for s in res.segments if s.kind == MOVE and s.end - s.start > 0.5)
    xy, at = sch.positions((move.start + move.end) / 2)
    mid = (sch.xy[move.origin] + sch.xy[move.node]) / 2
    assert at[move.robot] == -1
    assert xy[move.robot] == pytest.approx(mid)
    xy, at = sch.positions(move.end)
    assert at[move.robot] == move.node
    xy, at = sch.positions(0.0)
    assert list(at) == list(inst.robot_start_depot)


def test_task_states_follow_completions_and_precedence(tier1):
    """Tasks count as done from their completion time; a successor is blocked until then."""
    inst, res = tier1
    sch = Schedule(inst, res)
    assert sch.precedence
    a, b = sch.precedence[0]
    before = res.completion_times[a] - 1e-6
    assert not sch.done(before)[a]
    assert b in sch.waiting(sch.done(before))
    after = sch.done(res.completion_times[a])
    assert after[a]
    assert b not in sch.waiting(after)
    assert sch.done(res.end_time).all()
