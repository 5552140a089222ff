"""The wheel carries the grammar and the translator: build, install in a fresh venv, use it."""

from __future__ import annotations

import site
import subprocess
import sys
import sysconfig
import venv
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("dist")
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "build",
            "--wheel",
            "--no-isolation",
            "--outdir",
            str(out),
            str(ROOT),
        ],
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    (whl,) = out.glob("ltlshield-*.whl")
    return whl


def test_wheel_contains_the_grammar_and_the_console_scripts(wheel):
    """ltl.lark is inside the wheel, next to the package, and the three scripts are declared."""
    with zipfile.ZipFile(wheel) as zf:
        names = zf.namelist()
        assert "ltlshield/_grammar/ltl.lark" in names
        assert "ltlshield/_grammar/ltl.lalr" in names
        assert "nl2ltl/data/templates.toml" in names  # the corpus generator's templates
        entry = next(n for n in names if n.endswith("entry_points.txt"))
        scripts = zf.read(entry).decode()
    for script in ("ltlshield = ltlshield.cli:main", "nl2ltl = ", "robosched = "):
        assert script in scripts
    for sub in ("corpus", "training", "llm"):  # nl2ltl's subpackages, and its data
        assert f"nl2ltl/{sub}/__init__.py" in names
    assert {"nl2ltl/weights/tagger.safetensors", "nl2ltl/data/vectors.safetensors"} <= set(names)
    packaged = zipfile.ZipFile(wheel).read("ltlshield/_grammar/ltl.lark").decode()
    assert packaged == (ROOT / "grammar" / "ltl.lark").read_text()


def test_installed_wheel_parses_a_formula(wheel, tmp_path):
    """In a fresh venv with only the wheel installed, the grammar and the translator weights load
    from the package, and the three commands run."""
    env_dir = tmp_path / "venv"
    venv.create(env_dir, with_pip=True)
    py = env_dir / "bin" / "python"
    # The running interpreter's packages provide lark and numpy (no network needed), whether it
    # is a system Python or itself a venv: its site directories go on the new venv's path as
    # plain entries, after the venv's own, so the wheel comes first and the outer .pth files
    # (an editable install of this checkout) are not read.
    own = subprocess.run(
        [str(py), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
        capture_output=True,
        text=True,
        check=True,
    ).stdout.strip()
    outer = dict.fromkeys(
        [
            *site.getsitepackages(),
            sysconfig.get_paths()["purelib"],
            sysconfig.get_paths()["platlib"],
        ]
    )
    (Path(own) / "outer-site.pth").write_text("".join(f"{d}\n" for d in outer))
    subprocess.run(
        [
            str(py),
            "-m",
            "pip",
            "install",
            "-q",
            "--no-deps",
            "--no-index",
            "--force-reinstall",
            str(wheel),
        ],
        check=True,
        capture_output=True,
    )
    code = (
        "import ltlshield, sys; "
        "assert ltlshield.__file__.startswith(sys.prefix), ltlshield.__file__; "
        "from importlib import resources; "
        "assert resources.files('ltlshield').joinpath('_grammar', 'ltl.lark').is_file(); "
        "from ltlshield.parse import _parser; "
        "assert _parser().source_path == '<deserialized>', 'the shipped table was not used'; "
        "print(ltlshield.compile('G !visit(r3, n12)').num_states)"
    )
    proc = subprocess.run(
        [str(py), "-c", code], capture_output=True, text=True, cwd=tmp_path, check=False
    )
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "3"
    cli = subprocess.run(
        [str(env_dir / "bin" / "ltlshield"), "check", "G !visit(r3,n12)", "--json"],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        check=False,
    )
    assert cli.returncode == 0 and '"states": 3' in cli.stdout
    # the translator's weights ship inside the package and load from the installed wheel
    nl = subprocess.run(
        [
            str(env_dir / "bin" / "nl2ltl"),
            "translate",
            "--agents", "12", "--tasks", "30", "--depots", "4", "--json",
            "Robot 3 must never enter task 5.",
        ],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        check=False,
    )  # fmt: skip
    assert nl.returncode == 0, nl.stderr
    assert '"node_id": 9' in nl.stdout
    rs = subprocess.run(
        [str(env_dir / "bin" / "robosched"), "run", "--tier", "1", "--instances", "1", "--quiet"],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        check=False,
    )
    assert rs.returncode == 0 and "greedy" in rs.stdout, rs.stderr
    # the corpus generator reads its templates from the installed package
    corpus = subprocess.run(
        [
            *(str(py), "-m", "nl2ltl.corpus", "--out", str(tmp_path / "corpus")),
            *("--train", "2", "--simple", "2", "--hard", "2"),
        ],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        check=False,
    )
    assert corpus.returncode == 0, corpus.stderr
    assert len((tmp_path / "corpus" / "hard.jsonl").read_text().splitlines()) == 2
