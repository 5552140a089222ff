"""Hard formula families, scaled up: ltlshield's compile time against ltlf2dfa + MONA's.

Parameterised families from the LTL literature (and-f, or-g, and-gf, or-fg, u-left/u-right,
r-left/r-right, ccj-alpha/beta, gh-q/gh-r, gxf-and, fxg-or, tv-uu, an rv-counter, ...; the
definitions are in FAMILIES below, and ``--list`` prints them), plus bounded deadlines with Spot's
``F[lo..hi]``/``G[lo..hi]``, random formulas with a ``G F`` conjunct added, and up to 1000 safety
clauses. Over finite traces ``G F p`` and ``F G p`` both say "p at the last step", so the GF/FG
families have tiny automata: a slow compile there is the compiler's cost, not the language's.

For each family and n (until ``--max-n``):

* ours: ``ltlshield.compile(text)`` (the formula's node where the grammar cannot read its text
  yet: column ``in``), median of ``--repeats`` runs, in a forked child that is killed after
  ``--timeout`` seconds per run (and held to ``--memory-gb``), so a hang never stops the run. A
  first run under a second counts as warm-up. A family stops once ours fails twice in a row.
  The peer is held to ``--mona-timeout`` and the same memory (MONA runs out of memory on some
  chains of a few dozen nexts: ``timeout``/``memory`` in its columns).
* the peer: ltlf2dfa's MONA program for the same formula (``gen ms``: ltlf2dfa's parse and program
  text) and MONA's run on it (``mona ms``: ``mona -q -u -w``, process start included), medians,
  via tests/peer.py. ``ratio`` is ours / MONA's run, ``ratio+gen`` ours / (gen + MONA).
* states: both minimal complete DFAs over non-empty traces (the peer's recomputed without the
  empty trace); ``agree``: the same language (exact product search, letter by letter up to 8
  atoms, over cubes beyond) and the same count.

Run:  python benchmarks/bench_hard.py [--families gh-r,ccj-alpha] [--max-n N] [--timeout S]
          [--repeats K] [--json OUT] [--smoke] [--list]
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import random
import resource
import shutil
import signal
import statistics
import subprocess
import sys
import time
import traceback
from collections.abc import Callable, Iterator, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))  # the repository's tests/ helpers

import ltlshield
from ltlshield import parse
from ltlshield.printer import to_string
from ltlshield.syntax import (
    TRUE,
    And,
    Atom,
    BoundedFinally,
    BoundedGlobally,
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
    Until,
    WeakUntil,
)
from tests.peer import (
    MonaOutOfMemory,
    PeerDFA,
    first_disagreement,
    first_disagreement_cubes,
    letters_of,
    peer_names,
    peer_states_nonempty,
    peer_states_nonempty_cubes,
    read_mona,
    run_mona,
    to_peer,
)

#: Up to this many atoms the agreement check lists every letter; beyond, it works over cubes.
LETTER_CHECK_ATOMS = 8

# ---------------------------------------------------------------------------------------------
# Families


def p(i: int) -> Atom:
    return Atom(f"p{i}")


def q(i: int) -> Atom:
    return Atom(f"q{i}")


def conj(fs: Sequence[Formula]) -> Formula:
    return fs[0] if len(fs) == 1 else And(tuple(fs))


def disj(fs: Sequence[Formula]) -> Formula:
    return fs[0] if len(fs) == 1 else Or(tuple(fs))


def gf(f: Formula) -> Formula:
    return Globally(Finally(f))


def fg(f: Formula) -> Formula:
    return Finally(Globally(f))


def nexts(f: Formula, k: int, *, strong: bool = False) -> Formula:
    """``X X ... X f`` (``k`` nexts, weak or strong) as a chain of next nodes."""
    for _ in range(k):
        f = StrongNext(f) if strong else Next(f)
    return f


def left_nest(op: Callable[[Formula, Formula], Formula], fs: Sequence[Formula]) -> Formula:
    out = fs[0]
    for f in fs[1:]:
        out = op(out, f)
    return out


def right_nest(op: Callable[[Formula, Formula], Formula], fs: Sequence[Formula]) -> Formula:
    out = fs[-1]
    for f in reversed(fs[:-1]):
        out = op(f, out)
    return out


def ccj_alpha(n: int) -> Formula:
    def chain(x: Callable[[int], Atom]) -> Formula:
        out: Formula = Finally(x(n))
        for i in range(n - 1, 0, -1):
            out = Finally(And((x(i), out)))
        return out

    return And((chain(p), chain(q)))


def ccj_beta(n: int) -> Formula:
    def run(x: Atom) -> Formula:  # x & X!(x & X!(x ...)): x at n steps in a row
        out: Formula = x
        for _ in range(n - 1):
            out = And((x, StrongNext(out)))
        return Finally(out)

    return And((run(Atom("p")), run(Atom("q"))))


def ccj_beta_prime(n: int) -> Formula:
    def run(x: Atom) -> Formula:  # x & X!x & X!X!x & ...
        return Finally(conj([nexts(x, k, strong=True) for k in range(n)]))

    return And((run(Atom("p")), run(Atom("q"))))


def gh_q(n: int) -> Formula:
    return conj([Or((Finally(p(i)), Globally(p(i + 1)))) for i in range(1, n + 1)])


def gh_r(n: int) -> Formula:
    return conj([Or((gf(p(i)), fg(p(i + 1)))) for i in range(1, n + 1)])


def gf_implies(n: int) -> Formula:
    left = conj([gf(p(i)) for i in range(1, n + 1)])
    right = conj([gf(q(i)) for i in range(1, n + 1)])
    return Implies(left, right)


def gf_equiv(n: int) -> Formula:
    return Equiv(conj([gf(p(i)) for i in range(1, n + 1)]), gf(Atom("z")))


def gxf_and(n: int) -> Formula:
    out: Formula = p(n)
    for i in range(n - 1, -1, -1):
        out = And((p(i), Next(Finally(out))))
    return Globally(out)


def fxg_or(n: int) -> Formula:
    out: Formula = p(n)
    for i in range(n - 1, -1, -1):
        out = Or((p(i), StrongNext(Globally(out))))
    return Finally(out)


def tv_uu(n: int) -> Formula:
    out: Formula = Until(p(n - 1), p(n))
    for i in range(n - 2, 0, -1):
        out = Until(p(i), And((p(i + 1), out)))
    return Globally(Implies(p(1), out))


def rv_counter(n: int) -> Formula:
    """An n-bit binary counter with carry (after Rozier and Vardi's counter formulas): ``m``
    marks the first bit of each block of ``n`` steps, ``b`` is the bit (least significant first),
    ``c`` the carry into it; the counter starts at 0 and each block is the previous one plus 1.
    Weak nexts throughout, so every prefix of the counting trace is accepted."""
    m, b, c = Atom("m"), Atom("b"), Atom("c")
    marker = [m, Globally(Implies(m, nexts(m, n)))]
    marker += [Globally(Implies(m, nexts(Not(m), k))) for k in range(1, n)]
    zero = [nexts(Not(b), k) for k in range(n)]
    flip = Or((And((b, Not(c))), And((Not(b), c))))  # b xor c: the bit one block later
    add = [
        Globally(Implies(m, c)),
        Globally(Implies(flip, nexts(b, n))),
        Globally(Implies(Not(flip), nexts(Not(b), n))),
        Globally(Implies(And((b, c)), Next(Or((m, c))))),
        Globally(Implies(Not(And((b, c))), Next(Or((m, Not(c)))))),
    ]
    return conj(marker + zero + add)


def nth_last(n: int) -> Formula:
    """``a`` holds exactly n steps before the last: ``F(a & X!^n (!X! true))``. The classic
    exponential DFA (2^n states for both tools: the last n+1 values of ``a`` must be kept)."""
    return Finally(And((Atom("a"), nexts(Not(StrongNext(TRUE)), n, strong=True))))


def x_copy(n: int) -> Formula:
    """Nested nexts over a window of 2n steps, in the spirit of Kupferman and Rosenberg's kr-n:
    after each marker ``s`` the next n values of ``b`` repeat in the n steps after them,
    ``G(s -> AND_i (X^i b <-> X^(n+i) b))``."""
    s, b = Atom("s"), Atom("b")
    same = [Equiv(nexts(b, i), nexts(b, n + i)) for i in range(1, n + 1)]
    return Globally(Implies(s, conj(same)))


def deadline(n: int) -> Formula:
    """``G(req -> F[0..n!] ack)``: every request is acknowledged within n steps, before the end."""
    return Globally(Implies(Atom("req"), BoundedFinally(Atom("ack"), 0, n, True)))


def deadline_x(n: int) -> Formula:
    """:func:`deadline` spelled out with strong nexts, ``G(req -> (ack | X!(ack | X!(...))))``,
    as a formula without bounded operators would write it."""
    ack: Formula = Atom("ack")
    out = ack
    for _ in range(n):
        out = Or((ack, StrongNext(out)))
    return Globally(Implies(Atom("req"), out))


def window(n: int) -> Formula:
    """``F[n..n+3] p & G[0..n] q``."""
    return And((BoundedFinally(Atom("p"), n, n + 3), BoundedGlobally(Atom("q"), 0, n)))


def safety(n: int) -> Formula:
    """``G !p1 & ... & G !pn``: n safety clauses, as a shield with n rules would hold them."""
    return conj([Globally(Not(p(i))) for i in range(1, n + 1)])


_RANDOM_UNARY: tuple[Callable[[Formula], Formula], ...] = (
    Not,
    Next,
    StrongNext,
    Finally,
    Globally,
)
_RANDOM_BINARY: tuple[Callable[[Formula, Formula], Formula], ...] = (
    Implies,
    Until,
    WeakUntil,
    Release,
    lambda x, y: And((x, y)),
    lambda x, y: Or((x, y)),
)


def _random_tree(rng: random.Random, size: int, atoms: Sequence[Atom]) -> Formula:
    if size == 1:
        return rng.choice(atoms)
    if size == 2 or rng.random() < 0.3:
        return rng.choice(_RANDOM_UNARY)(_random_tree(rng, size - 1, atoms))
    k = rng.randint(1, size - 2)
    left = _random_tree(rng, k, atoms)
    return rng.choice(_RANDOM_BINARY)(left, _random_tree(rng, size - 1 - k, atoms))


def random_base(n: int) -> Formula:
    """Random formula number n (seeded by n): 12 to 18 nodes over 5 to 7 of p1 .. p7, each atom
    used at least once."""
    rng = random.Random(1000 + n)
    atoms = [p(i) for i in range(1, rng.randint(5, 7) + 1)]
    while True:
        f = _random_tree(rng, rng.randint(12, 18), atoms)
        if f.atoms() == frozenset(atoms):
            return f


def random_gf(n: int) -> Formula:
    """:func:`random_base` with a conjunct over two fresh atoms: ``(F G p10 -> G F p11)`` for
    odd n, ``G F p10 & G F p11`` for even n."""
    extra = Implies(fg(p(10)), gf(p(11))) if n % 2 else And((gf(p(10)), gf(p(11))))
    return And((random_base(n), extra))


Maker = Callable[[int], Formula]


@dataclass(frozen=True)
class Family:
    name: str
    shape: str  # the published form, for --list and the report
    make: Maker
    max_n: int
    start: int = 1
    geometric: bool = False  # n = 1, 2, 5, 10, 20, 50, ... instead of start, start+1, ...
    scaling: bool = True  # whether two failures in a row end the family (not for random ones)
    smoke: tuple[int, ...] = (1, 2)

    def ns(self, max_n: int | None = None) -> list[int]:
        top = self.max_n if max_n is None else max_n
        if not self.geometric:
            return list(range(self.start, top + 1))
        out: list[int] = []
        k = 0
        while True:
            n = (1, 2, 5)[k % 3] * 10 ** (k // 3)
            if n > top:
                return out
            if n >= self.start:
                out.append(n)
            k += 1


def each(op: Callable[[Formula], Formula], join: Callable[[Sequence[Formula]], Formula]) -> Maker:
    """``n -> join(op(p1), ..., op(pn))``."""
    return lambda n: join([op(p(i)) for i in range(1, n + 1)])


def nest(op: Callable[[Formula, Formula], Formula], side: str) -> Maker:
    """``n -> (((p1 op p2) op p3) ... op pn)`` (left) or ``p1 op (p2 op (... op pn))`` (right)."""
    nester = left_nest if side == "left" else right_nest
    return lambda n: nester(op, [p(i) for i in range(1, n + 1)])


_LIST = [
    Family("and-f", "F p1 & F p2 & ... & F pn", each(Finally, conj), 12),
    Family("or-g", "G p1 | G p2 | ... | G pn", each(Globally, disj), 12),
    Family("and-gf", "GF p1 & ... & GF pn", each(gf, conj), 12),
    Family("or-gf", "GF p1 | ... | GF pn", each(gf, disj), 12),
    Family("and-fg", "FG p1 & ... & FG pn", each(fg, conj), 12),
    Family("or-fg", "FG p1 | ... | FG pn", each(fg, disj), 12),
    Family("u-left", "(((p1 U p2) U p3) ... U pn)", nest(Until, "left"), 12, 2, smoke=(2, 3)),
    Family("u-right", "p1 U (p2 U (... U pn))", nest(Until, "right"), 12, 2, smoke=(2, 3)),
    Family("r-left", "(((p1 R p2) R p3) ... R pn)", nest(Release, "left"), 12, 2, smoke=(2, 3)),
    Family("r-right", "p1 R (p2 R (... R pn))", nest(Release, "right"), 12, 2, smoke=(2, 3)),
    Family("ccj-alpha", "F(p1 & F(p2 & ... F pn)) & F(q1 & F(q2 & ... F qn))", ccj_alpha, 10),
    Family("ccj-beta", "F(p & X!(p & X!(p ...))) & F(q & X!(q ...)), n each", ccj_beta, 12),
    Family("ccj-beta-prime", "F(p & X!p & X!X!p ...) & F(q & X!q ...), n each", ccj_beta_prime, 12),
    Family("gh-q", "(F p1 | G p2) & (F p2 | G p3) & ... & (F pn | G p(n+1))", gh_q, 10),
    Family("gh-r", "(GF p1 | FG p2) & (GF p2 | FG p3) & ... & (GF pn | FG p(n+1))", gh_r, 10),
    Family("gf-implies", "(GF p1 & ... & GF pn) -> (GF q1 & ... & GF qn)", gf_implies, 10),
    Family("gf-equiv", "(GF p1 & ... & GF pn) <-> GF z", gf_equiv, 10),
    Family("gxf-and", "G(p0 & X F(p1 & X F(p2 & ... X F pn)))", gxf_and, 10),
    Family("fxg-or", "F(p0 | X! G(p1 | X! G(p2 | ... X! G pn)))", fxg_or, 10),
    Family(
        "tv-uu", "G(p1 -> (p1 U (p2 & (p2 U (... (p(n-1) U pn))))))", tv_uu, 10, 2, smoke=(2, 3)
    ),
    Family("rv-counter", "n-bit counter with carry (m marker, b bit, c carry)", rv_counter, 8),
    Family("nth-last", "F(a & X!^n !X! true): a exactly n steps before the end", nth_last, 10),
    Family("x-copy", "G(s -> AND_i (X^i b <-> X^(n+i) b)), i = 1..n", x_copy, 8),
    Family("deadline", "G(req -> F[0..n!] ack)", deadline, 200, geometric=True),
    Family(
        "deadline-x",
        "G(req -> (ack | X!(ack | X!(... ack)))), n X!",
        deadline_x,
        200,
        geometric=True,
    ),
    Family("window", "F[n..n+3] p & G[0..n] q", window, 200, geometric=True),
    Family("rand", "random formula n: 12-18 nodes, 5-7 atoms", random_base, 12, scaling=False),
    Family(
        "rand-gf",
        "rand n & (FG p10 -> GF p11) (n odd) / GF p10 & GF p11 (even)",
        random_gf,
        12,
        scaling=False,
    ),
    Family("safety", "G !p1 & G !p2 & ... & G !pn", safety, 1000, geometric=True, smoke=(1, 5)),
]
FAMILIES: dict[str, Family] = {f.name: f for f in _LIST}

# ---------------------------------------------------------------------------------------------
# Measuring


@dataclass
class Row:
    family: str
    n: int
    formula: str
    atoms: int
    input: str  # "text": compile(text); "node": the grammar cannot read the text yet
    ours_ms: float | None = None  # None: see ours_status
    ours_runs: int = 0
    ours_status: str = "ok"  # ok, timeout, memory, error: ...
    gen_ms: float | None = None
    mona_ms: float | None = None
    peer_status: str = "ok"
    ours_states: int | None = None
    peer_states: int | None = None
    agree: bool | None = None  # None: not compared (a side failed, or the check ran too long)
    check: str = ""  # letters, cubes, or why there was no check
    witness: list[list[str]] | None = None  # a shortest word where the languages differ
    notes: list[str] = field(default_factory=list)

    @property
    def ratio(self) -> float | None:
        if self.ours_ms is None or not self.mona_ms:
            return None
        return self.ours_ms / self.mona_ms

    @property
    def ratio_gen(self) -> float | None:
        if self.ours_ms is None or self.mona_ms is None or self.gen_ms is None:
            return None
        return self.ours_ms / (self.gen_ms + self.mona_ms)

    def to_json(self) -> dict[str, Any]:
        return {**asdict(self), "ratio": self.ratio, "ratio_gen": self.ratio_gen}


class _Alarm(Exception):
    pass


def _on_alarm(signum: int, frame: Any) -> None:
    raise _Alarm


def _with_alarm(fn: Callable[[], Any], seconds: float) -> Any:
    """``fn()``, interrupted after ``seconds`` (``_Alarm``)."""
    old = signal.signal(signal.SIGALRM, _on_alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        return fn()
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


def _one_line(text: str, limit: int = 120) -> str:
    return " ".join(text.split())[:limit]


def _generate(parser: Any, base: Any, peer_text: str) -> str:
    """ltlf2dfa's MONA program; its parser recurses once per level of nesting (a chain of a
    couple of hundred nexts passes Python's default limit), so the limit is raised meanwhile."""
    old = sys.getrecursionlimit()
    sys.setrecursionlimit(max(old, 20_000))
    try:
        return base.MonaProgram(parser(peer_text)).mona_program()
    finally:
        sys.setrecursionlimit(old)


def measure_peer(
    peer_text: str, parser: Any, base: Any, args: argparse.Namespace, row: Row
) -> PeerDFA | None:
    """The peer's automaton; fills the row's gen/MONA medians (or its peer_status)."""
    gens: list[float] = []
    monas: list[float] = []
    peer = None
    spent = 0.0
    while len(monas) < args.repeats and (not monas or spent < args.budget):
        try:
            t0 = time.perf_counter()
            program = _with_alarm(lambda: _generate(parser, base, peer_text), args.mona_timeout)
            t1 = time.perf_counter()
            memory = int(args.memory_gb * 2**30) if args.memory_gb else None
            out = run_mona(program, args.mona_timeout, memory_bytes=memory)
            t2 = time.perf_counter()
        except (_Alarm, subprocess.TimeoutExpired, MonaOutOfMemory) as err:
            if monas:  # a later repeat failed: keep what the earlier ones measured
                break
            row.peer_status = "memory" if isinstance(err, MonaOutOfMemory) else "timeout"
            return None
        except subprocess.CalledProcessError as err:
            row.peer_status = f"error: MONA exit {err.returncode}: {_one_line(err.stdout or '')}"
            return None
        except Exception as err:  # e.g. ltlf2dfa's recursion
            row.peer_status = f"error: {type(err).__name__}: {_one_line(str(err))}"
            return None
        gens.append(t1 - t0)
        monas.append(t2 - t1)
        spent += t2 - t0
        if peer is None:
            peer = read_mona(out)
    row.gen_ms = statistics.median(gens) * 1000
    row.mona_ms = statistics.median(monas) * 1000
    return peer


def _child(
    conn: Any, subject: str | Formula, f: Formula, peer: PeerDFA | None, args: argparse.Namespace
) -> None:
    """In the forked child: compile (timed runs, one message each), then compare with the peer."""
    try:
        if args.memory_gb:
            limit = int(args.memory_gb * 2**30)
            resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
        t0 = time.perf_counter()
        ours = ltlshield.compile(subject)
        first = time.perf_counter() - t0
        samples = [] if first < args.warmup_s else [first]
        spent = first
        conn.send(("run", first))
        while len(samples) < args.repeats and (not samples or spent < args.budget):
            t0 = time.perf_counter()
            ltlshield.compile(subject)
            dt = time.perf_counter() - t0
            samples.append(dt)
            spent += dt
            conn.send(("run", dt))
        conn.send(("compiled", statistics.median(samples), len(samples), ours.num_states))
        if peer is None:
            return
        names = peer_names(sorted(f.atoms(), key=str))
        if len(ours.atoms) <= LETTER_CHECK_ATOMS:
            how = "letters"
            letters = letters_of(ours.atoms, names)
            peer_states = peer_states_nonempty(peer, [x for _, _, x in letters])
            word = first_disagreement(ours, peer, letters)
        else:
            how = "cubes"
            peer_states = peer_states_nonempty_cubes(ours, peer, names)
            word = first_disagreement_cubes(ours, peer, names)
        witness = None if word is None else [sorted(map(str, e)) for e in word]
        conn.send(("checked", how, peer_states, word is None, witness))
    except MemoryError:
        conn.send(("failed", "memory"))
    except BaseException as err:
        conn.send(("failed", f"error: {type(err).__name__}: {_one_line(str(err))}"))
        traceback.print_exc(file=sys.stderr)
    finally:
        conn.close()


def measure_ours(
    subject: str | Formula, f: Formula, peer: PeerDFA | None, args: argparse.Namespace, row: Row
) -> None:
    """Our compile in a forked child (killed after ``--timeout`` s per run), then the check."""
    ctx = multiprocessing.get_context("fork")
    recv, send = ctx.Pipe(duplex=False)
    proc = ctx.Process(target=_child, args=(send, subject, f, peer, args), daemon=True)
    proc.start()
    send.close()
    try:
        while True:
            wait = args.check_timeout if row.ours_states is not None else args.timeout
            if not recv.poll(wait):
                if row.ours_states is None:
                    row.ours_status = "timeout"
                else:
                    row.check = f"check ran past {args.check_timeout:g} s"
                return
            try:
                msg = recv.recv()
            except EOFError:  # the child died without a word (killed for memory, say)
                if row.ours_states is None:
                    row.ours_status = f"died (exit {proc.exitcode})"
                elif not row.check:
                    row.check = "the check died"
                return
            kind = msg[0]
            if kind == "compiled":
                _, median_s, runs, states = msg
                row.ours_ms, row.ours_runs, row.ours_states = median_s * 1000, runs, states
                if peer is None:
                    row.check = "no peer automaton"
                    return
            elif kind == "checked":
                _, row.check, row.peer_states, same_language, row.witness = msg
                row.agree = same_language and row.peer_states == row.ours_states
                return
            elif kind == "failed":
                if row.ours_states is None:
                    row.ours_status = msg[1]
                else:
                    row.check = f"check failed: {msg[1]}"
                return
    finally:
        if proc.is_alive():
            proc.kill()
        proc.join()
        recv.close()


def subject_of(f: Formula) -> tuple[str | Formula, str]:
    """What ``compile`` is given: the formula's text when it parses back to the same formula,
    else the node itself (bounded operators, until the grammar reads them)."""
    text = to_string(f)
    try:
        same = parse(text) == f
    except Exception:
        same = False
    return (text, "text") if same else (f, "node")


def measure(family: Family, n: int, parser: Any, base: Any, args: argparse.Namespace) -> Row:
    f = family.make(n)
    subject, kind = subject_of(f)
    text = to_string(f)
    row = Row(family=family.name, n=n, formula=text, atoms=len(f.atoms()), input=kind)
    names = peer_names(sorted(f.atoms(), key=str))
    peer = measure_peer(to_peer(f, names), parser, base, args, row)
    measure_ours(subject, f, peer, args, row)
    return row


def run_families(
    wanted: Sequence[Family], parser: Any, base: Any, args: argparse.Namespace
) -> Iterator[Row]:
    for family in wanted:
        failures = 0
        for n in family.smoke if args.smoke else family.ns(args.max_n):
            row = measure(family, n, parser, base, args)
            failures = failures + 1 if row.ours_ms is None else 0
            stop = family.scaling and failures >= 2
            if stop:
                row.notes.append("family stopped: ours failed twice in a row")
            yield row
            if stop:
                break


# ---------------------------------------------------------------------------------------------
# Report


def _ms(x: float | None, status: str) -> str:
    if x is not None:
        return f"{x:.1f}" if x >= 10 else f"{x:.2f}"
    return {"timeout": "timeout", "memory": "memory"}.get(status, "error")


def _ratio(x: float | None) -> str:
    return "" if x is None else f"{x:.1f}x" if x >= 10 else f"{x:.2f}x"


def _agree(r: Row) -> str:
    if r.agree is None:
        return "-"
    return "yes" if r.agree else "NO"


HEAD = (
    f"{'family':<14} {'n':>4} {'ap':>4} {'in':<4} {'ours ms':>9} {'gen ms':>8} {'mona ms':>8}"
    f" {'ratio':>9} {'ratio+gen':>9} {'ours st':>7} {'peer st':>7} {'agree':>5}"
)


def format_row(r: Row) -> str:
    line = (
        f"{r.family:<14} {r.n:>4} {r.atoms:>4} {r.input:<4} {_ms(r.ours_ms, r.ours_status):>9}"
        f" {_ms(r.gen_ms, r.peer_status):>8} {_ms(r.mona_ms, r.peer_status):>8}"
        f" {_ratio(r.ratio):>9} {_ratio(r.ratio_gen):>9}"
        f" {'' if r.ours_states is None else r.ours_states:>7}"
        f" {'' if r.peer_states is None else r.peer_states:>7} {_agree(r):>5}"
    )
    extra = [s for s in (r.ours_status, r.peer_status) if s not in ("ok", "timeout", "memory")]
    if r.check and r.check not in ("letters", "cubes"):
        extra.append(r.check)
    if r.witness is not None:
        extra.append(f"differ on {r.witness}")
    extra += r.notes
    return line + ("  " + "; ".join(extra) if extra else "")


def summarise(rows: Sequence[Row], args: argparse.Namespace) -> dict[str, dict[str, Any]]:
    out: dict[str, dict[str, Any]] = {}
    for name in dict.fromkeys(r.family for r in rows):
        fam = [r for r in rows if r.family == name]
        done = [r for r in fam if r.ours_ms is not None]
        # a failed run of ours counts as the timeout: a lower bound on its ratio
        bounds = [
            ((r.ours_ms if r.ours_ms is not None else args.timeout * 1000) / r.mona_ms, r)
            for r in fam
            if r.mona_ms
        ]
        worst_ratio, worst = max(bounds, key=lambda b: b[0]) if bounds else (None, None)
        out[name] = {
            "rows": len(fam),
            "worst_ratio": worst_ratio,
            "worst_ratio_is_lower_bound": worst is not None and worst.ours_ms is None,
            "worst_n": None if worst is None else worst.n,
            "largest_n_finished": max((r.n for r in done), default=None),
            "ours_failures": sum(r.ours_ms is None for r in fam),
            "peer_failures": sum(r.mona_ms is None for r in fam),
            "agree": sum(r.agree is True for r in fam),
            "disagree": sum(r.agree is False for r in fam),
            "compared": sum(r.agree is not None for r in fam),
        }
    return out


def print_summary(summary: dict[str, dict[str, Any]]) -> None:
    print()
    print(
        f"{'family':<14} {'worst ratio':>12} {'at n':>5} {'largest n done':>15}"
        f" {'ours failed':>12} {'peer failed':>12} {'agree':>9}"
    )
    for name, s in summary.items():
        worst = "" if s["worst_ratio"] is None else _ratio(s["worst_ratio"])
        if s["worst_ratio_is_lower_bound"] and worst:
            worst = ">" + worst
        largest = "-" if s["largest_n_finished"] is None else s["largest_n_finished"]
        at = "-" if s["worst_n"] is None else s["worst_n"]
        agree = f"{s['agree']}/{s['compared']}"
        print(
            f"{name:<14} {worst:>12} {at:>5} {largest:>15} {s['ours_failures']:>12}"
            f" {s['peer_failures']:>12} {agree:>9}"
        )


def tree_state() -> str:
    """The commit of the working tree the compiler comes from, and whether ltlshield/ differs."""
    root = Path(ltlshield.__file__).resolve().parent.parent
    try:
        head = subprocess.run(
            ["git", "-C", str(root), "rev-parse", "--short", "HEAD"],
            capture_output=True,
            text=True,
            check=True,
            timeout=10,
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "-C", str(root), "status", "--porcelain", "--", "ltlshield"],
            capture_output=True,
            text=True,
            check=True,
            timeout=10,
        ).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return str(root)
    return f"{head}" + (" with uncommitted changes in ltlshield/" if dirty else "")


def arg_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--families", help="comma-separated subset (default: all; see --list)")
    ap.add_argument("--max-n", type=int, help="largest n of every family (default: its own)")
    ap.add_argument("--timeout", type=float, default=30.0, help="seconds per compile of ours")
    ap.add_argument("--mona-timeout", type=float, default=60.0, help="seconds per peer run")
    ap.add_argument("--check-timeout", type=float, default=60.0, help="seconds for the check")
    ap.add_argument("--repeats", type=int, default=3, help="timed runs per measurement (median)")
    ap.add_argument("--budget", type=float, default=5.0, help="stop repeating after this long")
    ap.add_argument("--warmup-s", type=float, default=1.0, help="a first run under this: warm-up")
    ap.add_argument(
        "--memory-gb", type=float, default=6.0, help="address space of ours and MONA (0: none)"
    )
    ap.add_argument("--json", metavar="OUT", help="also write the rows and summary as JSON")
    ap.add_argument("--smoke", action="store_true", help="tiny n only, one run each (seconds)")
    ap.add_argument("--list", action="store_true", help="print the families and exit")
    return ap


def main(argv: Sequence[str] | None = None) -> int:
    ap = arg_parser()
    args = ap.parse_args(argv)
    if args.list:
        for fam in FAMILIES.values():
            print(f"{fam.name:<14} n = {fam.ns()[0]}..{fam.max_n}  {fam.shape}")
        return 0
    if args.smoke:
        args.repeats, args.timeout = 1, min(args.timeout, 10.0)
    if args.repeats < 1 or args.timeout <= 0 or args.mona_timeout <= 0:
        ap.error("--repeats >= 1, --timeout > 0, --mona-timeout > 0")
    names = list(FAMILIES) if not args.families else [x.strip() for x in args.families.split(",")]
    unknown = [x for x in names if x not in FAMILIES]
    if unknown:
        ap.error(f"unknown families {unknown}; choose from {list(FAMILIES)}")
    try:
        from ltlf2dfa import base
        from ltlf2dfa.parser.ltlf import LTLfParser
    except ImportError as err:
        print(f"bench_hard: ltlf2dfa is not installed ({err})", file=sys.stderr)
        return 2
    if shutil.which("mona") is None:
        print("bench_hard: mona is not on PATH", file=sys.stderr)
        return 2
    parser = LTLfParser()
    ltlshield.compile("G (a -> F b) & (c U d)")  # imports and the grammar, before any fork
    tree = tree_state()
    print(f"# ltlshield at {tree}; ratio = ours / MONA's run (under 1: ours is faster)")
    print(HEAD)
    print("-" * len(HEAD))
    rows: list[Row] = []
    for row in run_families([FAMILIES[x] for x in names], parser, base, args):
        rows.append(row)
        print(format_row(row), flush=True)
    summary = summarise(rows, args)
    print_summary(summary)
    if args.json:
        payload = {
            "tree": tree,
            "settings": {
                k: getattr(args, k)
                for k in ("families", "max_n", "timeout", "mona_timeout", "repeats", "smoke")
            },
            "rows": [r.to_json() for r in rows],
            "summary": summary,
        }
        Path(args.json).write_text(json.dumps(payload, indent=2) + "\n", encoding="utf-8")
    return 1 if any(r.agree is False for r in rows) else 0


if __name__ == "__main__":
    sys.exit(main())
