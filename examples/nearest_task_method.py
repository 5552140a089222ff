"""A scheduling method from outside the robosched package: ``nearest-task``, plugged in by name.

The policy looks one leg further than the paper's Greedy. It unloads when it may. At a depot it
loads the cargo type whose nearest task in need is closest. Otherwise it moves to the allowed node
that is nearest counting the leg after it: a depot counts the way from there to the nearest task
that needs a type this robot carries, so an empty robot fetches cargo where it is on its way.

Importing this module registers the method (``register_method``), so ``--plugin`` is enough for
the command line to know it; ``--plugin`` takes this file's path or, where it is importable, its
module name::

    robosched run --tier 1 --plugin examples/nearest_task_method.py --method nearest-task
    robosched run --tier 1 --ltl --plugin examples/nearest_task_method.py \\
        --method greedy --method nearest-task
    PYTHONPATH=examples robosched bench --plugin nearest_task_method --methods nearest-task

A package of your own needs no ``--plugin``: declare the method as an entry point of the group
``robosched.methods`` in its ``pyproject.toml`` and install the package::

    [project.entry-points."robosched.methods"]
    nearest-task = "nearest_task_method:METHOD"
"""

from __future__ import annotations

import math

from robosched import LOAD, MOVE, UNLOAD, Action, Mask, Simulator, policy_method, register_method
from robosched.sim.masks import bits

__all__ = ["METHOD", "nearest_task"]


def _nearest_need(sim: Simulator, node: int, types: list[int]) -> float:
    """The distance from ``node`` to the nearest task that still needs one of ``types``."""
    need = 0
    for k in types:
        need |= sim.needing(k)
    return sim.dist(node, sim.nearest(node, need)) if need else math.inf


def nearest_task(sim: Simulator, robot: int, mask: Mask) -> Action:
    """UNLOAD if allowed; else LOAD the type whose nearest needy task is closest; else MOVE to
    the allowed node nearest counting, for a depot, the leg on to the nearest needy task."""
    if mask.unload:
        return Action(UNLOAD)
    here = sim.node_of(robot)
    if mask.load:
        return Action(LOAD, min(bits(mask.load), key=lambda k: (_nearest_need(sim, here, [k]), k)))
    carried, amount = sim.cargo(robot)
    types = [carried] if amount else [k for k, c in enumerate(sim.capacity(robot)) if c > 0]

    def cost(node: int) -> tuple[float, int]:
        onward = _nearest_need(sim, node, types) if node < sim.num_depots and not amount else 0.0
        return sim.dist(here, node) + (0.0 if math.isinf(onward) else onward), node

    return Action(MOVE, min(bits(mask.move), key=cost))


#: The method, as ``robosched run --method nearest-task`` finds it (and an entry point names it).
METHOD = register_method(
    policy_method(
        "nearest-task",
        lambda seed: nearest_task,
        "load for the nearest task in need; move to the nearest node counting a depot's onward leg",
    )
)
