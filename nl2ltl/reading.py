"""What a message says, statement by statement: the frozen values :func:`nl2ltl.read_message`
returns (:class:`Reading`, with its :class:`Skipped`, :class:`Correction` and :class:`Misread`
entries). Every statement of a message is in exactly one of a reading's ``sources``,
``skipped``, ``corrections`` and ``errors``."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from nl2ltl.schema import NL2LTLError
from nl2ltl.statements import Reason, Statement

__all__ = ["Correction", "Misread", "Reading", "Skipped"]


@dataclass(frozen=True, slots=True)
class Skipped:
    """A statement that gave no clause, and why."""

    statement: Statement
    reason: Reason


@dataclass(frozen=True, slots=True)
class Correction:
    """A statement that changed earlier ones.

    Attributes:
        statement: the correcting statement.
        action: ``cancel``, ``replace``, ``narrow``, ``widen``, ``restate``, ``reverse`` or
            ``lift``
            (:mod:`nl2ltl.corrections`; ``lift``: a lifted ban withdrew clauses stated earlier;
            ``swap``: two ids traded places), or those of one statement that makes several
            joined by ``+`` ("Remove robot 1, add robot 3": ``narrow+widen``).
        targets: the statements it changed.
        detail: what it did, in words.
    """

    statement: Statement
    action: str
    targets: tuple[Statement, ...]
    detail: str


@dataclass(frozen=True, slots=True)
class Misread:
    """A statement the translator refused; ``error`` names the statement and the problem."""

    statement: Statement
    error: NL2LTLError


@dataclass(frozen=True, slots=True)
class Reading:
    """What a message says, statement by statement.

    Attributes:
        clauses: the clause objects, in the order their statements were first stated.
        sources: for each clause, the statement it comes from.
        statements: every statement of the message.
        skipped: the statements that gave no clause, with the reason, in message order.
        corrections: the corrections and withdrawals applied, in message order.
        errors: the statements the translator refused.
        confidence: the tagger's confidence in its reading of the rule statements
            (:meth:`nl2ltl.translate.TaggerTranslator.confidence`), None for other translators.
    """

    clauses: tuple[dict[str, Any], ...]
    sources: tuple[Statement, ...]
    statements: tuple[Statement, ...]
    skipped: tuple[Skipped, ...] = ()
    corrections: tuple[Correction, ...] = ()
    errors: tuple[Misread, ...] = ()
    confidence: float | None = None

    def raise_errors(self) -> None:
        """Raise the first statement's error, if any (it names the statement)."""
        if self.errors:
            raise self.errors[0].error

    def to_dict(self) -> dict[str, Any]:
        """The reading as JSON-ready data."""
        return {
            "clauses": [dict(c) for c in self.clauses],
            "sources": [s.number for s in self.sources],
            "skipped": [
                {"statement": s.statement.number, "text": s.statement.text, "reason": str(s.reason)}
                for s in self.skipped
            ],
            "corrections": [
                {
                    "statement": c.statement.number,
                    "text": c.statement.text,
                    "action": c.action,
                    "targets": [t.number for t in c.targets],
                    "detail": c.detail,
                }
                for c in self.corrections
            ],
            "errors": [
                {"statement": e.statement.number, "text": e.statement.text, "error": str(e.error)}
                for e in self.errors
            ],
        }
