"""robosched's command line while it works: progress outside a terminal, and SIGTERM."""

from __future__ import annotations

import io
import json
import os
import re
import signal
import subprocess
import sys
import threading

import pytest

import robosched.methods.builtin as methods_mod
from robosched.cli import main
from robosched.console import EXIT_TERMINATED, Progress
from robosched.methods import Method, policy_method
from robosched.methods.greedy import greedy

RUN = ["run", "--tier", "1", "--method", "greedy", "--instances", "3"]


class _Clock:
    """A clock the test moves by hand."""

    def __init__(self) -> None:
        self.now = 100.0

    def __call__(self) -> float:
        return self.now


def test_outside_a_terminal_run_prints_a_progress_line_per_interval_and_one_per_method(capsys):
    """With stderr not a terminal (pytest's capture), run writes progress lines on stderr: with
    --progress-every 0 one per episode, and the count and time at the end of each method."""
    assert main([*RUN, "--method", "greedy+", "--progress-every", "0"]) == 0
    err = capsys.readouterr().err.splitlines()
    lines = [x for x in err if x.startswith("robosched run: ")]
    assert [re.sub(r"[\d.]+ s", "T", x) for x in lines] == [
        "robosched run: greedy 1/3 episodes, T elapsed, about T left",
        "robosched run: greedy 2/3 episodes, T elapsed, about T left",
        "robosched run: greedy 3/3 episodes in T",
        "robosched run: greedy+ 1/3 episodes, T elapsed, about T left",
        "robosched run: greedy+ 2/3 episodes, T elapsed, about T left",
        "robosched run: greedy+ 3/3 episodes in T",
    ]


def test_by_default_a_quick_run_writes_only_the_final_line_and_quiet_nothing(capsys):
    """The default interval lets a run of a few seconds through with its one final line;
    --quiet writes no progress at all."""
    assert main(RUN) == 0
    lines = [x for x in capsys.readouterr().err.splitlines() if x.startswith("robosched run:")]
    assert len(lines) == 1 and lines[0].startswith("robosched run: greedy 3/3 episodes in ")
    assert main([*RUN, "--quiet"]) == 0
    assert capsys.readouterr().err == ""


def test_lines_come_at_most_once_per_interval_with_the_time_left():
    """A line is written when the interval has passed since the last one, never more often; the
    time left is the mean time per step so far times the steps left."""
    clock, out = _Clock(), io.StringIO()
    p = Progress(10, "rollout", prog="robosched run", unit="episodes", every=30, stream=out,
                 clock=clock)  # fmt: skip
    for step in range(1, 10):
        clock.now += 8.0
        p.update()
        assert out.getvalue().count("\n") == (0 if step < 4 else 1 if step < 8 else 2)
    clock.now += 8.0
    p.update()
    p.close()
    p.close()  # closing twice writes nothing more
    assert out.getvalue().splitlines() == [
        "robosched run: rollout 4/10 episodes, 32 s elapsed, about 48 s left",
        "robosched run: rollout 8/10 episodes, 64 s elapsed, about 16 s left",
        "robosched run: rollout 10/10 episodes in 80 s",
    ]


def test_a_stopped_loop_says_so_and_long_times_read_in_minutes_and_hours():
    """close() before the last step says how far it got; durations switch to min and h."""
    clock, out = _Clock(), io.StringIO()
    p = Progress(20, "", prog="robosched bench", unit="jobs", every=600, stream=out, clock=clock)
    clock.now += 700
    p.update(7)
    clock.now += 9000
    p.close()
    assert out.getvalue().splitlines() == [
        "robosched bench: 7/20 jobs, 12 min elapsed, about 22 min left",
        "robosched bench: 7/20 jobs, 2.7 h elapsed, stopped",
    ]


def test_on_a_terminal_the_bar_replaces_the_lines():
    """A terminal gets tqdm's bar, not the lines."""

    class Terminal(io.StringIO):
        def isatty(self) -> bool:
            return True

    out = Terminal()
    p = Progress(2, "greedy", prog="robosched run", unit="episodes", every=0, stream=out)
    p.update()
    p.set_postfix_str("makespan 3.00")
    p.update()
    p.close()
    assert "robosched run:" not in out.getvalue() and "2/2" in out.getvalue()


def test_a_negative_interval_is_refused(capsys):
    """--progress-every must be a number of seconds >= 0."""
    with pytest.raises(ValueError, match="interval >= 0"):
        Progress(1, "x", prog="p", unit="u", every=-1)
    assert main([*RUN, "--progress-every", "-1"]) == 2
    assert "argument --progress-every: must be >= 0 seconds, got -1" in capsys.readouterr().err


@pytest.fixture
def sigterm_on_third(monkeypatch):
    """A method 'doomed' (Greedy) whose third instance sends SIGTERM to its own process."""
    inner = policy_method("doomed", lambda seed: greedy)
    calls = {"n": 0}

    def solve(instance, **kw):
        calls["n"] += 1
        if calls["n"] == 3:
            os.kill(os.getpid(), signal.SIGTERM)
        return inner.solve(instance, **kw)

    registry = methods_mod.DEFAULT_REGISTRY.copy()
    registry.register(Method("doomed", solve, "test", online=True))
    monkeypatch.setattr(methods_mod, "DEFAULT_REGISTRY", registry)


def test_sigterm_reports_the_finished_episodes_and_exits_143(tmp_path, sigterm_on_third, capsys):
    """SIGTERM stops run as Ctrl-C does: the finished episodes are in the table and the JSON,
    which says it is partial, the status is 143, and the previous handler is back afterwards."""
    before = signal.getsignal(signal.SIGTERM)
    out = tmp_path / "o.json"
    argv = ["run", "--tier", "1", "--method", "greedy", "--method", "doomed", "--quiet"]
    assert main([*argv, "--json", str(out)]) == EXIT_TERMINATED
    assert signal.getsignal(signal.SIGTERM) is before
    captured = capsys.readouterr()
    assert "terminated (SIGTERM) during doomed after 2 of 30 instances" in captured.err
    assert "doomed" in captured.out and "greedy" in captured.out
    data = json.loads(out.read_text())
    assert data["interrupted"] is True
    assert [(m["method"], len(m["per_instance"])) for m in data["methods"]] == [
        ("greedy", 30),
        ("doomed", 2),
    ]


def test_a_complete_run_says_it_was_not_interrupted(tmp_path):
    """The JSON of a run that finished marks it complete."""
    out = tmp_path / "o.json"
    assert main([*RUN, "--quiet", "--json", str(out)]) == 0
    assert json.loads(out.read_text())["interrupted"] is False


def test_sigterm_to_a_running_command_keeps_its_finished_episodes(tmp_path):
    """A real `robosched run` process sent SIGTERM mid-run (as `kill`, a CI timeout or a batch
    system would) writes the table and the JSON of the episodes that finished, and exits 143."""
    out = tmp_path / "o.json"
    argv = ["run", "--tier", "4", "--method", "rollout-lite", "--json", str(out)]
    proc = subprocess.Popen(
        [sys.executable, "-m", "robosched", *argv, "--progress-every", "0"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    watchdog = threading.Timer(60, proc.kill)  # a hung child fails the test, not the session
    watchdog.start()
    try:
        assert proc.stderr is not None
        for line in proc.stderr:  # the progress lines say when episodes have finished
            if line.startswith("robosched run: rollout-lite 2/30 episodes"):
                break
        else:
            pytest.fail("the run ended before its second episode")
        proc.send_signal(signal.SIGTERM)
        stdout, stderr = proc.communicate(timeout=30)
    finally:
        watchdog.cancel()
    assert proc.returncode == EXIT_TERMINATED, stderr
    assert "terminated (SIGTERM) during rollout-lite" in stderr
    report = json.loads(out.read_text())
    assert report["interrupted"] is True
    (data,) = report["methods"]
    assert 2 <= data["instances"] == len(data["per_instance"]) < 30
    assert f"{data['instances']} instances;" in stdout


def test_sigterm_stops_a_bench_with_its_finished_jobs_kept_and_reported(tmp_path, sigterm_on_third):
    """bench, sent SIGTERM, keeps the jobs that finished, writes its report of them and exits
    143."""
    argv = ["bench", "--tables", "III", "--methods", "doomed", "--seeds", "3", "--quiet"]
    assert main([*argv, "--out", str(tmp_path)]) == EXIT_TERMINATED
    assert len((tmp_path / "results.jsonl").read_text().splitlines()) == 2
    assert "| doomed |" in (tmp_path / "results.md").read_text()


def test_outside_a_terminal_bench_prints_progress_lines(tmp_path, capsys):
    """bench counts its jobs in the same lines as run counts episodes."""
    argv = ["bench", "--tables", "V", "--methods", "greedy", "--seeds", "2", "--out", str(tmp_path)]
    assert main([*argv, "--progress-every", "0"]) == 0
    lines = [x for x in capsys.readouterr().err.splitlines() if x.startswith("robosched bench: ")]
    assert [re.sub(r"[\d.]+ s", "T", x) for x in lines] == [
        "robosched bench: 1/2 jobs, T elapsed, about T left",
        "robosched bench: 2/2 jobs in T",
    ]
