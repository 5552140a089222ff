"""The animated GIF of a run (:func:`render_gif`): the map from time 0 to the end, its static parts
drawn once and each frame blitted.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from robosched.instance import Instance
from robosched.render.checks import check_inputs, count, out_path, positive, require_matplotlib
from robosched.render.map import MapArtists, formula_title, map_legend
from robosched.render.schedule import Schedule
from robosched.render.style import Style, figure, summary_title
from robosched.sim import EpisodeResult

if TYPE_CHECKING:
    from matplotlib.figure import Figure


__all__ = ["render_gif"]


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
    require_matplotlib()
    check_inputs(instance, result)
    out = out_path(path, ".gif")
    n = count("frames", frames, minimum=2)
    fps_ = positive("fps", fps, upper=100)
    dpi_ = positive("dpi", dpi, upper=600)
    sch = Schedule(instance, result)
    fig = figure((6.6, 7.4))
    fig.set_dpi(dpi_)
    ax = fig.add_subplot()
    style = Style(sch, map_inches=6.2)
    # ids in the circles only where they are legible (at least ~5.5 pixels high)
    legible = style.robot_font * dpi_ / 72 >= 5.5
    artists = MapArtists(ax, sch, style, robot_labels=legible)
    map_legend(ax, sch, style, ncol=4, robot_labels=legible)
    formula_title(ax, sch)
    fig.suptitle(summary_title(sch), fontsize=8)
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
