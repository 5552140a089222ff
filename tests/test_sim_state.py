"""The episode state is a value: its copy equals it and shares nothing that changes."""

from __future__ import annotations

import dataclasses
from collections import deque

import numpy as np
import pytest

from robosched import Simulator, generate_instance, greedy, tier_seeds
from robosched.sim import EpisodeState
from robosched.sim.layout import Layout
from robosched.sim.sleep import Sleepers

_CONTAINERS = (list, dict, set, deque)


def _mid_episode(tier: int, steps: int) -> Simulator:
    sim = Simulator(generate_instance(tier_seeds()[0], tier=tier, ltl=True))
    robot = sim.reset()
    for _ in range(steps):
        assert robot is not None
        robot = sim.step(greedy(sim, robot, sim.mask))
    return sim


def _containers(value: object) -> list[object]:
    """Every mutable container reachable from ``value`` (lists of lists, sets in dicts)."""
    if isinstance(value, Sleepers):
        return [c for name in Sleepers.__slots__ for c in _containers(getattr(value, name))]
    if not isinstance(value, _CONTAINERS):
        return []
    inner = value.values() if isinstance(value, dict) else value
    return [value, *(c for item in inner for c in _containers(item))]


@pytest.mark.parametrize("tier", [1, 3])
def test_a_copy_equals_the_state_and_shares_no_mutable_container(tier):
    """Every field of the copy equals the state's, and no list, set, dict or deque of the copy
    is one of the state's."""
    s = _mid_episode(tier, 150).state
    c = s.copy()
    for f in dataclasses.fields(EpisodeState):
        a, b = getattr(s, f.name), getattr(c, f.name)
        if isinstance(a, Sleepers):
            assert all(getattr(a, n) == getattr(b, n) for n in Sleepers.__slots__)
        else:
            assert a == b, f.name
    ids: set[int] = set()
    for f in dataclasses.fields(EpisodeState):
        ids |= {id(x) for x in _containers(getattr(s, f.name))}
    for f in dataclasses.fields(EpisodeState):
        assert not any(id(x) in ids for x in _containers(getattr(c, f.name))), f.name


def test_changing_a_copy_leaves_the_episode_alone():
    """Stepping after a snapshot does not change the snapshot's state."""
    sim = _mid_episode(2, 50)
    snap = sim.snapshot()
    before = snap.state.copy()
    robot = sim.robot
    while robot is not None:
        robot = sim.step(greedy(sim, robot, sim.mask))
    assert snap.state.time == before.time and snap.state.rem == before.rem
    assert snap.state.at == before.at and snap.state.heap == before.heap


def test_node_order_is_every_node_by_distance_ties_to_the_lowest_id():
    """Layout.order[p], sorted when first read: every node by distance from p (a stable sort of
    the distance row), the same list when read again; distances are the Euclidean ones."""
    inst = generate_instance(3, tier=1)
    layout = Layout.of(inst)
    xy = inst.node_positions()
    assert np.array_equal(layout.distance, np.sqrt(((xy[:, None] - xy[None]) ** 2).sum(-1)))
    assert len(layout.order) == layout.N
    for p in range(layout.N):
        row = layout.order[p]
        assert sorted(row) == list(range(layout.N))
        keys = [(layout.dist[p][n], n) for n in row]
        assert keys == sorted(keys)
        assert layout.order[p] is row
