"""The compiled automaton: a deterministic, complete, minimal DFA with symbolic edge labels.

>>> from ltlshield import compile
>>> dfa = compile("!done(t2) U done(t1)")
>>> dfa.num_states
3
>>> dfa.accepts([set(), {"done(t1)"}, {"done(t2)"}])
True
>>> dfa.verdict(dfa.run([{"done(t2)"}])[-1]).name
'PERMANENTLY_VIOLATED'
"""

from __future__ import annotations

import enum
import json
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

from ltlshield.bdd import terminals
from ltlshield.compiler import build_minimal_dfa
from ltlshield.dfa import RawDFA
from ltlshield.errors import TraceError
from ltlshield.events import EventLike, as_event
from ltlshield.parse import as_formula
from ltlshield.printer import to_string
from ltlshield.syntax import Atom, Formula

__all__ = ["Automaton", "Edge", "Verdict", "compile"]

Cube = tuple[tuple[int, bool], ...]


class Verdict(enum.Enum):
    """What a monitor state says about the trace so far and its possible continuations."""

    PERMANENTLY_SATISFIED = "permanently satisfied"
    PERMANENTLY_VIOLATED = "permanently violated"
    CURRENTLY_SATISFIED = "currently satisfied"
    CURRENTLY_VIOLATED = "currently violated"
    #: a shield's verdict only: the trace does not satisfy the clause, and no continuation
    #: satisfies it together with the clauses added before it (while those are enforced)
    JOINTLY_VIOLATED = "jointly violated"

    @property
    def final(self) -> bool:
        """True when no continuation can change the verdict."""
        return self in (Verdict.PERMANENTLY_SATISFIED, Verdict.PERMANENTLY_VIOLATED)

    @property
    def satisfied(self) -> bool:
        """True when the trace so far is accepted."""
        return self in (Verdict.PERMANENTLY_SATISFIED, Verdict.CURRENTLY_SATISFIED)


@dataclass(frozen=True, slots=True)
class Edge:
    """All letters leading from one state to ``target``: a disjunction of ``cubes``.

    A cube is a tuple of ``(atom index, value)`` pairs; atoms it does not list are free.
    """

    target: int
    cubes: tuple[Cube, ...]


@dataclass(frozen=True, slots=True, eq=False)
class Automaton:
    """A minimal complete DFA over the atoms of one formula, for finite non-empty traces.

    States are ``0 .. num_states-1``; the initial state never accepts (a trace has at least one
    step). Build one with :func:`compile`.
    """

    formula: Formula
    atoms: tuple[Atom, ...]
    initial: int
    accepting: tuple[bool, ...]
    _var: tuple[int, ...] = field(repr=False)
    _lo: tuple[int, ...] = field(repr=False)
    _hi: tuple[int, ...] = field(repr=False)
    _roots: tuple[int, ...] = field(repr=False)
    _succ: tuple[frozenset[int], ...] = field(repr=False)
    _verdicts: tuple[Verdict, ...] = field(repr=False)
    _bit_of: dict[Atom, int] = field(repr=False)
    _patterns: tuple[tuple[Atom, int], ...] = field(repr=False)

    @classmethod
    def _from_raw(cls, formula: Formula, raw: RawDFA) -> Automaton:
        succ = tuple(frozenset(terminals(raw.bdd, root)) for root in raw.roots)
        verdicts = _verdicts(raw.accepting, succ)
        bit_of = {a: 1 << i for i, a in enumerate(raw.atoms) if not a.is_pattern}
        patterns = tuple((a, 1 << i) for i, a in enumerate(raw.atoms) if a.is_pattern)
        return cls(
            formula=formula,
            atoms=raw.atoms,
            initial=raw.initial,
            accepting=tuple(raw.accepting),
            _var=tuple(raw.bdd.var),
            _lo=tuple(raw.bdd.lo),
            _hi=tuple(raw.bdd.hi),
            _roots=tuple(raw.roots),
            _succ=succ,
            _verdicts=verdicts,
            _bit_of=bit_of,
            _patterns=patterns,
        )

    # -- running ----------------------------------------------------------------------------

    @property
    def num_states(self) -> int:
        """Number of states (the minimal complete DFA: a rejecting sink is counted)."""
        return len(self._roots)

    def letter(self, event: EventLike) -> int:
        """The event as a bitmask over :attr:`atoms` (bit ``i`` is atom ``i``).

        A pattern atom such as ``visit(*, n5)`` holds when some atom of the event matches it.
        Atoms of the event the formula does not mention are ignored.
        """
        ev = as_event(event)
        bits = 0
        for a in ev:
            bits |= self._bit_of.get(a, 0)
        for pattern, bit in self._patterns:
            if any(pattern.matches(a) for a in ev):
                bits |= bit
        return bits

    def step_letter(self, state: int, letter: int) -> int:
        """The successor of ``state`` on a letter given as a bitmask (the fast path)."""
        r = self._roots[state]
        var, lo, hi = self._var, self._lo, self._hi
        while r >= 0:
            r = hi[r] if (letter >> var[r]) & 1 else lo[r]
        return ~r

    def step(self, state: int, event: EventLike) -> int:
        """The successor of ``state`` after ``event``."""
        if not 0 <= state < len(self._roots):
            raise TraceError(f"state {state} out of range 0..{len(self._roots) - 1}")
        return self.step_letter(state, self.letter(event))

    def run(self, trace: Iterable[EventLike]) -> list[int]:
        """The states after each event of ``trace`` (without the initial state)."""
        q = self.initial
        out = []
        for event in trace:
            q = self.step_letter(q, self.letter(event))
            out.append(q)
        return out

    def accepts(self, trace: Iterable[EventLike]) -> bool:
        """Whether the finite trace satisfies the formula.

        Raises:
            TraceError: the trace is empty (LTLf traces have at least one step).
        """
        states = self.run(trace)
        if not states:
            raise TraceError("a trace has at least one event; got an empty trace")
        return self.accepting[states[-1]]

    def verdict(self, state: int) -> Verdict:
        """The four-valued verdict of a state."""
        return self._verdicts[state]

    def is_dead(self, state: int) -> bool:
        """True when no continuation from ``state`` is accepted."""
        return self._verdicts[state] is Verdict.PERMANENTLY_VIOLATED

    def successors(self, state: int) -> frozenset[int]:
        """The states reachable from ``state`` in one step."""
        return self._succ[state]

    # -- symbolic edges ---------------------------------------------------------------------

    def edges(self, state: int) -> tuple[Edge, ...]:
        """The outgoing edges of ``state``, one per target, with the letters as cubes."""
        by_target: dict[int, list[Cube]] = {}
        stack: list[tuple[int, Cube]] = [(self._roots[state], ())]
        while stack:
            r, path = stack.pop()
            if r < 0:
                by_target.setdefault(~r, []).append(path)
                continue
            v = self._var[r]
            stack.append((self._hi[r], (*path, (v, True))))
            stack.append((self._lo[r], (*path, (v, False))))
        return tuple(Edge(t, tuple(_merge_cubes(cubes))) for t, cubes in sorted(by_target.items()))

    def label(self, cubes: Sequence[Cube]) -> str:
        """A formula text for a disjunction of cubes (``true`` for the empty cube)."""
        if any(not c for c in cubes):
            return "true"
        parts = []
        for cube in cubes:
            lits = [("" if val else "!") + str(self.atoms[v]) for v, val in cube]
            parts.append(" & ".join(lits))
        if len(parts) == 1:
            return parts[0]
        return " | ".join(f"({p})" if " & " in p else p for p in parts)

    # -- exports ----------------------------------------------------------------------------

    def to_dot(self) -> str:
        """Graphviz text: accepting states are double circles; the initial arrow starts at a dot."""
        title = to_string(self.formula).replace('"', '\\"')
        lines = [
            f'digraph "{title}" {{',
            "  rankdir=LR;",
            '  node [shape=circle, fontname="Helvetica"];',
            '  edge [fontname="Helvetica"];',
            '  init [shape=point, label=""];',
            f"  init -> {self.initial};",
        ]
        for q in range(self.num_states):
            shape = "doublecircle" if self.accepting[q] else "circle"
            tip = self._verdicts[q].value
            lines.append(f'  {q} [shape={shape}, tooltip="{tip}"];')
        for q in range(self.num_states):
            for e in self.edges(q):
                text = self.label(e.cubes).replace('"', '\\"')
                lines.append(f'  {q} -> {e.target} [label="{text}"];')
        lines.append("}")
        return "\n".join(lines) + "\n"

    def to_hoa(self) -> str:
        """HOA v1 text, read on finite words: a trace is accepted if it ends in a state of set 0."""
        aps = " ".join(json.dumps(str(a)) for a in self.atoms)
        name = json.dumps(to_string(self.formula))
        lines = [
            "HOA: v1",
            f"name: {name}",
            f"States: {self.num_states}",
            f"Start: {self.initial}",
            f"AP: {len(self.atoms)}{' ' + aps if aps else ''}",
            "acc-name: Buchi",
            "Acceptance: 1 Inf(0)",
            "properties: trans-labels explicit-labels state-acc deterministic complete",
            "/* finite words: a trace is accepted when it ends in a state of set 0 */",
            "--BODY--",
        ]
        for q in range(self.num_states):
            lines.append(f"State: {q}{' {0}' if self.accepting[q] else ''}")
            for e in self.edges(q):
                for cube in e.cubes:
                    lab = "&".join(("" if val else "!") + str(v) for v, val in cube) or "t"
                    lines.append(f"[{lab}] {e.target}")
        lines.append("--END--")
        return "\n".join(lines) + "\n"

    def to_dict(self) -> dict[str, Any]:
        """A JSON-ready description of the automaton."""
        states = []
        for q in range(self.num_states):
            states.append(
                {
                    "id": q,
                    "accepting": self.accepting[q],
                    "verdict": self._verdicts[q].value,
                    "edges": [
                        {
                            "to": e.target,
                            "label": self.label(e.cubes),
                            "cubes": [{str(self.atoms[v]): val for v, val in c} for c in e.cubes],
                        }
                        for e in self.edges(q)
                    ],
                }
            )
        return {
            "formula": to_string(self.formula),
            "atoms": [str(a) for a in self.atoms],
            "initial": self.initial,
            "num_states": self.num_states,
            "states": states,
        }

    def to_json(self, *, indent: int | None = 2) -> str:
        """:meth:`to_dict` as JSON text."""
        return json.dumps(self.to_dict(), indent=indent)

    def __repr__(self) -> str:
        return f"Automaton({to_string(self.formula)!r}, states={self.num_states})"


def _merge_cubes(cubes: list[Cube]) -> list[Cube]:
    """Merge cubes that differ only in one literal's polarity (shorter labels, same letters)."""
    current = {frozenset(c) for c in cubes}
    changed = True
    while changed:
        changed = False
        for c in sorted(current, key=len, reverse=True):
            for lit in c:
                twin = (c - {lit}) | {(lit[0], not lit[1])}
                if twin in current and twin != c:
                    current -= {c, twin}
                    current.add(c - {lit})
                    changed = True
                    break
            if changed:
                break
    return sorted((tuple(sorted(c)) for c in current), key=lambda c: (len(c), c))


def _verdicts(accepting: Sequence[bool], succ: Sequence[frozenset[int]]) -> tuple[Verdict, ...]:
    n = len(accepting)
    pred: list[list[int]] = [[] for _ in range(n)]
    for q, ts in enumerate(succ):
        for t in ts:
            pred[t].append(q)

    def backward(seeds: Iterable[int]) -> set[int]:
        seen = set(seeds)
        stack = list(seen)
        while stack:
            for p in pred[stack.pop()]:
                if p not in seen:
                    seen.add(p)
                    stack.append(p)
        return seen

    can_accept = backward(q for q in range(n) if accepting[q])
    can_reject = backward(q for q in range(n) if not accepting[q])
    out = []
    for q in range(n):
        if q not in can_accept:
            out.append(Verdict.PERMANENTLY_VIOLATED)
        elif q not in can_reject:
            out.append(Verdict.PERMANENTLY_SATISFIED)
        elif accepting[q]:
            out.append(Verdict.CURRENTLY_SATISFIED)
        else:
            out.append(Verdict.CURRENTLY_VIOLATED)
    return tuple(out)


def compile(  # noqa: A001
    formula: str | Formula, *, max_states: int | None = None, timeout: float | None = None
) -> Automaton:
    """Compile a formula (or its text) to its minimal complete DFA.

    Args:
        formula: the formula or its text.
        max_states: stop with :class:`~ltlshield.errors.AutomatonTooLargeError` when more states
            than this are explored (the default, None, sets no bound).
        timeout: stop with :class:`~ltlshield.errors.CompileTimeoutError` after this many
            seconds (the default, None, sets no bound).

    >>> compile("G !visit(r3, n12)").num_states
    3
    """
    if max_states is not None and (
        isinstance(max_states, bool) or not isinstance(max_states, int) or max_states < 1
    ):
        raise ValueError(f"max_states must be a positive int or None, got {max_states!r}")
    if timeout is not None and (
        isinstance(timeout, bool) or not isinstance(timeout, int | float) or not timeout > 0
    ):
        raise ValueError(f"timeout must be a positive number of seconds or None, got {timeout!r}")
    f = as_formula(formula)
    return Automaton._from_raw(f, build_minimal_dfa(f, max_states=max_states, timeout=timeout))
