"""Withdrawals as shift leads write them: with the reason after them ("scratch the depot part -
the sensors on depot 3 came back clean"), and aimed at one part of a rule. The reason is a
report: its ids neither name the rule withdrawn nor make a rule of their own. Each test states
the reading the operator meant."""

from __future__ import annotations

import pytest

from tests.nl2ltl_short import assert_every_statement_once, read_message_short


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # the reason after a withdrawal is a report
        (
            "Robot 0 must not enter depot 3 and must not visit task 2. Hmm, scratch the depot "
            "part - the floor sensors on depot 3 came back clean this morning.",
            "r0!t2",
        ),
        (
            "Robot 11 must stay out of depot 1. Task 6 must wait for task 2. Actually, forget "
            "both rules: maintenance already patched robot 11 and the planner handles task 6.",
            "",
        ),
        # a withdrawal of one kind of place of one robot's rule
        ("Robot 8 must avoid task 2 and depot 0. Scratch the depot part.", "r8!t2"),
        ("Robots 3 and 4 must avoid task 2 and depot 0. Drop the task bit.", "r3!d0 r4!d0"),
        ("Robot 5 mustn't visit depot 0 and mustn't visit task 3. Ignore the task part.", "r5!d0"),
        # a rule after the withdrawal stays a rule
        ("Robot 2 must avoid depot 1. Scratch that, robot 2 must avoid depot 2.", "r2!d2"),
    ],
)
def test_withdrawals_with_reasons_and_parts(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)
