"""The import graph of one of the repository's packages, read from its source, for the tests of
which module may import which: every import statement counts, at module level or inside a
function (a lazy import is still a dependency), type-only ones too."""

from __future__ import annotations

import ast
from collections.abc import Mapping, Set
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def module_files(package: str) -> dict[str, Path]:
    """Module name -> its file, for every module of ``package`` (a package's ``__init__.py`` is
    the package's own name)."""
    out = {}
    for path in sorted((ROOT / package).rglob("*.py")):
        parts = path.relative_to(ROOT).with_suffix("").parts
        out[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = path
    return out


def import_graph(package: str) -> dict[str, set[str]]:
    """Module of ``package`` -> the absolute names it imports: ``import a.b`` gives ``a.b``,
    ``from a import b`` gives ``a`` and, where ``a.b`` is a module of ``package``, ``a.b`` too.
    Relative imports are not read (the packages use none)."""
    modules = module_files(package)
    graph: dict[str, set[str]] = {}
    for name, path in modules.items():
        found: set[str] = set()
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Import):
                found.update(a.name for a in node.names)
            elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                found.add(node.module)
                found.update(
                    sub for a in node.names if (sub := f"{node.module}.{a.name}") in modules
                )
        graph[name] = found
    return graph


def reachable(graph: Mapping[str, Set[str]], start: str) -> set[str]:
    """The modules ``start`` leads to in one or more steps of ``graph`` (``start`` itself only
    when it is on a circle)."""
    seen: set[str] = set()
    todo = [start]
    while todo:
        for nxt in graph.get(todo.pop(), set()) - seen:
            seen.add(nxt)
            todo.append(nxt)
    return seen


def find_circle(graph: Mapping[str, Set[str]]) -> list[str] | None:
    """A circle of ``graph`` as the path round it (first module repeated at the end), or None."""
    done: set[str] = set()

    def visit(m: str, path: tuple[str, ...]) -> list[str] | None:
        if m in path:
            return [*path[path.index(m) :], m]
        if m in done:
            return None
        for t in sorted(graph.get(m, set())):
            if (circle := visit(t, (*path, m))) is not None:
                return circle
        done.add(m)
        return None

    for m in sorted(graph):
        if (circle := visit(m, ())) is not None:
            return circle
    return None
