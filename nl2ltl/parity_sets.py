"""Robots named by the parity of their numbers ("the even robots", "all robots except the odd
ones"), written out as the list of those ids in the environment, a step of
:mod:`nl2ltl.normalise` before :mod:`nl2ltl.sets` reads the exceptions. Read as written, the
tagger finds no ids in "the even ones" and "all robots except the even ones" bans every robot.

>>> env = Environment(num_agents=6, num_tasks=10, num_depots=3)
>>> write_out_parity("All robots except the even ones must avoid depot 1.", env)
'All robots except robots 0, 2 and 4 must avoid depot 1.'
"""

from __future__ import annotations

import re

from nl2ltl.edits import write_mention
from nl2ltl.ranges import MAX_RANGE
from nl2ltl.schema import Environment

__all__ = ["write_out_parity"]

#: "the even robots", "odd-numbered bots", "the even ones" (after "robots" in the sentence).
_PARITY = re.compile(
    r"\b(?:the\s+|all\s+(?:the\s+)?)?(?P<parity>even|odd)(?:[-\s]numbered)?\s+(?P<noun>robots|bots"
    r"|units|ones)\b",
    re.IGNORECASE,
)
_ROBOTS_BEFORE = re.compile(r"\b(?:robots?|bots?|units?)\b[^.;!?]*$", re.IGNORECASE)


def write_out_parity(text: str, env: Environment | None) -> str:
    """``text`` with robots named by parity written out as their ids (see the module); as
    written without an environment, for "ones" not after robots in its sentence, or for more
    ids than :data:`~nl2ltl.ranges.MAX_RANGE`."""
    if env is None or not ("even" in text.lower() or "odd" in text.lower()):
        return text

    def listed(m: re.Match[str]) -> str:
        if m["noun"].lower() == "ones" and not _ROBOTS_BEFORE.search(text[: m.start()]):
            return m[0]
        start = 0 if m["parity"].lower() == "even" else 1
        ids = tuple(range(start, env.num_agents, 2))
        if not ids or len(ids) > MAX_RANGE:
            return m[0]
        return write_mention("robot", ids)

    return _PARITY.sub(listed, text)
