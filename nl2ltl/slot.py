"""A rule statement on its way to the translator (:class:`Slot`): its text as corrected so far.

The corrections of a message (:mod:`nl2ltl.amend`) edit, withdraw and reorder the slots of the
statements before them; the translator then reads each slot's text.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from nl2ltl.statements import Statement

__all__ = ["Slot"]


@dataclass(frozen=True, slots=True)
class Slot:
    """A rule statement on its way to the translator: its text as corrected so far."""

    statement: Statement
    text: str
    reversed: bool = False
    changed_by: tuple[Statement, ...] = field(default=())
    #: ``text`` with its ids as digits and lists (:func:`nl2ltl.amend.with_ids_written_out`)
    normal: str = ""
    #: its number in a numbered list of the message ("2. Task 5 before task 6."), if any
    item: int | None = None
    #: tasks put first, and last, in its precedences ("no - task 2 comes first")
    first: tuple[int, ...] = ()
    last: tuple[int, ...] = ()
    #: the numbers of its precedences to turn around, -1 the last ("swap the second pair")
    turn: tuple[int, ...] = ()

    @property
    def reordered(self) -> bool:
        """Whether some of its precedences are to be turned around."""
        return self.reversed or bool(self.first or self.last or self.turn)
