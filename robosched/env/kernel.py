"""The simulator of :mod:`robosched.sim`, compiled, for many episodes of instances without clauses.

The vector env steps its episodes here when no instance it can draw has clauses: the state of
every episode lives in arrays (:class:`~robosched.env.arrays.EpisodeArrays`), and one call steps
them all. Each function mirrors one of :class:`~robosched.sim.Simulator`'s, decision for decision
and number for number (the same float64 expressions in the same order), with the shield taken
away: no clause means every node is reachable, no robot sleeps and no UNLOAD is held back.

The decision order's generator is the simulator's: numpy's ``PCG64``, whose state the arrays carry
(``rng[e] = state_hi, state_lo, inc_hi, inc_lo, has_uint32, uinteger``), and ``permutation``
is numpy's Fisher-Yates over its bounded integers, so ties between robots ready at once are
broken as the simulator breaks them.

Nodes are the instance's (depots ``0..D-1``, then tasks); masks are written in the env's padded
flat layout (MOVE to each padded node, LOAD each type, UNLOAD).

The kernels are compiled with numpy's error model (a float division by zero gives inf instead of
raising): no division here can be by zero (speeds, ``t_max`` and task counts are positive, and a
robot is moving only while its move has a positive duration), and the checks would be paid at
every division.
"""

from __future__ import annotations

import numpy as np
from numba import njit

__all__ = [
    "COMPLETED",
    "DEADLOCK",
    "REASONS",
    "RUNNING",
    "TIME_LIMIT",
    "begin_all",
    "permutation",
    "step_all",
]

#: ``reason`` codes of an episode, and their names (``EpisodeState.reason``).
RUNNING, COMPLETED, DEADLOCK, TIME_LIMIT = 0, 1, 2, 3
REASONS = ("", "completed", "deadlock", "time limit")

READY, BUSY, INACTIVE = 0, 1, 3  # robosched.sim.state's codes (no robot sleeps without clauses)
MOVE, LOAD, UNLOAD = 0, 1, 2
_EPS = 1e-9

_M_HI = np.uint64(2549297995355413924)  # PCG64's 128-bit multiplier
_M_LO = np.uint64(4865540595714422341)
_LOW32 = np.uint64(0xFFFFFFFF)
_U32, _U58, _U64, _U63 = np.uint64(32), np.uint64(58), np.uint64(64), np.uint64(63)


# -- numpy's PCG64 and Generator.permutation ---------------------------------------------------


@njit(cache=True, error_model="numpy")
def _mulhi(a: np.uint64, b: np.uint64) -> np.uint64:
    """The high 64 bits of the 128-bit product ``a * b``."""
    a_lo, a_hi = a & _LOW32, a >> _U32
    b_lo, b_hi = b & _LOW32, b >> _U32
    p0, p1, p2, p3 = a_lo * b_lo, a_lo * b_hi, a_hi * b_lo, a_hi * b_hi
    mid = (p0 >> _U32) + (p1 & _LOW32) + (p2 & _LOW32)
    return p3 + (p1 >> _U32) + (p2 >> _U32) + (mid >> _U32)


@njit(cache=True, error_model="numpy")
def _next64(st: np.ndarray) -> np.uint64:
    """PCG64's next output: step the 128-bit state, then XSL-RR of it."""
    hi, lo = st[0], st[1]
    new_lo = lo * _M_LO
    new_hi = _mulhi(lo, _M_LO) + lo * _M_HI + hi * _M_LO
    lo2 = new_lo + st[3]
    carry = np.uint64(1) if lo2 < new_lo else np.uint64(0)
    hi2 = new_hi + st[2] + carry
    st[0], st[1] = hi2, lo2
    v = hi2 ^ lo2
    rot = hi2 >> _U58
    return (v >> rot) | (v << ((_U64 - rot) & _U63))


@njit(cache=True, error_model="numpy")
def _next32(st: np.ndarray) -> np.uint64:
    """PCG64's 32-bit output: each 64-bit output serves two, low half first."""
    if st[4]:
        st[4] = np.uint64(0)
        return st[5]
    n = _next64(st)
    st[4] = np.uint64(1)
    st[5] = n >> _U32
    return n & _LOW32


@njit(cache=True, error_model="numpy")
def _interval(st: np.ndarray, most: int) -> np.int64:
    """A uniform integer in ``0..most`` (``most`` < 2**32), by masked rejection."""
    if most == 0:
        return np.int64(0)
    m = np.uint64(most)
    mask = m
    for shift in (1, 2, 4, 8, 16, 32):
        mask |= mask >> np.uint64(shift)
    while True:
        v = _next32(st) & mask
        if v <= m:
            return np.int64(v)


@njit(cache=True, error_model="numpy")
def permutation(st: np.ndarray, n: int, out: np.ndarray) -> None:
    """``out[:n]`` = ``Generator.permutation(n)`` of the generator whose state is ``st``."""
    for i in range(n):
        out[i] = i
    for i in range(n - 1, 0, -1):
        j = _interval(st, i)
        out[i], out[j] = out[j], out[i]


# -- one episode ---------------------------------------------------------------------------------


@njit(cache=True, error_model="numpy")
def _add_effective(eff, need, dirty, e, t, k, delta):
    """``EpisodeState.add_effective``: ``need[e, k]`` counts the tasks that need type ``k``;
    ``dirty[e, t]`` marks the task's row for the observation."""
    dirty[e, t] = 1
    before = eff[e, t, k] > 0
    eff[e, t, k] += delta
    after = eff[e, t, k] > 0
    if before != after:
        need[e, k] += 1 if after else -1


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
        if caps[e, r, k] > 0 and need[e, k] > 0:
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
        if need[e, k] > 0:  # some task needs its cargo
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
            if caps[e, r, k] > 0 and stock[e, p, k] and need[e, k] > 0:
                m[mn + k] = 1
                loads = True
        if loads:
            return True
        moves = False
        for d in range(D):
            if d == p:
                continue
            for k in range(K):
                if caps[e, r, k] > 0 and stock[e, d, k] and need[e, k] > 0:
                    m[d] = 1
                    moves = True
                    break
        return moves
    for d in range(D):
        m[d] = 1
    return D > 0


@njit(cache=True, error_model="numpy")
def _advance(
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
def _execute(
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
def _single(m: np.ndarray) -> int:
    """The only allowed flat action of mask row ``m``, or -1 when there is a choice."""
    found = -1
    for i in range(m.shape[0]):
        if m[i]:
            if found >= 0:
                return -1
            found = i
    return found


# -- every episode -------------------------------------------------------------------------------


@njit(cache=True, error_model="numpy")
def step_all(
    acts,
    allowed,
    flat_op,
    flat_arg,
    sizes,
    params,
    skip_forced,
    rewards,
    time,
    travel,
    tasks_done,
    decisions,
    ended,
    reason,
    robot,
    queue,
    qhead,
    qlen,
    rng,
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
    mask,
):
    """One step of every episode: episode ``e``'s deciding robot takes flat action ``acts[e]``
    where ``allowed[e]`` (else nothing happens and it loses ``params[5]``, the penalty), and
    with ``skip_forced`` the decisions with one allowed action that follow; its reward goes to
    ``rewards[e]`` (``lockstep.advance``'s, to the bit).

    ``flat_op[e, a]`` / ``flat_arg[e, a]``: the simulator action of flat index ``a`` in episode
    ``e``'s layout; ``sizes[e]`` = ``(R, D, T)``; ``params`` = ``(speed, load_time, unload_time,
    t_max, shaping, penalty)``.
    """
    speed, load_time, unload_time, t_max, shaping, penalty = (
        params[0],
        params[1],
        params[2],
        params[3],
        params[4],
        params[5],
    )
    MD, K = stock.shape[1], stock.shape[2]
    order = np.empty(2 * queue.shape[1], np.int64)
    for e in range(acts.shape[0]):
        if not allowed[e]:
            rewards[e] = -penalty
            continue
        D, T = sizes[e, 1], sizes[e, 2]
        a = acts[e]
        total = 0.0
        more = 0.0
        first = True
        while True:
            r = robot[e]
            before = tasks_done[e]
            decisions[e] += 1
            _execute(
                e,
                r,
                flat_op[e, a],
                flat_arg[e, a],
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
            )
            if not ended[e]:
                _advance(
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
                )
            reward = shaping * (tasks_done[e] - before) / T
            if ended[e]:
                robot[e] = r  # the observation stays with the last robot
                reward += -time[e] if reason[e] == COMPLETED else -t_max
            if first:
                total, first = reward, False
            else:
                more += reward
            if ended[e] or not skip_forced:
                break
            a = _single(mask[e])
            if a < 0:
                break
        rewards[e] = total + more if skip_forced else total


@njit(cache=True, error_model="numpy")
def begin_all(
    envs,
    flat_op,
    flat_arg,
    sizes,
    params,
    skip_forced,
    outcome,
    time,
    travel,
    tasks_done,
    decisions,
    ended,
    reason,
    robot,
    queue,
    qhead,
    qlen,
    rng,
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
    mask,
):
    """Start episodes ``envs``, loaded at time 0 with every robot ready: the robots' order is
    drawn (``EpisodeState.start``) and the episode runs to its first decision (``reset``); with
    ``skip_forced``, on through the decisions with one allowed action. ``outcome[e]``: 0 a robot
    decides, 1 the episode ended before any decision, 2 it ended within the forced ones."""
    speed, load_time, unload_time, t_max = params[0], params[1], params[2], params[3]
    MD, K = stock.shape[1], stock.shape[2]
    order = np.empty(2 * queue.shape[1], np.int64)
    for e in envs:
        R, D, T = sizes[e, 0], sizes[e, 1], sizes[e, 2]
        if R > 1:
            permutation(rng[e], R, order)
            queue[e, :R] = order[:R]
        else:
            queue[e, 0] = 0
        qhead[e], qlen[e] = 0, R
        _advance(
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
        )
        outcome[e] = 1 if ended[e] else 0
        while skip_forced and not ended[e]:
            a = _single(mask[e])
            if a < 0:
                break
            r = robot[e]
            decisions[e] += 1
            _execute(
                e,
                r,
                flat_op[e, a],
                flat_arg[e, a],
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
            )
            if not ended[e]:
                _advance(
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
                )
            if ended[e]:
                robot[e] = r
                outcome[e] = 2
