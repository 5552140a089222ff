"""Hypothesis strategies shared by the tests: random formulas, events and traces."""

from __future__ import annotations

from hypothesis import strategies as st

from ltlshield.syntax import (
    FALSE,
    TRUE,
    And,
    Atom,
    Equiv,
    Finally,
    Formula,
    Globally,
    Implies,
    Next,
    Not,
    Or,
    Release,
    StrongNext,
    StrongRelease,
    Until,
    WeakUntil,
    Xor,
)

ATOM_NAMES = ("a", "b", "c")

UNARY = (Not, Next, StrongNext, Finally, Globally)
BINARY = (Implies, Equiv, Xor, Until, WeakUntil, Release, StrongRelease)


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
