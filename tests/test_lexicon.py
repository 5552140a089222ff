"""The word classes given to the tagger (nl2ltl.lexicon)."""

from __future__ import annotations

import itertools
import json
import re

import numpy as np
import pytest

from nl2ltl import rules, translate
from nl2ltl.corpus import generate_rows
from nl2ltl.lexicon import CLASSES, lexicon_features, number_cues
from nl2ltl.tagging import tokenize


def _classes_of(text: str, word: str) -> set[str]:
    tokens = tokenize(text)
    feats = lexicon_features(text, tokens)
    (i,) = [i for i, t in enumerate(tokens) if text[t.start : t.end] == word]
    return {c for c, on in zip(CLASSES, feats[i], strict=True) if on}


def test_an_ordering_word_inside_a_chain_idiom_takes_only_the_idiom_class():
    """ "after" in "one after the other" means "in sequence"; elsewhere it reads backwards."""
    assert _classes_of("Do T1, T3 and T45 one after the other.", "after") == {"chain_idiom"}
    assert "rev" in _classes_of("Do T1 after T3.", "after")


def _plain(text: str, tokens) -> np.ndarray:
    """Each class's matches marked independently (the features before the chain-idiom rule)."""
    out = np.zeros((len(tokens), len(CLASSES)), np.float32)
    low = text.lower()
    for k, pattern in enumerate(rules.WORD_CLASSES.values()):
        for m in re.finditer(pattern, low):
            for i, t in enumerate(tokens):
                if t.start < m.end() and t.end > m.start():
                    out[i, k] = 1.0
    return out


@pytest.mark.parametrize("seed", [0, 1])
def test_the_training_corpus_reads_the_same_features_as_before_the_rule(seed):
    """The rule changes no phrase of the generated training corpus, so the shipped taggers,
    trained before it, see the features they were trained on."""
    for row in generate_rows(seed=seed, split="train", count=400):
        text = json.loads(row["messages"][1]["content"])["text"]
        tokens = tokenize(text)
        assert np.array_equal(lexicon_features(text, tokens), _plain(text, tokens)), text


def test_the_shipped_translator_reads_one_after_the_other_as_a_chain():
    """A row of the simple split (held-out idiom) that the rule turned from 96 < 6, 96 < 81."""
    text = "T96, t6, and t81 one after the other."
    got = translate(text, num_agents=4, num_tasks=100, num_depots=2)
    assert [(c["predecessor_task_id"], c["successor_task_id"]) for c in got] == [(96, 6), (6, 81)]


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("Task 5, task 6 and task 7 must be done one after another.", [True, True, True]),
        ("Before task 12, 18 and 19 must be done in that order.", [False, True, True]),
        ("Keep R4 clear of D2, and tasks 61 and 20 in that order.", [False, False, True, True]),
        ("R0 must avoid T1. T2, T4 in that order.", [False, False, True, True]),
    ],
)
def test_a_chain_idiom_marks_the_whole_list_before_it_but_no_lead_in_or_joined_clause(
    text, expected
):
    """The numbers of one written list ("5, task 6 and task 7") before a chain idiom are all the
    chain's; a number after "before" heads a lead-in, and ", and" joins two clauses."""
    assert [c.chain_idiom_after for c in number_cues(text, tokenize(text))] == expected


@pytest.mark.parametrize("seed", [11])
def test_rule_roles_mark_exactly_the_ids_of_the_rule_baselines_clauses(seed):
    """Every id of a clause the baseline gives lights its role on that number, and a number
    whose id no clause names lights nothing."""
    from nl2ltl.lexicon import RULE_ROLES, rule_roles
    from nl2ltl.schema import parse_user_message

    for row in generate_rows(seed=seed, split="hard", count=150):
        text, _ = parse_user_message(row["messages"][1]["content"])
        tokens = tokenize(text)
        feats = rule_roles(text, tokens)
        got = rules.RuleTranslator().roles(text)
        assert feats.shape == (len(tokens), len(RULE_ROLES))
        for i, t in enumerate(tokens):
            lit = {RULE_ROLES[k] for k in np.flatnonzero(feats[i])}
            assert lit == ({r for r, v in got if v == t.value} if t.is_number else set())


def test_rule_roles_by_kind_light_a_subset_and_only_numbers_the_baseline_reads_as_mentions():
    from nl2ltl.lexicon import rule_roles
    from nl2ltl.schema import parse_user_message

    for row in generate_rows(seed=12, split="hard", count=150):
        text, _ = parse_user_message(row["messages"][1]["content"])
        tokens = tokenize(text)
        plain, by_kind = rule_roles(text, tokens), rule_roles(text, tokens, by_kind=True)
        assert np.all(by_kind <= plain)
        spans = rules.mention_kinds(text)
        for i, t in enumerate(tokens):
            if by_kind[i].any():
                assert any(a <= t.start < b for a, b, _ in spans)
    text = "Robot 3 must avoid task 3; bring 3 pallets."
    tokens = tokenize(text)
    feats = rule_roles(text, tokens, by_kind=True)
    rows = [feats[i].astype(int).tolist() for i, t in enumerate(tokens) if t.is_number]
    assert rows == [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 0, 0]]


@pytest.mark.parametrize("by_kind", [False, True])
def test_the_numpy_tagger_with_rule_roles_computes_what_the_torch_network_does(by_kind, tmp_path):
    torch = pytest.importorskip("torch")
    from nl2ltl.model import Tagger
    from nl2ltl.train import (
        TrainConfig,
        _batch,
        _export,
        _featurize,
        _net,
        _rows_to_examples,
        _save,
    )

    cfg = TrainConfig(dim=8, hidden=8, buckets=64, rule_roles=True, rule_roles_by_kind=by_kind)
    examples = _rows_to_examples(generate_rows(seed=3, split="train", count=6))
    vocab = {"<pad>": 0, "<unk>": 1, "<num>": 2, "robot": 3, "task": 4}
    _featurize(examples, vocab, cfg)
    assert any(ex["roles"].any() for ex in examples)
    net = _net(cfg, len(vocab), 0).eval()
    *inputs, _ = _batch(examples)
    with torch.no_grad():
        want = torch.log_softmax(net(*inputs), dim=1).numpy()
    weights = _export(net, vocab, cfg)
    tagger = Tagger(weights, vocab=vocab, buckets=64, layers=2, rule_roles_by_kind=by_kind)
    got = np.concatenate([tagger.log_probs(ex["tokens"], ex["text"]) for ex in examples])
    assert np.allclose(got, want, atol=1e-4)
    _save(weights, vocab, cfg, tmp_path / "t.safetensors")
    assert Tagger.load(tmp_path / "t.safetensors").rule_roles_by_kind is by_kind  # in the file


def test_rule_roles_by_kind_needs_the_rule_roles():
    from nl2ltl.train import TrainConfig

    with pytest.raises(ValueError, match=r"add rule_roles=True \(--rule-roles\)"):
        TrainConfig(rule_roles_by_kind=True)


def test_blank_words_hide_only_words_no_class_covers_and_keep_numbers_and_labels():
    """With ``blank_words=1`` every word with letters that no word class covers loses its word
    id, n-grams and vector; class words, numbers, punctuation and labels are untouched."""
    pytest.importorskip("torch")
    from nl2ltl.model import UNK
    from nl2ltl.train import TrainConfig, _batch, _featurize
    from nl2ltl.vectors import WordVectors

    table = WordVectors(words=("robot", "never", "zebra"), matrix=np.eye(3, dtype=np.float16))
    text = "Robot 3 must never visit the zebra pen, task 4."
    tokens = tokenize(text)
    examples = [{"text": text, "tokens": tokens, "labels": [0, 0], "env": None, "answer": ""}]
    vocab = {"<pad>": 0, "<unk>": 1, "<num>": 2, "robot": 3, "never": 4, "zebra": 5, ",": 6}
    _featurize(examples, vocab, TrainConfig(buckets=64, vectors=True), vectors=table)
    plain = _batch(examples)
    blank = _batch(examples, blank_words=1.0, rng=np.random.default_rng(0))
    covered = examples[0]["lex"].any(axis=1)
    assert covered.any() and not covered.all()

    def bags(batch):  # the n-gram bag of each position
        grams, offsets = batch[1].tolist(), [*batch[2].tolist(), len(batch[1])]
        return [grams[a:b] for a, b in itertools.pairwise(offsets)]

    words, vec = blank[0].numpy()[0], blank[6].numpy()
    for i, t in enumerate(tokens):
        hidden = not covered[i] and not t.is_number and any(c.isalpha() for c in t.text)
        if hidden:
            assert words[i] == UNK and bags(blank)[i] == [0] and not vec[0, i].any()
        else:
            assert words[i] == plain[0].numpy()[0, i] and bags(blank)[i] == bags(plain)[i]
    assert any(t.text == "zebra" for t in tokens)  # a word no class covers, so it was hidden
    assert np.array_equal(blank[10].numpy(), plain[10].numpy())  # the labels
    with pytest.raises(ValueError, match=r"blank_words must be in \[0, 1\]"):
        TrainConfig(blank_words=1.5)
