"""The options of a training run: one frozen, validated dataclass that is also the command line.

Every field is a ``--flag`` of ``python -m robosched.aliswc.train`` (``run_dir`` is
``--run-dir``); the defaults are the recipe of the shipped checkpoint. Construction is keyword
only, so an unknown option is a ``TypeError``, and a value out of its range is a
:class:`TrainConfigError` that names the flag.
"""

from __future__ import annotations

import argparse
import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass, field, fields
from typing import Any

from robosched.aliswc.config import ModelConfig
from robosched.aliswc.hints import HINT_KINDS
from robosched.errors import RoboschedError

__all__ = ["TrainConfig", "TrainConfigError"]

#: The experts a run may imitate (``--teacher``).
TEACHERS = ("rollout", "greedy+", "greedy+c")
#: The tiers whose sizes a run may draw its instances with (``--tier``).
TIERS = ("1", "2", "3", "4")


class TrainConfigError(RoboschedError, ValueError):
    """A training option is out of its range (the message names its flag)."""


def _opt(default: Any, help: str) -> Any:
    return field(default=default, metadata={"help": help})


def _flag(name: str) -> str:
    return "--" + name.replace("_", "-")


@dataclass(frozen=True, slots=True, kw_only=True)
class TrainConfig:
    """Everything a training run depends on; also the command line (``--run-dir`` ...)."""

    run_dir: str = _opt("runs/aliswc", "where checkpoints, data, logs and state go")
    seed: int = _opt(0, "seeds torch, shuffles and the instance streams")
    workers: int = _opt(
        2, "worker processes of the rollout expert's demonstrations and labels and of validation"
    )
    envs: int = _opt(64, "envs of the vector env that DAgger's and PPO's batched rollouts step")
    resume: bool = _opt(False, "continue the run in run_dir where it stopped")
    init: str | None = _opt(None, "start from this checkpoint (skips demos/BC/DAgger)")
    tier: str | None = _opt(
        None,
        "draw instances with this tier's sizes (default: the paper's "
        "training ranges); never tier seeds, clauses only with --dagger-clauses",
    )
    # network (reference problem, section 8: d 128, 8 heads; smaller by default for CPU speed)
    d_model: int = _opt(64, "embedding size")
    heads: int = _opt(4, "attention heads")
    layers: int = _opt(2, "encoder layers over the joint robot and destination set")
    ff: int = _opt(128, "feed-forward width")
    hint: str = _opt(
        "rank",
        "what the network reads of greedy+: 'rank' (its top 3 actions), 'margin', or 'none' "
        "(the network decides alone)",
    )
    threads: int = _opt(2, "torch threads for the gradient steps")
    # imitation
    teacher: str = _opt(
        "rollout",
        "the expert imitated: 'rollout' (over greedy+, k=3; scored candidates, labelled in "
        "workers), 'greedy+' or 'greedy+c' (its own choices: hard labels, cheap, batched)",
    )
    demos: int = _opt(
        400, "expert episodes (0: PPO from a random network, no labels, BC or DAgger)"
    )
    bc_epochs: int = _opt(4, "behaviour-cloning epochs over the demonstrations")
    label_temperature: float = _opt(
        0.1, "soft labels: candidate c gets weight exp(-regret(c) / T), regret in time units"
    )
    deviation_weight: float = _opt(
        10.0, "extra loss weight of the states where greedy+'s first choice is not the best"
    )
    bc_lr: float = _opt(1e-3, "behaviour-cloning learning rate (Adam)")
    batch_size: int = _opt(256, "behaviour-cloning minibatch")
    dagger_rounds: int = _opt(1, "DAgger rounds after BC")
    dagger_episodes: int = _opt(16, "learner episodes per DAgger round")
    dagger_fraction: float = _opt(0.25, "share of the learner's choice states the expert labels")
    dagger_epochs: int = _opt(1, "epochs over all imitation data per DAgger round")
    dagger_clauses: bool = _opt(
        False,
        "DAgger's instances carry clause sets (robosched.generate.clause_counts), so the "
        "network is taught at the masks and orders clauses make",
    )
    # PPO (the paper's values where the CPU allows)
    ppo_updates: int = _opt(5, "PPO updates")
    ppo_steps: int = _opt(
        2048, "choice transitions per update, at least (whole episodes, one per env at least)"
    )
    lr: float = _opt(1e-4, "PPO learning rate at the start (the paper: 5e-4 from scratch)")
    lr_final: float = _opt(1e-5, "PPO learning rate after lr_decay_updates")
    lr_decay_updates: int = _opt(100, "updates over which the learning rate decays linearly")
    clip: float = _opt(0.2, "PPO clip range")
    epochs: int = _opt(4, "PPO epochs per update")
    minibatch: int = _opt(512, "PPO minibatch")
    gae_lambda: float = _opt(0.95, "GAE lambda")
    gamma: float = _opt(1.0, "discount")
    ent_coef: float = _opt(0.005, "entropy bonus")
    vf_coef: float = _opt(0.5, "value loss weight")
    max_grad_norm: float = _opt(40.0, "gradient-norm clip")
    shaping: float = _opt(10.0, "lambda of the potential-based progress shaping")
    # evaluation and checkpoints
    eval_episodes: int = _opt(16, "validation episodes (training-range seeds, not tier seeds)")
    checkpoint_every: int = _opt(5, "PPO updates between checkpoints (and evaluations)")
    # scorer search (robosched.aliswc.search)
    search_generations: int = _opt(
        20, "generations of the hint scorer's search (0: keep greedy+'s constants)"
    )
    search_pairs: int = _opt(8, "antithetic pairs per generation (plus the mean and greedy+)")
    search_elite: int = _opt(5, "elite candidates per cross-entropy step")
    search_instances: int = _opt(128, "training-range instances per generation (fresh each one)")
    search_valid: int = _opt(256, "validation instances that pick the constants kept")
    search_std: float = _opt(0.2, "initial spread of the search vector")

    def __post_init__(self) -> None:
        for f in fields(self):
            v = getattr(self, f.name)
            if f.type in ("int", "float"):
                number = (int,) if f.type == "int" else (int, float)
                if isinstance(v, bool) or not isinstance(v, number) or v < 0:
                    raise TrainConfigError(f"{_flag(f.name)} must be >= 0, got {v!r}")
            elif f.type == "bool" and not isinstance(v, bool):
                raise TrainConfigError(f"{_flag(f.name)} must be True or False, got {v!r}")
            elif f.type == "str" and not (isinstance(v, str) and v):
                raise TrainConfigError(f"{_flag(f.name)} must be a non-empty path, got {v!r}")
        for name, kinds in (("hint", HINT_KINDS), ("teacher", TEACHERS)):
            if getattr(self, name) not in kinds:
                raise TrainConfigError(
                    f"{_flag(name)} must be one of {', '.join(kinds)}, got {getattr(self, name)!r}"
                )
        positive = (
            "workers",
            "envs",
            "threads",
            "batch_size",
            "minibatch",
            "checkpoint_every",
        )
        for name in positive:
            if getattr(self, name) < 1:
                raise TrainConfigError(f"{_flag(name)} must be >= 1, got {getattr(self, name)!r}")
        if not 0 < self.dagger_fraction <= 1:
            raise TrainConfigError(
                f"--dagger-fraction must be in (0, 1], got {self.dagger_fraction}"
            )
        if self.tier is not None and self.tier not in TIERS:
            raise TrainConfigError(
                f"--tier must be one of {', '.join(TIERS)} (or left out), got {self.tier!r}"
            )
        if self.search_generations and not (
            self.search_pairs >= 1
            and 1 <= self.search_elite <= 2 * self.search_pairs + 2
            and self.search_instances >= 1
            and self.search_valid >= 1
        ):
            raise TrainConfigError(
                "the scorer search needs --search-pairs >= 1, --search-elite between 1 and "
                "2 * pairs + 2, and --search-instances, --search-valid >= 1 "
                "(or --search-generations 0 to skip it)"
            )

    def model_config(self) -> ModelConfig:
        """The network a new run builds (without ``--init``): its sizes and hints (greedy+'s
        default scorer)."""
        return ModelConfig(
            d_model=self.d_model, heads=self.heads, layers=self.layers, ff=self.ff, hint=self.hint
        )

    def teacher_constants(self) -> tuple[tuple[str, float], ...]:
        """The ``GreedyPlus`` constants of a greedy+ teacher: ``greedy+c``'s coordination terms
        (:data:`~robosched.methods.greedyplus.COORDINATED`), or greedy+'s defaults."""
        from robosched.methods.greedyplus import COORDINATED

        return tuple(COORDINATED.items()) if self.teacher == "greedy+c" else ()

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)

    @classmethod
    def parser(cls) -> argparse.ArgumentParser:
        """The command line of ``python -m robosched.aliswc.train``: one flag per field."""
        ap = argparse.ArgumentParser(
            prog="python -m robosched.aliswc.train",
            description="Train the ALIS-WC policy: demonstrations, BC, DAgger, PPO, scorer search.",
        )
        for f in fields(cls):
            help_ = f"{f.metadata['help']} (default: {f.default})"
            if f.type == "bool":
                ap.add_argument(_flag(f.name), action="store_true", help=help_)
            else:
                kind = {"int": int, "float": float}.get(str(f.type), str)
                ap.add_argument(_flag(f.name), type=kind, default=f.default, help=help_)
        return ap

    @classmethod
    def from_argv(cls, argv: Sequence[str] | None = None) -> TrainConfig:
        """The configuration of a command line; a bad value exits 2 with its message."""
        ap = cls.parser()
        ns = ap.parse_args(argv)
        try:
            return cls(**vars(ns))
        except TrainConfigError as err:
            ap.error(str(err))
