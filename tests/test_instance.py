"""Instances: validation names the bad field, JSON round-trips, the generator matches the paper."""

from __future__ import annotations

import dataclasses
import json
import re
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ltlshield import SafetyClause, SequentialClause, parse
from robosched import Instance, generate_instance, greedy, load_instance, run_episode, tier_seeds
from robosched.errors import InvalidInstanceError
from robosched.generate import TRAINING_RANGES, clause_counts, load_benchmark, tier_clauses
from robosched.instance import OPTIONAL_FIELDS, REQUIRED_FIELDS

BENCHMARK = Path(__file__).resolve().parents[1] / "data" / "alis-wc" / "evaluation_benchmarks.json"
DOC = Path(__file__).resolve().parents[1] / "docs" / "robosched.md"


def small(**changes):
    base = {
        "species_capacities": [[2, 0], [0, 3]],
        "robot_species": [0, 1, 1],
        "robot_start_depot": [0, 1, 0],
        "depot_positions": [[0.0, 0.0], [1.0, 1.0]],
        "depot_stock": [[5, 5], [5, 5]],
        "task_positions": [[0.5, 0.5], [0.2, 0.8]],
        "task_demands": [[1, 2], [2, 0]],
        "clauses": [],
    }
    base.update(changes)
    return base


def test_tier_seeds_are_the_papers():
    """The tier seeds start with 437485271 (default_rng(1000), 30 draws)."""
    seeds = tier_seeds()
    assert len(seeds) == 30 and seeds[0] == 437485271 and len(set(seeds)) == 30


def test_benchmark_env_info_reproduced_exactly():
    """All 100 env_info blocks of the paper's benchmark file are rebuilt from their seeds."""
    data = json.loads(BENCHMARK.read_text())
    insts = load_benchmark(BENCHMARK)
    assert len(insts) == 100
    for entry, inst in zip(data["benchmarks"], insts, strict=True):
        mine = inst.to_dict()
        for key, value in entry["env_info"].items():
            assert mine[key] == value, (entry["seed"], key)
        assert len(inst.clauses) == len(entry["ltl_clauses"])
    assert sum(len(i.clauses) for i in insts) == 258


@pytest.mark.parametrize(
    ("tier", "robots", "tasks", "depots", "clauses"),
    [
        ("1", 9, 15, 3, 4),
        ("2", 16, 40, 4, 6),
        ("3", 25, 65, 5, 8),
        ("4", 36, 100, 6, 10),
        ("stress", 36, 100, 6, 60),
    ],
)
def test_tiers_have_their_sizes_and_full_clause_sets(tier, robots, tasks, depots, clauses):
    """Every tier seed gives the tier's sizes and the full count of valid clauses."""
    for seed in tier_seeds()[:10]:
        inst = generate_instance(seed, tier=tier, ltl=True)
        assert (inst.num_agents, inst.num_tasks, inst.num_depots) == (robots, tasks, depots)
        assert len(inst.clauses) == clauses
        assert len(set(inst.clauses)) == clauses  # no duplicates
        pairs = [
            frozenset((c.predecessor_task_id, c.successor_task_id))
            for c in inst.clauses
            if isinstance(c, SequentialClause)
        ]
        assert len(set(pairs)) == len(pairs)


def test_tier_without_ltl_has_no_clauses_and_same_layout():
    """ltl=True only adds clauses: the instance drawn is the same."""
    s = tier_seeds()[3]
    a, b = generate_instance(s, tier=3), generate_instance(s, tier=3, ltl=True)
    assert a.clauses == () and a == b.with_clauses(())


@settings(max_examples=20, deadline=None)
@given(seed=st.integers(0, 2**31 - 2))
def test_training_range_clause_sets_are_sized_like_the_tiers(seed):
    """Over the training ranges ltl=True adds a clause set of 1 + round(tasks / 25) safety and
    as many sequential clauses at most (the count tiers 1-4 have at their task counts), no
    duplicate, and the instance itself is the one drawn without clauses."""
    bare, inst = generate_instance(seed), generate_instance(seed, ltl=True)
    assert bare == inst.with_clauses(())
    safety, sequential = clause_counts(TRAINING_RANGES, inst.num_tasks)
    assert safety == sequential == 1 + round(inst.num_tasks / 25)
    kinds = [isinstance(c, SafetyClause) for c in inst.clauses]
    assert 0 < kinds.count(True) <= safety and kinds.count(False) <= sequential
    assert len(set(inst.clauses)) == len(inst.clauses)


def test_the_tiers_clause_counts_follow_their_task_counts():
    """The training ranges' rule gives each tier's own counts at the tier's task count."""
    from robosched.generate import TIERS

    for key in ("1", "2", "3", "4"):
        tier = TIERS[key]
        assert clause_counts(TRAINING_RANGES, tier.tasks[0]) == (tier.safety, tier.sequential)


def test_clause_draws_reject_unservable_demand():
    """A safety clause that would leave a demanded type with no robot able to serve a task is
    never drawn: with a single capable robot, it is never banned from that task."""
    inst = Instance(**small(species_capacities=[[2, 2]], robot_species=[0], robot_start_depot=[0]))
    drawn = tier_clauses(inst, safety=5, sequential=0, seed=1)
    assert all(not isinstance(c, SafetyClause) or c.node_id < inst.num_depots for c in drawn)


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**31 - 2), tier=st.sampled_from([None, "1", "2", "3", "4"]))
def test_json_round_trip(seed, tier):
    """to_json / from_json gives back an equal instance, clauses included."""
    inst = generate_instance(seed, tier=tier, ltl=tier is not None)
    again = Instance.from_json(inst.to_json())
    assert again == inst
    assert again.to_dict() == inst.to_dict()


def test_to_dict_has_the_documented_fields():
    """to_dict carries the reference file's env_info fields and everything the simulator needs."""
    d = generate_instance(tier_seeds()[0], tier=1, ltl=True).to_dict()
    for key in (
        "num_agents",
        "num_species",
        "num_tasks",
        "num_depots",
        "species_capacities",
        "task_demands",
        "task_positions",
        "depot_positions",
        "depot_stock",
        "robot_species",
        "robot_start_depot",
        "clauses",
    ):
        assert key in d
    assert len(d["task_demands"][0]) == 5


def test_formula_clauses_round_trip():
    """Any formula over visit/done atoms is a clause and survives JSON."""
    f = parse("G(visit(r0, n2) -> X G !visit(r0, n2))")
    inst = Instance(**small(clauses=[{"type": "ltl", "formula": str(f)}, "F done(t1)"]))
    assert Instance.from_json(inst.to_json()) == inst


@pytest.mark.parametrize(
    ("changes", "field", "fragment"),
    [
        ({"robot_species": [0, 5, 1]}, "robot_species[1]", "must be 0..1"),
        ({"robot_species": [0, "1", 1]}, "robot_species[1]", "must be an int"),
        ({"task_demands": [[1, -2], [2, 0]]}, "task_demands[0][1]", "must be >= 0"),
        ({"task_demands": [[0, 0], [2, 0]]}, "task_demands[0]", "must demand something"),
        ({"task_demands": [[1, 2]]}, "task_demands", "must have 2 entries"),
        ({"depot_stock": [[5], [5, 5]]}, "depot_stock[0]", "must have 2 entries"),
        ({"robot_start_depot": [0, 2, 0]}, "robot_start_depot[1]", "must be 0..1"),
        ({"depot_positions": [[0.0, "x"], [1, 1]]}, "depot_positions[0][1]", "finite number"),
        ({"species_capacities": [[0, 0], [0, 3]]}, "species_capacities[0]", "carry something"),
        (
            {"clauses": [{"type": "safety", "agent_id": 7, "node_id": 2}]},
            "clauses[0].agent_id",
            "robot 7 does not exist",
        ),
        (
            {"clauses": [{"type": "safety", "agent_id": 0, "node_id": 9}]},
            "clauses[0].node_id",
            "node 9 does not exist",
        ),
        (
            {"clauses": [{"type": "safety", "agent_id": 0, "node_id": 0}]},
            "clauses[0]",
            "starts at depot 0",
        ),
        (
            {
                "clauses": [
                    {"type": "sequential", "predecessor_task_id": 0, "successor_task_id": 1},
                    {"type": "sequential", "predecessor_task_id": 1, "successor_task_id": 0},
                ]
            },
            "clauses",
            "cycle (task 0 before task 1 before task 0)",
        ),
        (
            {"clauses": [{"type": "sequential", "predecessor_task_id": 0, "successor_task_id": 4}]},
            "clauses[0].successor_task_id",
            "task 4 does not exist",
        ),
        ({"clauses": ["G !visit(r0, n9)"]}, "clauses[0]", "node 9 does not exist"),
        ({"clauses": ["G !fly(r0)"]}, "clauses[0]", "not a scheduler atom"),
        ({"clauses": ["G !visit(r0"]}, "clauses[0]", "expected"),
        (
            {
                "clauses": [
                    {"type": "safety", "agent_id": 0, "node_id": 2},
                    {"type": "safety", "agent_id": 0, "node_id": 3},
                ]
            },
            "task_demands[0][0]",
            "no robot that carries type 0",
        ),
        ({"colour": "red"}, "colour", "unknown field"),
        ({"num_tasks": 3}, "num_tasks", "says 3"),
    ],
)
def test_malformed_instances_name_the_field(changes, field, fragment):
    """A malformed instance is refused, and the error names the field and says why."""
    with pytest.raises(InvalidInstanceError) as info:
        Instance.from_dict(small(**changes))
    assert info.value.field == field
    assert fragment in str(info.value)


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        (
            {"robot_species": [0, 1]},
            "invalid instance: robot_species: has 2 entries, but robot_start_depot has 3: both "
            "need one entry per robot; give every robot its entry in robot_species (or drop the "
            "extra ones from robot_start_depot)",
        ),
        (
            {"robot_species": [0, 1], "num_agents": 3},
            "invalid instance: robot_species: must have 3 entries (num_agents is 3), got 2",
        ),
        (
            {"robot_start_depot": [0, 1]},
            "invalid instance: robot_start_depot: must have 3 entries, one per robot of "
            "robot_species, got 2",
        ),
        (
            {"robot_start_depot": [0, 1, 0, 0], "num_agents": 3},
            "invalid instance: robot_start_depot: must have 3 entries (num_agents is 3), got 4",
        ),
        (
            {"task_positions": [[0.5, 0.5]]},
            "invalid instance: task_positions: has 1 entries, but task_demands has 2: both need "
            "one entry per task; give every task its entry in task_positions (or drop the extra "
            "ones from task_demands)",
        ),
        (
            {"depot_positions": [[0.0, 0.0]], "num_depots": 2},
            "invalid instance: depot_positions: must have 2 entries (num_depots is 2), got 1",
        ),
    ],
)
def test_a_list_short_of_robots_tasks_or_depots_is_the_one_blamed(changes, message):
    """When two lists with one entry per robot (task, depot) disagree in length, the error names
    the one short of entries, or the one the file's count field disagrees with."""
    with pytest.raises(InvalidInstanceError) as info:
        Instance.from_dict(small(**changes))
    assert str(info.value) == message


def test_missing_field_and_bad_files(tmp_path):
    """A missing field, a non-object and unreadable or invalid files all name the problem."""
    data = small()
    del data["task_demands"]
    with pytest.raises(InvalidInstanceError, match="task_demands: is missing"):
        Instance.from_dict(data)
    with pytest.raises(InvalidInstanceError, match="must be a JSON object"):
        Instance.from_dict([1, 2])  # type: ignore[arg-type]
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    with pytest.raises(InvalidInstanceError, match="not valid JSON"):
        load_instance(bad)
    with pytest.raises(InvalidInstanceError, match="cannot read"):
        load_instance(tmp_path / "missing.json")
    bad.write_text(json.dumps(small(robot_species=[0, 9, 0])))
    with pytest.raises(InvalidInstanceError, match=r"bad\.json: robot_species\[1\]"):
        load_instance(bad)


def test_instances_are_immutable():
    """Instances are frozen values."""
    inst = Instance(**small())
    with pytest.raises(AttributeError):
        inst.robot_species = (0,)  # type: ignore[misc]


def _instance_files_section() -> str:
    text = DOC.read_text(encoding="utf-8")
    return text.split("\n## Instance files\n", 1)[1].split("\n## ", 1)[0]


def test_the_documented_instance_file_loads_and_runs(tmp_path):
    """The JSON example of docs/robosched.md is a valid instance file that has every field, and
    Greedy completes it satisfying its clauses."""
    (example,) = re.findall(r"```json\n(.*?)```", _instance_files_section(), flags=re.S)
    path = tmp_path / "example.json"
    path.write_text(example, encoding="utf-8")
    inst = load_instance(path)
    assert set(json.loads(example)) == {*REQUIRED_FIELDS, *OPTIONAL_FIELDS}
    assert Instance.from_json(inst.to_json()) == inst
    result = run_episode(inst, greedy)
    assert result.success and result.ltl_satisfied == len(inst.clauses) == 4


def test_every_instance_field_is_documented_as_required_or_not():
    """The schema table of docs/robosched.md has one row per field load_instance accepts, and
    says "required" exactly for the fields a file must have."""
    rows = re.findall(r"^\| `(\w+)` \| [^|]+ \| ([^|]+) \|", _instance_files_section(), flags=re.M)
    documented = dict(rows)
    assert len(documented) == len(rows)  # no field twice
    assert set(documented) == {*REQUIRED_FIELDS, *OPTIONAL_FIELDS}
    assert {f for f, req in documented.items() if req.strip() == "required"} == set(REQUIRED_FIELDS)
    assert set(generate_instance(1, tier="1", ltl=True).to_dict()) == set(documented)


_BAD_INT = (-1, True, 1.0, "1")  # out of range, a bool, a float, text
_TABLES = ("species_capacities", "depot_stock", "task_demands")


@settings(max_examples=40, deadline=None)
@given(
    table=st.sampled_from(_TABLES),
    row=st.integers(0, 10**6),
    col=st.integers(0, 4),
    bad=st.sampled_from(_BAD_INT),
)
def test_a_bad_item_in_a_table_of_tuples_is_named(table, row, col, bad):
    """Tables given as tuples of plain ints pass in one test, and one bad item among them is
    still refused and named by its row and column, as in a table given as lists."""
    inst = generate_instance(7, tier=2)
    rows = [list(r) for r in getattr(inst, table)]
    i = row % len(rows)
    rows[i][col] = bad
    for form in (tuple, list):
        with pytest.raises(InvalidInstanceError) as info:
            dataclasses.replace(inst, **{table: form(form(r) for r in rows)})
        assert info.value.field == f"{table}[{i}][{col}]"


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), 1, "x"])
def test_points_of_tuples_need_two_finite_floats(bad):
    """Points given as tuples of floats pass in one test; an int is taken (as a float), a
    non-finite number or text is named."""
    inst = generate_instance(7, tier=2)
    points = [list(p) for p in inst.task_positions]
    points[3][1] = bad
    if bad == 1:
        moved = dataclasses.replace(inst, task_positions=tuple(map(tuple, points)))
        assert moved.task_positions[3] == (inst.task_positions[3][0], 1.0)
        assert type(moved.task_positions[3][1]) is float
        return
    with pytest.raises(InvalidInstanceError) as info:
        dataclasses.replace(inst, task_positions=tuple(map(tuple, points)))
    assert info.value.field == "task_positions[3][1]"


def test_tables_as_lists_or_tuples_give_equal_instances():
    """The normal form does not depend on how the tables were given."""
    inst = generate_instance(11, tier=3, ltl=True)
    listed = Instance.from_dict(json.loads(json.dumps(inst.to_dict())))
    assert listed == inst
    assert all(type(r) is tuple for r in listed.task_demands + listed.depot_positions)
