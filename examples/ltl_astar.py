"""A* on a grid map under LTL rules, searched over (cell, shield state).

The map is ASCII: ``#`` a wall, ``.`` a free cell, ``S`` the start (free, unlabelled), and a
capital letter other than ``S`` a free cell labelled with that letter's lower case atom (``A`` is
the atom ``a``). A move goes to one of the four neighbours. The trace of a path is the sequence of
the label sets of the cells it enters, the start cell's labels being the first event, so a path of
``n`` moves is a trace of ``n + 1`` events.

The rules are those of :data:`RULES`: visit A, then B (``F(a & F b)``); never C (``G !c``); not D
before A (``!d W a``). The planner does not know what they mean: it asks the shield.

* A search state is ``(cell, ShieldState)``; ``shield.successor(state, event)`` gives the next
  one without moving the shield, so states can be branched and compared.
* A successor whose shield state is ``shield.dead`` is pruned: no continuation satisfies the
  rules from it (jointly: the shield searches the clauses' conjunction).
* A state is a goal when ``shield.satisfied``: the trace so far satisfies every rule.
* ``shield.distance(state)`` is the fewest further events after which every rule accepts, over
  any events at all; a path's events are a subset of those, so it is a lower bound on the moves
  left: an admissible (and consistent) heuristic. :func:`plan` can also raise it with a grid bound
  (``heuristic="grid"``, see :func:`_grid_bound`), which stays admissible and consistent.

Run: ``python examples/ltl_astar.py``; it prints the path, its length and the states expanded
with no heuristic, with the shield's distance, and with the distance raised by the grid bound.
"""

from __future__ import annotations

import heapq
import itertools
import math
import textwrap
from collections import deque
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass

from ltlshield import Shield, ShieldState
from ltlshield.clauseset import ClauseLike

__all__ = ["HEURISTICS", "MAP", "RULES", "GridMap", "Plan", "estimator", "main", "plan"]

Cell = tuple[int, int]  # (row, column)
Node = tuple[Cell, ShieldState]

MAP = """\
##############################
#S.......................C...#
#........#.......C.......C...#
#........#.......C.......C...#
#........#.......C.......C...#
#####D####.......C...........#
#........#.......C...........#
#........D.......C...........#
#...A....#.......C.......B...#
#........#.......C...........#
#........#.......C...........#
#............................#
##############################
"""

#: "Not D before A" is ``!d W a``, weak until: no ``d`` until an ``a``, and no ``d`` at all if
#: no ``a`` ever comes. Strong until, ``!d U a``, would also demand that an ``a`` comes, which the
#: rule does not say (here "A, then B" demands it anyway, so both give the same paths; alone, or
#: with a rule that forbids A, ``U`` would make a different and wrong rule).
RULES: dict[str, str] = {
    "A then B": "F(a & F b)",
    "never C": "G !c",
    "no D before A": "!d W a",
}

#: The heuristics :func:`plan` knows: none (uniform-cost search), the shield's distance, and the
#: distance raised by the grid bound.
HEURISTICS = ("none", "shield", "grid")

_MOVES = ((-1, 0), (0, 1), (1, 0), (0, -1))


@dataclass(frozen=True, slots=True)
class GridMap:
    """A rectangular grid of walls, free cells and labelled cells, with one start cell."""

    rows: tuple[str, ...]
    start: Cell

    @classmethod
    def parse(cls, text: str) -> GridMap:
        """Read a map: ``#`` wall, ``.`` free, ``S`` start, another capital a labelled cell.

        Raises:
            ValueError: the rows differ in length, a character is none of those, or there is not
                exactly one ``S``.
        """
        rows = tuple(line for line in text.splitlines() if line.strip())
        if not rows or any(len(r) != len(rows[0]) for r in rows):
            raise ValueError("a map needs rows of one length; pad short rows with '#'")
        starts = []
        for r, row in enumerate(rows):
            for c, ch in enumerate(row):
                if ch not in "#." and not ("A" <= ch <= "Z"):
                    raise ValueError(
                        f"map row {r}, column {c}: {ch!r} is not '#', '.' or a capital letter"
                    )
                if ch == "S":
                    starts.append((r, c))
        if len(starts) != 1:
            raise ValueError(f"a map needs exactly one start 'S', found {len(starts)}")
        return cls(rows, starts[0])

    def free(self, cell: Cell) -> bool:
        """Whether ``cell`` lies on the map and is not a wall."""
        r, c = cell
        return 0 <= r < len(self.rows) and 0 <= c < len(self.rows[0]) and self.rows[r][c] != "#"

    def neighbours(self, cell: Cell) -> list[Cell]:
        """The free cells one move from ``cell``."""
        r, c = cell
        return [n for dr, dc in _MOVES if self.free(n := (r + dr, c + dc))]

    def event(self, cell: Cell) -> frozenset[str]:
        """The atoms true on entering ``cell``: its label's lower case letter, if any."""
        ch = self.rows[cell[0]][cell[1]]
        return frozenset(ch.lower()) if "A" <= ch <= "Z" and ch != "S" else frozenset()

    def cells(self) -> list[Cell]:
        """Every free cell, row by row."""
        return [
            (r, c)
            for r in range(len(self.rows))
            for c in range(len(self.rows[0]))
            if self.free((r, c))
        ]

    def render(self, path: Iterable[Cell] = ()) -> str:
        """The map, with ``*`` on the free unlabelled cells of ``path``."""
        grid = [list(row) for row in self.rows]
        for r, c in path:
            if grid[r][c] == ".":
                grid[r][c] = "*"
        return "\n".join("".join(row) for row in grid)


@dataclass(frozen=True, slots=True)
class Plan:
    """A shortest path that satisfies the rules, and what finding it cost.

    Attributes:
        path: the cells visited, the start first.
        expansions: the search states expanded (taken off the open list, successors generated).
    """

    path: tuple[Cell, ...]
    expansions: int

    @property
    def length(self) -> int:
        """The number of moves."""
        return len(self.path) - 1


def plan(
    grid: GridMap,
    rules: Iterable[ClauseLike] | Mapping[str, ClauseLike] = RULES,
    *,
    heuristic: str = "grid",
) -> Plan | None:
    """A shortest path from the start whose trace satisfies ``rules``, by A*; None if none exists.

    Args:
        grid: the map.
        rules: clauses, as :class:`~ltlshield.Shield` takes them.
        heuristic: ``"none"`` (uniform-cost search), ``"shield"`` (``shield.distance``) or
            ``"grid"`` (the larger of that and :func:`_grid_bound`). Each is admissible and
            consistent, so each gives a shortest path; they differ in the states expanded.

    Raises:
        ValueError: an unknown heuristic.
        ltlshield.ShieldError: the rules cannot all hold on any trace.
    """
    shield = Shield(rules)
    estimate = estimator(grid, shield, heuristic)
    first = shield.successor(shield.state, grid.event(grid.start))
    root: Node = (grid.start, first)
    h0 = estimate(root)
    if h0 is None:
        return None
    best = {root: 0}
    parent: dict[Node, Node | None] = {root: None}
    tie = itertools.count()  # ShieldStates are not ordered: ties go to the deeper, then older
    frontier = [(h0, 0, next(tie), root)]
    closed: set[Node] = set()
    expansions = 0
    while frontier:
        _, neg_g, _, node = heapq.heappop(frontier)
        if node in closed:
            continue
        if shield.satisfied(node[1]):
            return Plan(_walk_back(parent, node), expansions)
        closed.add(node)
        expansions += 1
        g = 1 - neg_g
        for cell in grid.neighbours(node[0]):
            nxt: Node = (cell, shield.successor(node[1], grid.event(cell)))
            if nxt in closed or g >= best.get(nxt, math.inf) or shield.dead(nxt[1]):
                continue
            h = estimate(nxt)
            if h is None:  # no path from here satisfies the rules
                continue
            best[nxt] = g
            parent[nxt] = node
            heapq.heappush(frontier, (g + h, -g, next(tie), nxt))
    return None


def _walk_back(parent: Mapping[Node, Node | None], node: Node) -> tuple[Cell, ...]:
    path = []
    at: Node | None = node
    while at is not None:
        path.append(at[0])
        at = parent[at]
    return tuple(reversed(path))


def estimator(grid: GridMap, shield: Shield, heuristic: str) -> Callable[[Node], int | None]:
    """A heuristic of :data:`HEURISTICS` as a function of a node ``(cell, shield state)``: a
    lower bound on the moves left to a goal, None when no path from the node meets the rules.

    Raises:
        ValueError: an unknown heuristic.
    """
    if heuristic not in HEURISTICS:
        raise ValueError(f"heuristic must be one of {', '.join(HEURISTICS)}; got {heuristic!r}")
    if heuristic == "none":
        return lambda node: None if shield.dead(node[1]) else 0
    if heuristic == "shield":
        return lambda node: shield.distance(node[1])
    return _grid_bound(grid, shield)


def _grid_bound(grid: GridMap, shield: Shield) -> Callable[[Node], int | None]:
    """``shield.distance`` raised by the map: the moves between the cells that change the
    shield's state.

    From a state ``q`` that is not satisfied and that the empty event leaves as it is, the rules
    cannot be met until the path enters a cell whose event changes ``q``, and the cells before
    that keep ``q``. So a path that meets the rules is a chain of *legs*, each ending on the first
    cell that changes the state the leg began in, then a last part: none after a satisfied
    state, at least ``distance`` moves after a state that the empty event changes. A leg in state
    ``q`` to a cell with event ``e`` takes at least ``walk_q,e(x)`` moves from the cell ``x`` it
    starts on: the fewest moves (at least one) of a walk that ends on such a cell and passes only
    cells that keep ``q``; and a leg that starts on some cell with event ``f`` at least the least
    ``walk_q,e`` over those cells. The bound is the cheapest chain under these costs, a shortest
    path in a small graph of (event, shield state), so it is admissible. It is consistent: a
    move that keeps ``q`` lowers every ``walk_q,e`` by at most one, and a move that changes ``q``
    is the first leg of a chain whose rest the new node's bound costs no less.
    """
    by_event: dict[frozenset[str], list[Cell]] = {}
    for cell in grid.cells():
        if grid.event(cell):
            by_event.setdefault(grid.event(cell), []).append(cell)
    moves: dict[ShieldState, list[tuple[frozenset[str], ShieldState]] | None] = {}
    walks: dict[tuple[frozenset[frozenset[str]], frozenset[str]], dict[Cell, int]] = {}
    chains: dict[tuple[frozenset[str], ShieldState], float] = {}

    def changes(q: ShieldState) -> list[tuple[frozenset[str], ShieldState]] | None:
        """The map's events that change ``q``, each with where it leads (dead ends left out);
        None when the empty event changes ``q`` (a chain ends there)."""
        if q not in moves:
            if shield.successor(q, frozenset()) != q:
                moves[q] = None
            else:
                nexts = [(e, shield.successor(q, e)) for e in by_event]
                moves[q] = [(e, r) for e, r in nexts if r != q]
        got = moves[q]
        return None if got is None else [(e, r) for e, r in got if not shield.dead(r)]

    def walk(q: ShieldState, e: frozenset[str]) -> dict[Cell, int]:
        """``walk_q,e`` of every cell from which it is finite."""
        stops = frozenset(f for f in by_event if shield.successor(q, f) != q)
        if (stops, e) not in walks:
            walks[stops, e] = _walk_lengths(grid, by_event[e], stops)
        return walks[stops, e]

    def tail(q: ShieldState) -> float | None:
        """The moves a chain still needs if it ends at ``q``; None if it cannot end there."""
        if shield.satisfied(q):
            return 0
        if changes(q) is None:
            d = shield.distance(q)
            return math.inf if d is None else d
        return None

    def chain(f: frozenset[str], q: ShieldState) -> float:
        """The cheapest chain of legs that starts on a cell with event ``f`` in state ``q``."""
        if (f, q) not in chains:
            tie = itertools.count()
            frontier: list[tuple[float, int, frozenset[str] | None, ShieldState]]
            frontier = [(0, next(tie), f, q)]
            done: set[tuple[frozenset[str], ShieldState]] = set()
            chains[f, q] = math.inf
            while frontier:
                cost, _, at, r = heapq.heappop(frontier)
                if at is None:  # a chain that ends
                    chains[f, q] = cost
                    break
                if (at, r) in done:
                    continue
                done.add((at, r))
                end = tail(r)
                if end is not None:
                    heapq.heappush(frontier, (cost + end, next(tie), None, r))
                    continue
                for e, nxt in changes(r) or ():
                    lengths = walk(r, e)
                    leg = min((lengths[x] for x in by_event[at] if x in lengths), default=None)
                    if leg is not None and (e, nxt) not in done:
                        heapq.heappush(frontier, (cost + leg, next(tie), e, nxt))
        return chains[f, q]

    def bound(node: Node) -> int | None:
        cell, q = node
        d = shield.distance(q)
        if d is None or d == 0:
            return d
        first = changes(q)
        if first is None:
            return d
        best = math.inf
        for e, r in first:
            lengths = walk(q, e)
            if cell in lengths:
                best = min(best, lengths[cell] + chain(e, r))
        return None if best == math.inf else max(d, int(best))

    return bound


def _walk_lengths(
    grid: GridMap, targets: list[Cell], stops: frozenset[frozenset[str]]
) -> dict[Cell, int]:
    """For each cell, the fewest moves (at least one) of a walk from it that ends on one of
    ``targets`` and passes no cell whose event is in ``stops``; cells with no such walk are left
    out."""
    rest: dict[Cell, int] = dict.fromkeys(targets, 0)  # moves to a target, zero allowed
    queue = deque(targets)
    while queue:
        cell = queue.popleft()
        for n in grid.neighbours(cell):
            if n not in rest and grid.event(n) not in stops:
                rest[n] = rest[cell] + 1
                queue.append(n)
    out = {}
    for cell in grid.cells():
        steps = [rest[n] + 1 for n in grid.neighbours(cell) if n in rest]
        if steps:
            out[cell] = min(steps)
    return out


def _describe(grid: GridMap, path: tuple[Cell, ...]) -> str:
    """The labels the path enters, in order, e.g. ``S -> A -> B``."""
    marks = ["S"] + [grid.rows[r][c] for r, c in path[1:] if grid.rows[r][c] not in ".S"]
    return " -> ".join(marks)


def main() -> int:
    """Plan on :data:`MAP` under :data:`RULES` with each heuristic and print what it cost."""
    grid = GridMap.parse(MAP)
    print("rules:")
    for name, text in RULES.items():
        print(f"  {name:14} {text}")
    loose = plan(grid, {"A then B": RULES["A then B"]})
    found = {h: plan(grid, RULES, heuristic=h) for h in HEURISTICS}
    best = found["grid"]
    if best is None:
        print("no path satisfies the rules")
        return 1
    print(grid.render(best.path))
    print(f"path: {_describe(grid, best.path)}, {best.length} moves")
    cells = " ".join(f"{r},{c}" for r, c in best.path)
    print(textwrap.fill(cells, width=96, initial_indent="cells: ", subsequent_indent="       "))
    if loose is not None:
        print(f"(with 'A then B' alone: {_describe(grid, loose.path)}, {loose.length} moves)")
    base = found["none"]
    for h, got in found.items():
        if got is None or base is None or got.length != best.length:
            print(f"heuristic {h}: a different answer ({got}); each should find a shortest path")
            return 1
        saved = 1 - got.expansions / base.expansions
        print(f"heuristic {h:6}  expansions {got.expansions:5}  saved {saved:6.1%}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
