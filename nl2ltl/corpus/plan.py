"""A row's rule statements ("groups"), drawn so that no clause repeats and the precedences
have no cycle.

A group is a *safety* statement (robots R kept from places P), a *sequential* one (tasks A
before tasks B) or a *chain* (tasks c1, c2, ... in execution order). Two precedences may share a
task (a *linked pair*: "task 9 waits for task 3, and task 10 waits for task 9"); the row then
states them in one sentence.
"""

from __future__ import annotations

import itertools
import random
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TypeVar

from nl2ltl.schema import Environment
from nl2ltl.tagging import Mention, node_id

__all__ = ["Group", "Plan", "weighted"]


@dataclass(frozen=True, slots=True)
class Group:
    """A rule statement: ``family`` "safety" / "sequential" / "chain" and its mentions."""

    family: str
    first: tuple[Mention, ...]  # robots, preds or the chain
    second: tuple[Mention, ...] = ()  # places or succs
    link: bool = False  # a precedence whose pred is the previous group's succ (a linked pair)

    @property
    def mentions(self) -> list[Mention]:
        return [*self.first, *self.second]


_T = TypeVar("_T")


def weighted(rng: random.Random, table: Sequence[tuple[_T, float]]) -> _T:
    return rng.choices([v for v, _ in table], weights=[w for _, w in table])[0]


_SHAPES = {  # (first, second) list sizes and weights
    "simple": ((1, 1, 8.0), (1, 2, 1.0), (2, 1, 1.0)),
    "hard": (
        (1, 1, 6.0),
        (1, 2, 2.0),
        (2, 1, 2.0),
        (1, 3, 0.7),
        (3, 1, 0.7),
        (2, 2, 1.0),
        (2, 3, 0.2),
        (3, 2, 0.2),
    ),
}


class Plan:
    """The rule statements of one row, kept free of repeated clauses and precedence cycles."""

    def __init__(self, rng: random.Random, env: Environment) -> None:
        self.rng = rng
        self.env = env
        self.groups: list[Group] = []
        self.banned: set[tuple[int, int]] = set()  # (robot, node)
        self.after: dict[int, set[int]] = {}  # task -> tasks that wait for it

    def reaches(self, a: int, b: int) -> bool:
        """Whether task ``b`` must wait (directly or not) for task ``a``."""
        seen, todo = {a}, [a]
        while todo:
            for nxt in self.after.get(todo.pop(), ()):
                if nxt == b:
                    return True
                if nxt not in seen:
                    seen.add(nxt)
                    todo.append(nxt)
        return False

    def add(self, level: str, budget: int) -> int:
        """Draw and add one group of at most ``budget`` clauses; its number of clauses, or 0."""
        rng, env = self.rng, self.env
        kinds = (("safety", 0.55), ("sequential", 0.35), ("chain", 0.1))
        if level == "hard":
            kinds = (("safety", 0.4), ("sequential", 0.35), ("chain", 0.25))
        family = weighted(rng, kinds)
        if family == "chain":
            longest = min(budget + 1, 3 if level == "simple" else 5)
            if longest < 2:
                return 0
            m = weighted(rng, [(k, 3.0 if k == 3 else 1.0) for k in range(2, longest + 1)])
            tasks = rng.sample(range(env.num_tasks), m)
            return self._order(Group("chain", tuple(("chain", t) for t in tasks)), tasks, [])
        if family == "sequential" and budget >= 2 and rng.random() < 0.2:
            return self._linked()
        shapes = [((a, b), w) for a, b, w in _SHAPES[level] if a * b <= budget]
        na, nb = weighted(rng, shapes)
        if family == "sequential":
            tasks = rng.sample(range(env.num_tasks), na + nb)
            preds, succs = tasks[:na], tasks[na:]
            group = Group(
                "sequential", tuple(("pred", a) for a in preds), tuple(("succ", b) for b in succs)
            )
            return self._order(group, [], [(a, b) for a in preds for b in succs])
        robots = rng.sample(range(env.num_agents), na)
        places: list[Mention] = []
        nodes: set[int] = set()
        for _ in range(nb):
            role = weighted(rng, (("task", 0.6), ("depot", 0.37), ("node", 0.03)))
            limit = {"task": env.num_tasks, "depot": env.num_depots, "node": env.num_nodes}[role]
            n = rng.randrange(limit)
            if node_id(role, n, env) in nodes:
                return 0
            nodes.add(node_id(role, n, env))
            places.append((role, n))
        pairs = {(r, v) for r in robots for v in nodes}
        if pairs & self.banned:
            return 0
        self.banned |= pairs
        self.groups.append(Group("safety", tuple(("robot", r) for r in robots), tuple(places)))
        return len(pairs)

    def _linked(self) -> int:
        """Add two precedences a -> m and m -> c (a linked pair); their clauses, or 0."""
        a, m, c = self.rng.sample(range(self.env.num_tasks), 3)
        first = Group("sequential", (("pred", a),), (("succ", m),))
        if not self._order(first, [], [(a, m)]):
            return 0
        second = Group("sequential", (("pred", m),), (("succ", c),), link=True)
        if not self._order(second, [], [(m, c)]):
            self.groups.pop()
            self.after[a].discard(m)
            return 0
        return 2

    def ordered(self) -> set[int]:
        """The tasks that some precedence of the row orders."""
        return {a for a, bs in self.after.items() if bs} | set().union(*self.after.values())

    def _order(self, group: Group, chain: list[int], pairs: list[tuple[int, int]]) -> int:
        pairs = pairs or list(itertools.pairwise(chain))
        added: list[tuple[int, int]] = []
        for a, b in pairs:
            if b in self.after.get(a, ()) or self.reaches(b, a):
                for x, y in added:  # undo this group's edges
                    self.after[x].discard(y)
                return 0
            self.after.setdefault(a, set()).add(b)
            added.append((a, b))
        self.groups.append(group)
        return len(pairs)
