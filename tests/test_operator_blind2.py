"""The second blind set of operator messages: well-formed rows, answers inside their environments,
every kind covered."""

from __future__ import annotations

import json
from collections import Counter
from pathlib import Path

import nl2ltl
from nl2ltl.schema import SYSTEM_PROMPT, canonical_json, check_clauses, parse_user_message

BLIND2 = Path(nl2ltl.__file__).parent / "data" / "operator_blind2.jsonl"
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


def _rows():
    return [json.loads(line) for line in BLIND2.read_text(encoding="utf-8").splitlines() if line]


def test_every_answer_is_valid_in_its_environment():
    """Each row is a chat row whose answer is canonical and names only ids its environment has."""
    texts = set()
    for i, row in enumerate(_rows(), 1):
        system, user, assistant = row["messages"]
        assert [m["role"] for m in row["messages"]] == ["system", "user", "assistant"], i
        assert system["content"] == SYSTEM_PROMPT, i
        assert row["source"] == "operator-blind2", i
        text, env = parse_user_message(user["content"])
        assert 3 <= env.num_agents <= 30 and 5 <= env.num_tasks <= 60, i
        assert 1 <= env.num_depots <= 6, i
        clauses = json.loads(assistant["content"])
        assert canonical_json(check_clauses(clauses, env)) == assistant["content"], i
        assert len({canonical_json([c]) for c in clauses}) == len(clauses), i  # no repeats
        assert text not in texts, i
        texts.add(text)


def test_each_kind_has_at_least_twenty_rows():
    counts = Counter(row["kind"] for row in _rows())
    assert set(counts) == KINDS
    assert min(counts.values()) >= 20 and sum(counts.values()) >= 160


def test_not_a_rule_rows_are_half_empty_half_mixed():
    """About half of the "not a rule" rows state no rule at all; the rest mix in a real one."""
    answers = [row["messages"][2]["content"] for row in _rows() if row["kind"] == "not a rule"]
    empty = sum(a == "[]" for a in answers)
    assert 0.4 <= empty / len(answers) <= 0.6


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
    rows = [
        chat_row("ban", env, [ban], kind="ranges"),
        chat_row("order", env, [order], kind="ranges"),
        chat_row("question", env, [], kind="not a rule"),
        chat_row("remark", env, [], kind="not a rule"),
        chat_row("mixed", env, [ban], kind="not a rule"),
    ]
    path = tmp_path / "tiny.jsonl"
    path.write_text("".join(json.dumps(r) + "\n" for r in rows), encoding="utf-8")
    answers = {
        "ban": [ban],
        "order": [],  # a missed rule: wrong, but no extra clause
        "question": [ban],  # a rule read into a question
        "remark": [],
        "mixed": [ban, order],  # the real rule and an extra one
    }
    summary, errors = evaluate(_Fixed(answers), load_split(str(path)))
    assert summary["by_kind"] == {
        "ranges": {"commands": 2, "exact": 0.5, "with_extra_clause": 0},
        "not a rule": {"commands": 3, "exact": 1 / 3, "with_extra_clause": 2},
    }
    assert [e["kind"] for e in errors] == ["ranges", "not a rule", "not a rule"]
    plain = [{k: v for k, v in r.items() if k != "kind"} for r in rows]
    assert "by_kind" not in evaluate(_Fixed(answers), plain)[0]


def test_blind2_is_a_split():
    from nl2ltl.training.evaluate import load_split

    rows = load_split("blind2")
    assert len(rows) == len(_rows()) and all("kind" in r for r in rows)
