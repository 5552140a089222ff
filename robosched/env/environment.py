"""The Gymnasium environment class, one step per robot decision (see :mod:`robosched.env`)."""

from __future__ import annotations

import math
from typing import Any, Literal

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from robosched.env.observation import Observer, feature_names, observation_box
from robosched.errors import InvalidActionError, SimulationError
from robosched.generate import NUM_TYPES, TIERS, TRAINING_RANGES, generate_instance, tier_key
from robosched.instance import Instance
from robosched.sim import LOAD, MOVE, UNLOAD, Action, Params, Simulator

__all__ = ["ENV_ID", "RoboschedEnv"]

#: The id under which the env is registered with Gymnasium.
ENV_ID = "robosched/Logistics-v0"
#: Draws of a drawing env before reset gives up on instances that end at once.
MAX_REDRAWS = 100

_OPTION_KEYS = frozenset({"instance", "instance_seed", "order_seed", "record"})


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


class RoboschedEnv(gym.Env[dict[str, Any], np.int64]):
    """The reference problem as a Gymnasium environment, one step per robot decision.

    See the module docstring for the action layout, the observation and the reward.

    Args:
        instance: play this instance in every episode (mutually exclusive with ``tier``/``ltl``).
        tier: draw instances of this tier (1-4 or ``"stress"``); None (and no ``instance``)
            draws over the paper's training ranges.
        ltl: attach a clause set to drawn instances (the tier's counts, or over the training
            ranges :func:`~robosched.generate.clause_counts`; ``"stress"`` always has clauses).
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
        self._tier = tier_key(tier) if instance is None else None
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
        self.feature_names = feature_names(K)
        names = self.feature_names
        self.action_space: spaces.Discrete = spaces.Discrete(self.num_actions)
        subspaces: dict[str, spaces.Space[Any]] = {
            "robots": observation_box(names["robots"], self.max_robots),
            "depots": observation_box(names["depots"], self.max_depots),
            "tasks": observation_box(names["tasks"], self.max_tasks),
            "global": observation_box(names["global"], None),
            "robot_valid": spaces.MultiBinary(self.max_robots),
            "depot_valid": spaces.MultiBinary(self.max_depots),
            "task_valid": spaces.MultiBinary(self.max_tasks),
            "action_mask": spaces.MultiBinary(self.num_actions),
        }
        self.observation_space = spaces.Dict(subspaces)
        self._fixed: Observer | None = None
        self._ep: Observer | None = None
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
        if act.op == UNLOAD:  # the remaining need is cached: only an UNLOAD changes it
            ep.refresh_need()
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

    def _episode(self) -> Observer:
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
    ) -> Observer:
        """Build the simulator and the static features of an instance."""
        self._check_fits(inst)
        sim = Simulator(inst, params=self.params, seed=order_seed, record=record)
        return Observer(
            inst,
            sim,
            params=self.params,
            max_robots=self.max_robots,
            max_depots=self.max_depots,
            max_tasks=self.max_tasks,
            num_types=self.num_types,
        )

    def _start(self, ep: Observer, *, redraw: bool = False) -> bool:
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
        ep.start()
        self._mask = self._flat_mask()
        return True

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
        return self._episode().observe(self._ego, self._mask)
