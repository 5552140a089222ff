"""nl2ltl's layers: the runtime (the package's top-level modules) imports nothing of the corpus
generator, the training or the LLM path; each of those imports only the layers below it; no
module of nl2ltl imports robosched; and the modules import one another without a circle.

Every import counts, at module level or inside a function (a lazy import is still a dependency).
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "nl2ltl"

#: Which layers each layer may import (itself included).
ALLOWED = {
    "runtime": {"runtime"},
    "corpus": {"runtime", "corpus"},
    "training": {"runtime", "corpus", "training"},
    "llm": {"runtime", "llm"},
}


def _module(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _layer(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 and parts[1] in ("corpus", "training", "llm") else "runtime"


def _imports(path: Path) -> set[str]:
    """The nl2ltl and robosched modules a file imports (``from nl2ltl import x`` as nl2ltl.x
    when nl2ltl/x is a module)."""
    out: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        names: list[str] = []
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names = [node.module]
            for a in node.names:
                sub = f"{node.module}.{a.name}"
                if (PACKAGE.parent / sub.replace(".", "/")).with_suffix(".py").is_file() or (
                    PACKAGE.parent / sub.replace(".", "/") / "__init__.py"
                ).is_file():
                    names.append(sub)
        out.update(n for n in names if n.split(".")[0] in ("nl2ltl", "robosched"))
    return out


GRAPH = {_module(p): _imports(p) for p in sorted(PACKAGE.rglob("*.py"))}


def test_the_layers_cover_the_package():
    assert {_layer(m) for m in GRAPH} == set(ALLOWED)
    assert _layer("nl2ltl.translate") == "runtime" and _layer("nl2ltl.corpus") == "corpus"


@pytest.mark.parametrize("module", sorted(GRAPH))
def test_a_module_imports_only_the_layers_below_its_own_and_never_robosched(module):
    bad = sorted(
        m
        for m in GRAPH[module]
        if m.startswith("robosched") or (m != "nl2ltl" and _layer(m) not in ALLOWED[_layer(module)])
    )
    assert bad == [], f"{module} ({_layer(module)}) imports {bad}"


def test_no_module_imports_itself_through_others():
    """No circle among nl2ltl's modules (a package's ``__init__`` reaching its own modules
    aside)."""

    def edges(m: str) -> set[str]:
        return {t for t in GRAPH[m] if t in GRAPH and not m.startswith(t + ".") and t != m}

    done: set[str] = set()

    def visit(m: str, path: tuple[str, ...]) -> None:
        if m in path:
            pytest.fail("import circle: " + " -> ".join([*path[path.index(m) :], m]))
        if m in done:
            return
        for t in sorted(edges(m)):
            visit(t, (*path, m))
        done.add(m)

    for m in sorted(GRAPH):
        visit(m, ())
