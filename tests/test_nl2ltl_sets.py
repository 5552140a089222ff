"""Sets of ids named by what they leave out (nl2ltl.sets), and long lists of ids (nl2ltl.ranges),
read through the shipped translator."""

from __future__ import annotations

import re

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from nl2ltl.normalise import normalise
from nl2ltl.ranges import MAX_COMMA_LIST, listed
from nl2ltl.schema import Environment
from nl2ltl.sets import write_out_sets
from tests.nl2ltl_short import SIZES, read_short

ENV = Environment(**SIZES)
ROBOTS = range(SIZES["num_agents"])


def _others(*spared: int, place: str) -> list[str]:
    return [f"r{r}!{place}" for r in ROBOTS if r not in spared]


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("Robots 0 to 5 except 2 must avoid depot 1.", [f"r{r}!d1" for r in (0, 1, 3, 4, 5)]),
        (
            "Robots 10 through 15, but not robot 13, must stay out of task 4.",
            [f"r{r}!t4" for r in (10, 11, 12, 14, 15)],
        ),
        ("Robots 3, 4, 5 and 6, but not 5, must avoid task 2.", ["r3!t2", "r4!t2", "r6!t2"]),
        ("Robots 1 to 3 but not 2 avoid depot 1.", ["r1!d1", "r3!d1"]),
        ("Robots 1 through 4 other than 3 avoid depot 2.", ["r1!d2", "r2!d2", "r4!d2"]),
        ("Robots 7-9 excluding 8 must never enter task 11.", ["r7!t11", "r9!t11"]),
        ("Tasks 3-7 apart from 5 are off limits for robot 2.", [f"r2!t{t}" for t in (3, 4, 6, 7)]),
        ("Tasks 2 to 6 except 4 must come before task 10.", ["2<10", "3<10", "5<10", "6<10"]),
        ("Keep R1-R4 out of D2, except R3.", ["r1!d2", "r2!d2", "r4!d2"]),
        ("Robots 1, 2 and 3 - except robot 2 - must avoid depot 0.", ["r1!d0", "r3!d0"]),
        ("All robots other than 2 and 6 must avoid depot 3.", _others(2, 6, place="d3")),
        (
            "Every robot except robots 0 through 9 must avoid task 7.",
            [f"r{r}!t7" for r in range(10, 20)],
        ),
        ("Any robot but 5 must stay out of task 1.", _others(5, place="t1")),
        ("Keep all robots except R2 out of D1.", _others(2, place="d1")),
        ("Robots other than 1 and 2 must avoid depot 3.", _others(1, 2, place="d3")),
        ("The robots except robot 4 must stay out of depot 1.", _others(4, place="d1")),
        ("Robots, except robot 4, must avoid depot 1.", _others(4, place="d1")),
        ("Everyone except robot 4 must avoid depot 2.", _others(4, place="d2")),
        ("All except robot 4 must avoid depot 2.", _others(4, place="d2")),
        (
            "Robot 4 must stay away from any depot except depot 1.",
            ["r4!d0", "r4!d2", "r4!d3", "r4!d4"],
        ),
        ("Robot 2 must avoid all depots except depot 0.", ["r2!d1", "r2!d2", "r2!d3", "r2!d4"]),
        ("Robot 3 must avoid depots except depot 2.", ["r3!d0", "r3!d1", "r3!d3", "r3!d4"]),
        ("Every robot must avoid depot 1, except for robots 3 and 4.", _others(3, 4, place="d1")),
        ("No robot except 3 goes near depot 1 today.", _others(3, place="d1")),
        ("No robot other than 3 may enter depot 1.", _others(3, place="d1")),
        ("no robot except robot 3 is to enter depot 1", _others(3, place="d1")),
        ("Nobody but robot 2 is allowed in task 6.", _others(2, place="t6")),
        ("No robot may enter depot 1 except robot 3.", _others(3, place="d1")),
        ("Nobody may use depot 2, apart from robot 7.", _others(7, place="d2")),
    ],
)
def test_the_translator_reads_a_set_with_an_exception_as_the_ids_it_keeps(text, expected):
    """A range, a list, a whole kind ("every robot", "the robots", "everyone") or a negated kind
    ("no robot except 3 may") less an exception is read as the ids it keeps, never as the ids
    it spares."""
    assert read_short(text) == expected


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("Robot 4 may enter any depot except depot 1.", ["r4!d1"]),
        ("Robot 5 may visit every task except task 3.", ["r5!t3"]),
    ],
)
def test_a_permission_over_a_set_bans_what_it_leaves_out(text, expected):
    """ "May enter any depot except depot 1" bans depot 1, as the tagger reads it unrewritten."""
    assert read_short(text) == expected


@pytest.mark.parametrize(
    "text",
    [
        "Those robots except 4 must avoid depot 1.",
        "The new robots except 4 must avoid depot 1.",
        "Two robots other than robot 4 must go to depot 1.",
    ],
)
def test_a_set_that_is_not_known_makes_no_rule_of_the_ids_it_spares(text):
    """Where the set an exception is taken from is not known ("those robots"), the exception
    goes: no clause names the robot it spares, as one would if it were read as written."""
    assert read_short(text) == []


def test_without_the_environment_a_set_over_a_whole_kind_loses_its_exception():
    """The ids of "every robot" are the environment's: with it the set is written out, and
    without it the exception goes rather than be read as the rule's robot."""
    text = "Every robot other than 2 must avoid depot 1."
    assert normalise(text) == "Every robot must avoid depot 1."
    subject = normalise(text, ENV).split(" must ")[0]
    assert re.findall(r"\d+", subject) == [str(r) for r in ROBOTS if r != 2]


_SET_FORMS = st.sampled_from(
    [
        "All robots except {ex} must avoid depot 1.",
        "Every robot other than {ex} must stay out of depot 1.",
        "Robots other than {ex} must never enter depot 1.",
        "No robot except {ex} may enter depot 1.",
        "No robot may enter depot 1, apart from {ex}.",
        "Robots 0 to 19, but not {ex}, must avoid depot 1.",
    ]
)


@settings(max_examples=60, deadline=None)
@given(form=_SET_FORMS, spared=st.sets(st.sampled_from(ROBOTS), min_size=1, max_size=4))
def test_the_ids_of_an_exception_are_exactly_the_ids_spared(form, spared):
    """For any robots spared, in any of the forms of a set with an exception, the translator
    bans depot 1 to every other robot of the environment and to none of those spared."""
    ids = sorted(spared)
    ex = (
        "robot " + listed([str(r) for r in ids])
        if len(ids) == 1
        else "robots " + listed([str(r) for r in ids])
    )
    assert read_short(form.format(ex=ex)) == _others(*ids, place="d1")


@settings(max_examples=40, deadline=None)
@given(
    frame=st.sampled_from(
        [
            ("Robot 3 must avoid tasks {ids}.", "r3!t{}"),
            ("Tasks {ids} are off limits for robot 3.", "r3!t{}"),
            ("Tasks {ids} must come before task 39.", "{}<39"),
            ("Task 39 must be done before tasks {ids}.", "39<{}"),
            ("Robots {ids} must avoid depot 2.", "r{}!d2"),
        ]
    ),
    ids=st.lists(st.integers(0, 19), min_size=2, max_size=19, unique=True),
)
def test_a_written_list_of_any_length_is_read_as_one_list(frame, ids):
    """A list as :func:`listed` writes it, however long, is read as one list of the rule's ids:
    no long run of tasks becomes a chain."""
    text, clause = frame
    ids = sorted(ids)
    assert read_short(text.format(ids=listed([str(i) for i in ids]))) == [
        clause.format(i) for i in ids
    ]


def test_a_long_list_is_written_with_and_between_its_ids():
    """Up to :data:`MAX_COMMA_LIST` ids are written with commas, more with "and" each time."""
    short = [str(i) for i in range(MAX_COMMA_LIST)]
    assert listed(short) == ", ".join(short[:-1]) + " and " + short[-1]
    assert listed([*short, "99"]) == " and ".join([*short, "99"])
    with pytest.raises(ValueError, match="at least one item"):
        listed([])


def test_every_task_but_one_is_read_as_bans_not_as_a_chain():
    """ "Every task except task 4" in an environment of 40 tasks is 39 bans."""
    assert read_short("Robot 3 must avoid every task except task 4.") == [
        f"r3!t{t}" for t in range(40) if t != 4
    ]


def test_write_out_sets_refuses_no_text():
    """A text that is not a string is a TypeError saying what it got."""
    with pytest.raises(TypeError, match="text must be a str, got bytes"):
        write_out_sets(b"robots 1 and 2 except 2")  # type: ignore[arg-type]
