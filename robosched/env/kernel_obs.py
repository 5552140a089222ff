"""The observations of :mod:`robosched.env.kernel_sim`'s episodes, compiled: every column that
changes, for every env, from the episode arrays.

The values are :class:`~robosched.env.observation.Observer`'s bit for bit: each is the same
float64 expression, stored as float32. Sums over tasks run in numpy's order (task after task
with several cargo types; numpy's pairwise sum with one). The columns that never change in an
episode are the observer's static arrays, copied in once per episode; :func:`observe_all`
writes the rest.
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
def _block(a: np.ndarray, lo: int, n: int) -> float:
    """numpy's pairwise sum of a run of at most 128 numbers, ``a[lo:lo + n]``."""
    if n < 8:
        res = 0.0
        for i in range(lo, lo + n):
            res += a[i]
        return res
    r = a[lo : lo + 8].copy()
    i = 8
    while i < n - (n % 8):
        for j in range(8):
            r[j] += a[lo + i + j]
        i += 8
    res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]))
    while i < n:
        res += a[lo + i]
        i += 1
    return res


@njit(cache=True, error_model="numpy")
def _pairwise(a: np.ndarray, n: int) -> float:
    """numpy's pairwise sum of ``a[:n]`` (how ``sum`` adds a contiguous float64 run): runs
    longer than 128 are halved (at a multiple of 8) and the halves' sums added; kept without
    recursion, which numba's cache does not keep well."""
    if n <= 128:
        return _block(a, 0, n)
    # the split tree, walked left to right with an explicit stack of (start, length, partial)
    starts = np.empty(64, np.int64)
    lengths = np.empty(64, np.int64)
    sums = np.zeros(64)
    state = np.zeros(64, np.int64)  # 0: not split yet, 1: left half done
    starts[0], lengths[0], top = 0, n, 0
    result = 0.0
    while top >= 0:
        lo, m = starts[top], lengths[top]
        if m <= 128:
            value = _block(a, lo, m)
            top -= 1
            while True:
                if top < 0:
                    result = value
                    break
                if state[top] == 0:  # the left half is done: do the right half
                    sums[top] = value
                    state[top] = 1
                    half = lengths[top] // 2
                    half -= half % 8
                    top += 1
                    starts[top] = starts[top - 1] + half
                    lengths[top] = lengths[top - 1] - half
                    state[top] = 0
                    break
                value = sums[top] + value  # both halves done
                top -= 1
            continue
        half = m // 2
        half -= half % 8
        state[top] = 0
        top += 1
        starts[top], lengths[top], state[top] = lo, half, 0
    return result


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
    effcol,
):
    """Write the changing columns of env ``e``'s observation for every ``e`` in ``envs``.

    ``sizes[e]`` = ``(R, D, T)``; ``xy[e, n]`` node ``n``'s coordinates, ``travel[e, p, n]``
    the travel time / t_max column of the observer's ``here`` table; ``dirty[e, t]``:
    task ``t``'s remaining and effective need may have changed (cleared here); ``seen[e, r]``:
    the cargo type, amount and status robot ``r``'s row was last written with (-9: never);
    ``effcol`` scratch of ``K x max_tasks`` floats. The columns of rows and sums whose inputs
    did not change since the last call are left as they are.
    """
    K = caps.shape[2]
    inv_tmax = 1.0 / t_max
    active = np.zeros(K)
    need = np.zeros(K)
    total = np.zeros(K)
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
            for k in range(K):
                s = float(stock[e, d, k])
                row[2 + k] = min(s * inv_cap[e, ego, k], 1.0)
                row[2 + K + k] = min(s * inv_stock0[e, d, k], _STOCK_RATIO_MAX)
            row[3 + 2 * K] = tp[d]
            row[4 + 2 * K] = 1.0 if d == p else 0.0
        trows = tasks[e]
        g = glob[e]
        need[:] = 0.0
        total[:] = 0.0
        for i in range(T):  # task after task: numpy's order of the sums over tasks
            fresh = dirty[e, i]
            row = trows[i]
            for k in range(K):
                rk = rem[e, i, k]
                need[k] += rk
                v = max(eff[e, i, k], 0) * (1.0 / UNIT)
                effcol[k, i] = v
                total[k] += v
                if fresh:
                    row[2 + k] = min(rk / UNIT, 1.0)
                    row[2 + 2 * K + k] = min(v, 1.0)
            if fresh:
                row[4 + 3 * K] = 1.0 if rem_total[e, i] == 0 else 0.0
                dirty[e, i] = 0
            n = D + i
            row[0] = min(max(ex[n, 0] - x0, -1.0), 1.0)
            row[1] = min(max(ex[n, 1] - y0, -1.0), 1.0)
            row[3 + 3 * K] = tp[n]
            row[5 + 3 * K] = 1.0 if n == p else 0.0
        for k in range(K):
            if K == 1:
                total[k] = _pairwise(effcol[k], T)
            g[6 + k] = min(need[k] / (UNIT * max_tasks), 1.0)
            g[6 + K + k] = min(total[k] * (UNIT / max_tasks), 1.0)
            g[6 + 2 * K + k] = min(need[k] * inv_need0[e, k], 1.0)
        g[0] = clock
        g[1] = 1.0 - clock
        g[2] = tasks_done[e] / T
