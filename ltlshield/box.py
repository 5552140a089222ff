"""Per-dimension masks for actions made of several independent choices.

An agent that picks each dimension of a ``MultiDiscrete`` action, or each agent of a parallel
multi-agent step, from its own mask combines choices nobody checked together. Masks that keep
every combination safe describe a *box*: a set of allowed values per dimension whose every
combination is allowed. :func:`safe_box` finds one inside the set of allowed combinations,
greedily and maximal (no removed value can be put back), and never empty while some combination
is allowed.

>>> import numpy as np
>>> allowed = np.array([[True, True, False], [True, True, True]])  # (0, 2) is blocked
>>> [m.tolist() for m in safe_box(allowed)]
[[True, True], [True, True, False]]
"""

from __future__ import annotations

import numpy as np

__all__ = ["safe_box"]


def safe_box(allowed: np.ndarray) -> tuple[np.ndarray, ...]:
    """Per-dimension bool masks whose product lies inside ``allowed`` (a bool array with one
    axis per dimension): every combination of kept values is allowed.

    The box is grown around the allowed combination whose values take part in the fewest
    blocked combinations, by dropping, one at a time, the value with the largest share of
    blocked combinations among those it is in within the box, then putting back every dropped
    value that fits. When nothing is allowed every mask is all false.
    """
    allowed = np.asarray(allowed, dtype=bool)
    if allowed.ndim == 0 or 0 in allowed.shape:
        raise ValueError(
            f"safe_box needs an array with at least one value per axis, got shape {allowed.shape}"
        )
    keep = [np.ones(n, dtype=bool) for n in allowed.shape]
    if allowed.all():
        return tuple(keep)
    if not allowed.any():
        return tuple(np.zeros(n, dtype=bool) for n in allowed.shape)
    blocked = ~allowed
    axes = range(allowed.ndim)
    # the anchor: an allowed combination whose values are in the fewest blocked combinations
    per_value = [blocked.sum(axis=tuple(a for a in axes if a != d)) for d in axes]
    score = sum(per_value[d].reshape([-1 if a == d else 1 for a in axes]) for d in axes) + np.where(
        allowed, 0, blocked.size * allowed.ndim + 1
    )
    anchor = np.unravel_index(int(np.argmin(score)), allowed.shape)
    dropped: list[tuple[int, int]] = []
    while True:
        inside = blocked[np.ix_(*keep)]
        if not inside.any():
            break
        best: tuple[float, int, int] | None = None  # (share blocked, dim, value)
        for d in axes:
            counts = inside.sum(axis=tuple(a for a in axes if a != d))
            values = np.flatnonzero(keep[d])
            size = inside.size // len(values)  # combinations a value of this axis is in
            for count, value in zip(counts.tolist(), values.tolist(), strict=True):
                share = count / size
                if value != anchor[d] and count and (best is None or share > best[0]):
                    best = (share, d, value)
        assert best is not None  # the anchor is allowed, so another value holds a blocked one
        _, d, value = best
        keep[d][value] = False
        dropped.append((d, value))
    for d, value in reversed(dropped):
        keep[d][value] = True
        if blocked[np.ix_(*keep)].any():
            keep[d][value] = False
    return tuple(keep)
