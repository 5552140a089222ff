"""Misspelt id nouns and ordering words in an operator's text, spelt right.

:func:`fix_spelling` respells a word that is not English (not in the shipped word table,
:mod:`nl2ltl.vectors`) and is one edit from "task", "robot", "depot", "before", "after",
"until", "never" ... (two edits for words of six letters or more; a swap of two letters is one
edit), or one of a few shorthands ("tsk", "rbt", "dep", "b4") and contractions without their
apostrophe ("cant", "mustnt"). Where a word is as near to two words, it is respelt only if they
are forms of one word ("taks": "task" by a swap, "tasks" by an insert; the one as long wins).
An id noun is only respelt before an id or after a quantifier ("taks 5", "all robts", not
"taks five robots"), "b4" only before an id within three words, and the other words only
before a number in their sentence. "desk", "tack" and "ask" are English and stay.
"""

from __future__ import annotations

import functools
import re

from nl2ltl.number_words import NUMBER_WORD
from nl2ltl.ranges import ID_NOUNS
from nl2ltl.times import TIME_UNIT

__all__ = ["edit_distance", "fix_spelling", "is_english"]

_NOUN = "|".join(ID_NOUNS.values())

#: The words respelt: nouns that head ids.
_KIND_VOCAB = (
    *(w + s for w in ("robot", "task", "depot", "vehicle", "warehouse", "node") for s in ("", "s")),
    "delivery",
    "deliveries",
)
#: Ordering words and "never", respelt only before a number in their sentence.
_CUE_VOCAB = ("before", "after", "until", "precede", "precedes", "following", "never", "except")
#: Words whose "n't" is written without its apostrophe ("dont", "mustnt").
_APOSTROPHE_NT: tuple[str, ...] = ("do", "does", "did", "is", "are", "was", "were", "could")
_APOSTROPHE_NT += ("would", "should", "must", "need")
#: Shorthands one edit cannot reach, and what they stand for.
_SHORTHANDS = {
    "tsk": "task",
    "tsks": "tasks",
    "rbt": "robot",
    "rbts": "robots",
    "dpt": "depot",
    "dpts": "depots",
    "dep": "depot",
    "deps": "depots",
    "dept": "depot",
    "depts": "depots",
    "bfr": "before",
    "b4": "before",
    # contractions written without their apostrophe
    **{f"{w}nt": f"{w}n't" for w in _APOSTROPHE_NT},
    "cant": "can't",
    "wont": "won't",
    "shant": "shan't",
    "musnt": "mustn't",
}
#: After an id noun: an id ("5", "#5", "no. 5", "number five"), not a count ("5 robots").
_ID_AFTER = re.compile(
    rf"\s*(?:#\s*|no\.?\s*|number\s+)?(?:\d+|(?:{NUMBER_WORD})\b)"
    rf"(?![\w-]*\s+(?:{_NOUN}|{TIME_UNIT}))",
    re.IGNORECASE,
)
#: After an ordering word: a number later in its sentence.
_NUMBER_AHEAD = re.compile(rf"[^.!?;\n]*?(?:\d|\b(?:{NUMBER_WORD})\b)", re.IGNORECASE)
#: After "b4": an id within three words ("T3 b4 T5", "b4 starting task 5"), not "aisle B4.".
#: After "b4": an id within three words ("T3 b4 T5", "b4 starting tsk 5"), not "aisle B4.": a
#: short form, or a word that is (or is respelt as) a noun of ids before a number.
_ID_AHEAD = re.compile(
    rf"(?:\s+\w+){{0,2}}?\s+(?:(?P<noun>[^\W\d_]+)\.?\s*#?(?:\d|(?:{NUMBER_WORD})\b)|[rtd]-?\d)",
    re.IGNORECASE,
)
#: An abbreviation's dot before an id ("dep. 2"), which would end the sentence.
_ABBREVIATION = re.compile(r"\b(?P<word>dep|dpt|tsk|rbt)\.(?=\s*#?\d)", re.IGNORECASE)
_WORD = re.compile(r"\b[^\W\d_]{3,}\b|\bb4\b", re.IGNORECASE)


@functools.cache
def _english() -> frozenset[str]:
    """The words of the shipped word-vector table: whole English words and the corpus's."""
    from nl2ltl.vectors import default_vectors

    return frozenset(default_vectors().words)


def edit_distance(a: str, b: str) -> int:
    """Edits (insert, delete, replace, swap two neighbours) from ``a`` to ``b``."""
    prev2: list[int] = []
    prev = list(range(len(b) + 1))
    for i, ca in enumerate(a, 1):
        cur = [i]
        for j, cb in enumerate(b, 1):
            d = min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (ca != cb))
            if i > 1 and j > 1 and ca == b[j - 2] and a[i - 2] == cb:
                d = min(d, prev2[j - 2] + 1)
            cur.append(d)
        prev2, prev = prev, cur
    return prev[-1]


@functools.lru_cache(maxsize=4096)
def _nearest(word: str) -> str | None:
    """The one word of the vocabulary within reach of ``word`` (lower case), or None."""
    if word in _SHORTHANDS:
        return _SHORTHANDS[word]
    if len(word) < 4 or word in _KIND_VOCAB or word in _CUE_VOCAB or word in _english():
        return None
    reach = 1 if len(word) < 6 else 2
    best: list[tuple[int, str]] = []
    for target in (*_KIND_VOCAB, *_CUE_VOCAB):
        if abs(len(target) - len(word)) <= reach:
            d = edit_distance(word, target)
            if 0 < d <= reach:
                best.append((d, target))
    if not best:
        return None
    nearest = [t for d, t in best if d == min(best)[0]]
    if len({_stem(t) for t in nearest}) > 1:
        return None  # two words within the same reach: no telling which was meant
    # one word in two forms ("taks": "task" by a swap, "tasks" by an insert): the one as long
    return min(nearest, key=lambda t: (abs(len(t) - len(word)), len(t)))


def is_english(word: str) -> bool:
    """Whether ``word`` (lower case) is in the shipped word table: English, not a misspelling."""
    return word in _english()


def _stem(word: str) -> str:
    """``word`` less a plural or verb ending: "tasks" and "task", "deliveries" and "delivery"."""
    return re.sub(r"(?:ies|y|s)$", "", word)


def _respelt(m: re.Match[str]) -> str:
    word = m[0]
    low = word.lower()
    target = _nearest(low)
    if target is None:
        return word
    text, end = m.string, m.end()
    if target in _KIND_VOCAB:
        if not _ID_AFTER.match(text, end) and not _QUANTIFIER_BEFORE.search(text, 0, m.start()):
            return word
        if low in ("dept", "depts") and not _ROBOT.search(text):
            return word  # "the dept 4 head": a department, where no robot is named
    elif low == "b4":
        ahead = _ID_AHEAD.match(text, end)
        if ahead is None or not _names_ids(ahead["noun"]):
            return word
    elif not _NUMBER_AHEAD.match(text, end):
        return word
    if word.isupper() and len(word) > 1:
        return target.upper()
    return target.capitalize() if word[0].isupper() else target


#: A robot named ("bot 0", "r3"): "dept 3" near one is a depot.
_ROBOT = re.compile(r"\b(?:robots?|bots?|units?|agvs?|r)\s*#?\d", re.IGNORECASE)
#: A quantifier right before a word ("all robts"): the word is the noun of a set of ids.
_QUANTIFIER_BEFORE = re.compile(r"\b(?:all|every|each|any|no|both|none\s+of\s+the)\s+$", re.I)


def _names_ids(noun: str | None) -> bool:
    """Whether ``noun`` (None for a short form like "T5") is a noun of ids, as written or as
    respelt."""
    if noun is None or noun.lower() in ("r", "t", "d"):
        return True
    low = noun.lower()
    return re.fullmatch(_NOUN, low) is not None or _nearest(low) in _KIND_VOCAB


def fix_spelling(text: str) -> str:
    """``text`` with misspelt id nouns and ordering words spelt right (see the module).

    >>> fix_spelling("Do taks 3 befor tsk 5; the desk 2 stays.")
    'Do task 3 before task 5; the desk 2 stays.'
    """
    text = _TWO_FOR_TO.sub(lambda m: f"{m[1] or m[2]} to ", text) if " 2 " in text else text
    text = _NEGATION.sub(_negation, text)
    if "xc" in text.lower() or "bar" in text.lower():
        text = _EXCEPT_SHORT.sub("except ", text)  # "no robot exc 2 and 3", ", bar robot 6,"
    return _WORD.sub(_respelt, _ABBREVIATION.sub(r"\g<word>", text))


#: "except" cut short before the ids it leaves out ("exc 2", "excl. r4", "xcept robot 1"), or
#: said "bar" (", bar robot 6,").
_EXCEPT_SHORT = re.compile(
    r"(?:\b(?:exc|excl|excpt|xcept)\b\.?|(?<=,)\s*(?:bar|barring))\s*"
    r"(?=(?:robots?|bots?|units?|r|#)?\s*\d)",
    re.IGNORECASE,
)


#: Negated modals typed without their apostrophe or a letter ("shoudnt", "musnt").
_NEGATIONS = {
    **dict.fromkeys(("shouldnt", "shoudnt", "shudnt", "shoudn't", "shoulnt"), "shouldn't"),
    **dict.fromkeys(("mustnt", "musnt", "musn't"), "mustn't"),
    "dont": "don't",
    "shud": "should",
    **dict.fromkeys(("doesnt", "dosnt", "dosen't"), "doesn't"),
    **dict.fromkeys(("cannnot", "canot", "cannt"), "cannot"),
}
_NEGATION = re.compile(r"\b(?:" + "|".join(map(re.escape, _NEGATIONS)) + r")(?![\w'])", re.I)


def _negation(m: re.Match[str]) -> str:
    right = _NEGATIONS[m[0].lower()]
    return right.upper() if m[0].isupper() else right


#: "2" for "to" between a modal and its verb ("task 8 needs 2 be finished"): not an id.
_TWO_FOR_TO = re.compile(
    r"\b(needs?|has|have|got|ought|wants?|going|is|are|supposed|allowed)\s+2\s+"
    r"(?=(?:be|go|finish|happen|come|wait|stay|avoid|keep|enter|visit|use)\b)"
    r"|\b(go|goes|come|get|drive|send\s+(?:it|them))\s+2\s+(?=(?:dep|depot|task|tsk|the)\b|(?:t|d|dep|depot|task)\d)",
    re.IGNORECASE,
)
