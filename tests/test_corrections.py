"""Reading a statement as a correction or withdrawal of an earlier one, and rewriting ids."""

from __future__ import annotations

import pytest

from nl2ltl.corrections import narrow_ids, parse_directive, replace_ids, widen_ids, write_mention


@pytest.mark.parametrize(
    ("text", "kind"),
    [
        ("- no, depot 3.", "replace"),
        ("Make that robot 11.", "replace"),
        ("Sorry, I meant depot 3, not depot 2.", "replace"),
        ("No, not depot 2 but depot 3.", "replace"),
        ("Actually only robots 1 and 2.", "replace"),
        ("No wait, not robot 4.", "narrow"),
        ("Not robot 4.", "narrow"),
        ("Robot 5 too.", "widen"),
        ("Add depot 2 to that.", "widen"),
        ("Same for unit 7.", "widen"),  # the rule before it, for unit 7 too
        ("Correction: robot 4 must avoid depot 3.", "restate"),
        ("No, task 6 before task 5.", "restate"),
        ("I had them backwards.", "reverse"),
        ("Sorry, other way round.", "reverse"),
        ("Scratch that.", "cancel"),
        ("Delete the last rule.", "cancel"),
        ("Disregard my note on robot 4.", "cancel"),
        ("Never mind the depot ban.", "cancel"),
        ("Forget everything about robot 4.", "cancel"),
        ("The depot 3 ban no longer applies.", "cancel"),
    ],
)
def test_each_kind_of_correction_is_recognised(text, kind):
    """Replacements, narrowings, widenings, restatements, reversals and withdrawals."""
    d = parse_directive(text)
    assert d is not None and d.kind == kind


@pytest.mark.parametrize(
    "text",
    [
        "Robot 5 must avoid depot 2.",
        "Actually, robot 5 must avoid depot 2 too.",  # a discourse word before a whole rule
        "Sorry, robot 9 must also keep out of task 4.",
        "No robot may enter depot 2.",
        "No entry to depot 2 for robot 3.",
        "Ignore task 5.",  # names a task, not a rule
        "Forget about sending robot 3 to depot 2.",
        "Drop robot 3 from task 5.",
        "Do tasks 3, 2 and 1 in reverse order.",
        "The same goes for task 6.",  # an order of its own, for the translator
        "Task 3 before task 4 too.",
        "Robot 2 is no longer banned from depot 1.",
    ],
)
def test_rules_and_follow_ups_are_not_corrections(text):
    """Whole rules after "actually" or "sorry", bans that start with "no", imperatives that name
    ids and follow-ups the translator reads are not directives."""
    assert parse_directive(text) is None


def test_a_cancel_says_which_statements_it_names():
    """A cancel carries the ids, the kind of place and of rule it names, and whether it takes
    every match or the first."""
    d = parse_directive("Forget everything about robot 4.")
    assert d.every and [(m.kind, m.ids) for m in d.new] == [("robot", (4,))]
    d = parse_directive("Never mind the depot ban.")
    assert (d.family, d.place_kinds, d.every) == ("safety", ("depot",), False)
    assert parse_directive("Never mind the ordering.").family == "sequential"
    assert parse_directive("Delete the first rule.").first


def test_replacing_ids_puts_the_new_ones_in_the_right_mention():
    """The last mention of the same kind is replaced, or the one holding the old ids; robots
    replace robots and any place replaces a place."""
    d = parse_directive("No, depot 3.")
    assert replace_ids("Robot 6 must stay out of depot 2.", d.new, d.body) == (
        "Robot 6 must stay out of depot 3."
    )
    d = parse_directive("Sorry, I meant depot 3, not depot 2.")
    assert replace_ids("Robot 6 must avoid depot 2 and depot 5.", d.new, d.body, d.old) == (
        "Robot 6 must avoid depot 3 and depot 5."
    )
    d = parse_directive("No, robot 11, not robot 10.")
    assert replace_ids("Robots 3 and 10 must avoid depot 1.", d.new, d.body, d.old) == (
        "robots 3 and 11 must avoid depot 1."
    )
    d = parse_directive("Make that task 7.")
    assert replace_ids("Robot 8 must stay out of depot 1.", d.new, d.body) == (
        "Robot 8 must stay out of task 7."
    )
    robot = parse_directive("Make that robot 2.").new
    assert replace_ids("Task 4 before task 5.", robot, "make that robot 2.") is None


def test_narrowing_and_widening_rewrite_the_list():
    """Ids go out of or into the mention of their kind; a mention left empty withdraws."""
    gone = parse_directive("Not robot 4.").new
    assert narrow_ids("Robots 3 and 4 must avoid depot 1.", gone) == "robot 3 must avoid depot 1."
    assert narrow_ids("Robot 4 must avoid depot 1.", gone) == ""
    assert narrow_ids("Task 4 before task 5.", gone) is None
    more = parse_directive("Robot 5 too.").new
    assert widen_ids("Robot 3 must avoid depot 1.", more) == "robots 3 and 5 must avoid depot 1."
    assert widen_ids("Task 4 before task 5.", more) is None
    assert write_mention("depot", (0, 1, 2)) == "depots 0, 1 and 2"
