"""The exceptions of ltlshield: one root, specific subclasses.

Every error a user can trigger derives from :class:`LTLShieldError`, so callers can catch one type.
Messages say what went wrong, where, and what to do about it.
"""

from __future__ import annotations

from collections.abc import Hashable
from typing import Any

__all__ = [
    "AllActionsBlockedError",
    "AllActionsBlockedWarning",
    "AutomatonTooLargeError",
    "BlockedActionError",
    "ClauseError",
    "CompileTimeoutError",
    "FormulaSyntaxError",
    "FormulaTooDeepError",
    "JointBudgetWarning",
    "LTLShieldError",
    "ShieldError",
    "SpecError",
    "SpecTooLargeError",
    "TraceError",
    "UnknownAtomWarning",
    "UnknownClauseError",
]


class LTLShieldError(Exception):
    """Root of every error raised by ltlshield."""


class FormulaSyntaxError(LTLShieldError, ValueError):
    """A formula's text does not parse.

    Attributes:
        text: the text that was parsed.
        line: 1-based line of the offending character.
        column: 1-based column of the offending character.
        expected: names of the tokens that would have been accepted there (may be empty).
        reason: a short description, e.g. ``unexpected ')'``.
    """

    def __init__(
        self,
        reason: str,
        *,
        text: str,
        line: int,
        column: int,
        expected: tuple[str, ...] = (),
    ) -> None:
        self.reason = reason
        self.text = text
        self.line = line
        self.column = column
        self.expected = expected
        super().__init__(self._render())

    def excerpt(self) -> str:
        """The offending line with a caret under the offending column."""
        lines = self.text.splitlines() or [""]
        src = lines[self.line - 1] if 0 < self.line <= len(lines) else ""
        start = max(0, self.column - 1 - 60)
        shown = src[start : start + 120]
        prefix = "..." if start else ""
        caret = " " * (len(prefix) + self.column - 1 - start) + "^"
        return f"  {prefix}{shown}\n  {caret}"

    def _render(self) -> str:
        msg = f"syntax error at line {self.line}, column {self.column}: {self.reason}"
        if self.expected:
            shown = ", ".join(self.expected[:12])
            more = ", ..." if len(self.expected) > 12 else ""
            msg += f"\n  expected one of: {shown}{more}"
        return msg + "\n" + self.excerpt()


class FormulaTooDeepError(FormulaSyntaxError):
    """A formula nests operators more deeply than ltlshield supports."""


class SpecError(LTLShieldError, ValueError):
    """A spec file (one formula per line) is malformed; the message names the line."""


class ClauseError(LTLShieldError, ValueError):
    """A clause object or formula does not have the shape of a scheduler clause."""


class TraceError(LTLShieldError, ValueError):
    """A trace or an event is malformed (for example an empty trace)."""


class ShieldError(LTLShieldError):
    """A shield was used in a way it does not support."""


class AllActionsBlockedError(ShieldError):
    """Every action is blocked in the current state (a shielding wrapper's
    ``on_all_blocked="raise"``).

    Attributes:
        blocked: for each action, the ids of the clauses that block it.
    """

    def __init__(self, message: str, *, blocked: dict[Any, tuple[Hashable, ...]]) -> None:
        super().__init__(message)
        self.blocked = blocked


class BlockedActionError(ShieldError):
    """The agent took a blocked action (a shielding wrapper's ``on_blocked_action="raise"``);
    nothing was stepped.

    Attributes:
        action: the action taken.
        blocked_by: ids of the clauses that block it.
    """

    def __init__(self, message: str, *, action: Any, blocked_by: tuple[Hashable, ...]) -> None:
        super().__init__(message)
        self.action = action
        self.blocked_by = blocked_by


class AllActionsBlockedWarning(UserWarning):
    """Every action was blocked, and a shielding wrapper's ``on_all_blocked="warn"`` allowed
    them all."""


class UnknownClauseError(ShieldError, KeyError):
    """A clause id given to the shield does not exist."""

    def __str__(self) -> str:  # KeyError would quote the message
        return str(self.args[0]) if self.args else "unknown clause"


class SpecTooLargeError(LTLShieldError):
    """A consistency check would need more states than the configured budget."""


class AutomatonTooLargeError(LTLShieldError):
    """Compiling a formula explored more states than the ``max_states`` it was given."""


class CompileTimeoutError(LTLShieldError):
    """Compiling a formula took longer than the ``timeout`` it was given."""


class UnknownAtomWarning(UserWarning):
    """A clause mentions an atom that no event can carry, so the clause can never fire.

    :class:`~ltlshield.shield.Shield` warns when given a ``vocabulary`` that lacks a clause's
    atom; :class:`~ltlshield.gym.ShieldWrapper` warns when no label has produced any atom of a
    clause after a number of steps. The usual cause is a misspelt atom (``at(lave)``).
    """


class JointBudgetWarning(UserWarning):
    """A group of interacting clauses was too large to decide jointly within the shield's
    ``joint_budget`` of product states; for it the shield answered per clause (weaker)."""
