"""What the map and the Gantt chart share: the colours, marker sizes scaled to the instance
(:class:`Style`), robots spread around the node they stand at, the figure and its title.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from robosched.render.schedule import Schedule

if TYPE_CHECKING:
    from matplotlib.figure import Figure


__all__: list[str] = []


DONE = "#7ccf7c"  # task fill: completed


PENDING = "#ffffff"  # task fill: not completed yet


WAITING = "#fde3c8"  # task fill: not completed, a predecessor is not done


SAFETY = "#d62728"  # safety marks


BLOCKED = "#e67e22"  # precedence-blocked hatching and notes


PRECEDENCE = "#5b2c83"  # precedence arrows


DEPOT = "#e31a1c"


#: Above this many tasks the map leaves out task labels; above this many robots, robot labels
#: shrink and the markers get smaller.
_MAX_TASK_LABELS = 40


_MANY_ROBOTS = 12


def _robot_colours(n: int) -> np.ndarray:
    from matplotlib import colormaps

    if n <= 9:  # tab10 without its red, the depots' colour
        return np.array(colormaps["tab10"]([0, 1, 2, 4, 5, 6, 7, 8, 9][:n]))
    if n <= 18:
        return np.array(colormaps["tab20"]([i for i in range(20) if i not in (6, 7)][:n]))
    return np.array(colormaps["turbo"](np.linspace(0.04, 0.96, n)))


class Style:
    """Marker sizes and label choices scaled to the instance's size."""

    def __init__(self, sch: Schedule, map_inches: float) -> None:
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


def spread(xy: np.ndarray, at: np.ndarray, style: Style) -> np.ndarray:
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


def rgba(colour: str) -> tuple[float, float, float, float]:
    from matplotlib.colors import to_rgba

    return to_rgba(colour)


def text_on(rgba: np.ndarray) -> str:
    """Black or white, whichever reads better on the colour."""
    r, g, b = rgba[:3]
    return "black" if 0.299 * r + 0.587 * g + 0.114 * b > 0.55 else "white"


def summary_title(sch: Schedule) -> str:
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


def figure(size: tuple[float, float]) -> Figure:
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=size, layout="constrained")
    FigureCanvasAgg(fig)
    return fig
