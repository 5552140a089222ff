"""Which ids a replace with no old ids of its own takes out of a rule statement: those of the
new ids' kind in the rule of other ids it is aimed at ("it's task 41 for robot 15"), the task
after the same order word ("only after task 7 ... Sorry, after task 6") or the one id the
environment lacks ("Task 45 before task 3. Oops, task 25.")."""

from __future__ import annotations

import re

from nl2ltl.directive import BARE_KIND, Directive
from nl2ltl.mentions import Mention, mentions
from nl2ltl.schema import Environment

__all__ = ["after_order_word", "beside_about", "tasks_named", "unknown_ids"]

_SIDES = {"before": "before", "prior to": "before", "ahead of": "before"}


def beside_about(text: str, d: Directive) -> tuple[Mention, ...]:
    """For a replace aimed by other ids ("it's task 41 for robot 15"), the mention of the new
    ids' kind in the rule of ``text`` that names those ids: for robots aimed by a place, the
    robots right before the place ("robot 3 out of depot 4 and robot 8 ...": robot 3), else the
    first after them, before the next robots (a place for a robot's rule), else the last before
    them; () where there is none or the rule is not told apart."""
    if not d.about or not d.new:
        return ()
    found = mentions(text)
    robots = d.new[0].kind == "robot"
    aimed = {i for m in d.about for i in m.ids}
    kinds = {m.kind for m in d.about}  # robot 3 is not depot 3, depot 0 not task 0
    at = [k for k, m in enumerate(found) if aimed <= set(m.ids) and m.kind in kinds]
    if not at or (found[at[0]].kind == "robot") == robots:
        return ()
    k = at[0]
    if robots:  # a place names the rule: its robot comes before it, after the place before
        before = []
        for m in reversed(found[:k]):
            if m.kind != "robot":
                break
            before.append(m)
        if before:
            return (Mention(before[0].kind, before[0].ids, 0, 0),)
    after = []
    for m in found[k + 1 :]:
        if m.kind == found[k].kind:
            break
        after.append(m)
    fits = [m for m in after if (m.kind == "robot") == robots]
    if not fits:
        fits = [m for m in found[:k] if (m.kind == "robot") == robots][-1:]
    return tuple(Mention(m.kind, m.ids, 0, 0) for m in fits[:1])


_SIDE_WORD = re.compile(r"\b(before|after|prior to|ahead of|following)\s+", re.IGNORECASE)


def after_order_word(text: str, d: Directive) -> tuple[Mention, ...]:
    """For a replace that opens with an order word ("sorry, after task 6"), the task of ``text``
    right after the same word, where there is one; else ()."""
    if not d.relation or d.relation == "through":
        return ()
    found = mentions(text)
    for w in _SIDE_WORD.finditer(text):
        if _SIDES.get(w[1].lower(), "after") != d.relation:
            continue
        at = [m for m in found if m.start == w.end() and m.kind == "task"]
        if at:
            return (Mention("task", at[0].ids, 0, 0),)
    return ()


_BARE_AFTER_SIDE = re.compile(
    r"\b(?P<w>before|after|prior to|ahead of|following)\s+(?=#?\d+\b(?!\s*(?:am|pm|[:.]\d|h\b)))",
    re.IGNORECASE,
)


def tasks_named(text: str) -> str:
    """``text`` of a precedence between tasks with a bare number after an order word written as
    the task it is ("task 2 before 5" as "task 2 before task 5"), so a correction of that side
    ("no wait, before 7") finds it; ``text`` itself where it names anything but tasks."""
    found = mentions(text)
    if not found or any(m.kind != "task" for m in found):
        return text
    return _BARE_AFTER_SIDE.sub(lambda m: f"{m['w']} task ", text)


def unknown_ids(text: str, new: tuple[Mention, ...], env: Environment) -> tuple[Mention, ...]:
    """The mention of ``text`` of the kind of ``new`` that names an id the environment lacks,
    where there is one such: the ids a correction of that kind fixes ("Task 45 before task 3.
    Oops, task 25."); else ()."""
    if not new:
        return ()
    limit = {"robot": env.num_agents, "task": env.num_tasks, "depot": env.num_depots}
    kinds = {m.kind for m in new}
    if BARE_KIND in kinds or len(kinds) != 1:
        return ()
    (kind,) = kinds
    bad = [
        m
        for m in mentions(text)
        if m.kind == kind and any(i >= limit.get(kind, 10**9) for i in m.ids)
    ]
    return (Mention(kind, bad[0].ids, 0, 0),) if len(bad) == 1 else ()
