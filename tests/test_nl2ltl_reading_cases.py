"""Message readings of corrections, back-references, permissions and shared orders, through the
shipped translator: each test states the reading it checks. The messages are not those of the
development sets (``nl2ltl/data/operator_dev*.jsonl``)."""

from __future__ import annotations

import re

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from nl2ltl import Reason, get_translator, read_message
from nl2ltl.mentions import mentions
from nl2ltl.reasons import classify
from nl2ltl.references import resolve_references
from nl2ltl.shared_orders import read_shared_orders
from tests.nl2ltl_short import MESSAGE_ENV, assert_every_statement_once, read_message_short

E = MESSAGE_ENV
_every_statement_once = assert_every_statement_once


def _read(text: str) -> str:
    return read_message_short(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a place named by "there" / "it" / "that depot" is the place of the rule before
        ("Robot 2 must keep out of depot 3. Robot 6 must never go there.", "r2!d3 r6!d3"),
        ("Robot 1 must avoid task 9. Robot 8 has to avoid it too.", "r1!t9 r8!t9"),
        (
            "Keep robot 4 out of depots 1 and 2. Keep robot 5 away from that depot too.",
            "r4!d1 r4!d2 r5!d1 r5!d2",
        ),
        # a correction that replaces one kind of id and adds another
        ("Robot 3 must never enter task 2. Make that task 7 and robot 9 too.", "r3!t7 r9!t7"),
        ("Robot 1 must avoid depot 3. No, depot 0, and robot 2 as well.", "r1!d0 r2!d0"),
        # "the second one" of a sentence that joins two rules, with one rule statement
        (
            "Robot 5 must avoid depot 0, and robot 6 must avoid depot 1. Scratch the second one.",
            "r5!d0",
        ),
        # "reverse the chain": the latest statement of precedences, not the ban after it
        (
            "Task 7, then task 8. Robot 1 must avoid depot 2. Reverse the order, please.",
            "8<7 r1!d2",
        ),
        # replaced ids without a correction word in front
        ("Robot 3 must never enter task 11. Robot 4 instead.", "r4!t11"),
        ("Robot 3 must never enter task 11. Instead of task 11, task 14.", "r3!t14"),
        ("Robots 1 and 2 must avoid depot 3. Robot 2 should be robot 7.", "r1!d3 r7!d3"),
        ("Robot 0 must stay away from task 6. Scratch that, it was meant for robot 10.", "r10!t6"),
        # words after a narrowing or a widening that name only the rule
        ("Robots 6 to 9 must avoid depot 2. Not robot 8, btw.", "r6!d2 r7!d2 r9!d2"),
        (
            "Robot 2 must avoid depot 1. Task 4 before task 5. Add robot 3 to the depot rule.",
            "r2!d1 r3!d1 4<5",
        ),
        ("Task 2 before task 5. Task 6 before task 8. Delete the first ordering.", "6<8"),
        # a correction inside parentheses, after "..." or after ", no wait,"
        ("Robot 5 must keep out of task 20 (no, task 21).", "r5!t21"),
        ("Robot 5 must keep out of task 20... no, task 21.", "r5!t21"),
        ("Robot 5 must keep out of task 20, no wait, task 21.", "r5!t21"),
        # bare numbers take the kind of the mention they replace
        ("Robot 7 must never enter task 4. Make it 14.", "r7!t14"),
        ("Robot 7 must never enter depot 3. Oops, 2 not 3.", "r7!d2"),
        # a whole rule, then the ids it is not about
        ("Task 1 before task 9. Hang on, task 2 before task 9, not task 1.", "2<9"),
        # the rule a reversal names
        ("Task 11 before task 12. Task 13 before task 14. Reverse the first one.", "12<11 13<14"),
        # a passive withdrawal of several rules, a lifted ban by name
        (
            "Robot 1 must avoid depot 1. Robot 2 must avoid depot 2. Both of those are cancelled.",
            "",
        ),
        (
            "Robot 10 must avoid depot 3. Task 1 before task 2. "
            "The rule about robot 10 is cancelled.",
            "1<2",
        ),
        # ids left out by saying they are fine or need not
        ("Robots 3 and 4 must avoid task 8. Robot 4 is fine though.", "r3!t8"),
        ("Robots 3 and 4 must avoid task 8. Robot 3 doesn't need to.", "r4!t8"),
        ("Robot 6 must avoid depot 2. Robot 7 also.", "r6!d2 r7!d2"),
        ("Robot 6 must avoid depot 2. Make that robot 8 actually.", "r8!d2"),
        # "X, same rule as Y": X joins the rule that names Y
        (
            "Robot 4 must avoid depot 1. Task 2 before task 3. Robot 9, same rule as robot 4.",
            "r4!d1 r9!d1 2<3",
        ),
        # the items of a list after a heading, or inside one sentence, are numbered
        ("Rules: 1. Robot 1 must avoid depot 0. 2. Task 3 before task 4. Delete rule 1.", "3<4"),
        (
            "Notes: 1) robot 2 must avoid depot 3, 2) task 6 then task 7, 3) robot 5 must avoid "
            "task 8. Scratch number 2.",
            "r2!d3 r5!t8",
        ),
        (
            "Robot 3 must avoid task 2. Task 4 before task 5. Make the second rule task 4 before "
            "task 6.",
            "r3!t2 4<6",
        ),
    ],
)
def test_a_correction_or_back_reference_gives_the_final_intent(text, want):
    assert _read(text) == want
    _every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a place said to be fine gives no clause ...
        ("It's fine for robot 6 to use depot 1.", ""),
        ("Depot 2 is fine for robot 3.", ""),
        # ... and after a correction word it lifts the ban stated before it
        ("Robot 4 must avoid depot 1. On second thought, robot 4 is fine there.", ""),
        ("Robot 9 must avoid depots 1 and 2. Actually, depot 2 is fine for it.", "r9!d1"),
        # a ban beside it is still read ("is fine at ... but must stay out of ...")
        ("Robot 2 is fine at depot 1 but must stay out of depot 3.", "r2!d3"),
    ],
)
def test_a_place_said_to_be_fine_is_a_permission_never_a_ban(text, want):
    assert _read(text) == want
    _every_statement_once(text)


def test_a_statement_whose_every_ban_is_lifted_is_withdrawn():
    reading = read_message("Robot 3 must avoid depot 1. Robot 3 may enter depot 1 again.", E,
                           translator=get_translator("default"))  # fmt: skip
    assert reading.clauses == ()
    assert [(k.statement.number, k.reason) for k in reading.skipped] == [(1, Reason.CANCELLED)]
    assert [(c.statement.number, c.action) for c in reading.corrections] == [(2, "lift")]


def test_a_permission_with_nothing_to_lift_is_reported_as_a_permission():
    reading = read_message("Actually, depot 2 is fine for robot 5.", E,
                           translator=get_translator("default"))  # fmt: skip
    assert reading.clauses == ()
    assert [k.reason for k in reading.skipped] == [Reason.PERMISSION]


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("Task 6 must precede task 12, and so must task 8.", "6<12 8<12"),
        ("Task 10 comes after task 2, as does task 11.", "2<10 2<11"),
        ("Neither task 4 nor task 5 may start before task 3.", "3<4 3<5"),
        ("Finish task 9 first, then tasks 10 and 11.", "9<10 9<11"),
        ("Task 1 precedes tasks 2 and 3, and task 3 precedes task 4.", "1<2 1<3 3<4"),
        ("Task 5 must be done first, then task 6 and task 7 in any order.", "5<6 5<7"),
        ("Task 20 first, and task 21 only after that.", "20<21"),
        ("Task 8 must not begin until task 4 is finished; the same goes for task 9.", "4<8 4<9"),
        ("Task 2 before task 3, task 4 before task 5.", "2<3 4<5"),
        # "those", "both" before an order: the list just named
        ("Task 1 comes before tasks 2 and 3, and those before task 4.", "1<2 1<3 2<4 3<4"),
        ("Tasks 5 and 6 may run together, but both must finish before task 7.", "5<7 6<7"),
        # prerequisites named after their task, an order verb the tagger lacks
        ("Task 9 has two prerequisites: task 3 and task 4.", "3<9 4<9"),
        ("The prerequisites for task 20 are tasks 18 and 19.", "18<20 19<20"),
        ("Task 11 unblocks task 12, which unblocks task 13.", "11<12 12<13"),
        ("Once task 2 is done, start task 3, and after that task 4.", "2<3 3<4"),
        ("Task 6 precedes task 7 and task 8 precedes task 9.", "6<7 8<9"),
        ("Task 15 cannot begin any earlier than the completion of task 14.", "14<15"),
        # a plain "earlier than" is read as written
        ("Job 12 must be done earlier than job 13.", "12<13"),
        ("Task 21 goes before task 22, then 23, then 24.", "21<22 22<23 23<24"),
        ("Task 12 is gated on task 11, which is gated on task 10.", "11<12 10<11"),
        # a list of subjects before ", and" is not cut
        ("Tasks 12, 13, and 14 after task 11.", "11<12 11<13 11<14"),
    ],
)
def test_an_order_shared_by_more_tasks_gives_each_its_pairs(text, want):
    assert _read(text) == want


def test_a_statement_that_names_its_place_or_no_robot_keeps_its_words():
    before = ["Robot 4 must never enter depot 2."]
    for text in ("Robot 7 must avoid depot 3 there.", "Stay safe out there.",
                 "There is a spill near task 5.", "Robot 7 is over there."):  # fmt: skip
        assert resolve_references(text, before) == text
    assert resolve_references("Robot 7 must not go there.", []) == "Robot 7 must not go there."


@settings(max_examples=60, deadline=None)
@given(
    robots=st.lists(st.integers(0, 11), min_size=1, max_size=3, unique=True),
    depot=st.integers(0, 3),
    other=st.integers(0, 11),
    word=st.sampled_from(["there", "it", "that depot"]),
)
def test_a_back_reference_names_the_earlier_place_and_nothing_else(robots, depot, other, word):
    earlier = f"Robots {', '.join(map(str, robots))} must keep out of depot {depot}."
    verb = "go" if word == "there" else "avoid"
    text = resolve_references(f"Robot {other} must not {verb} {word} either.", [earlier])
    got = [(m.kind, m.ids) for m in mentions(text)]
    assert got == [("robot", (other,)), ("depot", (depot,))]


@settings(max_examples=80, deadline=None)
@given(
    tasks=st.lists(st.integers(0, 29), min_size=3, max_size=3, unique=True),
    form=st.sampled_from(["so must", "so does", "as must", "as does"]),
)
def test_writing_out_a_shared_order_adds_no_task(tasks, form):
    a, b, c = tasks
    lead = "and " if form.startswith("so") else ""
    text = f"Task {a} must precede task {b}, {lead}{form} task {c}."
    out = read_shared_orders(text)
    assert set(map(int, re.findall(r"\d+", out))) == {a, b, c}
    assert len(re.findall(rf"\btask {b}\b", out)) == 2  # the order, once for each task


def test_asides_about_asking_and_clarity_leave_the_rule_a_rule():
    assert classify("If anyone asks, robot 3 must avoid depot 2.") is None
    assert classify("Robot 3 must avoid depot 2, I think that's clear.") is None
    assert classify("If robot 5 breaks down, robot 6 must avoid depot 1.") is Reason.HYPOTHETICAL
    assert classify("I think robot 3 should avoid depot 2.") is Reason.PREFERENCE


def test_a_fine_place_is_set_aside_only_without_a_ban_beside_it():
    assert classify("It is fine for robot 3 to use depot 2.") is Reason.PERMISSION
    assert classify("Robot 3 is fine in depot 2 but must never enter depot 1.") is None


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a second range of a list after its noun
        ("Robots 0-1 and 10-11 must avoid depot 2.", "r0!d2 r1!d2 r10!d2 r11!d2"),
        # "only robot 1 may enter": every other robot is banned
        ("Only robot 3 may enter depot 0.", " ".join(f"r{r}!d0" for r in range(12) if r != 3)),
        ("Robots 9+ must avoid depot 2.", "r9!d2 r10!d2 r11!d2"),
        ("Robots 5, 6, 7 and 8 (but not 7) must stay out of depot 1.", "r5!d1 r6!d1 r8!d1"),
        # a hedge with "maybe", a window "for the next hour": no clause
        ("Maybe robot 4 should avoid depot 2.", ""),
        ("Robot 2 can't use depot 1 for the next hour.", ""),
    ],
)
def test_sets_ranges_hedges_and_windows_of_operators(text, want):
    assert _read(text) == want


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("Robot 6 must avoid depot 0. Hmm, robot 6 should avoid depot 3 instead.", "r6!d3"),
        ("Robot 6 must avoid depot 0. Let me correct that: depot 3.", "r6!d3"),
        ("Robot 6 must avoid depot 0. Depot 3, sorry.", "r6!d3"),
        ("Robot 6 must avoid depot 0. *depot 3", "r6!d3"),
        ("Robot 6 must avoid depot 0. Ugh, autocorrect: depot 3.", "r6!d3"),
        ("Robot 6 must avoid depot 0. I said depot 0 but I meant depot 3.", "r6!d3"),
        ("Robot 6 must avoid task 1. Correction: task 1 was wrong, it's task 11.", "r6!t11"),
        (
            "Robot 1 must avoid depot 1. Robot 2 must avoid task 2. Task 3 before task 4. "
            "Forget the last two rules.",
            "r1!d1",
        ),
        (
            "Robot 1 must avoid depot 1. Robot 2 must avoid task 2. Task 3 before task 4. "
            "Delete rules 1 and 3.",
            "r2!t2",
        ),
        ("Robot 1 must avoid depot 1. And robot 2. And robot 3.", "r1!d1 r2!d1 r3!d1"),
        ("Robot 1 must avoid depot 1. Extend that to robot 4.", "r1!d1 r4!d1"),
        ("Robot 1 must avoid depot 1. Apply the same to robot 4.", "r1!d1 r4!d1"),
        ("Robots 4, 5, 6 must avoid depot 2 - except 5.", "r4!d2 r6!d2"),
        (
            "Robot 2 must avoid depot 1 and task 5 must come before task 6. "
            "Scratch the depot part.",
            "5<6",
        ),
        ("Robot 9 must stay out of depot 2. Robot 9 is fine there actually.", ""),
        # misspelt or short id nouns in a correction, typed fast
        ("Robot 4 must avoid depot 1 - no, dep 3.", "r4!d3"),
        ("Robot 4 must avoid depot 1. Make that robto 5.", "r5!d1"),
        ("Robot 4 must avoid depot 1. nvm, depot 2.", "r4!d2"),
        ("robot 4 must avoid depot 1 no wait depot 2", "r4!d2"),
        ("Robot 4 must avoid depot 1. Oh also robot 5", "r4!d1 r5!d1"),
        ("Agent 3 must avoid depot 1. Make that agent 4.", "r4!d1"),
        # "make that" after a list with a noun per id replaces the list
        ("Robot 1 must avoid depot 1 and depot 2. Make that depot 3.", "r1!d3"),
        ("Robot 1 and robot 2 must avoid task 9. Make that robot 5 and robot 6.", "r5!t9 r6!t9"),
        # an apology before a rule with "either" adds the rule
        (
            "Robot 3 must not go to task 1. Sorry, robot 3 must not go to task 2 either.",
            "r3!t1 r3!t2",
        ),
        # the "not" of a rule names no old ids
        ("Robot 4 must avoid task 6. Sorry, I meant job 16, not job 6.", "r4!t16"),
    ],
)
def test_more_ways_of_correcting_a_rule_give_the_final_intent(text, want):
    assert _read(text) == want
    _every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a bullet is not a correction
        ("Rules:\n* robot 2 never goes into depot 1\n* task 6 waits for task 5", "r2!d1 5<6"),
        # a lifted ban beside a rule leaves the rule
        ("Do task 7 and then task 8, but the ban on robot 3 at task 9 has been lifted.", "7<8"),
        # "both" after its own list is no back-reference
        ("Tasks 11 and 12 must both be done before task 13.", "11<13 12<13"),
        # "no task 58 before task 27" is a rule, "also, A then B then C" a chain
        ("Task 27 must not come before task 29; no task 8 before task 27.", "29<27 27<8"),
        (
            "Keep robot 5 out of depot 1; also, task 0 then task 13 then task 25!",
            "r5!d1 0<13 13<25",
        ),
        # "same for" a task is left to the order it states
        ("Task 5 must not begin until task 4 is finished; the same goes for task 6.", "4<5 4<6"),
    ],
)
def test_words_that_look_like_corrections_but_are_not(text, want):
    assert _read(text) == want


def test_a_mention_may_join_its_noun_and_id_with_a_dash_or_hash_and_agents_are_robots():
    assert [(m.kind, m.ids) for m in mentions("D#2, depot-3, agent 4, R-5")] == [
        ("depot", (2,)),
        ("depot", (3,)),
        ("robot", (4,)),
        ("robot", (5,)),
    ]


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a bare withdrawal right after a statement set aside withdraws that statement ...
        ("Robot 2 must avoid depot 1. Can robot 3 use depot 2? Scratch that.", "r2!d1"),
        ("Robot 2 must avoid depot 1. Ideally robot 3 avoids depot 2. Forget that.", "r2!d1"),
        # ... and right after a rule, the rule
        (
            "Robot 2 must avoid depot 1. Is depot 2 open? Robot 4 must avoid task 3. Scratch that.",
            "r2!d1",
        ),
    ],
)
def test_a_bare_withdrawal_takes_back_the_statement_just_made(text, want):
    assert _read(text) == want
    _every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # bullets, time stamps and "N -" item marks before the words of a statement
        (
            "Notes:\n\u2022 Robot 2 never goes into depot 0.\n\u2022 Task 7 waits for task 6.\n"
            "\u2022 Scratch the first bullet.",
            "6<7",
        ),
        ("[06:45] Robot 1 must stay out of depot 2. [06:50] Correction: depot 3.", "r1!d3"),
        (
            "Summary: 1 - robot 1 avoids task 2. 2 - task 3 before task 4. 3 - robot 5 avoids "
            "depot 0. Delete rule 3.",
            "r1!t2 3<4",
        ),
        # a correction that ends in a bare withdrawal is one correction
        (
            "Robot 4: keep out of depot 1. Robot 6: keep out of depot 2. Actually robot 6 is fine, "
            "ignore that one.",
            "r4!d1",
        ),
    ],
)
def test_the_marks_of_a_written_list_or_log_are_not_read_as_rules(text, want):
    assert _read(text) == want
    _every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # "scratch that" right after a correction undoes the correction
        ("Robot 7 must not enter depot 1. Robot 8 too. Actually, scratch that.", "r7!d1"),
        ("Robot 7 must not enter depot 1. Make that depot 2. Scratch that.", "r7!d1"),
        # "everything about robot 3" takes robot 3 out of a list, else withdraws
        (
            "Robots 2 and 3 must avoid depot 1. Robot 3 must avoid depot 2. "
            "Disregard everything about robot 3.",
            "r2!d1",
        ),
        # a task left out of a chain joins its neighbours
        ("Task 3, then task 4, then task 5. Drop task 4 from the chain.", "3<5"),
        # bare numbers said to be exempt
        ("Robots 1, 2, 3 must avoid depot 1. 2 is exempt.", "r1!d1 r3!d1"),
    ],
)
def test_undoing_and_narrowing_across_statements(text, want):
    assert _read(text) == want
    _every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a robot as the subject or object of a rule is the robot of the statement before
        (
            "Robot 5 came back from the shop this morning. "
            "It must stay out of depot 1 from now on.",
            "r5!d1",
        ),
        ("Robot 6 broke down near depot 2 yesterday. Keep it out of depot 2.", "r6!d2"),
        # "it" after a statement with no robot keeps its words
        ("Task 9 is urgent. It must be done before task 10.", "9<10"),
    ],
)
def test_a_pronoun_robot_is_the_robot_named_just_before(text, want):
    assert _read(text) == want


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a correction that names its rule by place or number edits that rule
        (
            "Robot 1 must avoid depot 1. Robot 2 must avoid depot 2. "
            "Correction on the first rule: add robot 8.",
            "r1!d1 r8!d1 r2!d2",
        ),
        (
            "Robot 1 must avoid depot 1. Robot 2 must avoid depot 2. "
            "In the first rule, make that depot 3.",
            "r1!d3 r2!d2",
        ),
        (
            "Robot 1 must avoid depot 1. Robot 2 must avoid depot 2. "
            "The first rule should say depot 3.",
            "r1!d3 r2!d2",
        ),
        (
            "1. Robot 1 must avoid depot 1. 2. Robot 2 must avoid depot 2. "
            "3. Task 1 before task 2. "
            "Rule 1: make that robot 5.",
            "r5!d1 r2!d2 1<2",
        ),
        (
            "1. Robot 1 must avoid depot 1. 2. Robot 2 must avoid depot 2. "
            "Fix rule 1: depot 0 not depot 1.",
            "r1!d0 r2!d2",
        ),
        (
            "Robot 1 must avoid depot 1. Task 3 before task 4. Robot 2 must avoid depot 2. "
            "Reverse the ordering.",
            "r1!d1 4<3 r2!d2",
        ),
    ],
)
def test_a_correction_that_names_its_rule_edits_that_rule(text, want):
    assert _read(text) == want
    _every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a permission taken away is the ban it states
        ("Robot 6 can no longer use depot 1.", "r6!d1"),
        ("Robot 6 is no longer allowed in depot 1.", "r6!d1"),
        ("Robot 6 no longer has access to task 3.", "r6!t3"),
        # a lifted ban stays lifted
        ("Robot 6 is no longer banned from depot 1.", ""),
        # a report of a robot's new duty is no rule, the pronoun rule after it is
        ("Robot 8 has been reassigned to depot 3 duties; it must not go to depot 2.", "r8!d2"),
    ],
)
def test_lost_permissions_and_duties(text, want):
    assert _read(text) == want


@pytest.mark.parametrize(
    "text",
    [
        # "..., and robot 4 too" after a clause set aside is of that clause's kind: it widens no
        # ban stated before it
        "Robot 5 must avoid task 2. Ideally robot 3 avoids depot 1, and robot 4 too.",
        "Robot 5 must avoid task 2. Robot 3 visited depot 1 yesterday, and robot 4 too.",
        "Robot 5 must avoid task 2. Robot 3 should preferably avoid depot 1, and so should "
        "robot 6.",
        # a permission with more robots after it is still a permission, not a ban
        "Robot 5 must avoid task 2. Robot 3 can enter depot 1, and robot 4 too.",
    ],
)
def test_more_robots_after_a_statement_that_is_no_rule_add_no_ban(text):
    assert read_message_short(text) == "r5!t2"
    assert_every_statement_once(text)
