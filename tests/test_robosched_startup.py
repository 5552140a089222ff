"""robosched starts quickly: the package and its command line import a module when it is used."""

from __future__ import annotations

import pytest

import robosched
from robosched import cli
from tests.fresh import modules_loaded_by

#: What `robosched --help` has no use for: the generator, the instances and their validation,
#: the simulator, the methods, and the libraries that bars, pictures, learning and routing need.
HEAVY = (
    "robosched.generate",
    "robosched.instance",
    "robosched.validate",
    "robosched.sim",
    "robosched.run",
    "robosched.methods",
    "robosched.bench",
    "robosched.render",
    "tqdm",
    "torch",
    "ortools",
    "matplotlib",
    "gymnasium",
)


def _heavy(modules: set[str]) -> list[str]:
    return sorted(m for m in modules if m.split(".")[0] in HEAVY or m.startswith(HEAVY))


@pytest.mark.parametrize(
    "code",
    [
        "import robosched.cli",
        "import contextlib, io\nfrom robosched.cli import main\n"
        "with contextlib.redirect_stdout(io.StringIO()):\n    main(['--help'])",
        "import contextlib, io\nfrom robosched.cli import main\n"
        "with contextlib.redirect_stdout(io.StringIO()):\n    main(['bench', '--help'])",
    ],
    ids=["import robosched.cli", "robosched --help", "robosched bench --help"],
)
def test_the_command_line_and_its_help_load_no_simulator_methods_or_numpy(code):
    """Importing robosched.cli, and the help of the commands that list no methods, load neither
    the simulator, the generator nor the methods, nor numpy, tqdm, torch, OR-Tools, matplotlib
    or gymnasium."""
    loaded = modules_loaded_by(code)
    assert _heavy(loaded) == []
    assert not any(m.split(".")[0] == "numpy" for m in loaded)


def test_run_help_still_lists_every_method(capsys):
    """The run command's help lists the registered methods, read when the help is shown."""
    assert cli.main(["run", "--help"]) == 0
    out = capsys.readouterr().out
    assert "Methods: " in out and "greedy (the paper's Greedy" in out and "rollout (" in out


def test_the_package_exports_every_public_name_on_first_use():
    """Every name of robosched.__all__ resolves (lazily) to the object of its module, dir()
    lists them, and a name the package does not have is an AttributeError."""
    from robosched.sim import Simulator

    assert robosched.Simulator is Simulator
    for name in robosched.__all__:
        assert getattr(robosched, name) is not None, name
    assert set(robosched.__all__) <= set(dir(robosched))
    assert robosched.sim.Simulator is Simulator  # a submodule is an attribute of the package too
    with pytest.raises(AttributeError, match="no attribute 'nope'"):
        _ = robosched.nope


def test_the_parsers_tier_names_are_the_generators():
    """gen --tier offers the generator's tiers, named in the parser without importing it."""
    from robosched.generate import TIERS

    assert tuple(sorted(TIERS)) == cli._TIER_NAMES
