"""Cutting a message into statements and telling hard rules from the statements that are not."""

from __future__ import annotations

import pytest

from nl2ltl.mentions import mentions
from nl2ltl.statements import Reason, classify, split_statements
from tests.messages import NOT_RULES

#: Hard rules that look like one of the kinds above and are not.
RULES = [
    "Could you make sure task 22 waits for task 9?",  # a request
    "Hey, robot 3 must avoid depot 1, ok?",  # a tag
    "Robot 9 has a weak battery today, so it must not go to depot 3.",  # today is no window
    "Depot 2 is a no-go zone for robot 10 this afternoon.",
    "Task 3 before task 4, because the aisle would get blocked otherwise.",
    "Send robot 3 to task 5 if you like, but never to depot 2.",
    "Last night robot 6 scraped depot 2, so from now on robot 6 must stay out of depot 2.",
    "Robot 4 must avoid depot 1 and drive slowly; it must never enter depot 1.",
    "As discussed at the 14:00 briefing, robot 2 must avoid task 3.",
    "Once task 4 is done, task 5 can start.",
    "Unless task 3 is done, task 4 cannot start.",
    "Robot 27 should not be dispatched to base 3.",
    "Only if task 1 has been completed may task 2 start.",
]


@pytest.mark.parametrize(
    ("text", "reason"), [(t, r) for r, ts in NOT_RULES.items() for t in ts], ids=str
)
def test_each_kind_of_statement_that_is_not_a_rule_is_named(text, reason):
    """A statement of each kind gets that kind as its reason."""
    assert classify(text) is reason


@pytest.mark.parametrize("text", RULES)
def test_rules_that_look_like_those_kinds_stay_rules(text):
    """Requests, tag questions, reasons, time words that bound no window and a report followed
    by a rule laid down in the present are hard rules."""
    assert classify(text) is None
    assert [s.reason for s in split_statements(text)] == [None] * len(split_statements(text))


@pytest.mark.parametrize(
    ("text", "pieces"),
    [
        (
            "Robot 3 must avoid depot 1. Is depot 2 open? Thanks!",
            [("Robot 3 must avoid depot 1.", None), ("Is depot 2 open?", "question"),
             ("Thanks!", None)],
        ),
        (
            "Robot 6 must stay out of depot 2 - no, depot 3.",
            [("Robot 6 must stay out of depot 2", None), ("no, depot 3.", None)],
        ),
        (
            "Robot 10 must avoid depot 2, no, make that robot 11.",
            [("Robot 10 must avoid depot 2", None), ("no, make that robot 11.", None)],
        ),
        (
            "Task 11 must be done before task 12; robot 4 should avoid depot 0.",
            [("Task 11 must be done before task 12", None),
             ("robot 4 should avoid depot 0.", None)],
        ),
        (
            "Robot 4 prefers depot 2, but robot 3 must avoid depot 2.",
            [("Robot 4 prefers depot 2", "preference"), ("robot 3 must avoid depot 2.", None)],
        ),
        (
            "Although robot 4 prefers T9, unit 1 is barred from base 4!",
            [("Although robot 4 prefers T9,", "preference"),
             ("unit 1 is barred from base 4!", None)],
        ),
        (
            "Robot 3 must avoid depot 1; it charges for two hours.",
            [("Robot 3 must avoid depot 1", None), ("it charges for two hours.", "time window")],
        ),
        (
            "Robot 3 must avoid depot 1; can robot 4 use depot 2?",
            [("Robot 3 must avoid depot 1", None), ("can robot 4 use depot 2?", "question")],
        ),
    ],
)  # fmt: skip
def test_a_message_is_cut_at_sentences_semicolons_dashes_and_mixed_clauses(text, pieces):
    """Sentences, ``;``, spaced dashes and comma-cut corrections start statements; a clause that
    is not a rule and names ids of its own is cut from the rule beside it."""
    got = [(s.text, s.reason and str(s.reason)) for s in split_statements(text)]
    assert got == pieces


@pytest.mark.parametrize(
    "text",
    [
        "Robots 1 - 3 must avoid depot 2.",
        "Chain these: T10, T11, T12, T13 - one after the other.",
        "Task 8, then 9, then 10, then 11.",
        "Keep AGV 8 off task 22 or task 23 - they are being restocked.",
        "Tasks 2, 4 and 6 must all be completed before task 8.",
        "Approx. 5 pallets wait at depot 1 for robot 2.",
    ],
)
def test_lists_ranges_and_orderings_stay_one_statement(text):
    """A range, a chain, a list and a dash before words that name nothing are never cut."""
    assert [s.text for s in split_statements(text)] == [text]


def test_statements_are_numbered_and_locate_their_text():
    """Each statement is numbered from 1 and its span is where its text sits in the message."""
    text = "  Hi all.\nRobot 3 must avoid depot 1;  robot 4 must avoid task 2.  "
    got = split_statements(text)
    assert [s.number for s in got] == [1, 2, 3]
    assert all(text[s.start : s.end] == s.text for s in got)
    assert split_statements("") == () == split_statements("   \n ")
    with pytest.raises(TypeError, match="text must be a str"):
        split_statements(None)  # type: ignore[arg-type]


def test_mentions_read_nouns_prefixed_ids_lists_and_ranges():
    """Mentions give the kind and ids of "robot 3", "R3", "tasks 4 and 5" and "depots 0-2", not
    of quantities or times."""
    got = mentions("R3 and robots 4, 5 must avoid depots 0-2 and delivery point 7 by 14:00")
    assert [(m.kind, m.ids) for m in got] == [
        ("robot", (3,)),
        ("robot", (4, 5)),
        ("depot", (0, 1, 2)),
        ("task", (7,)),
    ]
    assert mentions("3 pallets for 14:00") == ()


def test_each_reason_reads_in_words():
    """Every reason has words for people, and prints as its value."""
    assert all(r.words and str(r) == r.value for r in Reason)
