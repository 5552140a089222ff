"""A message read as a whole: a later sentence narrows the rule set to some robots, corrects a
rule named by its number, takes everything back, corrects someone else's words, reverses one
rule of several or puts a task first. Each test states the reading the operator meant."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from nl2ltl.corrections import parse_directive
from nl2ltl.statements import split_statements
from tests.nl2ltl_short import (
    assert_every_statement_once,
    read_sorted,
    want_sorted,
)

_read = read_sorted
_want = want_sorted


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # "just robot N" after rules of other robots: robot N's rules alone stand
        (
            "Robot 2 must not enter depot 1. Robot 5 must not enter depot 3. "
            "Actually, just robot 5.",
            _want("r5!d3"),
        ),
        (
            "Robot 1 avoids task 4. Robot 3 avoids task 4 too. Only robot 3, actually.",
            _want("r3!t4"),
        ),
        (
            "robot 9 avoids depot 2; robot 10 avoids depot 2; task 0 before task 1. "
            "actually just robot 10 for the depot rule.",
            _want("r10!d2", "0<1"),
        ),
        # ... but inside one rule it is a narrowing of that rule's robots
        ("Robots 4 and 6 must avoid depot 0. Actually, just robot 6.", _want("r6!d0")),
        # a correction aimed at a rule by its bare number
        (
            "1) robot 3 avoids depot 1\n2) robot 4 avoids depot 2\n3) robot 5 avoids depot 3\n"
            "Correction to 3: robot 7",
            _want("r3!d1", "r4!d2", "r7!d3"),
        ),
        (
            "Robot 3 avoids depot 1. Robot 4 avoids depot 2. Fix for 1: robot 9.",
            _want("r9!d1", "r4!d2"),
        ),
        # a misspelt withdrawal is still cut from the rule that follows it
        (
            "Robot 1 must stay out of depot 2. Disregrad that, robot 4 must stay out of depot 3.",
            _want("r4!d3"),
        ),
        ("Robot 6 must not go to task 2, scrach that, task 9", _want("r6!t9")),
        # taking everything back
        (
            "Robot 4 avoids depot 1. Task 3 before task 8. Take back everything I just said.",
            "",
        ),
        ("Robot 7 must stay out of depot 2. Actually no, let it go anywhere.", ""),
        # a set narrowed or widened "to" new ids
        (
            "Robots 5 to 9 stay out of depot 1. Narrow that to 7-9.",
            _want("r7!d1", "r8!d1", "r9!d1"),
        ),
        (
            "Robots 5 and 6 stay out of depot 1. Widen it to robots 4-6.",
            _want("r4!d1", "r5!d1", "r6!d1"),
        ),
        (
            "Robot 2 must stay out of depots 0, 1 and 3. Correction: 1 and 3 only.",
            _want("r2!d1", "r2!d3"),
        ),
        # a correction of a correction, back to what was first written
        (
            "Robot 5 must not enter depot 2. Make that depot 3. No, make that depot 2 after all.",
            _want("r5!d2"),
        ),
        # corrections of an order
        ("Task 8 must be done before task 2 and task 5. Sorry, only before task 5.", _want("8<5")),
        (
            "Task 3 before task 10, task 10 before task 12. Wait, not task 12: task 14.",
            _want("3<10", "10<14"),
        ),
        (
            "Task 15 must finish before task 6. Sorry, I had that backwards: task 6 goes first.",
            _want("6<15"),
        ),
        (
            "Task 1 before task 2, and task 4 before task 5. Hold on, the second one is the wrong "
            "way round.",
            _want("1<2", "5<4"),
        ),
        (
            "Task 1 before task 2. Task 4 before task 5. Task 7 before task 9. "
            "The second one is backwards.",
            _want("1<2", "5<4", "7<9"),
        ),
        (
            "Task 1 before task 2. Task 3 before task 4. Robot 5 out of depot 0. "
            "Drop the two ordering rules.",
            _want("r5!d0"),
        ),
        # someone else's words corrected
        (
            "Forwarding Lee's note:\n> Robot 2 must not visit depot 1.\n"
            "Lee got the depot wrong, it's depot 3.",
            _want("r2!d3"),
        ),
        (
            "Note from Ana: 'Robot 4 must stay out of task 6.' Ana's wrong, she meant robot 8.",
            _want("r8!t6"),
        ),
        (
            "robot 4 is not allowed in depot 2. Correction from Sam below:\n> not depot 2, depot 0"
            "\nThanks.",
            _want("r4!d0"),
        ),
        (
            "Per Kim: task 2 before task 3 and robot 8 out of depot 1.\n"
            "Kim here, small fix: robot 8 should be robot 6.",
            _want("2<3", "r6!d1"),
        ),
        # the ids cleared and the ones meant in one breath
        (
            "Robot 6 can't go to depot 1. Actually, robot 6 is fine, it's robot 9 that can't.",
            _want("r9!d1"),
        ),
        (
            "Robots 1, 2 and 3 must not go to task 7. Robot 3 is fine though, leave it out.",
            _want("r1!t7", "r2!t7"),
        ),
        (
            "Robots 3, 5 and 7 are banned from depot 1 - correction, not 5, I meant 9.",
            _want("r3!d1", "r9!d1", "r7!d1"),
        ),
        (
            "Ban robot 2 from task 10. Wait, I got the numbers mixed up: ban robot 10 from task 2.",
            _want("r10!t2"),
        ),
        # a ban taken back by leaving the place open
        (
            "Robot 3 must stay out of depots 0 and 2. "
            "On second thought, leave depot 2 open for it.",
            _want("r3!d0"),
        ),
        # several corrections in one line of an update
        (
            "Rules:\n1. Robot 0 never enters depot 2.\n2. Task 1 before task 4.\n"
            "3. Robot 5 avoids task 6.\nUpdate: drop rule 3, and in rule 1 it should be robot 1.",
            _want("r1!d2", "1<4"),
        ),
        (
            "Robot 0 must stay out of depot 0. Robot 1 must stay out of depot 1. "
            "Task 3 before task "
            "4. Forget what I said about the robots.",
            _want("3<4"),
        ),
    ],
)
def test_a_later_sentence_corrects_the_rules_before_it(text: str, want: str) -> None:
    assert _read(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # "only" the ids of some of the statements before it, of robots or of places
        (
            "Robot 1 avoids depot 0. Robot 2 avoids depot 0. Robot 3 avoids depot 0. "
            "Actually, only robots 1 and 3.",
            _want("r1!d0", "r3!d0"),
        ),
        (
            "Robot 1 avoids depot 0. Robot 2 avoids depot 0. Actually, only robot 2 and robot 3.",
            _want("r2!d0", "r3!d0"),
        ),
        (
            "Robot 3 must avoid depot 1; robot 3 must also avoid depot 2. Hmm, just depot 2.",
            _want("r3!d2"),
        ),
        ("Robot 6 is banned from tasks 8 to 10. Only 8 and 10.", _want("r6!t8", "r6!t10")),
        ("robots 4,5 no depot 1. actually 4 only", _want("r4!d1")),
        # bare numbers for the list just stated, taken out or added
        ("Keep robots 1, 2 and 3 out of depot 0. Remove 2.", _want("r1!d0", "r3!d0")),
        (
            "Keep robots 1, 2 and 3 out of depot 0. Also 4 and 5.",
            _want("r1!d0", "r2!d0", "r3!d0", "r4!d0", "r5!d0"),
        ),
        (
            "Robot 9 can't enter depot 1. Robot 10 neither. Actually remove robot 10 again.",
            _want("r9!d1"),
        ),
        # the new ids with words around them that say nothing more
        ("Robot 2 should never go to task 11. I mean task 12, obviously.", _want("r2!t12")),
        ("Robot 2 should never go to task 11 (err, 12).", _want("r2!t12")),
        ("Robot 2 should never go to task 11. Robot 3, I meant.", _want("r3!t11")),
        ("Robot 1 must not visit task 20. Should've said task 21.", _want("r1!t21")),
        ("Robot 11 can never visit depot 3. depot 2*", _want("r11!d2")),
        ("Robot 11 can never visit depot 3. Sorry for the confusion, depot 2.", _want("r11!d2")),
        ("Robot 11 can never visit depot 3. Autocorrect strikes again: depot 2.", _want("r11!d2")),
        (
            "Robot 2 must avoid task 3. Robot 2 must avoid task 4. I meant robot 3 for both.",
            _want("r3!t3", "r3!t4"),
        ),
        ("Task 2 must precede task 3. Ugh, wrong task: task 4 must precede task 3.", _want("4<3")),
        # orders corrected with a bare number or "the tasks"
        ("Task 10 goes before task 11. No, 11 has to come first.", _want("11<10")),
        ("Task 10 goes before task 11. Other way: 11 first.", _want("11<10")),
        (
            "Task 5 must come before task 6. And robot 4 out of depot 3. Wait, I had the tasks "
            "backwards.",
            _want("6<5", "r4!d3"),
        ),
        # withdrawals
        (
            "robot 4 cant enter depot 0, robot 5 cant enter depot 1. ignore the bit about robot 5",
            _want("r4!d0"),
        ),
        ("Robot 3 keep out of depot 2. Ignore.", ""),
        (
            "Robot 0 is banned from depot 3. Robot 1 is banned from depot 2. "
            "Lift the ban on robot 0.",
            _want("r1!d2"),
        ),
        (
            "Robot 0 is banned from depot 3. Robot 1 is banned from depot 2. Drop robot 0's ban.",
            _want("r1!d2"),
        ),
        (
            "Robot 1 must avoid depot 1. Robot 2 must avoid depot 2. Robot 3 must avoid depot 3. "
            "Rules 1 and 3 are wrong, drop them.",
            _want("r2!d2"),
        ),
        (
            "Robot 7 must not enter depot 3. Robot 7 must not enter depot 1 either. "
            "Actually only the second.",
            _want("r7!d1"),
        ),
        (
            "Robot 1 must avoid depot 1. Robot 2 must avoid depot 2. Robot 3 must avoid depot 3. "
            "Only keep the last one.",
            _want("r3!d3"),
        ),
        ("Robot 3 keep out of depot 2. Ok robot 3 can go to depot 2 now.", ""),
    ],
)
def test_more_ways_of_correcting_the_rules_before(text: str, want: str) -> None:
    assert _read(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # withdrawals in words of their own
        ("Task 7 must be finished before task 8. I've changed my mind about that one.", ""),
        ("Task 7 must be finished before task 8. I changed my mind, task 8 can go whenever.", ""),
        ("Robot 3 avoids depot 1. I retract the above.", ""),
        (
            "Task 3 must precede task 4. Actually, let's drop the requirement that task 3 precede "
            "task 4.",
            "",
        ),
        (
            "Task 12 before task 13. Robot 1 avoids depot 0. The rule about task 12 no longer "
            "stands.",
            _want("r1!d0"),
        ),
        (
            "Robot 10 is barred from depot 3. Robot 11 is barred from depot 2. Disregard the "
            "first sentence.",
            _want("r11!d2"),
        ),
        # "everything except ...": the rules named stay, the others go
        (
            "Robot 1 avoids depot 1. Task 4 before task 5. Scratch everything above except the "
            "depot rule.",
            _want("r1!d1"),
        ),
        (
            "Robot 1 avoids depot 1. Robot 3 avoids depot 2. Task 4 before task 5. Forget all of "
            "it except robot 3.",
            _want("r3!d2"),
        ),
        # ids corrected in passing, or in other words
        ("Robot 9, not robot 8, must stay away from task 2.", _want("r9!t2")),
        ("Robot 9 (not robot 8) must stay away from task 2.", _want("r9!t2")),
        ("Robot 1 must avoid depot 1. Replace depot 1 with depot 2 in the above.", _want("r1!d2")),
        ("Robot 6 mustn't enter depot 3. Hang on, I was thinking of robot 8.", _want("r8!d3")),
        ("Robot 0 mustn't visit task 4. Ehh, not task 4, task 14.", _want("r0!t14")),
        # a ban lifted by a pronoun for the robot just named
        ("Robot 4 can't enter depot 1 or depot 2. Actually it can enter depot 2.", _want("r4!d1")),
    ],
)
def test_withdrawals_and_corrections_in_other_words(text: str, want: str) -> None:
    assert _read(text) == want
    assert_every_statement_once(text)


@given(
    new=st.integers(0, 11),
    old=st.integers(0, 11),
    task=st.integers(0, 29),
    marks=st.sampled_from([(", not ", ","), (" (not ", ")"), (", instead of ", ",")]),
)
def test_ids_corrected_in_passing_leave_no_clause(
    new: int, old: int, task: int, marks: tuple[str, str]
) -> None:
    text = f"Robot {new}{marks[0]}robot {old}{marks[1]} must stay away from task {task}."
    assert _read(text) == f"r{new}!t{task}"


@pytest.mark.parametrize(
    "text",
    [
        "Robot 1 must avoid depot 1. Robot 2 must avoid depot 2. Rule 2 is wrong, drop it.",
        "Robot 1 must avoid depot 1. Robot 2 must avoid depot 2. Rules 1 and 2 are wrong.",
    ],
)
def test_rules_said_to_be_wrong_give_no_clause_of_their_own(text: str) -> None:
    got = _read(text).split()
    assert set(got) <= {"r1!d1", "r2!d2"} and "r2!d2" not in got


@settings(max_examples=30, deadline=None)
@given(
    robots=st.lists(st.integers(0, 11), min_size=2, max_size=4, unique=True),
    depots=st.lists(st.integers(0, 3), min_size=4, max_size=4),
    word=st.sampled_from(["Actually, just", "Actually only", "Sorry, only", "hmm, just"]),
)
def test_just_the_last_robot_keeps_its_own_rules_alone(
    robots: list[int], depots: list[int], word: str
) -> None:
    rules = " ".join(
        f"Robot {r} must not enter depot {d}." for r, d in zip(robots, depots, strict=False)
    )
    text = f"{rules} {word} robot {robots[-1]}."
    assert _read(text) == f"r{robots[-1]}!d{depots[len(robots) - 1]}"


@pytest.mark.parametrize(
    "text",
    [
        # "just"/"only" with a rule of its own, or with nothing before to narrow, adds or edits
        "Robot 2 must not enter depot 1. Robot 5 must not enter depot 3. Just robot 5 must also "
        "avoid task 4.",
        "Robot 5 must not enter depot 3. Actually, just robot 5.",
    ],
)
def test_just_robot_n_withdraws_no_rule_that_names_it(text: str) -> None:
    assert "r5!d3" in _read(text)


@settings(max_examples=25, deadline=None)
@given(
    word=st.sampled_from(["Disregrad", "Disreagrd", "Scrach", "Forgte", "Ignroe"]),
    robot=st.integers(0, 11),
    depot=st.integers(0, 3),
)
def test_a_misspelt_withdrawal_is_cut_off_the_rule_after_it(
    word: str, robot: int, depot: int
) -> None:
    rule = f"robot {robot} must stay out of depot {depot}."
    text = f"Robot 1 must stay out of depot 2. {word} that, {rule}"
    texts = [s.text for s in split_statements(text)]
    assert texts[-1] == rule
    assert _read(text) == f"r{robot}!d{depot}"


@given(
    n=st.integers(1, 9),
    word=st.sampled_from(["Correction to", "Fix for", "Correction on", "Small fix to"]),
)
def test_a_bare_number_before_a_colon_names_the_rule(n: int, word: str) -> None:
    d = parse_directive(f"{word} {n}: robot 7")
    assert d is not None and d.kind == "replace" and d.target == n


def test_a_number_in_a_correction_without_a_colon_is_no_rule_number() -> None:
    d = parse_directive("correction to depot 3")
    assert d is None or d.target is None


@pytest.mark.parametrize(
    "words",
    [
        "Let me rephrase: robot 2 can't use depot 3.",
        "What I meant was robot 2 can't use depot 3.",
        "To clarify, robot 2 can't use depot 3.",
        "Revised: robot 2 can't use depot 3.",
        "Amend that to depot 3.",
        "Please amend to depot 3.",
        "Correct that: depot 3.",
        "Revision: depot 3.",
        "Erratum: depot 3.",
        "Edit - depot 3.",
        "The depot number was wrong, it's depot 3.",
        "Hmm, I think it was depot 3.",
        "Meant depot 3.",
    ],
)
def test_words_that_restate_or_correct_the_rule_before(words: str) -> None:
    text = f"Robot 2 can't use depot 1. {words}"
    assert _read(text) == "r2!d3"
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("words", "want"),
    [
        ("Cancel.", _want("r2!d1", "3<4")),
        ("Belay that.", _want("r2!d1", "3<4")),
        ("Rescind that.", _want("r2!d1", "3<4")),
        ("No longer needed.", _want("r2!d1", "3<4")),
        ("Not needed anymore.", _want("r2!d1", "3<4")),
        ("Pretend I never said that.", _want("r2!d1", "3<4")),
        ("Revoke the depot 1 ban.", _want("3<4", "r5!t6")),
    ],
)
def test_words_that_withdraw_a_rule_before(words: str, want: str) -> None:
    text = f"Robot 2 can't use depot 1. Task 3 before task 4. Robot 5 avoids task 6. {words}"
    assert _read(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    "text",
    [
        "Task 4 before task 6. Task 6 should actually come first.",
        "Task 4 before task 6 - or rather, after it.",
    ],
)
def test_an_order_turned_round_in_words(text: str) -> None:
    assert _read(text) == "6<4"


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a rule restated only to say whose it is
        ("Robot 3 must avoid depot 1. No, it's robot 4 that must avoid it.", _want("r4!d1")),
        (
            "Robot 3 must avoid depot 1. Scratch that: robot 4, not robot 3, is the one to keep "
            "out.",
            _want("r4!d1"),
        ),
        # a rule named by its ids or its kind
        (
            "Robot 3 must avoid depot 1. Task 2 before task 5. "
            "The robot 3 rule should say depot 2.",
            _want("r3!d2", "2<5"),
        ),
        (
            "Robot 3 must avoid depot 1. Task 2 before task 5. In the depot rule, make it depot 3.",
            _want("r3!d3", "2<5"),
        ),
        (
            "Robot 3 must avoid depot 1. Task 2 before task 5. For the ordering rule, swap the "
            "tasks.",
            _want("r3!d1", "5<2"),
        ),
        (
            "Robot 3 must avoid depot 1. Task 2 before task 5. Flip the ordering rule.",
            _want("r3!d1", "5<2"),
        ),
        # starting over
        ("Ignore everything above; new rules: robot 1 avoids depot 2.", _want("r1!d2")),
        ("Robot 7 avoids depot 0. Let's start again. Robot 8 avoids depot 1.", _want("r8!d1")),
        ("Robot 7 avoids depot 0. Reset. Robot 8 avoids depot 1.", _want("r8!d1")),
        ("Robot 7 avoids depot 0. Start over: robot 8 avoids depot 1.", _want("r8!d1")),
        # bare numbers of the list just stated
        ("Robot 0 shouldn't enter depot 2 or 3. Scratch 3.", _want("r0!d2")),
        ("Robot 0 shouldn't enter depot 2 or 3. Cross out depot 3.", _want("r0!d2")),
        ("Robots 5, 6, 7 avoid depot 1. 8 instead of 6.", _want("r5!d1", "r8!d1", "r7!d1")),
        ("Robots 5, 6, 7 avoid depot 1. For 6 read 8.", _want("r5!d1", "r8!d1", "r7!d1")),
        ("Task 10 goes before task 11. Task 11 before task 12. Strike #2.", _want("10<11")),
        ("Task 8 must wait for task 3. Wrong way, task 3 waits for task 8.", _want("8<3")),
    ],
)
def test_corrections_that_name_their_rule_or_start_over(text: str, want: str) -> None:
    assert _read(text) == want
    assert_every_statement_once(text)


@given(depot=st.integers(0, 3), a=st.integers(0, 29), b=st.integers(0, 29))
def test_a_depot_never_replaces_a_task_of_a_precedence(depot: int, a: int, b: int) -> None:
    text = f"Task {a} before task {b}. Make it depot {depot}."
    assert "!" not in _read(text)


@given(
    old=st.integers(0, 3), new=st.integers(0, 3), whom=st.sampled_from(["No robot", "Every robot"])
)
def test_a_new_depot_replaces_the_depot_of_a_ban_on_every_robot(
    old: int, new: int, whom: str
) -> None:
    """A ban that names no robot id ("No robot may enter depot 4") is no precedence: "make that
    depot 3" moves it."""
    verb = "may enter" if whom == "No robot" else "must avoid"
    text = f"{whom} {verb} depot {old}. Hmm, actually make that depot {new}."
    assert _read(text) == _want(*(f"r{r}!d{new}" for r in range(12)))


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a correction aimed at a rule by its number, its place or its ids
        (
            "Robot 1 avoids depot 1. Robot 2 avoids depot 2. Make rule 1 about depot 0.",
            _want("r1!d0", "r2!d2"),
        ),
        (
            "Robot 1 avoids depot 1. Robot 2 avoids depot 2. Robot 4 avoids depot 3. "
            "Put robot 5 in place of robot 4 in rule 3.",
            _want("r1!d1", "r2!d2", "r5!d3"),
        ),
        (
            "Robot 3 avoids depot 2. Robot 5 avoids depot 1. Regarding robot 3: it's depot 1, "
            "not depot 2.",
            _want("r3!d1", "r5!d1"),
        ),
        (
            "Robot 5 avoids depot 2. Task 1 before task 2. About the depot 2 ban - that's for "
            "robot 6 not robot 5.",
            _want("r6!d2", "1<2"),
        ),
        (
            "robot 5 - depot 2 off limits. robot 6 - depot 3 off limits. typo in the 2nd one, "
            "its robot 8",
            _want("r5!d2", "r8!d3"),
        ),
        (
            "robot 5: depot 2 off limits\nrobot 6: depot 3 off limits\n^ robot 8 not 6",
            _want("r5!d2", "r8!d3"),
        ),
        # one rule of a sentence that joins several
        (
            "Robot 5 avoids depot 2, robot 6 avoids depot 3, robot 7 avoids depot 1. Delete the "
            "middle one.",
            _want("r5!d2", "r7!d1"),
        ),
        ("Robot 5 avoids depot 2, robot 6 avoids depot 3. Scratch the first.", _want("r6!d3")),
        (
            "Robot 5 avoids depot 2. Robot 6 avoids depot 3. Robot 7 avoids depot 1. Delete the "
            "middle one.",
            _want("r5!d2", "r7!d1"),
        ),
    ],
)
def test_corrections_aimed_at_one_rule(text: str, want: str) -> None:
    assert _read(text) == want
    assert_every_statement_once(text)


@given(robot=st.integers(0, 11), depot=st.integers(0, 3))
def test_a_bare_subject_before_a_dash_stays_with_its_rule(robot: int, depot: int) -> None:
    texts = [s.text for s in split_statements(f"robot {robot} - depot {depot} off limits.")]
    assert len(texts) == 1


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # new ids for the rule of other ids, in a sentence of several rules
        (
            "Robots 10-11 keep out of depot 3, robot 5 never goes to task 20, task 10 must be "
            "completed before task 11. and it's task 21 for robot 5.",
            _want("r10!d3", "r11!d3", "r5!t21", "10<11"),
        ),
        (
            "Robot 5 avoids depot 2. Robot 6 avoids depot 2. It's depot 3 for robot 6.",
            _want("r5!d2", "r6!d3"),
        ),
        (
            "Robot 5 avoids depot 2. Task 1 before task 2. For robot 5 make it depot 3.",
            _want("r5!d3", "1<2"),
        ),
        # a new end of a range
        (
            "Keep robots 0 through 3 out of depot 2. Hmm, through 4 actually.",
            _want("r0!d2", "r1!d2", "r2!d2", "r3!d2", "r4!d2"),
        ),
        (
            "Robots 2-5 must avoid task 7. Sorry, to 6.",
            _want("r2!t7", "r3!t7", "r4!t7", "r5!t7", "r6!t7"),
        ),
        ("Robot 1 must avoid depot 3. Hmm, 2 actually.", _want("r1!d2")),
    ],
)
def test_new_ids_for_one_rule_or_one_end_of_a_range(text: str, want: str) -> None:
    assert _read(text) == want
    assert_every_statement_once(text)


@given(a=st.integers(0, 5), b=st.integers(6, 11), end=st.integers(0, 11))
def test_a_new_end_never_makes_a_range_run_backwards(a: int, b: int, end: int) -> None:
    got = _read(f"Robots {a} to {b} must avoid depot 1. Sorry, through {end}.").split()
    robots = sorted(int(c[1:].split("!")[0]) for c in got)
    assert robots == (list(range(a, end + 1)) if end > a else list(range(a, b + 1)))


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a correction fixes the id the environment lacks (30 tasks, 12 robots here)
        ("Task 45 before task 3. Oops, task 25.", _want("25<3")),
        ("Task 45 before task 3. Oops, 25.", _want("25<3")),
        ("Robot 14 must avoid depot 2. Typo, robot 4.", _want("r4!d2")),
        # notes after the rules
        ("Robot 1 avoids depot 2. PS: ignore that, robot 1 is fine.", ""),
        ("Robot 1 avoids depot 2. P.S. make that depot 3.", _want("r1!d3")),
        # the rule's verb left unsaid after the ids
        (
            "Robot 1 and robot 2 must stay away from depot 0. Correction: only robot 1 must.",
            _want("r1!d0"),
        ),
        # "I was wrong about ..."
        ("Robots 1 and 2 can't do task 5. I was wrong about robot 2.", _want("r1!t5")),
        ("Robots 1 and 2 can't do task 5. I was wrong about robot 2, it can.", _want("r1!t5")),
        (
            "Robots 1 and 2 can't do task 5. I was wrong about robot 2, it's robot 3.",
            _want("r1!t5", "r3!t5"),
        ),
        # more ways of saying the ids meant
        ("Robot 4 should stay clear of depot 1, well actually depot 2.", _want("r4!d2")),
        ("Robot 4 should stay clear of depot 1. Meant to say depot 2.", _want("r4!d2")),
        ("Robot 4 should stay clear of depot 1. Read depot 2 for depot 1.", _want("r4!d2")),
        ("Robot 4 should stay clear of depot 1. s/depot 1/depot 2/", _want("r4!d2")),
    ],
)
def test_corrections_of_unknown_ids_and_in_notes(text: str, want: str) -> None:
    assert _read(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("Robot 1 avoids depot 2. Robot 3 avoids depot 1. Drop the former.", _want("r3!d1")),
        ("Robot 1 avoids depot 2. Robot 3 avoids depot 1. Drop the latter.", _want("r1!d2")),
        (
            "Robot 1 avoids depot 2. Robot 3 avoids depot 1. The latter should be robot 4.",
            _want("r1!d2", "r4!d1"),
        ),
        (
            "Robot 1 avoids depot 2. Robot 3 avoids depot 1. The former should be depot 0.",
            _want("r1!d0", "r3!d1"),
        ),
        # a place named by kind and number is not a task of the same number
        (
            "Robot 1 avoids depot 2. Robot 3 avoids depot 1. Task 1 before task 2. "
            "Drop everything about depot 2.",
            _want("r3!d1", "1<2"),
        ),
        (
            "Robot 1 avoids depot 2. Robot 3 avoids depot 1. Task 1 before task 2. "
            "Everything about depot 2 is cancelled.",
            _want("r3!d1", "1<2"),
        ),
        # "it" for the task a precedence opens with
        ("Task 8 depends on task 7. Correction: it depends on task 6.", _want("6<8")),
    ],
)
def test_rules_named_as_former_latter_or_by_a_place(text: str, want: str) -> None:
    assert _read(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        (
            "Please make sure task 11 is finished before task 14 starts. On second thought, "
            "let's not bother with that.",
            "",
        ),
        (
            "Robot 0 is not allowed into depot 1. Let me correct myself: robot 0 is not allowed "
            "into depot 2.",
            _want("r0!d2"),
        ),
        (
            "Robot 0 is not allowed into depot 1. My mistake, I was looking at the wrong sheet - "
            "it's depot 2.",
            _want("r0!d2"),
        ),
        (
            "Robots 2 and 3 mustn't use depot 0. Just realised robot 3 is already restricted "
            "elsewhere, so only robot 2.",
            _want("r2!d0"),
        ),
        ("Robot 4 can't go to depot 1 - I mean it can, but robot 5 can't.", _want("r5!d1")),
        # the subject of "is fine" leaves the rule, not the ids after it
        (
            "Robot 2 must stay out of depots 1 and 3. Depot 3 is fine actually, just depot 1.",
            _want("r2!d1"),
        ),
        ('For now, robot 5 avoids depot 3. Scratch "for now" - permanently.', _want("r5!d3")),
    ],
)
def test_corrections_with_their_reasons_around_them(text: str, want: str) -> None:
    assert _read(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize("words", ["Lose that one.", "Bin that.", "Kill that rule.", "X that."])
def test_plain_words_that_withdraw_the_rule_before(words: str) -> None:
    text = f"Task 2 before task 3. Robot 1 must not go to depot 0. {words}"
    assert _read(text) == "2<3"
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("Robot 4 avoids depot 2, and so does robot 5. Forget robot 5.", _want("r4!d2")),
        ("Robot 4 avoids depot 2, and so does robot 5. Actually robot 5 doesn't.", _want("r4!d2")),
        ("Robot 4 avoids depot 2 and depot 3. Only depot 2 for now.", _want("r4!d2")),
        (
            "Robot 1 must not go to depot 0; task 2 before task 3; robot 4 must not go to depot "
            "1. Get rid of the ordering.",
            _want("r1!d0", "r4!d1"),
        ),
    ],
)
def test_withdrawals_of_part_of_a_sentence(text: str, want: str) -> None:
    assert _read(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a set named in a correction stands for its ids
        (
            "Robot 3 must avoid depot 1. Actually make that all robots.",
            _want(*(f"r{r}!d1" for r in range(12))),
        ),
        (
            "Robots 1 and 2 must avoid depot 1. Make that every robot except robot 2.",
            _want(*(f"r{r}!d1" for r in range(12) if r != 2)),
        ),
        # withdrawals by kind in the plural, and of several robots' rules
        (
            "Task 2 before task 4. Task 4 before task 6. Robot 1 avoids depot 0. Delete all the "
            "orderings.",
            _want("r1!d0"),
        ),
        (
            "Task 2 before task 4. Task 4 before task 6. Robot 1 avoids depot 0. Delete the "
            "orderings.",
            _want("r1!d0"),
        ),
        (
            "Robot 1 avoids depot 0. Robot 2 avoids depot 0. Robot 3 avoids depot 0. Delete the "
            "bans for robots 1 and 2.",
            _want("r3!d0"),
        ),
    ],
)
def test_sets_and_plurals_in_corrections(text: str, want: str) -> None:
    assert _read(text) == want
    assert_every_statement_once(text)


@given(
    first=st.integers(0, 11),
    added=st.integers(0, 11),
    meant=st.integers(0, 11),
    depot=st.integers(0, 3),
    words=st.sampled_from(
        [
            "Robot {a} too. No wait, robot {m}.",
            "Same goes for robot {a} - no wait, robot {m}.",
            "Robot {a} too. Sorry, {m}.",
        ]
    ),
)
def test_a_correction_right_after_a_widening_corrects_the_added_ids(
    first: int, added: int, meant: int, depot: int, words: str
) -> None:
    if len({first, added, meant}) < 3:
        return
    text = f"Robot {first} must avoid depot {depot}. " + words.format(a=added, m=meant)
    assert _read(text) == _want(f"r{first}!d{depot}", f"r{meant}!d{depot}")


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("Robot 3 must avoid task seven, no, eight.", "r3!t8"),
        ("Robot 3 must avoid depot 1. Sorry, two.", "r3!d2"),
    ],
)
def test_a_bare_number_word_after_a_correction_word_is_the_new_id(text: str, want: str) -> None:
    assert _read(text) == want


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a rule named by words of its own text, not the latest rule
        (
            "Crane bot 7 never to depot 3. Task 6 before task 7. Robot 8 never to task 13. "
            "Strike the crane bot rule.",
            _want("6<7", "r8!t13"),
        ),
        (
            "Robot 0 never at depot 1 (the loading bay). Task 3 before task 4. "
            "Scrap the loading-bay rule.",
            _want("3<4"),
        ),
        # a rule said to be off, by its own words or its kind
        (
            "Robot 0 never at depot 1 (the loading bay). Task 3 before task 4. "
            "The loading-bay rule is off.",
            _want("3<4"),
        ),
        (
            "Task 2 before task 3. Robot 9 avoids depot 3. Task 3 before task 4. Oh and the "
            "ordering rules are all off, keep only the robot one.",
            _want("r9!d3"),
        ),
        # "after some thought" opens a correction as "on second thought" does
        (
            "Task 12 before task 13. Robot 9 avoids task 0. Robot 8 avoids depot 2. After some "
            "thought, drop the robot 9 one.",
            _want("12<13", "r8!d2"),
        ),
        # "off task N" restated with "instead of": the robot's rule replaced
        (
            "Keep robot 0 off task 9. Keep robot 1 off task 8. Actually robot 0 off task 7 "
            "instead of task 9.",
            _want("r0!t7", "r1!t8"),
        ),
        # words no rule holds withdraw nothing, rather than the latest rule
        (
            "Robot 1 avoids depot 2. Robot 2 avoids depot 3. Forget the night-shift rule.",
            _want("r1!d2", "r2!d3"),
        ),
        # kinds, places and places in the message are not words of a rule's own
        ("Robot 1 avoids depot 2. Task 1 before task 2. Forget the ordering rule.", _want("r1!d2")),
        ("Robot 1 avoids depot 2. Robot 2 avoids depot 3. Delete the wrong one.", _want("r1!d2")),
    ],
)
def test_a_cancel_names_its_rule_by_words_of_the_rule(text: str, want: str) -> None:
    assert _read(text) == want


@given(
    robot=st.integers(0, 11),
    other=st.integers(0, 11),
    a=st.integers(0, 29),
    b=st.integers(0, 29),
    verb=st.sampled_from(["no entry to", "no access to", "must avoid"]),
)
def test_a_rule_restated_after_i_mean_replaces_that_robots_rule(
    robot: int, other: int, a: int, b: int, verb: str
) -> None:
    """ "No, sorry, I mean robot R no entry to task B" replaces robot R's rule of the message,
    in any of the ban's wordings; the other robot's rule stays."""
    if robot == other or a == b:
        return
    text = (
        f"Robot {other} {verb} task {a}. Robot {robot} {verb} task {a}. "
        f"No, sorry, I mean robot {robot} {verb} task {b}."
    )
    assert _read(text) == _want(f"r{other}!t{a}", f"r{robot}!t{b}")
