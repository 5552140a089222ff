"""The message kinds of the corpus (nl2ltl.corpus.message): each row's answer is what its plan
says (its statements as the tagger reads them, reversals applied), each kind has train and
held-out idioms, held-out ones never reach a train row, and training tags each row on the text
its tagger reads."""

from __future__ import annotations

import json
from collections import Counter

from hypothesis import given, settings
from hypothesis import strategies as st

from nl2ltl.corpus import HELD_OUT, IDIOMS, generate_rows
from nl2ltl.corpus.message import KINDS, SIMPLE_KINDS, number_in_words
from nl2ltl.number_words import digits_for_number_words
from nl2ltl.schema import Environment, canonical_json
from nl2ltl.tagging import expand_statements
from nl2ltl.training.examples import rows_to_examples, tagger_view
from tests.corpus_rows import env_of, text_of

ENV = Environment(num_agents=12, num_tasks=30, num_depots=4)


def final_statements(row):
    """The row's statements as the tagger reads them, with each reversed one turned around."""
    swap = {"pred": "succ", "succ": "pred"}
    out = []
    for k, statement in enumerate(row["meta"]["tagged"]):
        if k in row["meta"]["reversed"]:
            statement = [[swap.get(role, role), n] for role, n in statement]
        out.append([(role, n) for role, n in statement])
    return out


@settings(max_examples=25, deadline=None)
@given(
    seed=st.integers(0, 10_000),
    split=st.sampled_from(["train", "simple", "hard"]),
)
def test_each_rows_answer_is_what_its_plan_says(seed, split):
    """The answer of every row is the expansion of its statements as the tagger reads them,
    reversals applied; the rows are a pure function of (seed, split, index)."""
    rows = generate_rows(seed=seed, split=split, count=30)
    assert rows == generate_rows(seed=seed, split=split, count=30)
    for row in rows:
        clauses = expand_statements(final_statements(row), env_of(row))
        assert canonical_json(clauses) == row["messages"][2]["content"], text_of(row)


def test_every_kind_has_train_and_held_out_idioms():
    """Each kind has idioms a train row may use and idioms held out of train rows; every
    held-out marker is in every template of its idiom and in the grammar's HELD_OUT."""
    for kind, idioms in KINDS.items():
        assert any(i.marker is None for i in idioms), kind
        assert any(i.marker is not None for i in idioms), kind
        for idiom in idioms:
            assert IDIOMS[idiom.id] == idiom.marker
            if idiom.marker is not None and idiom.marker != "ty-":  # ty-: written numbers
                assert all(idiom.marker.casefold() in t.casefold() for t in idiom.templates)
                assert idiom.marker in HELD_OUT


def test_held_out_message_idioms_never_reach_train_rows():
    """No train row uses a held-out idiom or holds a held-out marker; the test splits use
    each kind's held-out idioms."""
    train = generate_rows(seed=3, split="train", count=1500)
    for row in train:
        low = text_of(row).casefold()
        assert not any(m.casefold() in low for m in HELD_OUT), text_of(row)
        assert not any(IDIOMS[i] for i in row["meta"]["idioms"])
    test = generate_rows(seed=3, split="hard", count=1500)
    used = {i for row in test for i in row["meta"]["idioms"]}
    for kind, idioms in KINDS.items():
        held = {i.id for i in idioms if i.marker is not None}
        assert held & used, kind


def test_each_split_holds_the_kinds_of_its_level():
    """Simple rows hold only the kinds of one or two clauses and no other numbers; hard rows
    all of them, corrections and statements that state no rule among them."""
    simple = Counter(
        k for r in generate_rows(seed=4, split="simple", count=800) for k in r["meta"]["kinds"]
    )
    hard = Counter(
        k for r in generate_rows(seed=4, split="hard", count=800) for k in r["meta"]["kinds"]
    )
    assert set(simple) == set(SIMPLE_KINDS)
    assert set(hard) == set(KINDS)


def test_number_in_words_is_read_back_by_the_normaliser():
    """Every id the number-words kind writes (0..99) reads back as its digits."""
    for n in range(100):
        assert digits_for_number_words(f"robot {number_in_words(n)} waits") == f"robot {n} waits"


def test_the_tagger_reads_a_message_as_the_message_reading_leaves_it():
    """A correction is read in its corrected form, a statement set aside not at all, a
    reversal as written, and the rest normalised."""
    assert (
        tagger_view("Robot 6 must stay out of depot 2 - no, depot 3. Is task 4 done?", ENV)
        == "Robot 6 must stay out of depot 3"
    )
    assert (
        tagger_view("Robot twelve must avoid depot 1. Scratch that. Task 4 before task 9.", ENV)
        == "Task 4 before task 9."
    )
    assert (
        tagger_view("Task 4 before task 9. I had them backwards.", ENV) == "Task 4 before task 9."
    )
    assert tagger_view("Robots 0 to 5 except 2 must never enter depot 1.", ENV) == (
        "Robots 0, 1, 3, 4 and 5 must never enter depot 1."
    )


def test_training_examples_give_back_each_rows_tagged_statements():
    """Each example is the text the row's tagger reads, and its labels expand to the clauses of
    the row's statements as the tagger reads them; rows the message reading or the normaliser
    cannot bring to them are few and are left out, counted by kind."""
    rows = generate_rows(seed=5, split="train", count=1200)
    dropped: Counter[str] = Counter()
    empty = sum(not tagger_view(text_of(r), env_of(r)).strip() for r in rows)
    assert len(rows_to_examples(rows, dropped=dropped)) + dropped.total() + empty == len(rows)
    assert dropped.total() < 0.04 * len(rows)
    for row in rows[:300]:
        examples = rows_to_examples([row])
        if not examples:
            continue
        (ex,) = examples
        assert ex["text"] == tagger_view(text_of(row), env_of(row))
        want = expand_statements(
            [[(r, n) for r, n in s] for s in row["meta"]["tagged"]], env_of(row)
        )
        got = json.loads(ex["answer"])
        assert sorted(map(canonical_json, ([c] for c in got))) == sorted(
            map(canonical_json, ([c] for c in want))
        )
