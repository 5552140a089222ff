"""The tagging layer: tokens, labels from spans, constrained decoding, expansion order."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from nl2ltl.corpus import generate_rows
from nl2ltl.lexicon import number_cues
from nl2ltl.schema import Environment, parse_user_message
from nl2ltl.tagging import (
    _MAX_RUNS,
    _START,
    LABELS,
    NO_CUES,
    Cues,
    _advance,
    _complete,
    decode,
    expand,
    labels_from_spans,
    tokenize,
)

ENV = Environment(num_agents=10, num_tasks=20, num_depots=3)


def L(name: str) -> int:
    return LABELS.index(name)


def test_tokens_split_glued_ids_and_keep_offsets():
    """R3 / T12 / #4 split into a word and a number; offsets point back into the text."""
    text = "R3, avoid T12 and #4 by 14:30."
    toks = tokenize(text)
    nums = [t for t in toks if t.is_number]
    assert [t.value for t in nums] == [3, 12, 4, 14, 30]
    assert [text[t.start : t.end] for t in nums] == ["3", "12", "4", "14", "30"]
    assert nums[0].attached and nums[1].attached and not nums[2].attached


def test_labels_from_spans_mark_the_first_id_of_each_group():
    """The first number of a group is B-, the rest I-; numbers without a role are none."""
    text = "Robots 3 and 4 avoid task 5; 2 crates."
    toks = tokenize(text)
    spans = [
        {"start": 7, "end": 8, "role": "robot", "group": 0},
        {"start": 13, "end": 14, "role": "robot", "group": 0},
        {"start": 26, "end": 27, "role": "task", "group": 0},
        {"start": 29, "end": 30, "role": "none", "group": -1},
    ]
    assert labels_from_spans(toks, spans) == [L("B-robot"), L("I-robot"), L("I-task"), 0]


def test_expansion_is_robot_major_and_in_order_of_mention():
    """Safety statements expand robot-major, precedences pred-major, chains pairwise."""
    toks = tokenize("task 5 off limits to robots 3 and 4; 1 then 2 then 7; 8 and 9 before 10")
    labels = [
        L("B-task"),
        L("I-robot"),
        L("I-robot"),
        L("B-chain"),
        L("I-chain"),
        L("I-chain"),
        L("B-pred"),
        L("I-pred"),
        L("I-succ"),
    ]
    got = expand(toks, labels, ENV)
    assert got == [
        {"type": "safety", "agent_id": 3, "node_id": 8},
        {"type": "safety", "agent_id": 4, "node_id": 8},
        {"type": "sequential", "predecessor_task_id": 1, "successor_task_id": 2},
        {"type": "sequential", "predecessor_task_id": 2, "successor_task_id": 7},
        {"type": "sequential", "predecessor_task_id": 8, "successor_task_id": 10},
        {"type": "sequential", "predecessor_task_id": 9, "successor_task_id": 10},
    ]


def _valid(labels: list[int], cues: list[Cues] | None = None) -> bool:
    """Complete statements, and (with ``cues``) no third run without an ellipsis before it, no
    run of predecessors or successors across an ordering word, only chain labels before a chain
    idiom and no turn from one kind of mention to the other across a bare "and": the rules,
    written out."""
    state = _START
    for i, lab in enumerate(labels):
        nxt = _advance(state, lab)
        if nxt is None:
            return False
        if cues is not None and cues[i].chain_idiom_after and not LABELS[lab].endswith("-chain"):
            return False
        if cues is not None and LABELS[lab].startswith("I-"):
            turns = nxt[4] > state[4]
            if turns and nxt[4] == _MAX_RUNS and not cues[i].ellipsis_before:
                return False
            if not turns and nxt[0] == "sequential" and cues[i].order_word_before:
                return False
            if turns and cues[i].and_before:
                return False
        state = nxt
    return _complete(state)


CUES = st.builds(
    Cues,
    ellipsis_before=st.booleans(),
    order_word_before=st.booleans(),
    chain_idiom_after=st.booleans(),
    and_before=st.booleans(),
)


def _runs(labels: list[int]) -> list[int]:
    """How many runs of one kind each statement's mentions make."""
    out: list[int] = []
    last = ""
    for lab in labels:
        if lab == 0:
            continue
        bi, role = LABELS[lab].split("-", 1)
        kind = "place" if role in ("task", "depot", "node") else role
        if bi == "B":
            out.append(1)
        elif kind != last:
            out[-1] += 1
        last = kind
    return out


@settings(max_examples=200, deadline=None)
@given(
    st.integers(0, 8).flatmap(
        lambda n: st.lists(
            st.lists(st.floats(-20, 0), min_size=len(LABELS), max_size=len(LABELS)),
            min_size=n,
            max_size=n,
        )
    )
)
def test_decoding_only_returns_complete_statements(rows):
    """Whatever the scores, the decoded labels form complete statements (every output expands
    into well-formed clauses), and no valid sequence scores higher (checked by brute force on
    short inputs)."""
    lp = np.array(rows, dtype=float).reshape(len(rows), len(LABELS))
    labels = decode(lp)
    assert len(labels) == len(rows) and _valid(labels)
    if len(rows) <= 3:
        best = max(
            (sum(lp[i, lab] for i, lab in enumerate(seq)), seq)
            for seq in itertools.product(range(len(LABELS)), repeat=len(rows))
            if _valid(list(seq))
        )
        assert abs(sum(lp[i, lab] for i, lab in enumerate(labels)) - best[0]) < 1e-9


@settings(max_examples=200, deadline=None)
@given(
    st.integers(1, 7).flatmap(
        lambda n: st.tuples(
            st.lists(
                st.lists(st.floats(-20, 0), min_size=len(LABELS), max_size=len(LABELS)),
                min_size=n,
                max_size=n,
            ),
            st.lists(CUES, min_size=n, max_size=n),
        )
    )
)
def test_decoding_obeys_its_gates_and_is_still_the_best_sequence_that_does(case):
    """Whatever the scores and cues, no statement's mentions make more than three runs ("R10 ...
    D3 and R11 ... D4" is two rules), a third run starts only after an ellipsis, a run of
    predecessors or successors never goes on across an ordering word, a number before a chain
    idiom is a chain's, no statement turns across a bare "and", and no sequence that obeys these
    rules scores higher (brute force on short inputs). Where no sequence obeys the cues, they
    are dropped."""
    rows, cues = case
    lp = np.array(rows, dtype=float).reshape(len(rows), len(LABELS))
    labels = decode(lp, cues=cues)
    if not _valid(labels, cues):  # only when nothing obeys them: then they are dropped
        assert labels == decode(lp)
        if len(rows) <= 2:
            every = itertools.product(range(len(LABELS)), repeat=len(rows))
            assert not any(_valid(list(seq), cues) for seq in every)
        return
    assert all(r <= 3 for r in _runs(labels))
    if len(rows) <= 2:
        best = max(
            sum(lp[i, lab] for i, lab in enumerate(seq))
            for seq in itertools.product(range(len(LABELS)), repeat=len(rows))
            if _valid(list(seq), cues)
        )
        assert abs(sum(lp[i, lab] for i, lab in enumerate(labels)) - best) < 1e-9


def test_decoding_with_every_gate_open_is_decoding_without_gates():
    """No cues means open ones: every number may start a third run or join the run before it."""
    rng = np.random.default_rng(0)
    for _ in range(50):
        lp = np.log(rng.dirichlet(np.ones(len(LABELS)), size=int(rng.integers(1, 9))))
        assert decode(lp) == decode(lp, cues=[NO_CUES] * len(lp))


def test_decoding_refuses_cues_of_the_wrong_length():
    with pytest.raises(ValueError, match="cues has 1 entries for 2 numbers"):
        decode(np.zeros((2, len(LABELS))), cues=[NO_CUES])


@pytest.mark.parametrize("split", ["train", "hard"])
def test_the_cues_never_block_a_reading_of_the_corpus(split):
    """Every generated row's own labels obey the rules its cues set: given them as certain scores,
    the decoder returns them unchanged."""
    for row in generate_rows(seed=3, split=split, count=300):
        text, _ = parse_user_message(row["messages"][1]["content"])
        tokens = tokenize(text)
        gold = labels_from_spans(tokens, row["spans"])
        if not gold:
            continue
        lp = np.full((len(gold), len(LABELS)), -50.0)
        lp[np.arange(len(gold)), gold] = 0.0
        assert decode(lp, cues=number_cues(text, tokens)) == gold, text


def test_a_number_named_by_a_noun_takes_only_that_nouns_roles():
    """After "robot", "job", "depot" (or "R3", "T12", "D2") a number is that kind of id or none:
    the decoder never reads "R3" as a depot, even where the network would."""
    text = "Treat job 100 as no-go for R3 and R15!"
    tokens = tokenize(text)
    cues = number_cues(text, tokens)
    assert [c.noun for c in cues] == ["task", "robot", "robot"]
    # log-probabilities that favour reading R3 as a depot and job 100 as no id
    lp = np.full((3, len(LABELS)), -10.0)
    lp[0, LABELS.index("none")] = 0.0
    lp[0, LABELS.index("B-task")] = -1.0
    lp[1, LABELS.index("B-depot")] = 0.0
    lp[1, LABELS.index("B-robot")] = -2.0
    lp[2, LABELS.index("B-robot")] = 0.0
    lp[2, LABELS.index("I-robot")] = -1.0
    roles = [LABELS[i] for i in decode(lp, cues=cues)]
    assert "B-depot" not in roles and "I-depot" not in roles


def test_a_named_id_the_environment_lacks_is_an_error_not_skipped():
    """ "job 100" with 23 tasks is refused, naming the task, whatever the tagger makes of it."""
    from nl2ltl import UnknownIdError, translate

    with pytest.raises(UnknownIdError, match="task 100 does not exist"):
        translate(
            "Treat job 100 as no-go for R3 and R15!", num_agents=30, num_tasks=23, num_depots=4
        )
