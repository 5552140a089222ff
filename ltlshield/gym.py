"""Shield a Gymnasium environment with a ``Discrete`` action space (the optional ``gym`` extra).

:class:`ShieldWrapper` asks ``label(env, action)`` which event each action would cause in the
current state, masks the actions the shield blocks, and records one event per step, so the trace
the clauses judge is the episode itself.

Example (a 4x4 FrozenLake; actions 0 left, 1 down, 2 right, 3 up; the cell below (0, 1) is a hole):

>>> import gymnasium
>>> def label(env, action):
...     row, col = divmod(int(env.s), env.ncol)
...     row, col = [(row, col - 1), (row + 1, col), (row, col + 1), (row - 1, col)][action]
...     row, col = min(max(row, 0), env.nrow - 1), min(max(col, 0), env.ncol - 1)
...     return "hole" if env.desc[row, col] == b"H" else ""
>>> env = ShieldWrapper(gymnasium.make("FrozenLake-v1", is_slippery=False), ["G !hole"], label)
>>> obs, info = env.reset(seed=0)
>>> obs, reward, terminated, truncated, info = env.step(2)
>>> info["action_mask"], info["shield"]["blocked"]
(array([1, 0, 1, 1], dtype=int8), {1: (0,)})
>>> env.action_masks()
array([ True, False,  True,  True])
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Iterable, Mapping
from typing import Any, Literal, SupportsFloat

import numpy as np

try:
    import gymnasium
    from gymnasium.spaces import Discrete
except ImportError as err:  # the optional extra is missing
    raise ImportError(
        "ltlshield.gym needs Gymnasium, an optional extra: pip install '.[gym]' in the "
        "ltlshield checkout (or pip install 'gymnasium>=1,<2')"
    ) from err

from ltlshield.errors import (
    AllActionsBlockedError,
    AllActionsBlockedWarning,
    BlockedActionError,
    ShieldError,
    UnknownAtomWarning,
)
from ltlshield.events import EventLike
from ltlshield.lookahead import LOOKAHEAD, EnvCopies, Lookahead, WorldModel, WorldModelError
from ltlshield.results import ClauseId
from ltlshield.shield import ClauseLike, Shield
from ltlshield.vocabulary import Vocabulary, VocabularyLike

__all__ = [
    "AllActionsBlockedError",
    "AllActionsBlockedWarning",
    "BlockedActionError",
    "ShieldWrapper",
]

Label = Callable[[Any, int], EventLike]
Observe = Callable[[Any, Any, dict[str, Any]], EventLike]

_ON_ALL_BLOCKED = ("raise", "warn", "stay")
_ON_BLOCKED_ACTION = ("raise", "replace")
# The env seeds its own generator with the same reset seed; the salt keeps the two streams apart.
_RNG_SALT = 0x5E1D


class ShieldWrapper(gymnasium.Wrapper):
    """Mask the actions that would break a clause, and record the episode as the shield's trace.

    After ``reset`` and each ``step`` the wrapper asks ``label`` for the event of every action,
    and an action is allowed iff :meth:`Shield.allows` its event. The mask is returned by
    :meth:`action_masks` (bool, the SB3-contrib ``MaskablePPO`` convention) and put in
    ``info["action_mask"]`` (int8, so ``env.action_space.sample(mask=info["action_mask"])``
    works). ``info["shield"]`` holds ``blocked`` (action -> ids of the clauses blocking it),
    ``replaced`` (``(requested, executed)`` or None), ``violated`` (clauses this step violated),
    ``violations`` (``(step, clause id)`` pairs this episode) and ``verdicts`` (clause id ->
    :class:`~ltlshield.automaton.Verdict`). At a terminal state the mask is reported as is.

    With ``lookahead=k`` (``k >= 1``) and a ``model`` of the world, an action the shield allows
    is also blocked when no run of ``k`` further actions the model offers keeps the clauses
    satisfiable (or ends the episode with every clause met): see :mod:`ltlshield.lookahead`.
    ``blocked`` lists such an action as blocked by ``(LOOKAHEAD,)``
    (:data:`ltlshield.lookahead.LOOKAHEAD`).

    Args:
        env: an environment whose action space is ``Discrete``.
        clauses: a :class:`~ltlshield.shield.Shield`, or anything its constructor accepts.
        label: ``label(env, action)`` is the event ``action`` would cause now; ``env`` is the
            unwrapped environment, so its attributes describe the current state.
        observe: ``observe(env, obs, info)`` is the event to record after a step, when it
            can differ from the prediction; by default the label of the action taken.
        on_all_blocked: when every action is blocked: ``"raise"`` an
            :class:`AllActionsBlockedError`, ``"warn"`` and allow all, or ``"stay"``: allow
            ``stay_action`` only.
        stay_action: the action ``"stay"`` allows; required by it and rejected otherwise.
        on_blocked_action: when the agent takes a blocked action anyway: ``"replace"`` it with
            a random allowed one (from the wrapper's generator, seeded by ``reset(seed=...)``),
            or ``"raise"`` a :class:`BlockedActionError`.
        vocabulary: the atoms labels can produce, given to the :class:`Shield` it builds, which
            warns at once about a clause that mentions an atom outside it.
        warn_unseen_after: after this many steps (counted over all episodes), warn with an
            :class:`~ltlshield.errors.UnknownAtomWarning` about every clause none of whose
            atoms any label has produced so far: such a clause has never been able to block
            anything, usually because ``label`` spells its atoms otherwise. ``None``: never.
        lookahead: how many further actions to search after each action (0: none, the
            shield's own answer).
        model: what actions cause, for ``lookahead >= 1``: a
            :class:`~ltlshield.lookahead.WorldModel` with ``world_of`` (the world value of the
            unwrapped env), or :class:`~ltlshield.lookahead.EnvCopies` (deep copies of the
            wrapped env, stepped). Its event for each action must be the label's.

    Raises:
        TypeError: the action space is not ``Discrete`` or a callback is not callable.
        ValueError: an option has an unknown value, or ``stay_action`` does not fit.
        WorldModelError: (in ``reset`` and ``step``) the model leaves out an action, answers
            one outside the action space, or gives an action another event than ``label``.
    """

    def __init__(
        self,
        env: gymnasium.Env,
        clauses: Shield | Iterable[ClauseLike] | Mapping[ClauseId, ClauseLike],
        label: Label,
        *,
        observe: Observe | None = None,
        on_all_blocked: Literal["raise", "warn", "stay"] = "raise",
        stay_action: int | None = None,
        on_blocked_action: Literal["raise", "replace"] = "replace",
        vocabulary: Vocabulary | VocabularyLike | None = None,
        warn_unseen_after: int | None = 1000,
        lookahead: int = 0,
        model: WorldModel | EnvCopies | None = None,
    ) -> None:
        super().__init__(env)
        space = env.action_space
        if not isinstance(space, Discrete):
            raise TypeError(f"ShieldWrapper needs a Discrete action space, got {space}")
        if not callable(label):
            raise TypeError(f"label must be callable as label(env, action), got {label!r}")
        if observe is not None and not callable(observe):
            raise TypeError(f"observe must be callable as observe(env, obs, info), got {observe!r}")
        if on_all_blocked not in _ON_ALL_BLOCKED:
            raise ValueError(
                f"on_all_blocked must be 'raise', 'warn' or 'stay', got {on_all_blocked!r}"
            )
        if on_blocked_action not in _ON_BLOCKED_ACTION:
            raise ValueError(
                f"on_blocked_action must be 'raise' or 'replace', got {on_blocked_action!r}"
            )
        if on_all_blocked == "stay":
            if stay_action is None:
                raise ValueError("on_all_blocked='stay' needs stay_action, the action to allow")
            if isinstance(stay_action, bool) or not space.contains(stay_action):
                raise ValueError(f"stay_action must be an action of {space}, got {stay_action!r}")
        elif stay_action is not None:
            raise ValueError("stay_action is only used with on_all_blocked='stay'")
        if warn_unseen_after is not None and (
            isinstance(warn_unseen_after, bool)
            or not isinstance(warn_unseen_after, int)
            or warn_unseen_after < 1
        ):
            raise ValueError(
                f"warn_unseen_after must be an int >= 1 or None, got {warn_unseen_after!r}"
            )
        if isinstance(lookahead, bool) or not isinstance(lookahead, int) or lookahead < 0:
            raise ValueError(f"lookahead must be an int >= 0, got {lookahead!r}")
        if model is not None and not isinstance(model, WorldModel | EnvCopies):
            raise TypeError(f"model must be a WorldModel or EnvCopies, got {model!r}")
        if lookahead and model is None:
            raise ValueError(
                "lookahead needs a model of what actions cause: model=WorldModel(...) or "
                "model=EnvCopies(label)"
            )
        if model is not None and not lookahead:
            raise ValueError("model is only used with lookahead >= 1")
        if isinstance(model, WorldModel) and model.world_of is None:
            raise ValueError(
                "a WorldModel in ShieldWrapper needs world_of, the world value of the env: "
                "WorldModel(outcomes, world_of=...)"
            )
        if isinstance(clauses, Shield):
            if vocabulary is not None:
                raise ValueError(
                    "give the vocabulary to the Shield you built: Shield(clauses, vocabulary=...)"
                )
            self._shield = clauses
        else:
            self._shield = Shield(clauses, vocabulary=vocabulary)
        self._warn_unseen_after = warn_unseen_after
        self._steps_taken = 0
        self._label = label
        self._observe = observe
        self._on_all_blocked = on_all_blocked
        self._stay = None if stay_action is None else int(stay_action)
        self._on_blocked_action = on_blocked_action
        self._actions = range(int(space.start), int(space.start + space.n))
        self._rng = np.random.default_rng()
        self._events: list[EventLike] = []
        self._blocked: dict[int, tuple[ClauseId, ...]] = {}
        self._mask: np.ndarray | None = None  # None until reset, and after all were blocked
        self._model = model
        self._lookahead = (
            None
            if model is None
            else Lookahead(self._shield, model, depth=lookahead, actions=self._actions)
        )

    @property
    def shield(self) -> Shield:
        """The shield that judges the episode."""
        return self._shield

    @property
    def lookahead(self) -> Lookahead | None:
        """The lookahead that refines the mask (None without ``lookahead=``)."""
        return self._lookahead

    def action_masks(self) -> np.ndarray:
        """A bool array over the actions (index ``i`` is action ``start + i``): true = allowed."""
        return self._current_mask("action_masks").copy()

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[Any, dict[str, Any]]:
        """Reset the environment and the shield; ``seed`` also seeds action replacement."""
        obs, info = self.env.reset(seed=seed, options=options)
        if seed is not None:
            self._rng = np.random.default_rng([seed, _RNG_SALT])
        self._shield.reset()
        self._update(done=False)
        return obs, self._info(info, None, ())

    def step(self, action: Any) -> tuple[Any, SupportsFloat, bool, bool, dict[str, Any]]:
        """Step with ``action`` (or its replacement) and record the event it caused."""
        mask = self._current_mask("step")
        if not self.action_space.contains(action):
            raise ValueError(f"action {action!r} is not in {self.action_space}")
        index = int(action) - self._actions.start
        replaced = None
        if not mask[index]:
            blocked_by = self._blocked.get(int(action), ())
            allowed = np.flatnonzero(mask)
            if self._on_blocked_action == "raise" or not allowed.size:
                raise BlockedActionError(
                    f"action {int(action)} is blocked by clauses {blocked_by}; "
                    "choose one where action_masks() is true",
                    action=int(action),
                    blocked_by=blocked_by,
                )
            index = int(self._rng.choice(allowed))
            replaced = (int(action), self._actions[index])
        obs, reward, terminated, truncated, info = self.env.step(self._actions[index])
        if self._observe is None:
            event = self._events[index]
        else:
            event = self._observe(self.env.unwrapped, obs, info)
        result = self._shield.step(event)
        self._steps_taken += 1
        if self._steps_taken == self._warn_unseen_after:
            self._warn_unseen()
        self._update(done=terminated or truncated)
        return obs, reward, terminated, truncated, self._info(info, replaced, result.violated)

    # -- internals --------------------------------------------------------------------------

    def _warn_unseen(self) -> None:
        """Warn about each clause none of whose atoms any label or recorded event has carried."""
        seen = Vocabulary(self._shield.atoms_seen())
        for cid in self._shield.ids:
            formula = self._shield.formula(cid)
            atoms = sorted(formula.atoms(), key=str)
            if atoms and not any(seen.covers(a) for a in atoms):
                warnings.warn(
                    f"after {self._steps_taken} steps no label has produced any atom of clause "
                    f"{cid!r} ({formula}): {', '.join(map(seen.explain, atoms))}; check that "
                    "label() spells atoms as the clause does (warn_unseen_after=None: no check)",
                    UnknownAtomWarning,
                    stacklevel=3,
                )

    def _current_mask(self, what: str) -> np.ndarray:
        if self._mask is None:
            raise ShieldError(f"call reset() before {what}()")
        return self._mask

    def _update(self, *, done: bool) -> None:
        """Label every action in the new state and compute the mask."""
        self._mask = None
        env = self.env.unwrapped
        self._events = [self._label(env, a) for a in self._actions]
        mask = self._shield.mask(self._events)
        if self._lookahead is not None and not done:
            self._look_ahead(mask)  # blocks more of mask, in place
        self._blocked = {
            self._actions[i]: self._shield.check(self._events[i]).blocked_by or (LOOKAHEAD,)
            for i in np.flatnonzero(~mask).tolist()
        }
        if not done and not mask.any():
            shown = ", ".join(f"{a} by {ids}" for a, ids in list(self._blocked.items())[:4])
            message = (
                f"all {len(mask)} actions are blocked after step {self._shield.steps} "
                f"({shown}{', ...' if len(mask) > 4 else ''})"
            )
            if self._on_all_blocked == "raise":
                raise AllActionsBlockedError(
                    message + "; allow one with on_all_blocked='stay' or 'warn'",
                    blocked=dict(self._blocked),
                )
            if self._on_all_blocked == "warn":
                warnings.warn(message + "; allowing all", AllActionsBlockedWarning, stacklevel=3)
                mask[:] = True
            else:
                assert self._stay is not None  # checked in __init__
                mask[self._stay - self._actions.start] = True
        self._mask = mask

    def _look_ahead(self, mask: np.ndarray) -> None:
        """Clear ``mask[i]`` where the lookahead blocks action i (the shield allowing it)."""
        look = self._lookahead
        assert look is not None  # the caller checks
        model = self._model
        if isinstance(model, WorldModel):
            assert model.world_of is not None  # checked in __init__
            world = model.world_of(self.env.unwrapped)
        else:
            world = self.env  # EnvCopies: copies of the env this wrapper wraps
        shield = self._shield
        state = shield.state
        answers = {a.action: a for a in look.decide(world, state=state)}
        for i, action in enumerate(self._actions):
            answer = answers.get(action)
            if answer is None:
                raise WorldModelError(
                    f"the model offers no outcome for action {action} in world {world!r}; "
                    "a ShieldWrapper's model must answer every action of the action space"
                )
            label = self._events[i]
            if shield.successor(state, label) != shield.successor(state, answer.event):
                raise WorldModelError(
                    f"the model and label disagree about action {action}: the model says "
                    f"{answer.event!r}, label says {label!r}; make them agree"
                )
            if not answer.allowed:
                mask[i] = False

    def _info(
        self,
        info: dict[str, Any],
        replaced: tuple[int, int] | None,
        violated: tuple[ClauseId, ...],
    ) -> dict[str, Any]:
        assert self._mask is not None  # set by _update
        out = dict(info)
        out["action_mask"] = self._mask.astype(np.int8)
        out["shield"] = {
            "blocked": dict(self._blocked),
            "replaced": replaced,
            "violated": violated,
            "violations": self._shield.violations,
            "verdicts": self._shield.verdicts(),
        }
        return out
