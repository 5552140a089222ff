"""The ``nl2ltl`` command line: ``nl2ltl translate``.

    nl2ltl translate --agents 36 --tasks 100 --depots 6 "Robot 3 must never enter task 12."
    nl2ltl translate --agents 36 --tasks 100 --depots 6 --json "..."
    nl2ltl translate --agents 36 --tasks 100 --depots 6 --reading "..."
    robosched gen --tier 1 --seed 1 -o inst.json
    nl2ltl translate --instance inst.json --confirm -o rules.ltl "..."
    robosched run --tier 1 --spec rules.ltl

The environment (how many robots, tasks and depots: a task's node id depends on the number of
depots) is given by the three sizes or by an instance file (``--instance``, the JSON that
``robosched gen`` writes: its ``num_agents``, ``num_tasks`` and ``num_depots``, or the lengths of
its robot, task and depot lists).

``--confirm`` asks the operator to accept or reject each proposed clause (the human in the loop
of the paper) and writes the accepted ones as a spec file that ``ltlshield check --spec`` and
``robosched run --spec`` read. The file records the environment, so that ``robosched run``
refuses it for instances of other sizes, where its node ids would name other places.

The message is read as a whole (:func:`nl2ltl.discourse.read_message`). The statements that
gave no clause are listed with the reason ("not translated:", after the clauses; on standard
error with ``--json``), and so are the corrections applied ("corrections:"); ``--confirm``
shows them before it asks about the clauses. ``--reading`` prints all of it as one JSON object
(``clauses``, ``sources``, ``skipped``, ``corrections``, ``errors``); ``--json`` still prints
the plain list of clause objects. A statement the translator refuses (an id the environment
lacks) is named on standard error, the others are still shown (and offered), and the exit
status is 2.

When the shipped translator is unsure of a command (its ``confidence`` is below
``nl2ltl.translate.UNSURE_BELOW``), a note on standard error asks for a second look: a rule it
missed has no clause to reject. Exit status: 0 ok, 1 nothing accepted, 2 usage or input error
(a statement that could not be read included).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, TextIO

from ltlshield.console import quiet_broken_pipe

if TYPE_CHECKING:
    from nl2ltl.discourse import Reading
    from nl2ltl.schema import Environment

# The clause schema and the translators are imported by the command that needs them, so that
# `nl2ltl --help` and a usage error answer at once.

__all__ = ["main"]


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="nl2ltl", description="Operators' rules in English to LTL.")
    sub = p.add_subparsers(dest="command", required=True)
    t = sub.add_parser("translate", help="translate a command into clauses")
    t.add_argument("text", help="the command ('-' reads standard input)")
    t.add_argument("--agents", type=int, help="number of robots")
    t.add_argument("--tasks", type=int, help="number of tasks")
    t.add_argument("--depots", type=int, help="number of depots")
    t.add_argument("--instance", help="the sizes of an instance file of 'robosched gen'")
    t.add_argument(
        "--translator",
        default="default",
        help="default, rules, tagger:PATH, encoder:FOLDER, mix:A+B, hf:PATH",
    )
    t.add_argument("--json", action="store_true", help="print the clause objects as JSON")
    t.add_argument(
        "--reading",
        action="store_true",
        help="print the whole reading as JSON: clauses, their statements, the statements "
        "that gave none and why, corrections and errors",
    )
    t.add_argument("--confirm", action="store_true", help="accept or reject each clause")
    t.add_argument("-o", "--output", default=None, help="spec file for the accepted clauses")
    return p


def _ask(prompt: str, read: Callable[[], str], write: Callable[[str], object]) -> bool:
    while True:
        write(prompt)
        answer = read().strip().lower()
        if answer in ("y", "yes"):
            return True
        if answer in ("n", "no", ""):
            return False
        write("please answer y or n\n")


class _UsageError(ValueError):
    """The command line is inconsistent; the message says what to give instead."""


def _environment(args: argparse.Namespace) -> Environment:
    """The sizes from ``--agents/--tasks/--depots`` or ``--instance`` (one way)."""
    from nl2ltl.schema import Environment

    sizes = {"--agents": args.agents, "--tasks": args.tasks, "--depots": args.depots}
    given = [name for name, value in sizes.items() if value is not None]
    if args.instance:
        if given:
            raise _UsageError(f"--instance sets the sizes: drop {', '.join(given)}")
        return Environment(**_instance_sizes(args.instance))
    if len(given) < len(sizes):
        missing = ", ".join(name for name in sizes if name not in given)
        raise _UsageError(f"give the environment: {missing} (or --instance FILE)")
    return Environment(num_agents=args.agents, num_tasks=args.tasks, num_depots=args.depots)


#: An instance file's size fields, and the list each size is the length of when it is absent.
_SIZES = {
    "num_agents": "robot_species",
    "num_tasks": "task_positions",
    "num_depots": "depot_positions",
}


def _instance_sizes(path: str | Path) -> dict[str, int]:
    """The numbers of robots, tasks and depots of an instance file (the JSON of ``robosched
    gen``): its ``num_agents``, ``num_tasks`` and ``num_depots``, or else the lengths of its
    ``robot_species``, ``task_positions`` and ``depot_positions`` lists.

    Raises:
        OSError: the file cannot be read.
        ValueError: it is not JSON, or not an object with those sizes.
    """
    p = Path(path)
    try:
        data = json.loads(p.read_text(encoding="utf-8"))
    except json.JSONDecodeError as err:
        raise ValueError(f"{p}: not an instance file (not JSON: {err})") from None
    if not isinstance(data, dict):
        raise ValueError(f"{p}: not an instance file (a JSON object of 'robosched gen')")
    out = {}
    for size, items in _SIZES.items():
        value = data.get(size)
        if value is None and isinstance(data.get(items), list):
            value = len(data[items])
        if isinstance(value, bool) or not isinstance(value, int):
            raise ValueError(
                f"{p}: an instance file needs {size} (a count) or its {items} list; "
                "write one with 'robosched gen'"
            )
        out[size] = value
    return out


def _translate(args: argparse.Namespace) -> int:
    if args.reading and args.confirm:
        raise _UsageError("--reading prints the reading; with --confirm, use --json")
    env = _environment(args)  # a usage error first, before the translator loads

    from nl2ltl.discourse import read_message
    from nl2ltl.schema import clause_in_words, clause_to_ltl
    from nl2ltl.translate import get_translator

    text = sys.stdin.read() if args.text == "-" else args.text
    reading = read_message(text, env, translator=get_translator(args.translator))
    clauses = list(reading.clauses)
    status = 2 if reading.errors else 0
    if args.reading:
        print(json.dumps(reading.to_dict(), indent=1))
        _errors(reading)
        _second_look(reading.confidence)
        return status
    if args.json and not args.confirm:
        print(json.dumps(clauses, indent=1))
        _notes(reading, sys.stderr)
        _errors(reading)
        _second_look(reading.confidence)
        return status
    if not clauses and not reading.errors:
        print("no constraint found in the text", file=sys.stderr)
    for i, c in enumerate(clauses, 1):
        print(f"{i}. {clause_in_words(c, env)}\n   {clause_to_ltl(c)}")
    _notes(reading, sys.stdout)
    _errors(reading)
    _second_look(reading.confidence)
    if not args.confirm:
        if args.output:
            _write(args.output, clauses, text, env)
        return status
    accepted = []
    for i, c in enumerate(clauses, 1):
        if _ask(f"accept clause {i}? [y/N] ", sys.stdin.readline, sys.stderr.write):
            accepted.append(c)
    out = args.output or "accepted.ltl"
    if not accepted:
        print("nothing accepted; no file written", file=sys.stderr)
        return status or 1
    _write(out, accepted, text, env)
    if args.json:
        print(json.dumps(accepted, indent=1))
    return status


def _notes(reading: Reading, stream: TextIO) -> None:
    """The statements that gave no clause, with the reason, and the corrections applied."""
    if reading.skipped:
        print("not translated:", file=stream)
        for k in reading.skipped:
            print(f"  {k.statement}: {k.reason.words}", file=stream)
    if reading.corrections:
        print("corrections:", file=stream)
        for c in reading.corrections:
            targets = ", ".join(str(t.number) for t in c.targets)
            s = "s" if len(c.targets) > 1 else ""
            print(f"  {c.statement}: {c.action} statement{s} {targets}: {c.detail}", file=stream)


def _errors(reading: Reading) -> None:
    """Each statement the translator refused, on standard error (the others were read)."""
    for e in reading.errors:
        print(f"nl2ltl translate: {e.error}", file=sys.stderr)
    if reading.errors and len(reading.statements) > len(reading.errors):
        print("nl2ltl translate: the other statements were read; fix the statement(s) above "
              "and translate again", file=sys.stderr)  # fmt: skip


def _second_look(confidence: float | None) -> None:
    """Warn (standard error) when a tagger translator is unsure of its reading."""
    from nl2ltl.translate import UNSURE_BELOW

    if confidence is not None and confidence < UNSURE_BELOW:
        shown = math.floor(confidence * 100) / 100  # rounded down: 0.4996 is not "0.50 < 0.5"
        print(
            f"note: the translator is unsure of this command (confidence {shown:.2f} < "
            f"{UNSURE_BELOW}): re-read it, a rule may be missing or the wrong way round",
            file=sys.stderr,
        )


def _write(path: str, clauses: Sequence[dict], text: str, env: Environment) -> None:
    from ltlshield.spec import format_spec
    from nl2ltl.schema import clause_to_ltl

    header = "accepted by the operator from: " + " ".join(text.split())[:200]
    body = format_spec([clause_to_ltl(c) for c in clauses], header=header, environment=env)
    Path(path).write_text(body, encoding="utf-8")
    print(f"wrote {path}: {len(clauses)} clauses (ltlshield check --spec {path})", file=sys.stderr)


@quiet_broken_pipe
def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit status."""
    parser = _parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:
        return int(exc.code or 0)
    from nl2ltl.schema import NL2LTLError

    try:
        return _translate(args)
    except BrokenPipeError:
        raise  # the reader went away: quiet_broken_pipe ends the command silently
    except (NL2LTLError, ValueError, OSError, ImportError) as err:
        print(f"nl2ltl {args.command}: {err}", file=sys.stderr)
        return 2
