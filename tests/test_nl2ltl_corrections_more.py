"""Self-corrections and withdrawals inside one message: several corrections in one statement,
corrections of an exception, of an order or of a correction, reorderings, misspelt correction
words and more ways of saying them. Each test states the reading the operator meant."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from nl2ltl import get_translator, read_message
from nl2ltl.correction_lists import parse_directives
from nl2ltl.correction_spelling import fix_correction_spelling
from nl2ltl.corrections import parse_directive
from tests.nl2ltl_short import (
    MESSAGE_ENV,
    assert_every_statement_once,
    read_sorted,
    want_sorted,
)

E = MESSAGE_ENV
_every_statement_once = assert_every_statement_once


def _reading(text: str):
    return read_message(text, E, translator=get_translator("default"))


_read = read_sorted
_want = want_sorted


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # one statement that makes two corrections: each applies, a withdrawal last
        ("Robots 3 and 4 must avoid depot 2. Drop robot 3, add robot 8.", _want("r4!d2", "r8!d2")),
        (
            "Robots 3 and 4 must avoid depot 2. Remove robot 4 and add robot 1.",
            _want("r1!d2", "r3!d2"),
        ),
        (
            "Robot 0 must avoid task 1. Robot 5 must avoid task 2. "
            "Forget the first rule and make the second one robot 6.",
            _want("r6!t2"),
        ),
        (
            "Robot 1 must avoid depot 2. Robot 1 must also avoid depot 3. "
            "Delete the second rule and add robot 4 to the first.",
            _want("r1!d2", "r4!d2"),
        ),
        # "same for" widens the rule before it, so a later withdrawal of one robot leaves the other
        ("Robot 6 must avoid task 9. Same for robot 7. Scratch robot 6.", _want("r7!t9")),
    ],
)
def test_a_statement_of_several_corrections_applies_each(text, want):
    assert _read(text) == want
    _every_statement_once(text)


def test_several_corrections_of_one_statement_are_one_entry_in_order():
    """ "Remove robot 1, add robot 3" is read as a narrow and a widen, in that order, and
    reported as one correction of the statement."""
    assert [d.kind for d in parse_directives("Remove robot 1, add robot 3.")] == ["narrow", "widen"]
    reading = _reading("Robots 1 and 2 must avoid depot 0. Remove robot 1, add robot 3.")
    assert [c.action for c in reading.corrections] == ["narrow+widen"]


def test_a_rule_with_a_comma_is_not_read_as_several_corrections():
    assert parse_directives("Robot 5 must avoid depot 2, and robot 6 must avoid depot 3.") == ()


@settings(max_examples=25, deadline=None)
@given(
    robots=st.lists(st.integers(0, 11), min_size=3, max_size=3, unique=True),
    depot=st.integers(0, 3),
    form=st.sampled_from(["Remove robot {a}, add robot {c}.", "Drop robot {a} and add robot {c}."]),
)
def test_remove_one_robot_and_add_another(robots, depot, form):
    a, b, c = robots
    text = f"Robots {a} and {b} must never enter depot {depot}. " + form.format(a=a, c=c)
    assert _read(text) == _want(f"r{b}!d{depot}", f"r{c}!d{depot}")


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a correction of an exception puts the new ids in its place
        (
            "Every robot except robot 2 must avoid depot 1. Sorry, except robot 9.",
            _want(*(f"r{r}!d1" for r in range(12) if r != 9)),
        ),
        (
            "Robots 2 to 6 must avoid task 0, except robot 5. Correction: except robot 3.",
            _want("r2!t0", "r4!t0", "r5!t0", "r6!t0"),
        ),
        # without a correction word, "except" takes more ids out
        (
            "Robots 2 to 6 must avoid task 0, except robot 5. Except robot 3 too.",
            _want("r2!t0", "r4!t0", "r6!t0"),
        ),
        # a range of bare numbers replaces the list it overlaps
        (
            "Robots 1 through 6 must avoid depot 3. Sorry, 1 through 4.",
            _want(*(f"r{r}!d3" for r in range(1, 5))),
        ),
        ("Robot 7 must avoid task 20. sry, task 21 not 20", _want("r7!t21")),
        ("Robot 10 must never enter depot 2. Whoops, robot 11, not 10.", _want("r11!d2")),
        ("Robot 2 must avoid task 6. I typed 6, meant 16.", _want("r2!t16")),
    ],
)
def test_corrections_of_exceptions_ranges_and_bare_numbers(text, want):
    assert _read(text) == want
    _every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("Robot 5 must avoid depot 1. Make that depot 2. Forget the change.", _want("r5!d1")),
        ("Robot 5 must avoid depot 1. Make that depot 2. No, depot 1 was right.", _want("r5!d1")),
        ("Robot 5 must avoid depot 1. Make that depot 2. Undo that.", _want("r5!d1")),
        # with nothing to undo it changes nothing
        ("Robot 5 must avoid depot 1. Forget the change.", _want("r5!d1")),
    ],
)
def test_a_correction_can_itself_be_undone(text, want):
    assert _read(text) == want
    _every_statement_once(text)


@settings(max_examples=20, deadline=None)
@given(
    robot=st.integers(0, 11),
    depots=st.lists(st.integers(0, 3), min_size=2, max_size=2, unique=True),
)
def test_undoing_a_replace_restores_the_rule_as_first_written(robot, depots):
    x, y = depots
    first = f"Robot {robot} must avoid depot {x}."
    assert _read(f"{first} Make that depot {y}. Forget the change.") == _read(first)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("Task 9 before task 3. No - task 3 comes first.", _want("3<9")),
        ("Task 9 before task 3. Task 9 should go last.", _want("3<9")),
        ("Task 5 must happen before task 2. Eh, actually task 2 first.", _want("2<5")),
        ("Task 1 before task 2, task 5 before task 6. Swap the second pair.", _want("1<2", "6<5")),
        (
            "Task 1 before task 2, task 5 before task 6. The last pair is backwards.",
            _want("1<2", "6<5"),
        ),
        (
            "Task 1 before task 2. Task 3 before task 4. Both are the wrong way round.",
            _want("2<1", "4<3"),
        ),
        (
            "Task 3 before task 4. Robot 1 must avoid depot 0. "
            "The task 3 / task 4 ordering is backwards.",
            _want("4<3", "r1!d0"),
        ),
        ("Task 8 must come after task 4. Sorry, before task 4.", _want("8<4")),
        (
            "Robot 2 must stay out of depot 1 and robot 3 must stay out of depot 2. "
            "Swap the depots.",
            _want("r2!d2", "r3!d1"),
        ),
        (
            "Robot 2 must avoid task 4. Robot 9 must avoid task 5. Swap robots 2 and 9.",
            _want("r9!t4", "r2!t5"),
        ),
        # a task said to come first that no rule names is a statement of its own
        ("Task 4 first.", ""),
    ],
)
def test_reorderings_move_ids_within_the_rule(text, want):
    assert _read(text) == want
    _every_statement_once(text)


@settings(max_examples=20, deadline=None)
@given(tasks=st.lists(st.integers(0, 29), min_size=2, max_size=2, unique=True))
def test_a_task_put_first_is_the_predecessor_whichever_way_it_was_written(tasks):
    a, b = tasks
    for rule in (
        f"Task {a} before task {b}.",
        f"Task {b} after task {a}.",
        f"Task {b} before task {a}.",
    ):
        assert _read(f"{rule} No, task {a} comes first.") == f"{a}<{b}"


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("Robot 3 must avoid depot 2. acutally make that depot 1.", _want("r3!d1")),
        ("Robot 3 must avoid depot 2. Scrach that.", ""),
        ("Robot 3 must avoid depot 2. Disregrad that.", ""),
        ("Robot eleven has to avoid depot two. Never mind, it's robot ten.", _want("r10!d2")),
        (
            "Robot 7 can't use depot 1. Oh wait, disregard, that was meant for robot 8.",
            _want("r8!d1"),
        ),
        ("Task 1 must be done before tasks 2 and 3. Only task 3, actually.", _want("1<3")),
        (
            "Robots 2 and 7 should never go into task 11. Make that task 12 for both.",
            _want("r2!t12", "r7!t12"),
        ),
        ("Robot 9 must stay out of task 12. Hold on, that's task 13.", _want("r9!t13")),
        ("Robot 1 must avoid task 5. Change of plan: robot 1 must avoid task 6.", _want("r1!t6")),
        ("Robot 1 must avoid task 5. Update: it's task 6 now.", _want("r1!t6")),
        ("Robot 4 must avoid depot 3. Typo, robot 4 should have been robot 7.", _want("r7!d3")),
        ("Robot 4 must not go near depot 1. Sorry that should've been depot 2.", _want("r4!d2")),
        ("Robot 4 must not go near depot 1. Depot 1 was a typo for depot 2.", _want("r4!d2")),
        ("Robot 4 must not go near depot 1. Use depot 2 instead.", _want("r4!d2")),
        ("Robot 4 must not go near depot 1. Er, 2.", _want("r4!d2")),
        ("Robot 4 must avoid depot 2. Not robot 4 \u2014 robot 7.", _want("r7!d2")),
        ("Robot 4 must avoid depot 2. robot 4 -> robot 7", _want("r7!d2")),
        (
            "Robot 3 must avoid depot 1. The ban on robot 3 should be on depot 2 instead.",
            _want("r3!d2"),
        ),
        (
            "Robot 1 must avoid depot 1. Robot 2 must avoid depot 1. "
            "Change depot 1 to depot 2 in both.",
            _want("r1!d2", "r2!d2"),
        ),
        (
            "Robot 5 must never enter task 7. Hmm, scratch that - robot 5 must never enter task 8.",
            _want("r5!t8"),
        ),
        ("Robot 3 must avoid depot 2. ignore previous, robot 3 must avoid depot 1", _want("r3!d1")),
        ("robot 3 must avoid depot 2 oops depot 1", _want("r3!d1")),
        (
            "Task 1 must finish before task 2 starts. "
            "Wait I got that wrong, task 2 must finish before task 1 starts.",
            _want("2<1"),
        ),
        ("Task 4 before task 9. Wait, task 4 before task 10.", _want("4<10")),
        # "wait" before a rule that shares no id with the rules before it is one more rule
        ("Task 4 before task 9. Wait, robot 2 must avoid depot 1.", _want("4<9", "r2!d1")),
    ],
)
def test_more_words_of_correction(text, want):
    assert _read(text) == want
    _every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        (
            "Robot 5 must avoid task 2 and task 4 must be done before task 7. "
            "Ignore the ordering part.",
            _want("r5!t2"),
        ),
        (
            "Robot 3 must avoid depot 2 and robot 4 must avoid depot 3. Scratch the second part.",
            _want("r3!d2"),
        ),
        (
            "Task 3 before task 4 and task 5 before task 6. Actually just the first one.",
            _want("3<4"),
        ),
        (
            "Robot 2 must avoid depot 0. Robot 3 must avoid depot 0. "
            "Robot 4 must avoid depot 0. Cancel the last two.",
            _want("r2!d0"),
        ),
        (
            "Robot 7 needs to avoid depot 1. Robot 7 needs to avoid depot 2. Disregard the first.",
            _want("r7!d2"),
        ),
        (
            "Robot 0 must never visit task 1. robot 0 must never visit task 2. "
            "delete the first rule, keep the second.",
            _want("r0!t2"),
        ),
        ("Task 2 before task 4. Hmm, actually no, forget it.", ""),
        ("Task 20 before task 21. Scrap that.", ""),
        ("Robot 4 must not go near depot 1. That rule no longer applies.", ""),
        (
            "Robots 1, 2 and 3 must avoid depot 1. Robot 2 is actually fine.",
            _want("r1!d1", "r3!d1"),
        ),
        ("Robots 1, 2 and 3 must avoid depot 1. Robot 2 can go there.", _want("r1!d1", "r3!d1")),
        ("Robots 1, 2 and 3 must avoid depot 1. Not robot 2 after all.", _want("r1!d1", "r3!d1")),
        ("Robots 1 and 2 must avoid depot 3. Robot 2 no longer needs to.", _want("r1!d3")),
        ("Robot 1 must avoid depot 1. Plus robot 2.", _want("r1!d1", "r2!d1")),
        ("Robot 1 must avoid depot 1. Include robot 2 in that.", _want("r1!d1", "r2!d1")),
        (
            "Ok the list: robot 3 stays out of depot 1, robot 4 stays out of depot 2, "
            "task 10 before task 12. And the order is task 11 before task 12, not task 10.",
            _want("r3!d1", "r4!d2", "11<12"),
        ),
        # a rule with ", not <ids>" that no earlier rule names is a rule of its own
        (
            "Robot 3 must avoid depot 1. Robot 5 must avoid depot 2, not depot 3.",
            _want("r3!d1", "r5!d2"),
        ),
    ],
)
def test_withdrawals_narrowings_and_widenings_of_part_of_a_message(text, want):
    assert _read(text) == want
    _every_statement_once(text)


@pytest.mark.parametrize(
    ("typo", "word"),
    [
        ("acutally", "actually"),
        ("actualy", "actually"),
        ("scrach", "scratch"),
        ("disregrad", "disregard"),
        ("corection", "correction"),
        ("insted", "instead"),
        ("sory", "sorry"),
        ("sry", "sorry"),
        ("ignor", "ignore"),
    ],
)
def test_a_misspelt_correction_word_is_spelt_right(typo, word):
    assert fix_correction_spelling(f"{typo} make that depot 1") == f"{word} make that depot 1"


@given(
    st.sampled_from(
        [
            "worry",
            "never",
            "remote",
            "forgot",
            "actual",
            "scratched",
            "mind",
            "instant",
        ]
    )
)
def test_english_words_are_never_respelt(word):
    assert fix_correction_spelling(f"{word} robot 3") == f"{word} robot 3"


def test_a_correction_names_the_rule_it_edits_by_its_place():
    d = parse_directive("make the second one robot 2.")
    assert d is not None and (d.kind, d.target) == ("replace", 2)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a part of a sentence that lifts a ban stated before it, beside a rule of its own
        (
            "Robot 9 must avoid depot 2. Robot 9 is fine in depot 2 after all, but keep it out of "
            "depot 3.",
            _want("r9!d3"),
        ),
        (
            "Robot 3 must avoid depot 2. Actually robot 3 can use depot 2, but keep robot 4 out "
            "of it.",
            _want("r4!d2"),
        ),
        # a restated rule with a pronoun for its robot keeps the robot of the rule it replaces
        (
            "Please keep robot 3 out of task 2. Hmm, no, task 2 is fine for it; keep it out of "
            "task 3 instead.",
            _want("r3!t3"),
        ),
    ],
)
def test_a_ban_lifted_beside_a_rule_and_a_rule_restated_with_a_pronoun(text, want):
    assert _read(text) == want
    _every_statement_once(text)


@given(
    robot=st.integers(0, 11),
    a=st.integers(0, 3),
    b=st.integers(0, 3),
    who=st.sampled_from(["he", "she", "it"]),
)
def test_a_lift_naming_its_robot_by_a_pronoun_lifts_that_robots_ban(robot, a, b, who):
    """ "On second thought, he can visit depot B" after one robot's bans lifts its ban at B
    alone."""
    text = (
        f"Robot {robot} can't visit depot {a}, robot {robot} can't visit depot {b}. "
        f"On second thought, {who} can visit depot {b}."
    )
    assert _read(text) == ("" if a == b else _want(f"r{robot}!d{a}"))


@given(robot=st.integers(0, 11), other=st.integers(0, 11), a=st.integers(0, 3), b=st.integers(0, 3))
def test_a_new_ban_after_a_lift_is_the_lifted_robots(robot, other, a, b):
    """ "Correction from ops: robot R is allowed at depot A, but never at depot B" lifts R's ban
    at A and bans R, not the robot named before it, from B."""
    if robot == other or a == b:
        return
    text = (
        f"Robot {robot} never at depot {a}, robot {other} never at depot {a}. Later correction "
        f"from ops: robot {robot} is allowed at depot {a}, but never at depot {b}."
    )
    assert _read(text) == _want(f"r{other}!d{a}", f"r{robot}!d{b}")


def test_a_pronoun_after_bans_of_several_robots_lifts_nothing():
    text = (
        "Robots 2 and 3 must avoid depot 1. Robot 4 must avoid depot 1. Hmm, he can visit depot 1."
    )
    assert "r2!d1" in _read(text) and "r3!d1" in _read(text)


def test_a_lift_beside_a_rule_reports_the_lifted_statement_withdrawn():
    reading = _reading(
        "Robot 9 must avoid depot 2. Robot 9 is fine in depot 2 after all, but keep it out of "
        "depot 3."
    )
    assert [(k.statement.number, str(k.reason)) for k in reading.skipped] == [(1, "cancelled")]


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a correction inside a sentence, then a rule of its own
        (
            "Robot 3 must avoid depot 1, actually make that depot 2, and robot 4 must avoid "
            "task 5.",
            _want("r3!d2", "r4!t5"),
        ),
        (
            "Robot 3 must avoid depot 1 (or rather depot 2) and task 4 must precede task 5.",
            _want("r3!d2", "4<5"),
        ),
        ("Robot 5 must avoid depot 3 (ignore this one).", ""),
        # the lines of a list are read as sentences of their own
        (
            "1) Robot 3 must avoid depot 1\n2) Task 4 before task 5\n3) Robot 6 must avoid task 8\n"
            "Item 2 is cancelled.",
            _want("r3!d1", "r6!t8"),
        ),
        (
            "Robot 3 must avoid depot 1. Robot 4 must avoid depot 2. Correction on the second: "
            "depot 3.",
            _want("r3!d1", "r4!d3"),
        ),
        ("Task 3 has to be completed before task 7. Opposite, actually.", _want("7<3")),
        (
            "Robot 4 must avoid depot 1. Robot 5 must avoid depot 1. Actually, robot 5 doesn't.",
            _want("r4!d1"),
        ),
        (
            "Robot 5 must avoid depot 3. Hmm, robot 5 should actually avoid depot 2 rather than "
            "depot 3.",
            _want("r5!d2"),
        ),
    ],
)
def test_corrections_inside_sentences_and_lists(text, want):
    assert _read(text) == want
    _every_statement_once(text)


@pytest.mark.parametrize(
    "text",
    [
        "Just so you know, delivery point 2 is off-limits for unit 2.",
        "Effective immediately, task 11 is off limits for robot 3.",
        "Point 4 is off-limits for robot 1.",
    ],
)
def test_a_place_off_limits_is_a_ban_not_a_withdrawal(text):
    assert parse_directive(text) is None


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a withdrawal of "that" whose rest says what was meant: the ids meant, not a withdrawal
        (
            "Robot 2 must keep clear of task 8. That's wrong, I should have typed task 18.",
            _want("r2!t18"),
        ),
        # "not all of them" before a set: the set meant, of the kind of the list it replaces
        (
            "Robots 1 to 6 must avoid depot 3. Not all of those, just 4 to 6.",
            _want("r4!d3", "r5!d3", "r6!d3"),
        ),
        # "only ... matters": the ids meant for the whole list
        (
            "Robot 7 must never go to task 3 or task 9. Looking again, only task 9 matters.",
            _want("r7!t9"),
        ),
        # robots mixed up: the robot meant, in the place of the one named after "not"
        (
            "Robot 5 must avoid depot 1. Mixed up my robots: it's robot 6 who must avoid it, "
            "not robot 5.",
            _want("r6!d1"),
        ),
        # bare numbers left off a list with the reason after them: a narrowing, no ids of a kind
        # of their own ("8 and 9" are robots here, never tasks)
        (
            "Robots 7, 8, 9 and 10 must stay out of task 2. Keep 8 and 9 out, they're fine.",
            _want("r7!t2", "r10!t2"),
        ),
        # widening said with "let's"
        (
            "Robot 3 must avoid task 4. Let's apply that to robot 2 as well.",
            _want("r2!t4", "r3!t4"),
        ),
        # new ids for the rule named by its robot, the old ids after "not"
        (
            "Robot 1 must avoid task 6. Robot 2 must avoid task 6 too. "
            "Sorry, task 7 for robot 2, not task 6.",
            _want("r1!t6", "r2!t7"),
        ),
        # ids for the rule of another robot, with no correction word: a rule of its own
        (
            "Robot 4 must never visit task 8. Task 9 for robot 5, not task 8.",
            _want("r4!t8", "r5!t9"),
        ),
        # "only ... matter" with bare numbers: the whole list they replace
        ("Robots 6 to 9 must avoid depot 2. Only 6 and 7 matter.", _want("r6!d2", "r7!d2")),
        # a narrowing and a widening aimed at the rule their description names
        (
            "Robots 3 and 4 must avoid depot 2. Task 1 before task 2. "
            "Take robot 4 off the depot 2 list.",
            _want("r3!d2", "1<2"),
        ),
        (
            "Robot 8 must avoid task 5. Robot 9 must avoid depot 0. "
            "Robot 10 belongs on the task 5 list too.",
            _want("r8!t5", "r10!t5", "r9!d0"),
        ),
    ],
)
def test_corrections_in_other_words(text, want):
    assert _read(text) == want
    _every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a rule said to be able to go, and none of several said to apply, are withdrawn
        ("Robot 4 must avoid depot 3. Task 2 before task 5. The depot 3 bit can go.", "2<5"),
        ("Robot 4 must avoid depot 3. Task 2 before task 5. That rule can go.", "r4!d3"),
        ("Robot 1 must avoid task 2. Robot 6 must avoid task 2. None of those apply now.", ""),
        # a correction scrubbed restores what it corrected
        (
            "Robot 5 must avoid task 11. Make that task 12. Scrub that correction, task 11 was "
            "right.",
            "r5!t11",
        ),
    ],
)
def test_withdrawals_in_other_words(text, want):
    assert _read(text) == want
    _every_statement_once(text)


def test_a_rule_that_may_go_somewhere_is_no_withdrawal():
    assert parse_directive("The robot can go to depot 1.") is None
    assert parse_directive("Robot 3 can go.") is None


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # bare numbers taken off a list, in more words: out of the list that holds them
        ("Robots 1, 2, 3 and 4 must avoid depot 2. Take 2 and 3 out.", _want("r1!d2", "r4!d2")),
        ("Robots 5 to 8 must avoid task 3. 7 and 8 can go there.", _want("r5!t3", "r6!t3")),
        (
            "Robots 5 to 8 must avoid task 3. Cross 5 off, it's fine.",
            _want(*(f"r{r}!t3" for r in (6, 7, 8))),
        ),
        # "only" bare numbers with the others said to be fine: the whole list they replace
        (
            "Robots 3 to 6 must avoid task 1. Only 3 and 4, the rest are fine.",
            _want("r3!t1", "r4!t1"),
        ),
        # bare numbers no correction reads are not given to the translator, which would read
        # them as ids of a kind the writer never named
        ("Robot 9 must avoid depot 1. And 10 and 11.", _want("r9!d1")),
        (
            "Robots 1 to 3 must avoid task 4. 2 and 3 are on leave today.",
            _want("r1!t4", "r2!t4", "r3!t4"),
        ),
    ],
)
def test_bare_numbers_after_a_rule_edit_it_or_are_set_aside(text, want):
    assert _read(text) == want
    _every_statement_once(text)


def test_bare_numbers_of_an_order_still_reach_the_translator():
    assert _read("Task 3 must be done before task 4. Also, 7 requires 6.") == _want("3<4", "6<7")


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # "the one I meant" after the ids: those ids meant, with or without a correction word
        ("Robot 6 must avoid task 3. No, task 4 is the one I meant.", _want("r6!t4")),
        ("Robot 6 must avoid task 3. Task 4 is the one I had in mind.", _want("r6!t4")),
        # "no hang on" before a restated order: it replaces the order, not one more rule
        ("Task 9 must come after task 2. No hold on, task 9 after task 5.", _want("5<9")),
        # a range then "only", after an interjection
        (
            "Robots 3 through 7 must avoid depot 1. Thinking again, 3 through 5 only.",
            _want("r3!d1", "r4!d1", "r5!d1"),
        ),
        # "ignore me" before a correction of ids
        ("Robot 2 must avoid task 7. Ignore me, wrong task: task 8.", _want("r2!t8")),
        # ids said to be able to go from the rule: a narrowing
        ("Keep robot 4 out of task 1 and task 2. Task 1 can be taken out of that.", _want("r4!t2")),
        # "not X, sorry, Y" and "strike X, make it Y" are one correction, not a narrowing
        # and a correction of their own
        ("Robot 1 must avoid task 5. Not task 5, sorry, task 6.", _want("r1!t6")),
        ("Task 4 before task 8. Strike the 8, make it 18.", _want("4<18")),
        ("Robot 3 must avoid depot 1. Scratch depot 1, use depot 2.", _want("r3!d2")),
        ("Robot 6 must avoid depot 0. Scrub robot 6, make it robot 7.", _want("r7!d0")),
        # "only X" with the reason the others go
        ("Robots 5 and 6 must avoid task 9. Just robot 6, robot 5 is exempt.", _want("r6!t9")),
        # "..., and robot 6 too" at the end of a rule widens it
        ("Robot 8 must keep out of task 2, and robot 9 too.", _want("r8!t2", "r9!t2")),
        (
            "Robot 1 must avoid task 6. I'll correct that: robot 1 must avoid task 7, and robot 2 "
            "as well.",
            _want("r1!t7", "r2!t7"),
        ),
        # a rule said to be wrong, then fixed: one correction of that rule, not a withdrawal
        (
            "Task 20 before task 21. Task 21 before task 22. "
            "The last rule is wrong, make it task 21 before task 23.",
            _want("20<21", "21<23"),
        ),
        # "neither applies": every rule named withdrawn
        ("Robot 2 must avoid task 6. Robot 2 must avoid task 7. Neither applies now.", ""),
        (
            "Robots 4 and 5 must not use depot 3. Scrap robot 5 from the depot 3 ban.",
            _want("r4!d3"),
        ),
    ],
)
def test_more_corrections_in_other_words(text, want):
    assert _read(text) == want
    _every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a depot meant for a sentence that joins a ban and an order replaces the ban's place,
        # never a task of the order
        (
            "Robot 7 must not use depot 1, and task 3 must precede task 9. Sorry, I meant depot 2.",
            _want("r7!d2", "3<9"),
        ),
        # a robot taken out that the rule's exception already leaves out changes nothing
        (
            "Robots 2 to 5 except robot 4 must avoid task 6. Not robot 4.",
            _want("r2!t6", "r3!t6", "r5!t6"),
        ),
        (
            "Every robot except robot 9 must avoid depot 1. Drop robot 9 from that.",
            _want(*(f"r{r}!d1" for r in range(12) if r != 9)),
        ),
    ],
)
def test_a_correction_leaves_the_other_rule_and_the_exception_of_its_sentence(text, want):
    assert _read(text) == want
    _every_statement_once(text)
