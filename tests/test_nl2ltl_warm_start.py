"""``python -m nl2ltl.training.train --init FILE``: training that starts from a trained tagger
(tiny runs, a few seconds each)."""

from __future__ import annotations

import json

import pytest

TINY = ["--train-rows", "120", "--dev-rows", "20", "--hidden", "8", "--dim", "8"]
TINY += ["--buckets", "512", "--threads", "1"]


def _train(out, *flags):
    from nl2ltl.training.train import main

    return main(["--out", str(out), *TINY, *flags])


@pytest.fixture(scope="module")
def first(tmp_path_factory):
    """A tiny tagger trained from scratch on corpus seed 1."""
    pytest.importorskip("torch")
    out = tmp_path_factory.mktemp("warm") / "first.safetensors"
    assert _train(out, "--epochs", "2") == 0
    return out


def test_a_warm_start_begins_as_the_tagger_it_starts_from_and_keeps_its_vocabulary(
    first, tmp_path
):
    """Trained on another corpus draw at a vanishing learning rate, the warm-started tagger
    keeps every word id of the first one, appends the new draw's words, marks every n-gram
    bucket the first one marked, and reads every text as the first one does, new words
    included (their rows start as the unknown word's); its log records the start as epoch 0."""
    import numpy as np

    from nl2ltl.model import UNK, Tagger
    from nl2ltl.tagging import tokenize

    out = tmp_path / "warm.safetensors"
    assert _train(out, "--init", str(first), "--corpus-seed", "2", "--epochs", "1",
                  "--lr", "1e-30") == 0
    a, b = Tagger.load(first), Tagger.load(out)
    assert all(b.vocab[w] == i for w, i in a.vocab.items())
    new = [w for w in b.vocab if w not in a.vocab]
    assert new and min(b.vocab[w] for w in new) == len(a.vocab)
    assert np.array_equal(b.w["word.weight"][b.vocab[new[0]]], a.w["word.weight"][UNK])
    assert a._trained is not None and b._trained is not None
    assert not (a._trained & ~b._trained).any() and b._trained.sum() >= a._trained.sum()
    text = f"Robot 1 must avoid task 2; {' '.join(new[:3])} task 3 before task 4."
    toks = tokenize(text)
    assert np.allclose(a.log_probs(toks, text), b.log_probs(toks, text), atol=1e-4)
    log = json.loads(out.with_suffix(".json").read_text())
    assert [h["epoch"] for h in log["history"]] == [0, 1]
    assert log["config"]["init"] == str(first)


def test_a_warm_start_moves_the_weights_and_reads_a_member_of_an_ensemble(first, tmp_path):
    """At a usual learning rate the weights move; ``--init-member K`` starts from member K of
    an ensemble file, which then trains as that member alone would."""
    import numpy as np

    from nl2ltl.model import Tagger
    from nl2ltl.training.train import main

    ens = tmp_path / "ens.safetensors"
    assert main(["--out", str(ens), "--combine", str(first), str(first)]) == 0
    one, two = tmp_path / "one.safetensors", tmp_path / "two.safetensors"
    flags = ["--corpus-seed", "2", "--epochs", "1", "--lr", "1e-2"]
    assert _train(one, "--init", str(first), *flags) == 0
    assert _train(two, "--init", str(ens), "--init-member", "1", *flags) == 0
    a, b, c = Tagger.load(first), Tagger.load(one), Tagger.load(two)
    moved = np.abs(b.w["gru.l0.weight_hh"] - a.w["gru.l0.weight_hh"]).max()
    assert moved > 1e-4
    assert all(np.allclose(b.w[k], c.w[k]) for k in b.w)


def test_a_warm_start_refuses_another_architecture_or_a_missing_member(first, tmp_path, capsys):
    out = tmp_path / "x.safetensors"
    from nl2ltl.training.train import main

    wide = [*TINY[:5], "16", *TINY[6:]]  # --hidden 16 against the first tagger's 8
    assert main(["--out", str(out), *wide, "--init", str(first)]) == 2
    assert "--hidden 8: give those options" in capsys.readouterr().err
    assert _train(out, "--init", str(first), "--init-member", "1") == 2
    assert "has 1 member(s), no member 1" in capsys.readouterr().err
    assert _train(out, "--init-member", "1") == 2
    assert "add init (--init)" in capsys.readouterr().err
    assert not out.exists()
