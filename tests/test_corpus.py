"""The mission-rule corpus generator: determinism, schema, spans and roles, held-out idioms."""

from __future__ import annotations

import itertools
import json
import re
from collections import Counter

import pytest

import nl2ltl.corpus as corpus_module
import nl2ltl.corpus._grammar as grammar
from nl2ltl import tagging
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
from nl2ltl.corpus.generate import _text_and_spans
from nl2ltl.corpus.plan import Plan
from nl2ltl.corpus.sentence import RowWriter
from nl2ltl.corpus.wording import capitalise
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
ID_NOUNS = (
    "robot|bot|unit|vehicle|AGV|agent|task|job|order|delivery|deliverie|depot|warehouse|base|hub"
    "|node"
)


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


# -- constructions of operator English ---------------------------------------------------------
#
# Each example is rendered from its grammar template with fixed nouns ("robot", "task", ...,
# or those given), plural lists written "tasks 15 and 16", and checked word for word; the
# answer is expand() of its spans, so the roles (and the numbers of role none) are checked too.

BIG = Environment(num_agents=20, num_tasks=50, num_depots=4)  # task t is node 4 + t


class MiddleRng:
    """Every draw in the middle: lexicon nouns, plural lists without "or", first options."""

    def random(self):
        return 0.5

    def choice(self, seq):
        return seq[0]

    def choices(self, population, weights=None):
        return [population[0]]


_ROLE_OF_SLOT = {"A": "pred", "B": "succ", "R": "robot", "xR": "robot", "xT": "task"}


def slots_of(spec):
    """{"A": [8], "P": [("depot", 2)], "xR": [11], "B2": [41]} -> the slots of _Row._fill."""
    out = {}
    for key, values in spec.items():
        group = -1 if key.startswith("x") else (int(key[1]) - 1 if len(key) == 2 else 0)
        role = _ROLE_OF_SLOT.get(key.rstrip("12"))
        out[key] = ([v if role is None else (role, v) for v in values], group)
    return out


def entry(idiom_id):
    (found,) = {e for e in grammar.entries() if e.id == idiom_id}
    return found


def say(pieces, nouns=()):
    """The text and spans of rule pieces, distractor pieces and literal strings."""
    row = RowWriter(MiddleRng(), BIG, "formal", "hard", "never", Plan(MiddleRng(), BIG))
    row.lexicon.update(dict(nouns))
    segs = []
    for piece in pieces:
        if isinstance(piece, str):
            segs.append(piece)
        elif piece[0] == "rule":  # (kind, idiom id, template, slots[, bare slots])
            _, idiom_id, template, spec, *bare = piece
            assert template in entry(idiom_id).full + entry(idiom_id).brief, template
            segs += row._fill(template, slots_of(spec), *bare)
        elif piece[0] == "chain":  # (kind, idiom id, form, tasks, group)
            _, idiom_id, form, tasks, group = piece
            assert form in entry(idiom_id).full + entry(idiom_id).brief
            segs += row._chain(form, [("chain", t) for t in tasks], group)
        else:  # ("none", distractor text, ids): a sentence of role-"none" ids
            _, text, ids = piece
            assert text in {d.text for d in grammar.DISTRACTORS}, text
            segs += row.numbers(text.removesuffix("."), ids)
    return _text_and_spans(capitalise(segs))


def seq(a, b):
    return {"type": "sequential", "predecessor_task_id": a, "successor_task_id": b}


def safe(robot, node):
    return {"type": "safety", "agent_id": robot, "node_id": node}


T, D = 4, 0  # node offsets of tasks and depots in BIG
JOB, ORDER, DELIVERY = ("task", ("word", "job")), ("task", ("word", "order")), None
TEE = ("task", ("prefix", "T"))
DELIVERIES = ("task", ("word", "delivery"))
BOT, UNIT = ("robot", ("word", "bot")), ("robot", ("word", "unit"))

EXAMPLES = [
    # 1. sentence-initial subordinate clauses
    (
        "Once task 8 is done, task 15 can begin.",
        [
            (
                "rule",
                "prec.once_first",
                "once {A} {is|are:A} done, {B} can begin",
                {"A": [8], "B": [15]},
            )
        ],
        (),
        [seq(8, 15)],
    ),
    (
        "After T3 is finished, start T9.",
        [
            (
                "rule",
                "prec.after_first",
                "after {A} {is|are:A} finished, start {B}",
                {"A": [3], "B": [9]},
            )
        ],
        [TEE],
        [seq(3, 9)],
    ),
    (
        "Before job 30 starts, job 29 has to be wrapped up.",
        [
            (
                "rule",
                "prec.before_first",
                "before {B} {starts|start:B}, {A} {has|have:A} to be wrapped up",
                {"A": [29], "B": [30]},
            )
        ],
        [JOB],
        [seq(29, 30)],
    ),
    (
        "Only when job 13 is complete may job 2 begin.",
        [
            (
                "rule",
                "prec.only_when",
                "only when {A} {is|are:A} complete may {B} begin",
                {"A": [13], "B": [2]},
            )
        ],
        [JOB],
        [seq(13, 2)],
    ),
    (
        "Until task 4 is done, nobody touches task 6.",
        [
            (
                "rule",
                "prec.until_first",
                "until {A} {is|are:A} done, nobody touches {B}",
                {"A": [4], "B": [6]},
            )
        ],
        (),
        [seq(4, 6)],
    ),
    (
        "Once task 14 is done, tasks 15 and 16 can start.",
        [
            (
                "rule",
                "prec.once_first",
                "once {A} {is|are:A} done, {B} can start",
                {"A": [14], "B": [15, 16]},
            )
        ],
        (),
        [seq(14, 15), seq(14, 16)],
    ),
    # 2. negations that flip the order of mention
    (
        "Task 6 must not be started ahead of task 15.",
        [("rule", "prec.not_ahead", "{B} must not be started ahead of {A}", {"A": [15], "B": [6]})],
        (),
        [seq(15, 6)],
    ),
    (
        "Don't start order 31 until order 17 has shipped.",
        [
            (
                "rule",
                "prec.dont_before",
                "don't start {B} until {A} {has|have:A} shipped",
                {"A": [17], "B": [31]},
            )
        ],
        [ORDER],
        [seq(17, 31)],
    ),
    (
        "Task 2 cannot begin before task 10 is finished.",
        [
            (
                "rule",
                "prec.dont_before",
                "{B} cannot begin before {A} {is|are:A} finished",
                {"A": [10], "B": [2]},
            )
        ],
        (),
        [seq(10, 2)],
    ),
    (
        "Nobody starts 12 before 11 is done.",
        [
            (
                "rule",
                "prec.nobody",
                "nobody starts {B} before {A} {is|are:A} done",
                {"A": [11], "B": [12]},
                {"A", "B"},
            )
        ],
        (),
        [seq(11, 12)],
    ),
    # 3. comparatives and verbs
    (
        "Delivery 12 comes later than delivery 3.",
        [("rule", "prec.later_than", "{B} {comes|come:B} later than {A}", {"A": [3], "B": [12]})],
        [DELIVERIES],
        [seq(3, 12)],
    ),
    (
        "Task 5 comes first, task 9 second.",
        [
            (
                "rule",
                "prec.first_second",
                "{A} {comes|come:A} first, {B} second",
                {"A": [5], "B": [9]},
            )
        ],
        (),
        [seq(5, 9)],
    ),
    (
        "Task 3 has to be out of the way before task 4.",
        [
            (
                "rule",
                "prec.out_of_way",
                "{A} {has|have:A} to be out of the way before {B}",
                {"A": [3], "B": [4]},
            )
        ],
        (),
        [seq(3, 4)],
    ),
    (
        "I need task 16 done before anyone starts on task 40.",
        [
            (
                "rule",
                "prec.need_done",
                "I need {A} done before anyone starts on {B}",
                {"A": [16], "B": [40]},
            )
        ],
        (),
        [seq(16, 40)],
    ),
    (
        "Make sure delivery 26 waits for delivery 25.",
        [
            (
                "rule",
                "prec.make_sure",
                "make sure {B} {waits|wait:B} for {A}",
                {"A": [25], "B": [26]},
            )
        ],
        [DELIVERIES],
        [seq(25, 26)],
    ),
    (
        "Task 9 requires task 3.",
        [("rule", "prec.requires", "{B} {requires|require:B} {A}", {"A": [3], "B": [9]})],
        (),
        [seq(3, 9)],
    ),
    # 4. plural lists on both sides
    (
        "Tasks 6 and 7 before tasks 10 and 11.",
        [("rule", "prec.before", "{A} before {B}", {"A": [6, 7], "B": [10, 11]})],
        (),
        [seq(6, 10), seq(6, 11), seq(7, 10), seq(7, 11)],
    ),
    (
        "Tasks 1 and 2 before task 5.",
        [("rule", "prec.before", "{A} before {B}", {"A": [1, 2], "B": [5]})],
        (),
        [seq(1, 5), seq(2, 5)],
    ),
    (
        "Delivery 1 is a prerequisite for deliveries 2 and 3.",
        [
            (
                "rule",
                "prec.prerequisite",
                "{A} {is a prerequisite|are prerequisites:A} for {B}",
                {"A": [1], "B": [2, 3]},
            )
        ],
        [DELIVERIES],
        [seq(1, 2), seq(1, 3)],
    ),
    (
        "Robots 3 and 4 must stay away from depots 1 and 2.",
        [
            (
                "rule",
                "safety.stay_away",
                "{R} must stay away from {P}",
                {"R": [3, 4], "P": [("depot", 1), ("depot", 2)]},
            )
        ],
        (),
        [safe(3, 1), safe(3, 2), safe(4, 1), safe(4, 2)],
    ),
    # 5. a task between two others: two statements that name it twice
    (
        "Task 40 goes after task 35, and task 40 goes before task 41.",
        [
            (
                "rule",
                "prec.link.sandwich",
                "{B1} goes after {A1}, and {A2} goes before {B2}",
                {"A1": [35], "B1": [40], "A2": [40], "B2": [41]},
            )
        ],
        (),
        [seq(35, 40), seq(40, 41)],
    ),
    # 6. contrast and ellipsis with ids of role none
    (
        "Robot 11 is allowed at depot 2, but robot 12 is not.",
        [
            (
                "rule",
                "safety.but_not",
                "{xR} is allowed at {P}, but {R} {is|are:R} not",
                {"xR": [11], "P": [("depot", 2)], "R": [12]},
            )
        ],
        (),
        [safe(12, D + 2)],
    ),
    (
        "Robot 5 may visit task 9, but robot 6 must not.",
        [
            (
                "rule",
                "safety.but_not",
                "{xR} may visit {P}, but {R} must not",
                {"xR": [5], "P": [("task", 9)], "R": [6]},
            )
        ],
        (),
        [safe(6, T + 9)],
    ),
    (
        "Robot 9 is fine at depot 2 but must stay out of depot 3.",
        [
            (
                "rule",
                "safety.fine_but",
                "{R} {is|are:R} fine at {xP} but must stay out of {P}",
                {"R": [9], "xP": [("depot", 2)], "P": [("depot", 3)]},
            )
        ],
        (),
        [safe(9, D + 3)],
    ),
    (
        "Let bot 8 do task 4, but keep it away from task 5.",
        [
            (
                "rule",
                "safety.let_do",
                "let {R} do {xT}, but keep {it|them:R} away from {P}",
                {"R": [8], "xT": [4], "P": [("task", 5)]},
            )
        ],
        [BOT],
        [safe(8, T + 5)],
    ),
    (
        "Unit 1 can visit anything except tasks 4 and 9.",
        [
            (
                "rule",
                "safety.except",
                "{R} can visit anything except {P}",
                {"R": [1], "P": [("task", 4), ("task", 9)]},
            )
        ],
        [UNIT],
        [safe(1, T + 4), safe(1, T + 9)],
    ),
    (
        "Task 7 has to wait for task 3, but task 6 doesn't.",
        [
            (
                "rule",
                "prec.but_not",
                "{B} {has|have:B} to wait for {A}, but {xT} doesn't",
                {"B": [7], "A": [3], "xT": [6]},
            )
        ],
        (),
        [seq(3, 7)],
    ),
    (
        "Robot 2 is no longer banned from depot 1.",
        [("none", "{r} is no longer banned from {p}.", {"r": ("robot", 2), "p": ("depot", 1)})],
        (),
        [],
    ),
    (  # a distractor and a rule in one sentence
        "Robot 4 may visit depot 1, but robot 7 must avoid task 3.",
        [
            ("none", "{r} may visit {p}.", {"r": ("robot", 4), "p": ("depot", 1)}),
            ", but ",  # mix.but_before: "{d}, but {s}"
            ("rule", "safety.avoid", "{R} must avoid {P}", {"R": [7], "P": [("task", 3)]}),
        ],
        (),
        [safe(7, T + 3)],
    ),
    # 7. two statements in one sentence
    (
        "T15 then T16, and T20 then T21.",
        [
            ("chain", "chain.then", grammar.ChainForm("", " then ", " then "), [15, 16], 0),
            ", and ",
            ("chain", "chain.then", grammar.ChainForm("", " then ", " then "), [20, 21], 1),
        ],
        [TEE],
        [seq(15, 16), seq(20, 21)],
    ),
    (
        "Task 9 waits for task 3, and task 10 waits for task 9.",
        [
            (
                "rule",
                "prec.link.waits",
                "{B1} waits for {A1}, and {B2} waits for {A2}",
                {"A1": [3], "B1": [9], "A2": [9], "B2": [10]},
            )
        ],
        (),
        [seq(3, 9), seq(9, 10)],
    ),
    # 8. everyday verbs for safety
    (
        "Robot 3 can't go near depot 2.",
        [("rule", "safety.go_near", "{R} can't go near {P}", {"R": [3], "P": [("depot", 2)]})],
        (),
        [safe(3, 2)],
    ),
    (
        "Robot 3 has no business at task 7.",
        [
            (
                "rule",
                "safety.no_business",
                "{R} {has|have:R} no business at {P}",
                {"R": [3], "P": [("task", 7)]},
            )
        ],
        (),
        [safe(3, T + 7)],
    ),
    (
        "Robot 3 must never be sent to depot 1.",
        [
            (
                "rule",
                "safety.never_sent",
                "{R} must never be sent to {P/or}",
                {"R": [3], "P": [("depot", 1)]},
            )
        ],
        (),
        [safe(3, 1)],
    ),
    (
        "Keep robots 1 and 2 off task 6.",
        [("rule", "safety.keep_off", "keep {R} off {P}", {"R": [1, 2], "P": [("task", 6)]})],
        (),
        [safe(1, T + 6), safe(2, T + 6)],
    ),
    (
        "Route robot 5 around depot 3.",
        [("rule", "safety.route_around", "route {R} around {P}", {"R": [5], "P": [("depot", 3)]})],
        (),
        [safe(5, 3)],
    ),
    (
        "Robot 6 is not to enter task 2.",
        [
            (
                "rule",
                "safety.not_to",
                "{R} {is|are:R} not to enter {P/or}",
                {"R": [6], "P": [("task", 2)]},
            )
        ],
        (),
        [safe(6, T + 2)],
    ),
    (
        "Robot 6 shouldn't go to depot 0.",
        [
            (
                "rule",
                "safety.contracted",
                "{R} shouldn't go to {P/or}",
                {"R": [6], "P": [("depot", 0)]},
            )
        ],
        (),
        [safe(6, 0)],
    ),
    (
        "Robot 6 mustn't visit task 12.",
        [
            (
                "rule",
                "safety.contracted",
                "{R} mustn't visit {P/or}",
                {"R": [6], "P": [("task", 12)]},
            )
        ],
        (),
        [safe(6, T + 12)],
    ),
    (
        "Robot 7 is restricted from depot 2.",
        [
            (
                "rule",
                "safety.restricted",
                "{R} {is|are:R} restricted from {P}",
                {"R": [7], "P": [("depot", 2)]},
            )
        ],
        (),
        [safe(7, 2)],
    ),
    (
        "Robot 8 is not cleared for task 1.",
        [
            (
                "rule",
                "safety.not_cleared",
                "{R} {is|are:R} not cleared for {P/or}",
                {"R": [8], "P": [("task", 1)]},
            )
        ],
        (),
        [safe(8, T + 1)],
    ),
    # 9. pronouns inside one sentence
    (
        "Robot 3: keep it out of depot 2.",
        [
            (
                "rule",
                "safety.pronoun",
                "{R}: keep {it|them:R} out of {P}",
                {"R": [3], "P": [("depot", 2)]},
            )
        ],
        (),
        [safe(3, 2)],
    ),
    (
        "As for robots 3 and 4, they must never enter task 9.",
        [
            (
                "rule",
                "safety.pronoun",
                "as for {R}, {it|they:R} must never enter {P/or}",
                {"R": [3, 4], "P": [("task", 9)]},
            )
        ],
        (),
        [safe(3, T + 9), safe(4, T + 9)],
    ),
]


@pytest.mark.parametrize(
    ("text", "pieces", "nouns", "clauses"), EXAMPLES, ids=[e[0] for e in EXAMPLES]
)
def test_constructions_say_what_they_mean(text, pieces, nouns, clauses):
    """Each construction renders as the example, and expand() of its spans is the answer."""
    got, spans = say([*pieces, "."], nouns)
    assert got == text
    assert expand(groups_from_spans(got, spans), BIG) == clauses
    groups = [s["group"] for s in spans if s["role"] != "none"]
    assert groups == sorted(groups), "a group's numbers are contiguous"


def test_a_number_of_role_none_is_not_a_rule_id():
    """In a contrast, the other robot, place or task is role none and in no group."""
    _, spans = say(
        [
            (
                "rule",
                "safety.but_not",
                "{xR} is allowed at {P}, but {R} {is|are:R} not",
                {"xR": [11], "P": [("depot", 2)], "R": [12]},
            )
        ]
    )
    assert [(s["role"], s["group"]) for s in spans] == [("none", -1), ("depot", 0), ("robot", 0)]


def test_every_row_is_a_sequence_of_tagger_statements(corpus, tests_splits):
    """The tagger's B-/I- labels of every row are admissible and expand to the answer.

    Its decoder opens a statement at a group's first number and continues it up to the next
    statement, so a group's numbers must be contiguous among the rule numbers of the text.
    """
    rows = all_rows(corpus) + tests_splits["simple"] + tests_splits["hard"]
    for row in rows:
        text, env = text_of(row), env_of(row)
        tokens = tagging.tokenize(text)
        labels = tagging.labels_from_spans(tokens, row["spans"])
        state = ("", False, False)
        for label in labels:
            state = tagging._advance(state, label)
            assert state is not None, text
        assert tagging._complete(state), text
        assert tagging.expand(tokens, labels, env) == answer_of(row), text


NEW_RULE_IDIOMS = [
    i
    for i in IDIOMS
    if i.startswith(("safety.", "prec.", "chain.", "mix."))
    and i
    not in {
        *("safety.never", "safety.must_not", "safety.may_not", "safety.keep_away"),
        *("safety.banned", "safety.stay_out", "safety.not_allowed", "safety.forbidden"),
        *("safety.avoid", "safety.off_limits", "safety.set_foot", "safety.no_access"),
        *("safety.keep_clear", "safety.do_not_send", "safety.no_circumstances"),
        *("safety.not_permitted", "safety.closed_to", "safety.prohibited", "safety.no_entry"),
        *("safety.let_near", "safety.cant_go", "safety.keep_out", "safety.so_there"),
        *("safety.barred", "safety.steer_clear", "safety.no_go", "safety.out_of_bounds"),
        *("safety.kept_out", "prec.before", "prec.after", "prec.prior_to", "prec.only_once"),
        *("prec.not_until", "prec.first_then", "prec.depends_on", "prec.prerequisite"),
        *("prec.wait_for", "prec.cannot_start", "prec.ahead_of", "prec.precede"),
        *("prec.requires_first", "prec.blocked_until", "prec.wait_till", "prec.so_wait"),
        *("prec.earlier_than", "prec.contingent_on", "prec.hold_off", "prec.in_advance_of"),
        *("chain.then", "chain.first_finally", "chain.in_that_order", "chain.order_listed"),
        *("chain.in_sequence", "chain.followed_by", "chain.start_end", "chain.after_that"),
        *("chain.sequence_is", "chain.arrow", "chain.so_line", "chain.and_then"),
        *("chain.order_given", "chain.sequentially"),
    }
]


def test_new_constructions_have_a_fifth_held_out():
    """About a fifth of the new rule idioms (and sentence mixers) are held out."""
    assert len(NEW_RULE_IDIOMS) >= 40
    share = sum(IDIOMS[i] is not None for i in NEW_RULE_IDIOMS) / len(NEW_RULE_IDIOMS)
    assert 0.15 <= share <= 0.3


def test_markers_are_literal_in_their_entry_and_nowhere_else():
    """A held-out marker is in every template of its entry and in no other entry's."""

    def texts(e):
        if isinstance(e, grammar.Idiom):
            return [*e.full, *e.brief]
        if isinstance(e, grammar.ChainIdiom):  # its last joiner and suffix are always used
            return [f.prefix + f.last + f.suffix for f in (*e.full, *e.brief)]
        return [e.text]

    for e in grammar.entries():
        for text in texts(e):
            low = text.casefold()
            assert e.marker is None or e.marker in low, (e.id, text)
            assert not {m for m in HELD_OUT if m in low and m != e.marker}, (e.id, text)


def test_train_and_hard_use_the_new_constructions(corpus, tests_splits):
    """Every new idiom that is not held out reaches train; the hard split has every one."""
    train = {i for r in corpus["train"][1] for i in r["meta"]["idioms"]}
    hard = {i for r in tests_splits["hard"] for i in r["meta"]["idioms"]}
    assert {i for i in NEW_RULE_IDIOMS if IDIOMS[i] is None} <= train
    assert set(NEW_RULE_IDIOMS) <= hard
    share = sum(
        any(i in NEW_RULE_IDIOMS for i in r["meta"]["idioms"]) for r in corpus["train"][1]
    ) / len(corpus["train"][1])
    assert 0.35 < share < 0.75  # a mix: the older idioms keep their place


def test_contrasts_and_mixed_sentences_stay_out_of_simple_rows(tests_splits):
    """Idioms with ids of role none, and rule-plus-distractor sentences, are for hard rows."""
    hard_only = {e.id for e in grammar.entries() if getattr(e, "hard_only", False)}
    assert {"safety.but_not", "safety.fine_but", "safety.let_do", "prec.but_not"} <= hard_only
    for row in tests_splits["simple"]:
        assert not hard_only & set(row["meta"]["idioms"])
        assert not any(i.startswith("mix.") for i in row["meta"]["idioms"])
    used = Counter(i for r in tests_splits["hard"] for i in r["meta"]["idioms"])
    assert all(used[i] > 0 for i in hard_only)


def test_linked_pairs_share_a_task_and_a_sentence(tests_splits):
    """A linked pair names its middle task in both statements, in one sentence."""
    found = 0
    for row in tests_splits["hard"] + tests_splits["simple"]:
        if not any(i.startswith("prec.link.") for i in row["meta"]["idioms"]):
            continue
        groups = groups_from_spans(text_of(row), row["spans"])
        pairs = [
            (g, h)
            for g, h in itertools.pairwise(groups)
            if {r for r, _ in g} == {r for r, _ in h} == {"pred", "succ"}
            and [n for r, n in g if r == "succ"] == [n for r, n in h if r == "pred"]
        ]
        assert pairs, text_of(row)
        found += 1
    assert found > 20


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


_MENTION = r"(?:[a-z]+ ){0,2}(?:no\. )?#?[a-z]?\d+"  # "robot 3", "delivery point #4", "T5"


def test_rule_idiom_ids_are_unique():
    """No two rule idioms share an id (``IDIOMS`` is keyed by it; distractors share theirs)."""
    rules = (grammar.Idiom, grammar.ChainIdiom)
    ids = Counter(e.id for e in grammar.entries() if isinstance(e, rules))
    assert [i for i, n in ids.items() if n > 1] == []
