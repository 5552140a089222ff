"""robosched imports one way: spec <- methods <- registry <- builtin, and run below the registry."""

from __future__ import annotations

import pytest

from tests.fresh import modules_loaded_by
from tests.imports import import_graph, reachable

#: The modules whose imports must not go round in a circle.
LAYERED = ("robosched.run", "robosched.methods", "robosched.aliswc.method")


def test_the_methods_and_the_runner_import_no_circle():
    """No import among the runner, the methods and the learned policy's method leads back to
    where it started; only the package's own __init__ (lazy) names the modules above it."""
    graph = import_graph("robosched")
    layered = {m for m in graph if m.startswith(LAYERED) and m != "robosched.methods"}
    within = {m: {t for t in graph[m] if t in layered and t != m} for m in graph}

    def reach(start: str) -> set[str]:
        return reachable(within, start)

    assert [m for m in sorted(layered) if m in reach(m)] == []
    assert "robosched.methods.registry" not in reach("robosched.run")
    baselines = layered - {"robosched.methods.builtin", "robosched.aliswc.method"}
    assert [m for m in sorted(baselines) if "robosched.aliswc.method" in reach(m)] == []


@pytest.mark.parametrize(
    "module", ["robosched.run", "robosched.methods.greedy", "robosched.methods.avnr"]
)
def test_a_method_or_the_runner_loads_neither_the_registry_nor_the_learned_policy(module):
    """Importing the runner or a baseline loads no registry and no ALIS-WC code."""
    loaded = modules_loaded_by(f"import {module}")
    assert sorted(m for m in loaded if m.startswith("robosched.aliswc")) == []
    assert "robosched.methods.registry" not in loaded
    assert "robosched.methods.builtin" not in loaded
