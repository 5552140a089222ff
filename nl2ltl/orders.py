"""Orders of tasks written in ways the tagger does not read, rewritten as plain orders.

- A relative clause of an order (:func:`split_relative_orders`) becomes its own statement
  about the task it refers to (also after "task 4 is done" or "task 4 starts"): "task 8
  precedes task 9, which (in turn) precedes task 10" reads "task 8 precedes task 9; task 9
  precedes task 10" (8 < 9 and 9 < 10, not 8 < 10), and "task 9, which must follow task 8,
  comes before task 10" reads "task 9 must follow task 8; task 9 comes before task 10".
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

__all__ = [
    "ORDER_IN_CLAUSE",
    "TASKS",
    "TASK_LIST",
    "lower_first",
    "read_inverted_orders",
    "read_only_then",
    "split_relative_orders",
    "split_two_orders",
]

_TASK_NOUN = ID_NOUNS["task"]
#: A list of task ids after a task noun: "9", "9 and 10", "3, task 4 or 5" (a regular expression).
TASK_LIST = _TASK_LIST = (
    rf"#?\d+(?:(?:\s*,\s*(?:and\s+|or\s+)?|\s+(?:and|or)\s+)(?:(?:{_TASK_NOUN})\s+)?#?\d+)*"
)
#: A mention of tasks: "task 9", "tasks 9 and 10", "T9" (a regular expression).
TASKS = _TASKS = rf"(?:\b(?:{_TASK_NOUN})\s+{_TASK_LIST}\b|\bt-?\d+(?:\s+(?:and|or)\s+t-?\d+)*\b)"
#: The words of an order in a relative clause: "which precedes", "that must come before", "which
#: in turn has to wait for", "which is followed by".
ORDER_IN_CLAUSE = _ORDER_IN_CLAUSE = (
    r"(?:before|after|until|till|precedes?|preceded|follows?|followed|prior to|ahead of"
    r"|depends on|waits? for|waiting (?:for|on)|waits? on|requires?|needs?|blocks|unlocks|enables"
    r"|prerequisite for|gated (?:on|by)|blocked by|relies on)"
)
_RELATIVE = re.compile(
    rf"(?P<ante>{_TASKS})(?P<done>\s+(?:is|are|has\s+been|have\s+been|gets?|(?:must|should|will"
    r"|has\s+to|have\s+to|needs?\s+to)\s+(?:have\s+been|be))\s+(?:done|finished"
    r"|complete|completed)|\s+(?:starts|begins|can\s+start|can\s+begin|may\s+start|is\s+started"
    r"|gets\s+started))?\s*,?\s*\b(?:which|that)\b(?:\s*,?\s*in turn\b(?:\s*,)?|\s+itself\b)?"
    rf"(?=[^\d.;!?]{{0,60}}?\b{_ORDER_IN_CLAUSE}\b[^\d.;!?]{{0,20}}?"
    rf"(?:\b(?:{_TASK_NOUN})\s*#?|\bt-?|(?<=\s))\d)",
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


#: "Task 1 precedes 2, which precedes 3": a bare task id before "which", named as a task.
_BARE_BEFORE_WHICH = re.compile(
    r"(?<=\d)(?P<word>\s+(?:precedes?|before|after|follows?|than|for|on)\s+)(?P<n>\d+)"
    r"(?=\s*,?\s*(?:which|that)\b)",
    re.IGNORECASE,
)


def split_relative_orders(text: str) -> str:
    """``text`` with each relative clause of an order about a task made its own statement.

    >>> split_relative_orders("T1 comes before T2, which comes before T3.")
    'T1 comes before T2; T2 comes before T3.'
    >>> split_relative_orders("Task 9, which must follow task 8, comes before task 10.")
    'Task 9 comes before task 10; task 9 must follow task 8.'
    >>> split_relative_orders("Robot 3, which has a weak battery, avoids task 5.")
    'Robot 3, which has a weak battery, avoids task 5.'
    """
    text = _BARE_BEFORE_WHICH.sub(lambda m: f"{m['word']}task {m['n']}", text)
    text = _main_clause_first(text)
    if "," in text:  # "Task 29, which feeds packing, has to ...": an aside that orders nothing
        text = _TASK_ASIDE.sub(r"\g<ante> ", text)
        text = _WHOSE_PREREQUISITE.sub(
            lambda m: f"{m['ante']}; {m['pre']} must be done before {lower_first(m['ante'])}", text
        )  # "... task 44, whose own prerequisite is task 12"
    return _RELATIVE.sub(lambda m: f"{m['ante']}{m['done'] or ''}; {lower_first(m['ante'])}", text)


def _main_clause_first(text: str) -> str:
    """``text`` with each order that a relative clause interrupts ("Task 9, which must follow
    task 8, comes before task 10.") written as the main clause's order, then the relative
    clause's ("Task 9 comes before task 10; task 9 must follow task 8.")."""
    for _ in range(4):
        m = _EMBEDDED.search(text)
        if m is None:
            return text
        end = _CLAUSE_END.search(text, m.start("rest"))
        stop = end.start() if end else len(text)
        main = text[m.start("rest") : stop]
        text = (
            text[: m.start()]
            + f"{m['lead']}{m['ante']} {main}; {lower_first(m['ante'])}{m['body']}"
            + text[stop:]
        )
    return text


#: A relative clause between commas after a task that names no id ("task 29, which feeds
#: packing, ..."): left out, so the task is read as the subject it is.
_TASK_ASIDE = re.compile(
    rf"(?P<ante>\b(?:{_TASK_NOUN})\s*#?\d+)\s*,\s*(?:which|that)\s+[^,.;!?\d]{{1,60}}?,\s*(?=[a-z])",
    re.IGNORECASE,
)
#: "task 44, whose own prerequisite is task 12": the task after "is" before the one named.
_WHOSE_PREREQUISITE = re.compile(
    rf"(?P<ante>\b(?:{_TASK_NOUN})\s*#?\d+)\s*,\s*whose\s+(?:own\s+)?(?:prerequisite|predecessor"
    rf"|precondition)\s+is\s+(?P<pre>\b(?:{_TASK_NOUN})\s*#?\d+)",
    re.IGNORECASE,
)
#: Where the main clause after a relative clause ends.
_CLAUSE_END = re.compile(r"[.;!?](?=\s|$)|\n")


def lower_first(s: str) -> str:
    """``s`` with its first letter in lower case, unless it starts an id ("T9")."""
    return s[0].lower() + s[1:] if s[:1].isupper() and not s[1:2].isdigit() else s


_ONLY_THEN = re.compile(
    rf"(?P<pre>{_TASKS}[^\d.;!?]{{0,40}}?)(?:\s+first\b)?\s*(?:[;,:.]|\s-+)?\s*"
    r"(?:and\s+)?(?:only\s+then|then\s+and\s+only\s+then|only\s+after\s+that"
    r"|only\s+afterwards|only\s+thereafter|only\s+after\s+this)\s*,?\s+"
    r"(?:(?:may|can|could|should|shall|will|must|do|does|is|are|would)\s+)?"
    rf"(?:(?:start|begin|do|run|process)\w*\s+(?:on\s+|with\s+)?(?=(?:the\s+)?{_TASKS}))?"
    rf"(?=(?:the\s+)?{_TASKS})",
    re.IGNORECASE,
)


#: "Only when task 4 is done may task 6 start": the condition first, then the task it holds;
#: after "only after" the inverted verb alone says so ("only after task 7 may task 8 start").
_ONLY_WHEN = re.compile(
    rf"\bonly\s+(?:(?:when|once|after|if)\s+(?P<first>{_TASKS})\s+"
    r"(?:is|are|has\s+been|have\s+been|gets?)\s+(?:done|finished|complete|completed|over)\b"
    r"\s*,?\s*(?:(?:may|can|could|should|shall|will|must|do|does|is|are|would)\s+)?"
    rf"|after\s+(?P<bare>{_TASKS})\s*,?\s*(?:may|can|could|should|shall|will|must|would)\s+)"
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
    >>> read_only_then("Only after task 7 may task 8 start.")
    'task 7 before task 8 start.'
    """
    text = _until_stable(
        _ONLY_WHEN, lambda m: f"{lower_first(m['first'] or m['bare'])} before ", text
    )
    return _ONLY_THEN.sub(lambda m: f"{m['pre']} before ", text)


#: "Before task 9 comes task 8", "after task 3 comes task 1": the order with its tasks swapped
#: round the verb.
_INVERTED = re.compile(
    rf"\b(?P<word>before|after)\s+(?P<a>{_TASKS})\s*,?\s+(?:comes|goes|must\s+come"
    rf"|has\s+to\s+come|should\s+come|you\s+do|we\s+do|do)\s+(?P<b>{_TASKS})",
    re.IGNORECASE,
)
#: "Task 20 comes first, task 21 second and task 22 last": places in a sequence.
_PLACES = re.compile(
    rf"(?P<a>{_TASKS})\s+(?:(?:comes|goes|is|must\s+be|should\s+be|runs)\s+)?first\s*,\s*"
    rf"(?:then\s+)?(?P<b>{_TASKS})\s+(?:(?:comes|goes|is|runs)\s+)?(?:second|next)"
    rf"(?:\s*,?\s*(?:and\s+|then\s+)?(?P<c>{_TASKS})\s+(?:(?:comes|goes|is|runs)\s+)?"
    r"(?:third|last))?\b",
    re.IGNORECASE,
)
#: "Task 10 needs to be done first, then task 11": the first of a chain.
_FIRST_THEN = re.compile(
    rf"(?P<a>{_TASKS})\s+(?:needs?\s+to|has\s+to|must|should)\s+(?:be\s+)?(?:done|completed"
    r"|finished|happen|come|go|run)\s+first\s*,\s*(?:and\s+)?then\b",
    re.IGNORECASE,
)
#: "Task 3 before task 4, and that one before task 5": the task just named, again.
_THAT_ONE = re.compile(
    rf"(?P<prev>{_TASKS})(?P<sep>\s*,\s*(?:and\s+)?|\s*;\s*|\s+and\s+)"
    r"(?:that one|this one|the latter|the second one|that task|this task)\s+"
    r"(?=(?:(?:must|has\s+to|should|needs\s+to)\s+)?(?:(?:come|go|be\s+done|happen)\s+)?"
    r"(?:before|after|precedes?|follows?)\b)",
    re.IGNORECASE,
)
#: "First task 6, second task 2, third task 8": places named before their tasks.
_PLACES_FIRST = re.compile(
    rf"(?:^|(?<=[.;:!?\n]))\s*(?:(?:do|and|then|so)\s+)?\bfirst(?:ly)?\s*,?\s+(?P<a>{_TASKS})\s*,?\s+(?:then\s+)?second(?:ly)?\s*,?\s+(?P<b>{_TASKS})"
    rf"(?:\s*,?\s+(?:and\s+)?(?:third(?:ly)?|last(?:ly)?|finally)\s*,?\s+(?P<c>{_TASKS}))?",
    re.IGNORECASE,
)
#: "Task 2 goes first, followed by task 4 and then task 6".
_FIRST_FOLLOWED = re.compile(
    rf"(?P<a>{_TASKS})\s+(?:goes|comes|is done|runs|happens)\s+first\s*,\s*(?:followed by|then)\s+"
    rf"(?P<b>{_TASKS})(?:\s*,?\s*(?:and\s+)?(?:then|followed by|finally|after that)\s+"
    rf"(?P<c>{_TASKS}))?",
    re.IGNORECASE,
)
#: "Task 11 before task 12, then task 13": the "then" goes on from the last task.
_BEFORE_THEN = re.compile(
    rf"(?P<a>{_TASKS})\s+(?:before|precedes|comes before|goes before)\s+(?P<b>{_TASKS})\s*,\s*"
    rf"(?:and\s+)?then\s+(?=(?P<c>{_TASKS}|#?\d+\b))",
    re.IGNORECASE,
)
#: "Task 1 precedes task 2 precedes task 3", "task 4 after task 3 after task 2": one order word,
#: repeated along a chain.
_REPEATED = re.compile(
    rf"(?P<a>{_TASKS})\s+(?P<w>precedes|comes before|goes before|before|after|follows"
    rf"|comes after|goes after)\s+(?P<b>{_TASKS})\s+"
    rf"(?=(?P=w)\s+{_TASKS})",
    re.IGNORECASE,
)
#: "Task 3 is needed for task 4": the first task is done before the second.
_NEEDED_FOR = re.compile(
    r"\b(?:is|are)\s+(?:needed|required|necessary)\s+(?:for|by)\b(?=\s+(?:(?:"
    + _TASK_NOUN
    + r")\s*#?|t-?)\d)",
    re.IGNORECASE,
)
#: Arrows between tasks that the tagger reads as "->".
_ARROW = re.compile(r"\s*(?:\u2192|\u21d2|\u27f6|\u279c|=>|-{2,}>)\s*")


#: Words one of which each pattern of :func:`read_inverted_orders` needs.
_HINTS = (
    "before", "after", "first", "needed", "required", "necessary", "then", "that one",
    "this one", "the latter", "the second one", "that task", "this task", "precede", "follow",
)  # fmt: skip


def read_inverted_orders(text: str) -> str:
    """``text`` with "before A comes B" read as "B before A", "after A comes B" as "A before
    B", places in a sequence ("A first, B second and C last") as a chain, and arrows as
    ``->``.

    >>> read_inverted_orders("Before task 9 comes task 8.")
    'task 8 before task 9.'
    >>> read_inverted_orders("Task 20 comes first, task 21 second and task 22 last.")
    'Task 20, then task 21, then task 22.'
    """
    low = text.lower()
    if not any(w in low for w in _HINTS) and not _ARROW.search(text):
        return text  # none of the patterns can match (a cheap test first)
    text = _ARROW.sub(" -> ", text)

    def inverted(m: re.Match[str]) -> str:
        a, b = lower_first(m["a"]), lower_first(m["b"])
        return f"{b} before {a}" if m["word"].lower() == "before" else f"{a} before {b}"

    text = _INVERTED.sub(inverted, text)

    def places(m: re.Match[str]) -> str:
        if any(re.search(r",|\b(?:and|or)\b", t or "") for t in (m["a"], m["b"], m["c"])):
            return m[0]  # "T91 first, T11 and T74 second": the tagger reads that as written
        b, c = lower_first(m["b"]), m["c"] and lower_first(m["c"])
        return f"{m['a']}, then {b}" + (f", then {c}" if c else "")

    text = _FIRST_THEN.sub(lambda m: f"{m['a']}, then", text)
    text = _NEEDED_FOR.sub("must be done before", text)

    def repeated(m: re.Match[str]) -> str:
        if "," in m["b"]:  # "A before B, and C before A": two orders, not one chain
            return m[0]
        return f"{m['a']} {m['w']} {m['b']}; {lower_first(m['b'])} "

    text = _until_stable(_REPEATED, repeated, text)
    text = _BEFORE_THEN.sub(lambda m: f"{m['a']}, then {lower_first(m['b'])}, then ", text)
    for pattern in (_PLACES, _PLACES_FIRST, _FIRST_FOLLOWED):
        text = pattern.sub(places, text)
    return _THAT_ONE.sub(lambda m: f"{m['prev']}{m['sep']}{lower_first(m['prev'])} ", text)


_ORDER_WORD = r"(?:after|before|follows?|precedes?|prior\s+to|ahead\s+of)"
#: One task ordered against two: "task 7 comes after task 2 but before task 9", "task 12 must
#: follow task 10 and precede task 14", "... after task 20 is done but before task 22 is
#: started"; not where the second order leads a clause of its own ("..., and before T6 starts,
#: 11 has to be done": an inverted order).
_TWO_ORDERS = re.compile(
    rf"(?P<subject>{_TASKS})(?P<first>[^\d.;:!?]{{0,40}}?\b{_ORDER_WORD}\s+{_TASKS}"
    r"(?:\s+(?:is|are|has\s+been|have\s+been)\s+(?:done|finished|complete|completed|started"
    r"|begun|over))?)\s*,?\s+(?:but|and|yet)\s+(?:also\s+)?(?:(?:must|should|has\s+to|have\s+to)\s+)?"
    rf"(?=(?:(?:come|comes|go|goes|run|runs|be\s+done)\s+)?{_ORDER_WORD}\s+{_TASKS}"
    rf"(?![^\d.;:!?,]{{0,25}},\s*(?:(?:{_TASK_NOUN})\s*)?(?:t-?)?#?\d))",
    re.IGNORECASE,
)


def split_two_orders(text: str) -> str:
    """``text`` with a task ordered against two others in one clause written as two statements
    about it.

    >>> split_two_orders("Task 7 comes after task 2 but before task 9.")
    'Task 7 comes after task 2; task 7 before task 9.'
    """
    return _until_stable(
        _TWO_ORDERS, lambda m: f"{m['subject']}{m['first']}; {lower_first(m['subject'])} ", text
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
