"""The error messages of the clause schema name clauses as `nl2ltl translate` numbers them."""

from __future__ import annotations

import json

import pytest

from nl2ltl.cli import main
from nl2ltl.schema import AnswerError, Environment, UnknownIdError, check_clauses, parse_answer

ENV = Environment(num_agents=12, num_tasks=30, num_depots=4)
SAFE = {"type": "safety", "agent_id": 1, "node_id": 2}


@pytest.mark.parametrize(
    ("bad", "message"),
    [
        (
            {"type": "safety", "agent_id": 1},
            "clause 2: safety clause needs exactly the keys ['agent_id', 'node_id', 'type']; "
            "missing ['node_id'], unexpected []",
        ),
        (
            {"type": "sequential", "predecessor_task_id": -1, "successor_task_id": 3},
            "clause 2: sequential clause field 'predecessor_task_id' must be a non-negative int, "
            "got -1",
        ),
    ],
)
def test_a_malformed_clause_is_named_by_its_place_counted_from_one(bad, message):
    """parse_answer and check_clauses name the second clause "clause 2", the exact message."""
    with pytest.raises(AnswerError) as err:
        parse_answer(json.dumps([SAFE, bad]))
    assert str(err.value) == message
    with pytest.raises(AnswerError) as err:
        check_clauses([SAFE, bad], ENV)
    assert str(err.value) == message


@pytest.mark.parametrize(
    ("bad", "message"),
    [
        (
            {"type": "safety", "agent_id": 40, "node_id": 2},
            "clause 2: robot 40 does not exist (the environment has robots 0..11)",
        ),
        (
            {"type": "safety", "agent_id": 1, "node_id": 34},
            "clause 2: node 34 does not exist (the environment has nodes 0..33)",
        ),
        (
            {"type": "sequential", "predecessor_task_id": 4, "successor_task_id": 30},
            "clause 2: task 30 does not exist (the environment has tasks 0..29)",
        ),
    ],
)
def test_an_id_outside_the_environment_is_named_by_its_clause_counted_from_one(bad, message):
    """check_clauses names the second clause "clause 2" when one of its ids does not exist."""
    with pytest.raises(UnknownIdError) as err:
        check_clauses([SAFE, bad], ENV)
    assert str(err.value) == message


def test_cli_names_the_statement_it_refuses_and_prints_the_others(capsys):
    """`nl2ltl translate` prints the clauses of the statements it could read from "1."; its
    refusal of the second statement names it by number and text."""
    text = "Task 4 must be finished before task 9; robot 40 may not enter depot 1."
    assert main(["translate", "--agents", "12", "--tasks", "30", "--depots", "4", text]) == 2
    captured = capsys.readouterr()
    assert captured.out == "1. task 4 must be completed before task 9\n   !done(t9) U done(t4)\n"
    assert captured.err.splitlines()[0] == (
        'nl2ltl translate: statement 2 ("robot 40 may not enter depot 1."): robot 40 does not '
        "exist (the environment has robots 0..11)"
    )
