"""Training ALIS-WC on a CPU, one module per phase (``python -m robosched.aliswc.train``).

- :mod:`~robosched.aliswc.training.config`: :class:`TrainConfig`, the options (and the CLI).
- :mod:`~robosched.aliswc.training.run`: the run directory (state, checkpoints, logs).
- :mod:`~robosched.aliswc.training.workers`: the rollouts, as tasks for worker processes.
- :mod:`~robosched.aliswc.training.demos`: phase 1, the expert's demonstrations.
- :mod:`~robosched.aliswc.training.imitation`: phase 2, behaviour cloning.
- :mod:`~robosched.aliswc.training.dagger`: phase 3, DAgger.
- :mod:`~robosched.aliswc.training.ppo`: phase 4, PPO.
- :mod:`~robosched.aliswc.training.scorer_search`: phase 5, the hint scorer's search.
- :mod:`~robosched.aliswc.training.evaluate`: validation after every epoch, round and checkpoint.

:func:`robosched.aliswc.train.train` runs the phases in order.
"""

from __future__ import annotations

__all__: list[str] = []
