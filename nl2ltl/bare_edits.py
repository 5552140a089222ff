"""Edits by bare numbers: a correction's numbers with no kind of their own ("make it 13", "13,
not 3", "also 4 and 5", "- except 2", "through 4") put into, or taken out of, a rule statement's
text as ids of the kind of the mention they fit; and an order word turned to the side a
correction names ("sorry, after task 6").

Each takes the text of the target and the :class:`~nl2ltl.directive.Directive` (its ``new``
mentions of :data:`~nl2ltl.directive.BARE_KIND`), and gives the edited text, or None where the
text has no mention that fits; :func:`nl2ltl.amend.apply_directive` picks the target.

A statement of bare numbers after a rule that no correction reads ("cross 6 and 7 out, they're
on leave") never reaches the translator (:func:`unread_numbers`): read beside the rules, its
numbers would be taken for ids of a kind the writer never named.
"""

from __future__ import annotations

import re

from nl2ltl.correction_cues import INTERJECTION
from nl2ltl.directive import BARE_KIND, Directive
from nl2ltl.edits import narrow_ids, replace_ids, widen_ids, write_mention
from nl2ltl.mentions import Mention, mentions
from nl2ltl.rules import WORD_CLASSES
from nl2ltl.schema import Environment
from nl2ltl.spelling import fix_spelling

__all__ = [
    "as_swap",
    "narrow_bare",
    "replace_bare",
    "unread_numbers",
    "widen_bare",
    "with_relation",
]

#: A number that may stand for an id: not a time, an amount or a count of things.
_BARE_NUMBER = re.compile(
    r"(?<![\w:.,#/-])\d{1,3}(?![\w:/%]|[.,]\d|\s*(?:am|pm|h|hrs?|hours?|mins?|minutes?|secs?"
    r"|seconds?|percent|times|x|st|nd|rd|th|people|of us|totes|picks|pallets|orders|boxes"
    r"|items|units|robots|bots|tasks|jobs|depots|days?|weeks?|months?)\b)"
)
#: The words of an order, whose bare numbers go on from the tasks before ("then 9").
_ORDER = re.compile(
    r"\b(?:then|before|after|first|next|last|follows?|precedes?|ahead|prior|once|until|till"
    r"|finally|afterwards)\b|->|\u2192",
    re.IGNORECASE,
)


#: The words that open an edit of the rule before ("and 6 and 7", "cross 6 and 7 out").
_EDIT_LEAD = re.compile(
    r"(?:and|plus|also|but|not|except|leave|keep|take|cross|drop|remove|scratch|strike|delete"
    r"|forget|ignore|skip|never ?mind|nvm|same|ditto|make (?:that|it)|sorry|actually|oops|i meant"
    r"|i mean|no|only|just)\b"
)
#: Numbers, then what is said of them ("6 and 7 are on leave", "12, sorry").
_NUMBERS_SAID = re.compile(
    r"#?\d{1,3}(?:\s*(?:,|and|or|&|-|to)\s*#?\d{1,3})*(?:\s*(?:[,.;!:-]|$)|\s+(?:is|are|too"
    r"|as well|only|though|instead)\b)"
)

#: The word classes of a rule: negations and the words of an order.
_RULE_CLASSES = ("neg", "chain", "chain_idiom", "fwd", "rev", "wait")


def unread_numbers(text: str, before: str = "") -> bool:
    """Whether ``text`` (a statement no correction reads, after a rule statement) holds bare
    numbers that may be ids, no id with its noun, and no word of a ban or an order; ``before``
    is the statement before it, which may end with the noun of its first number ("Dep. 2")."""
    if mentions(text) or not _BARE_NUMBER.search(text) or _ORDER.search(text):
        return False
    noun = fix_spelling(before.rstrip(" .") + " 1")
    if re.search(r"[a-z]\.?\s*$", before, re.I) and any(m.end == len(noun) for m in mentions(noun)):
        return False  # "r9 must never enter Dep." "2": the number of that depot
    low = text.lower().replace("\u2019", "'")
    if any(WORD_CLASSES[k].search(low) for k in _RULE_CLASSES):
        return False  # "also, 79 and 38 require 36": an order of bare numbers
    low = low[INTERJECTION.match(low).end() :]  # type: ignore[union-attr]
    return bool(_EDIT_LEAD.match(low) or _NUMBERS_SAID.match(low))


#: The order word right before a task's mention ("after task 4"), and which side it names.
_ORDER_WORD = re.compile(r"\b(before|after|prior to|ahead of|following)(\s+)$", re.I)
_SIDE = {"before": "before", "prior to": "before", "ahead of": "before"}


def with_relation(text: str, d: Directive) -> str:
    """``text`` with the order word before the new ids of ``d`` made ``d.relation`` ("after
    task 4" as "before task 4"), where an order word of the other side stands there."""
    ids = {i for m in d.new for i in m.ids}
    spots = [m for m in mentions(text) if m.kind == "task" and ids <= set(m.ids)]
    if not spots:
        return text
    word = _ORDER_WORD.search(text, 0, spots[-1].start)
    if word is None or _SIDE.get(word[1].lower(), "after") == d.relation:
        return text
    return text[: word.start(1)] + d.relation + text[word.end(1) :]


def replace_bare(text: str, d: Directive, env: Environment) -> str | None:
    """``text`` with the bare numbers of ``d`` ("make it 13", "13, not 3") in place of the ids of
    the mention that holds the old one, else of its last mention, as ids of that mention's kind;
    None where it has no such mention."""
    found = mentions(text)
    if d.relation == "through":  # "through 4": the last range of ids ends there
        runs = [
            m
            for m in found
            if len(m.ids) > 1 and list(m.ids) == list(range(m.ids[0], m.ids[-1] + 1))
        ]
        end = d.new[0].ids[0]
        if not runs or end <= runs[-1].ids[0]:
            return None
        m = runs[-1]
        ids = tuple(range(m.ids[0], end + 1))
        return replace_ids(
            text,
            mentions(write_mention(m.kind, ids)),
            write_mention(m.kind, ids),
            (Mention(m.kind, m.ids, 0, 0),),
        )
    gone = {i for m in d.old for i in m.ids}
    if not gone:  # "oops, 25" after "task 45" of an environment of 30 tasks
        limits = {"robot": env.num_agents, "task": env.num_tasks, "depot": env.num_depots}
        bad = [m for m in found if any(i >= limits.get(m.kind, 10**9) for i in m.ids)]
        gone = set(bad[0].ids) if len(bad) == 1 else set()
    coming = {i for m in d.new for i in m.ids}
    sharing = [m for m in found if coming & set(m.ids)] if d.whole else []
    sharing.sort(key=lambda m: len(coming & set(m.ids)))  # the list it overlaps most, else last
    told = {m.kind == "robot" for m in d.old if m.kind != BARE_KIND}  # old ids of a known kind
    held = [m for m in found if gone & set(m.ids) and (not told or (m.kind == "robot") in told)]
    spots = held if gone else sharing[-1:] or found[-1:]
    if not spots:
        return None
    kind = spots[-1].kind
    words = write_mention(kind, tuple(i for m in d.new for i in m.ids))
    new = mentions(words)
    old = tuple(Mention(kind, m.ids, 0, 0) for m in d.old) or (
        (Mention(kind, tuple(sorted(gone)), 0, 0),) if gone else ()
    )
    return replace_ids(text, new, words, old)


def widen_bare(text: str, d: Directive) -> str | None:
    """``text`` with the bare numbers of ``d`` ("also 4 and 5") added to its last list of ids
    (a mention of several), else to its last mention of robots; None where it has neither."""
    found = mentions(text)
    spots = [m for m in found if len(m.ids) > 1] or [m for m in found if m.kind == "robot"]
    if not spots:
        return None
    ids = tuple(i for m in d.new for i in m.ids)
    return widen_ids(text, (Mention(spots[-1].kind, ids, 0, 0),))


#: A narrowing said as an exception ("except 4 and 9 actually").
_EXCEPT = re.compile(r"\W*(?:except|excluding|other than|apart from|but not)\b")


_NOT_A_B = re.compile(r"not\s+#?(\d{1,3})\s*,\s*#?(\d{1,3})[\s.!)]*")


def as_swap(text: str, d: Directive) -> Directive | None:
    """A narrowing "not 4, 5" of ``text`` read as the fix it is where ``text`` names 4 and not 5
    ("robot 8 must keep out of depot 4 - not 4, 5": depot 5 in place of depot 4); else None."""
    m = _NOT_A_B.fullmatch(d.body.strip())
    if m is None:
        return None
    named = {i for x in mentions(text) for i in x.ids}
    old, new = int(m[1]), int(m[2])
    if old not in named or new in named:
        return None
    return Directive(
        "replace",
        body=d.body,
        new=(Mention(BARE_KIND, (new,), 0, 0),),
        old=(Mention(BARE_KIND, (old,), 0, 0),),
    )


def narrow_bare(text: str, d: Directive) -> str | None:
    """``text`` less the bare numbers of ``d`` ("except 2"), as ids of the first mention that
    holds them all, robots before places, else, for an exception, of the first that holds those
    the text names (the others are out already); None where no mention holds them."""
    ids = {i for m in d.new for i in m.ids}
    found = sorted(mentions(text), key=lambda m: m.kind != "robot")
    holder = next((m for m in found if ids <= set(m.ids)), None)
    if holder is None and _EXCEPT.match(d.body):  # "all robots except 4 ... except 4 and 9"
        named = {i for m in found for i in m.ids}  # 4 is out already
        holder = next((m for m in found if ids & set(m.ids) and not ids - set(m.ids) & named), None)
        ids &= set(holder.ids) if holder else ids
    if holder is None:
        return None
    return narrow_ids(text, (Mention(holder.kind, tuple(sorted(ids)), 0, 0),))
