"""A reader of the WordNet 3.0 database files (``wndb`` format), for building the sense table.

Only :mod:`nl2ltl.senses`' build step uses it, on a WordNet installation such as Debian's
``wordnet-base`` (``/usr/share/wordnet``); the shipped translator never reads WordNet itself.
NLTK's reader was the first choice, but it refuses paths outside its data folders and needs files
(``lexnames``, ``index.sense``) that this installation does not have; the format is small and
documented (``man 5 wndb``), so this module reads the three things the build needs: the senses of a
lemma in frequency order, the lemmas of a synset, and a synset's pointers.

>>> import io
>>> db = WordNetDB.from_text(
...     index={"n": "dog n 1 1 @ 1 0 00000001  \\n", "v": "", "a": "", "r": ""},
...     data={"n": "00000001 05 n 02 dog 0 domestic_dog 0 001 @ 00000002 n 0000 | a dog  \\n"
...                "00000002 05 n 01 canine 0 000 | a canid  \\n", "v": "", "a": "", "r": ""},
...     exceptions={"n": "", "v": "", "a": "", "r": ""})
>>> db.senses("dog")
[('n', 1)]
>>> db.lemmas(("n", 1)), db.pointers(("n", 1), "@")
(('dog', 'domestic_dog'), [('n', 2)])
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType

__all__ = ["POS", "Synset", "WordNetDB", "WordNetError"]

#: WordNet's parts of speech, as in its file names (``index.noun``...) and its one-letter tags.
POS = MappingProxyType({"n": "noun", "v": "verb", "a": "adj", "r": "adv"})

Synset = tuple[str, int]
"""A synset: its part of speech ("n", "v", "a", "r"; satellites are "a") and its byte offset."""

_MARKER = re.compile(r"\([a-z]+\)$")  # adjective position markers: "galore(ip)"


class WordNetError(ValueError):
    """The WordNet files are missing or not in the wndb format."""


@dataclass(frozen=True)
class WordNetDB:
    """The parts of WordNet the sense table needs; build with :meth:`read`."""

    index: Mapping[str, tuple[Synset, ...]]
    lemma_names: Mapping[Synset, tuple[str, ...]]
    links: Mapping[Synset, tuple[tuple[str, Synset], ...]]
    exceptions: Mapping[str, tuple[str, ...]] = field(default_factory=dict)

    @classmethod
    def read(cls, root: str | Path) -> WordNetDB:
        """Read ``index.*``, ``data.*`` and ``*.exc`` under ``root`` (e.g. /usr/share/wordnet)."""
        folder = Path(root)

        def load(name: str) -> str:
            path = folder / name
            try:
                return path.read_text(encoding="utf-8", errors="replace")
            except OSError as err:
                raise WordNetError(
                    f"{path}: cannot read a WordNet file ({err.strerror}); install WordNet 3.0 "
                    "(Debian: apt-get install wordnet-base) and pass its folder"
                ) from None

        return cls.from_text(
            index={p: load(f"index.{name}") for p, name in POS.items()},
            data={p: load(f"data.{name}") for p, name in POS.items()},
            exceptions={p: load(f"{name}.exc") for p, name in POS.items()},
        )

    @classmethod
    def from_text(
        cls,
        *,
        index: Mapping[str, str],
        data: Mapping[str, str],
        exceptions: Mapping[str, str],
    ) -> WordNetDB:
        """Parse the files' contents, by part of speech (as :meth:`read` does)."""
        senses: dict[str, list[Synset]] = {}
        for pos in POS:
            for line in _records(index[pos]):
                parts = line.split()
                try:
                    n_ptr = int(parts[3])
                    offsets = [int(x) for x in parts[6 + n_ptr :]]
                except (IndexError, ValueError):
                    raise WordNetError(f"index.{POS[pos]}: bad line {line[:60]!r}") from None
                senses.setdefault(parts[0], []).extend((pos, off) for off in offsets)
        lemma_names: dict[Synset, tuple[str, ...]] = {}
        links: dict[Synset, tuple[tuple[str, Synset], ...]] = {}
        for pos in POS:
            for line in _records(data[pos]):
                parts = line.split(" | ", 1)[0].split()
                try:
                    key: Synset = (pos, int(parts[0]))
                    n_words = int(parts[3], 16)
                    words = parts[4 : 4 + 2 * n_words : 2]
                    at = 4 + 2 * n_words
                    n_ptr = int(parts[at])
                    ptrs = parts[at + 1 : at + 1 + 4 * n_ptr]
                except (IndexError, ValueError):
                    raise WordNetError(f"data.{POS[pos]}: bad line {line[:60]!r}") from None
                lemma_names[key] = tuple(_MARKER.sub("", w).lower() for w in words)
                links[key] = tuple(
                    (ptrs[i], ("a" if ptrs[i + 2] == "s" else ptrs[i + 2], int(ptrs[i + 1])))
                    for i in range(0, len(ptrs), 4)
                )
        exc: dict[str, list[str]] = {}
        for pos in POS:
            for line in _records(exceptions[pos]):
                form, *bases = line.split()
                exc.setdefault(form, []).extend(b for b in bases if b not in exc.get(form, ()))
        return cls(
            index=MappingProxyType({k: tuple(v) for k, v in senses.items()}),
            lemma_names=MappingProxyType(lemma_names),
            links=MappingProxyType(links),
            exceptions=MappingProxyType({k: tuple(v) for k, v in exc.items()}),
        )

    def senses(self, lemma: str) -> list[Synset]:
        """The synsets of a lemma ("keep_out"), each part of speech in WordNet's frequency order."""
        return list(self.index.get(lemma, ()))

    def lemmas(self, synset: Synset) -> tuple[str, ...]:
        return self.lemma_names.get(synset, ())

    def pointers(self, synset: Synset, symbols: Iterable[str] | str) -> list[Synset]:
        """Targets of the synset's pointers whose symbol is one of ``symbols`` ("@": hypernym)."""
        wanted = {symbols} if isinstance(symbols, str) else set(symbols)
        return [target for sym, target in self.links.get(synset, ()) if sym in wanted]


def _records(text: str) -> Iterable[str]:
    """Non-empty lines, without the licence header (lines that start with spaces)."""
    for line in text.splitlines():
        if line and not line.startswith(" "):
            yield line
