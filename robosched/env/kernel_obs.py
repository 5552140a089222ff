"""The observations of :mod:`robosched.env.kernel_sim`'s episodes, compiled: every column that
changes, for every env, from the episode arrays.

The values are :class:`~robosched.env.observation.Observer`'s bit for bit: each is the same
float64 expression, stored as float32. The sums over tasks are of integers (the remaining and
the effective need per type), kept by the simulator kernel as it changes them, so their order
does not matter. The columns that never change in an episode are the observer's static arrays,
copied in once per episode; :func:`observe_all` writes the rest.
"""

from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["observe_all"]

UNIT = 5.0  # robosched.env.observation.UNIT
_EPS = 1e-9
_STOCK_RATIO_MAX = 2.0
_INACTIVE = 3


@njit(cache=True, error_model="numpy")
def observe_all(
    envs,
    sizes,
    t_max,
    max_tasks,
    max_robots,
    time,
    tasks_done,
    robot,
    at,
    origin,
    depart,
    amount,
    ctype,
    busy,
    status,
    caps,
    rem,
    rem_total,
    eff,
    need,
    stock,
    xy,
    travel,
    inv_cap,
    inv_stock0,
    inv_need0,
    dirty,
    seen,
    robots,
    depots,
    tasks,
    glob,
):
    """Write the changing columns of env ``e``'s observation for every ``e`` in ``envs``.

    ``sizes[e]`` = ``(R, D, T)``; ``xy[e, n]`` node ``n``'s coordinates, ``travel[e, p, n]``
    the travel time / t_max column of the observer's ``here`` table; ``need[e]``: the sums per
    type (see :class:`~robosched.env.arrays.EpisodeArrays`); ``dirty[e, t]``: task ``t``'s
    remaining and effective need may have changed (cleared here); ``seen[e, r]``: the cargo
    type, amount and status robot ``r``'s row was last written with (-9: never). The columns of
    rows whose inputs did not change since the last call are left as they are.
    """
    K = caps.shape[2]
    inv_tmax = 1.0 / t_max
    active = np.zeros(K)
    for e in envs:
        R, D, T = sizes[e, 0], sizes[e, 1], sizes[e, 2]
        t = time[e]
        ego = robot[e]
        p = at[e, ego]
        clock = min(max(t / t_max, 0.0), 1.0)
        x0, y0 = xy[e, p, 0], xy[e, p, 1]
        tp = travel[e, p]
        ex = xy[e]
        rows = robots[e]
        g = glob[e]
        fleet = False  # some robot became inactive (or stopped being): the active capacity
        for r in range(R):
            row = rows[r]
            k0, a, st = ctype[e, r], amount[e, r], status[e, r]
            last = seen[e, r]
            if k0 != last[0] or a != last[1] or st != last[2]:  # its cargo or status changed
                fleet = fleet or last[2] < 0 or (st == _INACTIVE) != (last[2] == _INACTIVE)
                last[0], last[1], last[2] = k0, a, st
                for k in range(K):
                    row[k] = min(a * (1.0 / UNIT), 1.0) if k == k0 else 0.0
                for j in range(4):
                    row[2 * K + 6 + j] = 1.0 if st == j else 0.0
            n = at[e, r]
            dx = min(max(ex[n, 0] - x0, -1.0), 1.0)
            dy = min(max(ex[n, 1] - y0, -1.0), 1.0)
            row[2 * K + 2] = dx
            row[2 * K + 3] = dy
            b = busy[e, r]
            o = origin[e, r]
            if o != n and b > t + _EPS:  # moving: where it is now, interpolated
                dep = depart[e, r]
                f = min(max((t - dep) / (b - dep), 0.0), 1.0)
                sx, sy = ex[o, 0], ex[o, 1]
                row[2 * K] = min(max(sx + f * (ex[n, 0] - sx) - x0, -1.0), 1.0)
                row[2 * K + 1] = min(max(sy + f * (ex[n, 1] - sy) - y0, -1.0), 1.0)
                row[2 * K + 4] = 1.0
            else:
                row[2 * K] = dx
                row[2 * K + 1] = dy
                row[2 * K + 4] = 0.0
            row[2 * K + 5] = min(max(b - t, 0.0) * inv_tmax, 1.0)
            row[2 * K + 10] = 1.0 if r == ego else 0.0
            row[2 * K + 11] = clock
            row[2 * K + 12] = 1.0 - clock
        if fleet:
            active[:] = 0.0
            for r in range(R):
                if status[e, r] != _INACTIVE:
                    for k in range(K):
                        active[k] += caps[e, r, k]
            for k in range(K):
                g[6 + 4 * K + k] = min(active[k] / (UNIT * max_robots), 1.0)
        drows = depots[e]
        for d in range(D):
            row = drows[d]
            row[0] = min(max(ex[d, 0] - x0, -1.0), 1.0)
            row[1] = min(max(ex[d, 1] - y0, -1.0), 1.0)
            row[3 + 2 * K] = tp[d]
            row[4 + 2 * K] = 1.0 if d == p else 0.0
            for k in range(K):
                s = float(stock[e, d, k])
                row[2 + k] = min(s * inv_cap[e, ego, k], 1.0)
                row[2 + K + k] = min(s * inv_stock0[e, d, k], _STOCK_RATIO_MAX)
        trows = tasks[e]
        for i in range(T):
            row = trows[i]
            if dirty[e, i]:
                dirty[e, i] = 0
                for k in range(K):
                    row[2 + k] = min(rem[e, i, k] / UNIT, 1.0)
                    row[2 + 2 * K + k] = min(max(eff[e, i, k], 0) * (1.0 / UNIT), 1.0)
                row[4 + 3 * K] = 1.0 if rem_total[e, i] == 0 else 0.0
            n = D + i
            row[0] = min(max(ex[n, 0] - x0, -1.0), 1.0)
            row[1] = min(max(ex[n, 1] - y0, -1.0), 1.0)
            row[3 + 3 * K] = tp[n]
            row[5 + 3 * K] = 1.0 if n == p else 0.0
        sums = need[e]
        for k in range(K):
            left = float(sums[1, k])
            g[6 + k] = min(left / (UNIT * max_tasks), 1.0)
            g[6 + K + k] = min(float(sums[2, k]) / max_tasks, 1.0)
            g[6 + 2 * K + k] = min(left * inv_need0[e, k], 1.0)
        g[0] = clock
        g[1] = 1.0 - clock
        g[2] = tasks_done[e] / T
