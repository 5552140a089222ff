"""Edits by bare numbers: a correction's numbers with no kind of their own ("make it 13", "13,
not 3", "also 4 and 5", "- except 2", "through 4") put into, or taken out of, a rule statement's
text as ids of the kind of the mention they fit; and an order word turned to the side a
correction names ("sorry, after task 6").

Each takes the text of the target and the :class:`~nl2ltl.directive.Directive` (its ``new``
mentions of :data:`~nl2ltl.directive.BARE_KIND`), and gives the edited text, or None where the
text has no mention that fits; :func:`nl2ltl.amend.apply_directive` picks the target.
"""

from __future__ import annotations

import re

from nl2ltl.directive import BARE_KIND, Directive
from nl2ltl.edits import narrow_ids, replace_ids, widen_ids, write_mention
from nl2ltl.mentions import Mention, mentions
from nl2ltl.schema import Environment

__all__ = ["narrow_bare", "replace_bare", "widen_bare", "with_relation"]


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


def narrow_bare(text: str, d: Directive) -> str | None:
    """``text`` less the bare numbers of ``d`` ("except 2"), as ids of the first mention that
    holds them all, robots before places; None where no mention holds them."""
    ids = {i for m in d.new for i in m.ids}
    found = sorted(mentions(text), key=lambda m: m.kind != "robot")
    holder = next((m for m in found if ids <= set(m.ids)), None)
    if holder is None:
        return None
    return narrow_ids(text, (Mention(holder.kind, tuple(sorted(ids)), 0, 0),))
