"""Comparing ltlshield's automaton with the peer's (:mod:`tests.peer`) over non-empty words.

Up to a few atoms, letter by letter (:func:`first_disagreement`, :func:`peer_states_nonempty`);
for many atoms over cubes, without enumerating the 2^k letters
(:func:`first_disagreement_cubes`, :func:`peer_states_nonempty_cubes`); :func:`compare` picks
the way and does both checks.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from ltlshield.automaton import Automaton
from ltlshield.syntax import Atom
from tests.peer import PeerDFA, guard_cubes

# A letter three ways: bitmask over the automaton's atoms, ltlshield event, peer atom names.
Letter = tuple[int, frozenset[Atom], frozenset[str]]


def letters_of(atoms: Sequence[Atom], names: Mapping[Atom, str]) -> list[Letter]:
    """Every letter over ``atoms``."""
    out = []
    for bits in range(1 << len(atoms)):
        event = frozenset(a for i, a in enumerate(atoms) if bits >> i & 1)
        out.append((bits, event, frozenset(names[a] for a in event)))
    return out


def peer_states_nonempty(peer: PeerDFA, peer_letters: Sequence[frozenset[str]]) -> int:
    """States of the minimal complete DFA of the peer's language minus the empty trace.

    A fresh rejecting initial state takes the moves of the peer's initial state; then Moore
    refinement over the reachable states.
    """
    fresh = -1

    def move(q: int, letter: frozenset[str]) -> int:
        return peer.step(peer.initial if q == fresh else q, letter)

    reach, todo = [fresh], [fresh]
    seen = {fresh}
    while todo:
        q = todo.pop()
        for letter in peer_letters:
            t = move(q, letter)
            if t not in seen:
                seen.add(t)
                reach.append(t)
                todo.append(t)
    delta = {q: [move(q, letter) for letter in peer_letters] for q in reach}
    block = {q: int(q != fresh and q in peer.accepting) for q in reach}
    count = len(set(block.values()))
    while True:
        sigs = {q: (block[q], *(block[t] for t in delta[q])) for q in reach}
        ids: dict[tuple[int, ...], int] = {}
        block = {q: ids.setdefault(sigs[q], len(ids)) for q in reach}
        if len(ids) == count:
            return count
        count = len(ids)


def first_disagreement(
    ours: Automaton, peer: PeerDFA, letters: Sequence[Letter]
) -> list[frozenset[Atom]] | None:
    """A shortest non-empty word on which the languages differ (product search), or None."""
    start = [
        ((ours.step_letter(ours.initial, b), peer.step(peer.initial, p)), [e])
        for b, e, p in letters
    ]
    seen = {pair for pair, _ in start}
    queue = list(start)
    while queue:
        (q, r), word = queue.pop(0)
        if ours.accepting[q] != (r in peer.accepting):
            return word
        for b, e, p in letters:
            pair = (ours.step_letter(q, b), peer.step(r, p))
            if pair not in seen:
                seen.add(pair)
                queue.append((pair, [*word, e]))
    return None


def bounded_disagreements(
    ours: Automaton, peer: PeerDFA, letters: Sequence[Letter], max_length: int
) -> list[list[str]]:
    """Every non-empty word of at most ``max_length`` letters on which the verdicts differ."""
    bad: list[list[str]] = []
    layer: list[tuple[int, int, tuple[frozenset[Atom], ...]]] = [(ours.initial, peer.initial, ())]
    for _ in range(max_length):
        layer = [
            (ours.step(q, e), peer.step(r, p), (*w, e)) for q, r, w in layer for _, e, p in letters
        ]
        bad += [
            [",".join(sorted(map(str, e))) for e in w]
            for q, r, w in layer
            if ours.accepting[q] != (r in peer.accepting)
        ]
    return bad


# ---------------------------------------------------------------------------------------------
# The same comparison over cubes, for many atoms (no enumeration of the 2^k letters)
#
# Both automata's moves become cubes over one bit order, MONA's variable order (bit j is
# ``peer.variables[j]``; atoms of ours that MONA does not list come after): a cube is
# ``(care, value)`` and a letter ``L`` is in it when ``L & care == value``.

CubeEdge = tuple[int, int, int]  # care, value, target (or a label)


@dataclass
class CubeView:
    """Both automata's moves over one bit order; ``event`` reads a letter back as atoms."""

    ours: Automaton
    peer: PeerDFA
    atom_of_bit: dict[int, Atom]
    our_bit: tuple[int, ...]  # our decision-diagram variable i -> the shared bit
    _peer: dict[int, list[CubeEdge]] = field(default_factory=dict)

    @classmethod
    def of(cls, ours: Automaton, peer: PeerDFA, names: Mapping[Atom, str]) -> CubeView:
        position = {v: j for j, v in enumerate(peer.variables)}
        extra = len(peer.variables)
        our_bit = []
        for a in ours.atoms:
            j = position.get(names[a])
            if j is None:
                j, extra = extra, extra + 1
            our_bit.append(j)
        atom_of_bit = {j: a for a, j in zip(ours.atoms, our_bit, strict=True)}
        by_name = {n: a for a, n in names.items()}
        for v, j in position.items():
            if j not in atom_of_bit and v in by_name:
                atom_of_bit[j] = by_name[v]
        return cls(ours, peer, atom_of_bit, tuple(our_bit))

    def peer_edges(self, q: int) -> list[CubeEdge]:
        """MONA's guards of a state, as cubes."""
        got = self._peer.get(q)
        if got is None:
            got = self._peer[q] = guard_cubes(self.peer.edges[q])
        return got

    def moves(self, q: int, r: int) -> dict[tuple[int, int], int]:
        """The product's moves from ``(q, r)``: each successor pair with a letter leading there.

        Our state's decision diagram is walked with the peer's cubes still possible on each path
        (each test of a variable drops the cubes that fix it the other way), so the cost follows
        the diagram, not the product of both edge lists.
        """
        a = self.ours
        # The automaton's private diagram arrays (Automaton.edges would merge the cubes first,
        # which is quadratic in their number).
        var, lo, hi, our_bit = a._var, a._lo, a._hi, self.our_bit
        out: dict[tuple[int, int], int] = {}
        stack = [(a._roots[q], self.peer_edges(r), 0)]
        while stack:
            node, cubes, ones = stack.pop()
            if node < 0:
                for _, value, t in cubes:
                    out.setdefault((~node, t), ones | value)
                continue
            bit = 1 << our_bit[var[node]]
            low = [e for e in cubes if not e[0] & e[1] & bit]
            high = [e for e in cubes if not e[0] & bit or e[1] & bit]
            if high:
                stack.append((hi[node], high, ones | bit))
            if low:
                stack.append((lo[node], low, ones))
        return out

    def event(self, letter: int) -> frozenset[Atom]:
        return frozenset(a for j, a in self.atom_of_bit.items() if letter >> j & 1)


def first_disagreement_cubes(
    ours: Automaton, peer: PeerDFA, names: Mapping[Atom, str]
) -> list[frozenset[Atom]] | None:
    """:func:`first_disagreement` over cubes: a shortest non-empty word where the languages
    differ, or None. Its cost is in edges, not letters, so it also serves hundreds of atoms."""
    view = CubeView.of(ours, peer, names)
    parent: dict[tuple[int, int], tuple[tuple[int, int] | None, int]] = {}
    frontier: list[tuple[int, int]] = [(ours.initial, peer.initial)]
    first = True
    while frontier:
        following = []
        for pair in frontier:
            for nxt, letter in view.moves(*pair).items():
                if nxt in parent:
                    continue
                parent[nxt] = (None if first else pair, letter)
                if ours.accepting[nxt[0]] != (nxt[1] in peer.accepting):
                    word = []
                    at: tuple[int, int] | None = nxt
                    while at is not None:
                        at, bits = parent[at]
                        word.append(view.event(bits))
                    return word[::-1]
                following.append(nxt)
        frontier, first = following, False
    return None


def _diagram(cubes: list[CubeEdge], unique: dict[tuple[Any, ...], int]) -> int:
    """The reduced ordered decision diagram (lowest bit first) of the labelling ``cubes`` give
    (disjoint cubes covering every letter, each with a label), hash-consed in ``unique``: two
    labellings are the same function exactly when they get the same id."""
    results: list[int] = []
    stack: list[tuple[bool, Any]] = [(True, cubes)]
    while stack:
        expand, item = stack.pop()
        if not expand:
            hi_id, lo_id = results.pop(), results.pop()
            results.append(
                lo_id if lo_id == hi_id else unique.setdefault((item, lo_id, hi_id), len(unique))
            )
            continue
        labels = {label for _, _, label in item}
        if len(labels) == 1:
            results.append(unique.setdefault(("leaf", labels.pop()), len(unique)))
            continue
        cared = 0
        for care, _, _ in item:
            cared |= care
        assert cared, "overlapping cubes"
        bit = cared & -cared
        keep = ~bit
        low = [(c & keep, v, lab) for c, v, lab in item if not c & v & bit]
        high = [(c & keep, v & keep, lab) for c, v, lab in item if not c & bit or v & bit]
        stack += [(False, bit), (True, high), (True, low)]
    (root,) = results
    return root


def peer_states_nonempty_cubes(ours: Automaton, peer: PeerDFA, names: Mapping[Atom, str]) -> int:
    """:func:`peer_states_nonempty` over cubes (``ours`` only fixes the bit order): Moore
    refinement where a state's moves, by block of the target, are one decision diagram."""
    view = CubeView.of(ours, peer, names)
    fresh = -1

    def edges(q: int) -> list[CubeEdge]:
        return view.peer_edges(peer.initial if q == fresh else q)

    reach, seen = [fresh], {fresh}
    todo = [fresh]
    while todo:
        for _, _, t in edges(todo.pop()):
            if t not in seen:
                seen.add(t)
                reach.append(t)
                todo.append(t)
    block = {q: int(q != fresh and q in peer.accepting) for q in reach}
    count = len(set(block.values()))
    while True:
        unique: dict[tuple[Any, ...], int] = {}
        sigs = {
            q: (block[q], _diagram([(c, v, block[t]) for c, v, t in edges(q)], unique))
            for q in reach
        }
        ids: dict[tuple[int, int], int] = {}
        block = {q: ids.setdefault(sigs[q], len(ids)) for q in reach}
        if len(ids) == count:
            return count
        count = len(ids)


# ---------------------------------------------------------------------------------------------
# Both comparisons behind one call


def compare(
    ours: Automaton, peer: PeerDFA, names: Mapping[Atom, str], *, cubes: bool
) -> tuple[int, list[frozenset[Atom]] | None]:
    """The peer's state count over non-empty traces and a shortest non-empty word on which the
    languages differ (None: the same language), letter by letter or, with ``cubes``, over cubes
    (no enumeration of the letters, for many atoms)."""
    if cubes:
        return (
            peer_states_nonempty_cubes(ours, peer, names),
            first_disagreement_cubes(ours, peer, names),
        )
    letters = letters_of(ours.atoms, names)
    return (
        peer_states_nonempty(peer, [p for _, _, p in letters]),
        first_disagreement(ours, peer, letters),
    )
