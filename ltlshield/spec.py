"""Spec files: one formula per line, ``#`` comments, an optional ``name:`` label.

::

    # rules for the night shift
    no_r3_at_12: G !visit(r3, n12)
    !done(t5) U done(t4)        # task 4 before task 5

An entry without a label is named ``line<N>``.

A spec may say which environment its ids were written for, in a comment line::

    # environment: num_agents=9 num_tasks=15 num_depots=3

Node ids depend on it (depot ``d`` is node ``d``, task ``t`` is node ``num_depots + t``), so
the same file names other places in an environment with another number of depots. A scheduler
that reads the line (:func:`spec_environment` gives an :class:`~ltlshield.Environment`) can
refuse a spec written for other sizes; ``nl2ltl translate`` writes it, and ``robosched run
--spec`` checks it.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from ltlshield.clauses import Environment
from ltlshield.errors import FormulaSyntaxError, SpecError
from ltlshield.parse import as_formula, parse
from ltlshield.printer import to_string
from ltlshield.syntax import Formula

__all__ = [
    "SpecEntry",
    "environment_line",
    "format_spec",
    "load_spec",
    "load_spec_environment",
    "parse_spec",
    "read_spec_text",
    "spec_environment",
]

_LABEL = re.compile(r"\s*([A-Za-z_][A-Za-z0-9_.\-]*)\s*:")
_ENVIRONMENT = re.compile(r"\s*#\s*environment\s*:(.*)\Z")
_SIZE = re.compile(r"([a-z_]+)=(\d+)\Z")


@dataclass(frozen=True, slots=True)
class SpecEntry:
    """One formula of a spec file, with its name and 1-based line number."""

    name: str
    formula: Formula
    line: int


#: The sizes of an environment line, in the order it is written.
_SIZES = ("num_agents", "num_tasks", "num_depots")


def environment_line(environment: Environment) -> str:
    """The comment line that records an environment in a spec file.

    >>> environment_line(Environment(num_agents=9, num_tasks=15, num_depots=3))
    '# environment: num_agents=9 num_tasks=15 num_depots=3'
    """
    sizes = " ".join(f"{name}={getattr(environment, name)}" for name in _SIZES)
    return f"# environment: {sizes}"


def _strip_comment(line: str) -> str:
    quoted = False
    i = 0
    while i < len(line):
        ch = line[i]
        if quoted and ch == "\\":
            i += 2
            continue
        if ch == '"':
            quoted = not quoted
        elif ch == "#" and not quoted:
            return line[:i]
        i += 1
    return line


def parse_spec(text: str, *, source: str = "<spec>") -> tuple[SpecEntry, ...]:
    """Parse the text of a spec file.

    Raises:
        SpecError: a line does not parse (the message has file, line, column and a caret) or a
            label is used twice.

    >>> [(e.name, str(e.formula)) for e in parse_spec("a: G !b\\n\\n# note\\nF c")]
    [('a', 'G !b'), ('line4', 'F c')]
    """
    entries: list[SpecEntry] = []
    names: dict[str, int] = {}
    for lineno, raw in enumerate(text.splitlines(), start=1):
        body = _strip_comment(raw)
        if not body.strip():
            continue
        name = f"line{lineno}"
        offset = 0
        m = _LABEL.match(body)
        if m:
            name = m.group(1)
            offset = m.end()
            body = " " * offset + body[offset:]  # keep columns of the original line
        if name in names:
            raise SpecError(
                f"{source}:{lineno}: the name {name!r} is already used on line {names[name]}"
            )
        try:
            formula = parse(body)
        except FormulaSyntaxError as err:
            raise SpecError(
                f"{source}:{lineno}:{err.column}: {err.reason}\n{err.excerpt()}"
            ) from None
        names[name] = lineno
        entries.append(SpecEntry(name, formula, lineno))
    return tuple(entries)


def spec_environment(text: str, *, source: str = "<spec>") -> Environment | None:
    """The environment a spec's ``# environment:`` line records, or None if it has none.

    Raises:
        SpecError: the line lacks a size, has an unknown one or is not ``name=N`` pairs, or two
            such lines disagree (the message names the line).

    >>> spec_environment("# environment: num_agents=9 num_tasks=15 num_depots=3\\nG !b")
    Environment(num_agents=9, num_tasks=15, num_depots=3)
    """
    found: tuple[Environment, int] | None = None
    for lineno, raw in enumerate(text.splitlines(), start=1):
        m = _ENVIRONMENT.match(raw)
        if not m:
            continue
        where = f"{source}:{lineno}"
        sizes: dict[str, int] = {}
        for pair in m.group(1).split():
            got = _SIZE.match(pair)
            if not got or got.group(1) not in _SIZES:
                raise SpecError(
                    f"{where}: {pair!r} is not a size of the environment line: write "
                    + " ".join(f"{name}=N" for name in _SIZES)
                )
            sizes[got.group(1)] = int(got.group(2))
        missing = [name for name in _SIZES if name not in sizes]
        if missing:
            raise SpecError(f"{where}: the environment line lacks {', '.join(missing)}")
        try:
            env = Environment(**sizes)
        except ValueError as err:
            raise SpecError(f"{where}: {err}") from None
        if found is not None and found[0] != env:
            raise SpecError(f"{where}: a second environment line disagrees with line {found[1]}")
        found = found or (env, lineno)
    return None if found is None else found[0]


def read_spec_text(path: str | Path) -> str:
    """The text of a spec file (UTF-8), for :func:`parse_spec` and :func:`spec_environment`
    from one reading; a file that cannot be read is a :class:`SpecError`."""
    p = Path(path)
    try:
        return p.read_text(encoding="utf-8")
    except OSError as err:
        raise SpecError(f"cannot read spec file {str(p)!r}: {err.strerror or err}") from None


def load_spec(path: str | Path) -> tuple[SpecEntry, ...]:
    """Read and parse a spec file (UTF-8)."""
    return parse_spec(read_spec_text(path), source=str(path))


def load_spec_environment(path: str | Path) -> Environment | None:
    """Read a spec file's environment line (:func:`spec_environment`)."""
    return spec_environment(read_spec_text(path), source=str(path))


def format_spec(
    formulas: Iterable[str | Formula | tuple[str, str | Formula]],
    *,
    header: str = "",
    environment: Environment | None = None,
) -> str:
    """The text of a spec file for formulas or ``(name, formula)`` pairs, after the ``header``
    comment and the ``environment`` line, if given."""
    lines = [f"# {h}" if h else "#" for h in header.splitlines()] if header else []
    if environment is not None:
        lines.append(environment_line(environment))
    for item in formulas:
        if isinstance(item, tuple):
            name, f = item
            lines.append(f"{name}: {to_string(as_formula(f))}")
        else:
            lines.append(to_string(as_formula(item)))
    return "\n".join(lines) + "\n"
