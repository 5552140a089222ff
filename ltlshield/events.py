"""Events and traces.

An *event* is the set of atoms that hold at one step; a *trace* is a non-empty sequence of events.
Functions here accept the forms users write: an :class:`~ltlshield.syntax.Atom`, an atom's text,
an event's text (``"a, visit(r1,n2)"``; ``""`` is the empty event) or an iterable of atoms.
"""

from __future__ import annotations

from collections.abc import Iterable

from ltlshield.errors import FormulaSyntaxError, TraceError
from ltlshield.parse import parse_atom
from ltlshield.syntax import Atom

__all__ = ["Event", "EventLike", "as_event", "parse_event", "parse_trace"]

Event = frozenset[Atom]
EventLike = Atom | str | Iterable[Atom | str]


def _split_top_level(text: str, sep: str) -> list[str]:
    """Split on ``sep`` outside parentheses and double quotes."""
    parts: list[str] = []
    depth = 0
    quoted = False
    start = 0
    i = 0
    while i < len(text):
        ch = text[i]
        if quoted:
            if ch == "\\":
                i += 1
            elif ch == '"':
                quoted = False
        elif ch == '"':
            quoted = True
        elif ch == "(":
            depth += 1
        elif ch == ")":
            depth -= 1
        elif ch == sep and depth == 0:
            parts.append(text[start:i])
            start = i + 1
        i += 1
    parts.append(text[start:])
    return parts


def parse_event(text: str) -> Event:
    """The event written as comma-separated atoms; blank text is the empty event.

    >>> sorted(map(str, parse_event("b, visit(r1, n2)")))
    ['b', 'visit(r1,n2)']
    """
    if not text.strip():
        return frozenset()
    atoms = []
    for part in _split_top_level(text, ","):
        if not part.strip():
            raise TraceError(f"empty atom in event {text!r}: remove the extra ','")
        try:
            atoms.append(parse_atom(part.strip()))
        except FormulaSyntaxError as err:
            raise TraceError(f"bad atom {part.strip()!r} in event {text!r}: {err.reason}") from None
    return frozenset(atoms)


def parse_trace(text: str) -> tuple[Event, ...]:
    """The trace written as events separated by ``;``, e.g. ``"a; a, b; ; c"`` (4 steps)."""
    events = tuple(parse_event(part) for part in _split_top_level(text, ";"))
    return events


def as_event(value: EventLike) -> Event:
    """Normalise any accepted event form to a frozenset of atoms."""
    if isinstance(value, Atom):
        return frozenset((value,))
    if isinstance(value, str):
        return parse_event(value)
    if isinstance(value, frozenset) and all(isinstance(a, Atom) for a in value):
        return value
    try:
        items = list(value)
    except TypeError:
        raise TraceError(
            f"an event is an atom, its text or an iterable of atoms; got {type(value).__name__}"
        ) from None
    out = []
    for item in items:
        if isinstance(item, Atom):
            out.append(item)
        elif isinstance(item, str):
            out.append(parse_atom(item.strip()))
        else:
            raise TraceError(f"an event's elements must be atoms or their text, got {item!r}")
    return frozenset(out)
