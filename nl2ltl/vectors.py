"""Pretrained word vectors as token features: an unseen word lands near the words it means.

The shipped tagger learns its word vectors from the generated corpus, so a word the corpus holds
out ("barred", "sequentially", "contingent") reaches it only through its letters. A
:class:`WordVectors` table brings what a model pretrained on general English knows about such
words: one fixed vector per word, which the tagger projects with a learned matrix and adds to the
token's embedding. Words with similar meanings have similar vectors, so an unseen word inherits
what its neighbours taught the network ("barred" lies next to "ban", "banned" and "restricted";
"sequentially" next to "sequence" and "precedes").

The table is built once, from an encoder pretrained on English (all-MiniLM-L6-v2), with
``python -m nl2ltl.training.vectors`` (:mod:`nl2ltl.training.vectors`), and shipped in
``nl2ltl/data/vectors.safetensors`` (float16, no pickle).

Reading the table needs only numpy and safetensors. A word outside the table is looked up by its
base forms ("barred" -> "bar", "sequentially" -> "sequential"); failing that its vector is zero.
all-MiniLM-L6-v2 is licensed Apache-2.0; the file records its source.

>>> import numpy as np
>>> from nl2ltl.tagging import tokenize
>>> table = WordVectors(words=("ban", "wait"), matrix=np.eye(2, dtype=np.float16))
>>> table.token_vectors(tokenize("Banned until 3")).tolist()
[[1.0, 0.0], [0.0, 0.0], [0.0, 0.0]]
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import cached_property, lru_cache
from pathlib import Path

import numpy as np

from nl2ltl.tagging import Token

__all__ = ["DEFAULT_VECTORS", "WordVectors", "WordVectorsError", "default_vectors"]

DEFAULT_VECTORS = Path(__file__).with_name("data") / "vectors.safetensors"
_FORMAT = "nl2ltl-vectors-1"
#: The ``(suffix, replacement)`` pairs tried in turn on a word outside the table: WordNet's
#: detachment rules (its ``morphy``, all parts of speech together), then an adverb's base is
#: its adjective.
_SUFFIXES = (
    ("ses", "s"), ("xes", "x"), ("zes", "z"), ("ches", "ch"), ("shes", "sh"), ("men", "man"),
    ("ies", "y"), ("es", "e"), ("es", ""), ("s", ""), ("ed", "e"), ("ed", ""), ("ing", "e"),
    ("ing", ""), ("er", ""), ("est", ""), ("er", "e"), ("est", "e"),
    ("ally", "al"), ("ily", "y"), ("ly", ""),
)  # fmt: skip


def _base_forms(word: str) -> list[str]:
    """Every base a form may have, unchecked: itself, then each detached suffix's (once).

    >>> _base_forms("barring")
    ['barring', 'barre', 'barr']
    """
    out = [word]
    for suffix, repl in _SUFFIXES:
        if word.endswith(suffix) and len(word) > len(suffix) + 1:
            base = word[: -len(suffix)] + repl
            if base not in out:
                out.append(base)
    return out


class WordVectorsError(ValueError):
    """A word-vector file is missing, unreadable, of another format, or inconsistent."""


@dataclass(frozen=True)
class WordVectors:
    """One fixed vector per word.

    Args:
        words: the words, lower case, each once.
        matrix: ``(len(words), dims)``, row ``i`` the vector of ``words[i]`` (stored read-only).
        source: where the vectors come from (model, licence), recorded in the file.
    """

    words: tuple[str, ...]
    matrix: np.ndarray = field(repr=False)
    source: str = ""

    def __post_init__(self) -> None:
        matrix = np.array(self.matrix, dtype=np.float16)
        if matrix.ndim != 2 or matrix.shape[0] != len(self.words):
            raise WordVectorsError(
                f"{len(self.words)} words need a ({len(self.words)}, dims) matrix, "
                f"got shape {matrix.shape}"
            )
        index = {w: i for i, w in enumerate(self.words)}
        if len(index) != len(self.words):
            raise WordVectorsError("the words of a vector table must be distinct")
        matrix.flags.writeable = False
        object.__setattr__(self, "words", tuple(self.words))
        object.__setattr__(self, "matrix", matrix)
        # derived lookups (the table itself never changes)
        self.__dict__["_index"] = index
        self.__dict__["_rows"] = {}

    @property
    def dims(self) -> int:
        return int(self.matrix.shape[1])

    @cached_property
    def digest(self) -> str:
        """A short hash of the contents: a tagger records the table it was trained with."""
        h = hashlib.sha256(json.dumps(self.words, separators=(",", ":")).encode())
        h.update(self.matrix.tobytes())
        return h.hexdigest()[:16]

    def row(self, word: str) -> int | None:
        """The table's row for a word in any inflection (its base forms tried in turn)."""
        cache = self.__dict__["_rows"]
        if word in cache:
            return cache[word]  # type: ignore[no-any-return]
        index = self.__dict__["_index"]
        low = word.lower()
        got = index.get(low)
        if got is None:
            for base in _base_forms(low):
                got = index.get(base)
                if got is None and len(base) > 2 and base[-1] == base[-2] not in "aeiou":
                    got = index.get(base[:-1])  # a doubled consonant: "banned" -> "bann" -> "ban"
                if got is not None:
                    break
        cache[word] = got
        return got

    def token_vectors(self, tokens: Sequence[Token]) -> np.ndarray:
        """``(len(tokens), dims)`` float32: each word's vector, zero for numbers and unknowns."""
        out = np.zeros((len(tokens), self.dims), np.float32)
        where: list[int] = []
        rows: list[int] = []
        for i, t in enumerate(tokens):
            r = None if t.is_number else self.row(t.text)
            if r is not None:
                where.append(i)
                rows.append(r)
        if rows:
            out[where] = self.matrix[rows]
        return out

    # -- files -------------------------------------------------------------------------------

    def save(self, path: str | Path) -> None:
        from safetensors.numpy import save_file

        Path(path).parent.mkdir(parents=True, exist_ok=True)
        meta = {"format": _FORMAT, "words": json.dumps(self.words), "source": self.source}
        save_file({"vectors": np.ascontiguousarray(self.matrix)}, str(path), metadata=meta)

    @classmethod
    def load(cls, path: str | Path) -> WordVectors:
        from safetensors import SafetensorError, safe_open

        p = Path(path)
        try:
            with safe_open(str(p), framework="numpy") as fh:
                meta = fh.metadata() or {}
                if meta.get("format") != _FORMAT:
                    raise WordVectorsError(
                        f"{p}: not an {_FORMAT} file; rebuild it with "
                        "python -m nl2ltl.training.vectors"
                    )
                matrix = fh.get_tensor("vectors")
        except (OSError, SafetensorError) as err:
            raise WordVectorsError(f"{p}: not a readable vector table ({err})") from None
        return cls(words=tuple(json.loads(meta["words"])), matrix=matrix, source=meta["source"])


@lru_cache(maxsize=1)
def default_vectors() -> WordVectors:
    """The shipped table, read once."""
    return WordVectors.load(DEFAULT_VECTORS)
