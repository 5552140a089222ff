"""The helpers of benchmarks/nl2ltl_draws.py: missed rules and the interval of a rate."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

pytest.importorskip("scipy")
_PATH = Path(__file__).resolve().parents[1] / "benchmarks" / "nl2ltl_draws.py"
_SPEC = importlib.util.spec_from_file_location("nl2ltl_draws", _PATH)
assert _SPEC is not None and _SPEC.loader is not None
draws = importlib.util.module_from_spec(_SPEC)
_SPEC.loader.exec_module(draws)


@settings(deadline=None)  # the first call imports scipy.stats
@given(st.integers(1, 50_000).flatmap(lambda n: st.tuples(st.integers(0, n), st.just(n))))
def test_the_interval_holds_the_observed_rate_and_lies_in_0_1(case):
    k, n = case
    low, high = draws.interval(k, n)
    assert 0.0 <= low <= k / n <= high <= 1.0


def test_the_interval_narrows_with_more_rows():
    assert draws.interval(1990, 2000)[0] < draws.interval(19900, 20000)[0] < 0.995


def test_a_missed_rule_is_a_reference_clause_absent_from_the_prediction():
    rule = {"type": "sequential", "predecessor_task_id": 1, "successor_task_id": 2}
    flipped = {"type": "sequential", "predecessor_task_id": 2, "successor_task_id": 1}
    extra = {"type": "safety", "agent_id": 1, "node_id": 3}
    assert draws.missed_rule({"expected": [rule], "predicted": [flipped]})  # reversed
    assert draws.missed_rule({"expected": [rule], "predicted": None})  # no answer
    assert not draws.missed_rule({"expected": [rule], "predicted": [extra, rule]})  # spurious
