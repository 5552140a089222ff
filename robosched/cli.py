"""The ``robosched`` command line. Not built yet: the multi-robot logistics simulator and its schedulers is the work of issue 3."""

from __future__ import annotations

import sys
from collections.abc import Sequence

__all__ = ["main"]


def main(argv: Sequence[str] | None = None) -> int:
    """Say honestly that this command does not exist yet; exit status 2."""
    print(
        "robosched: not built yet (the multi-robot logistics simulator and its schedulers is tracked in issue 3); "
        "ltlshield's own command, 'ltlshield check', works today",
        file=sys.stderr,
    )
    return 2
