"""The exceptions of robosched: one root, specific subclasses.

Every error a user can trigger derives from :class:`RoboschedError`. Messages say what went wrong,
where (the field of an instance, the clause, the option) and what to do.
"""

from __future__ import annotations

__all__ = [
    "InvalidActionError",
    "InvalidInstanceError",
    "MissingDependencyError",
    "PluginError",
    "RoboschedError",
    "SimulationError",
    "SourceError",
    "UnknownMethodError",
]


class RoboschedError(Exception):
    """Root of every error raised by robosched."""


class InvalidInstanceError(RoboschedError, ValueError):
    """An instance (or its JSON) is malformed.

    Attributes:
        field: the offending field, e.g. ``task_demands[3][2]`` or ``clauses[1]``.
        reason: what is wrong with it.
    """

    def __init__(self, field: str, reason: str) -> None:
        self.field = field
        self.reason = reason
        super().__init__(f"invalid instance: {field}: {reason}")


class InvalidActionError(RoboschedError, ValueError):
    """A policy chose an action that the current mask does not allow."""


class MissingDependencyError(RoboschedError, ImportError):
    """An optional dependency of a method is not installed (the message says what to install)."""


class PluginError(RoboschedError):
    """A method plugin (an entry point of the ``robosched.methods`` group, or a ``--plugin``
    module) cannot be loaded; the message names it and says why."""


class SimulationError(RoboschedError, RuntimeError):
    """The simulator was used out of order (e.g. stepped after the episode ended)."""


class SourceError(RoboschedError, ValueError):
    """A command's instances cannot be had as asked (:func:`robosched.sources.load_source`): no
    source is named, its options do not go together, or a spec file does not fit the instances.
    The message names the options as the command line spells them."""


class UnknownMethodError(RoboschedError, KeyError):
    """No scheduling method of that name is registered."""

    def __str__(self) -> str:  # KeyError would repr() the message
        return str(self.args[0]) if self.args else ""
