"""The development sets of operator messages for the message reading (``operator_dev*.jsonl``):
well-formed rows, answers inside their environments, no message twice across the sets, and
the kinds they were written for."""

from __future__ import annotations

import json
from collections import Counter
from pathlib import Path

import pytest

import nl2ltl
from nl2ltl.schema import SYSTEM_PROMPT, canonical_json, check_clauses, parse_user_message

DATA = Path(nl2ltl.__file__).parent / "data"
#: Every development set, in the order they were written.
SETS = sorted(
    (p.name for p in DATA.glob("operator_dev*.jsonl")),
    key=lambda name: int(name.removeprefix("operator_dev").removesuffix(".jsonl") or 1),
)
KINDS = {
    "corrections",
    "long mixed",
    "ranges",
    "chains",
    "not a rule",
    "briefing",
    "unusual phrasing",
    "noise",
}
#: The five kinds the first set was written for.
FIRST_KINDS = {"corrections", "long mixed", "ranges", "chains", "not a rule"}
KEYS = (["type", "agent_id", "node_id"], ["type", "predecessor_task_id", "successor_task_id"])


def _rows(name: str) -> list[dict]:
    return [json.loads(line) for line in (DATA / name).read_text(encoding="utf-8").splitlines()]


@pytest.mark.parametrize("name", SETS)
def test_every_answer_is_valid_in_its_environment(name):
    for i, row in enumerate(_rows(name), 1):
        assert set(row) == {"messages", "source", "kind"} and row["kind"] in KINDS, i
        system, user, assistant = row["messages"]
        assert system["content"] == SYSTEM_PROMPT, i
        _text, env = parse_user_message(user["content"])
        clauses = json.loads(assistant["content"])
        assert all(list(c) in KEYS for c in clauses), i
        assert canonical_json(check_clauses(clauses, env)) == canonical_json(clauses), i
        assert len({canonical_json([c]) for c in clauses}) == len(clauses), i  # no repeats


def test_the_sets_hold_no_message_twice_and_the_first_one_covers_each_kind():
    # the first twelve were written against each other; the later ones by writers who saw
    # none of them, so a message may recur there ("Depot 1 is off-limits to robot 6.")
    texts = [
        parse_user_message(r["messages"][1]["content"])[0] for n in SETS[:12] for r in _rows(n)
    ]
    assert len(texts) == len(set(texts))
    for name in SETS[12:]:
        own = [parse_user_message(r["messages"][1]["content"])[0] for r in _rows(name)]
        assert len(own) == len(set(own)), name
    counts = Counter(row["kind"] for row in _rows(SETS[0]))
    assert set(counts) == FIRST_KINDS and min(counts.values()) >= 20 and sum(counts.values()) >= 120


@pytest.mark.parametrize("name", SETS)
def test_a_development_set_is_an_evaluation_split_by_its_path(name):
    from nl2ltl.training.evaluate import load_split

    assert len(load_split(str(DATA / name))) == len(_rows(name))
