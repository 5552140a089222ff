"""The ``robosched`` command line (not built yet: issue 3)."""

from __future__ import annotations

import sys
from collections.abc import Sequence

__all__ = ["main"]


def main(argv: Sequence[str] | None = None) -> int:
    """Say plainly that this command does not exist yet; exit status 2."""
    print("robosched: not built yet (issue 3); 'ltlshield check' works today", file=sys.stderr)
    return 2
