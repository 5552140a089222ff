"""The helpers of benchmarks/nl2ltl_draws.py (missed rules, the interval of a rate) and of
benchmarks/nl2ltl_referee.py (the rule baseline's prior)."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

pytest.importorskip("scipy")
_PATH = Path(__file__).resolve().parents[1] / "benchmarks" / "nl2ltl_draws.py"


def _load(name: str):
    """A script of benchmarks/ as a module; its folder on the path, as when it runs."""
    if str(_PATH.parent) not in sys.path:
        sys.path.insert(0, str(_PATH.parent))
    spec = importlib.util.spec_from_file_location(name, _PATH.with_name(f"{name}.py"))
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


draws = _load("nl2ltl_draws")
referee = _load("nl2ltl_referee")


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


def test_the_baselines_prior_leaves_the_tagger_alone_at_delta_0_and_decides_at_a_large_delta():
    import numpy as np

    from nl2ltl.tagging import LABELS, tokenize
    from nl2ltl.translate import get_translator

    tagger = get_translator("default").tagger
    # a held-out phrasing the baseline reads as a ban: robot 12 may not visit warehouse 0
    text = "Treat warehouse 0 as no-go for robot 12."
    tokens = tokenize(text)
    prior = referee.Prior(tagger)
    base = np.asarray(tagger.log_probs(tokens, text))
    np.testing.assert_allclose(prior.log_probs(tokens, text), base, atol=1e-5)
    prior.delta = 50.0
    shifted = prior.log_probs(tokens, text)
    assert np.allclose(np.exp(shifted).sum(axis=1), 1.0, atol=1e-5)
    place, robot = (LABELS[j].split("-")[1] for j in shifted.argmax(axis=1))
    assert place in {"task", "depot", "node"} and robot == "robot"


def test_a_referee_answer_misses_a_rule_when_a_reference_clause_is_absent():
    rule = '[{"predecessor_task_id":1,"successor_task_id":2,"type":"sequential"}]'
    assert referee.missed(rule, None)
    assert referee.missed(rule, "[]")
    assert not referee.missed(rule, rule)


def test_the_gru_benchmark_compares_two_checkouts_on_the_same_commands(capsys):
    """Against this checkout's own model.py, the two networks give the same scores."""
    gru = _load("nl2ltl_gru")
    model = Path(__file__).resolve().parents[1] / "nl2ltl" / "model.py"
    assert gru.main(["--against", str(model), "--rows", "5", "--rounds", "1"]) == 0
    out = capsys.readouterr().out
    assert "this checkout / other:" in out
    assert "largest difference of a log-probability: 0.00e+00" in out
