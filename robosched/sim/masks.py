"""Actions, action masks and the paper's three-mask pipeline (section 4 of the reference problem).

An action is ``Action(op, arg)``: ``MOVE`` to node ``arg``, ``LOAD`` cargo type ``arg`` (always
full capacity) or ``UNLOAD`` (``arg`` is -1). A :class:`Mask` is the set of actions the robot about
to decide may take, kept as bit sets so that a policy's query costs nanoseconds.

The pipeline, for the deciding robot ``r`` and the set ``reach`` of nodes it may move to:

1. allocation filter: a task's *effective* need is its remaining need minus the cargo other robots
   are carrying toward it (the episode state keeps it up to date, see ``Simulator.effective_need``);
2. feasibility mask: what the robot can physically do that contributes to some reachable task's
   effective need (see :func:`options`);
3. sequential shield: nodes the shield blocks now are not in ``reach``, so a blocked task needs
   nothing in steps 1-2 (the robot neither loads for it nor travels to it).

Run with ``reach`` = the nodes not blocked *for good*, the same function gives the post-feasibility
set ``A_cap`` of the paper's Algorithm 1, which decides between sleep (temporary) and inactive.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import TYPE_CHECKING, NamedTuple

import numpy as np

if TYPE_CHECKING:
    from robosched.sim.layout import Layout
    from robosched.sim.shielding import ShieldView
    from robosched.sim.state import EpisodeState

__all__ = ["LOAD", "MOVE", "OPS", "UNLOAD", "Action", "Mask", "bits", "has_work", "options"]

MOVE, LOAD, UNLOAD = 0, 1, 2
#: Operation names, indexed by op code.
OPS = ("MOVE", "LOAD", "UNLOAD")


class Action(NamedTuple):
    """One robot's action: ``(op, arg)``; ``arg`` is a node (MOVE), a cargo type (LOAD) or -1."""

    op: int
    arg: int = -1

    def __str__(self) -> str:
        if self.op == MOVE:
            return f"MOVE({self.arg})"
        if self.op == LOAD:
            return f"LOAD({self.arg})"
        return "UNLOAD"


def bits(x: int) -> Iterator[int]:
    """The indices of the set bits of ``x``, lowest first.

    >>> list(bits(0b10110))
    [1, 2, 4]
    """
    while x:
        low = x & -x
        yield low.bit_length() - 1
        x ^= low


class Mask:
    """The actions a robot may take now: ``unload`` (bool), ``load`` and ``move`` (bit sets over
    cargo types and nodes). Immutable by convention; the simulator makes a new one per decision.

    >>> m = Mask(load=0b101)
    >>> m.actions(), Action(LOAD, 2) in m, bool(m)
    ([Action(op=1, arg=0), Action(op=1, arg=2)], True, True)
    """

    __slots__ = ("load", "move", "unload")

    def __init__(self, *, unload: bool = False, load: int = 0, move: int = 0) -> None:
        self.unload = unload
        self.load = load
        self.move = move

    def __bool__(self) -> bool:
        return self.unload or bool(self.load) or bool(self.move)

    def __contains__(self, action: object) -> bool:
        if not isinstance(action, tuple) or len(action) != 2:
            return False
        op, arg = action
        if op == UNLOAD:
            return self.unload
        if not isinstance(arg, int | np.integer) or arg < 0:
            return False
        if op == LOAD:
            return bool(self.load >> int(arg) & 1)
        if op == MOVE:
            return bool(self.move >> int(arg) & 1)
        return False

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Mask) and (self.unload, self.load, self.move) == (
            other.unload,
            other.load,
            other.move,
        )

    def __hash__(self) -> int:
        return hash((self.unload, self.load, self.move))

    def __repr__(self) -> str:
        load, move = list(bits(self.load)), list(bits(self.move))
        return f"Mask(unload={self.unload}, load={load}, move={move})"

    def actions(self) -> list[Action]:
        """Every allowed action: UNLOAD, then LOADs by type, then MOVEs by node."""
        out = [Action(UNLOAD)] if self.unload else []
        out.extend(Action(LOAD, k) for k in bits(self.load))
        out.extend(Action(MOVE, n) for n in bits(self.move))
        return out

    def ops(self) -> np.ndarray:
        """Bool array over ``(MOVE, LOAD, UNLOAD)``."""
        return np.array([bool(self.move), bool(self.load), self.unload])

    def nodes(self, num_nodes: int) -> np.ndarray:
        """Bool array: may the robot MOVE to each node."""
        return _unpack(self.move, num_nodes)

    def types(self, num_types: int) -> np.ndarray:
        """Bool array: may the robot LOAD each cargo type."""
        return _unpack(self.load, num_types)

    def flat(self, num_nodes: int, num_types: int) -> np.ndarray:
        """One bool array: MOVE to each node, then LOAD of each type, then UNLOAD."""
        return np.concatenate(
            [self.nodes(num_nodes), self.types(num_types), np.array([self.unload])]
        )


def _unpack(x: int, n: int) -> np.ndarray:
    if not x:
        return np.zeros(n, dtype=bool)
    raw = np.frombuffer(x.to_bytes((n + 7) // 8, "little"), dtype=np.uint8)
    return np.unpackbits(raw, bitorder="little")[:n].astype(bool)


def options(
    s: EpisodeState, layout: Layout, shield: ShieldView, r: int, reach: int, *, strict: bool
) -> Mask | None:
    """The feasibility mask of robot ``r`` in state ``s``, given the nodes ``reach`` it may move
    to.

    The caller has already decided that the robot has work (:func:`has_work`) somewhere it may
    ever go; a robot without it is inactive, whatever it carries.

    ``strict``: also ask the shield whether an UNLOAD that completes a task is allowed now (a
    formula may forbid ``done(tK)`` for a while); without it, only a permanent block counts.
    Returns None when the set is empty.
    """
    p = s.at[r]
    need = s.need_bits
    a = s.amount[r]
    D = layout.D
    if a:
        k = s.ctype[r]
        useful = need[k] & reach
        if useful:
            if useful >> p & 1:
                if shield.unload_blocked(s, r, p, k, strict=strict):
                    return None
                return Mask(unload=True)
            return Mask(move=useful)
        if p < D:
            return Mask(unload=True)
        moves = reach & layout.depot_bits & ~(1 << p)
        return Mask(move=moves) if moves else None
    types = layout.types[r]
    if p < D:
        stock = s.stock[p]
        loads = 0
        for k in types:
            if stock[k] and need[k] & reach:
                loads |= 1 << k
        if loads:
            return Mask(load=loads)
        moves = 0
        for d in bits(reach & layout.depot_bits & ~(1 << p)):
            stock = s.stock[d]
            if any(stock[k] and need[k] & reach for k in types):
                moves |= 1 << d
        return Mask(move=moves) if moves else None
    moves = reach & layout.depot_bits
    return Mask(move=moves) if moves else None


def has_work(s: EpisodeState, layout: Layout, r: int, reach: int) -> bool:
    """Does some node of ``reach`` effectively need a cargo type robot ``r`` can carry?"""
    need = s.need_bits
    return any(need[k] & reach for k in layout.types[r])
