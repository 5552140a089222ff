"""Misspelt correction words, spelt right before a statement is read as a correction.

An operator who corrects themself types fast: "acutally make that depot 1", "sry, task 31 not
30", "scrach that". :func:`fix_correction_spelling` respells a word that is not English (not
in the shipped word table) and is one edit from a word of a correction or withdrawal
("actually", "sorry", "scratch", "disregard", "instead", ...; two edits for words of seven
letters or more, a swap of two letters is one edit), and a few short forms ("sry", "soz").
Where a word is as near to two of them, it stays as written. The text is lower case, as
:func:`nl2ltl.corrections.parse_directive` reads it.

>>> fix_correction_spelling("acutally make that depot 1.")
'actually make that depot 1.'
>>> fix_correction_spelling("sry, task 31 not 30")
'sorry, task 31 not 30'
"""

from __future__ import annotations

import functools
import re

from nl2ltl.spelling import edit_distance, is_english

__all__ = ["fix_correction_spelling"]

#: The words respelt: those that make a statement a correction or a withdrawal.
_VOCAB = (
    "actually",
    "sorry",
    "scratch",
    "disregard",
    "correction",
    "instead",
    "ignore",
    "forget",
    "delete",
    "remove",
    "backwards",
    "mistake",
    "meant",
    "never",
    "except",
    "reverse",
    "cancel",
    "wrong",
)

#: Short forms one edit cannot reach, and what they stand for.
_SHORT = {"sry": "sorry", "srry": "sorry", "soz": "sorry", "sorr": "sorry", "actly": "actually"}

_WORD = re.compile(r"\b[a-z]{3,}\b")


@functools.lru_cache(maxsize=2048)
def _nearest(word: str) -> str | None:
    """The one correction word within reach of ``word``, or None."""
    if word in _SHORT:
        return _SHORT[word]
    if len(word) < 4 or word in _VOCAB:
        return None
    reach = 1 if len(word) < 7 else 2
    near = {t for t in _VOCAB if abs(len(t) - len(word)) <= reach}
    best = sorted((edit_distance(word, t), t) for t in near)
    best = [(d, t) for d, t in best if 0 < d <= reach]
    if not best or (len(best) > 1 and best[0][0] == best[1][0]):
        return None  # none, or two as near: no telling which was meant
    return None if is_english(word) else best[0][1]  # the word table only for a near word


def fix_correction_spelling(text: str) -> str:
    """``text`` (lower case) with misspelt correction words spelt right (see the module)."""
    return _WORD.sub(lambda m: _nearest(m[0]) or m[0], text)
