"""The default method registry: every method robosched ships, and the functions that read it.

This is the one module that imports both the baselines and the learned policy
(:mod:`robosched.aliswc.method`): they know only :mod:`robosched.methods.spec`, and this module
puts them in :data:`DEFAULT_REGISTRY`, which ``robosched run --method NAME``, ``robosched bench``
and plugins (:func:`register_method`) use.

Online methods decide inside the simulator: ``greedy`` (the paper's), ``greedy+`` (ours),
``greedy+c`` (greedy+ with its coordination terms on) and ``rollout`` (a lookahead over greedy+),
plus ``random``. Offline ones plan first and replay the plan in the same shielded simulator:
``ga`` and ``avnr`` (the paper's baselines) and ``ortools``. ``aliswc`` is the learned policy
(the network deciding alone) and ``aliswc-hinted`` the network reading greedy+'s ranking.
"""

from __future__ import annotations

from robosched.aliswc.method import ALISWC, ALISWC_HINTED
from robosched.methods.avnr import AVNR
from robosched.methods.ga import GA
from robosched.methods.greedy import greedy
from robosched.methods.greedyplus import COORDINATED, GreedyPlus
from robosched.methods.random import RandomPolicy
from robosched.methods.registry import Registry, policy_method
from robosched.methods.rollout import ROLLOUT, ROLLOUT_LITE
from robosched.methods.routing import ORTOOLS
from robosched.methods.spec import Method

__all__ = ["DEFAULT_REGISTRY", "available_methods", "get_method", "register_method"]

#: The registry of ``robosched run`` and ``robosched bench``: robosched's methods, in this order,
#: then the plugins'.
DEFAULT_REGISTRY = Registry(
    (
        policy_method(
            "greedy",
            lambda seed: greedy,
            "the paper's Greedy: unload, else load the lowest type, else move to the nearest node",
        ),
        policy_method(
            "random",
            lambda seed: RandomPolicy(seed=seed),
            "a uniformly random allowed action (a sanity baseline)",
        ),
        policy_method(
            "greedy+",
            lambda seed: GreedyPlus(),
            "Greedy that loads by need, scarcity and distance and delivers most per distance",
        ),
        policy_method(
            "greedy+c",
            lambda seed: GreedyPlus(**COORDINATED),
            "greedy+ that counts other robots' free cargo as supply and delivers where it is "
            "better placed than the other carriers",
        ),
        ROLLOUT,
        ROLLOUT_LITE,
        GA,
        AVNR,
        ORTOOLS,
        ALISWC,
        ALISWC_HINTED,
    )
)


def register_method(method: Method, *, replace: bool = False) -> Method:
    """Add a method to the default registry (``replace=True`` to overwrite one)."""
    return DEFAULT_REGISTRY.register(method, replace=replace)


def get_method(name: str) -> Method:
    """The method called ``name`` in the default registry, or the one an entry point of that
    name declares.

    Raises:
        UnknownMethodError: no method and no entry point has that name.
        PluginError: the entry point of that name cannot be loaded.
    """
    return DEFAULT_REGISTRY.get(name)


def available_methods() -> dict[str, Method]:
    """Every method of the default registry, by name, with those the entry points declare.

    Raises:
        PluginError: an entry point cannot be loaded.
    """
    return DEFAULT_REGISTRY.available()
