"""The templates file of the corpus grammar: its groups, and how the file is read and checked.

``nl2ltl/data/templates.toml`` holds the idioms, frames, joiners, distractors and nouns of
:mod:`nl2ltl.corpus` (its header explains the groups, keys and placeholders);
:func:`load_templates` reads a file into :class:`Templates`, whose entries are the frozen values
of :mod:`nl2ltl.corpus._entries`. A file that does not check raises :class:`TemplateError`,
naming the group and the entry:

>>> text = resources.files("nl2ltl").joinpath("data", "templates.toml").read_text()
>>> parse_templates(text.replace("{R} must never visit {P/or}", "{R} must never visit {Q}"))
Traceback (most recent call last):
...
nl2ltl.corpus._templates.TemplateError: templates.toml: [[safety]] entry 1 ("safety.never"): \
'{R} must never visit {Q}' has an unknown placeholder {Q}; this group's are {R}, {P}, {xR}, \
{xP}, {xT}, {R/or}, {P/or}, {one|many:R}, {one|many:P}

The checks are those the generator relies on: a placeholder is one the group's entries are
filled with, a rule template names every list of its group, a chain form has its three
placeholders in order, a held-out marker is in every template of its entry, an idiom's id is its
own.
"""

from __future__ import annotations

import re
import tomllib
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from types import MappingProxyType
from typing import Any

from nl2ltl.corpus._entries import (
    FULL_LETTERS,
    LETTERS,
    STYLES,
    ChainForm,
    ChainIdiom,
    Idiom,
    Marked,
    Phrase,
)
from nl2ltl.schema import NL2LTLError

__all__ = [
    "TemplateError",
    "Templates",
    "load_templates",
    "parse_templates",
]


class TemplateError(NL2LTLError, ValueError):
    """A templates file that does not check; the message names the group and the entry."""


_Nouns = Mapping[str, tuple[tuple[str, str, float], ...]]


@dataclass(frozen=True, slots=True)
class Templates:
    """Every group of a templates file, checked; one field per group of the file."""

    safety: tuple[Idiom, ...]
    precedence: tuple[Idiom, ...]
    linked: tuple[Idiom, ...]
    chain: tuple[ChainIdiom, ...]
    imperative: frozenset[str]
    frames: Mapping[str, tuple[Phrase, ...]]
    connectors: tuple[Phrase, ...]
    joiners: tuple[Phrase, ...]
    mixers: tuple[Phrase, ...]
    reasons: Mapping[str, tuple[Phrase, ...]]
    greetings: tuple[Phrase, ...]
    signoffs: tuple[Phrase, ...]
    distractors: tuple[Phrase, ...]
    asides_after: tuple[Phrase, ...]
    asides_before: tuple[Phrase, ...]
    end: Mapping[str, str]
    number_ranges: Mapping[str, tuple[int, int]]
    number_words: tuple[str, ...]
    nouns: _Nouns
    brief_nouns: _Nouns
    plurals: Mapping[str, str]

    def entries(self) -> Iterator[Marked]:
        """Every idiom, frame, joiner, connector, distractor and aside (not the reasons)."""
        groups: list[Sequence[Marked]] = [self.safety, self.precedence, self.linked, self.chain]
        groups += self.frames.values()
        groups += [self.connectors, self.joiners, self.mixers, self.greetings, self.signoffs]
        groups += [self.distractors, self.asides_after, self.asides_before]
        for group in groups:
            yield from group


def load_templates(path: str | Path | None = None) -> Templates:
    """The templates of a file, checked; by default the shipped ``nl2ltl/data/templates.toml``.

    Raises:
        TemplateError: the file is not TOML, or a group or an entry does not check.
        OSError: the file cannot be read.
    """
    if path is None:
        shipped = resources.files("nl2ltl").joinpath("data", "templates.toml")
        return parse_templates(shipped.read_text(encoding="utf-8"))
    return parse_templates(Path(path).read_text(encoding="utf-8"), source=Path(path).name)


def parse_templates(text: str, *, source: str = "templates.toml") -> Templates:
    """The templates of a file's text, checked; ``source`` names the file in errors.

    Raises:
        TemplateError: the text is not TOML, or a group or an entry does not check.
    """
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise TemplateError(f"{source}: not TOML: {err}") from err
    return _Reader(source).templates(data)


# --------------------------------------------------------------------------------------------
# What each group may hold
# --------------------------------------------------------------------------------------------

_SLOT = re.compile(r"\{([^{}]*)\}")
#: Rule groups: the lists every template names, and the ids that state no constraint.
_RULES = {
    "safety": (("R", "P"), ("xR", "xP", "xT")),
    "precedence": (("A", "B"), ("xT",)),
    "linked": (("A1", "B1", "A2", "B2"), ()),
}
_RULE_KEYS = ("id", "full", "brief", "styles", "marker", "reasoned")
_PHRASE_KEYS = ("id", "text", "styles", "accepts", "check", "marker")
#: Number placeholders the generator fills itself ([numbers] ranges add theirs), and the ids
#: of distractors.
_NUMBERS = ("time", "w", "cnt_r", "cnt_t")
_IDS = ("r", "t", "t2", "d", "p")
_CHECKS = ("", "pair", "free", "idle")
_Canon = Callable[[str], str]
_CHOICE = re.compile(r"\{[^{}|:]+\|[^{}|:]+:(\w+)\}")


def _choice(slot: str) -> str:
    """``{is|are:R}`` as ``{one|many:R}``: a choice of words is checked by its list alone."""
    return _CHOICE.sub(lambda m: f"{{one|many:{m.group(1)}}}", slot)


@dataclass(frozen=True, slots=True)
class _Kind:
    """What the phrases of a group may hold: placeholders (None: numbers, and with ``ids`` the
    distractors' ids), those a phrase holds once, whether it holds the rule once as ``{s}`` or
    ``{S}``, its first words, ``accepts`` and ``check``."""

    slots: tuple[str, ...] | None = ()
    once: tuple[str, ...] = ()
    rule_once: bool = False
    starts: str = ""
    accepts: tuple[str, ...] = ("any",)
    checks: tuple[str, ...] = ("",)
    ids: bool = False


_PHRASES = {
    "frames": _Kind(("s", "S", "r"), rule_once=True, accepts=("any", "decl", "imp")),
    "connectors": _Kind(),
    "joiners": _Kind(("a", "b"), once=("a", "b"), starts="{a}"),
    "mixers": _Kind(("s", "d"), once=("s", "d"), accepts=("any", "contrast")),
    "reasons": _Kind(None),
    "greetings": _Kind(),
    "signoffs": _Kind(None),
    "distractors": _Kind(None, checks=_CHECKS, ids=True),
    "asides_after": _Kind(None),
    "asides_before": _Kind(None),
}
_NESTED = {"frames": STYLES, "reasons": ("safety", "order")}
_GROUPS = (
    *_RULES,
    "chain",
    "imperative",
    *_PHRASES,
    "end",
    "numbers",
    "nouns",
    "brief_nouns",
    "plurals",
)
_NOUN_KINDS = ("robot", "task", "depot", "node")
_NOUN_FORMS = ("word", "prefix", "hash", "no")


class _Reader:
    """Checks the groups of one file and builds their entries; errors name the file."""

    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, where: str, message: str) -> TemplateError:
        return TemplateError(f"{self.source}: {where}: {message}")

    def templates(self, data: Mapping[str, Any]) -> Templates:
        for name in data:
            if name not in _GROUPS:
                raise self.fail(f"[{name}]", f"unknown group (known: {', '.join(_GROUPS)})")
        for name in _GROUPS:
            if name not in data:
                raise self.fail(f"[{name}]", "missing group: the file must have every group")
        rules = {name: self.idioms(name, data[name]) for name in _RULES}
        numbers = self.table("[numbers]", data["numbers"], ("ranges", "words"), ("ranges", "words"))
        ranges = self.ranges(numbers["ranges"])
        phrases: dict[str, Any] = {}
        for name, kind in _PHRASES.items():
            slots = (*_NUMBERS, *ranges, *(_IDS if kind.ids else ()))
            slots = slots if kind.slots is None else kind.slots
            if name in _NESTED:  # [frames.formal] ...
                parts = self.table(f"[{name}]", data[name], _NESTED[name], _NESTED[name])
                phrases[name] = MappingProxyType(
                    {k: self.phrases(f"[{name}.{k}]", v, kind, slots) for k, v in parts.items()}
                )
            else:
                phrases[name] = self.phrases(f"[{name}]", data[name], kind, slots)
        imperative = self.table("[imperative]", data["imperative"], ("words",), ("words",))
        end = self.table("[end]", data["end"], STYLES, STYLES)
        plurals = self.table("[plurals]", data["plurals"], ())
        templates = Templates(
            safety=rules["safety"],
            precedence=rules["precedence"],
            linked=rules["linked"],
            chain=self.chains("chain", data["chain"]),
            imperative=frozenset(self.strings("[imperative]", "words", imperative["words"])),
            **phrases,
            end=MappingProxyType({k: self.string("[end]", k, end[k]) for k in STYLES}),
            number_ranges=ranges,
            number_words=self.strings("[numbers]", "words", numbers["words"]),
            nouns=self.nouns("[nouns]", data["nouns"]),
            brief_nouns=self.nouns("[brief_nouns]", data["brief_nouns"]),
            plurals=MappingProxyType(
                {k: self.string("[plurals]", k, v) for k, v in plurals.items()}
            ),
        )
        self.unique_ids(templates)
        return templates

    # -- values ------------------------------------------------------------------------------

    def table(
        self, where: str, value: Any, keys: Sequence[str], required: Sequence[str] = ()
    ) -> Mapping[str, Any]:
        """A table with ``required`` keys and no others than ``keys`` (none: any key)."""
        if not isinstance(value, dict):
            raise self.fail(where, f"must be a table, got {value!r}")
        unknown = [k for k in value if keys and k not in keys]
        if unknown:
            raise self.fail(where, f"unknown key {unknown[0]!r} (known: {', '.join(keys)})")
        missing = [k for k in required if k not in value]
        if missing:
            raise self.fail(where, f"missing key {missing[0]!r}")
        return value

    def string(self, where: str, key: str, value: Any) -> str:
        if not isinstance(value, str) or not value:
            raise self.fail(where, f"{key} must be a non-empty string, got {value!r}")
        return value

    def strings(self, where: str, key: str, value: Any) -> tuple[str, ...]:
        if not isinstance(value, list):
            raise self.fail(where, f"{key} must be an array of strings, got {value!r}")
        return tuple(self.string(where, key, v) for v in value)

    def flag(self, where: str, key: str, value: Any) -> bool:
        if not isinstance(value, bool):
            raise self.fail(where, f"{key} must be true or false, got {value!r}")
        return value

    def styles(self, where: str, value: Any, letters: str) -> str:
        text = self.string(where, "styles", value)
        if not set(text) <= set(letters):
            raise self.fail(where, f"styles {text!r} may hold only the letters {letters!r}")
        return text

    def marker(self, where: str, value: Any, texts: Sequence[str]) -> str | None:
        """A held-out marker: lower case, and in every text of its entry."""
        if value is None:
            return None
        marker = self.string(where, "marker", value)
        if marker != marker.casefold():
            raise self.fail(where, f"marker {marker!r} must be lower case (it is matched so)")
        for text in texts:
            if marker not in text.casefold():
                raise self.fail(where, f"marker {marker!r} is not in {text!r}")
        return marker

    def placeholders(
        self, where: str, text: str, known: Sequence[str], canon: _Canon = str
    ) -> list[str]:
        """The placeholders of ``text`` (with braces, by ``canon``), each one of ``known``."""
        found = [m.group(0) for m in _SLOT.finditer(text)]
        for slot in found:
            if canon(slot) not in known:
                raise self.fail(
                    where,
                    f"{text!r} has an unknown placeholder {slot}; "
                    f"this group's are {', '.join(known) or 'none'}",
                )
        rest = _SLOT.sub("", text)
        if "{" in rest or "}" in rest:
            raise self.fail(where, f"{text!r} has a brace that opens or closes no placeholder")
        return [canon(slot) for slot in found]

    # -- rule idioms and chains --------------------------------------------------------------

    def rules(self, group: str, value: Any, keys: Sequence[str]) -> Iterator[tuple[str, Any]]:
        """The ``[[group]]`` entries, each with its name in errors (``[[safety]] entry 3 ...``)."""
        if not isinstance(value, list):
            raise self.fail(f"[[{group}]]", "must be an array of tables ([[...]] entries)")
        for n, entry in enumerate(value, 1):
            where = f"[[{group}]] entry {n}"
            if isinstance(entry, dict) and isinstance(entry.get("id"), str):
                where += f' ("{entry["id"]}")'
            entry = self.table(where, entry, keys, ("id",))
            if not entry.get("full") and not entry.get("brief"):
                raise self.fail(where, "has no template: give full, brief or both")
            yield where, entry

    def idioms(self, group: str, value: Any) -> tuple[Idiom, ...]:
        lists, sides = _RULES[group]
        known = [
            *(f"{{{k}}}" for k in (*lists, *sides)),
            *(f"{{{k}/or}}" for k in lists),
            *(f"{{one|many:{k}}}" for k in lists),
        ]
        out = []
        for where, e in self.rules(group, value, _RULE_KEYS):
            full = self.strings(where, "full", e.get("full", []))
            brief = self.strings(where, "brief", e.get("brief", []))
            for text in (*full, *brief):
                found = self.placeholders(where, text, known, _choice)
                missing = [
                    k for k in lists if f"{{{k}}}" not in found and f"{{{k}/or}}" not in found
                ]
                if missing:
                    raise self.fail(where, f"{text!r} does not name {{{missing[0]}}}")
            out.append(
                Idiom(
                    self.string(where, "id", e["id"]),
                    full,
                    brief,
                    self.styles(where, e.get("styles", FULL_LETTERS), FULL_LETTERS),
                    self.marker(where, e.get("marker"), (*full, *brief)),
                    self.flag(where, "reasoned", e.get("reasoned", False)),
                )
            )
        return tuple(out)

    def chains(self, group: str, value: Any) -> tuple[ChainIdiom, ...]:
        out = []
        for where, e in self.rules(group, value, (*_RULE_KEYS, "items", "min_len")):
            items = e.get("items", "first")
            if items not in ("first", "all", "list"):
                raise self.fail(where, f'items must be "first", "all" or "list", got {items!r}')
            full, brief = (
                tuple(
                    self.chain_form(where, t, items) for t in self.strings(where, k, e.get(k, []))
                )
                for k in ("full", "brief")
            )
            min_len = e.get("min_len", 2)
            if isinstance(min_len, bool) or not isinstance(min_len, int) or min_len < 2:
                raise self.fail(where, f"min_len must be an integer >= 2, got {min_len!r}")
            # what a chain always writes: its first words, last joiner and last words
            written = [f.prefix + f.last + f.suffix for f in (*full, *brief)]
            out.append(
                ChainIdiom(
                    self.string(where, "id", e["id"]),
                    full,
                    brief,
                    self.styles(where, e.get("styles", FULL_LETTERS), FULL_LETTERS),
                    self.marker(where, e.get("marker"), written),
                    min_len,
                    self.flag(where, "reasoned", e.get("reasoned", False)),
                )
            )
        return tuple(out)

    def chain_form(self, where: str, text: str, items: str) -> ChainForm:
        """``"do {first}, then {next}, then {last}"``: ChainForm("do ", ", then ", ", then ")."""
        found = self.placeholders(where, text, ("{first}", "{next}", "{last}"))
        if found != ["{first}", "{next}", "{last}"]:
            raise self.fail(where, f"{text!r} must hold {{first}}, {{next}}, {{last}} in order")
        prefix, rest = text.split("{first}")
        mid, rest = rest.split("{next}")
        last, suffix = rest.split("{last}")
        return ChainForm(prefix, mid, last, suffix, items)

    # -- phrases -----------------------------------------------------------------------------

    def phrases(
        self, where: str, value: Any, kind: _Kind, slots: Sequence[str]
    ) -> tuple[Phrase, ...]:
        """A phrase group: its ``phrases``, and its other keys as their defaults."""
        keys = ("phrases", *(k for k in _PHRASE_KEYS if k != "text"))
        group = self.table(where, value, keys, ("phrases",))
        shared = {k: v for k, v in group.items() if k != "phrases"}
        if not isinstance(group["phrases"], list) or not group["phrases"]:
            raise self.fail(where, "phrases must be a non-empty array")
        known = [f"{{{s}}}" for s in slots]
        out = []
        for n, item in enumerate(group["phrases"], 1):
            fields = {**shared, **(item if isinstance(item, dict) else {"text": item})}
            name = f"{where} phrase {n}"
            if isinstance(fields.get("id"), str):
                name += f' ("{fields["id"]}")'
            self.table(name, fields, _PHRASE_KEYS, ("id", "text"))
            text = self.string(name, "text", fields["text"])
            found = self.placeholders(name, text, known)
            for slot in kind.once:
                if found.count(f"{{{slot}}}") != 1:
                    raise self.fail(name, f"{text!r} must hold {{{slot}}} once")
            if not text.startswith(kind.starts):
                raise self.fail(name, f"{text!r} must start with {kind.starts}")
            if kind.rule_once and found.count("{s}") + found.count("{S}") != 1:
                raise self.fail(name, f"{text!r} must hold the rule once, as {{s}} or {{S}}")
            accepts, check = fields.get("accepts", "any"), fields.get("check", "")
            if accepts not in kind.accepts:
                raise self.fail(name, f"accepts must be one of {kind.accepts}, got {accepts!r}")
            if check not in kind.checks:
                raise self.fail(name, f"check must be one of {kind.checks}, got {check!r}")
            out.append(
                Phrase(
                    self.string(name, "id", fields["id"]),
                    text,
                    self.styles(name, fields.get("styles", LETTERS), LETTERS),
                    self.marker(name, fields.get("marker"), (text,)),
                    accepts,
                    check,
                )
            )
        return tuple(out)

    # -- numbers, nouns, ids -----------------------------------------------------------------

    def ranges(self, value: Any) -> Mapping[str, tuple[int, int]]:
        out = {}
        for name, bounds in self.table("[numbers]", value, ()).items():
            if name in (*_NUMBERS, *_IDS):
                raise self.fail("[numbers]", f"range {name!r} takes a placeholder's name")
            ints = isinstance(bounds, list) and len(bounds) == 2
            ints = ints and all(isinstance(b, int) and not isinstance(b, bool) for b in bounds)
            if not ints or bounds[0] >= bounds[1]:
                raise self.fail(
                    "[numbers]", f"range {name} must be [low, high], integers, low < high"
                )
            out[name] = (bounds[0], bounds[1])
        return MappingProxyType(out)

    def nouns(self, where: str, value: Any) -> _Nouns:
        table = self.table(where, value, _NOUN_KINDS, _NOUN_KINDS)
        out = {}
        for kind in _NOUN_KINDS:
            rows = table[kind]
            if not isinstance(rows, list) or not rows:
                raise self.fail(where, f"{kind} must be a non-empty array of [form, word, weight]")
            for row in rows:
                ok = isinstance(row, list) and len(row) == 3 and row[0] in _NOUN_FORMS
                ok = ok and isinstance(row[1], str) and bool(row[1])
                ok = ok and isinstance(row[2], int | float) and not isinstance(row[2], bool)
                if not ok or row[2] <= 0:
                    raise self.fail(
                        where,
                        f"{kind}: {row!r} must be [form, word, weight], a form one of "
                        f"{', '.join(_NOUN_FORMS)} and a weight > 0",
                    )
            out[kind] = tuple((f, w, x) for f, w, x in rows)
        return MappingProxyType(out)

    def unique_ids(self, templates: Templates) -> None:
        """A rule idiom's id is its own; phrases may share one (and then its marker)."""
        owner: dict[str, Marked] = {}
        for entry in templates.entries():
            first = owner.setdefault(entry.id, entry)
            rules = (Idiom, ChainIdiom)
            if first is not entry and (
                isinstance(entry, rules) or isinstance(first, rules) or first.marker != entry.marker
            ):
                raise self.fail(f"id {entry.id!r}", "is used by two entries; give each its own")
