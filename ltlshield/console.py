"""What the three command lines share: quiet exit when the reader of their output goes away.

``ltlshield check ... | head -1`` closes the pipe after one line; the next write raises
:class:`BrokenPipeError`. A Unix tool then ends without a word, so ours do too:
:func:`quiet_broken_pipe` wraps a ``main`` that returns an exit status, points standard output at
``/dev/null`` (so that the interpreter's final flush cannot fail again) and returns 141, the status
of a process that a ``SIGPIPE`` ended (128 + 13), as ``yes | head -1`` leaves it.

A ``main`` that catches every exception to print "internal error" must let
:class:`BrokenPipeError` through (``except BrokenPipeError: raise`` before ``except Exception``).
"""

from __future__ import annotations

import functools
import os
import sys
from collections.abc import Callable
from typing import ParamSpec

__all__ = ["EXIT_BROKEN_PIPE", "quiet_broken_pipe"]

#: The exit status after the reader closed standard output: 128 + SIGPIPE, as Unix tools leave it.
EXIT_BROKEN_PIPE = 141

_P = ParamSpec("_P")


def quiet_broken_pipe(main: Callable[_P, int]) -> Callable[_P, int]:
    """``main``, except that a closed standard output ends it silently with status 141."""

    @functools.wraps(main)
    def run(*args: _P.args, **kwargs: _P.kwargs) -> int:
        try:
            status = main(*args, **kwargs)
            sys.stdout.flush()  # inside the guard: block-buffered output fails here, not at exit
            return status
        except BrokenPipeError:
            _detach_stdout()
            return EXIT_BROKEN_PIPE

    return run


def _detach_stdout() -> None:
    stream = sys.__stdout__
    if stream is None or sys.stdout is not stream:  # a replaced stream (a test's capture): not ours
        return
    try:
        fd = stream.fileno()
    except (AttributeError, OSError, ValueError):  # no file behind it: nothing to detach
        return
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, fd)
    os.close(devnull)
