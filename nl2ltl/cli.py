"""The ``nl2ltl`` command line. Not built yet: translating operators' rules in plain English to clauses is the work of issue 4."""

from __future__ import annotations

import sys
from collections.abc import Sequence

__all__ = ["main"]


def main(argv: Sequence[str] | None = None) -> int:
    """Say honestly that this command does not exist yet; exit status 2."""
    print(
        "nl2ltl: not built yet (translating operators' rules in plain English to clauses is tracked in issue 4); "
        "ltlshield's own command, 'ltlshield check', works today",
        file=sys.stderr,
    )
    return 2
