"""What the compile benchmarks share about timing: a run cut off after so many seconds, and how
many timed runs a measurement takes."""

from __future__ import annotations

import signal
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any


class RunTimeout(Exception):
    """A run went on past the seconds :func:`alarm` gave it."""


def _on_alarm(signum: int, frame: Any) -> None:
    raise RunTimeout


@contextmanager
def alarm(seconds: float) -> Iterator[None]:
    """Interrupt the block after ``seconds`` with :class:`RunTimeout` (0: no limit). Uses
    SIGALRM, so only in the main thread; the previous handler is put back afterwards."""
    if not seconds:
        yield
        return
    old = signal.signal(signal.SIGALRM, _on_alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


def another_run(runs: int, repeats: int, spent_s: float, budget_s: float) -> bool:
    """Whether a measurement times one more run: fewer than ``repeats`` so far, and either none
    yet or less than ``budget_s`` seconds spent."""
    return runs < repeats and (runs == 0 or spent_s < budget_s)
