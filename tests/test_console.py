"""The command lines end silently when the reader of their output goes away (``| head -1``)."""

from __future__ import annotations

import subprocess
import sys

import pytest

from ltlshield.console import EXIT_BROKEN_PIPE, quiet_broken_pipe

COMMANDS = [
    ["-m", "ltlshield", "check", "G !visit(r3,n12)", "--trace", "visit(r1,n2); visit(r3,n12)"],
    [
        "-m",
        "nl2ltl",
        "translate",
        *("--agents", "9", "--tasks", "15", "--depots", "3"),
        "R2 avoids T5.",
    ],
    ["-m", "robosched", "gen", "--tier", "1", "--seed", "3", "-o", "-"],
]


@pytest.mark.parametrize("argv", COMMANDS, ids=lambda a: a[1])
def test_closed_stdout_ends_the_command_silently(argv: list[str]) -> None:
    """With standard output closed before the first write, nothing reaches stderr; status 141."""
    proc = subprocess.Popen([sys.executable, *argv], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    assert proc.stdout is not None and proc.stderr is not None
    proc.stdout.close()  # the reader is gone before the command has written anything
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=120) == EXIT_BROKEN_PIPE
    assert err == ""


def test_a_main_that_returns_keeps_its_status() -> None:
    """The guard changes nothing when the pipe stays open."""
    assert quiet_broken_pipe(lambda: 3)() == 3


def test_broken_pipe_inside_main_becomes_141() -> None:
    """A BrokenPipeError raised by main is the quiet status, not a traceback."""

    def main() -> int:
        raise BrokenPipeError(32, "Broken pipe")

    assert quiet_broken_pipe(main)() == EXIT_BROKEN_PIPE
