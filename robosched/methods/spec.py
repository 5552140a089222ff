"""What a method is: a :class:`Method` (name, solve function, flags), and the protocols of its
parts, a :class:`Policy` that decides inside the simulator and a :class:`Solver` that solves a
whole instance.

This module knows no method and no registry: the methods (:mod:`robosched.methods.greedy`, ...)
and :func:`robosched.run.evaluate` build on it, :mod:`robosched.methods.registry` looks methods
up by name, and :mod:`robosched.methods.builtin` registers the ones robosched ships.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

if TYPE_CHECKING:
    from robosched.instance import Instance
    from robosched.sim import EpisodeResult, Params, Simulator
    from robosched.sim.masks import Action, Mask

__all__ = ["Method", "Policy", "Solver"]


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
