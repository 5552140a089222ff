"""The frames of a chat, an e-mail or a radio call are not statements, and shorthand fixes read
as the corrections they write (nl2ltl.message_marks)."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from nl2ltl.message_marks import plain_message
from tests.nl2ltl_short import assert_every_statement_once, read_message_short


@settings(max_examples=25, deadline=None)
@given(
    word=st.sampled_from(["Update", "EDIT", "Edit", "PS", "Note", "update"]),
    number=st.integers(min_value=0, max_value=11),
)
def test_the_number_of_a_heading_is_never_an_id(word: str, number: int) -> None:
    rule = "Robot 9 is barred from depot 1 and depot 3."
    for rest in ("only depot 3", "task 4 before task 6"):
        numbered = read_message_short(f"{rule} {word} {number}: {rest}")
        assert numbered == read_message_short(f"{rule} {word}: {rest}")


@pytest.mark.parametrize("word", ["Update", "EDIT"])
def test_a_numbered_update_narrows_the_rule_before(word: str) -> None:
    # "Update 2: only depot 3": 2 names no robot
    text = f"Update: robot 9 is barred from depot 1 and depot 3. {word} 2: only depot 3"
    assert read_message_short(text) == "r9!d3"


@pytest.mark.parametrize("heading", ["Update 2:", "Update:", "EDIT:", "PS 1:"])
@pytest.mark.parametrize(
    "fix", ["my bad, I meant task 3 before task 2", "sorry, I mean task 3 before task 2"]
)
def test_a_heading_before_a_corrections_own_words_adds_nothing(heading: str, fix: str) -> None:
    text = f"Robot 9 must avoid depot 3. Task 2 before task 3. {heading} {fix}"
    assert read_message_short(text) == "r9!d3 3<2"


@pytest.mark.parametrize(
    ("thread", "plain"),
    [
        (
            "Sam: robot 2 never goes to depot 3\nLee: no, it's robot 4\nSam: ok",
            "robot 2 never goes to depot 3\nno, it's robot 4\nok",
        ),
        (
            "Ana: task 4 before task 5\nBen: and task 6 before task 7\nAna: thanks",
            "task 4 before task 5\nand task 6 before task 7\nthanks",
        ),
    ],
)
def test_a_thread_reads_as_its_lines_without_their_speakers(thread: str, plain: str) -> None:
    assert read_message_short(thread) == read_message_short(plain)
    assert_every_statement_once(thread)


def test_the_first_run_of_a_thread_reads_the_later_speakers_fix() -> None:
    assert read_message_short("Sam: robot 2 never goes to depot 3\nLee: no, it's robot 4") == (
        "r4!d3"
    )


@pytest.mark.parametrize(
    "withdrawal",
    [
        "Lee: Sam's one is wrong, drop it",
        "Sam: scrap mine",
        "Lee: Sam's one is wrong, drop it\nSam: fair, scrap mine",
    ],
)
def test_a_speakers_rule_taken_back_by_name_is_that_speakers_rule(withdrawal: str) -> None:
    text = f"Lee: robot 1 can't do depot 2\nSam: and robot 2 can't do task 4\n{withdrawal}"
    assert read_message_short(text) == "r1!d2"


@pytest.mark.parametrize(
    "thread",
    [
        "[10:32] Sam: robot 2 never goes to depot 3\n[10:33] Lee: no, it's robot 4",
        "<Sam> robot 2 never goes to depot 3\n<Lee> no, it's robot 4",
        "Sam (ops): robot 2 never goes to depot 3\nLee (floor): no, it's robot 4",
    ],
)
def test_speakers_with_times_handles_or_roles_are_speakers(thread: str) -> None:
    assert read_message_short(thread) == "r4!d3"


def test_a_bracketed_arrow_whose_number_is_not_named_before_is_left() -> None:
    assert plain_message("tasks (4 -> 14)") == "tasks (4 -> 14)"


def test_a_speaker_addressed_is_not_read_as_a_statement() -> None:
    assert plain_message("Ana: x\nBen: y\nAna: Ben, no, task 6") == (
        "     x\n     y\n          no, task 6"
    )


def test_a_line_that_only_names_a_speaker_is_no_thread() -> None:
    # one "Name:" line is a heading, not a thread: left as it is
    assert plain_message("Ops: robot 3 must avoid depot 1") == "Ops: robot 3 must avoid depot 1"


@pytest.mark.parametrize(
    "text",
    [
        "Morning: robot 3 must avoid depot 1\nAfternoon: robot 4 must avoid depot 1",
        "Robots: 3 and 4\nTasks: 5 then 6",
    ],
)
def test_lines_headed_by_times_or_id_nouns_are_no_thread(text: str) -> None:
    assert plain_message(text) == text


def test_a_quoted_line_that_repeats_an_earlier_one_is_no_second_rule() -> None:
    text = "robot 7 shouldn't go to depot 1\n> robot 7 shouldn't go to depot 1\nno, robot 8"
    assert read_message_short(text) == "r8!d1"
    assert_every_statement_once(text)


def test_a_quoted_line_of_its_own_is_still_read() -> None:
    assert read_message_short("> robot 7 shouldn't go to depot 1") == "r7!d1"


@pytest.mark.parametrize(
    ("shorthand", "fixed"),
    [
        ("robot 5 must not visit task 4 (not 4 - 14)", "r5!t14"),
        ("task 10 then task 12 then task 14. (not 12 - 13)", "10<13 13<14"),
        ("order: task 6 then task 2. not 2, 9", "6<9"),
        ("task 5 must precede task 10.\nEDIT: s/10/11/", "5<11"),
        ("robot 2 must avoid depot 1. s/robot 2/robot 3/", "r3!d1"),
        ("robot 1 out of depot 0 -> robot 1 out of depot 3 (corrected)", "r1!d3"),
        ("robot 5 must not visit task 4 (4 -> 14)", "r5!t14"),
        ("robot 5 must not visit task 4 (not 4, 14)", "r5!t14"),
        ("robot 5 must not visit task 4 (not 4 but 14)", "r5!t14"),
        ("robot 5 must not visit task 4. EDIT: 4 should be 14", "r5!t14"),
    ],
)
def test_a_shorthand_fix_replaces_the_number_it_names(shorthand: str, fixed: str) -> None:
    # the old number gives no clause, and the shorthand is not read as ids of its own
    assert read_message_short(shorthand, sort=True) == " ".join(sorted(fixed.split()))
    assert_every_statement_once(shorthand)


def test_an_arrow_without_a_fix_mark_is_still_an_order() -> None:
    assert plain_message("task 4 -> task 5") == "task 4 -> task 5"


@pytest.mark.parametrize(
    "call",
    [
        "base to ops, r3 keep clear of depot one, over. correction, depot zero, over.",
        "r3 keep clear of depot one, over. correction, depot zero, over and out",
    ],
)
def test_a_radio_calls_procedure_words_are_not_read(call: str) -> None:
    assert read_message_short(call) == "r3!d0"


def test_plain_message_refuses_what_is_not_text() -> None:
    with pytest.raises(TypeError, match="text must be a str"):
        plain_message(b"robot 1")  # type: ignore[arg-type]
