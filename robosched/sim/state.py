"""The state of one episode: a value whose copy is a snapshot of the episode.

Everything an episode changes lives here, as flat lists of numbers (read at every decision, so
kept in the forms that are fastest to read); the instance's fixed tables are in
:class:`~robosched.sim.layout.Layout` and the shields' own state in their
:class:`~ltlshield.Shield` objects.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from robosched.instance import Instance
from robosched.sim.masks import Mask
from robosched.sim.sleep import Sleepers

__all__ = ["BUSY", "INACTIVE", "READY", "SLEEPING", "EpisodeState", "SimSnapshot"]

#: Robot status codes.
READY, BUSY, SLEEPING, INACTIVE = 0, 1, 2, 3


@dataclass(slots=True, eq=False)
class EpisodeState:
    """What one episode has changed so far (see :meth:`copy`).

    Robots, tasks and depots are list indices; ``rem``/``eff``/``stock`` rows are per cargo type.

    Attributes:
        time: the clock.
        at: the node each robot is at or travelling to; ``origin`` the node it set out from
            (``at`` when not moving); ``depart`` when it set out.
        ctype / amount: the type (-1: none) and amount each robot carries.
        busy_until: when each robot is next ready; ``status`` READY, BUSY, SLEEPING or INACTIVE.
        reserve: per robot, ``(task, type, amount)`` its move in progress has taken off that
            task's effective need, or None.
        rem / rem_total: remaining demand per task and type, and per task.
        eff / eff_total: effective need (remaining demand minus the cargo on its way), per task
            and type and per type; ``need_bits`` per type, the task nodes whose effective need
            is positive.
        stock: per depot and type.
        completion: per task, when it was completed (nan until then); ``tasks_done`` how many.
        travel / robot_travel: distance travelled, in all and per robot.
        decisions: decisions taken.
        sleepers: the sleeping robots and what wakes them.
        heap: ``(time, robot)`` of the robots busy until then; ``queue`` the robots ready to
            decide, in order.
        robot / mask: the robot deciding now and its mask (None between decisions).
        ended / reason: the episode is over, and why (``"completed"``, ``"deadlock"``, ...).
    """

    time: float
    at: list[int]
    origin: list[int]
    depart: list[float]
    ctype: list[int]
    amount: list[int]
    busy_until: list[float]
    status: list[int]
    reserve: list[tuple[int, int, int] | None]
    rem: list[list[int]]
    rem_total: list[int]
    eff: list[list[int]]
    eff_total: list[int]
    need_bits: list[int]
    stock: list[list[int]]
    completion: list[float]
    tasks_done: int
    travel: float
    robot_travel: list[float]
    decisions: int
    sleepers: Sleepers
    heap: list[tuple[float, int]]
    queue: deque[int]
    robot: int | None
    mask: Mask | None
    ended: bool
    reason: str

    @classmethod
    def start(cls, instance: Instance, rng: np.random.Generator) -> EpisodeState:
        """The state at time 0: robots at their start depots, ready in an order ``rng`` draws."""
        R, K, D = instance.num_agents, instance.num_types, instance.num_depots
        at = [int(d) for d in instance.robot_start_depot]
        eff = [list(row) for row in instance.task_demands]
        columns = list(zip(*instance.task_demands, strict=True))  # per type, each task's demand
        need_bits = [0] * K
        for k, col in enumerate(columns):
            for t, v in enumerate(col):
                if v > 0:
                    need_bits[k] |= 1 << (D + t)
        queue: deque[int] = deque(range(R))
        if R > 1:
            queue = deque(int(i) for i in rng.permutation(R))
        return cls(
            time=0.0,
            at=at,
            origin=list(at),
            depart=[0.0] * R,
            ctype=[-1] * R,
            amount=[0] * R,
            busy_until=[0.0] * R,
            status=[READY] * R,
            reserve=[None] * R,
            rem=[list(row) for row in instance.task_demands],
            rem_total=[sum(row) for row in instance.task_demands],
            eff=eff,
            eff_total=[sum(col) for col in columns],
            need_bits=need_bits,
            stock=[list(row) for row in instance.depot_stock],
            completion=[math.nan] * instance.num_tasks,
            tasks_done=0,
            travel=0.0,
            robot_travel=[0.0] * R,
            decisions=0,
            sleepers=Sleepers(R),
            heap=[],
            queue=queue,
            robot=None,
            mask=None,
            ended=False,
            reason="",
        )

    def copy(self) -> EpisodeState:
        """An independent copy (the containers are copied; their items are immutable)."""
        return EpisodeState(
            time=self.time,
            at=list(self.at),
            origin=list(self.origin),
            depart=list(self.depart),
            ctype=list(self.ctype),
            amount=list(self.amount),
            busy_until=list(self.busy_until),
            status=list(self.status),
            reserve=list(self.reserve),
            rem=[list(row) for row in self.rem],
            rem_total=list(self.rem_total),
            eff=[list(row) for row in self.eff],
            eff_total=list(self.eff_total),
            need_bits=list(self.need_bits),
            stock=[list(row) for row in self.stock],
            completion=list(self.completion),
            tasks_done=self.tasks_done,
            travel=self.travel,
            robot_travel=list(self.robot_travel),
            decisions=self.decisions,
            sleepers=self.sleepers.copy(),
            heap=list(self.heap),
            queue=deque(self.queue),
            robot=self.robot,
            mask=self.mask,
            ended=self.ended,
            reason=self.reason,
        )

    def add_effective(self, t: int, k: int, delta: int, depots: int) -> None:
        """Change task ``t``'s effective need of type ``k`` by ``delta`` (``depots``: the number
        of depots, the node offset of the tasks)."""
        row = self.eff[t]
        before = row[k] > 0
        row[k] += delta
        self.eff_total[k] += delta
        after = row[k] > 0
        if before != after:
            self.need_bits[k] ^= 1 << (depots + t)


@dataclass(frozen=True, slots=True, eq=False)
class SimSnapshot:
    """A copy of a simulator's episode (see :meth:`~robosched.sim.Simulator.snapshot`): a copy
    of its state, its shields' states, the decision-order generator's state and the length of
    the recorded schedule (which only grows)."""

    state: EpisodeState = field(repr=False)
    shields: Any = field(repr=False)
    rng: Any = field(repr=False)
    segments: int = 0
