"""Phrasing families of orders, corrections and withdrawals, through the shipped translator:
each test states the reading it checks, for any ids the phrasing takes. The messages are not
those of the development sets (``nl2ltl/data/operator_dev*.jsonl``)."""

from __future__ import annotations

from hypothesis import given, settings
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
    text = f"keep robot {r} off task {a}. keep robot {q} off task {b}. {lead} robot {r} off task {c} {instead} {a}"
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
