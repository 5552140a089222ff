"""Sets and their exceptions written in forms that :mod:`nl2ltl.sets` does not read, rewritten
into forms it does, and whether a sentence grants a permission (which decides how a set with
an exception is read).

- An exception before its sentence: "Apart from depot 2, robot 1 can use any depot" reads
  "robot 1 can use any depot except depot 2".
- "any depot apart from depot 2" in a permission reads "any depot except depot 2" (the ban on
  what the permission leaves out, which the tagger reads after "except").
- "Robot 1 is the only robot allowed in depot 3" reads "only robot 1 may enter depot 3".
- An exception after its ids, in brackets: "(robot 6 excepted)" reads "(except robot 6)".

A sentence grants a permission (:func:`permits`) when it says "may", "can", "allowed", "fine"
...; not for an opening "Ok so:", nor for an exception said to be fine ("..., except robot 2,
it's fine").

>>> rewrite_set_forms("Apart from depot 2, robot 1 can use any depot.")
'robot 1 can use any depot except depot 2.'
"""

from __future__ import annotations

import re

from nl2ltl.ranges import ID_NOUNS

__all__ = ["permits", "rewrite_set_forms"]

_ANY_NOUN = "|".join(ID_NOUNS.values())
_SEP = r"(?:\s*,\s*(?:and\s+|or\s+)?|\s+(?:and|or|nor)\s+)"
_ID = r"(?<!\w)(?:[rtd]-?)?#?\d+\b"
_EXCEPT = (
    r"except(?:\s+for)?|excepting|but\s+not|other\s+than|apart\s+from|aside\s+from|excluding"
    r"|save\s+for|barring|minus|with\s+the\s+exception\s+of|not\s+including"
    r"|leaving\s+out"
)
_SENTENCE_END = re.compile(r"[.!?;\n]")
_PERMIT = re.compile(
    r"(?<!\bnot\s)(?<!n't\s)(?<!\bnever\s)"
    r"\b(?:may|can|could|allowed|permitted|free to|ok|okay|fine|cleared|welcome)\b"
    r"(?!'t|n't|\s+not\b|\s+never\b)",
    re.IGNORECASE,
)
#: "except robot 2, it's fine": the exception said to be fine, not a permission of the sentence.
_EXCEPTION_FINE = re.compile(
    rf"\b(?:{_EXCEPT})\s+[^,.;!?]*?,\s*(?:it|that|they|he|she)(?:'s|\s+is|\s+are|'re)\s+"
    r"(?:fine|ok|okay|allowed|exempt)\b",
    re.IGNORECASE,
)
#: "Ok so: ...", "Okay, ...": a word that opens a sentence, not a permission.
_OPENING_OK = re.compile(r"^\s*(?:ok|okay)\b(?:\s*[,:;!.-]|\s+so\b)", re.IGNORECASE)


def permits(text: str, at: int) -> bool:
    """Whether the sentence around ``at`` grants a permission ("may", "can", "allowed")."""
    starts = [m.end() for m in _SENTENCE_END.finditer(text, 0, at)]
    end = _SENTENCE_END.search(text, at)
    sentence = text[starts[-1] if starts else 0 : end.start() if end else len(text)]
    sentence = _EXCEPTION_FINE.sub(" ", sentence)  # "..., except robot 2, it's fine"
    opening = _OPENING_OK.match(sentence)
    return _PERMIT.search(sentence, opening.end() if opening else 0) is not None


#: An exception written after its ids, in parentheses ("(robot 6 excepted)", "(R6 exempt)"):
#: the same as "(except robot 6)".
_BRACKETED_EXCEPTED = re.compile(
    rf"\(\s*(?P<ids>(?:(?:{_ANY_NOUN})\s+)?{_ID}(?:{_SEP}(?:(?:{_ANY_NOUN})\s+)?{_ID})*)\s+"
    r"(?:excepted|exempt(?:ed)?|excluded|aside|spared)\s*\)",
    re.IGNORECASE,
)


#: "Robot 1 is the only robot allowed in depot 3", "robots 1 and 2 are the only ones cleared to
#: enter depot 3": the same as "only robot 1 may enter depot 3".
_THE_ONLY_ONE = re.compile(
    r"\b(?P<who>(?:robots?|bots?|units?|agvs?|r)\s*#?\d+(?:(?:\s*,\s*(?:and\s+)?|\s+(?:and|or)\s+)"
    r"(?:(?:robots?|bots?|units?|agvs?|r)\s*)?#?\d+)*)\s+(?:is|are)\s+the\s+only\s+(?:robots?|bots?"
    r"|units?|ones?)\s+(?:(?:that\s+is|that\s+are|who\s+is|who\s+are)\s+)?(?:allowed|permitted"
    r"|cleared)\s+(?:in(?:to)?|at|to\s+(?:enter|visit|use|go\s+(?:in)?to|access))\s+(?=(?:the\s+)?"
    r"(?:depots?|tasks?|nodes?|[dt]-?\d))",
    re.IGNORECASE,
)


#: "Apart from depot 2, robot 1 can use any depot": an exception before its sentence, read
#: after it ("robot 1 can use any depot except depot 2").
_LEADING_EXCEPTION = re.compile(
    rf"(?:^|(?<=[.;!?]\s))(?P<w>apart\s+from|aside\s+from|except(?:\s+for)?|other\s+than"
    rf"|excluding)\s+(?P<x>(?:{_ANY_NOUN})\s+{_ID}(?:{_SEP}(?:(?:{_ANY_NOUN})\s+)?{_ID})*)\s*,\s*"
    r"(?P<rest>[^.;!?]+)",
    re.IGNORECASE,
)
#: "any depot apart from depot 2" in a permission: the tagger reads "except" there (the ban on
#: what the permission leaves out), not the other words of an exception.
_ANY_BUT = re.compile(
    rf"\b(?P<set>(?:any|every|all)\s+(?:{_ANY_NOUN}))\s+(?:apart\s+from|aside\s+from|other\s+than"
    r"|excluding|save\s+for|but)\s+",
    re.IGNORECASE,
)


def _any_but(m: re.Match[str]) -> str:
    return f"{m['set']} except " if permits(m.string, m.start()) else m[0]


def rewrite_set_forms(text: str) -> str:
    """``text`` with the forms of sets of the module written as :mod:`nl2ltl.sets` reads
    them."""
    low = text.lower()
    if "apart" in low or "aside" in low or "except" in low or "other than" in low:
        text = _LEADING_EXCEPTION.sub(lambda m: f"{m['rest']} except {m['x']}", text)
    if "any " in low or "every " in low or "all " in low:
        text = _ANY_BUT.sub(_any_but, text)
    if " only " in low:
        text = _THE_ONLY_ONE.sub(lambda m: f"only {m['who']} may enter ", text)
    if "(" in text:
        text = _BRACKETED_EXCEPTED.sub(lambda m: f"(except {m['ids']})", text)
    return text
