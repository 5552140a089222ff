"""Every translator keeps the kind of place the text names: a depot stays a depot, a task a task.

A depot d is node d and a task t is node D + t, so a depot id past the environment's depots
would land on a task's node (and a task id past its tasks on no node at all) unless the id is
checked as the kind the text names. These tests take the place mentions of the generated
corpus, write ids inside and outside the environment into them, and read the commands with the
shipped translator and the rule baseline.
"""

from __future__ import annotations

import functools
import re
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from nl2ltl.cli import main
from nl2ltl.corpus import generate_rows
from nl2ltl.schema import Environment, UnknownIdError, parse_user_message
from nl2ltl.tagging import node_id
from nl2ltl.translate import get_translator

TRANSLATORS = ("default", "rules")


@functools.cache
def _mentions() -> list[tuple[str, Environment, dict[str, Any]]]:
    """The depot and task mentions of corpus commands: text, environment and the span."""
    rows = generate_rows(seed=0, split="simple", count=150)
    rows += generate_rows(seed=0, split="hard", count=50)
    out = []
    for row in rows:
        text, env = parse_user_message(row["messages"][1]["content"])
        out += [(text, env, s) for s in row["spans"] if s["role"] in ("depot", "task")]
    return out


def _safety_nodes(clauses: list[dict[str, Any]]) -> set[int]:
    return {c["node_id"] for c in clauses if c["type"] == "safety"}


@settings(max_examples=80, deadline=None)
@given(data=st.data(), name=st.sampled_from(TRANSLATORS))
def test_a_place_keeps_the_kind_the_text_names_and_an_id_past_its_kind_is_refused(data, name):
    """A corpus command's depot or task id, rewritten inside the environment, is read (if at
    all) as that kind's node, a depot node iff the text names a depot; rewritten past that
    kind's count, it is refused as an UnknownIdError naming the kind and the id, not read."""
    text, env, span = data.draw(st.sampled_from(_mentions()), label="mention")
    kind = span["role"]
    limit = env.num_depots if kind == "depot" else env.num_tasks
    inside = data.draw(st.integers(0, limit - 1), label="inside")
    outside = data.draw(st.integers(limit, limit + 120), label="outside")
    # The nodes any other number of the text may stand for, read as any kind of place: the
    # translator may misread those, but none of them is the rewritten id's.
    numbers = [int(m.group()) for m in re.finditer(r"\d+", text) if m.start() != span["start"]]
    others = {v for n in numbers for v in (n, env.num_depots + n)}
    translator = get_translator(name)

    def read(new: int) -> set[int]:
        rewritten = text[: span["start"]] + str(new) + text[span["end"] :]
        return _safety_nodes(translator.translate(rewritten, env)) - others

    assert read(inside) <= {node_id(kind, inside, env)}
    try:
        past = read(outside)
    except UnknownIdError as err:
        assert (err.kind, err.id, err.limit) == (kind, outside, limit)
    else:
        assert not past
        assert not read(inside), "read inside the environment, but not refused outside it"


@pytest.mark.parametrize("name", TRANSLATORS)
@pytest.mark.parametrize(
    ("command", "message"),
    [
        (
            "Keep robot 3 out of depot 7.",
            "depot 7 does not exist (the environment has depots 0..2)",
        ),
        (
            "Keep robot 3 out of depot 3.",
            "depot 3 does not exist (the environment has depots 0..2)",
        ),
        (
            "Keep robot 3 out of task 700.",
            "task 700 does not exist (the environment has tasks 0..14)",
        ),
    ],
)
def test_cli_refuses_a_place_past_its_kind_by_that_kind(name, command, message, capsys):
    """`nl2ltl translate` for 3 depots and 15 tasks (tier 1's sizes) refuses depot 3 and task
    700 as such with every translator, instead of reading depot 3 as task 0's node; the error
    names the statement it comes from."""
    sizes = ["--agents", "9", "--tasks", "15", "--depots", "3"]
    assert main(["translate", *sizes, "--translator", name, command]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err == f'nl2ltl translate: statement 1 ("{command}"): {message}\n'
