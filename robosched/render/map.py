"""The map of a run (Fig. 5 of the ALIS-WC paper): depots, tasks by status, robots, their routes,
precedence arrows and safety marks (:class:`MapArtists`), its legend and the list of the
other formulas above it.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

import numpy as np

from robosched.render.schedule import Schedule, arrowheads
from robosched.render.style import (
    BLOCKED,
    DEPOT,
    DONE,
    PENDING,
    PRECEDENCE,
    SAFETY,
    WAITING,
    Style,
    rgba,
    spread,
    text_on,
)

if TYPE_CHECKING:
    from matplotlib.axes import Axes


__all__: list[str] = []


_MAX_FORMULA_LINES = 6


class MapArtists:
    """The map of one axes: static parts drawn once, :meth:`update` moves the rest to a time.

    ``dynamic`` lists the artists a frame redraws: those :meth:`update` changes, and the markers
    they would otherwise cover (every collection, cheap to draw); the rest (texts, arrows) can be
    drawn once as a background. ``robot_labels`` False leaves out the ids in the robot circles.
    """

    def __init__(self, ax: Axes, sch: Schedule, style: Style, *, robot_labels: bool = True) -> None:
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
                    color=PRECEDENCE,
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
            facecolors=PENDING,
            edgecolors="#333333",
            linewidths=0.8,
            zorder=3,
        )
        ax.scatter(
            dep[:, 0],
            dep[:, 1],
            s=style.depot_size,
            marker="^",
            color=DEPOT,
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
                    edgecolors=SAFETY,
                    hatch="/////",
                    linewidths=1.1,
                    zorder=4,
                )
            ax.scatter(
                pts[:, 0], pts[:, 1], s=0.45 * style.task_size, marker="x", color=SAFETY,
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
                    color=SAFETY,
                    zorder=6,
                )
        # precedence-blocked tasks: orange hatching and a note, shown per time
        self.waiting = ax.scatter(
            np.empty(0),
            np.empty(0),
            s=style.task_size,
            marker="s",
            facecolors="none",
            edgecolors=BLOCKED,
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
                color=BLOCKED,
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
                color=text_on(style.colours[r]),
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
        self.heads.set_verts(list(arrowheads(a, b, style.arrow)))
        self.heads.set_facecolor(colours[passed].tolist())
        done = sch.done(t)
        waiting = sch.waiting(done)
        fill = np.where(done, 0, 1)
        fill[list(waiting)] = 2
        palette = np.array([rgba(DONE), rgba(PENDING), rgba(WAITING)])
        self.tasks.set_facecolor(palette[fill].tolist())
        idx = sorted(waiting)
        self.waiting.set_offsets(sch.xy[sch.D + np.array(idx, dtype=int)].reshape(-1, 2))
        for b, note in self.notes.items():
            note.set_visible(b in waiting)
        xy, at = sch.positions(t)
        xy = spread(xy, at, style)
        self.robots.set_offsets(xy)
        for r, label in enumerate(self.labels):
            label.set_position((xy[r, 0], xy[r, 1]))
        when = f"t = {t:.2f}" + (" (end), whole routes" if whole_route else "")
        self.clock.set_text(f"{when}   tasks done {int(done.sum())}/{sch.T}")


def map_legend(
    ax: Axes, sch: Schedule, style: Style, *, ncol: int, robot_labels: bool = True
) -> None:
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    sq = math.sqrt(style.task_size) * 0.75
    handles: list[Any] = [
        Line2D([], [], ls="", marker="^", ms=sq, mfc=DEPOT, mec="#7f0000", label="depot"),
        Line2D([], [], ls="", marker="s", ms=sq, mfc=PENDING, mec="#333333", label="task pending"),
        Line2D([], [], ls="", marker="s", ms=sq, mfc=DONE, mec="#333333", label="task done"),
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
            Line2D([], [], lw=1.4, color=PRECEDENCE, marker=">", ms=5, label="A before B")
        )
        handles.append(
            Patch(fc=WAITING, ec=BLOCKED, hatch="\\\\\\\\", label="blocked (predecessor)")
        )
    if sch.forbidden:
        handles.append(Patch(fc="white", ec=SAFETY, hatch="/////", label="forbidden (safety)"))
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


def formula_title(ax: Axes, sch: Schedule) -> None:
    """List the clauses that are neither safety nor sequential above the map (they have no
    picture of their own)."""
    if not sch.formulas:
        return
    lines = [x if len(x) <= 80 else x[:77] + "..." for x in sch.formulas[:_MAX_FORMULA_LINES]]
    if len(sch.formulas) > _MAX_FORMULA_LINES:
        lines.append(f"... and {len(sch.formulas) - _MAX_FORMULA_LINES} more")
    ax.set_title("formulas:\n" + "\n".join(lines), loc="left", fontsize=6.5, family="monospace")
