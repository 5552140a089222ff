"""Orders shared by more tasks than their clause names, written out for each task.

- An order shared by more tasks than its clause names is written out for each: "task 4 must
  precede task 10, and so must task 7" reads "task 4 must precede task 10; task 7 must precede
  task 10", "neither task 8 nor task 9 may start before task 7" reads "task 8 and task 9 may
  not start before task 7", "task 5 first, then tasks 6 and 7" reads "task 5 before tasks 6
  and 7", and a second order joined by ", and" ("task 3 precedes tasks 4 and 5, and task 5
  precedes task 7") is a statement of its own.
- Prerequisites named after their task ("task 8 has two prerequisites: task 6 and task 7"),
  a second order that leaves out the verb of the first ("task 19 is preceded by task 18, and
  task 18 by task 17"), tasks free among themselves, then an order they share ("tasks 7 and 8
  in either order, but both before task 9"), and "those" or "both" before an order (the tasks
  of the list just named) are written out the same way.

:func:`read_shared_orders` does all of these; the other orders are in :mod:`nl2ltl.orders`.
"""

from __future__ import annotations

import re

from nl2ltl.orders import ORDER_IN_CLAUSE, TASK_LIST, TASKS, lower_first
from nl2ltl.ranges import ID_NOUNS, listed

__all__ = ["read_shared_orders"]

_TASK_NOUN = ID_NOUNS["task"]


#: "..., and so must task 7", "..., as does task 7": the order of the clause, for another task.
_SO_DOES = re.compile(
    rf"(?P<subject>{TASKS})(?P<rest>[^.;:!?]*?\b{ORDER_IN_CLAUSE}\b[^.;:!?]*?{TASKS}"
    r"(?:\s+(?:is|are|has\s+been|have\s+been)\s+(?:done|finished|complete|completed))?)"
    r"\s*[,;]?\s*(?:and\s+so|as|(?:and\s+)?(?:likewise\s+for|likewise|(?:the\s+)?same\s+(?:goes\s+"
    r"|holds\s+|applies\s+)?for))\s+"
    r"(?:(?:does|do|must|should|has\s+to|have\s+to|needs\s+to|need\s+to|is|are|has|have|can)\s+)?"
    rf"(?P<other>{TASKS})(?P<tail>\s*(?:too|as well)?)(?=\s*(?:[.;!?]|$))",
    re.IGNORECASE,
)
#: "Neither task 8 nor task 9 may start before task 7": both, with the negation after the verb.
_NEITHER = re.compile(
    rf"\bneither\s+(?P<a>{TASKS})\s+nor\s+(?P<b>{TASKS})\s+(?P<modal>may|can|must|should|shall"
    r"|is\s+to|are\s+to|is\s+allowed\s+to|are\s+allowed\s+to)\s+(?=(?:be\s+)?\w+\s+"
    r"(?:before|until|till|prior\s+to|ahead\s+of)\b)",
    re.IGNORECASE,
)
#: "Do task 5 first, then tasks 6 and 7": one task before a list of them (not a chain).
_FIRST_THEN_LIST = re.compile(
    rf"(?:\b(?:do|finish|complete|start\s+with)\s+)?(?P<a>{TASKS})\s+(?:(?:must|should|has\s+to"
    r"|needs\s+to)\s+)?(?:be\s+|is\s+)?(?:done\s+|completed\s+|finished\s+)?first\s*,\s*(?:and\s+)?"
    rf"then\s+(?:(?P<b>(?:{_TASK_NOUN})s\s+{TASK_LIST}|tasks\s+{TASK_LIST})(?=\s*(?:[.;!?]|$))"
    rf"|(?P<c>{TASKS}(?:\s*,?\s*(?:and|or)\s+{TASKS})*)\s+(?:in\s+any\s+order|in\s+either\s+order"
    r"|in\s+parallel|together|at\s+the\s+same\s+time)\b)",
    re.IGNORECASE,
)
#: "Task 20 first, and task 21 only after that": the first task before the second.
_FIRST_AFTER_THAT = re.compile(
    rf"(?P<a>{TASKS})\s+first\s*,\s*(?:and\s+)?(?:then\s+)?(?P<b>{TASKS})\s+(?:only\s+)?"
    r"(?:after\s+that|afterwards|after\s+it)\b",
    re.IGNORECASE,
)
#: ", and task 6 precedes task 7" (or ", task 6 precedes task 7") after an order: a second
#: order, a statement of its own.
_AND_ORDER = re.compile(
    rf"(?P<head>\b{ORDER_IN_CLAUSE}\s+{TASKS})(?:\s*,\s*(?:and\s+)?|\s+and\s+)(?=(?:{TASKS})\s+"
    r"(?:(?:must|should|has\s+to|needs\s+to|will)\s+)?"
    r"(?:(?:come|go|be\s+done|be\s+finished|be\s+completed)\s+)?(?:precedes?|follows?|before|after"
    r"|comes?\s+(?:before|after)|goes\s+(?:before|after)|waits?\s+(?:for|on)|depends?\s+on)\b)",
    re.IGNORECASE,
)


#: "those", "both", "they" before an order: the tasks of the list just named ("tasks 3, 4 and
#: 5, and those before task 6", "tasks 21 and 22 can run in parallel, but both must finish
#: before task 23").
_PLURAL_REF = re.compile(
    r"(?:(?<=^)|(?<=[,;:]\s)|(?<=\band\s)|(?<=\bbut\s)|(?<=\bthen\s)|(?<=\bso\s))"
    r"(?:those|these|they|both(?:\s+of\s+(?:them|those|these))?|all\s+of\s+(?:them|those|these)"
    r"|each\s+of\s+(?:them|those|these)|all\s+(?:two|three|four|five|\d)"
    r"(?:\s+of\s+(?:them|those|these))?)(?:\s+tasks)?\s+"
    r"(?=(?:(?:must|should|has\s+to|have\s+to|need\s+to|needs\s+to|will|can)\s+)?(?:(?:all|both)\s+)?"
    r"(?:(?:come|go|be\s+done|be\s+finished|be\s+completed|finish|complete|happen|run|start|begin"
    r"|wait)\s+)?(?:before|after|precede|follow|for|until)\b)",
    re.IGNORECASE,
)
_MANYTASKS = re.compile(
    rf"\b(?:{_TASK_NOUN})s\s+{TASK_LIST}|\b(?:{_TASK_NOUN})\s+#?\d+(?:\s*,?\s*(?:and|or)\s+"
    rf"(?:{_TASK_NOUN})\s+#?\d+)+|\bt-?\d+(?:\s*,?\s*(?:and|or)\s+t-?\d+)+",
    re.IGNORECASE,
)
#: "Task 8 has two prerequisites: task 6 and task 7", "the prerequisites for task 14 are tasks
#: 12 and 13", "task 28's prerequisite is task 27": the prerequisites before the task.
_PREREQUISITES = re.compile(
    rf"(?:(?P<b>{TASKS})\s+(?:has|have)\s+(?:\w+\s+)?(?:prerequisites?|dependenc(?:y|ies)"
    rf"|predecessors?)\s*[:,-]?\s*(?P<a>{TASKS})(?!'s|\s+(?:has|have)\s)"
    rf"|\bthe\s+(?:prerequisites?|dependenc(?:y|ies)|predecessors?)\s+(?:for|of)\s+(?P<d>{TASKS})"
    rf"\s+(?:are|is)\s*:?\s*(?P<c>{TASKS})(?!'s)"
    rf"|(?P<f>{TASKS})'s\s+(?:\w+\s+)?(?:prerequisites?|dependenc(?:y|ies)|predecessors?)\s+"
    rf"(?:are|is)\s*:?\s*(?P<e>{TASKS})(?!'s))",
    re.IGNORECASE,
)
_NUMBER = re.compile(r"\d+")
#: "Task 19 is preceded by task 18, and task 18 by task 17": a second order that leaves out
#: the words of the first ("gapping"), the words written in.
_GAPPED = re.compile(
    rf"(?P<a>{TASKS})(?P<verb>\s+[^\d.;:!?,]{{0,40}}?\b(?P<prep>by|before|after|for|on|ahead\s+of"
    rf"|prior\s+to|than))\s+(?P<b>{TASKS})(?P<sep>\s*,\s*(?:and\s+)?|\s+and\s+|\s*;\s*(?:and\s+)?)"
    rf"(?P<c>{TASKS})\s+(?P=prep)\s+(?P<d>{TASKS})(?=\s*(?:[.;!?,]|$))",
    re.IGNORECASE,
)
_PASSIVE_VERB = re.compile(r"\b(?P<w>preceded|followed)\s+by$", re.IGNORECASE)


def _gapped(m: re.Match[str]) -> str:
    if not re.search(ORDER_IN_CLAUSE, m["verb"], re.IGNORECASE):
        return m[0]
    c, d = lower_first(m["c"]), lower_first(m["d"])
    passive = _PASSIVE_VERB.search(m["verb"])
    if passive:  # "..., and task 18 by task 17": written actively (two passives in one
        word = "precedes" if passive["w"].lower() == "preceded" else "follows"  # sentence
        second = f"{d} {word} {c}"  # the tagger reads the first backwards)
    else:
        verb = re.sub(r"^\s+(?:(?:but|and|yet|also|then)\s+)+", " ", m["verb"], flags=re.I)
        second = f"{c}{verb} {d}"  # "... but before task 9, and task 3 before task 4"
    return f"{m['a']}{m['verb']} {m['b']}; {second}"


#: "..., start on task 11, and after that task 12": the chain goes on from the last task.
_AND_AFTER_THAT = re.compile(
    rf"(?P<b>{TASKS})\s*,\s*(?:and\s+)?(?:after\s+that|afterwards|after\s+this|thereafter)\s*,?\s+"
    rf"(?P<c>{TASKS})(?=\s*(?:[.;!?]|$))",
    re.IGNORECASE,
)
#: "cannot start any earlier than (the completion of) task 5": before it (a plain "earlier
#: than" the tagger reads as it is).
_EARLIER_THAN = re.compile(
    r"(?<!\bno )\b(?:any\s+(?:earlier|sooner)\s+than\s+(?:the\s+(?:completion|end|finish)\s+of\s+)?"
    r"|(?:earlier|sooner)\s+than\s+the\s+(?:completion|end|finish)\s+of\s+)",
    re.IGNORECASE,
)


#: "Tasks 7 and 8 in either order, but both before task 9": the tasks free among themselves,
#: then the order they share, read as that order of the list ("tasks 7 and 8 before task 9").
_FREE_THEN_SHARED = re.compile(
    rf"(?P<list>{TASKS})\s+(?:(?:can|may|could|are\s+allowed\s+to)\s+(?:be\s+done|be\s+run|run"
    r"|go|happen)\s+)?(?:in\s+(?:any|either|whatever)\s+order|in\s+parallel|at\s+the\s+same\s+time"
    r"|together|concurrently|simultaneously)\s*[,;]?\s*(?:but|and|though|however)?\s*,?\s*"
    r"(?:both(?:\s+of\s+them)?|all(?:\s+of\s+them)?|each(?:\s+of\s+them)?|they|those|these)\s+"
    r"(?=(?:(?:must|should|have\s+to|need\s+to|will)\s+)?(?:(?:all|both)\s+)?(?:(?:come|go"
    r"|be\s+done|be\s+finished|be\s+completed|finish|complete|happen|run|wait)\s+)?(?:before|after"
    r"|precede|follow|for|until)\b)",
    re.IGNORECASE,
)

#: "Tasks 5 and 6 in either order, then task 7": the tasks free among themselves, all before
#: the next step ("tasks 5 and 6 before task 7"); before a statement of its own ("...; after
#: both, ..."), the words that free them, which state no order.
_FREE_LIST = re.compile(
    rf"(?P<list>{TASKS})\s*,?\s+(?:(?:can|may|could)\s+(?:go|run|be\s+done)\s+)?(?:in\s+)?"
    r"(?:either|any|whatever|no\s+particular)\s+order\b\s*"
    r"(?:(?P<then>[,;]?\s*(?:and\s+)?then\b)|;\s*(?=\S))",
    re.IGNORECASE,
)


def _free_list(m: re.Match[str]) -> str:
    return f"{m['list']} before" if m["then"] else ""


def _plural_refs(text: str) -> str:
    """``text`` with "those", "both" ... before an order written as the tasks of the list just
    named in its sentence."""
    for _ in range(3):
        for m in _PLURAL_REF.finditer(text):
            start = max(text.rfind(c, 0, m.start()) for c in ".!?\n") + 1
            lists = list(_MANYTASKS.finditer(text, start, m.start()))
            if lists:
                words = lower_first(lists[-1][0])
                ids = re.findall(r"\d+", words)
                if words.startswith("task ") and len(ids) > 1:  # "task 1 and task 2": tasks 1 and 2
                    words = "tasks " + listed(ids)
                text = text[: m.start()] + words + " " + text[m.end() :]
                break
        else:
            break
    return text


def read_shared_orders(text: str) -> str:
    """``text`` with an order shared by more tasks than its clause names written out for each
    (see the module).

    >>> read_shared_orders("Task 4 must precede task 10, and so must task 7.")
    'Task 4 must precede task 10; task 7 must precede task 10.'
    >>> read_shared_orders("Neither task 8 nor task 9 may start before task 7.")
    'task 8 and task 9 may not start before task 7.'
    """
    low = text.lower()
    if "prerequisite" in low or "dependenc" in low or "predecessor" in low:
        text = _PREREQUISITES.sub(
            lambda m: (
                f"{m['a'] or m['c'] or m['e']} before {lower_first(m['b'] or m['d'] or m['f'])}"
            ),
            text,
        )
    if len(_NUMBER.findall(text)) >= 4:  # a gapped order names four tasks
        text = _GAPPED.sub(_gapped, text)
    if re.search(r"\b(?:those|these|they|both|all|each)\b", low):
        text = _FREE_THEN_SHARED.sub(lambda m: m["list"] + " ", text)
        text = _plural_refs(text)
    if " order" in low:
        text = _FREE_LIST.sub(_free_list, text)
    if "neither" in low:
        text = _NEITHER.sub(lambda m: f"{m['a']} and {lower_first(m['b'])} {m['modal']} not ", text)
    if "first" in low:
        text = _FIRST_THEN_LIST.sub(
            lambda m: f"{m['a']} before {lower_first(m['b'] or m['c'])}", text
        )
        text = _FIRST_AFTER_THAT.sub(lambda m: f"{m['a']} before {lower_first(m['b'])}", text)
    if " so " in low or " as " in low or "likewise" in low or "same " in low:
        text = _SO_DOES.sub(
            lambda m: f"{m['subject']}{m['rest']}; {lower_first(m['other'])}{m['rest']}", text
        )
    text = _AND_AFTER_THAT.sub(lambda m: f"{m['b']}; {lower_first(m['b'])} before {m['c']}", text)
    text = _EARLIER_THAN.sub("before ", text)
    if "," in low or " and " in low:
        ordered = re.search(ORDER_IN_CLAUSE, low) is not None
        text = _AND_ORDER.sub(lambda m: m["head"] + "; ", text) if ordered else text
    return text
