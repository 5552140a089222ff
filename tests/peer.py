"""The peer tool, ltlf2dfa + MONA, as the tests and benchmarks use it.

ltlf2dfa turns an LTLf formula into a MONA program; here that program is written to a private
temporary file, ``mona -q -u -w`` is run on it, and MONA's raw automaton is read back. (ltlf2dfa's
own ``to_dfa()`` always writes the same file inside site-packages, so parallel runs can read each
other's automata, and it spends most of its time in sympy simplifying edge labels.)

Two conventions differ between the tools and are adjusted for here:

* Syntax: ltlshield's weak ``X`` is the peer's ``WX`` and ltlshield's ``X[!]`` is the peer's ``X``;
  the peer has no ``W``, ``M`` or ``xor``, so they are rewritten; ``U``/``R`` bind tighter than
  ``&`` in the peer, so every operator is fully parenthesised.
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
    """MONA's raw output for ``program``, written to a private temporary file."""
    with tempfile.TemporaryDirectory(prefix="ltlshield-peer-") as tmp:
        path = Path(tmp) / "formula.mona"
        path.write_text(program, encoding="utf-8")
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
