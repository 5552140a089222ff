"""The checks of the render functions' arguments: matplotlib present, numbers in range, the output
path's suffix, and a recorded result that belongs to the instance.
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Any

import numpy as np

from robosched.instance import Instance
from robosched.sim import EpisodeResult
from robosched.sim.masks import MOVE

__all__: list[str] = []


_MPL_MISSING = "robosched render needs matplotlib: pip install '.[viz]' in the ltlshield checkout"


def require_matplotlib() -> None:
    try:
        import matplotlib  # noqa: F401
    except ImportError as err:
        raise ImportError(_MPL_MISSING) from err


def real(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float | np.integer | np.floating):
        raise TypeError(f"{name} must be a number, got {type(value).__name__} {value!r}")
    out = float(value)
    if not math.isfinite(out):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return out


def positive(name: str, value: Any, *, upper: float | None = None) -> float:
    out = real(name, value)
    if out <= 0 or (upper is not None and out > upper):
        rng = f"in (0, {upper:g}]" if upper is not None else "positive"
        raise ValueError(f"{name} must be {rng}, got {value!r}")
    return out


def count(name: str, value: Any, *, minimum: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int | np.integer):
        raise TypeError(f"{name} must be an int, got {type(value).__name__} {value!r}")
    if value < minimum:
        raise ValueError(f"{name} must be at least {minimum}, got {value}")
    return int(value)


def out_path(path: Any, suffix: str) -> Path:
    if not isinstance(path, str | os.PathLike):
        raise TypeError(f"path must be a str or os.PathLike, got {type(path).__name__}")
    out = Path(path)
    if out.suffix.lower() != suffix:
        raise ValueError(f"path must end in {suffix} (the file is written as {suffix[1:]}): {out}")
    return out


def check_inputs(instance: Any, result: Any) -> None:
    if not isinstance(instance, Instance):
        raise TypeError(f"instance must be a robosched.Instance, got {type(instance).__name__}")
    if not isinstance(result, EpisodeResult):
        raise TypeError(f"result must be a robosched.EpisodeResult, got {type(result).__name__}")
    if not result.segments:
        raise ValueError(
            "the result has no recorded schedule (result.segments is empty): "
            "run the episode with record=True"
        )
    if len(result.completion_times) != instance.num_tasks:
        raise ValueError(
            f"the result has {len(result.completion_times)} completion times but the instance "
            f"has {instance.num_tasks} tasks: the result belongs to another instance"
        )
    robots, nodes = instance.num_agents, instance.num_nodes
    for s in result.segments:
        origin_ok = 0 <= s.origin < nodes if s.kind == MOVE else s.origin < nodes
        if not (0 <= s.robot < robots and 0 <= s.node < nodes and origin_ok):
            raise ValueError(
                f"segment {s} names a robot or node the instance does not have "
                f"({robots} robots, {nodes} nodes): the result belongs to another instance"
            )
