"""robosched imports one way: spec <- methods <- registry <- builtin, and run below the registry."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

from tests.fresh import modules_loaded_by

ROOT = Path(__file__).resolve().parents[1]
#: The modules whose imports must not go round in a circle.
LAYERED = ("robosched.run", "robosched.methods", "robosched.aliswc.method")


def _imports() -> dict[str, set[str]]:
    """robosched module -> the robosched modules it imports anywhere (type-only imports too)."""
    modules = {}
    for path in (ROOT / "robosched").rglob("*.py"):
        parts = path.relative_to(ROOT).with_suffix("").parts
        modules[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = path
    graph: dict[str, set[str]] = {}
    for name, path in modules.items():
        found = set()
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Import):
                found.update(a.name for a in node.names)
            elif isinstance(node, ast.ImportFrom) and node.module and not node.level:
                found.add(node.module)
                found.update(f"{node.module}.{a.name}" for a in node.names)
        graph[name] = {m for m in found if m in modules and m != name}
    return graph


def test_the_methods_and_the_runner_import_no_circle():
    """No import among the runner, the methods and the learned policy's method leads back to
    where it started; only the package's own __init__ (lazy) names the modules above it."""
    graph = _imports()
    layered = {m for m in graph if m.startswith(LAYERED) and m != "robosched.methods"}

    def reach(start: str) -> set[str]:
        seen, todo = set(), [start]
        while todo:
            for nxt in graph[todo.pop()] - seen:
                if nxt in layered:
                    seen.add(nxt)
                    todo.append(nxt)
        return seen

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
