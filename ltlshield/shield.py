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

import warnings
from collections.abc import Iterable, Mapping
from typing import Any

import numpy as np

from ltlshield.automaton import Automaton, Verdict, compile
from ltlshield.conjunction import Conjunction
from ltlshield.errors import ShieldError, UnknownAtomWarning, UnknownClauseError
from ltlshield.eventindex import EventIndex
from ltlshield.events import EventLike
from ltlshield.joint import FAR, implies
from ltlshield.monitor import Monitor, Template, shape
from ltlshield.parse import as_formula
from ltlshield.results import ClauseId, Decision, EventBatch, ShieldState, Snapshot, StepResult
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
        self._vocabulary = None if vocabulary is None else Vocabulary.of(vocabulary)
        self._templates: dict[Formula, Template] = {}
        self._monitors: list[Monitor | None] = []
        self._states: list[int] = []  # slot -> DFA state
        self._dead: set[int] = set()  # slots whose clause is violated for good
        self._excluded: set[int] = set()  # slots jointly violated: ignored while that lasts
        self._slot_of: dict[ClauseId, int] = {}
        self._index = EventIndex()
        self._text_ids = self._index.text_ids
        self._version = 0
        self._steps = 0
        self._violations: list[tuple[int, ClauseId]] = []
        self._counts = np.zeros(64, dtype=np.int32)  # event id -> clauses it kills alone
        self._needs = np.zeros(64, dtype=np.int32)  # event id -> clauses it leaves owing
        self._default_dead: set[int] = set()
        self._unstable: set[int] = set()
        self._unsettled: set[int] = set()  # enforced slots that owe something
        self._decisions: dict[int, Decision] = {}  # event id -> check() answer, while valid
        self._joint_ok: dict[int, bool] = {}  # event id -> joint answer, while valid
        self._joint_decided: set[int] = set()  # cached decisions that read several clauses
        self._batch_masks: dict[EventBatch, np.ndarray] = {}  # joint masks, while valid
        # per (ignored slots, group): the group's clause ids, for StepResult.affected
        self._group_ids: dict[tuple[frozenset[int], int], tuple[ClauseId, ...]] = {}
        self._joint = joint
        # slots whose clause has atoms that imply each other (v(r1,n1) holds, so v(*,n1) does):
        # its automaton alone reads them as independent, so its answers come from its product
        self._self_implied: set[int] = set()
        self._conj = Conjunction(
            self._monitors, self._states, budget=joint_budget, per_clause=not joint
        )
        self._next_auto = 0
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
        return self._vocabulary

    def atoms_seen(self) -> frozenset[Atom]:
        """Every atom of the events asked about or recorded so far."""
        return self._index.atoms_seen()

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
        if any(implies(a, b) for a in real for b in real):
            self._self_implied.add(slot)
        self._index.add_clause(slot, mon)
        self._clauses_changed()
        self._refresh_slot(slot, None)
        return id

    def _check_satisfiable(self, added: ClauseId | None) -> None:
        """Raise if the enforced clauses cannot all be met now (undoing ``added``)."""
        conj = self._conj
        if not self._slot_of or not self._unsettled:
            return
        if self._joint:
            if conj.live(self._states, self._ignored()):
                return
            conflict = conj.minimise(sorted(self._enforced_slots()), self._states)
        else:  # each clause alone: only those whose atoms imply each other need their product
            conflict = [
                s for s in sorted(self._unsettled) if not conj.subset_live([s], self._states)
            ][:1]
            if not conflict:
                return
        ids = [self._monitors[s].cid for s in conflict]  # type: ignore[union-attr]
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
        slot = self._slot(id)
        mon = self._monitors[slot]
        assert mon is not None
        self._set_contribution(slot, mon, self._states[slot], add=False)
        self._index.remove_clause(slot, mon)
        self._default_dead.discard(slot)
        self._unstable.discard(slot)
        self._unsettled.discard(slot)
        self._dead.discard(slot)
        self._excluded.discard(slot)
        self._self_implied.discard(slot)
        self._states[slot] = -1
        self._monitors[slot] = None
        del self._slot_of[id]
        self._clauses_changed()
        if self._excluded:  # those set aside because of the removed clause rejoin
            self._resolve()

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
        """True iff after ``event`` the clauses not already violated can still be satisfied
        (together; each alone with ``joint=False``)."""
        ev = self._intern(event)
        if self._counts[ev]:
            return False
        if self._default_dead:
            touch = self._index.touch[ev]
            if not all(s in touch for s in self._default_dead):
                return False
        if not (self._unsettled or self._needs[ev]):
            return True
        return self._joint_allows(ev)

    def _joint_allows(self, ev: int) -> bool:
        got = self._joint_ok.get(ev)
        if got is None:
            got = self._joint_ok[ev] = self._conj.event_ok(self._index.touch[ev], self._ignored())
        return got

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
        touch = self._index.touch[ev]
        blocking = self._killed_by(touch)
        blocking.extend((s, 0) for s in self._default_dead if s not in touch)
        if blocking and self._self_implied:  # those its automaton alone does not see blocking
            named = {s for s, _ in blocking}
            after = self._conj.states_after(touch)
            blocking.extend(
                (s, touch[s])
                for s in self._self_implied
                if s in touch
                and s not in named
                and s not in self._dead
                and s not in self._excluded
                and not self._conj.subset_live([s], after)
            )
        if not blocking:
            if not (self._unsettled or self._needs[ev]):
                return Decision(self._index.events[ev], True)
            self._joint_decided.add(ev)
            if self._joint_allows(ev):
                return Decision(self._index.events[ev], True)
            return self._decide_jointly(ev)
        blocking.sort()
        permanent = False
        wake: set[Atom] = set()
        wake_any = False
        for slot, letter in blocking:
            mon = self._monitors[slot]
            assert mon is not None
            if slot in self._self_implied:  # its automaton alone over-counts its letters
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
        slots = conj.blocking_set(touch, self._ignored())
        permanent, wake, wake_any = conj.explain(slots, touch)
        return Decision(
            event=self._index.events[ev],
            allowed=False,
            blocked_by=tuple(self._monitors[s].cid for s in slots),  # type: ignore[union-attr]
            permanent=permanent,
            wake_on=frozenset(wake),
            wake_on_any=wake_any,
        )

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
            ids = np.asarray([self._intern(e) for e in events], dtype=np.intp)
        out: np.ndarray = self._counts[ids] == 0
        if self._default_dead:
            touches = self._index.touch
            for k, ev in enumerate(ids.tolist()):
                if out[k]:
                    touch = touches[ev]
                    out[k] = all(s in touch for s in self._default_dead)
        if self._unsettled or self._self_implied or self._joint:
            ask = out if self._unsettled else out & (self._needs[ids] > 0)
            if ask.any():
                batch = events if isinstance(events, EventBatch) else None
                known = self._batch_masks.get(batch) if batch is not None else None
                if known is not None:
                    return known.copy()
                for k in np.flatnonzero(ask).tolist():
                    out[k] = self._joint_allows(int(ids[k]))
                if batch is not None:
                    if len(self._batch_masks) > 256:
                        self._batch_masks.clear()
                    self._batch_masks[batch] = out.copy()
        return out

    # -- recording --------------------------------------------------------------------------

    def step(self, event: EventLike) -> StepResult:
        """Record an event: every monitor advances. A violation is recorded and reported."""
        ev = self._intern(event)
        touch = self._index.touch[ev]
        if not touch and not self._unstable and not self._excluded:
            # no monitor moves: the common case in a simulator
            self._steps += 1
            return StepResult(self._index.events[ev])
        slots = set(touch) | self._unstable | self._excluded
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
        ignored = self._ignored()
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
                got = self._group_ids[key] = self._ids_of(struct.comps[ci][0])
            return got
        for ci in groups:
            out.update(struct.comps[ci][0])
        return self._ids_of(sorted(out))

    def _ids_of(self, slots: Iterable[int]) -> tuple[ClauseId, ...]:
        return tuple(self._monitors[s].cid for s in slots)  # type: ignore[union-attr]

    def _resolve(self) -> tuple[ClauseId, ...]:
        """After a step: if the enforced clauses cannot all be met, set aside the fewest, latest
        added, that restore it (jointly violated); readmit those that can be met again."""
        conj = self._conj
        if not self._excluded and (not self._unsettled or conj.live(self._states, self._ignored())):
            return ()
        order = [s for s, m in enumerate(self._monitors) if m is not None and s not in self._dead]
        _, dropped = conj.keepable(order)
        newly = [s for s in dropped if s not in self._excluded]
        back = [s for s in self._excluded if s not in dropped]
        for slot in newly:
            mon = self._monitors[slot]
            assert mon is not None
            self._set_contribution(slot, mon, self._states[slot], add=False)
            self._excluded.add(slot)
            self._default_dead.discard(slot)
            self._unstable.discard(slot)
            self._unsettled.discard(slot)
            self._violations.append((self._steps, mon.cid))
        for slot in back:
            self._excluded.discard(slot)
            self._refresh_slot(slot, None)
        if newly or back:
            self._states_changed()
        return tuple(self._monitors[s].cid for s in newly)  # type: ignore[union-attr]

    def verdicts(self) -> dict[ClauseId, Verdict]:
        """The verdict of every clause on the events recorded so far.

        Before the first event each clause is in its automaton's initial state, which never
        accepts (the empty trace is not a trace), so even ``G !a`` reads *currently violated*
        until one event is recorded; ask :meth:`allows` or :meth:`check` what may happen next.
        A jointly violated clause that the trace does not satisfy now reads
        :attr:`~ltlshield.automaton.Verdict.JOINTLY_VIOLATED`.
        """
        out = {}
        for slot, m in enumerate(self._monitors):
            if m is None:
                continue
            verdict = m.template.dfa.verdict(self._states[slot])
            if slot in self._excluded and not verdict.satisfied:
                verdict = Verdict.JOINTLY_VIOLATED
            out[m.cid] = verdict
        return out

    @property
    def violations(self) -> tuple[tuple[int, ClauseId], ...]:
        """``(step index, clause id)`` of every violation recorded, alone or joint, in order."""
        return tuple(self._violations)

    @property
    def steps(self) -> int:
        """Number of events recorded."""
        return self._steps

    def reset(self) -> None:
        """Put every monitor back to its initial state and forget recorded events."""
        excluded, self._excluded = self._excluded, set()
        for slot, mon in enumerate(self._monitors):
            if mon is None:
                continue
            if slot in excluded:  # its counts were taken out when it was set aside
                self._states[slot] = mon.template.dfa.initial
                self._refresh_slot(slot, None)
            else:
                self._refresh_slot(slot, self._states[slot], mon.template.dfa.initial)
        self._states_changed()
        self._violations.clear()
        self._steps = 0

    # -- search support ---------------------------------------------------------------------

    @property
    def state(self) -> ShieldState:
        """The monitors' states now, as an immutable, hashable value (see :meth:`successor`)."""
        return ShieldState(self._token, self._version, tuple(self._states), self._ignored())

    def successor(self, state: ShieldState, event: EventLike) -> ShieldState:
        """The state after ``event`` from ``state``; pure: the shield itself does not move."""
        self._own(state)
        touch = self._index.touch[self._intern(event)]
        states = list(state.states)
        for slot, mon in enumerate(self._monitors):
            if mon is None:
                continue
            q = states[slot]
            letter = touch.get(slot, 0)
            if letter or not mon.template.stable[q]:
                states[slot] = mon.template.dfa.step_letter(q, letter)
        return ShieldState(self._token, self._version, tuple(states), state.ignored)

    def dead(self, state: ShieldState) -> bool:
        """No finite continuation from ``state`` satisfies every clause it enforces (together;
        alone with ``joint=False``). An event is allowed iff its successor is not dead."""
        return self.distance(state) is None

    def satisfied(self, state: ShieldState) -> bool:
        """The trace that led to ``state`` satisfies every clause it enforces: a goal."""
        self._own(state)
        return all(
            m.template.dfa.accepting[state.states[s]]
            for s, m in enumerate(self._monitors)
            if m is not None and s not in state.ignored
        )

    def distance(self, state: ShieldState) -> int | None:
        """The fewest further events after which every enforced clause accepts: 0 iff
        :meth:`satisfied`, ``None`` iff :meth:`dead`. Events are any sets of atoms, so for a
        planner whose world allows fewer, this is a lower bound: an admissible heuristic."""
        self._own(state)
        states = state.states
        live = [
            (s, m) for s, m in enumerate(self._monitors) if m is not None and s not in state.ignored
        ]
        if any(m.template.dfa.is_dead(states[s]) for s, m in live):
            return None
        if not self._joint:  # each clause alone: the farthest one
            far = 0
            for s, m in live:
                far = max(far, m.template.accept_distance[states[s]])
            return far
        got = self._conj.first(states, state.ignored)
        return None if got >= FAR else got

    def _own(self, state: ShieldState) -> None:
        if not isinstance(state, ShieldState) or state.shield_token is not self._token:
            raise ShieldError("this state was made by another shield; use its state property")
        if state.version != self._version:
            raise ShieldError(
                "this state was taken before clauses were added or removed; take shield.state again"
            )

    def snapshot(self) -> Snapshot:
        """The monitor states (cheap: a tuple and an array copy)."""
        n = len(self._index.events)
        return Snapshot(
            version=self._version,
            states=self._states.copy(),
            counts=self._counts[:n].copy(),
            needs=self._needs[:n].copy(),
            dead=frozenset(self._dead),
            excluded=frozenset(self._excluded),
            default_dead=frozenset(self._default_dead),
            unstable=frozenset(self._unstable),
            unsettled=frozenset(self._unsettled),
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
        self._excluded = set(snap.excluded)
        n = len(snap.counts)
        self._counts[:n] = snap.counts
        self._needs[:n] = snap.needs
        for ev in range(n, len(self._index.events)):  # events interned after the snapshot
            self._count(ev)
        self._default_dead = set(snap.default_dead)
        self._states_changed()
        self._unstable = set(snap.unstable)
        self._unsettled = set(snap.unsettled)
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

    def _ignored(self) -> frozenset[int]:
        if not self._dead and not self._excluded:
            return frozenset()
        return frozenset(self._dead | self._excluded)

    def _enforced_slots(self) -> list[int]:
        return [
            s
            for s, m in enumerate(self._monitors)
            if m is not None and s not in self._dead and s not in self._excluded
        ]

    def _clauses_changed(self) -> None:
        self._version += 1
        self._group_ids.clear()
        self._decisions.clear()
        self._forget_joint()
        self._conj.clauses_changed()

    def _forget_joint(self) -> None:
        self._joint_ok.clear()
        self._batch_masks.clear()

    def _states_changed(self) -> None:
        """Drop every cached answer (a clause left or rejoined the conjunction)."""
        self._decisions.clear()
        self._forget_joint()
        self._joint_decided.clear()
        self._conj.states_changed()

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
            if got >= len(self._counts):
                grow = np.zeros_like(self._counts)
                self._counts = np.concatenate([self._counts, grow])
                self._needs = np.concatenate([self._needs, grow])
            self._count(got)
        return got

    def _killed_by(self, touch: dict[int, int]) -> list[tuple[int, int]]:
        """The (slot, letter) pairs of touched, enforced clauses that the event would kill now."""
        states, dead, excluded, monitors = self._states, self._dead, self._excluded, self._monitors
        return [
            (slot, letter)
            for slot, letter in touch.items()
            if (mon := monitors[slot]) is not None
            and slot not in dead
            and slot not in excluded
            and mon.template.dead_after(states[slot], letter)
        ]

    def _count(self, ev: int) -> None:
        """Fill an event's counts from scratch."""
        kills = owes = 0
        states, monitors = self._states, self._monitors
        for slot, letter in self._index.touch[ev].items():
            mon = monitors[slot]
            if mon is None or slot in self._dead or slot in self._excluded:
                continue
            after = mon.template.after(states[slot], letter)
            kills += after == Template.DEAD
            owes += self._owes(slot, after)
        self._counts[ev] = kills
        self._needs[ev] = owes

    def _set_contribution(self, slot: int, mon: Monitor, state: int, *, add: bool) -> None:
        if slot in self._dead or slot in self._excluded:
            return
        after = mon.template.after
        delta = 1 if add else -1
        counts, needs = self._counts, self._needs
        reasoned = self._joint
        if slot in self._self_implied:  # every event it reads is decided on its product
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
        if slot in self._self_implied:
            return True
        return self._joint and after == Template.OWES

    def _refresh_slot(self, slot: int, old: int | None, new: int | None = None) -> None:
        """Move a monitor to ``new`` (or register it, when ``old`` is None) and update counts."""
        mon = self._monitors[slot]
        assert mon is not None
        # answers about the events this clause reads are stale; if it is or was killed by the
        # empty letter, every answer is (check() consults such clauses for all events)
        was_default_dead = slot in self._default_dead
        was_settled = not self._unsettled
        decisions = self._decisions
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
            self._dead.add(slot)
        else:
            self._dead.discard(slot)
        if slot in self._excluded:
            return
        self._set_contribution(slot, mon, state, add=True)
        if not violated and tpl.dead_after(state, 0):
            self._default_dead.add(slot)
        else:
            self._default_dead.discard(slot)
        if not violated and not tpl.stable[state]:
            self._unstable.add(slot)
        else:
            self._unstable.discard(slot)
        if not violated and (
            slot in self._self_implied or (self._joint and not tpl.settled[state])
        ):
            self._unsettled.add(slot)
        else:
            self._unsettled.discard(slot)
        if was_default_dead or slot in self._default_dead:
            decisions.clear()
        if self._joint or self._self_implied:
            # joint answers read the clause's group; answers taken while nothing was owed
            # (per clause) are stale once something is
            self._forget_joint()
            self._conj.states_changed()
            for ev in self._joint_decided:
                decisions.pop(ev, None)
            self._joint_decided.clear()
            if was_settled and self._unsettled:
                decisions.clear()
