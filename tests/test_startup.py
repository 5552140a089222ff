"""Start-up: the shipped parser table is current and equivalent, and the CLI loads little."""

from __future__ import annotations

import hashlib
import json
import subprocess
import sys
from pathlib import Path

import lark
import pytest
from hypothesis import given, settings
from lark import Lark

from ltlshield.parse import _LARK_OPTIONS, _Build, _parser, grammar_text
from tests.strategies import formulas

ROOT = Path(__file__).resolve().parent.parent
TABLE = ROOT / "grammar" / "ltl.lalr"


def _fresh_interpreter(code: str) -> str:
    """What ``code`` prints when run in a new interpreter (nothing imported yet)."""
    return subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    ).stdout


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
    code = (
        "import sys, ltlshield.cli; "
        "heavy = ('numpy', 'ltlshield.shield', 'ltlshield.gym'); "
        "print(sorted(m for m in heavy if m in sys.modules))"
    )
    assert _fresh_interpreter(code).strip() == "[]"


def test_importing_the_package_loads_nothing_and_keeps_functions_named_like_modules():
    """`import ltlshield.console` (what nl2ltl's and robosched's CLIs import) loads no other
    module, and `parse`/`classify` stay the functions after their submodules are imported."""
    code = (
        "import sys, ltlshield.console; "
        "print(sorted(m for m in sys.modules if m.startswith(('ltlshield.', 'lark', 'numpy')))); "
        "import ltlshield.parse, ltlshield.classify; "
        "from ltlshield import parse, classify; "
        "print(parse.__module__, classify.__module__, parse('G a'))"
    )
    assert _fresh_interpreter(code).splitlines() == [
        "['ltlshield.console', 'ltlshield.lazy']",
        "ltlshield.parse ltlshield.classify G a",
    ]
