"""Operator messages of the kinds that sank whole messages: corrections of lists and of one
rule among several, exceptions and sets over a whole kind, chains written in unusual ways, and
statements that are not hard rules. Each case is read through the shipped translator and
compared with the clauses the answer conventions give (``docs/nl2ltl.md``); the examples are
not rows of any evaluation split."""

from __future__ import annotations

import pytest

from nl2ltl import Reason, get_translator, read_message
from nl2ltl.normalise import normalise
from nl2ltl.orders import read_inverted_orders
from nl2ltl.ranges import write_out_ranges
from nl2ltl.schema import Environment
from nl2ltl.sets import write_out_sets
from nl2ltl.statements import classify

E = Environment(num_agents=14, num_tasks=30, num_depots=4)
SMALL = Environment(num_agents=5, num_tasks=12, num_depots=3)


def _clauses(spec: str, env: Environment) -> list[dict]:
    """``"r3!d1 r3!t4 5<6"`` as clause objects (robot r3 never at depot 1 / task 4; 5 before 6)."""
    out: list[dict] = []
    for item in spec.split():
        if "!" in item:
            robot, place = item.split("!")
            n = int(place[1:])
            node = n if place[0] == "d" else env.num_depots + n
            out.append({"type": "safety", "agent_id": int(robot[1:]), "node_id": node})
        else:
            a, b = item.split("<")
            out.append({"type": "sequential", "predecessor_task_id": int(a),
                        "successor_task_id": int(b)})  # fmt: skip
    return out


def _read(text: str, env: Environment = E) -> list[dict]:
    return list(read_message(text, env, translator=get_translator("default")).clauses)


CORRECTIONS = [
    # a widening after a correction word, robots kept in ascending order
    ("Robot 9 must stay out of task 12. Actually also robot 2.", "r2!t12 r9!t12"),
    ("Robot 1 must not use depot 3. Sorry, robot 4 as well.", "r1!d3 r4!d3"),
    # a narrowing with words after the ids
    ("Robots 7, 8 and 9 must avoid task 1. Remove robot 8 from the list.", "r7!t1 r9!t1"),
    ("Robots 10 to 12 must keep out of depot 2. Not robot 11 though.", "r10!d2 r12!d2"),
    ("Robots 0 through 3 must avoid task 9. Except robot 2, I forgot.", "r0!t9 r1!t9 r3!t9"),
    # "not X, Y" and "X, not Y" replace X by Y
    ("Robot 13 must never enter depot 0. Hang on, not depot 0, depot 1.", "r13!d1"),
    ("Robot 2 must avoid task 20. Whoops, task 21, not task 20.", "r2!t21"),
    ("Robot 6 must avoid depot 3. The ban is for robot 5, not robot 6.", "r5!d3"),
    # "just X" stands for the whole list it corrects
    ("Robot 3 must avoid task 7, task 8 or task 9. Actually just task 8.", "r3!t8"),
    # the new ids replace the mention that shares an id with them
    ("Tasks 4 and 5 must be done before task 11. Sorry, tasks 4 and 6.", "4<11 6<11"),
    # a relation word and ids replace the ids after that word
    ("Task 14 must come after task 10. No wait, after task 12.", "12<14"),
    # "instead" and an apology make a whole rule a restatement
    ("Robot 8 must avoid depot 1. Actually, robot 8 must avoid depot 2 instead.", "r8!d2"),
    ("Task 6 before task 7. Oops, task 6 before task 9.", "6<9"),
    # a cancel that names one robot of a list takes it out of the list
    ("Robots 4 and 5 must avoid task 2. Forget the part about robot 5.", "r4!t2"),
    # one rule of a sentence that joins two goes, the other stays
    ("Robot 1 must avoid task 3, and robot 2 must avoid task 4. Drop robot 2.", "r1!t3"),
    ("Robot 3 must avoid depot 0, robot 4 must avoid depot 1. Never mind robot 3.", "r4!d1"),
    # a list member goes, the rest of the list stays
    ("Keep robot 11 out of depot 1 and depot 3 - not depot 3.", "r11!d1"),
    # a cancel led by "actually", and a cancel followed by a rule of its own
    ("Robot 6 must avoid task 5. Task 2 before task 8. Actually scratch the first rule.", "2<8"),
    ("Robot 0 must avoid task 6. Scratch that, robot 0 must avoid task 7.", "r0!t7"),
    # "after all" is a lift, not an ordering
    (
        "Robot 7 must avoid depot 1. Robot 7 must avoid depot 2. Never mind, robot 7 may use "
        "depot 2 after all.",
        "r7!d1",
    ),
    # a numbered list: "rule 2" is its item 2; without a list, the second rule stated
    (
        "Rules:\n1. Task 3 before task 4.\n2. Robot 5 must avoid depot 2.\n3. Task 8 before task 9."
        "\nDelete rule 2.",
        "3<4 8<9",
    ),
    (
        "Task 3 before task 4. Robot 5 must avoid depot 2. Task 8 before task 9. "
        "Delete the second rule.",
        "3<4 8<9",
    ),
    # chatter is never what "the first rule" or "the last one" names
    ("Hello there! Robot 2 must avoid task 1. Task 5 before task 6. Drop the first rule.", "5<6"),
    # a permission after a correction word lifts the ban just stated for that robot
    (
        "No robot may enter depot 1. Actually, robot 3 is allowed in depot 1.",
        "r0!d1 r1!d1 r2!d1 r4!d1",
    ),
    # an exemption is a narrowing; so is an exception after a set over a whole kind
    ("Robots 2 and 3 must avoid task 4. Robot 3 is exempt.", "r2!t4"),
    ("All robots must stay out of depot 2. Except robot 1.", "r0!d2 r2!d2 r3!d2 r4!d2"),
    # reversals in other words
    ("Task 1 before task 2. Reverse that.", "2<1"),
    ("Task 5 must be done before task 3. Switch them around.", "3<5"),
    ("Robot 4 must avoid task 10. Wrong robot, I meant robot 12.", "r12!t10"),
    # "change X to Y", and an ordering word alone turning the order round
    ("Robot 2 must avoid task 6. Change robot 2 to robot 13.", "r13!t6"),
    ("Task 16 after task 19. Sorry, I mean before.", "16<19"),
    # "the last rule" of a sentence that joins two rules, and a cancel inside a sentence
    ("Robot 6 must avoid depot 2 and task 8 must precede task 9. Delete the last rule.", "r6!d2"),
    ("Task 20 before task 25, scratch that, task 21 before task 25.", "21<25"),
    ("Robot 10 must avoid depot 1. On second thought, forget it.", ""),
    # "my notes on robot 3" withdraws every statement about it
    (
        "Robot 3 must avoid task 1. Robot 5 must avoid task 2. Robot 3 must avoid depot 0. "
        "Ignore my notes on robot 3.",
        "r5!t2",
    ),
    # follow-ups that repeat the rule for more robots
    ("Robot 1 must not enter depot 2. Nor may robot 8.", "r1!d2 r8!d2"),
    ("Robot 4 must avoid task 3. Robot 9, same rule.", "r4!t3 r9!t3"),
    ("Robot 6 must stay out of depot 1. That goes for robot 2 as well.", "r2!d1 r6!d1"),
    # "Edit:", a doubled "no", "that's wrong" and a permission after "Update:"
    ("Robot 12 must avoid task 8.\nEdit: robot 12 must avoid task 9.", "r12!t9"),
    ("Task 3 comes before task 14. No no, task 14 comes before task 3.", "14<3"),
    ("Robot 5 must not use depot 3. Hang on, that's wrong. Robot 5 must not use depot 1.", "r5!d1"),
    (
        "Robot 11 must avoid task 2. Robot 11 must avoid task 4. Update: robot 11 may enter "
        "task 2.",
        "r11!t4",
    ),
    # a correction that names its rule and only adds ids widens the rule, not its exception
    (
        "Robots 1 to 4 must avoid depot 3, except robot 2. Task 5 before task 6. Correction on "
        "the first rule: add robot 9.",
        "r1!d3 r3!d3 r4!d3 r9!d3 5<6",
    ),
]


@pytest.mark.parametrize(("text", "spec"), CORRECTIONS)
def test_a_correction_leaves_the_rule_in_its_final_form(text, spec):
    """A correction, narrowing, widening, cancel or reversal changes the rule it names and
    nothing else, and the rule keeps its place."""
    env = SMALL if "No robot" in text or "All robots" in text else E
    assert _read(text, env) == _clauses(spec, env)


NOT_RULES = [
    ("Robot 4 entered depot 1 around midnight.", Reason.REPORT),
    ("Robot 12 used to be barred from task 3.", Reason.REPORT),
    ("Robot 3 was meant to stay out of depot 2 yesterday but didn't.", Reason.REPORT),
    ("Robot 5 has been skipping task 4 all week.", Reason.REPORT),
    ("Cheers for the heads-up on robot 2 and depot 3.", Reason.REPORT),
    ("Between 9 and 10am robot 6 must not use depot 0.", Reason.TIME_WINDOW),
    ("Robot 1 must avoid depot 3 during the day shift.", Reason.TIME_WINDOW),
    ("Robot 8 must stay out of task 2 for the next three hours.", Reason.TIME_WINDOW),
    ("Robot 9 must avoid depot 2 on Fridays.", Reason.TIME_WINDOW),
    ("Robot 7 will be visiting depot 1 later today.", Reason.TIME_WINDOW),
    ("Robot 2 must keep out of depot 0 while the ramp is closed.", Reason.TIME_WINDOW),
    ("Robot 11 must keep out of depot 0 over the holidays.", Reason.TIME_WINDOW),
    ("Perhaps robot 3 should skip task 6.", Reason.PREFERENCE),
    ("We may want robot 4 out of depot 2 at some point.", Reason.PREFERENCE),
    ("Task 9 might come before task 10.", Reason.PREFERENCE),
    ("Hopefully task 2 gets done before task 3.", Reason.PREFERENCE),
    ("Robot 5 may need to avoid depot 1.", Reason.HYPOTHETICAL),
    ("Robot 10 can skip task 8.", Reason.PERMISSION),
    ("Robot 6 is welcome in task 3.", Reason.PERMISSION),
    ("Robot 1 is not banned from depot 2.", Reason.PERMISSION),
    ("Robot 13 does not need to avoid task 4.", Reason.LIFTED),
    ("Robot 0 isn't required to stay out of depot 3.", Reason.LIFTED),
]


@pytest.mark.parametrize(("text", "reason"), NOT_RULES)
def test_a_statement_that_is_not_a_hard_rule_is_set_aside_with_its_reason(text, reason):
    """Reports, former rules, windows, states, hedges, permissions and bans no longer needed
    give no clause, and the statement says why."""
    assert classify(text) is reason
    r = read_message(text, E, translator=get_translator("default"))
    assert r.clauses == ()
    assert [s.reason for s in r.skipped] == [reason]


@pytest.mark.parametrize(
    "text",
    [
        "Robot 3 has been banned from depot 2.",
        "Robot 4 can't go into depot 1 anymore.",
        "Heads up for the late shift: robot 2 must avoid depot 1.",
        "Robot 6 must stay out of depot 2, while robot 7 may use it.",
        "Robot 5 got stuck in depot 1 last week, so from now on robot 5 must avoid depot 1.",
    ],
)
def test_a_hard_rule_beside_such_words_stays_a_rule(text):
    """The cues for reports, windows and lifted bans do not take a rule stated in the
    present, a shift a message is addressed to, or a contrast."""
    assert _read(text)


def test_a_report_stays_when_the_rule_after_it_names_its_robot_by_a_pronoun():
    """ "Robot 7 came back from repair. It must ..." needs the report's robot."""
    assert _read("Robot 9 returned from repair. It must stay out of depot 3.") == _clauses(
        "r9!d3", E
    )


def test_a_cancel_without_a_rule_before_it_gives_nothing():
    r = read_message(
        "Don't worry about robot 4 and task 2.", E, translator=get_translator("default")
    )
    assert r.clauses == () and [s.reason for s in r.skipped] == [Reason.UNRESOLVED]


@pytest.mark.parametrize(
    ("text", "written"),
    [
        ("All robots must avoid depot 1.", "Robots 0, 1, 2, 3 and 4 must avoid depot 1."),
        ("No robot may enter task 3.", "Robots 0, 1, 2, 3 and 4 may not enter task 3."),
        ("No robot is allowed in depot 2.", "Robots 0, 1, 2, 3 and 4 are not allowed in depot 2."),
        ("Robot 2 must stay out of every depot.", "Robot 2 must stay out of depots 0, 1 and 2."),
        ("Each robot from 3 onwards must avoid depot 0.", "Robots 3 and 4 must avoid depot 0."),
        ("Robots 2 and up must avoid task 1.", "Robots 2, 3 and 4 must avoid task 1."),
        ("All robots may use depot 1.", "All robots may use depot 1."),
        ("Not all robots must avoid depot 0.", "Not all robots must avoid depot 0."),
        (
            "Also, no robot may use depot 1 except robot 2.",
            "Also, robots 0, 1, 3 and 4 may not use depot 1.",
        ),
        ("No robot needs to avoid depot 1.", "No robot needs to avoid depot 1."),
    ],
)
def test_a_set_over_a_whole_kind_is_written_out_as_the_environments_ids(text, written):
    """ "all robots", "no robot may", "every depot" and open ranges become lists; a
    permission, a negated set and a double negative stay as written."""
    assert write_out_sets(text, SMALL) == written


@pytest.mark.parametrize(
    ("text", "written"),
    [
        ("Robots 4 up to 6 must avoid depot 1.", "Robots 4, 5 and 6 must avoid depot 1."),
        ("From robot 2 to robot 4, all must avoid T3.", "Robots 2, 3 and 4, all must avoid T3."),
        ("robot 7 through robot 9", "robots 7, 8 and 9"),
        (
            "Every robot except 1 through 3 must avoid D0.",
            "Every robot except 1, 2 and 3 must avoid D0.",
        ),
        ("Robots 5..7 must avoid depot 2.", "Robots 5, 6 and 7 must avoid depot 2."),
        ("Send robot 3 to robot 6.", "Send robot 3 to robot 6."),
        ("Tasks 3 up to 5 hours.", "Tasks 3 up to 5 hours."),
    ],
)
def test_more_ways_of_writing_a_range_are_written_out(text, written):
    """ "up to", a noun at both ends, ".." and a range after an exception are ranges; a
    quantity and "robot 3 to robot 6" without "from" are not."""
    assert write_out_ranges(text) == written


@pytest.mark.parametrize(
    ("text", "written"),
    [
        ("Before task 5 comes task 4.", "task 4 before task 5."),
        ("After task 2, do task 7.", "task 2 before task 7."),
        ("Task 8 first, task 6 second, task 1 last.", "Task 8, then task 6, then task 1."),
        ("T1 comes first, T2 and T3 second.", "T1 comes first, T2 and T3 second."),
        ("Task 3 \u2192 task 4 => task 5", "Task 3 -> task 4 -> task 5"),
        ("Task 2 must be done first, then task 3.", "Task 2, then task 3."),
        (
            "Task 6 before task 7, and that one before task 8.",
            "Task 6 before task 7, and task 7 before task 8.",
        ),
    ],
)
def test_orders_written_the_other_way_round_or_by_places_become_plain_orders(text, written):
    assert read_inverted_orders(text) == written


@pytest.mark.parametrize(
    ("text", "spec"),
    [
        ("Task 13 starts only once task 12 is done, which in turn needs task 11.", "12<13 11<12"),
        ("Task 4 precedes 5, which precedes 6.", "4<5 5<6"),
        ("After task 9 comes task 2, and after task 2 comes task 20.", "9<2 2<20"),
        ("Task 15 first, task 16 next and task 17 last.", "15<16 16<17"),
        ("Tasks 7 \u2192 8 \u2192 9.", "7<8 8<9"),
        ("First task 3, second task 9, third task 1.", "3<9 9<1"),
        ("Task 5 goes first, followed by task 8 and then task 2.", "5<8 8<2"),
        ("Complete task 6 before task 7, then task 10.", "6<7 7<10"),
        ("Task 11 precedes task 12 precedes task 13.", "11<12 12<13"),
        ("Task 2 is needed for task 3.", "2<3"),
    ],
)
def test_chains_in_unusual_words_give_their_neighbouring_pairs(text, spec):
    assert normalise(text) != text
    assert _read(text) == _clauses(spec, E)


def test_no_rule_of_the_corpus_sits_in_a_statement_set_aside_or_read_as_a_correction():
    """The cues never take a generated rule: no statement they set aside or read as a
    correction holds a number with a rule's role (train rows, and the hard test split)."""
    from nl2ltl.corpus import test_split
    from nl2ltl.corpus.generate import generate_rows
    from nl2ltl.corrections import parse_directive
    from nl2ltl.number_words import digits_for_number_words
    from nl2ltl.schema import parse_user_message
    from nl2ltl.statements import split_statements

    rows = generate_rows(seed=0, split="train", count=3000) + test_split("hard")
    for row in rows:
        text, _ = parse_user_message(row["messages"][1]["content"])
        starts = [s["start"] for s in row["spans"] if s["role"] != "none"]
        for s in split_statements(text):
            aside = s.reason is not None or parse_directive(digits_for_number_words(s.text))
            assert not (aside and any(s.start <= at < s.end for at in starts)), (text, s.text)
