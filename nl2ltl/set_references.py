"""A correction that names its new set of ids by the set of the rule before, written out.

"robots 0-4 stay out of depot 1. all of them except 3 actually" keeps robots 0, 1, 2 and 4;
"robots 0 to 5 never enter depot 3. correction - just the even ones" keeps 0, 2 and 4;
"robots 17, 18 stay out of task 49. widen it: 17 to 19" makes the set 17, 18 and 19. Each such
statement is written as the correction the corrections read (:mod:`nl2ltl.corrections`): "make
that robots 0, 1, 2 and 4". The set it refers to is the last set of two or more ids of one kind
that a rule before it names; a statement that names ids of its own, or finds no such set, or
would keep none of it, is left as it is. "robot 7 ... no, robot 8. no wait, both 7 and 8" names
its set by ids bare: they take the one kind the statements before name them as; so do the
numbers of a precedence written bare ("task 40 before task 41. and 41 before 42. no, 42 goes
before 41"): tasks, where those of them named before were named as tasks only.

>>> written_out_set("all of them except 3 actually", ["robots 0-4 stay out of depot 1."])
'make that robots 0, 1, 2 and 4'
>>> written_out_set("widen it: 17 to 19", ["robots 17, 18 stay out of task 49."])
'make that robots 17, 18 and 19'
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from nl2ltl.mentions import Mention, mentions

__all__ = ["written_out_set"]

#: Words that may open such a correction ("correction -", "actually,", "hmm, widen it:").
_LEAD = (
    r"^\s*(?:(?:correction|actually|sorry|oops|hmm+|wait|no|ok|okay|update|edit|change of plan"
    r"|on second thought|scratch that|make (?:it|that))\s*[,:;.!\u2013-]*\s*)*"
)
_TAIL = r"\s*(?:,?\s*(?:actually|instead|then|please|pls|thanks))?\s*[.!]*\s*$"
_IDS = r"#?\d{1,3}(?:\s*(?:,|and|or|&)\s*#?\d{1,3})*"
#: "all of them except 3", "all but 3 and 4", "every one of them other than 2".
_EXCEPT = re.compile(
    _LEAD + r"(?:all(?: of)?(?: them| those| these)?|every(?: one)?(?: of them)?|the lot)"
    r"\s*,?\s*(?:except(?: for)?|but(?: not)?|other than|apart from|save|minus|bar)\s+"
    rf"(?P<ids>{_IDS}){_TAIL}",
    re.IGNORECASE,
)
#: "just the even ones", "only the odd robots".
_PARITY = re.compile(
    _LEAD + r"(?:just|only|keep(?: only)?)\s+the\s+(?P<parity>even|odd)"
    r"(?:\s+(?:ones?|numbers?|ids?|robots?|tasks?|depots?))?" + _TAIL,
    re.IGNORECASE,
)
#: "widen it: 17 to 19", "extend it to 3-6", "make it 2 through 5".
_WIDEN = re.compile(
    _LEAD + r"(?:widen|extend|expand|stretch|broaden|grow)\s+(?:it|that|the (?:set|range|list))"
    r"\s*(?::|to|,)?\s*(?P<a>\d{1,3})\s*(?:-|\u2013|to|through|thru)\s*(?P<b>\d{1,3})" + _TAIL,
    re.IGNORECASE,
)
#: "both 7 and 8", "7 and 8 both": bare ids, each named before as one kind.
_BOTH = re.compile(
    _LEAD + r"(?:both\s+(?P<a>\d{1,3})\s+and\s+(?P<b>\d{1,3})"
    r"|(?P<c>\d{1,3})\s+and\s+(?P<d>\d{1,3})\s+both)" + _TAIL,
    re.IGNORECASE,
)
#: A precedence of bare numbers ("and 41 before 42", "no, 42 goes before 41").
_BARE_ORDER = re.compile(
    r"(?<![\w#])\d{1,3}\s+(?:(?:goes|comes|is|must (?:come|go|be done))\s+)?(?:before|after"
    r"|precedes|then)\s+#?\d{1,3}\b",
    re.IGNORECASE,
)
_BARE = re.compile(r"(?<![\w#:.])(\d{1,3})\b(?![:.]\d)")
_PLURAL = {"robot": "robots", "task": "tasks", "depot": "depots", "node": "nodes"}


def written_out_set(body: str, before: Sequence[str], *, said: Sequence[str] = ()) -> str:
    """``body`` as "make that <kind>s a, b and c" where it names a new set by the set of a rule
    in ``before`` (the texts of the rules before it, in order), or names ids bare that
    ``said`` (the statements before it, as written) names as one kind ("both 7 and 8"); else
    ``body`` unchanged."""
    if not isinstance(body, str):
        raise TypeError(f"body must be a str, got {type(body).__name__}")
    if (not any(c.isdigit() for c in body) and not _PARITY.search(body)) or mentions(body):
        return body
    both = _BOTH.match(body)
    if both is not None:
        return _both(both, said)
    if _BARE_ORDER.search(body):
        return _tasks_named_before(body, said)
    matched = _EXCEPT.match(body) or _PARITY.match(body) or _WIDEN.match(body)
    if matched is None:
        return body
    found = _last_set(before)
    if found is None:
        return body
    ids = list(found.ids)
    if matched.re is _EXCEPT:
        out = {int(n) for n in re.findall(r"\d+", matched["ids"])}
        if not out <= set(ids):
            return body
        kept = [i for i in ids if i not in out]
    elif matched.re is _PARITY:
        kept = [i for i in ids if i % 2 == (matched["parity"].lower() == "odd")]
    else:
        a, b = int(matched["a"]), int(matched["b"])
        if not a < b or not set(ids) & set(range(a, b + 1)):
            return body
        kept = list(range(a, b + 1))
    if not kept or kept == ids:
        return body
    listed = ", ".join(map(str, kept[:-1])) + f" and {kept[-1]}" if len(kept) > 1 else str(kept[0])
    noun = _PLURAL[found.kind] if len(kept) > 1 else found.kind
    return f"make that {noun} {listed}"


def _both(m: re.Match[str], said: Sequence[str]) -> str:
    """ "both 7 and 8" as "make that robots 7 and 8", where the statements before name both as
    ids of one kind (and no other kind names either); else as written."""
    a, b = int(m["a"] or m["c"]), int(m["b"] or m["d"])
    kinds = {k.kind for t in said for k in mentions(t) if a in k.ids or b in k.ids}
    named = {i for t in said for k in mentions(t) if k.kind in kinds for i in k.ids}
    if len(kinds) != 1 or not {a, b} <= named:
        return m.string
    return f"make that {_PLURAL[kinds.pop()]} {a} and {b}"


def _tasks_named_before(body: str, said: Sequence[str]) -> str:
    """``body``, a precedence of bare numbers, with each number a task where the statements
    before name one or more of them, and each of those as a task only; else as written."""
    numbers = {int(n) for n in _BARE.findall(body)}
    kinds: dict[int, set[str]] = {n: set() for n in numbers}
    for text in said:
        for m in mentions(text):
            for i in set(m.ids) & numbers:
                kinds[i].add(m.kind)
    named = [k for k in kinds.values() if k]
    if not named or any(k != {"task"} for k in named):
        return body
    return _BARE.sub(lambda n: f"task {n[1]}", body)


def _last_set(before: Sequence[str]) -> Mention | None:
    """The last mention of two or more ids in ``before``."""
    for text in reversed(before):
        sets = [m for m in mentions(text) if len(m.ids) > 1]
        if sets:
            return sets[-1]
    return None
