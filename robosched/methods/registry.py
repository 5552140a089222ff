"""Looking methods up by name: a :class:`Registry`, and loading other packages' methods.

A method (:class:`~robosched.methods.spec.Method`) turns an instance into an
:class:`~robosched.sim.EpisodeResult` scored in the shielded simulator. Online methods are
policies (``policy(sim, robot, mask) -> Action``) wrapped by :func:`policy_method`; offline ones
(search baselines) plan first and replay their plan in the same simulator
(:mod:`robosched.methods.plan`). The registry that ``robosched run --method NAME`` and
``robosched bench`` read, with the methods robosched ships, is
:data:`robosched.methods.builtin.DEFAULT_REGISTRY`.

Methods of other packages plug in two ways, without a launcher script:

- an entry point of the group ``robosched.methods``, in the package's ``pyproject.toml``::

      [project.entry-points."robosched.methods"]
      nearest-task = "my_package.methods:METHOD"

  names a :class:`~robosched.methods.spec.Method` (its name becomes the entry point's) or a
  policy function. It is loaded when a method of that name is looked up, or when every method
  is listed;
- a module that calls :func:`robosched.methods.register_method` when imported, loaded by
  :func:`load_plugin` (``robosched run --plugin MODULE_OR_FILE.py``);
  ``examples/nearest_task_method.py`` is one.
"""

from __future__ import annotations

import importlib
import importlib.metadata
import importlib.util
import inspect
import sys
from collections.abc import Callable, Iterable
from dataclasses import replace
from pathlib import Path
from types import ModuleType

from robosched.errors import PluginError, UnknownMethodError
from robosched.instance import Instance
from robosched.methods.spec import Method, Policy
from robosched.run import run_episode
from robosched.sim import EpisodeResult, Params

__all__ = ["ENTRY_POINT_GROUP", "Registry", "load_plugin", "policy_method"]

#: The entry point group that other packages' methods are declared in.
ENTRY_POINT_GROUP = "robosched.methods"


class Registry:
    """Methods by name: those registered, and those the entry points of :data:`ENTRY_POINT_GROUP`
    declare, loaded when looked up."""

    __slots__ = ("_loaded_entry_points", "_methods")

    def __init__(self, methods: Iterable[Method] = ()) -> None:
        self._methods: dict[str, Method] = {}
        #: The names of the entry points already loaded into the registry.
        self._loaded_entry_points: set[str] = set()
        for method in methods:
            self.register(method)

    def copy(self) -> Registry:
        """Another registry with the same methods, which registering in leaves this one as is."""
        other = Registry()
        other._methods = dict(self._methods)
        other._loaded_entry_points = set(self._loaded_entry_points)
        return other

    def register(self, method: Method, *, replace: bool = False) -> Method:
        """Add a method to the registry (``replace=True`` to overwrite one)."""
        if not isinstance(method, Method):
            raise TypeError("register_method takes a robosched.methods.Method")
        if method.name in self._methods and not replace:
            raise ValueError(f"a method named {method.name!r} is already registered")
        self._methods[method.name] = method
        return method

    def get(self, name: str) -> Method:
        """The registered method called ``name``, or the one an entry point of that name declares.

        Raises:
            UnknownMethodError: no method and no entry point has that name.
            PluginError: the entry point of that name cannot be loaded.
        """
        method = self._methods.get(name)
        if method is not None:
            return method
        entry_points = _entry_points()
        for ep in entry_points:
            if ep.name == name:
                return self._load_entry_point(ep)
        known = sorted({*self._methods, *(ep.name for ep in entry_points)})
        raise UnknownMethodError(f"no method {name!r}; available: {', '.join(known)}")

    def available(self) -> dict[str, Method]:
        """Every method, by name: those registered and those the entry points declare.

        Raises:
            PluginError: an entry point cannot be loaded.
        """
        for ep in _entry_points():
            if ep.name not in self._loaded_entry_points:
                self._load_entry_point(ep)
        return dict(self._methods)

    def _load_entry_point(self, ep: importlib.metadata.EntryPoint) -> Method:
        """Register the method an entry point declares, under the entry point's name."""
        dist = getattr(ep, "dist", None)
        where = (
            f"the method plugin {ep.name!r} ({ep.value}, entry point group {ENTRY_POINT_GROUP}"
            + (f", package {dist.name}" if dist is not None else "")
            + ")"
        )
        try:
            obj = ep.load()
        except Exception as err:  # a plugin's own bug, whatever it is: name it, no traceback
            raise PluginError(
                f"{where} failed to load: {type(err).__name__}: {err}; fix or uninstall that "
                "package"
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
        known = self._methods.get(ep.name)
        if known is not None and known != method:  # not the same method its module registered
            raise PluginError(
                f"{where}: a method named {ep.name!r} is already registered; give the entry "
                "point another name"
            )
        self._methods[ep.name] = known or method
        self._loaded_entry_points.add(ep.name)
        return self._methods[ep.name]


def _entry_points() -> tuple[importlib.metadata.EntryPoint, ...]:
    return tuple(importlib.metadata.entry_points(group=ENTRY_POINT_GROUP))


def load_plugin(module: str) -> ModuleType:
    """Import a module that registers methods when imported
    (:func:`robosched.methods.register_method`).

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
