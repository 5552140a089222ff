"""What policies, observations and pictures read of a running episode: the read-only views of
:class:`~robosched.sim.simulator.Simulator` (sizes, robots, demand, stock, distances).

The scalar views are cheap enough to call inside a policy at every decision; the array views
(:meth:`SimulatorViews.remaining_need` and the like) build a fresh array.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ltlshield import Shield
from robosched.sim.layout import Layout
from robosched.sim.masks import bits
from robosched.sim.shielding import ShieldView
from robosched.sim.state import EpisodeState

__all__ = ["SimulatorViews"]


class SimulatorViews:
    """The read-only views of an episode, over the simulator's state, layout and shields."""

    _state: EpisodeState
    layout: Layout
    shield_view: ShieldView
    node_xy: np.ndarray
    _dist: Sequence[Sequence[float]]

    @property
    def num_robots(self) -> int:
        return self.layout.R

    @property
    def num_nodes(self) -> int:
        return self.layout.N

    @property
    def num_depots(self) -> int:
        return self.layout.D

    @property
    def num_tasks(self) -> int:
        return self.layout.T

    @property
    def num_types(self) -> int:
        return self.layout.K

    @property
    def decisions(self) -> int:
        return self._state.decisions

    @property
    def tasks_done(self) -> int:
        return self._state.tasks_done

    def node_of(self, r: int) -> int:
        """The node robot ``r`` is at, or travelling to."""
        return self._state.at[r]

    def origin(self, r: int) -> int:
        """The node robot ``r`` set out from on the move in progress (its node when not moving)."""
        return self._state.origin[r]

    def departed(self, r: int) -> float:
        """When robot ``r`` started its last move."""
        return self._state.depart[r]

    def cargo(self, r: int) -> tuple[int, int]:
        """``(type, amount)`` robot ``r`` carries; ``(-1, 0)`` when empty."""
        s = self._state
        return s.ctype[r], s.amount[r]

    def reserved(self, r: int) -> int:
        """How much of robot ``r``'s cargo its move in progress has reserved for the task it is
        travelling to (0 when it is not moving to a task that needs its cargo); the rest of
        its cargo is still free for other tasks."""
        res = self._state.reserve[r]
        return res[2] if res is not None else 0

    def status(self, r: int) -> int:
        """READY, BUSY, SLEEPING or INACTIVE."""
        return self._state.status[r]

    def busy_until(self, r: int) -> float:
        return self._state.busy_until[r]

    def position(self, r: int) -> np.ndarray:
        """Robot ``r``'s point in the workspace now (interpolated while it travels)."""
        s = self._state
        a, b = s.origin[r], s.at[r]
        if a == b or s.busy_until[r] <= s.depart[r]:
            return self.node_xy[b].copy()
        f = (s.time - s.depart[r]) / (s.busy_until[r] - s.depart[r])
        f = min(max(f, 0.0), 1.0)
        out: np.ndarray = self.node_xy[a] + f * (self.node_xy[b] - self.node_xy[a])
        return out

    def remaining_need(self) -> np.ndarray:
        """``T x K`` remaining demand."""
        return np.array(self._state.rem, dtype=np.int64).reshape(self.layout.T, self.layout.K)

    def effective_need(self) -> np.ndarray:
        """``T x K`` remaining demand minus the cargo robots carry toward each task."""
        return np.array(self._state.eff, dtype=np.int64).reshape(self.layout.T, self.layout.K)

    def stock(self) -> np.ndarray:
        """``D x K`` depot stock."""
        return np.array(self._state.stock, dtype=np.int64).reshape(self.layout.D, self.layout.K)

    def completed(self, t: int) -> bool:
        return self._state.rem_total[t] == 0

    # scalar views: cheap enough to call inside a policy at every decision

    def remaining(self, t: int, k: int) -> int:
        """Remaining demand of task ``t`` (a task index, not a node) for cargo type ``k``."""
        return self._state.rem[t][k]

    def effective(self, t: int, k: int) -> int:
        """Remaining demand of task ``t`` for type ``k`` minus the cargo on its way there."""
        return self._state.eff[t][k]

    def remaining_total(self) -> int:
        """Remaining demand summed over all tasks and types."""
        return sum(self._state.rem_total)

    def effective_total(self, k: int) -> int:
        """Effective need of type ``k`` summed over all tasks."""
        return self._state.eff_total[k]

    def needing(self, k: int) -> int:
        """The task *nodes* (a bit set) whose effective need of type ``k`` is positive."""
        return self._state.need_bits[k]

    def stock_of(self, d: int, k: int) -> int:
        """Stock of type ``k`` at depot ``d``."""
        return self._state.stock[d][k]

    def capacity(self, r: int) -> Sequence[int]:
        """Robot ``r``'s capacity per cargo type (read only)."""
        return self.layout.caps[r]

    def dist(self, a: int, b: int) -> float:
        """Euclidean distance between nodes ``a`` and ``b``."""
        return self._dist[a][b]

    def distance_row(self, a: int) -> Sequence[float]:
        """Distances from node ``a`` to every node (read only)."""
        return self._dist[a]

    def nearest(self, p: int, candidates: int) -> int:
        """The node of ``candidates`` (a bit set) nearest to node ``p``; ties to the lowest id."""
        if candidates.bit_count() <= 8:
            row = self._dist[p]
            return min(bits(candidates), key=lambda n: (row[n], n))
        for n in self.layout.order[p]:
            if candidates >> n & 1:
                return n
        raise ValueError("no candidate node")

    def shield(self) -> Shield:
        """The enforcement shield (read it; stepping it yourself breaks the episode)."""
        return self.shield_view.shield
