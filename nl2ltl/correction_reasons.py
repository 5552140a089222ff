"""The reason or apology an operator gives after a correction, which the parser
(:func:`nl2ltl.corrections.parse_directive`) reads the correction without.

:func:`reason_tail` finds where it starts: a reason with no ids of its own ("drop robot 4 from
that, it's the only one with the right gripper"; "make that 10 through 12, the other two got new
wheels"), an apology ("..., typo", "..., my bad"), a robot's state or a freed task ("...; robot 4
has the new tyres", "...; 14 can go whenever"), or the rules a withdrawal keeps ("strike rules 1
and 3, only the robot 5 one stands").

>>> reason_tail("drop robot 4 from that, it's the only one with the gripper").start()
22
"""

from __future__ import annotations

import re

__all__ = ["reason_tail"]


def reason_tail(low: str) -> re.Match[str] | None:
    """Where the reason after a correction starts in the lower-cased statement ``low`` (a
    reason with no ids of its own, or a robot's state or a freed task after a semicolon), or
    None where it gives none."""
    return _REASON_TAIL.search(low) or _STATE_TAIL.search(low) or _KEEP_TAIL.search(low)


#: The rules a withdrawal keeps, said after it ("strike rules 1 and 3, only the robot 5 one
#: stands", "walk back the first rule - keep the depot one", "..., task 7 stays"): nothing to
#: withdraw or change.
_KEEP_TAIL = re.compile(
    r"(?:,|;|\s[-\u2013\u2014]+)\s*(?:but\s+)?(?:keep\s+the\s+(?:[\w-]+\s+){0,3}?"
    r"(?:one|rule|ban|order)s?|(?:only\s+)?the\s+(?:[\w-]+\s+){0,3}?(?:one|rule|ban|order)s?"
    r"\s+(?:stands?|stays?|remains?|holds?)|(?:robots?|tasks?|depots?)\s*#?\d+\s+(?:stays?|remains?"
    r"|is unchanged|can stay)|(?:only|just)\s+(?:robots?|tasks?|depots?)\s*#?\d+"
    r"(?:\s+(?:has to|must|should|needs to)\b[^,;]*?)?)[\s.!]*$"
)


#: A reason given after a correction, with no ids of its own ("drop robot 4 from that, it's
#: the only one with the right gripper", "make that 10 through 12, the other two got new wheels").
_REASON_TAIL = re.compile(
    r"(?:,|\s[-\u2013\u2014]+)\s*(?:(?:it|that|this|he|she|they|we|there|the\s+[\w-]+(?:\s+[\w-]+){0,2})"
    r"(?:'s|'re|\s+(?:is|are|was"
    r"|were|has|have|had|keeps?|got|gets|needs?|can|could|will|won't|doesn't|don't|wants?|says?"
    r"|said|asked|thinks?|told|agreed|confirmed|\w+ed))"
    r"|(?:it|he|she|they|we)\s+(?!must|should|shall|may|might|can|cannot|will|would)[a-z]+"
    r"|\d+\s+(?:has|is|was|needs|got|gets|can)|since|because|as|cause|cos|coz|seeing as"
    r"|typo|my (?:bad|mistake|fault|error)|apologies|sorry|oops|fat[- ]?finger\w*|mis-?typed"
    r"|(?:dropped|missed|added|lost) a (?:digit|number|zero|one)|slip of the \w+|auto-?correct\w*"
    r"|same\s+(?:robots?|one|rule|place|task|thing)|the\s+whole\s+(?:fleet|lot|team|shift|floor)"
    r"|i(?:'m|'d|'ve|\s+(?:was|am|had|thought|think|got|forgot|misread|mixed|misheard)))\b"
    r"(?![^,]*\b(?:(?:robots?|tasks?|depots?|nodes?|bots?|jobs?)\s+(?:#|no\b|number|zero|one|two"
    r"|three|four|five|six|seven|eight|nine|ten|eleven|twelve)|must|before|after)\b)[^\d,]*$"
)


#: A robot's state given as the reason after a correction ("...; robot 4 has the new tyres"), or
#: the task it frees ("...; 14 can go whenever").
_STATE_TAIL = re.compile(
    r"(?:[;,]|\s[-\u2013\u2014]+)\s*(?:it\s+was\s+a\s+mix-?up\s+with\s+(?:robot|task|depot)\s*#?\d+"
    r"|(?:it|that(?:\s+one)?)\s+(?:got|was|has\s+been|is)\s+(?:merged|folded|combined|rolled)\s+"
    r"(?:into|with)\s+(?:task|job)\s*#?\d+"
    r"|#?\d+\s+(?:is|was)\s+(?:doing|on|running|handling|covering|busy\s+with)\b"
    r"|(?:depot|task)\s*#?\d+\s+(?:has|is|was)\s+(?:re-?opened|opened|closed|free|clear|fine|ok|okay"
    r"|being\s+\w+ed|(?:been\s+)?\w+ed\s+(?:today|now|tonight|this\s+\w+))\b|(?:robot|bot|unit)\s*#?\d+(?:'s)?\s+(?:has|had|is|was|got|gets|needs|just\s+got)\b"
    r"(?!\s+(?:fine|ok|okay|allowed|cleared|free)\b)|(?:tasks?\s+)?#?\d+\s+can\s+(?:go|start|run"
    r"|happen|be\s+done)\s+(?:whenever|any\s*time|at\s+any\s+time|in\s+any\s+order)\b)"
    r"(?:[^,;.!?\d]|\b(?:depots?|tasks?)\s*#?\d+)*"
    r"[\s.!]*$"
)
