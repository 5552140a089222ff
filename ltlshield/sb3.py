"""Train with Stable-Baselines3 behind a shield (the optional ``sb3`` extra).

:class:`ShieldCallback` logs what the :class:`~ltlshield.gym.ShieldWrapper` in each training env
did, per rule, to SB3's logger (TensorBoard when the model has ``tensorboard_log``), and checks at
the start of training that the shield's masks fit the actions the model picks.
:func:`check_action_masks` is that check on its own.

Example (``examples/minigrid_maskable_ppo.py`` is a complete run)::

    from sb3_contrib import MaskablePPO
    from stable_baselines3.common.vec_env import DummyVecEnv

    venv = DummyVecEnv([lambda: ShieldWrapper(make_env(), rules, labels=labels)] * 4)
    model = MaskablePPO("MlpPolicy", venv, tensorboard_log="runs")  # masks via action_masks()
    model.learn(20_000, callback=ShieldCallback())  # shield/no-lava/violated, ...
"""

from __future__ import annotations

from typing import Any

import numpy as np

try:
    from gymnasium import spaces
    from stable_baselines3.common.callbacks import BaseCallback
    from stable_baselines3.common.vec_env import VecEnv
except ImportError as err:  # the optional extra is missing
    raise ImportError(
        "ltlshield.sb3 needs Stable-Baselines3, an optional extra: pip install '.[sb3]' in the "
        "ltlshield checkout (or pip install 'stable-baselines3>=2.3,<3' 'sb3-contrib>=2.3,<3')"
    ) from err

from ltlshield.counters import RuleCounts
from ltlshield.errors import ShieldError
from ltlshield.results import ClauseId

__all__ = ["ShieldCallback", "check_action_masks"]

_FIELDS = ("blocked", "replaced", "violated")


def check_action_masks(venv: VecEnv) -> None:
    """Check that every env of ``venv`` has ``action_masks()`` and that each mask is as long as
    ``venv``'s action space needs (``Discrete(n)``: n; ``MultiDiscrete``: ``sum(nvec)``), as
    MaskablePPO reads them. Call it after ``venv.reset()``.

    A wrapper outside the :class:`~ltlshield.gym.ShieldWrapper` that changes the action space
    makes the mask the wrong size, which MaskablePPO would only notice as a reshape error in
    its action distribution.

    Raises:
        ShieldError: an env has no ``action_masks``, the action space is neither ``Discrete``
            nor ``MultiDiscrete``, or a mask's size does not fit it.
    """
    space = venv.action_space
    if isinstance(space, spaces.Discrete):
        need = int(space.n)
    elif isinstance(space, spaces.MultiDiscrete) and space.nvec.ndim == 1:
        need = int(space.nvec.sum())
    else:
        raise ShieldError(
            f"the training env's action space is {space}; a shield masks Discrete or "
            "one-dimensional MultiDiscrete actions"
        )
    have = venv.has_attr("action_masks")
    if not have:
        raise ShieldError(
            "the training env has no action_masks(): wrap each env with "
            "ltlshield.gym.ShieldWrapper(...) before vectorising it"
        )
    for i, mask in enumerate(venv.env_method("action_masks")):
        size = np.asarray(mask).size
        if size != need:
            raise ShieldError(
                f"env {i} of the training env masks {size} actions, but its action space "
                f"{space} has {need}: a wrapper outside ShieldWrapper changed the action space; "
                "put ShieldWrapper outside every wrapper that changes actions (observation "
                "wrappers, Monitor and TimeLimit can go either side), or mask with "
                "sb3_contrib's ActionMasker(env, ltlshield.gym.mask_fn), which checks the stack"
            )


class ShieldCallback(BaseCallback):
    """Log the shield's per-rule counters to SB3's logger while a model trains.

    At every step it reads ``self.locals["infos"]``; for each episode that ended (a
    ``ShieldWrapper`` puts ``"episode"`` in ``info["shield"]`` then) it records, per rule:

    - ``shield/<rule>/blocked``, ``.../replaced``, ``.../violated``: that episode's counts
      (:class:`~ltlshield.counters.RuleCounts`), averaged over the episodes that ended since
      the logger last wrote (``violated`` is then the share of episodes that broke the rule);
    - ``shield_total/<rule>/blocked``, ``.../replaced``, ``.../violated``: the counts over all
      ended episodes of all envs since the envs were made, and ``shield_total/episodes``.

    With ``tensorboard_log`` set on the model these go to TensorBoard; with ``verbose=1`` to the
    printed table too. At the start of training it runs :func:`check_action_masks` on the
    training env.

    Args:
        prefix: the first part of every key (``shield`` and ``shield_total`` by default).
        verbose: SB3's verbosity (0: quiet, 1: say when the check passed).

    Raises:
        ShieldError: (at the start of training) from :func:`check_action_masks`.
    """

    def __init__(self, *, prefix: str = "shield", verbose: int = 0) -> None:
        if not isinstance(prefix, str) or not prefix or "/" in prefix:
            raise ValueError(f"prefix must be a nonempty str without '/', got {prefix!r}")
        super().__init__(verbose=verbose)
        self._prefix = prefix
        self._by_env: dict[int, dict[ClauseId, RuleCounts]] = {}
        self._episodes = 0

    @property
    def episodes(self) -> int:
        """How many episodes have ended while this callback watched."""
        return self._episodes

    def totals(self) -> dict[ClauseId, RuleCounts]:
        """Per rule, the counts over all ended episodes of all envs (what ``shield_total/...``
        last logged)."""
        out: dict[ClauseId, RuleCounts] = {}
        for counts in self._by_env.values():
            for cid, c in counts.items():
                out[cid] = out.get(cid, RuleCounts()) + c
        return out

    def _on_training_start(self) -> None:
        venv = self.training_env
        check_action_masks(venv)
        if self.verbose >= 1:
            print(f"ShieldCallback: the masks of {venv.num_envs} envs fit {venv.action_space}")

    def _on_step(self) -> bool:
        ended = False
        for i, info in enumerate(self.locals["infos"]):
            shield: dict[str, Any] | None = info.get("shield")
            if shield is None or "episode" not in shield:
                continue
            ended = True
            self._episodes += 1
            for cid, counts in shield["episode"].items():
                for field in _FIELDS:
                    self.logger.record_mean(f"{self._prefix}/{cid}/{field}", getattr(counts, field))
            self._by_env[i] = shield["total"]
        if ended:
            for cid, counts in self.totals().items():
                for field in _FIELDS:
                    self.logger.record(
                        f"{self._prefix}_total/{cid}/{field}", getattr(counts, field)
                    )
            self.logger.record(f"{self._prefix}_total/episodes", self._episodes)
        return True
