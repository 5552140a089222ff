"""What a shield answers and hands out: decisions about events, step results, snapshots and
batches of interned events. Each is an immutable value; :class:`~ltlshield.shield.Shield`
makes them.
"""

from __future__ import annotations

from collections.abc import Hashable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from ltlshield.events import Event
from ltlshield.syntax import Atom

if TYPE_CHECKING:  # numpy loads with the shield that fills these arrays
    import numpy as np

__all__ = ["ClauseId", "Decision", "EventBatch", "ShieldState", "Snapshot", "StepResult"]

#: A clause's id in a shield: its position, a spec entry's name, or the caller's own key.
ClauseId = Hashable


@dataclass(frozen=True, slots=True)
class Decision:
    """The shield's answer about one event.

    Attributes:
        event: the event asked about.
        allowed: true iff after the event every clause (not already violated) can still be met.
        blocked_by: ids of the clauses that block it, in the order they were added: each clause
            that blocks it alone or, when none does, a minimal set that blocks it together
            (without any one of them the rest would allow it).
        permanent: the event stays blocked in every state the blocking clauses can still reach
            (for a set that blocks together: in every state they can reach together).
        wake_on: atoms whose occurrence brings the event closer to being allowed by a blocking
            clause (each is needed by some such event); empty when ``permanent``. A scheduler can
            put whoever wanted the event to sleep until one of them occurs.
        wake_on_any: an event that mentions none of the blocking clauses' atoms would also bring
            it closer (rare: clauses that count steps with ``X``).
    """

    event: Event
    allowed: bool
    blocked_by: tuple[ClauseId, ...] = ()
    permanent: bool = False
    wake_on: frozenset[Atom] = frozenset()
    wake_on_any: bool = False


@dataclass(frozen=True, slots=True)
class StepResult:
    """What recording one event did.

    Attributes:
        event: the event recorded.
        violated: clauses that this event violated for good (they are reported, and ignored by
            later queries, since nothing can repair them).
        changed: clauses whose monitor changed state.
        jointly: clauses that, after this event, can no longer be met together with the clauses
            added before them (jointly violated: ignored by later queries while that lasts).
        affected: clauses about whose events answers may have changed (the groups of the
            changed clauses; every clause when a clause left the conjunction or groups are tied
            by the end of the trace). A caller caching answers re-asks these.
    """

    event: Event
    violated: tuple[ClauseId, ...] = ()
    changed: tuple[ClauseId, ...] = ()
    jointly: tuple[ClauseId, ...] = ()
    affected: tuple[ClauseId, ...] = ()

    @property
    def ok(self) -> bool:
        return not self.violated and not self.jointly


@dataclass(frozen=True, slots=True)
class ShieldState:
    """The state of every monitor of one shield, as an immutable, hashable value.

    Made by :attr:`Shield.state <ltlshield.shield.Shield.state>` and
    :meth:`Shield.successor <ltlshield.shield.Shield.successor>`; equal states have equal
    futures, so a search planner can key its visited set on them.

    Attributes:
        states: each clause's automaton state, by slot.
        ignored: slots of the clauses the state no longer enforces (violated before it).
    """

    shield_token: object = field(repr=False, compare=False)
    version: int = field(repr=False)
    states: tuple[int, ...]
    ignored: frozenset[int] = frozenset()


@dataclass(frozen=True, slots=True)
class Snapshot:
    """A copy of a shield's monitor states, for :meth:`Shield.restore`."""

    version: int
    states: list[int] = field(repr=False)
    counts: np.ndarray = field(repr=False)
    needs: np.ndarray = field(repr=False)
    dead: frozenset[int]
    excluded: frozenset[int]
    default_dead: frozenset[int]
    unstable: frozenset[int]
    unsettled: frozenset[int]
    violations: tuple[tuple[int, ClauseId], ...]
    steps: int


@dataclass(frozen=True, slots=True, eq=False)
class EventBatch:
    """Events interned by one shield, for fast repeated :meth:`Shield.mask` calls."""

    shield_token: object = field(repr=False)
    ids: np.ndarray = field(repr=False)
    events: tuple[Event, ...]

    def __len__(self) -> int:
        return len(self.events)
