"""Compile time and automaton size, ltlshield against ltlf2dfa + MONA, on three formula families.

Families:

* ``dwyer``: Dwyer, Avrunin and Corbett's specification patterns (absence, existence, bounded
  existence, universality, precedence, response, chains) in the global, "before r", "after q",
  "between q and r" and "after q until r" scopes, written in ltlshield's syntax. Over finite
  traces the patterns read as in LTLf (``X[!]`` where the pattern's next means "a later step").
* ``random``: seeded random formulas of 10 to 20 nodes over four atoms, every operator.
* ``conj``: ``F p1 & ... & F pn`` for n = 2 .. 8 (its minimal DFA has 2^n states).

For each formula: ltlshield's ``compile(text)`` (median of ``--repeats`` runs after one warm-up);
the peer's user-facing path ``LTLfParser()(text).to_dfa()`` (parser built once; fewer repeats when
a run is slow, and a per-run ``--peer-timeout``); and the peer's raw path (its MONA program, MONA
run on a private file, its output read) for reference. Both state counts are those of the minimal
complete DFA over non-empty traces: the peer's language may contain the empty trace, so its count is
recomputed without it. ``agree`` means the same language over non-empty traces (exact product
check) and the same count.

The peer's ``to_dfa()`` writes a fixed file inside its package, so run one instance at a time.

Run:  python benchmarks/bench_compile.py [--repeats N] [--seed S] [--json OUT] [--profile K]
"""

from __future__ import annotations

import argparse
import cProfile
import io
import json
import math
import pstats
import random
import shutil
import statistics
import sys
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))  # the repository's tests/ helpers
sys.path.insert(0, str(Path(__file__).resolve().parent))  # timing, however it is run

from timing import RunTimeout, alarm, another_run

import ltlshield
from ltlshield import parse
from ltlshield.automaton import Automaton
from ltlshield.printer import to_string
from ltlshield.syntax import (
    FALSE,
    TRUE,
    And,
    Atom,
    Finally,
    Formula,
    Or,
)
from tests.operators import BINARY, UNARY
from tests.peer import PeerDFA, mona_program, peer_names, read_mona, run_mona, to_peer
from tests.peer_compare import first_disagreement, letters_of, peer_states_nonempty

GOAL_RATIO = 10.0

# ---------------------------------------------------------------------------------------------
# Families

DWYER: list[tuple[str, str]] = [
    ("absence/global", "G !p"),
    ("absence/before", "F r -> (!p U r)"),
    ("absence/after", "G (q -> G !p)"),
    ("absence/between", "G ((q & !r & F r) -> (!p U r))"),
    ("absence/after-until", "G ((q & !r) -> (!p W r))"),
    ("existence/global", "F p"),
    ("existence/before", "!r W (p & !r)"),
    ("existence/after", "G !q | F (q & F p)"),
    ("existence/between", "G ((q & !r) -> (!r W (p & !r)))"),
    ("existence/after-until", "G ((q & !r) -> (!r U (p & !r)))"),
    ("bounded-existence/global", "!p W (p W (!p W (p W G !p)))"),
    ("universality/global", "G p"),
    ("universality/before", "F r -> (p U r)"),
    ("universality/after", "G (q -> G p)"),
    ("universality/between", "G ((q & !r & F r) -> (p U r))"),
    ("universality/after-until", "G ((q & !r) -> (p W r))"),
    ("precedence/global", "!p W s"),
    ("precedence/before", "F r -> (!p U (s | r))"),
    ("precedence/after", "G !q | F (q & (!p W s))"),
    ("precedence/between", "G ((q & !r & F r) -> (!p U (s | r)))"),
    ("precedence/after-until", "G ((q & !r) -> (!p W (s | r)))"),
    ("response/global", "G (p -> F s)"),
    ("response/before", "F r -> ((p -> (!r U (s & !r))) U r)"),
    ("response/after", "G (q -> G (p -> F s))"),
    ("response/between", "G ((q & !r & F r) -> ((p -> (!r U (s & !r))) U r))"),
    ("response/after-until", "G ((q & !r) -> ((p -> (!r U (s & !r))) W r))"),
    ("precedence-chain/global", "F p -> (!p U (s & !p & X[!] (!p U t)))"),
    ("response-chain/global", "G (p -> F (s & X[!] F t))"),
]

_BINARY_OPS: tuple[Callable[[Formula, Formula], Formula], ...] = (
    *BINARY,
    lambda a, b: And((a, b)),
    lambda a, b: Or((a, b)),
)


def random_formula(rng: random.Random, size: int, atoms: Sequence[str]) -> Formula:
    """A random formula of exactly ``size`` nodes; leaves are atoms, now and then a constant."""
    if size == 1:
        if rng.random() < 0.05:
            return rng.choice((TRUE, FALSE))
        return Atom(rng.choice(atoms))
    shapes = (
        ["unary"] + (["binary", "binary"] if size >= 3 else []) + (["nary"] if size >= 4 else [])
    )
    shape = rng.choice(shapes)
    if shape == "unary":
        return rng.choice(UNARY)(random_formula(rng, size - 1, atoms))
    if shape == "binary":
        k = rng.randint(1, size - 2)
        left, right = random_formula(rng, k, atoms), random_formula(rng, size - 1 - k, atoms)
        return rng.choice(_BINARY_OPS)(left, right)
    cuts = sorted(rng.sample(range(1, size - 1), 2))  # three operands, sizes summing to size - 1
    parts = (cuts[0], cuts[1] - cuts[0], size - 1 - cuts[1])
    cls = rng.choice((And, Or))
    return cls(tuple(random_formula(rng, k, atoms) for k in parts))


def families(seed: int, count: int, max_conj: int) -> dict[str, list[tuple[str, Formula]]]:
    rng = random.Random(seed)
    rand = []
    for i in range(count):
        size = rng.randint(10, 20)
        f = random_formula(rng, size, ("p", "q", "r", "s"))
        assert f.size() == size
        rand.append((f"random/{i}", f))
    conj: list[tuple[str, Formula]] = [
        (f"conj/{n}", And(tuple(Finally(Atom(f"p{i}")) for i in range(1, n + 1))))
        for n in range(2, max_conj + 1)
    ]
    return {
        "dwyer": [(name, parse(text)) for name, text in DWYER],
        "random": rand,
        "conj": conj,
    }


# ---------------------------------------------------------------------------------------------
# The peer (its helpers, shared with the peer test, are in tests/peer.py)


def same_language(ours: Automaton, peer: PeerDFA, names: Mapping[Atom, str]) -> bool:
    """Whether both accept the same non-empty words (search of the product automaton)."""
    return first_disagreement(ours, peer, letters_of(ours.atoms, names)) is None


# ---------------------------------------------------------------------------------------------
# Timing


def median_time(
    fn: Callable[[], object], repeats: int, *, budget_s: float = math.inf, timeout_s: float = 0
) -> tuple[float, int]:
    """Median seconds over up to ``repeats`` runs (fewer once ``budget_s`` is spent).

    With ``timeout_s`` each run is interrupted after that many seconds (``RunTimeout``).
    """
    samples: list[float] = []
    spent = 0.0
    while another_run(len(samples), repeats, spent, budget_s):
        with alarm(timeout_s):
            t0 = time.perf_counter()
            fn()
            dt = time.perf_counter() - t0
        samples.append(dt)
        spent += dt
    return statistics.median(samples), len(samples)


@dataclass
class Row:
    family: str
    name: str
    formula: str
    peer_formula: str
    atoms: int
    ours_ms: float
    peer_ms: float | None  # None: timed out
    peer_runs: int
    mona_ms: float
    ours_states: int
    peer_states: int
    agree: bool

    @property
    def ratio(self) -> float | None:
        return None if self.peer_ms is None else self.peer_ms / self.ours_ms


def measure(
    family: str, name: str, f: Formula, parser: Any, base: Any, args: argparse.Namespace
) -> Row:
    text = to_string(f)
    ltlshield.compile(text)  # warm-up
    ours_s, _ = median_time(lambda: ltlshield.compile(text), args.repeats)
    ours = ltlshield.compile(text)
    names = peer_names(ours.atoms)
    peer_text = to_peer(f, names)

    def raw() -> PeerDFA:
        return read_mona(run_mona(mona_program(parser, base, peer_text), args.peer_timeout))

    mona_s, _ = median_time(raw, args.repeats, budget_s=args.peer_budget)
    peer = raw()
    letters = [
        frozenset(names[a] for i, a in enumerate(ours.atoms) if bits >> i & 1)
        for bits in range(1 << len(ours.atoms))
    ]
    peer_states = peer_states_nonempty(peer, letters)
    agree = peer_states == ours.num_states and same_language(ours, peer, names)
    peer_ms: float | None
    try:
        peer_s, runs = median_time(
            lambda: parser(peer_text).to_dfa(),
            args.repeats,
            budget_s=args.peer_budget,
            timeout_s=args.peer_timeout,
        )
        peer_ms = peer_s * 1000
    except RunTimeout:
        peer_ms, runs = None, 0
    return Row(
        family=family,
        name=name,
        formula=text,
        peer_formula=peer_text,
        atoms=len(ours.atoms),
        ours_ms=ours_s * 1000,
        peer_ms=peer_ms,
        peer_runs=runs,
        mona_ms=mona_s * 1000,
        ours_states=ours.num_states,
        peer_states=peer_states,
        agree=agree,
    )


# ---------------------------------------------------------------------------------------------
# Report


def _fmt_ms(ms: float | None, timeout_s: float) -> str:
    return f">{timeout_s * 1000:.0f}" if ms is None else f"{ms:.2f}"


def summarise(rows: Sequence[Row], timeout_s: float) -> dict[str, dict[str, Any]]:
    out: dict[str, dict[str, Any]] = {}
    for family in dict.fromkeys(r.family for r in rows):
        fam = [r for r in rows if r.family == family]
        # a timed-out peer run counts with the timeout as its time (a lower bound on the ratio)
        ratios = [
            (r.peer_ms if r.peer_ms is not None else timeout_s * 1000) / r.ours_ms for r in fam
        ]
        raw = [r.mona_ms / r.ours_ms for r in fam]
        out[family] = {
            "formulas": len(fam),
            "median_ratio_to_dfa": statistics.median(ratios),
            "min_ratio_to_dfa": min(ratios),
            "median_ratio_mona_raw": statistics.median(raw),
            "median_ours_ms": statistics.median(r.ours_ms for r in fam),
            "median_peer_ms": statistics.median(
                r.peer_ms if r.peer_ms is not None else timeout_s * 1000 for r in fam
            ),
            "peer_timeouts": sum(r.peer_ms is None for r in fam),
            "agree": sum(r.agree for r in fam),
            "meets_goal": statistics.median(ratios) >= GOAL_RATIO,
        }
    return out


def print_report(
    rows: Sequence[Row], summary: Mapping[str, Mapping[str, Any]], timeout_s: float
) -> None:
    head = (
        f"{'family':<7} {'name':<27} {'ap':>2} {'ours ms':>9} {'to_dfa ms':>10} {'mona ms':>8}"
        f" {'ratio':>8} {'ours st':>7} {'peer st':>7} {'agree':>5}  formula"
    )
    print(head)
    print("-" * len(head))
    for r in rows:
        ratio = "" if r.ratio is None else f"{r.ratio:.1f}x"
        if r.ratio is None:
            ratio = f">{timeout_s * 1000 / r.ours_ms:.0f}x"
        text = r.formula if len(r.formula) <= 60 else r.formula[:57] + "..."
        print(
            f"{r.family:<7} {r.name:<27} {r.atoms:>2} {r.ours_ms:>9.3f}"
            f" {_fmt_ms(r.peer_ms, timeout_s):>10} {r.mona_ms:>8.2f} {ratio:>8}"
            f" {r.ours_states:>7} {r.peer_states:>7} {'yes' if r.agree else 'NO':>5}  {text}"
        )
    print()
    print(
        f"{'family':<7} {'n':>3} {'median to_dfa/ours':>19} {'min':>8} {'median raw-MONA/ours':>21}"
        f" {'ours ms (med)':>14} {'to_dfa ms (med)':>16} {'agree':>6}  goal {GOAL_RATIO:.0f}x"
    )
    for family, s in summary.items():
        print(
            f"{family:<7} {s['formulas']:>3} {s['median_ratio_to_dfa']:>18.1f}x"
            f" {s['min_ratio_to_dfa']:>7.1f}x {s['median_ratio_mona_raw']:>20.2f}x"
            f" {s['median_ours_ms']:>14.3f} {s['median_peer_ms']:>16.2f}"
            f" {s['agree']:>3}/{s['formulas']:<2}  {'met' if s['meets_goal'] else 'NOT met'}"
        )


def profile_ours(rows: Sequence[Row], k: int) -> str:
    """cProfile of ltlshield's compile on the ``k`` formulas it takes longest on."""
    slow = sorted(rows, key=lambda r: r.ours_ms, reverse=True)[:k]
    prof = cProfile.Profile()
    prof.enable()
    for r in slow:
        for _ in range(3):
            ltlshield.compile(r.formula)
    prof.disable()
    buf = io.StringIO()
    buf.write("profiled: " + ", ".join(r.name for r in slow) + "\n")
    pstats.Stats(prof, stream=buf).sort_stats("tottime").print_stats(18)
    return buf.getvalue()


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5, help="runs per measurement (median)")
    ap.add_argument("--seed", type=int, default=0, help="seed of the random family")
    ap.add_argument("--json", metavar="OUT", help="also write the rows and summary as JSON")
    ap.add_argument("--random-count", type=int, default=30, help="formulas in the random family")
    ap.add_argument("--max-conj", type=int, default=8, help="largest n of F p1 & ... & F pn")
    ap.add_argument(
        "--peer-timeout", type=float, default=60.0, help="seconds before a peer run is abandoned"
    )
    ap.add_argument(
        "--peer-budget", type=float, default=5.0, help="stop repeating a peer run after this long"
    )
    ap.add_argument("--families", default="dwyer,random,conj", help="comma-separated subset")
    ap.add_argument("--profile", type=int, default=0, metavar="K", help="profile our K slowest")
    args = ap.parse_args(argv)
    if args.repeats < 1 or args.random_count < 0 or args.max_conj < 2 or args.peer_timeout <= 0:
        ap.error("--repeats >= 1, --random-count >= 0, --max-conj >= 2, --peer-timeout > 0")
    try:
        from ltlf2dfa import base
        from ltlf2dfa.parser.ltlf import LTLfParser
    except ImportError as err:
        print(f"bench_compile: ltlf2dfa is not installed ({err})", file=sys.stderr)
        return 2
    if shutil.which("mona") is None:
        print("bench_compile: mona is not on PATH", file=sys.stderr)
        return 2
    wanted = [f.strip() for f in args.families.split(",") if f.strip()]
    all_families = families(args.seed, args.random_count, args.max_conj)
    unknown = set(wanted) - set(all_families)
    if unknown:
        ap.error(f"unknown families {sorted(unknown)}; choose from {sorted(all_families)}")
    parser = LTLfParser()
    rows: list[Row] = []
    for family in wanted:
        for name, f in all_families[family]:
            rows.append(measure(family, name, f, parser, base, args))
            print(f"  {name}: done", file=sys.stderr, flush=True)
    summary = summarise(rows, args.peer_timeout)
    print_report(rows, summary, args.peer_timeout)
    profile = profile_ours(rows, args.profile) if args.profile else None
    if profile:
        print()
        print(profile)
    if args.json:
        payload = {
            "settings": {
                k: getattr(args, k)
                for k in ("repeats", "seed", "random_count", "max_conj", "peer_timeout")
            },
            "rows": [{**r.__dict__, "ratio": r.ratio} for r in rows],
            "summary": summary,
        }
        Path(args.json).write_text(json.dumps(payload, indent=2) + "\n", encoding="utf-8")
    return 0 if all(r.agree for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
