"""Loading an example or benchmark script (not a package module) as a module, for its tests."""

from __future__ import annotations

import importlib.util
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from types import ModuleType


def load_script(path: Path, name: str) -> ModuleType:
    """The script at ``path`` run as module ``name``, left in ``sys.modules`` (dataclasses and
    pickling look their module up there)."""
    spec = importlib.util.spec_from_file_location(name, path)
    assert spec is not None and spec.loader is not None, f"cannot load {path}"
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


@contextmanager
def script_module(path: Path, name: str) -> Iterator[ModuleType]:
    """:func:`load_script`, taken out of ``sys.modules`` again on exit (for a fixture)."""
    try:
        yield load_script(path, name)
    finally:
        sys.modules.pop(name, None)
