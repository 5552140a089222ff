"""examples/ltl_astar.py end to end, and the shield's planner API against ``step`` and brute force.

The planner's paths are checked three ways: by the rules' automata, by a direct reading of the
trace that uses no automaton, and against breadth-first search over (cell, progress flags coded
by hand for the rules), or over (cell, the clauses' own DFA states) for random rules. The API
(``successor``, ``dead``, ``satisfied``, ``distance``) is checked against ``step``, ``allows``
and a breadth-first search over the product of the clauses' DFAs.
"""

from __future__ import annotations

import builtins
import itertools
import re
from collections import deque
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ltlshield import Atom, Shield, check_spec, classify, compile
from tests.scripts import load_script
from tests.strategies import ATOM_NAMES, formulas, traces

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "examples" / "ltl_astar.py"
DOC = ROOT / "docs" / "ltlshield.md"


astar = load_script(EXAMPLE, "ltl_astar_example")

ALL_EVENTS = [
    frozenset(Atom(n) for n, on in zip(ATOM_NAMES, bits, strict=True) if on)
    for bits in itertools.product((0, 1), repeat=len(ATOM_NAMES))
]
RULE_DFAS = {name: compile(f) for name, f in astar.RULES.items()}
LIMITED = settings(deadline=None, suppress_health_check=[HealthCheck.filter_too_much])

# -- the planner ---------------------------------------------------------------------------------


def _trace(grid, path):
    return [grid.event(cell) for cell in path]


def _read_rules(trace):
    """The three rules of the example read straight off the trace's label positions."""
    at = {x: [i for i, e in enumerate(trace) if x in e] for x in "abcd"}
    return {
        "A then B": any(i <= j for i in at["a"] for j in at["b"]),
        "never C": not at["c"],
        "no D before A": not at["d"] or (bool(at["a"]) and at["a"][0] <= at["d"][0]),
    }


@settings(max_examples=60, deadline=None)
@given(st.lists(st.frozensets(st.sampled_from("abcd")), min_size=1, max_size=7))
def test_reading_the_trace_agrees_with_the_automata(trace):
    """The direct reading of the rules and their automata accept the same traces."""
    read = _read_rules(trace)
    assert {name: dfa.accepts(trace) for name, dfa in RULE_DFAS.items()} == read


def _shortest_by_flags(grid):
    """Fewest moves of a path meeting the example's rules, by BFS over (cell, progress): 0 no A
    yet, 1 an A but no B since, 2 done. ``G !c`` and ``!d W a`` prune; None if unreachable."""

    def advance(progress, event):
        if "c" in event or ("d" in event and progress == 0 and "a" not in event):
            return None
        if progress == 0 and "a" in event:
            progress = 1
        if progress == 1 and "b" in event:
            progress = 2
        return progress

    first = advance(0, grid.event(grid.start))
    if first is None:
        return None
    seen = {(grid.start, first): 0}
    queue = deque([(grid.start, first)])
    while queue:
        cell, progress = queue.popleft()
        if progress == 2:
            return seen[cell, progress]
        for n in grid.neighbours(cell):
            nxt = advance(progress, grid.event(n))
            if nxt is not None and (n, nxt) not in seen:
                seen[n, nxt] = seen[cell, progress] + 1
                queue.append((n, nxt))
    return None


def _shortest_by_dfas(grid, rules):
    """Fewest moves of a path whose trace every rule's DFA accepts, by BFS over (cell, DFA
    states); no shield involved. None if no path does."""
    dfas = [compile(r) for r in rules]

    def advance(states, cell):
        event = grid.event(cell)
        after = tuple(d.step(q, event) for d, q in zip(dfas, states, strict=True))
        return None if any(d.is_dead(q) for d, q in zip(dfas, after, strict=True)) else after

    first = advance(tuple(d.initial for d in dfas), grid.start)
    if first is None:
        return None
    seen = {(grid.start, first): 0}
    queue = deque([(grid.start, first)])
    while queue:
        cell, states = queue.popleft()
        if all(d.accepting[q] for d, q in zip(dfas, states, strict=True)):
            return seen[cell, states]
        for n in grid.neighbours(cell):
            nxt = advance(states, n)
            if nxt is not None and (n, nxt) not in seen:
                seen[n, nxt] = seen[cell, states] + 1
                queue.append((n, nxt))
    return None


def _assert_walk(grid, path):
    assert path[0] == grid.start
    for here, there in itertools.pairwise(path):
        assert there in grid.neighbours(here)


@st.composite
def grid_maps(draw, *, max_side=5, labels="ABCD"):
    """Small random maps: walls, free cells and labels anywhere, one start."""
    rows, cols = draw(st.integers(1, max_side)), draw(st.integers(2, max_side + 1))
    kinds = st.sampled_from("##...." + labels)
    cells = [[draw(kinds) for _ in range(cols)] for _ in range(rows)]
    for label in draw(st.sampled_from(["", "AB"])):  # often an A and a B somewhere
        cells[draw(st.integers(0, rows - 1))][draw(st.integers(0, cols - 1))] = label
    r, c = draw(st.integers(0, rows - 1)), draw(st.integers(0, cols - 1))
    cells[r][c] = "S"
    return astar.GridMap.parse("\n".join("".join(row) for row in cells))


def test_example_map_path_is_shortest_and_meets_every_rule():
    """On the example's map, every heuristic finds a path as short as the BFS over progress
    flags, which the rules' automata and a direct reading of its trace both accept; the
    heuristics expand fewer states than uniform-cost search."""
    grid = astar.GridMap.parse(astar.MAP)
    shortest = _shortest_by_flags(grid)
    found = {h: astar.plan(grid, astar.RULES, heuristic=h) for h in astar.HEURISTICS}
    for got in found.values():
        _assert_walk(grid, got.path)
        assert got.length == shortest
        trace = _trace(grid, got.path)
        assert all(dfa.accepts(trace) for dfa in RULE_DFAS.values())
        assert all(_read_rules(trace).values())
    assert found["grid"].expansions < found["shield"].expansions <= found["none"].expansions
    # the rules bind: "A then B" alone has a shorter path, which breaks the two others
    loose = astar.plan(grid, {"A then B": astar.RULES["A then B"]})
    assert loose.length < shortest
    assert not all(_read_rules(_trace(grid, loose.path)).values())


def test_example_runs_and_prints_the_path(capsys):
    """``main`` prints the map, the path's length and the expansions of each heuristic."""
    assert astar.main() == 0
    out = capsys.readouterr().out
    length = astar.plan(astar.GridMap.parse(astar.MAP)).length
    assert f"{length} moves" in out
    assert all(f"heuristic {h}" in out for h in astar.HEURISTICS)


def _check_random_map(grid):
    shortest = _shortest_by_flags(grid)
    for h in astar.HEURISTICS:
        got = astar.plan(grid, astar.RULES, heuristic=h)
        if shortest is None:
            assert got is None
            continue
        assert got is not None and got.length == shortest
        _assert_walk(grid, got.path)
        trace = _trace(grid, got.path)
        assert all(dfa.accepts(trace) for dfa in RULE_DFAS.values())
        assert all(_read_rules(trace).values())


@settings(max_examples=40, deadline=None)
@given(grid_maps())
def test_random_maps_planner_agrees_with_brute_force(grid):
    """On random small maps, each heuristic's path is as short as the BFS over progress flags
    and meets every rule; when the BFS finds none (labels unreachable or only past C or D),
    the planner returns None."""
    _check_random_map(grid)


@pytest.mark.slow
@settings(max_examples=600, deadline=None)
@given(grid_maps(max_side=8))
def test_random_maps_planner_agrees_with_brute_force_sweep(grid):
    """As the test above, on more and larger maps."""
    _check_random_map(grid)


def _rule_sets(max_leaves=6, max_size=3):
    return st.lists(
        formulas(max_leaves=max_leaves).filter(lambda f: classify(f).satisfiable),
        min_size=1,
        max_size=max_size,
    ).filter(lambda fs: check_spec(fs, exclusive=False).consistent)


consistent_rules = _rule_sets()


def _check_random_rules(grid, rules):
    shortest = _shortest_by_dfas(grid, rules)
    for h in astar.HEURISTICS:
        got = astar.plan(grid, rules, heuristic=h)
        if shortest is None:
            assert got is None
            continue
        assert got is not None and got.length == shortest
        _assert_walk(grid, got.path)
        assert all(compile(f).accepts(_trace(grid, got.path)) for f in rules)


@settings(LIMITED, max_examples=25)
@given(grid_maps(max_side=4, labels="ABC"), consistent_rules)
def test_random_rules_planner_agrees_with_dfa_search(grid, rules):
    """For random rules (next, bounded and past-free operators of every kind) on random maps,
    each heuristic finds a path as short as the BFS over the rules' own DFAs, or None when
    that finds none: the bounds stay admissible where the empty event moves the automata."""
    _check_random_rules(grid, rules)


@pytest.mark.slow
@settings(LIMITED, max_examples=400)
@given(grid_maps(max_side=6, labels="ABC"), consistent_rules)
def test_random_rules_planner_agrees_with_dfa_search_sweep(grid, rules):
    """As the test above, on more and larger maps."""
    _check_random_rules(grid, rules)


def _product(grid, shield):
    """Every node (cell, shield state) reachable from the start without a dead state, its live
    successors, and its fewest moves to a goal (absent: none reachable), by backward BFS."""
    root = (grid.start, shield.successor(shield.state, grid.event(grid.start)))
    edges = {}
    todo = [root] if not shield.dead(root[1]) else []
    while todo:
        node = todo.pop()
        if node in edges:
            continue
        nxt = [(n, shield.successor(node[1], grid.event(n))) for n in grid.neighbours(node[0])]
        edges[node] = [m for m in nxt if not shield.dead(m[1])]
        todo.extend(m for m in edges[node] if m not in edges)
    into = {}
    for node, outs in edges.items():
        for m in outs:
            into.setdefault(m, []).append(node)
    togo = {node: 0 for node in edges if shield.satisfied(node[1])}
    queue = deque(togo)
    while queue:
        node = queue.popleft()
        for m in into.get(node, ()):
            if m not in togo:
                togo[m] = togo[node] + 1
                queue.append(m)
    return edges, togo


def _check_bounds(grid, rules):
    shield = Shield(rules)
    edges, togo = _product(grid, shield)
    for name in astar.HEURISTICS:
        h = astar.estimator(grid, shield, name)
        for node, outs in edges.items():
            got = h(node)
            if got is None:
                assert node not in togo, (name, node)
                continue
            assert got >= 0
            assert node not in togo or got <= togo[node], (name, node, got, togo[node])
            for m in outs:
                after = h(m)
                assert after is None or got <= 1 + after, (name, node, m)


@settings(LIMITED, max_examples=25)
@given(grid_maps(max_side=4, labels="ABC"), consistent_rules)
def test_heuristics_are_admissible_and_consistent(grid, rules):
    """On every node reachable from the start, each heuristic is at most the true number of
    moves to a goal (None only where no goal is reachable) and drops by at most one per move."""
    _check_bounds(grid, rules)


@settings(max_examples=25, deadline=None)
@given(grid_maps())
def test_heuristics_are_admissible_and_consistent_for_the_example_rules(grid):
    """As the test above, for the example's rules on random maps."""
    _check_bounds(grid, astar.RULES)


@pytest.mark.slow
@settings(LIMITED, max_examples=400)
@given(grid_maps(max_side=6, labels="ABC"), consistent_rules)
def test_heuristics_are_admissible_and_consistent_sweep(grid, rules):
    """As the test above, on more and larger maps."""
    _check_bounds(grid, rules)


def test_bad_maps_and_heuristics_are_refused():
    """A map without one start, with a ragged row or an unknown character, and an unknown
    heuristic are errors that say what is wrong."""
    with pytest.raises(ValueError, match="exactly one start"):
        astar.GridMap.parse("..\n..")
    with pytest.raises(ValueError, match="rows of one length"):
        astar.GridMap.parse("S..\n..")
    with pytest.raises(ValueError, match=r"row 0, column 1: '\?'"):
        astar.GridMap.parse("S?")
    with pytest.raises(ValueError, match="heuristic must be one of"):
        astar.plan(astar.GridMap.parse("SA"), heuristic="manhattan")


# -- the planner API against step and brute force -----------------------------------------------


def _fewest_to_accept(dfas, states, alphabet):
    """Fewest events from ``alphabet`` after which every DFA accepts, by BFS over the product;
    None if none."""
    start = tuple(states)
    seen = {start: 0}
    queue = deque([start])
    while queue:
        qs = queue.popleft()
        if all(d.accepting[q] for d, q in zip(dfas, qs, strict=True)):
            return seen[qs]
        for e in alphabet:
            nxt = tuple(d.step(q, e) for d, q in zip(dfas, qs, strict=True))
            if nxt not in seen and not any(d.is_dead(q) for d, q in zip(dfas, nxt, strict=True)):
                seen[nxt] = seen[qs] + 1
                queue.append(nxt)
    return None


def _answers(shield):
    return shield.state, shield.verdicts(), shield.mask(ALL_EVENTS).tolist(), shield.steps


def api_cases(*, max_leaves=6, max_size=3, max_trace=5):
    """Clauses that can hold together, a trace to step, a few events to probe with
    ``successor`` from each state, and a set of events a planner's world allows."""
    return st.tuples(
        _rule_sets(max_leaves, max_size),
        traces(max_size=max_trace),
        st.lists(st.sampled_from(ALL_EVENTS), max_size=3),
        st.sets(st.sampled_from(ALL_EVENTS), min_size=1),
    )


def _check_fold(rules, trace, probe, world):
    shield = Shield(rules)
    folded = shield.state
    allowed_so_far = True
    for event in trace:
        allowed_so_far = allowed_so_far and shield.allows(event)
        folded = shield.successor(folded, event)
        shield.step(event)
        assert folded.states == shield.state.states
        if allowed_so_far:
            assert folded == shield.state


def _check_pure(rules, trace, probe, world):
    shield = Shield(rules)
    for event in [*trace, None]:
        before = _answers(shield)
        q = shield.state
        for e in probe:
            q = shield.successor(q, e)
            shield.dead(q), shield.satisfied(q), shield.distance(q)
        assert _answers(shield) == before
        if event is not None:
            shield.step(event)


def _check_dead(rules, trace, probe, world):
    shield = Shield(rules)
    for event in [*trace, None]:
        for e in ALL_EVENTS:
            assert shield.dead(shield.successor(shield.state, e)) == (not shield.allows(e))
        if event is not None:
            shield.step(event)


def _check_distance(rules, trace, probe, world):
    shield = Shield(rules)
    dfas = [compile(r) for r in rules]
    states = [d.initial for d in dfas]
    for event in [*trace, None]:
        q, qs = shield.state, list(states)
        for e in [None, *probe]:
            if e is not None:
                q = shield.successor(q, e)
                qs = [d.step(s, e) for d, s in zip(dfas, qs, strict=True)]
            enforced = [i for i in range(len(dfas)) if i not in q.ignored]
            mine = [dfas[i] for i in enforced]
            at = [qs[i] for i in enforced]
            d = shield.distance(q)
            assert (d == 0) == shield.satisfied(q)
            assert (d is None) == shield.dead(q)
            assert d == _fewest_to_accept(mine, at, ALL_EVENTS)
            fewer = _fewest_to_accept(mine, at, list(world))
            if fewer is not None:
                assert d is not None and d <= fewer
        if event is not None:
            shield.step(event)
            states = [d.step(s, event) for d, s in zip(dfas, states, strict=True)]


@settings(LIMITED, max_examples=30)
@given(api_cases())
def test_successor_folded_over_a_trace_is_the_stepped_state(case):
    """Folding ``successor`` over a trace gives the state ``step`` reaches, as long as every
    event was allowed; the monitors' states agree after a blocked event too (only the set of
    clauses the stepped shield no longer enforces differs)."""
    _check_fold(*case)


@settings(LIMITED, max_examples=30)
@given(api_cases())
def test_planner_queries_are_pure(case):
    """``successor``, ``dead``, ``satisfied`` and ``distance`` change nothing the shield
    answers: its state, verdicts, mask and step count are the same after them."""
    _check_pure(*case)


@settings(LIMITED, max_examples=30)
@given(api_cases())
def test_dead_successor_is_a_blocked_event(case):
    """At every step, for every event: ``dead(successor(state, e))`` iff not ``allows(e)``."""
    _check_dead(*case)


@settings(LIMITED, max_examples=30)
@given(api_cases())
def test_distance_is_the_shortest_continuation(case):
    """``distance`` is 0 iff ``satisfied`` and None iff ``dead``; it equals the fewest events
    after which every enforced clause's DFA accepts, over all events, and is at most that
    number over a smaller set of events (admissible for a planner whose world allows fewer)."""
    _check_distance(*case)


@pytest.mark.slow
@settings(LIMITED, max_examples=800)
@given(api_cases(max_leaves=8, max_size=4, max_trace=8))
def test_planner_api_sweep(case):
    """The four properties above, on more and larger clause sets and traces."""
    for check in (_check_fold, _check_pure, _check_dead, _check_distance):
        check(*case)


# -- the docs ------------------------------------------------------------------------------------


def test_search_planner_docs_snippet_runs():
    """The Python block of the "Search planners" section of docs/ltlshield.md runs."""
    text = DOC.read_text()
    section = text[text.index("## Search planners") :]
    blocks = re.findall(r"```python\n(.*?)```", section, flags=re.S)
    assert blocks
    for block in blocks:
        exec(builtins.compile(block, str(DOC), "exec"), {})
