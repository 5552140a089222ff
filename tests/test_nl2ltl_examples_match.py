"""Training labels of the tagger view (nl2ltl.training.examples): a statement's ids are found
among the view's numbers by value, and a number of the same value elsewhere in the message
(a report, a quantity) is not taken for them."""

from __future__ import annotations

from hypothesis import given
from hypothesis import strategies as st

from nl2ltl.training.examples import _match


def roles(view, statements):
    spans = _match(view, statements)
    assert spans is not None
    return [(view[s["start"] : s["end"]], s["role"], s["group"]) for s in spans]


@given(st.integers(0, 30), st.integers(0, 30), st.integers(0, 60), st.sampled_from(["R", "robot "]))
def test_a_report_naming_a_statements_robot_before_it_takes_none_of_its_ids(a, b, c, noun):
    """ "The battery of R{a} is low" before "R{a} and R{b} are restricted from T{c}": the report's
    number gets no role, the statement's numbers their own, whatever the ids."""
    view = f"The battery of {noun}{a} is low. {noun}{a} and {noun}{b} are restricted from T{c}."
    statement = [("robot", a), ("robot", b), ("task", c)]
    got = roles(view, [statement])
    assert got[0][1:] == ("none", -1)
    assert [r for _, r, _ in got[1:]] == ["robot", "robot", "task"]


def test_a_number_takes_only_a_role_its_id_noun_allows_and_prefers_one_with_a_noun():
    """ "6 kg" (no id noun) and "T6" (a task's) against a statement with task 6, and "AGV 6" (a
    robot's) against the next one with robot 6."""
    view = (
        "Since the floor carries at most 6 kg, AGV 7 and AGV 2 are not permitted to enter T16 "
        "or T6. AGV 6 must stay out of hub 3."
    )
    first = [("robot", 7), ("robot", 2), ("task", 16), ("task", 6)]
    got = roles(view, [first, [("robot", 6), ("depot", 3)]])
    assert [(r, g) for _, r, g in got] == [
        ("none", -1),
        ("robot", 0),
        ("robot", 0),
        ("task", 0),
        ("task", 0),
        ("robot", 1),
        ("depot", 1),
    ]


def test_statements_the_numbers_do_not_hold_give_no_labels():
    assert _match("Robot 3 must avoid task 4.", [[("robot", 3), ("task", 5)]]) is None
    assert _match("Task 4 before task 3.", [[("pred", 3), ("succ", 4)]]) is not None
    assert _match("Robot 4 must avoid task 3.", [[("task", 3)], [("robot", 4)]]) is None
