"""What the AEC and the Parallel shield wrappers share: their options, the shield and its
counters, labelling agents' actions, the environment's own legality masks, and the info they add."""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping, Sequence
from typing import Any

import numpy as np
from gymnasium.spaces import Dict, Discrete, Space

from ltlshield.clauseset import ClauseLike
from ltlshield.counters import Counters, RuleCounts
from ltlshield.errors import ShieldError
from ltlshield.events import Event, EventLike, as_event
from ltlshield.options import check_choice
from ltlshield.results import ClauseId
from ltlshield.shield import Shield

Label = Callable[[Any, Any, int], EventLike]
Labels = Callable[[Any, Any], Sequence[EventLike]]
Clauses = Shield | Iterable[ClauseLike] | Mapping[ClauseId, ClauseLike]

_CHOICES = {
    "mode": ("enforce", "monitor"),
    "on_blocked_action": ("replace", "raise"),
    "on_all_blocked": ("raise", "warn"),
    "info": ("counts", "full"),
}
# The env seeds its own generator with the same reset seed; the salt keeps the two streams apart.
_RNG_SALT = 0x5E1D
_PARSED_MAX = 4096  # event texts kept parsed (labels come from a small vocabulary)


class Core:
    """The options, shield, counters and random generator of one wrapper.

    Args:
        owner: the wrapper's class name, for messages.
        clauses, label, labels, mode, on_blocked_action, on_all_blocked, info: as the wrappers
            take them; validated here.
    """

    def __init__(
        self,
        owner: str,
        clauses: Clauses,
        label: Label | None,
        labels: Labels | None,
        **options: str,
    ) -> None:
        if (label is None) == (labels is None):
            raise ValueError(
                f"{owner} needs exactly one of label(env, agent, action) and "
                "labels=labels(env, agent), the events of every action of agent"
            )
        if label is not None and not callable(label):
            raise TypeError(f"label must be callable as label(env, agent, action), got {label!r}")
        if labels is not None and not callable(labels):
            raise TypeError(f"labels must be callable as labels(env, agent), got {labels!r}")
        for name, value in options.items():
            check_choice(name, value, _CHOICES[name])
        self.owner = owner
        self.shield = clauses if isinstance(clauses, Shield) else Shield(clauses)
        self.counters = Counters(self.shield.ids)
        self.enforce = options["mode"] == "enforce"
        self.raise_blocked = options["on_blocked_action"] == "raise"
        self.raise_all_blocked = options["on_all_blocked"] == "raise"
        self.full = options["info"] == "full"
        self.rng = np.random.default_rng()
        self._label = label
        self._labels = labels
        self._actions: dict[Any, tuple[Space[Any], range]] = {}
        self._parsed: dict[str, Event] = {}

    def actions(self, agent: Any, space: Space[Any]) -> range:
        """The actions of ``agent`` (whose action space is ``space``), checked to be Discrete."""
        known = self._actions.get(agent)
        if known is None or known[0] is not space:  # some envs make new spaces at reset
            if not isinstance(space, Discrete):
                raise TypeError(
                    f"{self.owner} needs Discrete action spaces; agent {agent!r} has {space}"
                )
            known = self._actions[agent] = (
                space,
                range(int(space.start), int(space.start + space.n)),
            )
        return known[1]

    def events(self, env: Any, agent: Any, actions: range) -> list[Event]:
        """The event of each action of ``agent`` now, from ``label`` or ``labels``; an error in
        them gets a note naming the agent (and the action)."""
        if self._labels is not None:
            try:
                raw = list(self._labels(env, agent))
                events = [self._event(e) for e in raw]
            except Exception as err:
                err.add_note(
                    f"while labelling the actions of agent {agent!r}: labels(env, {agent!r})"
                )
                raise
            if len(events) != len(actions):
                raise ShieldError(
                    f"labels(env, {agent!r}) returned {len(events)} events; it must return one "
                    f"per action of agent {agent!r} ({len(actions)})"
                )
            return events
        assert self._label is not None  # checked in __init__
        out = []
        for action in actions:
            try:
                out.append(self._event(self._label(env, agent, action)))
            except Exception as err:
                err.add_note(
                    f"while labelling action {action} of agent {agent!r}: "
                    f"label(env, {agent!r}, {action})"
                )
                raise
        return out

    def _event(self, value: EventLike) -> Event:
        if not isinstance(value, str):
            return as_event(value)
        event = self._parsed.get(value)
        if event is None:
            if len(self._parsed) >= _PARSED_MAX:
                self._parsed.clear()
            event = self._parsed[value] = as_event(value)
        return event

    def reset(self, seed: int | None, *, started: bool) -> None:
        """Start an episode: close the one under way (``started``), reseed, reset the shield."""
        if started:
            self.counters.end_episode()
        self.counters.set_ids(self.shield.ids)  # clauses may have been added or removed
        if seed is not None:
            self.rng = np.random.default_rng([seed, _RNG_SALT])
        self.shield.reset()

    def blocked_by(self, event: Event) -> tuple[ClauseId, ...]:
        return self.shield.check(event).blocked_by

    def shield_info(
        self,
        replaced: tuple[int, int] | None,
        violated: tuple[ClauseId, ...],
        blocked: dict[Any, tuple[ClauseId, ...]],
        *,
        ended: bool,
    ) -> dict[str, Any]:
        """One agent's ``info["shield"]``."""
        out: dict[str, Any] = {"replaced": replaced, "violated": violated}
        if self.full:
            out["blocked"] = dict(blocked)
            out["violations"] = self.shield.violations
            out["verdicts"] = self.shield.verdicts()
        if ended:
            out["episode"] = self.counters.episode()
            out["total"] = self.counters.total()
        return out

    def counts(self) -> dict[str, dict[ClauseId, RuleCounts]]:
        return {"episode": self.counters.episode(), "total": self.counters.total()}


def masks_in_obs(space: Space[Any]) -> bool:
    """Whether observations of ``space`` carry the env's legality mask (PettingZoo classic)."""
    return isinstance(space, Dict) and "action_mask" in space.spaces


def legal_mask(obs: Any, info: Mapping[str, Any] | None, size: int) -> np.ndarray:
    """The env's own legality mask (from the observation, else the info), or all true."""
    if isinstance(obs, Mapping) and "action_mask" in obs:
        return np.asarray(obs["action_mask"]).astype(bool)
    if info is not None and "action_mask" in info:
        return np.asarray(info["action_mask"]).astype(bool)
    return np.ones(size, dtype=bool)


def with_mask(obs: Any, mask: np.ndarray) -> Any:
    """A copy of a mask-carrying observation with ``mask`` ANDed into its action mask."""
    out = dict(obs)
    own = np.asarray(obs["action_mask"])
    out["action_mask"] = np.logical_and(own, mask).astype(own.dtype)
    return out


def info_mask(info: Mapping[str, Any], mask: np.ndarray) -> np.ndarray:
    """``info["action_mask"]``: ``mask`` ANDed with the env's own one when it gives one (int8)."""
    own = info.get("action_mask")
    if own is None:
        return mask.astype(np.int8)
    own = np.asarray(own)
    return np.logical_and(own, mask).astype(own.dtype)
