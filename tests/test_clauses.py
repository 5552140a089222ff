"""Clause objects of the paper's schema <-> formulas, and spec files."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from ltlshield import (
    Atom,
    ClauseError,
    Environment,
    SafetyClause,
    SequentialClause,
    Shield,
    SpecError,
    done,
    parse,
    read_spec,
    visit,
)
from ltlshield.clauses import clause_from_dict, clause_from_formula, enforced_precedence
from ltlshield.normal import canonical_text
from ltlshield.parse import parse_atom
from ltlshield.spec import format_spec

ids = st.integers(0, 500)
clauses = st.one_of(st.builds(SafetyClause, ids, ids), st.builds(SequentialClause, ids, ids))


@given(clauses)
def test_clause_formula_and_dict_round_trip(clause):
    """clause -> formula -> clause and clause -> dict -> clause are identities."""
    assert clause_from_formula(clause.to_formula()) == clause
    assert clause_from_formula(str(clause.to_formula())) == clause
    assert clause_from_dict(clause.to_dict()) == clause


def test_formulas_of_the_paper():
    """The formulas are the paper's: G !visit(rA,nV) and !done(tB) U done(tA)."""
    assert str(SafetyClause(3, 12).to_formula()) == "G !visit(r3,n12)"
    assert str(SequentialClause(4, 5).to_formula()) == "!done(t5) U done(t4)"
    assert str(enforced_precedence(4, 11)) == "!visit(*,n11) W done(t4)"
    assert clause_from_formula("[] ! visit(3, 12)") == SafetyClause(3, 12)


@pytest.mark.parametrize(
    ("obj", "fragment"),
    [
        ([], "a clause is a JSON object"),
        ({"type": "liveness"}, "must be 'safety' or 'sequential'"),
        ({"type": "safety", "agent_id": 1}, "missing ['node_id']"),
        ({"type": "safety", "agent_id": 1, "node_id": 2, "x": 0}, "unexpected ['x']"),
        ({"type": "safety", "agent_id": -1, "node_id": 2}, "'agent_id' must be a non-negative int"),
        (
            {"type": "safety", "agent_id": True, "node_id": 2},
            "'agent_id' must be a non-negative int",
        ),
        (
            {"type": "sequential", "predecessor_task_id": "1", "successor_task_id": 2},
            "'predecessor_task_id' must be a non-negative int",
        ),
    ],
)
def test_malformed_clause_objects_name_the_field(obj, fragment):
    """A malformed clause object is a ClauseError naming what is wrong."""
    with pytest.raises(ClauseError) as info:
        clause_from_dict(obj)
    assert fragment in str(info.value)


@pytest.mark.parametrize(
    "text", ["F visit(r1,n2)", "G !visit(*,n2)", "!done(t2) W done(t1)", "G !a"]
)
def test_other_formulas_are_not_clauses(text):
    """Only the two clause shapes convert to clause objects."""
    with pytest.raises(ClauseError, match="not a scheduler clause"):
        clause_from_formula(text)


def test_spec_files_have_labels_comments_and_line_names():
    """A spec file: one formula per line, '#' comments (not inside quotes), optional labels."""
    spec = read_spec(
        text='# header\nsafe_1: G !visit(r3, n12)   # never\n\n!done(t5) U done(t4)\nq: F "a # b"\n'
    ).entries
    assert [(e.name, e.line) for e in spec] == [("safe_1", 2), ("line4", 4), ("q", 5)]
    assert canonical_text(spec[2].formula) == 'F "a # b"'


def test_spec_errors_name_the_line_and_column():
    """A bad line is a SpecError with file, line, column and a caret."""
    with pytest.raises(SpecError) as info:
        read_spec(text="G !a\nok: F (b\n", source="rules.ltl")
    assert str(info.value).startswith("rules.ltl:2:9: unexpected end of input")
    assert "^" in str(info.value)
    with pytest.raises(SpecError, match="already used on line 1"):
        read_spec(text="x: a\nx: b\n")


def test_format_spec_round_trips():
    """format_spec writes what read_spec reads."""
    text = format_spec([("r1", "G !visit(r3,n12)"), "!done(t5) U done(t4)"], header="accepted")
    spec = read_spec(text=text).entries
    assert [e.name for e in spec] == ["r1", "line3"]
    assert str(spec[1].formula) == "!done(t5) U done(t4)"


@given(st.integers(1, 500), st.integers(1, 500), st.integers(1, 500))
def test_a_specs_environment_line_round_trips_and_is_a_comment_to_the_formulas(a, t, d):
    """format_spec's environment line is what read_spec reads; the formulas skip it."""
    env = Environment(a, t, d)
    text = format_spec(["G !visit(r0,n1)"], header="accepted", environment=env)
    assert read_spec(text=text).environment == env
    assert [str(e.formula) for e in read_spec(text=text).entries] == ["G !visit(r0,n1)"]


def test_a_spec_without_an_environment_line_has_none():
    assert (
        read_spec(text=format_spec(["G !visit(r0,n1)"], header="environment")).environment is None
    )


@pytest.mark.parametrize(
    "line, fragment",
    [
        ("# environment: num_agents=9 num_tasks=15", "lacks num_depots"),
        ("# environment: num_agents=9 num_tasks=15 num_depots=3 robots=2", "'robots=2' is not"),
        ("# environment: num_agents=9 num_tasks=15 num_depots=x", "'num_depots=x' is not"),
        ("# environment: num_agents=0 num_tasks=15 num_depots=3", ">= 1, got 0"),
    ],
)
def test_a_malformed_environment_line_is_a_spec_error_naming_the_line(line, fragment):
    with pytest.raises(SpecError, match=fragment) as info:
        read_spec(text=f"G !a\n{line}\n", source="rules.ltl")
    assert str(info.value).startswith("rules.ltl:2: ")


def test_two_environment_lines_must_agree():
    one = format_spec([], environment=Environment(9, 15, 3))
    assert read_spec(text=f"{one}{one}").environment == Environment(9, 15, 3)
    with pytest.raises(SpecError, match="disagrees with line 1"):
        read_spec(text=one + format_spec([], environment=Environment(9, 15, 4)))


@given(st.integers(1, 50), st.integers(1, 50), st.integers(1, 50), ids, ids, ids)
def test_an_environment_names_exactly_the_ids_it_lacks(a, t, d, robot, node, task):
    """ids_outside reports a robot, node or task id exactly when it is at least the count."""
    env = Environment(a, t, d)
    problems = env.ids_outside(f"G !{visit(robot, node)} & F {done(task)}")
    assert any(p.startswith(f"robot {robot} ") for p in problems) == (robot >= a)
    assert any(p.startswith(f"node {node} ") for p in problems) == (node >= t + d)
    assert any(p.startswith(f"task {task} ") for p in problems) == (task >= t)
    assert env.ids_outside("G !visit(*, n0) & F plain & F other(r999)") == ()


@given(st.integers(0, 500), st.integers(0, 500), st.integers(0, 500))
def test_bare_numbers_in_domain_atoms_are_ids_everywhere(robot, node, task):
    """visit(3,12) is visit(r3,n12) and done(5) is done(t5) in formulas, events, the shield and
    clause objects: one meaning, whichever way the atom was written."""
    bare = f"G !visit({robot},{node})"
    assert parse(bare) == parse(f"G !visit(r{robot},n{node})")
    assert parse_atom(f"visit({robot}, {node})") == visit(robot, node)
    assert parse_atom(f"done({task})") == done(task)
    assert Atom("visit", (str(robot), str(node))) == visit(robot, node)
    assert clause_from_formula(bare) == SafetyClause(robot, node)
    shield = Shield({"x": bare})
    assert not shield.allows(visit(robot, node))
    assert not shield.allows(f"visit({robot},{node})")
    assert shield.allows(visit(robot + 1, node))


def test_bare_numbers_keep_wildcards_and_other_atoms_alone():
    """Only visit/2 and done/1 read bare numbers as ids; wildcards and other atoms stay."""
    assert str(parse("visit(*, 7) U done(2)")) == "visit(*,n7) U done(t2)"
    assert str(parse("at(3, 4) & visit(3)")) == "at(3,4) & visit(3)"
