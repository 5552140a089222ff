"""Ranges and sets of ids in an operator's text ("robots 0 through 4", "every robot except 2"),
written out as lists.

Operators name runs of ids by their ends, and sets by what they leave out. The corpus generator
never does, so a tagger trained on it has no role for the ids in between or for the ids a set
leaves in: they are not in the text. Writing the range or set out as the list it stands for
("robots 0, 1, 2, 3 and 4") turns it into a construction the tagger knows, and the rest of the
translator is unchanged.

A range is written out only where it cannot be a quantity or a time (:func:`write_out_ranges`):

- a plural noun of robots, tasks, depots or nodes, then ``A to|through|thru|-|– B``
  ("robots 9 to 12", "jobs 40 through 45", "depots #1-#3"), or ``from A to B`` and ``between A
  and B`` ("robots from 3 to 5");
- or one prefix letter on both ends: ``R9-R12``, ``T40 to T45``;
- ``A < B``, at most :data:`MAX_RANGE` ids, and no unit after ``B`` ("tasks 3-4 hours" stays).

A set with an exception is written out as the ids it keeps (:func:`write_out_sets`):

- a list, then ``except``, ``but not``, ``other than``, ``apart from``, ``excluding`` ... and
  the ids it leaves out ("robots 0, 1, 2 and 3 except 2", "R1, R2 and R3, but not R2,");
- ``all``, ``every``, ``any`` or ``each`` and a noun of one kind, then such an exception ("every
  robot other than 2 and 6", "any depot except depot 1"): all ids of the kind in the
  environment, less the exception (without an environment, left as written);
- either of them with the exception later in its sentence, where the exception names its kind
  ("every robot must avoid depot 1, except robot 3").

A set is left as written where an exception names an id the set lacks, where nothing would be
left or more than :data:`MAX_RANGE` ids, after "no" or "not" ("no robot except 3 may enter"),
and in a sentence that grants a permission ("robot 4 may enter any depot except depot 1" bans
depot 1, which the tagger reads right as written).

>>> write_out_ranges("Robots 0 through 4 must avoid depot 2.")
'Robots 0, 1, 2, 3 and 4 must avoid depot 2.'
>>> write_out_ranges("T40-T42 in sequence; R3 to task 5 is fine.")
'T40, T41 and T42 in sequence; R3 to task 5 is fine.'
>>> env = Environment(num_agents=6, num_tasks=10, num_depots=3)
>>> write_out_sets("Every robot other than 2 and 4 must avoid depot 1.", env)
'Robots 0, 1, 3 and 5 must avoid depot 1.'
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from types import MappingProxyType

from nl2ltl.schema import Environment

__all__ = ["ID_NOUNS", "MAX_RANGE", "write_out_ranges", "write_out_sets"]

#: The longest range or set written out; a longer one is left as it is.
MAX_RANGE = 50

#: The nouns that head ids, per kind of id (regular expressions, singular and plural).
ID_NOUNS: Mapping[str, str] = MappingProxyType(
    {
        "robot": r"robots?|bots?|units?|vehicles?|agvs?|amrs?|agents?|carts?",
        "task": r"tasks?|jobs?|orders?|delivery points?|deliver(?:y|ies)|pick-?ups?",
        "depot": r"depots?|warehouses?|bases?|hubs?",
        "node": r"nodes?",
    }
)

_PLURALS = (
    r"robots|bots|units|vehicles|agvs|amrs|agents|carts"
    r"|tasks|jobs|orders|deliveries|delivery points|pick-?ups"
    r"|depots|warehouses|bases|hubs|nodes"
)
_TO = r"\s*(?:-|–|\bto\b|\bthrough\b|\bthru\b)\s*"
_UNIT = (
    r"(?!\s*(?::\d|%|(?:am|pm|h|hrs?|hours?|mins?|minutes?|s|secs?|seconds?|kg|m|km"
    r"|pallets?|boxes|crates|items|units|times|percent)\b))"
)
_NOUN_RANGE = re.compile(
    rf"\b(?P<noun>{_PLURALS})(?P<sep>\s+(?:number\s+|nos?\.\s*)?)"
    rf"(?:(?P<from>from|between)\s+)?(?P<hash>#?)(?P<a>\d+)"
    rf"(?(from)\s*(?:-|–|\bto\b|\bthrough\b|\bthru\b|\band\b)\s*|{_TO})#?(?P<b>\d+)\b{_UNIT}",
    re.IGNORECASE,
)
_LETTER_RANGE = re.compile(
    rf"\b(?P<letter>[rtd])(?P<dash>-?)(?P<a>\d+){_TO}(?P=letter)-?(?P<b>\d+)\b", re.IGNORECASE
)


#: The longest list written with commas ("robots 0, 1, 2 and 3"); a longer one is written with
#: "and" between each two ids, which the tagger reads as one list however long (with commas,
#: it reads a long run of tasks as a chain).
MAX_COMMA_LIST = 8


def _listed(items: list[str]) -> str:
    if len(items) > MAX_COMMA_LIST:
        return " and ".join(items)
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]


def _ids(m: re.Match[str]) -> range | None:
    a, b = int(m["a"]), int(m["b"])
    return range(a, b + 1) if a < b and b - a < MAX_RANGE else None


def _noun(m: re.Match[str]) -> str:
    ids = _ids(m)
    if ids is None:
        return m[0]
    return m["noun"] + m["sep"] + _listed([m["hash"] + str(i) for i in ids])


def _letter(m: re.Match[str]) -> str:
    ids = _ids(m)
    if ids is None:
        return m[0]
    return _listed([m["letter"] + m["dash"] + str(i) for i in ids])


def write_out_ranges(text: str) -> str:
    """``text`` with every range of ids written out as the list of its ids (see the module)."""
    return _LETTER_RANGE.sub(_letter, _NOUN_RANGE.sub(_noun, text))


# -- sets with an exception -----------------------------------------------------------------

_ANY_NOUN = "|".join(ID_NOUNS.values())
_LETTERS = {"r": "robot", "t": "task", "d": "depot"}
_SEP = r"(?:\s*,\s*(?:and\s+|or\s+)?|\s+(?:and|or|nor)\s+)"
_ID = r"(?<!\w)(?:[rtd]-?)?#?\d+\b"
#: A list of ids: after a noun ("robots 0, 1 and 3") or with prefix letters ("R0, R1 and R3").
_LIST = re.compile(
    rf"(?:\b(?P<noun>{_ANY_NOUN})\s+(?:number\s+|nos?\.\s*)?)?"
    rf"(?P<ids>{_ID}(?:{_SEP}(?:(?:{_ANY_NOUN})\s+)?{_ID})*)(?!\s*(?::\d|%))",
    re.IGNORECASE,
)
_EXCEPT = (
    r"except(?:\s+for)?|excepting|but\s+not|other\s+than|apart\s+from|aside\s+from|excluding"
    r"|save\s+for|barring|minus|with\s+the\s+exception\s+of|not\s+including"
    r"|leaving\s+out"
)
#: An exception: "except 2", ", but not robot 13,", "other than robots 2 and 6".
_EXCEPTION = re.compile(
    rf"(?P<lead>\s*,)?\s*\b(?P<word>{_EXCEPT}|but)\s+(?:the\s+)?"
    rf"(?P<list>(?:(?:{_ANY_NOUN})\s+(?:number\s+|nos?\.\s*)?)?{_ID}"
    rf"(?:{_SEP}(?:(?:{_ANY_NOUN})\s+)?{_ID})*)(?P<trail>\s*,)?",
    re.IGNORECASE,
)
_QUANTIFIED = re.compile(
    rf"\b(?P<q>all|every|any|each)(?:\s+(?:of\s+)?(?:the|our))?\s+(?:other\s+)?"
    rf"(?P<noun>{_ANY_NOUN})\b",
    re.IGNORECASE,
)
_NOT_BEFORE = re.compile(r"\b(?:no|not|nor|without|hardly|never)\s*$", re.IGNORECASE)
_PERMIT = re.compile(
    r"(?<!\bnot\s)(?<!n't\s)(?<!\bnever\s)"
    r"\b(?:may|can|could|allowed|permitted|free to|ok|okay|fine|cleared|welcome)\b"
    r"(?!'t|n't|\s+not\b|\s+never\b)",
    re.IGNORECASE,
)
_SENTENCE_END = re.compile(r"[.!?;\n]")


def _kind(noun: str) -> str:
    low = noun.lower()
    for kind, words in ID_NOUNS.items():
        if re.fullmatch(words, low):
            return kind
    raise ValueError(f"{noun!r} is not a noun of ids")


def _mentions(text: str) -> list[tuple[str | None, int]]:
    """The ``(kind, id)`` of each id of a written list, the kind None where nothing names it."""
    out: list[tuple[str | None, int]] = []
    kind: str | None = None
    for m in re.finditer(rf"\b(?P<noun>{_ANY_NOUN})\b|(?P<id>{_ID})", text, re.IGNORECASE):
        if m["noun"]:
            kind = _kind(m["noun"])
            continue
        s = m["id"].lower()
        if s[0] in _LETTERS:
            out.append((_LETTERS[s[0]], int(s.lstrip("rtd-#"))))
        else:
            out.append((kind, int(s.lstrip("#"))))
    return out


def _plural(noun: str) -> str:
    if noun.lower().endswith("s"):
        return noun
    if noun.lower().endswith("y"):
        return noun[:-1] + ("IES" if noun.isupper() else "ies")
    return noun + ("S" if noun.isupper() and len(noun) > 1 else "s")


def _permits(text: str, at: int) -> bool:
    """Whether the sentence around ``at`` grants a permission ("may", "can", "allowed")."""
    starts = [m.end() for m in _SENTENCE_END.finditer(text, 0, at)]
    end = _SENTENCE_END.search(text, at)
    sentence = text[starts[-1] if starts else 0 : end.start() if end else len(text)]
    return _PERMIT.search(sentence) is not None


def _kept(
    ids: list[int], kind: str | None, exception: re.Match[str], *, detached: bool = False
) -> list[int] | None:
    """The ids that an exception leaves of ``ids`` of ``kind``, or None where it does not fit:
    it names another kind (or none, when it stands apart from the set), an id the set lacks,
    or all of them."""
    out = set(ids)
    for k, n in _mentions(exception["list"]):
        if (k is None and detached) or (k is not None and kind is not None and k != kind):
            return None
        if n not in out:
            return None
        out.discard(n)
    kept = [n for n in ids if n in out]
    return kept if kept and len(kept) <= MAX_RANGE else None


def _list_text(m: re.Match[str], kept: list[int], head: str | None) -> str:
    """The list of ``kept`` ids written as the list ``m`` was: its noun or prefix letters."""
    first = m["ids"].lstrip()
    prefix = re.match(r"[rtdRTD]-?|#", first)
    p = prefix[0] if prefix else ""
    items = _listed([f"{p}{n}" for n in kept])
    return f"{head} {items}" if head else items


def _write_out_set(text: str, env: Environment | None) -> str | None:
    """``text`` with its first set that has an exception written out, or None if it has none."""
    for exc in _EXCEPTION.finditer(text):
        negated = _negated_set(text, exc, env)
        if negated is not None:
            start, written, end = negated
            return text[:start] + written + text[end:]
        if _permits(text, exc.start()):
            continue
        found = _listed_set(text, exc) or _quantified_set(text, exc, env)
        if found is not None:
            start, written = found
            # ", but not robot 13," goes with both its commas; "other than 2, must" keeps one
            tail = "" if exc["lead"] else exc["trail"] or ""
            return text[:start] + written + tail + text[exc.end() :]
    return None


_NONE_OF = re.compile(
    rf"\b(?:(?P<no>no)\s+(?:other\s+)?(?P<noun>{_ANY_NOUN})|(?P<nobody>nobody|no\s+one|none))\s*,?\s*$",
    re.IGNORECASE,
)
#: What follows "no robot except 3": a modal or "is allowed" (negated after it), or a verb in
#: the present ("goes", "enters"; "never" goes before it).
_NEGATABLE = re.compile(
    r"\s*(?:(?P<modal>may|can|could|shall|should|will|must|might|is|are)\b"
    r"(?=\s+(?:ever\s+)?(?:allowed|permitted|cleared|\w+)\b)"
    r"|(?P<verb>(?!is\b|was\b|has\b|does\b)[a-z]+[^s\W]s)\b)",
    re.IGNORECASE,
)


def _negated_set(
    text: str, exc: re.Match[str], env: Environment | None
) -> tuple[int, str, int] | None:
    """"No robot except 3 may enter depot 1" as "Robots 0, 1, 2, 4 ... may not enter depot 1":
    the start and end of what is rewritten, and what it becomes; None where the exception does
    not follow "no <noun>", "nobody" or "none", or no modal or verb in the present follows it
    ("no robot except 3 went there" is a report, left to be read as it is)."""
    if env is None:
        return None
    head = _NONE_OF.search(text, _sentence_start(text, exc.start()), exc.start())
    if head is None:
        return None
    kind = _kind(head["noun"]) if head["noun"] else _named_kind(exc)
    after = _NEGATABLE.match(text, exc.end())
    if kind is None or after is None:
        return None
    size = {
        "robot": env.num_agents,
        "task": env.num_tasks,
        "depot": env.num_depots,
        "node": env.num_nodes,
    }[kind]
    kept = _kept(list(range(size)), kind, exc)
    if kept is None:
        return None
    noun = _plural(head["noun"]) if head["noun"] else kind + "s"
    if text[head.start()].isupper():
        noun = noun[0].upper() + noun[1:]
    if after["modal"]:
        verb = f" {after['modal']} not"
    else:
        verb = f" never {after['verb']}"
    return head.start(), f"{noun} {_listed([str(n) for n in kept])}{verb}", after.end()


def _sentence_start(text: str, at: int) -> int:
    return max((m.end() for m in _SENTENCE_END.finditer(text, 0, at)), default=0)


def _named_kind(exc: re.Match[str]) -> str | None:
    """The one kind an exception names ("except robot 3", "but not R2"), or None."""
    kinds = {k for k, _ in _mentions(exc["list"])}
    return kinds.pop() if len(kinds) == 1 and None not in kinds else None


def _listed_set(text: str, exc: re.Match[str]) -> tuple[int, str] | None:
    """A list the exception leaves ids out of: right before it, or (if it names its kind) the
    last list of that kind earlier in its sentence."""
    if exc["word"].lower() == "but":
        return None  # "robots 1 and 2 but robot 3 must not": a contrast, not an exception
    lists = [
        m
        for m in _LIST.finditer(text, _sentence_start(text, exc.start()), exc.start())
        if m["noun"] or re.match(r"[rtd]", m["ids"], re.IGNORECASE)
    ]
    if not lists:
        return None
    last = lists[-1]
    kind = _named_kind(exc)
    # "R1-R4 out of D2, except R3": the exception goes with the robots, not the depot before it
    detached = text[last.end() : exc.start()].strip(" ,") != "" or (
        kind is not None and {k for k, _ in _mentions(last[0])} != {kind}
    )
    if detached:
        same = [m for m in lists if {k for k, _ in _mentions(m[0])} == {kind}]
        if kind is None or not same:
            return None
        last = same[-1]
    mentions = _mentions(last[0])
    kinds = {k for k, _ in mentions}
    if len(kinds) != 1 or None in kinds:
        return None
    kept = _kept([n for _, n in mentions], kinds.pop(), exc, detached=detached)
    if kept is None:
        return None
    head = _plural(last["noun"]) if last["noun"] else None
    return last.start(), _list_text(last, kept, head) + text[last.end() : exc.start()] * detached


def _quantified_set(
    text: str, exc: re.Match[str], env: Environment | None
) -> tuple[int, str] | None:
    """"every robot", "all depots" or "any task" before the exception, as the environment's ids."""
    if env is None:
        return None
    quantified = list(_QUANTIFIED.finditer(text, _sentence_start(text, exc.start()), exc.start()))
    if not quantified:
        return None
    q = quantified[-1]
    if _NOT_BEFORE.search(text, 0, q.start()):
        return None
    kind = _kind(q["noun"])
    between = text[q.end() : exc.start()]
    detached = between.strip(" ,") != ""
    if detached and (
        exc["word"].lower() == "but" or any(k in (kind, None) for k, _ in _mentions(between))
    ):
        return None  # "every robot but ...", or an id of the kind between: which set is meant?
    size = {
        "robot": env.num_agents,
        "task": env.num_tasks,
        "depot": env.num_depots,
        "node": env.num_nodes,
    }[kind]
    kept = _kept(list(range(size)), kind, exc, detached=detached)
    if kept is None:
        return None
    noun = _plural(q["noun"])
    if q["q"][0].isupper():
        noun = noun[0].upper() + noun[1:]
    return q.start(), f"{noun} {_listed([str(n) for n in kept])}" + between * detached


def write_out_sets(text: str, env: Environment | None = None) -> str:
    """``text`` with every set that has an exception written out as the ids it keeps (see the
    module); ``env`` gives the ids of "every robot", "all tasks", "any depot".

    >>> write_out_sets("Robots 10, 11, 12 and 13, but not robot 11, must avoid T4.")
    'Robots 10, 12 and 13 must avoid T4.'
    """
    for _ in range(text.count(" ") + 1):  # each round writes out one set
        out = _write_out_set(text, env)
        if out is None:
            return text
        text = out
    return text
