"""The blind sets of operator messages (blind2, blind3), written by people who never saw the code:
well-formed rows, answers inside their environments, every kind covered, each a split of the
evaluator. Only their shape is checked here: their texts are never looked at while building the
translator."""

from __future__ import annotations

import json
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

import pytest

import nl2ltl
from nl2ltl.schema import SYSTEM_PROMPT, canonical_json, check_clauses, parse_user_message

DATA = Path(nl2ltl.__file__).parent / "data"
KINDS = {
    "briefing",
    "ranges",
    "chains",
    "unusual phrasing",
    "not a rule",
    "noise",
    "corrections",
    "long mixed",
}
KEYS = (["type", "agent_id", "node_id"], ["type", "predecessor_task_id", "successor_task_id"])


@dataclass(frozen=True)
class BlindSet:
    split: str
    min_rows: int
    # blind2's answers are in canonical form; blind3's were written with json.dumps (keys in the
    # schema's order, spaces after separators): exact match compares canonical forms
    canonical: bool

    @property
    def rows(self) -> list[dict]:
        path = DATA / f"operator_{self.split}.jsonl"
        return [json.loads(line) for line in path.read_text(encoding="utf-8").splitlines() if line]


SETS = [BlindSet("blind2", 160, canonical=True), BlindSet("blind3", 165, canonical=False)]
each_set = pytest.mark.parametrize("blind", SETS, ids=[s.split for s in SETS])


@each_set
def test_every_answer_is_valid_in_its_environment(blind: BlindSet):
    """Each row is a chat row whose answer names only ids its environment has, with no clause
    repeated and no text twice."""
    texts = set()
    for i, row in enumerate(blind.rows, 1):
        assert set(row) == {"messages", "source", "kind"}, i
        system, user, assistant = row["messages"]
        assert [m["role"] for m in row["messages"]] == ["system", "user", "assistant"], i
        assert system["content"] == SYSTEM_PROMPT, i
        assert row["source"] == f"operator-{blind.split}", i
        text, env = parse_user_message(user["content"])
        assert 3 <= env.num_agents <= 30 and 5 <= env.num_tasks <= 60, i
        assert 1 <= env.num_depots <= 6, i
        clauses = json.loads(assistant["content"])
        checked = canonical_json(check_clauses(clauses, env))
        if blind.canonical:
            assert checked == assistant["content"], i
        else:
            assert assistant["content"] == json.dumps(clauses), i
            assert all(list(c) in KEYS for c in clauses), i
            assert checked == canonical_json(clauses), i
        assert len({canonical_json([c]) for c in clauses}) == len(clauses), i  # no repeats
        assert text not in texts, i
        texts.add(text)


@each_set
def test_each_kind_has_at_least_twenty_rows(blind: BlindSet):
    counts = Counter(row["kind"] for row in blind.rows)
    assert set(counts) == KINDS
    assert min(counts.values()) >= 20 and sum(counts.values()) >= blind.min_rows


@each_set
def test_not_a_rule_rows_are_half_empty_half_mixed(blind: BlindSet):
    """About half of the "not a rule" rows state no rule at all; the rest mix in a real one."""
    answers = [r["messages"][2]["content"] for r in blind.rows if r["kind"] == "not a rule"]
    empty = sum(a == "[]" for a in answers)
    assert 0.4 <= empty / len(answers) <= 0.6


@each_set
def test_the_set_is_a_split_of_the_evaluator(blind: BlindSet):
    from nl2ltl.training.evaluate import load_split

    rows = load_split(blind.split)
    assert len(rows) == len(blind.rows) and all("kind" in r for r in rows)


class _Fixed:
    """A stub translator: a fixed answer per command."""

    def __init__(self, answers):
        self.answers = answers

    def translate(self, text, env):
        return self.answers[text]


def test_the_evaluator_breaks_exact_match_down_by_kind(tmp_path):
    """Rows with a "kind" get a per-kind exact match and a count of rows given an extra clause."""
    from nl2ltl.schema import Environment, chat_row
    from nl2ltl.training.evaluate import evaluate, load_split

    env = Environment(num_agents=4, num_tasks=6, num_depots=2)
    ban = {"type": "safety", "agent_id": 1, "node_id": 0}
    order = {"type": "sequential", "predecessor_task_id": 2, "successor_task_id": 3}
    rows = [  # each text names a number: one with no number and no rule word is set aside
        chat_row("ban 1", env, [ban], kind="ranges"),
        chat_row("order 2", env, [order], kind="ranges"),
        chat_row("question 3", env, [], kind="not a rule"),
        chat_row("remark 4", env, [], kind="not a rule"),
        chat_row("mixed 5", env, [ban], kind="not a rule"),
    ]
    path = tmp_path / "tiny.jsonl"
    path.write_text("".join(json.dumps(r) + "\n" for r in rows), encoding="utf-8")
    answers = {
        "ban 1": [ban],
        "order 2": [],  # a missed rule: wrong, but no extra clause
        "question 3": [ban],  # a rule read into a question
        "remark 4": [],
        "mixed 5": [ban, order],  # the real rule and an extra one
    }
    summary, errors = evaluate(_Fixed(answers), load_split(str(path)))
    assert summary["by_kind"] == {
        "ranges": {"commands": 2, "exact": 0.5, "with_extra_clause": 0},
        "not a rule": {"commands": 3, "exact": 1 / 3, "with_extra_clause": 2},
    }
    assert [e["kind"] for e in errors] == ["ranges", "not a rule", "not a rule"]
    plain = [{k: v for k, v in r.items() if k != "kind"} for r in rows]
    assert "by_kind" not in evaluate(_Fixed(answers), plain)[0]
