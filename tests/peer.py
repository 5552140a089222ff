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

import resource
import subprocess
import sys
import tempfile
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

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


def mona_program(parser: Any, base: Any, text: str) -> str:
    """ltlf2dfa's MONA program for ``text`` (peer syntax). Its parser recurses once per level of
    nesting (a chain of a couple of hundred nexts passes Python's default limit), so the limit is
    raised meanwhile."""
    old = sys.getrecursionlimit()
    sys.setrecursionlimit(max(old, 20_000))
    try:
        program: str = base.MonaProgram(parser(text)).mona_program()
        return program
    finally:
        sys.setrecursionlimit(old)


def peer_automaton(parser: object, base: object, text: str, timeout_s: float = 60) -> PeerDFA:
    """The peer's automaton for ``text`` (peer syntax): ltlf2dfa's MONA program, run privately."""
    return read_mona(run_mona(mona_program(parser, base, text), timeout_s))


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


#: Up to this many variables :meth:`PeerDFA.step` reads a state's moves from a table of every
#: letter (filled once per state); beyond, it scans the state's guards.
TABLE_VARIABLES = 14


@dataclass(frozen=True)
class PeerDFA:
    """MONA's automaton, started after its dummy first step: ``initial`` reads the empty trace.

    ``edges[q]`` lists ``(guard, target)``; a guard has one of ``0``, ``1``, ``X`` per variable.
    """

    variables: tuple[str, ...]
    initial: int
    accepting: frozenset[int]
    edges: Mapping[int, tuple[tuple[str, int], ...]]
    _tables: dict[int, list[int]] = field(default_factory=dict, repr=False, compare=False)

    def step(self, q: int, true_names: frozenset[str]) -> int:
        if len(self.variables) <= TABLE_VARIABLES:
            bits = sum(1 << j for j, v in enumerate(self.variables) if v in true_names)
            table = self._tables.get(q)
            if table is None:
                table = self._tables[q] = self._table(q)
            return table[bits]
        bits_text = ["1" if v in true_names else "0" for v in self.variables]
        hits = {
            t
            for guard, t in self.edges[q]
            if all(g in ("X", b) for g, b in zip(guard, bits_text, strict=True))
        }
        assert len(hits) == 1, f"MONA state {q} on {sorted(true_names)}: targets {hits}"
        return hits.pop()

    def _table(self, q: int) -> list[int]:
        """The target of every letter (bit ``j``: ``variables[j]``); the guards must partition."""
        table = [-1] * (1 << len(self.variables))
        full = (1 << len(self.variables)) - 1
        for care, value, t in guard_cubes(self.edges[q]):
            free = full & ~care
            sub = free
            while True:  # every letter of the cube: value | each subset of the free bits
                letter = value | sub
                assert table[letter] == -1, f"MONA state {q}: guards overlap on {letter:b}"
                table[letter] = t
                if sub == 0:
                    break
                sub = (sub - 1) & free
        assert -1 not in table, f"MONA state {q}: guards leave letters out"
        return table


_CARE = str.maketrans("01X", "110")
_VALUE = str.maketrans("01X", "010")


def guard_cubes(edges: Sequence[tuple[str, int]]) -> list[tuple[int, int, int]]:
    """MONA's guards as ``(care, value, target)``: bit ``j`` is variable ``j``; a letter ``L``
    is in the guard when ``L & care == value``."""
    return [
        (int(g.translate(_CARE)[::-1] or "0", 2), int(g.translate(_VALUE)[::-1] or "0", 2), t)
        for g, t in edges
    ]


class MonaOutOfMemory(RuntimeError):
    """MONA stopped for want of memory (its own message, or killed under ``memory_bytes``)."""


def run_mona(program: str, timeout_s: float = 60, *, memory_bytes: int | None = None) -> str:
    """MONA's raw output for ``program``, written to a private temporary file.

    Comment lines are left out: ltlf2dfa's program starts with the formula as a comment, and
    MONA's lexer rejects a comment longer than its token limit (YYLMAX: "token too large"), which
    the text of a formula of a few hundred conjuncts exceeds. With ``memory_bytes`` MONA's
    address space is limited to that (it needs gigabytes for some formulas of a few dozen
    nexts); running out raises :class:`MonaOutOfMemory`.
    """
    program = "\n".join(line for line in program.splitlines() if not line.lstrip().startswith("#"))

    def limit() -> None:
        if memory_bytes is not None:
            resource.setrlimit(resource.RLIMIT_AS, (memory_bytes, memory_bytes))

    with tempfile.TemporaryDirectory(prefix="ltlshield-peer-") as tmp:
        path = Path(tmp) / "formula.mona"
        path.write_text(program + "\n", encoding="utf-8")
        done = subprocess.run(
            ["mona", "-q", "-u", "-w", str(path)],
            capture_output=True,
            text=True,
            timeout=timeout_s,
            check=False,
            preexec_fn=limit if memory_bytes is not None else None,
        )
    if "out of memory" in done.stdout[-500:] + done.stderr[-500:]:
        raise MonaOutOfMemory(f"MONA ran out of memory (limit {memory_bytes} bytes)")
    if done.returncode == -9 and memory_bytes is not None:
        raise MonaOutOfMemory(f"MONA was killed (SIGKILL), limit {memory_bytes} bytes")
    done.check_returncode()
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
