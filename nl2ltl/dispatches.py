"""A robot sent somewhere, joined to a rule about it, rewritten as the rule alone.

"Send robot 3 to depot 1 and keep it out of depot 2" sends robot 3 to depot 1 (a dispatch, which
the clauses cannot hold: :mod:`nl2ltl.reasons` sets a dispatch alone aside) and bans it from
depot 2. Read as written, the tagger takes depot 1 for a second place of the ban, the worst
reading: a wrong ban. :func:`drop_dispatches` keeps the rule, with the robot written in for
"it": "keep robot 3 out of depot 2"; "send R3 to D1, but it must avoid D2" reads "R3 must avoid
D2".

>>> drop_dispatches("Send robot 3 to depot 1 and keep it out of depot 2.")
'keep robot 3 out of depot 2.'
"""

from __future__ import annotations

import re

from nl2ltl.ranges import ID_NOUNS

__all__ = ["drop_dispatches"]

_ROBOTS = (
    r"(?:robots?|bots?|units?|agvs?|agents?|r)\s*-?#?\d+(?:\s*(?:,|and)\s*"
    r"(?:(?:robots?|bots?|units?|r)\s*)?-?#?\d+)*"
)
_PLACE = rf"(?:the\s+)?(?:(?:{ID_NOUNS['task']}|{ID_NOUNS['depot']}|nodes?)\s*#?\d+|[td]-?\d+)"
_DISPATCH_THEN = re.compile(
    rf"(?P<lead>(?:^|(?<=[.;!?]\s))\W*)(?:(?:please|pls|so|then|ok|okay)\s+)*(?:send|dispatch|route"
    rf"|move|assign|put)\s+(?P<r>{_ROBOTS})\s+(?:back\s+)?(?:to|into|onto|on)\s+{_PLACE}\s*,?\s+"
    r"(?:and|but)\s+(?:then\s+)?(?:(?P<verb>keep|make\s+sure|don'?t\s+let|do\s+not\s+let|never\s+let"
    r"|have)\s+it\b|it(?=\s+(?:must|should|has\s+to|needs\s+to|may\s+not|can'?t|cannot|mustn'?t"
    r"|is\s+not|isn'?t|shall)\b))",
    re.IGNORECASE,
)


def drop_dispatches(text: str) -> str:
    """``text`` with each dispatch joined to a rule about its robot written as the rule alone
    (see the module)."""
    low = text.lower()
    if " it" not in low or not any(w in low for w in ("send", "dispatch", "route", "move",
                                                        "assign", "put")):  # fmt: skip
        return text
    return _DISPATCH_THEN.sub(
        lambda m: f"{m['lead']}{m['verb'] + ' ' if m['verb'] else ''}{m['r']}", text
    )
