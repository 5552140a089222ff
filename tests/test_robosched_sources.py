"""robosched.sources: where the instances of run and render come from, and its errors."""

from __future__ import annotations

import dataclasses

import pytest

from robosched.errors import SourceError
from robosched.sources import load_source


@pytest.mark.parametrize(
    ("options", "message"),
    [
        ({}, "say where the instances come from: --tier N, --instance FILE, "),
        ({"limit": 0}, "say where the instances come from"),
        ({"tier": 1, "instance": "a.json"}, "give one of --tier, --instance and --benchmark"),
        ({"tier": 2, "stress": True}, "--stress is the tier-4 stress test; drop --tier"),
        ({"instance": "a.json", "stress": True}, "--stress applies to --tier; an instance file"),
        ({"benchmark": "b.json", "stress": True}, "--stress applies to --tier"),
        ({"tier": 1, "limit": 0}, "--instances must be at least 1"),
    ],
)
def test_options_that_name_no_source_or_conflict_are_refused(options, message):
    """Each bad combination of options is a SourceError whose message names the options."""
    with pytest.raises(SourceError) as err:
        load_source(**options)
    assert str(err.value).startswith(message)


def test_a_tier_source_with_a_spec_labels_every_clause(tmp_path):
    """A tier's own clauses are labelled by position, a spec's by its entries' names; a tier may
    be given as a number or as the command line's string."""
    spec = tmp_path / "rules.ltl"
    spec.write_text("keep_out: G !visit(r2, n4)\n")
    source = load_source(tier=1, ltl=True, spec=str(spec), limit=2)
    assert load_source(tier="1", ltl=True, spec=str(spec), limit=2) == source
    assert len(source.instances) == 2
    assert source.label == (
        f"tier 1 (D=3, species=3, robots=9, T=15), LTL 2 safety + 2 sequential + spec {spec}"
    )
    own = ("clauses[0]", "clauses[1]", "clauses[2]", "clauses[3]")
    assert source.clause_labels == ((*own, "keep_out"), (*own, "keep_out"))
    with pytest.raises(dataclasses.FrozenInstanceError):
        source.label = "other"  # type: ignore[misc]


def test_a_spec_clause_that_does_not_fit_names_its_entry(tmp_path):
    """A spec entry naming a robot the instances lack is reported with its file, line and name."""
    spec = tmp_path / "bad.ltl"
    spec.write_text("ok: G !visit(r1, n4)\nbad: G !visit(r99, n4)\n")
    with pytest.raises(SourceError, match=r"bad\.ltl:2: bad: does not fit instance seed \d+: "):
        load_source(tier=1, spec=str(spec), limit=1)
