"""WordNet sense features: the wndb reader, the sense table, and the tagger that reads it."""

from __future__ import annotations

import numpy as np
import pytest

from nl2ltl.model import Tagger
from nl2ltl.senses import SenseTable, SenseTableError, build_table, default_table, sense_bags
from nl2ltl.tagging import tokenize
from nl2ltl.wndb import WordNetDB, WordNetError

# A miniature WordNet: "forbid"/"prohibit" share a synset whose hypernym is "command"; "bar" is a
# second synset under "command"; "wait"/"hold_off" share one; "stay_away" is a collocation.
_DATA = {
    "v": (
        "00000010 32 v 02 forbid 0 prohibit 0 001 @ 00000040 v 0000 | not allow  \n"
        "00000020 32 v 02 wait 0 hold_off 0 000 | stay put  \n"
        "00000030 32 v 02 bar 0 debar 0 001 @ 00000040 v 0000 | keep out  \n"
        "00000040 32 v 01 command 0 000 | order  \n"
        "00000050 32 v 01 stay_away 0 001 @ 00000040 v 0000 | keep off  \n"
        "00000060 32 v 01 stay 0 001 @ 00000040 v 0000 | remain  \n"
    ),
    "n": "", "a": "", "r": "",
}  # fmt: skip
_INDEX = {
    "v": (
        "bar v 1 1 @ 1 0 00000030  \n"
        "command v 1 0 1 0 00000040  \n"
        "debar v 1 1 @ 1 0 00000030  \n"
        "forbid v 1 1 @ 1 0 00000010  \n"
        "hold_off v 1 0 1 0 00000020  \n"
        "prohibit v 1 1 @ 1 0 00000010  \n"
        "stay v 1 1 @ 1 0 00000060  \n"
        "stay_away v 1 1 @ 1 0 00000050  \n"
        "wait v 1 0 1 0 00000020  \n"
    ),
    "n": "", "a": "", "r": "",
}  # fmt: skip
_EXC = {"v": "barred bar\nforbade forbid\n", "n": "", "a": "", "r": ""}


@pytest.fixture
def db() -> WordNetDB:
    return WordNetDB.from_text(index=_INDEX, data=_DATA, exceptions=_EXC)


def test_the_reader_gives_senses_lemmas_pointers_and_exceptions(db):
    assert db.senses("prohibit") == [("v", 10)]
    assert db.lemmas(("v", 20)) == ("wait", "hold_off")
    assert db.pointers(("v", 30), "@") == [("v", 40)]
    assert db.exceptions["barred"] == ("bar",)


def test_reading_a_folder_without_wordnet_says_what_to_install(tmp_path):
    with pytest.raises(WordNetError, match="wordnet-base"):
        WordNetDB.read(tmp_path)


def test_a_word_unseen_in_training_shares_the_senses_of_its_trained_synonym(db):
    """Only "forbid" and "wait" occur in training; "prohibit" and "hold off" still get
    their senses, and "bar" shares the hypernym "command" with "forbid"."""
    table = build_table(db, [tokenize("Forbid task 3 and wait.")])
    assert table.size == 3  # forbid's synset, its hypernym, wait's synset
    assert set(table.word_senses("prohibit")) == set(table.word_senses("forbid"))
    assert table.token_senses(tokenize("hold off"))[0] == table.word_senses("wait")
    assert set(table.word_senses("barred")) & set(table.word_senses("forbid"))
    assert table.word_senses("debar") == table.word_senses("bar")


def test_morphology_and_collocations_cover_inflected_and_multiword_forms(db):
    table = build_table(db, [tokenize("forbid wait")])
    forbid = table.word_senses("forbid")
    assert table.word_senses("forbids") == forbid  # suffix rule
    assert table.word_senses("forbade") == forbid  # WordNet's exception list
    assert table.word_senses("prohibited") == forbid
    # a collocation's senses reach every token it covers, with an inflected first word
    got = table.token_senses(tokenize("robot 2 stays away from depot 1"))
    assert got[2] == got[3] and got[2]  # "stays", "away"
    assert got[0] == [] and got[1] == []  # words without senses, numbers


def test_a_table_survives_a_file_round_trip_with_its_digest(db, tmp_path):
    table = build_table(db, [tokenize("forbid wait")])
    table.save(tmp_path / "s.json.gz")
    back = SenseTable.load(tmp_path / "s.json.gz")
    assert back == table and back.digest == table.digest
    (tmp_path / "bad.json.gz").write_text("nope")
    with pytest.raises(SenseTableError, match="not a readable sense table"):
        SenseTable.load(tmp_path / "bad.json.gz")


def test_the_shipped_table_links_idioms_to_their_everyday_synonyms():
    table = default_table()

    def senses(text: str) -> set[int]:
        return set(table.token_senses(tokenize(text))[0])

    assert senses("contingent on") & senses("dependent on")
    assert senses("hold off") & senses("wait")
    assert senses("barred") & senses("banned")


def test_sense_bags_sum_with_a_square_root_scale():
    ids, offsets, weights = sense_bags([[4, 5, 6, 7], [], [9]])
    assert ids.tolist() == [4, 5, 6, 7, 9] and offsets.tolist() == [0, 4, 4]
    assert np.allclose(weights, [0.5] * 4 + [1.0])


def test_the_numpy_tagger_with_senses_computes_what_the_torch_network_does(db):
    """The shipped forward pass (numpy) and the training network (torch) agree."""
    torch = pytest.importorskip("torch")
    from nl2ltl.corpus import generate_rows
    from nl2ltl.train import TrainConfig, _batch, _export, _featurize, _net, _rows_to_examples

    table = build_table(db, [tokenize("forbid wait")])
    cfg = TrainConfig(dim=8, hidden=8, buckets=64, senses=True)
    examples = _rows_to_examples(generate_rows(seed=3, split="train", count=4))
    examples.append(
        {**examples[0], "text": "Prohibit robot 2 from depot 1; hold off on task 4 till 3.",
         "tokens": tokenize("Prohibit robot 2 from depot 1; hold off on task 4 till 3.")}
    )  # fmt: skip
    examples[-1]["labels"] = [0] * sum(t.is_number for t in examples[-1]["tokens"])
    vocab = {"<pad>": 0, "<unk>": 1, "<num>": 2, "robot": 3, "task": 4}
    _featurize(examples, vocab, cfg, table)
    net = _net(cfg, len(vocab), table.size).eval()
    *inputs, _ = _batch(examples)
    with torch.no_grad():
        want = torch.log_softmax(net(*inputs), dim=1).numpy()
    tagger = Tagger(_export(net, vocab, cfg), vocab=vocab, buckets=64, layers=2, senses=table)
    got = np.concatenate([tagger.log_probs(ex["tokens"], ex["text"]) for ex in examples])
    assert np.allclose(got, want, atol=1e-4)


def test_a_tagger_refuses_weights_and_a_table_that_do_not_match(db):
    table = build_table(db, [tokenize("forbid wait")])
    weights = {"sense.weight": np.zeros((table.size + 2, 4), np.float32)}
    with pytest.raises(ValueError, match="rebuild one to match"):
        Tagger(weights, vocab={}, buckets=4, layers=1, senses=table)
    with pytest.raises(ValueError, match="needs its sense table"):
        Tagger(weights, vocab={}, buckets=4, layers=1)


def test_skipping_words_that_start_no_collocation_changes_no_feature():
    """The shortcut in token_senses (only try collocations at words that can start one) gives
    the features of the plain search over every position."""
    from nl2ltl.corpus import generate_rows
    from nl2ltl.schema import parse_user_message

    table = default_table()
    plain = SenseTable(forms=table.forms, exceptions=table.exceptions, size=table.size)
    object.__setattr__(plain, "_may_start", lambda word: True)
    for row in generate_rows(seed=5, split="hard", count=60):
        text, _ = parse_user_message(row["messages"][1]["content"])
        tokens = tokenize(text)
        assert table.token_senses(tokens) == plain.token_senses(tokens)
