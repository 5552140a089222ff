"""The torch twin of the tagging network of :mod:`nl2ltl.model` (the same parameter names and
equations), its padded batches and the export of its weights to numpy."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from nl2ltl.lexicon import CLASSES, RULE_ROLES
from nl2ltl.model import NUM, NUMBER_FEATURES, UNK
from nl2ltl.tagging import LABELS
from nl2ltl.training.config import TrainConfig

__all__ = ["export_weights", "make_batch", "network"]


def network(cfg: TrainConfig, vocab_size: int, vector_dims: int = 0) -> Any:
    """A fresh network for ``cfg`` (seeded by ``cfg.seed``), for a vocabulary of
    ``vocab_size`` words and, with ``vector_dims``, pretrained word vectors of that size."""
    import torch
    from torch import nn

    class Net(nn.Module):
        def __init__(self) -> None:
            super().__init__()
            self.word = nn.Embedding(vocab_size, cfg.dim, padding_idx=0)
            self.char = nn.EmbeddingBag(cfg.buckets + 1, cfg.dim, mode="mean", padding_idx=0)
            self.num = nn.Linear(NUMBER_FEATURES, cfg.dim)
            self.lex = nn.Linear(len(CLASSES), cfg.dim, bias=False) if cfg.lexicon else None
            self.rule = nn.Linear(len(RULE_ROLES), cfg.dim, bias=False) if cfg.rule_roles else None
            self.vec = nn.Linear(vector_dims, cfg.dim, bias=False) if vector_dims else None
            self.gru = nn.GRU(
                cfg.dim, cfg.hidden, num_layers=cfg.layers, bidirectional=True, batch_first=True
            )
            self.head = nn.Sequential(
                nn.Linear(2 * cfg.hidden, cfg.dim), nn.Tanh(), nn.Linear(cfg.dim, len(LABELS))
            )

        def forward(self, words, grams, offsets, feats, lex, vec, roles, lengths, positions):  # type: ignore[no-untyped-def]
            chars = self.char(grams, offsets).reshape(words.shape[0], words.shape[1], -1)
            x = self.word(words) + chars + self.num(feats)
            if self.lex is not None:
                x = x + self.lex(lex)
            if self.vec is not None:
                x = x + self.vec(vec)
            if self.rule is not None:
                x = x + self.rule(roles)
            packed = nn.utils.rnn.pack_padded_sequence(
                x, lengths, batch_first=True, enforce_sorted=False
            )
            out, _ = self.gru(packed)
            out, _ = nn.utils.rnn.pad_packed_sequence(out, batch_first=True)
            flat = out.reshape(-1, out.shape[-1])[positions]
            return self.head(flat)

    torch.manual_seed(cfg.seed)
    return Net()


def make_batch(
    examples: Sequence[dict[str, Any]],
    *,
    word_dropout: float = 0.0,
    vector_dropout: float = 0.0,
    rng: Any = None,
) -> Any:
    """Padded network inputs; ``word_dropout`` replaces that share of known words by the
    unknown word, so the network also learns to read words from their n-grams and context.
    ``vector_dropout`` hides that share of the tokens that have a pretrained word vector (word
    and n-grams both), so the network learns to read such a token from its vector alone, as it
    must for an unseen word."""
    import torch

    n = max(len(ex["words"]) for ex in examples)
    words = np.zeros((len(examples), n), np.int64)
    feats = np.zeros((len(examples), n, NUMBER_FEATURES), np.float32)
    lex = np.zeros((len(examples), n, len(CLASSES)), np.float32)
    flat: list[int] = []
    offsets: list[int] = []
    positions: list[int] = []
    labels: list[int] = []
    lengths: list[int] = []
    roles = None
    if examples[0]["roles"] is not None:
        roles = np.zeros((len(examples), n, len(RULE_ROLES)), np.float32)
    vec = None
    if examples[0]["vec"] is not None:
        vec = np.zeros((len(examples), n, examples[0]["vec"].shape[1]), np.float32)
    for b, ex in enumerate(examples):
        k = len(ex["words"])
        lengths.append(k)
        words[b, :k] = ex["words"]
        hide = np.zeros(k, bool)
        if vector_dropout > 0 and ex["vec"] is not None:  # words with a vector, at that rate
            is_word = np.asarray(ex["words"]) != NUM
            hide |= ex["vec"].any(axis=1) & is_word & (rng.random(k) < vector_dropout)
        words[b, :k][hide] = UNK
        grams = ex["grams"]
        if vec is not None:
            vec[b, :k] = ex["vec"]
        for i in range(n):  # one n-gram bag per (row, position); padding positions get [0]
            offsets.append(len(flat))
            flat.extend(grams[i] if i < k and not hide[i] else (0,))
        feats[b, :k] = ex["feats"]
        lex[b, :k] = ex["lex"]
        if roles is not None:
            roles[b, :k] = ex["roles"]
        positions.extend(b * n + i for i in ex["numbers"])
        labels.extend(ex["labels"])
    if word_dropout > 0:
        drop = (rng.random(words.shape) < word_dropout) & (words > NUM)
        words[drop] = UNK
    return (
        torch.from_numpy(words),
        torch.tensor(flat, dtype=torch.long),
        torch.tensor(offsets, dtype=torch.long),
        torch.from_numpy(feats),
        torch.from_numpy(lex),
        torch.from_numpy(vec) if vec is not None else None,
        torch.from_numpy(roles) if roles is not None else None,
        torch.tensor(lengths),
        torch.tensor(positions, dtype=torch.long),
        torch.tensor(labels, dtype=torch.long),
    )


def export_weights(net: Any) -> dict[str, np.ndarray]:
    """The network's parameters as numpy arrays, by the names :class:`nl2ltl.model.Tagger`
    reads (torch's ``gru.weight_ih_l0_reverse`` becomes ``gru.l0.weight_ih_reverse``)."""
    out: dict[str, np.ndarray] = {}
    for name, tensor in net.state_dict().items():
        arr = tensor.detach().cpu().numpy().copy()  # a copy: the live tensor goes on training
        if name.startswith("gru."):
            base, layer = name[4:].rsplit("_l", 1)  # weight_ih_l0_reverse -> weight_ih, 0_reverse
            k, _, rev = layer.partition("_")
            name = f"gru.l{k}.{base}{'_' + rev if rev else ''}"
        out[name] = arr
    return out
