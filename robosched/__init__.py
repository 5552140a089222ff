"""robosched: the paper's multi-robot logistics simulator, with its masks, sleep-wake and Greedy.

Instances are values (:class:`Instance`) built by the paper's generator
(:func:`generate_instance`, :func:`load_benchmark`) or read from JSON. A :class:`Simulator`
runs one episode, event by event; every LTL clause is enforced through an
:class:`ltlshield.Shield` and monitored for the satisfaction rate. Methods (``greedy``, ...) are
a registry that ``robosched run`` reads.

>>> from robosched import generate_instance, run_episode, greedy, tier_seeds
>>> result = run_episode(generate_instance(tier_seeds()[0], tier=1, ltl=True), greedy)
>>> result.success, result.ltl_satisfaction_rate
(True, 1.0)

The package is not called ``sched``: that is a standard-library module, which would shadow it.

Importing the package loads only its errors: every other name is imported from its module on first
use (PEP 562), so that ``import robosched.cli`` and ``robosched --help`` load no simulator, no
methods and no numpy.
"""

from typing import TYPE_CHECKING

from ltlshield.lazy import lazy_package
from robosched.errors import (
    InvalidActionError,
    InvalidInstanceError,
    MissingDependencyError,
    PluginError,
    RoboschedError,
    SimulationError,
    SourceError,
    UnknownMethodError,
)

if TYPE_CHECKING:
    from robosched.generate import (
        NUM_TYPES,
        TIERS,
        TRAINING_RANGES,
        Ranges,
        generate_instance,
        load_benchmark,
        tier_clauses,
        tier_ranges,
        tier_seeds,
    )
    from robosched.instance import Clause, Instance, load_instance
    from robosched.methods import (
        Method,
        Policy,
        RandomPolicy,
        available_methods,
        get_method,
        greedy,
        load_plugin,
        policy_method,
        register_method,
    )
    from robosched.run import Summary, evaluate, run_episode, summarize
    from robosched.sim import (
        BUSY,
        INACTIVE,
        READY,
        SLEEPING,
        EpisodeResult,
        Params,
        Segment,
        SimSnapshot,
        Simulator,
    )
    from robosched.sim.masks import LOAD, MOVE, UNLOAD, Action, Mask

#: The module of each public name that is imported on first use.
_LAZY: dict[str, str] = {
    **dict.fromkeys(
        (
            "NUM_TYPES",
            "TIERS",
            "TRAINING_RANGES",
            "Ranges",
            "generate_instance",
            "load_benchmark",
            "tier_clauses",
            "tier_ranges",
            "tier_seeds",
        ),
        "robosched.generate",
    ),
    **dict.fromkeys(("Clause", "Instance", "load_instance"), "robosched.instance"),
    **dict.fromkeys(("LOAD", "MOVE", "UNLOAD", "Action", "Mask"), "robosched.sim.masks"),
    **dict.fromkeys(
        (
            "Method",
            "Policy",
            "RandomPolicy",
            "available_methods",
            "get_method",
            "greedy",
            "load_plugin",
            "policy_method",
            "register_method",
        ),
        "robosched.methods",
    ),
    **dict.fromkeys(("Summary", "evaluate", "run_episode", "summarize"), "robosched.run"),
    **dict.fromkeys(
        (
            "BUSY",
            "INACTIVE",
            "READY",
            "SLEEPING",
            "EpisodeResult",
            "Params",
            "Segment",
            "SimSnapshot",
            "Simulator",
        ),
        "robosched.sim",
    ),
}
#: Submodules that importing the package used to load, still reachable as attributes.
_SUBMODULES = frozenset({"generate", "instance", "methods", "run", "sim"})


__all__ = [
    "BUSY",
    "INACTIVE",
    "LOAD",
    "MOVE",
    "NUM_TYPES",
    "READY",
    "SLEEPING",
    "TIERS",
    "TRAINING_RANGES",
    "UNLOAD",
    "Action",
    "Clause",
    "EpisodeResult",
    "Instance",
    "InvalidActionError",
    "InvalidInstanceError",
    "Mask",
    "Method",
    "MissingDependencyError",
    "Params",
    "PluginError",
    "Policy",
    "RandomPolicy",
    "Ranges",
    "RoboschedError",
    "Segment",
    "SimSnapshot",
    "SimulationError",
    "Simulator",
    "SourceError",
    "Summary",
    "UnknownMethodError",
    "available_methods",
    "evaluate",
    "generate_instance",
    "get_method",
    "greedy",
    "load_benchmark",
    "load_instance",
    "load_plugin",
    "policy_method",
    "register_method",
    "run_episode",
    "summarize",
    "tier_clauses",
    "tier_ranges",
    "tier_seeds",
]

lazy_package(__name__, _LAZY, submodules=_SUBMODULES)
