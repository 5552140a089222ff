"""Spec files: one formula per line, ``#`` comments, an optional ``name:`` label.

::

    # rules for the night shift
    no_r3_at_12: G !visit(r3, n12)
    !done(t5) U done(t4)        # task 4 before task 5

An entry without a label is named ``line<N>``.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from ltlshield.errors import FormulaSyntaxError, SpecError
from ltlshield.parse import as_formula, parse
from ltlshield.printer import to_string
from ltlshield.syntax import Formula

__all__ = ["SpecEntry", "format_spec", "load_spec", "parse_spec"]

_LABEL = re.compile(r"\s*([A-Za-z_][A-Za-z0-9_.\-]*)\s*:")


@dataclass(frozen=True, slots=True)
class SpecEntry:
    """One formula of a spec file, with its name and 1-based line number."""

    name: str
    formula: Formula
    line: int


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


def load_spec(path: str | Path) -> tuple[SpecEntry, ...]:
    """Read and parse a spec file (UTF-8)."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except OSError as err:
        raise SpecError(f"cannot read spec file {str(p)!r}: {err.strerror or err}") from None
    return parse_spec(text, source=str(p))


def format_spec(
    formulas: Iterable[str | Formula | tuple[str, str | Formula]], *, header: str = ""
) -> str:
    """The text of a spec file for formulas or ``(name, formula)`` pairs."""
    lines = [f"# {h}" if h else "#" for h in header.splitlines()] if header else []
    for item in formulas:
        if isinstance(item, tuple):
            name, f = item
            lines.append(f"{name}: {to_string(as_formula(f))}")
        else:
            lines.append(to_string(as_formula(item)))
    return "\n".join(lines) + "\n"
