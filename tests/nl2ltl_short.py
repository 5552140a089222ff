"""The shipped translator's clauses written short, for tests that state many commands."""

from __future__ import annotations

from nl2ltl import translate

#: The environment the tests read commands in: 20 robots, 40 tasks, 5 depots.
SIZES = {"num_agents": 20, "num_tasks": 40, "num_depots": 5}


def read_short(text: str) -> list[str]:
    """The clauses of ``text`` in :data:`SIZES`, short: "r3!d1" (robot 3 never visits depot 1),
    "r3!t5" (never task 5), "4<9" (task 4 before task 9), in the translator's order."""
    out = []
    for c in translate(text, **SIZES):
        if c["type"] == "safety":
            n = c["node_id"]
            place = f"d{n}" if n < SIZES["num_depots"] else f"t{n - SIZES['num_depots']}"
            out.append(f"r{c['agent_id']}!{place}")
        else:
            out.append(f"{c['predecessor_task_id']}<{c['successor_task_id']}")
    return out
