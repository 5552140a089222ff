"""The event-driven simulator of the reference problem, shielded by ltlshield.

Modules, one concept each:

- :mod:`~robosched.sim.simulator`: :class:`Simulator`, which drives one episode event by event;
- :mod:`~robosched.sim.views`: what policies, observations and pictures read of the episode
  (sizes, robots, demand, stock, distances), the simulator's read-only side;
- :mod:`~robosched.sim.state`: :class:`EpisodeState`, everything an episode changes, a value
  whose copy is the snapshot (:class:`SimSnapshot` adds the shields' and generator's states);
- :mod:`~robosched.sim.layout`: :class:`Layout`, an instance's fixed tables;
- :mod:`~robosched.sim.shielding`: :class:`ShieldView`, the enforcement shield and the monitor as
  the simulator asks them (event atoms, reach caches, wake-up atoms);
- :mod:`~robosched.sim.sleep`: :class:`Sleepers`, who sleeps and what wakes each;
- :mod:`~robosched.sim.masks`: actions, masks, and the masks computed from the state;
- :mod:`~robosched.sim.params` and :mod:`~robosched.sim.results`: :class:`Params`, and what an
  episode leaves behind (:class:`EpisodeResult`, :class:`Segment`).
"""

from robosched.sim.layout import Layout
from robosched.sim.masks import LOAD, MOVE, OPS, UNLOAD, Action, Mask, bits
from robosched.sim.params import Params
from robosched.sim.results import SLEEP, EpisodeResult, Segment
from robosched.sim.shielding import ShieldView
from robosched.sim.simulator import Simulator
from robosched.sim.state import BUSY, INACTIVE, READY, SLEEPING, EpisodeState, SimSnapshot

__all__ = [
    "BUSY",
    "INACTIVE",
    "LOAD",
    "MOVE",
    "OPS",
    "READY",
    "SLEEP",
    "SLEEPING",
    "UNLOAD",
    "Action",
    "EpisodeResult",
    "EpisodeState",
    "Layout",
    "Mask",
    "Params",
    "Segment",
    "ShieldView",
    "SimSnapshot",
    "Simulator",
    "bits",
]
