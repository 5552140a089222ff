"""The mark of an item of a list an operator writes: "2." or "2)" (after a heading too: "Shift
brief: 1. ..."), a letter ("(b)", "c)"), or a numbered label ("Action 2:", "Step 3
(optional):"). The message reading numbers the item by it, so that "delete rule 2", "Drop (b)"
and "scrap action 2" find it, and reads the item without it.

>>> item_mark("(b) robot 8 never at task 1")
ItemMark(number=2, end=4)
>>> item_mark("Robot 8 never at task 1") is None
True
"""

from __future__ import annotations

import re
from dataclasses import dataclass

__all__ = ["ItemMark", "item_mark", "item_number"]


@dataclass(frozen=True, slots=True)
class ItemMark:
    """An item's mark at the start of a statement.

    Attributes:
        number: the item's number ("2." is 2, "(b)" is 2).
        end: where the mark ends in the statement (the item's own words start there).
    """

    number: int
    end: int


def item_mark(text: str) -> ItemMark | None:
    """The mark of a list's item that opens ``text``, or None."""
    m = _ITEM_MARK.match(text) or _LABEL_MARK.match(text) or _LETTER_MARK.match(text)
    if m is None:
        return None
    return ItemMark(item_number(next(g for g in m.groups() if g)), m.end())


def item_number(mark: str) -> int:
    """The number of an item's mark: "2" is 2, "b" is 2."""
    return int(mark) if mark.isdigit() else ord(mark.lower()) - 96


#: A number with a full stop or a bracket ("2.", "2)"), after a heading that names no ids too.
_ITEM_MARK = re.compile(r"^(?:[^\d:;]*[:;]\s*)?\(?(\d{1,2})(?:[.)]|\s+[-\u2013:])(?=\s|$)\s*")
#: A lettered item of a list ("(b) robot 8 never at task 1", "c) task 2 before task 3").
_LETTER_MARK = re.compile(r"^\(?([a-h])[.)]\s+(?=\S)")
#: A numbered or lettered label before an item ("Action 2: ...", "Step 3 (optional): ...",
#: "Rule B: ..."): its number; not "Rule 1: make that robot 5", a correction of rule 1.
_LABEL_MARK = re.compile(
    r"^\W*(?:(?:action|step|note|issue|ticket)\s*#?(\d{1,2})|(?:rule|item|point|instruction)\s*#?"
    r"(\d{1,2}|[a-h](?=\W))(?=\s*(?:\([^)]{0,30}\))?\s*:\s*+(?!(?:make|change|fix|correct|scratch"
    r"|scrap|drop|delete|remove|strike|cancel|ignore|forget|swap|reverse|flip|actually|no|sorry"
    r"|should|read|that|it|replace|add|not)\b)))"
    r"\s*(?:\([^)]{0,30}\))?"
    r"\s*:\s*(?=\S)",
    re.IGNORECASE,
)
