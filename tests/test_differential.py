"""Differential tests of the compiler against an independent LTLf evaluator, ``holds`` of
``tests/reference.py`` (the textbook finite-trace semantics, sharing nothing with the compiler).

A trace has ``n >= 1`` steps, positions ``0 .. n-1``; an event is a set of atoms.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence

import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

import ltlshield
from ltlshield import parse
from ltlshield.automaton import Automaton
from ltlshield.syntax import (
    Atom,
    Formula,
)
from tests.reference import holds
from tests.strategies import formulas, traces


def _event(text: str) -> frozenset[Atom]:
    """``"a,b"`` -> {a, b}; ``""`` is the empty event (plain atoms only)."""
    return frozenset(Atom(name.strip()) for name in text.split(",") if name.strip())


def _word(events: Sequence[str]) -> list[frozenset[Atom]]:
    return [_event(e) for e in events]


# ---------------------------------------------------------------------------------------------
# A table that pins the semantics (both the evaluator and the compiler are checked against it)

TABLE: list[tuple[str, list[str], bool]] = [
    # constants; a trace has at least one step
    ("true", [""], True),
    ("false", ["a"], False),
    # weak next holds at the last step, strong next fails there
    ("X a", [""], True),
    ("X a", ["", ""], False),
    ("X a", ["", "a"], True),
    ("X[!] a", ["a"], False),
    ("X[!] a", ["", "a"], True),
    ("X[!] true", [""], False),
    ("X[!] true", ["", ""], True),
    ("X X a", ["", ""], True),
    ("X[!] X a", ["", ""], True),
    ("X[!] X[!] a", ["", "a"], False),
    ("X false", ["a"], True),  # "this is the last step"
    ("X false", ["", ""], False),
    ("!X[!] true", [""], True),
    ("F (a & X false)", ["", "a"], True),
    ("F (a & X false)", ["a", ""], False),
    # G / F on short traces
    ("G a", ["a"], True),
    ("G a", ["a", ""], False),
    ("G X[!] true", ["", "", ""], False),
    ("G X a", ["", "a"], True),
    ("G X a", ["a", ""], False),
    ("F a", [""], False),
    ("F a", ["", "", "a"], True),
    ("G F a", ["a", ""], False),
    ("G F a", ["", "a"], True),
    ("F G a", ["a", "", "a"], True),
    ("G (a -> X b)", ["a"], True),
    ("G (a -> X[!] b)", ["a"], False),
    ("G (a -> X[!] b)", ["a", "b"], True),
    # U is strong, W is weak
    ("a U b", ["a", "a"], False),
    ("a W b", ["a", "a"], True),
    ("a U b", ["", "b"], False),
    ("a U b", ["b"], True),
    ("a U b", ["a", "a", "b"], True),
    ("a W b", ["a", "", "b"], False),
    # R is weak, M is strong; the releasing step needs b as well
    ("a R b", ["b", "b"], True),
    ("a M b", ["b", "b"], False),
    ("a M b", ["b", "a,b"], True),
    ("a R b", ["b", "a"], False),
    ("a R b", ["a,b", ""], True),
    ("a M b", ["a"], False),
    # Boolean connectives and associativity (-> and U are right-associative)
    ("a xor b", ["a,b"], False),
    ("a xor b", ["b"], True),
    ("a <-> X[!] b", ["a"], False),
    ("a -> b -> c", ["b"], True),
    ("a U b U c", ["a", "c"], True),
    ("(a U b) U c", ["a", "c"], False),
]


@pytest.mark.parametrize(("text", "events", "expected"), TABLE)
def test_table_reference(text: str, events: list[str], expected: bool) -> None:
    """The reference evaluator gives the pinned verdict on each hand-checked case."""
    assert holds(parse(text), _word(events), 0) is expected


@pytest.mark.parametrize(("text", "events", "expected"), TABLE)
def test_table_compiled(text: str, events: list[str], expected: bool) -> None:
    """The compiled automaton gives the pinned verdict on each hand-checked case."""
    assert ltlshield.compile(text).accepts(_word(events)) is expected


# ---------------------------------------------------------------------------------------------
# Random formulas


@settings(max_examples=800, deadline=None)
@given(formulas(), st.lists(traces(), min_size=1, max_size=4))
@example(parse("X (a & X[!] b)"), [_word(["", "a"]), _word(["", "a", "b"])])
@example(parse("(a M b) W !c"), [_word(["b", "c"]), _word(["c", "b"])])
def test_compiled_matches_reference(f: Formula, words: list[list[frozenset[Atom]]]) -> None:
    """The automaton accepts a random trace exactly when the reference evaluator says it holds."""
    dfa = ltlshield.compile(f)
    for w in words:
        assert dfa.accepts(w) == holds(f, w, 0), (str(f), [sorted(map(str, e)) for e in w])


def _letters(n: int) -> range:
    return range(1 << n)


def _distinguishable(dfa: Automaton) -> list[list[bool]]:
    """Pairs of states told apart by some word (table filling, exact for a complete DFA)."""
    n, sigma = dfa.num_states, _letters(len(dfa.atoms))
    delta = [[dfa.step_letter(q, a) for a in sigma] for q in range(n)]
    diff = [[dfa.accepting[p] != dfa.accepting[q] for q in range(n)] for p in range(n)]
    changed = True
    while changed:
        changed = False
        for p in range(n):
            for q in range(p + 1, n):
                if not diff[p][q] and any(diff[delta[p][a]][delta[q][a]] for a in sigma):
                    diff[p][q] = diff[q][p] = True
                    changed = True
    return diff


def _accepts_from(dfa: Automaton, q: int, word: tuple[int, ...]) -> bool:
    for a in word:
        q = dfa.step_letter(q, a)
    return bool(dfa.accepting[q])


def _bounded_signature(dfa: Automaton, q: int, length: int) -> tuple[bool, ...]:
    """Acceptance from ``q`` of every word of at most ``length`` letters, in a fixed order."""
    sigma = _letters(len(dfa.atoms))
    out: list[bool] = []
    layer: list[tuple[int, tuple[int, ...]]] = [(q, ())]
    for _ in range(length + 1):
        out.extend(bool(dfa.accepting[s]) for s, _ in layer)
        layer = [(dfa.step_letter(s, a), (*w, a)) for s, w in layer for a in sigma]
    return tuple(out)


@settings(max_examples=400, deadline=None)
@given(formulas())
def test_automaton_is_minimal_and_complete(f: Formula) -> None:
    """Every state is reachable, has one successor per letter, and no two states are equivalent."""
    dfa = ltlshield.compile(f)
    n, sigma = dfa.num_states, _letters(len(dfa.atoms))
    assert not dfa.accepting[dfa.initial]  # the empty trace is not a trace
    for q in range(n):
        for a in sigma:
            assert 0 <= dfa.step_letter(q, a) < n
        # the symbolic edges partition the alphabet and agree with stepping
        for a in sigma:
            hits = [
                e.target
                for e in dfa.edges(q)
                if any(all(((a >> v) & 1) == val for v, val in cube) for cube in e.cubes)
            ]
            assert hits == [dfa.step_letter(q, a)], (str(f), q, a, hits)
    seen, todo = {dfa.initial}, [dfa.initial]
    while todo:
        q = todo.pop()
        for a in sigma:
            t = dfa.step_letter(q, a)
            if t not in seen:
                seen.add(t)
                todo.append(t)
    assert seen == set(range(n)), (str(f), sorted(set(range(n)) - seen))
    diff = _distinguishable(dfa)
    same = [(p, q) for p in range(n) for q in range(p + 1, n) if not diff[p][q]]
    assert not same, (str(f), same)
    # Brute force where it is cheap (most random formulas): two states of an n-state DFA that
    # agree on every word of length <= n - 2 are equivalent; words of length <= n are used.
    if len(sigma) ** n <= 4096:
        signatures = {_bounded_signature(dfa, q, n) for q in range(n)}
        assert len(signatures) == n, str(f)


@pytest.mark.parametrize("text", ["a U (b & X[!] c)", "G (a -> X[!] b) & F c", "a xor X X b"])
def test_table_filling_matches_brute_force(text: str) -> None:
    """Table filling separates exactly the state pairs that some word of length <= n separates."""
    dfa = ltlshield.compile(text)
    diff = _distinguishable(dfa)
    sigma = _letters(len(dfa.atoms))
    words = [w for k in range(dfa.num_states + 1) for w in itertools.product(sigma, repeat=k)]
    for p in range(dfa.num_states):
        for q in range(p + 1, dfa.num_states):
            told = any(_accepts_from(dfa, p, w) != _accepts_from(dfa, q, w) for w in words)
            assert told == diff[p][q], (text, p, q)
