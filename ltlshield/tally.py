"""The shield's per-event bookkeeping: what each interned event does to the enforced clauses,
kept current as monitors move, and the answers read from it.

For every event a shield has interned, :class:`Tally` keeps how many enforced clauses it would
kill alone (``counts``) and how many it would leave owing something the conjunction must decide
(``needs``); and, per clause slot, whether it is violated for good (``dead``), set aside as
jointly violated (``excluded``), killed by the empty letter (``default_dead``), moved by it
(``unstable``), owing something (``unsettled``), or made of atoms that imply each other
(``self_implied``). Those counts change only when a monitor changes state (:meth:`Tally.refresh`),
so a query reads them instead of the clauses. The tally also holds the answers worth keeping
(decisions, joint answers, batch masks) and drops each when what it read changes.

It reads the shield's monitors, states, event index and conjunction (the same objects, never
copied); the shield tells it when a clause is added, removed or moves.
"""

from __future__ import annotations

import numpy as np

from ltlshield.conjunction import Conjunction
from ltlshield.eventindex import EventIndex
from ltlshield.joint import implies
from ltlshield.monitor import Monitor, Template
from ltlshield.results import ClauseId, Decision, EventBatch, Snapshot
from ltlshield.syntax import Atom

__all__ = ["Tally"]


class Tally:
    """Per-event counts, per-slot status and cached answers of one shield (see the module)."""

    def __init__(
        self,
        monitors: list[Monitor | None],
        states: list[int],
        index: EventIndex,
        conj: Conjunction,
        *,
        joint: bool,
    ) -> None:
        self._monitors = monitors
        self._states = states  # slot -> DFA state
        self._index = index
        self._conj = conj
        self._joint = joint
        self.counts = np.zeros(64, dtype=np.int32)  # event id -> clauses it kills alone
        self.needs = np.zeros(64, dtype=np.int32)  # event id -> clauses it leaves owing
        self.dead: set[int] = set()  # slots whose clause is violated for good
        self.excluded: set[int] = set()  # slots jointly violated: ignored while that lasts
        self.default_dead: set[int] = set()
        self.unstable: set[int] = set()
        self.unsettled: set[int] = set()  # enforced slots that owe something
        # slots whose clause has atoms that imply each other (v(r1,n1) holds, so v(*,n1) does):
        # its automaton alone reads them as independent, so its answers come from its product
        self.self_implied: set[int] = set()
        self.decisions: dict[int, Decision] = {}  # event id -> check() answer, while valid
        self._joint_ok: dict[int, bool] = {}  # event id -> joint answer, while valid
        self._joint_decided: set[int] = set()  # cached decisions that read several clauses
        self.batch_masks: dict[EventBatch, np.ndarray] = {}  # joint masks, while valid

    # -- clause set -------------------------------------------------------------------------

    def add_slot(self, slot: int, mon: Monitor) -> None:
        """Count a clause just indexed (its state is already in the shield's states)."""
        if any(implies(a, b) for a in mon.atoms for b in mon.atoms):
            self.self_implied.add(slot)
        self.refresh(slot, None)

    def remove_slot(self, slot: int, mon: Monitor) -> None:
        """Take a clause out of every count and status (before the index forgets it)."""
        self._set_contribution(slot, mon, self._states[slot], add=False)
        self.default_dead.discard(slot)
        self.unstable.discard(slot)
        self.unsettled.discard(slot)
        self.dead.discard(slot)
        self.excluded.discard(slot)
        self.self_implied.discard(slot)

    def new_event(self, ev: int) -> None:
        """Count an event just interned."""
        if ev >= len(self.counts):
            grow = np.zeros_like(self.counts)
            self.counts = np.concatenate([self.counts, grow])
            self.needs = np.concatenate([self.needs, grow])
        self._count(ev)

    # -- cached answers ---------------------------------------------------------------------

    def clauses_changed(self) -> None:
        """Drop the answers a clause added or removed makes stale."""
        self.decisions.clear()
        self.forget_joint()

    def forget_joint(self) -> None:
        self._joint_ok.clear()
        self.batch_masks.clear()

    def states_changed(self) -> None:
        """Drop every cached answer (a clause left or rejoined the conjunction)."""
        self.decisions.clear()
        self.forget_joint()
        self._joint_decided.clear()
        self._conj.states_changed()

    def joint_allows(self, ev: int) -> bool:
        got = self._joint_ok.get(ev)
        if got is None:
            got = self._joint_ok[ev] = self._conj.event_ok(self._index.touch[ev], self.ignored())
        return got

    # -- slots ------------------------------------------------------------------------------

    def ignored(self) -> frozenset[int]:
        if not self.dead and not self.excluded:
            return frozenset()
        return frozenset(self.dead | self.excluded)

    def enforced_slots(self) -> list[int]:
        return [
            s
            for s, m in enumerate(self._monitors)
            if m is not None and s not in self.dead and s not in self.excluded
        ]

    def conflict(self) -> list[int] | None:
        """A minimal set of enforced clauses that cannot all be met now (``None``: none)."""
        conj = self._conj
        if not self.unsettled:
            return None
        if self._joint:
            if conj.live(self._states, self.ignored()):
                return None
            return conj.minimise(sorted(self.enforced_slots()), self._states)
        # each clause alone: only those whose atoms imply each other need their product
        conflict = [s for s in sorted(self.unsettled) if not conj.subset_live([s], self._states)]
        return conflict[:1] or None

    def resolve(self) -> list[int]:
        """If the enforced clauses cannot all be met, set aside the fewest, latest added, that
        restore it (jointly violated); readmit those that can be met again. Returns the slots
        newly set aside."""
        conj = self._conj
        if not self.excluded and (not self.unsettled or conj.live(self._states, self.ignored())):
            return []
        order = [s for s, m in enumerate(self._monitors) if m is not None and s not in self.dead]
        _, dropped = conj.keepable(order)
        newly = [s for s in dropped if s not in self.excluded]
        back = [s for s in self.excluded if s not in dropped]
        for slot in newly:
            mon = self._monitors[slot]
            assert mon is not None
            self._set_contribution(slot, mon, self._states[slot], add=False)
            self.excluded.add(slot)
            self.default_dead.discard(slot)
            self.unstable.discard(slot)
            self.unsettled.discard(slot)
        for slot in back:
            self.excluded.discard(slot)
            self.refresh(slot, None)
        if newly or back:
            self.states_changed()
        return newly

    def reset(self) -> None:
        """Put every monitor back to its initial state."""
        excluded, self.excluded = self.excluded, set()
        for slot, mon in enumerate(self._monitors):
            if mon is None:
                continue
            if slot in excluded:  # its counts were taken out when it was set aside
                self._states[slot] = mon.template.dfa.initial
                self.refresh(slot, None)
            else:
                self.refresh(slot, self._states[slot], mon.template.dfa.initial)
        self.states_changed()

    def snapshot(
        self, *, version: int, violations: tuple[tuple[int, ClauseId], ...], steps: int
    ) -> Snapshot:
        n = len(self._index.events)
        return Snapshot(
            version=version,
            states=self._states.copy(),
            counts=self.counts[:n].copy(),
            needs=self.needs[:n].copy(),
            dead=frozenset(self.dead),
            excluded=frozenset(self.excluded),
            default_dead=frozenset(self.default_dead),
            unstable=frozenset(self.unstable),
            unsettled=frozenset(self.unsettled),
            violations=violations,
            steps=steps,
        )

    def restore(self, snap: Snapshot) -> None:
        """The states, counts and status of a snapshot taken with the same clause set."""
        self._states[:] = snap.states
        self.dead = set(snap.dead)
        self.excluded = set(snap.excluded)
        n = len(snap.counts)
        self.counts[:n] = snap.counts
        self.needs[:n] = snap.needs
        for ev in range(n, len(self._index.events)):  # events interned after the snapshot
            self._count(ev)
        self.default_dead = set(snap.default_dead)
        self.states_changed()
        self.unstable = set(snap.unstable)
        self.unsettled = set(snap.unsettled)

    # -- decisions --------------------------------------------------------------------------

    def decide(self, ev: int) -> Decision:
        """The :meth:`~ltlshield.shield.Shield.check` answer about an interned event."""
        touch = self._index.touch[ev]
        blocking = self._killed_by(touch)
        blocking.extend((s, 0) for s in self.default_dead if s not in touch)
        if blocking and self.self_implied:  # those its automaton alone does not see blocking
            named = {s for s, _ in blocking}
            after = self._conj.states_after(touch)
            blocking.extend(
                (s, touch.get(s, 0))
                for s in self.self_implied
                if s not in named
                and s not in self.dead
                and s not in self.excluded
                and not self._conj.subset_live([s], after)
            )
        if not blocking:
            if not (self.unsettled or self.needs[ev]):
                return Decision(self._index.events[ev], True)
            self._joint_decided.add(ev)
            if self.joint_allows(ev):
                return Decision(self._index.events[ev], True)
            return self._decide_jointly(ev)
        blocking.sort()
        permanent = False
        wake: set[Atom] = set()
        wake_any = False
        for slot, letter in blocking:
            mon = self._monitors[slot]
            assert mon is not None
            if slot in self.self_implied:  # its automaton alone over-counts its letters
                alone_permanent, alone_wake, alone_any = self._conj.explain([slot], touch)
                permanent = permanent or alone_permanent
                if not alone_permanent:
                    wake.update(alone_wake)
                    wake_any = wake_any or alone_any
                continue
            if mon.template.permanent(self._states[slot], letter):
                permanent = True
                continue
            needed, any_event = mon.template.wake(self._states[slot], letter)
            wake_any = wake_any or any_event
            wake.update(a for i, a in enumerate(mon.atoms) if needed >> i & 1)
        return Decision(
            event=self._index.events[ev],
            allowed=False,
            blocked_by=tuple(self._monitors[s].cid for s, _ in blocking),  # type: ignore[union-attr]
            permanent=permanent,
            wake_on=frozenset() if permanent else frozenset(wake),
            wake_on_any=False if permanent else wake_any,
        )

    def _decide_jointly(self, ev: int) -> Decision:
        conj = self._conj
        touch = self._index.touch[ev]
        slots = conj.blocking_set(touch, self.ignored())
        permanent, wake, wake_any = conj.explain(slots, touch)
        return Decision(
            event=self._index.events[ev],
            allowed=False,
            blocked_by=tuple(self._monitors[s].cid for s in slots),  # type: ignore[union-attr]
            permanent=permanent,
            wake_on=frozenset(wake),
            wake_on_any=wake_any,
        )

    def _killed_by(self, touch: dict[int, int]) -> list[tuple[int, int]]:
        """The (slot, letter) pairs of touched, enforced clauses that the event would kill now."""
        states, dead, excluded, monitors = self._states, self.dead, self.excluded, self._monitors
        return [
            (slot, letter)
            for slot, letter in touch.items()
            if (mon := monitors[slot]) is not None
            and slot not in dead
            and slot not in excluded
            and mon.template.dead_after(states[slot], letter)
        ]

    # -- counts -----------------------------------------------------------------------------

    def _count(self, ev: int) -> None:
        """Fill an event's counts from scratch."""
        kills = owes = 0
        states, monitors = self._states, self._monitors
        for slot, letter in self._index.touch[ev].items():
            mon = monitors[slot]
            if mon is None or slot in self.dead or slot in self.excluded:
                continue
            after = mon.template.after(states[slot], letter)
            kills += after == Template.DEAD
            owes += self._owes(slot, after)
        self.counts[ev] = kills
        self.needs[ev] = owes

    def _set_contribution(self, slot: int, mon: Monitor, state: int, *, add: bool) -> None:
        if slot in self.dead or slot in self.excluded:
            return
        after = mon.template.after
        delta = 1 if add else -1
        counts, needs = self.counts, self.needs
        reasoned = self._joint
        if slot in self.self_implied:  # every event it reads is decided on its product
            for ev, letter in self._index.slot_events[slot].items():
                if after(state, letter) == Template.DEAD:
                    counts[ev] += delta
                else:
                    needs[ev] += delta
            return
        for ev, letter in self._index.slot_events[slot].items():
            got = after(state, letter)
            if got == Template.DEAD:
                counts[ev] += delta
            elif reasoned and got == Template.OWES:
                needs[ev] += delta

    def _owes(self, slot: int, after: int) -> bool:
        """Whether an event that leaves the clause so must be decided by the conjunction."""
        if after == Template.DEAD:
            return False
        if slot in self.self_implied:
            return True
        return self._joint and after == Template.OWES

    def refresh(self, slot: int, old: int | None, new: int | None = None) -> None:
        """Move a monitor to ``new`` (or register it, when ``old`` is None) and update counts."""
        mon = self._monitors[slot]
        assert mon is not None
        # answers about the events this clause reads are stale; if it is or was killed by the
        # empty letter, every answer is (check() consults such clauses for all events)
        was_default_dead = slot in self.default_dead
        was_settled = not self.unsettled
        decisions = self.decisions
        if decisions:
            for ev in self._index.slot_events[slot]:
                decisions.pop(ev, None)
        if old is not None:
            self._set_contribution(slot, mon, old, add=False)
            if new is not None:
                self._states[slot] = new
        tpl = mon.template
        state = self._states[slot]
        violated = tpl.dfa.is_dead(state)
        if violated:
            self.dead.add(slot)
        else:
            self.dead.discard(slot)
        if slot in self.excluded:
            return
        self._set_contribution(slot, mon, state, add=True)
        if not violated and tpl.dead_after(state, 0):
            self.default_dead.add(slot)
        else:
            self.default_dead.discard(slot)
        if not violated and not tpl.stable[state]:
            self.unstable.add(slot)
        else:
            self.unstable.discard(slot)
        if not violated and (slot in self.self_implied or (self._joint and not tpl.settled[state])):
            self.unsettled.add(slot)
        else:
            self.unsettled.discard(slot)
        if was_default_dead or slot in self.default_dead:
            decisions.clear()
        if self._joint or self.self_implied:
            # joint answers read the clause's group; answers taken while nothing was owed
            # (per clause) are stale once something is
            self.forget_joint()
            self._conj.states_changed()
            for ev in self._joint_decided:
                decisions.pop(ev, None)
            self._joint_decided.clear()
            if was_settled and self.unsettled:
                decisions.clear()
