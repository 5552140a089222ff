"""Word classes of everyday rule English, as token features for the tagger.

The classes are the keyword tables of the rule baseline (:mod:`nl2ltl.rules`), written by someone
who never saw the corpus generator: prohibitions, negations, permissions, preferences, lifted
bans, ordering words read forwards, backwards or as "wait until", chain idioms, "the same
goes for" markers and pronouns. Giving the network these classes is a small dose of prior
knowledge of English, which a model trained only on generated text lacks: an unseen idiom such as
"cleared to visit" still lights up the permission class.

>>> from nl2ltl.tagging import tokenize
>>> text = "Bot 7 is cleared to visit depot 1."
>>> feats = lexicon_features(text, tokenize(text))
>>> feats.shape, bool(feats[3, CLASSES.index("permit")])
((9, 12), True)
"""

from __future__ import annotations

import re
from collections.abc import Sequence

import numpy as np

from nl2ltl import rules
from nl2ltl.tagging import Token

__all__ = ["CLASSES", "lexicon_features"]


def _words(*names: str) -> re.Pattern[str]:
    words = "|".join(w for n in names for w in getattr(rules, n).split("|"))
    return re.compile(r"\b(?:" + words + r")\b")


_PATTERNS: tuple[tuple[str, re.Pattern[str]], ...] = (
    ("neg", rules._NEG),
    ("flip", rules._FLIP_NEG),
    ("permit", rules._PERMIT),
    ("prefer", rules._PREFER),
    ("lift", rules._LIFT),
    ("chain_idiom", rules._CHAIN_IDIOM),
    ("chain", _words("_CHAIN_WORDS")),
    ("fwd", _words("_FWD_WORDS")),
    ("rev", _words("_REV_WORDS")),
    ("wait", _words("_WAIT_WORDS")),
    ("marker", rules._MARKER),
    ("pronoun", rules._PRONOUN),
)
#: The class names, in feature order.
CLASSES = tuple(name for name, _ in _PATTERNS)


def lexicon_features(text: str, tokens: Sequence[Token]) -> np.ndarray:
    """``(tokens, len(CLASSES))`` 0/1: does a class's phrase cover the token."""
    out = np.zeros((len(tokens), len(CLASSES)), np.float32)
    if not tokens:
        return out
    lowered = text.lower()
    starts = np.array([t.start for t in tokens])
    ends = np.array([t.end for t in tokens])
    for k, (_, pattern) in enumerate(_PATTERNS):
        for m in pattern.finditer(lowered):
            out[(starts < m.end()) & (ends > m.start()), k] = 1.0
    return out
