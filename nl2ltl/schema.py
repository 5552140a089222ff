"""The paper's data format (reference problem, section 9): environments, clause objects, chat rows.

An environment (:class:`ltlshield.Environment`, re-exported here) is the sizes a command is
read against. A clause object is exactly one of ``{"type": "safety", "agent_id": r,
"node_id": v}`` (robot r never visits node v; depot d is node d, task t is node D + t) and
``{"type": "sequential", "predecessor_task_id": a, "successor_task_id": b}`` (task a is
completed before task b). A chat
row is a system prompt, a user message (the JSON text of the environment and the command) and the
assistant's answer (the JSON list of clause objects).

>>> env = Environment(num_agents=4, num_tasks=10, num_depots=2)
>>> clauses = [{"type": "safety", "agent_id": 3, "node_id": 7}]
>>> canonical_json(clauses)
'[{"agent_id":3,"node_id":7,"type":"safety"}]'
>>> clause_to_ltl(clauses[0]), clause_in_words(clauses[0], env)
('G !visit(r3,n7)', 'robot 3 must never visit task 5 (node 7)')
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

from ltlshield import ClauseError, Environment
from ltlshield.clauses import clause_from_dict
from ltlshield.printer import to_string

__all__ = [
    "SYSTEM_PROMPT",
    "AnswerError",
    "Environment",
    "NL2LTLError",
    "TranslationError",
    "UnknownIdError",
    "canonical_json",
    "chat_row",
    "check_clauses",
    "clause_in_words",
    "clause_to_ltl",
    "parse_answer",
    "parse_user_message",
    "user_message",
]

SYSTEM_PROMPT = (
    "You translate an operator's rules for a fleet of logistics robots into LTL clauses. "
    "Answer with a JSON list of clause objects and nothing else. A clause is either "
    '{"type": "safety", "agent_id": R, "node_id": V} (robot R must never visit node V; depot d '
    'is node d, task t is node num_depots + t) or {"type": "sequential", '
    '"predecessor_task_id": A, "successor_task_id": B} (task A must be completed before task B). '
    "Ids are zero-based. Text that states no constraint gives []."
)


class NL2LTLError(Exception):
    """Root of every error raised by nl2ltl."""


class AnswerError(NL2LTLError, ValueError):
    """A model's answer is not a JSON list of clause objects in the paper's schema."""


class TranslationError(NL2LTLError, ValueError):
    """A command cannot be translated."""


class UnknownIdError(TranslationError):
    """A rule names a robot, task, depot or node the environment does not have.

    Attributes:
        kind: ``"robot"``, ``"task"``, ``"depot"`` or ``"node"``.
        id: the id as written in the rule.
        limit: how many of that kind the environment has.
    """

    def __init__(self, kind: str, id: int, limit: int, *, where: str = "") -> None:
        self.kind = kind
        self.id = id
        self.limit = limit
        rng = f"{kind}s 0..{limit - 1}" if limit else f"no {kind}s"
        prefix = f"{where}: " if where else ""
        super().__init__(f"{prefix}{kind} {id} does not exist (the environment has {rng})")


def canonical_json(clauses: Sequence[Mapping[str, Any]]) -> str:
    """The paper's exact-match form: sorted keys, compact separators, order kept."""
    return json.dumps([dict(c) for c in clauses], sort_keys=True, separators=(",", ":"))


def user_message(text: str, env: Environment) -> str:
    """The user turn of a chat row: the JSON text of the environment and the command."""
    return json.dumps({"environment": env.to_dict(), "text": text})


def parse_user_message(content: str) -> tuple[str, Environment]:
    """The command and environment of a user turn written by :func:`user_message`."""
    try:
        data = json.loads(content)
        env = data["environment"]
        return str(data["text"]), Environment(
            num_agents=env["num_agents"], num_tasks=env["num_tasks"], num_depots=env["num_depots"]
        )
    except (json.JSONDecodeError, KeyError, TypeError, ValueError) as err:
        raise AnswerError(f"not a user message of the paper's format: {err}") from err


def chat_row(
    text: str, env: Environment, clauses: Sequence[Mapping[str, Any]], **extra: Any
) -> dict[str, Any]:
    """One JSONL row in the paper's chat format; ``extra`` keys are added beside ``messages``."""
    return {
        "messages": [
            {"role": "system", "content": SYSTEM_PROMPT},
            {"role": "user", "content": user_message(text, env)},
            {"role": "assistant", "content": canonical_json(clauses)},
        ],
        **extra,
    }


def parse_answer(text: str) -> list[dict[str, Any]]:
    """A model's answer as clause objects; any deviation from the schema is an AnswerError.

    Leading and trailing prose or a Markdown code fence around the JSON list are tolerated.
    """
    body = text.strip()
    if body.startswith("```"):
        body = body.strip("`")
        body = body[4:] if body.lower().startswith("json") else body
    start, end = body.find("["), body.rfind("]")
    if start < 0 or end < start:
        raise AnswerError(f"no JSON list in the answer: {text[:80]!r}")
    try:
        data = json.loads(body[start : end + 1])
    except json.JSONDecodeError as err:
        raise AnswerError(f"the answer is not valid JSON: {err}") from err
    if not isinstance(data, list):
        raise AnswerError("the answer must be a JSON list of clause objects")
    out = []
    for i, obj in enumerate(data, 1):  # numbered from 1, as `nl2ltl translate` prints them
        try:
            out.append(clause_from_dict(obj).to_dict())
        except ClauseError as err:
            raise AnswerError(f"clause {i}: {err}") from err
    return out


def check_clauses(clauses: Iterable[Mapping[str, Any]], env: Environment) -> list[dict[str, Any]]:
    """The clauses, validated against the schema and the environment's ids.

    An error names the clause by its place in ``clauses`` counted from 1, as ``nl2ltl
    translate`` numbers the clauses it prints.
    """
    out = []
    for i, obj in enumerate(clauses, 1):
        where = f"clause {i}"
        try:
            clause = clause_from_dict(obj)
        except ClauseError as err:
            raise AnswerError(f"{where}: {err}") from err
        if unknown := env.unknown_ids(clause):
            first = unknown[0]
            raise UnknownIdError(first.kind, first.id, first.limit, where=where)
        out.append(clause.to_dict())
    return out


def clause_to_ltl(clause: Mapping[str, Any]) -> str:
    """The clause's LTL formula (ltlshield syntax)."""
    return to_string(clause_from_dict(clause).to_formula())


def clause_in_words(clause: Mapping[str, Any], env: Environment) -> str:
    """The clause in plain English, naming depots and tasks rather than raw node ids."""
    if clause["type"] == "safety":
        node = clause["node_id"]
        if node < env.num_depots:
            place = f"depot {node} (node {node})"
        else:
            place = f"task {node - env.num_depots} (node {node})"
        return f"robot {clause['agent_id']} must never visit {place}"
    return (
        f"task {clause['predecessor_task_id']} must be completed before task "
        f"{clause['successor_task_id']}"
    )
