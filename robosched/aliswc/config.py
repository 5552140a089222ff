"""The ALIS-WC network's sizes and the observation layout it reads (no torch here: the
numpy inference of :mod:`robosched.aliswc.infer` reads checkpoints without it)."""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields
from typing import Any

__all__ = ["ModelConfig", "join_action"]


@dataclass(frozen=True, slots=True)
class ModelConfig:
    """Sizes of the network and of the observation it reads (the env's padding)."""

    d_model: int = 64
    heads: int = 4
    layers: int = 2
    ff: int = 128
    clip: float = 10.0
    num_types: int = 5
    max_robots: int = 36
    max_depots: int = 6
    max_tasks: int = 100
    robot_features: int = 23
    depot_features: int = 15
    task_features: int = 21
    global_features: int = 31
    hint: str = "rank"  # robosched.aliswc.hints.HINT_KINDS
    #: The hint scorer's constants (``GreedyPlus`` keyword arguments, sorted by name; empty:
    #: greedy+'s defaults). Set by the scorer search of ``robosched.aliswc.search``.
    scorer: tuple[tuple[str, float], ...] = ()

    def __post_init__(self) -> None:
        from robosched.aliswc.hints import HINT_KINDS
        from robosched.methods.greedyplus import GreedyPlus

        if self.hint not in HINT_KINDS:
            raise ValueError(f"ModelConfig.hint must be one of {HINT_KINDS}, got {self.hint!r}")
        scorer = tuple(sorted((str(k), float(v)) for k, v in self.scorer))
        object.__setattr__(self, "scorer", scorer)
        try:
            GreedyPlus(**dict(scorer))
        except (TypeError, ValueError) as err:
            raise ValueError(f"ModelConfig.scorer: {err}") from err
        for f in fields(self):
            if f.name in ("hint", "scorer"):
                continue
            v = getattr(self, f.name)
            if isinstance(v, bool) or not isinstance(v, int | float) or not v > 0:
                raise ValueError(f"ModelConfig.{f.name} must be a positive number, got {v!r}")
        if self.d_model % self.heads:
            raise ValueError(
                f"ModelConfig: d_model={self.d_model} is not a multiple of heads={self.heads}"
            )

    @property
    def max_nodes(self) -> int:
        return self.max_depots + self.max_tasks

    @property
    def num_actions(self) -> int:
        return self.max_nodes + self.num_types + 1

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["scorer"] = dict(self.scorer)  # JSON: {"name": value}
        return d

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> ModelConfig:
        known = {f.name for f in fields(cls)}
        unknown = set(data) - known
        if unknown:
            raise ValueError(f"ModelConfig: unknown field(s) {sorted(unknown)}")
        data = dict(data)
        scorer = data.get("scorer", ())
        data["scorer"] = tuple(scorer.items()) if isinstance(scorer, dict) else tuple(scorer)
        return cls(**data)


def join_action(op: int, dest: int, cargo: int, cfg: ModelConfig) -> int:
    """The flat action (the env's layout) of a head choice."""
    if op == 0:
        return dest
    if op == 1:
        return cfg.max_nodes + cargo
    return cfg.max_nodes + cfg.num_types
