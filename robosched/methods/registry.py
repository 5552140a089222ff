"""The method registry: what ``robosched run --method NAME`` and ``robosched bench`` read.

A method turns an instance into an :class:`~robosched.EpisodeResult` scored in the shielded
simulator. Online methods are policies (``policy(sim, robot, mask) -> Action``) wrapped by
:func:`policy_method`; offline ones (search baselines) plan first and replay their plan in the
same simulator (:mod:`robosched.methods.plan`).

Methods of other packages plug in two ways, without a launcher script:

- an entry point of the group ``robosched.methods``, in the package's ``pyproject.toml``::

      [project.entry-points."robosched.methods"]
      nearest-task = "my_package.methods:METHOD"

  names a :class:`Method` (its name becomes the entry point's) or a policy function. It is
  loaded when a method of that name is looked up, or when every method is listed;
- a module that calls :func:`register_method` when imported, loaded by :func:`load_plugin`
  (``robosched run --plugin MODULE_OR_FILE.py``); ``examples/nearest_task_method.py`` is one.
"""

from __future__ import annotations

import importlib
import importlib.metadata
import importlib.util
import inspect
import sys
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path
from types import ModuleType
from typing import Protocol

from robosched.errors import PluginError, UnknownMethodError
from robosched.instance import Instance
from robosched.run import run_episode
from robosched.sim import EpisodeResult, Params, Simulator
from robosched.sim.masks import Action, Mask

__all__ = [
    "Method",
    "Policy",
    "Solver",
    "available_methods",
    "get_method",
    "load_plugin",
    "policy_method",
    "register_method",
    "resolve_seed",
]


class Policy(Protocol):
    """Chooses the deciding robot's action from its mask."""

    def __call__(self, sim: Simulator, robot: int, mask: Mask, /) -> Action: ...


class Solver(Protocol):
    """Solves one instance; the result is scored in the shielded simulator."""

    def __call__(
        self,
        instance: Instance,
        *,
        params: Params,
        seed: int | None,
        budget: float | None,
        record: bool = False,
    ) -> EpisodeResult: ...


@dataclass(frozen=True, slots=True)
class Method:
    """A registered method.

    Attributes:
        name: the ``--method`` name.
        solve: ``solve(instance, *, params, seed, budget, record=False) -> EpisodeResult``;
            ``record`` keeps the schedule for pictures.
        description: one line for ``robosched run --help``.
        online: decides inside the simulator (its solve time is the episode's wall time).
        budgeted: uses ``budget`` (a search that stops in time); ``robosched bench`` gives
            such a method the paper's budgets, and the others none.
    """

    name: str
    solve: Solver
    description: str = ""
    online: bool = True
    budgeted: bool = True


_REGISTRY: dict[str, Method] = {}
#: The entry point group that other packages' methods are declared in.
ENTRY_POINT_GROUP = "robosched.methods"
#: The names of the entry points already loaded into the registry.
_LOADED_ENTRY_POINTS: set[str] = set()


def register_method(method: Method, *, replace: bool = False) -> Method:
    """Add a method to the registry (``replace=True`` to overwrite one)."""
    if not isinstance(method, Method):
        raise TypeError("register_method takes a robosched.methods.Method")
    if method.name in _REGISTRY and not replace:
        raise ValueError(f"a method named {method.name!r} is already registered")
    _REGISTRY[method.name] = method
    return method


def get_method(name: str) -> Method:
    """The registered method called ``name``, or the one an entry point of that name declares.

    Raises:
        UnknownMethodError: no method and no entry point has that name.
        PluginError: the entry point of that name cannot be loaded.
    """
    method = _REGISTRY.get(name)
    if method is not None:
        return method
    entry_points = _entry_points()
    for ep in entry_points:
        if ep.name == name:
            return _load_entry_point(ep)
    known = sorted({*_REGISTRY, *(ep.name for ep in entry_points)})
    raise UnknownMethodError(f"no method {name!r}; available: {', '.join(known)}")


def available_methods() -> dict[str, Method]:
    """Every method, by name: those registered and those the entry points declare.

    Raises:
        PluginError: an entry point cannot be loaded.
    """
    for ep in _entry_points():
        if ep.name not in _LOADED_ENTRY_POINTS:
            _load_entry_point(ep)
    return dict(_REGISTRY)


def _entry_points() -> tuple[importlib.metadata.EntryPoint, ...]:
    return tuple(importlib.metadata.entry_points(group=ENTRY_POINT_GROUP))


def _load_entry_point(ep: importlib.metadata.EntryPoint) -> Method:
    """Register the method an entry point declares, under the entry point's name."""
    dist = getattr(ep, "dist", None)
    where = (
        f"the method plugin {ep.name!r} ({ep.value}, entry point group {ENTRY_POINT_GROUP}"
        + (f", package {dist.name}" if dist is not None else "")
        + ")"
    )
    try:
        obj = ep.load()
    except Exception as err:  # a plugin's own bug, whatever it is: name the plugin, no traceback
        raise PluginError(
            f"{where} failed to load: {type(err).__name__}: {err}; fix or uninstall that package"
        ) from err
    if isinstance(obj, Method):
        method = obj if obj.name == ep.name else replace(obj, name=ep.name)
    elif callable(obj):
        summary = (inspect.getdoc(obj) or "").split("\n", 1)[0]
        method = policy_method(ep.name, lambda seed: obj, summary)
    else:
        raise PluginError(
            f"{where} is a {type(obj).__name__}, not a robosched.methods.Method or a policy "
            "function policy(sim, robot, mask) -> Action"
        )
    known = _REGISTRY.get(ep.name)
    if known is not None and known != method:  # not the same method its module registered
        raise PluginError(
            f"{where}: a method named {ep.name!r} is already registered; give the entry point "
            "another name"
        )
    _REGISTRY[ep.name] = known or method
    _LOADED_ENTRY_POINTS.add(ep.name)
    return _REGISTRY[ep.name]


def load_plugin(module: str) -> ModuleType:
    """Import a module that registers methods when imported (:func:`register_method`).

    Args:
        module: a module name importable from here (installed, or on ``PYTHONPATH``), such as
            ``my_package.methods``, or the path of a ``.py`` file, such as
            ``examples/nearest_task_method.py`` (imported as a module named after the file).

    Raises:
        PluginError: the module is not found, or importing it fails (the message says why).
    """
    if module.endswith(".py") or "/" in module or "\\" in module:
        return _load_file(Path(module))
    try:
        return importlib.import_module(module)
    except Exception as err:  # the plugin's own bug too: name it, no traceback
        name = err.name if isinstance(err, ModuleNotFoundError) else None
        if name is not None and f"{module}.".startswith(f"{name}."):  # the module itself
            raise PluginError(
                f"plugin {module!r}: no module named {name!r}; give a module name this Python "
                "can import (installed, or on PYTHONPATH) or the path of a .py file"
            ) from err
        raise PluginError(
            f"plugin {module!r} failed to import: {type(err).__name__}: {err}"
        ) from err


def _load_file(path: Path) -> ModuleType:
    if not path.is_file():
        raise PluginError(f"plugin {str(path)!r}: no such file")
    name = path.stem
    loaded = sys.modules.get(name)
    if loaded is not None:
        if Path(getattr(loaded, "__file__", "") or "").resolve() == path.resolve():
            return loaded  # imported once already: its methods are registered
        raise PluginError(
            f"plugin {str(path)!r}: a module named {name!r} is already imported (from "
            f"{getattr(loaded, '__file__', None) or 'built in'}); rename the file"
        )
    spec = importlib.util.spec_from_file_location(name, path)
    if spec is None or spec.loader is None:
        raise PluginError(f"plugin {str(path)!r}: not a Python module")
    mod = importlib.util.module_from_spec(spec)
    sys.modules[name] = mod  # before running it, as import does (dataclasses, pickling need it)
    try:
        spec.loader.exec_module(mod)
    except Exception as err:  # the plugin's own bug: name it, no traceback
        del sys.modules[name]
        raise PluginError(
            f"plugin {str(path)!r} failed to import: {type(err).__name__}: {err}"
        ) from err
    return mod


def policy_method(
    name: str, make_policy: Callable[[int | None], Policy], description: str = ""
) -> Method:
    """A method that runs ``make_policy(seed)`` inside the simulator."""

    def solve(
        instance: Instance,
        *,
        params: Params,
        seed: int | None,
        budget: float | None,
        record: bool = False,
    ) -> EpisodeResult:
        return run_episode(instance, make_policy(seed), params=params, seed=seed, record=record)

    return Method(name=name, solve=solve, description=description, online=True, budgeted=False)


def resolve_seed(seed: int | None, instance: Instance) -> int:
    """A method's random seed: ``seed``, else the instance's own seed, else 0."""
    return int(seed if seed is not None else (instance.seed or 0))
