"""The third blind set of operator messages: well-formed rows, answers inside their environments,
every kind covered."""

from __future__ import annotations

import json
from collections import Counter
from pathlib import Path

import nl2ltl
from nl2ltl.schema import SYSTEM_PROMPT, canonical_json, check_clauses, parse_user_message

BLIND3 = Path(nl2ltl.__file__).parent / "data" / "operator_blind3.jsonl"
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


def _rows():
    return [json.loads(line) for line in BLIND3.read_text(encoding="utf-8").splitlines() if line]


def test_every_answer_is_valid_in_its_environment():
    """Each row is a chat row whose answer names only ids its environment has.

    Unlike blind2, the answers are written with ``json.dumps`` (keys in the schema's order,
    spaces after separators) rather than in canonical form; exact match compares canonical forms.
    """
    texts = set()
    for i, row in enumerate(_rows(), 1):
        assert set(row) == {"messages", "source", "kind"}, i
        system, user, assistant = row["messages"]
        assert [m["role"] for m in row["messages"]] == ["system", "user", "assistant"], i
        assert system["content"] == SYSTEM_PROMPT, i
        assert row["source"] == "operator-blind3", i
        text, env = parse_user_message(user["content"])
        assert 3 <= env.num_agents <= 30 and 5 <= env.num_tasks <= 60, i
        assert 1 <= env.num_depots <= 6, i
        clauses = json.loads(assistant["content"])
        assert assistant["content"] == json.dumps(clauses), i
        assert all(list(c) in KEYS for c in clauses), i
        assert canonical_json(check_clauses(clauses, env)) == canonical_json(clauses), i
        assert len({canonical_json([c]) for c in clauses}) == len(clauses), i  # no repeats
        assert text not in texts, i
        texts.add(text)


def test_each_kind_has_at_least_twenty_rows():
    counts = Counter(row["kind"] for row in _rows())
    assert set(counts) == KINDS
    assert min(counts.values()) >= 20 and sum(counts.values()) >= 165


def test_not_a_rule_rows_are_half_empty_half_mixed():
    """About half of the "not a rule" rows state no rule at all; the rest mix in a real one."""
    answers = [row["messages"][2]["content"] for row in _rows() if row["kind"] == "not a rule"]
    empty = sum(a == "[]" for a in answers)
    assert 0.4 <= empty / len(answers) <= 0.6


def test_blind3_is_a_split():
    from nl2ltl.training.evaluate import load_split

    rows = load_split("blind3")
    assert len(rows) == len(_rows()) and all("kind" in r for r in rows)
