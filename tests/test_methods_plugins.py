"""Method plugins: a --plugin module or an installed package's entry point reaches --method."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

from robosched import get_method
from robosched.cli import main
from robosched.errors import PluginError
from robosched.methods import available_methods, builtin, load_plugin

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "nearest_task_method.py"
FAKE_MODULE = '''
"""Methods of a package that is not robosched."""
from robosched import greedy, policy_method

def far_first(sim, robot, mask):
    """Greedy, under another name (a policy function)."""
    return greedy(sim, robot, mask)

METHOD = policy_method("ignored", lambda seed: greedy, "greedy, from a plugin package")
'''


@pytest.fixture
def fresh_registry(monkeypatch):
    """The registry as robosched ships it; plugins loaded by a test leave it afterwards."""
    monkeypatch.setattr(builtin, "DEFAULT_REGISTRY", builtin.DEFAULT_REGISTRY.copy())
    modules = ("nearest_task_method", "robosched_fake_plugin", "robosched_fake_missing")
    for name in modules:
        sys.modules.pop(name, None)
    yield builtin.DEFAULT_REGISTRY
    for name in modules:
        sys.modules.pop(name, None)


def _distribution(root: Path, name: str, entry_points: str, module: str = "") -> Path:
    """A package installed in ``root`` (its dist-info and module), as pip would leave it."""
    info = root / f"{name}-1.0.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {name}\nVersion: 1.0\n")
    (info / "entry_points.txt").write_text(f"[robosched.methods]\n{entry_points}\n")
    if module:
        (root / "robosched_fake_plugin.py").write_text(module)
    return root


@pytest.mark.parametrize("plugin", [str(EXAMPLE), "nearest_task_method"])
def test_the_example_method_runs_through_the_cli(plugin, fresh_registry, monkeypatch, tmp_path):
    """--plugin imports the example (by path, or by module name from PYTHONPATH), whose method
    then runs like a built-in one and completes every tier-1 episode."""
    monkeypatch.syspath_prepend(str(EXAMPLE.parent))
    out = tmp_path / "s.json"
    argv = ["run", "--tier", "1", "--instances", "3", "--plugin", plugin]
    assert main([*argv, "--method", "nearest-task", "--quiet", "--json", str(out)]) == 0
    (data,) = json.loads(out.read_text())["methods"]
    assert (data["method"], data["instances"], data["success_rate"]) == ("nearest-task", 3, 1.0)


def test_bench_takes_plugins_too(fresh_registry, monkeypatch, tmp_path):
    """robosched bench --plugin runs the example's method on the tables' tier seeds."""
    monkeypatch.chdir(tmp_path)  # the bench's files go to their defaults, under here
    argv = ["bench", "--plugin", str(EXAMPLE), "--methods", "nearest-task", "--tables", "III"]
    assert main([*argv, "--seeds", "1", "--quiet"]) == 0
    (results,) = tmp_path.rglob("*.jsonl")
    records = [json.loads(line) for line in results.read_text().splitlines()]
    assert [(r["method"], r["success"]) for r in records] == [("nearest-task", True)] * 4


def test_without_the_plugin_the_method_is_unknown(fresh_registry, capsys):
    """A method registered only by a plugin module is not there unless --plugin loads it."""
    assert main(["run", "--tier", "1", "--method", "nearest-task", "--quiet"]) == 2
    assert "no method 'nearest-task'" in capsys.readouterr().err


def test_entry_points_declare_methods_of_installed_packages(
    fresh_registry, monkeypatch, tmp_path, capsys
):
    """An installed package's entry points of the group robosched.methods are methods under the
    entry points' names, a Method or a policy function, loaded when looked up or listed."""
    entry_points = (
        "plugged = robosched_fake_plugin:METHOD\nfar-first = robosched_fake_plugin:far_first"
    )
    monkeypatch.syspath_prepend(str(_distribution(tmp_path, "fake", entry_points, FAKE_MODULE)))
    assert "robosched_fake_plugin" not in sys.modules  # nothing loads before a lookup
    assert get_method("plugged").description == "greedy, from a plugin package"
    methods = available_methods()
    assert methods["far-first"].description == "Greedy, under another name (a policy function)."
    assert methods["plugged"].name == "plugged"
    out = tmp_path / "s.json"
    argv = ["run", "--tier", "1", "--instances", "2", "--method", "far-first", "--quiet"]
    assert main([*argv, "--json", str(out)]) == 0
    assert json.loads(out.read_text())["methods"][0]["success_rate"] == 1.0


def test_a_broken_entry_point_is_named_not_a_traceback(
    fresh_registry, monkeypatch, tmp_path, capsys
):
    """An entry point that cannot be loaded gives an error naming it and its package when its
    method is used; the other methods still run."""
    broken = "broken = robosched_fake_missing:METHOD"
    monkeypatch.syspath_prepend(str(_distribution(tmp_path, "fake-broken", broken)))
    message = (
        "the method plugin 'broken' (robosched_fake_missing:METHOD, entry point group "
        "robosched.methods, package fake-broken) failed to load: ModuleNotFoundError: No module "
        "named 'robosched_fake_missing'; fix or uninstall that package"
    )
    with pytest.raises(PluginError) as info:
        get_method("broken")
    assert str(info.value) == message
    assert main(["run", "--tier", "1", "--method", "broken", "--quiet"]) == 2
    err = capsys.readouterr().err
    assert err == f"robosched run: {message}\n"
    assert main(["run", "--tier", "1", "--instances", "1", "--quiet"]) == 0


def test_an_entry_point_may_not_take_a_built_in_name(fresh_registry, monkeypatch, tmp_path):
    """An entry point named like a registered method is refused, not silently shadowed."""
    clash = "greedy = robosched_fake_plugin:METHOD"
    monkeypatch.syspath_prepend(str(_distribution(tmp_path, "fake-clash", clash, FAKE_MODULE)))
    assert get_method("greedy") is fresh_registry.get("greedy")
    with pytest.raises(PluginError, match="a method named 'greedy' is already registered"):
        available_methods()


@pytest.mark.parametrize(
    ("plugin", "message"),
    [
        (
            "robosched_no_such_module",
            "plugin 'robosched_no_such_module': no module named 'robosched_no_such_module'; give "
            "a module name this Python can import (installed, or on PYTHONPATH) or the path of "
            "a .py file",
        ),
        ("{tmp}/absent.py", "plugin '{tmp}/absent.py': no such file"),
        (
            "{tmp}/raises.py",
            "plugin '{tmp}/raises.py' failed to import: RuntimeError: the plugin's own bug",
        ),
    ],
)
def test_plugin_errors_say_what_is_wrong(plugin, message, fresh_registry, tmp_path, capsys):
    """A plugin that is missing or fails to import is a usage error (exit 2) naming it."""
    (tmp_path / "raises.py").write_text('raise RuntimeError("the plugin\'s own bug")\n')
    plugin, message = plugin.format(tmp=tmp_path), message.format(tmp=tmp_path)
    with pytest.raises(PluginError) as info:
        load_plugin(plugin)
    assert str(info.value) == message
    assert main(["run", "--tier", "1", "--plugin", plugin, "--quiet"]) == 2
    assert capsys.readouterr().err == f"robosched run: {message}\n"
    assert "raises" not in sys.modules  # a failed import leaves no half-made module
