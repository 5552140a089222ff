"""robosched: the paper's multi-robot logistics simulator, with its masks, sleep-wake and Greedy.

Instances are values (:class:`Instance`) built by the paper's generator
(:func:`generate_instance`) or read from JSON (:func:`load_instance`). A :class:`Simulator`
runs one episode, event by event; every LTL clause is enforced through an
:class:`ltlshield.Shield` and monitored for the satisfaction rate. Methods (``greedy``, ...) are
a registry that ``robosched run`` reads.

>>> from robosched import generate_instance, run_episode, greedy, tier_seeds
>>> result = run_episode(generate_instance(tier_seeds()[0], tier=1, ltl=True), greedy)
>>> result.success, result.ltl_satisfaction_rate
(True, 1.0)

The package is not called ``sched``: that is a standard-library module, which would shadow it.

The package exports what a user of the simulator needs; the rest is in its modules:
:mod:`robosched.generate` (tiers, ranges, :func:`~robosched.generate.load_benchmark`),
:mod:`robosched.sim` (robot states, segments, snapshots), :mod:`robosched.sim.masks`,
:mod:`robosched.methods` (the registry, plugins, the other policies), :mod:`robosched.run`
(:class:`~robosched.run.Report`, :func:`~robosched.run.summarize`) and :mod:`robosched.errors`
(every error type, all of them :class:`RoboschedError`).

Importing the package loads only its errors: every other name is imported from its module on first
use (PEP 562), so that ``import robosched.cli`` and ``robosched --help`` load no simulator, no
methods and no numpy.
"""

from typing import TYPE_CHECKING

from ltlshield.lazy import lazy_package
from robosched.errors import RoboschedError

if TYPE_CHECKING:
    from robosched.generate import generate_instance, tier_seeds
    from robosched.instance import Instance, load_instance
    from robosched.methods import get_method, greedy, policy_method, register_method
    from robosched.run import Summary, evaluate, run_episode
    from robosched.sim import EpisodeResult, Params, Simulator
    from robosched.sim.masks import LOAD, MOVE, UNLOAD, Action, Mask

#: The module of each public name that is imported on first use.
_LAZY: dict[str, str] = {
    **dict.fromkeys(("generate_instance", "tier_seeds"), "robosched.generate"),
    **dict.fromkeys(("Instance", "load_instance"), "robosched.instance"),
    **dict.fromkeys(("LOAD", "MOVE", "UNLOAD", "Action", "Mask"), "robosched.sim.masks"),
    **dict.fromkeys(
        ("get_method", "greedy", "policy_method", "register_method"), "robosched.methods"
    ),
    **dict.fromkeys(("Summary", "evaluate", "run_episode"), "robosched.run"),
    **dict.fromkeys(("EpisodeResult", "Params", "Simulator"), "robosched.sim"),
}
#: Submodules reachable as attributes of the package without an import of their own.
_SUBMODULES = frozenset({"generate", "instance", "methods", "run", "sim"})


__all__ = [
    "LOAD",
    "MOVE",
    "UNLOAD",
    "Action",
    "EpisodeResult",
    "Instance",
    "Mask",
    "Params",
    "RoboschedError",
    "Simulator",
    "Summary",
    "evaluate",
    "generate_instance",
    "get_method",
    "greedy",
    "load_instance",
    "policy_method",
    "register_method",
    "run_episode",
    "tier_seeds",
]

lazy_package(__name__, _LAZY, submodules=_SUBMODULES)
