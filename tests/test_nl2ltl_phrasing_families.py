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
