"""Orders of tasks written in ways the tagger does not read, rewritten as plain orders.

- A relative clause of an order (:func:`split_relative_orders`) becomes its own statement
  about the task it refers to: "task 8 precedes task 9, which (in turn) precedes task 10" reads
  "task 8 precedes task 9; task 9 precedes task 10" (8 < 9 and 9 < 10, not 8 < 10), and "task
  9, which must follow task 8, comes before task 10" reads "task 9 must follow task 8; task 9
  comes before task 10".
- "Only then" after a task, and "only when" a task is done (:func:`read_only_then`), are the
  ordering word they stand for: "finish task 1 first; only then may tasks 2, 3 and 4 start"
  reads "finish task 1 before tasks 2, 3 and 4 start", "only when task 4 is done may task 6
  start" reads "task 4 before task 6 start".
- A task ordered against two others in one clause (:func:`split_two_orders`) is two statements
  about it: "task 7 comes after task 2 but before task 9" reads "task 7 comes after task 2;
  task 7 before task 9" (the tagger would read task 7 and task 9 as one list).
"""

from __future__ import annotations

import re
from collections.abc import Callable

from nl2ltl.ranges import ID_NOUNS

__all__ = ["read_only_then", "split_relative_orders", "split_two_orders"]

_TASK_NOUN = ID_NOUNS["task"]
_TASK_LIST = (
    rf"#?\d+(?:(?:\s*,\s*(?:and\s+|or\s+)?|\s+(?:and|or)\s+)(?:(?:{_TASK_NOUN})\s+)?#?\d+)*"
)
#: A mention of tasks: "task 9", "tasks 9 and 10", "T9".
_TASKS = rf"(?:\b(?:{_TASK_NOUN})\s+{_TASK_LIST}\b|\bt-?\d+(?:\s+(?:and|or)\s+t-?\d+)*\b)"
#: The words of an order in a relative clause: "which precedes", "that must come before", "which
#: in turn has to wait for", "which is followed by".
_ORDER_IN_CLAUSE = (
    r"(?:before|after|until|till|precedes?|preceded|follows?|followed|prior to|ahead of"
    r"|depends on|waits? for|waiting for|waits? on|requires?|blocks|unlocks|enables"
    r"|prerequisite for)"
)
_RELATIVE = re.compile(
    rf"(?P<ante>{_TASKS})\s*,?\s*\b(?:which|that)\b(?:\s*,?\s*in turn\b(?:\s*,)?|\s+itself\b)?"
    rf"(?=[^\d.;!?]{{0,60}}?\b{_ORDER_IN_CLAUSE}\b[^\d.;!?]{{0,20}}?"
    rf"(?:\b(?:{_TASK_NOUN})\s*#?|\bt-?)\d)",
    re.IGNORECASE,
)


#: A relative clause of an order inside its sentence, about the sentence's first tasks: "Task
#: 9, which must follow task 8, comes before task 10."
_EMBEDDED = re.compile(
    rf"(?P<lead>^\s*|[.;:!?\n]\s*)(?P<ante>{_TASKS})\s*,\s*(?:which|that)\b"
    rf"(?P<body>[^,.;!?]*?\b{_ORDER_IN_CLAUSE}\b[^,.;!?]*?"
    rf"(?:\b(?:{_TASK_NOUN})\s*#?|\bt-?)\d+[^,.;!?]*?)\s*,\s*(?P<rest>(?!and\b|or\b)\w)",
    re.IGNORECASE,
)


def split_relative_orders(text: str) -> str:
    """``text`` with each relative clause of an order about a task made its own statement.

    >>> split_relative_orders("T1 comes before T2, which comes before T3.")
    'T1 comes before T2; T2 comes before T3.'
    >>> split_relative_orders("Task 9, which must follow task 8, comes before task 10.")
    'Task 9 must follow task 8; task 9 comes before task 10.'
    >>> split_relative_orders("Robot 3, which has a weak battery, avoids task 5.")
    'Robot 3, which has a weak battery, avoids task 5.'
    """
    text = _EMBEDDED.sub(
        lambda m: f"{m['lead']}{m['ante']}{m['body']}; {_lower_first(m['ante'])} {m['rest']}",
        text,
    )
    return _RELATIVE.sub(lambda m: f"{m['ante']}; {_lower_first(m['ante'])}", text)


def _lower_first(s: str) -> str:
    return s[0].lower() + s[1:] if s[:1].isupper() and not s[1:2].isdigit() else s


_ONLY_THEN = re.compile(
    rf"(?P<pre>{_TASKS}[^\d.;!?]{{0,40}}?)(?:\s+first\b)?\s*(?:[;,:.]|\s-+)?\s*"
    r"(?:and\s+)?(?:only\s+then|then\s+and\s+only\s+then|only\s+after\s+that"
    r"|only\s+afterwards|only\s+thereafter|only\s+after\s+this)\s*,?\s+"
    r"(?:(?:may|can|could|should|shall|will|must|do|does|is|are|would)\s+)?"
    rf"(?=(?:the\s+)?(?:(?:start|begin|do|run|process)\w*\s+(?:on\s+|with\s+)?)?{_TASKS})",
    re.IGNORECASE,
)


#: "Only when task 4 is done may task 6 start": the condition first, then the task it holds.
_ONLY_WHEN = re.compile(
    rf"\bonly\s+(?:when|once|after|if)\s+(?P<first>{_TASKS})\s+"
    r"(?:is|are|has\s+been|have\s+been|gets?)\s+(?:done|finished|complete|completed|over)\b"
    r"\s*,?\s*(?:(?:may|can|could|should|shall|will|must|do|does|is|are|would)\s+)?"
    rf"(?=(?P<then>{_TASKS}))",
    re.IGNORECASE,
)


def read_only_then(text: str) -> str:
    """``text`` with "X first; only then Y" and "only when X is done may Y" read as "X before
    Y", where X and Y are tasks.

    >>> read_only_then("Finish task 1 first; only then may tasks 2, 3 and 4 start.")
    'Finish task 1 before tasks 2, 3 and 4 start.'
    >>> read_only_then("Only once job 2 is complete can job 9 be started.")
    'job 2 before job 9 be started.'
    """
    text = _until_stable(_ONLY_WHEN, lambda m: f"{_lower_first(m['first'])} before ", text)
    return _ONLY_THEN.sub(lambda m: f"{m['pre']} before ", text)


_ORDER_WORD = r"(?:after|before|follows?|precedes?|prior\s+to|ahead\s+of)"
#: One task ordered against two: "task 7 comes after task 2 but before task 9", "task 12 must
#: follow task 10 and precede task 14".
_TWO_ORDERS = re.compile(
    rf"(?P<subject>{_TASKS})(?P<first>[^\d.;:!?]{{0,40}}?\b{_ORDER_WORD}\s+{_TASKS})"
    rf"\s*,?\s+(?:but|and|yet)\s+(?:also\s+)?(?:(?:must|should|has\s+to|have\s+to)\s+)?"
    rf"(?=(?:(?:come|comes|go|goes|run|runs|be\s+done)\s+)?{_ORDER_WORD}\s+{_TASKS})",
    re.IGNORECASE,
)


def split_two_orders(text: str) -> str:
    """``text`` with a task ordered against two others in one clause written as two statements
    about it.

    >>> split_two_orders("Task 7 comes after task 2 but before task 9.")
    'Task 7 comes after task 2; task 7 before task 9.'
    """
    return _until_stable(
        _TWO_ORDERS, lambda m: f"{m['subject']}{m['first']}; {_lower_first(m['subject'])} ", text
    )


def _until_stable(
    pattern: re.Pattern[str], rewrite: Callable[[re.Match[str]], str], text: str
) -> str:
    """``text`` rewritten by ``pattern`` until it no longer matches: a rewrite can make the
    next match ("after A but before B but before C")."""
    for _ in range(text.count(" ") + 1):
        out = pattern.sub(rewrite, text)
        if out == text:
            break
        text = out
    return text
