"""The vector env: N episodes of the single env stepped in lockstep (see :mod:`robosched.env`)."""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Sequence
from typing import TYPE_CHECKING, Any, Literal

import numpy as np
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from robosched.env.environment import MAX_REDRAWS, RoboschedEnv
from robosched.env.lockstep import ObjectEpisodes, Rules
from robosched.errors import InvalidActionError, SimulationError
from robosched.generate import generate_instance, tier_key
from robosched.instance import Instance
from robosched.sim import Params, Simulator

if TYPE_CHECKING:
    from robosched.env.arrays import EpisodeArrays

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
        rules = Rules(
            shaping=self.shaping,
            penalty=self.invalid_penalty,
            t_max=self.params.t_max,
            skip_forced=self.skip_forced,
            max_depots=self.max_depots,
            max_nodes=self.max_nodes,
            num_actions=self.num_actions,
        )
        sizes: dict[str, Any] = dict(
            max_robots=self.max_robots,
            max_depots=self.max_depots,
            max_tasks=self.max_tasks,
            params=self.params,
        )
        clauses = ltl or self._tier == "stress" or (instance is not None and instance.clauses)
        #: the episodes: compiled arrays when none can have clauses, else simulator objects
        self._episodes: ObjectEpisodes | EpisodeArrays
        if clauses:
            self._episodes = ObjectEpisodes(n, rules=rules, num_types=self.num_types, **sizes)
        else:  # numba, imported (and the kernels loaded) only now
            from robosched.env.arrays import EpisodeArrays

            self._episodes = EpisodeArrays(n, rules=rules, num_types=self.num_types, **sizes)
        self._rngs: list[np.random.Generator | None] = [None] * n
        self._num_tasks = np.zeros(n, dtype=np.int64)
        self._seeds = np.zeros(n, dtype=np.int64)
        self._started = False
        self._rows = np.arange(n)

    # -- public views ------------------------------------------------------------------------

    def action_masks(self) -> np.ndarray:
        """The bool masks of every env's current decision, ``(num_envs, num_actions)``."""
        return self._episodes.mask.astype(bool)

    @property
    def sims(self) -> list[Simulator]:
        """Each env's simulator, in its episode's state now. Read them: with clauses they are
        the episodes themselves, and stepping one desynchronises the env; without clauses each is
        a simulator of the env's instance that the env never reads, brought to the episode's
        state when asked for after a step (the same object through an episode: snapshot it to
        keep a state)."""
        self._check_started()
        return [self._episodes.sim(i) for i in range(self.num_envs)]

    @property
    def instances(self) -> list[Instance]:
        """Each env's current instance."""
        self._check_started()
        return [self._episodes.instance(i) for i in range(self.num_envs)]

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
        self._episodes.refresh()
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
        self._check_started()
        n = self.num_envs
        episodes = self._episodes
        acts = self._actions(actions)
        allowed = episodes.mask[self._rows, acts] != 0
        if self.invalid_action == "raise" and not allowed.all():
            i = int(np.flatnonzero(~allowed)[0])
            raise InvalidActionError(self._invalid_message(i, int(acts[i])))
        rewards, ended = episodes.step(acts, allowed)
        terminated = np.zeros(n, dtype=bool)
        terminated[ended] = True
        infos: dict[str, Any] = {}
        if ended:
            final_obs = np.full(n, None, dtype=object)
            final_info: dict[str, Any] = {}
            nothing = np.zeros(self.num_actions, dtype=bool)
            for i in ended:
                final_obs[i], result = episodes.final(i)
                info = self._info(i, invalid=False, mask=nothing)
                info["episode"] = result.to_dict()
                final_info = self._add_info(final_info, info, i)
                self._start(i)
            mask = np.zeros(n, dtype=bool)
            mask[ended] = True
            infos["final_obs"], infos["_final_obs"] = final_obs, mask
            infos["final_info"], infos["_final_info"] = final_info, mask.copy()
        episodes.refresh()
        infos.update(self._infos(~allowed))
        return self._obs(), rewards, terminated, np.zeros(n, dtype=bool), infos

    # -- episodes ----------------------------------------------------------------------------

    def _check_started(self) -> None:
        if not self._started:
            raise SimulationError("no episode yet: call reset()")

    def _start(self, i: int) -> None:
        """Start env ``i``'s next episode (a new draw, or its fixed instance again)."""
        if self._instance is not None:
            inst = self._instance
            if not self._episodes.begin(i, inst, same=self._started):
                raise SimulationError(
                    "the instance's episode ends before any robot decides (no robot can ever "
                    "act): there is nothing to learn or control"
                )
        else:
            rng = self._rngs[i]
            if rng is None:
                rng = self._rngs[i] = seeding.np_random()[0]
            for _ in range(MAX_REDRAWS):
                inst = generate_instance(self._next_seed(rng), self._tier, ltl=self.ltl)
                if self._episodes.begin(i, inst, same=False):
                    break
            else:
                raise SimulationError(f"{MAX_REDRAWS} drawn instances all ended at once")
        self._num_tasks[i] = inst.num_tasks
        self._seeds[i] = -1 if inst.seed is None else int(inst.seed)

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

    # -- actions -----------------------------------------------------------------------------

    def _actions(self, actions: Any) -> np.ndarray:
        a = np.asarray(actions)
        if a.shape != (self.num_envs,) or a.dtype.kind not in "iu":
            raise InvalidActionError(
                f"actions must be {self.num_envs} int indices (one per env), got an array of "
                f"shape {a.shape} and dtype {a.dtype}"
            )
        if a.min() < 0 or a.max() >= self.num_actions:
            i = int(np.flatnonzero((a < 0) | (a >= self.num_actions))[0])
            raise InvalidActionError(
                f"env {i}: action {int(a[i])} is out of range 0..{self.num_actions - 1}"
            )
        return a.astype(np.intp, copy=False)

    def _invalid_message(self, i: int, a: int) -> str:
        episodes = self._episodes
        allowed = np.flatnonzero(episodes.mask[i]).tolist()
        shown = ", ".join(map(str, allowed[:12])) + (
            f", ... ({len(allowed)} in all)" if len(allowed) > 12 else ""
        )
        return (
            f"env {i}: action {a} is not allowed for robot {episodes.robot[i]} at time "
            f"{episodes.time[i]:.4f}; allowed: {shown} (use envs.action_masks())"
        )

    # -- observations and infos --------------------------------------------------------------

    def _obs(self) -> dict[str, np.ndarray]:
        b = self._episodes
        obs: dict[str, np.ndarray] = {
            "robots": b.robots,
            "depots": b.depots,
            "tasks": b.tasks,
            "global": b.glob,
            "robot_valid": b.robot_valid,
            "depot_valid": b.depot_valid,
            "task_valid": b.task_valid,
            "action_mask": b.mask,
        }
        return {k: v.copy() for k, v in obs.items()} if self.copy else obs

    def _info(self, i: int, *, invalid: bool, mask: np.ndarray) -> dict[str, Any]:
        """The single env's info of env ``i``."""
        episodes = self._episodes
        return {
            "robot": episodes.deciding(i),
            "time": float(episodes.time[i]),
            "tasks_done": int(episodes.tasks_done[i]),
            "num_tasks": int(self._num_tasks[i]),
            "instance_seed": int(self._seeds[i]),
            "action_mask": mask,
            "invalid_action": invalid,
        }

    def _infos(self, invalid: np.ndarray) -> dict[str, Any]:
        """Every env's info, batched as Gymnasium's vector envs batch them (each key with its
        ``_key`` mask)."""
        n = self.num_envs
        episodes = self._episodes
        infos: dict[str, Any] = {
            "robot": np.array(episodes.robot, dtype=np.int64),
            "time": episodes.time.copy(),
            "tasks_done": np.array(episodes.tasks_done, dtype=np.int64),
            "num_tasks": self._num_tasks.copy(),
            "instance_seed": self._seeds.copy(),
            "action_mask": episodes.mask.astype(bool),
            "invalid_action": invalid.copy(),
        }
        every = np.ones((len(_INFO_KEYS), n), dtype=bool)  # one row per key
        for key, row in zip(_INFO_KEYS, every, strict=True):
            infos[f"_{key}"] = row
        return infos
