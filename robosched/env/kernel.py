"""The vector env's step of its compiled episodes: every episode's action, the forced decisions
that follow, the rewards, and the start of new episodes (see :mod:`robosched.env.kernel_sim`
for one episode's simulator, :class:`~robosched.env.arrays.EpisodeArrays` for the arrays).

Compiled with numba, numpy's error model (see :mod:`~robosched.env.kernel_sim`).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from robosched.env.kernel_sim import COMPLETED, advance, execute, single
from robosched.env.pcg import permutation

__all__ = ["begin_all", "step_all"]


@njit(cache=True, error_model="numpy")
def step_all(
    acts,
    allowed,
    rewards,
    flat_op,
    flat_arg,
    sizes,
    params,
    skip_forced,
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
            execute(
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
                advance(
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
            a = single(mask[e])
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
        advance(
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
            a = single(mask[e])
            if a < 0:
                break
            r = robot[e]
            decisions[e] += 1
            execute(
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
                advance(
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
