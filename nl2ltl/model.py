"""The shipped translator's network, run with numpy: embeddings, a bidirectional GRU, a tagger.

Each token is embedded as the sum of its word vector (unknown words share one), the mean of the
vectors of its hashed character 3- to 5-grams (so unseen words that share pieces with known ones
land nearby) and, for numbers, a projection of a few surface features (glued to a letter as in
"R3", size, next to a colon as in "14:30"). Optional parts, each a projection: the word classes of
:mod:`nl2ltl.lexicon`, the rule baseline's roles of the ids (:func:`nl2ltl.lexicon.rule_roles`)
and pretrained word vectors (:mod:`nl2ltl.vectors`, a table shipped in ``nl2ltl/data``). Two
bidirectional GRU layers read the sentence; a small head scores every number token's label
(:data:`nl2ltl.tagging.LABELS`).

The weights live in one safetensors file (no pickle); its metadata holds the vocabulary and the
sizes. Training (``nl2ltl.training.train``) uses torch with the same parameter names and equations.
"""

from __future__ import annotations

import json
import zlib
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from nl2ltl.tagging import LABELS, Token

if TYPE_CHECKING:
    from nl2ltl.vectors import WordVectors

__all__ = [
    "NUMBER_FEATURES",
    "TRAINED_NGRAMS",
    "Tagger",
    "TaggerEnsemble",
    "TaggerMix",
    "char_ngrams",
    "combine",
    "load_tagger",
    "number_features",
    "word_ids",
]

PAD, UNK, NUM = 0, 1, 2
#: Surface features of a number token (see :func:`number_features`).
NUMBER_FEATURES = 8
#: The weights' entry marking the n-gram buckets that training used (see :class:`Tagger`).
TRAINED_NGRAMS = "char.trained"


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


def _bigru_stack(x: np.ndarray, stack: tuple[np.ndarray, ...]) -> np.ndarray:
    """One bidirectional GRU layer (torch's equations) for each of M networks at once: ``x``
    is ``(M, L, in)``, ``stack`` the networks' weights as :meth:`Tagger._layer` lays them out
    for one, concatenated on the first axis for M (:meth:`TaggerEnsemble._stack`).

    Every direction of every network is one row of a batch of 2M: each step is one batched
    ``(2M, 1, H) @ (2M, H, 3H)`` matmul. Stepping them together saves the loop's Python
    overhead (about 20% against running the members one by one), and keeping the directions
    apart, rather than in one block matrix over ``[h_f h_b]``, skips that matrix's zero half
    (with the step's fewer operations, about 1.4x on a layer of the shipped ensemble).
    """
    w_ih, b_ih, w_hh, b_hh = stack  # (2M, in, 3H), (2M, 3H), (2M, H, 3H), (2M, 1, 3H)
    hid = w_hh.shape[1]
    length = x.shape[1]
    gi = np.empty((len(w_ih), length, 3 * hid), np.float32)
    for k in range(len(w_ih)):  # row 2m: network m forwards; row 2m + 1: backwards
        g = x[k // 2] @ w_ih[k] + b_ih[k]
        gi[k] = g if k % 2 == 0 else g[::-1]  # step i reads token L-1-i backwards
    h = np.zeros((len(gi), 1, hid), np.float32)
    out = np.empty((len(gi), length, hid), np.float32)
    two, one = 2 * hid, np.float32(1.0)
    with np.errstate(over="ignore"):  # exp(-a) = inf for a < -88: the sigmoid is then 0
        for i in range(length):
            gh = h @ w_hh + b_hh
            g = gi[:, i : i + 1]
            rz = one / (one + np.exp(-(g[..., :two] + gh[..., :two])))  # sigmoid: r, z
            n = np.tanh(g[..., two:] + rz[..., :hid] * gh[..., two:])
            h = n + rz[..., hid:] * (h - n)  # (1 - z) n + z h, in fewer operations
            out[:, i] = h[:, 0]
    return np.concatenate([out[0::2], out[1::2, ::-1]], axis=2)


def _single_thread(tagger: Tagger) -> Any:
    """BLAS limited to one thread (a threadpoolctl controller, made on first use)."""
    if tagger._blas is None:
        from threadpoolctl import ThreadpoolController

        tagger._blas = ThreadpoolController()
    return tagger._blas.limit(limits=1, user_api="blas")


def _matching(table: Any, digest: str, path: Path, what: str, where: str) -> Any:
    """``table`` (a shipped feature table) if its digest is the one a tagger was trained with."""
    if table.digest != digest:
        raise ValueError(
            f"{where} was trained with {what} {digest}, but {path} is {table.digest}: "
            "retrain the tagger or restore the table it was made with"
        )
    return table


class Tagger:
    """The numpy forward pass of the tagging network.

    Args:
        weights: parameter arrays by name (as written by ``nl2ltl.training.train``).
        vocab: word -> id (ids 0, 1, 2 are padding, unknown and number).
        buckets: number of character n-gram buckets.
        layers: GRU layers.
        vectors: the pretrained word-vector table, for weights with ``vec.weight``.

    A word's character n-grams are read as the mean of their buckets' rows, over the buckets
    that training used: ``weights["char.trained"]`` (written by ``nl2ltl.training.train``) marks
    them.
    A bucket no training token hit keeps its random initial row, and reading it would add
    one network's own noise to every unseen word that hashes there (10-60% of the n-grams of
    the simple split's unseen words). Weights without the mark read every bucket.
    """

    def __init__(
        self,
        weights: dict[str, np.ndarray],
        *,
        vocab: dict[str, int],
        buckets: int,
        layers: int,
        vectors: WordVectors | None = None,
    ) -> None:
        trained = weights.get(TRAINED_NGRAMS)
        self.w = {
            k: np.asarray(v, dtype=np.float32) for k, v in weights.items() if k != TRAINED_NGRAMS
        }
        self._trained = None if trained is None else np.asarray(trained).astype(bool)
        if self._trained is not None and self._trained.shape != (buckets + 1,):
            raise ValueError(
                f"{TRAINED_NGRAMS} marks {self._trained.shape} n-gram buckets, the tagger has "
                f"{buckets} (+1 for padding): the weights file is damaged; retrain it"
            )
        if ("vec.weight" in self.w) != (vectors is not None):
            raise ValueError("a tagger with pretrained word vectors needs their table, only it")
        if vectors is not None and self.w["vec.weight"].shape[1] != vectors.dims:
            raise ValueError(
                f"the word vectors have {vectors.dims} dimensions, the weights "
                f"{self.w['vec.weight'].shape[1]}: rebuild one to match the other"
            )
        self.vectors = vectors
        self.vocab = vocab
        self.buckets = buckets
        self.layers = layers
        self._ngram_cache: dict[str, list[int]] = {}
        self._layers: dict[str, tuple[np.ndarray, ...]] = {}
        self._blas: Any = None  # a threadpoolctl controller, made on first use

    @classmethod
    def load(cls, path: str | Path) -> Tagger:
        """Read a safetensors file written by ``nl2ltl.training.train`` (no pickle involved)."""
        got = load_tagger(path)
        if not isinstance(got, Tagger):
            raise ValueError(f"{path}: an ensemble of taggers; read it with load_tagger")
        return got

    @classmethod
    def from_parts(
        cls, weights: dict[str, np.ndarray], meta: dict[str, str], where: str = "weights"
    ) -> Tagger:
        """A tagger from its arrays and its safetensors metadata (as ``nl2ltl.training.train``
        writes them)."""
        try:
            vocab = json.loads(meta["vocab"])
            buckets = int(meta["buckets"])
            layers = int(meta["layers"])
        except (KeyError, ValueError) as err:
            raise ValueError(f"{where}: not an nl2ltl tagger (metadata {err} missing)") from err
        vectors = None
        if "vectors" in meta:
            from nl2ltl.vectors import DEFAULT_VECTORS, default_vectors

            vectors = _matching(
                default_vectors(), meta["vectors"], DEFAULT_VECTORS, "word vectors", where
            )
        return cls(
            weights,
            vocab=vocab,
            buckets=buckets,
            layers=layers,
            vectors=vectors,
        )

    def _ngrams(self, word: str) -> list[int]:
        """The word's n-gram buckets that training used (all of them for weights without
        ``char.trained``); ``[0]``, the zero padding row, when it has none."""
        got = self._ngram_cache.get(word)
        if got is None:
            got = char_ngrams(word, self.buckets)
            if self._trained is not None:
                got = [g for g in got if self._trained[g]] or [0]
            self._ngram_cache[word] = got
        return got

    def embed(
        self, tokens: Sequence[Token], text: str = "", shared: dict[Any, np.ndarray] | None = None
    ) -> np.ndarray:
        """The tokens' input vectors. ``shared`` holds the features that depend only on the
        command (word classes, rule roles), so that an ensemble's members compute them once."""
        shared = {} if shared is None else shared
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

            if "lex" not in shared:
                shared["lex"] = lexicon_features(text, tokens)
            out = out + shared["lex"] @ w["lex.weight"].T
        if "rule.weight" in w:  # the rule baseline's roles of the ids (nl2ltl.lexicon)
            from nl2ltl.lexicon import rule_roles

            if "rule_roles" not in shared:
                shared["rule_roles"] = rule_roles(text, tokens)
            out = out + shared["rule_roles"] @ w["rule.weight"].T
        if self.vectors is not None:  # pretrained word vectors (nl2ltl.vectors)
            out = out + self.vectors.token_vectors(tokens) @ w["vec.weight"].T
        return out

    def _layer(self, prefix: str) -> tuple[np.ndarray, ...]:
        """A bidirectional layer's weights, forwards then backwards on a first axis of 2:
        input weights ``(2, in, 3H)`` and biases ``(2, 3H)``, recurrent weights ``(2, H, 3H)``
        and biases ``(2, 1, 3H)``, gates in torch's order ``[r z n]`` (:func:`_bigru_stack`).
        """
        got = self._layers.get(prefix)
        if got is not None:
            return got
        names = ("weight_ih", "bias_ih", "weight_hh", "bias_hh")
        f, b = ([self.w[f"{prefix}.{n}{suffix}"] for n in names] for suffix in ("", "_reverse"))
        got = (
            np.stack([f[0].T, b[0].T]),
            np.stack([f[1], b[1]]),
            np.stack([f[2].T, b[2].T]),
            np.stack([f[3], b[3]])[:, None],
        )
        self._layers[prefix] = got
        return got

    def _bigru(self, x: np.ndarray, prefix: str) -> np.ndarray:
        """One bidirectional GRU layer (torch's equations), both directions in one loop."""
        out: np.ndarray = _bigru_stack(x[None], self._layer(prefix))[0]
        return out

    def log_probs(self, tokens: Sequence[Token], text: str = "") -> np.ndarray:
        """``(numbers, len(LABELS))`` log-probabilities for the number tokens.

        BLAS runs single-threaded here: these matrices are tiny, and waking BLAS threads on a
        busy machine cost ten times the work itself.
        """
        numbers = [i for i, t in enumerate(tokens) if t.is_number]
        if not numbers:
            return np.zeros((0, len(LABELS)), np.float32)
        with _single_thread(self):
            x = self.embed(tokens, text)
            for layer in range(self.layers):
                x = self._bigru(x, f"gru.l{layer}")
            return self._head(x[numbers])

    def _head(self, x: np.ndarray) -> np.ndarray:
        """Label log-probabilities from the GRU states of the number tokens."""
        w = self.w
        hid = np.tanh(x @ w["head.0.weight"].T + w["head.0.bias"])
        logits = hid @ w["head.2.weight"].T + w["head.2.bias"]
        logits = logits - logits.max(axis=1, keepdims=True)
        out: np.ndarray = logits - np.log(np.exp(logits).sum(axis=1, keepdims=True))
        return out


class TaggerEnsemble:
    """Several taggers (trained from different seeds) whose label distributions are averaged.

    On words no member saw in training, each network's guess is partly arbitrary, and
    networks from different seeds guess differently; the average of their probabilities
    keeps what they agree on. Same interface as :class:`Tagger`.
    """

    def __init__(self, members: Sequence[Tagger]) -> None:
        if not members:
            raise ValueError("an ensemble needs at least one tagger")
        shapes = {(m.layers, m.w["gru.l0.weight_hh"].shape) for m in members}
        if len(shapes) != 1:
            raise ValueError(f"ensemble members differ in GRU layers or sizes: {sorted(shapes)}")
        self.members = tuple(members)
        self.layers = members[0].layers
        self._stacks: dict[str, tuple[np.ndarray, ...]] = {}

    def _stack(self, prefix: str) -> tuple[np.ndarray, ...]:
        """The members' weights of one GRU layer, concatenated once for :func:`_bigru_stack`."""
        got = self._stacks.get(prefix)
        if got is None:
            parts = zip(*(m._layer(prefix) for m in self.members), strict=True)
            got = self._stacks[prefix] = tuple(np.concatenate(p) for p in parts)
        return got

    def log_probs(self, tokens: Sequence[Token], text: str = "") -> np.ndarray:
        """``(numbers, len(LABELS))``: the log of the members' mean probabilities."""
        numbers = [i for i, t in enumerate(tokens) if t.is_number]
        if not numbers:
            return np.zeros((0, len(LABELS)), np.float32)
        with _single_thread(self.members[0]):
            shared: dict[Any, np.ndarray] = {}  # the command's features, for every member
            x = np.stack([m.embed(tokens, text, shared) for m in self.members])
            for layer in range(self.layers):
                x = _bigru_stack(x, self._stack(f"gru.l{layer}"))
            stacked = np.stack([m._head(x[k, numbers]) for k, m in enumerate(self.members)])
        return _log_mean_prob(stacked)


def _log_mean_prob(stacked: np.ndarray) -> np.ndarray:
    """The log of the mean of ``exp(stacked)`` over the first axis (computed stably)."""
    top = stacked.max(axis=0)
    out: np.ndarray = top + np.log(np.exp(stacked - top).mean(axis=0))
    return out


class TaggerMix:
    """Taggers of any kind (the shipped one, an encoder tagger ...) with their label
    probabilities averaged: networks that err on different words correct each other. Same
    interface as :class:`Tagger`; the members run one after the other."""

    def __init__(self, members: Sequence[Any]) -> None:
        if len(members) < 2:
            raise ValueError("a mix needs at least two taggers")
        for m in members:
            if not callable(getattr(m, "log_probs", None)):
                raise TypeError(f"{type(m).__name__} has no log_probs: not a tagger")
        self.members = tuple(members)

    def log_probs(self, tokens: Sequence[Token], text: str = "") -> np.ndarray:
        """``(numbers, len(LABELS))``: the log of the members' mean probabilities."""
        stacked = np.stack(
            [np.asarray(m.log_probs(tokens, text), np.float64) for m in self.members]
        )
        return _log_mean_prob(stacked)


_ENSEMBLE = "nl2ltl-tagger-ensemble-1"


def load_tagger(path: str | Path) -> Tagger | TaggerEnsemble:
    """A tagger, or an ensemble of them, from a file of ``nl2ltl.training.train`` or
    :func:`combine`."""
    from safetensors import safe_open
    from safetensors.numpy import load_file

    p = Path(path)
    with safe_open(str(p), framework="numpy") as fh:
        meta = fh.metadata() or {}
    weights = load_file(str(p))
    if meta.get("format") != _ENSEMBLE:
        return Tagger.from_parts(weights, meta, str(p))
    try:
        metas = json.loads(meta["members"])
    except (KeyError, ValueError) as err:
        raise ValueError(f"{p}: an ensemble without its members' metadata ({err})") from err
    members = []
    for i, member_meta in enumerate(metas):
        prefix = f"m{i}."
        part = {k[len(prefix) :]: v for k, v in weights.items() if k.startswith(prefix)}
        members.append(Tagger.from_parts(part, member_meta, f"{p} member {i}"))
    return TaggerEnsemble(members)


def combine(paths: Sequence[str | Path], out: str | Path) -> None:
    """Write the taggers of ``paths`` (files of ``nl2ltl.training.train``) as one ensemble file."""
    from safetensors import safe_open
    from safetensors.numpy import load_file, save_file

    tensors: dict[str, np.ndarray] = {}
    metas = []
    for i, path in enumerate(paths):
        with safe_open(str(path), framework="numpy") as fh:
            meta = fh.metadata() or {}
        if meta.get("format") == _ENSEMBLE:
            raise ValueError(f"{path}: already an ensemble; combine single taggers")
        weights = load_file(str(path))
        Tagger.from_parts(weights, meta, str(path))  # each must load on its own
        metas.append(meta)
        tensors.update({f"m{i}.{k}": v for k, v in weights.items()})
    Path(out).parent.mkdir(parents=True, exist_ok=True)
    save_file(tensors, str(out), metadata={"format": _ENSEMBLE, "members": json.dumps(metas)})
