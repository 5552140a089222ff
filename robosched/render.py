"""Pictures of a recorded schedule: the map of a run, its Gantt chart (PNG) and an animated GIF.

The map follows Fig. 5 of the ALIS-WC paper: robots are coloured circles ``R0..Rn``, depots red
triangles, tasks squares filled by status (done or pending). Each robot's route is a thin dashed
line in its colour with small arrowheads; a solid arrow from task A to task B is a sequential
clause "A before B". A safety clause that forbids a node to a robot draws a red ``x`` and red
hatching on it, with a note naming the robot; a task whose predecessor is not done yet at the
rendered time is hatched in orange and noted "blocked". Other formulas are listed above the map.
The Gantt chart has one row per robot and one colour per segment kind (MOVE, LOAD, UNLOAD,
SLEEP), a vertical line at the rendered time, the makespan and the tasks' completion times.

matplotlib is an optional dependency (``pip install '.[viz]'`` in the ltlshield checkout): it is
imported inside the functions, which draw on a :class:`matplotlib.figure.Figure` with the Agg
canvas and never touch pyplot's global state or the backend setting. The episode must have been
run with ``record=True``, which keeps its :class:`~robosched.sim.Segment` list::

    from robosched.generate import generate_instance, tier_seeds
    from robosched.methods import greedy
    from robosched.run import run_episode

    inst = generate_instance(tier_seeds()[0], tier=1, ltl=True)
    res = run_episode(inst, greedy, record=True)
    render_schedule(inst, res, "schedule.png")
    render_schedule(inst, res, "midway.png", time=10.0)
    render_gif(inst, res, "run.gif", frames=60, fps=8)
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ltlshield import SafetyClause, SequentialClause
from ltlshield.printer import to_string
from robosched.instance import Instance
from robosched.sim import SLEEP, EpisodeResult
from robosched.sim.masks import LOAD, MOVE, UNLOAD

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

__all__ = ["render_gif", "render_schedule"]

_MPL_MISSING = "robosched render needs matplotlib: pip install '.[viz]' in the ltlshield checkout"

#: Segment kinds of the Gantt chart, in legend order, with their names and colours.
_KINDS = (
    (MOVE, "MOVE", "#4c72b0"),
    (LOAD, "LOAD", "#55a868"),
    (UNLOAD, "UNLOAD", "#dd8452"),
    (SLEEP, "SLEEP", "#b8b8b8"),
)
_DONE = "#7ccf7c"  # task fill: completed
_PENDING = "#ffffff"  # task fill: not completed yet
_WAITING = "#fde3c8"  # task fill: not completed, a predecessor is not done
_SAFETY = "#d62728"  # safety marks
_BLOCKED = "#e67e22"  # precedence-blocked hatching and notes
_PRECEDENCE = "#5b2c83"  # precedence arrows
_DEPOT = "#e31a1c"
_EPS = 1e-9
#: Above this many tasks the map leaves out task labels; above this many robots, robot labels
#: shrink and the markers get smaller.
_MAX_TASK_LABELS = 40
_MANY_ROBOTS = 12
_MAX_FORMULA_LINES = 6


# -- validation -------------------------------------------------------------------------------


def _require_matplotlib() -> None:
    try:
        import matplotlib  # noqa: F401
    except ImportError as err:
        raise ImportError(_MPL_MISSING) from err


def _real(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float | np.integer | np.floating):
        raise TypeError(f"{name} must be a number, got {type(value).__name__} {value!r}")
    out = float(value)
    if not math.isfinite(out):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return out


def _positive(name: str, value: Any, *, upper: float | None = None) -> float:
    out = _real(name, value)
    if out <= 0 or (upper is not None and out > upper):
        rng = f"in (0, {upper:g}]" if upper is not None else "positive"
        raise ValueError(f"{name} must be {rng}, got {value!r}")
    return out


def _count(name: str, value: Any, *, minimum: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int | np.integer):
        raise TypeError(f"{name} must be an int, got {type(value).__name__} {value!r}")
    if value < minimum:
        raise ValueError(f"{name} must be at least {minimum}, got {value}")
    return int(value)


def _out_path(path: Any, suffix: str) -> Path:
    if not isinstance(path, str | os.PathLike):
        raise TypeError(f"path must be a str or os.PathLike, got {type(path).__name__}")
    out = Path(path)
    if out.suffix.lower() != suffix:
        raise ValueError(f"path must end in {suffix} (the file is written as {suffix[1:]}): {out}")
    return out


def _check_inputs(instance: Any, result: Any) -> None:
    if not isinstance(instance, Instance):
        raise TypeError(f"instance must be a robosched.Instance, got {type(instance).__name__}")
    if not isinstance(result, EpisodeResult):
        raise TypeError(f"result must be a robosched.EpisodeResult, got {type(result).__name__}")
    if not result.segments:
        raise ValueError(
            "the result has no recorded schedule (result.segments is empty): "
            "run the episode with record=True"
        )
    if len(result.completion_times) != instance.num_tasks:
        raise ValueError(
            f"the result has {len(result.completion_times)} completion times but the instance "
            f"has {instance.num_tasks} tasks: the result belongs to another instance"
        )
    robots, nodes = instance.num_agents, instance.num_nodes
    for s in result.segments:
        origin_ok = 0 <= s.origin < nodes if s.kind == MOVE else s.origin < nodes
        if not (0 <= s.robot < robots and 0 <= s.node < nodes and origin_ok):
            raise ValueError(
                f"segment {s} names a robot or node the instance does not have "
                f"({robots} robots, {nodes} nodes): the result belongs to another instance"
            )


# -- the schedule, queried at any time ---------------------------------------------------------


class _Schedule:
    """A recorded run, indexed for queries at any time: positions, routes, task states."""

    def __init__(self, instance: Instance, result: EpisodeResult) -> None:
        self.instance = instance
        self.result = result
        self.D, self.T, self.R = instance.num_depots, instance.num_tasks, instance.num_agents
        self.xy = instance.node_positions()
        # SLEEP segments are logged when the robot wakes: order by start here
        segs = sorted(result.segments, key=lambda s: (s.start, s.end, s.robot))
        self.segments = segs
        self.by_robot: list[list[Any]] = [[] for _ in range(self.R)]
        for s in segs:
            self.by_robot[s.robot].append(s)
        self.starts = [np.array([s.start for s in rs], dtype=float) for rs in self.by_robot]
        moves = [s for s in segs if s.kind == MOVE]
        self.mv_robot = np.array([s.robot for s in moves], dtype=int)
        self.mv_start = np.array([s.start for s in moves], dtype=float)
        self.mv_end = np.array([s.end for s in moves], dtype=float)
        self.mv_a = self.xy[np.array([s.origin for s in moves], dtype=int)].reshape(-1, 2)
        self.mv_b = self.xy[np.array([s.node for s in moves], dtype=int)].reshape(-1, 2)
        self.completion = np.array(result.completion_times, dtype=float)
        self.end_time = float(result.end_time)
        self.horizon = max(self.end_time, max(s.end for s in segs))
        self.forbidden: dict[int, list[int]] = {}
        self.precedence: list[tuple[int, int]] = []
        self.formulas: list[str] = []
        for c in instance.clauses:
            if isinstance(c, SafetyClause):
                self.forbidden.setdefault(c.node_id, []).append(c.agent_id)
            elif isinstance(c, SequentialClause):
                self.precedence.append((c.predecessor_task_id, c.successor_task_id))
            else:
                self.formulas.append(to_string(c))
        D = self.D
        self.clause_tasks = sorted(
            {t for pair in self.precedence for t in pair}
            | {n - D for n in self.forbidden if n >= D}
        )

    def positions(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """Every robot's point at time ``t`` and the node it stands at (-1 while moving)."""
        xy = np.empty((self.R, 2))
        at = np.full(self.R, -1, dtype=int)
        for r in range(self.R):
            i = int(np.searchsorted(self.starts[r], t, side="right")) - 1
            if i < 0:
                at[r] = self.instance.robot_start_depot[r]
                xy[r] = self.xy[at[r]]
                continue
            s = self.by_robot[r][i]
            if s.kind == MOVE and t < s.end and s.end > s.start:
                f = (t - s.start) / (s.end - s.start)
                xy[r] = self.xy[s.origin] + f * (self.xy[s.node] - self.xy[s.origin])
            else:
                at[r] = s.node
                xy[r] = self.xy[s.node]
        return xy, at

    def routes(self, t: float | None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The moves begun by time ``t`` (all when None), cut at ``t``: ``(M, 2, 2)`` lines,
        their robots, and whether each has passed the point where its arrowhead is drawn."""
        if t is None:
            keep = np.ones(len(self.mv_start), dtype=bool)
            frac = np.ones(len(self.mv_start))
        else:
            keep = self.mv_start < t
            dur = np.maximum(self.mv_end - self.mv_start, _EPS)
            frac = np.clip((t - self.mv_start) / dur, 0.0, 1.0)
        a, b, f = self.mv_a[keep], self.mv_b[keep], frac[keep]
        lines = np.stack([a, a + f[:, None] * (b - a)], axis=1)
        return lines, self.mv_robot[keep], f >= _ARROW_AT

    def done(self, t: float) -> np.ndarray:
        """Per task: completed by time ``t``."""
        with np.errstate(invalid="ignore"):
            out: np.ndarray = self.completion <= t + _EPS
        return out

    def waiting(self, done: np.ndarray) -> dict[int, list[int]]:
        """Pending tasks blocked by a precedence clause, with the predecessors not done yet."""
        out: dict[int, list[int]] = {}
        for a, b in self.precedence:
            if not done[a] and not done[b]:
                out.setdefault(b, []).append(a)
        return out


#: Where along a move its arrowhead sits (off the middle, so that the two directions of an edge
#: travelled both ways do not overlap).
_ARROW_AT = 0.6


def _arrowheads(a: np.ndarray, b: np.ndarray, size: float) -> np.ndarray:
    """Triangles ``(M, 3, 2)`` pointing from ``a`` to ``b``, at ``_ARROW_AT`` of the way."""
    d = b - a
    n = np.linalg.norm(d, axis=1, keepdims=True)
    u = np.divide(d, n, out=np.zeros_like(d), where=n > 0)
    v = np.stack([-u[:, 1], u[:, 0]], axis=1)
    p = a + _ARROW_AT * d
    tip = p + u * size * 0.6
    back = p - u * size * 0.4
    tri: np.ndarray = np.stack([tip, back + v * size * 0.4, back - v * size * 0.4], axis=1)
    return tri.reshape(-1, 3, 2)


# -- the map ----------------------------------------------------------------------------------


def _robot_colours(n: int) -> np.ndarray:
    from matplotlib import colormaps

    if n <= 9:  # tab10 without its red, the depots' colour
        return np.array(colormaps["tab10"]([0, 1, 2, 4, 5, 6, 7, 8, 9][:n]))
    if n <= 18:
        return np.array(colormaps["tab20"]([i for i in range(20) if i not in (6, 7)][:n]))
    return np.array(colormaps["turbo"](np.linspace(0.04, 0.96, n)))


class _Style:
    """Marker sizes and label choices scaled to the instance's size."""

    def __init__(self, sch: _Schedule, map_inches: float) -> None:
        x0, y0 = sch.xy.min(axis=0)
        x1, y1 = sch.xy.max(axis=0)
        span = max(x1 - x0, y1 - y0, 1e-6)
        pad = 0.07 * span
        self.xlim = (x0 - pad, x0 + span + pad)
        self.ylim = (y0 - pad, y0 + span + pad)
        self.pt = (span + 2 * pad) / (map_inches * 72.0)  # data units per point
        many_tasks = sch.T > _MAX_TASK_LABELS
        self.many_robots = sch.R > _MANY_ROBOTS
        self.task_labels = not many_tasks
        self.task_size = 55.0 if many_tasks else 130.0  # scatter sizes, points^2
        self.depot_size = 130.0 if many_tasks else 190.0
        self.robot_size = 64.0 if self.many_robots else 150.0
        self.robot_font = 4.5 if self.many_robots else 7.0
        #: robot labels: "R3" in the circle, or only "3" when the circles are small
        self.robot_prefix = "" if self.many_robots else "R"
        self.label_font = 6.0 if many_tasks else 7.0
        busy = len(sch.mv_start) > 300
        self.route_width = 0.5 if busy else 0.9
        self.route_alpha = 0.4 if busy else 0.55
        self.arrow = (5.0 if many_tasks else 7.0) * self.pt
        self.colours = _robot_colours(sch.R)
        self.robot_diameter = math.sqrt(self.robot_size) * self.pt
        self.node_radius = 0.5 * math.sqrt(max(self.task_size, self.depot_size)) * self.pt


def _spread(xy: np.ndarray, at: np.ndarray, style: _Style) -> np.ndarray:
    """Robots standing at a node are placed on a small ring around it, so that neither hides
    the node nor each other; moving robots stay where they are."""
    out = xy.copy()
    groups: dict[int, list[int]] = {}
    for r, n in enumerate(at.tolist()):
        if n >= 0:
            groups.setdefault(n, []).append(r)
    d = style.robot_diameter
    gap = math.radians(80)  # the arc above the node stays free for its label
    for rs in groups.values():
        k = len(rs)
        radius = max(style.node_radius + 0.55 * d, 1.15 * k * d / (2 * math.pi - gap))
        step = (2 * math.pi - gap) / k
        # centred on the bottom of the node (a lone robot on its right)
        angles = [0.0] if k == 1 else [1.5 * math.pi + (i - (k - 1) / 2) * step for i in range(k)]
        for r, ang in zip(rs, angles, strict=True):
            out[r] = xy[r] + radius * np.array([math.cos(ang), math.sin(ang)])
    return out


class _MapArtists:
    """The map of one axes: static parts drawn once, :meth:`update` moves the rest to a time.

    ``dynamic`` lists the artists a frame redraws: those :meth:`update` changes, and the markers
    they would otherwise cover (every collection, cheap to draw); the rest (texts, arrows) can be
    drawn once as a background. ``robot_labels`` False leaves out the ids in the robot circles.
    """

    def __init__(
        self, ax: Axes, sch: _Schedule, style: _Style, *, robot_labels: bool = True
    ) -> None:
        from matplotlib.collections import Collection, LineCollection, PolyCollection
        from matplotlib.patches import FancyArrowPatch

        self.ax, self.sch, self.style = ax, sch, style
        D, T = sch.D, sch.T
        dep, task = sch.xy[:D], sch.xy[D:]
        ax.set_xlim(*style.xlim)
        ax.set_ylim(*style.ylim)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
        for side in ax.spines.values():
            side.set_color("#bbbbbb")
        # routes (below everything)
        self.routes = LineCollection(
            [],
            linewidths=style.route_width,
            linestyles=(0, (4, 3)),
            alpha=style.route_alpha,
            zorder=1,
        )
        ax.add_collection(self.routes)
        self.heads = PolyCollection([], linewidths=0, alpha=style.route_alpha + 0.1, zorder=1)
        ax.add_collection(self.heads)
        # precedence arrows between task squares
        shrink = 0.5 * math.sqrt(style.task_size) + 1.5
        for a, b in sch.precedence:
            ax.add_patch(
                FancyArrowPatch(
                    tuple(task[a]),
                    tuple(task[b]),
                    arrowstyle="-|>",
                    mutation_scale=11,
                    color=_PRECEDENCE,
                    linewidth=1.4,
                    shrinkA=shrink,
                    shrinkB=shrink,
                    zorder=2,
                )
            )
        # tasks and depots
        self.tasks = ax.scatter(
            task[:, 0],
            task[:, 1],
            s=style.task_size,
            marker="s",
            facecolors=_PENDING,
            edgecolors="#333333",
            linewidths=0.8,
            zorder=3,
        )
        ax.scatter(
            dep[:, 0],
            dep[:, 1],
            s=style.depot_size,
            marker="^",
            color=_DEPOT,
            edgecolors="#7f0000",
            linewidths=0.8,
            zorder=3,
        )
        off = 0.5 * math.sqrt(style.depot_size) * style.pt + 0.004
        self.depot_labels = [
            ax.text(
                dep[d, 0],
                dep[d, 1] + off,
                f"D{d}",
                ha="center",
                va="bottom",
                fontsize=style.label_font + 1,
                fontweight="bold",
                color="#7f0000",
                zorder=9,  # above the robots parked around the depot
            )
            for d in range(D)
        ]
        # every task's id, or only those of the clauses' tasks when there are many
        labelled = range(T) if style.task_labels else sch.clause_tasks
        if labelled:
            off = 0.5 * math.sqrt(style.task_size) * style.pt
            for t in labelled:
                ax.text(
                    task[t, 0] + off,
                    task[t, 1] - off,
                    f"T{t}",
                    ha="left",
                    va="top",
                    fontsize=style.label_font - 1,
                    color="#333333",
                    zorder=6,
                )
        # safety clauses: red hatching, a red x and a note
        nodes = sorted(sch.forbidden)
        if nodes:
            pts = sch.xy[nodes]
            sizes = [style.depot_size if n < D else style.task_size for n in nodes]
            marks = ["^" if n < D else "s" for n in nodes]
            for m in sorted(set(marks)):
                idx = [i for i, x in enumerate(marks) if x == m]
                ax.scatter(
                    pts[idx, 0],
                    pts[idx, 1],
                    s=[sizes[i] for i in idx],
                    marker=m,
                    facecolors="none",
                    edgecolors=_SAFETY,
                    hatch="/////",
                    linewidths=1.1,
                    zorder=4,
                )
            ax.scatter(
                pts[:, 0], pts[:, 1], s=0.45 * style.task_size, marker="x", color=_SAFETY,
                linewidths=1.3, zorder=5,
            )  # fmt: skip
            off = 0.5 * math.sqrt(style.task_size) * style.pt + 0.003
            for n, p in zip(nodes, pts, strict=True):
                who = ",".join(f"R{r}" for r in sorted(sch.forbidden[n]))
                ax.text(
                    p[0] - off,
                    p[1] + off,
                    f"blocked: {who}",
                    ha="right",
                    va="bottom",
                    fontsize=style.label_font - 1,
                    color=_SAFETY,
                    zorder=6,
                )
        # precedence-blocked tasks: orange hatching and a note, shown per time
        self.waiting = ax.scatter(
            np.empty(0),
            np.empty(0),
            s=style.task_size,
            marker="s",
            facecolors="none",
            edgecolors=_BLOCKED,
            hatch="\\\\\\\\",
            linewidths=1.1,
            zorder=4,
        )
        self.notes: dict[int, Any] = {}
        off = 0.5 * math.sqrt(style.task_size) * style.pt + 0.003
        for b in sorted({b for _, b in sch.precedence}):
            preds = sorted(a for a, bb in sch.precedence if bb == b)
            note = f"blocked (after {','.join(f'T{a}' for a in preds)})"
            self.notes[b] = ax.text(
                task[b, 0] - off,
                task[b, 1] - off,
                note,
                ha="right",
                va="top",
                fontsize=style.label_font - 1,
                color=_BLOCKED,
                zorder=6,
                visible=False,
            )
        # robots
        self.robots = ax.scatter(
            np.zeros(sch.R),
            np.zeros(sch.R),
            s=style.robot_size,
            marker="o",
            c=style.colours,
            edgecolors="#222222",
            linewidths=0.6,
            zorder=7,
        )
        self.labels = [
            ax.text(
                0,
                0,
                f"{style.robot_prefix}{r}",
                ha="center",
                va="center",
                fontsize=style.robot_font,
                fontweight="bold",
                color=_text_on(style.colours[r]),
                zorder=8,
            )
            for r in range(sch.R if robot_labels else 0)
        ]
        self.clock = ax.text(
            0.01,
            0.995,
            "",
            transform=ax.transAxes,
            ha="left",
            va="top",
            fontsize=8,
            color="#222222",
            zorder=9,
            bbox={"boxstyle": "round,pad=0.25", "fc": "white", "ec": "#cccccc", "alpha": 0.85},
        )
        self.dynamic: list[Any] = sorted(
            [
                *(a for a in ax.get_children() if isinstance(a, Collection)),
                *self.notes.values(),
                *self.depot_labels,
                *self.labels,
                self.clock,
            ],
            key=lambda a: a.get_zorder(),
        )

    def update(self, t: float, *, whole_route: bool = False) -> None:
        """Draw the state at time ``t``; ``whole_route`` draws every move, not those up to ``t``."""
        sch, style = self.sch, self.style
        lines, who, passed = sch.routes(None if whole_route else t)
        colours: np.ndarray = style.colours[who].reshape(-1, 4)
        route_colours: Any = colours.tolist()
        self.routes.set_segments(list(lines))
        self.routes.set_color(route_colours)
        keep = np.ones(len(sch.mv_start), dtype=bool) if whole_route else sch.mv_start < t
        a, b = sch.mv_a[keep][passed], sch.mv_b[keep][passed]
        self.heads.set_verts(list(_arrowheads(a, b, style.arrow)))
        self.heads.set_facecolor(colours[passed].tolist())
        done = sch.done(t)
        waiting = sch.waiting(done)
        fill = np.where(done, 0, 1)
        fill[list(waiting)] = 2
        palette = np.array([_rgba(_DONE), _rgba(_PENDING), _rgba(_WAITING)])
        self.tasks.set_facecolor(palette[fill].tolist())
        idx = sorted(waiting)
        self.waiting.set_offsets(sch.xy[sch.D + np.array(idx, dtype=int)].reshape(-1, 2))
        for b, note in self.notes.items():
            note.set_visible(b in waiting)
        xy, at = sch.positions(t)
        xy = _spread(xy, at, style)
        self.robots.set_offsets(xy)
        for r, label in enumerate(self.labels):
            label.set_position((xy[r, 0], xy[r, 1]))
        when = f"t = {t:.2f}" + (" (end), whole routes" if whole_route else "")
        self.clock.set_text(f"{when}   tasks done {int(done.sum())}/{sch.T}")


def _rgba(colour: str) -> tuple[float, float, float, float]:
    from matplotlib.colors import to_rgba

    return to_rgba(colour)


def _text_on(rgba: np.ndarray) -> str:
    """Black or white, whichever reads better on the colour."""
    r, g, b = rgba[:3]
    return "black" if 0.299 * r + 0.587 * g + 0.114 * b > 0.55 else "white"


def _map_legend(
    ax: Axes, sch: _Schedule, style: _Style, *, ncol: int, robot_labels: bool = True
) -> None:
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    sq = math.sqrt(style.task_size) * 0.75
    handles: list[Any] = [
        Line2D([], [], ls="", marker="^", ms=sq, mfc=_DEPOT, mec="#7f0000", label="depot"),
        Line2D([], [], ls="", marker="s", ms=sq, mfc=_PENDING, mec="#333333", label="task pending"),
        Line2D([], [], ls="", marker="s", ms=sq, mfc=_DONE, mec="#333333", label="task done"),
        Line2D(
            [],
            [],
            ls="",
            marker="o",
            ms=7,
            mfc=style.colours[0],
            mec="#222222",
            label="robot (id inside)" if style.many_robots and robot_labels else "robot",
        ),
        Line2D([], [], ls=(0, (4, 3)), lw=1.0, color="#555555", label="robot route"),
    ]
    if sch.precedence:
        handles.append(
            Line2D([], [], lw=1.4, color=_PRECEDENCE, marker=">", ms=5, label="A before B")
        )
        handles.append(
            Patch(fc=_WAITING, ec=_BLOCKED, hatch="\\\\\\\\", label="blocked (predecessor)")
        )
    if sch.forbidden:
        handles.append(Patch(fc="white", ec=_SAFETY, hatch="/////", label="forbidden (safety)"))
    ax.legend(
        handles=handles,
        loc="upper center",
        bbox_to_anchor=(0.5, -0.01),
        ncol=ncol,
        fontsize=7.5,
        frameon=False,
        handlelength=2.2,
        columnspacing=1.2,
    )


def _formula_title(ax: Axes, sch: _Schedule) -> None:
    """List the clauses that are neither safety nor sequential above the map (they have no
    picture of their own)."""
    if not sch.formulas:
        return
    lines = [x if len(x) <= 80 else x[:77] + "..." for x in sch.formulas[:_MAX_FORMULA_LINES]]
    if len(sch.formulas) > _MAX_FORMULA_LINES:
        lines.append(f"... and {len(sch.formulas) - _MAX_FORMULA_LINES} more")
    ax.set_title("formulas:\n" + "\n".join(lines), loc="left", fontsize=6.5, family="monospace")


# -- the Gantt chart --------------------------------------------------------------------------


def _gantt(ax: Axes, sch: _Schedule, style: _Style, t: float) -> None:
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


def _title(sch: _Schedule) -> str:
    inst, res = sch.instance, sch.result
    bits = []
    if inst.tier is not None:
        bits.append(f"tier {inst.tier}")
    if inst.seed is not None:
        bits.append(f"seed {inst.seed}")
    bits.append(f"{sch.R} robots, {sch.T} tasks, {sch.D} depots, {len(inst.clauses)} clauses")
    outcome = "success" if res.success else f"failed ({res.reason})"
    bits.append(f"{res.tasks_done}/{res.num_tasks} tasks, {outcome}")
    return "  ·  ".join(bits)


def _figure(size: tuple[float, float]) -> Figure:
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=size, layout="constrained")
    FigureCanvasAgg(fig)
    return fig


class _GifFrames:
    """Frames of a GIF, drawn by blitting: the static background of the figure is rendered once,
    each frame restores it and draws only the map's dynamic artists, then is reduced to a
    palette (fast octree quantization) for matplotlib's Pillow writer to save."""

    def __init__(self, fig: Figure, dynamic: list[Any]) -> None:
        self.fig, self.dynamic = fig, dynamic
        for a in dynamic:
            a.set_animated(True)
        canvas = fig.canvas
        canvas.draw()  # type: ignore[no-untyped-call]
        self.background = canvas.copy_from_bbox(fig.bbox)  # type: ignore[attr-defined]

    def grab(self) -> Any:
        from PIL import Image

        canvas = self.fig.canvas
        canvas.restore_region(self.background)  # type: ignore[attr-defined]
        renderer = canvas.get_renderer()  # type: ignore[attr-defined]
        for a in self.dynamic:
            if a.get_visible():
                a.draw(renderer)
        rgba = np.asarray(canvas.buffer_rgba())  # type: ignore[attr-defined]
        image = Image.fromarray(rgba[..., :3].copy(), "RGB")
        return image.quantize(colors=255, method=Image.Quantize.FASTOCTREE)


def _gif_writer(fps: float, frames: _GifFrames) -> Any:
    """matplotlib's Pillow writer, taking each frame from ``frames`` instead of a full redraw."""
    from matplotlib.animation import PillowWriter

    class Writer(PillowWriter):
        def setup(self, fig: Any, outfile: Any, dpi: float | None = None) -> None:
            super().setup(fig, outfile, dpi=dpi)
            self.images: list[Any] = []

        def grab_frame(self, **savefig_kwargs: Any) -> None:
            self.images.append(frames.grab())

        def finish(self) -> None:
            first, *rest = self.images
            first.save(
                self.outfile,
                format="GIF",
                save_all=True,
                append_images=rest,
                duration=max(1, round(1000 / self.fps)),
                loop=0,
            )

    return Writer(fps=fps)  # type: ignore[arg-type]  # a float works (1000 / fps ms)


# -- public API -------------------------------------------------------------------------------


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
    _require_matplotlib()
    _check_inputs(instance, result)
    out = _out_path(path, ".png")
    dpi_ = _positive("dpi", dpi, upper=600)
    if title is not None and not isinstance(title, str):
        raise TypeError(f"title must be a str or None, got {type(title).__name__}")
    sch = _Schedule(instance, result)
    if time is None:
        t = sch.end_time
    else:
        t = _real("time", time)
        if not 0 <= t <= sch.horizon + _EPS:
            raise ValueError(f"time must be in [0, {sch.horizon:.4g}] (the run's span), got {t:g}")
    height = max(6.4, min(15.0, 2.6 + 0.17 * sch.R))
    fig = _figure((15.0, height))
    grid = fig.add_gridspec(1, 2, width_ratios=[1.0, 1.1])
    ax_map = fig.add_subplot(grid[0, 0])
    ax_gantt = fig.add_subplot(grid[0, 1])
    style = _Style(sch, map_inches=min(6.2, height - 1.6))
    artists = _MapArtists(ax_map, sch, style)
    artists.update(t, whole_route=time is None)
    _map_legend(ax_map, sch, style, ncol=4)
    _formula_title(ax_map, sch)
    _gantt(ax_gantt, sch, style, t)
    ax_gantt.set_title("schedule", fontsize=10, pad=14)
    fig.suptitle(title if title is not None else _title(sch), fontsize=11)
    fig.savefig(out, format="png", dpi=dpi_)
    return out


def render_gif(
    instance: Instance,
    result: EpisodeResult,
    path: str | os.PathLike[str],
    *,
    frames: int = 60,
    fps: float = 8,
    dpi: int = 80,
) -> Path:
    """Write an animated GIF of the map over the run, from time 0 to the end of the last segment.

    Static parts (depots, tasks, clauses, labels) are drawn once; each frame moves the robots,
    extends the routes and refills the tasks.

    Args:
        instance: the instance that was run.
        result: its outcome, from an episode run with ``record=True``.
        path: the GIF file to write (must end in ``.gif``; its folder must exist).
        frames: number of frames, at least 2, evenly spaced in time.
        fps: frames per second of playback, in ``(0, 100]``.
        dpi: resolution, dots per inch (at most 600).

    Returns:
        The path written.

    Raises:
        ImportError: matplotlib is not installed.
        TypeError: an argument has the wrong type.
        ValueError: the result has no recorded segments or belongs to another instance, the
            path does not end in ``.gif``, or ``frames`` / ``fps`` / ``dpi`` is out of range.
    """
    _require_matplotlib()
    _check_inputs(instance, result)
    out = _out_path(path, ".gif")
    n = _count("frames", frames, minimum=2)
    fps_ = _positive("fps", fps, upper=100)
    dpi_ = _positive("dpi", dpi, upper=600)
    sch = _Schedule(instance, result)
    fig = _figure((6.6, 7.4))
    fig.set_dpi(dpi_)
    ax = fig.add_subplot()
    style = _Style(sch, map_inches=6.2)
    # ids in the circles only where they are legible (at least ~5.5 pixels high)
    legible = style.robot_font * dpi_ / 72 >= 5.5
    artists = _MapArtists(ax, sch, style, robot_labels=legible)
    _map_legend(ax, sch, style, ncol=4, robot_labels=legible)
    _formula_title(ax, sch)
    fig.suptitle(_title(sch), fontsize=8)
    artists.update(0.0)
    engine = fig.get_layout_engine()
    if engine is not None:  # lay out once (two passes settle it): every frame has one geometry
        engine.execute(fig)
        engine.execute(fig)
    fig.set_layout_engine("none")
    writer = _gif_writer(fps_, _GifFrames(fig, artists.dynamic))
    with writer.saving(fig, str(out), dpi_):
        for t in np.linspace(0.0, sch.horizon, n):
            artists.update(float(t))
            writer.grab_frame()
    return out
