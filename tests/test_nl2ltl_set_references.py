"""A correction that names its new set by the set of the rule before keeps exactly the ids it
describes (nl2ltl.set_references)."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from nl2ltl.set_references import written_out_set
from tests.nl2ltl_short import read_message_short


def _bans(robots: list[int], depot: int = 1) -> str:
    return " ".join(f"r{r}!d{depot}" for r in robots)


@settings(max_examples=30, deadline=None)
@given(
    start=st.integers(min_value=0, max_value=5),
    size=st.integers(min_value=3, max_value=6),
    data=st.data(),
)
def test_all_of_them_except_keeps_the_others(start: int, size: int, data: st.DataObject) -> None:
    robots = list(range(start, start + size))
    left_out = data.draw(st.sampled_from(robots))
    last = start + size - 1
    text = f"robots {start}-{last} stay out of depot 1. all of them except {left_out} actually"
    kept = sorted(f"r{r}!d1" for r in robots if r != left_out)
    assert read_message_short(text, sort=True) == " ".join(kept)


@pytest.mark.parametrize(("parity", "kept"), [("even", [0, 2, 4]), ("odd", [1, 3, 5])])
def test_just_the_even_or_odd_ones_keeps_that_parity(parity: str, kept: list[int]) -> None:
    text = f"robots 0 to 5 never enter depot 3. correction - just the {parity} ones"
    assert read_message_short(text) == _bans(kept, depot=3)


@pytest.mark.parametrize("widen", ["widen it: 7 to 9", "extend it to 7-9, thanks"])
def test_widening_to_a_range_makes_the_set_that_range(widen: str) -> None:
    assert read_message_short(f"robots 7, 8 stay out of depot 2. {widen}") == _bans(
        [7, 8, 9], depot=2
    )


@pytest.mark.parametrize(
    ("body", "before"),
    [
        ("all of them except 9", ["robots 0-4 stay out of depot 1."]),  # 9 is not one of them
        ("all of them except 3", ["robot 3 stays out of depot 1."]),  # no set before
        ("all of them except robot 3", ["robots 0-4 stay out of depot 1."]),  # names its ids
        ("keep the even ones in mind", ["robots 0-4 stay out of depot 1."]),
        ("widen it: 20 to 25", ["robots 0-4 stay out of depot 1."]),  # not a widening of it
    ],
)
def test_what_describes_no_new_set_of_the_rule_before_is_left_alone(
    body: str, before: list[str]
) -> None:
    assert written_out_set(body, before) == body


@pytest.mark.parametrize("both", ["no wait, both 7 and 8", "7 and 8 both, actually"])
def test_both_of_two_bare_ids_takes_the_kind_they_were_named_as(both: str) -> None:
    text = f"robot 7 shouldn't go to depot 1. no, robot 8. {both}"
    assert read_message_short(text, sort=True) == "r7!d1 r8!d1"


def test_both_of_ids_named_as_two_kinds_is_left_alone() -> None:
    said = ["task 7 before task 8.", "robot 7 must avoid depot 1."]
    assert written_out_set("both 7 and 8", [], said=said) == "both 7 and 8"


@pytest.mark.parametrize("fix", ["no, 6 before 5", "no, that's wrong, 6 goes before 5"])
def test_a_precedence_written_bare_after_task_orders_is_of_tasks(fix: str) -> None:
    text = f"task 4 before task 5\nand 5 before 6\n{fix}"
    assert read_message_short(text) == "4<5 6<5"


def test_bare_numbers_named_before_as_another_kind_are_left_alone() -> None:
    said = ["robot 4 must avoid depot 5."]
    assert written_out_set("4 before 5", [], said=said) == "4 before 5"


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("robot 3 must avoid depot 1. that's wrong, robot 4 must avoid depot 1", "r4!d1"),
        ("robot 3 must avoid depot 1. that's wrong", ""),
        ("robot 3 must avoid depot 1. that was a mistake, depot 2", "r3!d2"),
    ],
)
def test_thats_wrong_withdraws_alone_and_corrects_before_ids(text: str, expected: str) -> None:
    assert read_message_short(text) == expected
