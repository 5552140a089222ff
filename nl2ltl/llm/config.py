"""The settings of a fine-tuning run: :class:`FinetuneConfig`, validated on creation."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

__all__ = ["DEFAULT_LR", "DTYPES", "METHODS", "FinetuneConfig"]

#: The paper's learning rates, by method.
DEFAULT_LR = {"full": 1e-5, "lora": 1e-4}

METHODS = ("full", "lora")
DTYPES = ("float32", "bfloat16")


def _check_int(name: str, value: Any, *, minimum: int, optional: bool = False) -> None:
    if optional and value is None:
        return
    if isinstance(value, bool) or not isinstance(value, int) or value < minimum:
        raise ValueError(f"{name} must be an int >= {minimum}, got {value!r}")


def _check_float(name: str, value: Any, *, low: float, high: float = math.inf) -> None:
    ok = isinstance(value, int | float) and not isinstance(value, bool)
    if not ok or not (low <= value <= high) or math.isnan(value):
        raise ValueError(f"{name} must be a number in [{low}, {high}], got {value!r}")


@dataclass(frozen=True, kw_only=True)
class FinetuneConfig:
    """The settings of a fine-tuning run (the command line's options), validated on creation.

    Attributes:
        model: the base model folder.
        method: ``"full"`` (every weight) or ``"lora"`` (low-rank adapters, merged at the end).
        train: the training chat JSONL file.
        out: the folder the result is written to.
        eval: a chat JSONL file whose answer loss is reported after training, or None.
        epochs: passes over the training set (unless ``max_steps`` is reached first).
        lr: the peak learning rate; None for :data:`DEFAULT_LR` of the method.
        batch_size: examples per forward pass.
        grad_accum: forward passes per optimizer step.
        max_steps: stop after this many optimizer steps (more epochs are run if needed).
        max_length: longer examples are skipped, in tokens.
        seed: seeds the shuffling, LoRA's initialisation and dropout.
        lora_r, lora_alpha, lora_dropout: the adapters' rank, scale and dropout.
        warmup_steps: steps of linear warm-up before the linear decay.
        max_grad_norm: gradients are clipped to this norm (0 turns clipping off).
        device: ``"cpu"``, ``"cuda"``...; None for CUDA when available.
        dtype: the dtype the model's weights are trained in.
        gradient_checkpointing: trade compute for memory (large models).
        log_every: a progress line every this many steps (and at the first and last).
    """

    model: str
    method: str
    train: str
    out: str
    eval: str | None = None
    epochs: int = 1
    lr: float | None = None
    batch_size: int = 1
    grad_accum: int = 4
    max_steps: int | None = None
    max_length: int = 1024
    seed: int = 0
    lora_r: int = 8
    lora_alpha: int = 32
    lora_dropout: float = 0.05
    warmup_steps: int = 0
    max_grad_norm: float = 1.0
    device: str | None = None
    dtype: str = "float32"
    gradient_checkpointing: bool = False
    log_every: int = 10

    def __post_init__(self) -> None:
        if self.method not in METHODS:
            raise ValueError(f"method must be one of {METHODS}, got {self.method!r}")
        if self.dtype not in DTYPES:
            raise ValueError(f"dtype must be one of {DTYPES}, got {self.dtype!r}")
        for name in ("model", "train", "out"):
            if not isinstance(getattr(self, name), str) or not getattr(self, name):
                raise ValueError(f"{name} must be a non-empty path")
        _check_int("epochs", self.epochs, minimum=1)
        _check_int("batch_size", self.batch_size, minimum=1)
        _check_int("grad_accum", self.grad_accum, minimum=1)
        _check_int("max_steps", self.max_steps, minimum=1, optional=True)
        _check_int("max_length", self.max_length, minimum=2)
        _check_int("seed", self.seed, minimum=0)
        _check_int("lora_r", self.lora_r, minimum=1)
        _check_int("lora_alpha", self.lora_alpha, minimum=1)
        _check_int("warmup_steps", self.warmup_steps, minimum=0)
        _check_int("log_every", self.log_every, minimum=1)
        if self.lr is not None:
            _check_float("lr", self.lr, low=0.0, high=1.0)
        _check_float("lora_dropout", self.lora_dropout, low=0.0, high=1.0)
        _check_float("max_grad_norm", self.max_grad_norm, low=0.0)

    @property
    def learning_rate(self) -> float:
        """The learning rate used: ``lr``, or the paper's default for the method."""
        return DEFAULT_LR[self.method] if self.lr is None else self.lr
