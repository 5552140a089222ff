"""The method registry: what ``robosched run --method NAME`` and ``robosched bench`` read.

A method turns an instance into an :class:`~robosched.EpisodeResult` scored in the shielded
simulator. Online methods are policies (``policy(sim, robot, mask) -> Action``) wrapped by
:func:`policy_method`; offline ones (search baselines) plan first and replay their plan in the
same simulator (:mod:`robosched.methods.plan`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

from robosched.errors import UnknownMethodError
from robosched.instance import Instance
from robosched.masks import Action, Mask
from robosched.run import run_episode
from robosched.sim import EpisodeResult, Params, Simulator

__all__ = [
    "Method",
    "Policy",
    "Solver",
    "available_methods",
    "get_method",
    "policy_method",
    "register_method",
    "resolve_seed",
]


class Policy(Protocol):
    """Chooses the deciding robot's action from its mask."""

    def __call__(self, sim: Simulator, robot: int, mask: Mask, /) -> Action: ...


class Solver(Protocol):
    """Solves one instance; the result is scored in the shielded simulator."""

    def __call__(
        self,
        instance: Instance,
        *,
        params: Params,
        seed: int | None,
        budget: float | None,
        record: bool = False,
    ) -> EpisodeResult: ...


@dataclass(frozen=True, slots=True)
class Method:
    """A registered method.

    Attributes:
        name: the ``--method`` name.
        solve: ``solve(instance, *, params, seed, budget, record=False) -> EpisodeResult``;
            ``record`` keeps the schedule for pictures.
        description: one line for ``robosched run --help``.
        online: decides inside the simulator (its solve time is the episode's wall time).
        budgeted: uses ``budget`` (a search that stops in time); ``robosched bench`` gives
            such a method the paper's budgets, and the others none.
    """

    name: str
    solve: Solver
    description: str = ""
    online: bool = True
    budgeted: bool = True


_REGISTRY: dict[str, Method] = {}


def register_method(method: Method, *, replace: bool = False) -> Method:
    """Add a method to the registry (``replace=True`` to overwrite one)."""
    if not isinstance(method, Method):
        raise TypeError("register_method takes a robosched.methods.Method")
    if method.name in _REGISTRY and not replace:
        raise ValueError(f"a method named {method.name!r} is already registered")
    _REGISTRY[method.name] = method
    return method


def get_method(name: str) -> Method:
    """The registered method called ``name``."""
    try:
        return _REGISTRY[name]
    except KeyError:
        raise UnknownMethodError(
            f"no method {name!r}; available: {', '.join(sorted(_REGISTRY))}"
        ) from None


def available_methods() -> dict[str, Method]:
    """Every registered method, by name."""
    return dict(_REGISTRY)


def policy_method(
    name: str, make_policy: Callable[[int | None], Policy], description: str = ""
) -> Method:
    """A method that runs ``make_policy(seed)`` inside the simulator."""

    def solve(
        instance: Instance,
        *,
        params: Params,
        seed: int | None,
        budget: float | None,
        record: bool = False,
    ) -> EpisodeResult:
        return run_episode(instance, make_policy(seed), params=params, seed=seed, record=record)

    return Method(name=name, solve=solve, description=description, online=True, budgeted=False)


def resolve_seed(seed: int | None, instance: Instance) -> int:
    """A method's random seed: ``seed``, else the instance's own seed, else 0."""
    return int(seed if seed is not None else (instance.seed or 0))
