"""The peer tool, ltlf2dfa + MONA, as the tests and benchmarks use it.

ltlf2dfa turns an LTLf formula into a MONA program; here that program is written to a private
temporary file, ``mona -q -u -w`` is run on it, and MONA's raw automaton is read back. (ltlf2dfa's
own ``to_dfa()`` always writes the same file inside site-packages, so parallel runs can read each
other's automata, and it spends most of its time in sympy simplifying edge labels.)

Two conventions differ between the tools and are adjusted for here:

* Syntax: ltlshield's weak ``X`` is the peer's ``WX`` and ltlshield's ``X[!]`` is the peer's ``X``;
  the peer has no ``W``, ``M`` or ``xor``, so they are rewritten, nor Spot's bounded operators
  (``F[lo..hi]``, ``G[lo..hi]``, ``X[n]``, weak or strong), which are written as the chain of
  nexts they abbreviate (:meth:`~ltlshield.syntax.Bounded.expanded`: weak nexts become ``WX``,
  strong ones ``X``); ``U``/``R`` bind tighter than ``&`` in the peer, so every operator is fully
  parenthesised.
* The empty trace: MONA decides it per formula (``G a`` accepts it, ``F a`` does not), while
  ltlshield excludes it. Languages are compared on non-empty words only, and the peer's state
  count is that of the minimal complete DFA of its language minus the empty trace.
"""

from __future__ import annotations

import subprocess
import tempfile
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

from ltlshield.automaton import Automaton
from ltlshield.syntax import (
    And,
    Atom,
    Binary,
    Bounded,
    Const,
    Equiv,
    Finally,
    Formula,
    Globally,
    Implies,
    Next,
    Not,
    Or,
    Release,
    StrongNext,
    StrongRelease,
    Unary,
    Until,
    WeakUntil,
    Xor,
)

# A letter three ways: bitmask over the automaton's atoms, ltlshield event, peer atom names.
Letter = tuple[int, frozenset[Atom], frozenset[str]]


def peer_automaton(parser: object, base: object, text: str, timeout_s: float = 60) -> PeerDFA:
    """The peer's automaton for ``text`` (peer syntax): ltlf2dfa's MONA program, run privately."""
    program = base.MonaProgram(parser(text)).mona_program()  # type: ignore[attr-defined,operator]
    return read_mona(run_mona(program, timeout_s))


# ---------------------------------------------------------------------------------------------
# ltlshield formulas in the peer's syntax


def peer_names(atoms: Sequence[Atom]) -> dict[Atom, str]:
    """Peer-safe atom names (``[a-z][a-z0-9_]*``, no keyword prefix): ``p0``, ``p1``, ..."""
    return {a: f"p{i}" for i, a in enumerate(atoms)}


def to_peer(f: Formula, names: Mapping[Atom, str]) -> str:
    """The text of ``f`` for ltlf2dfa's parser, fully parenthesised."""
    if isinstance(f, Const):
        return "true" if f.value else "false"
    if isinstance(f, Atom):
        return names[f]
    if isinstance(f, And | Or):
        sep = " & " if isinstance(f, And) else " | "
        return "(" + sep.join(to_peer(g, names) for g in f.args) + ")"
    if isinstance(f, Bounded):  # F[lo..hi], G[lo..hi], X[n]: the chain of nexts they stand for
        return to_peer(f.expanded(), names)
    if isinstance(f, Unary):
        unary = {Not: "!", Next: "WX", StrongNext: "X", Finally: "F", Globally: "G"}
        return f"{unary[type(f)]}({to_peer(f.arg, names)})"
    binary = {Implies: "->", Equiv: "<->", Until: "U", Release: "R"}
    if isinstance(f, Binary) and type(f) in binary:
        left, right = to_peer(f.left, names), to_peer(f.right, names)
        return f"({left} {binary[type(f)]} {right})"
    if isinstance(f, Xor):  # a xor b == (a & !b) | (!a & b)
        a, b = to_peer(f.left, names), to_peer(f.right, names)
        return f"(({a} & !({b})) | (!({a}) & {b}))"
    if isinstance(f, WeakUntil):  # a W b == (a U b) | G a
        a, b = to_peer(f.left, names), to_peer(f.right, names)
        return f"(({a} U {b}) | G({a}))"
    if isinstance(f, StrongRelease):  # a M b == b U (a & b)
        a, b = to_peer(f.left, names), to_peer(f.right, names)
        return f"({b} U ({a} & {b}))"
    raise TypeError(f"unknown formula node {f!r}")


# ---------------------------------------------------------------------------------------------
# MONA's raw automaton


@dataclass(frozen=True)
class PeerDFA:
    """MONA's automaton, started after its dummy first step: ``initial`` reads the empty trace.

    ``edges[q]`` lists ``(guard, target)``; a guard has one of ``0``, ``1``, ``X`` per variable.
    """

    variables: tuple[str, ...]
    initial: int
    accepting: frozenset[int]
    edges: Mapping[int, tuple[tuple[str, int], ...]]

    def step(self, q: int, true_names: frozenset[str]) -> int:
        bits = ["1" if v in true_names else "0" for v in self.variables]
        hits = {
            t
            for guard, t in self.edges[q]
            if all(g in ("X", b) for g, b in zip(guard, bits, strict=True))
        }
        assert len(hits) == 1, f"MONA state {q} on {sorted(true_names)}: targets {hits}"
        return hits.pop()


def run_mona(program: str, timeout_s: float = 60) -> str:
    """MONA's raw output for ``program``, written to a private temporary file.

    Comment lines are left out: ltlf2dfa's program starts with the formula as a comment, and
    MONA's lexer rejects a comment longer than its token limit (YYLMAX: "token too large"), which
    the text of a formula of a few hundred conjuncts exceeds.
    """
    program = "\n".join(line for line in program.splitlines() if not line.lstrip().startswith("#"))
    with tempfile.TemporaryDirectory(prefix="ltlshield-peer-") as tmp:
        path = Path(tmp) / "formula.mona"
        path.write_text(program + "\n", encoding="utf-8")
        done = subprocess.run(
            ["mona", "-q", "-u", "-w", str(path)],
            capture_output=True,
            text=True,
            timeout=timeout_s,
            check=True,
        )
    return done.stdout


def read_mona(out: str) -> PeerDFA:
    """Parse ``mona -q -u -w`` output (its "Transitions:" listing)."""
    lines = out.splitlines()

    def field(prefix: str) -> str:
        for line in lines:
            if line.startswith(prefix):
                return line[len(prefix) :].strip()
        raise AssertionError(f"no {prefix!r} line in MONA's output:\n{out}")

    variables = tuple(v.lower() for v in field("DFA for formula with free variables:").split())
    mona_initial = int(field("Initial state:"))
    accepting = frozenset(int(x) for x in field("Accepting states:").split())
    edges: dict[int, list[tuple[str, int]]] = {}
    for line in lines:
        if not line.startswith("State "):
            continue
        head, target = line.split(" -> state ")
        source, guard = head[len("State ") :].split(":")
        guard = guard.strip()
        assert len(guard) == len(variables) and set(guard) <= set("01X"), line
        edges.setdefault(int(source), []).append((guard, int(target)))
    # MONA's first step reads a dummy symbol; its unique target is the state of the empty trace.
    firsts = {t for _, t in edges[mona_initial]}
    assert len(firsts) == 1, firsts
    return PeerDFA(variables, firsts.pop(), accepting, {q: tuple(es) for q, es in edges.items()})


# ---------------------------------------------------------------------------------------------
# Comparing the two automata over non-empty words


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
# Both automata's edges become cubes over one bit order, MONA's variable order (bit j is
# ``peer.variables[j]``; atoms of ours that MONA does not list come after): a cube is
# ``(care, value)`` and a letter ``L`` is in it when ``L & care == value``. Two cubes meet when
# they agree where both care; ``value1 | value2`` is then a letter of both.

CubeEdge = tuple[int, int, int]  # care, value, target

_CARE = str.maketrans("01X", "110")
_VALUE = str.maketrans("01X", "010")


@dataclass
class CubeView:
    """Both automata's edges as cubes over one bit order; ``event`` reads a letter back."""

    ours: Automaton
    peer: PeerDFA
    atom_of_bit: dict[int, Atom]
    _our_bit: tuple[int, ...]  # our BDD variable i -> the shared bit
    _ours: dict[int, list[CubeEdge]]
    _peer: dict[int, list[CubeEdge]]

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
        return cls(ours, peer, atom_of_bit, tuple(our_bit), {}, {})

    def our_edges(self, q: int) -> list[CubeEdge]:
        """The paths of our state's decision diagram, as cubes."""
        got = self._ours.get(q)
        if got is None:
            a = self.ours
            # The automaton's own walk (Automaton.edges) merges cubes, which is quadratic in their
            # number; this is its plain path listing.
            var, lo, hi, bit_of = a._var, a._lo, a._hi, self._our_bit
            got = []
            stack = [(a._roots[q], 0, 0)]
            while stack:
                r, care, value = stack.pop()
                if r < 0:
                    got.append((care, value, ~r))
                    continue
                bit = 1 << bit_of[var[r]]
                stack.append((hi[r], care | bit, value | bit))
                stack.append((lo[r], care | bit, value))
            self._ours[q] = got
        return got

    def peer_edges(self, q: int) -> list[CubeEdge]:
        """MONA's guards of a state, as cubes."""
        got = self._peer.get(q)
        if got is None:
            got = [
                (
                    int(g.translate(_CARE)[::-1] or "0", 2),
                    int(g.translate(_VALUE)[::-1] or "0", 2),
                    t,
                )
                for g, t in self.peer.edges[q]
            ]
            self._peer[q] = got
        return got

    def event(self, letter: int) -> frozenset[Atom]:
        return frozenset(a for j, a in self.atom_of_bit.items() if letter >> j & 1)


def _meet(e1: CubeEdge, e2: CubeEdge) -> int | None:
    """A letter in both cubes, or None when they are disjoint."""
    c1, v1, _ = e1
    c2, v2, _ = e2
    return None if (v1 ^ v2) & c1 & c2 else v1 | v2


def first_disagreement_cubes(
    ours: Automaton, peer: PeerDFA, names: Mapping[Atom, str]
) -> list[frozenset[Atom]] | None:
    """:func:`first_disagreement` over cubes: a shortest non-empty word where the languages
    differ, or None. Its cost is in edges, not letters, so it also serves hundreds of atoms."""
    view = CubeView.of(ours, peer, names)
    parent: dict[tuple[int, int], tuple[tuple[int, int] | None, int]] = {}
    start = (ours.initial, peer.initial)
    frontier = [start]
    first = True
    while frontier:
        following = []
        for pair in frontier:
            q, r = pair
            for e1 in view.our_edges(q):
                for e2 in view.peer_edges(r):
                    letter = _meet(e1, e2)
                    if letter is None:
                        continue
                    nxt = (e1[2], e2[2])
                    if nxt in parent:
                        continue
                    parent[nxt] = (None if first else pair, letter)
                    if ours.accepting[nxt[0]] != (nxt[1] in peer.accepting):
                        word = []
                        at: tuple[int, int] | None = nxt
                        while at is not None:
                            back, bits = parent[at]
                            word.append(view.event(bits))
                            at = back
                        return word[::-1]
                    following.append(nxt)
        frontier, first = following, False
    return None


def peer_states_nonempty_cubes(ours: Automaton, peer: PeerDFA, names: Mapping[Atom, str]) -> int:
    """:func:`peer_states_nonempty` over cubes (``ours`` only fixes the bit order)."""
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

    def same_moves(s: int, t: int, block: Mapping[int, int]) -> bool:
        return all(
            block[e1[2]] == block[e2[2]] or _meet(e1, e2) is None
            for e1 in edges(s)
            for e2 in edges(t)
        )

    block = {q: int(q != fresh and q in peer.accepting) for q in reach}
    count = len(set(block.values()))
    while True:
        new: dict[int, int] = {}
        reps: list[int] = []  # one state per new block
        for q in reach:
            for rep in reps:
                if block[rep] == block[q] and same_moves(q, rep, block):
                    new[q] = new[rep]
                    break
            else:
                new[q] = len(reps)
                reps.append(q)
        block = new
        if len(reps) == count:
            return count
        count = len(reps)
