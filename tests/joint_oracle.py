"""A brute-force oracle for the joint shield: the product of the clauses' automata, explored
letter by letter over every event the clauses can tell apart, and a model of what recording an
event does (violations, clauses set aside as jointly violated, their readmission).

It shares nothing with the shield's joint machinery (:mod:`ltlshield.joint`,
:mod:`ltlshield.conjunction`): each clause is compiled alone with
:func:`~ltlshield.automaton.compile` and run on explicit events. Witness continuations are
re-judged by the textbook evaluator of :mod:`tests.reference`, and :func:`no_short_witness`
re-checks a refusal there, so the automata are not the only judge.
"""

from __future__ import annotations

import itertools
from collections import deque
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

from ltlshield import Atom, Verdict, compile
from ltlshield.syntax import WILDCARD, Formula
from tests.reference import holds

Event = frozenset[Atom]
States = tuple[int, ...]

#: product states one question may explore before the oracle gives up on a clause set
LIMIT = 4000


class TooLarge(Exception):
    """The product of some clauses passed :data:`LIMIT` states (the caller skips the example)."""


def universe(formulas: Iterable[Formula]) -> tuple[Atom, ...]:
    """Event atoms enough to realise every truth assignment of the formulas' atoms that some
    event realises: each concrete atom, and for each pattern a fresh instance of it (matching
    that pattern and the patterns more general than it, nothing else)."""
    found = sorted({a for f in formulas for a in f.atoms()}, key=str)
    out = [a for a in found if not a.is_pattern]
    for p in found:
        if p.is_pattern:
            fresh = Atom(p.name, tuple("zz9" if x == WILDCARD else x for x in p.args))
            if fresh not in out:
                out.append(fresh)
    return tuple(out)


def all_events(atoms: Sequence[Atom]) -> list[Event]:
    return [frozenset(a for i, a in enumerate(atoms) if m >> i & 1) for m in range(1 << len(atoms))]


def expand(event: Event, patterns: Iterable[Atom]) -> Event:
    """The event with every pattern that some atom of it matches: what the evaluator reads."""
    return event | {p for p in patterns if any(p.matches(a) for a in event)}


@dataclass
class Oracle:
    """Joint answers for ``formulas`` over events made of ``atoms`` (see the module docstring)."""

    formulas: tuple[Formula, ...]
    atoms: tuple[Atom, ...]
    dfas: list = field(init=False)
    events: list[Event] = field(init=False)
    _table: list[list[int]] = field(init=False)
    _memo: dict = field(init=False, default_factory=dict)

    def __post_init__(self) -> None:
        self.dfas = [compile(f) for f in self.formulas]
        self.events = all_events(self.atoms)
        self._table = [[d.letter(e) for e in self.events] for d in self.dfas]

    @property
    def initial(self) -> States:
        return tuple(d.initial for d in self.dfas)

    def step(self, states: States, event: Event) -> States:
        return tuple(d.step(q, event) for d, q in zip(self.dfas, states, strict=True))

    def dead(self, i: int, q: int) -> bool:
        return self.dfas[i].is_dead(q)

    def _successors(self, members: tuple[int, ...], u: States) -> list[States]:
        out = set()
        for k in range(len(self.events)):
            v = tuple(
                self.dfas[i].step_letter(q, self._table[i][k])
                for i, q in zip(members, u, strict=True)
            )
            if not any(self.dfas[i].is_dead(q) for i, q in zip(members, v, strict=True)):
                out.add(v)
        return sorted(out)

    def distance(self, members: Iterable[int], states: States) -> int | None:
        """Fewest further events after which every clause in ``members`` accepts (None: no
        continuation does), by breadth-first search of their product."""
        members = tuple(sorted(members))
        start = tuple(states[i] for i in members)
        key = (members, start)
        if key in self._memo:
            return self._memo[key]
        got = self._bfs(members, start)
        self._memo[key] = got
        return got

    def _accepting(self, members: tuple[int, ...], u: States) -> bool:
        return all(self.dfas[i].accepting[q] for i, q in zip(members, u, strict=True))

    def _bfs(self, members: tuple[int, ...], start: States) -> int | None:
        if any(self.dfas[i].is_dead(q) for i, q in zip(members, start, strict=True)):
            return None
        dist = {start: 0}
        queue = deque([start])
        while queue:
            u = queue.popleft()
            if self._accepting(members, u):
                return dist[u]
            for v in self._successors(members, u):
                if v not in dist:
                    dist[v] = dist[u] + 1
                    if len(dist) > LIMIT:
                        raise TooLarge
                    queue.append(v)
        return None

    def witness(self, members: Iterable[int], states: States) -> list[Event] | None:
        """A shortest continuation after which every clause in ``members`` accepts."""
        members = tuple(sorted(members))
        start = tuple(states[i] for i in members)
        if any(self.dfas[i].is_dead(q) for i, q in zip(members, start, strict=True)):
            return None
        parent: dict[States, tuple[States, int] | None] = {start: None}
        queue = deque([start])
        while queue:
            u = queue.popleft()
            if self._accepting(members, u):
                out = []
                while parent[u] is not None:
                    u, k = parent[u]  # type: ignore[misc]
                    out.append(self.events[k])
                return out[::-1]
            for k in range(len(self.events)):
                v = tuple(
                    self.dfas[i].step_letter(q, self._table[i][k])
                    for i, q in zip(members, u, strict=True)
                )
                if v not in parent and not any(
                    self.dfas[i].is_dead(q) for i, q in zip(members, v, strict=True)
                ):
                    parent[v] = (u, k)
                    queue.append(v)
        return None

    def allows(self, members: Iterable[int], states: States, event: Event) -> bool:
        """After ``event``, some continuation satisfies every clause in ``members``."""
        return self.distance(members, self.step(states, event)) is not None

    def reachable(self, members: Iterable[int], states: States) -> list[States]:
        """Every state of the clauses ``members`` reachable from ``states`` together (no clause
        dead on the way), as full state tuples (the other clauses keep their states)."""
        members = tuple(sorted(members))
        start = tuple(states[i] for i in members)
        seen = {start}
        queue = deque([start])
        while queue:
            for v in self._successors(members, queue.popleft()):
                if v not in seen:
                    seen.add(v)
                    if len(seen) > LIMIT:
                        raise TooLarge
                    queue.append(v)
        out = []
        for u in seen:
            full = list(states)
            for i, q in zip(members, u, strict=True):
                full[i] = q
            out.append(tuple(full))
        return out

    def permanent(self, members: Iterable[int], states: States, event: Event) -> bool:
        """``event`` is blocked by ``members`` in every state they can reach together."""
        members = tuple(members)
        return not any(self.allows(members, u, event) for u in self.reachable(members, states))

    def wake(self, members: Iterable[int], states: States, event: Event) -> tuple[set[Atom], bool]:
        """For ``event`` blocked (not for good) by ``members``: the atoms some event needs to
        bring it closer to being allowed by them (fewer events to a state that allows it), and
        whether an event making none of their atoms true does. Events are compared by the truth
        values they give the clauses' atoms; dropping an atom an event needs (or one another
        of its atoms implies) leaves it no closer."""
        members = tuple(sorted(members))
        reach = self.reachable(members, states)
        key = {u: tuple(u[i] for i in members) for u in reach}
        succ = {key[u]: {key_of(self.step(u, e), members) for e in self.events} for u in reach}
        dist = {key[u]: 0 for u in reach if self.allows(members, u, event)}
        queue = deque(dist)
        pred: dict[States, list[States]] = {k: [] for k in succ}
        for k, vs in succ.items():
            for v in vs:
                pred.setdefault(v, []).append(k)
        while queue:
            v = queue.popleft()
            for k in pred.get(v, ()):
                if k not in dist:
                    dist[k] = dist[v] + 1
                    queue.append(k)
        far = 1 << 30
        here = dist.get(key_of(states, members), far)
        atoms = {a for i in members for a in self.formulas[i].atoms()}
        patterns = [a for a in atoms if a.is_pattern]
        closer: dict[frozenset[Atom], bool] = {}
        for e in self.events:
            truth = frozenset(a for a in expand(e, patterns) if a in atoms)
            closer[truth] = dist.get(key_of(self.step(states, e), members), far) < here
        wake = {
            a
            for truth, ok in closer.items()
            if ok
            for a in truth
            if not closer.get(truth - {a}, False)
        }
        return wake, closer.get(frozenset(), False)

    def satisfies(
        self, members: Iterable[int], trace: Sequence[Event], starts: Sequence[int] = ()
    ) -> bool:
        """The reference evaluator's verdict: the trace satisfies every clause in ``members``
        (clause ``i`` reads it from step ``starts[i]`` on, 0 when ``starts`` is shorter)."""
        patterns = {a for f in self.formulas for a in f.atoms() if a.is_pattern}
        seen = [expand(e, patterns) for e in trace]
        return all(
            holds(self.formulas[i], seen[starts[i] if i < len(starts) else 0 :]) for i in members
        )


def key_of(states: States, members: Sequence[int]) -> States:
    return tuple(states[i] for i in members)


def no_short_witness(
    oracle: Oracle,
    members: Sequence[int],
    trace: Sequence[Event],
    upto: int,
    starts: Sequence[int] = (),
) -> bool:
    """The reference evaluator finds no continuation of at most ``upto`` events after which
    ``trace`` satisfies every clause in ``members`` (read from ``starts`` as in
    :meth:`Oracle.satisfies`)."""
    for n in range(upto + 1):
        for w in itertools.product(oracle.events, repeat=n):
            if oracle.satisfies(members, [*trace, *w], starts):
                return False
    return True


@dataclass
class Model:
    """What a joint shield over ``oracle``'s clauses should know after each recorded event."""

    oracle: Oracle
    states: States = ()
    dead: set[int] = field(default_factory=set)
    excluded: set[int] = field(default_factory=set)
    trace: list[Event] = field(default_factory=list)
    #: the step from which each clause reads the trace (clauses added later start later)
    starts: list[int] = field(default_factory=list)
    violations: list[tuple[int, int]] = field(default_factory=list)
    #: clauses taken out of the shield (their ids are kept by the others)
    removed: set[int] = field(default_factory=set)

    def __post_init__(self) -> None:
        if not self.states:
            self.states = self.oracle.initial

    @property
    def present(self) -> list[int]:
        return [i for i in range(len(self.oracle.formulas)) if i not in self.removed]

    @property
    def enforced(self) -> list[int]:
        return [i for i in self.present if i not in self.dead and i not in self.excluded]

    def copy(self) -> Model:
        return Model(
            oracle=self.oracle,
            states=self.states,
            dead=set(self.dead),
            excluded=set(self.excluded),
            trace=list(self.trace),
            starts=list(self.starts),
            violations=list(self.violations),
            removed=set(self.removed),
        )

    def allows(self, event: Event) -> bool:
        return self.oracle.allows(self.enforced, self.states, event)

    def distance(self) -> int | None:
        return self.oracle.distance(self.enforced, self.states)

    def alone(self, event: Event) -> list[int]:
        """The enforced clauses that, after ``event``, no continuation satisfies (each alone;
        over events, so an atom implies the patterns that match it)."""
        after = self.oracle.step(self.states, event)
        return [i for i in self.enforced if self.oracle.distance([i], after) is None]

    def record(self, event: Event) -> tuple[list[int], list[int]]:
        """Record ``event``: (clauses it violated, clauses newly set aside as jointly violated).

        A clause is set aside iff it cannot be met together with the clauses before it that are
        kept (greedy in the order the clauses were added); one that can be met again rejoins."""
        o = self.oracle
        step = len(self.trace)
        self.states = o.step(self.states, event)
        self.trace.append(event)
        violated = [i for i in self.present if i not in self.dead and o.dead(i, self.states[i])]
        self.dead.update(violated)
        self.violations.extend((step, i) for i in violated)
        newly = self._resolve()
        self.violations.extend((step, i) for i in newly)
        return violated, newly

    def remove(self, i: int) -> list[int]:
        """Take clause ``i`` out; returns the clauses newly set aside (the kept ones are decided
        again, so a clause set aside only because of ``i`` rejoins)."""
        self.removed.add(i)
        self.dead.discard(i)
        self.excluded.discard(i)
        newly = self._resolve()
        self.violations.extend((len(self.trace), j) for j in newly)  # before the next event
        return newly

    def _resolve(self) -> list[int]:
        """Greedy in the order the clauses were added: keep each live clause that can be met
        with those kept before it; the rest are set aside. Returns those newly set aside."""
        o = self.oracle
        if not self.excluded and o.distance(self.enforced, self.states) is not None:
            return []
        kept: list[int] = []
        dropped: list[int] = []
        for i in self.present:
            if i in self.dead:
                continue
            if o.distance([*kept, i], self.states) is not None:
                kept.append(i)
            else:
                dropped.append(i)
        newly = [i for i in dropped if i not in self.excluded]
        self.excluded = set(dropped)
        return newly

    def verdicts(self) -> dict[int, Verdict]:
        out = {}
        for i in self.present:
            v = self.oracle.dfas[i].verdict(self.states[i])
            if i in self.excluded and not v.satisfied:
                v = Verdict.JOINTLY_VIOLATED
            out[i] = v
        return out
