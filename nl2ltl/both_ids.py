""" "Make that both": a replace of ids taken back and its new ids added to the rule, so the rule
holds the ids it first named and those that replaced them ("Robot 7 shouldn't go to depot 1. No,
robot 8. Make that both." reads "Robots 7 and 8 shouldn't go to depot 1").

The words are :data:`nl2ltl.correction_cues.BOTH`; :func:`nl2ltl.corrections.parse_directive`
reads them as an ``undo`` with ``every`` set.
"""

from __future__ import annotations

from nl2ltl.amend import apply_directive
from nl2ltl.correction_lists import parse_directives
from nl2ltl.directive import Directive
from nl2ltl.reading import Correction, Skipped
from nl2ltl.schema import Environment
from nl2ltl.slot import Slot
from nl2ltl.statements import Statement

__all__ = ["both_kept"]


def both_kept(
    s: Statement,
    undone: Correction,
    slots: list[Slot],
    skipped: list[Skipped],
    env: Environment,
) -> Correction | None:
    """After ``undone`` (a replace) has been taken back from ``slots``, its new ids added to the
    rule it replaced them in; None where it was not a replace of ids or they fit nowhere."""
    made = [d for d in parse_directives(undone.statement.text.lower()) if d.kind == "replace"]
    if len(made) != 1 or not made[0].new:
        return None
    widen = Directive("widen", body=made[0].body, new=made[0].new)
    done = apply_directive(widen, s, slots, skipped, env)
    if done is None:
        return None
    return Correction(s, "widen", done.targets, f"both kept: {done.detail}")
