"""The encoder tagger: number pieces, fine-tuning a (tiny, random) BERT end to end, loading,
translating, mixing with the shipped tagger, and its errors."""

from __future__ import annotations

import json

import numpy as np
import pytest

pytest.importorskip("torch")
pytest.importorskip("transformers")
pytest.importorskip("tokenizers")

from nl2ltl.corpus import generate_rows
from nl2ltl.encoder import (
    EncoderTagger,
    EncoderTaggerError,
    is_encoder_tagger,
    number_pieces,
)
from nl2ltl.llm.tiny import build_tiny_bert
from nl2ltl.model import TaggerMix
from nl2ltl.schema import Environment
from nl2ltl.tagging import LABELS, tokenize
from nl2ltl.training.train_encoder import EncoderTrainConfig, train_encoder
from nl2ltl.translate import get_translator


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    """A tiny random BERT fine-tuned for one epoch on 96 corpus rows."""
    root = tmp_path_factory.mktemp("enc")
    texts = [r["messages"][1]["content"] for r in generate_rows(seed=5, split="train", count=200)]
    base = build_tiny_bert(root / "base", texts)
    cfg = EncoderTrainConfig(
        base=str(base),
        train_rows=96,
        dev_rows=16,
        layers=1,
        head_hidden=16,
        epochs=1,
        batch_size=16,
        threads=1,
    )
    record = train_encoder(cfg, root / "tagger", log=lambda *_: None)
    return root / "tagger", record


def test_number_pieces_point_at_a_piece_inside_each_number():
    """Each number token maps to the first word piece that overlaps it."""
    text = "R3 must avoid T12 (ticket 874)."
    toks = tokenize(text)
    offsets = [
        (0, 0),
        (0, 1),
        (1, 2),
        (3, 7),
        (8, 13),
        (14, 15),
        (15, 17),
        (18, 19),
        (19, 25),
        (26, 28),
        (28, 29),
        (29, 30),
        (30, 31),
        (0, 0),
    ]
    pieces = number_pieces(toks, offsets)
    numbers = [t for t in toks if t.is_number]
    assert len(pieces) == len(numbers) == 3
    for t, k in zip(numbers, pieces, strict=True):
        s, e = offsets[k]
        assert s < t.end and e > t.start
    assert number_pieces(toks, offsets[:3])[1:] == [2, 2]  # cut off: the last piece


def test_training_writes_a_folder_that_loads_translates_and_mixes(trained):
    path, record = trained
    assert is_encoder_tagger(path) and len(record["history"]) == 1
    assert 0.0 <= record["best_dev_exact"] <= 1.0
    meta = json.loads((path / "config.json").read_text())["nl2ltl"]
    assert meta["config"]["layers"] == 1 and meta["epoch"] == 1
    tagger = EncoderTagger(path)
    text = "Robot 2 must never enter task 5; finish task 1 before task 3."
    lp = tagger.log_probs(tokenize(text), text)
    assert lp.shape == (4, len(LABELS))
    assert np.allclose(np.exp(lp).sum(axis=1), 1.0, atol=1e-4)
    plain = EncoderTagger(path, quantize=False).log_probs(tokenize(text), text)
    assert plain.shape == lp.shape
    env = Environment(num_agents=4, num_tasks=8, num_depots=2)
    for spec in (f"encoder:{path}", f"mix:default+encoder:{path}"):
        out = get_translator(spec).translate(text, env)
        assert isinstance(out, list)  # every output parses (decoding is constrained)
        assert get_translator(spec).translate("no numbers here", env) == []


def test_a_mix_averages_its_members_probabilities(trained):
    """mix's log-probabilities are the log of the mean of its members' probabilities."""
    path, _ = trained
    enc = EncoderTagger(path)
    shipped = get_translator("default").tagger  # type: ignore[attr-defined]
    text = "Task 4 has to wait for task 7, and unit 1 is barred from depot 0."
    toks = tokenize(text)
    mixed = TaggerMix([shipped, enc]).log_probs(toks, text)
    want = np.log((np.exp(shipped.log_probs(toks, text)) + np.exp(enc.log_probs(toks, text))) / 2)
    assert np.allclose(mixed, want, atol=1e-5)


def test_errors_say_what_is_wrong(tmp_path, trained):
    path, _ = trained
    with pytest.raises(EncoderTaggerError, match="not an encoder tagger folder"):
        EncoderTagger(tmp_path)
    broken = tmp_path / "broken"
    broken.mkdir()
    (broken / "config.json").write_text((path / "config.json").read_text())
    with pytest.raises(EncoderTaggerError, match=r"model\.safetensors is missing"):
        EncoderTagger(broken)
    with pytest.raises(ValueError, match="two or more taggers"):
        get_translator("mix:default")
    with pytest.raises(ValueError, match="unknown tagger"):
        get_translator("mix:default+rules")
    with pytest.raises(ValueError, match="layers must be an int >= 1"):
        EncoderTrainConfig(layers=0)
