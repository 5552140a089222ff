"""The runtime shield: one monitor per clause, queried by any scheduler, search or RL agent.

The shield never builds the product of its clauses. It keeps one DFA state per clause and an index
from atoms to the clauses that mention them, so a query costs work in proportion to the clauses its
event touches. Events a caller asks about are interned: the shield keeps, for each, how many
clauses it would kill, and updates those counts only when a monitor changes state. A mask over a
pre-interned batch of events (:meth:`Shield.batch`) is then one numpy gather.

>>> shield = Shield(["G !visit(r3, n12)", "!visit(*, n7) W done(t1)"])
>>> shield.allows("visit(r3, n12)"), shield.allows("visit(r1, n7)"), shield.allows("visit(r1, n2)")
(False, False, True)
>>> d = shield.check("visit(r1, n7)")
>>> d.blocked_by, d.permanent, sorted(map(str, d.wake_on))
((1,), False, ['done(t1)'])
>>> _ = shield.step("done(t1)")
>>> shield.allows("visit(r1, n7)")
True
"""

from __future__ import annotations

import warnings
from collections.abc import Iterable, Mapping
from typing import Any

import numpy as np

from ltlshield.automaton import Automaton, Verdict, compile
from ltlshield.errors import ShieldError, UnknownAtomWarning, UnknownClauseError
from ltlshield.events import Event, EventLike, as_event
from ltlshield.monitor import Monitor, Template, pattern_key, shape
from ltlshield.parse import as_formula
from ltlshield.results import ClauseId, Decision, EventBatch, Snapshot, StepResult
from ltlshield.spec import SpecEntry
from ltlshield.syntax import Atom, Formula
from ltlshield.vocabulary import Vocabulary, VocabularyLike

__all__ = ["ClauseLike", "Shield"]

#: What a shield enforces: a formula or its text, or an object with ``.to_formula()`` (a clause).
ClauseLike = str | Formula | Any


class Shield:
    """Enforce clauses at run time.

    Args:
        clauses: formulas (text or :class:`~ltlshield.syntax.Formula`), clause objects (anything
            with ``to_formula()``), spec entries, or a mapping from your own ids to those. Without
            a mapping, ids are ``0, 1, ...`` in order (a spec entry's id is its name).
        vocabulary: the atoms events can carry (a :class:`~ltlshield.vocabulary.Vocabulary`,
            or atoms and their texts, patterns such as ``visit(*, *)`` allowed). A clause that
            mentions an atom outside it could never fire, so adding one warns, once per clause,
            with an :class:`~ltlshield.errors.UnknownAtomWarning` naming clause and atoms.

    Events are atoms, atom texts, event texts (``"a, b"``) or iterables of atoms; see
    :mod:`ltlshield.events`. The shield holds the only mutable state. Queries change nothing a
    caller can observe; they do intern the events asked about, which the shield keeps for its
    life (a few hundred bytes each), so label events from a fixed vocabulary (robot-node moves,
    task completions), not from unbounded values such as time stamps.
    """

    def __init__(
        self,
        clauses: Iterable[ClauseLike] | Mapping[ClauseId, ClauseLike] = (),
        *,
        vocabulary: Vocabulary | VocabularyLike | None = None,
    ) -> None:
        self._token = object()  # identifies this shield's event batches
        self._vocabulary = None if vocabulary is None else Vocabulary.of(vocabulary)
        self._templates: dict[Formula, Template] = {}
        self._monitors: list[Monitor | None] = []
        self._states: list[int] = []  # slot -> DFA state
        self._dead: set[int] = set()  # slots whose clause is violated for good
        self._slot_of: dict[ClauseId, int] = {}
        self._by_atom: dict[Atom, list[tuple[int, int]]] = {}
        # patterns keyed by (name, arity, position, value) of their first concrete argument, or
        # (name, arity, -1, "") when every argument is a wildcard: an event atom looks up only
        # the patterns that can match it
        self._by_pattern: dict[tuple[str, int, int, str], list[tuple[Atom, int, int]]] = {}
        self._version = 0
        self._steps = 0
        self._violations: list[tuple[int, ClauseId]] = []
        # interned events
        self._event_ids: dict[Event, int] = {}
        self._text_ids: dict[Any, int] = {}
        self._events: list[Event] = []
        self._touch: list[dict[int, int]] = []  # event id -> {slot: letter}
        self._slot_events: list[dict[int, int]] = []  # slot -> {event id: letter}
        self._counts = np.zeros(64, dtype=np.int32)
        self._default_dead: set[int] = set()
        self._unstable: set[int] = set()
        self._decisions: dict[int, Decision] = {}  # event id -> check() answer, while valid
        self._next_auto = 0
        if isinstance(clauses, Mapping):
            for cid, c in clauses.items():
                self._add(c, cid)
        else:
            for c in clauses:
                self._add(c, None)

    # -- clause set -------------------------------------------------------------------------

    def add(self, clause: ClauseLike, *, id: ClauseId | None = None) -> ClauseId:
        """Add a clause, monitored from now on; returns its id. Other monitors are untouched."""
        return self._add(clause, id)

    @property
    def vocabulary(self) -> Vocabulary | None:
        """The atoms events can carry, when the shield was given them."""
        return self._vocabulary

    def atoms_seen(self) -> frozenset[Atom]:
        """Every atom of the events asked about or recorded so far."""
        return frozenset().union(*self._events)

    def _add(self, clause: ClauseLike, id: ClauseId | None) -> ClauseId:
        if isinstance(clause, SpecEntry):
            formula = clause.formula
            if id is None:
                id = clause.name  # noqa: A001
        else:
            formula = as_formula(clause)
        if id is None:
            while self._next_auto in self._slot_of:
                self._next_auto += 1
            id = self._next_auto  # noqa: A001
            self._next_auto += 1
        if id in self._slot_of:
            raise ShieldError(f"a clause with id {id!r} already exists; remove it first")
        shaped, atoms = shape(formula)
        template = self._templates.get(shaped)
        if template is None:
            template = Template(compile(shaped))
            self._templates[shaped] = template
        if template.dfa.is_dead(template.dfa.initial):
            raise ShieldError(
                f"clause {id!r} ({formula}) is unsatisfiable: no trace satisfies it, so the shield "
                "could never allow anything; fix or drop it (ltlshield check tells why)"
            )
        if self._vocabulary is not None:
            outside = self._vocabulary.outside(formula)
            if outside:
                warnings.warn(
                    f"clause {id!r} ({formula}) mentions "
                    f"{', '.join(map(self._vocabulary.explain, outside))}, which no event of the "
                    "vocabulary carries, so the clause can never fire; fix its spelling, or add "
                    "the atom to the vocabulary",
                    UnknownAtomWarning,
                    stacklevel=3,  # the caller of Shield() or add()
                )
        # template variables are sorted by name; map each back to the real atom
        real = tuple(atoms[int(a.name[1:])] for a in template.dfa.atoms)
        slot = len(self._monitors)
        mon = Monitor(id, formula, template, real)
        self._monitors.append(mon)
        self._states.append(template.dfa.initial)
        self._slot_of[id] = slot
        self._slot_events.append({})
        for bit_index, atom in enumerate(real):
            bit = 1 << bit_index
            if atom.is_pattern:
                self._by_pattern.setdefault(pattern_key(atom), []).append((atom, slot, bit))
            else:
                self._by_atom.setdefault(atom, []).append((slot, bit))
        for ev_id, ev in enumerate(self._events):
            letter = mon.letter(ev)
            if letter:
                self._touch[ev_id][slot] = letter
                self._slot_events[slot][ev_id] = letter
        self._version += 1
        self._decisions.clear()
        self._refresh_slot(slot, None)
        return id

    def remove(self, id: ClauseId) -> None:
        """Stop monitoring a clause. Other monitors are untouched."""
        slot = self._slot(id)
        mon = self._monitors[slot]
        assert mon is not None
        self._set_contribution(slot, mon, self._states[slot], add=False)
        for ev_id in self._slot_events[slot]:
            self._touch[ev_id].pop(slot, None)
        self._slot_events[slot] = {}
        for atom in mon.atoms:
            if atom.is_pattern:
                key = pattern_key(atom)
                self._by_pattern[key] = [x for x in self._by_pattern[key] if x[1] != slot]
            else:
                self._by_atom[atom] = [x for x in self._by_atom[atom] if x[0] != slot]
        self._default_dead.discard(slot)
        self._unstable.discard(slot)
        self._dead.discard(slot)
        self._states[slot] = -1
        self._monitors[slot] = None
        del self._slot_of[id]
        self._version += 1
        self._decisions.clear()

    @property
    def ids(self) -> tuple[ClauseId, ...]:
        """Ids of the clauses, in the order they were added."""
        return tuple(m.cid for m in self._monitors if m is not None)

    def formula(self, id: ClauseId) -> Formula:
        """The formula of a clause."""
        mon = self._monitors[self._slot(id)]
        assert mon is not None
        return mon.formula

    def automaton(self, id: ClauseId) -> Automaton:
        """The (shared, atom-renamed) automaton that monitors a clause."""
        mon = self._monitors[self._slot(id)]
        assert mon is not None
        return mon.template.dfa

    def __len__(self) -> int:
        return len(self._slot_of)

    def __contains__(self, id: object) -> bool:
        return id in self._slot_of

    # -- queries ----------------------------------------------------------------------------

    def allows(self, event: EventLike) -> bool:
        """True iff after ``event`` every clause not already violated can still be satisfied."""
        ev = self._intern(event)
        if self._counts[ev]:
            return False
        if self._default_dead:
            touch = self._touch[ev]
            return all(s in touch for s in self._default_dead)
        return True

    def check(self, event: EventLike) -> Decision:
        """Whether ``event`` is allowed, and if not, by which clauses, for how long, until what."""
        ev = self._intern(event)
        cached = self._decisions.get(ev)
        if cached is not None:
            return cached
        decision = self._decide(ev)
        self._decisions[ev] = decision
        return decision

    def _decide(self, ev: int) -> Decision:
        touch = self._touch[ev]
        blocking = self._killed_by(touch)
        blocking.extend((s, 0) for s in self._default_dead if s not in touch)
        if not blocking:
            return Decision(self._events[ev], True)
        blocking.sort()
        permanent = False
        wake: set[Atom] = set()
        wake_any = False
        for slot, letter in blocking:
            mon = self._monitors[slot]
            assert mon is not None
            if mon.template.permanent(self._states[slot], letter):
                permanent = True
                continue
            needed, any_event = mon.template.wake(self._states[slot], letter)
            wake_any = wake_any or any_event
            wake.update(a for i, a in enumerate(mon.atoms) if needed >> i & 1)
        return Decision(
            event=self._events[ev],
            allowed=False,
            blocked_by=tuple(self._monitors[s].cid for s, _ in blocking),  # type: ignore[union-attr]
            permanent=permanent,
            wake_on=frozenset() if permanent else frozenset(wake),
            wake_on_any=False if permanent else wake_any,
        )

    def batch(self, events: Iterable[EventLike]) -> EventBatch:
        """Intern ``events`` once; pass the batch to :meth:`mask` as often as you like."""
        ids = [self._intern(e) for e in events]
        return EventBatch(
            self._token, np.asarray(ids, dtype=np.intp), tuple(self._events[i] for i in ids)
        )

    def mask(self, events: EventBatch | Iterable[EventLike]) -> np.ndarray:
        """A bool array: ``mask[i]`` is :meth:`allows` of the i-th event."""
        if isinstance(events, EventBatch):
            if events.shield_token is not self._token:
                raise ShieldError("this event batch was made by another shield; call batch() here")
            ids = events.ids
        else:
            ids = np.asarray([self._intern(e) for e in events], dtype=np.intp)
        out: np.ndarray = self._counts[ids] == 0
        if self._default_dead:
            for k, ev in enumerate(ids.tolist()):
                if out[k]:
                    touch = self._touch[ev]
                    out[k] = all(s in touch for s in self._default_dead)
        return out

    # -- recording --------------------------------------------------------------------------

    def step(self, event: EventLike) -> StepResult:
        """Record an event: every monitor advances. A violation is recorded and reported."""
        ev = self._intern(event)
        touch = self._touch[ev]
        if not touch and not self._unstable:  # no monitor moves: the common case in a simulator
            self._steps += 1
            return StepResult(self._events[ev])
        slots = set(touch) | self._unstable
        violated: list[ClauseId] = []
        changed: list[ClauseId] = []
        for slot in sorted(slots):
            mon = self._monitors[slot]
            if mon is None or slot in self._dead:
                continue
            old = self._states[slot]
            new = mon.template.dfa.step_letter(old, touch.get(slot, 0))
            if new == old:
                continue
            changed.append(mon.cid)
            self._refresh_slot(slot, old, new)
            if mon.template.dfa.is_dead(new):
                violated.append(mon.cid)
                self._violations.append((self._steps, mon.cid))
        self._steps += 1
        return StepResult(self._events[ev], tuple(violated), tuple(changed))

    def verdicts(self) -> dict[ClauseId, Verdict]:
        """The verdict of every clause on the events recorded so far.

        Before the first event each clause is in its automaton's initial state, which never
        accepts (the empty trace is not a trace), so even ``G !a`` reads *currently violated*
        until one event is recorded; ask :meth:`allows` or :meth:`check` what may happen next.
        """
        return {
            m.cid: m.template.dfa.verdict(self._states[slot])
            for slot, m in enumerate(self._monitors)
            if m is not None
        }

    @property
    def violations(self) -> tuple[tuple[int, ClauseId], ...]:
        """``(step index, clause id)`` of every violation recorded, in order."""
        return tuple(self._violations)

    @property
    def steps(self) -> int:
        """Number of events recorded."""
        return self._steps

    def reset(self) -> None:
        """Put every monitor back to its initial state and forget recorded events."""
        for slot, mon in enumerate(self._monitors):
            if mon is not None:
                self._refresh_slot(slot, self._states[slot], mon.template.dfa.initial)
        self._violations.clear()
        self._steps = 0

    # -- search support ---------------------------------------------------------------------

    def snapshot(self) -> Snapshot:
        """The monitor states (cheap: a tuple and an array copy)."""
        return Snapshot(
            version=self._version,
            states=self._states.copy(),
            counts=self._counts[: len(self._events)].copy(),
            dead=frozenset(self._dead),
            default_dead=frozenset(self._default_dead),
            unstable=frozenset(self._unstable),
            violations=tuple(self._violations),
            steps=self._steps,
        )

    def restore(self, snap: Snapshot) -> None:
        """Return to a snapshot taken with the same clause set."""
        if snap.version != self._version:
            raise ShieldError(
                "snapshot was taken before clauses were added or removed; take a new snapshot"
            )
        self._states[:] = snap.states
        self._dead = set(snap.dead)
        n = len(snap.counts)
        self._counts[:n] = snap.counts
        for ev in range(n, len(self._events)):  # events interned after the snapshot
            self._counts[ev] = self._count(ev)
        self._default_dead = set(snap.default_dead)
        self._decisions.clear()
        self._unstable = set(snap.unstable)
        self._violations = list(snap.violations)
        self._steps = snap.steps

    # -- internals --------------------------------------------------------------------------

    def _slot(self, id: ClauseId) -> int:
        try:
            return self._slot_of[id]
        except (KeyError, TypeError):
            raise UnknownClauseError(
                f"no clause with id {id!r}; known ids: {list(self._slot_of)[:10]}"
            ) from None

    def _intern(self, event: EventLike) -> int:
        # fast paths: the same object or text asked again
        try:
            got = self._text_ids.get(event)  # type: ignore[arg-type]
        except TypeError:  # unhashable iterable
            got = None
        if got is not None:
            return got
        ev = as_event(event)
        got = self._event_ids.get(ev)
        if got is None:
            got = len(self._events)
            self._events.append(ev)
            self._event_ids[ev] = got
            touch: dict[int, int] = {}
            for atom in ev:
                for slot, bit in self._by_atom.get(atom, ()):
                    touch[slot] = touch.get(slot, 0) | bit
                if self._by_pattern:
                    for pattern, slot, bit in self._patterns_for(atom):
                        if pattern.matches(atom):
                            touch[slot] = touch.get(slot, 0) | bit
            self._touch.append(touch)
            for slot, letter in touch.items():
                self._slot_events[slot][got] = letter
            if got >= len(self._counts):
                self._counts = np.concatenate([self._counts, np.zeros_like(self._counts)])
            self._counts[got] = self._count(got)
        if isinstance(event, str | Atom | frozenset):
            self._text_ids[event] = got
        return got

    def _patterns_for(self, atom: Atom) -> Iterable[tuple[Atom, int, int]]:
        name, n = atom.name, len(atom.args)
        get = self._by_pattern.get
        found = list(get((name, n, -1, ""), ()))
        for i, arg in enumerate(atom.args):
            found.extend(get((name, n, i, arg), ()))
        return found

    def _killed_by(self, touch: dict[int, int]) -> list[tuple[int, int]]:
        """The (slot, letter) pairs of touched, live clauses that the event would kill now."""
        states, dead, monitors = self._states, self._dead, self._monitors
        return [
            (slot, letter)
            for slot, letter in touch.items()
            if (mon := monitors[slot]) is not None
            and slot not in dead
            and mon.template.dead_after(states[slot], letter)
        ]

    def _count(self, ev: int) -> int:
        return len(self._killed_by(self._touch[ev]))

    def _set_contribution(self, slot: int, mon: Monitor, state: int, *, add: bool) -> None:
        if slot in self._dead:
            return
        tpl = mon.template
        delta = 1 if add else -1
        for ev, letter in self._slot_events[slot].items():
            if tpl.dead_after(state, letter):
                self._counts[ev] += delta

    def _refresh_slot(self, slot: int, old: int | None, new: int | None = None) -> None:
        """Move a monitor to ``new`` (or register it, when ``old`` is None) and update counts."""
        mon = self._monitors[slot]
        assert mon is not None
        # answers about the events this clause reads are stale; if it is or was killed by the
        # empty letter, every answer is (check() consults such clauses for all events)
        was_default_dead = slot in self._default_dead
        decisions = self._decisions
        if decisions:
            for ev in self._slot_events[slot]:
                decisions.pop(ev, None)
        if old is not None:
            self._set_contribution(slot, mon, old, add=False)
            if new is not None:
                self._states[slot] = new
        tpl = mon.template
        state = self._states[slot]
        violated = tpl.dfa.is_dead(state)
        if violated:
            self._dead.add(slot)
        else:
            self._dead.discard(slot)
        self._set_contribution(slot, mon, state, add=True)
        if not violated and tpl.dead_after(state, 0):
            self._default_dead.add(slot)
        else:
            self._default_dead.discard(slot)
        if was_default_dead or slot in self._default_dead:
            decisions.clear()
        if not violated and not tpl.stable[state]:
            self._unstable.add(slot)
        else:
            self._unstable.discard(slot)
