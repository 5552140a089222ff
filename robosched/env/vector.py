"""The vector env: N episodes of the single env stepped in lockstep (see :mod:`robosched.env`)."""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Sequence
from typing import Any, Literal

import numpy as np
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from robosched.env.batch import BatchObserver
from robosched.env.environment import MAX_REDRAWS, RoboschedEnv
from robosched.env.lockstep import Rules, Touched, advance
from robosched.env.observation import Observer
from robosched.env.slots import Episode, action_table, forced, mask_bytes
from robosched.errors import InvalidActionError, SimulationError
from robosched.generate import generate_instance, tier_key
from robosched.instance import Instance
from robosched.sim import Action, EpisodeResult, Params, Simulator

__all__ = ["RoboschedVectorEnv"]

_INFO_KEYS = (
    "robot",
    "time",
    "tasks_done",
    "num_tasks",
    "instance_seed",
    "action_mask",
    "invalid_action",
)


class RoboschedVectorEnv(VectorEnv):  # type: ignore[type-arg]
    """``num_envs`` episodes of :class:`~robosched.env.RoboschedEnv` stepped in lockstep, their
    observations built in one array per key.

    Every env gives exactly the single env's observations, masks, rewards and infos for the
    same seeds and actions (see "Vector env" in the :mod:`robosched.env` docstring).
    ``reset(seed=s)`` seeds env ``i`` with ``s + i``, as Gymnasium's ``SyncVectorEnv`` does (a
    list gives one seed per env).

    Auto-reset is Gymnasium's ``SAME_STEP`` mode (``metadata["autoreset_mode"]``): the step that
    ends an env's episode returns the first observation of its next episode, with the final
    observation in ``infos["final_obs"][i]`` and the final info (``"episode"`` included) in
    ``infos["final_info"]``, each with its ``"_final_obs"`` / ``"_final_info"`` mask, as
    ``SyncVectorEnv(..., autoreset_mode="SameStep")`` over single envs gives them.

    Args:
        num_envs: the number of episodes stepped together.
        copy: return copies of the observation arrays (the default). With ``copy=False`` the
            arrays are the env's own buffers, overwritten in place by the next ``step`` or
            ``reset``: copy what you keep (a training loop that stores observations into its own
            tensors copies them anyway).
        seeds: the generator seeds of the drawn instances, taken in turn by whichever env
            starts an episode (at ``reset``, env 0 first, and at each auto-reset), instead of
            the envs' own random draws; ``reset(seed=...)`` then seeds nothing but the action
            space. A training loop uses it to keep to its own instance streams (never tier
            seeds, say). A stream that runs out raises :class:`~robosched.errors.SimulationError`
            at the episode that needs a seed: give more seeds than episodes (an endless
            iterator is fine).
        **the rest**: the options of :class:`~robosched.env.RoboschedEnv` (``instance``,
            ``tier``, ``ltl``, ``params``, ``shaping``, ``max_robots``, ``max_depots``,
            ``max_tasks``, ``invalid_action``, ``invalid_penalty``, ``render_mode``,
            ``skip_forced``), checked as it checks them; each env follows them.

    Raises:
        ValueError: an option is invalid, or the instance or tier does not fit the padding,
            or ``seeds`` is given with a fixed ``instance``.
    """

    metadata: dict[str, Any] = {  # noqa: RUF012
        "render_modes": [],
        "autoreset_mode": AutoresetMode.SAME_STEP,
    }

    def __init__(
        self,
        num_envs: int,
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
        copy: bool = True,
        seeds: Iterable[int] | None = None,
    ) -> None:
        if isinstance(num_envs, bool) or not isinstance(num_envs, int | np.integer) or num_envs < 1:
            raise ValueError(f"num_envs must be a positive int, got {num_envs!r}")
        if not isinstance(copy, bool):
            raise ValueError(f"copy must be a bool, got {copy!r}")
        # the single env checks the options and gives the spaces
        proto = RoboschedEnv(
            instance=instance,
            tier=tier,
            ltl=ltl,
            params=params,
            shaping=shaping,
            max_robots=max_robots,
            max_depots=max_depots,
            max_tasks=max_tasks,
            invalid_action=invalid_action,
            invalid_penalty=invalid_penalty,
            render_mode=render_mode,
            skip_forced=skip_forced,
        )
        if seeds is not None and instance is not None:
            raise ValueError("seeds draws instances: give it without a fixed instance")
        self._seed_stream: Iterator[int] | None = None if seeds is None else iter(seeds)
        self.num_envs = n = int(num_envs)
        self.copy = copy
        self.render_mode = None
        self.params = proto.params
        self.shaping = proto.shaping
        self.invalid_action = proto.invalid_action
        self.invalid_penalty = proto.invalid_penalty
        self.skip_forced = proto.skip_forced
        self.ltl = ltl
        self.max_robots, self.max_depots, self.max_tasks = (
            proto.max_robots,
            proto.max_depots,
            proto.max_tasks,
        )
        self.max_nodes = proto.max_nodes
        self.num_types = proto.num_types
        self.num_actions = proto.num_actions
        self.feature_names = proto.feature_names
        self._tier = tier_key(tier) if instance is None else None
        self._instance = instance
        self.single_observation_space = proto.observation_space
        self.single_action_space = proto.action_space
        self.observation_space = batch_space(self.single_observation_space, n)
        self.action_space = batch_space(self.single_action_space, n)
        self._batch = BatchObserver(
            n,
            max_robots=self.max_robots,
            max_depots=self.max_depots,
            max_tasks=self.max_tasks,
            num_types=self.num_types,
            params=self.params,
        )
        self._rngs: list[np.random.Generator | None] = [None] * n
        self._eps: list[Episode | None] = [None] * n
        self._robots = [0] * n  # the deciding robot (or the last one, at the end)
        self._num_tasks = np.zeros(n, dtype=np.int64)
        self._seeds = np.zeros(n, dtype=np.int64)
        self._results: dict[int, EpisodeResult] = {}  # the results of the episodes that just ended
        self._pending: list[list[int]] = [[] for _ in range(n)]
        self._mask_bytes = [b""] * n
        self._rules = Rules(
            shaping=self.shaping,
            penalty=self.invalid_penalty,
            t_max=self.params.t_max,
            skip_forced=self.skip_forced,
            max_depots=self.max_depots,
            max_nodes=self.max_nodes,
            num_actions=self.num_actions,
        )
        self._mask = np.zeros((n, self.num_actions), np.int8)
        self._action_tables: dict[tuple[int, int], list[Action | None]] = {}
        self._started = False

    # -- public views ------------------------------------------------------------------------

    def action_masks(self) -> np.ndarray:
        """The bool masks of every env's current decision, ``(num_envs, num_actions)``."""
        return self._mask.astype(bool)

    @property
    def sims(self) -> list[Simulator]:
        """Each env's simulator (read them: stepping one yourself desynchronises the env)."""
        return [self._episode(i).sim for i in range(self.num_envs)]

    @property
    def instances(self) -> list[Instance]:
        """Each env's current instance."""
        return [self._episode(i).ob.instance for i in range(self.num_envs)]

    # -- Gymnasium API -----------------------------------------------------------------------

    def reset(
        self,
        *,
        seed: int | Sequence[int | None] | None = None,
        options: dict[str, Any] | None = None,
    ) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        """Start an episode in every env (``seed``: an int seeds env ``i`` with ``seed + i``).

        Raises:
            ValueError: options (none are taken) or a seed list of the wrong length.
            SimulationError: as :meth:`RoboschedEnv.reset <robosched.env.RoboschedEnv.reset>`.
        """
        if options:
            raise ValueError(
                f"RoboschedVectorEnv.reset takes no options, got {sorted(options)}: make a "
                "RoboschedEnv for per-episode instances"
            )
        n = self.num_envs
        if seed is None:
            seeds: list[int | None] = [None] * n
        elif isinstance(seed, int | np.integer) and not isinstance(seed, bool):
            seeds = [int(seed) + i for i in range(n)]
        else:
            seeds = list(seed)  # type: ignore[arg-type]
            if len(seeds) != n:
                raise ValueError(f"reset needs {n} seeds (one per env), got {len(seeds)}")
        if seed is not None:
            self._np_random, self._np_random_seed = seeding.np_random(seeds[0])
        for i, s in enumerate(seeds):
            if s is not None or self._rngs[i] is None:
                self._rngs[i] = seeding.np_random(s)[0]
        for i in range(n):
            self._start(i)
        self._started = True
        self._batch.refresh()
        self._unpack_masks()
        return self._obs(), self._infos(np.zeros(n, dtype=bool))

    def step(
        self, actions: Any
    ) -> tuple[dict[str, np.ndarray], np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        """Apply each env's action; an env whose episode ended starts its next one.

        Raises:
            InvalidActionError: an action out of range, or outside the mask with
                ``invalid_action="raise"`` (checked before any env steps).
            SimulationError: ``reset`` was never called.
        """
        if not self._started:
            raise SimulationError("no episode yet: call reset()")
        n = self.num_envs
        acts = self._actions(actions)
        allowed = self._mask[np.arange(n), acts].astype(bool)
        if self.invalid_action == "raise" and not allowed.all():
            i = int(np.flatnonzero(~allowed)[0])
            raise InvalidActionError(self._invalid_message(i, int(acts[i])))
        touched = Touched()
        rewards, ended = advance(
            self._eps,  # type: ignore[arg-type]
            acts.tolist(),
            allowed.tolist(),
            self._rules,
            robots=self._robots,
            masks=self._mask_bytes,
            results=self._results,
            touched=touched,
        )
        terminated = np.zeros(n, dtype=bool)
        terminated[ended] = True
        invalid = ~allowed
        batch = self._batch
        t = touched
        batch.update(
            self._robots,
            (t.actor_envs, t.actors),
            (t.depot_envs, t.depots),
            (t.task_envs, t.tasks),
            self._pending,
        )
        infos: dict[str, Any] = {}
        if ended:
            final_obs = np.full(n, None, dtype=object)
            final_info: dict[str, Any] = {}
            for i in ended:
                ep = self._episode(i)
                ob = ep.ob
                ob.start()
                nothing = np.zeros(self.num_actions, dtype=bool)
                final_obs[i] = ob.observe(self._robots[i], nothing)
                info = self._info(i, invalid=False, mask=nothing)
                info["episode"] = self._results.pop(i).to_dict()
                final_info = self._add_info(final_info, info, i)
                self._start(i)
            mask = np.zeros(n, dtype=bool)
            mask[ended] = True
            infos["final_obs"], infos["_final_obs"] = final_obs, mask
            infos["final_info"], infos["_final_info"] = final_info, mask.copy()
        batch.refresh()
        self._unpack_masks()
        infos.update(self._infos(invalid))
        return self._obs(), np.array(rewards), terminated, np.zeros(n, dtype=bool), infos

    # -- episodes ----------------------------------------------------------------------------

    def _episode(self, i: int) -> Episode:
        ep = self._eps[i]
        if ep is None:
            raise SimulationError("no episode yet: call reset()")
        return ep

    def _start(self, i: int) -> None:
        """Start env ``i``'s next episode (a new draw, or its fixed instance again)."""
        ep = self._eps[i]
        same = self._instance is not None and ep is not None
        if self._instance is not None:
            if ep is None:
                ep = self._episode_of(self._instance)
            robot = ep.sim.reset()
            if robot is None:
                raise SimulationError(
                    "the instance's episode ends before any robot decides (no robot can ever "
                    "act): there is nothing to learn or control"
                )
        else:
            rng = self._rngs[i]
            if rng is None:
                rng = self._rngs[i] = seeding.np_random()[0]
            for _ in range(MAX_REDRAWS):
                s = self._next_seed(rng)
                ep = self._episode_of(generate_instance(s, self._tier, ltl=self.ltl))
                robot = ep.sim.reset()
                if robot is not None:
                    break
            else:
                raise SimulationError(f"{MAX_REDRAWS} drawn instances all ended at once")
        assert ep is not None and robot is not None
        ep.start()  # (the observer's own caches are filled only for the final observation)
        if self.skip_forced:
            robot = self._apply_forced(ep, robot)
        self._eps[i] = ep
        self._robots[i] = robot
        self._pending[i] = ep.pending
        self._num_tasks[i] = ep.tasks
        self._seeds[i] = ep.ob.seed
        self._mask_bytes[i] = mask_bytes(
            ep.state.mask,  # type: ignore[arg-type]
            ep.depots,
            max_depots=self.max_depots,
            max_nodes=self.max_nodes,
            num_types=self.num_types,
        )
        self._batch.load(i, ep.ob, robot, tables=not same)

    def _next_seed(self, rng: np.random.Generator) -> int:
        """The generator seed of the next drawn instance (the stream's, or a random one)."""
        if self._seed_stream is None:
            return int(rng.integers(0, 2**31 - 1))
        try:
            return int(next(self._seed_stream))
        except StopIteration:
            raise SimulationError(
                "RoboschedVectorEnv: the seeds stream ran out: give more seeds than the "
                "episodes the envs start (an endless iterator is fine)"
            ) from None

    def _episode_of(self, inst: Instance) -> Episode:
        sim = Simulator(inst, params=self.params)
        ob = Observer(
            inst,
            sim,
            params=self.params,
            max_robots=self.max_robots,
            max_depots=self.max_depots,
            max_tasks=self.max_tasks,
            num_types=self.num_types,
        )
        key = (ob.D, ob.T)
        table = self._action_tables.get(key)
        if table is None:
            table = self._action_tables[key] = action_table(
                ob.D,
                ob.T,
                max_depots=self.max_depots,
                max_tasks=self.max_tasks,
                num_types=self.num_types,
            )
        return Episode(ob, table)

    def _apply_forced(self, ep: Episode, robot: int) -> int:
        """Apply the forced decisions at the start of an episode (their rewards are not the
        agent's, as in the single env's reset)."""
        s = ep.state
        while True:
            act = forced(s.mask)  # type: ignore[arg-type]
            if act is None:
                return robot
            nxt = ep.sim.step(act)
            if nxt is None:
                raise SimulationError(
                    "the episode has no decision with a choice (every robot's action was "
                    "forced): nothing to learn or control; use skip_forced=False to step it"
                )
            robot = nxt

    # -- actions -----------------------------------------------------------------------------

    def _actions(self, actions: Any) -> np.ndarray:
        a = np.asarray(actions)
        if a.shape != (self.num_envs,) or not np.issubdtype(a.dtype, np.integer):
            raise InvalidActionError(
                f"actions must be {self.num_envs} int indices (one per env), got an array of "
                f"shape {a.shape} and dtype {a.dtype}"
            )
        bad = np.flatnonzero((a < 0) | (a >= self.num_actions))
        if bad.size:
            i = int(bad[0])
            raise InvalidActionError(
                f"env {i}: action {int(a[i])} is out of range 0..{self.num_actions - 1}"
            )
        return a.astype(np.intp, copy=False)

    def _invalid_message(self, i: int, a: int) -> str:
        ep = self._episode(i)
        allowed = np.flatnonzero(self._mask[i]).tolist()
        shown = ", ".join(map(str, allowed[:12])) + (
            f", ... ({len(allowed)} in all)" if len(allowed) > 12 else ""
        )
        return (
            f"env {i}: action {a} is not allowed for robot {self._robots[i]} at time "
            f"{ep.sim.time:.4f}; allowed: {shown} (use envs.action_masks())"
        )

    def _unpack_masks(self) -> None:
        raw = np.frombuffer(b"".join(self._mask_bytes), np.uint8).reshape(self.num_envs, -1)
        bits = np.unpackbits(raw, axis=1, bitorder="little")[:, : self.num_actions]
        self._mask[...] = bits

    # -- observations and infos --------------------------------------------------------------

    def _obs(self) -> dict[str, np.ndarray]:
        b = self._batch
        obs: dict[str, np.ndarray] = {
            "robots": b.robots,
            "depots": b.depots,
            "tasks": b.tasks,
            "global": b.glob,
            "robot_valid": b.robot_valid,
            "depot_valid": b.depot_valid,
            "task_valid": b.task_valid,
            "action_mask": self._mask,
        }
        return {k: v.copy() for k, v in obs.items()} if self.copy else obs

    def _info(self, i: int, *, invalid: bool, mask: np.ndarray) -> dict[str, Any]:
        """The single env's info of env ``i``."""
        ep = self._episode(i)
        s = ep.state
        return {
            "robot": -1 if s.robot is None else s.robot,
            "time": float(s.time),
            "tasks_done": s.tasks_done,
            "num_tasks": ep.tasks,
            "instance_seed": ep.ob.seed,
            "action_mask": mask,
            "invalid_action": invalid,
        }

    def _infos(self, invalid: np.ndarray) -> dict[str, Any]:
        """Every env's info, batched as Gymnasium's vector envs batch them (each key with its
        ``_key`` mask)."""
        n = self.num_envs
        eps: list[Episode] = self._eps  # type: ignore[assignment]
        infos: dict[str, Any] = {
            "robot": np.array(self._robots, dtype=np.int64),
            "time": self._batch.time.copy(),
            "tasks_done": np.array([ep.state.tasks_done for ep in eps], dtype=np.int64),
            "num_tasks": self._num_tasks.copy(),
            "instance_seed": self._seeds.copy(),
            "action_mask": self._mask.astype(bool),
            "invalid_action": invalid.copy(),
        }
        every = np.ones(n, dtype=bool)
        for key in _INFO_KEYS:
            infos[f"_{key}"] = every.copy()
        return infos
