"""robosched bench: jobs, resumable results, interruption, tables and the CLI end to end."""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import pytest

import robosched.methods.builtin as methods_mod
from robosched import bench, benchreport
from robosched.cli import main
from robosched.methods import Method, policy_method
from robosched.methods.greedy import greedy

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture
def flaky_method(monkeypatch):
    """A method 'flaky' (Greedy) that raises KeyboardInterrupt on its third instance."""
    calls = {"n": 0}
    inner = policy_method("flaky", lambda seed: greedy)

    def solve(instance, **kw):
        calls["n"] += 1
        if calls["n"] == 3:
            raise KeyboardInterrupt
        return inner.solve(instance, **kw)

    registry = methods_mod.DEFAULT_REGISTRY.copy()
    registry.register(Method("flaky", solve, "test", online=True))
    monkeypatch.setattr(methods_mod, "DEFAULT_REGISTRY", registry)
    return calls


def test_jobs_cover_every_table_tier_seed_and_method_with_scaled_paper_budgets():
    jobs = bench.make_jobs(methods=("greedy", "rollout"), seeds=3, budget_scale=0.5)
    assert len(jobs) == (4 + 4 + 1) * 3 * 2
    budgets = {(j.tier, j.method): j.budget for j in jobs}
    assert budgets[("1", "rollout")] == 15.0 and budgets[("4", "rollout")] == 120.0
    assert budgets[("stress", "rollout")] == 120.0 and budgets[("2", "greedy")] is None
    assert all(j.ltl for j in jobs if j.table in ("IV", "V"))


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"tables": ("VII",)}, "unknown table"),
        ({"methods": ("nope",)}, "unknown method"),
        ({"seeds": 31, "methods": ("greedy",)}, "seeds must be"),
        ({"budget_scale": 0, "methods": ("greedy",)}, "budget_scale"),
    ],
)
def test_bad_bench_options_are_named(kwargs, message):
    with pytest.raises(ValueError, match=message):
        bench.make_jobs(**kwargs)


def test_only_the_methods_that_take_a_budget_get_one():
    """Policies (greedy, greedy+, greedy+c, aliswc) and the bound run without a budget; the
    searching methods get the paper's, scaled."""
    methods = ("greedy", "greedy+", "greedy+c", "aliswc", "rollout", "ortools", bench.BOUND)
    jobs = bench.make_jobs(tables=("III",), methods=methods, seeds=1, budget_scale=0.5)
    budget = {(j.tier, j.method): j.budget for j in jobs}
    for m in ("greedy", "greedy+", "greedy+c", "aliswc", bench.BOUND):
        assert budget["4", m] is None, m
    assert budget["4", "rollout"] == budget["4", "ortools"] == 120.0


def test_results_are_resumed_not_recomputed(tmp_path):
    """A second run over the same jobs runs nothing; the records are the first run's."""
    path = tmp_path / "r.jsonl"
    jobs = bench.make_jobs(tables=("III",), methods=("greedy", "greedy+"), seeds=2)
    assert bench.run_jobs(jobs, results=path) == len(jobs) == 16
    first = path.read_text()
    assert bench.run_jobs(jobs, results=path, workers=2) == 0
    assert path.read_text() == first
    recs = bench.load_results(path)
    assert all(r["success"] for r in recs.values())


def test_a_job_another_process_finished_meanwhile_is_skipped(tmp_path, monkeypatch):
    """One worker looks at the results file again before each job: what a second bench
    process appended after this one planned its jobs is not run twice."""
    path = tmp_path / "r.jsonl"
    jobs = bench.make_jobs(tables=("III",), methods=("greedy",), seeds=3)[:3]
    other = [bench.run_job(j) for j in jobs[1:]]  # the other process's records
    real = bench.run_job
    ran = []

    def first_then_the_other_process(job):
        ran.append(job.key)
        rec = real(job)
        if len(ran) == 1:
            with path.open("a") as f:  # the other process finishes jobs 1 and 2 meanwhile
                f.writelines(json.dumps(r) + "\n" for r in other)
        return rec

    monkeypatch.setattr(bench, "run_job", first_then_the_other_process)
    kept, left = [], []
    n = bench.run_jobs(
        jobs, results=path, progress=lambda j, r: kept.append(j), elsewhere=left.append
    )
    assert n == 1
    assert ran == [jobs[0].key] and len(bench.load_results(path)) == 3
    assert kept == jobs[:1] and left == jobs[1:]  # together they count every job


@pytest.mark.parametrize("workers", [1, 2])
def test_a_job_another_live_process_is_running_is_left_to_it(tmp_path, workers):
    """A claim held by a live process (here the test's parent) makes the bench skip that job,
    with one worker or a pool; a claim whose process is gone is taken over; claims are
    released once jobs are kept."""
    path = tmp_path / "r.jsonl"
    jobs = bench.make_jobs(tables=("III",), methods=("greedy",), seeds=3)[:3]
    claims = bench._Claims(path)
    claims.dir.mkdir()
    claims._file(jobs[0]).write_text(str(os.getppid()))  # alive: being run elsewhere
    child = subprocess.Popen(["true"])
    child.wait()
    claims._file(jobs[1]).write_text(str(child.pid))  # its process has exited
    left = []
    assert bench.run_jobs(jobs, results=path, workers=workers, elsewhere=left.append) == 2
    assert left == jobs[:1]
    assert set(bench.load_results(path)) == {jobs[1].key, jobs[2].key}
    assert [f.name for f in claims.dir.iterdir()] == [claims._file(jobs[0]).name]
    claims.release(jobs[0])
    assert not claims.dir.exists()  # the last claim out removes the folder


def test_an_interrupted_bench_leaves_no_claims(tmp_path, monkeypatch):
    """Ctrl-C in the middle of a job: the finished jobs are kept and the abandoned job's claim
    is dropped, so no folder is left in the temporary directory."""
    path = tmp_path / "r.jsonl"
    jobs = bench.make_jobs(tables=("III",), methods=("greedy",), seeds=2)[:2]
    real = bench.run_job

    def interrupted_at_the_second(job):
        if job == jobs[1]:
            raise KeyboardInterrupt
        return real(job)

    monkeypatch.setattr(bench, "run_job", interrupted_at_the_second)
    with pytest.raises(KeyboardInterrupt):
        bench.run_jobs(jobs, results=path)
    assert set(bench.load_results(path)) == {jobs[0].key}
    assert not bench._Claims(path).dir.exists()


def test_parallel_workers_give_the_same_records_as_one(tmp_path):
    jobs = bench.make_jobs(tables=("V",), methods=("greedy",), seeds=2)
    bench.run_jobs(jobs, results=tmp_path / "a.jsonl")
    bench.run_jobs(jobs, results=tmp_path / "b.jsonl", workers=2)
    strip = lambda recs: {k: {**v, "solve_time": 0} for k, v in recs.items()}  # noqa: E731
    assert strip(bench.load_results(tmp_path / "a.jsonl")) == strip(
        bench.load_results(tmp_path / "b.jsonl")
    )


def test_interrupt_keeps_finished_jobs_and_a_torn_line_is_skipped(tmp_path, flaky_method):
    path = tmp_path / "r.jsonl"
    jobs = bench.make_jobs(tables=("III",), methods=("flaky",), seeds=2)
    with pytest.raises(KeyboardInterrupt):
        bench.run_jobs(jobs, results=path)
    assert len(bench.load_results(path)) == 2
    with path.open("a") as f:
        f.write('{"table": "III", "tier"')  # a write cut off by a kill
    assert len(bench.load_results(path)) == 2


def test_markdown_section_is_replaced_between_its_markers(tmp_path):
    md = tmp_path / "results.md"
    md.write_text("# Results\n\nintro\n")
    benchreport.update_markdown(md, "first")
    benchreport.update_markdown(md, "second")
    text = md.read_text()
    assert text.count("robosched bench: start") == 1 and "second" in text and "first" not in text
    assert text.startswith("# Results\n\nintro")


def test_bench_cli_writes_tables_and_plot(tmp_path):
    pytest.importorskip("matplotlib")
    folder = tmp_path / "b"
    argv = ["bench", "--tables", "V", "--methods", "greedy", "greedy+", "--seeds", "2"]
    assert main([*argv, "--out", str(folder), "--quiet"]) == 0
    text = (folder / "results.md").read_text()
    assert "Table V" in text and "| greedy+ |" in text and "(1.000 x) [2]" in text
    assert "from [`results.jsonl`](results.jsonl)" in text and "](makespan.png)" in text
    assert (folder / "makespan.png").stat().st_size > 5000
    assert len((folder / "results.jsonl").read_text().splitlines()) == 4


def test_a_default_bench_writes_in_runs_bench_and_leaves_the_docs_alone(tmp_path, monkeypatch):
    """Without --out or --update-docs a bench writes into runs/bench of the current directory:
    no docs/ there, and the checkout's tracked results, tables and plot are untouched."""
    docs = bench.outputs(update_docs=True)
    before = {p: p.stat().st_mtime_ns for p in (docs.results, docs.report, docs.plot)}
    monkeypatch.chdir(tmp_path)
    assert main(["bench", "--tables", "V", "--methods", "greedy", "--seeds", "1", "--quiet"]) == 0
    written = {p.name for p in (tmp_path / "runs" / "bench").iterdir()}
    assert written - {"makespan.png"} == {"results.jsonl", "results.md"}  # a plot if matplotlib
    assert [p.name for p in tmp_path.iterdir()] == ["runs"]
    assert {p: p.stat().st_mtime_ns for p in before} == before


def test_bench_outputs_are_a_folder_or_on_request_the_checkouts_docs(tmp_path, capsys):
    """outputs(): runs/bench by default, any folder, or the tracked docs files; never both."""
    default = Path("runs", "bench")
    assert bench.outputs() == bench.Outputs(
        default / "results.jsonl", default / "results.md", default / "makespan.png"
    )
    assert bench.outputs(tmp_path).results == tmp_path / "results.jsonl"
    docs = bench.outputs(update_docs=True)
    assert docs.report == REPO / "docs" / "results.md"
    assert docs.results == REPO / "docs" / "bench" / "results.jsonl"
    assert docs.plot == REPO / "docs" / "bench_makespan.png"
    with pytest.raises(ValueError, match="either into a folder or into the docs"):
        bench.outputs(tmp_path, update_docs=True)
    assert main(["bench", "--out", str(tmp_path), "--update-docs", "--report-only"]) == 2
    assert "not allowed with argument" in capsys.readouterr().err


def test_run_cli_interrupted_reports_the_finished_instances(tmp_path, flaky_method, capsys):
    out = tmp_path / "o.json"
    assert main(["run", "--tier", "1", "--method", "flaky", "--json", str(out), "--quiet"]) == 130
    err = capsys.readouterr().err
    assert "interrupted during flaky after 2 of 30 instances" in err
    (summary,) = json.loads(out.read_text())["methods"]
    assert len(summary["per_instance"]) == 2


def test_every_method_runs_from_the_run_command_with_a_budget(tmp_path, capsys):
    """Each registered method is one `robosched run --method` away, and --budget reaches it (a
    method that ignored it would run the paper's 30 s; how closely each keeps to it is measured by
    benchmarks/budget_overrun.py, since a loaded machine makes wall time noisy)."""
    out = tmp_path / "o.json"
    argv = ["run", "--tier", "1", "--ltl", "--instances", "1", "--budget", "1", "--quiet"]
    for m in ("greedy", "greedy+", "rollout", "ga", "avnr", "ortools"):
        argv += ["--method", m]
    assert main([*argv, "--json", str(out)]) == 0
    summaries = json.loads(out.read_text())["methods"]
    assert [s["method"] for s in summaries][-3:] == ["ga", "avnr", "ortools"]
    for s in summaries:
        assert s["success_rate"] == 1.0 and s["ltl_satisfaction_rate"] == 1.0, s["method"]
        assert s["solve_time_mean"] < 3.0, s["method"]
