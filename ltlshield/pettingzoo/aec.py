"""Shield a PettingZoo AEC environment, whose agents act one at a time.

Each ``step(action)`` of the acting agent records that agent's event, so the trace the clauses
judge interleaves every agent's actions in the order they were taken, and the mask of the agent
about to act is exact: an action is allowed iff the shield allows its event now.

>>> from pettingzoo.classic import tictactoe_v3
>>> CELL = ["corner", "edge", "corner", "edge", "centre", "edge", "corner", "edge", "corner"]
>>> def label(env, agent, action):
...     return f"mark({agent}, {CELL[action]})"
>>> env = ShieldAECWrapper(tictactoe_v3.env(), ["G !mark(player_2, centre)"], label)
>>> env.reset(seed=0)
>>> env.step(0)  # player_1 marks a corner; now player_2 may mark any free cell but the centre
>>> obs, reward, terminated, truncated, info = env.last()
>>> env.agent_selection, obs["action_mask"]
('player_2', array([0, 1, 1, 1, 0, 1, 1, 1, 1], dtype=int8))
>>> env.step(4)  # taken anyway: replaced by an allowed cell
>>> env.infos["player_2"]["shield"]["replaced"][0], env.shield.violations
(4, ())
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping
from typing import Any, Literal

import numpy as np
from pettingzoo.utils.wrappers import BaseWrapper

from ltlshield.counters import RuleCounts
from ltlshield.errors import (
    AllActionsBlockedError,
    AllActionsBlockedWarning,
    BlockedActionError,
    ShieldError,
)
from ltlshield.events import Event
from ltlshield.pettingzoo._core import (
    Clauses,
    Core,
    Label,
    Labels,
    info_mask,
    legal_mask,
    masks_in_obs,
    with_mask,
)
from ltlshield.results import ClauseId
from ltlshield.shield import Shield

__all__ = ["ShieldAECWrapper"]


class ShieldAECWrapper(BaseWrapper):
    """Mask the actions that would break a clause, one acting agent at a time.

    Before each turn the wrapper labels every action of the agent about to act
    (``env.agent_selection``) with the event it would cause, and masks those the shield blocks.
    Where the agent's observation is a dict with an ``"action_mask"`` (PettingZoo classic), the
    shield's mask is ANDed into a copy of it, so both the env's legality and the rules hold;
    otherwise it is in ``infos[agent]["action_mask"]`` (int8, ANDed with the env's own mask there
    if it gives one). :meth:`action_mask` returns it as bool. Only the acting agent is masked: the
    others' observations and infos are the env's own, as PettingZoo's convention has it.

    ``infos[agent]["shield"]`` holds ``replaced`` (``(requested, executed)`` or None) and
    ``violated`` (ids of the clauses it violated) for that agent's latest step; with
    ``info="full"`` also ``blocked`` (for the acting agent: action -> ids of the clauses blocking
    it; ``{}`` for the others), ``violations`` (``(step, clause id)`` pairs this episode) and
    ``verdicts``. Once every agent is done, each agent's has ``episode`` and ``total``:
    ``{clause id: RuleCounts}`` (see :mod:`ltlshield.counters`; ``blocked`` counts the legal
    actions a rule removed). ``step(None)`` of a done agent records nothing.

    Args:
        env: a PettingZoo ``AECEnv`` whose agents' action spaces are ``Discrete``.
        clauses: a :class:`~ltlshield.shield.Shield`, or anything its constructor accepts; the
            clauses are over every agent's events.
        label: ``label(env, agent, action)`` is the event ``action`` of ``agent`` would cause
            now; ``env`` is the unwrapped environment.
        labels: instead of ``label``, ``labels(env, agent)`` gives the events of all of
            ``agent``'s actions at once (one call per turn instead of one per action).
        mode: ``"enforce"`` masks and enforces; ``"monitor"`` never changes an action and leaves
            the env's own masks as they are (a fair unshielded baseline), while the counters
            count what the shield would have blocked and what was violated.
        on_blocked_action: when the agent takes an action the shield blocks (``"enforce"``):
            ``"replace"`` it by a random action of the mask (from the wrapper's generator,
            seeded by ``reset(seed=...)``), or ``"raise"`` a
            :class:`~ltlshield.errors.BlockedActionError` (nothing is stepped).
        on_all_blocked: when the shield blocks every action the env allows: ``"raise"`` an
            :class:`~ltlshield.errors.AllActionsBlockedError`, or ``"warn"``
            (:class:`~ltlshield.errors.AllActionsBlockedWarning`) and allow them all.
        info: ``"counts"`` or ``"full"``: what ``infos[agent]["shield"]`` holds (above).

    Raises:
        TypeError: an agent's action space is not ``Discrete``, or a label is not callable.
        ValueError: an option has an unknown value, or neither or both of ``label`` and
            ``labels`` are given.
    """

    def __init__(
        self,
        env: Any,
        clauses: Clauses,
        label: Label | None = None,
        *,
        labels: Labels | None = None,
        mode: Literal["enforce", "monitor"] = "enforce",
        on_blocked_action: Literal["replace", "raise"] = "replace",
        on_all_blocked: Literal["raise", "warn"] = "raise",
        info: Literal["counts", "full"] = "counts",
    ) -> None:
        super().__init__(env)
        self._core = Core(
            "ShieldAECWrapper",
            clauses,
            label,
            labels,
            mode=mode,
            on_blocked_action=on_blocked_action,
            on_all_blocked=on_all_blocked,
            info=info,
        )
        for agent in getattr(env, "possible_agents", ()):  # others are checked when they act
            self._core.actions(agent, env.action_space(agent))
        self._started = False
        self._ended = False  # every agent is done
        self._agent: Any = None  # the agent the mask is for; None when no live agent is to act
        self._events: list[Event] = []
        self._allowed = np.ones(0, dtype=bool)  # the shield's mask (all true when monitoring)
        self._mask = np.ones(0, dtype=bool)  # what the agent may take: allowed and legal
        self._blocked: dict[int, tuple[ClauseId, ...]] = {}
        self._last: dict[Any, tuple[tuple[int, int] | None, tuple[ClauseId, ...]]] = {}

    @property
    def shield(self) -> Shield:
        """The shield that judges the episode (all agents' events, in turn order)."""
        return self._core.shield

    def counts(self) -> dict[str, dict[ClauseId, RuleCounts]]:
        """``{"episode": {clause id: RuleCounts}, "total": ...}`` (the episode under way, or the
        one that just ended until the next reset)."""
        return self._core.counts()

    def action_mask(self, agent: Any) -> np.ndarray:
        """A bool array over ``agent``'s actions (index ``i`` is action ``start + i``): true =
        allowed now. For an agent that is not about to act: what it could take if it acted now,
        ANDed with the env's mask for it (all false in PettingZoo classic); all false when done."""
        if not self._started:
            raise ShieldError("call reset() before action_mask()")
        if agent == self._agent:
            return self._mask.copy()
        env = self.env
        if agent not in env.agents:
            raise ValueError(f"agent {agent!r} is not live; the live agents are {env.agents}")
        actions = self._core.actions(agent, env.action_space(agent))
        if env.terminations[agent] or env.truncations[agent]:
            return np.zeros(len(actions), dtype=bool)
        legal = self._legal(agent, len(actions))
        if not self._core.enforce:
            return legal
        events = self._core.events(env.unwrapped, agent, actions)
        return self._core.shield.mask(events) & legal

    def reset(self, seed: int | None = None, options: dict[str, Any] | None = None) -> None:
        """Reset the environment and the shield; ``seed`` also seeds action replacement."""
        self.env.reset(seed=seed, options=options)
        self._core.reset(seed, started=self._started)
        self._started = True
        self._ended = False
        self._last = {}
        self._update()

    def observe(self, agent: Any) -> Any:
        obs = self.env.observe(agent)
        if agent == self._agent and isinstance(obs, Mapping) and "action_mask" in obs:
            obs = with_mask(obs, self._allowed)
        return obs

    def step(self, action: Any) -> None:
        """Step the acting agent with ``action`` (or its replacement); record its event."""
        if not self._started:
            raise ShieldError("call reset() before step()")
        env, core = self.env, self._core
        if not env.agents:
            raise ShieldError("the episode is over (every agent is done); call reset() first")
        agent = env.agent_selection
        if env.terminations[agent] or env.truncations[agent]:
            env.step(action)  # a done agent's step(None): nothing happens, nothing is recorded
            self._update()
            return
        if agent != self._agent:
            raise ShieldError(
                f"no mask for agent {agent!r}: the last reset() or step() raised; call reset()"
            )
        space = env.action_space(agent)
        if action is None or isinstance(action, bool) or not space.contains(action):
            raise ValueError(f"action {action!r} of agent {agent!r} is not in {space}")
        actions = core.actions(agent, space)
        index = int(action) - actions.start
        replaced = None
        if core.enforce and not self._allowed[index]:
            ids = self._blocked.get(int(action)) or core.blocked_by(self._events[index])
            choices = np.flatnonzero(self._mask)
            if core.raise_blocked or not choices.size:
                raise BlockedActionError(
                    f"action {int(action)} of agent {agent!r} is blocked by clauses {ids}; "
                    f"choose one where action_mask({agent!r}) is true",
                    action=int(action),
                    blocked_by=ids,
                )
            index = int(core.rng.choice(choices))
            replaced = (int(action), actions[index])
            action = actions[index]
            core.counters.replace(ids)
        env.step(action)
        result = core.shield.step(self._events[index])
        violated = result.violated + result.jointly
        core.counters.violate(violated)
        self._last[agent] = (replaced, violated)
        self._update()

    # -- internals --------------------------------------------------------------------------

    def _legal(self, agent: Any, size: int) -> np.ndarray:
        env = self.env
        obs = env.observe(agent) if masks_in_obs(env.observation_space(agent)) else None
        return legal_mask(obs, env.infos.get(agent), size)

    def _update(self) -> None:
        """After reset or a step: mask the actions of the agent about to act; rebuild infos."""
        env, core = self.env, self._core
        self._agent = None
        self._blocked = {}
        live, terminations, truncations = env.agents, env.terminations, env.truncations
        if live and all(terminations[a] or truncations[a] for a in live):
            self._ended = True
        agent = env.agent_selection if live else None
        if agent is not None and not (terminations[agent] or truncations[agent]):
            actions = core.actions(agent, env.action_space(agent))
            events = core.events(env.unwrapped, agent, actions)
            allowed = core.shield.mask(events)
            legal = self._legal(agent, len(actions))
            self._blocked = {
                actions[i]: core.blocked_by(events[i])
                for i in np.flatnonzero(legal & ~allowed).tolist()
            }
            core.counters.block(self._blocked.values())
            if not core.enforce:
                allowed[:] = True
            elif legal.any() and not (allowed & legal).any():
                shown = ", ".join(f"{a} by {ids}" for a, ids in list(self._blocked.items())[:4])
                more = ", ..." if len(self._blocked) > 4 else ""
                message = (
                    f"all {len(self._blocked)} actions agent {agent!r} may take are blocked "
                    f"after step {core.shield.steps} ({shown}{more})"
                )
                if core.raise_all_blocked:
                    blocked, self._blocked = self._blocked, {}
                    self.infos = self._infos()
                    raise AllActionsBlockedError(
                        message + "; allow them with on_all_blocked='warn'", blocked=blocked
                    )
                warnings.warn(message + "; allowing all", AllActionsBlockedWarning, stacklevel=3)
                allowed[:] = True
            self._agent, self._events = agent, events
            self._allowed, self._mask = allowed, allowed & legal
        self.infos = self._infos()

    def _infos(self) -> dict[Any, dict[str, Any]]:
        """The env's infos with each agent's ``"shield"`` and the acting agent's mask."""
        env, core = self.env, self._core
        out = {}
        for agent, base in env.infos.items():
            info = dict(base)
            replaced, violated = self._last.get(agent, (None, ()))
            acting = agent == self._agent
            info["shield"] = core.shield_info(
                replaced, violated, self._blocked if acting else {}, ended=self._ended
            )
            if acting and not masks_in_obs(env.observation_space(agent)):
                info["action_mask"] = info_mask(base, self._allowed)
            out[agent] = info
        return out
