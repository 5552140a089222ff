"""The answer of a corpus row and its spans: the chat schema, the environments' ranges, ids
in digits, spans with roles and groups that ``expand`` turns into exactly the answer, and
tagger labels that decode to it."""

from __future__ import annotations

import re

import pytest

from nl2ltl import tagging
from nl2ltl.corpus import (
    IDIOMS,
    ROLES,
    STYLES,
    expand,
    groups_from_spans,
)
from nl2ltl.schema import (
    SYSTEM_PROMPT,
    Environment,
    TranslationError,
    canonical_json,
    check_clauses,
    clause_to_ltl,
    parse_answer,
)
from tests.corpus_rows import all_rows, answer_of, env_of, text_of

NUMBER_WORDS = "zero|one|two|three|four|five|six|seven|eight|nine|ten|eleven|twelve|twenty"
ID_NOUNS = (
    "robot|bot|unit|vehicle|AGV|agent|task|job|order|delivery|deliverie|depot|warehouse|base|hub"
    "|node"
)


# -- schema, spans and roles -------------------------------------------------------------------


def test_rows_follow_the_chat_schema(corpus):
    """Every row: system/user/assistant, valid clauses in range, matching ltl, full meta."""
    for split, (_, rows) in corpus.items():
        for index, row in enumerate(rows):
            assert set(row) == {"messages", "ltl", "meta", "spans"}
            assert [m["role"] for m in row["messages"]] == ["system", "user", "assistant"]
            assert row["messages"][0]["content"] == SYSTEM_PROMPT
            env = env_of(row)
            content = row["messages"][2]["content"]
            clauses = parse_answer(content)
            assert canonical_json(clauses) == content
            assert check_clauses(clauses, env) == clauses
            assert row["ltl"] == [clause_to_ltl(c) for c in clauses]
            meta = row["meta"]
            assert {"split", "index", "seed", "style", "held_out", "idioms"} <= set(meta)
            assert (meta["split"], meta["index"], meta["seed"]) == (split, index, 7)
            assert meta["style"] in STYLES
            assert isinstance(meta["held_out"], bool)
            assert meta["idioms"] and set(meta["idioms"]) <= set(IDIOMS)


def test_environments_are_in_the_paper_ranges(corpus):
    """3-6 depots, 15-100 tasks, species x robots per species robots (both 3-6)."""
    fleets = {s * r for s in range(3, 7) for r in range(3, 7)}
    for row in all_rows(corpus):
        env = env_of(row)
        assert 3 <= env.num_depots <= 6
        assert 15 <= env.num_tasks <= 100
        assert env.num_agents in fleets


def test_spans_cover_exactly_the_digit_runs(corpus):
    """Spans are sorted, one per maximal digit run, with a valid role and group."""
    for row in all_rows(corpus):
        text, spans = text_of(row), row["spans"]
        runs = [(m.start(), m.end()) for m in re.finditer(r"\d+", text)]
        assert [(s["start"], s["end"]) for s in spans] == runs
        for s in spans:
            assert set(s) == {"start", "end", "role", "group"}
            assert s["role"] in ROLES
            assert (s["group"] == -1) == (s["role"] == "none")
        groups = [s["group"] for s in spans if s["group"] >= 0]
        firsts = list(dict.fromkeys(groups))
        assert firsts == list(range(len(firsts)))


def test_expand_of_the_spans_is_the_answer(corpus):
    """expand(groups_from_spans(text, spans)) reproduces the assistant answer exactly, in the
    rows without a message kind (whose spans give their numbers role none)."""
    for row in all_rows(corpus):
        if row["meta"]["kinds"]:
            continue
        clauses = expand(groups_from_spans(text_of(row), row["spans"]), env_of(row))
        assert canonical_json(clauses) == row["messages"][2]["content"]


def test_answers_have_no_repeats_self_loops_or_cycles(corpus):
    """No clause repeats, no task precedes itself, precedences are acyclic."""
    for row in all_rows(corpus):
        clauses = answer_of(row)
        assert len({canonical_json([c]) for c in clauses}) == len(clauses)
        after: dict[int, set[int]] = {}
        for c in clauses:
            if c["type"] == "sequential":
                a, b = c["predecessor_task_id"], c["successor_task_id"]
                assert a != b
                after.setdefault(a, set()).add(b)
        state: dict[int, int] = {}

        def visit(node, after=after, state=state):
            state[node] = 1
            for nxt in after.get(node, ()):
                assert state.get(nxt) != 1, "precedence cycle"
                if nxt not in state:
                    visit(nxt)
            state[node] = 2

        for node in list(after):
            if node not in state:
                visit(node)


def test_ids_are_written_in_digits(corpus):
    """Number words never follow an id noun outside the number-words kind: ids are digits."""
    pattern = re.compile(rf"\b(?:{ID_NOUNS})s? (?:{NUMBER_WORDS})\b", re.IGNORECASE)
    for row in all_rows(corpus):
        if "number_words" in row["meta"]["kinds"]:
            continue
        assert not pattern.search(text_of(row)), text_of(row)


# -- expansion rules ---------------------------------------------------------------------------

ENV = Environment(num_agents=9, num_tasks=15, num_depots=3)


@pytest.mark.parametrize(
    ("group", "pairs"),
    [
        # "Task 5 is off limits to robots 3 and 4": robot-major, places as nodes
        ([("task", 5), ("robot", 3), ("robot", 4)], [(3, 8), (4, 8)]),
        (
            [("robot", 1), ("depot", 2), ("node", 14), ("robot", 0)],
            [(1, 2), (1, 14), (0, 2), (0, 14)],
        ),
        # "Task 7 must wait for tasks 3 and 4": pred-major
        ([("succ", 7), ("pred", 3), ("pred", 4)], [(3, 7), (4, 7)]),
        ([("pred", 1), ("succ", 2), ("pred", 3), ("succ", 4)], [(1, 2), (1, 4), (3, 2), (3, 4)]),
        # "task 8, then 9, then 10"
        ([("chain", 8), ("chain", 9), ("chain", 10)], [(8, 9), (9, 10)]),
    ],
)
def test_expand_rules(group, pairs):
    """Safety and sequential groups expand as cross products, chains as consecutive pairs."""
    got = [
        (c["agent_id"], c["node_id"])
        if c["type"] == "safety"
        else (c["predecessor_task_id"], c["successor_task_id"])
        for c in expand([group], ENV)
    ]
    assert got == pairs


@pytest.mark.parametrize(
    ("group", "message"),
    [
        ([("robot", 1)], "a safety rule needs a robot and a place"),
        ([("pred", 1)], "a sequential rule needs a pred and a succ"),
        ([("chain", 1)], "a chain needs at least two tasks"),
        ([("robot", 1), ("pred", 2)], "do not form one rule"),
    ],
)
def test_expand_rejects_incomplete_groups(group, message):
    """A group lacking a needed role, or mixing families, is a TranslationError."""
    with pytest.raises(TranslationError, match=message):
        expand([group], ENV)


def test_groups_must_be_numbered_in_order_of_mention():
    """groups_from_spans rejects groups that do not start 0, 1, ... in text order."""
    text = "robot 3 must avoid task 5"
    spans = [
        {"start": 6, "end": 7, "role": "robot", "group": 1},
        {"start": 24, "end": 25, "role": "task", "group": 1},
    ]
    with pytest.raises(TranslationError, match="not numbered in order of mention"):
        groups_from_spans(text, spans)
    spans = [{**s, "group": 0} for s in spans]
    assert groups_from_spans(text, spans) == [[("robot", 3), ("task", 5)]]


def test_every_row_is_a_sequence_of_tagger_statements(corpus, tests_splits):
    """The tagger's B-/I- labels of every row are admissible and expand to the answer.

    Its decoder opens a statement at a group's first number and continues it up to the next
    statement, so a group's numbers must be contiguous among the rule numbers of the text.
    """
    rows = all_rows(corpus) + tests_splits["simple"] + tests_splits["hard"]
    for row in (r for r in rows if not r["meta"]["kinds"]):  # the others: test_corpus_message
        text, env = text_of(row), env_of(row)
        tokens = tagging.tokenize(text)
        labels = tagging.labels_from_spans(tokens, row["spans"])
        state = ("", False, False)
        for label in labels:
            state = tagging._advance(state, label)
            assert state is not None, text
        assert tagging._complete(state), text
        assert tagging.expand(tokens, labels, env) == answer_of(row), text
