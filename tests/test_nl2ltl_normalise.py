"""Text normalisation before tagging (nl2ltl.normalise, and the modules of its rewrites:
nl2ltl.times, nl2ltl.spelling, nl2ltl.number_words, nl2ltl.orders): each rewrite on its own, and
what the shipped translator reads from the rewritten text. Sets with an exception are in
test_nl2ltl_sets.py."""

from __future__ import annotations

import re

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from nl2ltl.normalise import normalise
from nl2ltl.number_words import digits_for_number_words
from nl2ltl.orders import read_only_then, split_relative_orders, split_two_orders
from nl2ltl.schema import Environment
from nl2ltl.spelling import fix_spelling
from nl2ltl.times import SPAN_WORD, TIME_WORD, neutralise_times
from tests.nl2ltl_short import SIZES, read_short

ENV = Environment(**SIZES)


# -- number words ---------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("Robot twelve stays home.", "Robot 12 stays home."),
        ("send bot zero to hub four", "send bot 0 to hub 4"),
        ("Job twenty-three, then job forty one", "Job 23, then job 41"),
        ("TASK SEVENTEEN", "TASK 17"),
        ("task one hundred and five", "task 105"),
        ("task nine hundred ninety-nine", "task 999"),
        ("robot number eight", "robot number 8"),
        ("depot no. two", "depot no. 2"),
        ("warehouse #three", "warehouse #3"),
        ("Robots six, seven and eleven", "Robots 6, 7 and 11"),
        ("units 4, five or 6", "units 4, 5 or 6"),
        ("robot two and robot nine", "robot 2 and robot 9"),
        ("tasks one through four", "tasks 1 through 4"),
        ("dep three", "dep 3"),
        ("deliveries eighteen and nineteen", "deliveries 18 and 19"),
    ],
)
def test_a_number_word_after_an_id_noun_or_in_its_list_becomes_digits(text, expected):
    """The number words that name ids (after a noun of robots, tasks or depots, and the items of
    the list it heads) are written as digits, whatever their case."""
    assert digits_for_number_words(text) == expected


@pytest.mark.parametrize(
    "text",
    [
        "One of the robots is slow.",
        "No one goes near depot 1 at one point.",
        "We have three robots and twelve tasks.",
        "The first rule still holds; the second one is new.",
        "Do the tasks one by one.",
        "Robots two at a time, please.",
        "Task 3 and one more task are late.",
        "Robot 4 takes two of them.",
        "Send robot 3 to one of the depots.",
        "Task four hours late.",
        "The order two robots asked for.",
        "task 5 and another one",
        "robot a hundred",
    ],
)
def test_a_number_word_that_is_no_id_stays_a_word(text):
    """Counts, pronouns ("one of", "no one"), ordinals and number words followed by a unit, an
    id noun or a word that makes them a count are left as they are."""
    assert digits_for_number_words(text) == text


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("Robot twelve must never enter depot three.", ["r12!d3"]),
        ("Keep unit zero away from job nineteen.", ["r0!t19"]),
        ("Job seven has to be wrapped up before job eleven.", ["7<11"]),
        ("Bot nine is banned from task twenty-three.", ["r9!t23"]),
        ("Robots two, three and five must avoid depot one.", ["r2!d1", "r3!d1", "r5!d1"]),
        ("AGV eleven shall not go to hub four.", ["r11!d4"]),
        ("Robot 4 must avoid task thirty-nine.", ["r4!t39"]),
        ("Task fourteen comes after task six.", ["6<14"]),
        ("Robot twelve must not enter depot three.", ["r12!d3"]),
        ("Depot three is off limits to robot twelve.", ["r12!d3"]),
        ("Robot 1 must avoid task twenty.", ["r1!t20"]),
        ("Task twenty has to be done before task twenty-one.", ["20<21"]),
        ("Task twenty one before task twenty two.", ["21<22"]),
        ("Task Twenty before Task Thirty.", ["20<30"]),
        ("ROBOT SEVEN MUST NEVER ENTER DEPOT TWO", ["r7!d2"]),
        ("Robots three to five must avoid depot one.", ["r3!d1", "r4!d1", "r5!d1"]),
        ("Robot four, robot five and robot six must avoid task two.", ["r4!t2", "r5!t2", "r6!t2"]),
        ("Task 5 must wait for task one.", ["1<5"]),
        ("Robot 3 must avoid depot 1, which takes two hours to clean.", ["r3!d1"]),
        ("Two robots must avoid depot 1.", []),
        ("The first task must precede the second one.", []),
        ("One of the robots must avoid depot 1.", []),
        ("We have twelve robots today.", []),
    ],
)
def test_the_translator_reads_ids_written_as_words(text, expected):
    """Rules whose ids are number words translate as the same rules with digits; a number word
    that is no id gives no clause."""
    assert read_short(text) == expected


# -- times ----------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("avoid task 5 from 15:00 to 17:00.", f"avoid task 5 {TIME_WORD}."),
        ("between 14:30 and 16:00, keep out", f"{TIME_WORD}, keep out"),
        ("avoid depot 1 from 9 to 11", f"avoid depot 1 {TIME_WORD}"),
        ("not before 6 pm", f"not {TIME_WORD}"),
        ("closed at 3pm", f"closed {TIME_WORD}"),
        ("open until 9.30 a.m. Robot 4", f"open {TIME_WORD}. Robot 4"),
        ("the 9-11am slot", f"the {TIME_WORD} slot"),
        ("the 14:00-15:00 slot", f"the {TIME_WORD} slot"),
        ("around 7 o'clock", TIME_WORD),
        ("for 2 hours", f"for {SPAN_WORD}"),
        ("for the next 3 hours", f"for {SPAN_WORD}"),
        ("in 45 mins", f"in {SPAN_WORD}"),
        ("a 2-3 day wait", SPAN_WORD + " wait"),
        ("until the 5th", TIME_WORD),
        ("by 3 June", TIME_WORD),
        ("after March 12", TIME_WORD),
        ("after lunch", TIME_WORD),
        ("before the break", TIME_WORD),
        ("until the night shift", TIME_WORD),
    ],
)
def test_a_time_a_date_or_a_duration_loses_its_numbers(text, expected):
    """Clock times, hour spans, dates, durations and named times become a phrase without
    numbers, with the preposition that would read as an order ("until", "after")."""
    assert neutralise_times(text) == expected


@pytest.mark.parametrize(
    "text",
    [
        "Keep tasks from 9 to 11 clear.",
        "Robots between 2 and 4 avoid depot 1.",
        "Task 12 until 14:00",
        "robots 2 to 5 pallets",
        "Robots 1-3 avoid depot 2.",
        "Task 33 second.",
        "Robot 2 may 3",
        "The 3rd robot waits.",
        "Depot 1 is at 40% capacity.",
        "Robot 3 must avoid aisle 7.",
    ],
)
def test_numbers_that_may_be_ids_are_not_taken_for_times(text):
    """A span after an id noun, an id before "until", a bare range and a count keep their
    numbers: only an hour span, a clock time or a number with a time unit is a time. (The id
    12 before "until 14:00" keeps its digits; the clock time alone goes.)"""
    out = neutralise_times(text)
    kept = re.findall(r"\d+", out)
    assert kept == re.findall(r"\d+", text)[: len(kept)] and kept


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("Robot 3 is serviced from 15:00 to 17:00.", []),
        ("Robot 2 charges at depot 4 around 7 pm.", []),
        ("Task 3 must be done before 16:00.", []),
        ("Task 6 waits until 17:00.", []),
        ("Task 2 after 13:00.", []),
        ("Task 2 before task 6, and the truck leaves at 13:15.", ["2<6"]),
        ("Shift starts at 6pm; robot 2 must avoid depot 3.", ["r2!d3"]),
        ("Do task 7 before task 8; the dock opens at 14:30.", ["7<8"]),
        ("Robot 3 must avoid depot 1; it charges for two hours.", ["r3!d1"]),
    ],
)
def test_a_time_beside_a_rule_is_no_id_and_leaves_the_rule_as_it_is(text, expected):
    """The numbers of clock times, dates and durations that are not part of a rule give no
    clause, and the rule beside them is read as it would be without them."""
    assert read_short(text) == expected


@pytest.mark.parametrize(
    ("text", "rule"),
    [
        ("Robot 3 must avoid task 5 from 15:00 to 17:00.", ["r3!t5"]),
        ("Robot 4 must avoid depot 2 from 15:00 to 17:00.", ["r4!d2"]),
        ("From 15:00 to 17:00 robot 4 stays out of task 6.", ["r4!t6"]),
        ("Unit 6 must keep out of depot 1 from 9 to 11.", ["r6!d1"]),
        ("Robot 6 must keep out of task 16 from 16 to 18.", ["r6!t16"]),
        ("Robot 6 must avoid job 2 after 9am.", ["r6!t2"]),
        ("Robot 5 must avoid depot 2 until 6 pm.", ["r5!d2"]),
        ("Robot 1 must not enter task 12 until 14:00.", ["r1!t12"]),
        ("Robot 4 must keep out of depot 3 for the next 3 hours.", ["r4!d3"]),
        ("Between 10:30 and 12:00 bot 8 stays clear of task 16.", ["r8!t16"]),
        ("Between 8 and 10 am robot 2 must avoid depot 1.", ["r2!d1"]),
        ("Robot 7 can't enter task 8 between 9:00 and 9:30.", ["r7!t8"]),
        ("Robot three must stay clear of depot two between 13:00 and 14:00", ["r3!d2"]),
        ("Until 17:00 task 6 must wait for task 5.", ["5<6"]),
        ("Do task 7 before task 8 by 14:30.", ["7<8"]),
        ("From the 5th, task 3 has to follow task 1.", ["1<3"]),
    ],
)
def test_no_time_of_a_time_window_reaches_the_tagger_as_an_id(text, rule):
    """A rule limited to a time window ("from 15:00 to 17:00", "until 6 pm") gives no clause
    that names the numbers of its times: at most the rule it states without them. (Whether a
    time window is a hard rule at all is not the normaliser's to decide; the window's phrase,
    :data:`TIME_WORD`, stays in the text for whoever does.)"""
    clauses = read_short(text)
    assert set(clauses) <= set(rule)
    assert TIME_WORD in normalise(text, ENV) or SPAN_WORD in normalise(text, ENV)


# -- spelling -------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("taks 3", "task 3"),
        ("Tsk 3", "Task 3"),
        ("tasl 3", "task 3"),
        ("TAKS 3", "TASK 3"),
        ("tasks 3 and 4", "tasks 3 and 4"),
        ("tsaks 3 and 4", "tasks 3 and 4"),
        ("deopt 2", "depot 2"),
        ("dpot #2", "depot #2"),
        ("robto 3", "robot 3"),
        ("rbt 3", "robot 3"),
        ("robt no. 3", "robot no. 3"),
        ("warehosue 1", "warehouse 1"),
        ("task 3 befor task 5", "task 3 before task 5"),
        ("task 3 bfore task 5", "task 3 before task 5"),
        ("T3 b4 T5", "T3 before T5"),
        ("b4 starting task 5, finish task 2", "before starting task 5, finish task 2"),
        ("task 5 aftr task 3", "task 5 after task 3"),
        ("task 5 afer task 3", "task 5 after task 3"),
        ("hold task 5 untill task 3 is done", "hold task 5 until task 3 is done"),
        ("task 3 preceeds task 5", "task 3 precedes task 5"),
        ("taks three", "task three"),
        ("nevr task 3", "never task 3"),
        ("robot 3 cant enter task 5", "robot 3 can't enter task 5"),
        ("ROBOT 3 SHOULDNT ENTER TASK 5", "ROBOT 3 SHOULDN'T ENTER TASK 5"),
    ],
)
def test_a_misspelt_id_noun_or_ordering_word_is_spelt_right(text, expected):
    """A word that is no English word, within an edit or two of an id noun or an ordering word
    (or a shorthand), is that word, in the case it was written in."""
    assert fix_spelling(text) == expected


@pytest.mark.parametrize(
    "text",
    [
        "the desk 2 is free",
        "a tack 3 mm long",
        "ask 3 people",
        "the dept 4 head",
        "aisle B4 is wet",
        "taks are hard",
        "the taks 5 robots did",
        "we befor the others",
        "robut is not a word but no id follows",
        "Rodney 4 ever",
        "the cant of the floor",
        "taks is a typo",
    ],
)
def test_english_words_and_words_before_no_id_are_left_alone(text):
    """English words near an id noun ("desk", "tack", "ask", "dept") stay, and a misspelt id
    noun is only respelt before an id, an ordering word only before a number."""
    assert fix_spelling(text) == text


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("Robot 3 must never enter tsk 5.", ["r3!t5"]),
        ("Robot 3 must never enter deopt 2.", ["r3!d2"]),
        ("Task 3 befor task 5.", ["3<5"]),
        ("Task 3 bfore task 5.", ["3<5"]),
        ("Task 3 b4 task 5.", ["3<5"]),
        ("do taks 3 befor taks 5 pls", ["3<5"]),
        ("taks 9 aftr taks 4", ["4<9"]),
        ("r9 must avoid t3", ["r9!t3"]),
        ("r9 must avoid dep 2", ["r9!d2"]),
        ("keep r4 away from d1 pls", ["r4!d1"]),
        ("robot 3 shouldnt enter dpt 2", ["r3!d2"]),
        ("R2 CANT GO TO TSK 7", ["r2!t7"]),
        ("rbt 6 stay out of dpot 4", ["r6!d4"]),
        ("taks 5 must be done befor taks 6", ["5<6"]),
        ("TASK 5 BEFOR TASK 6", ["5<6"]),
        ("Tsak 4 before tsak 9.", ["4<9"]),
        ("task 8 afterr task 3", ["3<8"]),
        ("Robot 3 must nver enter deopt 1.", ["r3!d1"]),
        ("robto 2 must avoid depto 3", ["r2!d3"]),
        ("robot twelve shud stay out of deopt three", ["r12!d3"]),
        ("taks twenty befor taks twenty one", ["20<21"]),
        ("t3 b4 t4 pls", ["3<4"]),
        ("R9 MUST AVOID T3", ["r9!t3"]),
        ("r9 nevr enters dep 2", ["r9!d2"]),
        ("r9 must stay away frm dep 2", ["r9!d2"]),
        ("r9 mustnt go near t3", ["r9!t3"]),
        ("dont let r9 into dep 2", ["r9!d2"]),
        ("R4 NEVR ENTERS T3", ["r4!t3"]),
        ("deopt 2 is off limits for r4", ["r4!d2"]),
    ],
)
def test_the_translator_reads_misspelt_words_and_short_forms(text, expected):
    """Misspelt id nouns and ordering words, and the short forms "r9", "t3", "dep 2", read as
    the rules they spell, in lower case and upper case."""
    assert read_short(text) == expected


# -- relative clauses and "only then" ------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("Task 8 precedes task 9, which precedes task 10.", ["8<9", "9<10"]),
        ("Job 8 goes before job 9, which in turn goes before job 10.", ["8<9", "9<10"]),
        ("Task 1 comes before task 2, that in turn comes before task 3.", ["1<2", "2<3"]),
        (
            "Task 8 must be done before task 9, which must be done before task 10, which must "
            "be done before task 11.",
            ["8<9", "9<10", "10<11"],
        ),
        ("T4 precedes T5 which precedes T6.", ["4<5", "5<6"]),
        ("Task 20 waits for task 12, which waits for task 7.", ["12<20", "7<12"]),
        (
            "Do task 3 before tasks 4 and 5, which both come before task 6.",
            ["3<4", "3<5", "4<6", "5<6"],
        ),
        ("Task 2 is done before task 6, which is followed by task 9.", ["2<6", "6<9"]),
        ("Task 2 must come before task 5, which itself must come before task 7.", ["2<5", "5<7"]),
        ("T1 precedes T2, which precedes T3, which precedes T4.", ["1<2", "2<3", "3<4"]),
        ("Task 10 has to follow task 4, which has to follow task 2.", ["4<10", "2<4"]),
        ("Task 6 depends on task 5, which depends on task 4.", ["5<6", "4<5"]),
        ("Robot 4 must avoid task 3, which comes before task 5.", ["r4!t3", "3<5"]),
        # the main clause's rule first, then the rule of the relative clause inside it
        ("Task 9, which must follow task 8, comes before task 10.", ["9<10", "8<9"]),
        ("Note: task 4, which comes after task 2, must precede task 7.", ["4<7", "2<4"]),
        (
            "Tasks 3 and 4, which come after task 1, must precede task 6.",
            ["3<6", "4<6", "1<3", "1<4"],
        ),
        ("Task 5, which is urgent, must be done before task 6.", ["5<6"]),
        ("Robot 3, which has a weak battery, must avoid task 5.", ["r3!t5"]),
    ],
)
def test_a_relative_clause_orders_the_task_it_refers_to(text, expected):
    """In "A precedes B, which precedes C" the relative clause is about B (B < C, not A < C),
    down a chain of any length; a relative clause that orders nothing is left alone."""
    assert read_short(text) == expected


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("Finish task 1 first; only then may tasks 2, 3 and 4 start.", ["1<2", "1<3", "1<4"]),
        ("Get job 6 done first, and only then start job 7.", ["6<7"]),
        ("Complete T10 first. Only then can T11 and T12 begin.", ["10<11", "10<12"]),
        ("Task 5 has to be finished; then and only then may task 8 start.", ["5<8"]),
        ("Once task 3 is done, task 4 may start.", ["3<4"]),
        ("Once job 3 is finished, jobs 4 and 5 may begin.", ["3<4", "3<5"]),
        ("As soon as task 12 is done, task 13 can begin.", ["12<13"]),
        ("First finish task 4; only then start task 5.", ["4<5"]),
        ("Task 2 must be completed first, and only then can task 3 start.", ["2<3"]),
        ("Do T6 first. Only after that, T7.", ["6<7"]),
        ("Complete job 1; only then jobs 2 and 3.", ["1<2", "1<3"]),
        ("Task 3 first, only then task 4.", ["3<4"]),
        ("Only when task 4 is finished may task 6 begin.", ["4<6"]),
        ("Only once job 2 is complete can job 9 be started.", ["2<9"]),
        ("Only after task 3 is done can tasks 5 and 7 start.", ["3<5", "3<7"]),
        ("Only if task 1 has been completed may task 2 start.", ["1<2"]),
        ("Task 8 can begin only after task 2 is finished.", ["2<8"]),
    ],
)
def test_only_then_orders_the_tasks_before_it_first(text, expected):
    """ "X first; only then Y" is X before each task of Y; "once X is done, Y may start" is read
    as it is."""
    assert read_short(text) == expected


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("Task 7 comes after task 2 but before task 9.", ["2<7", "7<9"]),
        ("Task 12 must follow task 10 and precede task 14.", ["10<12", "12<14"]),
        ("Task 6 goes before task 8 but after task 1.", ["6<8", "1<6"]),
        ("Job 4 runs after job 1 and before job 6.", ["1<4", "4<6"]),
        ("Task 1 must be done before task 2 and before task 3.", ["1<2", "1<3"]),
    ],
)
def test_a_task_ordered_against_two_others_is_before_one_and_after_the_other(text, expected):
    """ "Task 7 comes after task 2 but before task 9" is 2 < 7 and 7 < 9: task 7 is the subject
    of both orders, not one of a list with task 9."""
    assert read_short(text) == expected


def test_only_then_after_no_task_is_left_alone():
    """ "Only then" or "only when" about a robot's action is a condition on the robot, not an
    order of tasks."""
    for text in (
        "Robot 3 must charge first; only then may it enter task 2.",
        "Only when robot 3 is charged may it enter task 2.",
    ):
        assert read_only_then(text) == text
        assert split_relative_orders(text) == text
        assert split_two_orders(text) == text


# -- passives -------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("Depot 2 is not to be entered by robot 9.", ["r9!d2"]),
        ("Task 5 must not be visited by robots 1 and 2.", ["r1!t5", "r2!t5"]),
        ("Task 4 must be preceded by task 3.", ["3<4"]),
        ("Task 6 is to be completed before task 7.", ["6<7"]),
        ("Hub 3 must never be used by unit 7.", ["r7!d3"]),
        ("Job 9 may not be serviced by bot 1.", ["r1!t9"]),
        ("Task 12 is preceded by task 11.", ["11<12"]),
        ("Tasks 14 and 15 must be preceded by task 13.", ["13<14", "13<15"]),
        ("Task 4 must not be visited by robot 2.", ["r2!t4"]),
        ("Depot 1 may not be used by robots 3 and 4.", ["r3!d1", "r4!d1"]),
        ("Depot 3 must not be entered by robot 1 or robot 2.", ["r1!d3", "r2!d3"]),
        ("Task 11 is not to be touched by R5.", ["r5!t11"]),
        ("Task 9 is to be preceded by task 8.", ["8<9"]),
        ("Task 7 must be finished before task 8 is started.", ["7<8"]),
        ("Task 12 may only be started once task 10 is complete.", ["10<12"]),
        ("Task 6 is required to be finished prior to task 7.", ["6<7"]),
    ],
)
def test_passives_are_read_as_they_are(text, expected):
    """Passive bans and orders need no rewrite: the tagger reads them as their active forms."""
    assert normalise(text, ENV) == text
    assert read_short(text) == expected


# -- the whole -----------------------------------------------------------------------------

_FRAGMENTS = st.sampled_from(
    [
        "robot 3",
        "robots 2 to 4",
        "task twelve",
        "depot 1",
        "except 3",
        "every robot",
        "other than robot 2",
        "from 9 to 11",
        "at 14:00",
        "for 2 hours",
        "which precedes task 5",
        "but before task 9",
        "only then",
        "only when task 4 is done",
        "first;",
        "befor",
        "taks 7",
        "must avoid",
        "may",
        "one of the",
        ",",
        ".",
        "and",
    ]
)


@settings(max_examples=300, deadline=None)
@given(st.lists(_FRAGMENTS, max_size=12))
def test_normalising_names_no_id_the_text_does_not_name(parts):
    """Every number of the normalised text is a number of the text, a number word's value, an
    id inside a range written in the text, or an id of the environment where the text names a
    set over a whole kind; and normalising twice changes nothing more."""
    text = " ".join(parts)
    out = normalise(text, ENV)
    named = {int(n) for n in re.findall(r"\d+", text)} | {12}
    lo, hi = min(named), max(named)
    whole_kind = bool(re.search(r"\b(?:every|all|any)\b", text))
    for n in map(int, re.findall(r"\d+", out)):
        assert n in named or lo <= n <= hi or (whole_kind and n < ENV.num_agents)
    assert normalise(out, ENV) == out


def test_normalise_refuses_what_is_no_text_or_no_environment():
    """A text that is not a string, or an environment that is not one, is a TypeError saying
    what it got."""
    with pytest.raises(TypeError, match="text must be a str, got int"):
        normalise(3)  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="env must be an Environment or None, got dict"):
        normalise("robot 3", SIZES)  # type: ignore[arg-type]


# -- short forms under noise ----------------------------------------------------------------

_ROBOT_9 = st.sampled_from(["r9", "R9", "robot 9", "rbt 9", "robto 9", "Robot nine", "robot #9"])
_DEPOT_2 = st.sampled_from(
    ["dep 2", "d2", "D2", "depot 2", "deopt 2", "dpot 2", "depot two", "Dep. 2", "dpt 2"]
)
_NEVER_ENTER = st.sampled_from(
    [
        "must never enter",
        "mustnt enter",
        "must nevr enter",
        "cant enter",
        "should not go to",
        "must stay out of",
        "may not visit",
    ]
)
_TASK_3 = st.sampled_from(
    ["t3", "T3", "task 3", "taks 3", "tsk 3", "Task three", "job 3", "tsak 3"]
)
_TASK_5 = st.sampled_from(["t5", "T5", "task 5", "tsk 5", "task five", "taks 5"])
_BEFORE = st.sampled_from(
    [
        "before",
        "befor",
        "b4",
        "bfore",
        "must come before",
        "has to be done befor",
        "precedes",
        "preceeds",
        "goes b4",
    ]
)
_CASE = st.sampled_from([str, str.lower, str.upper])


@settings(max_examples=200, deadline=None)
@given(robot=_ROBOT_9, verb=_NEVER_ENTER, depot=_DEPOT_2, case=_CASE)
def test_a_ban_reads_the_same_under_short_forms_typos_and_case(robot, verb, depot, case):
    """ "r9 mustnt enter dep 2", "ROBTO 9 CANT ENTER DEOPT 2", "Robot nine must nevr enter
    Dep. 2": every spelling of the same ban, in any case, is the one ban."""
    assert read_short(case(f"{robot} {verb} {depot}")) == ["r9!d2"]


@settings(max_examples=200, deadline=None)
@given(first=_TASK_3, before=_BEFORE, then=_TASK_5, case=_CASE)
def test_an_order_reads_the_same_under_short_forms_typos_and_case(first, before, then, case):
    """ "t3 b4 t5", "TAKS 3 BEFOR TSK 5", "Task three goes b4 task five": every spelling of the
    same order, in any case, is the one order."""
    assert read_short(case(f"{first} {before} {then}")) == ["3<5"]
