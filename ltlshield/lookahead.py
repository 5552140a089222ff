"""Bounded lookahead against the world: block an action the world cannot follow for ``depth`` steps.

A shield knows only the rules: it allows an event when *some* continuation, over any events,
satisfies every clause. It cannot see that the world offers no such continuation: after
``pick(key)`` under ``G(pick(key) -> (X toggle(door) | X X toggle(door)))`` it allows the pickup
even when the door is three moves away. A :class:`Lookahead` also asks a model of the world what
each action causes, and searches ahead.

**Semantics.** From shield state ``s`` and world ``w``, an action ``a`` is *allowed at depth k* iff
there is a sequence of actions ``a = a0, a1, ..., aj`` the model offers, with ``j <= k``, such that

- the shield state after each of them is not :meth:`~ltlshield.shield.Shield.dead` (each is
  allowed by the shield, in the state the earlier ones lead to), and
- either ``j = k`` (``k`` further actions were taken), or the episode ends after ``aj`` and the
  trace then satisfies every clause (:meth:`~ltlshield.shield.Shield.satisfied`); an action
  after which the episode ends with a clause unmet is blocked at every ``k >= 1``.

Depth 0 is the shield's own answer. A state that is merely
:meth:`~ltlshield.shield.Shield.satisfied` is not a goal while the episode goes on: ``X`` is
weak, so right after ``pick(key)`` the trace satisfies the deadline above (it could end there)
although the world must go on and miss it.

Depth ``k`` sees ``k`` actions ahead and no further: an agent that keeps to the mask can still be
cornered by an obligation that takes longer than that to discharge. Choose ``k`` at least as long
as the rules keep an obligation open (3 for a deadline of ``X X X``).

**Search.** Depth-first, with two prunes that do not change the answer: the outcome of a world
state is kept (``(shield state, world)`` -> the longest run of allowed actions found, or the proof
that none of a given length exists), and a path that returns to a ``(shield state, world)`` pair it
has passed through can be repeated forever. Both need a hashable world; the memo lives as long as
the :class:`Lookahead` (at most ``cache_size`` entries, then it starts over).

**Models.** Two forms:

- :class:`WorldModel`: the world is a hashable value and ``outcomes(world)`` maps each action
  the world offers to an :class:`Outcome` (event, next world, whether the episode ends).
- :class:`EnvCopies`: the world is an environment; each action is tried on a ``copy.deepcopy``
  of it (``step`` as in Gymnasium), its event given by ``label(env, action)`` before the step.
  With ``key(env)`` (a hashable summary that fixes what the environment does next) the search
  is memoised; without one it is a plain tree search, which stops at the first run it finds but
  may make ``n + n**2 + ... + n**(depth + 1)`` copies for ``n`` actions.

>>> from ltlshield import Shield
>>> shield = Shield(["G(pick -> (X open | X X open))"])
>>> def outcomes(cell):          # a corridor 0..3: the key at 0, the door at 3
...     return {
...         "left": Outcome("", max(cell - 1, 0)),
...         "right": Outcome("", min(cell + 1, 3)),
...         "use": Outcome("pick" if cell == 0 else "open" if cell == 3 else "", cell),
...     }
>>> actions = ["left", "right", "use"]
>>> near = Lookahead(shield, WorldModel(outcomes), depth=1, actions=actions)
>>> far = Lookahead(shield, WorldModel(outcomes), depth=2, actions=actions)
>>> [(a.action, a.shield_allows, a.allowed) for a in far.decide(0)]
[('left', True, True), ('right', True, True), ('use', True, False)]
>>> near.mask(0).tolist(), far.mask(0).tolist()
([True, True, True], [True, True, False])
"""

from __future__ import annotations

import copy
from collections.abc import Callable, Hashable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Final

import numpy as np

from ltlshield.errors import ShieldError
from ltlshield.events import EventLike
from ltlshield.results import ShieldState
from ltlshield.shield import Shield

__all__ = [
    "LOOKAHEAD",
    "Answer",
    "EnvCopies",
    "Lookahead",
    "Outcome",
    "WorldModel",
    "WorldModelError",
]

# a run of allowed actions that never has to stop: a loop, or an episode that ends well
_FOREVER: Final = 1 << 62


class _Marker:
    """The one value :data:`LOOKAHEAD`; copies and pickles are that value."""

    __slots__ = ()

    def __repr__(self) -> str:
        return "LOOKAHEAD"

    def __reduce__(self) -> str:
        return "LOOKAHEAD"


#: Stands for "the lookahead" where clause ids are listed: an action that the shield allows but
#: the lookahead blocks is reported as blocked by ``(LOOKAHEAD,)``.
LOOKAHEAD: Final = _Marker()


class WorldModelError(ShieldError):
    """A world model answered something the lookahead cannot use (an action outside the
    declared ones, an outcome of the wrong shape, an unhashable world, ...)."""


@dataclass(frozen=True, slots=True)
class Outcome:
    """What one action does in one world.

    Attributes:
        event: the event the action causes (anything a :class:`~ltlshield.shield.Shield` takes).
        world: the world after it.
        done: the episode ends after it (terminated or truncated): the trace ends there.
    """

    event: EventLike
    world: Any
    done: bool = False

    def __post_init__(self) -> None:
        if not isinstance(self.done, bool | np.bool_):
            raise TypeError(f"Outcome.done must be a bool, got {self.done!r}")
        object.__setattr__(self, "done", bool(self.done))


@dataclass(frozen=True, slots=True)
class WorldModel:
    """A model of the world as a function of a hashable world value.

    Attributes:
        outcomes: ``outcomes(world)`` maps each action the world offers to an :class:`Outcome`
            or an ``(event, world, done)`` tuple; an action it leaves out is not available there.
            It must be a function of ``world`` alone (its answers are memoised).
        world_of: ``world_of(env)`` is the world value of an environment's current state
            (``env`` is the unwrapped environment); needed by the Gymnasium wrapper only.
    """

    outcomes: Callable[[Any], Mapping[Hashable, Outcome | tuple[EventLike, Any, bool]]]
    world_of: Callable[[Any], Hashable] | None = None

    def __post_init__(self) -> None:
        if not callable(self.outcomes):
            raise TypeError(f"outcomes must be callable as outcomes(world), got {self.outcomes!r}")
        if self.world_of is not None and not callable(self.world_of):
            raise TypeError(f"world_of must be callable as world_of(env), got {self.world_of!r}")


@dataclass(frozen=True, slots=True)
class EnvCopies:
    """A model of the world by copies of the environment (``copy.deepcopy``, then ``step``).

    Only for an environment that copies faithfully: a deep copy must do what the original would
    (its random generator is copied too, so a random environment predicts one draw).

    Attributes:
        label: ``label(env, action)`` is the event ``action`` causes in ``env``'s state (``env``
            unwrapped), the labelling function of :class:`~ltlshield.gym.ShieldWrapper`.
        key: ``key(env)``, a hashable value that fixes everything the environment does next
            (``env`` unwrapped); it turns on the memo and the loop prune. None: no memo.
    """

    label: Callable[[Any, Any], EventLike]
    key: Callable[[Any], Hashable] | None = None

    def __post_init__(self) -> None:
        if not callable(self.label):
            raise TypeError(f"label must be callable as label(env, action), got {self.label!r}")
        if self.key is not None and not callable(self.key):
            raise TypeError(f"key must be callable as key(env), got {self.key!r}")


@dataclass(frozen=True, slots=True)
class Answer:
    """The lookahead's answer about one action.

    Attributes:
        action: the action.
        event: the event the model says it causes.
        allowed: allowed at the lookahead's depth (see the module's semantics).
        shield_allows: the shield's own answer: the state after the event is not dead.
        reach: how many further actions the longest allowed run found after it takes, at most
            the depth (``reach == depth`` iff allowed; an episode that ends well counts as the
            depth); None when the shield blocks the action itself.
        done: the model says the episode ends after the action.
    """

    action: Hashable
    event: EventLike
    allowed: bool
    shield_allows: bool
    reach: int | None
    done: bool


# one expanded action: (action, event, next world, done)
_Child = tuple[Hashable, EventLike, Any, bool]


class Lookahead:
    """Decide actions by searching a world model ``depth`` actions ahead of the shield.

    Args:
        shield: the shield whose clauses judge the trace (its state is read, never changed).
        model: a :class:`WorldModel` or :class:`EnvCopies`.
        depth: how many further actions to search after each action (``>= 0``; 0 is the
            shield's own answer on the model's events).
        actions: every action the model may offer (hashable); :meth:`mask` follows their order.
        cache_size: the most memo entries kept (``>= 1``); past it the memo starts over.

    Raises:
        TypeError: ``model`` or ``shield`` is of the wrong type.
        ValueError: ``depth``, ``actions`` or ``cache_size`` is out of range.
    """

    def __init__(
        self,
        shield: Shield,
        model: WorldModel | EnvCopies,
        *,
        depth: int,
        actions: Iterable[Hashable],
        cache_size: int = 100_000,
    ) -> None:
        if not isinstance(shield, Shield):
            raise TypeError(f"shield must be a Shield, got {shield!r}")
        if not isinstance(model, WorldModel | EnvCopies):
            raise TypeError(f"model must be a WorldModel or EnvCopies, got {model!r}")
        if isinstance(depth, bool) or not isinstance(depth, int) or depth < 0:
            raise ValueError(f"depth must be an int >= 0, got {depth!r}")
        if isinstance(cache_size, bool) or not isinstance(cache_size, int) or cache_size < 1:
            raise ValueError(f"cache_size must be an int >= 1, got {cache_size!r}")
        self._actions = tuple(actions)
        if not self._actions:
            raise ValueError("actions must name at least one action")
        try:
            self._index = {a: i for i, a in enumerate(self._actions)}
        except TypeError as err:
            raise ValueError(f"actions must be hashable: {err}") from err
        if len(self._index) != len(self._actions):
            raise ValueError(f"actions must be distinct, got {list(self._actions)!r}")
        self._shield = shield
        self._model = model
        self._depth = depth
        self._cache_size = cache_size
        # (shield state, world key) -> (lo, hi): a run of lo allowed actions exists; none of hi
        # does (hi == lo + 1 once a search failed, so lo is then the longest)
        self._memo: dict[tuple[ShieldState, Hashable], tuple[int, int]] = {}
        self._children: dict[Hashable, list[_Child]] = {}
        self._dead: dict[ShieldState, bool] = {}

    @property
    def depth(self) -> int:
        """How many further actions are searched after each action."""
        return self._depth

    @property
    def actions(self) -> tuple[Hashable, ...]:
        """The declared actions, in the order of :meth:`mask`."""
        return self._actions

    def clear(self) -> None:
        """Forget the memo (needed only when the model's answers change)."""
        self._memo.clear()
        self._children.clear()
        self._dead.clear()

    def decide(self, world: Any, *, state: ShieldState | None = None) -> tuple[Answer, ...]:
        """One :class:`Answer` for each action the model offers in ``world``, in declared order.

        Args:
            world: the world value (:class:`WorldModel`) or the environment (:class:`EnvCopies`,
                never stepped itself).
            state: the shield state to start from (default: the shield's current state).

        Raises:
            WorldModelError: the model answered an action outside ``actions``, an outcome that
                is not an :class:`Outcome` or ``(event, world, done)``, or an unhashable world.
            ShieldError: ``state`` was made by another shield or before its clauses changed.
        """
        shield = self._shield
        start = shield.state if state is None else state
        size = len(self._memo) + len(self._dead) + len(self._children) * len(self._actions)
        if size > self._cache_size:
            self.clear()
        key = self._key(world)
        path: set[tuple[ShieldState, Hashable]] = set()
        if key is not None and not self._is_dead(start):
            path.add((start, key))
        answers = []
        for action, event, after, done in self._expand(world, key):
            s = shield.successor(start, event)
            if self._is_dead(s):
                answers.append(Answer(action, event, False, False, None, done))
                continue
            reach = self._reach(s, after, done, self._depth, path) if self._depth else 0
            reach = max(0, min(reach, self._depth))
            answers.append(Answer(action, event, reach == self._depth, True, reach, done))
        return tuple(answers)

    def mask(self, world: Any, *, state: ShieldState | None = None) -> np.ndarray:
        """A bool array over ``actions``: true iff allowed (false where the world lacks it)."""
        out = np.zeros(len(self._actions), dtype=bool)
        for answer in self.decide(world, state=state):
            out[self._index[answer.action]] = answer.allowed
        return out

    def mask_labelled(self, world: Any, labels: Sequence[EventLike]) -> np.ndarray:
        """:meth:`mask` for a caller that labels the actions itself (a wrapper's ``label``):
        ``labels[i]`` is its event for the i-th declared action, from the shield's current
        state.

        Raises:
            WorldModelError: the model offers no outcome for some declared action, or its
                event for one leads the shield elsewhere than the label's.
        """
        shield = self._shield
        state = shield.state
        answers = {a.action: a for a in self.decide(world, state=state)}
        out = np.zeros(len(self._actions), dtype=bool)
        for i, (action, label) in enumerate(zip(self._actions, labels, strict=True)):
            answer = answers.get(action)
            if answer is None:
                raise WorldModelError(
                    f"the model offers no outcome for action {action} in world {world!r}; "
                    "a ShieldWrapper's model must answer every action of the action space"
                )
            if shield.successor(state, label) != shield.successor(state, answer.event):
                raise WorldModelError(
                    f"the model and label disagree about action {action}: the model says "
                    f"{answer.event!r}, label says {label!r}; make them agree"
                )
            out[i] = answer.allowed
        return out

    # -- search -----------------------------------------------------------------------------

    def _reach(
        self,
        s: ShieldState,
        world: Any,
        done: bool,
        remaining: int,
        path: set[tuple[ShieldState, Hashable]],
    ) -> int:
        """The longest run of allowed actions from ``(s, world)`` (``s`` not dead) found when
        searching ``remaining`` ahead: ``>= remaining`` iff one that long exists, exact below."""
        shield = self._shield
        if done:
            return _FOREVER if shield.satisfied(s) else -1
        if remaining <= 0:
            return 0
        key = self._key(world)
        node = None if key is None else (s, key)
        if node is not None:
            if node in path:
                return _FOREVER
            lo, hi = self._memo.get(node, (0, _FOREVER))
            if lo >= remaining or hi <= remaining:
                return lo
            path.add(node)
        best = 0
        try:
            for _, event, after, ends in self._expand(world, key):
                nxt = shield.successor(s, event)
                if self._is_dead(nxt):
                    continue
                got = self._reach(nxt, after, ends, remaining - 1, path)
                if got < 0:
                    continue
                best = max(best, _FOREVER if got >= _FOREVER else got + 1)
                if best >= remaining:
                    break
        finally:
            if node is not None:
                path.discard(node)
        if node is not None:
            lo, hi = self._memo.get(node, (0, _FOREVER))
            self._memo[node] = (max(lo, best), hi) if best >= remaining else (best, best + 1)
        return best

    def _is_dead(self, s: ShieldState) -> bool:
        got = self._dead.get(s)
        if got is None:
            got = self._dead[s] = self._shield.dead(s)
        return got

    def _key(self, world: Any) -> Hashable | None:
        model = self._model
        if isinstance(model, WorldModel):
            try:
                hash(world)
            except TypeError as err:
                raise WorldModelError(
                    f"a WorldModel's world must be hashable, got {world!r}: use a tuple or a "
                    "frozen dataclass"
                ) from err
            return world  # type: ignore[no-any-return]
        if model.key is None:
            return None
        got = model.key(getattr(world, "unwrapped", world))
        try:
            hash(got)
        except TypeError as err:
            raise WorldModelError(
                f"EnvCopies.key must return a hashable value, got {got!r}"
            ) from err
        return got

    def _expand(self, world: Any, key: Hashable | None) -> list[_Child]:
        """What each offered action does in ``world``, in declared order (memoised by key)."""
        if key is not None:
            got = self._children.get(key)
            if got is not None:
                return got
        model = self._model
        if isinstance(model, WorldModel):
            children = self._from_outcomes(world, model.outcomes(world))
        else:
            children = self._from_copies(world, model)
        if key is not None:
            self._children[key] = children
        return children

    def _from_outcomes(self, world: Any, answer: Any) -> list[_Child]:
        if not isinstance(answer, Mapping):
            raise WorldModelError(
                f"outcomes(world) must return a mapping from actions to outcomes, got {answer!r} "
                f"for world {world!r}"
            )
        found: list[tuple[int, _Child]] = []
        for action, outcome in answer.items():
            i = self._index.get(action)
            if i is None:
                raise WorldModelError(
                    f"outcomes(world) answered action {action!r}, which is not one of the "
                    f"declared actions {list(self._actions)!r} (world {world!r})"
                )
            if not isinstance(outcome, Outcome):
                if not (isinstance(outcome, tuple) and len(outcome) == 3):
                    raise WorldModelError(
                        f"outcomes(world)[{action!r}] must be an Outcome or an (event, world, "
                        f"done) tuple, got {outcome!r} (world {world!r})"
                    )
                try:
                    outcome = Outcome(*outcome)
                except TypeError as err:
                    raise WorldModelError(
                        f"outcomes(world)[{action!r}]: {err} (world {world!r})"
                    ) from err
            found.append((i, (self._actions[i], outcome.event, outcome.world, outcome.done)))
        found.sort(key=lambda pair: pair[0])
        return [child for _, child in found]

    def _from_copies(self, env: Any, model: EnvCopies) -> list[_Child]:
        base = getattr(env, "unwrapped", env)
        children: list[_Child] = []
        for action in self._actions:
            event = model.label(base, action)
            twin = copy.deepcopy(env)
            result = twin.step(action)
            if not (isinstance(result, tuple) and len(result) == 5):
                raise WorldModelError(
                    "EnvCopies needs step(action) to return (obs, reward, terminated, truncated, "
                    f"info), got {type(result).__name__} of length {len(result)}"
                    if isinstance(result, tuple)
                    else f"EnvCopies needs step(action) to return a 5-tuple, got {result!r}"
                )
            children.append((action, event, twin, bool(result[2] or result[3])))
        return children
