"""Words of an order the tagger does not know, and orders written around their tasks, rewritten
as the plain orders it reads (a step of :mod:`nl2ltl.normalise`, before :mod:`nl2ltl.orders`).

- Verbs of an order, in any number and after a modal: "task 1 unblocks task 2", "tasks 14 and
  15 feed into task 20", "task 8 blocks task 9" (task 9 waits for it), "task 3 must unlock task
  4" read "... precede(s) ..."; "task 7 is a blocker for task 8" reads "task 7 must be done
  before task 8", "task 4 is downstream of task 3" reads "task 4 comes after task 3", "tasks 2
  and 4 are upstream of task 10" reads "tasks 2 and 4 must be done before task 10", and so does
  "has priority over" ("task 2 has priority over task 3"); "task 10 is a hard predecessor of
  task 11 and of task 12" reads "task 10 before task 11 and task 12", "task 9 is the successor
  of task 8" reads "task 9 after task 8".
- Their passives, which the tagger reads backwards: "task 27 is unlocked by task 26", "task 9
  must be enabled by task 8" read "... follows ...", "... must follow ...".
- Pairs in their places: "tasks 3 and 4 precede tasks 5 and 6 respectively" reads "task 3
  precede task 5; task 4 precede task 6", "robots 1 and 2 must avoid depots 1 and 2
  respectively" reads "robot 1 must avoid depot 1; robot 2 must avoid depot 2".
- A task between two others: "task 6 goes between task 5 and task 7" reads "task 6 comes after
  task 5; task 6 comes before task 7".
- A step of a chain that holds several tasks: "first task 20, then 21 and 22 in parallel, then
  23" reads "task 20 before tasks 21 and 22; tasks 21 and 22 before task 23" (no order between
  21 and 22).
- An order with its condition first and a comma: "after task 3, task 4" reads "task 3 before
  task 4", "before task 9, task 8" reads "task 8 before task 9".
- A bare number after an ordering word, in a sentence that names tasks and no other kind of id:
  "task 2 needs to happen after 1 and before 3" reads "... after task 1 and before task 3".

>>> read_order_words("Tasks 14 and 15 feed into task 20.")
'Tasks 14 and 15 precede task 20.'
>>> read_order_words("Task 6 goes between task 5 and task 7.")
'Task 6 comes after task 5; task 6 comes before task 7.'
"""

from __future__ import annotations

import re

from nl2ltl.mentions import mentions
from nl2ltl.orders import ORDER_IN_CLAUSE, TASKS
from nl2ltl.ranges import ID_NOUNS

__all__ = ["read_order_words"]

_TASK_NOUN = ID_NOUNS["task"]
_ANY_NOUN = "|".join(ID_NOUNS.values())
#: The head of one task: "task ", "job #", "T".
_ONE = rf"(?:\b(?:{_TASK_NOUN})\s+#?|\bt-?)"
_BEFORE_ID = rf"(?=\s+(?:(?:{_TASK_NOUN})\s*#?|t-?)\d)"

_PRECEDES_VERB = re.compile(
    rf"(?P<a>{TASKS}|\b(?:which|that)(?:\s*,?\s*in\s+turn\b\s*,?)?"
    r"|\b(?:both|all(?:\s+(?:two|three|four|five|six))?)\s+of\s+(?:those|these|them))"
    r"(?P<modal>\s+(?:(?:must|should"
    r"|will|has\s+to|have\s+to|needs?\s+to|is\s+to|are\s+to|can|may|shall)\s+)?(?:(?:also|still"
    r"|first|always|both|all)\s+)?)"
    r"(?P<verb>(?:un)?block(?P<s1>s)?|unlock(?P<s2>s)?|free(?P<s3>s)?\s+up|open(?P<s4>s)?\s+up"
    r"|clear(?P<s5>s)?\s+the\s+way\s+for|feed(?P<s6>s)?(?:\s+into)?|lead(?P<s7>s)?\s+(?:in|on\s+)?to"
    r"|gate(?P<s8>s)?|kick(?P<s9>s)?\s+off|trigger(?P<s10>s)?|fan(?P<s11>s)?\s+out\s+(?:in)?to)"
    r"(?:\s+(?:both|all\s+of|each\s+of))?" + _BEFORE_ID,
    re.IGNORECASE,
)
_PASSIVE_ORDER = re.compile(
    r"\b(?P<aux>(?:(?:must|should|will|can|may|shall|has\s+to|have\s+to|needs?\s+to|is\s+to"
    r"|are\s+to)\s+(?:only\s+)?be)|is|are|gets|get)\s+(?:only\s+)?"
    r"(?:unlocked|unblocked|enabled|freed\s+up|opened\s+up|released|triggered|fed|cleared)\s+by"
    + _BEFORE_ID,
    re.IGNORECASE,
)
#: Words one of which :data:`_PRECEDES_VERB` or :data:`_PASSIVE_ORDER` needs.
_VERB_HINTS = (
    "block", "lock", "free", "open", "clear", "feed", "fed", "lead", "gate", "enabl", "releas",
    "trigger", "kick", "fan",
)  # fmt: skip
_BLOCKER = re.compile(
    r"\b(?:is|are)\s+(?:a\s+|the\s+)?(?:blockers?|blocking)\s+(?:for|of|to)" + _BEFORE_ID,
    re.IGNORECASE,
)
_DOWNSTREAM = re.compile(
    r"\b(?:is|are)\s+(?:all\s+|both\s+)?downstream\s+(?:of|from)" + _BEFORE_ID, re.IGNORECASE
)
_PRIORITY = re.compile(
    r"\b(?:has|have|takes?|gets?|is\s+given|are\s+given)\s+(?:priority|precedence)\s+(?:over|to)"
    + _BEFORE_ID,
    re.IGNORECASE,
)
_UPSTREAM = re.compile(
    r"\b(?:is|are)\s+(?:all\s+|both\s+)?upstream\s+(?:of|from)" + _BEFORE_ID, re.IGNORECASE
)
#: "task 10 is a hard predecessor of task 11 and of task 12", "task 9 is the successor of task
#: 8": the order it names (the tagger turned the first round).
_ROLE_OF = re.compile(
    rf"(?P<a>{TASKS})\s+(?:is|are)\s+(?:a|an|the)\s+(?:(?:hard|strict|direct|required|mandatory"
    r"|necessary|firm|immediate)\s+)?(?P<w>predecessor|successor)s?\s+"
    rf"(?:of|for|to)\s+(?P<b>{TASKS}(?:\s*,?\s*(?:and|or)\s+(?:(?:of|for|to)\s+)?{TASKS})*)",
    re.IGNORECASE,
)
_RESPECTIVELY = re.compile(
    rf"\b(?P<n1>{_ANY_NOUN})\s+#?(?P<a>\d+)\s*,?\s*and\s+(?:(?:{_ANY_NOUN})\s+)?#?(?P<b>\d+)"
    rf"(?P<verb>\s+[^\d.;!?]{{1,40}}?)\b(?P<n2>{_ANY_NOUN})\s+#?(?P<c>\d+)\s*,?\s*and\s+"
    rf"(?:(?:{_ANY_NOUN})\s+)?#?(?P<d>\d+)\s*,?\s*respectively\b",
    re.IGNORECASE,
)
_BETWEEN = re.compile(
    rf"(?P<x>{_ONE}\d+)\s+(?:(?:must|should|has\s+to|needs\s+to|will)\s+)?(?:goes|go|comes|come"
    r"|sits|sit|fits|fit|runs|run|happens|happen|is|be|is\s+done|be\s+done|is\s+scheduled"
    rf"|be\s+scheduled|slots\s+in|slot\s+in)\s+(?:in\s+)?between\s+(?P<a>{_ONE}\d+)\s+and\s+"
    rf"(?P<b>{_ONE}\d+)\b",
    re.IGNORECASE,
)
_STEP = rf"(?:(?:{_ONE})?\d+)"
_GROUP = rf"(?:(?:{_TASK_NOUN})\s+)?#?\d+(?:\s*,\s*(?:{_ONE})?\d+)*\s*,?\s+and\s+(?:{_ONE})?\d+"
_PARALLEL_STEP = re.compile(
    rf"(?P<a>{_STEP})(?:\s+(?:goes|comes|is\s+done|runs)\s+first)?\s*,\s*(?:and\s+)?then\s+"
    rf"(?P<g>{_GROUP})\s+(?:in\s+parallel|together"
    r"|at\s+the\s+same\s+time|simultaneously|in\s+any\s+order|in\s+either\s+order)\s*,\s*"
    rf"(?:and\s+)?(?:then|finally|and\s+then|after\s+that)\s+(?P<c>{_STEP})\b",
    re.IGNORECASE,
)
_COMMA_INVERTED = re.compile(
    rf"(?:^|(?<=[.;:!?]\s)|(?<=[,;]\s)|(?<=\band\s))(?P<word>before|after)\s+(?P<a>{TASKS})\s*,\s+"
    rf"(?P<b>{TASKS})(?=\s*(?:[.;!?]|$))",
    re.IGNORECASE,
)
#: A bare number after an ordering word ("after 1", "before 3 starts"), not a time or a count.
_BARE_AFTER_ORDER = re.compile(
    r"\b(?P<w>before|after|precede|precedes|follow|follows|(?<!\bother )than|until|till|of|for|on) "
    r"(?P<n>\d+)\b(?!\s*(?:[:.]\d|%|am\b|pm\b|h\b|hours?\b|hrs?\b|min|days?\b|o'?clock))"
    rf"(?!\s+(?:{_ANY_NOUN}|pallets?|boxes|crates|items|people|others|more|times|percent)\b)",
    re.IGNORECASE,
)
_SENTENCE_END = re.compile(r"([.;!?\n]+)")


def _role_of(m: re.Match[str]) -> str:
    rest = re.sub(r"\b(and|or)\s+(?:of|for|to)\s+", r"\1 ", m["b"], flags=re.IGNORECASE)
    side = "after" if m["w"].lower() == "successor" else "before"
    return f"{m['a']} {side} {rest}"


def _precedes(m: re.Match[str]) -> str:
    third = any(m[f"s{k}"] for k in range(1, 12)) and not m["modal"].strip()
    return f"{m['a']}{m['modal']}{'precedes' if third else 'precede'}"


def _follows(m: re.Match[str]) -> str:
    aux = m["aux"].lower()
    if aux in ("is", "gets"):
        return "follows"
    if aux in ("are", "get"):
        return "follow"
    return m["aux"][: -len("be")].rstrip() + " follow"


def _singular(noun: str) -> str:
    low = noun.lower()
    if low.endswith("ies"):
        return noun[:-3] + "y"
    return noun[:-1] if low.endswith("s") and not low.endswith("ss") else noun


def _respectively(m: re.Match[str]) -> str:
    n1, n2, verb = _singular(m["n1"]), _singular(m["n2"]), m["verb"]
    if n1.lower() in ("task", "job") and not re.search(ORDER_IN_CLAUSE, verb, re.IGNORECASE):
        return m[0]
    second = n1[0].lower() + n1[1:]
    return f"{n1} {m['a']}{verb}{n2} {m['c']}; {second} {m['b']}{verb}{n2} {m['d']}"


def _between(m: re.Match[str]) -> str:
    x = m["x"]
    again = x[0].lower() + x[1:] if x[:1].isupper() and not x[1:2].isdigit() else x
    return f"{x} comes after {m['a']}; {again} comes before {m['b']}"


def _tasks(words: str) -> str:
    """The numbers of ``words`` as a mention of tasks: "task 5", "tasks 21 and 22"."""
    ids = re.findall(r"\d+", words)
    if len(ids) == 1:
        return f"task {ids[0]}"
    return "tasks " + ", ".join(ids[:-1]) + " and " + ids[-1]


def _parallel(m: re.Match[str]) -> str:
    a, g, c = _tasks(m["a"]), _tasks(m["g"]), _tasks(m["c"])
    return f"{a} before {g}; {g} before {c}"


def _inverted(m: re.Match[str]) -> str:
    a, b = m["a"], m["b"]
    return f"{b} before {a}" if m["word"].lower() == "before" else f"{a} before {b}"


def _bare_ids(text: str) -> str:
    """``text`` with a bare number after an ordering word written as a task, sentence by
    sentence, where the sentence names tasks and no other kind of id."""
    pieces = _SENTENCE_END.split(text)  # sentences at even places, their ends between
    for k in range(0, len(pieces), 2):
        sentence = pieces[k]
        if {x.kind for x in mentions(sentence)} == {"task"}:
            pieces[k] = _BARE_AFTER_ORDER.sub(lambda b: f"{b['w']} task {b['n']}", sentence)
    return "".join(pieces)


def read_order_words(text: str) -> str:
    """``text`` with the words and shapes of orders of the module written as plain orders."""
    low = text.lower()
    if re.search(r"\b(?:before|after|precede|follow|than|until|till|of|for|on) \d", low):
        text = _bare_ids(text)
    if any(w in low for w in _VERB_HINTS):
        text = _PASSIVE_ORDER.sub(_follows, _PRECEDES_VERB.sub(_precedes, text))
    if "cessor" in low:
        text = _ROLE_OF.sub(_role_of, text)
    if "blocker" in low or "blocking" in low:
        text = _BLOCKER.sub("must be done before", text)
    if "downstream" in low:
        text = _DOWNSTREAM.sub("comes after", text)
    if "upstream" in low:
        text = _UPSTREAM.sub("must be done before", text)
    if "priority" in low or "precedence" in low:
        text = _PRIORITY.sub("must be done before", text)
    if "respectively" in low:
        text = _RESPECTIVELY.sub(_respectively, text)
    if "between" in low:
        text = _BETWEEN.sub(_between, text)
    if "then" in low:
        text = _PARALLEL_STEP.sub(_parallel, text)
    if "before" in low or "after" in low:
        text = _COMMA_INVERTED.sub(_inverted, text)
    if " of th" in low:
        text = _OF_THOSE.sub(lambda m: _those_tasks(text, m), text)
    return text


#: "... tasks 8, 9 and 10, and task 17 waits for all three of those": the tasks the words stand
#: for are the list just before them in the sentence.
_OF_THOSE = re.compile(
    r"\b(?P<verb>waits?\s+for|must\s+wait\s+for|comes?\s+after|follows?|needs?)\s+"
    r"(?P<those>(?:both|all(?:\s+(?:two|three|four|five|six))?)\s+of\s+(?:those|these|them))\b",
    re.IGNORECASE,
)


def _those_tasks(text: str, m: re.Match[str]) -> str:
    """The words of ``m`` with "all three of those" written as the last list of tasks before it
    in its sentence; as they are where there is none."""
    start = max(text.rfind(end, 0, m.start()) for end in (".", ";", "!", "?")) + 1
    lists = [x for x in mentions(text[start : m.start()]) if x.kind == "task" and len(x.ids) > 1]
    if not lists:
        return m[0]
    ids = [str(i) for i in lists[-1].ids]
    return f"{m['verb']} tasks {', '.join(ids[:-1])} and {ids[-1]}"
