"""nl2ltl.llm and nl2ltl.hf: the fine-tuning pipeline on a tiny offline model."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import pytest

pytest.importorskip("torch")
pytest.importorskip("transformers")
pytest.importorskip("peft")

from nl2ltl.hf import FALLBACK_FORMAT, HFTranslator, build_prompt
from nl2ltl.llm import finetune as ft
from nl2ltl.llm.config import FinetuneConfig
from nl2ltl.llm.data import IGNORE_INDEX, ChatExample, collate, encode_example, read_chat_jsonl
from nl2ltl.llm.tiny import build_tiny_model
from nl2ltl.schema import (
    SYSTEM_PROMPT,
    AnswerError,
    Environment,
    UnknownIdError,
    chat_row,
    user_message,
)


def _s(agent: int, node: int) -> dict[str, Any]:
    return {"type": "safety", "agent_id": agent, "node_id": node}


def _q(before: int, after: int) -> dict[str, Any]:
    return {"type": "sequential", "predecessor_task_id": before, "successor_task_id": after}


E1 = Environment(num_agents=3, num_tasks=6, num_depots=2)
E2 = Environment(num_agents=4, num_tasks=10, num_depots=1)

ROWS: list[tuple[str, Environment, list[dict[str, Any]]]] = [
    ("Robot 0 must never go to task 1.", E1, [_s(0, 3)]),
    ("Keep robot 2 away from depot 0.", E1, [_s(2, 0)]),
    ("Robot 1 may not visit task 5.", E1, [_s(1, 7)]),
    ("Task 0 must be finished before task 3.", E1, [_q(0, 3)]),
    ("Do task 4 before task 2.", E1, [_q(4, 2)]),
    ("Nothing special today, carry on.", E1, []),
    ("Robot 0 never enters depot 1, and task 1 comes before task 2.", E1, [_s(0, 1), _q(1, 2)]),
    ("Complete task 5 ahead of task 0.", E1, [_q(5, 0)]),
    ("Robot 2 should stay out of task 3.", E1, [_s(2, 5)]),
    ("Robot 1 is banned from task 0 and from task 2.", E1, [_s(1, 2), _s(1, 4)]),
    ("Please keep the floor tidy.", E1, []),
    ("Task 3 first, then task 4.", E1, [_q(3, 4)]),
    ("Robot 0 must not reach depot 0.", E1, [_s(0, 0)]),
    ("Before task 1 can start, task 0 must be done.", E1, [_q(0, 1)]),
    ("Robot 2 never visits task 4; robot 1 never visits depot 1.", E1, [_s(2, 6), _s(1, 1)]),
    ("Robot 3 must never go to task 9.", E2, [_s(3, 10)]),
    ("Keep robot 0 out of depot 0.", E2, [_s(0, 0)]),
    ("Task 8 has to be completed before task 2.", E2, [_q(8, 2)]),
    ("Robot 2 may not enter task 0.", E2, [_s(2, 1)]),
    ("Finish task 6 before task 7, and task 7 before task 9.", E2, [_q(6, 7), _q(7, 9)]),
    ("The weather is fine.", E2, []),
    ("Robot 1 stays away from task 4.", E2, [_s(1, 5)]),
    ("Task 5 precedes task 1.", E2, [_q(5, 1)]),
    ("Robot 3 is not allowed at task 2, and task 0 comes before task 4.", E2, [_s(3, 3), _q(0, 4)]),
    ("Robot 0 never visits task 8.", E2, [_s(0, 9)]),
    ("Do task 3 prior to task 6.", E2, [_q(3, 6)]),
    ("Robot 2 must avoid task 7.", E2, [_s(2, 8)]),
    ("Task 9 before task 0, please.", E2, [_q(9, 0)]),
    ("Robot 1 never enters depot 0 nor task 3.", E2, [_s(1, 0), _s(1, 4)]),
    ("Charge the batteries when convenient.", E2, []),
]


@pytest.fixture(scope="module")
def work(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A module-wide folder holding the chat file and the tiny model."""
    folder = tmp_path_factory.mktemp("finetune")
    with (folder / "train.jsonl").open("w", encoding="utf-8") as fh:
        for i, (text, env, clauses) in enumerate(ROWS):
            fh.write(json.dumps(chat_row(text, env, clauses, id=i)) + "\n")
    build_tiny_model(folder / "tiny", train=folder / "train.jsonl", vocab=800, seed=0)
    return folder


@pytest.fixture(scope="module")
def tokenizer(work: Path) -> Any:
    """The tiny model's tokenizer."""
    from transformers import AutoTokenizer

    return AutoTokenizer.from_pretrained(str(work / "tiny"))


def _run(work: Path, method: str) -> Path:
    out = work / f"out-{method}"
    if not (out / "train_log.json").exists():
        argv = ["--model", str(work / "tiny"), "--method", method, "--train"]
        argv += [str(work / "train.jsonl"), "--out", str(out), "--max-steps", "3"]
        argv += ["--eval", str(work / "train.jsonl")] if method == "full" else []
        assert ft.main(argv) == 0
    return out


def _example(i: int) -> ChatExample:
    text, env, clauses = ROWS[i]
    return ChatExample(text, env, json.dumps(clauses, sort_keys=True, separators=(",", ":")))


def test_tiny_template_renders_fallback_format(tokenizer: Any) -> None:
    """The tiny tokenizer's chat template gives exactly the documented fallback format."""
    text, env, _ = ROWS[6]
    with_template = build_prompt(tokenizer, text, env, answer="[]")
    expected = FALLBACK_FORMAT.format(system=SYSTEM_PROMPT, user=user_message(text, env))
    assert with_template == expected + "[]" + tokenizer.eos_token
    saved, tokenizer.chat_template = tokenizer.chat_template, None
    try:
        assert build_prompt(tokenizer, text, env, answer="[]") == with_template
    finally:
        tokenizer.chat_template = saved


def test_training_text_starts_with_prompt_for_any_template(tokenizer: Any) -> None:
    """With a template whose last assistant turn differs from its generation prompt, the
    training text is still the inference prompt followed by the answer and eos."""
    template = (
        "{% for m in messages %}[{{ m['role'] }}]{{ m['content'] }}{% endfor %}"
        "{% if add_generation_prompt %}[assistant]{% endif %}"
    )
    saved, tokenizer.chat_template = tokenizer.chat_template, template + "{{ '!' }}"
    try:
        prompt = build_prompt(tokenizer, "hi", E1)
        full = build_prompt(tokenizer, "hi", E1, answer="[]")
    finally:
        tokenizer.chat_template = saved
    assert prompt.endswith("[assistant]!")
    assert full == prompt + "[]" + tokenizer.eos_token


def test_encode_labels_only_the_answer(tokenizer: Any) -> None:
    """Every label before the assistant's answer is -100; the labelled tokens are the answer
    and eos."""
    example = _example(6)
    enc = encode_example(tokenizer, example)
    assert enc is not None
    prompt = build_prompt(tokenizer, example.text, example.env)
    n_prompt = len(tokenizer(prompt, add_special_tokens=False)["input_ids"])
    assert len(enc.labels) == len(enc.input_ids)
    assert enc.labels[:n_prompt] == [IGNORE_INDEX] * n_prompt
    assert enc.input_ids[:n_prompt] == tokenizer(prompt, add_special_tokens=False)["input_ids"]
    assert IGNORE_INDEX not in enc.labels[n_prompt:]
    assert enc.labels[n_prompt:] == enc.input_ids[n_prompt:]
    assert tokenizer.decode(enc.labels[n_prompt:]) == example.answer + tokenizer.eos_token
    assert encode_example(tokenizer, example, max_length=n_prompt) is None


def test_collate_masks_padding(tokenizer: Any) -> None:
    """Collated padding has attention 0 and label -100; real tokens keep their ids and labels."""
    short, long_ = (encode_example(tokenizer, _example(i)) for i in (5, 6))
    assert short is not None and long_ is not None and len(short.input_ids) < len(long_.input_ids)
    batch = collate([short, long_], pad_id=tokenizer.pad_token_id)
    n = len(short.input_ids)
    assert batch["input_ids"].shape == (2, len(long_.input_ids))
    assert batch["input_ids"][0, :n].tolist() == short.input_ids
    assert batch["labels"][0, :n].tolist() == short.labels
    assert set(batch["labels"][0, n:].tolist()) == {IGNORE_INDEX}
    assert batch["attention_mask"][0].tolist() == [1] * n + [0] * (len(long_.input_ids) - n)
    assert batch["attention_mask"][1].tolist() == [1] * len(long_.input_ids)


def test_read_chat_jsonl_names_the_bad_line(tmp_path: Path) -> None:
    """A row whose answer is not in the schema is rejected with its file and line number."""
    good = chat_row(*ROWS[0])
    bad = chat_row("x", E1, [])
    bad["messages"][2]["content"] = '[{"type": "safety"}]'
    path = tmp_path / "rows.jsonl"
    path.write_text(json.dumps(good) + "\n" + json.dumps(bad) + "\n", encoding="utf-8")
    with pytest.raises(ValueError, match=r"rows\.jsonl:2"):
        read_chat_jsonl(path)


def test_default_learning_rate_depends_on_method() -> None:
    """Without --lr the paper's rates apply: 1e-5 for full fine-tuning, 1e-4 for LoRA."""
    common = {"model": "m", "train": "t", "out": "o"}
    assert FinetuneConfig(method="full", **common).learning_rate == 1e-5
    assert FinetuneConfig(method="lora", **common).learning_rate == 1e-4
    assert FinetuneConfig(method="lora", lr=3e-4, **common).learning_rate == 3e-4
    with pytest.raises(ValueError, match="method"):
        FinetuneConfig(method="qlora", **common)
    with pytest.raises(ValueError, match="grad_accum"):
        FinetuneConfig(method="full", grad_accum=0, **common)


def test_main_usage_errors_exit_2(work: Path, tmp_path: Path, capsys: Any) -> None:
    """A bad method, a missing training file or a folder without config.json exits 2."""
    base = ["--train", str(work / "train.jsonl"), "--out", str(tmp_path / "o")]
    assert ft.main(["--model", str(work / "tiny"), "--method", "qlora", *base]) == 2
    missing = ["--train", str(tmp_path / "none.jsonl"), "--out", str(tmp_path / "o")]
    assert ft.main(["--model", str(work / "tiny"), "--method", "full", *missing]) == 2
    assert "does not exist" in capsys.readouterr().err
    assert ft.main(["--model", str(tmp_path), "--method", "full", *base]) == 2
    assert "config.json" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()


def test_full_finetune_writes_model_and_finite_log(work: Path) -> None:
    """A 3-step full fine-tune writes a loadable model folder and a log of 3 finite losses."""
    out = _run(work, "full")
    for name in ("config.json", "model.safetensors", "tokenizer.json", "train_log.json"):
        assert (out / name).is_file(), name
    log = json.loads((out / "train_log.json").read_text(encoding="utf-8"))
    assert log["config"]["method"] == "full" and log["config"]["lr"] == 1e-5
    assert log["total_steps"] == 3 and len(log["loss"]) == 3
    assert all(math.isfinite(x) for x in log["loss"])
    assert math.isfinite(log["eval_loss"]) and log["wall_time_s"] > 0
    assert log["trainable_parameters"] == log["total_parameters"]


def test_lora_finetune_writes_merged_model_and_adapter(work: Path) -> None:
    """A 3-step LoRA run adapts every linear layer, saves the adapter and a merged model."""
    out = _run(work, "lora")
    assert (out / "model.safetensors").is_file() and (out / "config.json").is_file()
    adapter = json.loads((out / "adapter" / "adapter_config.json").read_text(encoding="utf-8"))
    assert adapter["r"] == 8 and adapter["lora_alpha"] == 32
    linear = {"q_proj", "k_proj", "v_proj", "o_proj", "gate_proj", "up_proj", "down_proj"}
    assert {name.rsplit(".", 1)[-1] for name in adapter["target_modules"]} == linear
    log = json.loads((out / "train_log.json").read_text(encoding="utf-8"))
    assert log["config"]["lr"] == 1e-4 and len(log["loss"]) == 3
    assert all(math.isfinite(x) for x in log["loss"])
    assert log["trainable_parameters"] < log["total_parameters"]
    from safetensors.torch import load_file

    assert not any("lora" in key for key in load_file(out / "model.safetensors"))


@pytest.mark.parametrize("method", ["full", "lora"])
def test_translator_runs_on_finetuned_model(work: Path, method: str) -> None:
    """HFTranslator loads a fine-tuned folder and returns checked clauses or raises AnswerError."""
    translator = HFTranslator(_run(work, method), max_new_tokens=24, device="cpu")
    text, env, _ = ROWS[0]
    try:
        clauses = translator.translate(text, env)
    except (AnswerError, UnknownIdError):
        return
    assert isinstance(clauses, list) and all(isinstance(c, dict) for c in clauses)


def test_translate_empty_text_skips_the_model(work: Path, monkeypatch: Any) -> None:
    """An empty command gives [] without generating."""
    translator = HFTranslator(work / "tiny", max_new_tokens=4, device="cpu")

    def boom(*args: Any, **kwargs: Any) -> str:
        raise AssertionError("the model was called")

    monkeypatch.setattr(translator, "generate", boom)
    assert translator.translate("", E1) == []
    with pytest.raises(AssertionError, match="called"):
        translator.translate("Robot 0 never visits task 1.", E1)


def test_translator_rejects_folder_without_config(tmp_path: Path) -> None:
    """HFTranslator on a folder that is not a model folder raises FileNotFoundError."""
    with pytest.raises(FileNotFoundError, match=r"config\.json"):
        HFTranslator(tmp_path)
    with pytest.raises(ValueError, match="max_new_tokens"):
        HFTranslator(tmp_path, max_new_tokens=0)
