"""One episode of the simulator of :mod:`robosched.sim` without clauses, compiled, its state in
the arrays of :class:`~robosched.env.arrays.EpisodeArrays` (episode ``e`` of each).

Each function mirrors one of :class:`~robosched.sim.Simulator`'s, decision for decision and
number for number (the same float64 expressions in the same order), with the shield taken
away: no clause means every node is reachable, no robot sleeps and no UNLOAD is held back. Ties
between robots ready at once are broken by the simulator's own generator
(:func:`~robosched.env.pcg.permutation`). Nodes are the instance's (depots ``0..D-1``, then
tasks); masks are written in the env's padded flat layout (MOVE to each padded node, LOAD each
type, UNLOAD).

Compiled with numpy's error model (a float division by zero gives inf instead of raising): no
division here can be by zero (speeds, ``t_max`` and task counts are positive, and a robot is
moving only while its move has a positive duration), and the checks would be paid at every
division.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from robosched.env.pcg import permutation

__all__ = [
    "COMPLETED",
    "DEADLOCK",
    "REASONS",
    "RUNNING",
    "TIME_LIMIT",
    "advance",
    "execute",
    "single",
]

#: ``reason`` codes of an episode, and their names (``EpisodeState.reason``).
RUNNING, COMPLETED, DEADLOCK, TIME_LIMIT = 0, 1, 2, 3
REASONS = ("", "completed", "deadlock", "time limit")

READY, BUSY, INACTIVE = 0, 1, 3  # robosched.sim.state's codes (no robot sleeps without clauses)
MOVE, LOAD, UNLOAD = 0, 1, 2
_EPS = 1e-9


@njit(cache=True, error_model="numpy")
def _add_effective(eff, need, dirty, e, t, k, delta):
    """``EpisodeState.add_effective``, keeping type ``k``'s sums of ``need[e, :, k]`` (see
    :class:`~robosched.env.arrays.EpisodeArrays`); ``dirty[e, t]`` marks the task's row for the
    observation."""
    dirty[e, t] = 1
    old = eff[e, t, k]
    new = old + delta
    eff[e, t, k] = new
    if (old > 0) != (new > 0):
        need[e, 0, k] += 1 if new > 0 else -1
    need[e, 2, k] += max(new, 0) - max(old, 0)


@njit(cache=True, error_model="numpy")
def _decide(e, r, D, T, MD, K, at, amount, ctype, status, res, caps, eff, need, dirty, stock, mask):
    """``Simulator._decide`` without clauses: write robot ``r``'s flat mask and return True, or
    return False (inactive when it has no work; left ready with nothing to do when its work is
    out of its reach, as the simulator leaves it)."""
    t = res[e, r, 0]
    if t >= 0:  # its move's reservation is given back when it decides
        res[e, r, 0] = -1
        _add_effective(eff, need, dirty, e, t, res[e, r, 1], res[e, r, 2])
    work = False
    for k in range(K):
        if caps[e, r, k] > 0 and need[e, 0, k] > 0:
            work = True
            break
    if not work:
        status[e, r] = INACTIVE
        return False
    m = mask[e]
    m[:] = 0
    mn = mask.shape[1] - K - 1  # the padded node count
    p = at[e, r]
    a = amount[e, r]
    if a:
        k = ctype[e, r]
        if need[e, 0, k] > 0:  # some task needs its cargo
            if p >= D and eff[e, p - D, k] > 0:
                m[mn + K] = 1  # UNLOAD here
                return True
            for t in range(T):
                if eff[e, t, k] > 0:
                    m[MD + t] = 1
            return True
        if p < D:
            m[mn + K] = 1
            return True
        for d in range(D):  # back to a depot with it (p is a task: every depot)
            m[d] = 1
        return D > 0
    if p < D:
        loads = False
        for k in range(K):
            if caps[e, r, k] > 0 and stock[e, p, k] and need[e, 0, k] > 0:
                m[mn + k] = 1
                loads = True
        if loads:
            return True
        moves = False
        for d in range(D):
            if d == p:
                continue
            for k in range(K):
                if caps[e, r, k] > 0 and stock[e, d, k] and need[e, 0, k] > 0:
                    m[d] = 1
                    moves = True
                    break
        return moves
    for d in range(D):
        m[d] = 1
    return D > 0


@njit(cache=True, error_model="numpy")
def advance(
    e,
    D,
    T,
    MD,
    K,
    t_max,
    time,
    ended,
    reason,
    robot,
    queue,
    qhead,
    qlen,
    rng,
    order,
    at,
    origin,
    amount,
    ctype,
    busy,
    status,
    res,
    caps,
    eff,
    need,
    dirty,
    stock,
    mask,
):
    """``Simulator._advance``: run episode ``e`` until a robot must decide or it ends."""
    MR = queue.shape[1]
    R = MR
    while True:
        while qlen[e]:
            r = queue[e, qhead[e]]
            qhead[e] = (qhead[e] + 1) % MR
            qlen[e] -= 1
            if _decide(
                e,
                r,
                D,
                T,
                MD,
                K,
                at,
                amount,
                ctype,
                status,
                res,
                caps,
                eff,
                need,
                dirty,
                stock,
                mask,
            ):
                robot[e] = r
                return
        t = np.inf
        for r in range(R):
            if status[e, r] == BUSY and busy[e, r] < t:
                t = busy[e, r]
        if t == np.inf:
            ended[e], reason[e], robot[e] = True, DEADLOCK, -1
            return
        if t > t_max:
            time[e] = t_max
            ended[e], reason[e], robot[e] = True, TIME_LIMIT, -1
            return
        time[e] = t
        n = 0
        for r in range(R):  # robot order: the simulator sorts a batch of ties by robot
            if status[e, r] == BUSY and busy[e, r] <= t + _EPS:
                if amount[e, r] and at[e, r] < D and origin[e, r] != at[e, r]:
                    stock[e, at[e, r], ctype[e, r]] += amount[e, r]
                    amount[e, r] = 0
                    ctype[e, r] = -1
                origin[e, r] = at[e, r]
                status[e, r] = READY
                order[n] = r
                n += 1
        if n > 1:
            perm = order[R:]
            permutation(rng[e], n, perm)
            for i in range(n):
                queue[e, (qhead[e] + qlen[e]) % MR] = order[perm[i]]
                qlen[e] += 1
        else:
            queue[e, (qhead[e] + qlen[e]) % MR] = order[0]
            qlen[e] += 1


@njit(cache=True, error_model="numpy")
def execute(
    e,
    r,
    op,
    arg,
    D,
    T,
    speed,
    load_time,
    unload_time,
    time,
    travel,
    tasks_done,
    ended,
    reason,
    at,
    origin,
    depart,
    amount,
    ctype,
    busy,
    status,
    rtravel,
    res,
    caps,
    rem,
    rem_total,
    completion,
    eff,
    need,
    dirty,
    stock,
    dist,
):
    """``Simulator._execute``: robot ``r`` of episode ``e`` does ``(op, arg)`` now."""
    now = time[e]
    p = at[e, r]
    if op == MOVE:
        d = dist[e, p, arg]
        travel[e] += d
        rtravel[e, r] += d
        until = now + d / speed
        a = amount[e, r]
        if a and arg >= D:
            t, k = arg - D, ctype[e, r]
            q = min(a, eff[e, t, k])
            if q > 0:
                res[e, r, 0], res[e, r, 1], res[e, r, 2] = t, k, q
                _add_effective(eff, need, dirty, e, t, k, -q)
        at[e, r] = arg
        origin[e, r] = p
        depart[e, r] = now
        busy[e, r] = until
        status[e, r] = BUSY
        return
    if op == LOAD:
        amt = min(caps[e, r, arg], stock[e, p, arg])
        stock[e, p, arg] -= amt
        ctype[e, r] = arg
        amount[e, r] = amt
        busy[e, r] = now + load_time
        status[e, r] = BUSY
        return
    k, a = ctype[e, r], amount[e, r]
    busy[e, r] = now + unload_time
    status[e, r] = BUSY
    if p < D:  # drop-off back to stock
        stock[e, p, k] += a
        amount[e, r], ctype[e, r] = 0, -1
        return
    t = p - D
    q = min(a, rem[e, t, k])
    rem[e, t, k] -= q
    need[e, 1, k] -= q
    rem_total[e, t] -= q
    _add_effective(eff, need, dirty, e, t, k, -q)
    amount[e, r] = a - q
    if a == q:
        ctype[e, r] = -1
    if rem_total[e, t] == 0:
        completion[e, t] = now
        tasks_done[e] += 1
        if tasks_done[e] == T:
            ended[e], reason[e] = True, COMPLETED


@njit(cache=True, error_model="numpy")
def single(m: np.ndarray) -> int:
    """The only allowed flat action of mask row ``m``, or -1 when there is a choice."""
    found = -1
    for i in range(m.shape[0]):
        if m[i]:
            if found >= 0:
                return -1
            found = i
    return found
