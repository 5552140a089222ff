"""Lower bounds on the makespan (robosched.bounds): valid against simulated episodes, consistent
parts, monotone in the clauses, and checked options."""

from __future__ import annotations

import importlib.util
import re

import pytest

from ltlshield import SafetyClause, SequentialClause
from robosched.bounds import Bound, WorkBreakdown, lower_bound, schedule_work, work_breakdown
from robosched.generate import generate_instance, tier_seeds
from robosched.instance import Instance
from robosched.methods.greedy import greedy
from robosched.methods.random import RandomPolicy
from robosched.run import run_episode
from robosched.sim import Params

HAS_ORTOOLS = importlib.util.find_spec("ortools") is not None


def _line(**kw: object) -> Instance:
    """One robot, one depot at the origin, tasks on the x axis."""
    base: dict[str, object] = dict(
        species_capacities=((2, 0),),
        robot_species=(0,),
        robot_start_depot=(0,),
        depot_positions=((0.0, 0.0),),
        depot_stock=((99, 99),),
        task_positions=((0.5, 0.0),),
        task_demands=((1, 0),),
    )
    base.update(kw)
    return Instance(**base)  # type: ignore[arg-type]


@pytest.mark.parametrize("ltl", [False, True])
@pytest.mark.parametrize("seed", range(10))
def test_bound_below_every_episode(seed: int, ltl: bool) -> None:
    """The bound is at most the makespan of Greedy's and random policies' successful episodes."""
    inst = generate_instance(seed, "1", ltl=ltl)
    b = lower_bound(inst, mip=False)
    for policy in (greedy, RandomPolicy(seed=seed), RandomPolicy(seed=seed + 1)):
        res = run_episode(inst, policy)
        if res.success:
            assert b.value <= res.makespan + 1e-9, (seed, ltl, dict(b.parts), res.makespan)


def test_parts_and_value() -> None:
    """The value is the largest part, every part is non-negative, and the result is frozen."""
    b = lower_bound(generate_instance(3, "1", ltl=True), mip=False)
    assert b.value == max(b.parts.values()) == b.parts[b.best]
    assert all(v >= 0 for v in b.parts.values())
    assert set(b.parts) == {"earliest", "work_lp" if HAS_ORTOOLS else "work_pure"}
    with pytest.raises(AttributeError):
        b.value = 0.0  # type: ignore[misc]
    with pytest.raises(TypeError):
        b.parts["earliest"] = 0.0  # type: ignore[index]


def test_single_delivery_is_exact() -> None:
    """One robot, one unit, one task: load, travel, unload; the bound is the makespan."""
    inst = _line()
    makespan = run_episode(inst, greedy).makespan
    assert makespan == pytest.approx(0.2 + 0.5 / 0.2)
    b = lower_bound(inst)
    assert b.value == pytest.approx(makespan, abs=1e-5)
    assert b.value <= makespan + 1e-9


def test_two_trips_on_one_line() -> None:
    """Capacity 1 and two units: two trips, a return in between; the bound counts both."""
    inst = _line(species_capacities=((1, 0),), task_demands=((2, 0),))
    makespan = run_episode(inst, greedy).makespan
    # load, go, unload, come back, load, go: the last unload's own 0.2 is not part of it
    assert makespan == pytest.approx(0.2 + 2.5 + 0.2 + 2.5 + 0.2 + 2.5)
    assert lower_bound(inst).value == pytest.approx(makespan, abs=1e-5)


def test_params_scale_the_bound() -> None:
    """Halving the speed doubles the travel part of a single delivery."""
    b = lower_bound(_line(), params=Params(speed=0.1), mip=False)
    assert b.value == pytest.approx(0.2 + 5.0, abs=1e-5)


@pytest.mark.parametrize("seed", range(4))
def test_clauses_never_lower_the_bound(seed: int) -> None:
    """Adding a safety or a sequential clause only removes schedules: the bound cannot drop."""
    inst = generate_instance(seed, "1", ltl=True)
    safety = [c for c in inst.clauses if isinstance(c, SafetyClause)]
    seq = [c for c in inst.clauses if isinstance(c, SequentialClause)]
    bare = lower_bound(inst.with_clauses([]), mip=False)
    only_safety = lower_bound(inst.with_clauses(safety), mip=False)
    both = lower_bound(inst.with_clauses([*safety, *seq]), mip=False)
    for name in bare.parts:
        assert only_safety.parts[name] >= bare.parts[name] - 1e-5
        assert both.parts[name] >= only_safety.parts[name] - 1e-5


def test_sequential_chain_adds_travel() -> None:
    """Task 1 after task 0: its delivery starts no earlier than task 0's completion."""
    inst = _line(
        task_positions=((0.5, 0.0), (0.5, 0.4)),
        task_demands=((1, 0), (1, 0)),
        species_capacities=((2, 0),),
        robot_species=(0, 0),
        robot_start_depot=(0, 0),
    )
    free = lower_bound(inst, mip=False).parts["earliest"]
    chained = lower_bound(inst.with_clauses([SequentialClause(0, 1)]), mip=False).parts["earliest"]
    assert free == pytest.approx(0.2 + (0.5**2 + 0.4**2) ** 0.5 / 0.2)
    assert chained == pytest.approx(0.2 + 2.5 + 0.4 / 0.2)
    ms = run_episode(inst.with_clauses([SequentialClause(0, 1)]), greedy).makespan
    assert chained <= ms + 1e-9


@pytest.mark.skipif(not HAS_ORTOOLS, reason="the MIP part needs OR-Tools")
def test_mip_part_is_valid() -> None:
    """The MIP's proven bound, even when stopped early, stays below Greedy's makespan."""
    inst = generate_instance(5, "1")
    b = lower_bound(inst, time_limit=0.5)
    assert b.value <= run_episode(inst, greedy).makespan + 1e-9
    if "mip" in b.parts:
        assert b.parts["mip"] <= b.value


@pytest.mark.parametrize(
    ("kwargs", "error", "message"),
    [
        ({"time_limit": 0}, ValueError, "time_limit must be a positive number of seconds, got 0"),
        ({"time_limit": float("inf")}, ValueError, "time_limit must be a positive number"),
        ({"time_limit": True}, ValueError, "time_limit must be a positive number"),
        ({"mip": 1}, TypeError, "mip must be a bool, got 1"),
        ({"params": 0.2}, TypeError, "params must be a robosched.Params, got float"),
    ],
)
def test_options_are_checked(kwargs: dict[str, object], error: type, message: str) -> None:
    """Bad options are rejected with a message naming them."""
    with pytest.raises(error, match=re.escape(message)):
        lower_bound(_line(), **kwargs)  # type: ignore[arg-type]


def test_rejects_non_instance_and_unknown_option() -> None:
    """Only an Instance is accepted, and options are keyword-only and known."""
    with pytest.raises(TypeError, match=r"instance must be a robosched\.Instance, got dict"):
        lower_bound({})  # type: ignore[arg-type]
    with pytest.raises(TypeError):
        lower_bound(_line(), 5.0)  # type: ignore[misc]
    with pytest.raises(TypeError):
        lower_bound(_line(), seed=1)  # type: ignore[call-arg]
    assert isinstance(lower_bound(_line(), mip=False), Bound)


def test_ctrl_c_during_the_mip_is_not_swallowed_by_scip():
    """SCIP catches SIGINT by default and just stops early; the bound turns that off, so a
    Ctrl-C during `robosched bench` stops it. The signal is sent 0.3 s into the call, while
    SCIP solves (it runs to its 2 s limit, then Python raises), by another process, so that a
    busy machine would have to delay it by seconds to miss the solve (a timer thread in
    this process once did, on a loaded CI run). Python's own handler is put in place for the
    call: a test run started in the background by a non-interactive shell (`pytest &`)
    inherits SIGINT ignored, Python keeps it so, and then no Ctrl-C reaches anyone."""
    pytest.importorskip("ortools")
    import os
    import signal
    import subprocess

    from robosched import bounds

    data = bounds.Data(generate_instance(tier_seeds()[0], "1"), Params())
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    sender = subprocess.Popen(["sh", "-c", f"sleep 0.3; kill -INT {os.getpid()}"])
    try:
        with pytest.raises(KeyboardInterrupt):
            bounds.mip_bound(data, time_limit=2.0)
    finally:
        sender.wait()
        signal.signal(signal.SIGINT, previous)


@pytest.mark.skipif(not HAS_ORTOOLS, reason="the work LP needs OR-Tools")
def test_the_work_lp_breakdown_is_exact_on_a_line_with_two_trips() -> None:
    """Capacity 1, two units at one task: the LP and Greedy's schedule both make 2 trips and 2
    useful UNLOADs, and the LP charges the way there twice and back once (7.5 time units)."""
    inst = _line(species_capacities=((1, 0),), task_demands=((2, 0),))
    lp = work_breakdown(inst)
    assert lp is not None
    assert (lp.trips, lp.unloads) == pytest.approx((2, 2))
    assert lp.travel == pytest.approx(3 * 2.5)
    assert lp.handling == pytest.approx(4 * 0.2) and lp.total == pytest.approx(8.3)
    res = run_episode(inst, greedy, record=True)
    assert schedule_work(inst, res.segments) == WorkBreakdown(2, 2, pytest.approx(7.5), 0.8)


@pytest.mark.parametrize("seed", range(3))
def test_a_schedule_breakdown_counts_every_move_and_useful_unload(seed: int) -> None:
    """The breakdown of a recorded schedule: its travel is the episode's distance / speed, its
    trips its LOADs, and every demanded (task, type) pair has at least one useful UNLOAD."""
    inst = generate_instance(seed, "1")
    res = run_episode(inst, greedy, record=True)
    w = schedule_work(inst, res.segments)
    assert w.travel == pytest.approx(res.travel_distance / Params().speed)
    assert w.trips == sum(s.kind == 1 for s in res.segments)
    assert w.unloads >= sum(d > 0 for row in inst.task_demands for d in row)
    lp = work_breakdown(inst) if HAS_ORTOOLS else None
    if lp is not None:  # the LP needs an UNLOAD per demanded pair too, and moves less
        assert lp.unloads >= sum(d > 0 for row in inst.task_demands for d in row) - 1e-6
        assert lp.travel <= w.travel
