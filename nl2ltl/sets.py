"""Sets of ids named by what they leave out ("every robot except 2", "robots 0 to 5 but not
3"), written out as the lists of the ids they keep.

The corpus generator never names a set by its exceptions, so a tagger trained on it reads the
ids of the exception as the ids of the rule: "all robots other than 2 must avoid depot 1" would
ban robot 2, the one robot it spares. Writing the set out as the ids it keeps ("robots 0, 1, 3,
4 and 5") turns it into a list the tagger knows. A set is written out (:func:`write_out_sets`):

- a list, then ``except``, ``but not``, ``other than``, ``apart from``, ``excluding`` ... and
  the ids it leaves out ("robots 0, 1, 2 and 3 except 2", "R1, R2 and R3, but not R2,");
- ``all``, ``every``, ``any`` or ``each`` and a noun of one kind, or a bare plural noun ("the
  robots other than 4"), or ``everyone`` or ``all`` where the exception names its kind, then
  such an exception ("every robot other than 2 and 6", "any depot except depot 1"): all ids of
  the kind in the environment, less the exception (without an environment, left as written);
- either of them with the exception later in its sentence, where the exception names its kind
  ("every robot must avoid depot 1, except robot 3");
- ``no robot``, ``nobody`` or ``none`` with an exception, then a modal or a verb in the
  present: the others, with the modal negated ("no robot except 3 may enter depot 1" reads
  "robots 0, 1, 2, 4 ... may not enter depot 1"; "no robot may enter depot 1 except robot 3"
  too).

A set is left as written where an exception names an id the set lacks, where nothing would be
left or more than :data:`~nl2ltl.ranges.MAX_RANGE` ids, after "not" or "without", and in a
sentence that grants a permission ("robot 4 may enter any depot except depot 1" bans depot 1,
which the tagger reads right as written). Where such a set is named by a noun right before its
exception ("those robots except 4", "two robots other than robot 4", or "every robot except 4"
without the environment's sizes), the exception is taken out: the tagger then finds no robot
where read as written it would make a rule of the one robot the set spares.

Last, a set over a whole kind with no exception ("all robots must avoid depot 1", "no robot may
enter depot 2", "every robot from 5 onwards") is written out as the environment's ids of that
kind (:mod:`nl2ltl.whole_sets`).

>>> env = Environment(num_agents=6, num_tasks=10, num_depots=3)
>>> write_out_sets("Every robot other than 2 and 4 must avoid depot 1.", env)
'Robots 0, 1, 3 and 5 must avoid depot 1.'
>>> write_out_sets("No robot except 3 may enter depot 1.", env)
'Robots 0, 1, 2, 4 and 5 may not enter depot 1.'
"""

from __future__ import annotations

import re

from nl2ltl.ranges import ID_NOUNS, MAX_RANGE, listed
from nl2ltl.schema import Environment
from nl2ltl.set_forms import permits, rewrite_set_forms
from nl2ltl.whole_sets import (
    NEGATABLE,
    NOT_BEFORE,
    SENTENCE_END,
    WHOLE_FLEET,
    kind_of,
    plural_of,
    size_of,
    write_out_whole_sets,
)

__all__ = ["write_out_sets"]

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
    rf"(?P<list>(?:{_ANY_NOUN})\s+(?:number\s+|nos?\.\s*)?{_ID}"
    rf"(?:{_SEP}(?:(?:{_ANY_NOUN})\s+)?{_ID})*"
    # bare ids take no noun later ("but not 5, and robots 8 to 10 ...")
    rf"|{_ID}(?:{_SEP}{_ID})*)(?P<trail>\s*,)?",
    re.IGNORECASE,
)
#: A quantified noun ("every robot", "any depot"); "in any order" names no set of orders.
_QUANTIFIED = re.compile(
    rf"\b(?P<q>all|every|any|each)(?:\s+(?:of\s+)?(?:the|our))?\s+(?:other\s+)?"
    rf"(?P<noun>{_ANY_NOUN})\b(?<!\bin any order)(?<!\bin every order)(?<!\bin each order)",
    re.IGNORECASE,
)


def _mentions(text: str) -> list[tuple[str | None, int]]:
    """The ``(kind, id)`` of each id of a written list, the kind None where nothing names it."""
    out: list[tuple[str | None, int]] = []
    kind: str | None = None
    for m in re.finditer(rf"\b(?P<noun>{_ANY_NOUN})\b|(?P<id>{_ID})", text, re.IGNORECASE):
        if m["noun"]:
            kind = kind_of(m["noun"])
            continue
        s = m["id"].lower()
        if s[0] in _LETTERS:
            out.append((_LETTERS[s[0]], int(s.lstrip("rtd-#"))))
        else:
            out.append((kind, int(s.lstrip("#"))))
    return out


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
    items = listed([f"{p}{n}" for n in kept])
    return f"{head} {items}" if head else items


def _write_out_set(text: str, env: Environment | None) -> str | None:
    """``text`` with its first set that has an exception written out, or None if it has none."""
    for exc in _EXCEPTION.finditer(text):
        negated = _negated_set(text, exc, env)
        if negated is not None:
            start, written, end = negated
            return text[:start] + written + text[end:]
        if permits(text, exc.start()):
            continue
        found = _listed_set(text, exc) or _quantified_set(text, exc, env)
        # ", but not robot 13," goes with both its commas; "other than 2, must" keeps one
        tail = "" if exc["lead"] else exc["trail"] or ""
        if found is not None:
            start, written = found
            return text[:start] + written + tail + text[exc.end() :]
        if _SET_BEFORE.search(text, _sentence_start(text, exc.start()), exc.start()):
            # "those robots except 4": a set not known, so its exception goes; read as written
            # it would make a rule of the one robot it spares
            return text[: exc.start()] + tail + text[exc.end() :]
    return None


#: A noun of ids (or "everyone", "nobody") right before an exception: the set it is taken from
#: ("in any order, but ..." names none).
_SET_BEFORE = re.compile(
    r"\b(?<!\bin any )(?<!\bin every )(?<!\bin each )(?<!\bin either )"
    rf"(?:{_ANY_NOUN}|everyone|everybody|anyone|anybody|all|nobody|no one|none)\s*,?\s*$",
    re.IGNORECASE,
)


#: "no robot", "no other units", "nobody", "none": a negated set, right before its exception.
_NONE_OF = rf"\b(?:no\s+(?:other\s+)?(?P<noun>{_ANY_NOUN})|nobody|no\s+one|none)\b"
_NONE_BEFORE = re.compile(rf"{_NONE_OF}\s*,?\s*$", re.IGNORECASE)
#: A negated set as the subject of its sentence, its exception at the end ("no robot may
#: enter depot 1 except robot 3").
_NONE_FIRST = re.compile(
    rf"\s*(?:(?:but|and|so|also|plus|finally|oh|then|remember)\s*,?\s+)*{_NONE_OF}", re.IGNORECASE
)


def _negated_set(
    text: str, exc: re.Match[str], env: Environment | None
) -> tuple[int, str, int] | None:
    """ "No robot except 3 may enter depot 1" as "Robots 0, 1, 2, 4 ... may not enter depot 1":
    the start and end of what is rewritten, and what it becomes; None where the exception
    follows no "no <noun>", "nobody" or "none", or no modal or verb in the present follows
    that."""
    if env is None:
        return None
    start = _sentence_start(text, exc.start())
    head = _NONE_BEFORE.search(text, start, exc.start())
    if head is not None:
        after, middle = NEGATABLE.match(text, exc.end()), ""
    else:  # "no robot may enter depot 1, except robot 3": the exception names the kind
        head = _NONE_FIRST.match(text, start, exc.start())
        if head is None or _named_kind(exc) is None:
            return None
        after = NEGATABLE.match(text, head.end(), exc.start())
        middle = text[after.end() : exc.start()] if after else ""
        if any(k == _named_kind(exc) for k, _ in _mentions(middle)):
            return None  # "no robot but robot 2 ... robot 3 except robot 4": which is meant?
        middle += "" if exc["lead"] else exc["trail"] or ""
    kind = kind_of(head["noun"]) if head["noun"] else _named_kind(exc)
    if kind is None or after is None:
        return None
    kept = _kept(list(range(size_of(env, kind))), kind, exc, detached=bool(middle.strip(" ,")))
    if kept is None:
        return None
    noun = plural_of(head["noun"]) if head["noun"] else kind + "s"
    first = head.start() + re.search(r"\b(?:no|nobody|none)\b", head[0], re.I).start()  # type: ignore[union-attr]
    if text[first].isupper():
        noun = noun[0].upper() + noun[1:]
    verb = f" {after['modal']} not" if after["modal"] else f" never {after['verb']}"
    written = f"{noun} {listed([str(n) for n in kept])}{verb}{middle}"
    return first, written, exc.end() if middle else after.end()


def _sentence_start(text: str, at: int) -> int:
    return max((m.end() for m in SENTENCE_END.finditer(text, 0, at)), default=0)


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
    kind = _named_kind(exc)
    # "R1-R4 out of D2, except R3": the exception goes with the robots, not the depot before it
    last = lists[-1]
    detached = text[last.end() : exc.start()].strip(" ,") != "" or (
        kind is not None and {k for k, _ in _mentions(last[0])} != {kind}
    )
    spared = {n for _, n in _mentions(exc["list"])}
    if not detached and not spared < {n for _, n in _mentions(last[0])}:
        detached = True  # "robots 4-12 must avoid task 19, other than 8 and 9": not task 19's
    if detached:  # the list of its kind that holds all its ids ("tasks 20-24 before task 29,
        # except task 22"); for bare ids, the one such list of the sentence
        same = [
            m
            for m in lists
            if (kind is None or {k for k, _ in _mentions(m[0])} == {kind})
            and spared < {n for _, n in _mentions(m[0])}
        ]
        if not same or (kind is None and len(same) > 1):
            return None
        last = same[-1]
    mentions = _mentions(last[0])
    kinds = {k for k, _ in mentions}
    if len(kinds) != 1 or None in kinds:
        return None
    kept = _kept([n for _, n in mentions], kinds.pop(), exc)
    if kept is None:
        return None
    head = plural_of(last["noun"]) if last["noun"] else None
    return last.start(), _list_text(last, kept, head) + text[last.end() : exc.start()] * detached


#: A bare plural noun right before its exception ("the robots other than 4").
_PLURAL_BEFORE = re.compile(rf"\b(?P<noun>{_ANY_NOUN})\s*,?\s*$", re.IGNORECASE)
#: What may come before a bare plural noun that means all ids of its kind: the start of the
#: sentence, "the", "all", or a verb of a rule ("avoid depots except 2"); not a count, "these"
#: or an adjective ("two robots", "those robots", "the new robots" are not all of them).
_WHOLE = re.compile(
    r"(?:^|[,:(\-–—]|\b(?:the|our|all|of|and|but|so|please|keep|avoid|avoids|enter|enters"
    r"|visit|visits|use|uses|from|to|into|out of))\s*$",
    re.IGNORECASE,
)
#: "everyone", "all" right before an exception that names its kind ("all except robot 4").
_EVERYONE_BEFORE = re.compile(
    r"\b(?:everyone|everybody|anyone|anybody|all|each one)\s*,?\s*$", re.IGNORECASE
)


def _quantified_set(
    text: str, exc: re.Match[str], env: Environment | None
) -> tuple[int, str] | None:
    """ "every robot", "all depots", "any task", "the robots" or "everyone" before the exception,
    as the environment's ids."""
    if env is None:
        return None
    start = _sentence_start(text, exc.start())
    quantified = list(_QUANTIFIED.finditer(text, start, exc.start()))
    bare = _PLURAL_BEFORE.search(text, start, exc.start())
    everyone = _EVERYONE_BEFORE.search(text, start, exc.start())
    named = _named_kind(exc)
    noun: str | None
    if everyone is not None and named is not None:
        q_start, q_end, kind, noun = everyone.start(), everyone.end(), named, None
    elif quantified:
        q = quantified[-1]
        q_start, q_end, kind, noun = q.start(), q.end(), kind_of(q["noun"]), q["noun"]
    elif (
        bare is not None
        and plural_of(bare["noun"]) == bare["noun"]
        and _WHOLE.search(text, start, bare.start())
    ):
        noun = bare["noun"]
        q_start, q_end, kind = bare.start(), bare.start() + len(noun), kind_of(noun)
    else:
        return None
    if NOT_BEFORE.search(text, 0, q_start):
        return None
    between = text[q_end : exc.start()]
    detached = between.strip(" ,") != ""
    if detached and (
        exc["word"].lower() == "but" or any(k in (kind, None) for k, _ in _mentions(between))
    ):
        return None  # "every robot but ...", or an id of the kind between: which set is meant?
    kept = _kept(list(range(size_of(env, kind))), kind, exc, detached=detached)
    if kept is None:
        return None
    written = plural_of(noun) if noun else kind + "s"
    if text[q_start].isupper():
        written = written[0].upper() + written[1:]
    return q_start, f"{written} {listed([str(n) for n in kept])}" + between * detached


#: "Only robot 1 may enter depot 3": no robot other than robot 1 may.
_ONLY_MAY = re.compile(
    r"\b(?P<only>only)\s+(?P<who>(?:robots?|bots?|units?|agvs?|r)\s*#?\d+(?:(?:\s*,\s*(?:and\s+)?"
    r"|\s+(?:and|or)\s+)(?:(?:robots?|bots?|units?|agvs?|r)\s*)?#?\d+)*)\s+(?:may|can|is allowed to"
    r"|are allowed to)\s+(?=(?:ever\s+)?(?:enter|visit|use|go\s+(?:in)?to|access|be\s+in)\b)",
    re.IGNORECASE,
)


#: An exception in parentheses after a set ("robots 5, 6, 7 and 8 (but not 7)"): read as one
#: set off by commas.
#: An exception between dashes, as if in brackets ("robots 8 to 12 - but not 10 - must").
_DASHED_EXCEPTION = re.compile(
    r"\s+[-\u2013\u2014]+\s+((?:but\s+not|except(?:\s+for)?|apart\s+from|other\s+than|excluding"
    r"|not)\s+[^-\u2013\u2014()]{1,30}?)\s+[-\u2013\u2014]+(?=\s)",
    re.IGNORECASE,
)
_BRACKETED_EXCEPTION = re.compile(
    r"\s*\(\s*((?:but\s+not|except(?:\s+for)?|apart\s+from|other\s+than|excluding|not)\s+[^()]*?)"
    r"\s*\)",
    re.IGNORECASE,
)


def _bracketed(m: re.Match[str]) -> str:
    words = m[1]
    return f", but {words}," if re.match(r"not\s", words, re.IGNORECASE) else f", {words},"


def _only_may(m: re.Match[str]) -> str:
    lead = "No" if m["only"][0].isupper() else "no"
    return f"{lead} robot other than {m['who']} may "


def write_out_sets(text: str, env: Environment | None = None) -> str:
    """``text`` with every set that has an exception written out as the ids it keeps (see the
    module); ``env`` gives the ids of "every robot", "all tasks", "any depot".

    >>> write_out_sets("Robots 10, 11, 12 and 13, but not robot 11, must avoid T4.")
    'Robots 10, 12 and 13 must avoid T4.'
    """
    if not isinstance(text, str):
        raise TypeError(f"text must be a str, got {type(text).__name__}")
    if env is not None and not isinstance(env, Environment):
        raise TypeError(f"env must be an Environment or None, got {type(env).__name__}")
    text = rewrite_set_forms(text)  # "apart from depot 2, ...", "(robot 6 excepted)" ...
    if "fleet" in text.lower():
        text = WHOLE_FLEET.sub("all robots", text)  # "closed to the whole fleet"
    text = _ONLY_MAY.sub(_only_may, text)  # "only robot 1 may enter depot 3"
    text = _DASHED_EXCEPTION.sub(r" (\1)", text)  # "robots 8 to 12 - but not 10 - must"
    if "(" in text:
        text = _BRACKETED_EXCEPTION.sub(_bracketed, text)  # "robots 5 to 8 (but not 7) must"
    for _ in range(text.count(" ") + 1):  # each round writes out one set
        out = _write_out_set(text, env)
        if out is None:
            break
        text = out
    return write_out_whole_sets(text, env)
