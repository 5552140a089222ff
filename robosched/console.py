"""What ``robosched run`` and ``robosched bench`` show while they work, and how they stop.

Progress (:class:`Progress`): on a terminal, a tqdm bar on standard error; anywhere else (a CI
log, ``nohup``, a pipe), where a bar would be noise or nothing at all, one line now and then and
one at the end::

    robosched run: greedy 12/30 episodes, 4.1 s elapsed, about 6 s left

The loops themselves (:func:`robosched.evaluate`, :func:`robosched.bench.run_jobs`) print
nothing: they call back, and the command line turns the calls into a bar or lines.

Stopping (:func:`sigterm_interrupts`): Ctrl-C raises :class:`KeyboardInterrupt`, which the
commands catch to report what finished. SIGTERM (``kill PID``, a CI timeout, a batch system's
time limit) would end the process without a word; inside :func:`sigterm_interrupts` it raises
:class:`Terminated`, a :class:`KeyboardInterrupt`, so it takes the same path. The command then
exits with 143 (128 + SIGTERM, the status a shell reports for a process that SIGTERM ended)
instead of Ctrl-C's 130 (:func:`exit_status`).
"""

from __future__ import annotations

import contextlib
import os
import signal
import sys
import threading
import time
from collections.abc import Callable, Iterator
from types import FrameType
from typing import Any, TextIO

__all__ = [
    "EXIT_INTERRUPTED",
    "EXIT_TERMINATED",
    "LINE_INTERVAL",
    "Progress",
    "Terminated",
    "exit_status",
    "sigterm_interrupts",
    "stop_reason",
]

#: The exit status after Ctrl-C: 128 + SIGINT.
EXIT_INTERRUPTED = 130
#: The exit status after SIGTERM: 128 + SIGTERM.
EXIT_TERMINATED = 143
#: Seconds between two progress lines outside a terminal (``--progress-every``).
LINE_INTERVAL = 15.0


class Progress:
    """Progress through ``total`` steps: a tqdm bar on a terminal, else lines on ``stream``.

    Outside a terminal a line is written at most every ``every`` seconds (0: after every step)
    and once more by :meth:`close`. ``quiet`` shows nothing at all.

    >>> import io
    >>> clock = iter([0.0, 2.0, 5.0, 6.0]).__next__  # start, two steps, the end
    >>> p = Progress(3, "greedy", prog="robosched run", unit="episodes", every=0,
    ...              stream=io.StringIO(), clock=clock)
    >>> for _ in range(3):
    ...     p.update()
    >>> p.close()
    >>> print(p.stream.getvalue(), end="")
    robosched run: greedy 1/3 episodes, 2.0 s elapsed, about 4.0 s left
    robosched run: greedy 2/3 episodes, 5.0 s elapsed, about 2.5 s left
    robosched run: greedy 3/3 episodes in 6.0 s
    """

    def __init__(
        self,
        total: int,
        desc: str,
        *,
        prog: str,
        unit: str,
        quiet: bool = False,
        every: float = LINE_INTERVAL,
        stream: TextIO | None = None,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        if not every >= 0:
            raise ValueError(f"progress lines need an interval >= 0 seconds, got {every!r}")
        self.stream = stream if stream is not None else sys.stderr
        self.total, self.desc, self.prog, self.unit = total, desc, prog, unit
        self.every, self.clock = every, clock
        self.done = 0
        self.start = self._last = clock()
        self._closed = False
        self._bar: Any = None
        self._lines = not quiet and not _is_terminal(self.stream)
        if not quiet and not self._lines:
            from tqdm import tqdm

            tqdm.monitor_interval = 0  # no monitor thread: Ctrl-C at exit stays quiet
            self._bar = tqdm(total=total, desc=desc, unit=unit, file=self.stream)

    def update(self, n: int = 1) -> None:
        """Count ``n`` more steps done."""
        self.done += n
        if self._bar is not None:
            self._bar.update(n)
        elif self._lines and self.done < self.total:  # the last step's line is close()'s
            now = self.clock()
            if now - self._last >= self.every:
                self._last = now
                left = (now - self.start) / self.done * (self.total - self.done)
                self._write(f", {self._elapsed(now)} elapsed, about {_duration(left)} left")

    def set_postfix_str(self, note: str) -> None:
        """A note after the bar (the last step's result); lines leave it out."""
        if self._bar is not None:
            self._bar.set_postfix_str(note)

    def close(self) -> None:
        """End the bar, or write the last line: how many steps in how long."""
        if self._closed:
            return
        self._closed = True
        if self._bar is not None:
            self._bar.close()
        elif self._lines:
            now = self.clock()
            self._write(
                f" in {self._elapsed(now)}"
                if self.done >= self.total
                else f", {self._elapsed(now)} elapsed, stopped"
            )

    def _elapsed(self, now: float) -> str:
        return _duration(now - self.start)

    def _write(self, tail: str) -> None:
        what = f"{self.desc} " if self.desc else ""
        line = f"{self.prog}: {what}{self.done}/{self.total} {self.unit}{tail}"
        print(line, file=self.stream, flush=True)


def _is_terminal(stream: TextIO) -> bool:
    try:
        return stream.isatty()
    except (AttributeError, ValueError):  # no isatty, or a closed stream
        return False


def _duration(seconds: float) -> str:
    """``4.1 s``, ``42 s``, ``6 min``, ``2.5 h``: as exact as a progress line needs."""
    if seconds < 10:
        return f"{seconds:.1f} s"
    if seconds < 90:
        return f"{seconds:.0f} s"
    if seconds < 90 * 60:
        return f"{seconds / 60:.0f} min"
    return f"{seconds / 3600:.1f} h"


class Terminated(KeyboardInterrupt):
    """SIGTERM arrived (inside :func:`sigterm_interrupts`): stop as on Ctrl-C."""


@contextlib.contextmanager
def sigterm_interrupts() -> Iterator[None]:
    """Within the block, SIGTERM raises :class:`Terminated` in this process; the previous
    handler is back after it.

    Only the main thread can set a handler; elsewhere the block changes nothing. Processes
    forked inside the block (the bench's workers, the rollout's helpers) still end at once on
    SIGTERM, as ``Pool.terminate()`` expects, instead of raising in their own loop.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    owner = os.getpid()

    def stop(signum: int, frame: FrameType | None) -> None:
        if os.getpid() != owner:  # a forked child: end as the default action would
            signal.signal(signal.SIGTERM, signal.SIG_DFL)
            os.kill(os.getpid(), signal.SIGTERM)
            return
        raise Terminated

    previous = signal.signal(signal.SIGTERM, stop)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def exit_status(stop: KeyboardInterrupt | None) -> int:
    """A command's exit status: 143 after SIGTERM (:class:`Terminated`), 130 after Ctrl-C, 0 if
    nothing stopped it."""
    if stop is None:
        return 0
    return EXIT_TERMINATED if isinstance(stop, Terminated) else EXIT_INTERRUPTED


def stop_reason(stop: KeyboardInterrupt) -> str:
    """What stopped a command, for its message: ``terminated (SIGTERM)`` or ``interrupted``."""
    return "terminated (SIGTERM)" if isinstance(stop, Terminated) else "interrupted"
