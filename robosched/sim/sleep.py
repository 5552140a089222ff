"""Sleep-wake: which robots the shield keeps waiting, and which event wakes each.

A robot the shield blocks only for now sleeps on the atoms that could unblock it (an atom with
a wildcard argument is a *pattern*, matched against each event) or, when the shield cannot say,
on every event. Part of the episode state: copying it is part of the snapshot.
"""

from __future__ import annotations

from collections.abc import Iterable

from ltlshield import Atom

__all__ = ["Sleepers"]


class Sleepers:
    """The sleeping robots and what wakes each: an event's atom, a pattern or any event."""

    __slots__ = ("atoms", "every", "on", "patterns", "since")

    def __init__(self, robots: int) -> None:
        #: per atom, the robots it wakes
        self.on: dict[Atom, set[int]] = {}
        #: robots any event wakes
        self.every: set[int] = set()
        #: ``(pattern, robot)``: the robot wakes on an event the pattern matches
        self.patterns: list[tuple[Atom, int]] = []
        #: per robot, the atoms it sleeps on
        self.atoms: list[tuple[Atom, ...]] = [()] * robots
        #: per robot, when it last fell asleep
        self.since: list[float] = [0.0] * robots

    def __bool__(self) -> bool:
        """Is any robot waiting for an event?"""
        return bool(self.every or self.on or self.patterns)

    def copy(self) -> Sleepers:
        new = Sleepers.__new__(Sleepers)
        new.on = {k: set(v) for k, v in self.on.items()}
        new.every = set(self.every)
        new.patterns = list(self.patterns)
        new.atoms = list(self.atoms)
        new.since = list(self.since)
        return new

    def add(self, r: int, wake: Iterable[Atom], wake_any: bool, now: float) -> None:
        """Robot ``r`` falls asleep at ``now`` until one of ``wake`` occurs (or any event)."""
        self.since[r] = now
        atoms = tuple(wake)
        self.atoms[r] = atoms
        for a in atoms:
            if a.is_pattern:
                self.patterns.append((a, r))
            else:
                self.on.setdefault(a, set()).add(r)
        if wake_any:
            self.every.add(r)

    def woken_by(self, event: Atom | None) -> list[int]:
        """The robots an event wakes (None: the empty event), lowest id first."""
        woken = set(self.every)
        if event is not None:
            woken |= self.on.get(event, set())
            for pattern, r in self.patterns:
                if pattern.matches(event):
                    woken.add(r)
        return sorted(woken)

    def remove(self, r: int) -> None:
        """Robot ``r`` wakes: it waits for nothing any more."""
        for a in self.atoms[r]:
            group = self.on.get(a)
            if group is not None:
                group.discard(r)
                if not group:
                    del self.on[a]
        self.atoms[r] = ()
        self.every.discard(r)
        if self.patterns:
            self.patterns = [x for x in self.patterns if x[1] != r]
