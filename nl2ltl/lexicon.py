"""Word classes of everyday rule English, as token features for the tagger.

The classes are the keyword tables of the rule baseline (:mod:`nl2ltl.rules`), written by someone
who never saw the corpus generator: prohibitions, negations, permissions, preferences, lifted
bans, ordering words read forwards, backwards or as "wait until", chain idioms, "the same
goes for" markers and pronouns. Giving the network these classes is a small dose of prior
knowledge of English, which a model trained only on generated text lacks: an unseen idiom such as
"cleared to visit" still lights up the permission class.

A chain idiom owns its words: "after" in "one after the other" is part of a phrase that means
"in sequence", not the ordering word "after" (which reads its two sides backwards), so inside a
chain idiom the ordering classes stay off. No phrase of the generated training corpus is
changed by that rule, so the taggers trained before it read the same features there.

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

__all__ = ["CLASSES", "decoder_gates", "ellipsis_before", "lexicon_features", "order_word_before"]


_PATTERNS = tuple(rules.WORD_CLASSES.items())
#: The class names, in feature order.
CLASSES = tuple(rules.WORD_CLASSES)
#: Classes that a chain idiom's span overrides: the ordering words.
_ORDER_CLASSES = frozenset(("fwd", "rev", "wait", "chain"))
#: What lets a rule go on after it is complete: "so must", "the same goes for", "neither are".
_ELLIPSIS = re.compile(rules.WORD_CLASSES["marker"].pattern + r"|\b(?:neither|nor)\b")
#: The ordering words of every reading: forwards, backwards, "wait until" and chains.
_ORDER_WORD = re.compile("|".join(rules.WORD_CLASSES[c].pattern for c in sorted(_ORDER_CLASSES)))
_CONJUNCTION = re.compile(r"\b(?:and|or)\b|,")


def lexicon_features(text: str, tokens: Sequence[Token]) -> np.ndarray:
    """``(tokens, len(CLASSES))`` 0/1: does a class's phrase cover the token."""
    out = np.zeros((len(tokens), len(CLASSES)), np.float32)
    if not tokens:
        return out
    lowered = text.lower()
    starts = np.array([t.start for t in tokens])
    ends = np.array([t.end for t in tokens])
    matches = {name: [m.span() for m in p.finditer(lowered)] for name, p in _PATTERNS}
    idioms = matches["chain_idiom"]
    for k, name in enumerate(CLASSES):
        for a, b in matches[name]:
            if name in _ORDER_CLASSES and any(i <= a and b <= j for i, j in idioms):
                continue  # a word of a chain idiom ("after" in "one after the other")
            out[(starts < b) & (ends > a), k] = 1.0
    return out


def ellipsis_before(text: str, tokens: Sequence[Token]) -> list[bool]:
    """Per number token: does an ellipsis phrase ("and so must", "same for", "neither are") stand
    between it and the number before it (so that it may extend a complete rule:
    :func:`nl2ltl.tagging.decode`'s ``third_runs``)?

    >>> from nl2ltl.tagging import tokenize
    >>> text = "Robot 0 must avoid task 1, and so must robot 5; R2 must avoid D3."
    >>> ellipsis_before(text, tokenize(text))
    [False, False, True, False, False]
    """
    return _between_numbers(_ELLIPSIS, text, tokens)


def order_word_before(text: str, tokens: Sequence[Token]) -> list[bool]:
    """Per number token: does an ordering word ("before", "after", "until", "then") stand between
    it and the number before it, with no "and", "or" or comma ahead of it there (so that the two
    are not one list of predecessors or successors: ``joins`` of :func:`nl2ltl.tagging.decode`
    is its negation)? "before 40 and before 41" repeats one relation over a list, so the second
    "before" does not count.

    >>> from nl2ltl.tagging import tokenize
    >>> text = "Task 1 before task 3 and task 2 before task 4, and before task 5."
    >>> order_word_before(text, tokenize(text))
    [False, True, False, True, False]
    """
    lowered = text.lower()
    out = []
    prev = 0
    for t in tokens:
        if t.is_number:
            word = _ORDER_WORD.search(lowered, prev, t.start)
            out.append(word is not None and not _CONJUNCTION.search(lowered, prev, word.start()))
            prev = t.end
    return out


def decoder_gates(text: str, tokens: Sequence[Token]) -> dict[str, list[bool]]:
    """The keyword arguments of :func:`nl2ltl.tagging.decode` that the text's words decide:
    ``third_runs`` (:func:`ellipsis_before`) and ``joins`` (no :func:`order_word_before`)."""
    return {
        "third_runs": ellipsis_before(text, tokens),
        "joins": [not w for w in order_word_before(text, tokens)],
    }


def _between_numbers(pattern: re.Pattern[str], text: str, tokens: Sequence[Token]) -> list[bool]:
    lowered = text.lower()
    out = []
    prev = 0
    for t in tokens:
        if t.is_number:
            out.append(pattern.search(lowered, prev, t.start) is not None)
            prev = t.end
    return out
