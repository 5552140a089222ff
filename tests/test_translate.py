"""The shipped translator, the evaluation script, the training script and `nl2ltl translate`."""

from __future__ import annotations

import json

import pytest

from nl2ltl import UnknownIdError, get_translator, translate
from nl2ltl.cli import main
from nl2ltl.schema import Environment, chat_row
from nl2ltl.training.evaluate import evaluate, load_split, semantic_match
from nl2ltl.training.evaluate import main as evaluate_main
from nl2ltl.translate import TaggerTranslator, default_weights

ENV = {"num_agents": 12, "num_tasks": 30, "num_depots": 4}


def test_the_weights_ship_inside_the_package_and_are_small():
    """The default translator's weights, with the word-vector table its members read, are
    safetensors files inside the package, under 20 MB together."""
    from nl2ltl.vectors import DEFAULT_VECTORS

    files = [default_weights(), DEFAULT_VECTORS]
    assert all(p.is_file() and p.suffix == ".safetensors" for p in files)
    assert sum(p.stat().st_size for p in files) < 20_000_000
    assert all(p.read_bytes()[:8] != b"\x80\x04\x95" for p in files)  # not pickles


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("Robot 3 must never enter task 5.", [{"type": "safety", "agent_id": 3, "node_id": 9}]),
        (
            "Task 4 must be completed before task 9.",
            [{"type": "sequential", "predecessor_task_id": 4, "successor_task_id": 9}],
        ),
        ("Keep robot 2 out of depot 1.", [{"type": "safety", "agent_id": 2, "node_id": 1}]),
        ("Good morning, team!", []),
        ("", []),
    ],
)
def test_plain_commands(text, expected):
    """Plain commands of both families, a greeting and empty text translate as a reader would."""
    assert translate(text, **ENV) == expected


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("R1 is not allowed in D2 and R2 is not allowed in D3.", [(1, 2), (2, 3)]),
        ("Robot 0 must stay away from depot 1, and so must robot 5.", [(0, 1), (5, 1)]),
    ],
)
def test_a_rule_goes_on_after_it_is_complete_only_through_an_ellipsis(text, expected):
    """Two rules in one sentence stay two (not their cross product), while "and so must" lends
    the first rule's place to another robot (rows of the operator development set)."""
    got = translate(text, **ENV)
    assert [(c["agent_id"], c["node_id"]) for c in got] == expected


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("Task 1 before task 3 and task 2 before task 4.", [(1, 3), (2, 4)]),
        ("Task 4 has to be done before task 10 and before task 11.", [(4, 10), (4, 11)]),
    ],
)
def test_an_ordering_word_ends_a_list_of_predecessors_unless_it_repeats_over_a_list(text, expected):
    """Numbers with "before" between them are never one list, unless the relation is repeated
    after "and" ("before 10 and before 11")."""
    got = translate(text, **ENV)
    assert [(c["predecessor_task_id"], c["successor_task_id"]) for c in got] == expected


def test_the_tasks_before_a_chain_idiom_form_a_chain():
    """ "T1, T3 and T45 one after the other" is T1 < T3 < T45 (it was read as T1 before the other
    two); the noun "order" after "in" is no chain idiom; a lone task before one gives no rule
    and no error."""
    env = {"num_agents": 12, "num_tasks": 50, "num_depots": 4}
    got = translate("T1, T3 and T45 one after the other.", **env)
    assert [(c["predecessor_task_id"], c["successor_task_id"]) for c in got] == [(1, 3), (3, 45)]
    got = translate("Robot 11 should never set foot in order 6.", **env)
    assert [(c["agent_id"], c["node_id"]) for c in got] == [(11, 10)]
    assert translate("Do T5 in sequence.", **env) == []


def test_a_chain_idiom_after_a_written_list_covers_the_whole_list():
    """ "Task 5, task 6 and task 7 ... one after another" is 5 < 6 < 7 (task 6 was dropped: a
    development-set row). Where the cue stops (lead-ins, ", and") is tested in test_lexicon."""
    env = {"num_agents": 9, "num_tasks": 15, "num_depots": 3}
    got = translate("Task 5, task 6 and task 7 must be done one after another.", **env)
    assert [(c["predecessor_task_id"], c["successor_task_id"]) for c in got] == [(5, 6), (6, 7)]


def test_a_bare_and_joins_a_list_and_never_turns_a_rule_around():
    """ "tasks 40 and 41" is one list of predecessors (it was read as 40 before 10, 11 and 41)."""
    env = {"num_agents": 12, "num_tasks": 50, "num_depots": 4}
    got = translate("Tasks 10 and 11 are contingent on tasks 40 and 41.", **env)
    pairs = [(c["predecessor_task_id"], c["successor_task_id"]) for c in got]
    assert pairs == [(40, 10), (40, 11), (41, 10), (41, 11)]


def test_ids_outside_the_environment_are_errors_naming_the_id():
    """A rule naming a robot the environment lacks is refused, and the message names it."""
    with pytest.raises(UnknownIdError, match="robot 40 does not exist"):
        translate("Robot 40 must never enter task 5.", **ENV)


def test_translators_by_name():
    """default, rules and tagger:PATH are available by name; unknown names are errors."""
    env = Environment(**ENV)
    text = "Robot 3 must never enter task 5."
    for name in ("default", "rules", f"tagger:{default_weights()}"):
        assert get_translator(name).translate(text, env) == [
            {"type": "safety", "agent_id": 3, "node_id": 9}
        ]
    with pytest.raises(ValueError, match="unknown translator"):
        get_translator("gpt")
    assert isinstance(get_translator("default"), TaggerTranslator)


def test_evaluation_scores_and_semantic_match():
    """The evaluator counts exact, order-invariant and semantic matches and keeps the errors."""
    env = Environment(**ENV)
    a = {"type": "safety", "agent_id": 3, "node_id": 9}
    b = {"type": "sequential", "predecessor_task_id": 4, "successor_task_id": 9}
    rows = [
        chat_row("Robot 3 must never enter task 5.", env, [a]),
        chat_row("Task 4 before task 9, and robot 3 must never enter task 5.", env, [a, b]),
    ]
    summary, errors = evaluate(get_translator("default"), rows)
    assert summary["commands"] == 2 and summary["parse_ok"] == 1.0
    assert summary["order_invariant"] == 1.0 and summary["exact"] == 0.5
    assert len(errors) == 1 and errors[0]["index"] == 1
    assert semantic_match([a, a], [a]) and not semantic_match([a], [b])
    assert summary["latency_ms_p95"] > 0


def test_evaluate_command_on_the_operator_set(tmp_path, capsys):
    """python -m nl2ltl.training.evaluate writes summary.json and errors.jsonl for a split."""
    assert evaluate_main(["--split", "operator", "--limit", "20", "--out", str(tmp_path)]) == 0
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["commands"] == 20 and 0 <= summary["exact"] <= 1
    assert (tmp_path / "errors.jsonl").exists()
    assert (
        len(load_split("operator")) >= 120 and len(load_split(str(tmp_path / "errors.jsonl"))) >= 0
    )


#: ``nl2ltl translate`` in an environment of 12 robots, 30 tasks and 4 depots.
TRANSLATE = ["translate", "--agents", "12", "--tasks", "30", "--depots", "4"]


def test_cli_translate_words_ltl_json(capsys):
    """nl2ltl translate prints clauses in words and LTL, or JSON with --json."""
    args = TRANSLATE
    assert main([*args, "Robot 3 must never enter task 5."]) == 0
    out = capsys.readouterr().out
    assert "robot 3 must never visit task 5 (node 9)" in out and "G !visit(r3,n9)" in out
    assert main([*args, "--json", "Task 4 before task 9."]) == 0
    assert json.loads(capsys.readouterr().out)[0]["type"] == "sequential"
    assert main([*args, "Robot 99 must avoid task 5."]) == 2
    assert "robot 99 does not exist" in capsys.readouterr().err


def test_cli_confirm_writes_a_spec_that_ltlshield_reads(tmp_path, monkeypatch, capsys):
    """--confirm keeps only the accepted clauses and writes a spec file ltlshield can check."""
    import io

    from ltlshield import read_spec

    def confirm(out, text: str) -> int:
        return main([*TRANSLATE, "--confirm", "-o", str(out), text])

    out = tmp_path / "rules.ltl"
    monkeypatch.setattr("sys.stdin", io.StringIO("y\nn\n"))
    assert confirm(out, "Robot 3 must never enter task 5. Task 4 before task 9.") == 0
    entries = read_spec(out)
    assert [str(e.formula) for e in entries] == ["G !visit(r3,n9)"]
    monkeypatch.setattr("sys.stdin", io.StringIO("n\nn\n"))
    assert confirm(tmp_path / "none.ltl", "Robot 3 must never enter task 5.") == 1


def test_cli_takes_the_environment_from_an_instance_and_writes_it_down(
    tmp_path, monkeypatch, capsys
):
    """--instance gives the sizes (a task's node id depends on the depots), and the spec file
    records them; giving sizes two ways, or too few, is a usage error."""
    import io

    from ltlshield import read_spec
    from robosched import generate_instance

    text = "Robot 3 must never enter task 5."
    out = tmp_path / "tier1.ltl"
    tier1 = tmp_path / "tier1.json"
    tier1.write_text(generate_instance(1, tier="1").to_json())
    monkeypatch.setattr("sys.stdin", io.StringIO("y\n"))
    assert main(["translate", "--instance", str(tier1), "--confirm", "-o", str(out), text]) == 0
    assert [str(e.formula) for e in read_spec(out)] == ["G !visit(r3,n8)"]  # 3 depots in tier 1
    assert read_spec(out).environment == Environment(9, 15, 3)
    capsys.readouterr()
    instance = tmp_path / "inst.json"
    instance.write_text(generate_instance(5, tier=2).to_json())
    assert main(["translate", "--instance", str(instance), "--json", text]) == 0
    assert json.loads(capsys.readouterr().out) == [
        {"type": "safety", "agent_id": 3, "node_id": 9}  # 4 depots in tier 2
    ]
    assert main(["translate", "--instance", str(tier1), "--agents", "3", text]) == 2
    assert "--instance sets the sizes: drop --agents" in capsys.readouterr().err
    assert main(["translate", "--agents", "3", text]) == 2
    assert "give the environment: --tasks, --depots" in capsys.readouterr().err


def test_an_instance_file_gives_its_counts_or_the_lengths_of_its_lists(tmp_path, capsys):
    """Without the count fields the sizes are the lengths of the robot, task and depot lists;
    a file with neither, or not JSON, is refused with what to write instead."""
    lists = tmp_path / "lists.json"
    lists.write_text(
        json.dumps({"robot_species": [0] * 4, "task_positions": [[0, 0]] * 7,
                    "depot_positions": [[1, 1]] * 2})
    )  # fmt: skip
    assert main(["translate", "--instance", str(lists), "--json", "Robot 3 avoids task 5."]) == 0
    assert json.loads(capsys.readouterr().out) == [{"type": "safety", "agent_id": 3, "node_id": 7}]
    bare = tmp_path / "bare.json"
    bare.write_text(json.dumps({"num_agents": 4, "num_tasks": 7}))
    assert main(["translate", "--instance", str(bare), "Robot 3 avoids task 5."]) == 2
    assert "needs num_depots (a count) or its depot_positions list" in capsys.readouterr().err
    bare.write_text("not json")
    assert main(["translate", "--instance", str(bare), "Robot 3 avoids task 5."]) == 2
    assert "not an instance file (not JSON" in capsys.readouterr().err
    assert main(["translate", "--instance", str(tmp_path / "none.json"), "x"]) == 2


def test_training_script_runs_end_to_end(tmp_path):
    """python -m nl2ltl.training.train writes loadable weights and a log (a tiny run)."""
    pytest.importorskip("torch")
    from nl2ltl.training.train import main as train_main

    out = tmp_path / "t.safetensors"
    assert (
        train_main(
            [
                "--out",
                str(out),
                "--train-rows",
                "150",
                "--dev-rows",
                "30",
                "--epochs",
                "1",
                "--hidden",
                "16",
                "--dim",
                "16",
                "--buckets",
                "256",
            ]
        )
        == 0
    )
    log = json.loads(out.with_suffix(".json").read_text())
    assert log["history"] and log["dev_exact"] == log["history"][-1]["dev_exact"]  # the last
    assert (
        TaggerTranslator(out).translate("Robot 1 must avoid task 2.", Environment(**ENV))
        is not None
    )


def test_training_with_vector_dropout_and_an_ensemble_of_the_result(tmp_path):
    """--vectors --vector-dropout trains; --combine writes an ensemble that loads anywhere a
    tagger does, and an ensemble of one network twice computes what the network does."""
    pytest.importorskip("torch")
    import numpy as np

    from nl2ltl.model import Tagger, TaggerEnsemble, load_tagger
    from nl2ltl.tagging import tokenize
    from nl2ltl.training.train import main as train_main

    out = tmp_path / "s.safetensors"
    tiny = ["--train-rows", "150", "--dev-rows", "30", "--epochs", "1", "--hidden", "16"]
    tiny += ["--dim", "16", "--buckets", "256", "--vectors", "--vector-dropout", "0.5"]
    assert train_main(["--out", str(out), *tiny]) == 0
    single = Tagger.load(out)
    assert single.vectors is not None
    both = tmp_path / "ens.safetensors"
    assert train_main(["--out", str(both), "--combine", str(out), str(out)]) == 0
    ensemble = load_tagger(both)
    assert isinstance(ensemble, TaggerEnsemble) and len(ensemble.members) == 2
    text = "Robot 1 must avoid task 2, and task 3 comes before task 4."
    toks = tokenize(text)
    assert np.allclose(ensemble.log_probs(toks, text), single.log_probs(toks, text), atol=1e-5)
    env = Environment(**ENV)
    assert TaggerTranslator(both).translate(text, env) == TaggerTranslator(out).translate(text, env)
    with pytest.raises(ValueError, match="ensemble"):
        Tagger.load(both)
    assert train_main(["--out", str(tmp_path / "x.safetensors"), "--combine", str(both)]) == 2


def test_training_with_rule_roles_and_vectors_end_to_end(tmp_path):
    """--rule-roles writes a network that reads the rule baseline's roles (its ``rule.weight``)
    and --vectors one that reads the word vectors; both load and translate like any tagger."""
    pytest.importorskip("torch")
    from nl2ltl.model import Tagger
    from nl2ltl.training.train import main as train_main

    tiny = ["--train-rows", "150", "--dev-rows", "30", "--epochs", "1", "--hidden", "16"]
    tiny += ["--dim", "16", "--buckets", "256", "--threads", "1"]
    roles, vectors = tmp_path / "r.safetensors", tmp_path / "v.safetensors"
    assert train_main(["--out", str(roles), *tiny, "--rule-roles"]) == 0
    assert train_main(["--out", str(vectors), *tiny, "--vectors"]) == 0
    assert "rule.weight" in Tagger.load(roles).w and "rule.weight" not in Tagger.load(vectors).w
    assert json.loads(vectors.with_suffix(".json").read_text())["config"]["vectors"] is True
    env = Environment(**ENV)
    for path in (roles, vectors):
        assert isinstance(TaggerTranslator(path).translate("Robot 1 must avoid task 2.", env), list)


def test_the_shipped_default_reads_the_rule_roles_in_its_first_member():
    """The default is the ensemble its provenance file describes: member 0 trained with
    --rule-roles, member 1 with the word vectors."""
    from nl2ltl.model import load_tagger

    ens = load_tagger(default_weights())
    record = json.loads(default_weights().with_suffix(".json").read_text())
    assert [m["config"].get("rule_roles", False) for m in record["members"]] == [True, False]
    assert "rule.weight" in ens.members[0].w and ens.members[0].vectors is None
    assert "rule.weight" not in ens.members[1].w and ens.members[1].vectors is not None


def _train_tiny(tmp_path, monkeypatch, *flags):
    """Train a tiny tagger with ``flags`` (a few seconds); the path written and every epoch's
    exported weights, in order."""
    from nl2ltl.training import train as train_mod

    seen = []
    export = train_mod.export_weights
    monkeypatch.setattr(train_mod, "export_weights", lambda *a: seen.append(export(*a)) or seen[-1])
    tiny = ["--train-rows", "120", "--dev-rows", "20", "--hidden", "8", "--dim", "8"]
    out = tmp_path / "tiny.safetensors"
    assert train_mod.main(["--out", str(out), *tiny, "--threads", "1", *flags]) == 0
    return out, seen


def test_training_marks_exactly_the_ngram_rows_it_changed_and_the_tagger_reads_no_other(
    tmp_path, monkeypatch
):
    """``char.trained`` marks the n-gram buckets whose rows training moved, and only those:
    the others keep their random initial rows. The tagger's readings do not depend on those
    rows (redrawing them changes no log-probability, even of words training never saw), while
    a tagger without the mark reads them (so the check can fail)."""
    pytest.importorskip("torch")
    import numpy as np

    from nl2ltl.model import TRAINED_NGRAMS, Tagger
    from nl2ltl.tagging import tokenize
    from nl2ltl.training import train as train_mod

    out, seen = _train_tiny(tmp_path, monkeypatch, "--epochs", "2", "--buckets", "2048")
    tagger = Tagger.load(out)
    cfg = train_mod.TrainConfig(dim=8, hidden=8, buckets=2048)
    initial = train_mod.network(cfg, len(tagger.vocab)).char.weight.detach().numpy()
    final = seen[-1]["char.weight"]
    marked = tagger._trained
    assert marked is not None and not marked[0] and 0 < marked.sum() < 2048
    moved = np.abs(final - initial).max(axis=1) > 0
    assert np.array_equal(moved, marked)

    text = "Robot 1 is persona non grata at task 2; zxqv task 3 before task 4."
    toks = tokenize(text)
    redrawn = dict(tagger.w, **{TRAINED_NGRAMS: marked.astype(np.uint8)})
    rng = np.random.default_rng(0)
    redrawn["char.weight"] = np.where(
        marked[:, None], tagger.w["char.weight"], rng.normal(size=tagger.w["char.weight"].shape)
    )
    redrawn["char.weight"][0] = 0.0
    other = Tagger(redrawn, vocab=tagger.vocab, buckets=2048, layers=2)
    assert np.array_equal(other.log_probs(toks, text), tagger.log_probs(toks, text))
    unmarked = {k: v for k, v in redrawn.items() if k != TRAINED_NGRAMS}
    blind = Tagger(unmarked, vocab=tagger.vocab, buckets=2048, layers=2)
    plain = Tagger(dict(tagger.w), vocab=tagger.vocab, buckets=2048, layers=2)
    assert not np.allclose(blind.log_probs(toks, text), plain.log_probs(toks, text))


def test_a_mark_of_the_wrong_size_is_refused_with_what_to_do():
    import numpy as np

    from nl2ltl.model import TRAINED_NGRAMS, Tagger

    with pytest.raises(ValueError, match="damaged; retrain it"):
        Tagger({TRAINED_NGRAMS: np.ones(10, np.uint8)}, vocab={}, buckets=64, layers=2)


class _FixedTagger:
    """A tagger whose numbers get ``probs`` of their labels (rows of ``len(LABELS)``)."""

    def __init__(self, probs):
        import numpy as np

        self.log_probs_ = np.log(np.asarray(probs, dtype=np.float64))

    def log_probs(self, tokens, text=""):
        return self.log_probs_


def _probs(choices):
    """Label rows for the numbers: each puts ``p`` on label ``name`` and spreads the rest."""
    from nl2ltl.tagging import LABELS

    rows = []
    for name, p in choices:
        row = [(1 - p) / (len(LABELS) - 1)] * len(LABELS)
        row[LABELS.index(name)] = p
        rows.append(row)
    return rows


def test_confidence_is_the_least_probable_label_the_decoder_chose():
    tagger = _FixedTagger(_probs([("B-robot", 0.9), ("I-task", 0.6)]))
    tr = TaggerTranslator(tagger=tagger)
    text = "Robot 3 must never enter task 5."
    assert tr.translate(text, Environment(**ENV)) == [
        {"type": "safety", "agent_id": 3, "node_id": 9}
    ]
    assert tr.confidence(text) == pytest.approx(0.6)
    assert tr.confidence("no numbers here") == 1.0


def test_cli_asks_for_a_second_look_only_when_the_translator_is_unsure(monkeypatch, capsys):
    """A note on standard error, also with --json (standard output stays the JSON)."""
    import sys

    from nl2ltl.translate import UNSURE_BELOW

    module = sys.modules["nl2ltl.translate"]  # the package's ``translate`` is the function
    text = "Robot 3 must never enter task 5."
    for p, warned in ((UNSURE_BELOW - 0.1, True), (0.99, False)):
        tr = TaggerTranslator(tagger=_FixedTagger(_probs([("B-robot", 0.99), ("I-task", p)])))
        monkeypatch.setattr(module, "get_translator", lambda spec, tr=tr: tr)
        for extra in ([], ["--json"]):
            assert main([*TRANSLATE, *extra, text]) == 0
            got = capsys.readouterr()
            assert ("translator is unsure" in got.err) is warned
            if extra:
                assert json.loads(got.out)[0]["agent_id"] == 3
    # just under the bound, the note never shows the bound itself ("0.50 < 0.5")
    tr = TaggerTranslator(tagger=_FixedTagger(_probs([("B-robot", 0.99), ("I-task", 0.4996)])))
    monkeypatch.setattr(module, "get_translator", lambda spec, tr=tr: tr)
    assert main([*TRANSLATE, text]) == 0
    assert "(confidence 0.49 < 0.5)" in capsys.readouterr().err


def test_evaluation_counts_the_commands_and_errors_a_second_look_would_catch():
    """With a tagger translator, the summary says how many commands fall below UNSURE_BELOW
    and how many of the errors are among them; each error says whether it was flagged."""
    from nl2ltl.translate import UNSURE_BELOW

    env = Environment(**ENV)
    right = {"type": "safety", "agent_id": 3, "node_id": 9}
    wrong = {"type": "safety", "agent_id": 3, "node_id": 10}
    text = "Robot 3 must never enter task 5."
    rows = [chat_row(text, env, [right]), chat_row(text, env, [wrong])]
    for p, flagged in ((UNSURE_BELOW - 0.1, 1.0), (0.99, 0.0)):
        tr = TaggerTranslator(tagger=_FixedTagger(_probs([("B-robot", 0.99), ("I-task", p)])))
        summary, errors = evaluate(tr, rows)
        assert summary["exact"] == 0.5 and len(errors) == 1
        assert summary["unsure_commands"] == flagged and summary["unsure_errors"] == flagged
        assert errors[0]["unsure"] is bool(flagged)
    assert "unsure_commands" not in evaluate(get_translator("rules"), rows)[0]


@pytest.mark.parametrize("members, length", [(1, 1), (1, 9), (2, 9)])
def test_the_numpy_gru_steps_every_member_and_direction_as_torchs_gru(members, length):
    """_bigru_stack, with its gates split per direction and its rearranged sigmoid and update,
    gives torch.nn.GRU's outputs (bidirectional, one layer) for each member of an ensemble."""
    torch = pytest.importorskip("torch")
    import types

    import numpy as np

    from nl2ltl.model import Tagger, _bigru_stack

    torch.manual_seed(length)
    grus = [torch.nn.GRU(5, 4, bidirectional=True, batch_first=True) for _ in range(members)]
    layers = []
    for gru in grus:
        weights = {
            f"gru.l0.{name.replace('_l0', '')}": p.detach().numpy() * 3  # saturate some gates
            for name, p in gru.named_parameters()
        }
        layers.append(Tagger._layer(types.SimpleNamespace(w=weights, _layers={}), "gru.l0"))
        with torch.no_grad():
            for p in gru.parameters():
                p.mul_(3)
    x = torch.randn(members, length, 5)
    got = _bigru_stack(x.numpy(), tuple(np.concatenate(p) for p in zip(*layers, strict=True)))
    for m, gru in enumerate(grus):
        want = gru(x[m : m + 1])[0][0].detach().numpy()
        np.testing.assert_allclose(got[m], want, atol=1e-5)
