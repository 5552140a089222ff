"""Hard formula families, scaled up: ltlshield's compile time against ltlf2dfa + MONA's.

Parameterised families from the LTL literature (and-f, or-g, and-gf, or-fg, u-left/u-right,
r-left/r-right, ccj-alpha/beta, gh-q/gh-r, gxf-and, fxg-or, tv-uu, an rv-counter, ...; the
definitions are in ``benchmarks/hard_families.py``, and ``--list`` prints them), plus bounded
deadlines with Spot's ``F[lo..hi]``/``G[lo..hi]``, random formulas with a ``G F`` conjunct added,
and up to 1000 safety clauses. Over finite traces ``G F p`` and ``F G p`` both say "p at the last
step", so the GF/FG families have tiny automata: a slow compile there is the compiler's cost, not
the language's.

For each family and n (until ``--max-n``):

* ours: ``ltlshield.compile(text)`` (the formula's node where the text nests deeper than the
  parser reads, as deadline-x does from n = 100: column ``in``), median of ``--repeats`` runs, in
  a forked child that is killed after ``--timeout`` seconds per run (and held to
  ``--memory-gb``), so a hang never stops the run. A first run under a second counts as warm-up.
  A family stops once ours fails twice in a row. The peer is held to ``--mona-timeout`` and the
  same memory (MONA runs out of memory on some chains of a few dozen nexts: ``timeout``/``memory``
  in its columns).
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
import resource
import shutil
import statistics
import subprocess
import sys
import time
import traceback
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))  # the repository's tests/ helpers
sys.path.insert(0, str(Path(__file__).resolve().parent))  # hard_families, timing, however run

from hard_families import FAMILIES, Family
from timing import RunTimeout, alarm, another_run

import ltlshield
from ltlshield import parse
from ltlshield.printer import to_string
from ltlshield.syntax import Atom, Formula
from tests.peer import (
    MonaOutOfMemory,
    PeerDFA,
    mona_program,
    peer_names,
    read_mona,
    run_mona,
    to_peer,
)
from tests.peer_compare import compare

#: Up to this many atoms the agreement check lists every letter; beyond, it works over cubes.
LETTER_CHECK_ATOMS = 8

# ---------------------------------------------------------------------------------------------
# Measuring


@dataclass
class Row:
    family: str
    n: int
    formula: str
    atoms: int
    input: str  # "text": compile(text); "node": compile(node), the text nests too deep to parse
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


def _one_line(text: str, limit: int = 120) -> str:
    return " ".join(text.split())[:limit]


def measure_peer(
    peer_text: str, parser: Any, base: Any, args: argparse.Namespace, row: Row
) -> PeerDFA | None:
    """The peer's automaton; fills the row's gen/MONA medians (or its peer_status)."""
    gens: list[float] = []
    monas: list[float] = []
    peer = None
    spent = 0.0
    while another_run(len(monas), args.repeats, spent, args.budget):
        try:
            t0 = time.perf_counter()
            with alarm(args.mona_timeout):
                program = mona_program(parser, base, peer_text)
            t1 = time.perf_counter()
            memory = int(args.memory_gb * 2**30) if args.memory_gb else None
            out = run_mona(program, args.mona_timeout, memory_bytes=memory)
            t2 = time.perf_counter()
        except (RunTimeout, subprocess.TimeoutExpired, MonaOutOfMemory) as err:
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
    conn: Any,
    subject: str | Formula,
    names: Mapping[Atom, str],
    peer: PeerDFA | None,
    args: argparse.Namespace,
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
        while another_run(len(samples), args.repeats, spent, args.budget):
            t0 = time.perf_counter()
            ltlshield.compile(subject)
            dt = time.perf_counter() - t0
            samples.append(dt)
            spent += dt
            conn.send(("run", dt))
        conn.send(("compiled", statistics.median(samples), len(samples), ours.num_states))
        if peer is None:
            return
        cubes = len(ours.atoms) > LETTER_CHECK_ATOMS
        how = "cubes" if cubes else "letters"
        peer_states, word = compare(ours, peer, names, cubes=cubes)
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
    subject: str | Formula,
    names: Mapping[Atom, str],
    peer: PeerDFA | None,
    args: argparse.Namespace,
    row: Row,
) -> None:
    """Our compile in a forked child (killed after ``--timeout`` s per run), then the check."""
    ctx = multiprocessing.get_context("fork")
    recv, send = ctx.Pipe(duplex=False)
    proc = ctx.Process(target=_child, args=(send, subject, names, peer, args), daemon=True)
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


def subject_of(f: Formula, text: str) -> tuple[str | Formula, str]:
    """What ``compile`` is given: the formula's text when it parses back to the same formula,
    else the node itself (a text that nests deeper than the parser reads)."""
    try:
        same = parse(text) == f
    except Exception:
        same = False
    return (text, "text") if same else (f, "node")


def measure(family: Family, n: int, parser: Any, base: Any, args: argparse.Namespace) -> Row:
    f = family.make(n)
    text = to_string(f)
    subject, kind = subject_of(f, text)
    row = Row(family=family.name, n=n, formula=text, atoms=len(f.atoms()), input=kind)
    names = peer_names(sorted(f.atoms(), key=str))
    peer = measure_peer(to_peer(f, names), parser, base, args, row)
    measure_ours(subject, names, peer, args, row)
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
