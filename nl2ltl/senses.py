"""WordNet senses as token features: unseen words that mean what a known word means.

A model trained only on generated text has never seen "contingent on", "in advance of" or "hold
off on" if the corpus holds those idioms out; WordNet knows that they share a synset with
"dependent on", "ahead" and "wait". The :class:`SenseTable` maps every word form, and every
WordNet collocation of up to four words ("keep_out", "in_advance"), to the *sense ids* of its most
frequent senses and their hypernyms (and, for adjectives, the heads they are similar to). The
tagger embeds a token as the mean of its sense ids' vectors, next to its word and n-gram vectors,
so an unseen word inherits what its synonyms taught the network.

Only senses that some word of the training corpus has get an id (others could never be trained),
and the table keeps only forms that have at least one such sense. It is built once from WordNet
3.0 with ``python -m nl2ltl.senses --wordnet /usr/share/wordnet`` (Debian: ``apt-get install
wordnet-base``) and shipped in ``nl2ltl/data/senses.json.gz``; WordNet's licence (BSD-like,
Princeton University) allows redistribution with its notice, which the file carries.

>>> from nl2ltl.tagging import tokenize
>>> table = SenseTable(forms={"wait": (1, 2), "hold_off": (2,)}, exceptions={}, size=2)
>>> table.token_senses(tokenize("Hold off on task 3"))
[[2], [2], [], [], []]
>>> table.token_senses(tokenize("waiting"))
[[1, 2]]
"""

from __future__ import annotations

import argparse
import gzip
import hashlib
import json
import sys
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from functools import cached_property, lru_cache
from pathlib import Path
from types import MappingProxyType
from typing import Any

import numpy as np

from nl2ltl.tagging import Token

__all__ = [
    "DEFAULT_TABLE",
    "SenseTable",
    "SenseTableError",
    "base_forms",
    "build_table",
    "default_table",
    "main",
    "sense_bags",
    "training_sentences",
]

DEFAULT_TABLE = Path(__file__).with_name("data") / "senses.json.gz"
#: The longest WordNet collocation looked up, in words.
MAX_WORDS = 4
#: WordNet's detachment rules (its ``morphy``), all parts of speech together.
_SUFFIXES = (
    ("ses", "s"), ("xes", "x"), ("zes", "z"), ("ches", "ch"), ("shes", "sh"), ("men", "man"),
    ("ies", "y"), ("es", "e"), ("es", ""), ("s", ""), ("ed", "e"), ("ed", ""), ("ing", "e"),
    ("ing", ""), ("er", ""), ("est", ""), ("er", "e"), ("est", "e"),
)  # fmt: skip
_FORMAT = "nl2ltl-senses-1"
_NOTICE = (
    "Derived from WordNet 3.0. Copyright 2006 by Princeton University. All rights reserved. "
    "THIS SOFTWARE AND DATABASE IS PROVIDED 'AS IS' AND PRINCETON UNIVERSITY MAKES NO "
    "REPRESENTATIONS OR WARRANTIES, EXPRESS OR IMPLIED. The name of Princeton University or "
    "Princeton may not be used in advertising or publicity pertaining to distribution of the "
    "software and/or database. See https://wordnet.princeton.edu/license-and-commercial-use"
)


def base_forms(
    word: str,
    exceptions: Mapping[str, tuple[str, ...]],
    *,
    extra: Sequence[tuple[str, str]] = (),
) -> list[str]:
    """Every lemma a form may be, unchecked: itself, its exceptions, its detached suffixes
    (WordNet's, then ``extra``'s ``(suffix, replacement)`` pairs).

    >>> base_forms("barring", {})
    ['barring', 'barre', 'barr']
    """
    out = [word, *exceptions.get(word, ())]
    for suffix, repl in (*_SUFFIXES, *extra):
        if word.endswith(suffix) and len(word) > len(suffix) + 1:
            base = word[: -len(suffix)] + repl
            if base not in out:
                out.append(base)
    return out


class SenseTableError(ValueError):
    """A sense table file is missing, unreadable or of another format."""


@dataclass(frozen=True)
class SenseTable:
    """Word forms and collocations -> sense ids (``1..size``; 0 is reserved for padding).

    Args:
        forms: lemma or collocation (words joined by ``_``) -> its sense ids.
        exceptions: irregular form -> its lemmas ("kept" -> ("keep",)), as WordNet lists them.
        size: the number of sense ids.
    """

    forms: Mapping[str, tuple[int, ...]]
    exceptions: Mapping[str, tuple[str, ...]]
    size: int

    def __post_init__(self) -> None:
        object.__setattr__(self, "forms", MappingProxyType(dict(self.forms)))
        object.__setattr__(self, "exceptions", MappingProxyType(dict(self.exceptions)))
        # derived lookups, filled as words are met (the table itself never changes)
        self.__dict__["_lemmas"] = {}
        self.__dict__["_starts"] = {}
        self.__dict__["_heads"] = frozenset(
            f.replace("-", "_").split("_", 1)[0] for f in self.forms if "_" in f or "-" in f
        )

    @cached_property
    def digest(self) -> str:
        """A short hash of the contents: a tagger records the table it was trained with."""
        blob = json.dumps(
            [sorted(self.forms.items()), sorted(self.exceptions.items()), self.size],
            separators=(",", ":"),
        )
        return hashlib.sha256(blob.encode()).hexdigest()[:16]

    def lemmas(self, word: str) -> list[str]:
        """The table's lemmas a form can be (WordNet's morphy: exceptions, then suffix rules)."""
        got = self.__dict__["_lemmas"].get(word)
        if got is None:
            got = self.__dict__["_lemmas"][word] = tuple(
                b for b in base_forms(word, self.exceptions) if b in self.forms
            )
        return list(got)

    def word_senses(self, word: str) -> list[int]:
        """The sense ids of a single word, in any inflection."""
        out: list[int] = []
        for lemma in self.lemmas(word):
            out.extend(s for s in self.forms[lemma] if s not in out)
        return out

    def token_senses(self, tokens: Sequence[Token]) -> list[list[int]]:
        """Each token's sense ids: its own, plus those of every collocation that covers it."""
        out = [[] if t.is_number else self.word_senses(t.text) for t in tokens]
        for i in range(len(tokens)):
            if not self._may_start(tokens[i].text):
                continue
            for j in range(min(len(tokens), i + MAX_WORDS), i + 1, -1):
                ids = self._collocation(tokens[i:j])
                if ids:
                    for k in range(i, j):
                        out[k].extend(s for s in ids if s not in out[k])
                    break
        return out

    def _may_start(self, word: str) -> bool:
        """Can a collocation of the table start with this word (in any inflection)?"""
        cache, heads = self.__dict__["_starts"], self.__dict__["_heads"]
        got = cache.get(word)
        if got is None:
            got = cache[word] = word in heads or any(b in heads for b in self.lemmas(word))
        return bool(got)

    def _collocation(self, tokens: Sequence[Token]) -> tuple[int, ...]:
        if any(t.is_number for t in tokens) or tokens[-1].text == "-":
            return ()
        key = ""
        for t in tokens:
            key += t.text if (t.text == "-" or key.endswith("-") or not key) else "_" + t.text
        if key in self.forms:
            return self.forms[key]
        head, _, rest = key.partition("_")
        if not rest:
            return ()
        for lemma in self.lemmas(head):  # inflected first word: "kept out" -> "keep_out"
            got = self.forms.get(f"{lemma}_{rest}")
            if got:
                return got
        return ()

    # -- files -------------------------------------------------------------------------------

    def save(self, path: str | Path) -> None:
        doc = {
            "format": _FORMAT,
            "notice": _NOTICE,
            "size": self.size,
            "forms": {k: list(v) for k, v in sorted(self.forms.items())},
            "exceptions": {k: list(v) for k, v in sorted(self.exceptions.items())},
        }
        blob = json.dumps(doc, separators=(",", ":"), ensure_ascii=False).encode()
        Path(path).parent.mkdir(parents=True, exist_ok=True)
        Path(path).write_bytes(gzip.compress(blob, mtime=0))

    @classmethod
    def load(cls, path: str | Path) -> SenseTable:
        p = Path(path)
        try:
            doc = json.loads(gzip.decompress(p.read_bytes()))
        except (OSError, ValueError) as err:
            raise SenseTableError(f"{p}: not a readable sense table ({err})") from None
        if not isinstance(doc, dict) or doc.get("format") != _FORMAT:
            raise SenseTableError(f"{p}: not an {_FORMAT} file; rebuild it with nl2ltl.senses")
        return cls(
            forms={k: tuple(v) for k, v in doc["forms"].items()},
            exceptions={k: tuple(v) for k, v in doc["exceptions"].items()},
            size=int(doc["size"]),
        )


def sense_bags(bags: Sequence[Sequence[int]]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Flat ids, bag offsets and weights for a sum of sense vectors scaled by 1/sqrt(bag size).

    The scale keeps a word with forty senses from drowning its word vector, while one shared
    sense still counts more than in a mean. An empty bag sums to zero.

    >>> ids, offsets, weights = sense_bags([[3, 5, 7, 9], [], [2]])
    >>> ids.tolist(), offsets.tolist(), weights.tolist()
    ([3, 5, 7, 9, 2], [0, 4, 4], [0.5, 0.5, 0.5, 0.5, 1.0])
    """
    sizes = np.array([len(b) for b in bags], np.int64)
    offsets = np.concatenate([[0], np.cumsum(sizes)[:-1]]).astype(np.int64)
    ids = np.fromiter((i for b in bags for i in b), np.int64, count=int(sizes.sum()))
    scale = 1.0 / np.sqrt(np.maximum(sizes, 1)).astype(np.float32)
    return ids, offsets, np.repeat(scale, sizes).astype(np.float32)


@lru_cache(maxsize=1)
def default_table() -> SenseTable:
    """The shipped table, read once."""
    return SenseTable.load(DEFAULT_TABLE)


def build_table(
    db: Any, sentences: Iterable[Sequence[Token]], *, senses_per_pos: int = 6
) -> SenseTable:
    """Build a table from a :class:`nl2ltl.wndb.WordNetDB` and the training corpus's sentences.

    A form's senses are its ``senses_per_pos`` most frequent synsets per part of speech, their
    hypernyms (``@``, ``@i``) and, for adjectives, the heads they are similar to (``&``). A sense
    gets an id only if some word or collocation of the training sentences has it: the others
    could never be trained.
    """
    lemmas = sorted(db.index)
    probe = SenseTable(
        forms={lemma: (i,) for i, lemma in enumerate(lemmas)}, exceptions=db.exceptions, size=0
    )

    def expand(lemma: str) -> list[Any]:
        by_pos: dict[str, int] = {}
        out: list[Any] = []
        for synset in db.senses(lemma):
            if by_pos.get(synset[0], 0) >= senses_per_pos:
                continue
            by_pos[synset[0]] = by_pos.get(synset[0], 0) + 1
            for s in (synset, *db.pointers(synset, ("@", "@i", "&"))):
                if s not in out:
                    out.append(s)
        return out

    used: set[int] = set()
    for tokens in sentences:
        for found in probe.token_senses(tokens):
            used.update(found)
    seen = {s for i in used for s in expand(lemmas[i])}
    ids = {s: i + 1 for i, s in enumerate(sorted(seen))}
    forms: dict[str, tuple[int, ...]] = {}
    for lemma in lemmas:
        got = tuple(ids[s] for s in expand(lemma) if s in ids)
        if got:
            forms[lemma] = got
    exceptions = {
        form: tuple(b for b in bases if b in forms)
        for form, bases in db.exceptions.items()
        if any(b in forms for b in bases)
    }
    return SenseTable(forms=forms, exceptions=exceptions, size=len(ids))


def training_sentences(rows: int, seed: int) -> list[list[Token]]:
    """The tokens of the first ``rows`` train-split commands of corpus seed ``seed``."""
    from nl2ltl.corpus import generate_rows
    from nl2ltl.schema import parse_user_message
    from nl2ltl.tagging import tokenize

    out = []
    for row in generate_rows(seed=seed, split="train", count=rows):
        text, _ = parse_user_message(row["messages"][1]["content"])
        out.append(tokenize(text))
    return out


def main(argv: Sequence[str] | None = None) -> int:
    """Build the sense table: ``python -m nl2ltl.senses --wordnet /usr/share/wordnet``."""
    from nl2ltl.wndb import WordNetDB, WordNetError

    p = argparse.ArgumentParser(prog="python -m nl2ltl.senses", description=main.__doc__)
    p.add_argument("--wordnet", required=True, help="folder of WordNet 3.0's index.* and data.*")
    p.add_argument("--out", default=str(DEFAULT_TABLE), help="file to write (.json.gz)")
    p.add_argument(
        "--train-rows", type=int, default=16800, help="train-split rows read (as nl2ltl.train)"
    )
    p.add_argument("--corpus-seed", type=int, default=1, help="as nl2ltl.train's --corpus-seed")
    p.add_argument("--senses-per-pos", type=int, default=6)
    args = p.parse_args(argv)
    try:
        db = WordNetDB.read(args.wordnet)
    except WordNetError as err:
        print(f"nl2ltl.senses: {err}", file=sys.stderr)
        return 2
    sentences = training_sentences(args.train_rows, args.corpus_seed)
    table = build_table(db, sentences, senses_per_pos=args.senses_per_pos)
    table.save(args.out)
    print(
        f"wrote {args.out}: {table.size} senses from {len(sentences)} training rows, "
        f"{len(table.forms)} forms, digest {table.digest}",
        file=sys.stderr,
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
