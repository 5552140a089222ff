"""The physical constants of an episode (paper Table I)."""

from __future__ import annotations

import math
from dataclasses import dataclass

__all__ = ["Params"]


@dataclass(frozen=True, slots=True)
class Params:
    """Physical constants (paper Table I). All methods must use the same.

    Attributes:
        speed: distance per time unit, all robots.
        load_time: duration of LOAD.
        unload_time: duration of UNLOAD.
        t_max: time limit; an episode still running then fails.
    """

    speed: float = 0.2
    load_time: float = 0.2
    unload_time: float = 0.2
    t_max: float = 500.0

    def __post_init__(self) -> None:
        for name in ("speed", "load_time", "unload_time", "t_max"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
                raise ValueError(f"Params.{name} must be a finite number, got {v!r}")
            if v < 0 or (name in ("speed", "t_max") and v == 0):
                raise ValueError(f"Params.{name} must be positive, got {v!r}")
            object.__setattr__(self, name, float(v))
