"""The clause set of a shield: the clauses it enforces, by id, each with its monitor and state.

A clause arrives as a formula, its text, a clause object (anything with ``to_formula()``) or a
spec entry (:data:`ClauseLike`). :class:`ClauseSet` turns it into a monitored clause: it gives it
an id (the caller's, a spec entry's name, or the next free position), builds its monitor from the
shield's templates (one compiled automaton per clause shape), warns when the clause mentions an
atom outside the vocabulary, and puts it in a *slot*. A slot is a clause's position in the
``monitors`` and ``states`` lists, which the shield's event index, tally and conjunction read
(the same lists, never copied); a removed clause leaves its slot empty, so slots never move.

The clause set does not know what the clauses mean together: the shield tells its index, tally
and conjunction when a clause is added or removed, and decides whether the clauses can all hold.
"""

from __future__ import annotations

import warnings
from collections.abc import Iterable
from typing import Any

from ltlshield.automaton import Automaton
from ltlshield.errors import ShieldError, UnknownAtomWarning, UnknownClauseError
from ltlshield.monitor import Monitor, Templates
from ltlshield.parse import as_formula
from ltlshield.results import ClauseId
from ltlshield.spec import SpecEntry
from ltlshield.syntax import Formula
from ltlshield.vocabulary import Vocabulary, VocabularyLike

__all__ = ["ClauseLike", "ClauseSet"]

#: What a shield enforces: a formula or its text, or an object with ``.to_formula()`` (a clause).
ClauseLike = str | Formula | Any


class ClauseSet:
    """The clauses a shield enforces: ids, slots, monitors and the DFA state of each.

    ``monitors[slot]`` is ``None`` and ``states[slot]`` is ``-1`` for a removed clause;
    ``slot_of`` maps the id of every clause enforced now to its slot.
    """

    def __init__(self, vocabulary: Vocabulary | VocabularyLike | None = None) -> None:
        self.vocabulary = None if vocabulary is None else Vocabulary.of(vocabulary)
        self.templates = Templates()
        self.monitors: list[Monitor | None] = []
        self.states: list[int] = []  # slot -> DFA state
        self.slot_of: dict[ClauseId, int] = {}
        self._next_auto = 0

    def add(
        self, clause: ClauseLike, id: ClauseId | None, *, stacklevel: int = 1
    ) -> tuple[int, Monitor]:
        """Monitor a clause in a new slot, in its automaton's initial state; its slot and monitor.

        ``stacklevel`` is the frame an :class:`~ltlshield.errors.UnknownAtomWarning` names,
        counted from the caller of this method (``1``: that caller).

        Raises:
            ShieldError: a clause with that id exists, or the clause is unsatisfiable.
        """
        if isinstance(clause, SpecEntry):
            formula = clause.formula
            if id is None:
                id = clause.name  # noqa: A001
        else:
            formula = as_formula(clause)
        if id is None:
            while self._next_auto in self.slot_of:
                self._next_auto += 1
            id = self._next_auto  # noqa: A001
            self._next_auto += 1
        if id in self.slot_of:
            raise ShieldError(f"a clause with id {id!r} already exists; remove it first")
        mon = self.templates.monitor(id, formula)
        if self.vocabulary is not None:
            outside = self.vocabulary.outside(formula)
            if outside:
                warnings.warn(
                    f"clause {id!r} ({formula}) mentions "
                    f"{', '.join(map(self.vocabulary.explain, outside))}, which no event of the "
                    "vocabulary carries, so the clause can never fire; fix its spelling, or add "
                    "the atom to the vocabulary",
                    UnknownAtomWarning,
                    stacklevel=stacklevel + 1,
                )
        slot = len(self.monitors)
        self.monitors.append(mon)
        self.states.append(mon.template.dfa.initial)
        self.slot_of[id] = slot
        return slot, mon

    def drop(self, slot: int) -> None:
        """Empty a clause's slot (after the shield's index and tally have let it go)."""
        mon = self.monitors[slot]
        assert mon is not None
        self.states[slot] = -1
        self.monitors[slot] = None
        del self.slot_of[mon.cid]

    def slot(self, id: ClauseId) -> int:
        """The slot of a clause.

        Raises:
            UnknownClauseError: no clause has that id.
        """
        try:
            return self.slot_of[id]
        except (KeyError, TypeError):
            raise UnknownClauseError(
                f"no clause with id {id!r}; known ids: {list(self.slot_of)[:10]}"
            ) from None

    def monitor(self, id: ClauseId) -> Monitor:
        """The monitor of a clause (raises as :meth:`slot` does)."""
        mon = self.monitors[self.slot(id)]
        assert mon is not None
        return mon

    @property
    def ids(self) -> tuple[ClauseId, ...]:
        """Ids of the clauses, in the order they were added."""
        return tuple(m.cid for m in self.monitors if m is not None)

    def ids_of(self, slots: Iterable[int]) -> tuple[ClauseId, ...]:
        """The ids of the clauses in ``slots`` (each holds one), in that order."""
        return tuple(self.monitors[s].cid for s in slots)  # type: ignore[union-attr]

    def formula(self, id: ClauseId) -> Formula:
        """The formula of a clause."""
        return self.monitor(id).formula

    def automaton(self, id: ClauseId) -> Automaton:
        """The (shared, atom-renamed) automaton that monitors a clause."""
        return self.monitor(id).template.dfa
