"""Scheduling methods, by name: the registry that ``robosched run --method NAME`` reads.

Online methods decide inside the simulator: ``greedy`` (the paper's), ``greedy+`` (ours),
``greedy+c`` (greedy+ with its coordination terms on) and ``rollout`` (a lookahead over greedy+),
plus ``random``. Offline ones plan first and replay the plan in the same shielded simulator:
``ga`` and ``avnr`` (the paper's baselines) and ``ortools``. ``aliswc`` is the learned policy
(:mod:`robosched.aliswc`).
See :mod:`robosched.methods.registry` to add one, from this package or from another (an entry
point of the group ``robosched.methods``, or a module ``robosched run --plugin`` imports).

>>> sorted(available_methods())[:3]
['aliswc', 'avnr', 'ga']
>>> get_method("greedy").online, get_method("ga").online
(True, False)
"""

from __future__ import annotations

from robosched.aliswc.method import ALISWC
from robosched.methods.avnr import AVNR
from robosched.methods.ga import GA
from robosched.methods.greedy import greedy
from robosched.methods.greedyplus import COORDINATED, GreedyPlus
from robosched.methods.random import RandomPolicy
from robosched.methods.registry import (
    Method,
    Policy,
    Solver,
    available_methods,
    get_method,
    load_plugin,
    policy_method,
    register_method,
)
from robosched.methods.rollout import ROLLOUT, ROLLOUT_LITE
from robosched.methods.routing import ORTOOLS

__all__ = [
    "GreedyPlus",
    "Method",
    "Policy",
    "RandomPolicy",
    "Solver",
    "available_methods",
    "get_method",
    "greedy",
    "load_plugin",
    "policy_method",
    "register_method",
]


register_method(
    policy_method(
        "greedy",
        lambda seed: greedy,
        "the paper's Greedy: unload, else load the lowest type, else move to the nearest node",
    )
)
register_method(
    policy_method(
        "random",
        lambda seed: RandomPolicy(seed=seed),
        "a uniformly random allowed action (a sanity baseline)",
    )
)
register_method(
    policy_method(
        "greedy+",
        lambda seed: GreedyPlus(),
        "Greedy that loads by need, scarcity and distance and delivers most per distance",
    )
)
register_method(
    policy_method(
        "greedy+c",
        lambda seed: GreedyPlus(**COORDINATED),
        "greedy+ that counts other robots' free cargo as supply and delivers where it is better"
        " placed than the other carriers",
    )
)
register_method(ROLLOUT)
register_method(ROLLOUT_LITE)
register_method(GA)
register_method(AVNR)
register_method(ORTOOLS)
register_method(ALISWC)
