"""The vector env's step of its simulators: every env's episode stepped with its action, and a
record of what the step changed that the batched observation must re-read (see
:mod:`robosched.env.vector` and :class:`~robosched.env.batch.BatchObserver`)."""

from __future__ import annotations

from dataclasses import dataclass, field

from robosched.env.slots import Episode, forced
from robosched.sim import BUSY, MOVE, EpisodeResult, Mask

__all__ = ["Rules", "Touched", "advance"]


@dataclass(frozen=True, slots=True)
class Rules:
    """What every step of the vector env's episodes follows: the reward (``shaping``, the
    ``penalty`` of an action outside the mask, ``t_max``), ``skip_forced``, and the padded
    layout of the flat masks (``max_depots``, ``max_nodes``, ``num_actions``)."""

    shaping: float
    penalty: float
    t_max: float
    skip_forced: bool
    max_depots: int
    max_nodes: int
    num_actions: int


@dataclass(slots=True)
class Touched:
    """What one step changed, as ``(envs, indices)`` column lists: the robots that acted, and
    the depot and task rows their actions may have changed (a row may repeat)."""

    actor_envs: list[int] = field(default_factory=list)
    actors: list[int] = field(default_factory=list)
    depot_envs: list[int] = field(default_factory=list)
    depots: list[int] = field(default_factory=list)
    task_envs: list[int] = field(default_factory=list)
    tasks: list[int] = field(default_factory=list)


def advance(
    eps: list[Episode],
    acts: list[int],
    allowed: list[bool],
    rules: Rules,
    *,
    robots: list[int],
    masks: list[bytes],
    results: dict[int, EpisodeResult],
    touched: Touched,
) -> tuple[list[float], list[int]]:
    """Step env ``i``'s simulator with flat action ``acts[i]`` where ``allowed[i]`` (else
    nothing happens and its reward is ``-rules.penalty``); with ``skip_forced`` also the forced
    decisions that follow.

    Updates, per env that stepped: ``robots[i]`` (the robot deciding next; kept at the last one
    when the episode ended), ``masks[i]`` (the next decision's flat mask as bit bytes),
    ``results[i]`` (the result of an episode that ended) and the episode's ``pending`` moves;
    records in ``touched`` the robots that acted and the rows they touched. Returns each env's
    reward and the envs whose episode ended, in order.
    """
    ai, ar = touched.actor_envs, touched.actors
    di, dr = touched.depot_envs, touched.depots
    ti, tr = touched.task_envs, touched.tasks
    shaping, penalty, t_max = rules.shaping, rules.penalty, rules.t_max
    skip_forced = rules.skip_forced
    md, mn, unload_bit = rules.max_depots, rules.max_nodes, rules.num_actions - 1
    nbytes = (rules.num_actions + 7) // 8
    rewards: list[float] = []
    ended: list[int] = []
    for i, a in enumerate(acts):
        if not allowed[i]:
            rewards.append(-penalty)
            continue
        s, step, nd, T, pend, table = eps[i].fast
        act = table[a]
        total = more = 0.0
        first = True
        while True:
            r: int = s.robot  # type: ignore[assignment]
            p = s.at[r]
            before = s.tasks_done
            nxt = step(act)  # type: ignore[arg-type]
            reward = shaping * (s.tasks_done - before) / T
            ai.append(i)
            ar.append(r)
            op, arg = act  # type: ignore[misc]
            res = s.reserve[r]
            pend[r] = -1 if res is None else res[0]
            if op == MOVE:
                if res is not None:  # the cargo it carries is taken off the task's need
                    ti.append(i)
                    tr.append(arg - nd)
                elif arg < nd and (skip_forced or s.status[r] != BUSY):
                    # it arrived (at once, or during the forced decisions that follow) and
                    # returned its cargo there
                    di.append(i)
                    dr.append(arg)
            elif p >= nd:  # an UNLOAD at a task
                ti.append(i)
                tr.append(p - nd)
            else:  # a LOAD or UNLOAD at a depot
                di.append(i)
                dr.append(p)
            if skip_forced and p < nd and op == MOVE:
                # it may have arrived here with cargo earlier in this step, unseen
                di.append(i)
                dr.append(p)
            if nxt is None:
                result = results[i] = eps[i].sim.result()
                reward += -result.makespan if result.success else -t_max
                ended.append(i)
            else:
                t = pend[nxt]
                if t >= 0:  # deciding gives back the need its move took
                    pend[nxt] = -1
                    ti.append(i)
                    tr.append(t)
                robots[i] = nxt
            if first:
                total, first = float(reward), False
            else:
                more += float(reward)
            if nxt is None or not skip_forced:
                break
            act = forced(s.mask)  # type: ignore[arg-type]
            if act is None:
                break
        if nxt is not None:
            m: Mask = s.mask  # type: ignore[assignment]
            move = m.move
            if nd != md:
                move = (move & ((1 << nd) - 1)) | ((move >> nd) << md)
            bits = move | (m.load << mn) | (m.unload << unload_bit)
            masks[i] = bits.to_bytes(nbytes, "little")  # slots.mask_bytes, inlined
        # the single env adds the forced decisions' rewards up first, then to the choice's
        rewards.append(total + more if skip_forced else total)
    return rewards, ended
