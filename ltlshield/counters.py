"""Per-rule counts of what a shielding wrapper did: actions it blocked, actions it replaced, rules
that were violated; per episode and in total.

The Gymnasium and PettingZoo wrappers keep one :class:`Counters` each and hand out its counts as
``{clause id: RuleCounts}`` dicts of immutable values.

>>> c = Counters(["no-lava", "key-first"])
>>> c.block([("no-lava",), ("no-lava", "key-first")])
>>> c.replace(("no-lava",))
>>> c.violate(("key-first",))
>>> c.violate(("key-first",))  # once per episode: a violated rule stays violated
>>> c.episode()["no-lava"]
RuleCounts(blocked=2, replaced=1, violated=0)
>>> c.end_episode()
>>> c.episode()["key-first"], c.total()["key-first"]
(RuleCounts(blocked=0, replaced=0, violated=0), RuleCounts(blocked=1, replaced=0, violated=1))
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from ltlshield.results import ClauseId

__all__ = ["Counters", "RuleCounts"]


@dataclass(frozen=True, slots=True)
class RuleCounts:
    """What a wrapper did about one rule.

    Attributes:
        blocked: actions the rule blocked, summed over the states at which an action was
            chosen (an action blocked at five steps counts five; the state an episode ends in
            chooses none); in monitor mode, the actions it would have blocked.
        replaced: actions the agent took while the rule blocked them, which the wrapper
            replaced by allowed ones.
        violated: episodes in which the rule was violated, or could no longer be met together
            with the others (at most one per episode: a violated rule stays violated).
    """

    blocked: int = 0
    replaced: int = 0
    violated: int = 0

    def __add__(self, other: RuleCounts) -> RuleCounts:
        return RuleCounts(
            self.blocked + other.blocked,
            self.replaced + other.replaced,
            self.violated + other.violated,
        )


class Counters:
    """Per-rule counts for the episode under way and for all episodes before it."""

    def __init__(self, ids: Iterable[ClauseId]) -> None:
        self._ids = tuple(ids)
        self._blocked: dict[ClauseId, int] = {}
        self._replaced: dict[ClauseId, int] = {}
        self._violated: set[ClauseId] = set()
        self._total = {cid: RuleCounts() for cid in self._ids}

    def block(self, blocked_by: Iterable[tuple[ClauseId, ...]]) -> None:
        """Count one step's blocked actions, given the ids that block each."""
        counts = self._blocked
        for ids in blocked_by:
            for cid in ids:
                counts[cid] = counts.get(cid, 0) + 1

    def replace(self, blocked_by: tuple[ClauseId, ...]) -> None:
        """Count a taken action, blocked by ``blocked_by``, that was replaced."""
        for cid in blocked_by:
            self._replaced[cid] = self._replaced.get(cid, 0) + 1

    def violate(self, ids: Iterable[ClauseId]) -> None:
        """Count rules violated at this step (each at most once per episode)."""
        self._violated.update(ids)

    def episode(self) -> dict[ClauseId, RuleCounts]:
        """The counts of the episode under way, for every rule."""
        return {
            cid: RuleCounts(
                self._blocked.get(cid, 0), self._replaced.get(cid, 0), int(cid in self._violated)
            )
            for cid in self._ids
        }

    def total(self) -> dict[ClauseId, RuleCounts]:
        """The counts of every episode so far, the one under way included."""
        episode = self.episode()
        return {cid: self._total[cid] + episode[cid] for cid in self._ids}

    def end_episode(self) -> None:
        """Add the episode under way to the totals and start a new one (counts are kept for
        rules that joined or left in between)."""
        episode = self.episode()
        self._total = {cid: self._total.get(cid, RuleCounts()) + episode[cid] for cid in self._ids}
        self._blocked.clear()
        self._replaced.clear()
        self._violated.clear()

    def set_ids(self, ids: Iterable[ClauseId]) -> None:
        """Follow the shield's clauses after one was added or removed."""
        self._ids = tuple(ids)
        for cid in self._ids:
            self._total.setdefault(cid, RuleCounts())
