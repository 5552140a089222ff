"""The chat rows a causal LM is fine-tuned on: read from the paper's JSONL, each answer checked,
tokenized with the loss on the answer only, and padded into batches."""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from nl2ltl.hf import build_prompt
from nl2ltl.schema import (
    SYSTEM_PROMPT,
    AnswerError,
    Environment,
    NL2LTLError,
    check_clauses,
    parse_answer,
    parse_user_message,
)

__all__ = ["IGNORE_INDEX", "ChatExample", "Encoded", "collate", "encode_example", "read_chat_jsonl"]

#: The label of a token that is not trained on (the ignore_index of torch's cross entropy).
IGNORE_INDEX = -100


@dataclass(frozen=True, slots=True)
class ChatExample:
    """One chat row: the command, its environment and the assistant's answer (JSON text)."""

    text: str
    env: Environment
    answer: str


@dataclass(frozen=True, slots=True)
class Encoded:
    """A tokenized example: the ids of prompt and answer, and labels (-100 on the prompt)."""

    input_ids: list[int]
    labels: list[int]


def read_chat_jsonl(path: str | Path) -> tuple[list[ChatExample], int]:
    """The examples of a chat JSONL file in the paper's format, each answer checked.

    A row is ``{"messages": [system, user, assistant], ...}``; the user turn is parsed with
    :func:`~nl2ltl.schema.parse_user_message`, the answer with
    :func:`~nl2ltl.schema.parse_answer` and checked against the environment.

    Returns:
        The examples, and how many rows had a system prompt other than
        :data:`~nl2ltl.schema.SYSTEM_PROMPT` (training uses SYSTEM_PROMPT, as inference does).

    Raises:
        FileNotFoundError: no such file.
        ValueError: a row is not in the format (the message names the line).
    """
    file = Path(path)
    if not file.is_file():
        raise FileNotFoundError(f"data file {str(file)!r} does not exist")
    examples: list[ChatExample] = []
    other_system = 0
    with file.open(encoding="utf-8") as fh:
        for lineno, line in enumerate(fh, 1):
            if not line.strip():
                continue
            where = f"{file}:{lineno}"
            try:
                row = json.loads(line)
            except json.JSONDecodeError as err:
                raise ValueError(f"{where}: not valid JSON: {err}") from err
            messages = row.get("messages") if isinstance(row, dict) else None
            if not isinstance(messages, list):
                raise ValueError(f"{where}: a chat row needs a 'messages' list")
            by_role: dict[str, str] = {}
            for m in messages:
                if not isinstance(m, dict) or not isinstance(m.get("content"), str):
                    raise ValueError(f"{where}: a message needs a 'role' and a string 'content'")
                by_role.setdefault(str(m.get("role")), m["content"])
            if "user" not in by_role or "assistant" not in by_role:
                raise ValueError(f"{where}: a chat row needs a user and an assistant message")
            try:
                text, env = parse_user_message(by_role["user"])
                check_clauses(parse_answer(by_role["assistant"]), env)
            except NL2LTLError as err:
                raise ValueError(f"{where}: {err}") from err
            if by_role.get("system", SYSTEM_PROMPT) != SYSTEM_PROMPT:
                other_system += 1
            examples.append(ChatExample(text, env, by_role["assistant"]))
    if not examples:
        raise ValueError(f"{file}: no rows")
    return examples, other_system


def encode_example(
    tokenizer: Any, example: ChatExample, *, max_length: int | None = None
) -> Encoded | None:
    """The token ids and labels of an example; the prompt's labels are :data:`IGNORE_INDEX`.

    The prompt (``build_prompt(tokenizer, text, env)``) and the rest of the training text (the
    answer and the end of the assistant's turn) are tokenized apart and joined, so the boundary
    between them is exact and the prompt's ids are those the model sees at inference.

    Args:
        tokenizer: a transformers tokenizer.
        example: the chat row.
        max_length: the longest sequence kept, in tokens; None for no limit.

    Returns:
        The encoding, or None when it is longer than ``max_length`` (it is not cut, since a
        truncated answer would teach the model not to close its list).
    """
    prompt = build_prompt(tokenizer, example.text, example.env)
    full = build_prompt(tokenizer, example.text, example.env, answer=example.answer)
    if not full.startswith(prompt):  # build_prompt guarantees it; a tokenizer subclass may not
        raise AnswerError("the training text does not start with the prompt")
    prompt_ids = list(tokenizer(prompt, add_special_tokens=False)["input_ids"])
    answer_ids = list(tokenizer(full[len(prompt) :], add_special_tokens=False)["input_ids"])
    ids = prompt_ids + answer_ids
    if max_length is not None and len(ids) > max_length:
        return None
    return Encoded(ids, [IGNORE_INDEX] * len(prompt_ids) + answer_ids)


def collate(batch: Sequence[Encoded], *, pad_id: int) -> dict[str, Any]:
    """A padded batch (right padding): ``input_ids``, ``attention_mask`` and ``labels`` tensors.

    Padding positions have attention 0 and label :data:`IGNORE_INDEX`.
    """
    import torch

    if not batch:
        raise ValueError("an empty batch")
    width = max(len(e.input_ids) for e in batch)
    ids = torch.full((len(batch), width), pad_id, dtype=torch.long)
    labels = torch.full((len(batch), width), IGNORE_INDEX, dtype=torch.long)
    mask = torch.zeros((len(batch), width), dtype=torch.long)
    for row, e in enumerate(batch):
        n = len(e.input_ids)
        ids[row, :n] = torch.tensor(e.input_ids, dtype=torch.long)
        labels[row, :n] = torch.tensor(e.labels, dtype=torch.long)
        mask[row, :n] = 1
    return {"input_ids": ids, "attention_mask": mask, "labels": labels}
