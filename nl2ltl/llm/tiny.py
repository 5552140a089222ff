"""A tiny, randomly initialised Qwen3 model and a locally trained tokenizer, built offline.

``python -m nl2ltl.llm.tiny --out DIR [--train FILE.jsonl] [--vocab 2000] [--seed 0]`` writes a
Hugging Face model folder (``config.json``, weights, tokenizer, chat template) that loads with
``AutoModelForCausalLM`` / ``AutoTokenizer`` like any other. Its answers are garbage until it is
fine-tuned; it exists so tests, and users without a model hub, can run
:mod:`nl2ltl.llm.finetune` and :class:`nl2ltl.hf.HFTranslator` end to end on a CPU in seconds.

The tokenizer is a byte-level BPE trained with the ``tokenizers`` library on the message texts of
a chat JSONL file (or, without one, on a built-in sample of chat rows). Its special tokens are the
role markers of the fallback chat format of :mod:`nl2ltl.hf`, ``<|endoftext|>`` (eos) and
``<|pad|>`` (pad), and its chat template renders exactly that fallback format.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Iterable, Iterator, Sequence
from pathlib import Path
from typing import Any

from nl2ltl.hf import FALLBACK_SPECIAL_TOKENS
from nl2ltl.schema import Environment, chat_row

__all__ = [
    "CHAT_TEMPLATE",
    "EOS_TOKEN",
    "PAD_TOKEN",
    "build_tiny_bert",
    "build_tiny_model",
    "build_tokenizer",
    "main",
    "sample_rows",
]

EOS_TOKEN = "<|endoftext|>"
PAD_TOKEN = "<|pad|>"

#: Renders the fallback format of :mod:`nl2ltl.hf`: ``<|role|>\\n`` then the content, a newline
#: after system and user turns, the eos token after an assistant turn.
CHAT_TEMPLATE = (
    "{% for message in messages %}"
    "{{ '<|' + message['role'] + '|>\\n' + message['content'] }}"
    "{% if message['role'] == 'assistant' %}{{ eos_token }}{% else %}{{ '\\n' }}{% endif %}"
    "{% endfor %}"
    "{% if add_generation_prompt %}{{ '<|assistant|>\\n' }}{% endif %}"
)

_SAMPLE = [
    ("Robot 1 must never enter task 3.", (3, 6, 2), [("s", 1, 5)]),
    ("Keep robot 0 out of depot 1.", (2, 4, 2), [("s", 0, 1)]),
    ("Finish task 2 before task 4.", (3, 6, 1), [("q", 2, 4)]),
    (
        "Task 0 has to be done before task 1, and robot 2 may not visit task 5.",
        (4, 8, 2),
        [("q", 0, 1), ("s", 2, 7)],
    ),
    ("Deliver the parcels as usual.", (2, 5, 1), []),
    (
        "Complete task 7 first, then task 3. Robot 3 stays away from depot 0.",
        (4, 10, 2),
        [("q", 7, 3), ("s", 3, 0)],
    ),
]


def sample_rows() -> list[dict[str, Any]]:
    """A few hand-written chat rows: the tokenizer's training text when no file is given."""
    rows = []
    for text, (agents, tasks, depots), raw in _SAMPLE:
        env = Environment(num_agents=agents, num_tasks=tasks, num_depots=depots)
        clauses = [
            {"type": "safety", "agent_id": a, "node_id": b}
            if kind == "s"
            else {"type": "sequential", "predecessor_task_id": a, "successor_task_id": b}
            for kind, a, b in raw
        ]
        rows.append(chat_row(text, env, clauses))
    return rows


def _read_rows(path: Path) -> list[dict[str, Any]]:
    if not path.is_file():
        raise FileNotFoundError(f"training file {str(path)!r} does not exist")
    rows = []
    with path.open(encoding="utf-8") as fh:
        for lineno, line in enumerate(fh, 1):
            if not line.strip():
                continue
            try:
                row = json.loads(line)
            except json.JSONDecodeError as err:
                raise ValueError(f"{path}:{lineno}: not valid JSON: {err}") from err
            if not isinstance(row, dict) or not isinstance(row.get("messages"), list):
                raise ValueError(f"{path}:{lineno}: a chat row needs a 'messages' list")
            rows.append(row)
    if not rows:
        raise ValueError(f"{path}: no rows")
    return rows


def _texts(rows: Iterable[dict[str, Any]]) -> Iterator[str]:
    for row in rows:
        for message in row["messages"]:
            if isinstance(message, dict) and isinstance(message.get("content"), str):
                yield message["content"]


def build_tokenizer(texts: Iterable[str], *, vocab: int = 2000) -> Any:
    """A byte-level BPE tokenizer trained on ``texts``, wrapped for transformers.

    Args:
        texts: the training text.
        vocab: the target vocabulary size (special tokens and the 256 bytes included); a small
            corpus may give fewer tokens.

    Returns:
        A ``transformers.PreTrainedTokenizerFast`` with eos, pad and the chat template set.
    """
    if isinstance(vocab, bool) or not isinstance(vocab, int) or not 300 <= vocab <= 100_000:
        raise ValueError(f"vocab must be an int in 300..100000, got {vocab!r}")
    from tokenizers import Tokenizer, decoders, models, pre_tokenizers, processors, trainers
    from transformers import PreTrainedTokenizerFast

    specials = [EOS_TOKEN, PAD_TOKEN, *FALLBACK_SPECIAL_TOKENS]
    tok = Tokenizer(models.BPE())
    tok.pre_tokenizer = pre_tokenizers.ByteLevel(add_prefix_space=False)
    tok.decoder = decoders.ByteLevel()
    tok.post_processor = processors.ByteLevel(trim_offsets=False)
    trainer = trainers.BpeTrainer(
        vocab_size=vocab,
        special_tokens=specials,
        initial_alphabet=pre_tokenizers.ByteLevel.alphabet(),
        show_progress=False,
    )
    tok.train_from_iterator(texts, trainer=trainer)
    return PreTrainedTokenizerFast(
        tokenizer_object=tok,
        eos_token=EOS_TOKEN,
        pad_token=PAD_TOKEN,
        additional_special_tokens=list(FALLBACK_SPECIAL_TOKENS),
        chat_template=CHAT_TEMPLATE,
        model_max_length=1024,
    )


def build_tiny_model(
    out: str | Path,
    *,
    train: str | Path | None = None,
    vocab: int = 2000,
    seed: int = 0,
) -> Path:
    """Write a tiny random Qwen3 model and its tokenizer to ``out`` (created if needed).

    Args:
        out: the model folder to write.
        train: a chat JSONL file whose message texts train the tokenizer; the built-in
            :func:`sample_rows` when None.
        vocab: the tokenizer's target vocabulary size.
        seed: seeds the random initial weights.

    Returns:
        The model folder.
    """
    if isinstance(seed, bool) or not isinstance(seed, int):
        raise TypeError(f"seed must be an int, got {seed!r}")
    rows = sample_rows() if train is None else _read_rows(Path(train))
    tokenizer = build_tokenizer(_texts(rows), vocab=vocab)

    import torch
    from transformers import Qwen3Config, Qwen3ForCausalLM

    config = Qwen3Config(
        vocab_size=len(tokenizer),
        hidden_size=64,
        intermediate_size=128,
        num_hidden_layers=2,
        num_attention_heads=4,
        num_key_value_heads=2,
        head_dim=16,
        max_position_embeddings=1024,
        tie_word_embeddings=True,
        eos_token_id=tokenizer.eos_token_id,
        pad_token_id=tokenizer.pad_token_id,
        bos_token_id=None,
    )
    torch.manual_seed(seed)
    model = Qwen3ForCausalLM(config)
    model.generation_config.eos_token_id = tokenizer.eos_token_id
    model.generation_config.pad_token_id = tokenizer.pad_token_id
    folder = Path(out)
    folder.mkdir(parents=True, exist_ok=True)
    model.save_pretrained(folder)
    tokenizer.save_pretrained(folder)
    return folder


def build_tiny_bert(
    out: str | Path, texts: Iterable[str], *, vocab: int = 600, seed: int = 0
) -> Path:
    """Write a tiny random BERT encoder with a word-piece tokenizer trained on ``texts``: a
    stand-in for a pretrained encoder (:mod:`nl2ltl.training.train_encoder` ``--base``) in tests."""
    import torch
    from tokenizers import (
        Tokenizer,
        decoders,
        models,
        normalizers,
        pre_tokenizers,
        processors,
        trainers,
    )
    from transformers import BertConfig, BertModel

    specials = ["[PAD]", "[UNK]", "[CLS]", "[SEP]", "[MASK]"]
    tok = Tokenizer(models.WordPiece(unk_token="[UNK]"))
    tok.normalizer = normalizers.BertNormalizer(lowercase=True)
    tok.pre_tokenizer = pre_tokenizers.BertPreTokenizer()
    tok.decoder = decoders.WordPiece()
    trainer = trainers.WordPieceTrainer(
        vocab_size=vocab, special_tokens=specials, show_progress=False
    )
    tok.train_from_iterator(texts, trainer=trainer)
    cls, sep = tok.token_to_id("[CLS]"), tok.token_to_id("[SEP]")
    tok.post_processor = processors.TemplateProcessing(
        single="[CLS] $A [SEP]",
        pair="[CLS] $A [SEP] $B:1 [SEP]:1",
        special_tokens=[("[CLS]", cls), ("[SEP]", sep)],
    )
    config = BertConfig(
        vocab_size=tok.get_vocab_size(),
        hidden_size=32,
        num_hidden_layers=2,
        num_attention_heads=2,
        intermediate_size=64,
        max_position_embeddings=512,
    )
    torch.manual_seed(seed)
    folder = Path(out)
    folder.mkdir(parents=True, exist_ok=True)
    BertModel(config, add_pooling_layer=False).save_pretrained(folder)
    tok.save(str(folder / "tokenizer.json"))
    return folder


def main(argv: Sequence[str] | None = None) -> int:
    """The ``python -m nl2ltl.llm.tiny`` command; exit status 2 on usage errors."""
    parser = argparse.ArgumentParser(
        prog="python -m nl2ltl.llm.tiny",
        description="Build a tiny random Qwen3 model and a local BPE tokenizer (no downloads).",
    )
    parser.add_argument("--out", required=True, help="model folder to write")
    parser.add_argument("--train", help="chat JSONL whose texts train the tokenizer")
    parser.add_argument("--vocab", type=int, default=2000, help="tokenizer vocabulary size")
    parser.add_argument("--seed", type=int, default=0, help="seed of the random weights")
    try:
        args = parser.parse_args(argv)
    except SystemExit as err:
        return err.code if isinstance(err.code, int) else 2
    try:
        folder = build_tiny_model(args.out, train=args.train, vocab=args.vocab, seed=args.seed)
    except (FileNotFoundError, ValueError, TypeError) as err:
        print(f"nl2ltl.llm.tiny: error: {err}", file=sys.stderr)
        return 2
    print(f"nl2ltl.llm.tiny: wrote {folder}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
