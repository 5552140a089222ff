"""Start-up: the shipped parser table is current and equivalent, and the CLI loads little."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import lark
import pytest
from hypothesis import given, settings
from lark import Lark

from ltlshield.parse import _LARK_OPTIONS, _Build, _parser, grammar_text
from tests.fresh import modules_loaded_by
from tests.strategies import formulas

ROOT = Path(__file__).resolve().parent.parent
TABLE = ROOT / "grammar" / "ltl.lalr"


def _header() -> dict[str, str]:
    return json.loads(TABLE.read_bytes().partition(b"\n")[0])


def test_the_shipped_parser_table_was_made_from_this_grammar():
    """grammar/ltl.lalr records the SHA-256 of grammar/ltl.lark; after editing the grammar, run
    `python grammar/build_parser.py` to remake it."""
    digest = hashlib.sha256(grammar_text().encode("utf-8")).hexdigest()
    assert _header()["grammar_sha256"] == digest, "stale: run python grammar/build_parser.py"


def test_the_table_is_loaded_rather_than_the_grammar_analysed():
    """With the lark the table was made by, the parser comes from the table (no analysis)."""
    if _header()["lark"] != lark.__version__:
        pytest.skip(f"table made by lark {_header()['lark']}, this is {lark.__version__}")
    _parser.cache_clear()
    assert _parser().source_path == "<deserialized>"


_fresh = Lark(grammar_text(), start="start", transformer=_Build(), **_LARK_OPTIONS)


@settings(max_examples=300, deadline=None)
@given(formulas(max_leaves=10))
def test_the_table_parses_as_the_grammar_does(formula):
    """Every printed formula parses to the same formula through the table and the grammar."""
    text = str(formula)
    assert _parser().parse(text) == _fresh.parse(text)


def test_the_command_line_loads_neither_numpy_nor_the_shield():
    """`ltlshield check FORMULA` needs the parser and the compiler, not numpy or the shield."""
    loaded = modules_loaded_by("import ltlshield.cli")
    assert sorted(m for m in ("numpy", "ltlshield.shield", "ltlshield.gym") if m in loaded) == []


def test_importing_the_package_loads_nothing_and_keeps_functions_named_like_modules():
    """`import ltlshield.console` (what nl2ltl's and robosched's CLIs import) loads no other
    module, and `parse`/`classify` stay the functions after their submodules are imported."""
    loaded = modules_loaded_by("import ltlshield.console")
    assert sorted(m for m in loaded if m.startswith(("ltlshield.", "lark", "numpy"))) == [
        "ltlshield.console",
        "ltlshield.lazy",
    ]
    modules_loaded_by(
        """
        import ltlshield.parse, ltlshield.classify
        from ltlshield import parse, classify
        assert (parse.__module__, classify.__module__) == ("ltlshield.parse", "ltlshield.classify")
        assert str(parse("G a")) == "G a"
        """
    )


def test_every_public_name_resolves_to_its_modules_object():
    """Each name of `ltlshield.__all__` is the object of the module that defines it; networkx
    loads only when a cycle is looked for, not with the package or a shield."""
    loaded = modules_loaded_by(
        """
        import importlib
        import ltlshield
        for name in ltlshield.__all__:
            if name != "__version__":
                module = importlib.import_module(ltlshield._MODULE_OF[name])
                assert getattr(ltlshield, name) is getattr(module, name), name
        assert set(ltlshield.__all__) <= set(dir(ltlshield))
        ltlshield.Shield(["G !visit(r3, n12)"]).allows("visit(r3, n12)")
        """
    )
    assert "networkx" not in loaded
