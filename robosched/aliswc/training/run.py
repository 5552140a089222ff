"""A training run's directory: where the run is, its checkpoints, its optimiser and its logs.

``run_dir/state.json`` says which phase the run is in and how far it got (so ``--resume``
continues a killed run where it stopped), with the history of every epoch, round, update and
generation; ``latest.safetensors`` with ``latest.json`` hold the network, ``optim.safetensors``
the optimiser; TensorBoard logs go to ``run_dir/tb`` when tensorboard is installed.
"""

from __future__ import annotations

import json
import os
import shutil
import sys
import time
from pathlib import Path
from typing import Any

import torch

from robosched.aliswc.model import ActorCritic
from robosched.aliswc.policy import save_checkpoint
from robosched.aliswc.training.config import TrainConfig
from robosched.errors import RoboschedError

__all__ = ["Run", "RunStateError", "load_optimizer", "progress"]


class RunStateError(RoboschedError, ValueError):
    """A run directory's state does not fit the run asked for (the message says what to do)."""


class Run:
    """A run directory: state, checkpoints, optimiser, logs."""

    def __init__(self, cfg: TrainConfig) -> None:
        self.cfg = cfg
        self.dir = Path(cfg.run_dir)
        self.dir.mkdir(parents=True, exist_ok=True)
        self.state_file = self.dir / "state.json"
        self.state: dict[str, Any] = {
            "phase": "demos",
            "bc_epoch": 0,
            "dagger_round": 0,
            "ppo_update": 0,
            "env_steps": 0,
            "wall": 0.0,
            "ret_mean": 0.0,
            "ret_std": 1.0,
            "history": [],
        }
        self._t0 = time.perf_counter()
        self._wall0 = 0.0
        if cfg.resume:
            if not self.state_file.exists():
                raise RunStateError(
                    f"--resume: no run to resume in {self.dir} (no state.json); "
                    "leave out --resume to start one there"
                )
            self.state.update(json.loads(self.state_file.read_text()))
            self._wall0 = float(self.state["wall"])
            more_rounds = self.state["dagger_round"] < cfg.dagger_rounds
            past = self.state["phase"] in ("ppo", "search", "done")
            if past and more_rounds and self.state["ppo_update"] == 0:
                self.state["phase"] = "dagger"  # resumed with more DAgger rounds, before PPO
            if self.state["phase"] == "done" and self.state["ppo_update"] < cfg.ppo_updates:
                self.state["phase"] = "ppo"  # resumed with more updates: go on
            searched = self.state.get("search", {}).get("generation", 0)
            if self.state["phase"] == "done" and searched < cfg.search_generations:
                self.state["phase"] = "search"  # resumed with more generations
        self._writer: Any = None

    @property
    def wall(self) -> float:
        return self._wall0 + time.perf_counter() - self._t0

    def save_state(self) -> None:
        self.state["wall"] = self.wall
        self.state["config"] = self.cfg.to_dict()
        tmp = self.state_file.with_suffix(".tmp")
        tmp.write_text(json.dumps(self.state, indent=1) + "\n")
        os.replace(tmp, self.state_file)

    def log(self, tag: str, value: float, step: int) -> None:
        if self._writer is None:
            try:
                from torch.utils.tensorboard import SummaryWriter
            except ImportError:  # tensorboard is optional: the history in state.json remains
                self._writer = False
            else:
                self._writer = SummaryWriter(str(self.dir / "tb"))
        if self._writer:
            self._writer.add_scalar(tag, value, step)

    def record(self, **entry: Any) -> None:
        """Append ``entry`` to the history (with the wall time) and log its numbers."""
        entry["wall"] = round(self.wall, 1)
        self.state["history"].append(entry)
        step = int(entry.get("env_steps", self.state["env_steps"]))
        for k, v in entry.items():
            if k not in ("phase", "wall") and isinstance(v, int | float):
                self.log(f"{entry.get('phase', 'run')}/{k}", float(v), step)

    def say(self, phase: str, stats: dict[str, Any]) -> None:
        """One line on stderr with the numbers of ``stats``."""
        shown = ", ".join(f"{k} {v:.4g}" for k, v in stats.items() if isinstance(v, float | int))
        print(f"[{self.wall:7.0f} s] {phase}: {shown}", file=sys.stderr, flush=True)

    def checkpoint(self, model: ActorCritic, opt: torch.optim.Optimizer | None) -> None:
        """Write ``latest`` (network and metadata), the optimiser if given, and the state."""
        meta = {
            "train": self.cfg.to_dict(),
            "ret_mean": self.state["ret_mean"],
            "ret_std": self.state["ret_std"],
            "phase": self.state["phase"],
            "ppo_update": self.state["ppo_update"],
            "env_steps": self.state["env_steps"],
            "wall": round(self.wall, 1),
        }
        save_checkpoint(self.dir / "latest", model, meta)
        if opt is not None:
            _save_optimizer(self.dir / "optim.safetensors", opt)
        self.save_state()

    def finish_phase(
        self,
        model: ActorCritic,
        opt: torch.optim.Optimizer | None,
        *,
        done: str,
        next_phase: str,
    ) -> None:
        """Move on to ``next_phase``, keeping the network as ``after_<done>``."""
        self.state["phase"] = next_phase
        self.checkpoint(model, opt)
        for suffix in (".safetensors", ".json"):
            shutil.copyfile(
                (self.dir / "latest").with_suffix(suffix),
                (self.dir / f"after_{done}").with_suffix(suffix),
            )

    def close(self) -> None:
        if self._writer:
            self._writer.close()


def _save_optimizer(path: Path, opt: torch.optim.Optimizer) -> None:
    from safetensors.torch import save_file

    sd = opt.state_dict()
    tensors = {
        f"{i}.{name}": t.detach().clone().contiguous()
        for i, st in sd["state"].items()
        for name, t in st.items()
        if isinstance(t, torch.Tensor)
    }
    tmp = path.with_suffix(".tmp")
    save_file(tensors, str(tmp), metadata={"param_groups": json.dumps(sd["param_groups"])})
    os.replace(tmp, path)


def load_optimizer(path: Path, opt: torch.optim.Optimizer) -> bool:
    """Load the optimiser state saved at ``path`` into ``opt``; False if there is none."""
    from safetensors import safe_open

    if not path.exists():
        return False
    state: dict[int, dict[str, torch.Tensor]] = {}
    with safe_open(str(path), framework="pt") as f:
        groups = json.loads((f.metadata() or {})["param_groups"])
        for key in f.keys():  # noqa: SIM118 - safe_open is not a mapping
            i, name = key.split(".", 1)
            state.setdefault(int(i), {})[name] = f.get_tensor(key)
    opt.load_state_dict({"state": state, "param_groups": groups})
    return True


def progress(total: int, desc: str, *, unit: str = "ep", initial: int = 0) -> Any:
    """A progress bar on stderr."""
    from tqdm import tqdm

    return tqdm(
        total=total, initial=initial, desc=desc, unit=unit, file=sys.stderr, dynamic_ncols=True
    )
