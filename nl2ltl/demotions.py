"""Statements that say how hard the statement just before them is, and name no ids of their
own: "Well, it's more of a preference really", "Only between 9 and 5 though" (the rule just
stated is no hard rule: :func:`demoted` gives the reason it is set aside with), and "Actually
make that a hard rule", "Scratch the ideally, it's a must" (the hedged statement just set aside
is a rule after all: :func:`promoted`, read without its hedge, :func:`unhedged`).

>>> str(demoted("Hmm, that's just a suggestion.", None))
'preference'
>>> promoted("Actually make that a hard rule."), unhedged("Robot 3 should ideally avoid depot 1.")
(True, 'Robot 3 should avoid depot 1.')
"""

from __future__ import annotations

import re

from nl2ltl.reasons import Reason

__all__ = ["demoted", "promoted", "unhedged"]

_LEAD = r"^\W*(?:(?:well|hmm+|actually|oh|but|though|ok|okay|and|so|sorry|wait|no|er+m*|um+)\W+)*"

#: "it's more of a preference", "that's only a suggestion", "not a hard rule".
_SOFT = re.compile(
    _LEAD + r"(?:(?:that'?s|it'?s|this is|that is|it is|this one is|that one is|that was)\s+)?"
    r"(?:(?:just|only|more of|really|merely|more like|rather)\s+)*(?:a|an)\s+(?:preference"
    r"|suggestion|recommendation|guideline|nice[- ]to[- ]have|soft (?:rule|constraint)|wish"
    r"|request)\b|\bnot (?:a )?(?:hard|strict|firm)(?: rule| requirement| constraint)?\b"
    r"|\bnot (?:a )?(?:must|requirement)\b",
    re.IGNORECASE,
)

#: "only between 9 and 5 though", "just during the night shift": the rule holds at some times.
_WINDOW = re.compile(
    _LEAD + r"(?:(?:but|and)\s+)?(?:only|just)\s+(?:between|from|until|till|til|during|in the"
    r" (?:morning|afternoon|evening|night)s?|at night|overnight|on (?:weekends?|weekdays?"
    r"|mondays?|tuesdays?|wednesdays?|thursdays?|fridays?|saturdays?|sundays?)|for the \w+ shift"
    r"|today|tonight|this (?:morning|afternoon|evening|week)|before \d|after \d|at peak)",
    re.IGNORECASE,
)

#: "make that a hard rule", "it's a must", "scratch the ideally", "strike 'if possible'".
_HARD = re.compile(
    _LEAD + r"(?:make (?:that|it|this) (?:a )?(?:hard|strict|firm|proper)(?: rule| requirement)?"
    r"|make (?:that|it|this) (?:a must|mandatory|compulsory|required)"
    r"|(?:that'?s|it'?s|this is|that is|it is) (?:a must|mandatory|a hard rule|required"
    r"|compulsory|not optional)"
    r"|(?:scratch|strike|drop|forget|remove|ignore) (?:the )?[\"'\u201c]?(?:ideally|if possible"
    r"|preferably|where possible|if you can|for now|for the time being|temporarily|for today)\b)",
    re.IGNORECASE,
)

#: The hedge words a rule made hard again is read without.
_HEDGE = re.compile(
    r",?\s*\b(?:ideally|preferably|if (?:at all )?possible|where possible|if you can"
    r"|if we can|whenever possible|for now|for the time being|temporarily|for today)\b,?",
    re.IGNORECASE,
)


def demoted(text: str, reason: Reason | None) -> Reason | None:
    """The reason the rule just before ``text`` is no hard rule, as ``text`` says (``reason``:
    its own classification), or None where it says nothing of the kind."""
    if _SOFT.search(text):
        return Reason.PREFERENCE
    if _WINDOW.match(text) or (reason is Reason.TIME_WINDOW and re.match(_LEAD + r"only\b", text)):
        return Reason.TIME_WINDOW
    return None


def promoted(text: str) -> bool:
    """Whether ``text`` says the hedged statement just before it is a hard rule after all."""
    return _HARD.match(text) is not None


def unhedged(text: str) -> str:
    """``text`` without its hedge words ("should ideally avoid" as "should avoid")."""
    return re.sub(r"\s{2,}", " ", _HEDGE.sub("", text)).replace(" .", ".").strip()
