"""Which clauses an event touches, and with which letter: the shield's index of interned events.

Events a shield is asked about are interned once: each gets an id and its *touch*, the letter
(bitmask over the clause's atoms) of every clause it mentions. Clauses are indexed by their atoms,
and pattern atoms (``visit(*, n7)``) by their first concrete argument, so interning an event looks
up only the clauses that can match it. The texts and sets of texts callers pass are remembered
too: asking again about the same text costs one dictionary lookup.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterable
from typing import Any

from ltlshield.events import Event, EventLike, as_event
from ltlshield.monitor import Monitor, pattern_key
from ltlshield.syntax import Atom

__all__ = ["EventIndex"]


class EventIndex:
    """Interned events and, for each, the clauses it touches (by slot) with their letters."""

    def __init__(self) -> None:
        self._by_atom: dict[Atom, list[tuple[int, int]]] = {}
        # patterns keyed by (name, arity, position, value) of their first concrete argument, or
        # (name, arity, -1, "") when every argument is a wildcard
        self._by_pattern: dict[tuple[str, int, int, str], list[tuple[Atom, int, int]]] = {}
        self._ids: dict[Event, int] = {}
        #: the forms callers passed (texts, atoms, frozensets, tuples) -> event id
        self.text_ids: dict[Any, int] = {}
        self._many_ids: dict[frozenset[Any], int] = {}  # sets and lists, by their elements
        #: event id -> the event
        self.events: list[Event] = []
        #: event id -> {slot: letter} of the clauses it touches
        self.touch: list[dict[int, int]] = []
        #: slot -> {event id: letter} of the interned events that touch it
        self.slot_events: list[dict[int, int]] = []

    def add_clause(self, slot: int, mon: Monitor) -> None:
        """Index a new clause (slots are added in order) and find the interned events it reads."""
        assert slot == len(self.slot_events)
        self.slot_events.append({})
        for bit_index, atom in enumerate(mon.atoms):
            bit = 1 << bit_index
            if atom.is_pattern:
                self._by_pattern.setdefault(pattern_key(atom), []).append((atom, slot, bit))
            else:
                self._by_atom.setdefault(atom, []).append((slot, bit))
        for ev_id, ev in enumerate(self.events):
            letter = mon.letter(ev)
            if letter:
                self.touch[ev_id][slot] = letter
                self.slot_events[slot][ev_id] = letter

    def remove_clause(self, slot: int, mon: Monitor) -> None:
        for ev_id in self.slot_events[slot]:
            self.touch[ev_id].pop(slot, None)
        self.slot_events[slot] = {}
        for atom in mon.atoms:
            if atom.is_pattern:
                key = pattern_key(atom)
                self._by_pattern[key] = [x for x in self._by_pattern[key] if x[1] != slot]
            else:
                self._by_atom[atom] = [x for x in self._by_atom[atom] if x[0] != slot]

    def lookup(self, event: EventLike) -> int | None:
        """The id of an event asked about before in this very form (text, atom, set of texts)."""
        kind = type(event)
        try:
            if kind is set or kind is list:
                return self._many_ids.get(frozenset(event))  # type: ignore[arg-type]
            return self.text_ids.get(event)  # type: ignore[arg-type]
        except TypeError:  # unhashable elements
            return None

    def intern(self, event: EventLike) -> tuple[int, bool]:
        """The event's id, and whether it is new (its touch was just computed)."""
        got = self.lookup(event)
        if got is not None:
            return got, False
        ev = as_event(event)
        got = self._ids.get(ev)
        new = got is None
        if got is None:
            got = len(self.events)
            self.events.append(ev)
            self._ids[ev] = got
            touch: dict[int, int] = {}
            for atom in ev:
                for slot, bit in self._by_atom.get(atom, ()):
                    touch[slot] = touch.get(slot, 0) | bit
                if self._by_pattern:
                    for pattern, slot, bit in self._patterns_for(atom):
                        if pattern.matches(atom):
                            touch[slot] = touch.get(slot, 0) | bit
            self.touch.append(touch)
            for slot, letter in touch.items():
                self.slot_events[slot][got] = letter
        self._remember(event, got)
        return got, new

    def _remember(self, event: EventLike, ev_id: int) -> None:
        kind = type(event)
        if kind is set or kind is list:
            with contextlib.suppress(TypeError):  # unhashable elements: not remembered
                self._many_ids[frozenset(event)] = ev_id  # type: ignore[arg-type]
        elif isinstance(event, str | Atom | frozenset | tuple):
            with contextlib.suppress(TypeError):
                self.text_ids[event] = ev_id

    def _patterns_for(self, atom: Atom) -> Iterable[tuple[Atom, int, int]]:
        name, n = atom.name, len(atom.args)
        get = self._by_pattern.get
        found = list(get((name, n, -1, ""), ()))
        for i, arg in enumerate(atom.args):
            found.extend(get((name, n, i, arg), ()))
        return found

    def atoms_seen(self) -> frozenset[Atom]:
        return frozenset().union(*self.events)
