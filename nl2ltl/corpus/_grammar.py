"""The grammar of :mod:`nl2ltl.corpus`: idioms, frames, joiners, distractors and nouns.

The templates are data, in ``nl2ltl/data/templates.toml`` (its header explains the groups, keys
and placeholders; :mod:`nl2ltl.corpus._entries` says what an entry is, and
:mod:`nl2ltl.corpus._templates` how the file is checked). This module reads the shipped file
once, when it is imported (a few milliseconds; only the corpus generator imports it), and gives
each group the name the generator uses.
"""

from __future__ import annotations

from collections.abc import Iterator

from nl2ltl.corpus._entries import ChainForm, ChainIdiom, Form, Idiom, Marked, Phrase
from nl2ltl.corpus._templates import load_templates

__all__ = [
    "ASIDES_AFTER",
    "ASIDES_BEFORE",
    "BRIEF_NOUNS",
    "CHAIN",
    "CONNECTORS",
    "DISTRACTORS",
    "END",
    "FRAMES",
    "GREETINGS",
    "IMPERATIVE",
    "JOINERS",
    "LINKED",
    "MIXERS",
    "NOUNS",
    "NUMBER_RANGES",
    "NUMBER_WORDS",
    "PLURALS",
    "PRECEDENCE",
    "REASONS",
    "SAFETY",
    "SIGNOFFS",
    "ChainForm",
    "ChainIdiom",
    "Form",
    "Idiom",
    "Marked",
    "Phrase",
    "entries",
    "plural",
]

_SHIPPED = load_templates()

SAFETY = _SHIPPED.safety
PRECEDENCE = _SHIPPED.precedence
LINKED = _SHIPPED.linked  # two precedences that share a task, in one sentence
CHAIN = _SHIPPED.chain
IMPERATIVE = _SHIPPED.imperative  # the first words of a template that is a command
FRAMES = _SHIPPED.frames
END = _SHIPPED.end
CONNECTORS = _SHIPPED.connectors
JOINERS = _SHIPPED.joiners
MIXERS = _SHIPPED.mixers
REASONS = _SHIPPED.reasons
GREETINGS = _SHIPPED.greetings
SIGNOFFS = _SHIPPED.signoffs
DISTRACTORS = _SHIPPED.distractors
ASIDES_AFTER = _SHIPPED.asides_after
ASIDES_BEFORE = _SHIPPED.asides_before
NUMBER_RANGES = _SHIPPED.number_ranges
NUMBER_WORDS = _SHIPPED.number_words
NOUNS = _SHIPPED.nouns
BRIEF_NOUNS = _SHIPPED.brief_nouns
PLURALS = _SHIPPED.plurals


def plural(word: str) -> str:
    """The plural of a noun word: ``deliveries``, ``delivery points``, ``robots``."""
    return PLURALS.get(word, word + "s")


def entries() -> Iterator[Marked]:
    """Every idiom, frame, joiner, connector, distractor and aside of the grammar."""
    return _SHIPPED.entries()
