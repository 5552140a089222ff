"""More of the ways operators correct, list and order their rules: a reason after a correction,
a rule named by its ids or its kind, a withdrawal of a permission, pronoun lifts, inline lists
without commas, orders that contradict an earlier one, exceptions between dashes and typed
shorthand. Each test states the reading the operator meant."""

from __future__ import annotations

import pytest

from ltlshield import Environment
from nl2ltl import get_translator, read_message
from tests.nl2ltl_short import (
    assert_every_statement_once,
    read_message_short,
    short,
)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a reason after the correction, with no ids of its own, leaves the correction as it is
        (
            "Robots 2, 5 and 7 must avoid task 3. Drop robot 5 from that, it has the new arm.",
            "r2!t3 r7!t3",
        ),
        (
            "Robots 4 through 8 must avoid depot 1. Actually make that 4 through 6, the others "
            "got new tyres.",
            "r4!d1 r5!d1 r6!d1",
        ),
        (
            "No robot may enter depot 3. Except robot 2 after all, it is the only one that can "
            "charge there.",
            " ".join(f"r{r}!d3" for r in range(12) if r != 2),
        ),
        (
            "All robots except 3 must stay out of depot 2. Hmm, except 3 and 8 actually, 8 has the "
            "heated battery.",
            " ".join(f"r{r}!d2" for r in range(12) if r not in (3, 8)),
        ),
        # the rule a fix names by its ids
        (
            "Robot 1 must not visit depot 1, robot 4 must not visit depot 2. Change the depot 1 "
            "rule so it's about robot 9 instead of robot 1.",
            "r9!d1 r4!d2",
        ),
        (
            "Task 6 must come before task 12. Robot 2 must avoid depot 0. What I said about task 6 "
            "- make it task 7.",
            "7<12 r2!d0",
        ),
        (
            "Robot 3 must avoid depot 1; task 12 before task 14. Regarding the task 12 one, it "
            "should be task 13 before task 14.",
            "r3!d1 13<14",
        ),
        ("Robot 2 must avoid depot 2. About the depot 2 ban - that's for robot 6.", "r6!d2"),
        # a rule named by its kind of place
        (
            "Robots 5 and 6 must stay out of depot 1. Oh, remove robot 6 from the depot rule.",
            "r5!d1",
        ),
        # a correction that names what it replaces
        (
            "Task 20 before task 2. Robot 0 must avoid task 2. Wait, I meant task 21 before "
            "task 2, not task 20.",
            "21<2 r0!t2",
        ),
        # a later order the other way round from an earlier one stands in its place
        (
            "Task 5 before task 6, and task 6 before task 7. Robot 1 must avoid depot 0. Then she "
            "called back: task 7 comes before task 6, not after.",
            "5<6 7<6 r1!d0",
        ),
    ],
)
def test_a_correction_gives_the_final_intent(text, want):
    assert read_message_short(text) == want
    assert_every_statement_once(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # withdrawals and lifts said without ids
        ("Robots 0 and 2 are banned from depot 1. On second thought they can both go there.", ""),
        (
            "Robot 6 has to avoid task 3 and task 4. Leave task 4 out of it. Actually leave the "
            "whole thing, robot 6 is fine after the update.",
            "",
        ),
        (
            "Robot 3 is allowed into depot 1 now. Oh no, I take that back - robot 3 must stay out "
            "of depot 1.",
            "r3!d1",
        ),
        # a permission granted as an exception lifts that robot's ban
        (
            "Robots 4 to 7 must not enter depot 3. Robot 5 asked for an exception, which I'm "
            "granting, so robot 5 can use depot 3.",
            "r4!d3 r6!d3 r7!d3",
        ),
        # a question with "instead" is asked, not a correction
        ("Robot 1 must not visit task 15. Question: can robot 5 do task 15 instead?", "r1!t15"),
        # "no robot at all" after "so"
        (
            "Robot 10 is offline anyway, so no robot at all may enter depot 3.",
            " ".join(f"r{r}!d3" for r in range(12)),
        ),
    ],
)
def test_withdrawals_lifts_and_asides(text, want):
    assert read_message_short(text) == want


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a widening to every robot, a withdrawal of every robot, a rule named by its kind
        (
            "Robot 2 must never enter depot 0. Actually, make that all of them, the whole depot is "
            "being repainted.",
            " ".join(f"r{r}!d0" for r in range(12)),
        ),
        (
            "Robots 0 through 3 must not enter depot 1. Update - none of them, actually; it "
            "reopened.",
            "",
        ),
        (
            "Robots 0 and 1 must not enter depot 2. Task 8 before task 9. Oh, and the depot rule "
            "applies to robot 2 as well.",
            "r0!d2 r1!d2 r2!d2 8<9",
        ),
        ("Robot 4 must never visit depot 2. Robot 6, same.", "r4!d2 r6!d2"),
        # reversals of both rules, or of the last precedence of a statement
        (
            "Task 4 before task 9 and task 11 before task 12. Actually, reverse both of those.",
            "9<4 12<11",
        ),
        (
            "Task 20 goes before task 21, task 21 before task 22. Sorry, the last one's the other "
            "way round.",
            "20<21 22<21",
        ),
        # items named by "#" and several items named one by one; "#" after an id noun is an id
        (
            "Quick list:\n1. Robot 2 must not enter depot 0.\n2. Task 4 before task 8.\n3. Robot 5 "
            "must stay out of task 12.\nScrap #2, the ordering doesn't matter.",
            "r2!d0 r5!t12",
        ),
        (
            "Rules:\n1. Task 5 before task 6.\n2. Robot 1 must not visit depot 3.\n3. Robot 0 must "
            "not visit task 7.\nForget point 1 and point 3.",
            "r1!d3",
        ),
        (
            "Robot 8 must avoid task 2. Robot 9 must avoid task 3. Disregard my note on robot #9.",
            "r8!t2",
        ),
        # what is not a rule: an event in the past, a time window named by an event, a permission
        (
            "Task 3 was finished before task 4 this morning, just so you know. Task 8 before "
            "task 9.",
            "8<9",
        ),
        (
            "Robot 7 must not be anywhere near depot 0 during the visit. Task 1 before task 2.",
            "1<2",
        ),
        ("Robot 0 may once again set foot in depot 0; the old ban is gone.", ""),
        # an order said by the events of its tasks
        ("The loading of task 20 is contingent on task 19 having been completed.", "19<20"),
    ],
)
def test_more_corrections_items_and_asides(text, want):
    assert read_message_short(text) == want


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # one rule of a sentence that joins two, named by its place
        (
            "Robot 10 can't go to task 3, robot 11 can't go to task 4. The first one should "
            "say task 13, typo on my part.",
            "r10!t13 r11!t4",
        ),
        # bullets and numbers name the items of a list
        (
            "- robots 0 through 3 must avoid depot 2\n- task 10 must come before task 11\n"
            "- robot 9 must avoid task 20\nthe third bullet is wrong, it should be robot 8, not 9.",
            "r0!d2 r1!d2 r2!d2 r3!d2 10<11 r8!t20",
        ),
        (
            "1. Task 2 before task 3.\n2. Robot 4 stays out of depot 0.\n3. Robot 9 stays out of "
            "task 16.\nNumber 2 should be depot 1. Number 3 should say robots 8 and 9.",
            "2<3 r4!d1 r8!t16 r9!t16",
        ),
        # a line struck and the rule meant in its place
        (
            "- Robot 3 must not visit depot 3.\n- Robot 5 must not visit task 19.\nScratch the "
            "first line: I meant robot 3 must not visit depot 2.",
            "r3!d2 r5!t19",
        ),
        # a robot taken out of an exception again
        (
            "All robots except 3 and 5 must keep out of depot 2. Correction: robot 5 should be "
            "kept out too, I was thinking of the old model.",
            " ".join(f"r{r}!d2" for r in range(12) if r != 3),
        ),
        # a group of steps before the last one; the main clause's order before a relative one's
        (
            "Do task 1 prior to task 2 and task 3, then task 4 after both of those.",
            "1<2 1<3 2<4 3<4",
        ),
        ("Task 28, which depends on task 27, must also wait for task 9.", "9<28 27<28"),
        # a chain restated after "I messed that up", in bare numbers
        (
            "Robot 7 must avoid task 13. Task 11 should come before task 12, and task 12 before "
            "task 13. Hmm, I messed that up: make it 12, then 11, then 13.",
            "r7!t13 12<11 11<13",
        ),
        # an aside after a task that orders nothing does not join the ban before it
        (
            "Robots 3, 5 and 9 must avoid task 20. Task 27, which feeds packing, has to be "
            "completed before task 28.",
            "r3!t20 r5!t20 r9!t20 27<28",
        ),
        # a reason after the withdrawal that names who said it
        (
            "Robot 4 should not visit task 7, and task 1 then task 2. Actually, forget both of "
            "those, the manager wants no restrictions today.",
            "",
        ),
    ],
)
def test_rules_named_by_place_and_orders_in_steps(text, want):
    assert read_message_short(text) == want


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # an inline numbered list without commas between its items
        (
            "Rules for tonight: 1) robot 3 must avoid depot 1 2) task 4 before task 6 3) robot 5 "
            "stays out of task 2.",
            "r3!d1 4<6 r5!t2",
        ),
        ("Tonight 1) robot 3 must avoid depot 1 2) task 4 before task 6. Delete rule 2.", "r3!d1"),
        # widening after a comma without "and"
        ("Robot 9 must not enter depot 0, robot 10 as well.", "r9!d0 r10!d0"),
        # an exception between dashes
        ("Robots 4, 5, 6 and 7 - but not 6 - have to avoid depot 2.", "r4!d2 r5!d2 r7!d2"),
        # "other than" before a bare number is an exception, not an order
        (
            "Every robot other than 1 must keep away from task 9.",
            " ".join(f"r{r}!t9" for r in range(12) if r != 1),
        ),
        # a first step with "first" after it, and a step of two tasks
        ("Do task 2 first, then tasks 3 and 4, then task 9.", "2<3 2<4 3<9 4<9"),
        ("Completion of task 3 is a hard precondition for starting task 15.", "3<15"),
        # shorthand: "2" for "to", a negation typed without its apostrophe, number words
        ("Tsk 8 needs 2 be finshed bfore tsk 9 & robot 11 shoudnt enter depot 0", "8<9 r11!d0"),
        ("robot two must stay away from task eight. robot four too.", "r2!t8 r4!t8"),
    ],
)
def test_lists_sets_orders_and_shorthand(text, want):
    assert read_message_short(text) == want


def test_both_of_a_kind_is_every_one_of_an_environment_that_has_two():
    env = Environment(num_agents=6, num_tasks=10, num_depots=2)
    text = "Robot 3 must not enter depot 0. Actually make it both depots, it keeps getting stuck."
    reading = read_message(text, env, translator=get_translator("default"))
    assert [short(c, env.num_depots) for c in reading.clauses] == ["r3!d0", "r3!d1"]


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # corrections that name what they replace in other words
        (
            "Keep robots 5 and 6 away from depot 2 - no, not those two, I mean robots 8 and 11.",
            "r8!d2 r11!d2",
        ),
        (
            "1. Task 3 before task 4\n2. Task 4 before task 5\n3. Robot 6 never at depot 0\nItem 2 "
            "is wrong, it should be task 4 before task 6.",
            "3<4 4<6 r6!d0",
        ),
        (
            "Rule: robot 2 must not visit depot 1 - scrap that, robot 2 is fine there, it's "
            "robot 3.",
            "r3!d1",
        ),
        (
            "Robot 7 stays out of depot 1, and robot 2 must not visit task 5 - ah, the last bit "
            "should be robot 3, not 2.",
            "r7!d1 r3!t5",
        ),
        (
            "1. Robots 2 to 5 must not enter depot 1.\n2. Task 4 before task 9.\nOne change: "
            "item 1 "
            "should be robots 2 to 6.",
            "r2!d1 r3!d1 r4!d1 r5!d1 r6!d1 4<9",
        ),
        (
            "Hard: robot 2 must never visit depot 0.\nHard: task 7 must precede task 8.\nAnd one "
            "edit "
            "to the first hard rule: add robot 5.",
            "r2!d0 r5!d0 7<8",
        ),
        # robots out of a rule: a bare number off a list, an exemption from a rule by its place
        (
            "Robots 2, 4 and 7 must stay away from task 11. Actually take 4 off that list, it's "
            "been "
            "re-rated for the freezer.",
            "r2!t11 r7!t11",
        ),
        (
            "Robots 0 to 2 must stay away from task 19. Robot 1 should not go to depot 0. Oh, and "
            "exempt robot 1 from the first rule.",
            "r0!t19 r2!t19 r1!d0",
        ),
        # a correction that is a permission lifts one ban; a message withdrawn whole
        (
            "Robots 0, 1 and 2 must not enter depot 0. Correction: robot 2 can enter depot 0, it's "
            "got the spare headlamp.",
            "r0!d0 r1!d0",
        ),
        (
            "Robot 3 has to stay off depot 0 and task 1 needs to happen before task 2. Actually "
            "Dana "
            "already put both of those in, please disregard my message.",
            "",
        ),
        # a reason after a dash; a bare range for "that range"; "whose own prerequisite"
        (
            "Robot 3 must stay out of tasks 10 to 15. On second thought, only 10 to 12 - the "
            "others reopened an hour ago.",
            "r3!t10 r3!t11 r3!t12",
        ),
        (
            "Robots 5-8 must not go to depot 2. Correction - that range should be 5-7.",
            "r5!d2 r6!d2 r7!d2",
        ),
        ("Task 20 has to precede task 24, whose own prerequisite is task 12.", "20<24 12<24"),
        # what a lift says stays banned stays
        (
            "Robot 2 must avoid tasks 3 and 4. Re the second bullet: robot 2 is fine at task 4 "
            "after all, it's just task 3.",
            "r2!t3",
        ),
        # "at all times" says the ban always holds; a count of years is no id
        ("Depots 2 and 3 are to be avoided by robot 11 at all times.", "r11!d2 r11!d3"),
        (
            "Congratulations to Marta on 10 years with us! Tasks 20 and 21 must be completed "
            "before "
            "task 25.",
            "20<25 21<25",
        ),
    ],
)
def test_corrections_in_other_words_and_whole_withdrawals(text, want):
    assert read_message_short(text) == want


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a robot put back out of an exception, said as "not exempt" or "as well"
        (
            "All robots must stay out of depot 0 except robots 3 and 4. Correction: robot 4 has "
            "to stay out as well, only robot 3 is exempt.",
            " ".join(f"r{r}!d0" for r in range(12) if r != 3),
        ),
        (
            "1. All robots except 0, 1 and 2 must avoid depot 3.\n2. Task 20 is a prerequisite "
            "for tasks 21 and 22.\n3. Amend item 1: robot 2 is not exempt after all.",
            " ".join(f"r{r}!d3" for r in range(2, 12)) + " 20<21 20<22",
        ),
        # numbered labels and lettered items are not ids
        (
            "Action 1: robot 11 must never visit task 17. Action 2: robots 2 and 3 must also "
            "avoid task 17. Action 3: task 16 must be completed before task 17.",
            "r11!t17 r2!t17 r3!t17 16<17",
        ),
        (
            "Rules for the weekend:\na) robot 2 never visits task 3\nb) robot 4 never visits task "
            "3\nc) task 10 before task 11\nd) task 11 before task 12\nDrop (b). Change (d) to task "
            "11 before task 13.",
            "r2!t3 10<11 11<13",
        ),
        # a reason of several words after a dash; a lead before a rule named by its robot
        (
            "Robot 4 must not enter depot 3. Make that robots 4 through 7 - the whole second-bay "
            "crew has the same bumper issue.",
            "r4!d3 r5!d3 r6!d3 r7!d3",
        ),
        (
            "Robot 7 must never visit task 20, and task 2 has to be done before task 9. Quick fix: "
            "for robot 7 it's task 21, not 20.",
            "r7!t21 2<9",
        ),
        (
            "Robot 5 must not enter depot 2. Task 4 must precede task 9. Later amendment: robot "
            "5's ban applies to depot 1, not depot 2, the stall was logged against the wrong "
            "depot.",
            "r5!d1 4<9",
        ),
        (
            "Robots 9 and 10 must not visit task 12. Correction: robot 10 is fine, it was robot 11 "
            "I meant.",
            "r9!t12 r11!t12",
        ),
        # a robot's state after a semicolon is the reason of the fix; a permission with "there"
        (
            "Robots 0 through 4 must not go to depot 3. Robots 5 through 9 may go there, but "
            "carefully. Hmm, I should say robots 0 through 3; robot 4 has the new tyres.",
            "r0!d3 r1!d3 r2!d3 r3!d3",
        ),
        (
            "Robot 10 must never enter depot 1 or depot 2. Also, I got the depots wrong for robot "
            "10: it's depot 0 and depot 2.",
            "r10!d0 r10!d2",
        ),
        # a reversal said twice is one reversal; "no, the other way round" takes it back
        ("Task 15 needs to precede task 6. Hmm, that's the wrong way round. Flip it.", "6<15"),
        # "no hard rules" is no correction word; "action 2" names an item, never task 2
        (
            "No hard rules today, but if possible keep robot 10 away from depot 2, it's been "
            "slipping.",
            "",
        ),
        # "same robot" after a widening; a swap of a chain's bare numbers, passed on
        (
            "Robot 11 must stay away from task 20. Add task 21 to that, same robot.",
            "r11!t20 r11!t21",
        ),
        (
            "Chain for the pharmacy order: task 3 -> task 7 -> task 11 -> task 15. Later: Helen "
            "says swap 7 and 11 in the chain.",
            "3<11 11<7 7<15",
        ),
        # the task a narrowing frees, after a semicolon
        (
            "Task 12 before tasks 14 and 16. Actually only before task 16; 14 can go whenever.",
            "12<16",
        ),
        # a ban said to be gone is no rule; "not to be started while ... is still open"
        (
            "The old ban keeping robot 6 out of task 3 is gone. Ideally robot 6 still avoids it if "
            "possible. Task 9 must be done before task 13, though.",
            "9<13",
        ),
        ("Task 15 is not to be started while task 9 is still open.", "9<15"),
        # a robot out of a rule: "is out of it", "un-ban", "exempt" after "one tweak:"
        (
            "Rule A: robots 5, 6 and 7 must not enter depot 3. Rule B: task 25 must be finished "
            "before task 29. Amend rule A: robot 6 is out of it, it's been serviced.",
            "r5!d3 r7!d3 25<29",
        ),
        (
            "Robot 1 is banned from task 14. Robot 8 is banned from task 14 too. Actually un-ban "
            "robot 1, it was a mix-up with robot 7.",
            "r8!t14",
        ),
        (
            "Robots 0 through 3 must avoid depot 2. One tweak: robot 2 is exempt from the depot 2 "
            "ban.",
            "r0!d2 r1!d2 r3!d2",
        ),
        (
            "Robots 10 through 14 must not enter depot 0. Wait, I meant robots 10 through 11 "
            "earlier, 14 was recalibrated yesterday.",
            "r10!d0 r11!d0",
        ),
        # "should have been", "narrow that to ... only", "widen that a bit, make it ..."
        (
            "Robots 1 and 6 must avoid task 13. Correction to that: robot 6 should have been "
            "robot 7.",
            "r1!t13 r7!t13",
        ),
        (
            "Robot 9 must keep out of depots 1 and 3. Narrow that to depot 3 only, depot 1 has "
            "reopened for everyone.",
            "r9!d3",
        ),
        (
            "Task 7 must come before tasks 10 and 12. Widen that a bit, make it tasks 10, 12 and "
            "15.",
            "7<10 7<12 7<15",
        ),
        # "ignore me" beside a correction; a robot that loses its exemption
        (
            "Robot 5 must avoid task 6. Actually no, task 7. Ugh, ignore me, task 6 was right all "
            "along.",
            "r5!t6",
        ),
        (
            "Depot 2 is banned for every robot except robots 4 and 5. Change of plan: robot 5 "
            "loses its exemption, only robot 4 gets in.",
            " ".join(f"r{r}!d2" for r in range(12) if r != 4),
        ),
        # "go 2 dep 0" and "shud": shorthand typed on a phone
        ("r1 shud not go 2 dep 0. r3 shud not go to t5", "r1!d0 r3!t5"),
        # bans for a window, a proposal and a shrug are not rules
        (
            "Robots 4 and 5 must not enter depot 3 during that window. Robot 7 must avoid task 9.",
            "r7!t9",
        ),
        ("Proposal (not yet approved): keep robot 5 out of depot 0.", ""),
        ("Robot 9 wandering into depot 2 wouldn't be the end of the world, to be honest.", ""),
    ],
)
def test_exemptions_labels_and_what_is_not_a_rule(text, want):
    assert read_message_short(text) == want


def test_an_action_number_is_never_read_as_an_id():
    text = (
        "Action 1: robot 11 must never visit task 17. Action 2: robot 3 must avoid task 17. "
        "On reflection, action 2 should only cover robot 4, robot 3 was already updated."
    )
    assert "t2" not in read_message_short(text).split()
    assert "t1" not in read_message_short(text).split()
