"""The PNG picture of a run (:func:`render_schedule`): the map at one time beside the Gantt chart
of every robot's segments.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from robosched.instance import Instance
from robosched.render.checks import check_inputs, out_path, positive, real, require_matplotlib
from robosched.render.map import MapArtists, formula_title, map_legend
from robosched.render.schedule import EPS, Schedule
from robosched.render.style import Style, figure, summary_title
from robosched.sim import SLEEP, EpisodeResult
from robosched.sim.masks import LOAD, MOVE, UNLOAD

if TYPE_CHECKING:
    from matplotlib.axes import Axes


__all__ = ["render_schedule"]


#: Segment kinds of the Gantt chart, in legend order, with their names and colours.
_KINDS = (
    (MOVE, "MOVE", "#4c72b0"),
    (LOAD, "LOAD", "#55a868"),
    (UNLOAD, "UNLOAD", "#dd8452"),
    (SLEEP, "SLEEP", "#b8b8b8"),
)


def _gantt(ax: Axes, sch: Schedule, style: Style, t: float) -> None:
    from matplotlib.collections import PolyCollection
    from matplotlib.patches import Patch, Rectangle

    R = sch.R
    for kind, _, colour in _KINDS:  # one collection of rectangles per kind (fast to draw)
        bars = np.array(
            [(s.start, s.end, s.robot) for s in sch.segments if s.kind == kind], dtype=float
        ).reshape(-1, 3)
        x0, x1, y = bars[:, 0], bars[:, 1], bars[:, 2]
        lo, hi = y - 0.36, y + 0.36
        verts = np.stack([np.c_[x0, lo], np.c_[x0, hi], np.c_[x1, hi], np.c_[x1, lo]], axis=1)
        ax.add_collection(PolyCollection(list(verts), facecolors=colour, linewidths=0))
    done = sch.completion[np.isfinite(sch.completion)]
    ax.plot(done, np.full(len(done), -1.0), ls="", marker="|", ms=7, color="#333333", mew=1.0)
    ax.set_yticks(range(-1, R))
    fs = 8 if R <= 20 else 6 if R <= 40 else 4.5
    ax.set_yticklabels(["tasks done", *(f"R{r}" for r in range(R))], fontsize=fs)
    key = ax.get_yaxis_transform()  # x in axes units, y in rows: a swatch of each robot's colour
    for r in range(R):
        ax.add_patch(
            Rectangle(
                (-0.014, r - 0.36), 0.01, 0.72, transform=key, color=style.colours[r],
                clip_on=False,
            )
        )  # fmt: skip
    ax.tick_params(axis="y", length=0, pad=9)
    ax.set_ylim(R - 0.4, -1.6)
    ax.set_xlim(0, sch.horizon * 1.02 or 1.0)
    ax.set_xlabel("time", loc="right")
    ax.grid(axis="x", color="#e4e4e4", lw=0.6)
    ax.set_axisbelow(True)
    res = sch.result
    mark = res.makespan if res.reason == "completed" else sch.end_time
    what = f"makespan {mark:.2f}" if res.reason == "completed" else f"{res.reason} at {mark:.2f}"
    ax.axvline(mark, color="black", ls=":", lw=1.3)
    ax.axvline(t, color="crimson", lw=1.2)
    top = ax.get_xaxis_transform()
    ax.text(mark, 1.005, what, transform=top, ha="center", va="bottom", fontsize=7.5)
    if abs(t - mark) > 0.04 * sch.horizon:
        ax.text(
            t, 1.005, f"t = {t:.2f}", transform=top, ha="center", va="bottom", fontsize=7.5,
            color="crimson",
        )  # fmt: skip
    ax.legend(
        handles=[Patch(color=colour, label=name) for _, name, colour in _KINDS],
        loc="upper center",
        bbox_to_anchor=(0.5, -0.04),
        ncol=len(_KINDS),
        fontsize=8,
        frameon=False,
    )


def render_schedule(
    instance: Instance,
    result: EpisodeResult,
    path: str | os.PathLike[str],
    *,
    time: float | None = None,
    title: str | None = None,
    dpi: int = 120,
) -> Path:
    """Write a PNG of a run: the map at one time (left) and the Gantt chart (right).

    The map shows depots, tasks filled by status at ``time``, each robot where it is at ``time``
    (interpolated along the move in progress), its route so far (the whole route when ``time``
    is None), precedence arrows, safety-forbidden nodes and precedence-blocked tasks. The Gantt
    chart shows every robot's MOVE / LOAD / UNLOAD / SLEEP segments, a line at ``time``, the
    makespan and the tasks' completion times.

    Args:
        instance: the instance that was run.
        result: its outcome, from an episode run with ``record=True``.
        path: the PNG file to write (must end in ``.png``; its folder must exist).
        time: the time the map shows, in ``[0, end]`` where ``end`` is the end of the last
            recorded segment; None for the end of the episode (``result.end_time``).
        title: the figure's title; None for a summary of the instance and the outcome.
        dpi: resolution, dots per inch (at most 600).

    Returns:
        The path written.

    Raises:
        ImportError: matplotlib is not installed.
        TypeError: an argument has the wrong type.
        ValueError: the result has no recorded segments or belongs to another instance, the
            path does not end in ``.png``, or ``time`` / ``dpi`` is out of range.
    """
    require_matplotlib()
    check_inputs(instance, result)
    out = out_path(path, ".png")
    dpi_ = positive("dpi", dpi, upper=600)
    if title is not None and not isinstance(title, str):
        raise TypeError(f"title must be a str or None, got {type(title).__name__}")
    sch = Schedule(instance, result)
    if time is None:
        t = sch.end_time
    else:
        t = real("time", time)
        if not 0 <= t <= sch.horizon + EPS:
            raise ValueError(f"time must be in [0, {sch.horizon:.4g}] (the run's span), got {t:g}")
    height = max(6.4, min(15.0, 2.6 + 0.17 * sch.R))
    fig = figure((15.0, height))
    grid = fig.add_gridspec(1, 2, width_ratios=[1.0, 1.1])
    ax_map = fig.add_subplot(grid[0, 0])
    ax_gantt = fig.add_subplot(grid[0, 1])
    style = Style(sch, map_inches=min(6.2, height - 1.6))
    artists = MapArtists(ax_map, sch, style)
    artists.update(t, whole_route=time is None)
    map_legend(ax_map, sch, style, ncol=4)
    formula_title(ax_map, sch)
    _gantt(ax_gantt, sch, style, t)
    ax_gantt.set_title("schedule", fontsize=10, pad=14)
    fig.suptitle(title if title is not None else summary_title(sch), fontsize=11)
    fig.savefig(out, format="png", dpi=dpi_)
    return out
