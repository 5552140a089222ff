"""What a training run of the shipped tagger depends on: :class:`TrainConfig`."""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["TrainConfig"]


@dataclass(frozen=True, slots=True)
class TrainConfig:
    """Everything a training run depends on (the CLI's options)."""

    seed: int = 0
    corpus_seed: int = 1
    train_rows: int = 24000
    dev_rows: int = 1000
    epochs: int = 12
    batch_size: int = 64
    lr: float = 3e-3
    dim: int = 64
    hidden: int = 96
    layers: int = 2
    buckets: int = 4096
    min_count: int = 2
    word_dropout: float = 0.1
    lexicon: bool = True
    vectors: bool = False
    vector_dropout: float = 0.0
    rule_roles: bool = False
    threads: int = 2

    def __post_init__(self) -> None:
        for name in ("word_dropout", "vector_dropout"):
            v = getattr(self, name)
            if not 0.0 <= v <= 1.0:
                raise ValueError(f"TrainConfig: {name} must be in [0, 1], got {v!r}")
        if self.epochs < 1:
            raise ValueError(f"TrainConfig: epochs must be at least 1, got {self.epochs!r}")
        if self.vector_dropout and not self.vectors:
            raise ValueError(
                "TrainConfig: vector_dropout acts on the word vectors: add vectors=True (--vectors)"
            )
