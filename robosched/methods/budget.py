"""Time budgets of the search methods: the paper's 30/60/120/240 s per instance on tiers 1-4.

>>> from robosched.generate import generate_instance
>>> default_budget(generate_instance(437485271, "3"))
120.0
>>> d = Deadline(0.5); 0.0 < d.left() <= 0.5 and not d.expired()
True
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import ClassVar

from robosched.instance import Instance

__all__ = ["PAPER_BUDGETS", "Deadline", "default_budget", "resolve_budget"]

#: Seconds per instance by tier, as in the paper's Tables III-V (stress has tier-4 sizes).
PAPER_BUDGETS: dict[str, float] = {"1": 30.0, "2": 60.0, "3": 120.0, "4": 240.0, "stress": 240.0}


def default_budget(instance: Instance) -> float:
    """The paper's budget for the instance's tier; untiered instances go by their task count
    (up to 15, 40, 65 tasks: tiers 1-3; more: tier 4)."""
    if instance.tier in PAPER_BUDGETS:
        return PAPER_BUDGETS[instance.tier]
    t = instance.num_tasks
    return 30.0 if t <= 15 else 60.0 if t <= 40 else 120.0 if t <= 65 else 240.0


def resolve_budget(budget: float | None, instance: Instance) -> float:
    """``budget`` checked (a positive number of seconds), or the default for ``instance``."""
    if budget is None:
        return default_budget(instance)
    if isinstance(budget, bool) or not isinstance(budget, int | float) or not budget > 0:
        raise ValueError(f"budget must be a positive number of seconds, got {budget!r}")
    return float(budget)


class Deadline:
    """A wall-clock deadline ``seconds`` from now.

    Every reading goes through :attr:`clock` (``time.perf_counter``), and the searchers time
    their own work with :meth:`now`, so a test can put a simulated clock there and check a
    method's stopping rule exactly, without depending on how loaded the machine is."""

    __slots__ = ("end", "start")

    clock: ClassVar[Callable[[], float]] = time.perf_counter

    def __init__(self, seconds: float) -> None:
        self.start = Deadline.clock()
        self.end = self.start + float(seconds)

    def now(self) -> float:
        """The clock's reading, in seconds."""
        return Deadline.clock()

    def left(self) -> float:
        """Seconds left (negative once passed)."""
        return self.end - Deadline.clock()

    def expired(self) -> bool:
        return Deadline.clock() >= self.end

    def elapsed(self) -> float:
        return Deadline.clock() - self.start
