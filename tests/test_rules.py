"""The rule-based baseline translator and the hand-written operator commands."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

import nl2ltl
from nl2ltl.rules import RuleTranslator
from nl2ltl.schema import (
    SYSTEM_PROMPT,
    Environment,
    UnknownIdError,
    canonical_json,
    check_clauses,
    parse_answer,
    parse_user_message,
)

OPERATOR_FILE = Path(nl2ltl.__file__).parent / "data" / "operator_rules.jsonl"
ENV = Environment(num_agents=20, num_tasks=60, num_depots=4)  # task t is node 4 + t


def S(robot: int, node: int) -> dict[str, Any]:
    return {"type": "safety", "agent_id": robot, "node_id": node}


def Q(before: int, after: int) -> dict[str, Any]:
    return {"type": "sequential", "predecessor_task_id": before, "successor_task_id": after}


TABLE = [
    ("Robot 3 must never enter depot 1.", [S(3, 1)]),
    ("Keep R2 and R5 away from T10 and D3.", [S(2, 14), S(2, 3), S(5, 14), S(5, 3)]),
    ("Task 5 is off limits to robots 3 and 4.", [S(3, 9), S(4, 9)]),
    ("Neither robot 3 nor robot 4 should enter depot 0.", [S(3, 0), S(4, 0)]),
    ("Robots 10 through 13 must stay out of node 15.", [S(r, 15) for r in (10, 11, 12, 13)]),
    ("Robot 19 must avoid tasks 58 and 59, and depot 3.", [S(19, 62), S(19, 63), S(19, 3)]),
    (
        "Do not send robot 3, robot 7 or robot 9 to hub 1 or hub 2.",
        [S(r, d) for r in (3, 7, 9) for d in (1, 2)],
    ),
    ("Starting at 6 pm, AGV 4 must keep out of warehouse 0.", [S(4, 0)]),
    ("Robot 9 has a flat battery, so it must not go to depot 2.", [S(9, 2)]),
    ("Unit 6 may go to hub 2, but unit 7 may not.", [S(7, 2)]),
    ("Let bot 4 handle order 6, but keep it away from order 7.", [S(4, 11)]),
    ("Vehicle 9 must avoid task 2. Same for vehicle 8.", [S(9, 6), S(8, 6)]),
    ("Robot 6 must keep away from depot 1, and so must robot 7.", [S(6, 1), S(7, 1)]),
    ("Robot 1 must avoid D1, and R2 and R5 must avoid T10.", [S(1, 1), S(2, 14), S(5, 14)]),
    ("Tasks 1 and 2 before task 5.", [Q(1, 5), Q(2, 5)]),
    ("Task 9 only after task 4.", [Q(4, 9)]),
    ("Task 8, then 9, then 10.", [Q(8, 9), Q(9, 10)]),
    ("T1 -> T2 -> T3", [Q(1, 2), Q(2, 3)]),
    ("Tasks 20, 21 and 22 in that order.", [Q(20, 21), Q(21, 22)]),
    ("Jobs 41 to 44 must be done sequentially.", [Q(41, 42), Q(42, 43), Q(43, 44)]),
    ("Task 7 has to wait until tasks 2 and 3 are done.", [Q(2, 7), Q(3, 7)]),
    ("Before task 11 starts, tasks 8 and 9 must be finished.", [Q(8, 11), Q(9, 11)]),
    ("Until task 3 is done, don't start task 7.", [Q(3, 7)]),
    ("Task 12 can't start before task 1 is done.", [Q(1, 12)]),
    ("Never do T9 before T4.", [Q(4, 9)]),
    ("Job #3 needs job #1 done first.", [Q(1, 3)]),
    ("Task 30 goes after task 29 but before task 31.", [Q(29, 30), Q(30, 31)]),
    (
        "Task 5 must be done before tasks 6 and 7, and robot 3 must not touch task 6.",
        [Q(5, 6), Q(5, 7), S(3, 10)],
    ),
    (
        "Robots 11 and 12 must stay out of T1, T2 and T3, and task 4 must come after task 3.",
        [S(r, n) for r in (11, 12) for n in (5, 6, 7)] + [Q(3, 4)],
    ),
    (
        "Task 50 must be done before tasks 1 and 2, tasks 1 and 2 must both be done before "
        "task 3, and unit 4 must never visit task 3.",
        [Q(50, 1), Q(50, 2), Q(1, 3), Q(2, 3), S(4, 7)],
    ),
    ("We have 20 robots and 60 tasks today.", []),
    ("Robot 1 can visit task 5.", []),
    ("Robot 2 is no longer banned from depot 1.", []),
    ("If possible, keep robot 3 away from depot 2.", []),
    ("Task 14 is urgent; it needs 3 pallets by 14:00.", []),
]


def _rows() -> list[dict[str, Any]]:
    with OPERATOR_FILE.open(encoding="utf-8") as f:
        return [json.loads(line) for line in f if line.strip()]


@pytest.mark.parametrize(("text", "expected"), TABLE)
def test_table_of_commands(text, expected):
    """Each command of the table translates to exactly its expected clauses, in order."""
    got = RuleTranslator().translate(text, ENV)
    assert canonical_json(got) == canonical_json(expected)
    assert check_clauses(got, ENV) == got


@pytest.mark.parametrize("text", ["", "   ", "\n"])
def test_empty_text_gives_no_clauses(text):
    """Empty or blank text gives []."""
    assert RuleTranslator().translate(text, ENV) == []


@pytest.mark.parametrize(
    ("text", "kind", "id"),
    [
        ("Robot 40 must avoid task 1.", "robot", 40),
        ("Robot 2 must avoid task 60.", "task", 60),
        ("Keep R1 out of D7.", "depot", 7),
        ("Robot 1 must never visit node 64.", "node", 64),
        ("Task 3 before task 75.", "task", 75),
    ],
)
def test_out_of_range_ids_raise_naming_the_id(text, kind, id):
    """An id outside the environment raises UnknownIdError whose message names the id."""
    with pytest.raises(UnknownIdError, match=rf"\b{kind} {id} does not exist") as err:
        RuleTranslator().translate(text, ENV)
    assert (err.value.kind, err.value.id) == (kind, id)


def test_no_state_carries_over_between_calls():
    """A follow-up with nothing to refer to gives [] even after an earlier call had a referent."""
    rt = RuleTranslator()
    first = rt.translate("Robot 5 may visit task 9.", ENV)
    assert first == [] and rt.translate("But robot 6 must not.", ENV) == []
    assert rt.translate(TABLE[1][0], ENV) == rt.translate(TABLE[1][0], ENV)


def test_operator_rows_follow_the_schema():
    """Every operator row is a chat row of the schema whose answer check_clauses accepts."""
    rows = _rows()
    assert len(rows) >= 120
    for row in rows:
        roles = [m["role"] for m in row["messages"]]
        assert roles == ["system", "user", "assistant"]
        system, user, answer = (m["content"] for m in row["messages"])
        assert system == SYSTEM_PROMPT and row["source"] == "operator" and row["note"]
        text, env = parse_user_message(user)
        assert text.strip() and json.loads(user) == {"environment": env.to_dict(), "text": text}
        assert 3 <= env.num_depots <= 6 and 15 <= env.num_tasks <= 100
        assert 9 <= env.num_agents <= 36
        clauses = check_clauses(parse_answer(answer), env)
        assert canonical_json(clauses) == answer


def test_operator_exact_match_rate_is_reported():
    """The baseline's exact-match rate on the operator rows is computed and printed."""
    rows = _rows()
    hits = 0
    for row in rows:
        text, env = parse_user_message(row["messages"][1]["content"])
        try:
            pred = canonical_json(RuleTranslator().translate(text, env))
        except UnknownIdError:
            pred = None
        hits += pred == row["messages"][2]["content"]
    rate = hits / len(rows)
    print(f"rules baseline exact match on operator_rules.jsonl: {hits}/{len(rows)} = {rate:.3f}")
    assert 0.0 <= rate <= 1.0
