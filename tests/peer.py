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

Comparing the two automata is :mod:`tests.peer_compare`.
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
