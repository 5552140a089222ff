"""The mission-rule corpus generator as a whole: the same seed gives the same rows, bad
arguments are refused, each split has its own mix of rows, and the files and command line
write what was asked."""

from __future__ import annotations

import json
from collections import Counter

import pytest

import nl2ltl.corpus as corpus_module
from nl2ltl.corpus import (
    SPLITS,
    STYLES,
    generate_rows,
    main,
    write_corpus,
)
from nl2ltl.corpus.message import SIMPLE_KINDS
from tests.corpus_rows import all_rows, answer_of, text_of

# -- determinism and arguments -----------------------------------------------------------------


@pytest.mark.parametrize("split", SPLITS)
def test_same_seed_same_rows(split):
    """The same (seed, split, count) gives identical rows."""
    assert generate_rows(seed=5, split=split, count=40) == generate_rows(
        seed=5, split=split, count=40
    )


@pytest.mark.parametrize("split", SPLITS)
def test_different_seeds_differ(split):
    """Different seeds give different texts."""
    a = {text_of(r) for r in generate_rows(seed=1, split=split, count=30)}
    b = {text_of(r) for r in generate_rows(seed=2, split=split, count=30)}
    assert len(a & b) < 3


def test_streams_are_per_split_and_prefix_stable():
    """A shorter call is a prefix of a longer one, and each split has its own stream."""
    long = generate_rows(seed=3, split="hard", count=30)
    assert generate_rows(seed=3, split="hard", count=10) == long[:10]
    simple = generate_rows(seed=3, split="simple", count=30)
    assert {text_of(r) for r in simple}.isdisjoint(text_of(r) for r in long)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"seed": 0, "split": "test", "count": 1}, "split must be one of train, simple, hard"),
        ({"seed": 0, "split": "hard", "count": -1}, "count must be a non-negative int"),
        ({"seed": True, "split": "hard", "count": 1}, "seed must be a non-negative int"),
        ({"seed": 0, "split": "hard", "count": 1, "exclude": "x"}, "exclude must be a collection"),
    ],
)
def test_bad_arguments_are_rejected(kwargs, message):
    """Out-of-domain arguments raise ValueError naming the argument."""
    with pytest.raises(ValueError, match=message):
        generate_rows(**kwargs)


def test_options_are_keyword_only():
    """Positional or unknown options are a TypeError."""
    with pytest.raises(TypeError):
        generate_rows(0, "hard", 1)  # type: ignore[misc]
    with pytest.raises(TypeError):
        generate_rows(seed=0, split="hard", count=1, style="brief")  # type: ignore[call-arg]


def test_excluded_texts_are_never_produced():
    """A text in ``exclude`` is redrawn, and the other rows stay as they were."""
    rows = generate_rows(seed=4, split="simple", count=12)
    again = generate_rows(seed=4, split="simple", count=12, exclude={text_of(rows[3])})
    assert text_of(rows[3]) not in {text_of(r) for r in again}
    assert again[:3] == rows[:3]


# -- splits, styles and distractors ------------------------------------------------------------


def test_all_styles_in_every_split(corpus):
    """Each split uses all five styles."""
    for _, rows in corpus.values():
        assert {r["meta"]["style"] for r in rows} == set(STYLES)


def test_simple_rows_are_short_and_clean(tests_splits):
    """Simple rows state 1-2 clauses with no distractors or other numbers; a row of a message
    kind (whose numbers have role none in the spans) is of a kind simple rows may hold."""
    for row in tests_splits["simple"]:
        assert 1 <= len(answer_of(row)) <= 2
        if row["meta"]["kinds"]:
            assert set(row["meta"]["kinds"]) <= set(SIMPLE_KINDS)
        else:
            assert all(s["role"] != "none" for s in row["spans"])
        assert not any(i.startswith(("distractor.", "aside.")) for i in row["meta"]["idioms"])


def test_hard_rows_have_distractors_and_more_clauses(tests_splits):
    """Hard rows have distractors, 2-6 clauses (or none; more with a message kind), some []
    rows, more clauses on average."""
    hard, simple = tests_splits["hard"], tests_splits["simple"]
    sizes = [len(answer_of(r)) for r in hard]
    assert all(
        n == 0 or 2 <= n <= 6 for n, r in zip(sizes, hard, strict=True) if not r["meta"]["kinds"]
    )
    assert all(n == 0 or n >= 2 for n in sizes)
    assert 0 < sizes.count(0) < 0.06 * len(hard)
    assert all(any(i.startswith("distractor.") for i in r["meta"]["idioms"]) for r in hard)
    with_numbers = sum(any(s["role"] == "none" for s in r["spans"]) for r in hard)
    assert with_numbers > 0.9 * len(hard)
    mean = sum(sizes) / len(sizes)
    assert mean > 1.5 * sum(len(answer_of(r)) for r in simple) / len(simple)


def test_train_mixes_simple_and_hard_rows(corpus):
    """About half the train rows are simple-like, the rest hard-like."""
    levels = Counter(r["meta"]["level"] for r in corpus["train"][1])
    assert 0.4 < levels["simple"] / sum(levels.values()) < 0.6


# -- files and command line --------------------------------------------------------------------


def test_write_corpus_writes_three_files_with_the_requested_counts(corpus):
    """train/simple/hard.jsonl exist, one JSON row a line, with the requested line counts."""
    assert set(corpus) == {"train", "simple", "hard"}
    for split, (path, rows) in corpus.items():
        assert path.name == f"{split}.jsonl"
        assert len(rows) == {"train": 600, "simple": 200, "hard": 200}[split]


def test_no_text_is_shared_between_or_within_splits(corpus):
    """Every text of the corpus is unique."""
    texts = [text_of(r) for r in all_rows(corpus)]
    assert len(set(texts)) == len(texts)


def test_cli_writes_the_corpus(tmp_path, capsys):
    """The CLI writes the three files, reports them on stderr and exits 0."""
    argv = ["--out", str(tmp_path), "--seed", "2", "--train", "5", "--simple", "3", "--hard", "4"]
    assert main(argv) == 0
    err = capsys.readouterr().err
    assert "wrote 5 train rows" in err and "wrote 3 simple rows" in err
    with (tmp_path / "simple.jsonl").open(encoding="utf-8") as fh:
        assert len(fh.readlines()) == 3
    with (tmp_path / "hard.jsonl").open(encoding="utf-8") as fh:
        assert len(fh.readlines()) == 4


def test_cli_rejects_bad_counts(tmp_path, capsys):
    """A negative count is an input error: exit status 2 and a message, no traceback."""
    assert main(["--out", str(tmp_path), "--train", "-1"]) == 2
    assert "train must be a non-negative int" in capsys.readouterr().err


def test_test_split_rejects_other_names():
    """test_split serves only the simple and hard splits."""
    with pytest.raises(ValueError, match="test split must be 'simple' or 'hard'"):
        corpus_module.test_split("train")


@pytest.mark.slow
def test_test_split_is_what_write_corpus_writes(tmp_path):
    """test_split gives the rows of the default corpus's simple and hard files."""
    paths = write_corpus(tmp_path, seed=0)
    for name in ("simple", "hard"):
        with paths[name].open(encoding="utf-8") as fh:
            assert [json.loads(line) for line in fh] == corpus_module.test_split(name, seed=0)
