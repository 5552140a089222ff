"""Scheduling methods, by name: the registry that ``robosched run --method NAME`` reads.

The methods robosched ships, online and offline, are listed in :mod:`robosched.methods.builtin`;
``aliswc`` is the learned policy and ``aliswc-hinted`` the learned policy reading greedy+'s
ranking (:mod:`robosched.aliswc`).

The modules point one way: :mod:`~robosched.methods.spec` says what a method is, the methods
build on it, :mod:`~robosched.methods.registry` looks methods up and loads plugins, and
:mod:`~robosched.methods.builtin` alone imports every method to build the default registry.
This package imports each public name from its module on first use (PEP 562), so importing a
method's module loads neither the registry nor the other methods.
See :mod:`robosched.methods.registry` to add one, from this package or from another (an entry
point of the group ``robosched.methods``, or a module ``robosched run --plugin`` imports).

>>> from robosched.methods import available_methods, get_method
>>> sorted(available_methods())[:3]
['aliswc', 'aliswc-hinted', 'avnr']
>>> get_method("greedy").online, get_method("ga").online
(True, False)
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ltlshield.lazy import lazy_package

if TYPE_CHECKING:
    from robosched.methods.builtin import available_methods, get_method, register_method
    from robosched.methods.greedy import greedy
    from robosched.methods.greedyplus import GreedyPlus
    from robosched.methods.random import RandomPolicy
    from robosched.methods.registry import load_plugin, policy_method
    from robosched.methods.spec import Method, Policy, Solver

#: The module of each public name, imported on first use.
_LAZY: dict[str, str] = {
    **dict.fromkeys(
        ("available_methods", "get_method", "register_method"), "robosched.methods.builtin"
    ),
    "greedy": "robosched.methods.greedy",
    "GreedyPlus": "robosched.methods.greedyplus",
    "RandomPolicy": "robosched.methods.random",
    **dict.fromkeys(("load_plugin", "policy_method"), "robosched.methods.registry"),
    **dict.fromkeys(("Method", "Policy", "Solver"), "robosched.methods.spec"),
}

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

lazy_package(__name__, _LAZY)
