"""The shipped translator's clauses written short, for tests that state many commands."""

from __future__ import annotations

from typing import Any

from nl2ltl import Environment, get_translator, read_message, translate

#: The environment the tests read commands in: 20 robots, 40 tasks, 5 depots.
SIZES = {"num_agents": 20, "num_tasks": 40, "num_depots": 5}

#: The environment the message-reading tests read in: 12 robots, 30 tasks, 4 depots.
MESSAGE_ENV = Environment(num_agents=12, num_tasks=30, num_depots=4)


def short(clause: dict[str, Any], depots: int) -> str:
    """One clause short: "r3!d1" (robot 3 never visits depot 1), "r3!t5" (never task 5), "4<9"
    (task 4 before task 9), in an environment with ``depots`` depots."""
    if clause["type"] == "safety":
        n = clause["node_id"]
        place = f"d{n}" if n < depots else f"t{n - depots}"
        return f"r{clause['agent_id']}!{place}"
    return f"{clause['predecessor_task_id']}<{clause['successor_task_id']}"


def read_short(text: str) -> list[str]:
    """The clauses of ``text`` in :data:`SIZES`, short (:func:`short`), in the translator's
    order."""
    return [short(c, SIZES["num_depots"]) for c in translate(text, **SIZES)]


def read_message_short(text: str, *, sort: bool = False) -> str:
    """The clauses of the message ``text`` read in :data:`MESSAGE_ENV`, short and joined by
    spaces, in the reading's order (or sorted, where the order is not the point)."""
    reading = read_message(text, MESSAGE_ENV, translator=get_translator("default"))
    out = [short(c, MESSAGE_ENV.num_depots) for c in reading.clauses]
    return " ".join(sorted(out) if sort else out)


def assert_every_statement_once(text: str) -> None:
    """Every statement of the message ``text`` is accounted for exactly once in its reading: a
    source of clauses, set aside, a correction or an error."""
    reading = read_message(text, MESSAGE_ENV, translator=get_translator("default"))
    placed = list(dict.fromkeys(s.number for s in reading.sources))
    placed += [k.statement.number for k in reading.skipped]
    placed += [c.statement.number for c in reading.corrections]
    placed += [e.statement.number for e in reading.errors]
    assert sorted(placed) == [s.number for s in reading.statements], text


def read_sorted(text: str) -> str:
    """:func:`read_message_short` with the clauses sorted (where their order is not the point)."""
    return read_message_short(text, sort=True)


def want_sorted(*clauses: str) -> str:
    """Short clauses as :func:`read_sorted` gives them."""
    return " ".join(sorted(clauses))
