"""A Hugging Face causal language model as an nl2ltl translator, and the prompt it is trained on.

:func:`build_prompt` is the single place where a command becomes model input, used both by
:mod:`nl2ltl.llm.finetune` (training) and by :class:`HFTranslator` (inference), so the two agree.

The prompt is the paper's chat: the system prompt :data:`~nl2ltl.schema.SYSTEM_PROMPT`, the user
message :func:`~nl2ltl.schema.user_message` (JSON of the environment and the command), and the
assistant's answer (the canonical JSON list of clauses). It is rendered with the tokenizer's chat
template when it has one (``enable_thinking=False`` is passed, which Qwen3's template reads and
every other template ignores). A tokenizer without a chat template gets :data:`FALLBACK_FORMAT`::

    <|system|>
    {system prompt}
    <|user|>
    {user message}
    <|assistant|>
    {answer}{eos token}

Torch and transformers are imported only when a model is loaded, so importing this module is
cheap.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

from nl2ltl.schema import SYSTEM_PROMPT, Environment, check_clauses, parse_answer, user_message

if TYPE_CHECKING:
    import torch

__all__ = [
    "FALLBACK_FORMAT",
    "FALLBACK_SPECIAL_TOKENS",
    "HFTranslator",
    "build_prompt",
    "check_model_dir",
    "load_causal_lm",
    "stop_token_ids",
    "torch_dtype",
]

#: The three role markers of the fallback chat format (added as special tokens by nl2ltl.llm.tiny).
FALLBACK_SPECIAL_TOKENS = ("<|system|>", "<|user|>", "<|assistant|>")

#: The fallback chat format, for tokenizers without a chat template; ``{answer}`` is followed by
#: the tokenizer's eos token in a training example and left out (empty) in a prompt.
FALLBACK_FORMAT = "<|system|>\n{system}\n<|user|>\n{user}\n<|assistant|>\n"


def _messages(text: str, env: Environment, answer: str | None) -> list[dict[str, str]]:
    messages = [
        {"role": "system", "content": SYSTEM_PROMPT},
        {"role": "user", "content": user_message(text, env)},
    ]
    if answer is not None:
        messages.append({"role": "assistant", "content": answer})
    return messages


def build_prompt(tokenizer: Any, text: str, env: Environment, *, answer: str | None = None) -> str:
    """The model input for a command: the chat up to the assistant's turn, or the whole chat.

    Without ``answer`` this is the prompt the model continues at inference. With ``answer`` it is
    a training example: always the prompt followed by the answer and the end of the assistant's
    turn, so ``build_prompt(tok, text, env, answer=a)[len(build_prompt(tok, text, env)):]`` is
    exactly the part the model is trained to produce.

    Args:
        tokenizer: a transformers tokenizer; its ``chat_template`` is used when set.
        text: the operator's command.
        env: the environment the command is read against.
        answer: the assistant's answer (canonical JSON of the clauses), for training.

    Returns:
        The rendered text (special tokens written out, nothing tokenized).
    """
    if not isinstance(env, Environment):
        raise TypeError(f"env must be an Environment, got {type(env).__name__}")
    eos = getattr(tokenizer, "eos_token", None) or ""
    if getattr(tokenizer, "chat_template", None):
        prompt = tokenizer.apply_chat_template(
            _messages(text, env, None),
            tokenize=False,
            add_generation_prompt=True,
            enable_thinking=False,
        )
        if answer is None:
            return str(prompt)
        full = str(
            tokenizer.apply_chat_template(
                _messages(text, env, answer), tokenize=False, enable_thinking=False
            )
        )
        if full.startswith(prompt) and answer in full[len(prompt) :]:
            return full
        # A template that renders the last assistant turn differently from its generation
        # prompt: keep the prompt the model sees at inference and close the turn with eos.
        return f"{prompt}{answer}{eos}"
    prompt = FALLBACK_FORMAT.format(system=SYSTEM_PROMPT, user=user_message(text, env))
    return prompt if answer is None else f"{prompt}{answer}{eos}"


def check_model_dir(path: str | Path) -> Path:
    """The path of a local model folder, checked to hold a ``config.json``.

    Raises:
        FileNotFoundError: the folder or its ``config.json`` is missing.
    """
    folder = Path(path)
    if not folder.is_dir():
        raise FileNotFoundError(f"model folder {str(folder)!r} does not exist")
    if not (folder / "config.json").is_file():
        raise FileNotFoundError(
            f"{str(folder)!r} has no config.json: not a Hugging Face model folder "
            "(build a tiny one with: python -m nl2ltl.llm.tiny --out DIR)"
        )
    return folder


def torch_dtype(name: str) -> torch.dtype:
    """The torch dtype called ``name`` (``float32``, ``bfloat16`` or ``float16``)."""
    import torch

    table = {"float32": torch.float32, "bfloat16": torch.bfloat16, "float16": torch.float16}
    if name not in table:
        raise ValueError(f"dtype must be one of {sorted(table)}, got {name!r}")
    return table[name]


def load_causal_lm(path: str | Path, *, dtype: str = "float32") -> Any:
    """A causal LM loaded from a local folder, its weights in ``dtype``.

    transformers 4.56 renamed ``torch_dtype=`` to ``dtype=``; the name the installed version
    knows is used.
    """
    import transformers
    from transformers import AutoModelForCausalLM

    major, minor = (int(p) for p in transformers.__version__.split(".")[:2])
    key = "dtype" if (major, minor) >= (4, 56) else "torch_dtype"
    kwargs: dict[str, Any] = {key: torch_dtype(dtype)}
    return AutoModelForCausalLM.from_pretrained(str(path), local_files_only=True, **kwargs)


def stop_token_ids(tokenizer: Any, model: Any) -> list[int]:
    """The ids that end an answer: the eos of the tokenizer and of the generation config, and
    ``<|im_end|>`` (the end of a turn in Qwen's chat template) when the vocabulary has it."""
    ids: list[int] = []
    candidates: list[Any] = [tokenizer.eos_token_id]
    gen = getattr(model, "generation_config", None)
    if gen is not None:
        eos = gen.eos_token_id
        candidates.extend(eos if isinstance(eos, list) else [eos])
    vocab = tokenizer.get_vocab()
    candidates.append(vocab.get("<|im_end|>"))
    for i in candidates:
        if isinstance(i, int) and i not in ids:
            ids.append(i)
    return ids


class HFTranslator:
    """A fine-tuned (or any) Hugging Face causal LM that translates commands into clauses.

    >>> HFTranslator("/no/such/model")
    Traceback (most recent call last):
        ...
    FileNotFoundError: model folder '/no/such/model' does not exist

    Args:
        path: a local model folder (``config.json``, weights, tokenizer), e.g. the ``--out`` of
            :mod:`nl2ltl.llm.finetune`.
        max_new_tokens: the longest answer generated, in tokens.
        device: ``"cpu"``, ``"cuda"``, ``"cuda:1"``...; by default CUDA when available.
        dtype: the dtype the weights are loaded in.
    """

    def __init__(
        self,
        path: str | Path,
        *,
        max_new_tokens: int = 256,
        device: str | None = None,
        dtype: str = "float32",
    ) -> None:
        if isinstance(max_new_tokens, bool) or not isinstance(max_new_tokens, int):
            raise TypeError(f"max_new_tokens must be an int, got {max_new_tokens!r}")
        if max_new_tokens < 1:
            raise ValueError(f"max_new_tokens must be >= 1, got {max_new_tokens}")
        if device is not None and not isinstance(device, str):
            raise TypeError(f"device must be a str or None, got {device!r}")
        folder = check_model_dir(path)
        import torch
        from transformers import AutoTokenizer

        self.path = folder
        self.max_new_tokens = max_new_tokens
        self.device = torch.device(device or ("cuda" if torch.cuda.is_available() else "cpu"))
        self.tokenizer = AutoTokenizer.from_pretrained(str(folder), local_files_only=True)
        self.model = load_causal_lm(folder, dtype=dtype).to(self.device)
        self.model.eval()
        self._stop = stop_token_ids(self.tokenizer, self.model)
        pad = self.tokenizer.pad_token_id
        self._pad = pad if pad is not None else (self._stop[0] if self._stop else 0)

    def __repr__(self) -> str:
        return f"HFTranslator({str(self.path)!r}, device={str(self.device)!r})"

    def generate(self, text: str, env: Environment) -> str:
        """The model's raw answer to a command (greedy decoding, special tokens dropped)."""
        import torch

        prompt = build_prompt(self.tokenizer, text, env)
        ids = self.tokenizer(prompt, add_special_tokens=False, return_tensors="pt")
        ids = {k: v.to(self.device) for k, v in ids.items() if k in ("input_ids", "attention_mask")}
        with torch.no_grad():
            out = self.model.generate(
                **ids,
                max_new_tokens=self.max_new_tokens,
                do_sample=False,
                eos_token_id=self._stop or None,
                pad_token_id=self._pad,
            )
        new = out[0, ids["input_ids"].shape[1] :]
        return str(self.tokenizer.decode(new, skip_special_tokens=True))

    def translate(self, text: str, env: Environment) -> list[dict[str, Any]]:
        """The clauses of a command, checked against the environment.

        An empty (or blank) command gives ``[]`` without running the model.

        Raises:
            AnswerError: the model's answer is not a JSON list of clause objects.
            UnknownIdError: the answer names a robot, node or task ``env`` does not have.
        """
        if not isinstance(text, str):
            raise TypeError(f"text must be a str, got {type(text).__name__}")
        if not isinstance(env, Environment):
            raise TypeError(f"env must be an Environment, got {type(env).__name__}")
        if not text.strip():
            return []
        return check_clauses(parse_answer(self.generate(text, env)), env)
