"""One env's episode inside the vector env, and the flat actions and masks of its layout (see
:mod:`robosched.env.vector`)."""

from __future__ import annotations

from robosched.env.observation import Observer
from robosched.sim import LOAD, MOVE, UNLOAD, Action, EpisodeState, Mask

__all__ = ["ALL_FORCED", "Episode", "action_table", "forced", "mask_bytes"]

#: The error of an episode whose every decision is forced, under ``skip_forced``.
ALL_FORCED = (
    "the episode has no decision with a choice (every robot's action was forced): nothing to "
    "learn or control; use skip_forced=False to step it"
)


class Episode:
    """One env's episode: its observer (simulator and tables), state and flat action table."""

    __slots__ = ("actions", "depots", "fast", "ob", "pending", "sim", "state", "tasks")

    def __init__(self, ob: Observer, actions: list[Action | None]) -> None:
        self.ob = ob
        self.sim = ob.sim
        self.depots = ob.D
        self.tasks = ob.T
        self.actions = actions
        self.start()

    def start(self) -> None:
        """The simulator has reset: a new state, nothing reserved."""
        self.state: EpisodeState = self.sim.state
        #: per robot, the task its move in progress took cargo off the need of (-1: none)
        self.pending = [-1] * self.ob.R
        #: what a step reads, in one tuple
        self.fast = (self.state, self.sim.step, self.depots, self.tasks, self.pending, self.actions)


def action_table(
    depots: int, tasks: int, *, max_depots: int, max_tasks: int, num_types: int
) -> list[Action | None]:
    """The simulator action of each flat index for an instance of ``depots`` depots and
    ``tasks`` tasks in the padded layout (None for padding slots)."""
    mn = max_depots + max_tasks
    table: list[Action | None] = []
    for i in range(mn + num_types + 1):
        if i < max_depots:
            table.append(Action(MOVE, i) if i < depots else None)
        elif i < mn:
            t = i - max_depots
            table.append(Action(MOVE, depots + t) if t < tasks else None)
        elif i < mn + num_types:
            table.append(Action(LOAD, i - mn))
        else:
            table.append(Action(UNLOAD))
    return table


def mask_bytes(m: Mask, depots: int, *, max_depots: int, max_nodes: int, num_types: int) -> bytes:
    """The flat padded mask of ``m`` (an instance of ``depots`` depots) as little-endian bit
    bytes: MOVE to each padded node, LOAD each type, UNLOAD (the vector env's step loop inlines
    it)."""
    move = m.move
    if depots != max_depots:
        move = (move & ((1 << depots) - 1)) | ((move >> depots) << max_depots)
    num_actions = max_nodes + num_types + 1
    flat = move | (m.load << max_nodes) | (int(m.unload) << (num_actions - 1))
    return flat.to_bytes((num_actions + 7) // 8, "little")


def forced(m: Mask) -> Action | None:
    """The only allowed action of ``m``, or None when there is a choice."""
    count = int(m.unload) + m.load.bit_count() + m.move.bit_count()
    if count != 1:
        return None
    if m.unload:
        return Action(UNLOAD)
    if m.load:
        return Action(LOAD, m.load.bit_length() - 1)
    return Action(MOVE, m.move.bit_length() - 1)
