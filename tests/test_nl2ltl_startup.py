"""`nl2ltl` starts without the translator's heavy modules until a command needs them.

Each check runs in a fresh interpreter, whose ``sys.modules`` shows what an import loaded.
"""

from __future__ import annotations

import pytest

from tests.fresh import modules_loaded_by

#: What a command that translates with the shipped tagger needs, and no other.
HEAVY = ("numpy", "torch", "safetensors", "transformers", "nl2ltl.translate", "nl2ltl.model")


def _loaded(code: str) -> list[str]:
    """The modules of :data:`HEAVY` that ``code`` loads, run in a fresh interpreter."""
    loaded = modules_loaded_by(code)
    return [m for m in HEAVY if m in loaded]


RUN = """
    import contextlib, io
    from nl2ltl.cli import main
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
        status = main({argv!r})
    assert status == {status}, status
"""
ENV = ["--agents", "9", "--tasks", "15", "--depots", "3"]


@pytest.mark.parametrize(
    ("code", "expected"),
    [
        ("import nl2ltl", []),
        ("import nl2ltl.cli", []),
        (RUN.format(argv=["--help"], status=0), []),
        (RUN.format(argv=["translate", "Robot 3 must avoid depot 1."], status=2), []),
        (
            RUN.format(
                argv=["translate", *ENV, "--translator", "rules", "Keep R3 out of D1."], status=0
            ),
            ["nl2ltl.translate"],
        ),
        (
            RUN.format(argv=["translate", *ENV, "Keep R3 out of D1."], status=0),
            ["numpy", "safetensors", "nl2ltl.translate", "nl2ltl.model"],
        ),
    ],
    ids=["import nl2ltl", "import nl2ltl.cli", "--help", "usage error", "rules", "default"],
)
def test_a_command_loads_the_heavy_modules_it_needs_and_no_others(code, expected):
    """Importing nl2ltl or its command line, --help and a usage error load none of numpy, torch,
    safetensors, transformers or the translator; the rule baseline loads no numpy."""
    assert _loaded(code) == expected


def test_the_lazy_names_are_the_public_objects_whatever_was_imported_first():
    """`from nl2ltl import translate` is the function even after the module nl2ltl.translate was
    imported on its own (which binds a module of that name on the package)."""
    code = """
        import nl2ltl.translate
        import nl2ltl
        from nl2ltl import Environment, UnknownIdError, translate
        assert callable(translate) and translate.__module__ == "nl2ltl.translate", translate
        assert nl2ltl.translate is translate
        assert Environment.__name__ == "Environment" and issubclass(UnknownIdError, Exception)
        assert set(nl2ltl.__all__) <= set(dir(nl2ltl))
    """
    assert _loaded(code) == ["nl2ltl.translate"]  # and no numpy before a tagger is built
