"""Is a set of clauses jointly satisfiable? If not, which few clauses conflict?

By default a step carries at most one atom (``exclusive=True``), as in an event-driven planner where
each event is one robot's move or one task's completion. That is what makes a precedence cycle
``A before B before C before A`` a conflict: with set-valued events (``exclusive=False``) all three
tasks could complete at the same step, and the cycle would be satisfiable.

Safety and precedence clauses over plain atoms (``G !p``, ``!b U a``) are decided on their
precedence graph in linear time, whatever their number. Other formulas are decided by a search of
the product of their automata, bounded by ``max_states``.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from itertools import pairwise
from typing import TYPE_CHECKING

from ltlshield.automaton import Automaton, compile
from ltlshield.classify import family
from ltlshield.clauses import precedence_cycle
from ltlshield.errors import SpecTooLargeError
from ltlshield.events import Event
from ltlshield.normal import simplify
from ltlshield.parse import as_formula
from ltlshield.spec import SpecEntry
from ltlshield.syntax import Atom, Formula, Globally, Not, Until

if TYPE_CHECKING:  # the shield (and numpy) load only when a caller needs them
    from ltlshield.clauseset import ClauseLike
    from ltlshield.results import ClauseId

__all__ = ["SpecCheck", "check_spec"]


@dataclass(frozen=True, slots=True)
class SpecCheck:
    """The result of :func:`check_spec`.

    Attributes:
        consistent: some trace satisfies every clause.
        conflict: when inconsistent, a minimal set of clause ids that cannot hold together
            (removing any one of them makes the rest satisfiable).
        reason: one line for humans.
        witness: when consistent and found by search, a trace that satisfies every clause.
    """

    consistent: bool
    conflict: tuple[ClauseId, ...] = ()
    reason: str = ""
    witness: tuple[Event, ...] | None = None


def _entries(
    clauses: Iterable[ClauseLike] | Mapping[ClauseId, ClauseLike],
) -> list[tuple[ClauseId, Formula]]:
    if isinstance(clauses, Mapping):
        return [(cid, as_formula(c)) for cid, c in clauses.items()]  # type: ignore[arg-type]
    out: list[tuple[ClauseId, Formula]] = []
    for i, c in enumerate(clauses):
        if isinstance(c, SpecEntry):
            out.append((c.name, c.formula))
        else:
            out.append((i, as_formula(c)))  # type: ignore[arg-type]
    return out


def check_spec(
    clauses: Iterable[ClauseLike] | Mapping[ClauseId, ClauseLike],
    *,
    exclusive: bool = True,
    max_states: int = 200_000,
) -> SpecCheck:
    """Decide whether ``clauses`` can all hold on one finite trace.

    Args:
        clauses: as for :class:`~ltlshield.shield.Shield` (ids are positions or mapping keys).
        exclusive: at most one atom per step (the planner's view); ``False`` for set events.
        max_states: budget of product states for the general search.

    Raises:
        SpecTooLargeError: the general search needed more than ``max_states`` states.

    >>> cycle = ["!done(t2) U done(t1)", "!done(t3) U done(t2)", "!done(t1) U done(t3)"]
    >>> check_spec(cycle).conflict
    (0, 1, 2)
    """
    if not isinstance(max_states, int) or max_states < 1:
        raise ValueError(f"max_states must be a positive int, got {max_states!r}")
    entries = _entries(clauses)
    if not entries:
        return SpecCheck(True, reason="no clauses")
    simple = _graph_clauses(entries)
    if simple is not None:
        return _check_graph(entries, simple, exclusive=exclusive)
    return _check_search(entries, exclusive=exclusive, max_states=max_states)


# ---------------------------------------------------------------------------------------------
# Safety + precedence over plain atoms: a graph problem


def _graph_clauses(
    entries: list[tuple[ClauseId, Formula]],
) -> list[tuple[str, Atom, Atom | None]] | None:
    out: list[tuple[str, Atom, Atom | None]] = []
    for _, f in entries:
        g = simplify(f)
        fam = family(g)
        if fam == "safety" and isinstance(g, Globally) and isinstance(g.arg, Not):
            atom = g.arg.arg
            assert isinstance(atom, Atom)
            if atom.is_pattern:
                return None
            out.append(("forbid", atom, None))
        elif fam == "precedence" and isinstance(g, Until) and isinstance(g.left, Not):
            before, after = g.right, g.left.arg
            assert isinstance(before, Atom) and isinstance(after, Atom)
            if before.is_pattern or after.is_pattern:
                return None
            out.append(("before", before, after))
        else:
            return None
    return out


def _check_graph(
    entries: list[tuple[ClauseId, Formula]],
    simple: list[tuple[str, Atom, Atom | None]],
    *,
    exclusive: bool,
) -> SpecCheck:
    forbidden: dict[Atom, int] = {}
    required: dict[Atom, int] = {}
    edges: dict[Atom, dict[Atom, int]] = {}
    for i, (kind, a, b) in enumerate(simple):
        if kind == "forbid":
            forbidden.setdefault(a, i)
        else:
            assert b is not None
            required.setdefault(a, i)
            edges.setdefault(a, {}).setdefault(b, i)
    for atom, i in required.items():
        if atom in forbidden:
            j = forbidden[atom]
            ids = tuple(entries[k][0] for k in sorted((i, j)))
            return SpecCheck(
                False, ids, f"{atom} must happen (one clause) and never happen (another)"
            )
    if exclusive:
        cycle = precedence_cycle((a, b) for a, after in edges.items() for b in after)
        if cycle:
            clauses = (edges[a][b] for a, b in pairwise(cycle))
            ids = tuple(entries[k][0] for k in sorted(clauses))
            return SpecCheck(False, ids, "precedence cycle: each task must come before the next")
    return SpecCheck(True, reason="no precedence cycle and no required atom is forbidden")


# ---------------------------------------------------------------------------------------------
# General formulas: search of the product


def _letters(atoms: list[Atom], exclusive: bool) -> list[Event]:
    """The letters to search: one atom at a time (``exclusive``) or every set of atoms.

    A pattern atom such as ``visit(*, n5)`` stands for a fresh instance that matches it.
    """
    concrete = list(
        dict.fromkeys(
            Atom(a.name, tuple("_any_" if x == "*" else x for x in a.args)) if a.is_pattern else a
            for a in atoms
        )
    )
    if exclusive:
        return [frozenset(), *(frozenset((a,)) for a in concrete)]
    if len(concrete) > 12:
        return []  # too many: the caller compiles the conjunction instead
    return [
        frozenset(a for i, a in enumerate(concrete) if mask >> i & 1)
        for mask in range(1 << len(concrete))
    ]


def _search(
    dfas: list[Automaton], letters: list[Event], max_states: int
) -> tuple[Event, ...] | None:
    table = [[d.letter(ev) for ev in letters] for d in dfas]
    start = tuple(d.initial for d in dfas)
    parent: dict[tuple[int, ...], tuple[tuple[int, ...], int] | None] = {start: None}
    queue = deque([start])
    while queue:
        cur = queue.popleft()
        for k in range(len(letters)):
            nxt = tuple(
                d.step_letter(q, table[i][k])
                for i, (d, q) in enumerate(zip(dfas, cur, strict=True))
            )
            if nxt in parent or any(d.is_dead(q) for d, q in zip(dfas, nxt, strict=True)):
                continue
            parent[nxt] = (cur, k)
            if len(parent) > max_states:
                raise SpecTooLargeError(
                    f"the consistency search passed {max_states} product states; raise max_states "
                    "or split the spec"
                )
            if all(d.accepting[q] for d, q in zip(dfas, nxt, strict=True)):
                trace = []
                node: tuple[int, ...] = nxt
                while parent[node] is not None:
                    prev, letter = parent[node]  # type: ignore[misc]
                    trace.append(letters[letter])
                    node = prev
                return tuple(reversed(trace))
            queue.append(nxt)
    return None


def _satisfiable(
    formulas: list[Formula], *, exclusive: bool, max_states: int
) -> tuple[bool, tuple[Event, ...] | None]:
    atoms = sorted({a for f in formulas for a in f.atoms()}, key=str)
    letters = _letters(atoms, exclusive)
    if not letters:
        from ltlshield.classify import classify
        from ltlshield.normal import conjunction

        return classify(conjunction(formulas)).satisfiable, None
    witness = _search([compile(f) for f in formulas], letters, max_states)
    return witness is not None, witness


def _check_search(
    entries: list[tuple[ClauseId, Formula]], *, exclusive: bool, max_states: int
) -> SpecCheck:
    formulas = [f for _, f in entries]
    ok, witness = _satisfiable(formulas, exclusive=exclusive, max_states=max_states)
    if ok:
        return SpecCheck(True, reason="a satisfying trace exists", witness=witness)
    keep = list(range(len(entries)))
    for i in range(len(entries)):  # deletion-based minimisation
        trial = [k for k in keep if k != i]
        if not trial:
            continue
        sat, _ = _satisfiable(
            [formulas[k] for k in trial], exclusive=exclusive, max_states=max_states
        )
        if not sat:
            keep = trial
    ids = tuple(entries[k][0] for k in keep)
    return SpecCheck(False, ids, "no trace satisfies these clauses together")
