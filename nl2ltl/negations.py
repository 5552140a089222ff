"""A permission taken away, written as the ban it states.

"Robot 6 can no longer use depot 1", "robot 6 is no longer allowed in depot 1" and "robot 6 no
longer has access to depot 1" ban robot 6 from depot 1 from now on; the tagger reads "no longer"
as the word of a lifted ban and gives no clause. :func:`read_lost_permissions` writes each as
the plain ban ("must not use", "is not allowed in", "must not enter"). A lifted ban ("is no
longer banned from", "no longer needs to avoid") is left as it is. A permission after a ban
("robots 2 to 5 can't go to depot 1, but robot 4 can") names the robots the ban spares:
:func:`read_spared_robots` writes it as the exception it is ("..., except robot 4").

>>> read_lost_permissions("Robot 6 can no longer use depot 1.")
'Robot 6 must not use depot 1.'
>>> read_lost_permissions("Robot 6 is no longer banned from depot 1.")
'Robot 6 is no longer banned from depot 1.'
"""

from __future__ import annotations

import re

__all__ = ["read_lost_permissions", "read_spared_robots"]

_CAN_NO_LONGER = re.compile(
    r"\b(?:can|may|could)\s+no\s+longer\s+(?=(?:use|enter|visit|go|access|be\s+in|drive|pass"
    r"|park|stop)\b)",
    re.IGNORECASE,
)
_NO_LONGER_ALLOWED = re.compile(
    r"\b(?P<be>is|are)\s+no\s+longer\s+(?:allowed|permitted|cleared|welcome)\b", re.IGNORECASE
)
_NO_LONGER_ACCESS = re.compile(r"\bno\s+longer\s+(?:has|have)\s+access\s+to\b", re.IGNORECASE)
_ROBOTS = (
    r"(?:robots?|bots?|units?|agvs?|agents?|r)\s*-?#?\d+(?:\s*(?:,|and|or)\s*"
    r"(?:(?:robots?|bots?|units?|r)\s*)?-?#?\d+)*"
)
#: "..., and neither may robot 11", "..., nor can robot 11", "..., and robot 11 may not either":
#: the ban before it, for more robots (written "and so must robot 11", which the tagger reads).
_NEITHER_MAY = re.compile(
    rf"\s*,?\s+(?:and\s+neither|and\s+nor|nor)\s+(?:may|can|could|must|should|shall|will|does"
    rf"|do|is|are)\s+(?P<a>{_ROBOTS})(?=\s*(?:[.;!?]|$))"
    rf"|\s*,?\s+and\s+(?P<b>{_ROBOTS})\s+(?:can'?t|cannot|can not|may\s+not|must\s+not|mustn'?t"
    r"|shouldn'?t|should\s+not|won'?t|doesn'?t|does\s+not|isn'?t|aren'?t)(?:\s+\w+)?\s+either"
    r"(?=\s*(?:[.;!?]|$))",
    re.IGNORECASE,
)
#: "Robot 8 going into depot 0 is unacceptable": the ban it names.
_GOING_IS_BANNED = re.compile(
    rf"(?P<r>{_ROBOTS})\s+(?:going|getting|driving|heading)\s+(?:in(?:to)?|to|near)\s+|"
    rf"(?P<q>{_ROBOTS})\s+(?:entering|visiting|using|doing)\s+",
    re.IGNORECASE,
)
_IS_UNACCEPTABLE = re.compile(
    r"^(?P<place>[^.;!?]*?)\s+(?:is|are)\s+(?:unacceptable|not\s+acceptable|not\s+ok(?:ay)?"
    r"|not\s+allowed|forbidden|prohibited|a\s+no-go)\b",
    re.IGNORECASE,
)


def _going_is_banned(sentence: str) -> str:
    """ "Robot 8 going into depot 0 is unacceptable" as "robot 8 must not enter depot 0"."""
    m = _GOING_IS_BANNED.match(sentence.lstrip())
    if m is None:
        return sentence
    rest = sentence.lstrip()[m.end() :]
    tail = _IS_UNACCEPTABLE.match(rest)
    if tail is None:
        return sentence
    return f"{m['r'] or m['q']} must not enter {tail['place']}{rest[tail.end() :]}"


#: "..., as must robot 5": the rule before it, for more robots.
_AS_MUST = re.compile(
    rf"\s*,?\s+as\s+(?:must|should|does|do|shall)\s+(?P<r>{_ROBOTS})(?=\s*(?:[.;!?]|$))",
    re.IGNORECASE,
)
#: "Neither robot 6 nor robot 7 may visit depot 1": both, with the negation after the modal.
_NEITHER_NOR = re.compile(
    rf"\bneither\s+(?P<a>{_ROBOTS})\s+nor\s+(?P<b>{_ROBOTS})\s+(?P<modal>may|can|must|should|shall"
    r"|is\s+allowed\s+to|are\s+allowed\s+to)\s+",
    re.IGNORECASE,
)
#: "Don't let robot 3 go to task 5 again", "never send robot 3 there again": a ban, whose "again"
#: the tagger reads as the word of a lifted one.
_NEVER_AGAIN = re.compile(
    r"(?P<ban>(?:^|(?<=[.;!?]\s))\W*(?:please\s+)?(?:don'?t|do\s+not|never)\s+(?:ever\s+)?"
    r"(?:let|send|allow|put|route|take|move|have)\b[^.;!?]*?)\s+(?:ever\s+)?again\b",
    re.IGNORECASE,
)
#: "Robot 2 is now barred from task 8": a ban from now on (the tagger reads "now" as the word of
#: a lifted ban there).
_NOW_BANNED = re.compile(
    r"\b(?P<be>is|are)\s+now\s+(?=(?:banned|barred|forbidden|prohibited|not\s+allowed"
    r"|not\s+permitted|off[\s-]limits)\b)",
    re.IGNORECASE,
)


#: "..., but robot 4 can.", "... but robots 4 and 5 may": after a ban, the robots it spares.
_BUT_CAN = re.compile(
    r"(?P<ban>\b(?:not|never|cannot|can'?t|mustn'?t|may not|banned|barred|forbidden|avoid\w*"
    r"|stay\w* (?:out|away|clear)|keep\w* (?:out|away|clear))\b[^.;!?]*?)\s*,?\s+but\s+"
    r"(?P<ids>(?:robots?|bots?|units?|agvs?|agents?|r)\s*-?#?\d+(?:\s*(?:,|and|or)\s*"
    r"(?:(?:robots?|bots?|units?|r)\s*)?-?#?\d+)*)\s+(?:can|may|is\s+allowed|are\s+allowed"
    r"|is\s+fine|are\s+fine|is\s+ok|are\s+ok|is\s+exempt|are\s+exempt)"
    r"(?:\s+(?:to|though|tho))?(?=\s*(?:[.;!?]|$))",
    re.IGNORECASE,
)


#: "Robot 13 and task 25 must never meet": the robot's ban on the place, either way round.
_PLACE = r"(?:depots?|tasks?|jobs?)\s*#?\d+"
_NEVER_MEET = re.compile(
    rf"\b(?:(?P<r>{_ROBOTS})\s+and\s+(?P<p>{_PLACE})|(?P<p2>{_PLACE})\s+and\s+(?P<r2>{_ROBOTS}))"
    r"\s+(?:must|should|may|can|are\s+to)\s*(?:never|not|n't)\s+(?:ever\s+)?(?:meet|cross\s+paths|mix"
    r"|come\s+together|be\s+together)\b",
    re.IGNORECASE,
)

#: "None of robots 20 through 29 may enter depot 2": those robots, with the negation after the
#: modal (the tagger loses the last ids of a long list after "none of").
_NONE_OF_IDS = re.compile(
    r"\b(?P<none>none)\s+of\s+(?:the\s+)?(?P<ids>(?:robots|bots|units|vehicles|agvs|amrs|agents)"
    r"\s+#?\d+[^.;!?]*?)\s+(?P<modal>may|can|could|must|should|shall|will|are\s+allowed\s+to"
    r"|are\s+permitted\s+to|are\s+to)\s+(?!not\b|never\b)",
    re.IGNORECASE,
)


def _none_of(m: re.Match[str]) -> str:
    ids = m["ids"][0].upper() + m["ids"][1:] if m["none"][0].isupper() else m["ids"]
    return f"{ids} {m['modal']} not "


def read_spared_robots(text: str) -> str:
    """``text`` with a ban followed by "but robot 4 can" written with the exception it states
    ("..., except robot 4"), which :mod:`nl2ltl.sets` takes out of the ban's robots.

    >>> read_spared_robots("Robots 2 to 5 can't go to depot 1, but robot 4 can.")
    "Robots 2 to 5 can't go to depot 1, except robot 4."
    """
    if " but " not in text.lower():
        return text
    return _BUT_CAN.sub(lambda m: f"{m['ban']}, except {m['ids']}", text)


def read_lost_permissions(text: str) -> str:
    """``text`` with each permission taken away written as the ban it states (see the module),
    a ban said to hold "now", or "again", as the plain ban, a ban for more robots after "and
    neither may", "... either" or "as must" as "and so must", "neither robot 6 nor robot 7
    may" as "robot 6 and robot 7 may not", "none of robots 2 to 9 may" as "robots 2 to 9 may
    not", and "robot 13 and task 25 must never meet" as
    "robot 13 must never visit task 25".

    >>> read_lost_permissions("Robot 2 is now barred from task 8.")
    'Robot 2 is barred from task 8.'
    >>> read_lost_permissions("Don't let robot 3 go to task 5 again.")
    "Don't let robot 3 go to task 5."
    >>> read_lost_permissions("Robot 10 may not go to depot 2, and robot 11 may not either.")
    'Robot 10 may not go to depot 2, and so must robot 11.'
    """
    low = text.lower()
    if " now " in low:
        text = _NOW_BANNED.sub(lambda m: f"{m['be']} ", text)
    if "either" in low or "neither" in low or "nor " in low:
        text = _NEITHER_MAY.sub(lambda m: f", and so must {m['a'] or m['b']}", text)
    if "unacceptable" in low or "not acceptable" in low or " not ok" in low or "no-go" in low:
        parts = re.split(r"(?<=[.;!?])(\s+)", text)
        text = "".join(_going_is_banned(p) for p in parts)
    if " as " in low:
        text = _AS_MUST.sub(lambda m: f", and so must {m['r']}", text)
    if "meet" in low or "paths" in low or "together" in low or " mix" in low:
        text = _NEVER_MEET.sub(
            lambda m: f"{m['r'] or m['r2']} must never visit {m['p'] or m['p2']}", text
        )
    if "none of" in low:
        text = _NONE_OF_IDS.sub(_none_of, text)
    if "neither" in low:
        text = _NEITHER_NOR.sub(lambda m: f"{m['a']} and {m['b']} {m['modal']} not ", text)
    if "again" in low:
        text = _NEVER_AGAIN.sub(lambda m: m["ban"], text)
    if "longer" not in low:
        return text  # none of the other patterns can match (a cheap test first)
    text = _CAN_NO_LONGER.sub("must not ", text)
    text = _NO_LONGER_ALLOWED.sub(lambda m: f"{m['be']} not allowed", text)
    return _NO_LONGER_ACCESS.sub("must not enter", text)
