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
from typing import Any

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
        self._layers: dict[str, tuple[np.ndarray, ...]] = {}
        self._blas: Any = None  # a threadpoolctl controller, made on first use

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

    def embed(self, tokens: Sequence[Token], text: str = "") -> np.ndarray:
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
        if "lex.weight" in w:  # word classes of rule English (nl2ltl.lexicon)
            from nl2ltl.lexicon import lexicon_features

            out = out + lexicon_features(text, tokens) @ w["lex.weight"].T
        return out

    def _layer(self, prefix: str) -> tuple[np.ndarray, ...]:
        """A bidirectional layer's weights rearranged so one matmul steps both directions.

        Gate columns are laid out ``[r_f r_b z_f z_b n_f n_b]`` and the state is ``[h_f h_b]``,
        so the recurrent weights form one block matrix and every gate is a contiguous slice.
        """
        got = self._layers.get(prefix)
        if got is not None:
            return got
        w = self.w
        f = [w[f"{prefix}.{n}"] for n in ("weight_ih", "weight_hh", "bias_ih", "bias_hh")]
        b = [w[f"{prefix}.{n}_reverse"] for n in ("weight_ih", "weight_hh", "bias_ih", "bias_hh")]
        hid = f[1].shape[1]

        def interleave(a: np.ndarray, c: np.ndarray) -> np.ndarray:  # (..., 3H) twice -> 6H
            parts = []
            for g in range(3):
                parts += [a[..., g * hid : (g + 1) * hid], c[..., g * hid : (g + 1) * hid]]
            return np.concatenate(parts, axis=-1)

        w_hh = np.zeros((2 * hid, 6 * hid), np.float32)
        zeros = np.zeros((hid, 3 * hid), np.float32)
        w_hh[:hid] = interleave(f[1].T, zeros)
        w_hh[hid:] = interleave(zeros, b[1].T)
        got = (f[0], f[2], b[0], b[2], w_hh, interleave(f[3], b[3]), np.asarray(hid))
        self._layers[prefix] = got
        return got

    def _bigru(self, x: np.ndarray, prefix: str) -> np.ndarray:
        """One bidirectional GRU layer (torch's equations), both directions in one loop."""
        w_ih_f, b_ih_f, w_ih_b, b_ih_b, w_hh, b_hh, hid_arr = self._layer(prefix)
        hid = int(hid_arr)
        length = len(x)
        gi_f = x @ w_ih_f.T + b_ih_f
        gi_b = (x @ w_ih_b.T + b_ih_b)[::-1]  # step i reads token length-1-i backwards
        gi = np.empty((length, 6 * hid), np.float32)
        for g in range(3):
            gi[:, 2 * g * hid : (2 * g + 1) * hid] = gi_f[:, g * hid : (g + 1) * hid]
            gi[:, (2 * g + 1) * hid : (2 * g + 2) * hid] = gi_b[:, g * hid : (g + 1) * hid]
        h = np.zeros(2 * hid, np.float32)
        out = np.empty((length, 2 * hid), np.float32)
        four = 4 * hid
        for i in range(length):
            gh = h @ w_hh + b_hh
            g = gi[i]
            rz = _sigmoid(g[:four] + gh[:four])
            n = np.tanh(g[four:] + rz[: 2 * hid] * gh[four:])
            z = rz[2 * hid :]
            h = (1.0 - z) * n + z * h
            out[i] = h
        return np.concatenate([out[:, :hid], out[::-1, hid:]], axis=1)

    def log_probs(self, tokens: Sequence[Token], text: str = "") -> np.ndarray:
        """``(numbers, len(LABELS))`` log-probabilities for the number tokens.

        BLAS runs single-threaded here: these matrices are tiny, and waking BLAS threads on a
        busy machine cost ten times the work itself.
        """
        numbers = [i for i, t in enumerate(tokens) if t.is_number]
        if not numbers:
            return np.zeros((0, len(LABELS)), np.float32)
        if self._blas is None:
            from threadpoolctl import ThreadpoolController

            self._blas = ThreadpoolController()
        with self._blas.limit(limits=1, user_api="blas"):
            return self._log_probs(tokens, numbers, text)

    def _log_probs(self, tokens: Sequence[Token], numbers: list[int], text: str) -> np.ndarray:
        x = self.embed(tokens, text)
        for layer in range(self.layers):
            x = self._bigru(x, f"gru.l{layer}")
        w = self.w
        hid = np.tanh(x[numbers] @ w["head.0.weight"].T + w["head.0.bias"])
        logits = hid @ w["head.2.weight"].T + w["head.2.bias"]
        logits = logits - logits.max(axis=1, keepdims=True)
        out: np.ndarray = logits - np.log(np.exp(logits).sum(axis=1, keepdims=True))
        return out
