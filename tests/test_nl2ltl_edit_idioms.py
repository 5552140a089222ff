"""Edits of earlier rules as shift leads write them: withdrawals with the reason after them
("scratch the depot part - the sensors on depot 3 came back clean") or aimed at one part of a
rule, exemptions with their reasons, and rules widened by naming them ("the depot 1 ban covers
robot 4 as well"). A reason is a report: its ids neither name the rule edited nor make a rule of
their own. Each test states the reading the operator meant."""

from __future__ import annotations

import pytest

from tests.nl2ltl_short import assert_every_statement_once, read_message_short


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # the reason after a withdrawal is a report
        (
            "Robot 0 must not enter depot 3 and must not visit task 2. Hmm, scratch the depot "
            "part - the floor sensors on depot 3 came back clean this morning.",
            "r0!t2",
        ),
        (
            "Robot 11 must stay out of depot 1. Task 6 must wait for task 2. Actually, forget "
            "both rules: maintenance already patched robot 11 and the planner handles task 6.",
            "",
        ),
        # a withdrawal of one kind of place of one robot's rule
        ("Robot 8 must avoid task 2 and depot 0. Scratch the depot part.", "r8!t2"),
        ("Robots 3 and 4 must avoid task 2 and depot 0. Drop the task bit.", "r3!d0 r4!d0"),
        ("Robot 5 mustn't visit depot 0 and mustn't visit task 3. Ignore the task part.", "r5!d0"),
        # a rule after the withdrawal stays a rule
        ("Robot 2 must avoid depot 1. Scratch that, robot 2 must avoid depot 2.", "r2!d2"),
        # a note said to be cancelled is a withdrawal, never a rule, whether or not it was stated
        (
            "Robot 1 must not enter task 25. Task 26 must be done before task 27. Earlier note "
            "about robot 5 and depot 2 is cancelled.",
            "r1!t25 26<27",
        ),
        ("Robot 5 must avoid depot 2. Earlier note about robot 5 and depot 2 is cancelled.", ""),
    ],
)
def test_withdrawals_with_reasons_and_parts(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # an exemption, with its reason after it or before it
        (
            "Robots 3 to 6 are banned from task 0. Robot 5 just got its lidar replaced, so it's "
            "exempt - leave it out.",
            "r3!t0 r4!t0 r6!t0",
        ),
        (
            "No robot may enter depot 2. Except robots 4 and 6, they carry the sterile kits.",
            " ".join(f"r{r}!d2" for r in range(12) if r not in (4, 6)),
        ),
        (
            "No robot except 0 and 11 may enter depot 1. Task 7 has to wait for task 2. Robot 10 "
            "is exempt from the depot 1 ban too.",
            " ".join(f"r{r}!d1" for r in range(1, 10)) + " 2<7",
        ),
        # only some ids stay
        (
            "Robots 1 through 5 must not go into task 9. Only robot 3, actually, not the rest.",
            "r3!t9",
        ),
        (
            "Tasks 10 and 11 must be done before task 20. Only task 10 matters there, forget 11.",
            "10<20",
        ),
        # a rule widened by naming it, and a robot added after a comma
        (
            "Robot 0 must not go into depot 1, robot 1 neither. Task 2 has to wait for task 9. "
            "Oh, and the depot 1 ban covers robot 4 as well.",
            "r0!d1 r1!d1 r4!d1 9<2",
        ),
        (
            "Robot 2 must not go into depot 2. Make the depot 2 ban apply to robot 6 as well.",
            "r2!d2 r6!d2",
        ),
        (
            "Robot 8 must stay away from task 10. Task 20 must be completed before task 25. "
            "Robot 8's ban also covers task 11.",
            "r8!t10 r8!t11 20<25",
        ),
    ],
)
def test_exemptions_only_and_widenings_by_name(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a list item named by its mark: "scratch 2)", "on b., ...", "one correction to (1): ..."
        (
            "Rules:\n1) robot 1 must keep out of depot 2\n2) robot 8 must keep out of task 15\n"
            "3) task 3 must be done before task 4\n4) scratch 2), robot 8 is off today anyway.",
            "r1!d2 3<4",
        ),
        (
            "Rules:\n a. robot 4 must keep clear of depot 3\n b. robot 3 must keep clear of depot 3"
            "\n c. task 25 must be done prior to task 26\n d. on b., I meant depot 2, not depot 3",
            "r4!d3 r3!d2 25<26",
        ),
        (
            "Rules today:\n(1) robot 3 must stay out of depot 3 and depot 2\n(2) task 20 must be "
            "finished before task 25\nThat is all. Oh - one correction to (1): depot 1 instead of "
            "depot 2.",
            "r3!d3 r3!d1 20<25",
        ),
    ],
)
def test_a_list_item_named_by_its_mark(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a ban lifted by naming its robot, its place left out
        (
            "Robot 7 is banned from depot 2. Robot 8 is banned from depot 3. Also the depot ban "
            "for robot 8 is lifted as of now.",
            "r7!d2",
        ),
        (
            "Robot 7 must avoid depot 2. Robot 8 must avoid depot 3 and task 4. The ban on robot 8 "
            "is lifted.",
            "r7!d2",
        ),
        # "let robot 2 in" lets it into the place of the ban just stated
        (
            "No robot may enter depot 1. On second thought, let robot 2 in after all, it is the "
            "only one with the kit.",
            " ".join(f"r{r}!d1" for r in range(12) if r != 2),
        ),
        (
            "Robots 0-4 must keep out of depot 3. Task 10 must be done before task 12. Hmm, robot "
            "2 fixes the yard gate, let it into depot 3.",
            "r0!d3 r1!d3 r3!d3 r4!d3 10<12",
        ),
        # no ban before it: a permission, and no clause
        ("Robot 2 fixes the yard gate, let it into depot 3.", ""),
        # the robots named by a plural: those banned from the place before
        (
            "Robot 7 must not enter depot 3. Robot 6 must not enter depot 3 either. Task 10 "
            "before task 11. Actually, both robots are fine in depot 3 now, the spill was cleaned.",
            "10<11",
        ),
    ],
)
def test_lifts_that_leave_out_the_place_or_the_robot(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a swap between the two rules of one sentence
        (
            "Two bans: robot 8 must not visit task 20, robot 9 must not visit task 21. Task 22 "
            "must be finished prior to task 23. Swap robots 8 and 9 in those two bans, I mixed "
            "them up.",
            "r9!t20 r8!t21 22<23",
        ),
        (
            "Rules for the night: robot 1 must keep clear of depot 0, robot 2 must keep clear of "
            "depot 1. Actually swap the depots between them.",
            "r1!d1 r2!d0",
        ),
    ],
)
def test_swaps_between_the_rules_of_one_sentence(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a list of robots corrected reads as if written in its final form: in ascending order
        (
            "Robots 8 to 11 must stay out of task 3. Replace robot 10 with robot 7, 10 is in the "
            "shop anyway.",
            "r7!t3 r8!t3 r9!t3 r11!t3",
        ),
        # a place's state after a widening is its reason, not a rule
        (
            "Robot 4 is barred from depot 0. Actually, extend that to every robot \u2014 depot 0 "
            "is being decommissioned.",
            " ".join(f"r{r}!d0" for r in range(12)),
        ),
    ],
)
def test_corrected_lists_and_the_reasons_after_them(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # the rule a correction is for, named after it
        (
            "Robot 7 must not enter depot 1 until further notice. Task 10 must be finished before "
            "task 20. Correction: robot 6, not 7, for the depot ban.",
            "r6!d1 10<20",
        ),
        (
            "Task 10 must be finished before task 20. Robot 3 must avoid task 12. Correction: "
            "task 11, not 10, for the order.",
            "11<20 r3!t12",
        ),
        # several list items struck by their marks
        (
            "Pre-shift: 1) robot 0 must not visit task 19. 2) robot 1 must not visit task 19. 3) "
            "robot 2 must not visit task 19. 4) task 18 must come before task 19. 5) scratch 2) "
            "and 3), they have been retrofitted.",
            "r0!t19 18<19",
        ),
    ],
)
def test_corrections_that_name_their_rule_after_them(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # one order between two tasks withdrawn: the rest stands
        (
            "Task 20 before task 21. Task 10 before task 11. Ignore the bit about 20 and 21, "
            "pharmacy sorted that out by phone.",
            "10<11",
        ),
        ("Task 2 before task 5, then task 5 before task 11. Scrap the second link.", "2<5"),
        (
            "Task 20 must come before task 21, and task 21 before task 22. Hmm, scratch the 21-22 "
            "bit, 22 got cancelled.",
            "20<21",
        ),
        (
            "Task 12 is a prerequisite for tasks 13 and 14. Robot 3 must never go to task 27. Oh, "
            "and task 14 does not depend on 12 after all - drop that part.",
            "12<13 r3!t27",
        ),
        (
            "Task 6 must be completed before task 7. Robot 2 must avoid depot 1. Actually I am "
            "told tasks 6 and 7 are independent now, so drop that.",
            "r2!d1",
        ),
        # no order before it links them: nothing withdrawn
        ("Robot 2 must avoid depot 1. Tasks 6 and 7 are independent.", "r2!d1"),
        # the second half of a chain of two orders, and the one order of a chain's last task
        (
            "Task 2 must be done before task 3, and task 3 before task 4. Strike the second half "
            "of that: only task 2 before task 3.",
            "2<3",
        ),
        (
            "First, the pharmacy run must go task 5, then task 8, then task 13. Second, robot 11 "
            "must stay off depot 0. Third, drop the pharmacy part about task 13.",
            "5<8 r11!d0",
        ),
        # another edit first: each in turn
        (
            "Tasks 3 and 4 must both be done before task 20. Task 20 must come before task 25. "
            "Take task 4 out of the first rule, and drop the bit about task 25 altogether.",
            "3<20",
        ),
    ],
)
def test_one_order_between_two_tasks_withdrawn(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # corrections over the radio: "negative", "copy", "belay", "say again"
        (
            "Radio 0412: robot 3 must stay out of depot 1. Negative, negative \u2014 depot 0, not "
            "depot 1.",
            "r3!d0",
        ),
        (
            "Task 4 has to be finished before task 11. Copy, make that task 12 instead of 11.",
            "4<12",
        ),
        (
            "Robot 6 must keep out of depot 1. Correction, robot 5. Belay the correction \u2014 it "
            "is robot 6 after all.",
            "r6!d1",
        ),
        (
            "Robot 7 has to stay away from depot 2. Copy \u2014 add depot 1 to that as well.",
            "r7!d2 r7!d1",
        ),
        ("Robot 7 must avoid depot 2. Belay that.", ""),
        # "is over" ends no radio call: the ban is over
        ("Robot 8 is banned from depot 3 and task 4. Robot 8's task ban is over.", "r8!d3"),
        (
            "Robot 2 must never go to task 17. Task 4 must be completed before task 5. Negative "
            "on robot 2, it is robot 3 for task 17.",
            "r3!t17 4<5",
        ),
        (
            "Task 8 precedes task 9. Flip it \u2014 task 9 precedes task 8. Negative on the flip, "
            "original stands.",
            "8<9",
        ),
        # a number said and the one meant, set apart by a dash
        ("Robot 4 must stay away from depot 2. Hmm, I said 4 \u2014 I meant 5.", "r5!d2"),
    ],
)
def test_corrections_over_the_radio(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a swap of the robots of two bans is no reversal (a ban has no other way round)
        (
            "Robot 1 must stay off task 8 and robot 4 must stay off task 17. Swap the robots on "
            "those two, I had them backwards.",
            "r4!t8 r1!t17",
        ),
        # one task struck from "before task 21 and before task 22"
        (
            "Task 20 has to be finished before task 21 and before task 22. Strike task 22 from "
            "that.",
            "20<21",
        ),
        # "the robot rule" of a sentence that joins a ban and an order is the ban
        (
            "Robot 3 is barred from task 7 and task 10 must come before task 11. Disregard the "
            "robot rule, keep the other.",
            "10<11",
        ),
    ],
)
def test_edits_that_once_withdrew_the_whole_sentence(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("Robots 0 to 2 must not enter depot 2. Amend, robots 0 to 3.", "r0!d2 r1!d2 r2!d2 r3!d2"),
        (
            "Robot 10 must not enter depot 2. Robot 9 must not enter depot 2. Withdraw the robot 9 "
            "one. Actually, withdraw the withdrawal \u2014 robot 9 stays banned.",
            "r10!d2 r9!d2",
        ),
        # a step of several tasks said to go together, in a longer chain
        (
            "For bay 12 the order must be: task 20, then tasks 21 and 22 together, then task 23, "
            "then task 24.",
            "20<21 20<22 21<23 22<23 23<24",
        ),
        (
            "Robots 3 and 5 must not go to depot 2. Also task 7 must wait until task 6 is done. "
            "On second thought, drop robot 5 from the depot 2 rule and put robot 6 in its place.",
            "r3!d2 r6!d2 6<7",
        ),
    ],
)
def test_amend_withdrawn_withdrawals_and_steps_together(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a withdrawal after its reason
        (
            "Robot 10 must stay out of depot 3, and so must robot 4. Task 1 must come before "
            "task 2. Hang on, the door is fine now, so forget the depot 3 bans. Everything else "
            "stands.",
            "1<2",
        ),
        # "ignore that" in the sentence of a lift says the lift again
        (
            "Robot 2 must stay away from depot 3, and the same goes for robot 1. Task 10 has to "
            "happen before task 11. Oh wait, robot 1 is fine in depot 3, ignore that.",
            "r2!d3 10<11",
        ),
        # the reason after a correction names other ids, and what the place meant is for
        (
            "Robots 1 through 4 must stay out of depot 1. Wait, I meant 1 through 3; 4 is doing "
            "the depot 1 run.",
            "r1!d1 r2!d1 r3!d1",
        ),
        (
            "Robot 6 is not allowed into depot 3. Belay that, depot 2 is the one he has to stay "
            "out of.",
            "r6!d2",
        ),
        (
            "Robots 0, 1 and 2 are barred from task 9. Let me widen that: robots 0 through 5, the "
            "whole fleet.",
            "r0!t9 r1!t9 r2!t9 r3!t9 r4!t9 r5!t9",
        ),
    ],
)
def test_withdrawals_after_their_reason_or_a_lift(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # the side of an order corrected, with the task after a bare number
        ("Task 2 before 5 - no wait, before 7.", "2<7"),
        ("Task 2 before 5. No, before 7.", "2<7"),
        ("Task 9 after task 5. Sorry, after 6.", "6<9"),
        # "only" and the rule again: the rule of those ids narrowed, where it was stated
        (
            "Tasks 10, 11 and 12 must be done before task 19. Actually only tasks 10 and 12 need "
            "to be done before 19.",
            "10<19 12<19",
        ),
        (
            "Robots 2, 3 and 4 must avoid depot 1. Actually, only robots 2 and 4 must avoid "
            "depot 1.",
            "r2!d1 r4!d1",
        ),
        (
            "Robot 3 must avoid depot 1. Robot 4 must avoid depot 2. Actually only robot 4 must "
            "avoid depot 1.",
            "r4!d1 r4!d2",
        ),
        # a rule about other ids after "actually only" is a rule of its own
        ("Robot 3 must avoid depot 2. Actually, only robot 5 must avoid task 2.", "r3!d2 r5!t2"),
    ],
)
def test_order_sides_and_only_restated(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # an exception withdrawn: the rule holds for every robot it names
        (
            "Robots 2-6 are barred from depot 3, except robot 4. Hmm, scratch the exception: "
            "robot 4 too.",
            "r2!d3 r3!d3 r4!d3 r5!d3 r6!d3",
        ),
        (
            "Robots 2-6 are barred from depot 3, except robot 4. Drop the exception.",
            "r2!d3 r3!d3 r4!d3 r5!d3 r6!d3",
        ),
        ("Robot 3 must avoid depot 1. Scratch the exception.", "r3!d1"),
        # a withdrawal word, then the ids meant and the ids they replace: a correction of ids
        ("Robot 4 must not go into task 12. Scratch that, robot 5 not robot 4.", "r5!t12"),
        ("Robot 4 must not go into task 12. Scratch that: robot 5, not robot 4.", "r5!t12"),
        (
            "Robot 4 must not go into task 12. Scratch that, robot 5 must not go into task 3.",
            "r5!t3",
        ),
        # a rule named by its place, "should read" its new ids
        (
            "Robot 1 must not enter depot 2. Task 3 before task 4. Oh, that first rule should "
            "read robot 9, not robot 1. Also task 4 before task 20.",
            "r9!d2 3<4 4<20",
        ),
        (
            "Robot 1 must not enter depot 2. Task 3 before task 4. Oh, that first rule should be "
            "robot 9, not robot 1.",
            "r9!d2 3<4",
        ),
    ],
)
def test_exceptions_withdrawn_and_ids_meant_after_a_withdrawal(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # the exception named and given new ids: in place of the old exception
        (
            "Robots 0-5 except 1 must avoid task 20. Task 21 needs task 20 done first. Edit: the "
            "exception should be robot 2, not robot 1.",
            "r0!t20 r1!t20 r3!t20 r4!t20 r5!t20 20<21",
        ),
        (
            "Every robot except robot 4 must avoid depot 1. The exception should be robot 5.",
            " ".join(f"r{r}!d1" for r in range(12) if r != 5),
        ),
        # a rule named by its place, narrowed or widened
        (
            "Tasks 10 through 13 must be completed before task 14; robot 6 must never visit depot "
            "3. Narrow the first rule: only tasks 10 and 11 need to precede task 14.",
            "10<14 11<14 r6!d3",
        ),
        (
            "Robots 2, 3 and 4 must avoid depot 1. Task 5 before task 6. Narrow the first rule: "
            "only robots 2 and 3.",
            "r2!d1 r3!d1 5<6",
        ),
        (
            "Robot 3 must not enter depot 2. Task 4 before task 5. Edit: widen the depot 2 rule "
            "so that it also covers depot 1.",
            "r3!d2 r3!d1 4<5",
        ),
        # "I had that backwards", then the rule as meant
        (
            "Task 10, then task 11, then task 12. Actually, I had the first two tasks of that "
            "chain backwards: it's task 11, then task 10, then task 12.",
            "11<10 10<12",
        ),
        ("Task 3 before task 4. I had that backwards.", "4<3"),
    ],
)
def test_exceptions_replaced_and_rules_named_by_place(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # "not 4, 5" after a rule that names 4 and not 5: 5 in its place
        (
            "Robot 8 must keep out of depot 3 - not 3, 2. Also robot 8 must keep out of task 4.",
            "r8!d2 r8!t4",
        ),
        ("Robot 7 must keep out of depot 3 - not 3, 2. Depot 3 is fine.", "r7!d2"),
        # the order word of a correction other than "before" and "after"
        ("Task 19 is gated on task 2. Sorry, gated on task 12, dropped a digit.", "12<19"),
        ("Task 9 waits for task 3. No, waits for task 4.", "4<9"),
        # a narrowing with its reason, a "too" of no weight, a rule named for its robot
        (
            "Task 5 and task 6 must both be finished before task 20. Take task 6 out of that, it "
            "got merged into task 5.",
            "5<20",
        ),
        (
            "All robots must keep clear of task 8, except robot 1. Task 2 must be finished before "
            "task 7. And remove robot 0 from the task 8 ban too.",
            " ".join(f"r{r}!t8" for r in range(2, 12)) + " 2<7",
        ),
        (
            "Robot 4 must not enter depot 2. Task 12 has to be completed before task 15. Sorry, "
            "not depot 2 for robot 4 - depot 1, the waxing moved.",
            "r4!d1 12<15",
        ),
        (
            "Robot 4 must not enter depot 2. Robot 5 must not enter depot 2. Sorry, not depot 2 "
            "for robot 4 - depot 1.",
            "r4!d1 r5!d2",
        ),
        # the ids meant for every rule, and after "is fine - it's"
        (
            "Robot 10 must not go into depot 3. Also robot 10 must not go into depot 2 - "
            "correction, I meant robot 11 for both depot bans.",
            "r11!d3 r11!d2",
        ),
        (
            "Robot 6 should not enter depot 1. Sorry, robot 6 is fine - it's robot 10 I meant.",
            "r10!d1",
        ),
        (
            "Robot 2 mustn't enter depot 1. Robot 2 mustn't enter depot 2. Actually put robot 5 on "
            "both of those instead of robot 2.",
            "r5!d1 r5!d2",
        ),
        (
            "Robot 7 must keep out of task 20 and task 21. Task 5 has to be finished before task "
            "9. Oh, and a correction on the first one: only task 21 for robot 7.",
            "r7!t21 5<9",
        ),
        # a rule named by its ids before the fix: that rule, not the latest
        (
            "Depot 0 is off-limits to robots 2 through 9. Robot 10 is not to be dispatched to "
            "task 5 or task 6. The depot 0 ban: make that robots 2 through 5 only.",
            "r2!d0 r3!d0 r4!d0 r5!d0 r10!t5 r10!t6",
        ),
        # a withdrawal after a hesitation in the sentence of the rule
        (
            "Robot 10 must not enter depot 1, no wait, scrap that, it needs depot 1 for the "
            "repair. Task 19 must follow task 18.",
            "18<19",
        ),
        # a statement that there is no order gives none, and turns none round
        (
            "Task 4 must come before task 9, and task 9 must come before task 15, but there is no "
            "rule between task 15 and task 4.",
            "4<9 9<15",
        ),
    ],
)
def test_fixes_with_reasons_and_rules_named_for_their_robot(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)
