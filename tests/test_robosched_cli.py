"""The robosched command line: gen, run (table, JSON, spec files), render, and its errors."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from robosched import Instance, load_instance
from robosched.cli import main

BENCHMARK = Path(__file__).resolve().parents[1] / "data" / "alis-wc" / "evaluation_benchmarks.json"
SUMMARY_KEYS = {
    "success_rate",
    "task_completion_rate",
    "makespan_mean",
    "makespan_std",
    "travel_distance_mean",
    "solve_time_mean",
    "ltl_satisfaction_rate",
    "instances",
}


def test_gen_writes_a_loadable_instance(tmp_path, capsys):
    """gen writes an instance file that loads back to the generator's instance."""
    out = tmp_path / "inst.json"
    assert main(["gen", "--seed", "437485271", "--tier", "2", "--ltl", "-o", str(out)]) == 0
    inst = load_instance(out)
    assert (inst.num_agents, inst.num_tasks, len(inst.clauses)) == (16, 40, 6)
    assert "16 robots" in capsys.readouterr().err
    assert main(["gen", "--seed", "3", "-o", "-"]) == 0
    assert Instance.from_json(capsys.readouterr().out).seed == 3
    # over the training ranges, --ltl draws a clause set sized by the task count
    assert main(["gen", "--seed", "3", "--ltl", "-o", "-"]) == 0
    drawn = Instance.from_json(capsys.readouterr().out)
    assert 0 < len(drawn.clauses) <= 2 * (1 + round(drawn.num_tasks / 25))


def test_run_tier_prints_the_table_and_writes_the_summary(tmp_path, capsys):
    """run --tier --ltl prints the paper's columns and writes the documented summary JSON."""
    out = tmp_path / "s.json"
    code = main(
        [
            "run",
            "--tier",
            "1",
            "--ltl",
            "--method",
            "greedy",
            "--instances",
            "4",
            "--quiet",
            "--json",
            str(out),
        ]
    )
    assert code == 0
    table = capsys.readouterr().out
    for col in ("Succ. rate", "Task fini. rate", "Makespan", "Trav. dist.", "LTL sat.", "greedy"):
        assert col in table
    (data,) = json.loads(out.read_text())["methods"]
    assert set(data) >= SUMMARY_KEYS
    assert data["instances"] == 4 and data["success_rate"] == 1.0
    assert data["ltl_satisfaction_rate"] == 1.0 and len(data["per_instance"]) == 4


def test_run_several_methods_and_instance_and_benchmark_sources(tmp_path, capsys):
    """Methods compare in one table; instance files and the paper's benchmark file are sources."""
    assert (
        main(
            [
                "run",
                "--tier",
                "1",
                "--method",
                "greedy",
                "--method",
                "random",
                "--instances",
                "2",
                "--quiet",
            ]
        )
        == 0
    )
    out = capsys.readouterr().out
    assert "greedy" in out and "random" in out
    inst = tmp_path / "i.json"
    main(["gen", "--seed", "11", "--tier", "1", "--ltl", "-o", str(inst)])
    assert main(["run", "--instance", str(inst), "--ltl", "--quiet"]) == 0
    assert (
        main(
            [
                "run",
                "--benchmark",
                str(BENCHMARK),
                "--ltl",
                "--instances",
                "3",
                "--quiet",
                "--json",
                str(tmp_path / "b.json"),
            ]
        )
        == 0
    )
    assert json.loads((tmp_path / "b.json").read_text())["methods"][0]["instances"] == 3


def test_run_stress(capsys):
    """--stress runs tier-4 instances with 60 clauses each."""
    assert main(["run", "--stress", "--instances", "1", "--quiet"]) == 0
    assert "30 safety + 30 sequential" in capsys.readouterr().out


def test_spec_file_clauses_are_enforced_and_monitored(tmp_path, capsys):
    """--spec adds a spec file's clauses: paper clauses, other safety formulas, and goals the shield
    cannot enforce, which show up in the satisfaction rate."""
    spec = tmp_path / "rules.ltl"
    spec.write_text(
        "# rules\nkeep_out: G !visit(r2, n4)\norder: !done(t3) U done(t1)\n"
        "once: G(visit(r0, n5) -> X G !visit(r0, n5))\ngoal: F visit(r1, n3)\n"
    )
    out = tmp_path / "s.json"
    assert (
        main(
            [
                "run",
                "--tier",
                "1",
                "--spec",
                str(spec),
                "--instances",
                "5",
                "--quiet",
                "--json",
                str(out),
            ]
        )
        == 0
    )
    (data,) = json.loads(out.read_text())["methods"]
    assert all(p["ltl_clauses"] == 4 for p in data["per_instance"])
    assert all(p["ltl_satisfied"] >= 3 for p in data["per_instance"])  # only the F goal may fail


def test_unmet_goals_are_named_by_their_spec_labels(tmp_path, capsys):
    """An F goal the method does not meet is named by its spec label in the table and in the
    JSON, per episode and counted over episodes; its episode's reason is not "completed"."""
    spec = tmp_path / "goals.ltl"
    spec.write_text("far_goal: F visit(r0, n14)\nmet: F done(t3)\nkeep_out: G !visit(r2, n4)\n")
    out = tmp_path / "s.json"
    argv = ["run", "--tier", "1", "--ltl", "--spec", str(spec), "--instances", "3", "--quiet"]
    assert main([*argv, "--json", str(out)]) == 0
    table = capsys.readouterr().out
    assert "greedy: clauses unmet: far_goal in 2 of 3 episodes" in table
    (data,) = json.loads(out.read_text())["methods"]
    assert data["unmet"] == {"far_goal": 2}
    episodes = data["per_instance"]
    assert all(e["tasks_done"] == e["num_tasks"] for e in episodes)
    assert [e["reason"] for e in episodes] == ["completed", "clauses unmet", "clauses unmet"]
    assert [e["unmet"] for e in episodes] == [[], ["far_goal"], ["far_goal"]]
    assert episodes[1]["unmet_clauses"] == [4]  # after the tier's 4 clauses, the spec's first


@pytest.mark.parametrize(
    ("argv", "fragment"),
    [
        (["run", "--tier", "2", "--stress"], "--stress is the tier-4 stress test"),
        (
            ["run", "--tier", "1", "--method", "nope"],
            "no method 'nope'; available: aliswc, aliswc-hinted, avnr",
        ),
        (["run", "--instance", "/nonexistent.json"], "cannot read"),
        (["run", "--tier", "1", "--instances", "0"], "at least 1"),
        (["render", "--tier", "1", "--index", "40", "-o", "x.png"], "--index must be 0..29"),
    ],
)
def test_usage_errors_exit_2_with_a_message(argv, fragment, capsys):
    """Bad options and inputs exit with status 2 and a one-line message, no traceback."""
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert fragment in err and "Traceback" not in err


def test_spec_errors_name_the_entry(tmp_path, capsys):
    """A spec clause naming a robot the instances lack is reported with its file, line and name."""
    spec = tmp_path / "bad.ltl"
    spec.write_text("ok: G !visit(r1, n4)\nbad: G !visit(r99, n4)\n")
    assert main(["run", "--tier", "1", "--spec", str(spec), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "bad.ltl:2: bad:" in err and "robot 99 does not exist" in err


def test_a_spec_written_for_other_sizes_is_refused(tmp_path, capsys):
    """A spec whose environment line has other sizes than the instances is a usage error: its
    node ids would name other places. The same rules written for tier 1 run."""
    from ltlshield import Environment
    from ltlshield.spec import format_spec

    spec = tmp_path / "rules.ltl"
    spec.write_text(format_spec(["G !visit(r3, n9)"], environment=Environment(12, 30, 4)))
    assert main(["run", "--tier", "1", "--spec", str(spec), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "written for 12 robots, 30 tasks and 4 depots" in err and "has 9, 15 and 3" in err
    spec.write_text(format_spec(["G !visit(r3, n8)"], environment=Environment(9, 15, 3)))
    assert main(["run", "--tier", "1", "--spec", str(spec), "--instances", "2", "--quiet"]) == 0


def test_render_writes_a_png_and_a_gif(tmp_path):
    """render draws a tier-1 schedule to PNG and an animated GIF."""
    pytest.importorskip("matplotlib")
    png, gif = tmp_path / "s.png", tmp_path / "s.gif"
    assert main(["render", "--tier", "1", "--ltl", "-o", str(png), "--gif", str(gif)]) == 0
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert gif.read_bytes()[:6] in (b"GIF89a", b"GIF87a")
