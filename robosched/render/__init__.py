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

The package's modules: :mod:`~robosched.render.png` (the picture), :mod:`~robosched.render.gif`
(the animation), :mod:`~robosched.render.map` (the map both draw), :mod:`~robosched.render.style`
(colours, sizes, the figure), :mod:`~robosched.render.schedule` (the run queried at any time) and
:mod:`~robosched.render.checks` (the arguments' checks).
"""

from __future__ import annotations

from robosched.render.gif import render_gif
from robosched.render.png import render_schedule

__all__ = ["render_gif", "render_schedule"]
