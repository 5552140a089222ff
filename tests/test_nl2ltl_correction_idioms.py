"""Still more of the ways operators write: permissions and reports that are no rules, lists on
one line, exceptions late in a sentence, and corrections in the words of a shift lead (a rule
named by its kind or its place, a withdrawal of one part, the ids meant said after an
explanation). Each test states the reading the operator meant."""

from __future__ import annotations

import pytest

from tests.nl2ltl_short import assert_every_statement_once, read_message_short


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a permission, a report or a state gives no clause, and lends no id to the next rule
        ("Robots 0 through 5 are allowed to go into depot 3 again.", ""),
        ("Robot 2 must avoid depot 3 and depot 1. Robot 2 may enter depot 1 again.", "r2!d3"),
        ("Status: tasks 0-4 done, 5-9 pending. Task 5 must be completed before task 9.", "5<9"),
        ("Update: tasks 2 to 6 completed. Robot 1 must not visit task 15.", "r1!t15"),
        ("Robots 0-3 are on charging rotation. Robot 9 must not visit depot 2.", "r9!d2"),
        (
            "Hmm, robot 3 must not visit depot 0 or depot 2. Let robot 3 into depot 2 after all.",
            "r3!d0",
        ),
        ("Robot 3 went to task 5 twice. Don't let robot 3 go to task 5 again.", "r3!t5"),
        # lists on one line, bullets and stars
        (
            "Notes • robot 1 must stay out of depot 2 • task 12 must come after task 3 • lunch at "
            "noon",
            "r1!d2 3<12",
        ),
        (
            "Notes: * robot 6 must avoid depot 0 * task 11 waits for task 10 * coffee is on",
            "r6!d0 10<11",
        ),
        # shorthand and misspellings
        ("r4 & r5 must stay outta t13", "r4!t13 r5!t13"),
        ("no robot exept r10 may enter dep 0", " ".join(f"r{r}!d0" for r in range(12) if r != 10)),
        ("robot seven must nevr visit task ninteen", "r7!t19"),
        ("robot 8 must not go 2 dep1", "r8!d1"),
    ],
)
def test_what_is_no_rule_lists_and_shorthand(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # an exception later in its sentence goes with the list that holds its ids
        ("Robots 2 through 7 must avoid task 11, except 4 and 5.", "r2!t11 r3!t11 r6!t11 r7!t11"),
        (
            "Robots 2 through 7 must avoid task 11, other than 4.",
            "r2!t11 r3!t11 r5!t11 r6!t11 r7!t11",
        ),
        ("Tasks 10-13 must be done before task 20, except task 12.", "10<20 11<20 13<20"),
        (
            "Keep robots 1 to 4 out of task 9, but not 3, and robots 6 to 7 out of depot 2.",
            "r1!t9 r2!t9 r4!t9 r6!d2 r7!d2",
        ),
        # "both of those" as the subject of an order word
        ("Task 2 feeds tasks 5 and 6, and both of those feed task 11.", "2<5 2<6 5<11 6<11"),
        (
            "Task 2 fans out to tasks 5, 6 and 7, and task 12 waits for all three of those.",
            "2<5 2<6 2<7 5<12 6<12 7<12",
        ),
        ("Task 20 is the last step. Tasks 11 and 12 both feed into it.", "11<20 12<20"),
        ("Task 9 is the big one. Task 4 must come before it.", "4<9"),
        # a task widened into a fan-in joins its list
        ("Tasks 3, 4 and 5 must precede task 17. Plus task 8.", "3<17 4<17 5<17 8<17"),
        (
            "Tasks 1 and 2 must be done before task 9 - widen that to include task 6 as well.",
            "1<9 2<9 6<9",
        ),
    ],
)
def test_exceptions_and_widened_orders(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # one rule of a sentence that joins several, named by its place or its ids
        (
            "Tonight: robot 1 must not go to depot 3, task 4 must be finished before task 8, and "
            "robot 5 must avoid task 9. Scratch the second one, planning sequenced those.",
            "r1!d3 r5!t9",
        ),
        (
            "Rules: robot 2 must avoid task 7, robot 6 must avoid task 8, robot 9 must avoid depot "
            "1. Strike rules one and three, only the robot 6 one stands.",
            "r6!t8",
        ),
        ("Task 3 before task 9, and task 9 before task 11. Take the first part back.", "9<11"),
        (
            "Task 2 has to wait for task 1, and task 8 has to wait for task 2. Take out the bit "
            "about task 8, it can go whenever.",
            "1<2",
        ),
        (
            "Task 5 must precede task 13, and keep robot 7 away from depot 1. Sorry, the "
            "precedence should be task 5 before task 14.",
            "5<14 r7!d1",
        ),
        (
            "Robots 3, 4 and 5 must not visit depot 2 or task 16. Oh, and cancel the task 16 part "
            "for robot 5, it has the ramp kit.",
            "r3!d2 r3!t16 r4!d2 r4!t16 r5!d2",
        ),
        (
            "Task 7 must wait for task 3 and task 4. Wait, task 4 isn't a prerequisite after "
            "all, only task 3.",
            "3<7",
        ),
        (
            "Robot 1 must avoid task 5. Robot 2 must avoid task 6. Let me walk back the first "
            "rule - keep the other one.",
            "r2!t6",
        ),
        (
            "Robot 4 must avoid task 2. Robot 9 must avoid depot 3. I'll drop the robot 4 one.",
            "r9!d3",
        ),
        (
            "Robot 7 must not enter task 12. Task 11 must come before task 3 - hmm, no, I don't "
            "need that one after all.",
            "r7!t12",
        ),
    ],
)
def test_withdrawals_of_one_part(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # chains and swaps with bare numbers
        ("Do 3, then 8, then 12. Hold on, swap the last two.", "3<12 12<8"),
        ("First 6, then 7, then 9. Actually the middle one should be task 10, not 7.", "6<10 10<9"),
        ("Task 4 then task 8 then task 11. Actually swap 8 and 11.", "4<11 11<8"),
        # a rule named by its kind, its place or as "that range"
        (
            "Robots 5 to 8 must stay out of depot 3. Actually, make the depot ban robots 5 to 9.",
            "r5!d3 r6!d3 r7!d3 r8!d3 r9!d3",
        ),
        (
            "Robots 2-6 must not go to depot 1. Correction - that range should be 2-4; robot 5 is "
            "our depot 1 specialist.",
            "r2!d1 r3!d1 r4!d1",
        ),
        (
            "Robots 1 through 3 must not enter depot 0. Task 5 must come first, before task 6. "
            "Oh, and a correction on the depot rule: robot 3 is fine there, it's robots 1 to 2 "
            "only.",
            "r1!d0 r2!d0 5<6",
        ),
        (
            "Robot 1 must avoid depot 3. Robot 2 must avoid task 4. Robot 6 must avoid task 20. "
            "Scratch robot 2's, and for robot 6 make it task 21 instead of task 20.",
            "r1!d3 r6!t21",
        ),
        (
            "Robots 0, 3 and 7 must not enter depot 2, and robot 9 must not enter task 5. Drop the "
            "task rule, and on the depot rule just robot 7.",
            "r7!d2",
        ),
        (
            "Robot 10 must not go into task 3. Oh and robot 8 must not go into depot 1. Nix the "
            "first one; and for the second, make it robot 11.",
            "r11!d1",
        ),
        # the ids meant, in other words
        (
            "Robot 5 must keep out of task 4 and task 9. Actually both robot 5 and robot 1.",
            "r5!t4 r5!t9 r1!t4 r1!t9",
        ),
        (
            "Robots 0 through 2 must not enter depot 3. Let me widen that: robots 0 through 4.",
            "r0!d3 r1!d3 r2!d3 r3!d3 r4!d3",
        ),
        (
            "Robot 2 must not visit depot 1 or depot 2. Replace that with depot 2 and task 8.",
            "r2!d2 r2!t8",
        ),
        ("robot 6 must not go to depot 2. I mean depot 3. As you were, depot 2 it is.", "r6!d2"),
        ("Tasks 3 and 4 must be done before task 7. Read 9 for 7 there, my mistake.", "3<9 4<9"),
        (
            "Robot 4 must never visit task 6. Ugh, typo on my side, that should read task 16.",
            "r4!t16",
        ),
        ("Robot 9 is banned from depot 1. Hmm, wrong robot - it's robot 7 that's banned.", "r7!d1"),
        (
            "Task 7 is off-limits for robot 1. Scratch that - make it off-limits for robots 1 "
            "and 4 both.",
            "r1!t7 r4!t7",
        ),
        ("Robot 3 must avoid depot 2. Scratch that and make it robot 5.", "r5!d2"),
        (
            "Robot 2 must never visit task 8. No wait, task 9. Hmm, actually 8 was right all "
            "along.",
            "r2!t8",
        ),
        (
            "Robot 1 must avoid depot 2. Task 6 must come before task 9. Reverse the second one, "
            "the planner had it upside down.",
            "r1!d2 9<6",
        ),
        (
            "Robot 6 may not go into depot 1. Never mind, cancel that. Actually no, un-cancel it, "
            "the supervisor says it stands.",
            "r6!d1",
        ),
        ("Robot 11 must avoid depot 2 - no, depot 0, depot 2 is fine.", "r11!d0"),
        (
            "Robot 8 must avoid task 9. Robot 6 must avoid task 9 as well. Actually no, 6 "
            "needs it.",
            "r8!t9",
        ),
        (
            "Robot 2 must stay away from depot 0. Last thing - the earlier note about robot 2 was "
            "wrong, it's robot 4 that must stay away from depot 0.",
            "r4!d0",
        ),
        (
            "Robot 10 must not visit depot 3 or task 7. Make it depot 1 rather than depot 3, "
            "task 7 "
            "stays.",
            "r10!d1 r10!t7",
        ),
    ],
)
def test_corrections_in_a_shift_leads_words(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)
