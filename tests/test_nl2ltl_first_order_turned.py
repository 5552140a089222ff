""" "Flip the first one" turns the first precedence stated around: the first statement of
precedences, or the first precedence of the only such statement where it states several."""

from __future__ import annotations

import pytest

from tests.nl2ltl_short import read_message_short


@pytest.mark.parametrize("verb", ["flip", "reverse", "invert"])
@pytest.mark.parametrize(
    ("orders", "expected"),
    [
        ("task 1 before task 2, task 4 before task 5.", "2<1 4<5"),
        ("task 1 before task 2 and task 4 before task 5.", "2<1 4<5"),
        ("task 1 then task 2 then task 3.", "2<1 2<3"),
        ("task 1 before task 2. task 4 before task 5.", "2<1 4<5"),
        ("task 1 before task 2.", "2<1"),
    ],
)
def test_the_first_one_is_the_first_precedence_stated(
    verb: str, orders: str, expected: str
) -> None:
    assert read_message_short(f"{orders} {verb} the first one") == expected


def test_the_second_one_of_a_comma_joined_pair_is_its_second_precedence() -> None:
    assert read_message_short(
        "task 1 before task 2, task 4 before task 5. flip the second one"
    ) == ("1<2 5<4")
