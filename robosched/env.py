"""A Gymnasium environment over the event-driven simulator, one step per robot decision.

:class:`RoboschedEnv` wraps :class:`robosched.sim.Simulator` for learned policies (masked PPO with
factorised operation / destination / cargo heads) and for users' own agents. Every call of
:meth:`~RoboschedEnv.step` is one decision of one robot: the simulator runs until some robot must
decide (reference problem, section 3) and the observation is built for that robot.

Instances
    ``instance=`` plays one fixed instance in every episode (its decision order is seeded by the
    instance's seed, as :func:`robosched.run_episode` does, so the same actions give the same
    episode). Otherwise each :meth:`~RoboschedEnv.reset` draws
    ``generate_instance(seed, tier, ltl=ltl)`` with ``seed`` taken from the env's own
    ``np_random``: ``reset(seed=s)`` makes the sequence of episodes reproducible. ``tier=None``
    draws over the paper's training ranges. ``reset(options={"instance": inst})`` plays ``inst``
    in that episode and ``reset(options={"instance_seed": s})`` (drawing envs only) the draw of
    seed ``s``; neither consumes ``np_random``. With ``"instance"``, ``"order_seed": s`` seeds
    the order of simultaneous decisions (the ``seed`` of :func:`robosched.run_episode`) and
    ``"record": True`` keeps the schedule for pictures (``sim.result().segments``). A drawn
    instance whose episode ends before any decision is drawn again (up to 100 times); a fixed
    one raises :class:`~robosched.errors.SimulationError`.

Padding
    Observations have fixed shapes: ``max_robots`` robot rows, ``max_depots`` depot rows and
    ``max_tasks`` task rows; rows past the instance's sizes are zero and marked invalid in
    ``robot_valid`` / ``depot_valid`` / ``task_valid``. An instance larger than the padding
    raises ``ValueError`` naming the size (a tier that cannot fit already at construction). The
    number of cargo types ``K`` is not padded: it is the fixed instance's, or 5 for draws.

Actions
    ``Discrete(max_depots + max_tasks + K + 1)``, a flat index in the padded layout:

    - ``i < max_depots``: MOVE to depot ``i`` (real node ``i``);
    - ``max_depots <= i < max_depots + max_tasks``: MOVE to task ``j = i - max_depots``
      (real node ``D + j``);
    - ``max_nodes + k``: LOAD cargo type ``k``; ``max_nodes + K``: UNLOAD.

    :meth:`~RoboschedEnv.encode_action` / :meth:`~RoboschedEnv.decode_action` convert from and to
    the simulator's :class:`~robosched.sim.masks.Action`. :meth:`~RoboschedEnv.action_masks` gives
    the bool mask of the current decision (the sb3-contrib ``MaskablePPO`` convention); it is
    also ``info["action_mask"]`` and, as int8, ``obs["action_mask"]``. A random masked agent:
    ``env.action_space.sample(mask=env.action_masks().astype(np.int8))``.

    An action outside the mask is ignored by default (``invalid_action="penalize"``): nothing
    happens, the same robot decides again, the reward is ``-invalid_penalty`` and
    ``info["invalid_action"]`` is True. That is what lets Gymnasium's ``check_env``, which steps
    unmasked ``action_space.sample()`` actions, pass. ``invalid_action="raise"`` makes such an
    action raise :class:`~robosched.errors.InvalidActionError` (a ``ValueError``) naming the
    action, the robot and the allowed actions: use it to catch a policy that ignores the mask.

Reward
    The paper's sparse reward at the terminal step, ``-makespan`` on success and ``-t_max``
    otherwise, plus ``shaping * (change of the fraction of tasks completed)`` at every step.
    Over an episode the shaping telescopes: a successful episode returns
    ``-makespan + shaping``. ``terminated`` is True when the episode ends (success, time limit
    or deadlock); ``truncated`` is always False (the simulator's ``t_max`` ends episodes).

Forced decisions
    ``skip_forced=True`` applies every decision with a single allowed action inside the env
    (most UNLOADs, and loads of a robot that can carry one type): :meth:`~RoboschedEnv.step`
    and :meth:`~RoboschedEnv.reset` return only observations with a choice, and ``step``'s
    reward is the sum over the decisions it applied. The episode is the same as stepping the
    forced actions one by one; no observation is built for them, which is the point (the
    learned policy's latency, ``benchmarks/bench_aliswc.py``).

Info
    ``robot`` (the robot deciding now, -1 when the episode is over), ``time``, ``tasks_done``,
    ``num_tasks``, ``instance_seed`` (-1 if unknown), ``action_mask``, ``invalid_action``; at the
    terminal step also ``episode``, the :class:`~robosched.sim.EpisodeResult` as ``to_dict()``.

Observation
    A ``spaces.Dict``; every Box is float32 with finite bounds, every value is clipped into them.
    Ego-centric: offsets are relative to the deciding robot's node (``ego``). Units: quantities
    (cargo, capacity, demand, stock) are divided by ``UNIT = 5`` (the paper's largest capacity);
    times by ``t_max``; offsets ``dx, dy`` are in workspace units (the unit square), clipped to
    [-1, 1]. Columns (``env.feature_names`` lists them by key):

    - ``robots`` ``(max_robots, 2K + 13)``: ``inv_k`` (amount carried if of type ``k``, / UNIT),
      ``cap_k`` (/ UNIT), ``dx, dy`` (current position, interpolated while moving), ``dest_dx,
      dest_dy`` (the node it is at or travelling to), ``moving``, ``busy`` (time until it is
      next ready / t_max), ``status_ready, status_busy, status_sleeping, status_inactive``,
      ``is_self``, ``t`` (time / t_max), ``t_left`` ((t_max - time) / t_max);
    - ``depots`` ``(max_depots, 2K + 5)``: ``dx, dy``, ``load_k`` (stock / the ego's capacity,
      clipped to 1: the share of a full load available; 0 for a type it cannot carry),
      ``stock_ratio_k`` (stock / initial stock, clipped to [0, 2]: returned cargo can raise it),
      ``id`` (d / (max_depots - 1)), ``travel`` (travel time from the ego's node / t_max),
      ``here``;
    - ``tasks`` ``(max_tasks, 3K + 6)``: ``dx, dy``, ``remaining_k``, ``demand_k`` (original),
      ``effective_k`` (remaining minus cargo robots carry toward it, clipped at 0), all / UNIT
      and clipped to 1, ``duration`` (/ 5, the generator's range, clipped to [0, 1]),
      ``travel``, ``done``, ``here``;
    - ``global`` ``(5K + 6,)``: ``t``, ``t_left``, ``done_fraction``, ``robots``, ``depots``,
      ``tasks`` (sizes / padding), ``need_k`` (remaining need summed over tasks / (UNIT *
      max_tasks)), ``effective_need_k`` (the same for effective need), ``need_ratio_k`` (remaining
      / initial need), ``fleet_cap_k`` (total capacity of the fleet / (UNIT * max_robots)),
      ``active_cap_k`` (the same over robots not inactive);
    - ``robot_valid``, ``depot_valid``, ``task_valid``: MultiBinary, 1 for real rows;
    - ``action_mask``: MultiBinary over the flat actions.

    The terminal observation is built for the robot that decided last, with an all-zero
    ``action_mask``.

The env is registered as ``"robosched/Logistics-v0"`` when this module is imported
(``gymnasium.make("robosched.env:robosched/Logistics-v0", tier=1)`` imports it).

>>> from robosched.generate import generate_instance, tier_seeds
>>> env = RoboschedEnv(instance=generate_instance(tier_seeds()[0], tier=1))
>>> obs, info = env.reset(seed=0)
>>> obs["robots"].shape, obs["tasks"].shape, env.num_actions
((36, 23), (100, 21), 112)
>>> total, done = 0.0, False
>>> while not done:
...     action = int(np.flatnonzero(env.action_masks())[0])
...     obs, reward, done, truncated, info = env.step(action)
...     total += reward
>>> info["episode"]["success"], round(total, 6) == round(10.0 - info["episode"]["makespan"], 6)
(True, True)
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from itertools import chain
from typing import Any, Literal

import numpy as np

try:
    import gymnasium as gym
    from gymnasium import spaces
except ImportError as err:  # pragma: no cover - depends on the installation
    raise ImportError(
        "robosched.env needs gymnasium: pip install '.[gym]' in the ltlshield checkout "
        "(gymnasium>=1.0)"
    ) from err

from robosched.errors import InvalidActionError, SimulationError
from robosched.generate import NUM_TYPES, TIERS, TRAINING_RANGES, _tier_key, generate_instance
from robosched.instance import Instance
from robosched.sim.masks import LOAD, MOVE, UNLOAD, Action
from robosched.sim import INACTIVE, Params, Simulator

__all__ = ["ENV_ID", "UNIT", "RoboschedEnv"]

#: The id under which the env is registered with Gymnasium.
ENV_ID = "robosched/Logistics-v0"
#: Quantities in observations are divided by this (the paper's largest capacity).
UNIT = 5.0
#: Task durations are divided by this (the generator draws them in [0, 5)).
DURATION_SCALE = 5.0
#: Draws of a drawing env before reset gives up on instances that end at once.
MAX_REDRAWS = 100

_EPS = 1e-9
_STOCK_RATIO_MAX = 2.0
_OPTION_KEYS = frozenset({"instance", "instance_seed", "order_seed", "record"})


def _feature_names(k: int) -> dict[str, list[str]]:
    ks = range(k)
    return {
        "robots": [f"inv_{i}" for i in ks]
        + [f"cap_{i}" for i in ks]
        + ["dx", "dy", "dest_dx", "dest_dy", "moving", "busy"]
        + ["status_ready", "status_busy", "status_sleeping", "status_inactive"]
        + ["is_self", "t", "t_left"],
        "depots": ["dx", "dy"]
        + [f"load_{i}" for i in ks]
        + [f"stock_ratio_{i}" for i in ks]
        + ["id", "travel", "here"],
        "tasks": ["dx", "dy"]
        + [f"remaining_{i}" for i in ks]
        + [f"demand_{i}" for i in ks]
        + [f"effective_{i}" for i in ks]
        + ["duration", "travel", "done", "here"],
        "global": ["t", "t_left", "done_fraction", "robots", "depots", "tasks"]
        + [f"need_{i}" for i in ks]
        + [f"effective_need_{i}" for i in ks]
        + [f"need_ratio_{i}" for i in ks]
        + [f"fleet_cap_{i}" for i in ks]
        + [f"active_cap_{i}" for i in ks],
    }


def _box(names: list[str], rows: int | None) -> spaces.Box:
    """A float32 Box over columns ``names``: offsets in [-1, 1], stock ratios in [0, 2], the rest
    in [0, 1]."""
    low = np.array([-1.0 if n.endswith(("dx", "dy")) else 0.0 for n in names], dtype=np.float32)
    high = np.array(
        [_STOCK_RATIO_MAX if n.startswith("stock_ratio") else 1.0 for n in names], dtype=np.float32
    )
    if rows is not None:
        low = np.tile(low, (rows, 1))
        high = np.tile(high, (rows, 1))
    return spaces.Box(low=low, high=high, dtype=np.float32)


def _positive_int(name: str, value: Any) -> int:
    if isinstance(value, bool) or not isinstance(value, int | np.integer) or value < 1:
        raise ValueError(f"{name} must be a positive int, got {value!r}")
    return int(value)


def _number(name: str, value: Any, *, minimum: float = 0.0) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float | np.number):
        raise ValueError(f"{name} must be a number, got {value!r}")
    v = float(value)
    if not math.isfinite(v) or v < minimum:
        raise ValueError(f"{name} must be a finite number >= {minimum:g}, got {value!r}")
    return v


@dataclass(slots=True)
class _Episode:
    """Per-episode constants: sizes, layout maps and the static parts of the observation."""

    instance: Instance
    sim: Simulator
    R: int
    D: int
    T: int
    N: int
    seed: int
    node_pad: np.ndarray  # real node -> padded index
    pad_node: np.ndarray  # padded index -> real node, -1 for padding
    xy: np.ndarray  # N x 2 node coordinates (float64)
    rel: np.ndarray  # N x N x 2: clipped offset of node n from node p (float32)
    here: np.ndarray  # N x N x 4: offset dx, dy, travel time / t_max, here flag (float32)
    onehot: np.ndarray  # (K + 1) x K: row k one-hot, row -1 (empty) all zero
    small: bool  # capacities and demands <= UNIT: quantities need no clipping
    inv_tmax: float
    arange: np.ndarray  # 0..R-1
    inv_cap: np.ndarray  # R x K: 1 / capacity, 0 where the capacity is 0
    inv_stock0: np.ndarray  # D x K: 1 / max(initial stock, 1)
    inv_need0: np.ndarray  # K: 1 / initial total need, 0 where none
    caps: np.ndarray  # R x K capacity (float64)
    robots: np.ndarray  # padded robot rows with the static columns filled
    depots: np.ndarray  # padded depot rows with the static columns filled
    tasks: np.ndarray  # padded task rows with the static columns filled
    glob: np.ndarray  # the global vector with the static entries filled
    robot_valid: np.ndarray
    depot_valid: np.ndarray
    task_valid: np.ndarray


class RoboschedEnv(gym.Env[dict[str, Any], np.int64]):
    """The reference problem as a Gymnasium environment, one step per robot decision.

    See the module docstring for the action layout, the observation and the reward.

    Args:
        instance: play this instance in every episode (mutually exclusive with ``tier``/``ltl``).
        tier: draw instances of this tier (1-4 or ``"stress"``); None (and no ``instance``)
            draws over the paper's training ranges.
        ltl: attach the tier's clause set to drawn instances (needs a tier; ``"stress"`` always
            has clauses).
        params: physical constants of the simulator (default :class:`~robosched.sim.Params`).
        shaping: lambda of the progress shaping (reward ``shaping`` times the change of the
            fraction of tasks completed); 0 disables it.
        max_robots: robot rows of the observation.
        max_depots: depot rows (and the first block of MOVE actions).
        max_tasks: task rows (and the second block of MOVE actions).
        invalid_action: ``"penalize"`` (an action outside the mask is ignored and costs
            ``invalid_penalty``; the default, which ``check_env`` needs) or ``"raise"`` (it
            raises :class:`~robosched.errors.InvalidActionError`).
        invalid_penalty: the reward lost for an ignored action (``"penalize"`` only).
        render_mode: must be None (the env does not render).
        skip_forced: apply decisions with a single allowed action inside the env (see
            "Forced decisions" in the module docstring).

    Raises:
        ValueError: an option is invalid, or the instance or tier does not fit the padding.
    """

    metadata: dict[str, Any] = {"render_modes": []}  # noqa: RUF012

    def __init__(
        self,
        *,
        instance: Instance | None = None,
        tier: int | str | None = None,
        ltl: bool = False,
        params: Params | None = None,
        shaping: float = 10.0,
        max_robots: int = 36,
        max_depots: int = 6,
        max_tasks: int = 100,
        invalid_action: Literal["raise", "penalize"] = "penalize",
        invalid_penalty: float = 1.0,
        render_mode: str | None = None,
        skip_forced: bool = False,
    ) -> None:
        if not isinstance(skip_forced, bool):
            raise ValueError(f"skip_forced must be a bool, got {skip_forced!r}")
        self.skip_forced = skip_forced
        if instance is not None and not isinstance(instance, Instance):
            raise ValueError(
                f"instance must be a robosched Instance or None, got {type(instance).__name__}"
            )
        if not isinstance(ltl, bool):
            raise ValueError(f"ltl must be a bool, got {ltl!r}")
        if instance is not None and (tier is not None or ltl):
            raise ValueError(
                "give either instance= (a fixed instance brings its own clauses) or tier=/ltl= "
                "(drawn instances), not both"
            )
        self._tier = _tier_key(tier) if instance is None else None
        if instance is None and ltl and self._tier is None:
            raise ValueError("ltl=True needs a tier: the training ranges have no clause counts")
        if params is None:
            params = Params()
        if not isinstance(params, Params):
            raise ValueError(f"params must be a robosched Params, got {type(params).__name__}")
        if invalid_action not in ("raise", "penalize"):
            raise ValueError(
                f"invalid_action must be 'raise' or 'penalize', got {invalid_action!r}"
            )
        if render_mode is not None:
            raise ValueError(
                f"RoboschedEnv does not render; render_mode must be None, got {render_mode!r}"
            )
        self.render_mode = None
        self.params = params
        self.shaping = _number("shaping", shaping)
        self.invalid_action = invalid_action
        self.invalid_penalty = _number("invalid_penalty", invalid_penalty)
        self.ltl = ltl
        self.max_robots = _positive_int("max_robots", max_robots)
        self.max_depots = _positive_int("max_depots", max_depots)
        self.max_tasks = _positive_int("max_tasks", max_tasks)
        self.max_nodes = self.max_depots + self.max_tasks
        self._instance = instance
        if instance is not None:
            self.num_types = instance.num_types
            self._check_fits(instance)
        else:
            self.num_types = NUM_TYPES
            ranges = TRAINING_RANGES if self._tier is None else TIERS[self._tier]
            what = "the training ranges" if self._tier is None else f"tier {self._tier}"
            hi = ranges.species[1] * ranges.robots_per_species[1]
            self._check_sizes(what, hi, ranges.depots[1], ranges.tasks[1], "can have")
        K = self.num_types
        self.num_actions = self.max_nodes + K + 1
        self.feature_names = _feature_names(K)
        names = self.feature_names
        self.action_space: spaces.Discrete = spaces.Discrete(self.num_actions)
        subspaces: dict[str, spaces.Space[Any]] = {
            "robots": _box(names["robots"], self.max_robots),
            "depots": _box(names["depots"], self.max_depots),
            "tasks": _box(names["tasks"], self.max_tasks),
            "global": _box(names["global"], None),
            "robot_valid": spaces.MultiBinary(self.max_robots),
            "depot_valid": spaces.MultiBinary(self.max_depots),
            "task_valid": spaces.MultiBinary(self.max_tasks),
            "action_mask": spaces.MultiBinary(self.num_actions),
        }
        self.observation_space = spaces.Dict(subspaces)
        self._fixed: _Episode | None = None
        self._ep: _Episode | None = None
        self._robot: int | None = None
        self._ego = 0
        self._mask = np.zeros(self.num_actions, dtype=bool)

    # -- public views ----------------------------------------------------------------------

    @property
    def sim(self) -> Simulator:
        """The simulator of the current episode (read it: stepping or restoring it yourself
        desynchronises the env's caches)."""
        return self._episode().sim

    @property
    def instance(self) -> Instance:
        """The instance of the current episode."""
        return self._episode().instance

    @property
    def robot(self) -> int | None:
        """The robot deciding now (None before reset and after the episode ended)."""
        return self._robot

    def action_masks(self) -> np.ndarray:
        """The bool mask over the flat actions of the current decision (all False at the end)."""
        return self._mask.copy()

    def encode_action(self, action: Action | tuple[int, int]) -> int:
        """The flat index of a simulator action (real node ids) in the current episode.

        Raises:
            ValueError: the action names no node, type or operation of this episode.
        """
        ep = self._episode()
        op, arg = int(action[0]), int(action[1])
        if op == MOVE:
            if not 0 <= arg < ep.N:
                raise ValueError(f"MOVE to node {arg}: the instance has nodes 0..{ep.N - 1}")
            return int(ep.node_pad[arg])
        if op == LOAD:
            if not 0 <= arg < self.num_types:
                raise ValueError(f"LOAD type {arg}: the instance has types 0..{self.num_types - 1}")
            return self.max_nodes + arg
        if op == UNLOAD:
            return self.max_nodes + self.num_types
        raise ValueError(f"unknown operation {op} (MOVE=0, LOAD=1, UNLOAD=2)")

    def decode_action(self, index: int) -> Action:
        """The simulator action (real node ids) of a flat index.

        Raises:
            ValueError: the index is out of range or a padding slot.
        """
        ep = self._episode()
        i = self._index(index)
        if i < self.max_nodes:
            node = int(ep.pad_node[i])
            if node < 0:
                raise ValueError(f"action {i} is {self._describe(i)}")
            return Action(MOVE, node)
        if i < self.max_nodes + self.num_types:
            return Action(LOAD, i - self.max_nodes)
        return Action(UNLOAD)

    # -- Gymnasium API ---------------------------------------------------------------------

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        """Start an episode (see the module docstring for what is drawn and the options).

        Raises:
            ValueError: unknown options, or an instance that does not fit the padding.
            SimulationError: a fixed instance whose episode ends before any decision.
        """
        super().reset(seed=seed)
        options = dict(options or {})
        unknown = set(options) - _OPTION_KEYS
        if unknown:
            raise ValueError(
                f"unknown reset option(s) {sorted(unknown)}; known: {sorted(_OPTION_KEYS)}"
            )
        if "instance" in options and "instance_seed" in options:
            raise ValueError("give reset option 'instance' or 'instance_seed', not both")
        if {"order_seed", "record"} & set(options) and "instance" not in options:
            raise ValueError("reset options 'order_seed' and 'record' go with 'instance'")
        if "instance" in options:
            inst = options["instance"]
            if not isinstance(inst, Instance):
                raise ValueError(f"reset option 'instance' must be an Instance, got {inst!r}")
            order = options.get("order_seed")
            if order is not None and (isinstance(order, bool) or not isinstance(order, int)):
                raise ValueError(f"reset option 'order_seed' must be an int, got {order!r}")
            record = options.get("record", False)
            if not isinstance(record, bool):
                raise ValueError(f"reset option 'record' must be a bool, got {record!r}")
            self._start(self._load(inst, order_seed=order, record=record))
        elif "instance_seed" in options:
            if self._instance is not None:
                raise ValueError("reset option 'instance_seed' needs a drawing env (tier=...)")
            self._start(self._load(self._draw(options["instance_seed"])))
        elif self._instance is not None:
            if self._fixed is None:
                self._fixed = self._load(self._instance)
            self._start(self._fixed)
        else:
            for _ in range(MAX_REDRAWS):
                s = int(self.np_random.integers(0, 2**31 - 1))
                if self._start(self._load(self._draw(s)), redraw=True):
                    break
            else:
                raise SimulationError(f"{MAX_REDRAWS} drawn instances all ended at once")
        if self.skip_forced:
            _, info = self._apply_forced()
            if info is not None:  # only forced decisions: the episode is already over
                raise SimulationError(
                    "the episode has no decision with a choice (every robot's action was "
                    "forced): nothing to learn or control; use skip_forced=False to step it"
                )
        return self._observe(), self._info(invalid=False)

    def step(
        self, action: int | np.integer | np.ndarray
    ) -> tuple[dict[str, np.ndarray], float, bool, bool, dict[str, Any]]:
        """Apply the deciding robot's action and run to the next decision.

        Raises:
            InvalidActionError: the action is outside the mask (``invalid_action="raise"``).
            SimulationError: the episode is over (call reset).
        """
        self._episode()
        r = self._robot
        if r is None:
            raise SimulationError("the episode is over: call reset()")
        i = self._index(action)  # not an element of the action space: always an error
        if not self._mask[i]:
            if self.invalid_action == "raise":
                raise InvalidActionError(self._invalid_message(i, r))
            return self._observe(), -self.invalid_penalty, False, False, self._info(invalid=True)
        reward, info = self._apply(i)
        if self.skip_forced and info is None:
            more, info = self._apply_forced()
            reward += more
        if info is not None:
            return self._observe(), reward, True, False, info
        return self._observe(), reward, False, False, self._info(invalid=False)

    def _apply(self, i: int) -> tuple[float, dict[str, Any] | None]:
        """Apply the allowed flat action ``i``: its reward, and the terminal info if the
        episode ended (None otherwise)."""
        ep = self._episode()
        sim = ep.sim
        act = self.decode_action(i)
        before = sim.tasks_done
        self._robot = sim.step(act)
        if act.op == UNLOAD:
            self._refresh_need()
        reward = self.shaping * (sim.tasks_done - before) / ep.T
        if self._robot is None:
            self._mask = np.zeros(self.num_actions, dtype=bool)
            result = sim.result()
            reward += -result.makespan if result.success else -self.params.t_max
            info = self._info(invalid=False)
            info["episode"] = result.to_dict()
            return float(reward), info
        self._ego = self._robot
        self._mask = self._flat_mask()
        return float(reward), None

    def _apply_forced(self) -> tuple[float, dict[str, Any] | None]:
        """Apply decisions with a single allowed action until one has a choice or the episode
        ends: their summed reward, and the terminal info if it ended (None otherwise)."""
        reward = 0.0
        info: dict[str, Any] | None = None
        while info is None:
            allowed = np.flatnonzero(self._mask)
            if allowed.size != 1:
                break
            r, info = self._apply(int(allowed[0]))
            reward += r
        return reward, info

    # -- episodes --------------------------------------------------------------------------

    def _episode(self) -> _Episode:
        if self._ep is None:
            raise SimulationError("no episode yet: call reset()")
        return self._ep

    def _check_sizes(self, what: str, robots: int, depots: int, tasks: int, verb: str) -> None:
        for name, have, limit in (
            ("robots", robots, self.max_robots),
            ("depots", depots, self.max_depots),
            ("tasks", tasks, self.max_tasks),
        ):
            if have > limit:
                raise ValueError(
                    f"{what} {verb} {have} {name}, more than max_{name}={limit}: "
                    f"construct the env with max_{name}={have} or more"
                )

    def _check_fits(self, inst: Instance) -> None:
        self._check_sizes("the instance", inst.num_agents, inst.num_depots, inst.num_tasks, "has")
        if inst.num_types != self.num_types:
            raise ValueError(
                f"the instance has {inst.num_types} cargo types, the env {self.num_types}"
            )

    def _draw(self, seed: Any) -> Instance:
        if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
            raise ValueError(f"instance_seed must be a non-negative int, got {seed!r}")
        return generate_instance(int(seed), self._tier, ltl=self.ltl)

    def _load(
        self, inst: Instance, *, order_seed: int | None = None, record: bool = False
    ) -> _Episode:
        """Build the simulator and the static features of an instance."""
        self._check_fits(inst)
        sim = Simulator(inst, params=self.params, seed=order_seed, record=record)
        K = self.num_types
        R, D, T, N = inst.num_agents, inst.num_depots, inst.num_tasks, inst.num_nodes
        node_pad = np.concatenate([np.arange(D), self.max_depots + np.arange(T)])
        pad_node = np.full(self.max_nodes, -1, dtype=np.int64)
        pad_node[node_pad] = np.arange(N)
        xy = sim.node_xy
        rel = np.clip(xy[None, :, :] - xy[:, None, :], -1.0, 1.0).astype(np.float32)
        tm = self.params.t_max
        here = np.zeros((N, N, 4), dtype=np.float32)
        here[:, :, 0:2] = rel
        here[:, :, 2] = np.clip(sim.distance / self.params.speed / tm, 0.0, 1.0)
        here[:, :, 3] = np.eye(N)
        caps = np.asarray(inst.robot_capacities, dtype=np.float64).reshape(R, K)
        inv_cap = np.divide(1.0, caps, out=np.zeros_like(caps), where=caps > 0)
        demand = np.asarray(inst.task_demands, dtype=np.float64).reshape(T, K)
        durations = np.asarray(inst.task_durations or (0.0,) * T, dtype=np.float64)
        stock0 = np.asarray(inst.depot_stock, dtype=np.float64).reshape(D, K)
        need0 = demand.sum(axis=0)
        names = self.feature_names
        robots = np.zeros((self.max_robots, len(names["robots"])), dtype=np.float32)
        robots[:R, K : 2 * K] = np.minimum(caps / UNIT, 1.0)
        depots = np.zeros((self.max_depots, len(names["depots"])), dtype=np.float32)
        depots[:D, 2 + 2 * K] = np.arange(D) / max(self.max_depots - 1, 1)
        tasks = np.zeros((self.max_tasks, len(names["tasks"])), dtype=np.float32)
        tasks[:T, 2 + K : 2 + 2 * K] = np.minimum(demand / UNIT, 1.0)
        tasks[:T, 2 + 3 * K] = np.clip(durations / DURATION_SCALE, 0.0, 1.0)
        glob = np.zeros(len(names["global"]), dtype=np.float32)
        glob[3:6] = (R / self.max_robots, D / self.max_depots, T / self.max_tasks)
        glob[6 + 3 * K : 6 + 4 * K] = np.minimum(caps.sum(axis=0) / (UNIT * self.max_robots), 1)

        def valid(n: int, size: int) -> np.ndarray:
            out = np.zeros(size, dtype=np.int8)
            out[:n] = 1
            return out

        return _Episode(
            instance=inst,
            sim=sim,
            R=R,
            D=D,
            T=T,
            N=N,
            seed=-1 if inst.seed is None else int(inst.seed),
            node_pad=node_pad,
            pad_node=pad_node,
            xy=xy,
            rel=rel,
            here=here,
            onehot=np.eye(K + 1, K),
            small=bool(caps.max(initial=0) <= UNIT and demand.max(initial=0) <= UNIT),
            inv_tmax=1.0 / tm,
            arange=np.arange(R),
            inv_cap=inv_cap,
            inv_stock0=1.0 / np.maximum(stock0, 1.0),
            inv_need0=np.divide(1.0, need0, out=np.zeros_like(need0), where=need0 > 0),
            caps=caps,
            robots=robots,
            depots=depots,
            tasks=tasks,
            glob=glob,
            robot_valid=valid(R, self.max_robots),
            depot_valid=valid(D, self.max_depots),
            task_valid=valid(T, self.max_tasks),
        )

    def _start(self, ep: _Episode, *, redraw: bool = False) -> bool:
        """Reset the episode's simulator; False (with ``redraw``) if it ended at once."""
        robot = ep.sim.reset()
        if robot is None:
            if redraw:
                return False
            raise SimulationError(
                "the instance's episode ends before any robot decides (no robot can ever act): "
                "there is nothing to learn or control"
            )
        self._ep = ep
        self._robot = self._ego = robot
        # the remaining need is cached: only an UNLOAD changes it
        self._inactive = -1  # the active fleet's capacity is recomputed when this changes
        self._active_f = np.zeros(self.num_types)
        self._refresh_need()
        self._mask = self._flat_mask()
        return True

    def _refresh_need(self) -> None:
        """Cache the remaining-need parts of the observation (only an UNLOAD changes them)."""
        ep = self._episode()
        rem = ep.sim.remaining_need().astype(np.float64)
        self._rem_f = np.minimum(rem / UNIT, 1.0).astype(np.float32)
        self._done_f = (rem.sum(axis=1) == 0).astype(np.float32)
        need = rem.sum(axis=0)
        self._need_f = np.concatenate(
            [np.minimum(need / (UNIT * self.max_tasks), 1.0), np.minimum(need * ep.inv_need0, 1.0)]
        )

    # -- actions ---------------------------------------------------------------------------

    def _index(self, action: Any) -> int:
        """The flat index of ``action``; anything outside the action space is an error."""
        a = action
        if isinstance(a, np.ndarray) and a.size == 1:
            a = a.reshape(()).item()
        if isinstance(a, bool | np.bool_) or not isinstance(a, int | np.integer):
            raise InvalidActionError(f"an action is an int index, got {action!r}")
        if not 0 <= a < self.num_actions:
            raise InvalidActionError(f"action {a} is out of range 0..{self.num_actions - 1}")
        return int(a)

    def _describe(self, i: int) -> str:
        ep = self._ep
        if i < self.max_depots:
            if ep is not None and i < ep.D:
                return f"MOVE to depot {i} (node {i})"
            return f"MOVE to padding depot slot {i} (no such depot)"
        if i < self.max_nodes:
            t = i - self.max_depots
            if ep is not None and t < ep.T:
                return f"MOVE to task {t} (node {ep.D + t})"
            return f"MOVE to padding task slot {t} (no such task)"
        if i < self.max_nodes + self.num_types:
            return f"LOAD type {i - self.max_nodes}"
        return "UNLOAD"

    def _invalid_message(self, i: int, r: int) -> str:
        allowed = np.flatnonzero(self._mask).tolist()
        shown = ", ".join(f"{a} = {self._describe(a)}" for a in allowed[:12])
        more = f", ... ({len(allowed)} in all)" if len(allowed) > 12 else ""
        return (
            f"action {i} ({self._describe(i)}) is not allowed for robot {r} at time "
            f"{self.sim.time:.4f}; allowed: {shown}{more} (use env.action_masks())"
        )

    def _flat_mask(self) -> np.ndarray:
        ep = self._episode()
        flat = ep.sim.mask.flat(ep.N, self.num_types)
        out = np.zeros(self.num_actions, dtype=bool)
        out[ep.node_pad] = flat[: ep.N]
        out[self.max_nodes :] = flat[ep.N :]
        return out

    # -- observations ----------------------------------------------------------------------

    def _info(self, *, invalid: bool) -> dict[str, Any]:
        ep = self._episode()
        return {
            "robot": -1 if self._robot is None else self._robot,
            "time": float(ep.sim.time),
            "tasks_done": ep.sim.tasks_done,
            "num_tasks": ep.T,
            "instance_seed": ep.seed,
            "action_mask": self._mask.copy(),
            "invalid_action": invalid,
        }

    def _observe(self) -> dict[str, np.ndarray]:
        ep = self._episode()
        sim = ep.sim
        K, R, D, T = self.num_types, ep.R, ep.D, ep.T
        t = sim.time
        e = self._ego
        p = sim.node_of(e)
        rr = range(R)
        nodes = np.fromiter(map(sim.node_of, rr), np.int64, R)
        cargo = np.fromiter(chain.from_iterable(map(sim.cargo, rr)), np.int64, 2 * R)
        status_list = list(map(sim.status, rr))
        busy = np.fromiter(map(sim.busy_until, rr), np.float64, R)
        eff = np.maximum(sim.effective_need(), 0) * (1.0 / UNIT)
        clock = min(max(t / self.params.t_max, 0.0), 1.0)
        rel = ep.rel[p]

        robots = ep.robots.copy()
        inv = ep.onehot[cargo[0::2]] * (cargo[1::2, None] * (1.0 / UNIT))
        robots[:R, :K] = inv if ep.small else np.minimum(inv, 1.0)
        dest = rel[nodes]
        robots[:R, 2 * K + 2 : 2 * K + 4] = dest
        origin = np.fromiter(map(sim.origin, rr), np.int64, R)
        m = np.flatnonzero((origin != nodes) & (busy > t + _EPS))  # moving: interpolate
        if m.size:
            depart = np.fromiter(map(sim.departed, m.tolist()), np.float64, m.size)
            start, end = ep.xy[origin[m]], ep.xy[nodes[m]]
            f = np.minimum(np.maximum((t - depart) / (busy[m] - depart), 0), 1)
            pos = start + f[:, None] * (end - start) - ep.xy[p]
            dest = dest.copy()
            dest[m] = np.minimum(np.maximum(pos, -1.0), 1.0)
            robots[m, 2 * K + 4] = 1.0
        robots[:R, 2 * K : 2 * K + 2] = dest
        robots[:R, 2 * K + 5] = np.minimum(np.maximum(busy - t, 0.0) * ep.inv_tmax, 1.0)
        robots[ep.arange, np.add(status_list, 2 * K + 6)] = 1.0
        robots[e, 2 * K + 10] = 1.0
        robots[:R, 2 * K + 11 : 2 * K + 13] = (clock, 1.0 - clock)

        stock = sim.stock()
        depots = ep.depots.copy()
        depots[:D, 2 : 2 + K] = np.minimum(stock * ep.inv_cap[e], 1.0)
        depots[:D, 2 + K : 2 + 2 * K] = np.minimum(stock * ep.inv_stock0, _STOCK_RATIO_MAX)

        tasks = ep.tasks.copy()
        tasks[:T, 2 : 2 + K] = self._rem_f
        tasks[:T, 2 + 2 * K : 2 + 3 * K] = eff if ep.small else np.minimum(eff, 1.0)
        tasks[:T, 4 + 3 * K] = self._done_f
        # offsets and travel times from the ego's node, one gather for depots and tasks
        here = ep.here[p]
        depots[:D, 0:2] = here[:D, 0:2]
        depots[:D, 3 + 2 * K] = here[:D, 2]
        depots[:D, 4 + 2 * K] = here[:D, 3]
        tasks[:T, 0:2] = here[D:, 0:2]
        tasks[:T, 3 + 3 * K] = here[D:, 2]
        tasks[:T, 5 + 3 * K] = here[D:, 3]

        glob = ep.glob.copy()
        glob[0:3] = (clock, 1.0 - clock, sim.tasks_done / T)
        glob[6 : 6 + K] = self._need_f[:K]
        glob[6 + K : 6 + 2 * K] = np.minimum(eff.sum(axis=0) * (UNIT / self.max_tasks), 1.0)
        glob[6 + 2 * K : 6 + 3 * K] = self._need_f[K:]
        inactive = status_list.count(INACTIVE)
        if inactive != self._inactive:
            self._inactive = inactive
            active = ep.caps[np.not_equal(status_list, INACTIVE)].sum(axis=0)
            self._active_f = np.minimum(active / (UNIT * self.max_robots), 1.0)
        glob[6 + 4 * K :] = self._active_f

        return {
            "robots": robots,
            "depots": depots,
            "tasks": tasks,
            "global": glob,
            "robot_valid": ep.robot_valid.copy(),
            "depot_valid": ep.depot_valid.copy(),
            "task_valid": ep.task_valid.copy(),
            "action_mask": self._mask.astype(np.int8),
        }


if ENV_ID not in gym.registry:
    gym.register(id=ENV_ID, entry_point="robosched.env:RoboschedEnv")
