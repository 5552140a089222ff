"""Shield a Gymnasium environment (the optional ``gym`` extra).

:class:`ShieldWrapper` asks which event each action would cause in the current state, masks the
actions the shield blocks, and records one event per step, so the trace the clauses judge is the
episode itself. ``mode="monitor"`` changes nothing and counts what the shield would have done.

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
>>> info["action_mask"], info["shield"]
(array([1, 0, 1, 1], dtype=int8), {'replaced': None, 'violated': ()})
>>> env.action_masks(), env.blocked()
(array([ True, False,  True,  True]), {1: (0,)})
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Iterable, Mapping, Sequence
from typing import Any, Literal, SupportsFloat

import numpy as np

try:
    import gymnasium
    from gymnasium.utils import RecordConstructorArgs
except ImportError as err:  # the optional extra is missing
    raise ImportError(
        "ltlshield.gym needs Gymnasium, an optional extra: pip install '.[gym]' in the "
        "ltlshield checkout (or pip install 'gymnasium>=1,<2')"
    ) from err

from ltlshield.actions import ActionSet
from ltlshield.clauseset import ClauseLike
from ltlshield.counters import Counters, RuleCounts
from ltlshield.errors import (
    AllActionsBlockedError,
    AllActionsBlockedWarning,
    BlockedActionError,
    ShieldError,
    UnknownAtomWarning,
)
from ltlshield.events import EventLike
from ltlshield.lookahead import EnvCopies, Lookahead, WorldModel
from ltlshield.masking import LabelledMasks
from ltlshield.options import check_choice
from ltlshield.results import ClauseId
from ltlshield.shield import Shield
from ltlshield.vocabulary import Vocabulary, VocabularyLike

__all__ = [
    "AllActionsBlockedError",
    "AllActionsBlockedWarning",
    "BlockedActionError",
    "RuleCounts",
    "ShieldWrapper",
    "mask_fn",
]

Label = Callable[[Any, Any], EventLike]
Labels = Callable[[Any], Sequence[EventLike]]
Observe = Callable[[Any, Any, dict[str, Any]], EventLike]

_MODES = ("enforce", "monitor")
_ON_ALL_BLOCKED = ("raise", "warn", "stay")
_ON_BLOCKED_ACTION = ("raise", "replace")
_INFO = ("counts", "full")
# The env seeds its own generator with the same reset seed; the salt keeps the two streams apart.
_RNG_SALT = 0x5E1D
_NOT_RESET = "not reset"


class ShieldWrapper(gymnasium.Wrapper, RecordConstructorArgs):
    """Mask the actions that would break a clause, and record the episode as the shield's trace.

    After ``reset`` and each ``step`` the wrapper labels every action with the event it would
    cause, and an action is allowed iff :meth:`Shield.allows` its event. The mask is returned by
    :meth:`action_masks` (bool, SB3-contrib's ``MaskablePPO`` convention) and put in
    ``info["action_mask"]`` (int8, so ``env.action_space.sample(mask=info["action_mask"])``
    works). ``info["shield"]`` holds ``replaced`` (``(requested, executed)`` or None) and
    ``violated`` (clauses this step violated, or left unsatisfiable together); at the step
    that ends an episode also ``episode`` and ``total``, each ``{clause id: RuleCounts}``
    (:class:`~ltlshield.counters.RuleCounts`: actions blocked, actions replaced, violations).
    With ``info="full"`` every step also has ``blocked`` (action -> ids of the clauses blocking
    it), ``violations`` (``(step, clause id)`` pairs this episode) and ``verdicts`` (clause id
    -> :class:`~ltlshield.automaton.Verdict`). At a terminal state the mask is reported as is.

    A ``MultiDiscrete`` space (one-dimensional, at most 4,096 joint actions) is labelled per
    joint action (a tuple of ints, in C order); its masks are per dimension, a box of values
    every combination of which is allowed (:mod:`ltlshield.actions`).

    Put the shield outside every wrapper that changes the action space, so that the actions it
    labels and masks are the agent's; :func:`mask_fn` checks that.

    With ``lookahead=k`` (``k >= 1``) and a ``model`` of the world, an action the shield allows
    is also blocked when no run of ``k`` further actions the model offers keeps the clauses
    satisfiable (or ends the episode with every clause met): see :mod:`ltlshield.lookahead`.
    Such an action is blocked by ``(LOOKAHEAD,)`` (:data:`ltlshield.lookahead.LOOKAHEAD`).

    Args:
        env: an environment whose action space is ``Discrete`` or ``MultiDiscrete``.
        clauses: a :class:`~ltlshield.shield.Shield`, or anything its constructor accepts.
        label: ``label(env, action)`` is the event ``action`` would cause now; ``env`` is the
            unwrapped environment, so its attributes describe the current state.
        labels: instead of ``label``: ``labels(env)`` is the events of all actions at once, in
            the order of the action space (the faster form).
        mode: ``"enforce"`` masks and keeps blocked actions from running; ``"monitor"``
            changes no action and masks none (:meth:`action_masks` is all true, for an
            unshielded baseline), and counts what enforcing would have blocked and what was
            violated.
        on_all_blocked: (enforce) when every action is blocked: ``"raise"`` an
            :class:`AllActionsBlockedError`, ``"warn"`` and allow all, or ``"stay"``: allow
            ``stay_action`` only.
        stay_action: the action ``"stay"`` allows; required by it and rejected otherwise.
        on_blocked_action: (enforce) when the agent takes a blocked action anyway:
            ``"replace"`` it with a random allowed one (from the wrapper's generator, seeded
            by ``reset(seed=...)``; reported in ``info["shield"]["replaced"]``, so a learner
            can store what ran), or ``"raise"`` a :class:`BlockedActionError`.
        info: ``"counts"`` (the default, cheap) or ``"full"`` (also ``blocked``, ``violations``
            and ``verdicts`` at every step).
        observe: ``observe(env, obs, info)`` is the event to record after a step, when it
            can differ from the prediction; by default the label of the action taken.
        vocabulary: the atoms labels can produce, given to the :class:`Shield` it builds, which
            warns at once about a clause that mentions an atom outside it.
        warn_unseen_after: after this many steps (counted over all episodes), warn with an
            :class:`~ltlshield.errors.UnknownAtomWarning` about every clause none of whose
            atoms any label has produced so far: such a clause has never been able to block
            anything, usually because ``label`` spells its atoms otherwise. ``None``: never.
        lookahead: how many further actions to search after each action (0: none, the
            shield's own answer; ``Discrete`` spaces only).
        model: what actions cause, for ``lookahead >= 1``: a
            :class:`~ltlshield.lookahead.WorldModel` with ``world_of`` (the world value of the
            unwrapped env), or :class:`~ltlshield.lookahead.EnvCopies` (deep copies of the
            wrapped env, stepped). Its event for each action must be the label's.

    Raises:
        TypeError: the action space is neither, or a callback is not callable.
        ValueError: an option has an unknown value, or ``stay_action`` does not fit.
        ~ltlshield.lookahead.WorldModelError: (in ``reset`` and ``step``) the model leaves out
            an action, answers one outside the action space, or gives an action another event
            than ``label``.
    """

    def __init__(
        self,
        env: gymnasium.Env,
        clauses: Shield | Iterable[ClauseLike] | Mapping[ClauseId, ClauseLike],
        label: Label | None = None,
        *,
        labels: Labels | None = None,
        mode: Literal["enforce", "monitor"] = "enforce",
        on_all_blocked: Literal["raise", "warn", "stay"] = "raise",
        stay_action: Any = None,
        on_blocked_action: Literal["raise", "replace"] = "replace",
        info: Literal["counts", "full"] = "counts",
        observe: Observe | None = None,
        vocabulary: Vocabulary | VocabularyLike | None = None,
        warn_unseen_after: int | None = 1000,
        lookahead: int = 0,
        model: WorldModel | EnvCopies | None = None,
    ) -> None:
        RecordConstructorArgs.__init__(
            self,
            clauses=clauses,
            label=label,
            labels=labels,
            mode=mode,
            on_all_blocked=on_all_blocked,
            stay_action=stay_action,
            on_blocked_action=on_blocked_action,
            info=info,
            observe=observe,
            vocabulary=vocabulary,
            warn_unseen_after=warn_unseen_after,
            lookahead=lookahead,
            model=model,
        )
        gymnasium.Wrapper.__init__(self, env)
        self._actions = ActionSet(env.action_space)
        _check_callbacks(label, labels, observe)
        check_choice("mode", mode, _MODES)
        check_choice("on_all_blocked", on_all_blocked, _ON_ALL_BLOCKED)
        check_choice("on_blocked_action", on_blocked_action, _ON_BLOCKED_ACTION)
        check_choice("info", info, _INFO)
        space = env.action_space
        if on_all_blocked == "stay":
            if stay_action is None:
                raise ValueError("on_all_blocked='stay' needs stay_action, the action to allow")
            if isinstance(stay_action, bool) or self._actions.find(stay_action) is None:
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
        _check_lookahead(lookahead, model, multi=self._actions.multi)
        if isinstance(clauses, Shield):
            if vocabulary is not None:
                raise ValueError(
                    "give the vocabulary to the Shield you built: Shield(clauses, vocabulary=...)"
                )
            self._shield = clauses
        else:
            self._shield = Shield(clauses, vocabulary=vocabulary)
        self._monitor = mode == "monitor"
        self._full_info = info == "full"
        self._on_blocked_action = on_blocked_action
        self._observe = observe
        self._warn_unseen_after = warn_unseen_after
        self._steps_taken = 0
        self._rng = np.random.default_rng()
        self._counters = Counters(self._shield.ids)
        # None while an episode runs; why step() may not be called otherwise (_NOT_RESET: no
        # mask is known, before the first reset or after labelling raised)
        self._ended: str | None = _NOT_RESET
        self._unwrapped = env.unwrapped  # what observe sees (looked up once)
        self._lookahead = (
            None
            if model is None
            else Lookahead(self._shield, model, depth=lookahead, actions=self._actions.actions)
        )
        self._masks = LabelledMasks(
            self._shield,
            self._actions,
            self._counters,
            env=env,
            label=label,
            labels=labels,
            observed=observe is not None,
            monitor=self._monitor,
            on_all_blocked=on_all_blocked,
            stay=None if stay_action is None else self._actions.index(stay_action),
            lookahead=self._lookahead,
            model=model,
        )
        # Discrete: an int action's index is action - start (no call to ActionSet.find)
        self._start = None if self._actions.multi else int(self._actions.start)
        self._n = len(self._actions)

    @property
    def shield(self) -> Shield:
        """The shield that judges the episode."""
        return self._shield

    @property
    def mode(self) -> str:
        """``"enforce"`` or ``"monitor"``."""
        return "monitor" if self._monitor else "enforce"

    @property
    def lookahead(self) -> Lookahead | None:
        """The lookahead that refines the mask (None without ``lookahead=``)."""
        return self._lookahead

    def action_masks(self) -> np.ndarray:
        """The mask MaskablePPO reads: a bool array over the actions (index ``i`` is action
        ``start + i``), true = allowed; for ``MultiDiscrete`` the per-dimension masks,
        concatenated. All true in monitor mode."""
        self._check_started("action_masks")
        return self._masks.mask.copy()

    def blocked(self) -> dict[Any, tuple[ClauseId, ...]]:
        """Each action the shield blocks now -> the ids of the clauses that block it."""
        self._check_started("blocked")
        actions = self._actions.actions
        return {actions[i]: ids for i, ids in self._masks.blocked.items()}

    def counts(self) -> dict[str, dict[ClauseId, RuleCounts]]:
        """Per rule, what the wrapper did: ``{"episode": ..., "total": ...}``, each
        ``{clause id: RuleCounts}``; the episode is the one under way (or just ended)."""
        return {"episode": self._counters.episode(), "total": self._counters.total()}

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[Any, dict[str, Any]]:
        """Reset the environment and the shield; ``seed`` also seeds action replacement."""
        obs, info = self.env.reset(seed=seed, options=options)
        if seed is not None:
            self._rng = np.random.default_rng([seed, _RNG_SALT])
        self._shield.reset()
        self._counters.set_ids(self._shield.ids)
        self._counters.end_episode()
        self._update(done=False)
        self._ended = None
        return obs, self._info(info, None, ())

    def step(self, action: Any) -> tuple[Any, SupportsFloat, bool, bool, dict[str, Any]]:
        """Step with ``action`` (or, enforcing, its replacement) and record the event it caused."""
        if self._ended is not None:
            self._refuse_step()
        masks = self._masks
        start = self._start
        if type(action) is int and start is not None and 0 <= action - start < self._n:
            index = action - start  # the common case: a plain int of a Discrete space
        else:
            found = self._actions.find(action)
            if found is None:
                raise ValueError(f"action {action!r} is not in {self.action_space}")
            index = found
        replaced = None
        if index in masks.denied and not self._monitor:
            index, replaced = self._replace(action, index)
        obs, reward, terminated, truncated, info = self.env.step(
            index + start if start is not None else self._actions.env_action(index)
        )
        if self._observe is not None:
            event = self._observe(self._unwrapped, obs, info)
        else:
            events = masks.events
            event = "" if events is None else events[index]
        result = self._shield.step(event)
        violated = result.violated + result.jointly if result.violated or result.jointly else ()
        if violated:
            self._counters.violate(violated)
        self._steps_taken += 1
        if self._steps_taken == self._warn_unseen_after:
            self._warn_unseen()
        if terminated or truncated:
            self._ended = "terminated" if terminated else "truncated"
            self._update(done=True)
            out = self._info(info, replaced, violated)
            out["shield"]["episode"] = self._counters.episode()
            out["shield"]["total"] = self._counters.total()
            return obs, reward, terminated, truncated, out
        self._update(done=False)
        return obs, reward, terminated, truncated, self._info(info, replaced, violated)

    # -- internals --------------------------------------------------------------------------

    def _update(self, *, done: bool) -> None:
        """The masks of the state the step led to."""
        try:
            self._masks.update(done=done)
        except BaseException:  # labelling raised: no mask is known until the next reset
            self._ended = _NOT_RESET
            raise

    def _check_started(self, what: str) -> None:
        if self._ended == _NOT_RESET:
            raise ShieldError(f"call reset() before {what}()")

    def _refuse_step(self) -> None:
        self._check_started("step")
        raise ShieldError(
            f"the episode was {self._ended} after step {self._shield.steps}; call reset() "
            "before step()"
        )

    def _replace(self, action: Any, index: int) -> tuple[int, tuple[Any, Any]]:
        """The allowed action to run in place of a blocked one (or raise)."""
        masks = self._masks
        blocked_by = masks.blocked.get(index, ())
        choices = np.flatnonzero(self._actions.in_box(masks.mask) & masks.allowed)
        if self._on_blocked_action == "raise" or not choices.size:
            raise BlockedActionError(
                f"action {_show(action)} is blocked by clauses {blocked_by}; "
                "choose one where action_masks() is true",
                action=action,
                blocked_by=blocked_by,
            )
        self._counters.replace(blocked_by)
        new = int(self._rng.choice(choices))
        return new, (_show(action), self._actions.actions[new])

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

    def _info(
        self,
        info: dict[str, Any],
        replaced: tuple[Any, Any] | None,
        violated: tuple[ClauseId, ...],
    ) -> dict[str, Any]:
        """The env's ``info`` with the shield's entries added (in place, as gymnasium's own
        wrappers add theirs)."""
        mask = self._masks.sample_mask  # a copy: infos share no object (gymnasium's check_env)
        info["action_mask"] = (
            tuple(m.copy() for m in mask) if isinstance(mask, tuple) else mask.copy()
        )
        shield: dict[str, Any] = {"replaced": replaced, "violated": violated}
        if self._full_info:
            shield["blocked"] = self.blocked()
            shield["violations"] = self._shield.violations
            shield["verdicts"] = self._shield.verdicts()
        info["shield"] = shield
        return info


def mask_fn(env: gymnasium.Env) -> np.ndarray:
    """The mask of the :class:`ShieldWrapper` in ``env``'s stack of wrappers, checked against
    ``env``'s own action space: the ``mask_fn`` of SB3-contrib's ``ActionMasker(env, mask_fn)``.

    Raises:
        ShieldError: no ShieldWrapper wraps ``env``, or a wrapper between ``env`` and it changed
            the action space, so the mask is not over ``env``'s actions.
    """
    outer, inner, between = env, env, []
    while not isinstance(inner, ShieldWrapper):
        if not isinstance(inner, gymnasium.Wrapper):
            raise ShieldError(
                f"no ShieldWrapper in {outer}: wrap the env with ShieldWrapper(...) first"
            )
        between.append(type(inner).__name__)
        inner = inner.env
    if inner.action_space != outer.action_space:
        raise ShieldError(
            f"the shield masks the actions of {inner.action_space}, but {outer} takes actions "
            f"of {outer.action_space}: {', '.join(between)} changed the action space; put "
            "ShieldWrapper outside every wrapper that changes actions, labelling the actions "
            "the agent picks"
        )
    return inner.action_masks()


def _show(action: Any) -> Any:
    """An action as labels see it: an int, or a tuple of ints for MultiDiscrete."""
    if isinstance(action, np.ndarray):
        return tuple(int(v) for v in action.tolist())
    return int(action)


def _check_callbacks(label: Any, labels: Any, observe: Any) -> None:
    if (label is None) == (labels is None):
        raise TypeError(
            "give exactly one of label(env, action) (one action at a time) and labels(env) "
            "(every action at once)"
        )
    if label is not None and not callable(label):
        raise TypeError(f"label must be callable as label(env, action), got {label!r}")
    if labels is not None and not callable(labels):
        raise TypeError(f"labels must be callable as labels(env), got {labels!r}")
    if observe is not None and not callable(observe):
        raise TypeError(f"observe must be callable as observe(env, obs, info), got {observe!r}")


def _check_lookahead(lookahead: Any, model: Any, *, multi: bool) -> None:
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
    if lookahead and multi:
        raise ValueError("lookahead works on Discrete action spaces only")
    if isinstance(model, WorldModel) and model.world_of is None:
        raise ValueError(
            "a WorldModel in ShieldWrapper needs world_of, the world value of the env: "
            "WorldModel(outcomes, world_of=...)"
        )
