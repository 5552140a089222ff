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
that reads the line (:attr:`Spec.environment` is an :class:`~ltlshield.Environment`) can refuse
a spec written for other sizes; ``nl2ltl translate`` writes it, and ``robosched run --spec``
checks it.

:func:`read_spec` reads a file (or its text) into a :class:`Spec`; :func:`format_spec` writes one.

>>> spec = read_spec(text="# environment: num_agents=9 num_tasks=15 num_depots=3\\na: G !b")
>>> [(e.name, str(e.formula)) for e in spec], spec.environment.num_nodes
([('a', 'G !b')], 18)
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path

from ltlshield.clauses import Environment
from ltlshield.errors import FormulaSyntaxError, SpecError
from ltlshield.parse import as_formula, parse
from ltlshield.printer import to_string
from ltlshield.syntax import Formula

__all__ = ["Spec", "SpecEntry", "format_spec", "read_spec"]

_LABEL = re.compile(r"\s*([A-Za-z_][A-Za-z0-9_.\-]*)\s*:")
_ENVIRONMENT = re.compile(r"\s*#\s*environment\s*:(.*)\Z")
_SIZE = re.compile(r"([a-z_]+)=(\d+)\Z")


@dataclass(frozen=True, slots=True)
class SpecEntry:
    """One formula of a spec file, with its name and 1-based line number."""

    name: str
    formula: Formula
    line: int


@dataclass(frozen=True, slots=True)
class Spec:
    """A spec file: its entries, in file order, and the environment its ids were written for
    (None without an ``# environment:`` line). Iterating a spec gives its entries, so a spec is
    what :class:`~ltlshield.Shield` and :func:`~ltlshield.check_spec` take."""

    entries: tuple[SpecEntry, ...]
    environment: Environment | None = None

    def __iter__(self) -> Iterator[SpecEntry]:
        return iter(self.entries)

    def __len__(self) -> int:
        return len(self.entries)


def read_spec(
    path: str | Path | None = None, *, text: str | None = None, source: str | None = None
) -> Spec:
    """Read a spec file (UTF-8), or the ``text`` of one.

    Args:
        path: the file; leave it out when giving ``text``.
        text: the spec's text, read from elsewhere (standard input, a string).
        source: the name error messages give the spec; the path by default, else ``<spec>``.

    Raises:
        SpecError: the file cannot be read, a line does not parse (the message has file, line,
            column and a caret), a label is used twice, or the environment line is malformed.
        TypeError: both or neither of ``path`` and ``text`` were given.

    >>> [(e.name, str(e.formula)) for e in read_spec(text="a: G !b\\n\\n# note\\nF c")]
    [('a', 'G !b'), ('line4', 'F c')]
    """
    if (path is None) == (text is None):
        raise TypeError("read_spec takes a path or text=, exactly one of them")
    if path is not None:
        text = _read_text(path)
        source = str(path) if source is None else source
    if not isinstance(text, str):
        raise TypeError(f"text must be a str, got {type(text).__name__}")
    source = "<spec>" if source is None else source
    return Spec(_entries(text, source), _environment(text, source))


#: The sizes of an environment line, in the order it is written.
_SIZES = ("num_agents", "num_tasks", "num_depots")


def _environment_line(environment: Environment) -> str:
    """The comment line that records an environment in a spec file.

    >>> _environment_line(Environment(num_agents=9, num_tasks=15, num_depots=3))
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


def _entries(text: str, source: str) -> tuple[SpecEntry, ...]:
    """The formulas of a spec's text; a line that does not parse or a label used twice is a
    :class:`SpecError`."""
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


def _environment(text: str, source: str) -> Environment | None:
    """The environment a spec's ``# environment:`` line records, or None if it has none; a line
    that lacks a size, has an unknown one or is not ``name=N`` pairs, or two such lines that
    disagree, are a :class:`SpecError` naming the line."""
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


def _read_text(path: str | Path) -> str:
    p = Path(path)
    try:
        return p.read_text(encoding="utf-8")
    except OSError as err:
        raise SpecError(f"cannot read spec file {str(p)!r}: {err.strerror or err}") from None


def format_spec(
    formulas: Iterable[str | Formula | tuple[str, str | Formula]],
    *,
    header: str = "",
    environment: Environment | None = None,
) -> str:
    """The text of a spec file for formulas or ``(name, formula)`` pairs, after the ``header``
    comment and the ``environment`` line, if given; :func:`read_spec` reads it back.

    >>> print(format_spec([("r1", "G !visit(r3,n12)")], environment=Environment(9, 15, 3)), end="")
    # environment: num_agents=9 num_tasks=15 num_depots=3
    r1: G !visit(r3,n12)
    """
    lines = [f"# {h}" if h else "#" for h in header.splitlines()] if header else []
    if environment is not None:
        lines.append(_environment_line(environment))
    for item in formulas:
        if isinstance(item, tuple):
            name, f = item
            lines.append(f"{name}: {to_string(as_formula(f))}")
        else:
            lines.append(to_string(as_formula(item)))
    return "\n".join(lines) + "\n"
