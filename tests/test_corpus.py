"""The mission-rule corpus generator: determinism, schema, spans and roles, held-out idioms."""

from __future__ import annotations

import json
import re
from collections import Counter

import pytest

import nl2ltl.corpus as corpus_module
from nl2ltl.corpus import (
    HELD_OUT,
    IDIOMS,
    ROLES,
    SPLITS,
    STYLES,
    expand,
    generate_rows,
    groups_from_spans,
    main,
    write_corpus,
)
from nl2ltl.schema import (
    SYSTEM_PROMPT,
    Environment,
    TranslationError,
    canonical_json,
    check_clauses,
    clause_to_ltl,
    parse_answer,
    parse_user_message,
)

NUMBER_WORDS = "zero|one|two|three|four|five|six|seven|eight|nine|ten|eleven|twelve|twenty"
ID_NOUNS = "robot|bot|unit|vehicle|AGV|agent|task|job|order|depot|warehouse|base|hub|node"


def text_of(row):
    return parse_user_message(row["messages"][1]["content"])[0]


def env_of(row):
    return parse_user_message(row["messages"][1]["content"])[1]


def answer_of(row):
    return json.loads(row["messages"][2]["content"])


@pytest.fixture(scope="module")
def corpus(tmp_path_factory):
    """A small corpus as written to disk: split -> (path, rows)."""
    folder = tmp_path_factory.mktemp("corpus")
    paths = write_corpus(folder, seed=7, train=600, simple=200, hard=200)
    out = {}
    for split, path in paths.items():
        with path.open(encoding="utf-8") as fh:
            out[split] = (path, [json.loads(line) for line in fh])
    return out


@pytest.fixture(scope="module")
def tests_splits():
    """Larger simple and hard splits, for shares and rare cases."""
    return {split: generate_rows(seed=11, split=split, count=1000) for split in ("simple", "hard")}


def all_rows(corpus):
    return [row for _, rows in corpus.values() for row in rows]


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
    """expand(groups_from_spans(text, spans)) reproduces the assistant answer exactly."""
    for row in all_rows(corpus):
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
    """Number words never follow an id noun: ids are always digits."""
    pattern = re.compile(rf"\b(?:{ID_NOUNS})s? (?:{NUMBER_WORDS})\b", re.IGNORECASE)
    for row in all_rows(corpus):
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


# -- splits, styles and distractors ------------------------------------------------------------


def test_all_styles_in_every_split(corpus):
    """Each split uses all five styles."""
    for _, rows in corpus.values():
        assert {r["meta"]["style"] for r in rows} == set(STYLES)


def test_simple_rows_are_short_and_clean(tests_splits):
    """Simple rows state 1-2 clauses with no distractors or other numbers."""
    for row in tests_splits["simple"]:
        assert 1 <= len(answer_of(row)) <= 2
        assert all(s["role"] != "none" for s in row["spans"])
        assert not any(i.startswith(("distractor.", "aside.")) for i in row["meta"]["idioms"])


def test_hard_rows_have_distractors_and_more_clauses(tests_splits):
    """Hard rows have distractors, 2-6 clauses (or none), some [] rows, more clauses on average."""
    hard, simple = tests_splits["hard"], tests_splits["simple"]
    sizes = [len(answer_of(r)) for r in hard]
    assert all(n == 0 or 2 <= n <= 6 for n in sizes)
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


# -- held-out idioms ---------------------------------------------------------------------------


def markers_in(text):
    low = text.casefold()
    return {m for m in HELD_OUT if m in low}


def test_held_out_is_the_set_of_markers():
    """HELD_OUT holds the markers of the held-out idioms, about a fifth of each rule family."""
    assert {m for m in IDIOMS.values() if m} == HELD_OUT
    for family in ("safety.", "prec.", "chain."):
        ids = [i for i in IDIOMS if i.startswith(family)]
        share = sum(IDIOMS[i] is not None for i in ids) / len(ids)
        assert 0.15 <= share <= 0.3, family


def test_train_never_uses_held_out_idioms(corpus):
    """No held-out marker occurs in any train text (case-insensitively)."""
    for row in corpus["train"][1]:
        assert not markers_in(text_of(row)), text_of(row)
        assert row["meta"]["held_out"] is False


def test_held_out_flag_matches_the_text(corpus, tests_splits):
    """meta.held_out is true exactly when the text contains a held-out marker."""
    rows = all_rows(corpus) + tests_splits["simple"] + tests_splits["hard"]
    for row in rows:
        assert row["meta"]["held_out"] == bool(markers_in(text_of(row))), text_of(row)


def test_held_out_idioms_have_a_fair_share_of_the_test_splits(tests_splits):
    """25-45% of simple and hard rows use a held-out idiom, and every marker occurs."""
    seen: set[str] = set()
    for rows in tests_splits.values():
        share = sum(r["meta"]["held_out"] for r in rows) / len(rows)
        assert 0.25 <= share <= 0.45
        for row in rows:
            seen |= markers_in(text_of(row))
    assert seen == HELD_OUT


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
