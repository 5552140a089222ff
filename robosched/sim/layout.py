"""The fixed tables of an instance that every step of its episodes reads."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from robosched.instance import Instance

__all__ = ["Layout", "NodeOrder"]


class NodeOrder:
    """Per node ``p``, every node by distance from ``p``, ties to the lowest id (``order[p]``, a
    list: read it, never change it). A row is sorted when it is first read: most episodes read
    few rows, or none."""

    __slots__ = ("_distance", "_rows")

    def __init__(self, distance: np.ndarray) -> None:
        self._distance = distance
        self._rows: list[list[int] | None] = [None] * len(distance)

    def __len__(self) -> int:
        return len(self._rows)

    def __getitem__(self, p: int) -> list[int]:
        row = self._rows[p]
        if row is None:  # a stable sort: ties to the lowest id
            row = self._rows[p] = np.argsort(self._distance[p], kind="stable").tolist()
        return row


@dataclass(frozen=True, slots=True, eq=False)
class Layout:
    """Sizes, distances and capacities of one instance, in the forms the simulator reads fast.

    Nodes are numbered depots first (``0..D-1``), then tasks (``D..N-1``); node sets are bit sets.

    Attributes:
        D / T / N / K / R: depots, tasks, nodes, cargo types, robots.
        node_xy: ``N x 2`` node coordinates.
        distance: ``N x N`` Euclidean distances (an array); ``dist`` the same as nested lists.
        order: per node, every node by distance from it, ties to the lowest id.
        caps: per robot, its capacity per cargo type.
        types: per robot, the cargo types it can carry.
        depot_bits / all_bits: the depot nodes, every node.
    """

    D: int
    T: int
    N: int
    K: int
    R: int
    node_xy: np.ndarray
    distance: np.ndarray
    dist: list[list[float]]
    order: NodeOrder
    caps: list[list[int]]
    types: list[list[int]]
    depot_bits: int
    all_bits: int

    @classmethod
    def of(cls, instance: Instance) -> Layout:
        """The layout of ``instance``."""
        D, T = instance.num_depots, instance.num_tasks
        dist = instance.node_distances()
        caps = [list(c) for c in instance.robot_capacities]
        return cls(
            D=D,
            T=T,
            N=D + T,
            K=instance.num_types,
            R=instance.num_agents,
            node_xy=instance.node_positions(),
            distance=dist,
            dist=dist.tolist(),
            order=NodeOrder(dist),
            caps=caps,
            types=[[k for k, c in enumerate(cap) if c > 0] for cap in caps],
            depot_bits=(1 << D) - 1,
            all_bits=(1 << (D + T)) - 1,
        )
