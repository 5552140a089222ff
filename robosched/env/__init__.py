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
      max_tasks)), ``effective_need_k`` (effective need, clipped at 0 per task, summed over
      tasks / max_tasks, clipped to 1: not divided by UNIT), ``need_ratio_k`` (remaining /
      initial need), ``fleet_cap_k`` (total capacity of the fleet / (UNIT * max_robots)),
      ``active_cap_k`` (the same over robots not inactive);
    - ``robot_valid``, ``depot_valid``, ``task_valid``: MultiBinary, 1 for real rows;
    - ``action_mask``: MultiBinary over the flat actions.

    The terminal observation is built for the robot that decided last, with an all-zero
    ``action_mask``.

Vector env
    :class:`RoboschedVectorEnv` steps ``num_envs`` episodes in lockstep, with the single env's
    options, and returns each observation key as one array ``(num_envs, ...)``, the masks as
    ``action_masks()`` ``(num_envs, num_actions)``, rewards and flags as ``(num_envs,)`` arrays
    and the infos batched as Gymnasium batches them (each key with its ``_key`` mask). Env by
    env it gives exactly the single env's observations, masks, rewards and infos: a test steps
    it beside Gymnasium's ``SyncVectorEnv`` over single envs and compares every array, bit for
    bit. ``reset(seed=s)`` seeds env ``i`` with ``s + i``, as ``SyncVectorEnv`` does.

    Auto-reset is Gymnasium's ``SAME_STEP`` mode (``metadata["autoreset_mode"]``): the step
    that ends an env's episode returns the first observation of its next one; the final
    observation is in ``infos["final_obs"][i]`` and the final info, ``"episode"`` included, in
    ``infos["final_info"]`` (masks ``infos["_final_obs"]``, ``infos["_final_info"]``). An
    episode's last reward and ``terminated`` come with that step, as a PPO loop expects.

    The arrays are built in place. Episodes of instances without clauses are arrays stepped
    and observed by code compiled with numba (:mod:`~robosched.env.arrays`,
    :mod:`~robosched.env.kernel`, :mod:`~robosched.env.kernel_obs`; ``sims`` makes a simulator
    in an episode's state when asked); episodes with clauses are simulator objects whose changed
    rows a step re-reads (:mod:`~robosched.env.lockstep`, :mod:`~robosched.env.batch`).
    ``copy=False`` returns the buffers themselves, overwritten by the next step (``copy=True``,
    the default, returns copies). ``reset`` takes no options.

Modules: :mod:`~robosched.env.environment` holds the env class (options, episodes, the flat
action layout), :mod:`~robosched.env.observation` the observations (columns, spaces, an
instance's fixed columns and the builder that reads the simulator's state),
:mod:`~robosched.env.vector` the vector env; its episodes as compiled arrays in
:mod:`~robosched.env.arrays` (with the kernels :mod:`~robosched.env.kernel`,
:mod:`~robosched.env.kernel_sim`, :mod:`~robosched.env.kernel_obs` and numpy's generator in
:mod:`~robosched.env.pcg`) or as simulator objects in :mod:`~robosched.env.lockstep`
(with the batched observations of :mod:`~robosched.env.batch` and one env's episode in
:mod:`~robosched.env.slots`).

The env is registered as ``"robosched/Logistics-v0"`` when this package is imported
(``gymnasium.make("robosched.env:robosched/Logistics-v0", tier=1)`` imports it), with the vector
env as its vector entry point: ``gymnasium.make_vec("robosched/Logistics-v0", num_envs=64,
tier=4)`` makes a :class:`RoboschedVectorEnv` (``vectorization_mode="sync"``: Gymnasium's
``SyncVectorEnv`` over single envs).

>>> import numpy as np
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
>>> envs = RoboschedVectorEnv(4, tier=1)
>>> obs, infos = envs.reset(seed=0)
>>> obs["tasks"].shape, envs.action_masks().shape
((4, 100, 21), (4, 112))
>>> obs, rewards, terminated, truncated, infos = envs.step(envs.action_masks().argmax(axis=1))
>>> rewards.shape, infos["robot"].shape
((4,), (4,))
"""

from __future__ import annotations

try:
    import gymnasium as gym
except ImportError as err:  # pragma: no cover - depends on the installation
    raise ImportError(
        "robosched.env needs gymnasium: pip install '.[gym]' in the ltlshield checkout "
        "(gymnasium>=1.0)"
    ) from err

from robosched.env.environment import ENV_ID, RoboschedEnv
from robosched.env.observation import UNIT
from robosched.env.vector import RoboschedVectorEnv

__all__ = ["ENV_ID", "UNIT", "RoboschedEnv", "RoboschedVectorEnv"]

if ENV_ID not in gym.registry:
    gym.register(
        id=ENV_ID,
        entry_point="robosched.env:RoboschedEnv",
        vector_entry_point="robosched.env:RoboschedVectorEnv",
    )
