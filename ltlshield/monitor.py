"""The per-clause machinery of a shield: an automaton shared by every clause of one shape, with
its per-state caches (is a letter fatal, how far is it from being allowed, which atoms bring it
closer), a clause's immutable parts, and the templates of a shield, one per shape.

Clauses that differ only in their atoms (``G !visit(r3, n12)`` and ``G !visit(r1, n2)``) have one
shape (``G !_0``): :func:`shape` renames the atoms, and the shield compiles each shape once.
"""

from __future__ import annotations

from collections.abc import Mapping

from ltlshield.automaton import Automaton, Cube, compile
from ltlshield.errors import ShieldError
from ltlshield.events import Event
from ltlshield.results import ClauseId
from ltlshield.syntax import Atom, Formula

__all__ = ["Monitor", "Template", "Templates", "pattern_key", "shape"]

#: Clauses with at most this many atoms get exact wake-up sets (all letters are enumerated).
_EXACT_WAKE_ATOMS = 12

_FAR = 1 << 30  # distance of an event that can never be unblocked


class Template:
    """A compiled automaton shared by all clauses of the same shape, with per-state caches."""

    #: codes of :meth:`after`
    OK, DEAD, OWES = 0, 1, 2

    __slots__ = (
        "_after",
        "_dead_after",
        "_dist",
        "_edges",
        "_wake",
        "accept_distance",
        "dfa",
        "idle_closed",
        "settled",
        "stable",
    )

    def __init__(self, dfa: Automaton) -> None:
        self.dfa = dfa
        self._dist: dict[int, list[int]] = {}
        self._wake: dict[tuple[int, int], tuple[int, bool]] = {}
        # states whose successor on the empty letter is themselves
        self.stable = tuple(dfa.step_letter(q, 0) == q for q in range(dfa.num_states))
        self._dead_after: list[dict[int, bool]] = [{} for _ in range(dfa.num_states)]
        self._edges: dict[int, tuple[tuple[int, tuple[Cube, ...]], ...]] = {}
        n = dfa.num_states
        idle_ok = [not dfa.accepting[q] or dfa.accepting[dfa.step_letter(q, 0)] for q in range(n)]
        #: every accepting state stays accepting on the empty letter
        self.idle_closed = all(idle_ok)
        # settled: accepting, and every accepting state reachable from here stays accepting on
        # the empty letter, so the clause is met now and after any number of empty events
        bad = [not ok for ok in idle_ok]  # reaches an accepting state the empty letter leaves
        changed = True
        while changed:
            changed = False
            for q in range(n):
                if not bad[q] and any(bad[t] for t in dfa.successors(q)):
                    bad[q] = changed = True
        self.settled = tuple(dfa.accepting[q] and not bad[q] for q in range(n))
        self._after: list[dict[int, int]] = [{} for _ in range(n)]
        #: per state, the fewest events to an accepting state (``_FAR``: none)
        self.accept_distance = _accept_distance(dfa)

    def dead_after(self, state: int, letter: int) -> bool:
        known = self._dead_after[state]
        got = known.get(letter)
        if got is None:
            got = known[letter] = self.dfa.is_dead(self.dfa.step_letter(state, letter))
        return got

    def after(self, state: int, letter: int) -> int:
        """What ``letter`` leaves the clause: :attr:`DEAD`, :attr:`OWES` (live, not settled) or
        :attr:`OK` (settled: met now and after any number of empty events)."""
        known = self._after[state]
        got = known.get(letter)
        if got is None:
            t = self.dfa.step_letter(state, letter)
            if self.dfa.is_dead(t):
                got = self.DEAD
            elif self.settled[t]:
                got = self.OK
            else:
                got = self.OWES
            known[letter] = got
        return got

    def live_edges(self, state: int) -> tuple[tuple[int, tuple[Cube, ...]], ...]:
        """The edges out of ``state`` to states that are not dead: (target, cubes)."""
        got = self._edges.get(state)
        if got is None:
            dfa = self.dfa
            got = tuple((e.target, e.cubes) for e in dfa.edges(state) if not dfa.is_dead(e.target))
            self._edges[state] = got
        return got

    def distance(self, letter: int) -> list[int]:
        """For each state, the fewest events after which ``letter`` is allowed (``_FAR``: never)."""
        got = self._dist.get(letter)
        if got is None:
            dfa = self.dfa
            n = dfa.num_states
            got = [_FAR] * n
            for q in range(n):
                if not dfa.is_dead(q) and not self.dead_after(q, letter):
                    got[q] = 0
            succ = [dfa.successors(q) for q in range(n)]
            changed = True
            while changed:  # Bellman-Ford on a small graph
                changed = False
                for q in range(n):
                    if got[q] and not dfa.is_dead(q):
                        best = min((got[t] for t in succ[q]), default=_FAR) + 1
                        if best < got[q]:
                            got[q] = best
                            changed = True
            self._dist[letter] = got
        return got

    def permanent(self, state: int, letter: int) -> bool:
        """``letter`` is blocked in every state reachable from ``state``."""
        return self.distance(letter)[state] >= _FAR

    def wake(self, state: int, letter: int) -> tuple[int, bool]:
        """Which atoms' occurrence brings ``letter`` closer to being allowed.

        Returns (bitmask of the atoms some such event needs, whether an event mentioning none of
        the clause's atoms does). "Closer" means fewer events to go (see :meth:`distance`).
        """
        key = (state, letter)
        got = self._wake.get(key)
        if got is not None:
            return got
        dist = self.distance(letter)
        here = dist[state]

        def progresses(lt: int) -> bool:
            return dist[self.dfa.step_letter(state, lt)] < here

        n = len(self.dfa.atoms)
        needed = 0
        if n <= _EXACT_WAKE_ATOMS:
            for lt in range(1, 1 << n):
                if progresses(lt):
                    for i in range(n):
                        bit = 1 << i
                        if lt & bit and not progresses(lt & ~bit):
                            needed |= bit
        else:  # large clause: the positive literals of the progressing cubes
            for edge in self.dfa.edges(state):
                for cube in edge.cubes:
                    lt = sum(1 << v for v, val in cube if val)
                    if progresses(lt):
                        for v, val in cube:
                            if val and not progresses(lt & ~(1 << v)):
                                needed |= 1 << v
        got = (needed, progresses(0))
        self._wake[key] = got
        return got


def _accept_distance(dfa: Automaton) -> tuple[int, ...]:
    n = dfa.num_states
    got = [0 if dfa.accepting[q] else _FAR for q in range(n)]
    succ = [dfa.successors(q) for q in range(n)]
    changed = True
    while changed:
        changed = False
        for q in range(n):
            if got[q]:
                best = min((got[t] for t in succ[q]), default=_FAR) + 1
                if best < got[q]:
                    got[q] = best
                    changed = True
    return tuple(got)


class Monitor:
    """A clause's immutable parts; its state lives in ``ClauseSet.states`` (cheap snapshots)."""

    __slots__ = ("atoms", "cid", "formula", "template")

    def __init__(self, cid: ClauseId, formula: Formula, template: Template, atoms: tuple) -> None:
        self.cid = cid
        self.formula = formula
        self.template = template
        self.atoms: tuple[Atom, ...] = atoms  # real atom of each template variable

    def letter(self, event: Event) -> int:
        """The template's letter for ``event``: bit ``i`` set when the event has atom ``i``."""
        letter = 0
        for i, a in enumerate(self.atoms):
            if (a.is_pattern and any(a.matches(e) for e in event)) or a in event:
                letter |= 1 << i
        return letter


class Templates:
    """The template of every clause shape a shield has seen, each compiled once."""

    def __init__(self) -> None:
        self._by_shape: dict[Formula, Template] = {}

    def monitor(self, cid: ClauseId, formula: Formula) -> Monitor:
        """A monitor for a clause, its shape compiled on first sight.

        Raises:
            ShieldError: the clause is unsatisfiable.
        """
        shaped, atoms = shape(formula)
        template = self._by_shape.get(shaped)
        if template is None:
            template = Template(compile(shaped))
            self._by_shape[shaped] = template
        if template.dfa.is_dead(template.dfa.initial):
            raise ShieldError(
                f"clause {cid!r} ({formula}) is unsatisfiable: no trace satisfies it, so the "
                "shield could never allow anything; fix or drop it (ltlshield check tells why)"
            )
        # template variables are sorted by name; map each back to the real atom
        real = tuple(atoms[int(a.name[1:])] for a in template.dfa.atoms)
        return Monitor(cid, formula, template, real)


def pattern_key(atom: Atom) -> tuple[str, int, int, str]:
    for i, arg in enumerate(atom.args):
        if arg != "*":
            return (atom.name, len(atom.args), i, arg)
    return (atom.name, len(atom.args), -1, "")


def shape(formula: Formula) -> tuple[Formula, tuple[Atom, ...]]:
    """The formula with its atoms renamed ``_0, _1, ...`` by first occurrence, and the atoms.

    >>> from ltlshield.parse import parse
    >>> shaped, atoms = shape(parse("G !visit(r3, n12) | F done(t1)"))
    >>> str(shaped), [str(a) for a in atoms]
    ('G !_0 | F _1', ['visit(r3,n12)', 'done(t1)'])
    """
    order: dict[Atom, Atom] = {}
    for node in formula.walk():
        if isinstance(node, Atom) and node not in order:
            order[node] = Atom(f"_{len(order)}")
    return _rename(formula, order), tuple(order)


def _rename(f: Formula, mapping: Mapping[Atom, Atom]) -> Formula:
    if isinstance(f, Atom):
        return mapping[f]
    return f.with_children(tuple(_rename(c, mapping) for c in f.children()))
