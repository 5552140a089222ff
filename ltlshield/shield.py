"""The runtime shield: one monitor per clause, queried by any scheduler, search or RL agent.

An event is allowed iff after it some finite continuation satisfies every clause together (the
*joint* answer; ``joint=False`` asks each clause alone, which is weaker: ``G(p -> G !q)`` and
``F q`` each allow ``p``, after which they cannot both hold).

The shield never builds the product of all its clauses. It keeps one DFA state per clause and an
index from atoms to the clauses that mention them, so a query costs work in proportion to the
clauses its event touches. Events a caller asks about are interned: the shield keeps, for each,
how many clauses it would kill alone and how many it would leave owing something, and updates
those counts only when a monitor changes state. When nothing is owed the joint answer is the
per-clause one, and a mask over a pre-interned batch of events (:meth:`Shield.batch`) is one numpy
gather. Otherwise only the groups of clauses that share atoms are decided together
(:mod:`ltlshield.conjunction`), memoised by the groups' states.

>>> shield = Shield(["G !visit(r3, n12)", "!visit(*, n7) W done(t1)"])
>>> shield.allows("visit(r3, n12)"), shield.allows("visit(r1, n7)"), shield.allows("visit(r1, n2)")
(False, False, True)
>>> d = shield.check("visit(r1, n7)")
>>> d.blocked_by, d.permanent, sorted(map(str, d.wake_on))
((1,), False, ['done(t1)'])
>>> _ = shield.step("done(t1)")
>>> shield.allows("visit(r1, n7)")
True

Joint dead ends are blocked too, and the clauses that block together are named:

>>> shield = Shield(["G(p -> G !q)", "F q"])
>>> d = shield.check("p")
>>> d.allowed, d.blocked_by, d.permanent
(False, (0, 1), False)
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

import numpy as np

from ltlshield.automaton import Automaton, Verdict
from ltlshield.clauseset import ClauseLike, ClauseSet
from ltlshield.conjunction import Conjunction
from ltlshield.errors import ShieldError
from ltlshield.eventindex import EventIndex
from ltlshield.events import EventLike
from ltlshield.results import ClauseId, Decision, EventBatch, ShieldState, Snapshot, StepResult
from ltlshield.syntax import Atom, Formula
from ltlshield.tally import Tally
from ltlshield.vocabulary import Vocabulary, VocabularyLike

__all__ = ["Shield"]

# Up to this many events a mask asks allows() for each (cheaper than the array operations).
_FEW = 16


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
        joint: answer for the conjunction (the default): an event is allowed iff after it some
            finite continuation satisfies every clause. ``False`` answers per clause: an event is
            allowed iff no clause alone is then unsatisfiable, which is cheaper and weaker.
        joint_budget: the most product states one group of interacting clauses may explore; past
            it the shield answers per clause for that group and warns once
            (:class:`~ltlshield.errors.JointBudgetWarning`).

    Raises:
        ShieldError: a clause is unsatisfiable, or (``joint``) the clauses cannot all hold on any
            trace; the message names a minimal set of them.

    Events are atoms, atom texts, event texts (``"a, b"``), or sets, lists or tuples of atoms or
    their texts; see :mod:`ltlshield.events`. The shield holds the only mutable state. Queries
    change nothing a caller can observe; they do intern the events asked about, which the shield
    keeps for its life (a few hundred bytes each), so label events from a fixed vocabulary
    (robot-node moves, task completions), not from unbounded values such as time stamps.

    A clause that can no longer be met together with the clauses added before it (which happens
    only when a blocked event is recorded) is *jointly violated*: reported by :meth:`step` and
    :meth:`verdicts`, and ignored by later queries while the conflict lasts.
    """

    def __init__(
        self,
        clauses: Iterable[ClauseLike] | Mapping[ClauseId, ClauseLike] = (),
        *,
        vocabulary: Vocabulary | VocabularyLike | None = None,
        joint: bool = True,
        joint_budget: int = 100_000,
    ) -> None:
        if not isinstance(joint, bool):
            raise TypeError(f"joint must be True or False, got {joint!r}")
        if isinstance(joint_budget, bool) or not isinstance(joint_budget, int) or joint_budget < 1:
            raise ValueError(f"joint_budget must be a positive int, got {joint_budget!r}")
        self._token = object()  # identifies this shield's event batches and states
        self._clauses = ClauseSet(vocabulary)
        # the clause set's lists and map, shared with the index, tally and conjunction
        self._monitors = self._clauses.monitors
        self._states = self._clauses.states
        self._slot_of = self._clauses.slot_of
        self._index = EventIndex()
        self._text_ids = self._index.text_ids
        self._version = 0
        self._revision = 0  # bumped whenever an answer of allows/check/mask may change
        # a revision at which every monitor was in its initial state (reset has nothing to do
        # while the revision stays there: nothing moved since)
        self._initial_revision = -1
        self._quiet: dict[int, StepResult] = {}  # event id -> the result of a step moving nothing
        # the texts among those, while the clauses stay the same (a new clause may watch them)
        self._quiet_texts: dict[str, StepResult] = {}
        self._steps = 0
        self._violations: list[tuple[int, ClauseId]] = []
        # per (ignored slots, group): the group's clause ids, for StepResult.affected
        self._group_ids: dict[tuple[frozenset[int], int], tuple[ClauseId, ...]] = {}
        self._joint = joint
        self._conj = Conjunction(
            self._monitors, self._states, budget=joint_budget, per_clause=not joint
        )
        self._tally = Tally(self._monitors, self._states, self._index, self._conj, joint=joint)
        if isinstance(clauses, Mapping):
            for cid, c in clauses.items():
                self._add(c, cid)
        else:
            for c in clauses:
                self._add(c, None)
        self._check_satisfiable(None)

    # -- clause set -------------------------------------------------------------------------

    def add(self, clause: ClauseLike, *, id: ClauseId | None = None) -> ClauseId:
        """Add a clause, monitored from now on; returns its id. Other monitors are untouched.

        Raises:
            ShieldError: the clause is unsatisfiable, or cannot hold together with the others
                after the events recorded so far (nothing is added then).
        """
        cid = self._add(clause, id)
        self._check_satisfiable(cid)
        return cid

    @property
    def joint(self) -> bool:
        """Whether answers are for the conjunction (see the class docstring)."""
        return self._joint

    @property
    def vocabulary(self) -> Vocabulary | None:
        """The atoms events can carry, when the shield was given them."""
        return self._clauses.vocabulary

    def atoms_seen(self) -> frozenset[Atom]:
        """Every atom of the events asked about or recorded so far."""
        return self._index.atoms_seen()

    def _add(self, clause: ClauseLike, id: ClauseId | None) -> ClauseId:
        slot, mon = self._clauses.add(clause, id, stacklevel=3)  # the caller of Shield() or add()
        self._index.add_clause(slot, mon)
        self._clauses_changed()
        self._tally.add_slot(slot, mon)
        return mon.cid

    def _check_satisfiable(self, added: ClauseId | None) -> None:
        """Raise if the enforced clauses cannot all be met now (undoing ``added``)."""
        if not self._slot_of:
            return
        conflict = self._tally.conflict()
        if conflict is None:
            return
        ids = self._clauses.ids_of(conflict)
        texts = "; ".join(f"{cid!r}: {self.formula(cid)}" for cid in ids)
        if added is not None:
            self.remove(added)
        when = f"after the {self._steps} events recorded" if self._steps else "on any trace"
        raise ShieldError(
            f"clauses {tuple(ids)} cannot all hold {when} ({texts}), so the shield could never "
            "allow anything; fix or drop one of them (ltlshield check tells why)"
        )

    def remove(self, id: ClauseId) -> None:
        """Stop monitoring a clause. Other monitors are untouched."""
        slot = self._clauses.slot(id)
        mon = self._monitors[slot]
        assert mon is not None
        self._tally.remove_slot(slot, mon)
        self._index.remove_clause(slot, mon)
        self._clauses.drop(slot)
        self._clauses_changed()
        if self._tally.excluded:  # those set aside because of the removed clause rejoin
            self._resolve()

    @property
    def ids(self) -> tuple[ClauseId, ...]:
        """Ids of the clauses, in the order they were added."""
        return self._clauses.ids

    def formula(self, id: ClauseId) -> Formula:
        """The formula of a clause."""
        return self._clauses.formula(id)

    def automaton(self, id: ClauseId) -> Automaton:
        """The (shared, atom-renamed) automaton that monitors a clause."""
        return self._clauses.automaton(id)

    def __len__(self) -> int:
        return len(self._slot_of)

    def __contains__(self, id: object) -> bool:
        return id in self._slot_of

    # -- queries ----------------------------------------------------------------------------

    def allows(self, event: EventLike) -> bool:
        """True iff after ``event`` the clauses not already violated can still be satisfied
        (together; each alone with ``joint=False``)."""
        ev = self._intern(event)
        tally = self._tally
        if tally.counts[ev]:
            return False
        if tally.default_dead:
            touch = self._index.touch[ev]
            if not all(s in touch for s in tally.default_dead):
                return False
        if not (tally.unsettled or tally.needs[ev]):
            return True
        return tally.joint_allows(ev)

    def check(self, event: EventLike) -> Decision:
        """Whether ``event`` is allowed, and if not, by which clauses, for how long, until what."""
        ev = self._intern(event)
        decisions = self._tally.decisions
        cached = decisions.get(ev)
        if cached is not None:
            return cached
        decision = self._tally.decide(ev)
        decisions[ev] = decision
        return decision

    def batch(self, events: Iterable[EventLike]) -> EventBatch:
        """Intern ``events`` once; pass the batch to :meth:`mask` as often as you like."""
        ids = [self._intern(e) for e in events]
        return EventBatch(
            self._token,
            np.asarray(ids, dtype=np.intp),
            tuple(self._index.events[i] for i in ids),
        )

    def mask(self, events: EventBatch | Iterable[EventLike]) -> np.ndarray:
        """A bool array: ``mask[i]`` is :meth:`allows` of the i-th event."""
        if isinstance(events, EventBatch):
            if events.shield_token is not self._token:
                raise ShieldError("this event batch was made by another shield; call batch() here")
            ids = events.ids
        else:
            events = events if isinstance(events, list | tuple) else list(events)
            if len(events) <= _FEW:
                return np.array([self.allows(e) for e in events], dtype=bool)
            ids = np.asarray([self._intern(e) for e in events], dtype=np.intp)
        tally = self._tally
        out: np.ndarray = tally.counts[ids] == 0
        if tally.default_dead:
            touches = self._index.touch
            for k, ev in enumerate(ids.tolist()):
                if out[k]:
                    touch = touches[ev]
                    out[k] = all(s in touch for s in tally.default_dead)
        if tally.unsettled or tally.self_implied or self._joint:
            ask = out if tally.unsettled else out & (tally.needs[ids] > 0)
            if ask.any():
                batch = events if isinstance(events, EventBatch) else None
                masks = tally.batch_masks
                known = masks.get(batch) if batch is not None else None
                if known is not None:
                    return known.copy()
                for k in np.flatnonzero(ask).tolist():
                    out[k] = tally.joint_allows(int(ids[k]))
                if batch is not None:
                    if len(masks) > 256:
                        masks.clear()
                    masks[batch] = out.copy()
        return out

    # -- recording --------------------------------------------------------------------------

    def step(self, event: EventLike) -> StepResult:
        """Record an event: every monitor advances. A violation is recorded and reported."""
        tally = self._tally
        if type(event) is str:  # a text seen before that moves no monitor: one lookup
            quiet = self._quiet_texts.get(event)
            if quiet is not None and not tally.unstable and not tally.excluded:
                self._steps += 1
                return quiet
        ev = self._intern(event)
        touch = self._index.touch[ev]
        if not touch and not tally.unstable and not tally.excluded:
            # no monitor moves: the common case in a simulator (its result, immutable, is kept)
            self._steps += 1
            quiet = self._quiet.get(ev)
            if quiet is None:
                quiet = self._quiet[ev] = StepResult(self._index.events[ev])
            if type(event) is str:
                self._quiet_texts[event] = quiet
            return quiet
        slots = set(touch) | tally.unstable | tally.excluded
        violated: list[ClauseId] = []
        changed: list[ClauseId] = []
        for slot in sorted(slots):
            mon = self._monitors[slot]
            if mon is None or slot in tally.dead:
                continue
            old = self._states[slot]
            new = mon.template.dfa.step_letter(old, touch.get(slot, 0))
            if new == old:
                continue
            changed.append(mon.cid)
            tally.refresh(slot, old, new)
            if mon.template.dfa.is_dead(new):
                violated.append(mon.cid)
                self._violations.append((self._steps, mon.cid))
        if changed:
            self._revision += 1
        jointly: tuple[ClauseId, ...] = ()
        affected: tuple[ClauseId, ...] = tuple(changed)
        if self._joint and changed:
            jointly = self._resolve()
            affected = self._affected(changed, whole=bool(violated or jointly))
        self._steps += 1
        return StepResult(
            self._index.events[ev], tuple(violated), tuple(changed), jointly, affected
        )

    def _affected(self, changed: list[ClauseId], *, whole: bool) -> tuple[ClauseId, ...]:
        """The clauses whose answers may differ after ``changed`` moved: their groups, or all
        clauses when groups are tied by the end of the trace or a clause left the conjunction
        (``whole``)."""
        conj = self._conj
        ignored = self._tally.ignored()
        struct = conj.structure(ignored)
        if whole or struct.rigid:
            return self.ids
        out: set[int] = set()
        groups: set[int] = set()
        for cid in changed:
            slot = self._slot_of[cid]
            ci = struct.comp_of.get(slot)
            if ci is None:
                out.add(slot)
            else:
                groups.add(ci)
        if len(groups) == 1 and not out:  # the common case: one group, its ids made once
            (ci,) = groups
            key = (ignored, ci)
            got = self._group_ids.get(key)
            if got is None:
                got = self._group_ids[key] = self._clauses.ids_of(struct.comps[ci][0])
            return got
        for ci in groups:
            out.update(struct.comps[ci][0])
        return self._clauses.ids_of(sorted(out))

    def _resolve(self) -> tuple[ClauseId, ...]:
        """After a step: if the enforced clauses cannot all be met, set aside the fewest, latest
        added, that restore it (jointly violated); readmit those that can be met again."""
        newly = self._tally.resolve()
        ids = self._clauses.ids_of(newly)
        self._violations.extend((self._steps, cid) for cid in ids)
        return ids

    def verdicts(self) -> dict[ClauseId, Verdict]:
        """The verdict of every clause on the events recorded so far.

        Before the first event each clause is in its automaton's initial state, which never
        accepts (the empty trace is not a trace), so even ``G !a`` reads *currently violated*
        until one event is recorded; ask :meth:`allows` or :meth:`check` what may happen next.
        A jointly violated clause that the trace does not satisfy now reads
        :attr:`~ltlshield.automaton.Verdict.JOINTLY_VIOLATED`.
        """
        out = {}
        excluded = self._tally.excluded
        for slot, m in enumerate(self._monitors):
            if m is None:
                continue
            verdict = m.template.dfa.verdict(self._states[slot])
            if slot in excluded and not verdict.satisfied:
                verdict = Verdict.JOINTLY_VIOLATED
            out[m.cid] = verdict
        return out

    @property
    def violations(self) -> tuple[tuple[int, ClauseId], ...]:
        """``(step index, clause id)`` of every violation recorded, alone or joint, in order."""
        return tuple(self._violations)

    @property
    def revision(self) -> int:
        """A number that changes whenever an answer of :meth:`allows`, :meth:`check` or
        :meth:`mask` may change: after a step that moved some monitor, a reset after one, a
        restore, or a clause added or removed. Under one revision the same events get the same
        answers, so a caller may look up a cache of masks only when it moves (as
        :class:`~ltlshield.gym.ShieldWrapper` does, keyed on :attr:`state`)."""
        return self._revision

    @property
    def steps(self) -> int:
        """Number of events recorded."""
        return self._steps

    def reset(self) -> None:
        """Put every monitor back to its initial state and forget recorded events."""
        self._violations.clear()
        self._steps = 0
        if self._revision != self._initial_revision:  # a monitor may have moved since
            self._tally.reset()
            self._revision += 1
            self._initial_revision = self._revision

    # -- search support ---------------------------------------------------------------------

    @property
    def state(self) -> ShieldState:
        """The monitors' states now, as an immutable, hashable value (see :meth:`successor`)."""
        return ShieldState(self._token, self._version, tuple(self._states), self._tally.ignored())

    def successor(self, state: ShieldState, event: EventLike) -> ShieldState:
        """The state after ``event`` from ``state``; pure: the shield itself does not move."""
        self._own(state)
        states = self._conj.successor(state.states, self._index.touch[self._intern(event)])
        return ShieldState(self._token, self._version, states, state.ignored)

    def dead(self, state: ShieldState) -> bool:
        """No finite continuation from ``state`` satisfies every clause it enforces (together;
        alone with ``joint=False``). An event is allowed iff its successor is not dead."""
        return self.distance(state) is None

    def satisfied(self, state: ShieldState) -> bool:
        """The trace that led to ``state`` satisfies every clause it enforces: a goal."""
        self._own(state)
        return self._conj.accepting(state.states, state.ignored)

    def distance(self, state: ShieldState) -> int | None:
        """The fewest further events after which every enforced clause accepts: 0 iff
        :meth:`satisfied`, ``None`` iff :meth:`dead`. Events are any sets of atoms, so for a
        planner whose world allows fewer, this is a lower bound: an admissible heuristic."""
        self._own(state)
        return self._conj.distance(state.states, state.ignored)

    def _own(self, state: ShieldState) -> None:
        if not isinstance(state, ShieldState) or state.shield_token is not self._token:
            raise ShieldError("this state was made by another shield; use its state property")
        if state.version != self._version:
            raise ShieldError(
                "this state was taken before clauses were added or removed; take shield.state again"
            )

    def snapshot(self) -> Snapshot:
        """The monitor states (cheap: a tuple and an array copy)."""
        return self._tally.snapshot(
            version=self._version, violations=tuple(self._violations), steps=self._steps
        )

    def restore(self, snap: Snapshot) -> None:
        """Return to a snapshot taken with the same clause set."""
        if snap.version != self._version:
            raise ShieldError(
                "snapshot was taken before clauses were added or removed; take a new snapshot"
            )
        self._tally.restore(snap)
        self._violations = list(snap.violations)
        self._steps = snap.steps
        self._revision += 1

    # -- internals --------------------------------------------------------------------------

    def _clauses_changed(self) -> None:
        self._quiet_texts.clear()
        self._version += 1
        self._revision += 1
        self._group_ids.clear()
        self._tally.clauses_changed()
        self._conj.clauses_changed()

    def _intern(self, event: EventLike) -> int:
        # the commonest forms, a text or an atom asked again, are one dictionary lookup
        kind = type(event)
        if kind is str or kind is Atom:
            got = self._text_ids.get(event)
        else:
            got = self._index.lookup(event)
        if got is not None:
            return got
        got, new = self._index.intern(event)
        if new:
            self._tally.new_event(got)
        return got
