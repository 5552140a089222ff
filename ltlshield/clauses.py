"""The scheduler's clause vocabulary: its atoms and their ids, the clause objects and their
formulas (both ways), the environment ids are checked against, and precedence cycles.

The natural-language interface of the paper (reference problem, section 9) writes rules as JSON
objects; the formulas are::

    {"type": "safety", "agent_id": r, "node_id": v}                      G !visit(r<r>, n<v>)
    {"type": "sequential", "predecessor_task_id": a, "successor_task_id": b}
                                                    !done(t<b>) U done(t<a>)

Node ids follow the paper: depot ``d`` is node ``d`` and task ``t`` is node ``D + t``.

:func:`visit` and :func:`done` build the atoms, :func:`atom_ids` reads their ids back,
:meth:`Environment.unknown_ids` checks ids against the sizes of an environment, and
:func:`precedence_cycle` finds precedences that no order can keep; nl2ltl, robosched and
``ltlshield check`` check ids and cycles through these.

>>> SequentialClause(1, 4).to_formula().__str__()
'!done(t4) U done(t1)'
>>> clause_from_formula("G !visit(r3, n12)")
SafetyClause(agent_id=3, node_id=12)
>>> atom_ids(visit(3, "*"))
(3, None)
"""

from __future__ import annotations

import re
from collections.abc import Hashable, Iterable, Mapping
from dataclasses import dataclass
from typing import Any, TypeVar

from ltlshield.errors import ClauseError
from ltlshield.normal import simplify
from ltlshield.parse import as_formula
from ltlshield.syntax import ID_PREFIXES, WILDCARD, Atom, Formula, Globally, Not, Until, WeakUntil

__all__ = [
    "Clause",
    "Environment",
    "SafetyClause",
    "SequentialClause",
    "UnknownId",
    "atom_ids",
    "clause_from_dict",
    "clause_from_formula",
    "done",
    "enforced_precedence",
    "precedence_cycle",
    "visit",
]

_ID = re.compile(r"([a-z])(\d+)\Z")  # bare numbers are prefixed when an atom is made
#: The kind of id each prefix names.
_KINDS = {"r": "robot", "n": "node", "t": "task"}


def visit(robot: int | str, node: int | str) -> Atom:
    """The atom ``visit(r<robot>, n<node>)``; pass ``"*"`` for a wildcard."""
    r = robot if robot == "*" else f"r{_check_id(robot, 'robot')}"
    n = node if node == "*" else f"n{_check_id(node, 'node')}"
    return Atom("visit", (str(r), str(n)))


def done(task: int) -> Atom:
    """The atom ``done(t<task>)``."""
    return Atom("done", (f"t{_check_id(task, 'task')}",))


def _check_id(value: object, what: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < 0:
        raise ClauseError(f"{what} id must be a non-negative int, got {value!r}")
    return value


def atom_ids(atom: Atom) -> tuple[int | None, ...]:
    """The ids a scheduler atom names, one per argument: ``(robot, node)`` for ``visit(rI, nJ)``,
    ``(task,)`` for ``done(tK)``; None stands for the wildcard ``*``.

    Raises:
        ClauseError: ``atom`` is no ``visit`` or ``done`` atom, or an argument is no id of its
            position's kind (``r3`` or ``3`` for a robot).

    >>> atom_ids(visit(3, 12)), atom_ids(done(5)), atom_ids(visit("*", 7))
    ((3, 12), (5,), (None, 7))
    """
    prefixes = ID_PREFIXES.get((atom.name, len(atom.args)))
    if prefixes is None:
        raise ClauseError(
            f"{atom} is not a scheduler atom; use visit(rI, nJ) (robot I moves to node J) "
            "or done(tK) (task K is completed), '*' for any"
        )
    return tuple(
        _arg_id(arg, prefix, atom) for arg, prefix in zip(atom.args, prefixes, strict=True)
    )


def _arg_id(arg: str, prefix: str, atom: Atom) -> int | None:
    if arg == WILDCARD:
        return None
    value = _id_value(arg, prefix)
    if value is None:
        raise ClauseError(
            f"{atom}: argument {arg!r} is not a {_KINDS[prefix]} id like {prefix}3 or 3"
        )
    return value


def _id_value(arg: str, prefix: str) -> int | None:
    """The number ``arg`` names as an id of ``prefix``'s kind (``r3`` or ``3`` for a robot), or
    None when it is no such id."""
    m = _ID.match(arg)
    return int(m.group(2)) if m and m.group(1) == prefix else None


@dataclass(frozen=True, slots=True)
class UnknownId:
    """An id that a clause names and its environment lacks.

    Attributes:
        kind: ``"robot"``, ``"node"`` or ``"task"``.
        id: the id.
        limit: how many of that kind the environment has (ids ``0..limit-1`` exist).
        field: the clause object's field that names it (``"agent_id"``, ...); ``""`` in a formula.
    """

    kind: str
    id: int
    limit: int
    field: str = ""

    def __str__(self) -> str:
        return (
            f"{self.kind} {self.id} does not exist (the environment has {self.kind}s "
            f"0..{self.limit - 1})"
        )


@dataclass(frozen=True, slots=True)
class Environment:
    """The sizes clause ids refer to: robots, tasks and depots (ids are zero-based).

    Node ids depend on it: depot ``d`` is node ``d`` and task ``t`` is node ``num_depots + t``.

    >>> Environment(num_agents=9, num_tasks=15, num_depots=3).num_nodes
    18
    """

    num_agents: int
    num_tasks: int
    num_depots: int

    def __post_init__(self) -> None:
        for name in ("num_agents", "num_tasks", "num_depots"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < 1:
                raise ValueError(f"{name} must be an int >= 1, got {value!r}")

    @property
    def num_nodes(self) -> int:
        return self.num_depots + self.num_tasks

    def to_dict(self) -> dict[str, int]:
        return {
            "num_agents": self.num_agents,
            "num_tasks": self.num_tasks,
            "num_depots": self.num_depots,
        }

    def unknown_ids(self, clause: Clause | str) -> tuple[UnknownId, ...]:
        """The ids ``clause`` names that this environment lacks.

        For a clause object, its fields in order (robot before node, predecessor before
        successor). For a formula, the ids of its ``visit`` and ``done`` atoms, once each, in the
        order of the formula's text; other atoms, wildcards and arguments that are no id of
        their position's kind are not checked (:func:`atom_ids` rejects those).

        >>> env = Environment(num_agents=4, num_tasks=10, num_depots=2)
        >>> [(u.kind, u.id, u.field) for u in env.unknown_ids(SafetyClause(7, 3))]
        [('robot', 7, 'agent_id')]
        """
        if isinstance(clause, SafetyClause | SequentialClause):
            return tuple(self._unknown_fields(clause))
        found: dict[tuple[str, int], UnknownId] = {}
        for atom in as_formula(clause).walk():
            if not isinstance(atom, Atom):
                continue
            for arg, prefix in zip(
                atom.args, ID_PREFIXES.get((atom.name, len(atom.args)), ()), strict=False
            ):
                value = _id_value(arg, prefix)
                if value is None:
                    continue
                kind = _KINDS[prefix]
                limit = self._limit(kind)
                if value >= limit:
                    found[kind, value] = UnknownId(kind, value, limit)
        return tuple(found.values())

    def ids_outside(self, formula: Clause | str) -> tuple[str, ...]:
        """What :meth:`unknown_ids` finds, one message per id.

        >>> env = Environment(num_agents=4, num_tasks=10, num_depots=2)
        >>> for problem in env.ids_outside("G !visit(r7, n3) & F done(t12)"):
        ...     print(problem)
        robot 7 does not exist (the environment has robots 0..3)
        task 12 does not exist (the environment has tasks 0..9)
        """
        return tuple(map(str, self.unknown_ids(formula)))

    def _limit(self, kind: str) -> int:
        return {"robot": self.num_agents, "node": self.num_nodes, "task": self.num_tasks}[kind]

    def _unknown_fields(self, clause: SafetyClause | SequentialClause) -> list[UnknownId]:
        if isinstance(clause, SafetyClause):
            named = [("robot", "agent_id", clause.agent_id), ("node", "node_id", clause.node_id)]
        else:
            named = [
                ("task", "predecessor_task_id", clause.predecessor_task_id),
                ("task", "successor_task_id", clause.successor_task_id),
            ]
        return [
            UnknownId(kind, value, self._limit(kind), field=name)
            for kind, name, value in named
            if value >= self._limit(kind)
        ]


@dataclass(frozen=True, slots=True)
class SafetyClause:
    """Robot ``agent_id`` must never visit node ``node_id``: ``G !visit(r, n)``."""

    agent_id: int
    node_id: int

    def __post_init__(self) -> None:
        _check_id(self.agent_id, "agent_id")
        _check_id(self.node_id, "node_id")

    def to_formula(self) -> Formula:
        return Globally(Not(visit(self.agent_id, self.node_id)))

    def to_dict(self) -> dict[str, Any]:
        return {"type": "safety", "agent_id": self.agent_id, "node_id": self.node_id}


@dataclass(frozen=True, slots=True)
class SequentialClause:
    """Task ``predecessor_task_id`` must be done before task ``successor_task_id``.

    The formula is ``!done(tB) U done(tA)``. :func:`enforced_precedence` gives the stronger form a
    scheduler enforces directly ("no robot moves to B until A is done").
    """

    predecessor_task_id: int
    successor_task_id: int

    def __post_init__(self) -> None:
        _check_id(self.predecessor_task_id, "predecessor_task_id")
        _check_id(self.successor_task_id, "successor_task_id")

    def to_formula(self) -> Formula:
        return Until(Not(done(self.successor_task_id)), done(self.predecessor_task_id))

    def to_dict(self) -> dict[str, Any]:
        return {
            "type": "sequential",
            "predecessor_task_id": self.predecessor_task_id,
            "successor_task_id": self.successor_task_id,
        }


#: A scheduler rule: a clause object of one of the paper's two families, or any formula over
#: ``visit(rI, nJ)`` and ``done(tK)`` atoms.
Clause = SafetyClause | SequentialClause | Formula


def enforced_precedence(predecessor_task: int, successor_node: int) -> Formula:
    """``(!visit(*, n<B>)) W done(t<A>)``: no robot moves to B's node until A is done."""
    return WeakUntil(Not(visit("*", successor_node)), done(predecessor_task))


def clause_from_dict(obj: Mapping[str, Any]) -> SafetyClause | SequentialClause:
    """A clause object of the paper's schema; unknown or missing keys are errors."""
    if not isinstance(obj, Mapping):
        raise ClauseError(f"a clause is a JSON object, got {type(obj).__name__}")
    kind = obj.get("type")
    fields = {
        "safety": ("agent_id", "node_id"),
        "sequential": ("predecessor_task_id", "successor_task_id"),
    }
    if kind not in fields:
        raise ClauseError(f"clause 'type' must be 'safety' or 'sequential', got {kind!r}")
    want = {"type", *fields[kind]}
    missing = want - set(obj)
    extra = set(obj) - want
    if missing or extra:
        raise ClauseError(
            f"{kind} clause needs exactly the keys {sorted(want)}; "
            f"missing {sorted(missing)}, unexpected {sorted(extra)}"
        )
    args = [obj[k] for k in fields[kind]]
    for key, val in zip(fields[kind], args, strict=True):
        if isinstance(val, bool) or not isinstance(val, int) or val < 0:
            raise ClauseError(
                f"{kind} clause field {key!r} must be a non-negative int, got {val!r}"
            )
    return SafetyClause(*args) if kind == "safety" else SequentialClause(*args)


def _ids(atom: Atom, formula: Formula) -> tuple[int, ...]:
    """The ids of a clause's concrete atom (:func:`atom_ids`), the formula named in an error."""
    try:
        ids = atom_ids(atom)
    except ClauseError as err:
        raise ClauseError(f"{formula}: {err}") from None
    return tuple(i for i in ids if i is not None)


def clause_from_formula(formula: str | Formula) -> SafetyClause | SequentialClause:
    """The clause object of a safety (``G !visit(r, n)``) or sequential (``!done(tB) U done(tA)``)
    formula; any other formula is a :class:`ClauseError`."""
    f = simplify(as_formula(formula))
    if (
        isinstance(f, Globally)
        and isinstance(f.arg, Not)
        and isinstance(f.arg.arg, Atom)
        and f.arg.arg.name == "visit"
        and len(f.arg.arg.args) == 2
        and not f.arg.arg.is_pattern
    ):
        r, n = _ids(f.arg.arg, f)
        return SafetyClause(r, n)
    if (
        isinstance(f, Until)
        and isinstance(f.left, Not)
        and isinstance(f.left.arg, Atom)
        and isinstance(f.right, Atom)
        and f.left.arg.name == "done"
        and f.right.name == "done"
        and len(f.left.arg.args) == 1
        and len(f.right.args) == 1
        and not f.left.arg.is_pattern
        and not f.right.is_pattern
    ):
        (b,) = _ids(f.left.arg, f)
        (a,) = _ids(f.right, f)
        return SequentialClause(a, b)
    raise ClauseError(
        f"{f} is not a scheduler clause: expected 'G !visit(rA, nV)' or '!done(tB) U done(tA)'"
    )


_Node = TypeVar("_Node", bound=Hashable)


def precedence_cycle(pairs: Iterable[tuple[_Node, _Node]]) -> tuple[_Node, ...]:
    """A shortest cycle of the precedence graph whose edges are ``pairs`` (``(a, b)``: a comes
    before b), as a closed path ``(a, b, a)``; ``()`` when the graph has none, so that some order
    keeps every pair.

    Of the shortest cycles it gives the one through the first node, in the order of the nodes'
    text, and from there the first found by breadth-first search in that order.

    >>> precedence_cycle([(1, 2), (2, 3), (3, 1), (3, 4)])
    (1, 2, 3, 1)
    >>> precedence_cycle([(1, 2), (2, 3)])
    ()
    """
    edges = sorted(dict.fromkeys(pairs), key=lambda e: (str(e[0]), str(e[1])))
    if not edges:
        return ()
    import networkx as nx  # here, not at the top: most commands never look for a cycle

    graph = nx.DiGraph(edges)  # each node's successors in the order of their text
    if nx.is_directed_acyclic_graph(graph):
        return ()
    best: list[_Node] = []
    for start in sorted(graph, key=str):
        paths = nx.single_source_shortest_path(graph, start)  # in breadth-first order
        last = next((u for u in paths if graph.has_edge(u, start)), None)
        if last is not None and (not best or len(paths[last]) + 1 < len(best)):
            best = [*paths[last], start]
    return tuple(best)
