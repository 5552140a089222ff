"""Hypothesis strategies shared by the tests: random formulas, events and traces, and small
robosched instances with random valid clause sets."""

from __future__ import annotations

from hypothesis import strategies as st

from ltlshield import SafetyClause, SequentialClause, done, visit
from ltlshield.syntax import (
    FALSE,
    TRUE,
    And,
    Atom,
    BoundedFinally,
    BoundedGlobally,
    Formula,
    Or,
)
from robosched import Instance
from robosched.errors import InvalidInstanceError
from tests.operators import BINARY, UNARY

ATOM_NAMES = ("a", "b", "c")


def atoms(names: tuple[str, ...] = ATOM_NAMES) -> st.SearchStrategy[Atom]:
    return st.sampled_from([Atom(n) for n in names])


def formulas(
    names: tuple[str, ...] = ATOM_NAMES, *, max_leaves: int = 8, constants: bool = True
) -> st.SearchStrategy[Formula]:
    """Random formulas over ``names`` using every operator of the syntax."""
    leaves: st.SearchStrategy[Formula] = atoms(names)
    if constants:
        leaves = st.one_of(leaves, st.sampled_from([TRUE, FALSE]))

    def extend(children: st.SearchStrategy[Formula]) -> st.SearchStrategy[Formula]:
        return st.one_of(
            st.builds(lambda op, f: op(f), st.sampled_from(UNARY), children),
            st.builds(
                lambda op, left, right: op(left, right), st.sampled_from(BINARY), children, children
            ),
            st.builds(
                lambda op, f, lo, span, strong: op(f, lo, None if span < 0 else lo + span, strong),
                st.sampled_from((BoundedFinally, BoundedGlobally)),
                children,
                st.integers(0, 3),
                st.integers(-1, 3),
                st.booleans(),
            ),
            st.builds(
                lambda op, fs: op(tuple(fs)),
                st.sampled_from((And, Or)),
                st.lists(children, min_size=2, max_size=3),
            ),
        )

    return st.recursive(leaves, extend, max_leaves=max_leaves)


def events(names: tuple[str, ...] = ATOM_NAMES) -> st.SearchStrategy[frozenset[Atom]]:
    return st.frozensets(atoms(names), max_size=len(names))


def traces(
    names: tuple[str, ...] = ATOM_NAMES, *, max_size: int = 6
) -> st.SearchStrategy[list[frozenset[Atom]]]:
    return st.lists(events(names), min_size=1, max_size=max_size)


@st.composite
def small_instances(draw, *, formulas: bool = True):
    """Small random instances with random valid clause sets (servable, acyclic)."""
    k = draw(st.integers(1, 3))
    n_species = draw(st.integers(1, 3))
    caps = [draw(st.lists(st.integers(0, 3), min_size=k, max_size=k)) for _ in range(n_species)]
    for row in caps:
        if not any(row):
            row[draw(st.integers(0, k - 1))] = draw(st.integers(1, 3))
    robots = draw(st.lists(st.integers(0, n_species - 1), min_size=1, max_size=5))
    depots = draw(st.integers(1, 3))
    tasks = draw(st.integers(1, 6))
    carried = [j for j in range(k) if any(caps[s][j] for s in set(robots))]
    demands = []
    for _ in range(tasks):
        row = [draw(st.integers(0, 2)) if j in carried else 0 for j in range(k)]
        if not any(row):
            row[draw(st.sampled_from(carried))] = 1
        demands.append(row)
    point = st.tuples(st.floats(0, 1), st.floats(0, 1))
    stock = [[draw(st.integers(0, 8)) for _ in range(k)] for _ in range(depots)]
    stock[0] = [20] * k  # enough somewhere
    base = dict(
        species_capacities=caps,
        robot_species=robots,
        robot_start_depot=[draw(st.integers(0, depots - 1)) for _ in robots],
        depot_positions=[draw(point) for _ in range(depots)],
        depot_stock=stock,
        task_positions=[draw(point) for _ in range(tasks)],
        task_demands=demands,
    )
    clauses: list = []
    for _ in range(draw(st.integers(0, 4))):
        kind = draw(
            st.sampled_from(
                ["safety", "sequential", "formula"] if formulas else ["safety", "sequential"]
            )
        )
        if kind == "safety":
            c = SafetyClause(
                draw(st.integers(0, len(robots) - 1)), draw(st.integers(0, depots + tasks - 1))
            )
        elif kind == "sequential":
            if tasks == 1:
                continue
            a, b = draw(st.permutations(range(tasks)))[:2]
            c = SequentialClause(a, b)
        else:
            r = draw(st.integers(0, len(robots) - 1))
            n = draw(st.integers(0, depots + tasks - 1))
            t = draw(st.integers(0, tasks - 1))
            c = draw(
                st.sampled_from(
                    [
                        f"G({visit(r, n)} -> X G !{visit(r, n)})",  # at most once
                        f"!{visit('*', n)} W {done(t)}",
                        f"G !{visit(r, '*')} | F {done(t)}",
                    ]
                )
            )
        try:
            Instance(**base, clauses=[*clauses, c])
        except InvalidInstanceError:
            continue
        clauses.append(c)
    return Instance(**base, clauses=clauses)
