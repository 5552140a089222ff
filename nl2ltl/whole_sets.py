"""Sets over a whole kind, with no exception, written out as the environment's ids of that kind:
"all robots", "no robot may", "every robot from 5 onwards", "the whole fleet".

:func:`write_out_whole_sets` is the last step of :func:`nl2ltl.sets.write_out_sets`: "all robots
must avoid depot 1", "robot 3 must stay out of every depot" and "both depots" (in an
environment with two) name every id of their kind (robots and depots only); "no robot may enter
depot 2" and "none of the robots must ..." are the ban on each of them, the modal negated; "every
robot from 5 onwards" and "robots 10 and up" run to the last id of their kind; "the whole fleet"
is "all robots" (:data:`WHOLE_FLEET`, which :mod:`nl2ltl.sets` rewrites first). A set is left as
written without an environment, in a sentence that grants a permission, after a negation ("not
all robots"), in a clause with no word of a rule ("...; all robots recalled and re-released"),
before a second negation ("no robot may not ...") and past :data:`~nl2ltl.ranges.MAX_RANGE` ids.

This module also holds the words of sets that :mod:`nl2ltl.sets` reads too: a noun's kind
(:func:`kind_of`) and plural (:func:`plural_of`), the environment's count of a kind
(:func:`size_of`), what follows a negated set (:data:`NEGATABLE`), a negation before a set
(:data:`NOT_BEFORE`) and a sentence's end (:data:`SENTENCE_END`).

>>> env = Environment(num_agents=4, num_tasks=10, num_depots=3)
>>> write_out_whole_sets("All robots must avoid depot 1.", env)
'Robots 0, 1, 2 and 3 must avoid depot 1.'
>>> write_out_whole_sets("No robot may enter depot 2.", env)
'Robots 0, 1, 2 and 3 may not enter depot 2.'
>>> write_out_whole_sets("Every robot from 2 onwards must avoid depot 1.", env)
'Robots 2 and 3 must avoid depot 1.'
"""

from __future__ import annotations

import re

from nl2ltl.ranges import ID_NOUNS, MAX_RANGE, listed
from nl2ltl.schema import Environment
from nl2ltl.set_forms import permits

__all__ = [
    "NEGATABLE",
    "NOT_BEFORE",
    "SENTENCE_END",
    "WHOLE_FLEET",
    "kind_of",
    "plural_of",
    "size_of",
    "write_out_whole_sets",
]


NOT_BEFORE = re.compile(r"\b(?:no|not|nor|without|hardly|never)\s*$", re.IGNORECASE)
SENTENCE_END = re.compile(r"[.!?;\n]")


def kind_of(noun: str) -> str:
    low = noun.lower()
    for kind, words in ID_NOUNS.items():
        if re.fullmatch(words, low):
            return kind
    raise ValueError(f"{noun!r} is not a noun of ids")


def plural_of(noun: str) -> str:
    if noun.lower().endswith("s"):
        return noun
    if noun.lower().endswith("y"):
        return noun[:-1] + ("IES" if noun.isupper() else "ies")
    return noun + ("S" if noun.isupper() and len(noun) > 1 else "s")


def size_of(env: Environment, kind: str) -> int:
    """How many ids of ``kind`` the environment has."""
    return {
        "robot": env.num_agents,
        "task": env.num_tasks,
        "depot": env.num_depots,
        "node": env.num_nodes,
    }[kind]


#: What follows "no robot except 3": a modal or "is" (negated after it), or a verb in the
#: present ("goes", "enters"; "never" goes before it). A verb in the past ("went", "has
#: entered") is a report, left as written.
NEGATABLE = re.compile(
    r"\s*(?:(?P<modal>may|can|could|shall|should|will|must|might|is|are)\b(?=\s+\w)"
    r"|(?P<verb>(?!is\b|was\b|has\b|does\b)[a-z]+[^s\W]s)\b)",
    re.IGNORECASE,
)


#: "all robots", "every robot", "each of the robots", "any depot": every id of a kind (robots
#: and depots only: "all tasks" is rarely a rule's set of places).
_WHOLE_SET = re.compile(
    r"\b(?P<q>all|every|each|any|both)(?:\s+(?:of\s+)?(?:the|our))?\s+(?:single\s+)?"
    r"(?P<noun>robots?|bots?|units?|vehicles?|agvs?|amrs?|agents?|depots?|warehouses?|hubs?)\b"
    r"(?!\s*(?:#?\d|-|,\s*(?:except|but|other|apart|aside|excluding|save)"
    r"|(?:from|numbered|above|over|below|under|with|that|which|who)\b))",
    re.IGNORECASE,
)
#: "the whole fleet": every robot.
WHOLE_FLEET = re.compile(
    r"\b(?:the\s+(?:whole|entire|full)\s+fleet|all\s+(?:of\s+)?the\s+fleet"
    r"|the\s+fleet\s+as\s+a\s+whole)\b",
    re.IGNORECASE,
)
#: "no robot may ...", "none of the robots must ...": a negated set over a whole kind, as the
#: subject of its sentence.
_NO_WHOLE = re.compile(
    r"(?:^|(?<=[.!?;:\n])\s*|(?<=,)\s*(?=so\b))"
    r"(?:(?:and|also|so|but|oh|ok|okay|plus|finally|then|remember|going forward|from now on"
    r"|effective immediately|until further notice|as of (?:now|today)|from today|starting (?:now"
    r"|today)|please)\s*,?\s+)*"
    r"(?P<head>no\s+(?:single\s+)?(?P<noun>robots?|bots?|units?|vehicles?|agvs?|amrs?|agents?)"
    r"|none\s+of\s+the\s+(?P<noun2>robots|bots|units|vehicles|agvs|amrs|agents))\b(?!\s*#?\d)"
    r"(?:\s+at\s+all\b)?",
    re.IGNORECASE,
)


def write_out_whole_sets(text: str, env: Environment | None) -> str:
    """``text`` with each set over a whole kind and no exception ("all robots must avoid depot
    1", "no robot may enter depot 2", "robot 3 must stay out of every depot") written out as
    the environment's ids of that kind; left as written without an environment, in a sentence
    that grants a permission, after a negation ("not all robots") or past :data:`MAX_RANGE`."""
    if env is None:
        return text
    for _ in range(8):
        out = _write_out_whole_set(text, env)
        if out is None:
            return text
        text = out
    return text


#: "every robot from 5 onwards", "robots 10 and up": the ids of a kind from one on.
_OPEN_RANGE = re.compile(
    r"\b(?:(?:all|every|each|any)\s+)?(?P<noun>robots?|bots?|units?|vehicles?|agvs?|amrs?|agents?"
    r"|depots?|warehouses?|hubs?)\s+(?:from\s+|numbered\s+)?#?(?P<a>\d+)\s*(?:(?:onwards?|and\s+up"
    r"|and\s+above|and\s+higher|or\s+higher|or\s+above|upwards?|and\s+over|and\s+beyond)\b"
    r"|\+(?!\s*\d))",
    re.IGNORECASE,
)


#: The words without which none of the whole-set patterns can match (a cheap test first).
_WHOLE_HINT = re.compile(
    r"\b(?:all|every|each|any|both|no|none|onwards?|up|above|higher|upwards?|over|beyond)\b|\d\+",
    re.I,
)


def _write_out_whole_set(text: str, env: Environment) -> str | None:
    if not _WHOLE_HINT.search(text):
        return None
    for m in _OPEN_RANGE.finditer(text):
        kind = kind_of(m["noun"])
        n, a = size_of(env, kind), int(m["a"])
        if not a < n or n - a > MAX_RANGE:
            continue
        plural = plural_of(m["noun"])
        if text[m.start()].isupper():
            plural = plural[0].upper() + plural[1:]
        return (
            text[: m.start()]
            + f"{plural} {listed([str(i) for i in range(a, n)])}"
            + text[m.end() :]
        )
    for m in _NO_WHOLE.finditer(text):
        noun = m["noun"] or m["noun2"]
        after = NEGATABLE.match(text, m.end())
        if after is None or _negative_beyond(text, after.end()):
            continue  # "no robot may not ...", "no robot needs to avoid ...": not a plain ban
        kind = kind_of(noun)
        n = size_of(env, kind)
        if not 0 < n <= MAX_RANGE:
            continue
        plural = plural_of(noun)
        if text[m.start("head")].isupper():
            plural = plural[0].upper() + plural[1:]
        modal = {"is": "are"}.get(after["modal"] or "", after["modal"])
        verb = f" {modal} not" if modal else f" never {after['verb']}"
        written = f"{plural} {listed([str(i) for i in range(n)])}{verb}"
        return text[: m.start("head")] + written + text[after.end() :]
    for m in _WHOLE_SET.finditer(text):
        if NOT_BEFORE.search(text, 0, m.start()) or permits(text, m.start()):
            continue
        if not _RULE_IN_CLAUSE.search(_clause_at(text, m.start())):
            continue  # "...; all robots recalled and re-released": no rule's set
        kind = kind_of(m["noun"])
        n = size_of(env, kind)
        if not 0 < n <= MAX_RANGE or (m["q"].lower() == "both" and n != 2):
            continue  # "both depots": the two of an environment that has two
        plural = plural_of(m["noun"])
        if text[m.start()].isupper():
            plural = plural[0].upper() + plural[1:]
        return (
            text[: m.start()] + f"{plural} {listed([str(i) for i in range(n)])}" + text[m.end() :]
        )
    return None


#: The words of a rule or of a correction in the clause of a set ("all robots must avoid ...",
#: "... closed to all robots", "make that all robots"): without one, the set names nobody's
#: rule.
_RULE_IN_CLAUSE = re.compile(
    r"\b(?:must|may|might|can|cannot|could|should|shall|will|need|needs|has|have|is|are|not|never"
    r"|no|avoid\w*|stay\w*|keep\w*|banned|barred|forbidden|prohibited|restricted|closed|off|out"
    r"|away|clear|allowed|permitted|before|after|until|precedes?|follows?|waits?|enter|visit|use"
    r"|go|make|meant|mean|instead|actually|sorry|correction|include|add|extend|widen|apply"
    r"|applies|same|too|also|as well|either|both|except|but)\b|n't|->|\u2192",
    re.IGNORECASE,
)


def _clause_at(text: str, at: int) -> str:
    """The clause of ``text`` around ``at``: from the last ``.;!?`` before it to the next."""
    start = max(text.rfind(c, 0, at) for c in ".;!?\n") + 1
    end = SENTENCE_END.search(text, at)
    return text[start : end.start() if end else len(text)]


def _negative_beyond(text: str, at: int) -> bool:
    """Whether the rest of the sentence from ``at`` is itself negative or a ban, so that "no
    robot" before it does not make a plain ban of it."""
    end = SENTENCE_END.search(text, at)
    rest = text[at : end.start() if end else len(text)]
    return (
        re.search(
            r"\b(?:not|never|avoid\w*|stay\w*|keep\w*|out|away|banned|barred)\b|n't",
            rest,
            re.IGNORECASE,
        )
        is not None
    )
