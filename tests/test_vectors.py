"""Pretrained word vectors: the table, its file, building it from an encoder, and the tagger
that reads it (numpy forward pass = torch training network)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from nl2ltl.model import Tagger
from nl2ltl.tagging import tokenize
from nl2ltl.vectors import WordVectors, WordVectorsError, default_vectors


def _table() -> WordVectors:
    words = ("ban", "banned", "wait", "sequential", "robot")
    rng = np.random.default_rng(0)
    return WordVectors(words=words, matrix=rng.normal(size=(len(words), 6)), source="test")


def test_words_in_any_inflection_find_their_row_and_the_rest_are_zero():
    table = _table()
    got = table.token_vectors(tokenize("Robot 3 waits; bans sequentially, zzyzx"))
    rows = [table.row(w) for w in ("robot", "wait", "ban", "sequential")]
    m = table.matrix.astype(np.float32)
    assert np.array_equal(got[0], m[rows[0]])  # "Robot": case folded
    assert not got[1].any()  # a number
    assert np.array_equal(got[2], m[rows[1]])  # "waits" -> "wait"
    assert np.array_equal(got[4], m[rows[2]])  # "bans" -> "ban"
    assert np.array_equal(got[5], m[rows[3]])  # "sequentially" -> "sequential"
    assert not got[7].any()  # unknown word


@given(st.lists(st.text(alphabet="abcdefgh", min_size=1, max_size=6), unique=True, max_size=8))
def test_a_table_survives_a_file_round_trip_with_its_digest(tmp_path_factory, words):
    rng = np.random.default_rng(len(words))
    table = WordVectors(words=tuple(words), matrix=rng.normal(size=(len(words), 3)))
    path = tmp_path_factory.mktemp("v") / "v.safetensors"
    table.save(path)
    back = WordVectors.load(path)
    assert back.words == table.words and back.digest == table.digest
    assert np.array_equal(back.matrix, table.matrix)


def test_bad_tables_and_files_say_what_is_wrong(tmp_path):
    with pytest.raises(WordVectorsError, match="need a"):
        WordVectors(words=("a", "b"), matrix=np.zeros((3, 2)))
    with pytest.raises(WordVectorsError, match="distinct"):
        WordVectors(words=("a", "a"), matrix=np.zeros((2, 2)))
    (tmp_path / "bad.safetensors").write_text("nope")
    with pytest.raises(WordVectorsError, match="not a readable vector table"):
        WordVectors.load(tmp_path / "bad.safetensors")
    from safetensors.numpy import save_file

    save_file({"x": np.zeros(2, np.float32)}, str(tmp_path / "other.safetensors"))
    with pytest.raises(
        WordVectorsError, match=r"rebuild it with python -m nl2ltl\.training\.vectors"
    ):
        WordVectors.load(tmp_path / "other.safetensors")


def test_the_shipped_table_puts_held_out_idiom_words_next_to_their_synonyms():
    table = default_vectors()
    m = table.matrix.astype(np.float32)

    def cos(a: str, b: str) -> float:
        x, y = m[table.row(a)], m[table.row(b)]
        return float(x @ y / np.linalg.norm(x) / np.linalg.norm(y))

    assert cos("barred", "banned") > cos("barred", "wait") + 0.2
    assert cos("sequentially", "sequence") > cos("sequentially", "forbidden") + 0.2
    assert cos("although", "but") > cos("although", "depot") + 0.2


def test_building_from_an_encoder_embeds_every_word_once(tmp_path):
    pytest.importorskip("torch")
    pytest.importorskip("transformers")
    from nl2ltl.corpus import generate_rows
    from nl2ltl.llm.tiny import build_tiny_bert
    from nl2ltl.training.vectors import build_vectors, encoder_words

    texts = [r["messages"][1]["content"] for r in generate_rows(seed=5, split="train", count=60)]
    base = build_tiny_bert(tmp_path / "bert", texts)
    words = encoder_words(base)
    assert words and all(w.isalpha() and w.islower() for w in words)
    table = build_vectors(base, [*words, "Robot", "robot"], dims=8)
    again = build_vectors(base, [*words, "robot"], dims=8)
    assert table.dims == 8 and len(set(table.words)) == len(table.words)
    assert table.digest == again.digest  # deterministic, case folded, duplicates dropped
    assert abs(float(table.matrix.astype(np.float32).std()) - 1.0) < 0.01
    with pytest.raises(WordVectorsError, match="not a word-piece tokenizer"):
        encoder_words(tmp_path)


def test_the_numpy_tagger_with_vectors_computes_what_the_torch_network_does():
    torch = pytest.importorskip("torch")
    from nl2ltl.corpus import generate_rows
    from nl2ltl.training.examples import rows_to_examples
    from nl2ltl.training.network import export_weights, make_batch, network
    from nl2ltl.training.train import TrainConfig, _featurize

    table = _table()
    cfg = TrainConfig(dim=8, hidden=8, buckets=64, vectors=True)
    examples = rows_to_examples(generate_rows(seed=3, split="train", count=5))
    examples[0]["tokens"] = tokenize("Robot 3 is banned from task 4; ban it.")
    examples[0]["text"] = "Robot 3 is banned from task 4; ban it."
    examples[0]["labels"] = [0, 0]
    vocab = {"<pad>": 0, "<unk>": 1, "<num>": 2, "robot": 3, "task": 4}
    _featurize(examples, vocab, cfg, vectors=table)
    net = network(cfg, len(vocab), table.dims).eval()
    *inputs, _ = make_batch(examples)
    with torch.no_grad():
        want = torch.log_softmax(net(*inputs), dim=1).numpy()
    assert examples[0]["vec"][3].any()  # "banned" -> "ban"
    tagger = Tagger(
        export_weights(net),
        vocab=vocab,
        buckets=64,
        layers=2,
        vectors=table,
    )
    got = np.concatenate([tagger.log_probs(ex["tokens"], ex["text"]) for ex in examples])
    assert np.allclose(got, want, atol=1e-4)


def test_vector_dropout_hides_only_words_that_have_a_vector():
    pytest.importorskip("torch")
    from nl2ltl.corpus import generate_rows
    from nl2ltl.model import NUM, UNK
    from nl2ltl.training.examples import rows_to_examples
    from nl2ltl.training.network import make_batch
    from nl2ltl.training.train import TrainConfig, _featurize

    table = _table()
    examples = rows_to_examples(generate_rows(seed=3, split="train", count=8))
    vocab = {"<pad>": 0, "<unk>": 1, "<num>": 2, "robot": 3, "task": 4}
    _featurize(examples, vocab, TrainConfig(buckets=64, vectors=True), vectors=table)
    words = make_batch(examples, vector_dropout=1.0, rng=np.random.default_rng(0))[0].numpy()
    for b, ex in enumerate(examples):
        for i, t in enumerate(ex["tokens"]):
            has = table.row(t.text) is not None and not t.is_number
            if has:
                assert words[b, i] == UNK
            else:
                assert words[b, i] == ex["words"][i] or ex["words"][i] == NUM


def test_a_tagger_refuses_vectors_that_do_not_match_its_weights():
    table = _table()
    with pytest.raises(ValueError, match="rebuild one to match"):
        Tagger({"vec.weight": np.zeros((4, 5), np.float32)}, vocab={}, buckets=4, layers=1,
               vectors=table)  # fmt: skip
    with pytest.raises(ValueError, match="needs their table"):
        Tagger({"vec.weight": np.zeros((4, 6), np.float32)}, vocab={}, buckets=4, layers=1)
    with pytest.raises(ValueError, match="trained with word vectors"):
        Tagger.from_parts({}, {"vocab": "{}", "buckets": "4", "layers": "1", "vectors": "x"})


def test_an_ensemble_file_may_mix_a_vector_tagger_and_a_plain_one(tmp_path):
    """The shipped default is such a file: each member reads its own features, the file
    records the table's digest, and the ensemble is the mean of the members' probabilities."""
    pytest.importorskip("torch")
    from nl2ltl.model import TaggerEnsemble, combine, load_tagger
    from nl2ltl.training.network import export_weights, network
    from nl2ltl.training.train import TrainConfig, _save

    vectors = default_vectors()
    vocab = {"<pad>": 0, "<unk>": 1, "<num>": 2, "robot": 3, "task": 4}
    paths = []
    for i, with_vectors in enumerate((True, False)):
        cfg = TrainConfig(dim=8, hidden=8, buckets=64, vectors=with_vectors, seed=i)
        net = network(cfg, len(vocab), vectors.dims if with_vectors else 0)
        paths.append(tmp_path / f"m{i}.safetensors")
        _save(
            export_weights(net),
            vocab,
            cfg,
            paths[-1],
            vectors=vectors if with_vectors else None,
        )
    combine(paths, tmp_path / "ens.safetensors")
    ens = load_tagger(tmp_path / "ens.safetensors")
    assert isinstance(ens, TaggerEnsemble) and ens.members[0].vectors is vectors
    assert ens.members[1].vectors is None
    tokens = tokenize("Robot 2 is barred from task 5 until task 3 is done.")
    mean = np.mean([np.exp(m.log_probs(tokens)) for m in map(load_tagger, paths)], axis=0)
    assert np.allclose(np.exp(ens.log_probs(tokens)), mean, atol=1e-5)


def test_vector_options_without_vectors_are_refused_with_the_flag_to_add():
    from nl2ltl.training.train import TrainConfig, main

    with pytest.raises(ValueError, match=r"add vectors=True \(--vectors\)"):
        TrainConfig(vector_dropout=0.3)
    with pytest.raises(ValueError, match=r"vector_dropout must be in \[0, 1\]"):
        TrainConfig(vectors=True, vector_dropout=1.5)
    assert main(["--out", "x.safetensors", "--vector-dropout", "0.3"]) == 2
