"""What keeps the pieces of one correction together where a sentence is cut at a comma or a dash
(:func:`nl2ltl.statements.split_statements`): "not robot 4 - robot 7", "not depot 1, sorry, depot
2", "strike the 9, make it 19", "correction, not 5, I meant 6", "task 12 - 13 I mean"; and where
"..., and robot 6 too" is a widening of its own (after a ban only).
"""

from __future__ import annotations

import re

from nl2ltl.number_words import NUMBER_WORD
from nl2ltl.reasons import classify

__all__ = [
    "BARE_MEANT",
    "MEANT_AFTER",
    "MEANT_BARE",
    "NOT_IDS_LEAD",
    "ONLY_IDS_REST",
    "PUT_INSTEAD",
    "STRUCK",
    "TOO_AT_END",
    "a_ban",
]


#: What follows "never mind," when it is no more than ids ("nvm, depot 2"): the ids meant.
ONLY_IDS_REST = re.compile(
    r"^\s*(?:(?:sorry|oops|whoops|my bad|rather|i mean)\s*,?\s+)?"  # "not depot 1, sorry, depot 2"
    r"(?:(?:it'?s|it is|that'?s|i meant?|i was thinking (?:of|about)|it should be"
    r"|make it|use)\s+)?"  # "never mind, it's robot ten", "strike that, I was thinking of robot 5"
    r"(?:robots?|bots?|units?|agvs?|agents?|tasks?|jobs?|depots?|nodes?|[rtd])\s*-?#?"
    rf"(?:\d+|(?:{NUMBER_WORD})\b)"
    r"(?:\s*(?:,|and|or)\s*(?:(?:robots?|tasks?|depots?|[rtd])\s*)?#?\d+)*"
    r"(?:\s*,?\s*(?:instead|then|please|actually|rather))?[\s.!]*$",
    re.IGNORECASE,
)


#: "Sorry, not task 6" before a dash: the ids a correction takes back, the new ones after it.
NOT_IDS_LEAD = re.compile(
    r"^\W*(?:(?:sorry|actually|oops|no|wait|oh|hmm|correction)\W+)*not\s+(?:(?:the\s+)?[a-z]+\s*)?"
    r"#?\d+(?:\s+for\s+(?:robots?|bots?|units?|r)\s*#?\d+)?[\s,]*$"
)
#: "and robot 6 too" after a comma at the end of a sentence: a widening of the ban before it.
TOO_AT_END = re.compile(r"^and\s+(?:robots?|bots?|units?|agvs?)\s*#?\d.*\b(?:too|as well)[\s.!]*$")
#: The words of a ban, without which "..., and robot 6 too" is no widening of its own.
_BAN_WORD = re.compile(
    r"\b(?:must|mustn'?t|never|not|no|cannot|can'?t|banned|barred|forbidden|prohibited|avoid\w*"
    r"|keep\w*|stay\w*|off[- ]limits|out of bounds|no-go)\b|n't\b"
)


def a_ban(text: str) -> bool:
    """Whether ``text`` states a ban (a word of one, and no reason that sets it aside)."""
    return bool(_BAN_WORD.search(text)) and classify(text) is None


#: "Strike the 9" before "make it 19": the id a correction takes out, the new one after it.
STRUCK = re.compile(
    r"^\W*(?:(?:sorry|actually|oops|no|wait|oh|hmm)\W+)*(?:strike|scratch|scrap|scrub|cross out"
    r"|delete|remove|drop|lose)\s+(?:the\s+)?(?:(?:robot|task|depot|node)\s+)?[\"']?#?\d{1,3}[\"']?[\s,]*$"
)
#: "make it 19", "put 19": the new id after the one struck out.
PUT_INSTEAD = re.compile(
    r"^(?:and\s+)?(?:make (?:it|that)|put|use|write|read|it'?s|it should be)\s+(?:(?:robot|task"
    r"|depot|node)\s+)?(?:a\s+)?[\"']?#?\d{1,3}[\"']?(?:\s+instead)?[\s.!]*$"
)

#: "I meant 6" after "not 5": the new id of that correction.
MEANT_AFTER = re.compile(r"^(?:i mean|i meant|or rather|rather|actually)[\s.!]*$")
MEANT_BARE = re.compile(r"^i\s+(?:mean|meant)\s+#?\d{1,3}[\s.!]*$")
#: "13 I mean", "13 actually": a bare number meant, after a dash.
BARE_MEANT = re.compile(r"^#?\d{1,3}\s*,?\s*(?:i\s+mean|i\s+meant|actually|rather|sorry)[\s.!]*$")
