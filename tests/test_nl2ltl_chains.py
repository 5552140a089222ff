"""Readings of chains of tasks and of long messages that mix rules with what is not one,
through the shipped translator: each test states the reading it checks. The messages are not
those of the development sets (``nl2ltl/data/operator_dev*.jsonl``)."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from nl2ltl import Reason, get_translator, read_message
from nl2ltl.mentions import mentions
from nl2ltl.normalise import normalise
from nl2ltl.reasons import classify
from tests.nl2ltl_short import MESSAGE_ENV, read_message_short

E = MESSAGE_ENV


def _read(text: str) -> str:
    return read_message_short(text)


def _reasons(text: str) -> list[Reason]:
    reading = read_message(text, E, translator=get_translator("default"))
    return [k.reason for k in reading.skipped]


def _task_ids(text: str) -> set[int]:
    return {i for m in mentions(text) if m.kind == "task" for i in m.ids}


_VERBS = ["unblocks", "unlocks", "blocks", "frees up", "opens up", "feeds into", "leads into"]
_PASSIVES = ["unlocked", "unblocked", "enabled", "freed up", "released", "triggered"]


@settings(max_examples=60, deadline=None)
@given(
    ids=st.lists(st.integers(0, 29), min_size=3, max_size=3, unique=True),
    verb=st.sampled_from(_VERBS),
    modal=st.sampled_from(["", "must ", "has to ", "will "]),
)
def test_a_verb_of_order_puts_its_subject_first_in_any_number(ids, verb, modal):
    a, b, c = ids
    base = verb.replace("s ", " ").removesuffix("s") if modal else verb
    assert _read(f"Task {a} {modal}{base} task {b}.") == f"{a}<{b}"
    plural = verb.replace("s ", " ").removesuffix("s")  # "tasks 3 and 4 feed into task 9"
    assert _read(f"Tasks {a} and {c} {plural} task {b}.") == f"{a}<{b} {c}<{b}"


@settings(max_examples=60, deadline=None)
@given(
    ids=st.lists(st.integers(0, 29), min_size=2, max_size=2, unique=True),
    verb=st.sampled_from(_PASSIVES),
    aux=st.sampled_from(["is", "gets", "must be", "can only be"]),
)
def test_the_passive_of_a_verb_of_order_puts_the_agent_first(ids, verb, aux):
    a, b = ids
    assert _read(f"Task {b} {aux} {verb} by task {a}.") == f"{a}<{b}"


@settings(max_examples=40, deadline=None)
@given(
    ids=st.lists(st.integers(0, 29), min_size=4, max_size=4, unique=True),
    verb=st.sampled_from(["must be done before", "has to come after", "is preceded by"]),
    sep=st.sampled_from([", and ", "; ", " and "]),
)
def test_a_second_order_that_leaves_out_its_verb_takes_the_first_ones(ids, verb, sep):
    a, b, c, d = ids
    first, second = (f"{a}<{b}", f"{c}<{d}")
    if "after" in verb or "preceded" in verb:
        first, second = (f"{b}<{a}", f"{d}<{c}")
    prep = verb.rsplit(None, 1)[1]
    assert _read(f"Task {a} {verb} task {b}{sep}task {c} {prep} task {d}.") == f"{first} {second}"


@settings(max_examples=60, deadline=None)
@given(
    ids=st.lists(st.integers(0, 29), min_size=3, max_size=3, unique=True),
    form=st.sampled_from(
        [
            "Tasks {a} and {c} feed into task {b}.",
            "Task {b} is unlocked by task {a} and task {c}.",
            "Task {b} is preceded by task {a}, and task {a} by task {c}.",
            "Task {b}'s prerequisite is task {a}.",
            "Task {a} must unblock task {b}; task {b} must unblock task {c}.",
        ]
    ),
)
def test_rewriting_an_order_adds_no_task(ids, form):
    a, b, c = ids
    text = form.format(a=a, b=b, c=c)
    assert _task_ids(normalise(text, E)) == _task_ids(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # an order that goes on from the last task of the statement before
        ("Start with task 6. Then task 2. After that, tasks 8 and 9.", "6<2 2<8 2<9"),
        ("Task 12 goes first. Next, job 13.", "12<13"),
        # ... but not from a ban, nor when the statement is an order of its own
        ("Robot 1 must avoid task 4. Then task 6 before task 7.", "r1!t4 6<7"),
        ("Task 3 before task 5. Then robot 2 must keep out of depot 0.", "3<5 r2!d0"),
        # "X's prerequisite is Y"
        ("Job 22's prerequisite is job 20.", "20<22"),
        # "after those" is the tasks just named, "it" the task the order before was about
        ("Once task 1 is done, do tasks 3 and 4; after those, task 9.", "1<3 1<4 3<9 4<9"),
        ("Task 15 comes after task 14; it must also precede task 16.", "14<15 15<16"),
        ("Task 6 is last; tasks 2 and 3 must come before it.", "2<6 3<6"),
    ],
)
def test_orders_across_statements_and_possessives(text, want):
    assert _read(text) == want


@pytest.mark.parametrize(
    ("text", "want", "reasons"),
    [
        # a rule that lasts until an event is a window: no clause
        (
            "Robot 6 must stay out of depot 1 until the spill is mopped up.",
            "",
            [Reason.TIME_WINDOW],
        ),
        ("Keep robot 2 away from depot 3 till it has been repaired.", "", [Reason.TIME_WINDOW]),
        # "until further notice" and "until task N is done" are not such events
        ("Robot 6 must stay out of depot 1 until further notice.", "r6!d1", []),
        ("Task 9 may not begin until task 4 is finished.", "4<9", []),
        # a hedged deadline after an order softens the deadline, not the order
        (
            "Task 11 must be finished before task 15, preferably by 14:00.",
            "11<15",
            [Reason.TIME_WINDOW],
        ),
        # a hedge with no deadline still scopes over its sentence
        ("Task 11 must be finished before task 15, if possible.", "", [Reason.PREFERENCE]),
        # a window written after ", but only", or as "only this afternoon"
        (
            "Robot 7 must avoid depot 2, but only this evening. Robot 8 must avoid depot 2.",
            "r8!d2",
            [Reason.TIME_WINDOW],
        ),
        ("Robot 9 must avoid depot 0 just for today.", "", [Reason.TIME_WINDOW]),
        # ... but "tonight" alone names the shift the rules are for
        ("Plan for tonight: task 3, then task 1.", "3<1", []),
        # bare hours of a span
        ("Robot 3 must keep out of depot 1 from 8 to 4.", "", [Reason.TIME_WINDOW]),
        ("Robots from 2 to 4 must keep out of depot 1.", "r2!d1 r3!d1 r4!d1", []),
        # a plan of what a robot will do is not a ban
        ("Robot 10 will go to depot 3 at 11:15 to charge.", "", [Reason.TIME_WINDOW]),
        ("Robot 10 will never enter depot 3.", "r10!d3", []),
        # a time of day on the rule's own place is a window; one in a reason beside it is not
        ("Robot 3 must keep out of depot 2 at 15:30.", "", [Reason.TIME_WINDOW]),
        ("As the truck leaves at 09:00, task 6 must precede task 8.", "6<8", []),
        ("Robot 2 must keep out of depot 1 at around 14:00.", "", [Reason.TIME_WINDOW]),
        ("Robot 2 must never enter depot 1 (logged at 21:10).", "r2!d1", []),
        # "unless" with a condition of its own, but not "unless told otherwise" or a task
        ("Robot 4 must avoid depot 3 unless depot 3 is empty.", "", [Reason.HYPOTHETICAL]),
        ("Robot 4 must avoid depot 3 unless told otherwise.", "r4!d3", []),
        ("Task 12 cannot start unless task 11 is finished.", "11<12", []),
        # a hedge in the words of an opinion
        ("I reckon robot 5 should keep out of task 2.", "", [Reason.PREFERENCE]),
    ],
)
def test_windows_plans_deadlines_and_hedges_are_not_hard_rules(text, want, reasons):
    assert _read(text) == want
    assert _reasons(text) == reasons


@pytest.mark.parametrize(
    "second",
    [
        "Robot 9 mustn't either.",
        "Robot 9 can't go there either.",
        "Robot 9 isn't allowed in there either.",
        "Robot 9 must not either.",
    ],
)
def test_a_negated_modal_with_either_extends_the_ban_just_stated(second):
    assert _read(f"Robot 4 must never enter depot 2. {second}") == "r4!d2 r9!d2"


def test_a_long_message_keeps_its_rules_and_sets_aside_the_rest():
    text = (
        "Evening all, 3 pallets came in at 18:30. Robot 1 must keep out of depot 2. "
        "Robot 2 will use depot 2 at 19:00. Task 4 feeds into task 5, which is followed by "
        "task 6. Is task 6 urgent? Robot 3 hit a rack near depot 1 last week. I reckon robot 3 "
        "should avoid depot 1. Task 7 is gated on task 6, ideally by 21:00. Night!"
    )
    assert _read(text) == "r1!d2 4<5 5<6 6<7"
    assert classify("Is task 6 urgent?") is Reason.QUESTION


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # pairs in their places, of tasks or of robots and places
        ("Tasks 2 and 3 must precede tasks 7 and 8, respectively.", "2<7 3<8"),
        ("Robots 5 and 9 must keep out of depots 0 and 3 respectively.", "r5!d0 r9!d3"),
        # one order word repeated along a chain, either way round
        ("Task 12 after task 11 after task 10.", "11<12 10<11"),
        ("Task 4 follows task 3 follows task 2.", "3<4 2<3"),
        # two orders joined by ", and": no chain through a list "task 9, and task 7"
        ("Before task 9 comes task 8, and before task 8 comes task 7.", "8<9 7<8"),
        ("Task 8 before task 9, and task 7 before task 8.", "8<9 7<8"),
        # one task ordered against two, each with "is done" / "is started"
        ("Task 8 must start after task 6 is done but before task 9 is started.", "6<8 8<9"),
        ("Task 8 must be done before task 9 is started and after task 6 is done.", "8<9 6<8"),
        # tasks free among themselves, then the order they share: no order between them
        ("Tasks 4 and 5 in either order, but both before task 6.", "4<6 5<6"),
        ("Task 1 first, then tasks 2 and 3 in any order.", "1<2 1<3"),
        # a range with its noun at both ends, leading its sentence
        ("Robot 1 to robot 4 must avoid depot 0 except robot 3.", "r1!d0 r2!d0 r4!d0"),
    ],
)
def test_respective_pairs_repeated_words_and_free_orders(text, want):
    assert _read(text) == want


@settings(max_examples=40, deadline=None)
@given(
    ids=st.lists(st.integers(0, 29), min_size=3, max_size=3, unique=True),
    free=st.sampled_from(["in any order", "in either order", "in parallel", "at the same time"]),
    ref=st.sampled_from(["both", "both of them", "they"]),
)
def test_tasks_free_among_themselves_get_no_order_between_them(ids, free, ref):
    a, b, c = ids
    got = _read(f"Tasks {a} and {b} can be done {free}, but {ref} must come before task {c}.")
    assert got == f"{a}<{c} {b}<{c}"


def test_a_bare_to_between_two_robots_is_a_range_only_before_the_verb():
    assert normalise("Robot 2 to robot 4 are banned from depot 1.", E).startswith(
        "Robots 2, 3 and 4"
    )
    assert "robot 3 to robot 6" in normalise("Send robot 3 to robot 6 at once.", E)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a bare id after an ordering word, in a sentence that names only tasks, is a task
        ("Task 9 has to come after 7 and before 12.", "7<9 9<12"),
        ("Job 3 must finish before 4 starts, which must finish before 6 starts.", "3<4 4<6"),
        # ... but not a count or a time
        ("Task 5 must wait for 2 pallets to arrive.", ""),
        # blockers, downstream and between
        ("Task 2 is a blocker for tasks 5 and 6.", "2<5 2<6"),
        ("Task 14 is downstream of task 12.", "12<14"),
        ("Task 10 has to go between task 8 and task 11.", "8<10 10<11"),
        # a step of a chain that holds several tasks
        ("First 3, then 4 and 5 in parallel, then 9.", "3<4 3<5 4<9 5<9"),
        # the condition first, then a comma
        ("Task 1 before task 2, and after 2, task 6.", "1<2 2<6"),
        ("Before task 13, task 11.", "11<13"),
    ],
)
def test_orders_written_around_their_tasks(text, want):
    assert _read(text) == want


@settings(max_examples=60, deadline=None)
@given(
    ids=st.lists(st.integers(0, 29), min_size=3, max_size=3, unique=True),
    form=st.sampled_from(
        [
            "Task {b} needs to happen after {a} and before {c}.",
            "Task {b} goes between task {a} and task {c}.",
            "First {a}, then {b} and {c} in parallel, then {a}.",
            "Task {a} is a blocker for task {b}; task {c} is downstream of task {b}.",
            "After {a}, task {b}. Before task {c}, task {b}.",
        ]
    ),
)
def test_writing_orders_around_their_tasks_adds_no_task(ids, form):
    a, b, c = ids
    text = form.format(a=a, b=b, c=c)
    assert _task_ids(normalise(text, E)) <= {a, b, c}


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("Robots 6 to 9 must keep out of depot 2, but robot 8 can.", "r6!d2 r7!d2 r9!d2"),
        ("Robots 1, 2 and 3 can't enter task 4 but robots 1 and 3 may.", "r2!t4"),
        # a permission about another place is a rule of its own, not an exception
        ("Robot 2 must avoid depot 1 but robot 3 can use depot 2.", "r2!d1"),
    ],
)
def test_a_permission_after_a_ban_spares_its_robots(text, want):
    assert _read(text) == want
