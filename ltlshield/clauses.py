"""The scheduler's clause objects and their formulas, both ways.

The natural-language interface of the paper (reference problem, section 9) writes rules as JSON
objects; the formulas are::

    {"type": "safety", "agent_id": r, "node_id": v}                      G !visit(r<r>, n<v>)
    {"type": "sequential", "predecessor_task_id": a, "successor_task_id": b}
                                                    !done(t<b>) U done(t<a>)

Node ids follow the paper: depot ``d`` is node ``d`` and task ``t`` is node ``D + t``.

>>> SequentialClause(1, 4).to_formula().__str__()
'!done(t4) U done(t1)'
>>> clause_from_formula("G !visit(r3, n12)")
SafetyClause(agent_id=3, node_id=12)
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from ltlshield.errors import ClauseError
from ltlshield.normal import simplify
from ltlshield.parse import as_formula
from ltlshield.syntax import ID_PREFIXES, Atom, Formula, Globally, Not, Until, WeakUntil

__all__ = [
    "Clause",
    "Environment",
    "SafetyClause",
    "SequentialClause",
    "clause_from_dict",
    "clause_from_formula",
    "done",
    "enforced_precedence",
    "visit",
]

_ID = re.compile(r"([a-z])(\d+)\Z")  # bare numbers are prefixed when an atom is made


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

    def ids_outside(self, formula: Formula | str) -> tuple[str, ...]:
        """What the ``visit(rI, nJ)`` and ``done(tK)`` atoms of ``formula`` name that this
        environment lacks, one message per id, in the order of the formula's text; other atoms
        and wildcards are not checked.

        >>> env = Environment(num_agents=4, num_tasks=10, num_depots=2)
        >>> for problem in env.ids_outside("G !visit(r7, n3) & F done(t12)"):
        ...     print(problem)
        robot 7 does not exist (the environment has robots 0..3)
        task 12 does not exist (the environment has tasks 0..9)
        """
        limits = {"r": ("robot", self.num_agents), "n": ("node", self.num_nodes)}
        limits["t"] = ("task", self.num_tasks)
        found: dict[tuple[str, int], str] = {}
        for atom in as_formula(formula).walk():
            if not isinstance(atom, Atom) or (atom.name, len(atom.args)) not in ID_PREFIXES:
                continue
            for arg in atom.args:
                m = _ID.match(arg)
                if not m or m.group(1) not in limits:
                    continue
                kind, limit = limits[m.group(1)]
                value = int(m.group(2))
                if value >= limit:
                    found[kind, value] = (
                        f"{kind} {value} does not exist (the environment has {kind}s "
                        f"0..{limit - 1})"
                    )
        return tuple(found.values())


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


Clause = SafetyClause | SequentialClause


def enforced_precedence(predecessor_task: int, successor_node: int) -> Formula:
    """``(!visit(*, n<B>)) W done(t<A>)``: no robot moves to B's node until A is done."""
    return WeakUntil(Not(visit("*", successor_node)), done(predecessor_task))


def clause_from_dict(obj: Mapping[str, Any]) -> Clause:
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


def _arg_id(arg: str, prefix: str, where: str) -> int:
    m = _ID.match(arg)
    if not m or m.group(1) != prefix:
        raise ClauseError(f"{where}: argument {arg!r} is not an id like {prefix}3 or 3")
    return int(m.group(2))


def clause_from_formula(formula: str | Formula) -> Clause:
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
        r, n = f.arg.arg.args
        return SafetyClause(_arg_id(r, "r", str(f)), _arg_id(n, "n", str(f)))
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
        b = _arg_id(f.left.arg.args[0], "t", str(f))
        a = _arg_id(f.right.args[0], "t", str(f))
        return SequentialClause(a, b)
    raise ClauseError(
        f"{f} is not a scheduler clause: expected 'G !visit(rA, nV)' or '!done(tB) U done(tA)'"
    )
