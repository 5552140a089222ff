"""A robot allowed one place only ("Robot 7 may only use depot 1", "robots 2 and 3 can only
enter task 4", "robot 7 is only allowed in depot 1"), written as the ban it states: the robot
must avoid every other place of that kind in the environment. Read as written the tagger bans
the one place the robot may use, the worst reading; where the other places are too many to
list well (more than eight) the statement is written as the permission it also is, which gives
no clause. A place reserved for some robots ("depot 2 is reserved for robot 10 alone") is the
ban of every other robot.

>>> env = Environment(num_agents=8, num_tasks=10, num_depots=4)
>>> write_only_places("Robot 7 may only use depot 1.", env)
'Robot 7 must avoid depots 0, 2 and 3.'
"""

from __future__ import annotations

import re

from nl2ltl.edits import write_mention
from nl2ltl.mentions import mentions
from nl2ltl.schema import Environment

__all__ = ["write_only_places"]

#: The most other places written out: the tagger reads a longer list of ids badly.
_MOST = 8

_WHO = (
    r"(?:robots?|bots?|units?|r)\s*#?\d+(?:(?:\s*,\s*(?:and\s+)?|\s+(?:and|or)\s+)"
    r"(?:(?:robots?|bots?|units?|r)\s*)?#?\d+)*"
)
_ONLY = re.compile(
    rf"\b(?P<who>{_WHO})\s+(?:(?:may|can)\s+only|(?:is|are)\s+only\s+(?:allowed|permitted)"
    r"(?:\s+to)?|(?:is|are)\s+(?:allowed|permitted)\s+only(?:\s+to)?)\s+"
    r"(?:(?:ever\s+)?(?:use|enter|visit|go\s+(?:in)?to|access|be\s+(?:in|at)|work\s+(?:in|at|on)"
    r"|do|in|at|into)\s+)?(?P<place>(?:depots?|tasks?|jobs?)\s*#?\d+(?:(?:\s*,\s*(?:and\s+)?|\s+(?:and"
    r"|or)\s+)(?:(?:depots?|tasks?|jobs?)\s*)?#?\d+)*)(?=\s*(?:[.;!?]|$))",
    re.IGNORECASE,
)


#: A place kept for some robots ("Depot 2 is reserved for robot 10 alone", "task 4 is
#: exclusive to robots 1 and 2"): every other robot is banned from it.
_RESERVED = re.compile(
    r"\b(?P<place>(?:depot|task|job)\s*#?\d+)\s+(?:is|stays|remains)\s+(?:now\s+)?(?:reserved"
    rf"|kept|set\s+aside|exclusive|exclusively)\s+(?:for|to)\s+(?P<who>{_WHO})(?:\s+(?:alone|only"
    r"|exclusively))?(?=\s*(?:[.;!?,]|$))",
    re.IGNORECASE,
)


def write_only_places(text: str, env: Environment) -> str:
    """``text`` with each robot allowed one place only written as its ban on the others, and
    each place reserved for some robots as the ban of every other robot (see the module)."""
    low = text.lower()
    if "reserved" in low or "exclusive" in low or "kept for" in low or "set aside" in low:
        text = _RESERVED.sub(lambda m: f"no robot except {m['who']} may enter {m['place']}", text)
    if "only" not in low:
        return text

    def ban(m: re.Match[str]) -> str:
        found = mentions(m["place"])
        if not found or len({x.kind for x in found}) != 1 or found[0].kind not in ("depot", "task"):
            return m[0]
        kind = found[0].kind
        size = env.num_depots if kind == "depot" else env.num_tasks
        kept = {i for x in found for i in x.ids}
        others = tuple(i for i in range(size) if i not in kept)
        if not others or len(others) > _MOST or any(i >= size for i in kept):
            return f"{m['who']} may use {m['place']}"
        return f"{m['who']} must avoid {write_mention(kind, others)}"

    return _ONLY.sub(ban, text)
