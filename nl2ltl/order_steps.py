"""Orders written as steps, or with words around them that the tagger reads backwards,
rewritten as plain orders (a step of :mod:`nl2ltl.normalise`, before :mod:`nl2ltl.order_words`).

- A chain of steps where a step holds several tasks: "do task 1, then tasks 3 and 4, and only
  after both, task 7" reads "task 1 before tasks 3 and 4; tasks 3 and 4 before task 7" (no
  order between tasks 3 and 4: they are one step), "task 0 then task 1, then tasks 2 and 3"
  reads "task 0 before task 1; task 1 before tasks 2 and 3".
- An order said to be required: "task 4 before task 5 is a must" reads "task 4 must come before
  task 5".
- An order with its condition first and the next task's verb: "only after task 4 start task 5",
  "after task 3 is signed off, begin task 6" read "task 4 before task 5", "task 3 before task 6".
- "Needs to" and "has to" before the verb of an order: "task 3 needs to finish before task 4",
  "task 3 has to happen before task 4" read "task 3 must finish before task 4" (the tagger reads
  "needs" as "requires", which turns the order round).
- Two passives about one task, and "it" for the task a clause is about: "task 4 is preceded by
  task 3 and followed by task 5" reads "task 3 before task 4; task 4 before task 5", "task 15
  comes after task 14, and it is followed by task 16" reads "..., and task 15 is followed by
  task 16"; "1st task 5, 2nd task 6" reads "first task 5, second task 6".
- A task named in brackets after what it is: "loading (task 3) has to happen before the truck
  run (task 4)" reads "loading task 3 ... the truck run task 4".

>>> read_order_steps("Do task 1, then tasks 3 and 4, and only after both, task 7.")
'task 1 before tasks 3 and 4; tasks 3 and 4 before task 7.'
>>> read_order_steps("Task 4 before task 5 is a must.")
'Task 4 must come before task 5.'
"""

from __future__ import annotations

import itertools
import re

from nl2ltl.orders import TASKS
from nl2ltl.ranges import ID_NOUNS

__all__ = ["bare_chain_as_tasks", "plural_objects", "read_order_steps"]

#: A chain of bare numbers ("Do 4, then 9, then 13", "first 10, then 11, then 12", "3 -> 5 ->
#: 8"): a statement that names no kind of id.
_BARE_CHAIN = re.compile(
    r"^\W*(?:(?:do|run|first|order|sequence|the order is)\W+)?#?\d{1,3}"
    r"(?:\s*(?:,\s*)?(?:then|and then|after that|followed by|->|\u2192|>)\s*#?\d{1,3}){1,8}"
    r"[\s.!]*$",
    re.IGNORECASE,
)


def bare_chain_as_tasks(text: str) -> str:
    """``text`` with the numbers of a chain of bare numbers written as tasks ("Do 4, then 9"
    reads "Do task 4, then task 9"), so a correction finds them; any other text as it is.

    >>> bare_chain_as_tasks("First 10, then 11, then 12.")
    'First task 10, then task 11, then task 12.'
    """
    if not _BARE_CHAIN.match(text):
        return text
    return re.sub(r"#?(\d{1,3})\b", r"task \1", text)


_TASK_NOUN = ID_NOUNS["task"]
_ANY_NOUN = "|".join(ID_NOUNS.values())

#: A verb that may lead a step ("do task 1", "start on task 4").
_STEP_VERB = (
    r"(?:(?:do|finish|complete|run|process|handle|start(?:\s+(?:on|with))?|begin(?:\s+with)?"
    r"|kick\s+off|move\s+on\s+to|go\s+on\s+to)\s+)?"
)
#: What goes between two steps: ", then", " then", ", and only after both,", ", after that".
_STEP_SEP = (
    r"\s*(?:->|\u2192|=>|-->)\s*"
    r"|(?:\s*,\s*|\s+)(?:and\s+)?(?:then|next|after\s+that|afterwards|finally|only\s+then"
    r"|only\s+after\s+(?:both(?:\s+of\s+them)?|all\s+of\s+them|all\s+(?:three|four|five)|them"
    r"|those|these|that)(?:\s+(?:are|is|have\s+been|has\s+been)\s+(?:done|finished|complete"
    r"|completed))?)\s*,?\s+"
)
_ONE = rf"(?:\b(?:{_TASK_NOUN})\s+#?\d+|\bt-?\d+)"
#: One step: a task, or a group of them named together ("tasks 3 and 4", "task 3 and task 4");
#: not a list that runs on into the next clause ("tasks 25 and 1, and task 11").
_ONE_STEP = (
    rf"(?:\b(?:{_TASK_NOUN})s\s+#?\d+(?:\s*,\s*#?\d+)*\s*(?:,?\s+and\s+|\s*&\s*)#?\d+\b"
    rf"|{_ONE}(?:\s+and\s+|\s*&\s*){_ONE}\b|{_ONE}\b)"
)
#: Where a chain may start: the start of a sentence or a clause.
_CLAUSE_START = r"(?:^|(?<=[.;:!?\n])|(?<=[.;:!?,]\s)|(?<=\band\s)|(?<=\bso\s)|(?<=\bplease\s))"
#: A later step may be a bare number ("do tasks 21 and 22, then 23"), not a time or a count.
_LATER_STEP = (
    rf"(?:{_ONE_STEP}|(?<![\w#])#?\d+\b(?![:.]\d|\s*(?:%|am\b|pm\b|h\b|min|hours?\b|[a-z])))"
)
_CHAIN = re.compile(
    rf"{_CLAUSE_START}\s*(?:first(?:\s+of\s+all)?\s*,?\s+)?{_STEP_VERB}{_ONE_STEP}(?:\s+first\b(?![^.;]*\bany\s+order\b))?"
    rf"(?:(?:{_STEP_SEP}){_STEP_VERB}{_LATER_STEP})+"
    r"(?!\s*,?\s*(?:in\s+(?:that|this|the\s+same)\s+order|respectively|one\s+after|in\s+sequence"
    r"|in\s+turn|in\s+order)\b)",
    re.IGNORECASE,
)
_STEP = re.compile(_LATER_STEP, re.IGNORECASE)
#: A step of several tasks, which a chain needs for :func:`_chain` to rewrite it.
_GROUP = re.compile(
    rf"\b(?:{_TASK_NOUN})s\s+#?\d+(?:\s*,\s*#?\d+)*\s*(?:,?\s+and\s+|\s*&\s*)#?\d+\b"
    rf"|{_ONE}(?:\s+and\s+|\s*&\s*){_ONE}\b",
    re.IGNORECASE,
)


def _written(step: str) -> str:
    """A step's tasks as one mention: "task 5", "tasks 3 and 4"."""
    ids = re.findall(r"\d+", step)
    if len(ids) == 1:
        return f"task {ids[0]}"
    return "tasks " + ", ".join(ids[:-1]) + " and " + ids[-1]


def _chain(m: re.Match[str]) -> str:
    steps = [s[0] for s in _STEP.finditer(m[0])]
    if not any(len(re.findall(r"\d+", s)) > 1 for s in steps):
        return m[0]  # a chain of single tasks: the tagger reads it as written
    if any(re.search(r"\bor\b", s, re.IGNORECASE) for s in steps):
        return m[0]  # "then task 3 or task 4": not a step of both
    words = [_written(s) for s in steps]
    return "; ".join(f"{a} before {b}" for a, b in itertools.pairwise(words))


_REQUIRED = re.compile(
    rf"(?:\b(?:having|doing|running|putting)\s+)?(?P<a>{TASKS})\s+(?P<w>before|after|ahead\s+of"
    rf"|prior\s+to)\s+(?P<b>{TASKS})\s*,?\s+(?:is|are)\s+(?:(?:still|also|absolutely|really"
    r"|definitely|always|now)\s+)?(?:a\s+must|mandatory|compulsory"
    r"|obligatory|required|a\s+requirement|non-negotiable|essential|a\s+hard\s+rule|a\s+rule)\b",
    re.IGNORECASE,
)
_DONE = (
    r"(?:\s+(?:is|are|has\s+been|have\s+been|gets?)\s+(?:done|finished|complete|completed|over"
    r"|signed\s+off|closed\s+out|wrapped\s+up))?"
)
#: "only after task 4 start task 5", "after task 3 is signed off, begin task 6": at the start of
#: a sentence or a clause.
_AFTER_THEN_VERB = re.compile(
    rf"\b(?:only\s+)?(?:after|once|when)\s+"
    rf"(?P<a>{TASKS}){_DONE}\s*,?\s+(?:(?:you|we)\s+(?:can|may|should|must)\s+)?"
    r"(?:start|begin|do|run|process|kick\s+off|open|launch|move\s+on\s+to|go\s+on\s+to)"
    rf"(?:\s+(?:on|with))?\s+(?=(?P<b>{TASKS}))",
    re.IGNORECASE,
)
_NEEDS_TO = re.compile(
    r"\b(?:has|have|needs?)\s+to\s+(?=(?:be\s+)?(?:happen|take\s+place|finish|occur|run|start"
    r"|come|go|end|done|finished|completed|complete|wrapped\s+up|closed\s+out|signed\s+off)"
    r"\s+(?:before|after|ahead\s+of|prior\s+to)\b)",
    re.IGNORECASE,
)
#: "task 26 is a precondition for task 27": the first task before the second.
_PRECONDITION = re.compile(
    rf"\b(?:is|are)\s+(?:a\s+|the\s+)?(?:(?:hard|strict|firm|real)\s+)?(?:preconditions?|pre-?reqs?"
    rf"|must-?haves?)\s+(?:for|of|to)\b(?:\s+(?:starting|beginning|doing|running))?(?=\s+{_ONE})",
    re.IGNORECASE,
)
#: "task 8 no earlier than task 7's completion": after task 7.
_NO_EARLIER = re.compile(
    rf"\bno\s+(?:earlier|sooner)\s+than\s+(?:the\s+(?:completion|end|finish)\s+of\s+)?"
    rf"(?P<t>{_ONE})(?:'s\s+(?:completion|end|finish))?",
    re.IGNORECASE,
)
_BRACKETED = re.compile(
    rf"(?<=[a-z])\s+\(\s*(?P<id>(?:{_TASK_NOUN})\s+#?\d+|t-?\d+)\s*\)", re.IGNORECASE
)
#: "Task 4 is preceded by task 3 and followed by task 5": two passives about one task.
_TWO_PASSIVES = re.compile(
    rf"(?P<a>{_ONE})\s+(?:is|gets|must\s+be|has\s+to\s+be|should\s+be|will\s+be)\s+"
    rf"(?P<v1>preceded|followed)\s+by\s+(?P<b>{TASKS})\s*,?\s+(?:and|but)\s+(?:(?:is|gets|must\s+be"
    rf"|has\s+to\s+be|should\s+be|will\s+be)\s+)?(?P<v2>preceded|followed)\s+by\s+(?P<c>{TASKS})",
    re.IGNORECASE,
)
#: "Task 15 comes after task 14, and it is followed by task 16": "it" is the task the clause
#: before is about.
_IT_AGAIN = re.compile(
    rf"(?P<head>(?:^|(?<=[.;:!?]\s))(?P<a>{_ONE})(?P<mid>[^.;:!?]{{0,60}}?\b(?:before|after|precedes?"
    rf"|follows?|preceded|followed|ahead\s+of|prior\s+to)\b[^.;:!?]{{0,30}}?{TASKS}))"
    r"(?P<sep>\s*,?\s*(?:and|but|;)\s+(?:then\s+)?)it\b(?=\s+(?:is\s+|must\s+|has\s+to\s+|should\s+)?"
    r"(?:be\s+)?(?:followed|preceded|precedes?|follows?|comes?|goes|go|before|after)\b)",
    re.IGNORECASE,
)
_ORDINAL_DIGITS = re.compile(
    r"\b(?P<n>[1-5])(?:st|nd|rd|th)\b(?=\s*[,:]?\s*(?:(?:" + _TASK_NOUN + r")\s+#?\d|t-?\d))",
    re.IGNORECASE,
)
_ORDINAL_WORDS = {"1": "first", "2": "second", "3": "third", "4": "fourth", "5": "fifth"}


#: "Tasks 5 and 6 both precede task 7; tasks 5 and 6 have to be done first" (a relative clause of
#: an order, made a statement of its own by :mod:`nl2ltl.orders`): the "first" is the order before.
_FIRST_AGAIN = re.compile(
    rf"(?P<a>{TASKS})(?P<rest>[^.;!?]*?\b(?:precedes?|before|ahead\s+of|prior\s+to)\s+{TASKS})"
    r"\s*;\s*(?P=a)\s+(?:must|has\s+to|have\s+to|needs?\s+to|should)\s+(?:be\s+)?(?:done"
    r"|finished|completed)\s+first\b",
    re.IGNORECASE,
)


#: "Task 4 must wait for both", "task 9 comes after them": the tasks of the last list named
#: before it (in its sentence or the one before).
_BOTH_OBJECT = re.compile(
    r"\b(?P<w>waits?\s+for|waiting\s+for|waits?\s+on|after|before|precedes?|follows?|ahead\s+of"
    r"|prior\s+to)\s+(?:both(?:\s+of\s+them)?|them\s+both|them|those|these|all\s+of\s+them"
    r"|all\s+(?:three|four))(?:\s+tasks)?(?=\s*(?:[.;!?]|$))",
    re.IGNORECASE,
)
#: "once both are done", "when they are finished": after the tasks of the list before.
_BOTH_DONE = re.compile(
    r"\b(?:once|when|after|until)\s+(?:both(?:\s+of\s+them)?|they|those|these|all\s+of\s+them)"
    r"\s+(?:are|have\s+been|were)\s+(?:both\s+|all\s+)?(?:done|finished|complete|completed|over)\b",
    re.IGNORECASE,
)
#: "Both must finish before task 13", "they have to precede task 9": the tasks of the list
#: before, as the subject of an order.
_BOTH_SUBJECT = re.compile(
    r"^(?P<lead>\W*(?:(?:and|but|so|then)\s+)?)(?:both(?:\s+of\s+(?:them|those|these))?|they"
    r"|those|these|all\s+of\s+(?:them|those|these))(?:\s+tasks)?(?=\s+(?:(?:must|should|have\s+to"
    r"|need\s+to|will|can)\s+)?(?:(?:all|both)\s+)?(?:(?:come|go|be\s+done|be\s+finished"
    r"|be\s+completed|finish|complete|happen|run|wait)\s+)?(?:before|after|precede|follow|for"
    r"|until|feed|lead\s+into|unlock|unblock|block|gate)\b)",
    re.IGNORECASE,
)
_A_LIST = re.compile(
    rf"\b(?:{_TASK_NOUN})s\s+#?\d+(?:\s*,\s*#?\d+)*\s*(?:,?\s+and\s+|\s*&\s*)#?\d+\b"
    rf"|{_ONE}(?:\s*,\s*{_ONE})*\s*,?\s+and\s+{_ONE}\b",
    re.IGNORECASE,
)


def plural_objects(text: str, before: str = "") -> str:
    """``text`` with "both", "them" ... after an ordering word ("task 4 must wait for both")
    written as the last list of tasks named before it, in its sentence or the one before, else
    in ``before`` (the statement before it, where the message reading has set that aside).

    >>> plural_objects("Task 4 must wait for both.", "Can tasks 2 and 3 go in any order?")
    'Task 4 must wait for tasks 2 and 3.'
    """
    if before:  # the list is in the statement before: the subject, and "once both are done"
        lists = list(_A_LIST.finditer(before))
        if lists and not _A_LIST.search(text):
            group = _written(lists[-1][0])
            text = _BOTH_SUBJECT.sub(lambda m: f"{m['lead']}{group}", text, count=1)
            text = _BOTH_DONE.sub(f"after {group}", text, count=1)
    for m in reversed(list(_BOTH_OBJECT.finditer(text))):
        ends = [k for k in range(m.start()) if text[k] in ".!?\n"]
        start = ends[-2] + 1 if len(ends) >= 2 else 0
        lists = list(_A_LIST.finditer(text, start, m.start())) or list(_A_LIST.finditer(before))
        if lists:
            text = f"{text[: m.start()]}{m['w']} {_written(lists[-1][0])}{text[m.end() :]}"
    return text


_PLACE_WORDS = ("first", "second", "third", "fourth", "fifth", "next", "last", "final")
#: "The first step is task 2, the second step is task 3, and the last step is task 4".
_PLACE_IS = re.compile(
    rf"\b(?:the\s+)?(?:{'|'.join(_PLACE_WORDS)})\s+(?:(?:step|one|task|job)\s+)?(?:is|will\s+be|should\s+be"
    rf"|must\s+be)\s+(?P<t>{_ONE})",
    re.IGNORECASE,
)
_PLACES_IS = re.compile(
    rf"{_PLACE_IS.pattern}(?:\s*[,;]\s*(?:and\s+)?(?:then\s+)?{_PLACE_IS.pattern})+".replace(
        "(?P<t>", "(?:"
    ),
    re.IGNORECASE,
)


def _places_is(m: re.Match[str]) -> str:
    words = [_written(t["t"]) for t in _PLACE_IS.finditer(m[0])]
    return "; ".join(f"{a} before {b}" for a, b in itertools.pairwise(words))


_CLAUSE_END = re.compile(r"(?:^|[.;:!?,]|\band|\bthen)\s*$", re.IGNORECASE)


def _after_then_verb(m: re.Match[str]) -> str:
    """ "only after task 4 start task 5" as "task 4 before task 5", where it starts a clause."""
    if not _CLAUSE_END.search(m.string, max(0, m.start() - 6), m.start()):
        return m[0]
    return f"{m['a']} before "


def _lower(s: str) -> str:
    return s[:1].lower() + s[1:]


def _two_passives(m: re.Match[str]) -> str:
    def one(verb: str, other: str) -> str:
        a = m["a"]
        return f"{other} before {a}" if verb.lower() == "preceded" else f"{a} before {other}"

    return f"{one(m['v1'], m['b'])}; {one(m['v2'], m['c'])}"


#: Words one of which some pattern of the module needs (a cheap test first).
_HINTS = (
    "then", "next", "after", "must", "mandatory", "required", "essential", "rule", "to ", "(",
    "compulsory", "obligatory", "non-negotiable", "requirement", ">", "\u2192", "ed by", " it ",
    "st ", "nd ", "rd ", "th ", "both", "them", "those", "these", " step ", " one ", "prereq",
    "precondition", "pre-req", "must-have", "no earlier", "no sooner",
)  # fmt: skip


_PLURAL_HINT = re.compile(
    r"\b(?:after|before|for|on|precedes?|follows?|of|to)\s+(?:both|them|those|these|all)\b"
)
_ORDINAL_HINT = re.compile(r"\d(?:st|nd|rd|th)\b")
_REQUIRED_WORDS = (
    "a must", "mandatory", "compulsory", "obligatory", "required", "requirement", "negotiable",
    "essential", " rule",
)  # fmt: skip
#: A cheap test for :data:`_GROUP`: two numbers joined by "and" or "&".
_GROUP_GATE = re.compile(r"\d(?:\s*,\s*#?\d+)*\s*(?:,?\s+and\s+|&\s*)(?:[a-z]+\s+)?[#t]?-?\d", re.I)
_NEXT_VERBS = ("start", "begin", "do ", "run", "process", "kick", "open", "launch", " on to ")
_PLACE_HINT = re.compile(r"\b(?:first|second|third|fourth|fifth|next|last|final)\s+(?:\w+\s+)?is\s")
_REQUIRED_HINT = re.compile(
    r"\b(?:is|are)\s+(?:\w+\s+)?(?:a\s+must|mandatory|compulsory|obligatory|required"
    r"|a\s+requirement|non-negotiable|essential|a\s+(?:hard\s+)?rule)\b"
)


#: "tasks 15 and 16 in parallel": a step of several tasks said to run side by side, which the
#: group says already.
_SIDE_BY_SIDE = re.compile(
    rf"(?P<g>{_ONE_STEP})\s*,?\s+(?:(?:can|may)\s+(?:run|go|be\s+done)\s+)?(?:in\s+parallel"
    r"|side\s+by\s+side|at\s+the\s+same\s+time|simultaneously|concurrently)\b",
    re.IGNORECASE,
)
#: "..., and task 17 once both are done": the last step, after the step of several before it.
_ONCE_BOTH = re.compile(
    rf"(?:\s*,\s*|\s+)and\s+(?P<t>{_ONE})\s+(?:once|when|after)\s+(?:both|all|they|those|these"
    r"|the\s+two|all\s+of\s+them|both\s+of\s+them|all\s+(?:three|four))\s+(?:are|have\s+been"
    r"|is|has\s+been)\s+(?:done|finished|complete|completed|over)\b"
    rf"|(?:\s*,\s*|\s+)(?:and\s+)?then\s+(?P<t2>{_ONE})\s+after\s+(?:both|all)(?:\s+of\s+(?:those"
    r"|them|these))?(?:\s+(?:are|have\s+been)\s+(?:done|finished|complete|completed))?\b"
    r"|(?:\s*,\s*|\s+)and\s+only\s+(?:when|once|after)\s+(?:both|all)(?:\s+of\s+(?:those|them"
    rf"|these))?\s+(?:are|have\s+been)\s+(?:done|finished|complete|completed)\s*,\s*(?P<t3>{_ONE})",
    re.IGNORECASE,
)
#: "task 1 prior to tasks 2 and 3, and only after both, task 4": the group before the last task.
_AFTER_GROUP = re.compile(
    rf"(?P<order>{_ONE}\s+(?:before|prior\s+to|ahead\s+of)\s+(?P<g>{_ONE_STEP}))\s*,\s*and\s+only"
    rf"\s+after\s+both,\s*(?P<t>{_ONE})",
    re.IGNORECASE,
)
#: "task 11 first, then task 13, and task 15 last": the last step of a chain of "then".
_AND_LAST = re.compile(
    rf"(?<=\bthen\s)(?P<prev>[^.;!?]*?{_ONE})\s*,?\s+and\s+(?P<t>{_ONE})\s+(?:last|at\s+the\s+end"
    r"|to\s+finish|finally)\b",
    re.IGNORECASE,
)


def _steps_said_plainly(text: str, low: str) -> str:
    """``text`` with a step's tasks said to run side by side, a last step "once both are done"
    and a last step "and task 15 last" written as the steps of a chain of "then"."""
    if any(
        w in low for w in ("parallel", "same time", "side by side", "simultaneous", "concurrent")
    ):
        text = _SIDE_BY_SIDE.sub(lambda m: m["g"], text)
    if " once " in low or " when " in low or " after " in low:
        text = _ONCE_BOTH.sub(
            lambda m: f", and only after both, {m['t'] or m['t2'] or m['t3']}", text
        )
        text = _AFTER_GROUP.sub(lambda m: f"{m['order']}; {m['g']} before {m['t']}", text)
    if "then" in low:
        text = _AND_LAST.sub(lambda m: f"{m['prev']}, then {m['t']}", text)
    return text


#: A task named by an event of it ("the loading of task 20 is contingent on task 19 having been
#: completed"): the task itself.
_TASK_EVENT = re.compile(
    rf"\b(?:the\s+)?(?:loading|unloading|start|starting|completion|pickup|pick-up|processing)\s+of"
    rf"\s+(?=(?:{_TASK_NOUN})\s*#?\d)|(?<=\d)\s+(?:having\s+been|being)\s+(?:completed|finished"
    r"|done)\b",
    re.IGNORECASE,
)


#: "task 15 is not to be started while task 9 is still open": the open task first.
_NOT_WHILE_OPEN = re.compile(
    rf"(?P<b>{_ONE})\s+(?:is|are)\s+not\s+to\s+be\s+(?:started|begun|run|touched)\s+(?:while|until"
    rf"|before)\s+(?P<a>{_ONE})\s+(?:is|has\s+been)\s+(?:still\s+)?(?:open|running|unfinished|in\s+progress"
    r"|done|finished|complete|completed)\b",
    re.IGNORECASE,
)


#: A step of a chain whose tasks are free among themselves, after "task N, then" or "after it"
#: ("first task 33, then tasks 34 and 35 in either order, then task 36"): the words that say so,
#: which the chain's pairs already leave free (other chains of that shape are
#: :mod:`nl2ltl.order_words`').
_FREE_STEP = re.compile(
    r"(?P<g>\b(?:(?<!goes )(?<!comes )task\s+#?\d+(?:\s+first)?\s*,\s*(?:and\s+)?then"
    r"|after\s+(?:it|that|this|task\s+#?\d+)\s*,)\s+tasks\s+#?\d+(?:\s*,\s*#?\d+)*\s*,?\s+and\s+#?\d+)"
    r"\s*,?\s+(?:in\s+(?:either|any|whichever|no\s+particular)\s+order|in\s+parallel|together"
    r"|at\s+the\s+same\s+time|simultaneously)"
    r"(?=\s*[,;]\s*(?:and\s+)?(?:then|finally|after\s+that|all|both|only)\b)",
    re.IGNORECASE,
)


#: "first t2, then t5, and last t13", "task 3 has to be completed, then task 4": the steps
#: of a chain with the words around them the tagger does not read as a chain's.
_LAST_STEP = re.compile(r",\s*(?:and\s+)?(?:last|at\s+last)\s+(?=(?:tasks?|t|jobs?)\s*#?\d)", re.I)
_DONE_THEN = re.compile(
    r"(?:\b(?:i|we)\s+(?:want|need|'d\s+like)\s+)?\b(?P<t>(?:task|t|job)\s*#?\d+)\s+"
    r"(?:(?:has\s+to|must|needs\s+to|should)\s+be\s+)?(?:completed|done|finished)\s*,\s*(?=then\b)",
    re.IGNORECASE,
)


#: ", but there is no rule between task 15 and task 4": no order, which the tagger read as one.
_NO_ORDER_BETWEEN = re.compile(
    rf"\s*,?\s*(?:(?:but|and)\s+)?(?:there(?:'s|\s+is|\s+are)\s+)?no\s+(?:rule|order(?:ing)?"
    rf"|constraint|dependency|link|precedence|sequence)\s+between\s+{TASKS}\s+and\s+{TASKS}",
    re.IGNORECASE,
)


#: A step of a chain after a semicolon ("task 0 first; then tasks 1 and 2"): after a comma.
_THEN_AFTER_SEMICOLON = re.compile(
    rf"(?<=\d|t)(?:\s+first)?\s*;\s*(?=then\s+{TASKS})", re.IGNORECASE
)


def read_order_steps(text: str) -> str:
    """``text`` with the orders of the module written as plain orders."""
    low = text.lower()
    if "between" in low:
        text = _NO_ORDER_BETWEEN.sub("", text)
        low = text.lower()
    if "then" in low and ("last" in low or " done" in low or "complete" in low or "finish" in low):
        text = _DONE_THEN.sub(lambda m: f"{m['t']}, ", _LAST_STEP.sub(", and finally ", text))
        low = text.lower()
    if " of " in low or "having been" in low or " being " in low:
        text = _TASK_EVENT.sub("", text)  # "the loading of task 20", "task 19 having been done"
        low = text.lower()
    if "not to be " in low:  # "task 15 is not to be started while task 9 is still open"
        text = _NOT_WHILE_OPEN.sub(lambda m: f"{m['b']} must wait for {m['a']}", text)
        low = text.lower()
    if "; then" in low:  # "task 0 first; then tasks 1 and 2 in parallel; then task 3"
        text = _THEN_AFTER_SEMICOLON.sub(", ", text)
        low = text.lower()
    if " order" in low or "parallel" in low:  # "then tasks 34 and 35 in either order, then 36"
        text = _FREE_STEP.sub(r"\g<g>", text)
        low = text.lower()
    if not any(h in low for h in _HINTS):
        return text
    text = _steps_said_plainly(text, low)
    low = text.lower()
    if "precondition" in low or "pre-req" in low or "prereq" in low or "must-have" in low:
        text = _PRECONDITION.sub("must be done before", text)
    if "no earlier than" in low or "no sooner than" in low:
        text = _NO_EARLIER.sub(lambda m: f"after {m['t']}", text)
    if "(" in text:
        text = _BRACKETED.sub(lambda m: f" {m['id']}", text)
    if " to " in low and ("has to" in low or "have to" in low or "need" in low):
        text = _NEEDS_TO.sub("must ", text)
    if "preceded by" in low or "followed by" in low:
        text = _TWO_PASSIVES.sub(_two_passives, text)
    if " and it " in low or " but it " in low or "; it " in low or ", it " in low:
        text = _IT_AGAIN.sub(lambda m: f"{m['head']}{m['sep']}{_lower(m['a'])}", text)
    if "first" in low and ";" in text:
        text = _FIRST_AGAIN.sub(lambda m: f"{m['a']}{m['rest']}", text)
    if any(w in low for w in ("both", "them", "those", "these")) and _PLURAL_HINT.search(low):
        text = plural_objects(text)
    placed = any(w in low for w in ("first ", "second ", "third ", "next ", "last ", "final "))
    if placed and " is " in low and _PLACE_HINT.search(low):
        text = _PLACES_IS.sub(_places_is, text)
    if any(w in low for w in ("1st", "2nd", "3rd", "4th", "5th")) and _ORDINAL_HINT.search(low):
        text = _ORDINAL_DIGITS.sub(lambda m: _ORDINAL_WORDS[m["n"]], text)
    if any(w in low for w in _REQUIRED_WORDS) and _REQUIRED_HINT.search(low):
        text = _REQUIRED.sub(lambda m: f"{m['a']} must come {m['w']} {m['b']}", text)
    after = "after" in low or "once" in low or "when" in low
    if after and any(w in low for w in _NEXT_VERBS):
        text = _AFTER_THEN_VERB.sub(_after_then_verb, text)
    chained = any(w in low for w in ("then", "next", "after", "finally", ">", "\u2192"))
    if (
        chained and _GROUP_GATE.search(text) and _GROUP.search(text)
    ):  # a chain of single tasks is read as written
        text = _CHAIN.sub(_chain, text)
    return text
