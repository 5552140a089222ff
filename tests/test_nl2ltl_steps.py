"""Readings of orders written as steps, and of briefings that mix rules with permissions,
dispatches, reports and proposals, through the shipped translator: each test states the reading
it checks. The messages are not those of the development sets
(``nl2ltl/data/operator_dev*.jsonl``)."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from nl2ltl import Reason, get_translator, read_message
from nl2ltl.normalise import normalise
from nl2ltl.order_steps import read_order_steps
from nl2ltl.reasons import classify
from tests.nl2ltl_short import MESSAGE_ENV, assert_every_statement_once, read_message_short

E = MESSAGE_ENV
_read = read_message_short
_tasks = st.lists(st.integers(0, 29), min_size=4, max_size=4, unique=True)


def _reasons(text: str) -> list[tuple[int, Reason]]:
    reading = read_message(text, E, translator=get_translator("default"))
    return [(k.statement.number, k.reason) for k in reading.skipped]


@settings(max_examples=40, deadline=None)
@given(ids=_tasks, sep=st.sampled_from([", then", " then", ", and then", ", after that,"]))
def test_a_step_of_several_tasks_is_ordered_against_its_neighbours_not_within(ids, sep):
    a, b, c, d = ids
    assert _read(f"Do task {a}{sep} tasks {b} and {c}{sep} task {d}.") == (
        f"{a}<{b} {a}<{c} {b}<{d} {c}<{d}"
    )
    assert _read(f"Task {a}{sep} task {b}{sep} tasks {c} and {d}.") == f"{a}<{b} {b}<{c} {b}<{d}"


@settings(max_examples=30, deadline=None)
@given(ids=_tasks, both=st.sampled_from(["both", "them", "both are done", "those"]))
def test_only_after_both_joins_a_fan_out_back_into_one_task(ids, both):
    a, b, c, d = ids
    assert _read(f"Do task {a}, then tasks {b} and {c}, and only after {both}, task {d}.") == (
        f"{a}<{b} {a}<{c} {b}<{d} {c}<{d}"
    )


def test_a_step_chain_said_to_be_in_that_order_or_with_or_is_left_to_the_tagger():
    assert read_order_steps("Task 1, then tasks 2 and 3 in that order.") == (
        "Task 1, then tasks 2 and 3 in that order."
    )
    assert read_order_steps("Task 1, then task 2 or task 3.") == "Task 1, then task 2 or task 3."


@settings(max_examples=40, deadline=None)
@given(
    ids=_tasks,
    must=st.sampled_from(["is a must", "is mandatory", "is required", "is non-negotiable"]),
)
def test_an_order_said_to_be_required_keeps_its_direction(ids, must):
    a, b = ids[:2]
    assert _read(f"Task {a} before task {b} {must}.") == f"{a}<{b}"
    assert _read(f"Task {a} after task {b} {must}.") == f"{b}<{a}"


@settings(max_examples=40, deadline=None)
@given(
    ids=_tasks,
    verb=st.sampled_from(["happen", "finish", "take place", "be wrapped up", "come"]),
    modal=st.sampled_from(["has to", "needs to", "must"]),
)
def test_needs_to_and_has_to_before_an_order_verb_keep_its_direction(ids, verb, modal):
    a, b = ids[:2]
    assert _read(f"Task {a} {modal} {verb} before task {b}.") == f"{a}<{b}"


@settings(max_examples=40, deadline=None)
@given(ids=_tasks, lead=st.sampled_from(["only after", "after", "once"]))
def test_a_condition_first_then_the_verb_of_the_next_task_orders_them(ids, lead):
    a, b, c = ids[:3]
    text = f"Finish task {a}. Only then start task {b}, and {lead} task {b} start task {c}."
    assert _read(text) == f"{a}<{b} {b}<{c}"


def test_a_task_named_in_brackets_after_what_it_is_is_read_as_the_task():
    assert _read("Loading (task 3) has to happen before the truck run (task 4).") == "3<4"
    assert normalise("The wash (job 7) must precede sealing (job 8).") == (
        "The wash job 7 must precede sealing job 8."
    )


@settings(max_examples=20, deadline=None)
@given(ids=_tasks, head=st.sampled_from(["Steps for line B:", "Run order:", "In this order:"]))
def test_a_numbered_list_of_tasks_under_an_order_heading_is_a_chain(ids, head):
    a, b, c = ids[:3]
    text = f"{head}\n1. task {a}\n2. task {b}\n3. task {c}"
    assert _read(text) == f"{a}<{b} {b}<{c}"
    assert_every_statement_once(text)


def test_a_numbered_list_of_tasks_under_a_heading_that_names_no_order_gives_no_clause():
    assert _read("Tasks for today:\n1. task 6\n2. task 8\n3. task 2") == ""


@settings(max_examples=30, deadline=None)
@given(r=st.integers(0, 11), t=st.integers(0, 29), word=st.sampled_from(["barred", "banned"]))
def test_a_ban_said_to_hold_now_is_a_ban(r, t, word):
    assert _read(f"Robot {r} is now {word} from task {t}.") == f"r{r}!t{t}"


@settings(max_examples=30, deadline=None)
@given(
    r=st.integers(0, 11),
    t=st.integers(0, 29),
    lead=st.sampled_from(["Feel free to send", "You're welcome to send", "Go ahead and send"]),
)
def test_a_permission_in_so_many_words_is_no_ban(r, t, lead):
    text = f"{lead} bot {r} to task {t}."
    assert _read(text) == ""
    assert classify(text) is Reason.PERMISSION


@settings(max_examples=30, deadline=None)
@given(r=st.integers(0, 11), d=st.integers(0, 3), verb=st.sampled_from(["Send", "Move", "Route"]))
def test_a_robot_sent_somewhere_is_a_dispatch_and_a_ban_on_sending_is_a_ban(r, d, verb):
    assert _read(f"{verb} robot {r} to depot {d}.") == ""
    assert _read(f"Never {verb.lower()} robot {r} to depot {d}.") == f"r{r}!d{d}"


@settings(max_examples=30, deadline=None)
@given(
    r=st.integers(0, 11),
    lo=st.integers(0, 20),
    verb=st.sampled_from(["did", "finished", "completed", "handled"]),
)
def test_what_a_robot_did_is_a_report(r, lo, verb):
    text = f"Shift summary: robot {r} {verb} tasks {lo}-{lo + 4}. Task 1 before task 2."
    assert _read(text) == "1<2"
    assert (1, Reason.REPORT) in _reasons(text)


def test_a_proposal_put_as_a_question_is_no_rule_and_a_request_still_is():
    assert _read("Could we put task 12 before task 13? Not sure yet.") == ""
    assert _read("Can we also try robot 1 on task 14?") == ""
    assert _read("Could you make sure task 22 waits for task 9?") == "9<22"


def test_an_opening_ok_does_not_make_a_set_with_an_exception_a_permission():
    text = "Ok so: robots 4 to 9, apart from robot 7, must not enter depot 3."
    assert _read(text) == "r4!d3 r5!d3 r6!d3 r8!d3 r9!d3"


def test_a_briefing_gives_the_rules_among_its_reports_questions_and_permissions():
    text = (
        "Evening all. Robot 3 did tasks 0-4 today, nice work. Feel free to send bot 5 to depot 1."
        " Robot 2 is now barred from task 8. Task 8 before task 9 is a must. Could we move robot"
        " 6 to depot 2? Send robot 7 to depot 0 at the end. Cheers"
    )
    assert _read(text) == "r2!t8 8<9"
    assert_every_statement_once(text)


@settings(max_examples=30, deadline=None)
@given(ids=_tasks)
def test_a_relative_clause_that_is_waiting_on_a_task_orders_the_task_it_follows(ids):
    a, b, c = ids[:3]
    assert _read(f"Task {c} is waiting on task {b}, which is waiting on task {a}.", sort=True) == (
        " ".join(sorted([f"{b}<{c}", f"{a}<{b}"]))
    )


@settings(max_examples=30, deadline=None)
@given(ids=_tasks)
def test_tasks_that_feed_others_respectively_pair_up_in_their_places(ids):
    a, b, c, d = ids
    assert _read(f"Tasks {a} and {b} feed tasks {c} and {d} respectively.") == f"{a}<{c} {b}<{d}"


@settings(max_examples=30, deadline=None)
@given(spared=st.lists(st.integers(0, 11), min_size=2, max_size=2, unique=True))
def test_apart_from_two_ids_is_an_exception_not_a_span_of_hours(spared):
    a, b = sorted(spared)
    got = _read(f"all robots apart from {a} and {b} need to avoid depot 1")
    assert got == " ".join(f"r{r}!d1" for r in range(12) if r not in (a, b))


@settings(max_examples=30, deadline=None)
@given(
    rs=st.lists(st.integers(0, 11), min_size=2, max_size=2, unique=True),
    tail=st.sampled_from(
        [
            "and neither may robot {b}",
            "nor can robot {b}",
            "and robot {b} may not either",
            "and robot {b} can't either",
        ]
    ),
)
def test_a_ban_said_again_for_another_robot_by_neither_or_either_bans_it_too(rs, tail):
    a, b = rs
    text = f"Robot {a} may not go to depot 2, {tail.format(b=b)}."
    assert _read(text) == f"r{a}!d2 r{b}!d2"


def test_a_ban_on_letting_a_robot_go_somewhere_again_is_a_ban():
    assert _read("Robot 3 went to task 5 twice. Don't let robot 3 go to task 5 again.") == "r3!t5"
    assert _read("Never send robot 6 to depot 1 again.") == "r6!d1"


def test_a_robot_cleared_for_a_place_is_a_permission():
    assert _read("Robot 4 is cleared for depot 3.") == ""
    assert classify("Robots 4 and 5 are authorised to enter depot 3.") is Reason.PERMISSION


def test_a_dispatch_joined_to_a_rule_about_its_robot_gives_the_rule_alone():
    assert _read("Send robot 3 to depot 1 and keep it out of depot 2.") == "r3!d2"
    assert _read("Please send robot 5 to task 4, but it must avoid task 6.") == "r5!t6"
    assert _read("Send robot 3 to depot 1 and robot 4 to depot 2.") == ""


@settings(max_examples=20, deadline=None)
@given(ids=_tasks, verb=st.sampled_from(["", "comes ", "goes "]))
def test_tasks_given_their_places_one_statement_at_a_time_are_a_chain(ids, verb):
    a, b, c = ids[:3]
    text = f"Task {a} {verb}first. Task {b} {verb}second. Task {c} {verb}third."
    assert _read(text) == f"{a}<{b} {b}<{c}"
    assert _read(f"First: task {a}. Then: task {b}. Task {c} last.") == f"{a}<{b} {b}<{c}"
    assert_every_statement_once(text)


def test_places_that_do_not_start_at_first_or_name_robots_give_no_chain():
    assert _read("Task 2 next. Task 3 last.") == ""
    assert _read("Robot 2 first. Robot 3 second.") == ""


@settings(max_examples=20, deadline=None)
@given(word=st.sampled_from(["excepted", "exempt", "excluded"]), spared=st.integers(6, 7))
def test_an_exception_written_after_its_ids_in_brackets_spares_them(word, spared):
    kept = " ".join(f"r{r}!d0" for r in (5, 6, 7, 8) if r != spared)
    assert _read(f"Robots 5 to 8 are not allowed in depot 0 (robot {spared} {word}).") == kept


def test_an_exception_said_to_be_fine_is_still_an_exception():
    assert _read("Robots 1, 2 and 3 must avoid task 9 - except robot 2, it's fine.") == (
        "r1!t9 r3!t9"
    )


def test_in_case_anyone_asks_does_not_make_the_rule_after_it_a_hypothetical():
    assert _read("In case anyone asks, robot 2 isn't allowed in depot 3.") == "r2!d3"
    assert _read("In case robot 2 breaks down, keep it out of depot 3.") == ""


@settings(max_examples=20, deadline=None)
@given(r=st.integers(0, 11), d=st.integers(0, 3))
def test_the_only_robot_allowed_somewhere_bans_the_others(r, d):
    want = " ".join(f"r{k}!d{d}" for k in range(12) if k != r)
    assert _read(f"Robot {r} is the only robot allowed in depot {d}.") == want


def test_a_question_with_please_that_asks_for_a_ban_is_the_ban():
    assert _read("Please can robot 3 stay out of depot 1? Thanks.") == "r3!d1"
    assert _read("Can robot 3 stay out of depot 1?") == ""


@settings(max_examples=30, deadline=None)
@given(
    ids=_tasks,
    arrow=st.sampled_from(["->", "\u2192", "=>"]),
    amp=st.sampled_from([" & ", " and "]),
)
def test_an_arrow_to_or_from_a_group_of_tasks_fans_out_or_in(ids, arrow, amp):
    a, b, c, d = ids
    assert _read(f"T{a} {arrow} T{b}{amp}T{c}") == f"{a}<{b} {a}<{c}"
    assert _read(f"T{a}{amp}T{b} {arrow} T{c}") == f"{a}<{c} {b}<{c}"
    assert _read(f"T{a} {arrow} T{b} {arrow} T{d}") == f"{a}<{b} {b}<{d}"


def test_a_ban_while_a_named_place_is_in_some_state_is_a_time_window():
    text = (
        "Robot 2 should keep clear of depot 1 while lane 4 is closed. Task 6 must wait for task 5."
    )
    assert _read(text) == "5<6"
    assert (1, Reason.TIME_WINDOW) in _reasons(text)


@settings(max_examples=20, deadline=None)
@given(
    rs=st.lists(st.integers(0, 11), min_size=3, max_size=3, unique=True),
    d=st.integers(0, 3),
    says=st.sampled_from(
        ["share depot {d}", "are based at depot {d}", "are all docked at depot {d}"]
    ),
)
def test_robots_said_to_share_or_be_based_at_a_place_is_a_fact_not_a_ban(rs, d, says):
    a, b, c = rs
    text = f"Robots {a}, {b} and {c} {says.format(d=d)}. Robot {a} must never use task 9."
    assert _read(text) == f"r{a}!t9"
    assert (1, Reason.REPORT) in _reasons(text)
    assert _read(f"Robots {a} and {b} share depot {d} but robot {c} must not.") != ""


def test_an_order_still_said_to_be_a_must_keeps_its_direction():
    assert _read("Task 1 before task 2 is still a must.") == "1<2"


def test_a_request_to_everyone_is_the_rule_it_asks_for():
    assert _read("Can everyone make sure robot 7 stays out of task 4?") == "r7!t4"


@settings(max_examples=30, deadline=None)
@given(ids=_tasks, aux=st.sampled_from(["is", "must be"]), join=st.sampled_from(["and", "but"]))
def test_two_passives_about_one_task_order_it_against_both(ids, aux, join):
    a, b, c = ids[:3]
    assert _read(f"Task {b} {aux} preceded by task {a} {join} followed by task {c}.") == (
        f"{a}<{b} {b}<{c}"
    )
    assert _read(f"Task {b} {aux} followed by task {c} {join} preceded by task {a}.") == (
        f"{b}<{c} {a}<{b}"
    )


@settings(max_examples=30, deadline=None)
@given(ids=_tasks)
def test_it_after_an_order_is_the_task_the_order_is_about(ids):
    a, b, c = ids[:3]
    assert _read(f"Task {b} comes after task {a}, and it is followed by task {c}.") == (
        f"{a}<{b} {b}<{c}"
    )


def test_ordinals_in_digits_before_tasks_are_places_not_ids():
    assert _read("1st task 5, 2nd task 6.") == "5<6"


def test_a_relative_clause_of_an_order_then_done_first_gives_the_order_once():
    assert _read("Tasks 5 and 6, which both feed task 7, have to be done first.") == "5<7 6<7"


@settings(max_examples=30, deadline=None)
@given(
    noun=st.sampled_from(["berth", "bay", "aisle", "gate", "room", "dock", "lane"]),
    n=st.integers(0, 11),
    r=st.integers(0, 11),
)
def test_the_number_of_a_place_that_is_not_an_id_names_no_robot(noun, n, r):
    assert _read(f"At {noun} {n}, unit {r} is barred from depot 2.") == f"r{r}!d2"
    assert _read(f"Port ops, {noun} {n}: robot {r} must avoid task 7.") == f"r{r}!t7"


@settings(max_examples=30, deadline=None)
@given(
    ids=_tasks,
    lead=st.sampled_from(
        [
            "We don't care about the order of tasks {a} and {b}.",
            "Can tasks {a} and {b} go in any order?",
            "Task {a} and task {b} can run in parallel.",
        ]
    ),
    tail=st.sampled_from(["must wait for both", "comes after them", "can only start after both"]),
)
def test_both_after_an_ordering_word_is_the_list_of_tasks_named_just_before(ids, lead, tail):
    a, b, c = ids[:3]
    text = f"{lead.format(a=a, b=b)} Task {c} {tail}."
    assert _read(text) == f"{a}<{c} {b}<{c}"


def test_possessive_prerequisites_in_one_sentence_are_each_read():
    text = "Task 13's prerequisite is task 12, and task 14's prerequisite is task 13."
    assert _read(text) == "12<13 13<14"


@settings(max_examples=20, deadline=None)
@given(lo=st.integers(0, 6), spared=st.integers(1, 3))
def test_not_in_brackets_after_a_range_is_an_exception(lo, spared):
    hi, skip = lo + 4, lo + spared
    want = " ".join(f"r{r}!t3" for r in range(lo, hi + 1) if r != skip)
    assert _read(f"Robots {lo} thru {hi} (not {skip}) must avoid task 3.") == want


def test_robots_numbered_a_range_are_the_robots_of_the_range():
    assert _read("The robots numbered 0 to 2 must stay clear of task 8.") == "r0!t8 r1!t8 r2!t8"


@settings(max_examples=20, deadline=None)
@given(ids=_tasks, done=st.sampled_from(["it's done", "it is finished", "it has been signed off"]))
def test_until_it_is_done_after_a_task_is_an_order_on_that_task(ids, done):
    a, b = ids[:2]
    assert _read(f"Task {a} is running late; task {b} can't start until {done}.") == f"{a}<{b}"


def test_robots_assigned_covering_or_moved_somewhere_are_facts_not_bans():
    assert _read("Robot 4 is assigned to depot 2 this week. Robot 5 may not enter depot 2.") == (
        "r5!d2"
    )
    assert _read("Robot 10 covers tasks 20-25 today. Robot 11 is barred from task 25.") == (
        "r11!t25"
    )
    assert _read("We moved robot 7 to depot 3 for charging. Robot 7 must stay out of task 14.") == (
        "r7!t14"
    )


@settings(max_examples=20, deadline=None)
@given(
    r=st.integers(0, 10),
    ask=st.sampled_from(["could robot {o} take over task 2?", "what about robot {o}?"]),
)
def test_a_question_after_a_rule_in_one_sentence_leaves_the_rule(r, ask):
    text = f"Robot {r} must avoid depot 1, but {ask.format(o=r + 1)}"
    assert _read(text) == f"r{r}!d1"


def test_a_rule_after_either_way_stands_beside_the_condition_before_it():
    text = "If robot 5 is free, it can do task 4; either way robot 5 must not enter depot 1."
    assert _read(text) == "r5!d1"
    assert_every_statement_once(text)


def test_although_cuts_a_hedged_clause_off_a_rule_and_not_sure_is_a_hedge():
    assert _read("Robot 8 mustn't enter depot 0 although robot 9 probably can.") == "r8!d0"
    text = "I'm not sure robot 3 should go to task 6. Robot 3 is banned from task 7 for sure."
    assert _read(text) == "r3!t7"


@settings(max_examples=20, deadline=None)
@given(ids=_tasks)
def test_steps_named_by_number_or_by_place_are_a_chain(ids):
    a, b, c = ids[:3]
    text = f"Step 1: task {a}. Step 2: task {b}. Step 3: task {c}."
    assert _read(text) == f"{a}<{b} {b}<{c}"
    assert_every_statement_once(text)
    text = (
        f"The first step is task {a}, the second step is task {b}, and the last step is task {c}."
    )
    assert _read(text) == f"{a}<{b} {b}<{c}"


@settings(max_examples=20, deadline=None)
@given(r=st.integers(0, 11), d=st.integers(0, 3), be=st.sampled_from(["should be", "will be"]))
def test_a_robot_said_to_be_fine_in_a_place_is_a_permission(r, d, be):
    assert _read(f"Robot {r} {be} fine in depot {d}.") == ""


@settings(max_examples=20, deadline=None)
@given(
    r=st.integers(0, 11),
    d=st.integers(0, 3),
    word=st.sampled_from(["Apart from", "Aside from", "Except for", "Other than"]),
)
def test_an_exception_before_a_permission_over_a_kind_is_the_ban_it_leaves(r, d, word):
    assert _read(f"{word} depot {d}, robot {r} can use any depot.") == f"r{r}!d{d}"
    assert _read(f"Robot {r} can use any depot apart from depot {d}.") == f"r{r}!d{d}"


@settings(max_examples=20, deadline=None)
@given(
    ids=_tasks,
    state=st.sampled_from(
        ["is done", "is on hold", "took 20 minutes", "was cancelled", "is ready"]
    ),
)
def test_statements_of_the_state_of_tasks_are_reports_and_order_nothing(ids, state):
    a, b = ids[:2]
    text = f"Task {a} {state}. Task {b} {state}."
    assert _read(text) == ""
    assert [r for _, r in _reasons(text)] == [Reason.REPORT, Reason.REPORT]


@settings(max_examples=20, deadline=None)
@given(
    ids=_tasks,
    form=st.sampled_from(
        [
            "Task {a} before task {b} - thoughts?",
            "I suggest task {a} goes before task {b}.",
            "Let's try task {a} before task {b} and see how it goes.",
            "Task {a} precedes task {b} in the current plan, but that's not fixed.",
            "Task {a} before task {b}, tentatively.",
        ]
    ),
)
def test_an_order_put_up_for_discussion_or_on_trial_is_no_rule(ids, form):
    a, b = ids[:2]
    assert _read(form.format(a=a, b=b)) == ""


@settings(max_examples=20, deadline=None)
@given(ids=_tasks)
def test_both_as_the_subject_or_once_both_are_done_names_the_list_before(ids):
    a, b, c, d = ids
    text = f"Task {a} and task {b} can run together. Both must finish before task {c} starts."
    assert _read(text) == f"{a}<{c} {b}<{c}"
    text = f"First do task {d}. After that, tasks {a} and {b}. Then task {c} once both are done."
    assert _read(text, sort=True) == " ".join(
        sorted([f"{d}<{a}", f"{d}<{b}", f"{a}<{c}", f"{b}<{c}"])
    )


def test_there_after_a_report_of_a_place_is_that_place():
    text = "Robot 0 had issues at depot 3 last night. From now on it must not go there."
    assert _read(text) == "r0!d3"


@settings(max_examples=20, deadline=None)
@given(ids=_tasks, word=st.sampled_from(["a precondition for", "a prereq for", "a must-have for"]))
def test_a_task_that_is_a_precondition_of_another_comes_first(ids, word):
    a, b = ids[:2]
    assert _read(f"Task {a} is {word} task {b}.") == f"{a}<{b}"


def test_no_earlier_than_a_tasks_completion_comes_after_it():
    assert _read("Task 8 no earlier than task 7's completion.") == "7<8"
    assert _read("Robot 2 may enter depot 1 no earlier than 14:00.") == ""


@settings(max_examples=20, deadline=None)
@given(rs=st.lists(st.integers(0, 11), min_size=2, max_size=2, unique=True), d=st.integers(0, 3))
def test_neither_nor_and_as_must_name_every_robot_of_the_ban(rs, d):
    a, b = rs
    assert _read(f"Neither robot {a} nor robot {b} may visit depot {d}.") == f"r{a}!d{d} r{b}!d{d}"
    assert _read(f"Robot {a} must avoid depot {d}, as must robot {b}.") == f"r{a}!d{d} r{b}!d{d}"


def test_a_bare_number_after_then_is_a_step_of_the_chain():
    assert _read("Do tasks 21 and 22, then 23.") == "21<23 22<23"
    assert _read("Tasks 24 and 25 -> task 26 -> tasks 27 and 28.") == ("24<26 25<26 26<27 26<28")


@settings(max_examples=20, deadline=None)
@given(
    r=st.integers(0, 11),
    d=st.integers(0, 3),
    form=st.sampled_from(
        [
            "Robot {r} has permission to enter depot {d}.",
            "There's no problem with robot {r} using depot {d}.",
            "Robot {r} is exempt from the depot {d} ban.",
            "Robot {r} gets access to depot {d} today.",
            "Robot {r} has clearance for depot {d}.",
        ]
    ),
)
def test_a_permission_in_words_of_access_or_clearance_is_no_ban(r, d, form):
    assert _read(form.format(r=r, d=d)) == ""
    assert _read(f"Robot {r} doesn't have access to depot {d}.") == f"r{r}!d{d}"


@settings(max_examples=20, deadline=None)
@given(
    r=st.integers(0, 11),
    d=st.integers(0, 3),
    verdict=st.sampled_from(["is unacceptable", "is not acceptable", "is not ok", "is a no-go"]),
)
def test_a_robot_going_somewhere_said_to_be_unacceptable_is_a_ban(r, d, verdict):
    assert _read(f"Robot {r} going into depot {d} {verdict}.") == f"r{r}!d{d}"
    assert _read(f"Robot {r} going into depot {d} is fine.") == ""


@settings(max_examples=30, deadline=None)
@given(
    ids=_tasks,
    side=st.sampled_from(["in parallel", "at the same time", "side by side", "concurrently"]),
    once=st.sampled_from(
        ["once both are done", "when both have been finished", "after both are complete"]
    ),
)
def test_a_step_run_side_by_side_and_a_step_once_both_are_done_make_a_fan_out_and_in(
    ids, side, once
):
    a, b, c, d = ids
    assert _read(f"First task {a}, then tasks {b} and {c} {side}, and task {d} {once}.") == (
        f"{a}<{b} {a}<{c} {b}<{d} {c}<{d}"
    )


@settings(max_examples=30, deadline=None)
@given(ids=_tasks, last=st.sampled_from(["last", "at the end", "to finish"]))
def test_a_last_step_after_and_ends_a_chain_of_then(ids, last):
    a, b, c, _ = ids
    assert _read(f"Do task {a} first, then task {b}, and task {c} {last}.") == f"{a}<{b} {b}<{c}"
