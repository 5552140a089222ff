"""Ranges of ids written out as lists before tagging (nl2ltl.ranges)."""

from __future__ import annotations

import re

from hypothesis import given
from hypothesis import strategies as st

from nl2ltl import translate
from nl2ltl.ranges import MAX_RANGE, write_out_ranges

_NOUNS = st.sampled_from(["robots", "Robots", "tasks", "jobs", "depots", "AGVs", "hubs"])
_TO = st.sampled_from([" to ", " through ", " thru ", "-", " - ", "–"])


@given(noun=_NOUNS, to=_TO, a=st.integers(0, 200), n=st.integers(1, MAX_RANGE - 1))
def test_a_range_after_a_plural_noun_becomes_the_list_of_its_ids(noun, to, a, n):
    out = write_out_ranges(f"Keep {noun} {a}{to}{a + n} out.")
    assert out.startswith(f"Keep {noun} ") and out.endswith(" out.")
    assert [int(x) for x in re.findall(r"\d+", out)] == list(range(a, a + n + 1))
    assert write_out_ranges(out) == out  # a written-out list is left alone


@given(letter=st.sampled_from("RTDrtd"), to=_TO, a=st.integers(0, 99), n=st.integers(1, 5))
def test_a_range_between_two_prefixed_ids_becomes_the_list_of_its_ids(letter, to, a, n):
    out = write_out_ranges(f"{letter}{a}{to}{letter}{a + n} first.")
    assert (
        out == ", ".join(f"{letter}{i}" for i in range(a, a + n)) + f" and {letter}{a + n} first."
    )


def test_quantities_times_reversed_and_overlong_spans_are_left_alone():
    for text in (
        "tasks 3-4 hours late",
        "robots 2 to 5 pallets",
        "the shift runs 14:00-15:00",
        "robots 5 to 3",
        f"robots 1 to {MAX_RANGE + 1}",
        "send robots 3 to task 5",
        "T4-5",
    ):
        assert write_out_ranges(text) == text


def test_the_shipped_translator_expands_a_range_of_robots():
    """A row of the operator development set that no span model could represent before."""
    got = translate(
        "Robots 9 to 12 are barred from T14 and T15.", num_agents=20, num_tasks=30, num_depots=5
    )
    pairs = [(c["agent_id"], c["node_id"]) for c in got]
    assert pairs == [(r, n) for r in (9, 10, 11, 12) for n in (19, 20)]
