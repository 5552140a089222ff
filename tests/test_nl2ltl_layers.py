"""nl2ltl's layers: the runtime (the package's top-level modules) imports nothing of the corpus
generator, the training or the LLM path; each of those imports only the layers below it; no
module of nl2ltl imports robosched; and the modules import one another without a circle.

Every import counts, at module level or inside a function (a lazy import is still a dependency).
"""

from __future__ import annotations

import pytest

from tests.imports import find_circle, import_graph

#: Which layers each layer may import (itself included).
ALLOWED = {
    "runtime": {"runtime"},
    "corpus": {"runtime", "corpus"},
    "training": {"runtime", "corpus", "training"},
    "llm": {"runtime", "llm"},
}


def _layer(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 and parts[1] in ("corpus", "training", "llm") else "runtime"


#: nl2ltl module -> the nl2ltl and robosched names it imports.
GRAPH = {
    m: {n for n in names if n.split(".")[0] in ("nl2ltl", "robosched")}
    for m, names in import_graph("nl2ltl").items()
}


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

    edges = {
        m: {t for t in targets if t in GRAPH and not m.startswith(t + ".") and t != m}
        for m, targets in GRAPH.items()
    }
    circle = find_circle(edges)
    assert circle is None, "import circle: " + " -> ".join(circle or [])
