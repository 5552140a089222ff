"""Rules as shift leads write them, outside corrections: "every robot from 5 to 9" (a range,
not a time), chains whose steps hold several tasks, list items labelled "Rule 2:" or naming no
ids, a place reserved for some robots, a robot and a place that "must never meet". Each test
states the reading the operator meant."""

from __future__ import annotations

import pytest

from tests.nl2ltl_short import assert_every_statement_once, read_message_short


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # "every robot from A to B" is a range of robots, not a time from 5 to 9
        ("Every robot from 5 to 9 must stay off depot 1.", "r5!d1 r6!d1 r7!d1 r8!d1 r9!d1"),
        (
            "Every robot from 3 up to 7 must stay off depot 1, with the exception of robots 4 "
            "and 6.",
            "r3!d1 r5!d1 r7!d1",
        ),
        ("Every robot from 2 to 5 must stay out of depot 3, but not robot 4.", "r2!d3 r3!d3 r5!d3"),
        # the excuse after a correction is no id
        ("Robot 4 must never visit task 23. Correction: task 28, fat fingers.", "r4!t28"),
    ],
)
def test_every_robot_from_a_range_and_excuses_after_corrections(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a step whose tasks are free among themselves is a step of the chain still
        ("First task 3, then tasks 4 and 5 in either order, then task 6.", "3<4 3<5 4<6 5<6"),
        (
            "Task 0 first. After it, tasks 1, 2 and 3 in any order, and all three must be done "
            "before task 4.",
            "0<1 0<2 0<3 1<4 2<4 3<4",
        ),
        # "both of those" after "task 1 and task 2" is both tasks
        (
            "Task 0 must be finished before task 1 and task 2, and both of those before task 3.",
            "0<1 0<2 1<3 2<3",
        ),
    ],
)
def test_chains_with_steps_of_several_tasks(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a chain restated, with the task it replaces after it or the one it skips before it
        (
            "Task 3 before task 4, task 4 before task 8. Sorry - the chain is task 3, then task 4, "
            "then task 9, not task 8.",
            "3<4 4<9",
        ),
        (
            "Task 1 must be completed before task 2, then task 2 before task 3, then task 3 before "
            "task 4. Correction on the chain - skip task 3, it goes 1, 2, 4.",
            "1<2 2<4",
        ),
    ],
)
def test_chains_restated(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # "Rule 2:" labels an item: its number is no id
        (
            "Rule 1: robot 3 must never visit depot 0. Rule 2: robots 6 and 7 must never visit "
            "task 15. Rule 3: task 4 must come before task 5. That is all from control.",
            "r3!d0 r6!t15 r7!t15 4<5",
        ),
        (
            "Rule 1: robot 6 must never visit task 4, task 9 or task 13. Rule 2: task 1 must be "
            "completed before task 21. Everything else as per yesterday's sheet.",
            "r6!t4 r6!t9 r6!t13 1<21",
        ),
        # an item of a list that names no ids and states no rule lends its numbers to none
        (
            "Briefing, berth 4 discharge.\n(a) Robots 2 to 3 must stay out of depot 1.\n(b) Task "
            "21 must precede task 22.\n(c) Quay crane QC5 has a 40-tonne limit today.\n(d) Robot "
            "0 must never visit task 25.",
            "r2!d1 r3!d1 21<22 r0!t25",
        ),
        (
            "Yard brief:\n- Robot 6 must not enter depots 2 and 3.\n- Task 25 has to be finished "
            "before task 26.\n- 3 reefer plugs are out in block 9; electricians on site at 10:00.",
            "r6!d2 r6!d3 25<26",
        ),
    ],
)
def test_labels_and_list_items_without_ids_lend_no_numbers(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a place reserved for some robots bans every other robot, never the ones it is kept for
        ("Depot 2 is reserved for robot 10.", " ".join(f"r{r}!d2" for r in range(12) if r != 10)),
        (
            "Depot 2 is reserved for robot 10 alone; every other robot is banned from it.",
            " ".join(f"r{r}!d2" for r in range(12) if r != 10),
        ),
        (
            "Task 4 is exclusive to robots 1 and 2. Robot 3 must avoid depot 0.",
            " ".join(f"r{r}!t4" for r in range(12) if r not in (1, 2)) + " r3!d0",
        ),
    ],
)
def test_a_place_reserved_for_some_robots(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("Robot 3 and task 25 must never meet.", "r3!t25"),
        ("Task 7 and robots 2 and 4 should never cross paths.", "r2!t7 r4!t7"),
        ("Robot 3 and robot 4 must never meet.", ""),  # two robots: no place to ban
    ],
)
def test_a_robot_and_a_place_that_must_never_meet(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # "none of" a long list of robots: every robot of it, the last ones too
        (
            "None of robots 2 through 11 may enter depot 2.",
            " ".join(f"r{r}!d2" for r in range(2, 12)),
        ),
        (
            "None of robots 1, 2, 3, 4, 5, 6, 7, 8, 9 and 10 can go to task 4.",
            " ".join(f"r{r}!t4" for r in range(1, 11)),
        ),
        ("None of robots 2, 3 and 4 may enter depot 2.", "r2!d2 r3!d2 r4!d2"),
        # tasks free among themselves, then a step after both
        ("Tasks 5 and 6 in either order, then tasks 7 and 8.", "5<7 5<8 6<7 6<8"),
        ("Tasks 5 and 6, either order; after both, tasks 7 and 8.", "5<7 5<8 6<7 6<8"),
        ("Tasks 5 and 6 in any order, then task 7, then task 8.", "5<7 6<7 7<8"),
        ("Tasks 2 and 3 can go in any order.", ""),
    ],
)
def test_long_negated_lists_and_free_steps(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a document's number is no id
        (
            "Per SOP-12, robots 0-9, but not robot 3 or robot 7, are barred from task 20.",
            " ".join(f"r{r}!t20" for r in range(10) if r not in (3, 7)),
        ),
        ("Per SOP 7 rev 2 robot 3 must avoid depot 1.", "r3!d1"),
        # misspelt set nouns after a quantifier, number words in an exception
        ("all robts exept r0 stay out of task 13", " ".join(f"r{r}!t13" for r in range(1, 12))),
        ("robots two to five, but not four, must not enter depot 1", "r2!d1 r3!d1 r5!d1"),
        # "not optional" is no hedge
        (
            "It would be nice if tasks 5 and 6 were finished before task 20, optional though. "
            "What is not optional: task 21 must be completed before task 22.",
            "21<22",
        ),
        ("This one isn't optional: robot 3 must avoid depot 2.", "r3!d2"),
        # chains: the last step, a step said done, "all three of those"
        ("first t2, then t5, then t8, and last t13", "2<5 5<8 8<13"),
        ("Task 3 has to be completed, then task 4, then task 5.", "3<4 4<5"),
        (
            "I want task 5 done, then task 6, then task 7; separately task 12 needs task 11 done "
            "first",
            "5<6 6<7 11<12",
        ),
        (
            "task 0 before tasks 2, 3 and 4, and all three of those before task 7",
            "0<2 0<3 0<4 2<7 3<7 4<7",
        ),
    ],
)
def test_document_numbers_misspelt_sets_and_chain_steps(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a call sign naming a whole set and no rule is no rule: its set is nobody's ban
        (
            "Control to all units. Robot 9 must not enter depot 3. Robot 8 must not enter depot "
            "3. Say again on robot 8 - negative, that's robot 7.",
            "r9!d3 r7!d3",
        ),
        # codes of capitals and a number are no ids
        ("Cranes QC1 to QC3 are working. Robot 4 must not enter depot 2.", "r4!d2"),
        ("Flight BA214 boards at 06:40. AGV3 must avoid task 9.", "r3!t9"),
    ],
)
def test_call_signs_and_codes_name_no_ids(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a whole set in a clause that states no rule names nobody's rule
        (
            "Ventilation fan 3 restarted after a 15 minute stoppage; all robots recalled and "
            "re-released. Robots 9 to 11 must not enter depot 3.",
            "r9!d3 r10!d3 r11!d3",
        ),
        ("Depot 2: closed to all robots.", " ".join(f"r{r}!d2" for r in range(12))),
        ("Depot 3 is closed to the whole fleet.", " ".join(f"r{r}!d3" for r in range(12))),
        # "no robot ... except" after a lead-in: the others, never the exception
        (
            "Going forward, no robot may enter depot 2 except robot 6. And task 1 must be "
            "completed before task 2.",
            " ".join(f"r{r}!d2" for r in range(12) if r != 6) + " 1<2",
        ),
        # "from tonight on" is for good, "from 14:00 onwards" a window
        (
            "Rules from tonight on: robots 3, 7 and 10 must stay out of depot 0.",
            "r3!d0 r7!d0 r10!d0",
        ),
        ("Robot 6 must avoid depot 0 from 14:00 onwards.", ""),
        # an exception cut short or said "bar"
        (
            "no robot exc 2 and 3 may enter dep 3, its flooded",
            " ".join(f"r{r}!d3" for r in range(12) if r not in (2, 3)),
        ),
        (
            "all robots excl. r4 must avoid depot 1",
            " ".join(f"r{r}!d1" for r in range(12) if r != 4),
        ),
        (
            "Every robot from 4 up to 9 inclusive, bar robot 6, must not enter depot 0.",
            "r4!d0 r5!d0 r7!d0 r8!d0 r9!d0",
        ),
        # a predecessor named as such, and numbers of levels
        ("Task 10 is a hard predecessor of task 11 and of task 12.", "10<11 10<12"),
        (
            "Production is 6% ahead of plan on level 5, well done everyone. Task 18 and task 19 "
            "must both precede task 25.",
            "18<25 19<25",
        ),
        # chains: "only then" again, "wait until that is done", steps after a semicolon
        ("Finish task 6. Only then start task 7. Only then task 8.", "6<7 7<8"),
        (
            "Survey task 13 first. Task 14 must wait until that is done, and task 15 must wait "
            "until task 14 is done.",
            "13<14 14<15",
        ),
        (
            "Task 0 first; then tasks 1 and 2 in parallel; then task 3, once both of those are "
            "done.",
            "0<1 0<2 1<3 2<3",
        ),
        (
            "Task 20 first, then tasks 21 and 22 in either order, and only when both of those are "
            "done, task 23.",
            "20<21 20<22 21<23 22<23",
        ),
        # a question others asked is no rule
        (
            "Task 20 must be completed before task 21. Some of you asked whether robot 3 could be "
            "kept out of depot 2; we're still thinking about it.",
            "20<21",
        ),
        # a robot out for a repair is a report
        (
            "Stope 4 is being backfilled, so task 9 must not be visited by robot 5. Robot 2 is out "
            "for a tyre change. Task 1 must be completed before task 12.",
            "r5!t9 1<12",
        ),
    ],
)
def test_sets_without_rules_exceptions_and_reports(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)
