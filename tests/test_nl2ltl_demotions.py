"""A later statement that says how hard the statement before it is: a rule said to be a
preference, or to hold only at some times, gives no clause and is set aside with that reason;
a hedged statement said to be a hard rule after all gives its clause."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from nl2ltl import get_translator, read_message
from nl2ltl.demotions import demoted, promoted, unhedged
from nl2ltl.reasons import Reason
from tests.nl2ltl_short import MESSAGE_ENV, assert_every_statement_once, read_message_short


@pytest.mark.parametrize(
    ("said", "reason"),
    [
        ("Well, it's more of a preference really.", Reason.PREFERENCE),
        ("Actually that's just a preference, not a hard rule.", Reason.PREFERENCE),
        ("That's only a suggestion.", Reason.PREFERENCE),
        ("Only between 9 and 5 though.", Reason.TIME_WINDOW),
        ("Hmm, only during the night shift.", Reason.TIME_WINDOW),
        ("But only on weekends.", Reason.TIME_WINDOW),
    ],
)
def test_a_rule_said_to_be_no_hard_rule_gives_no_clause(said: str, reason: Reason) -> None:
    text = f"Task 1 before task 2. Robot 3 must avoid depot 1. {said}"
    assert read_message_short(text) == "1<2"
    reading = read_message(text, MESSAGE_ENV, translator=get_translator("default"))
    assert [(k.statement.number, k.reason) for k in reading.skipped] == [(2, reason)]
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    "text",
    [
        "Robot 3 should ideally avoid depot 1. Actually make that a hard rule.",
        "Robot 3 should ideally avoid depot 1. Scratch the ideally, it's a must.",
        'Robot 3 should avoid depot 1 if possible. No, strike "if possible" - it must.',
    ],
)
def test_a_hedged_statement_said_to_be_a_hard_rule_gives_its_clause(text: str) -> None:
    assert read_message_short(text) == "r3!d1"
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    "text",
    [
        "Robot 3 must avoid depot 1. Is depot 2 open?",
        "Robot 3 must avoid depot 1. Robot 4 only between 9 and 5.",
        "Robot 3 must avoid depot 1. Thanks, that's all.",
    ],
)
def test_other_statements_leave_the_rule_before_them(text: str) -> None:
    assert "r3!d1" in read_message_short(text)


@given(st.sampled_from(["ideally ", "preferably ", ""]), st.integers(0, 11), st.integers(0, 3))
def test_unhedged_keeps_the_rule_words(hedge: str, robot: int, depot: int) -> None:
    assert unhedged(f"Robot {robot} should {hedge}avoid depot {depot}.") == (
        f"Robot {robot} should avoid depot {depot}."
    )


def test_plain_statements_are_neither_demotions_nor_promotions() -> None:
    for said in ("Thanks!", "See you tomorrow.", "That's all for today."):
        assert demoted(said, None) is None
        assert not promoted(said)
