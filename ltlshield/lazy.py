"""Packages whose public names are imported on first use (PEP 562).

``ltlshield``, ``nl2ltl`` and ``robosched`` re-export names from their modules. Importing them all
with the package would make every command pay for numpy, the shield, the translator and the
simulator, even ``--help``. :func:`lazy_package` gives a package a module-level ``__getattr__``
that imports a name's module when the name is first read, and then keeps the value, so the next
lookup is an ordinary attribute.

A function may share its name with its module (``ltlshield.parse.parse``). The import system
binds a submodule on its package once anything imports it, which would hide the function from
``from ltlshield import parse``; so a public name defined in the submodule of the same name is
never rebound to that submodule.
"""

from __future__ import annotations

import importlib
import sys
import types
from collections.abc import Callable, Iterable, Mapping
from typing import Any

__all__ = ["lazy_package"]


class _LazyPackage(types.ModuleType):
    """A package module whose public names keep their value when a submodule of that name loads."""

    def __setattr__(self, name: str, value: Any) -> None:
        if isinstance(value, types.ModuleType) and name in self.__dict__.get("_LAZY_FUNCTIONS", ()):
            return
        super().__setattr__(name, value)


def lazy_package(
    name: str,
    module_of: Mapping[str, str],
    *,
    submodules: Iterable[str] = (),
) -> None:
    """Make package ``name`` import each public name from ``module_of[name]`` on first use.

    Args:
        name: the package (its ``__name__``; it must be in ``sys.modules``).
        module_of: public name -> the module that defines it.
        submodules: submodules also reachable as attributes (``robosched.sim``).
    """
    package = sys.modules[name]
    lazy = dict(module_of)
    subs = frozenset(submodules)

    def __getattr__(attr: str) -> Any:
        if attr in lazy:
            value = getattr(importlib.import_module(lazy[attr]), attr)
        elif attr in subs:
            value = importlib.import_module(f"{name}.{attr}")
        else:
            raise AttributeError(f"module {name!r} has no attribute {attr!r}")
        setattr(package, attr, value)  # found directly from now on
        return value

    def __dir__() -> list[str]:
        return sorted({*vars(package), *getattr(package, "__all__", ())})

    hooks: dict[str, Callable[..., Any]] = {"__getattr__": __getattr__, "__dir__": __dir__}
    vars(package).update(hooks)
    # names that are also their defining submodule's name (see above)
    vars(package)["_LAZY_FUNCTIONS"] = frozenset(a for a, m in lazy.items() if m == f"{name}.{a}")
    package.__class__ = _LazyPackage
