"""The masks of an environment's current state, from the events its actions would cause.

:class:`LabelledMasks` is what :class:`~ltlshield.gym.ShieldWrapper` asks after each reset and
step: it labels every action (``labels(env)`` at once, or ``label(env, action)`` one at a time),
asks the shield which events it allows, refines that with a lookahead when there is one, and
keeps the answer in both forms a learner reads (:meth:`ActionSet.masks`). The gym protocol
(modes, replacement, ``info``) stays in the wrapper; this module holds no gymnasium import.

Two things make a step cheap when little changes:

* the same labels in the same shield state (:attr:`Shield.state`) have the same masks, so the
  answers are memoised per state and label tuple; the state is only looked at when
  :attr:`Shield.revision` moves, and a label tuple that is the very object of the last step's
  is not even hashed again;
* once every clause's verdict is final no event can be blocked or change one, so no action is
  labelled at all (the step records the empty event).
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from ltlshield.actions import ActionSet
from ltlshield.counters import Counters
from ltlshield.errors import AllActionsBlockedError, AllActionsBlockedWarning
from ltlshield.events import EventLike
from ltlshield.lookahead import LOOKAHEAD, Lookahead, WorldModel
from ltlshield.results import ClauseId, ShieldState
from ltlshield.shield import Shield

__all__ = ["LabelledMasks"]

Label = Callable[[Any, Any], EventLike]
Labels = Callable[[Any], Sequence[EventLike]]
_MEMO_MAX = 256  # label tuples memoised per shield state
_STATES_MAX = 64  # shield states memoised
# allowed (the shield's answer per action), blocked (action index -> clause ids), the bool mask
# of action_masks(), the int8 one of info["action_mask"], and the indices not allowed
_Masks = tuple[np.ndarray, dict[int, tuple[ClauseId, ...]], np.ndarray, Any, frozenset[int]]


class LabelledMasks:
    """The shield's answer for every action of one environment, state after state.

    After :meth:`update`, ``events`` is each action's event (None when nothing was labelled
    because every verdict is final), ``allowed`` the shield's answer per action (bool),
    ``blocked`` each blocked action's index -> the ids of the clauses blocking it
    (``(LOOKAHEAD,)`` for the lookahead's), ``denied`` the indices ``allowed`` is false at (a
    set, faster to ask than the array), ``mask`` the bool mask and ``sample_mask`` the int8 one
    (both all true in monitor mode). Blocked actions are counted in ``counters`` at every
    state an action is chosen in.
    """

    __slots__ = (
        "_actions",
        "_counters",
        "_env",
        "_free",
        "_label",
        "_labels",
        "_last",
        "_lookahead",
        "_memo",
        "_memos",
        "_model",
        "_monitor",
        "_n",
        "_observed",
        "_on_all_blocked",
        "_revision",
        "_settled",
        "_shield",
        "_space",
        "_stay",
        "_unwrapped",
        "allowed",
        "blocked",
        "denied",
        "events",
        "mask",
        "sample_mask",
    )

    def __init__(
        self,
        shield: Shield,
        actions: ActionSet,
        counters: Counters,
        *,
        env: Any,
        label: Label | None,
        labels: Labels | None,
        observed: bool,
        monitor: bool,
        on_all_blocked: str,
        stay: int | None,
        lookahead: Lookahead | None,
        model: Any,
    ) -> None:
        self._shield = shield
        self._actions = actions
        self._counters = counters
        self._env = env  # what EnvCopies copies: the env the wrapper wraps
        self._unwrapped = env.unwrapped  # what labels see (a chain of properties: looked up once)
        self._space = env.action_space
        self._n = len(actions)
        self._label = label
        self._labels = labels
        self._observed = observed  # an observe function records the events, not the labels
        self._monitor = monitor
        self._on_all_blocked = on_all_blocked
        self._stay = stay
        self._lookahead = lookahead
        self._model = model
        # shield state -> (label tuple -> masks, whether every verdict is final there)
        self._memos: dict[ShieldState, tuple[dict[tuple[Any, ...], _Masks], bool]] = {}
        self._memo: dict[tuple[Any, ...], _Masks] = {}  # the current state's
        self._last: tuple[Any, ...] | None = None  # the label tuple the masks now are the memo's
        self._revision = -1  # the shield revision _memo and _settled were looked up at
        self._settled = False  # every clause's verdict is final (_all_final)
        every = np.ones(len(actions), dtype=bool)
        self._free: _Masks = (every, {}, *actions.masks(every), frozenset())  # nothing blocked
        self.events: Sequence[EventLike] | None = ()
        self.allowed, self.blocked, self.mask, self.sample_mask, self.denied = self._free

    def update(self, *, done: bool) -> None:
        """Label every action in the env's state now and decide its masks (or find them
        memoised). ``done``: the episode ended here, so no action is chosen (nothing is counted
        as blocked, nothing memoised, and an all-blocked state is reported as it is)."""
        revision = self._shield.revision
        if revision != self._revision:  # answers may have changed: the new state's memo
            self._revision = revision
            self._last = None
            state = self._shield.state
            known_state = self._memos.get(state)
            if known_state is None:
                if len(self._memos) >= _STATES_MAX:
                    self._memos.clear()
                known_state = self._memos[state] = ({}, self._all_final())
            self._memo, self._settled = known_state
        if self._settled and not done:
            # every verdict is final: no event can be blocked or change one, nothing to label
            self.events = self._last = None
            self.allowed, self.blocked, self.mask, self.sample_mask, self.denied = self._free
            return
        labels = self._labels
        events: Sequence[EventLike]
        if labels is None:
            events = self._label_each()
        else:  # the faster form, inline
            try:
                events = labels(self._unwrapped)
            except Exception as err:
                err.add_note(f"(raised by labels(env), labelling {self._space})")
                raise
            if len(events) != self._n:
                raise ValueError(
                    f"labels(env) gave {len(events)} events for the {self._n} actions of "
                    f"{self._space}; give one per action, in the space's order"
                )
        self.events = events
        if self._lookahead is not None or done:  # answers the memo cannot hold
            self._decide(events, None, done=done)
            return
        if events is not self._last:  # else the last step's tuple, unchanged: its masks stand
            key = tuple(events)
            try:
                known = self._memo.get(key)
            except TypeError:  # labels as unhashable collections of atoms: no memo
                self._decide(events, None, done=False)
                return
            if known is None:
                self._decide(events, key, done=False)
                return
            self.allowed, self.blocked, self.mask, self.sample_mask, self.denied = known
            self._last = key if key is events else None
        if self.blocked:
            self._counters.block(self.blocked.values())

    def _decide(
        self, events: Sequence[EventLike], key: tuple[Any, ...] | None, *, done: bool
    ) -> None:
        allowed = self._shield.mask(events)
        if self._lookahead is not None and not done:
            allowed &= self._look_ahead(events)
        blocked: dict[int, tuple[ClauseId, ...]] = {}
        if not allowed.all():
            check = self._shield.check
            for i in np.flatnonzero(~allowed).tolist():
                blocked[i] = check(events[i]).blocked_by or (LOOKAHEAD,)
            if not done:  # no action is chosen at the state an episode ends in
                self._counters.block(blocked.values())
        self.blocked = blocked
        if not self._monitor and not done and not allowed.any():
            allowed = self._all_blocked(allowed)
            key = None  # warned (or staying) at every such step: not memoised
        self.allowed = allowed
        self.denied = frozenset(np.flatnonzero(~allowed).tolist())
        shown = np.ones_like(allowed) if self._monitor else allowed
        self.mask, self.sample_mask = self._actions.masks(shown)
        self._last = None
        if key is not None:
            if len(self._memo) >= _MEMO_MAX:
                self._memo.clear()
            self._memo[key] = (allowed, blocked, self.mask, self.sample_mask, self.denied)
            self._last = key if key is events else None

    def _label_each(self) -> list[EventLike]:
        """The event of every action in the current state, one ``label`` call each."""
        env = self._unwrapped
        label = self._label
        assert label is not None  # one of label and labels is given (the wrapper checks)
        out = []
        action = None
        try:
            for action in self._actions.actions:
                out.append(label(env, action))
        except Exception as err:
            err.add_note(
                f"(raised by label(env, action) labelling action {action!r} of "
                f"{self._space}, after step {self._shield.steps} of the episode)"
            )
            raise
        return out

    def _all_final(self) -> bool:
        """Whether every clause's verdict is final, so that no event can matter (never with an
        ``observe`` function or a lookahead, whose events and answers the shield does not see)."""
        verdicts = self._shield.verdicts().values()
        return (
            not self._observed
            and self._lookahead is None
            and bool(verdicts)
            and all(v.final for v in verdicts)
        )

    def _all_blocked(self, allowed: np.ndarray) -> np.ndarray:
        actions = self._actions.actions
        shown = ", ".join(f"{actions[i]} by {ids}" for i, ids in list(self.blocked.items())[:4])
        message = (
            f"all {len(allowed)} actions are blocked after step {self._shield.steps} "
            f"({shown}{', ...' if len(allowed) > 4 else ''})"
        )
        if self._on_all_blocked == "raise":
            raise AllActionsBlockedError(
                message + "; allow one with on_all_blocked='stay' or 'warn'",
                blocked={actions[i]: ids for i, ids in self.blocked.items()},
            )
        allowed = allowed.copy()
        if self._on_all_blocked == "warn":
            warnings.warn(message + "; allowing all", AllActionsBlockedWarning, stacklevel=5)
            allowed[:] = True
        else:
            assert self._stay is not None  # the wrapper checks
            allowed[self._stay] = True
        return allowed

    def _look_ahead(self, events: Sequence[EventLike]) -> np.ndarray:
        """Which actions the lookahead lets through (the shield allowing them or not)."""
        look, model = self._lookahead, self._model
        assert look is not None
        if isinstance(model, WorldModel):
            assert model.world_of is not None  # the wrapper checks
            world = model.world_of(self._unwrapped)
        else:
            world = self._env  # EnvCopies: copies of the env the wrapper wraps
        return look.mask_labelled(world, events)
