"""benchmarks/bench_hard.py: its smoke run agrees with ltlf2dfa + MONA on every family, and a
compile that hangs is cut off at the timeout and ends its family."""

from __future__ import annotations

import importlib.util
import json
import shutil
import sys
import time
from pathlib import Path

import pytest

pytest.importorskip("ltlf2dfa.parser.ltlf")
pytestmark = pytest.mark.skipif(shutil.which("mona") is None, reason="MONA is not installed")

_PATH = Path(__file__).resolve().parents[1] / "benchmarks" / "bench_hard.py"


def _load():
    """The script as a module, its folder on the path as when it runs."""
    if str(_PATH.parent) not in sys.path:
        sys.path.insert(0, str(_PATH.parent))
    spec = importlib.util.spec_from_file_location("bench_hard", _PATH)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # its dataclasses look their module up there
    spec.loader.exec_module(module)
    return module


bench = _load()


def test_smoke_run_agrees_with_the_peer_on_every_family(tmp_path: Path, capsys) -> None:
    """``--smoke``: every family at tiny n, in a few seconds; every row compared, and agreeing."""
    out = tmp_path / "rows.json"
    t0 = time.perf_counter()
    code = bench.main(["--smoke", "--json", str(out)])
    elapsed = time.perf_counter() - t0
    printed = capsys.readouterr().out
    payload = json.loads(out.read_text(encoding="utf-8"))
    rows = payload["rows"]
    assert {r["family"] for r in rows} == set(bench.FAMILIES)
    bad = [(r["family"], r["n"], r["ours_status"], r["peer_status"], r["check"]) for r in rows]
    bad = [b for b, r in zip(bad, rows, strict=True) if r["agree"] is not True]
    assert not bad, bad
    assert code == 0
    assert all(r["ours_states"] == r["peer_states"] for r in rows)
    assert all(r["ours_ms"] > 0 and r["mona_ms"] > 0 and r["gen_ms"] > 0 for r in rows)
    assert set(payload["summary"]) == set(bench.FAMILIES)
    assert "gh-r" in printed and "worst ratio" in printed
    assert elapsed < 60, elapsed  # a few seconds on an idle machine


def test_families_are_the_published_shapes() -> None:
    """A few families written out by hand, as printed."""
    make = {name: fam.make for name, fam in bench.FAMILIES.items()}
    assert str(make["gh-r"](2)) == "(G F p1 | F G p2) & (G F p2 | F G p3)"
    assert str(make["ccj-alpha"](2)) == "F (p1 & F p2) & F (q1 & F q2)"
    assert str(make["u-left"](3)) == "(p1 U p2) U p3"
    assert str(make["gf-implies"](2)) == "G F p1 & G F p2 -> G F q1 & G F q2"
    assert make["safety"](1000).size() == 3 * 1000 + 1
    assert bench.FAMILIES["safety"].ns() == [1, 2, 5, 10, 20, 50, 100, 200, 500, 1000]
    assert bench.FAMILIES["u-left"].ns(4) == [2, 3, 4]


def test_a_hanging_compile_is_cut_off_and_ends_its_family(monkeypatch) -> None:
    """Ours killed at ``--timeout``, the row says so, and two in a row end the family."""

    def hang(formula, **kw):
        time.sleep(60)

    monkeypatch.setattr(bench.ltlshield, "compile", hang)  # the forked child inherits it
    args = bench.arg_parser().parse_args(["--timeout", "0.3", "--repeats", "1"])
    from ltlf2dfa import base
    from ltlf2dfa.parser.ltlf import LTLfParser

    t0 = time.perf_counter()
    rows = list(bench.run_families([bench.FAMILIES["and-f"]], LTLfParser(), base, args))
    assert time.perf_counter() - t0 < 20
    assert [(r.n, r.ours_status) for r in rows] == [(1, "timeout"), (2, "timeout")]
    assert rows[0].mona_ms is not None and rows[0].agree is None
    assert "stopped" in bench.format_row(rows[-1])
