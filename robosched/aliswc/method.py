"""``aliswc`` and ``aliswc-hinted`` in the method registry: the shipped checkpoints (or another)
as robosched methods. ``aliswc`` is the network deciding alone; ``aliswc-hinted`` reads
greedy+'s ranking of the allowed actions by its searched scorer (``docs/aliswc.md``).

The network is read with numpy (:func:`robosched.aliswc.policy.load_network`), so playing it
needs no torch. It is loaded on the first episode and kept for the next ones (one per
checkpoint path and process).
"""

from __future__ import annotations

import os
from functools import lru_cache
from pathlib import Path
from typing import TYPE_CHECKING

from robosched.instance import Instance
from robosched.methods.spec import Method
from robosched.sim import EpisodeResult, Params

if TYPE_CHECKING:
    from robosched.aliswc.policy import AliswcPolicy

__all__ = ["ALISWC", "ALISWC_HINTED", "aliswc_method"]


@lru_cache(maxsize=4)
def _policy(checkpoint: str | None) -> AliswcPolicy:
    from robosched.aliswc.policy import DEFAULT_CHECKPOINT, AliswcPolicy, load_network

    net, _ = load_network(checkpoint or DEFAULT_CHECKPOINT)
    return AliswcPolicy(net, greedy=True)


def aliswc_method(
    checkpoint: str | os.PathLike[str] | None = None,
    *,
    name: str = "aliswc",
    description: str = "the learned ALIS-WC policy (attention actor-critic; shipped checkpoint)",
) -> Method:
    """A method that plays a checkpoint greedily (default: the network-only one shipped in the
    package)."""
    path = None if checkpoint is None else os.fspath(checkpoint)

    def solve(
        instance: Instance,
        *,
        params: Params,
        seed: int | None,
        budget: float | None,
        record: bool = False,
    ) -> EpisodeResult:
        return _policy(path).play(instance, params=params, seed=seed, record=record)

    return Method(
        name=name,
        solve=solve,
        description=description,
        online=True,
        budgeted=False,
    )


ALISWC = aliswc_method(
    description="the learned ALIS-WC policy, the network deciding alone (shipped checkpoint)"
)
ALISWC_HINTED = aliswc_method(
    Path(__file__).with_name("weights") / "aliswc_hinted",
    name="aliswc-hinted",
    description="ALIS-WC reading greedy+'s ranking by its searched scorer (shipped checkpoint)",
)
