"""The ``ltlshield`` command line.

``ltlshield check FORMULA`` prints the canonical formula, its family, temporal class,
satisfiability, validity and automaton size; ``--trace`` runs a trace; ``--dot``, ``--hoa`` and
``--json`` write machine formats; ``--spec FILE`` checks a spec file (each formula, then the set,
and, if the file has an ``# environment:`` line, that every robot, node and task id exists).

Exit status: 0 the check passes; 1 a formula is unsatisfiable, the spec inconsistent, an id
outside the spec's environment or the trace violates; 2 usage or syntax error. Diagnostics go to
stderr; no traceback reaches the user.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from typing import Any, TextIO

from ltlshield.automaton import Automaton, compile
from ltlshield.classify import classify
from ltlshield.consistency import check_spec
from ltlshield.console import quiet_broken_pipe
from ltlshield.errors import (
    AutomatonTooLargeError,
    CompileTimeoutError,
    FormulaSyntaxError,
    LTLShieldError,
    SpecError,
    TraceError,
)
from ltlshield.events import parse_trace
from ltlshield.normal import canonical_text
from ltlshield.parse import parse
from ltlshield.spec import read_spec

__all__ = ["main"]

EXIT_OK, EXIT_FAIL, EXIT_USAGE = 0, 1, 2


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> Any:  # usage errors: exit 2 with a short hint
        self.print_usage(sys.stderr)
        raise _Usage(f"{self.prog}: error: {message}")


class _Usage(Exception):
    pass


def _state_budget(text: str) -> int:
    """``--max-states``: an int of at least 1 (a usage error otherwise, never an internal one)."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an integer >= 1, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected an integer >= 1, got {value}")
    return value


def _seconds(text: str) -> float:
    """``--timeout``: a number of seconds above 0."""
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not 0 < value < float("inf"):
        raise argparse.ArgumentTypeError(f"expected a number of seconds > 0, got {text!r}")
    return value


def _build_parser() -> argparse.ArgumentParser:
    from ltlshield import __version__

    parser = _Parser(
        prog="ltlshield",
        description="Check LTL formulas over finite traces (LTLf) and the automata enforcing them.",
    )
    parser.add_argument("--version", action="version", version=f"ltlshield {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    check = sub.add_parser(
        "check",
        help="check a formula or a spec file",
        description="Check a formula (or every formula of a spec file and their consistency).",
        epilog="Example: ltlshield check 'G !visit(r3,n12)' --trace 'visit(r1,n2); visit(r3,n12)'",
    )
    check.add_argument("formula", nargs="?", help="the formula; '-' reads it from stdin")
    check.add_argument("--spec", metavar="FILE", help="check a spec file (one formula per line)")
    check.add_argument(
        "--trace",
        metavar="TRACE",
        help="events separated by ';', atoms by ',' (e.g. 'a; a,b; ; c'); print verdicts per step",
    )
    check.add_argument(
        "--concurrent",
        action="store_true",
        help="with --spec: let several atoms hold at one step (default: one atom per step)",
    )
    check.add_argument(
        "--max-states",
        type=_state_budget,
        default=200_000,
        metavar="N",
        help="give up when an automaton needs more than N states (default 200000)",
    )
    check.add_argument(
        "--timeout",
        type=_seconds,
        default=60.0,
        metavar="S",
        help="give up when compiling one formula takes more than S seconds (default 60)",
    )
    fmt = check.add_mutually_exclusive_group()
    fmt.add_argument("--json", action="store_true", help="print a JSON object")
    fmt.add_argument("--dot", action="store_true", help="print the automaton as Graphviz DOT")
    fmt.add_argument("--hoa", action="store_true", help="print the automaton in HOA format")
    return parser


@quiet_broken_pipe
def main(argv: Sequence[str] | None = None, *, stdin: TextIO | None = None) -> int:
    """Run the command line; returns the exit status."""
    parser = _build_parser()
    try:
        args = parser.parse_args(argv)
        if args.command is None:
            parser.print_help(sys.stderr)
            return EXIT_USAGE
        return _check(args, stdin or sys.stdin)
    except _Usage as err:
        print(err, file=sys.stderr)
        return EXIT_USAGE
    except SystemExit as err:  # --help / --version
        return int(err.code or 0)
    except (
        FormulaSyntaxError,
        SpecError,
        TraceError,
        AutomatonTooLargeError,
        CompileTimeoutError,
    ) as err:
        print(f"ltlshield: {err}", file=sys.stderr)
        return EXIT_USAGE
    except LTLShieldError as err:
        print(f"ltlshield: {err}", file=sys.stderr)
        return EXIT_FAIL
    except RecursionError:
        print("ltlshield: the formula nests too deeply to process; split it", file=sys.stderr)
        return EXIT_USAGE
    except MemoryError:
        print("ltlshield: out of memory (the automaton is too large)", file=sys.stderr)
        return EXIT_FAIL
    except KeyboardInterrupt:
        print("ltlshield: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        raise  # the reader went away: quiet_broken_pipe ends the command silently
    except Exception as err:
        print(f"ltlshield: internal error: {type(err).__name__}: {err}", file=sys.stderr)
        print("please report this with the command you ran", file=sys.stderr)
        return EXIT_USAGE


def _check(args: argparse.Namespace, stdin: TextIO) -> int:
    if args.spec and args.formula:
        raise _Usage("ltlshield check: give a FORMULA or --spec FILE, not both")
    if args.spec:
        return _check_spec(args, stdin)
    if args.formula is None:
        raise _Usage("ltlshield check: missing FORMULA (or --spec FILE); '-' reads stdin")
    text = stdin.read() if args.formula == "-" else args.formula
    formula = parse(text)
    dfa = compile(formula, max_states=args.max_states, timeout=args.timeout)
    if args.dot:
        sys.stdout.write(dfa.to_dot())
    elif args.hoa:
        sys.stdout.write(dfa.to_hoa())
    info = classify(dfa)
    report: dict[str, Any] = {
        "formula": canonical_text(formula),
        "family": info.family,
        "class": info.temporal_class,
        "satisfiable": info.satisfiable,
        "valid": info.valid,
        "states": info.states,
        "atoms": [str(a) for a in dfa.atoms],
    }
    status = EXIT_OK if info.satisfiable else EXIT_FAIL
    if args.trace is not None:
        rows, accepted = _run_trace(dfa, args.trace)
        report["trace"] = rows
        report["accepted"] = accepted
        status = EXIT_OK if accepted else EXIT_FAIL
    if args.json:
        print(json.dumps(report, indent=2))
    elif not (args.dot or args.hoa):
        _print_report(report)
    return status


def _run_trace(dfa: Automaton, text: str) -> tuple[list[dict[str, Any]], bool]:
    events = parse_trace(text)
    rows = []
    state = dfa.initial
    for i, ev in enumerate(events, start=1):
        state = dfa.step(state, ev)
        rows.append(
            {
                "step": i,
                "event": sorted(str(a) for a in ev),
                "state": state,
                "verdict": dfa.verdict(state).value,
            }
        )
    return rows, dfa.accepting[state]


def _yes(flag: bool) -> str:
    return "yes" if flag else "no"


def _print_report(report: dict[str, Any]) -> None:
    print(f"formula      {report['formula']}")
    print(f"family       {report['family']}")
    print(f"class        {report['class']}")
    print(f"satisfiable  {_yes(report['satisfiable'])}")
    print(f"valid        {_yes(report['valid'])}")
    print(f"states       {report['states']}")
    if "trace" in report:
        print()
        width = max([5] + [len(", ".join(r["event"])) for r in report["trace"]])
        print(f"step  {'event':<{width}}  state  verdict")
        for r in report["trace"]:
            ev = ", ".join(r["event"]) or "(none)"
            print(f"{r['step']:<4}  {ev:<{width}}  {r['state']:<5}  {r['verdict']}")
        print(f"\ntrace {'accepted' if report['accepted'] else 'rejected'}")


def _check_spec(args: argparse.Namespace, stdin: TextIO) -> int:
    if args.dot or args.hoa:
        raise _Usage("ltlshield check: --dot and --hoa take one FORMULA, not --spec")
    source = "<stdin>" if args.spec == "-" else args.spec
    spec = read_spec(text=stdin.read(), source=source) if args.spec == "-" else read_spec(source)
    entries, environment = spec.entries, spec.environment
    rows: list[dict[str, Any]] = []
    status = EXIT_OK
    for e in entries:
        info = classify(compile(e.formula, max_states=args.max_states, timeout=args.timeout))
        outside = environment.ids_outside(e.formula) if environment else ()
        rows.append(
            {
                "name": e.name,
                "line": e.line,
                "formula": canonical_text(e.formula),
                "family": info.family,
                "class": info.temporal_class,
                "satisfiable": info.satisfiable,
                "valid": info.valid,
                "states": info.states,
                "ids_outside": list(outside),
            }
        )
        if not info.satisfiable or outside:
            status = EXIT_FAIL
    result = check_spec(entries, exclusive=not args.concurrent, max_states=args.max_states)
    if not result.consistent:
        status = EXIT_FAIL
    report: dict[str, Any] = {
        "spec": args.spec,
        "environment": environment.to_dict() if environment else None,
        "clauses": rows,
        "consistent": result.consistent,
        "conflict": [str(c) for c in result.conflict],
        "reason": result.reason,
    }
    if args.trace is not None:
        from ltlshield.shield import Shield  # numpy, only for a spec's trace

        shield = Shield(entries)
        steps = []
        for i, ev in enumerate(parse_trace(args.trace), start=1):
            res = shield.step(ev)
            steps.append(
                {"step": i, "event": sorted(str(a) for a in ev), "violated": list(res.violated)}
            )
        verdicts = {str(k): v.value for k, v in shield.verdicts().items()}
        report["trace"] = steps
        report["verdicts"] = verdicts
        report["accepted"] = all(v.satisfied for v in shield.verdicts().values())
        if not report["accepted"]:
            status = EXIT_FAIL
    if args.json:
        print(json.dumps(report, indent=2))
        return status
    width = max([4] + [len(r["name"]) for r in rows])
    print(f"{'name':<{width}}  {'family':<10}  {'class':<16}  sat  states  formula")
    for r in rows:
        print(
            f"{r['name']:<{width}}  {r['family']:<10}  {r['class']:<16}  "
            f"{_yes(r['satisfiable']):<3}  {r['states']:<6}  {r['formula']}"
        )
    print()
    if environment:
        sizes = environment
        print(
            f"environment: {sizes.num_agents} robots, {sizes.num_tasks} tasks, "
            f"{sizes.num_depots} depots (nodes 0..{sizes.num_nodes - 1})"
        )
        for r in rows:
            for problem in r["ids_outside"]:
                print(f"  {source}:{r['line']}: {r['name']}: {problem}")
    if result.consistent:
        print(f"consistent: {len(rows)} clauses can hold together ({result.reason})")
    else:
        print(f"INCONSISTENT: {result.reason}")
        print(f"  conflicting clauses: {', '.join(map(str, result.conflict))}")
    if args.trace is not None:
        print()
        for row in report["trace"]:
            viol = ", ".join(map(str, row["violated"]))
            shown = ", ".join(row["event"]) or "(none)"
            print(f"step {row['step']}: {shown}" + (f"  VIOLATES {viol}" if viol else ""))
        for name, verdict in report["verdicts"].items():
            print(f"  {name}: {verdict}")
        print(f"\ntrace {'satisfies' if report['accepted'] else 'does not satisfy'} the spec")
    return status
