"""Word classes of everyday rule English: token features for the tagger, cues for its decoder.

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

The same classes also give the decoder its cues (:func:`number_cues`): what the words between
and after the numbers say about how the numbers may group into rules.

Beyond its keywords, the baseline's reading of the whole command can be a feature too
(:func:`rule_roles`): the role its clauses give each number's id, which the shipped
translator's first member reads.

>>> from nl2ltl.tagging import tokenize
>>> text = "Bot 7 is cleared to visit depot 1."
>>> feats = lexicon_features(text, tokenize(text))
>>> feats.shape, bool(feats[3, CLASSES.index("permit")])
((9, 12), True)
"""

from __future__ import annotations

import dataclasses
import re
from collections.abc import Sequence

import numpy as np

from nl2ltl import rules
from nl2ltl.ranges import ID_NOUNS
from nl2ltl.tagging import Cues, Token

__all__ = ["CLASSES", "RULE_ROLES", "lexicon_features", "number_cues", "rule_roles"]


_PATTERNS = tuple(rules.WORD_CLASSES.items())
#: The class names, in feature order.
CLASSES = tuple(rules.WORD_CLASSES)
#: Classes that a chain idiom's span overrides: the ordering words.
_ORDER_CLASSES = frozenset(("fwd", "rev", "wait", "chain"))
#: What lets a rule go on after it is complete: "so must", "the same goes for", "neither are".
_ELLIPSIS = re.compile(rules.WORD_CLASSES["marker"].pattern + r"|\b(?:neither|nor)\b")
#: The ordering words of every reading: forwards, backwards, "wait until" and chains.
_ORDER_WORD = re.compile("|".join(rules.WORD_CLASSES[c].pattern for c in sorted(_ORDER_CLASSES)))
#: The words that read two sides as an order ("before", "after", "until"), not a chain's "then".
_RELATION_WORD = re.compile("|".join(rules.WORD_CLASSES[c].pattern for c in ("fwd", "rev", "wait")))
_CONJUNCTION = re.compile(r"\b(?:and|or)\b|,")
# The noun of ids right before a number ("robot 3", "job #100", "task no. 4", "R3", "dep. 2").
_NOUN_BEFORE = re.compile(
    r"(?:\b(?:"
    + "|".join(f"(?P<{kind}>{words})" for kind, words in ID_NOUNS.items())
    + r")\s*(?:number\s*|no\.\s*)?#?\s*"
    + r"|\b(?P<robot_letter>r)|\b(?P<task_letter>t)|\b(?P<depot_letter>d|dep\.?\s*))$"
)
#: What may stand before the next id of a list of tasks: "task", "delivery point", "T", "no.", "#".
_TASK_NOUN = rf"(?:(?:{rules.TASK_WORDS}|delivery points?|t|no\.|number)\s*)?#?\s*"
#: Only "and" or "or" between two numbers, with at most a task noun: "tasks 46 and 1", "T4 or T5".
_AND = re.compile(rf"\s+(?:and|or)\s+{_TASK_NOUN}")
#: A chain idiom within a few words, before any digit or sentence end ("... and T45 one after the
#: other", "... and 20 strictly in sequence"), but not the noun "order" ("set foot in order 6").
_CHAIN_IDIOM_AFTER = re.compile(
    r"[^\d.!?;:]{0,30}?(?:" + rules.WORD_CLASSES["chain_idiom"].pattern + r")(?!\s*#?\d)"
)
#: Between two numbers of one written list: a comma, or "and" or "or", and at most a task noun
#: ("Task 5, task 6 and task 7"). A comma with "and" joins clauses as often ("... clear of D2,
#: and tasks 61 and 20 in that order"), so it does not count.
_LIST = re.compile(rf"(?:\s*,\s*|\s+(?:and|or)\s+){_TASK_NOUN}")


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


#: The roles :func:`rule_roles` marks, one column each.
RULE_ROLES = ("robot", "place", "pred", "succ")
_RULES = rules.RuleTranslator()


def rule_roles(text: str, tokens: Sequence[Token]) -> np.ndarray:
    """``(tokens, len(RULE_ROLES))`` 0/1: the roles the rule baseline gives each number's id
    (:meth:`nl2ltl.rules.RuleTranslator.roles`), so a tagger can learn where to trust the
    baseline's reading of the whole command: its clause splits, lists and follow-ups. An id
    written twice in two roles ("robot 3 ... task 3") lights both on both numbers.

    >>> from nl2ltl.tagging import tokenize
    >>> text = "Keep robot 2 out of depot 1; task 7 before task 2."
    >>> tokens = tokenize(text)
    >>> feats = rule_roles(text, tokens)
    >>> [feats[i].astype(int).tolist() for i, t in enumerate(tokens) if t.is_number]
    [[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0], [1, 0, 0, 1]]
    """
    out = np.zeros((len(tokens), len(RULE_ROLES)), np.float32)
    if not any(t.is_number for t in tokens):
        return out
    got = _RULES.roles(text)
    for i, t in enumerate(tokens):
        if t.value is None:
            continue
        for k, role in enumerate(RULE_ROLES):
            if (role, t.value) in got:
                out[i, k] = 1.0
    return out


def number_cues(text: str, tokens: Sequence[Token]) -> list[Cues]:
    """Per number token, what the words around it tell the decoder (its
    :class:`~nl2ltl.tagging.Cues`): an ellipsis phrase, an ordering word (not after "and", "or"
    or a comma) or a bare "and" between it and the number before it, a chain idiom after it or
    after the written list it is in.
    None of these ever blocks a reading of the generated corpus (a test checks it): they only
    keep the decoder from readings that no rule is written as.

    >>> from nl2ltl.tagging import tokenize
    >>> text = "R0 must avoid T1, and so must R5. T1 before T3 and T2, T4 in that order."
    >>> cues = number_cues(text, tokenize(text))
    >>> [(c.ellipsis_before, c.order_word_before, c.chain_idiom_after, c.and_before) for c in cues]
    ... # doctest: +NORMALIZE_WHITESPACE
    [(False, False, False, False), (False, False, False, False), (True, False, False, False),
     (False, False, False, False), (False, True, False, False), (False, False, True, True),
     (False, False, True, False)]
    """
    lowered = text.lower()
    out = []
    listed = []  # per number: is it in one written list with the number before it
    related = []  # per number: does an ordering word stand before it
    prev = 0
    for t in tokens:
        if not t.is_number:
            continue
        gap = lowered[prev : t.start]
        word = _ORDER_WORD.search(gap)
        noun = _NOUN_BEFORE.search(gap)
        out.append(
            Cues(
                noun=None if noun is None else str(noun.lastgroup).removesuffix("_letter"),
                ellipsis_before=_ELLIPSIS.search(gap) is not None,
                order_word_before=word is not None
                and not _CONJUNCTION.search(gap, 0, word.start()),
                chain_idiom_after=_CHAIN_IDIOM_AFTER.match(lowered, t.end) is not None,
                and_before=prev > 0 and _AND.fullmatch(gap) is not None,
            )
        )
        listed.append(prev > 0 and _LIST.fullmatch(gap) is not None)
        related.append(_RELATION_WORD.search(gap) is not None)
        prev = t.end
    # A chain idiom after a list covers the whole list: "Task 5, task 6 and task 7 ... one
    # after another" is a chain of three. A number after "before" or "after" heads a lead-in
    # instead ("Before task 12, 18 and 19 must be done in that order").
    for i in range(len(out) - 1, 0, -1):
        if out[i].chain_idiom_after and listed[i] and not related[i - 1]:
            out[i - 1] = dataclasses.replace(out[i - 1], chain_idiom_after=True)
    return out
