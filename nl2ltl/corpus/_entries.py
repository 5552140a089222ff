"""The entries of the corpus grammar: rule idioms, chain idioms and their forms, phrases.

Each is a frozen value read from ``nl2ltl/data/templates.toml`` by
:mod:`nl2ltl.corpus._templates`; the fields are the keys of the file's entries (its header
explains them). :class:`Marked` is what the held-out policy sees of any entry.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

__all__ = [
    "CODE",
    "FULL_LETTERS",
    "LETTERS",
    "STYLES",
    "ChainForm",
    "ChainIdiom",
    "Form",
    "Idiom",
    "Marked",
    "Phrase",
]

STYLES = ("formal", "casual", "urgent", "explanatory", "brief")
#: Each style's letter, as the grammar's ``styles`` strings list them.
CODE = {"formal": "f", "casual": "c", "urgent": "u", "explanatory": "e", "brief": "b"}
#: The letters of every style, and of the styles that write ``full`` templates (not brief).
LETTERS = "".join(CODE[style] for style in STYLES)
FULL_LETTERS = "".join(CODE[style] for style in STYLES if style != "brief")


@dataclass(frozen=True, slots=True)
class Idiom:
    """One way to state a safety or sequential rule; ``marker`` is set iff it is held out."""

    id: str
    full: tuple[str, ...]
    brief: tuple[str, ...] = ()
    styles: str = FULL_LETTERS  # the non-brief styles that may use ``full``
    marker: str | None = None
    reasoned: bool = False  # the template gives its own reason: no explanatory frame

    @property
    def hard_only(self) -> bool:
        """Whether the templates name ids that state no constraint (``{xR}`` ...)."""
        return any("{x" in t for t in (*self.full, *self.brief))


@dataclass(frozen=True, slots=True)
class ChainForm:
    """``prefix c1 mid c2 mid ... last cm suffix``; ``items`` says which tasks carry a noun."""

    prefix: str
    mid: str
    last: str
    suffix: str = ""
    items: str = "first"  # "first": the first (the rest maybe bare), "all": every, "list": plural


@dataclass(frozen=True, slots=True)
class ChainIdiom:
    """One way to state a chain of tasks in execution order."""

    id: str
    full: tuple[ChainForm, ...]
    brief: tuple[ChainForm, ...] = ()
    styles: str = FULL_LETTERS
    marker: str | None = None
    min_len: int = 2
    reasoned: bool = False


@dataclass(frozen=True, slots=True)
class Phrase:
    """A frame, connector, joiner, reason or distractor; ``marker`` is set iff held out.

    Frames and joiners use ``{s}`` (the rule as is), ``{S}`` (capitalised), ``{r}`` (a reason),
    ``{a}`` / ``{b}`` (two rules). Distractors and asides use id slots ({r} robot, {t} / {t2}
    tasks, {d} depot, {p} task or depot) and number slots ({n} reference, {k} quantity, {pct},
    {time}, {cnt_r} / {cnt_t} counts, {c} cargo type); {w} is a number word.
    """

    id: str
    text: str
    styles: str = LETTERS
    marker: str | None = None
    accepts: str = "any"  # frames: "any", "decl" (a statement), "imp" (a command)
    check: str = ""  # distractors: "pair" (r, p not banned), "free" (t, t2 unordered), "idle"


class Marked(Protocol):
    """An entry the held-out policy chooses among: its id and its marker (None: not held out)."""

    @property
    def id(self) -> str: ...

    @property
    def marker(self) -> str | None: ...


#: A noun of ids: (form, word); forms "word" ("robot 3"), "prefix" ("R3"), "hash" ("robot #3"),
#: "no" ("robot no. 3", singular only).
Form = tuple[str, str]
