"""The word classes given to the tagger (nl2ltl.lexicon)."""

from __future__ import annotations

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


def test_the_numpy_tagger_with_rule_roles_computes_what_the_torch_network_does(tmp_path):
    torch = pytest.importorskip("torch")
    from nl2ltl.model import Tagger
    from nl2ltl.training.examples import rows_to_examples
    from nl2ltl.training.network import export_weights, make_batch, network
    from nl2ltl.training.train import TrainConfig, _featurize, _save

    cfg = TrainConfig(dim=8, hidden=8, buckets=64, rule_roles=True)
    examples = rows_to_examples(generate_rows(seed=3, split="train", count=6))
    vocab = {"<pad>": 0, "<unk>": 1, "<num>": 2, "robot": 3, "task": 4}
    _featurize(examples, vocab, cfg)
    assert any(ex["roles"].any() for ex in examples)
    net = network(cfg, len(vocab)).eval()
    *inputs, _ = make_batch(examples)
    with torch.no_grad():
        want = torch.log_softmax(net(*inputs), dim=1).numpy()
    weights = export_weights(net)
    tagger = Tagger(weights, vocab=vocab, buckets=64, layers=2)
    got = np.concatenate([tagger.log_probs(ex["tokens"], ex["text"]) for ex in examples])
    assert np.allclose(got, want, atol=1e-4)
    _save(weights, vocab, cfg, tmp_path / "t.safetensors")
    assert "rule.weight" in Tagger.load(tmp_path / "t.safetensors").w  # in the file
