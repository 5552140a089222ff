"""Shield a PettingZoo Parallel environment, whose live agents all act at once.

Each parallel step is one shield step; its event is the union of the atoms of every acting
agent's event. The agents pick from their own masks, independently, so each agent's mask must keep
every combination of choices safe: the wrapper enumerates the joint actions, asks the shield about
their events, and masks a *box* inside the allowed ones (:func:`ltlshield.box.safe_box`): sets
of actions, one per agent, whose every combination is allowed. The box is safe and maximal (no
action left out can be put back), not always all that is allowed: with ``G !(up(a) & up(b))``
either ``a`` or ``b`` keeps ``up``, not both, though each alone would be safe.

>>> from pettingzoo.butterfly import cooperative_pong_v6
>>> def labels(env, agent):  # actions: 0 stay, 1 up, 2 down
...     return ["", f"up({agent})", f"down({agent})"]
>>> env = ShieldParallelWrapper(
...     cooperative_pong_v6.parallel_env(max_cycles=5),
...     ["G !(up(paddle_0) & up(paddle_1))"],
...     labels=labels,
... )
>>> obs, infos = env.reset(seed=0)
>>> infos["paddle_0"]["action_mask"], infos["paddle_1"]["action_mask"]
(array([1, 0, 1], dtype=int8), array([1, 1, 1], dtype=int8))
>>> obs, rewards, terminations, truncations, infos = env.step({"paddle_0": 1, "paddle_1": 1})
>>> infos["paddle_0"]["shield"]["replaced"][0], env.shield.violations
(1, ())
"""

from __future__ import annotations

import functools
import itertools
import math
import warnings
from collections.abc import Mapping, Sequence
from typing import Any, Literal

import numpy as np
from pettingzoo.utils.wrappers import BaseParallelWrapper

from ltlshield.box import safe_box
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
    with_mask,
)
from ltlshield.results import ClauseId
from ltlshield.shield import Shield

__all__ = ["ShieldParallelWrapper"]


def _no_masks(started: bool, what: str) -> str:
    if not started:
        return f"call reset() before {what}()"
    return f"no masks: the last reset() or step() raised; call reset() before {what}()"


class ShieldParallelWrapper(BaseParallelWrapper):
    """Mask each live agent's actions so that every joint action the agents pick is allowed.

    After ``reset`` and each ``step`` the wrapper labels every action of every live agent, forms
    the event of each joint action (the union of the agents' events), masks the joint actions the
    shield blocks (or the env's masks rule out), and gives each agent its side of a maximal box
    inside the allowed ones (see the module docstring). Where an agent's observation is a dict
    with an ``"action_mask"``, the mask is ANDed into a copy of it; otherwise it is in
    ``infos[agent]["action_mask"]`` (int8, ANDed with the env's own mask there if it gives one).
    :meth:`action_mask` returns it as bool. An agent whose env mask allows nothing (the waiting
    player of a turn-based env made parallel) does not act: it is not labelled, its action is
    passed on as given, and its mask stays all false.

    A joint action the shield allows is stepped as is, even when some agent's action is outside
    its mask. One the shield blocks has each agent whose action is outside its mask replaced by a
    random action of its mask (the result lies in the box, so it is allowed), or raises. Each
    agent's ``infos[agent]["shield"]`` holds ``replaced`` (``(requested, executed)`` or None)
    and ``violated`` (ids of the clauses the step violated); with ``info="full"`` also
    ``blocked`` (action -> ids of the clauses that kept it out of the box), ``violations`` and
    ``verdicts``; when every agent is done also ``episode`` and ``total``:
    ``{clause id: RuleCounts}`` (``blocked`` counts, per agent, the legal actions left out).

    Args:
        env: a PettingZoo ``ParallelEnv`` whose agents' action spaces are ``Discrete``.
        clauses: a :class:`~ltlshield.shield.Shield`, or anything its constructor accepts; the
            clauses are over the events of all agents.
        label: ``label(env, agent, action)`` is the event ``action`` of ``agent`` would cause
            now; ``env`` is the unwrapped environment.
        labels: instead of ``label``, ``labels(env, agent)`` gives the events of all of
            ``agent``'s actions at once.
        mode: ``"enforce"``, or ``"monitor"``: never change an action, leave the env's own
            masks as they are, and count what the shield would have blocked and what was
            violated.
        on_blocked_action: for a joint action the shield blocks (``"enforce"``): ``"replace"``
            (from the wrapper's generator, seeded by ``reset(seed=...)``) or ``"raise"`` a
            :class:`~ltlshield.errors.BlockedActionError` (nothing is stepped).
        on_all_blocked: when the shield blocks every joint action the env allows: ``"raise"``
            an :class:`~ltlshield.errors.AllActionsBlockedError`, or ``"warn"`` and allow all.
        info: ``"counts"`` or ``"full"``: what ``infos[agent]["shield"]`` holds (above).
        max_joint: the most joint actions (the product of the acting agents' action counts) to
            enumerate; past it ``reset`` and ``step`` raise a
            :class:`~ltlshield.errors.ShieldError`.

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
        max_joint: int = 4096,
    ) -> None:
        super().__init__(env)
        if isinstance(max_joint, bool) or not isinstance(max_joint, int) or max_joint < 1:
            raise ValueError(f"max_joint must be an int >= 1, got {max_joint!r}")
        self._core = Core(
            "ShieldParallelWrapper",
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
        self._max_joint = max_joint
        self._started = False
        self._order: tuple[Any, ...] | None = None  # the live agents; None until masks are made
        self._acting: tuple[Any, ...] = ()  # the live agents the env allows some action
        self._events: dict[Any, list[Event]] = {}
        self._joint = np.ones(0, dtype=bool)  # the shield's answer per joint action
        self._box: dict[Any, np.ndarray] = {}  # each live agent's mask
        self._blocked: dict[Any, dict[int, tuple[ClauseId, ...]]] = {}

    @property
    def shield(self) -> Shield:
        """The shield that judges the episode (one event per parallel step)."""
        return self._core.shield

    def counts(self) -> dict[str, dict[ClauseId, RuleCounts]]:
        """``{"episode": {clause id: RuleCounts}, "total": ...}`` (the episode under way, or the
        one that just ended until the next reset)."""
        return self._core.counts()

    def action_mask(self, agent: Any) -> np.ndarray:
        """A bool array over ``agent``'s actions (index ``i`` is action ``start + i``): its side
        of the box; any combination of the live agents' masked actions is allowed."""
        if self._order is None:
            raise ShieldError(_no_masks(self._started, "action_mask"))
        if agent not in self._box:
            raise ValueError(f"agent {agent!r} is not live; the live agents are {self._order}")
        return self._box[agent].copy()

    def reset(
        self, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict[Any, Any], dict[Any, dict[str, Any]]]:
        """Reset the environment and the shield; ``seed`` also seeds action replacement."""
        obs, infos = self.env.reset(seed=seed, options=options)
        self._core.reset(seed, started=self._started)
        self._started = True
        self._update(obs, infos)
        return self._out(obs, infos, {}, ())

    def step(self, actions: Mapping[Any, Any]) -> tuple[Any, Any, Any, Any, dict[Any, Any]]:
        """Step every live agent with its action (or a replacement); record the joint event."""
        order, core = self._order, self._core
        if order is None:
            raise ShieldError(_no_masks(self._started, "step"))
        if not order:
            raise ShieldError("the episode is over (every agent is done); call reset() first")
        missing = [a for a in order if a not in actions]
        extra = [a for a in actions if a not in self._box]
        if missing or extra:
            raise ValueError(
                f"actions must give one action for each live agent {list(order)}; "
                f"missing {missing}, not live {extra}"
            )
        for agent in order:
            space, action = self.env.action_space(agent), actions[agent]
            if action is None or isinstance(action, bool) or not space.contains(action):
                raise ValueError(f"action {action!r} of agent {agent!r} is not in {space}")
        acting = self._acting
        index = [int(actions[a]) - core.actions(a, self.env.action_space(a)).start for a in acting]
        executed = dict(actions)
        replaced: dict[Any, tuple[int, int]] = {}
        if core.enforce and acting and not self._joint[tuple(index)]:
            ids = core.blocked_by(self._joint_event(index))
            if core.raise_blocked:
                shown = {a: int(actions[a]) for a in acting}
                raise BlockedActionError(
                    f"the joint action {shown} is blocked by clauses {ids}; choose each agent's "
                    "action where action_mask(agent) is true",
                    action=shown,
                    blocked_by=ids,
                )
            for i, agent in enumerate(acting):
                box = self._box[agent]
                if not box[index[i]]:  # the agents inside their masks keep their actions
                    index[i] = int(core.rng.choice(np.flatnonzero(box)))
                    executed[agent] = core.actions(agent, self.env.action_space(agent))[index[i]]
                    replaced[agent] = (int(actions[agent]), executed[agent])
                    core.counters.replace(ids)
        event = self._joint_event(index)
        obs, rewards, terminations, truncations, infos = self.env.step(executed)
        result = core.shield.step(event)
        violated = result.violated + result.jointly
        core.counters.violate(violated)
        self._update(obs, infos)
        obs, infos = self._out(obs, infos, replaced, violated)
        return obs, rewards, terminations, truncations, infos

    # -- internals --------------------------------------------------------------------------

    def _joint_event(self, index: Sequence[int]) -> Event:
        """The union of the acting agents' events for their actions at ``index``."""
        parts = (self._events[a][i] for a, i in zip(self._acting, index, strict=True))
        return frozenset().union(*parts)

    def _update(self, obs: Mapping[Any, Any], infos: Mapping[Any, Mapping[str, Any]]) -> None:
        """After reset or a step: label the acting agents' actions and mask a box of them."""
        core, env = self._core, self.env
        self._blocked, self._events = {}, {}
        self._order = None  # until the masks are made (an error leaves none)
        order = tuple(env.agents)
        ranges = {a: core.actions(a, env.action_space(a)) for a in order}
        legal = {a: legal_mask(obs.get(a), infos.get(a), len(ranges[a])) for a in order}
        self._box = legal  # replaced for the acting agents below, when enforcing
        # an agent the env allows nothing (turn-based envs made parallel) does not act
        acting = self._acting = tuple(a for a in order if legal[a].any())
        if not acting:
            self._order = order
            return
        shape = tuple(len(ranges[a]) for a in acting)
        if math.prod(shape) > self._max_joint:
            raise ShieldError(
                f"the {len(acting)} acting agents have {math.prod(shape)} joint actions "
                f"({' x '.join(map(str, shape))}), more than max_joint={self._max_joint}; raise "
                "max_joint, or shield the env's AEC version with ShieldAECWrapper, which masks "
                "one agent at a time, exactly"
            )
        self._events = {a: core.events(env.unwrapped, a, ranges[a]) for a in acting}
        joint = self._joint = core.shield.mask(
            [frozenset().union(*c) for c in itertools.product(*self._events.values())]
        ).reshape(shape)
        axes = range(len(acting))
        legal_joint = functools.reduce(
            np.logical_and,
            [legal[a].reshape([-1 if k == d else 1 for k in axes]) for d, a in enumerate(acting)],
            np.ones(shape, dtype=bool),
        )
        allowed = joint & legal_joint
        box = safe_box(allowed)
        ref = box if allowed.any() else [legal[a] for a in acting]  # the left-out's partners
        for i, agent in enumerate(acting):
            self._blocked[agent] = {
                ranges[agent][v]: self._blocked_by(joint, i, v, ref)
                for v in np.flatnonzero(legal[agent] & ~box[i]).tolist()
            }
            core.counters.block(self._blocked[agent].values())
        if not allowed.any() and core.enforce:
            self._all_blocked([ranges[a] for a in acting], legal_joint)
            self._joint = np.ones(shape, dtype=bool)  # "warn": allow them all
        elif core.enforce:
            self._box.update(zip(acting, box, strict=True))
        self._order = order

    def _blocked_by(
        self, joint: np.ndarray, i: int, v: int, ref: Sequence[np.ndarray]
    ) -> tuple[ClauseId, ...]:
        """The clauses blocking the joint actions where acting agent ``i`` takes action index
        ``v`` and the others an action of ``ref``."""
        keep = [np.flatnonzero(m).tolist() for m in ref]
        keep[i] = [v]
        found: set[ClauseId] = set()
        for idx in itertools.product(*keep):
            if not joint[idx]:
                found.update(self._core.blocked_by(self._joint_event(idx)))
        return tuple(c for c in self._core.shield.ids if c in found)

    def _all_blocked(self, ranges: list[range], legal_joint: np.ndarray) -> None:
        """Every legal joint action is blocked: raise, or warn (the caller allows them all)."""
        core = self._core
        blocked = {
            tuple(r[k] for r, k in zip(ranges, idx, strict=True)): core.blocked_by(
                self._joint_event(idx)
            )
            for idx in zip(*(k.tolist() for k in np.nonzero(legal_joint)), strict=True)
        }
        shown = ", ".join(f"{a} by {ids}" for a, ids in list(blocked.items())[:4])
        more = ", ..." if len(blocked) > 4 else ""
        message = (
            f"all {len(blocked)} joint actions of {list(self._acting)} the env allows are "
            f"blocked after step {core.shield.steps} ({shown}{more})"
        )
        if core.raise_all_blocked:
            raise AllActionsBlockedError(
                message + "; allow them with on_all_blocked='warn'", blocked=blocked
            )
        warnings.warn(message + "; allowing all", AllActionsBlockedWarning, stacklevel=4)

    def _out(
        self,
        obs: Mapping[Any, Any],
        infos: Mapping[Any, Mapping[str, Any]],
        replaced: dict[Any, tuple[int, int]],
        violated: tuple[ClauseId, ...],
    ) -> tuple[dict[Any, Any], dict[Any, dict[str, Any]]]:
        """The env's observations and infos with each agent's mask and ``"shield"`` info."""
        core, ended = self._core, not self._order
        obs_out, infos_out = dict(obs), {}
        for agent, base in infos.items():
            info = dict(base)
            info["shield"] = core.shield_info(
                replaced.get(agent), violated, self._blocked.get(agent, {}), ended=ended
            )
            box = self._box.get(agent)
            if box is not None:
                own = obs.get(agent)
                if isinstance(own, Mapping) and "action_mask" in own:
                    obs_out[agent] = with_mask(own, box)
                else:
                    info["action_mask"] = info_mask(base, box)
            infos_out[agent] = info
        return obs_out, infos_out
