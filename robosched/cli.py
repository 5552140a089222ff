"""The ``robosched`` command line: ``gen``, ``run``, ``bench`` and ``render``.

Exit status: 0 ok, 2 usage or input error (a message on stderr, never a traceback), 130 after
Ctrl-C and 143 (128 + SIGTERM) after SIGTERM; ``run`` and ``bench`` stop at either one as they
are, report what finished and write its JSON (``"interrupted": true``) or results.

    robosched gen --seed 437485271 --tier 4 --ltl -o inst.json
    robosched run --tier 4 --ltl --method greedy --json out.json
    robosched run --benchmark evaluation_benchmarks.json --ltl --method greedy
    robosched bench --tables III --methods greedy ga --seeds 3 --budget-scale 0.05 --out runs/b
    robosched render --tier 1 --ltl -o schedule.png --gif run.gif
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ltlshield.console import quiet_broken_pipe
from ltlshield.errors import LTLShieldError
from robosched.console import (
    LINE_INTERVAL,
    Progress,
    exit_status,
    sigterm_interrupts,
    stop_reason,
)
from robosched.errors import RoboschedError

if TYPE_CHECKING:  # each command imports what it runs, so that --help answers at once
    from robosched.sim import EpisodeResult
    from robosched.sources import Source

__all__ = ["main"]

#: The keys of robosched.generate.TIERS, named here so the parser needs no generator.
_TIER_NAMES = ("1", "2", "3", "4", "stress")


class _UsageError(Exception):
    pass


class _Parser(argparse.ArgumentParser):
    """A parser whose description may be written only when its help is shown (``describe``):
    listing the methods imports them all, which no other use of the parser needs."""

    def __init__(self, *args: Any, describe: Callable[[], str] | None = None, **kw: Any) -> None:
        super().__init__(*args, **kw)
        self._describe = describe

    def format_help(self) -> str:
        if self._describe is not None:
            self.description, self._describe = self._describe(), None
        return super().format_help()


def _parser() -> argparse.ArgumentParser:
    p = _Parser(
        prog="robosched",
        description="The ALIS-WC multi-robot logistics simulator: instances, runs, pictures.",
    )
    sub = p.add_subparsers(dest="command", required=True)

    g = sub.add_parser("gen", help="write an instance (JSON) drawn by the paper's generator")
    g.add_argument("--seed", type=int, required=True, help="instance seed")
    g.add_argument("--tier", choices=_TIER_NAMES, help="tier sizes (default: training ranges)")
    g.add_argument(
        "--ltl",
        action="store_true",
        help="attach a clause set (the tier's counts; without --tier, sized by the tasks)",
    )
    g.add_argument("-o", "--output", required=True, help="file to write ('-' for stdout)")

    r = sub.add_parser(
        "run",
        help="run methods on instances and print the paper's table",
        describe=_describe_methods,
    )
    _add_source(r)
    r.add_argument(
        "--method",
        action="append",
        default=None,
        help="method to run (repeat to compare several; default greedy)",
    )
    _add_plugin(r)
    r.add_argument("--instances", type=int, default=None, help="use the first K instances")
    r.add_argument(
        "--seed", type=int, default=None, help="decision-order seed (default: per instance)"
    )
    r.add_argument(
        "--budget", type=float, default=None, help="seconds per instance (search methods)"
    )
    r.add_argument(
        "--checkpoint",
        default=None,
        help="for --method aliswc: a checkpoint of your own (NAME.safetensors + NAME.json; "
        "default: the one shipped in the package; aliswc-hinted keeps its own)",
    )
    r.add_argument("--json", dest="json_out", help="write the summary JSON here")
    r.add_argument("--quiet", action="store_true", help="no progress bar or lines")
    _add_progress_every(r)

    b = sub.add_parser(
        "bench",
        help="the paper's Tables III-V for every method: results, tables and a plot",
        description=(
            "Runs every method on the 30 tier seeds of each table (resumable: finished jobs "
            "are kept in DIR/results.jsonl and skipped next time), then writes the tables "
            "to DIR/results.md and the plot to DIR/makespan.png. DIR is --out, by default "
            "runs/bench in the current directory; the tracked docs change only with "
            "--update-docs."
        ),
    )
    b.add_argument("--tables", nargs="+", default=["III", "IV", "V"], help="III, IV and/or V")
    b.add_argument(
        "--methods",
        nargs="+",
        default=None,
        help="methods (default: every registered method but random, and the lower bound)",
    )
    _add_plugin(b)
    b.add_argument("--seeds", type=int, default=30, help="first N tier seeds (default 30)")
    b.add_argument(
        "--budget-scale",
        type=float,
        default=1.0,
        help="multiply the paper's 30/60/120/240 s budgets (default 1: the paper's)",
    )
    b.add_argument("--workers", type=int, default=1, help="parallel processes (default 1)")
    where = b.add_mutually_exclusive_group()
    where.add_argument(
        "--out",
        metavar="DIR",
        default=None,
        help="folder of the results, tables and plot (default runs/bench)",
    )
    where.add_argument(
        "--update-docs",
        action="store_true",
        help="use this checkout's tracked files instead: docs/bench/results.jsonl, the bench "
        "section of docs/results.md and docs/bench_makespan.png",
    )
    b.add_argument("--report-only", action="store_true", help="run nothing; rewrite the report")
    b.add_argument("--quiet", action="store_true", help="no progress bar or lines")
    _add_progress_every(b)

    v = sub.add_parser("render", help="draw an instance and its schedule (PNG, optional GIF)")
    _add_source(v)
    v.add_argument("--index", type=int, default=0, help="which instance of the source (default 0)")
    v.add_argument("--method", default="greedy", help="method whose schedule is drawn")
    _add_plugin(v)
    v.add_argument("--time", type=float, default=None, help="draw the map at this time")
    v.add_argument("-o", "--output", required=True, help="PNG file to write")
    v.add_argument("--gif", default=None, help="also write an animated GIF of the run")
    return p


def _add_progress_every(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--progress-every",
        type=_seconds,
        default=LINE_INTERVAL,
        metavar="SECONDS",
        help="where stderr is not a terminal (a log, nohup): a progress line at most every "
        f"SECONDS (default {LINE_INTERVAL:g}; 0: after every step) and one at the end",
    )


def _seconds(text: str) -> float:
    value = float(text)  # a ValueError: argparse says the value is invalid
    if not value >= 0:
        raise argparse.ArgumentTypeError(f"must be >= 0 seconds, got {text}")
    return value


def _add_plugin(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--plugin",
        action="append",
        default=[],
        metavar="MODULE",
        help="import a module that registers methods (a module name, or a .py file's path) "
        "before methods are looked up; repeatable. Installed packages' entry points of the "
        "group robosched.methods need none",
    )


def _describe_methods() -> str:
    from robosched.methods import available_methods

    try:
        methods = ", ".join(f"{m.name} ({m.description})" for m in available_methods().values())
    except RoboschedError as err:  # a broken plugin: say so here, and let every command run
        methods = f"not listed, {err}"
    return f"Methods: {methods}."


def _add_source(p: argparse.ArgumentParser) -> None:
    src = p.add_mutually_exclusive_group()  # --stress alone means the tier-4 stress test
    src.add_argument("--tier", choices=["1", "2", "3", "4"], help="the paper's 30 tier seeds")
    src.add_argument("--instance", help="an instance file written by 'robosched gen'")
    src.add_argument("--benchmark", help="a benchmark file in the paper's format")
    mode = p.add_mutually_exclusive_group()
    mode.add_argument("--ltl", action="store_true", help="with the tier's / file's clauses")
    mode.add_argument("--stress", action="store_true", help="tier 4 with 30 + 30 clauses")
    p.add_argument("--spec", help="add the clauses of an ltlshield spec file to every instance")


def _source(args: argparse.Namespace, limit: int | None) -> Source:
    """The instances the options of :func:`_add_source` name (``limit``: ``--instances``)."""
    from robosched.sources import load_source

    return load_source(
        tier=args.tier,
        instance=args.instance,
        benchmark=args.benchmark,
        ltl=args.ltl,
        stress=args.stress,
        spec=args.spec,
        limit=limit,
    )


def _cmd_gen(args: argparse.Namespace) -> int:
    from robosched.generate import generate_instance

    inst = generate_instance(args.seed, tier=args.tier, ltl=args.ltl)
    text = inst.to_json(indent=1)
    if args.output == "-":
        print(text)
    else:
        Path(args.output).write_text(text + "\n", encoding="utf-8")
        print(
            f"wrote {args.output}: {inst.num_agents} robots, {inst.num_tasks} tasks, "
            f"{inst.num_depots} depots, {len(inst.clauses)} clauses",
            file=sys.stderr,
        )
    return 0


def _cmd_run(args: argparse.Namespace) -> int:
    from robosched.methods import get_method, load_plugin
    from robosched.run import Report, evaluate, summarize
    from robosched.sim import Params
    from robosched.table import format_table

    for module in args.plugin:
        load_plugin(module)
    names = args.method or ["greedy"]
    methods = [get_method(n) for n in names]
    if args.checkpoint is not None:
        from robosched.aliswc.method import aliswc_method

        if "aliswc" not in names:
            raise _UsageError("--checkpoint goes with --method aliswc")
        methods = [aliswc_method(args.checkpoint) if m.name == "aliswc" else m for m in methods]
    source = _source(args, args.instances)
    insts, label, clause_labels = source.instances, source.label, source.clause_labels
    seeds = [inst.seed for inst in insts]
    summaries = []
    interrupted: KeyboardInterrupt | None = None  # Ctrl-C, or SIGTERM (console.Terminated)
    for method in methods:
        bar = _progress(args, len(insts), method.name, unit="episodes")
        finished: list[EpisodeResult] = []

        def tick(i: int, n: int, res: EpisodeResult, bar: Any = bar, out: list = finished) -> None:
            out.append(res)
            bar.update(1)
            bar.set_postfix_str(f"makespan {res.makespan:.2f}")

        try:
            evaluate(
                method, insts, params=Params(), seed=args.seed, budget=args.budget, progress=tick
            )
        except KeyboardInterrupt as stop:
            interrupted = stop
        finally:
            bar.close()
        if finished:
            summaries.append(
                summarize(method.name, finished, clause_labels=clause_labels, seeds=seeds)
            )
        if interrupted:
            done = len(finished)
            print(
                f"robosched run: {stop_reason(interrupted)} during {method.name} after {done} of "
                f"{len(insts)} instances; reporting the finished ones",
                file=sys.stderr,
            )
            break
    if not summaries:
        return exit_status(interrupted)
    print(format_table(label, summaries))
    if args.json_out:
        report = Report(label, tuple(summaries), interrupted=interrupted is not None)
        Path(args.json_out).write_text(report.to_json() + "\n", encoding="utf-8")
        print(f"wrote {args.json_out}", file=sys.stderr)
    return exit_status(interrupted)


def _progress(args: argparse.Namespace, total: int, desc: str, *, unit: str) -> Progress:
    return Progress(
        total,
        desc,
        prog=f"robosched {args.command}",
        unit=unit,
        quiet=args.quiet,
        every=args.progress_every,
    )


def _bench_methods(requested: list[str] | None) -> list[str]:
    from robosched.bench import BOUND
    from robosched.methods import available_methods

    if requested is not None:
        return requested
    names = [m for m in available_methods() if m != "random"]
    order = [
        "greedy",
        "greedy+",
        "greedy+c",
        "rollout",
        "rollout-lite",
        "ga",
        "avnr",
        "ortools",
        "aliswc",
        "aliswc-hinted",
    ]
    names.sort(key=lambda m: (order.index(m) if m in order else len(order), m))
    return [*names, BOUND]


def _cmd_bench(args: argparse.Namespace) -> int:
    from robosched import bench, benchreport
    from robosched.methods import load_plugin

    paths = bench.outputs(args.out, update_docs=args.update_docs)
    for module in args.plugin:
        load_plugin(module)
    methods = _bench_methods(args.methods)
    jobs = bench.make_jobs(
        tables=args.tables, methods=methods, seeds=args.seeds, budget_scale=args.budget_scale
    )
    interrupted: KeyboardInterrupt | None = None
    if not args.report_only:
        finished = bench.load_results(paths.results)
        todo = sum(j.key not in finished for j in jobs)
        bar = _progress(args, todo, "", unit="jobs")

        def tick(job: Any, rec: dict[str, Any]) -> None:
            bar.update(1)
            bar.set_postfix_str(f"{job.table} tier {job.tier} {job.method} {rec['makespan']:.2f}")

        def other(job: Any) -> None:  # another bench process on the same file has this job
            bar.update(1)
            bar.set_postfix_str(f"{job.table} tier {job.tier} {job.method} (other process)")

        try:
            bench.run_jobs(
                jobs, results=paths.results, workers=args.workers, progress=tick, elsewhere=other
            )
        except KeyboardInterrupt as stop:
            interrupted = stop
            print(f"robosched bench: {stop_reason(stop)}; finished jobs are kept", file=sys.stderr)
        finally:
            bar.close()
    records = bench.load_results(paths.results)
    block = benchreport.report_section(records, paths, tables=args.tables, methods=methods)
    paths.report.parent.mkdir(parents=True, exist_ok=True)
    benchreport.update_markdown(paths.report, block)
    print(f"wrote {paths.report}", file=sys.stderr)
    try:
        benchreport.plot_makespans(records, paths.plot, tables=args.tables, methods=methods)
        print(f"wrote {paths.plot}", file=sys.stderr)
    except ImportError:
        print("robosched bench: no plot (pip install matplotlib)", file=sys.stderr)
    return exit_status(interrupted)


def _cmd_render(args: argparse.Namespace) -> int:
    from robosched.methods import get_method, load_plugin
    from robosched.render import render_gif, render_schedule
    from robosched.sim import Params

    insts = _source(args, None).instances
    if not 0 <= args.index < len(insts):
        raise _UsageError(f"--index must be 0..{len(insts) - 1}")
    inst = insts[args.index]
    for module in args.plugin:
        load_plugin(module)
    method = get_method(args.method)
    res = method.solve(inst, params=Params(), seed=None, budget=None, record=True)
    path = render_schedule(inst, res, args.output, time=args.time)
    print(f"wrote {path}: makespan {res.makespan:.2f}, success {res.success}", file=sys.stderr)
    if args.gif:
        gif = render_gif(inst, res, args.gif)
        print(f"wrote {gif}", file=sys.stderr)
    return 0


@quiet_broken_pipe
def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit status."""
    parser = _parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # argparse prints its own message
        return int(exc.code or 0)
    try:
        commands = {"gen": _cmd_gen, "run": _cmd_run, "bench": _cmd_bench, "render": _cmd_render}
        with sigterm_interrupts():  # SIGTERM stops a command as Ctrl-C does, not at once
            return commands[args.command](args)
    except BrokenPipeError:
        raise  # the reader went away: quiet_broken_pipe ends the command silently
    except (_UsageError, RoboschedError, LTLShieldError, ValueError, OSError) as err:
        print(f"robosched {args.command}: {err}", file=sys.stderr)
        return 2
    except ImportError as err:
        print(f"robosched {args.command}: {err}", file=sys.stderr)
        return 2
    except KeyboardInterrupt as stop:
        print(f"robosched: {stop_reason(stop)}", file=sys.stderr)
        return exit_status(stop)
