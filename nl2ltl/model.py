"""The shipped translator's network, run with numpy: embeddings, a bidirectional GRU, a tagger.

Each token is embedded as the sum of its word vector (unknown words share one), the mean of the
vectors of its hashed character 3- to 5-grams (so unseen words that share pieces with known ones
land nearby) and, for numbers, a projection of a few surface features (glued to a letter as in
"R3", size, next to a colon as in "14:30"). Two bidirectional GRU layers read the sentence; a
small head scores every number token's label (:data:`nl2ltl.tagging.LABELS`).

The weights live in one safetensors file (no pickle); its metadata holds the vocabulary and the
sizes. Training (``nl2ltl.train``) uses torch with the same parameter names and equations.
"""

from __future__ import annotations

import json
import zlib
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from nl2ltl.tagging import LABELS, Token

__all__ = ["NUMBER_FEATURES", "Tagger", "char_ngrams", "number_features", "word_ids"]

PAD, UNK, NUM = 0, 1, 2
#: Surface features of a number token (see :func:`number_features`).
NUMBER_FEATURES = 8


def char_ngrams(word: str, buckets: int) -> list[int]:
    """Hashed character 3- to 5-grams of ``<word>``, in ``1..buckets`` (0 is padding)."""
    w = f"<{word}>"
    out = []
    for n in (3, 4, 5):
        for i in range(len(w) - n + 1):
            out.append(1 + zlib.crc32(w[i : i + n].encode()) % buckets)
    return out or [1 + zlib.crc32(w.encode()) % buckets]


def number_features(tokens: Sequence[Token], i: int) -> list[float]:
    """Features of token ``i`` if it is a number (all zero otherwise)."""
    t = tokens[i]
    if t.value is None:
        return [0.0] * NUMBER_FEATURES
    prev = tokens[i - 1].text if i > 0 else ""
    nxt = tokens[i + 1].text if i + 1 < len(tokens) else ""
    v = t.value
    return [
        1.0,
        float(t.attached),
        float(v < 10),
        float(10 <= v < 100),
        float(v >= 100),
        float(prev == ":" or nxt == ":"),
        float(prev == "#"),
        float(nxt in ("%", "am", "pm", "h", "min", "minutes", "hours", "kg")),
    ]


def word_ids(tokens: Sequence[Token], vocab: dict[str, int]) -> list[int]:
    return [NUM if t.is_number else vocab.get(t.text, UNK) for t in tokens]


def _sigmoid(x: np.ndarray) -> np.ndarray:
    out: np.ndarray = 0.5 * (1.0 + np.tanh(0.5 * x))
    return out


class Tagger:
    """The numpy forward pass of the tagging network.

    Args:
        weights: parameter arrays by name (as written by ``nl2ltl.train``).
        vocab: word -> id (ids 0, 1, 2 are padding, unknown and number).
        buckets: number of character n-gram buckets.
        layers: GRU layers.
    """

    def __init__(
        self, weights: dict[str, np.ndarray], *, vocab: dict[str, int], buckets: int, layers: int
    ) -> None:
        self.w = {k: np.asarray(v, dtype=np.float32) for k, v in weights.items()}
        self.vocab = vocab
        self.buckets = buckets
        self.layers = layers
        self._ngram_cache: dict[str, list[int]] = {}

    @classmethod
    def load(cls, path: str | Path) -> Tagger:
        """Read a safetensors file written by ``nl2ltl.train`` (no pickle involved)."""
        from safetensors import safe_open
        from safetensors.numpy import load_file

        p = Path(path)
        with safe_open(str(p), framework="numpy") as fh:
            meta = fh.metadata() or {}
        try:
            vocab = json.loads(meta["vocab"])
            buckets = int(meta["buckets"])
            layers = int(meta["layers"])
        except (KeyError, ValueError) as err:
            raise ValueError(f"{p}: not an nl2ltl tagger (metadata {err} missing)") from err
        return cls(load_file(str(p)), vocab=vocab, buckets=buckets, layers=layers)

    def _ngrams(self, word: str) -> list[int]:
        got = self._ngram_cache.get(word)
        if got is None:
            got = self._ngram_cache[word] = char_ngrams(word, self.buckets)
        return got

    def embed(self, tokens: Sequence[Token]) -> np.ndarray:
        w = self.w
        ids = word_ids(tokens, self.vocab)
        x = w["word.weight"][ids]
        flat: list[int] = []
        starts: list[int] = []
        for t in tokens:
            starts.append(len(flat))
            flat.extend(self._ngrams(t.text) if not t.is_number else [0])
        grams = w["char.weight"][flat]
        counts = np.diff([*starts, len(flat)])
        x = x + np.add.reduceat(grams, starts, axis=0) / counts[:, None]
        feats = np.array([number_features(tokens, i) for i in range(len(tokens))], np.float32)
        out: np.ndarray = x + feats @ w["num.weight"].T + w["num.bias"]
        return out

    def _gru(self, x: np.ndarray, prefix: str, reverse: bool) -> np.ndarray:
        w = self.w
        sfx = "_reverse" if reverse else ""
        w_ih, w_hh = w[f"{prefix}.weight_ih{sfx}"], w[f"{prefix}.weight_hh{sfx}"]
        b_ih, b_hh = w[f"{prefix}.bias_ih{sfx}"], w[f"{prefix}.bias_hh{sfx}"]
        hidden = w_hh.shape[1]
        gi = x @ w_ih.T + b_ih  # all input projections at once
        h = np.zeros(hidden, np.float32)
        out = np.empty((len(x), hidden), np.float32)
        order = range(len(x) - 1, -1, -1) if reverse else range(len(x))
        w_hh_t = w_hh.T
        for i in order:
            gh = h @ w_hh_t + b_hh
            r = _sigmoid(gi[i, :hidden] + gh[:hidden])
            z = _sigmoid(gi[i, hidden : 2 * hidden] + gh[hidden : 2 * hidden])
            n = np.tanh(gi[i, 2 * hidden :] + r * gh[2 * hidden :])
            h = (1.0 - z) * n + z * h
            out[i] = h
        return out

    def log_probs(self, tokens: Sequence[Token]) -> np.ndarray:
        """``(numbers, len(LABELS))`` log-probabilities for the number tokens."""
        numbers = [i for i, t in enumerate(tokens) if t.is_number]
        if not numbers:
            return np.zeros((0, len(LABELS)), np.float32)
        x = self.embed(tokens)
        for layer in range(self.layers):
            prefix = f"gru.l{layer}"
            x = np.concatenate(
                [self._gru(x, prefix, False), self._gru(x, prefix, True)], axis=1
            )
        w = self.w
        hid = np.tanh(x[numbers] @ w["head.0.weight"].T + w["head.0.bias"])
        logits = hid @ w["head.2.weight"].T + w["head.2.bias"]
        logits = logits - logits.max(axis=1, keepdims=True)
        out: np.ndarray = logits - np.log(np.exp(logits).sum(axis=1, keepdims=True))
        return out
