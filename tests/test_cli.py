"""The ltlshield command line: outputs, exit codes, and no tracebacks."""

from __future__ import annotations

import io
import json
import subprocess
import sys

import pytest

from ltlshield.cli import main


def run(argv, stdin=""):
    out, err = io.StringIO(), io.StringIO()
    old = sys.stdout, sys.stderr
    sys.stdout, sys.stderr = out, err
    try:
        code = main(argv, stdin=io.StringIO(stdin))
    finally:
        sys.stdout, sys.stderr = old
    return code, out.getvalue(), err.getvalue()


def test_check_prints_the_facts():
    """check FORMULA prints canonical formula, family, class, sat/valid and size; exit 0."""
    code, out, _ = run(["check", "[] ! visit(r3, n12)"])
    assert code == 0
    assert out.splitlines()[:6] == [
        "formula      G !visit(r3,n12)",
        "family       safety",
        "class        safety",
        "satisfiable  yes",
        "valid        no",
        "states       3",
    ]


def test_json_has_the_documented_keys():
    """--json has formula, family, class, satisfiable, valid, states."""
    code, out, _ = run(["check", "!done(t2) U done(t1)", "--json"])
    data = json.loads(out)
    assert code == 0
    assert {"formula", "family", "class", "satisfiable", "valid", "states"} <= set(data)
    assert (data["family"], data["states"]) == ("precedence", 3)


def test_trace_verdicts_and_exit_status():
    """--trace prints a verdict per step; exit 1 when the trace violates."""
    code, out, _ = run(["check", "G !visit(r3,n12)", "--trace", "visit(r1,n2); ; visit(r3,n12)"])
    assert code == 1
    assert "permanently violated" in out and "trace rejected" in out
    code, out, _ = run(["check", "a U b", "--trace", "a; a, b", "--json"])
    data = json.loads(out)
    assert code == 0 and data["accepted"] is True
    assert [r["event"] for r in data["trace"]] == [["a"], ["a", "b"]]


def test_unsatisfiable_formula_exits_1():
    """An unsatisfiable formula is a failed check."""
    assert run(["check", "a & !a"])[0] == 1


def test_dot_and_hoa():
    """--dot and --hoa write the automaton only."""
    code, out, _ = run(["check", "F a", "--dot"])
    assert code == 0 and out.startswith('digraph "F a"')
    code, out, _ = run(["check", "F a", "--hoa"])
    assert code == 0 and out.startswith("HOA: v1")


def test_stdin():
    """'-' reads the formula from stdin."""
    code, out, _ = run(["check", "-", "--json"], stdin="F done(t1)\n")
    assert code == 0 and json.loads(out)["formula"] == "F done(t1)"


@pytest.mark.parametrize(
    ("argv", "stdin", "fragment"),
    [
        (["check", "a U (b"], "", "line 1, column 7: unexpected end of input"),
        (["check"], "", "missing FORMULA"),
        (["check", "a", "--spec", "x"], "", "not both"),
        (["check", "a", "--bogus"], "", "unrecognized arguments"),
        (["check", "-"], "!" * 10_000 + "a", "levels deep"),
        (["check", "a", "--trace", "a;(b"], "", "bad atom"),
        (["nope"], "", "invalid choice"),
        (["check", "--spec", "/nonexistent/rules.ltl"], "", "cannot read spec file"),
    ],
)
def test_usage_and_syntax_errors_exit_2_without_traceback(argv, stdin, fragment):
    """Usage and syntax errors: exit 2, a message on stderr, no traceback."""
    code, out, err = run(argv, stdin)
    assert code == 2
    assert fragment in err
    assert "Traceback" not in err + out


def test_syntax_error_shows_a_caret():
    """The syntax error excerpt has the line and a caret under the column."""
    _, _, err = run(["check", "G (a & )"])
    assert "  G (a & )\n         ^" in err


def test_huge_inputs_do_not_crash():
    """10,000 nested parentheses and a 1 MB input give an answer or a clean error."""
    code, out, _ = run(["check", "-"], stdin="(" * 10_000 + "a" + ")" * 10_000)
    assert code == 0 and "formula      a" in out
    big = "x" * (1 << 20)
    code, out, err = run(["check", "-"], stdin=big)
    assert code == 0 and "states       3" in out
    code, out, err = run(["check", "-"], stdin="(" * (1 << 19) + "@")
    assert code == 2 and "Traceback" not in err


def test_spec_file(tmp_path):
    """--spec checks each formula and the set; a precedence cycle is inconsistent (exit 1)."""
    spec = tmp_path / "rules.ltl"
    spec.write_text("# rules\nsafe: G !visit(r3,n12)\nab: !done(t2) U done(t1)\n")
    code, out, _ = run(["check", "--spec", str(spec)])
    assert code == 0 and "consistent: 2 clauses" in out
    spec.write_text(spec.read_text() + "ba: !done(t1) U done(t2)\n")
    code, out, _ = run(["check", "--spec", str(spec), "--json"])
    data = json.loads(out)
    assert code == 1 and data["consistent"] is False and data["conflict"] == ["ab", "ba"]
    assert run(["check", "--spec", str(spec), "--concurrent"])[0] == 0


def test_spec_with_trace(tmp_path):
    """--spec with --trace reports the violating step and the final verdicts."""
    spec = tmp_path / "rules.ltl"
    spec.write_text("G !visit(r3,n12)\n")
    code, out, _ = run(["check", "--spec", str(spec), "--trace", "visit(r3,n12)"])
    assert code == 1 and "VIOLATES line1" in out


def test_console_script_and_module_entry_point():
    """python -m ltlshield runs the same CLI (exit codes pass through)."""
    proc = subprocess.run(
        [sys.executable, "-m", "ltlshield", "check", "G !visit(r3,n12)", "--json"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 0 and json.loads(proc.stdout)["states"] == 3


def test_state_budget_stops_a_huge_automaton():
    """A formula whose automaton is too large stops at --max-states with a clear message."""
    formula = " & ".join(f"F p{i}" for i in range(12))  # 4,096 states
    code, _, err = run(["check", formula, "--max-states", "500"])
    assert code == 2 and "more than 500 states" in err and "Traceback" not in err
    assert run(["check", formula, "--max-states", "5000", "--json"])[0] == 0


@pytest.mark.parametrize("value", ["0", "-3", "many"])
def test_a_state_budget_below_one_is_a_usage_error(value):
    """--max-states 0 (or any value that is no int >= 1) is exit 2 naming the allowed range."""
    code, _, err = run(["check", "G a", "--max-states", value])
    assert code == 2
    assert "argument --max-states: expected an integer >= 1" in err
    assert "internal error" not in err


def test_spec_ids_are_checked_against_its_environment_line(tmp_path):
    """With an environment line, every robot, node and task id the environment lacks is named
    with its file, line and clause, and the check fails (exit 1); without one, nothing is."""
    spec = tmp_path / "rules.ltl"
    rules = "ok: G !visit(r3,n9)\nbad: G !visit(r40,n40)\nlate: !done(t31) U done(t4)\n"
    spec.write_text("# environment: num_agents=12 num_tasks=30 num_depots=4\n" + rules)
    code, out, _ = run(["check", "--spec", str(spec)])
    assert code == 1
    assert "environment: 12 robots, 30 tasks, 4 depots (nodes 0..33)" in out
    assert f"{spec}:3: bad: robot 40 does not exist (the environment has robots 0..11)" in out
    assert f"{spec}:3: bad: node 40 does not exist" in out
    assert f"{spec}:4: late: task 31 does not exist" in out
    code, out, _ = run(["check", "--spec", "-", "--json"], stdin=spec.read_text())
    report = json.loads(out)
    assert report["environment"] == {"num_agents": 12, "num_tasks": 30, "num_depots": 4}
    assert [len(c["ids_outside"]) for c in report["clauses"]] == [0, 2, 1]
    spec.write_text(rules)
    code, out, _ = run(["check", "--spec", str(spec)])
    assert code == 0 and "environment" not in out
