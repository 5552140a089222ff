"""A numbered list of tasks under a heading that names an order, and tasks given their places
one statement at a time, read as a chain.

"Steps for the inbound lane:" and then "1. task 6", "2. task 8", "3. task 2" on lines of their
own state the order task 6, task 8, task 2 (6 < 8 and 8 < 2). Each item names one task and no
rule, so read one by one they give nothing; :func:`chain_numbered_steps` writes each item but
the last as an order before the next item's task ("task 6 before task 8"), and each clause is
then credited to the item it starts from. A list of tasks under a heading that names no order
("Tasks for today:") is left alone: a to-do list is not a sequence. Statements that give tasks
their places in turn ("Task 4 first. Task 5 second. Task 6 third.", "Step 1: task 5. Step 2:
task 6.") are a chain the same way.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import replace
from typing import TYPE_CHECKING

from nl2ltl.orders import TASKS

if TYPE_CHECKING:
    from nl2ltl.slot import Slot
    from nl2ltl.statements import Statement

__all__ = ["chain_numbered_steps"]

#: An item that is no more than a task ("task 6", "do task 8.", "then T2").
_BARE_TASK = re.compile(
    rf"^\s*(?:(?:do|run|then|finish|complete|start(?:\s+(?:on|with))?)\s+)?(?P<task>{TASKS})"
    r"\s*[.;,]?\s*$",
    re.IGNORECASE,
)
#: A heading that names an order ("Steps for the inbound lane:", "Run order:", "Do these in
#: this order:").
_ORDER_HEADING = re.compile(
    r"\b(?:steps?|order|sequence|in\s+turn|one\s+after\s+(?:the\s+)?other|chain|procedure"
    r"|running\s+order|run\s+order)\b",
    re.IGNORECASE,
)
_MARK_ONLY = re.compile(r"^\s*\(?\d{1,2}[.)]?\s*$")
_ORDINALS = ("first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth")
#: A statement that gives a task its place ("Task 4 first.", "task 5 comes second", "Third: T6").
_PLACED_TASK = re.compile(
    rf"^\s*(?:(?P<a>{TASKS})\s+(?:(?:comes|goes|is|runs|must\s+come|must\s+go)\s+)?"
    rf"(?P<p>{'|'.join(_ORDINALS)}|last|next)|(?P<q>{'|'.join(_ORDINALS)}|last|next|then)\s*[:,]?\s+"
    rf"(?P<b>{TASKS})|step\s+(?P<n>[1-8])\s*[:.)-]?\s*(?P<c>{TASKS}))\s*[.;!]?\s*$",
    re.IGNORECASE,
)


def chain_numbered_steps(slots: Sequence[Slot], statements: Sequence[Statement]) -> list[Slot]:
    """``slots`` with each run of numbered bare-task items under an order heading written as a
    chain (see the module); the other slots as they are."""
    out = list(slots)
    k = 0
    while k < len(out):
        run = [k]
        while (
            run[-1] + 1 < len(out)
            and out[run[-1]].item is not None
            and out[run[-1] + 1].item == (out[run[-1]].item or 0) + 1
        ):
            run.append(run[-1] + 1)
        tasks = [_BARE_TASK.match(out[j].text) for j in run]
        if len(run) >= 2 and all(tasks) and _under_order_heading(out[run[0]], statements):
            for j, nxt in zip(run, tasks[1:], strict=False):
                assert nxt is not None
                body = out[j].text.rstrip(" .;,")
                out[j] = replace(out[j], text=f"{body} before {nxt['task']}.")
        k = run[-1] + 1
    return _chain_places(out)


def _chain_places(slots: list[Slot]) -> list[Slot]:
    """``slots`` with each run of statements that give tasks their places in turn ("Task 4
    first. Task 5 second. Task 6 third.") written as a chain."""
    out = list(slots)
    placed = [_PLACED_TASK.match(s.text) for s in out]
    k = 0
    while k < len(out):
        run = [k]
        starts = _place(placed[k]) in _ORDINALS  # "Task 4 first", not "Task 4 next"
        while starts and run[-1] + 1 < len(out) and _follows(placed[run[-1]], placed[run[-1] + 1]):
            run.append(run[-1] + 1)
        if len(run) >= 2:
            tasks = [_task(placed[j]) for j in run]
            for j, a, b in zip(run, tasks, tasks[1:], strict=False):
                out[j] = replace(out[j], text=f"{a} before {b}.")
            out[run[-1]] = replace(out[run[-1]], text=f"{tasks[-1]}.")  # "Step 3: task 7": no "3"
        k = run[-1] + 1
    return out


def _task(m: re.Match[str] | None) -> str:
    assert m is not None
    return str(m["a"] or m["b"] or m["c"])


def _place(m: re.Match[str] | None) -> str | None:
    if m is None:
        return None
    if m["n"]:
        return _ORDINALS[int(m["n"]) - 1]  # "Step 2: task 6"
    return str(m["p"] or m["q"]).lower()


def _follows(a: re.Match[str] | None, b: re.Match[str] | None) -> bool:
    """Whether ``b`` gives the place right after ``a``'s ("first" then "second"; "then", "next"
    or "last" after any place but the last)."""
    pa, pb = _place(a), _place(b)
    if pa in (None, "last") or pb is None:
        return False
    return pb in ("next", "last", "then") or (
        pb in _ORDINALS and _ORDINALS.index(pb) == _ORDINALS.index(pa) + 1
    )


def _under_order_heading(first: Slot, statements: Sequence[Statement]) -> bool:
    """Whether the statements before the list's first item (past a bare item mark "1.") hold a
    heading that names an order."""
    k = first.statement.number - 2  # the statement before it, zero-based
    while k >= 0 and _MARK_ONLY.match(statements[k].text):
        k -= 1
    head = statements[first.statement.number - 1].text[: -len(first.text) or None]
    if _ORDER_HEADING.search(head):
        return True  # "Steps: 1) task 6" in one statement
    return k >= 0 and _ORDER_HEADING.search(statements[k].text) is not None
