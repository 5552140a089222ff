"""Checking the keyword options of the RL wrappers (:mod:`ltlshield.gym`,
:mod:`ltlshield.pettingzoo`), with one message form for all of them."""

from __future__ import annotations

from typing import Any

__all__ = ["check_choice"]


def check_choice(name: str, value: Any, choices: tuple[str, ...]) -> None:
    """Raise a ``ValueError`` naming the option and its choices unless ``value`` is one of them.

    >>> check_choice("mode", "log", ("enforce", "monitor"))
    Traceback (most recent call last):
    ValueError: mode must be 'enforce' or 'monitor', got 'log'
    """
    if value not in choices:
        shown = ", ".join(map(repr, choices[:-1])) + f" or {choices[-1]!r}"
        raise ValueError(f"{name} must be {shown}, got {value!r}")
