"""Phrasing families of orders, corrections and withdrawals, through the shipped translator:
each test states the reading it checks, for any ids the phrasing takes. The messages are not
those of the development sets (``nl2ltl/data/operator_dev*.jsonl``)."""

from __future__ import annotations

import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from tests.nl2ltl_short import read_message_short

_MODALS = ["may", "can", "should", "will", "must", "could"]
_STARTS = ["start", "begin", "be started", "go ahead", "run"]


@settings(max_examples=40, deadline=None)
@given(
    ids=st.lists(st.integers(0, 29), min_size=2, max_size=2, unique=True),
    modal=st.sampled_from(_MODALS),
    start=st.sampled_from(_STARTS),
)
def test_only_after_a_task_with_an_inverted_modal_puts_that_task_first(ids, modal, start):
    """ "Only after task A may task B start": A before B, whatever the modal, with or without "is
    done" after A."""
    a, b = ids
    assert read_message_short(f"Only after task {a} {modal} task {b} {start}.") == f"{a}<{b}"
    assert read_message_short(f"Only after task {a} is done, {modal} task {b} {start}.") == (
        f"{a}<{b}"
    )


_RESTATE_LEADS = ["actually let's do", "actually", "sorry,", "let's say"]
_INSTEAD = ["instead of", "rather than", "in place of"]


@settings(max_examples=40, deadline=None)
@given(
    robots=st.lists(st.integers(0, 11), min_size=2, max_size=2, unique=True),
    tasks=st.lists(st.integers(0, 29), min_size=3, max_size=3, unique=True),
    lead=st.sampled_from(_RESTATE_LEADS),
    instead=st.sampled_from(_INSTEAD),
)
def test_a_bare_old_number_after_instead_of_is_of_the_new_ids_kind(robots, tasks, lead, instead):
    """ "robot 0 off task 77 instead of 79" replaces robot 0's ban on task 79 in place, as "...
    instead of task 79" does; the other robot's ban stays."""
    (r, q), (a, b, c) = robots, tasks
    text = (
        f"keep robot {r} off task {a}. keep robot {q} off task {b}. {lead} robot {r} off task"
        f" {c} {instead} {a}"
    )
    assert read_message_short(text) == f"r{r}!t{c} r{q}!t{b}"


_EXEMPT = ["is exempt", "is exempted", "is excused", "is spared", "is now exempt"]


@settings(max_examples=40, deadline=None)
@given(
    robots=st.lists(st.integers(0, 11), min_size=3, max_size=3, unique=True),
    depot=st.integers(0, 3),
    task=st.integers(0, 29),
    word=st.sampled_from(_EXEMPT),
)
def test_a_robot_exempt_from_a_named_ban_leaves_that_ban_only(robots, depot, task, word):
    """ "Robot B is exempt from the depot D ban" takes robot B out of the ban on depot D, and
    not out of a later ban that also names robot B."""
    a, b, c = robots
    text = (
        f"Robots {a}, {b} and {c} must avoid depot {depot}. Robots {b} and {c} must avoid task"
        f" {task}. Robot {b} {word} from the depot {depot} ban."
    )
    assert read_message_short(text) == f"r{a}!d{depot} r{c}!d{depot} r{b}!t{task} r{c}!t{task}"


_BANS = ["must never visit", "must stay out of", "may not enter", "is banned from"]


@settings(max_examples=30, deadline=None)
@given(
    robot=st.integers(0, 11),
    depot=st.integers(0, 3),
    ban=st.sampled_from(_BANS),
    verb=st.sampled_from(["Belay", "Cancel", "Scrap", "Ignore", "Rescind"]),
    that=st.sampled_from(["that order", "this order", "my last order"]),
)
def test_that_order_withdraws_the_instruction_just_given_of_any_kind(robot, depot, ban, verb, that):
    """ "Belay that order" after a ban withdraws the ban: "that order" is the instruction, not
    an order of tasks."""
    assert read_message_short(f"Robot {robot} {ban} depot {depot}. {verb} {that}.") == ""


@settings(max_examples=30, deadline=None)
@given(
    robots=st.lists(st.integers(0, 11), min_size=2, max_size=2, unique=True),
    tasks=st.lists(st.integers(0, 29), min_size=2, max_size=2, unique=True),
    verb=st.sampled_from(["Undo", "Scratch", "Delete", "Drop"]),
    ordinal=st.sampled_from(["first", "second"]),
    those=st.sampled_from(["those", "these", "them", "the two"]),
)
def test_the_first_of_those_withdraws_the_rule_in_that_place(robots, tasks, verb, ordinal, those):
    """ "Undo the first of those" after two rules withdraws the first, "the second of those" the
    second; the other stays."""
    (r, q), (a, b) = robots, tasks
    text = (
        f"Robot {r} must avoid task {a}. Robot {q} must avoid task {b}. {verb} the {ordinal} of"
        f" {those}."
    )
    assert read_message_short(text) == (f"r{q}!t{b}" if ordinal == "first" else f"r{r}!t{a}")


_BY_MISTAKE = ["was sent by mistake", "was a mistake", "was sent in error", "was an error"]


@settings(max_examples=30, deadline=None)
@given(
    robots=st.lists(st.integers(0, 11), min_size=2, max_size=2, unique=True),
    tasks=st.lists(st.integers(0, 29), min_size=2, max_size=2, unique=True),
    mistake=st.sampled_from(_BY_MISTAKE),
    which=st.sampled_from(
        ["second message", "second rule", "ban for robot {q}", "robot {q}'s ban"]
    ),
)
def test_a_rule_said_to_be_a_mistake_is_withdrawn(robots, tasks, mistake, which):
    """ "The second message was sent by mistake", "robot 1's ban was a mistake": that rule is
    withdrawn, the other stays."""
    (r, q), (a, b) = robots, tasks
    named = which.format(q=q)
    text = f"Keep robot {r} off task {a}. Keep robot {q} off task {b}. The {named} {mistake}."
    if named.startswith("robot"):
        text = (
            f"Keep robot {r} off task {a}. Keep robot {q} off task {b}. Oh, and {named} {mistake}."
        )
    assert read_message_short(text) == f"r{r}!t{a}"


@settings(max_examples=30, deadline=None)
@given(
    robots=st.lists(st.integers(0, 11), min_size=2, max_size=2, unique=True),
    task=st.integers(0, 29),
    verb=st.sampled_from(["Retracting that one", "Scratch that", "Withdrawing that", "Drop that"]),
    sep=st.sampled_from([" -", ",", ";", ":"]),
)
def test_a_withdrawal_that_says_whom_the_rule_was_for_moves_it(robots, task, verb, sep):
    """ "Retracting that one - it was meant for robot 6": the rule stays, for robot 6 in place
    of the robot named."""
    r, q = robots
    text = f"Please keep robot {r} away from task {task}. {verb}{sep} it was meant for robot {q}."
    assert read_message_short(text) == f"r{q}!t{task}"


@settings(max_examples=30, deadline=None)
@given(
    tasks=st.lists(st.integers(0, 29), min_size=3, max_size=3, unique=True),
    lead=st.sampled_from(["Amend:", "Amend -", "Edit:", "Correction:"]),
)
def test_amend_with_a_colon_is_a_correction_word(tasks, lead):
    """ "Amend: before task 13 instead" replaces the successor of the order just stated."""
    a, b, c = tasks
    assert read_message_short(
        f"Task {a} before task {b}, please. {lead} before task {c} instead."
    ) == (f"{a}<{c}")


@settings(max_examples=30, deadline=None)
@given(
    robot=st.integers(0, 11),
    task=st.integers(0, 29),
    lead=st.sampled_from(["Second thoughts:", "On second thought:", "Second thoughts,"]),
    cancel=st.sampled_from(["lift that", "scrap that", "drop that"]),
)
def test_second_thoughts_then_a_withdrawal_withdraws(robot, task, lead, cancel):
    """ "Second thoughts: lift that, robot 7 can do task 11" withdraws the ban on robot 7."""
    text = f"Ban robot {robot} from task {task}. {lead} {cancel}, robot {robot} can do task {task}."
    assert read_message_short(text) == ""


@settings(max_examples=40, deadline=None)
@given(
    ids=st.lists(st.integers(0, 29), min_size=3, max_size=3, unique=True),
    word=st.sampled_from(["are upstream of", "are all upstream of", "are both upstream of"]),
)
def test_tasks_upstream_of_a_task_come_before_it(ids, word):
    """ "Tasks 2 and 4 are (all) upstream of task 10": each before task 10; "downstream" after."""
    a, b, c = ids
    assert read_message_short(f"Tasks {a} and {b} {word} task {c}.") == f"{a}<{c} {b}<{c}"
    down = word.replace("upstream", "downstream")
    assert read_message_short(f"Tasks {a} and {b} {down} task {c}.") == f"{c}<{a} {c}<{b}"


@settings(max_examples=40, deadline=None)
@given(
    ids=st.lists(st.integers(0, 29), min_size=4, max_size=4, unique=True),
    verb=st.sampled_from(["feeds", "unlocks", "precedes"]),
    both=st.sampled_from(["both ", ""]),
    those=st.sampled_from(["both of those", "both of these", "both of them", "both"]),
    sep=st.sampled_from(["; ", ". "]),
)
def test_both_of_those_as_the_subject_of_an_order_are_the_tasks_just_named(
    ids, verb, both, those, sep
):
    """ "Task 3 feeds both task 5 and task 6; both of those feed task 9": a fan-out, then a
    fan-in from the two tasks just named."""
    a, b, c, d = ids
    plain = verb[:-1] if verb != "precedes" else "precede"
    lead = those[0].upper() + those[1:] if sep == ". " else those
    text = f"Task {a} {verb} {both}task {b} and task {c}{sep}{lead} {plain} task {d}."
    assert read_message_short(text) == f"{a}<{b} {a}<{c} {b}<{d} {c}<{d}"


@settings(max_examples=40, deadline=None)
@given(
    ids=st.lists(st.integers(0, 29), min_size=3, max_size=3, unique=True),
    done=st.sampled_from(["must have been completed", "must be done", "has to be finished"]),
    rel=st.sampled_from(["which itself needs", "which in turn needs", "which needs"]),
)
def test_a_relative_clause_after_a_modal_done_is_about_its_task(ids, done, rel):
    """ "Before task 12 can go ahead, task 11 must have been completed, which itself needs task
    10 first": 11 before 12, and 10 before 11 (the task the clause follows)."""
    a, b, c = ids
    text = f"Before task {a} can go ahead, task {b} {done}, {rel} task {c} first."
    assert read_message_short(text) == f"{b}<{a} {c}<{b}"


@settings(max_examples=40, deadline=None)
@given(
    ids=st.lists(st.integers(0, 29), min_size=4, max_size=4, unique=True),
    join=st.sampled_from([", ", "; ", " and ", ", and "]),
    which=st.sampled_from(["first", "second", "last"]),
    lead=st.sampled_from(["correction -", "Sorry,", "Actually", "Correction:"]),
    verb=st.sampled_from(["should be", "should read"]),
)
def test_a_correction_of_one_of_two_precedences_of_a_sentence_replaces_only_that_one(
    ids, join, which, lead, verb
):
    """ "task 10 before task 11, task 11 before task 12. correction - the second one should be
    task 11 before task 14": the first precedence stays, the second is replaced in its place."""
    a, b, c, d = ids
    text = (
        f"Task {a} before task {b}{join}task {b} before task {c}. {lead} the {which} one {verb}"
        f" task {b} before task {d}."
    )
    want = f"{b}<{d} {b}<{c}" if which == "first" else f"{a}<{b} {b}<{d}"
    assert read_message_short(text) == want


@settings(max_examples=40, deadline=None)
@given(
    robots=st.lists(st.integers(0, 11), min_size=3, max_size=3, unique=True),
    depot=st.integers(0, 3),
    task=st.integers(0, 29),
    lead=st.sampled_from(["", "on reflection, ", "Actually, ", "Please "]),
    verb=st.sampled_from(["move", "give", "transfer", "shift"]),
    joined=st.booleans(),
)
def test_moving_a_ban_named_by_its_place_changes_that_bans_robot_only(
    robots, depot, task, lead, verb, joined
):
    """ "move the depot ban to robot 11": the robot of the ban on a depot is replaced in its
    place, in one sentence of two rules or two sentences; the task ban keeps its robot."""
    a, b, c = robots
    first = (
        f"Keep robot {a} out of depot {depot} and robot {b} out of task {task}."
        if joined
        else f"Robot {a} must avoid depot {depot}. Robot {b} must avoid task {task}."
    )
    text = f"{first} {lead}{verb} the depot ban to robot {c}."
    assert read_message_short(text) == f"r{c}!d{depot} r{b}!t{task}"
    task_ban = f"{first} {lead}{verb} the task ban to robot {c}."
    assert read_message_short(task_ban) == f"r{a}!d{depot} r{c}!t{task}"


@settings(max_examples=40, deadline=None)
@given(
    robots=st.lists(st.integers(0, 11), min_size=2, max_size=2, unique=True),
    depots=st.lists(st.integers(0, 3), min_size=2, max_size=2, unique=True),
    fix=st.sampled_from(["no, {x}.", "Sorry, {x}.", "Actually {x}."]),
    both=st.sampled_from(["make that both", "Make it both.", "both, actually", "Oh, both."]),
    robot_fixed=st.booleans(),
)
def test_make_that_both_keeps_the_replaced_ids_beside_the_new_ones(
    robots, depots, fix, both, robot_fixed
):
    """ "Robot 7 shouldn't go to depot 1. No, robot 8. Make that both.": robots 7 and 8 (or, for
    a replaced depot, both depots)."""
    (r, q), (a, b) = robots, depots
    new = f"robot {q}" if robot_fixed else f"depot {b}"
    text = f"Robot {r} shouldn't go to depot {a}. {fix.format(x=new)} {both}"
    want = [f"r{r}!d{a}", f"r{q}!d{a}"] if robot_fixed else [f"r{r}!d{a}", f"r{r}!d{b}"]
    assert read_message_short(text, sort=True) == " ".join(sorted(want))


@settings(max_examples=40, deadline=None)
@given(
    ids=st.lists(st.integers(0, 29), min_size=4, max_size=4, unique=True),
    end=st.sampled_from(["first", "last"]),
    verb=st.sampled_from(["swap", "Swap", "switch", "flip"]),
    tail=st.sampled_from(["", " tasks", " round"]),
)
def test_swapping_the_last_two_of_a_chain_trades_those_tasks_places(ids, end, verb, tail):
    """ "1 before 2 before 3 before 4. swap the last two": the chain reads 1, 2, 4, 3 (the first
    two: 2, 1, 3, 4)."""
    a, b, c, d = ids
    text = f"Task {a} before task {b} before task {c} before task {d}. {verb} the {end} two{tail}."
    want = f"{a}<{b} {b}<{d} {d}<{c}" if end == "last" else f"{b}<{a} {a}<{c} {c}<{d}"
    assert read_message_short(text) == want


@settings(max_examples=40, deadline=None)
@given(
    robots=st.lists(st.integers(0, 11), min_size=2, max_size=2, unique=True),
    tasks=st.lists(st.integers(0, 29), min_size=2, max_size=2, unique=True),
    verb=st.sampled_from(["Swap those two.", "Switch them.", "swap the two"]),
)
def test_swapping_two_bans_trades_their_places_and_withdraws_neither(robots, tasks, verb):
    """ "Robot 7 is not to go to task 20. Robot 8 is not to go to task 21. Swap those two.":
    robot 7 gets task 21 and robot 8 task 20 (a ban has no other way round to turn to)."""
    (r, q), (a, b) = robots, tasks
    text = f"Robot {r} is not to go to task {a}. Robot {q} is not to go to task {b}. {verb}"
    assert read_message_short(text) == f"r{r}!t{b} r{q}!t{a}"


@settings(max_examples=40, deadline=None)
@given(
    robot=st.integers(0, 11),
    place=st.sampled_from(["depot {d}", "task {t}"]),
    d=st.integers(0, 3),
    t=st.integers(0, 29),
    report=st.sampled_from(["had issues at", "got stuck at", "broke down near"]),
    rule=st.sampled_from(
        ["from now on it must not go there", "it must stay away from there", "keep it out of there"]
    ),
)
def test_it_and_there_after_a_semicolon_are_the_robot_and_place_before_it(
    robot, place, d, t, report, rule
):
    """ "Robot 0 had issues at depot 3 last night; from now on it must not go there": robot 0
    must not visit depot 3, as when the two clauses are two sentences."""
    where = place.format(d=d, t=t)
    short = f"r{robot}!" + (f"d{d}" if where.startswith("depot") else f"t{t}")
    assert read_message_short(f"Robot {robot} {report} {where} last night; {rule}.") == short


@settings(max_examples=40, deadline=None)
@given(
    robots=st.lists(st.integers(0, 11), min_size=4, max_size=4, unique=True),
    depot=st.integers(0, 3),
    fine=st.sampled_from(["are fine in", "are allowed in", "may use", "can enter"]),
    sep=st.sampled_from(["; ", ". ", ". But "]),
    nope=st.sampled_from(["are not", "aren't", "are not, though"]),
)
def test_robots_that_are_not_after_a_permission_are_banned_from_its_place(
    robots, depot, fine, sep, nope
):
    """ "Robots 0 and 1 are fine in depot 2; robots 2 and 3 are not": robots 2 and 3 must not
    visit depot 2; robots 0 and 1 get no clause."""
    a, b, c, d = robots
    text = f"Robots {a} and {b} {fine} depot {depot}{sep}robots {c} and {d} {nope}."
    got = read_message_short(text, sort=True)
    assert got == " ".join(sorted([f"r{c}!d{depot}", f"r{d}!d{depot}"]))


@settings(max_examples=40, deadline=None)
@given(
    robots=st.lists(st.integers(0, 11), min_size=4, max_size=4, unique=True),
    depot=st.integers(0, 3),
    may=st.sampled_from(["can enter", "may use", "may go to", "are allowed to visit"]),
    sep=st.sampled_from([". ", ". But "]),
    nope=st.sampled_from(["may not", "can't", "are not"]),
)
def test_an_elliptical_denial_never_bans_the_robots_just_permitted(robots, depot, may, sep, nope):
    """ "Robots 0 and 1 can enter depot 0. Robots 2 and 3 may not.": robots 2 and 3 are banned
    from depot 0 and robots 0 and 1 get no clause (a ban on them would be a wrong hard rule)."""
    a, b, c, d = robots
    text = f"Robots {a} and {b} {may} depot {depot}{sep}robots {c} and {d} {nope}."
    got = read_message_short(text, sort=True)
    assert got == " ".join(sorted([f"r{c}!d{depot}", f"r{d}!d{depot}"]))


@settings(max_examples=40, deadline=None)
@given(
    robots=st.lists(st.integers(0, 11), min_size=2, max_size=2, unique=True),
    depot=st.integers(0, 3),
    sorry=st.sampled_from(["sorry", "oops", "my bad", "Sorry"]),
    dash=st.sampled_from([" - ", " -- ", " \u2013 ", " \u2014 "]),
    bracket=st.booleans(),
    tail=st.sampled_from(["", ", not {r}"]),
)
def test_a_dash_after_an_apology_joins_it_to_the_fix(robots, depot, sorry, dash, bracket, tail):
    """ "robot 20 stays out of depot 4 (sorry - robot 21, not 20)": robot 21 in robot 20's
    place, as with a comma after "sorry"."""
    r, q = robots
    fix = f"{sorry}{dash}robot {q}{tail.format(r=r)}"
    text = f"robot {r} stays out of depot {depot} " + (f"({fix})" if bracket else f". {fix}.")
    assert read_message_short(text) == f"r{q}!d{depot}"


@settings(max_examples=40, deadline=None)
@given(
    ids=st.lists(st.integers(0, 29), min_size=3, max_size=3, unique=True),
    lead=st.sampled_from(["actually", "sorry,", "no,"]),
    noun=st.sampled_from(["", "task "]),
    verb=st.sampled_from(["doesn't matter", "does not matter", "is irrelevant"]),
)
def test_old_ids_that_do_not_matter_after_a_correction_are_the_ones_replaced(ids, lead, noun, verb):
    """ "task 7 before task 8 - actually before task 9, 8 doesn't matter": task 9 in task 8's
    place, as with "..., not 8"."""
    a, b, c = ids
    text = (
        f"pls make sure task {a} is done before task {b} - {lead} before task {c}, {noun}{b} {verb}"
    )
    assert read_message_short(text) == f"{a}<{c}"


@settings(max_examples=40, deadline=None)
@given(
    robots=st.lists(st.integers(0, 11), min_size=2, max_size=2, unique=True),
    tasks=st.lists(st.integers(0, 29), min_size=2, max_size=2, unique=True),
    cue=st.sampled_from(
        ["wrong way round,", "hmm, swap those:", "I had them backwards:", "swap them -"]
    ),
    link=st.sampled_from(["gets", "from", "on"]),
    named=st.booleans(),
)
def test_pairs_after_a_mix_up_give_each_robot_its_place(robots, tasks, cue, link, named):
    """ "robot 12 out of task 30, robot 13 out of task 31. wrong way round, 12 gets 31 and 13
    gets 30": each robot's ban moves to the place given it, in place; a bare number is of the
    kind of the place it replaces."""
    (r, q), (a, b) = robots, tasks
    who = "robot " if named else ""
    text = (
        f"Keep robot {r} away from task {a}. Keep robot {q} away from task {b}. {cue}"
        f" {who}{r} {link} {b} and {who}{q} {link} task {a}"
    )
    assert read_message_short(text) == f"r{r}!t{b} r{q}!t{a}"


@settings(max_examples=40, deadline=None)
@given(
    robot=st.integers(0, 11),
    depots=st.lists(st.integers(0, 3), min_size=2, max_size=2, unique=True),
    words=st.sampled_from(["out of", "away from", "off"]),
    lead=st.sampled_from(["correction:", "sorry,", "Correction -"]),
)
def test_a_verbless_rule_restated_after_a_correction_word_replaces_it(robot, depots, words, lead):
    """ "robot 1 out of depot 0. correction: robot 1 out of depot 3": the corrected ban alone
    (both stayed)."""
    a, b = depots
    text = f"robot {robot} {words} depot {a}. {lead} robot {robot} {words} depot {b}"
    assert read_message_short(text) == f"r{robot}!d{b}"


@settings(max_examples=40, deadline=None)
@given(
    ids=st.lists(st.integers(0, 29), min_size=4, max_size=4, unique=True),
    verb=st.sampled_from(["add", "Add", "put", "append"]),
    end=st.sampled_from(["end", "start", "front", "back"]),
    of=st.sampled_from(["", " of the chain"]),
)
def test_a_task_added_at_an_end_of_a_chain_joins_it_there(ids, verb, end, of):
    """ "Task 1 before task 2 before task 3. add task 4 at the end": 3 before 4 as well ("at the
    start": 4 before 1); the chain stays."""
    a, b, c, d = ids
    text = f"Task {a} before task {b} before task {c}. {verb} task {d} at the {end}{of}."
    new = f"{c}<{d}" if end in ("end", "back") else f"{d}<{a}"
    assert read_message_short(text) == f"{a}<{b} {b}<{c} {new}"


@settings(max_examples=40, deadline=None)
@given(
    robots=st.lists(st.integers(0, 11), min_size=2, max_size=2, unique=True),
    depot=st.integers(0, 3),
    fine=st.sampled_from(["is fine there now", "may go there again", "can go there again"]),
    only=st.sampled_from([", only robot {q}", " - just robot {q}", ", so only robot {q}"]),
)
def test_a_lift_that_names_who_stays_banned_keeps_that_ban(robots, depot, fine, only):
    """ "robots 20 and 21 never go to depot 6. robot 21 is fine there now, only robot 20": the
    lift takes robot 21's ban back and robot 20's stays (both went)."""
    r, q = robots
    first, second = sorted((r, q))
    text = (
        f"robots {first} and {second} never go to depot {depot}. robot {r} {fine}{only.format(q=q)}"
    )
    assert read_message_short(text) == f"r{q}!d{depot}"


@settings(max_examples=40, deadline=None)
@given(
    robots=st.lists(st.integers(0, 11), min_size=2, max_size=2, unique=True),
    depots=st.lists(st.integers(0, 3), min_size=2, max_size=2, unique=True),
    cancel=st.sampled_from(["Strike that", "Scrap that", "Ignore that", "Forget that"]),
    fix=st.sampled_from(
        ["I was thinking of robot {q}", "I meant robot {q}", "depot {b} instead", "it's robot {q}"]
    ),
)
def test_a_withdrawal_of_that_before_the_ids_meant_is_a_correction(robots, depots, cancel, fix):
    """ "Strike that, I was thinking of robot 5", "Scrap that, depot 1 instead": the rule stays,
    with the ids meant in place of the old ones."""
    (r, q), (a, b) = robots, depots
    said = fix.format(q=q, b=b)
    text = f"Robot {r} must not enter depot {a}. {cancel}, {said}."
    want = f"r{r}!d{b}" if said.startswith("depot") else f"r{q}!d{a}"
    assert read_message_short(text) == want


@settings(max_examples=30, deadline=None)
@given(
    robot=st.integers(0, 11),
    task=st.integers(0, 29),
    lead=st.sampled_from(["Update:", "FYI", "Note:"]),
    word=st.sampled_from(["lifted", "revoked", "rescinded", "no longer in force"]),
)
def test_a_ban_said_to_be_lifted_is_withdrawn(robot, task, lead, word):
    """ "Robot 7 can't go to task 10. Update: that ban is lifted.": no clause."""
    text = f"Robot {robot} can't go to task {task}. {lead} that ban is {word}."
    assert read_message_short(text) == ""


@settings(max_examples=30, deadline=None)
@given(
    ids=st.lists(st.integers(0, 29), min_size=3, max_size=3, unique=True),
    lead=st.sampled_from(["Hmm no,", "No,", "Sorry,", "Correction:"]),
)
def test_a_chain_with_then_restated_replaces_the_chain(ids, lead):
    """ "Task 4 then task 6. Hmm no, task 4 then task 7.": 4 before 7 alone (the new task was
    read as ids into the old chain: 4<7 and 7<6)."""
    a, b, c = ids
    assert read_message_short(f"Task {a} then task {b}. {lead} task {a} then task {c}.") == (
        f"{a}<{c}"
    )


@settings(max_examples=30, deadline=None)
@given(
    ids=st.lists(st.integers(0, 29), min_size=3, max_size=3, unique=True),
    word=st.sampled_from(["has priority over", "takes precedence over", "takes priority over"]),
)
def test_a_task_with_priority_over_others_comes_before_them(ids, word):
    """ "Task 5 takes precedence over tasks 6 and 7": 5 before 6 and before 7 (it was read
    backwards)."""
    a, b, c = ids
    assert read_message_short(f"Task {a} {word} tasks {b} and {c}.") == f"{a}<{b} {a}<{c}"


@settings(max_examples=30, deadline=None)
@given(
    robot=st.integers(0, 11),
    depot=st.integers(0, 3),
    that=st.sampled_from(["That's", "It's", "That rule's", "That is"]),
    word=st.sampled_from(["cancelled", "void", "withdrawn", "off"]),
)
def test_thats_cancelled_withdraws_the_rule_just_stated(robot, depot, that, word):
    """ "Robot 4 must avoid depot 1. That's cancelled.": no clause, with or without the
    contraction."""
    assert read_message_short(f"Robot {robot} must avoid depot {depot}. {that} {word}.") == ""


@settings(max_examples=30, deadline=None)
@given(
    robot=st.integers(0, 11),
    depot=st.integers(0, 3),
    hours=st.sampled_from([(9, 11), (2, 5), (13, 17), (8, 12)]),
    lead=st.sampled_from(["Between {a} and {b}", "between {a} and {b},", "Between {a}-{b}"]),
)
def test_a_ban_between_two_hours_is_a_time_window(robot, depot, hours, lead):
    """ "Between 9 and 11 robot 2 must not enter depot 1": a time window, set aside (no hard
    clause), while "robots between 2 and 4" stays a range of robots."""
    a, b = hours
    when = lead.format(a=a, b=b)
    assert read_message_short(f"{when} robot {robot} must not enter depot {depot}.") == ""


@settings(max_examples=30, deadline=None)
@given(
    robot=st.integers(0, 11),
    task=st.integers(0, 29),
    who=st.sampled_from(["We are", "We're", "I'm", "Management is"]),
    verb=st.sampled_from(["considering", "thinking about", "discussing"]),
)
def test_a_ban_under_consideration_is_not_a_rule(robot, task, who, verb):
    """ "We are considering banning robot 3 from task 8": no clause (a plan, not a rule)."""
    assert read_message_short(f"{who} {verb} banning robot {robot} from task {task}.") == ""


@settings(max_examples=40, deadline=None)
@given(
    ids=st.lists(st.integers(0, 29), min_size=3, max_size=3, unique=True),
    verb=st.sampled_from(["leads to", "kicks off", "triggers", "leads on to"]),
)
def test_leads_to_kicks_off_and_triggers_put_their_subject_first(ids, verb):
    """ "Task 20 kicks off task 21 and task 22": 20 before each; "task 1 leads to task 2, which
    leads to task 3": a chain (both were read backwards)."""
    a, b, c = ids
    assert read_message_short(f"Task {a} {verb} task {b} and task {c}.") == f"{a}<{b} {a}<{c}"
    chain = f"Task {a} {verb} task {b}, which {verb} task {c}."
    assert read_message_short(chain) == f"{a}<{b} {b}<{c}"


@settings(max_examples=30, deadline=None)
@given(ids=st.lists(st.integers(0, 29), min_size=4, max_size=4, unique=True))
def test_a_first_step_then_tasks_in_any_order_then_a_last_step(ids):
    """ "Task 2 goes first, then tasks 3 and 4 in any order, then task 5": 2 before 3 and 4,
    each of them before 5, and no order between 3 and 4."""
    a, b, c, d = ids
    text = f"Task {a} goes first, then tasks {b} and {c} in any order, then task {d}."
    assert read_message_short(text) == f"{a}<{b} {a}<{c} {b}<{d} {c}<{d}"


@settings(max_examples=30, deadline=None)
@given(
    robots=st.lists(st.integers(0, 11), min_size=2, max_size=2, unique=True),
    task=st.integers(0, 29),
    duty=st.sampled_from(["on the night rota", "on shift", "on loan", "on standby", "off duty"]),
)
def test_robots_on_a_rota_are_a_state_and_lend_no_ids_to_the_next_ban(robots, task, duty):
    """ "Robots 9 and 10 are on the night rota. Robot 9 must avoid task 17.": robot 9's ban
    alone (robot 10 was banned too, a wrong hard clause)."""
    r, q = robots
    text = f"Robots {r} and {q} are {duty}. Robot {r} must avoid task {task}."
    assert read_message_short(text) == f"r{r}!t{task}"


@settings(max_examples=30, deadline=None)
@given(
    robot=st.integers(0, 11),
    depot=st.integers(0, 3),
    event=st.sampled_from(
        ["until they're tested", "until the new charger is installed", "until it is calibrated"]
    ),
)
def test_a_ban_until_a_test_or_an_installation_is_a_time_window(robot, depot, event):
    """ "Robot 1 should not use depot 0 until they're tested": a window, set aside (it was a
    hard clause for all time)."""
    assert read_message_short(f"Robot {robot} should not use depot {depot} {event}.") == ""


@settings(max_examples=30, deadline=None)
@given(
    depot=st.integers(0, 3),
    parity=st.sampled_from(["even", "odd"]),
    form=st.sampled_from(
        [
            "All robots except the {p} ones",
            "Every robot other than the {p} robots",
            "The {q} robots",
        ]
    ),
)
def test_robots_named_by_parity_are_the_robots_of_that_parity(depot, parity, form):
    """ "All robots except the even ones must avoid depot 1": the odd robots of the environment
    (every robot was banned, the even ones wrongly)."""
    other = "odd" if parity == "even" else "even"
    text = form.format(p=parity, q=other) + f" must avoid depot {depot}."
    start = 1 if parity == "even" else 0  # the robots kept are of the other parity
    want = " ".join(f"r{i}!d{depot}" for i in range(start, 12, 2))
    assert read_message_short(text) == want


@settings(max_examples=30, deadline=None)
@given(
    robot=st.integers(0, 11),
    task=st.integers(0, 29),
    said=st.sampled_from(
        [
            "Oops wrong chat, disregard.",
            "Previous message void.",
            "The last rule is void.",
            "That was a joke.",
            "The rule I sent about robot {r} is wrong, please delete.",
            "The robot {r} thing was just a test.",
        ]
    ),
)
def test_a_rule_said_to_be_void_a_joke_or_sent_to_the_wrong_chat_is_withdrawn(robot, task, said):
    """ "Robot 3 must avoid depot 1. Oops wrong chat, disregard.": no clause; likewise "previous
    message void", "the rule I sent about robot 3 is wrong, please delete"."""
    text = f"Robot {robot} must avoid task {task}. {said.format(r=robot)}"
    assert read_message_short(text) == ""


@settings(max_examples=30, deadline=None)
@given(
    robots=st.lists(st.integers(0, 11), min_size=2, max_size=2, unique=True),
    depots=st.lists(st.integers(0, 3), min_size=2, max_size=2, unique=True),
    end=st.sampled_from(["first", "last"]),
    drop=st.sampled_from(["drop the others", "delete the rest", "and scrap the other ones"]),
)
def test_keep_the_first_rule_drop_the_others_keeps_that_rule_alone(robots, depots, end, drop):
    """ "Keep the first rule, drop the others.": the first rule alone (all stayed)."""
    (r, q), (a, b) = robots, depots
    text = (
        f"Robot {r} must avoid depot {a}. Robot {q} must avoid depot {b}. Keep the {end} rule,"
        f" {drop}."
    )
    assert read_message_short(text) == (f"r{r}!d{a}" if end == "first" else f"r{q}!d{b}")


@settings(max_examples=30, deadline=None)
@given(
    robots=st.lists(st.integers(0, 11), min_size=2, max_size=2, unique=True),
    task=st.integers(0, 29),
    arrow=st.sampled_from(["->", "=>", "\u2192"]),
)
def test_a_bare_arrow_after_a_robot_rule_replaces_the_robot(robots, task, arrow):
    """ "Robot 10 must avoid task 4. 10 -> 11.": robot 11 in robot 10's place (it read as the
    order 10 before 11 beside robot 10's ban); between tasks the arrow stays an order."""
    r, q = robots
    assume(task not in robots)  # the number names the robot alone
    assert read_message_short(f"Robot {r} must avoid task {task}. {r} {arrow} {q}.") == (
        f"r{q}!t{task}"
    )
    a, b = sorted(robots)
    assert read_message_short(f"Task {a} before task {b}. {b} {arrow} {b + 1}.") == (
        f"{a}<{b} {b}<{b + 1}"
    )


@settings(max_examples=30, deadline=None)
@given(
    robot=st.integers(0, 11),
    tasks=st.lists(st.integers(0, 29), min_size=2, max_size=2, unique=True),
    kind=st.sampled_from(["ban from", "rule for", "ban on"]),
)
def test_make_that_a_ban_from_names_the_new_place(robot, tasks, kind):
    """ "Robot 4 is banned from task 6. Make that a ban from task 7 instead.": task 7 in task
    6's place (no clause before)."""
    a, b = tasks
    text = f"Robot {robot} is banned from task {a}. Make that a {kind} task {b} instead."
    assert read_message_short(text) == f"r{robot}!t{b}"


@settings(max_examples=30, deadline=None)
@given(
    robot=st.integers(0, 11),
    depots=st.lists(st.integers(0, 3), min_size=2, max_size=2, unique=True),
    said=st.sampled_from(
        [
            "Hmm, I think I meant depot {b} there.",
            "Depot {a} was a typo, should read depot {b}.",
            "Depot {a} was wrong, it should be depot {b}.",
        ]
    ),
)
def test_more_ways_to_give_the_place_meant(robot, depots, said):
    """ "Depot 3 was a typo, should read depot 2", "I think I meant depot 2 there": depot 2 in
    depot 3's place (both stayed, or the rule was unchanged)."""
    a, b = depots
    text = f"Robot {robot} must avoid depot {a}. {said.format(a=a, b=b)}"
    assert read_message_short(text) == f"r{robot}!d{b}"


@settings(max_examples=30, deadline=None)
@given(
    robots=st.lists(st.integers(0, 11), min_size=3, max_size=3, unique=True),
    depot=st.integers(0, 3),
    said=st.sampled_from(
        ["The second was meant to be robot {c}.", "The second should be robot {c}."]
    ),
)
def test_the_second_was_meant_to_be_names_the_rule_it_corrects(robots, depot, said):
    """ "Robot 5 ... Robot 6 ... The second was meant to be robot 7.": robot 7 in the second
    rule, the first unchanged."""
    a, b, c = robots
    text = f"Robot {a} must avoid depot {depot}. Robot {b} must avoid depot {depot}. "
    text += said.format(c=c)
    assert read_message_short(text) == f"r{a}!d{depot} r{c}!d{depot}"


@settings(max_examples=30, deadline=None)
@given(
    ids=st.lists(st.integers(0, 29), min_size=2, max_size=2, unique=True),
    er=st.sampled_from(["Er,", "Um,", "Hmm,", "Wait,"]),
    word=st.sampled_from(["before", "after"]),
)
def test_an_order_word_after_a_hesitation_turns_the_order(ids, er, word):
    """ "Task 7 after task 6. Er, before.": the order turned round (7 before 6)."""
    a, b = ids
    other = "after" if word == "before" else "before"
    text = f"Task {a} {other} task {b}. {er} {word}."
    assert read_message_short(text) == (f"{a}<{b}" if word == "before" else f"{b}<{a}")


@settings(max_examples=20, deadline=None)
@given(robot=st.integers(0, 11), depot=st.integers(0, 3))
def test_ignore_then_an_apology_withdraws(robot, depot):
    """ "Robot 3 must never enter depot 2. Ignore, my mistake.": no clause."""
    assert (
        read_message_short(f"Robot {robot} must never enter depot {depot}. Ignore, my mistake.")
        == ""
    )


@settings(max_examples=30, deadline=None)
@given(
    robot=st.integers(0, 11),
    depot=st.integers(0, 3),
    counts=st.lists(st.integers(1, 29), min_size=2, max_size=2, unique=True),
    noun=st.sampled_from(["operators", "shifts", "trucks", "pallets"]),
    of=st.sampled_from(["of", "out of", "of the"]),
)
def test_a_count_of_other_things_names_no_task(robot, depot, counts, noun, of):
    """ "Quick survey: 3 of 5 operators want robot 2 kept out of depot 1. So from now on robot 2
    must not enter depot 1.": the ban alone (3 before 5 was read from the count)."""
    a, b = counts
    text = (
        f"Quick survey: {a} {of} {b} {noun} want robot {robot} kept out of depot {depot}. So from"
        f" now on robot {robot} must not enter depot {depot}."
    )
    assert read_message_short(text) == f"r{robot}!d{depot}"


@pytest.mark.parametrize(
    "text",
    [
        "We swapped robot 2 and robot 3 between depots 0 and 1 yesterday.",
        "Robot 6 moved robot 7's load to depot 2 last night.",
        "Robot 1 could do with a rest from task 6.",
        "Task 9 ran after task 8 as planned.",
        "Task 4 finished before task 5 as expected.",
        "Can we get robot 0 to skip task 1 tonight?",
        "Could we have robot 3 avoid depot 2?",
    ],
)
def test_reports_wishes_and_proposals_give_no_clause(text):
    """A report of what was done ("we swapped ... yesterday", "ran after task 8 as planned"), a
    wish ("could do with a rest from") or a proposal put as a question ("can we get robot 0 to
    ...?") states no hard rule: no clause (each gave one)."""
    assert read_message_short(text) == ""


@settings(max_examples=30, deadline=None)
@given(
    ids=st.lists(st.integers(0, 29), min_size=3, max_size=3, unique=True),
    last=st.sampled_from(["Finally,", "Lastly,", "Last of all,", "And finally"]),
)
def test_finally_goes_on_from_the_step_before(ids, last):
    """ "First task 20. Next, task 21. Finally, task 22.": a chain of three (the last step was
    lost)."""
    a, b, c = ids
    text = f"First task {a}. Next, task {b}. {last} task {c}."
    assert read_message_short(text) == f"{a}<{b} {b}<{c}"


@settings(max_examples=30, deadline=None)
@given(
    robots=st.lists(st.integers(0, 11), min_size=3, max_size=3, unique=True),
    depots=st.lists(st.integers(0, 3), min_size=2, max_size=2, unique=True),
    said=st.sampled_from(
        [
            "The depot {a} ban is lifted.",
            "The ban on depot {a} has been lifted.",
            "The depot {a} ban is lifted now.",
        ]
    ),
)
def test_a_ban_lifted_by_its_place_lifts_every_robots_ban_there(robots, depots, said):
    """ "Robots 3 and 4 must avoid depot 1. Robot 5 must avoid depot 2. The ban on depot 1 has
    been lifted.": robot 5's ban alone stays."""
    (r, q, p), (a, b) = robots, depots
    text = f"Robots {r} and {q} must avoid depot {a}. Robot {p} must avoid depot {b}. "
    assert read_message_short(text + said.format(a=a)) == f"r{p}!d{b}"


@settings(max_examples=30, deadline=None)
@given(
    ids=st.lists(st.integers(0, 29), min_size=4, max_size=4, unique=True),
    named=st.sampled_from(["the {b}-before-{c} rule", "the task {b} before task {c} one"]),
    fix=st.sampled_from(["it's", "should be", "make it"]),
)
def test_a_precedence_named_by_its_tasks_and_said_wrong_is_replaced_in_place(ids, named, fix):
    """ "task 2 before task 3, task 3 before task 5. And the 3-before-5 rule is wrong, it's 3
    before 6": 3 before 6 in 3 before 5's place (both stayed)."""
    a, b, c, d = ids
    text = (
        f"Task {a} before task {b}, task {b} before task {c}. And {named.format(b=b, c=c)} is"
        f" wrong, {fix} {b} before {d}."
    )
    assert read_message_short(text) == f"{a}<{b} {b}<{d}"


@settings(max_examples=30, deadline=None)
@given(
    robot=st.integers(0, 11),
    depot=st.integers(0, 3),
    only=st.sampled_from(
        [
            "may only use",
            "can only enter",
            "is only allowed in",
            "is allowed only in",
            "can only visit",
        ]
    ),
)
def test_a_robot_allowed_one_depot_only_is_banned_from_the_others(robot, depot, only):
    """ "Robot 7 can only enter depot 1.": robot 7 must avoid every other depot (the one depot
    it may use was banned, or nothing was)."""
    want = " ".join(f"r{robot}!d{d}" for d in range(4) if d != depot)
    assert read_message_short(f"Robot {robot} {only} depot {depot}.") == want


@settings(max_examples=30, deadline=None)
@given(
    robots=st.lists(st.integers(0, 11), min_size=2, max_size=2, unique=True),
    task=st.integers(0, 29),
    only=st.sampled_from(["may only visit", "can only do"]),
)
def test_robots_allowed_one_task_of_many_get_no_clause(robots, task, only):
    """ "Robots 2 and 3 may only visit task 4." in an environment of 30 tasks: too many others to
    ban well, so no clause (the one task they may visit was banned)."""
    r, q = robots
    assert read_message_short(f"Robots {r} and {q} {only} task {task}.") == ""


@settings(max_examples=30, deadline=None)
@given(
    robot=st.integers(0, 11),
    depot=st.integers(0, 3),
    task=st.integers(0, 29),
    when=st.sampled_from(
        ["only after task {t}", "only when task {t} is done", "only once task {t} is finished"]
    ),
)
def test_a_permission_only_after_a_task_is_no_hard_rule(robot, depot, task, when):
    """ "Robot 4 may use depot 1 only after task 3.": a condition on the robot, set aside (robot 4
    was banned from task 3)."""
    text = f"Robot {robot} may use depot {depot} {when.format(t=task)}."
    assert read_message_short(text) == ""


_THREE_RULES = (
    "Robot {a} must avoid depot {d}. Task {s} before task {t}. Robot {b} must avoid task {u}."
)


@settings(max_examples=30, deadline=None)
@given(
    robots=st.lists(st.integers(0, 11), min_size=3, max_size=3, unique=True),
    depot=st.integers(0, 3),
    tasks=st.lists(st.integers(0, 29), min_size=4, max_size=4, unique=True),
)
def test_a_correction_aimed_by_the_kind_of_rule_edits_that_rule(robots, depot, tasks):
    """After a depot ban, a precedence and a task ban: "add robot 8 to the depot ban" widens the
    depot ban, "also robot 8 for the task one" the task ban ("task one" is no task 1), "the task
    9 ban is for robot 7" and "the depot rule should be robot 5" replace those rules' robots, and
    "in the order, make it task 5" the precedence's task (each edited the latest rule, or none)."""
    a, b, c = robots
    s, t, u, v = tasks
    first = _THREE_RULES.format(a=a, b=b, d=depot, s=s, t=t, u=u)
    rules = [f"r{a}!d{depot}", f"{s}<{t}", f"r{b}!t{u}"]
    cases = {
        f"Add robot {c} to the depot ban.": [f"r{a}!d{depot}", f"r{c}!d{depot}", *rules[1:]],
        f"Also robot {c} for the task one.": [*rules, f"r{c}!t{u}"],
        f"The task {u} ban is for robot {c}.": [*rules[:2], f"r{c}!t{u}"],
        f"The depot rule should be robot {c}.": [f"r{c}!d{depot}", *rules[1:]],
        f"In the order, make it task {v}.": [rules[0], f"{s}<{v}", rules[2]],
    }
    for said, want in cases.items():
        assert read_message_short(f"{first} {said}", sort=True) == " ".join(sorted(want)), said


@settings(max_examples=30, deadline=None)
@given(
    robot=st.integers(0, 11),
    depot=st.integers(0, 3),
    verb=st.sampled_from(["is to stay clear of it", "must keep off it", "should stay clear of it"]),
    sep=st.sampled_from(["; ", ". "]),
)
def test_clear_of_it_and_off_it_point_back_at_the_place(robot, depot, verb, sep):
    """ "Depot 1 floor is being redone; robot 5 is to stay clear of it.": robot 5 must avoid
    depot 1 (no clause)."""
    text = f"Depot {depot} floor is being redone{sep}robot {robot} {verb}."
    assert read_message_short(text) == f"r{robot}!d{depot}"


@settings(max_examples=30, deadline=None)
@given(
    robots=st.lists(st.integers(0, 11), min_size=2, max_size=2, unique=True),
    depot=st.integers(0, 3),
    form=st.sampled_from(
        [
            "Keep robot {r}, not robot {q}, out of depot {d}.",
            "Ban robot {r}, not robot {q}, from depot {d}.",
            "Keep robot {r} (not robot {q}) away from depot {d}.",
            "Robot {q} er {r} must avoid depot {d}.",
            "Robot {q}, um, {r} must avoid depot {d}.",
        ]
    ),
)
def test_a_robot_corrected_in_passing_is_not_banned(robots, depot, form):
    """ "Keep robot 3, not robot 2, out of depot 1", "Robot 3 er 4 must avoid depot 1": the
    robot meant alone is banned (the one corrected away was banned too)."""
    r, q = robots
    assert read_message_short(form.format(r=r, q=q, d=depot)) == f"r{r}!d{depot}"


@settings(max_examples=30, deadline=None)
@given(
    robot=st.integers(0, 11),
    depots=st.lists(st.integers(0, 3), min_size=2, max_size=2, unique=True),
    only=st.sampled_from(["Only {b}.", "{b} only.", "Depot {b} only.", "Just {b}."]),
)
def test_only_one_bare_id_after_a_list_keeps_that_id_alone(robot, depots, only):
    """ "Robot 3 must avoid depots 1 and 2. Only 2.": depot 2 alone ("only 2" gave task 2 too, a
    wrong clause; "2 only" nothing)."""
    a, b = sorted(depots)
    text = f"Robot {robot} must avoid depots {a} and {b}. {only.format(b=b)}"
    assert read_message_short(text) == f"r{robot}!d{b}"


@settings(max_examples=30, deadline=None)
@given(
    robots=st.lists(st.integers(0, 11), min_size=2, max_size=2, unique=True),
    depots=st.lists(st.integers(0, 3), min_size=2, max_size=2, unique=True),
    lead=st.sampled_from(["", "Brief: ", "Rules: "]),
    mark=st.sampled_from(["1) ", "2. ", ""]),
)
def test_robots_then_a_dash_and_no_place_is_a_ban_not_a_correction(robots, depots, lead, mark):
    """ "1) robot 3 - no depot 1.": robot 3 must avoid depot 1 ("no depot 1" after the dash was
    read as a correction of nothing)."""
    (r, q), (a, b) = robots, depots
    text = f"{lead}{mark}robot {r} - no depot {a}."
    assert read_message_short(text) == f"r{r}!d{a}"
    after = f"Robot {q} must avoid depot {b}. Robot {r} - no depot {a}."
    assert read_message_short(after) == f"r{q}!d{b} r{r}!d{a}"


@pytest.mark.parametrize(
    "text",
    [
        "Someone suggested banning robot 7 from task 5 but we decided against it.",
        "Lee proposed keeping robot 2 out of depot 1.",
        "Until maintenance checks it, robot 4 must stay out of depot 3.",
        "Robot 4 must stay out of depot 3 until the supervisor signs off.",
    ],
)
def test_suggestions_and_bans_until_a_check_give_no_clause(text):
    """A suggestion reported ("someone suggested banning ...", "Lee proposed ...") is no rule,
    and a ban until someone checks or signs off lasts until an event: no clause (each gave
    one)."""
    assert read_message_short(text) == ""


@settings(max_examples=30, deadline=None)
@given(
    robot=st.integers(0, 11),
    tasks=st.lists(st.integers(0, 29), min_size=2, max_size=2, unique=True),
    fix=st.sampled_from(
        [
            "The {a} should be {b}.",
            "Change that {a} to a {b}.",
            "Make the {a} a {b}.",
            "It's {b}, not {a}.",
        ]
    ),
)
def test_a_bare_fix_with_words_around_it_replaces_the_number(robot, tasks, fix):
    """ "Robot 5 must avoid task 12. Make the 12 a 13.": task 13 in task 12's place ("the 8
    should be 9" gave the order 9<8 beside the old rule, "make the 12 a 13" 13<12)."""
    a, b = tasks
    assume(robot not in tasks)  # the number names the task alone
    text = f"Robot {robot} must avoid task {a}. {fix.format(a=a, b=b)}"
    assert read_message_short(text) == f"r{robot}!t{b}"
    assert read_message_short(f"Robot {robot} must avoid task {a} - {b} I mean.") == (
        f"r{robot}!t{b}"
    )
