"""Constructions of operator English: each example renders from its grammar template, word
for word, and expand() of its spans is its answer.

Each example is rendered with fixed nouns ("robot", "task", ..., or those given), plural
lists written "tasks 15 and 16"; the answer is expand() of its spans, so the roles (and the
numbers of role none) are checked too. The examples are in ``tests.corpus_examples``.
"""

from __future__ import annotations

import pytest

import nl2ltl.corpus._grammar as grammar
from nl2ltl.corpus import (
    expand,
    groups_from_spans,
)
from nl2ltl.corpus.generate import _text_and_spans
from nl2ltl.corpus.plan import Plan
from nl2ltl.corpus.sentence import RowWriter
from nl2ltl.corpus.wording import capitalise
from tests.corpus_examples import BIG, EXAMPLES


class MiddleRng:
    """Every draw in the middle: lexicon nouns, plural lists without "or", first options."""

    def random(self):
        return 0.5

    def choice(self, seq):
        return seq[0]

    def choices(self, population, weights=None):
        return [population[0]]


_ROLE_OF_SLOT = {"A": "pred", "B": "succ", "R": "robot", "xR": "robot", "xT": "task"}


def slots_of(spec):
    """{"A": [8], "P": [("depot", 2)], "xR": [11], "B2": [41]} -> the slots of _Row._fill."""
    out = {}
    for key, values in spec.items():
        group = -1 if key.startswith("x") else (int(key[1]) - 1 if len(key) == 2 else 0)
        role = _ROLE_OF_SLOT.get(key.rstrip("12"))
        out[key] = ([v if role is None else (role, v) for v in values], group)
    return out


def entry(idiom_id):
    (found,) = {e for e in grammar.entries() if e.id == idiom_id}
    return found


def say(pieces, nouns=()):
    """The text and spans of rule pieces, distractor pieces and literal strings."""
    row = RowWriter(MiddleRng(), BIG, "formal", "hard", "never", Plan(MiddleRng(), BIG))
    row.lexicon.update(dict(nouns))
    segs = []
    for piece in pieces:
        if isinstance(piece, str):
            segs.append(piece)
        elif piece[0] == "rule":  # (kind, idiom id, template, slots[, bare slots])
            _, idiom_id, template, spec, *bare = piece
            assert template in entry(idiom_id).full + entry(idiom_id).brief, template
            segs += row._fill(template, slots_of(spec), *bare)
        elif piece[0] == "chain":  # (kind, idiom id, form, tasks, group)
            _, idiom_id, form, tasks, group = piece
            assert form in entry(idiom_id).full + entry(idiom_id).brief
            segs += row._chain(form, [("chain", t) for t in tasks], group)
        else:  # ("none", distractor text, ids): a sentence of role-"none" ids
            _, text, ids = piece
            assert text in {d.text for d in grammar.DISTRACTORS}, text
            segs += row.numbers(text.removesuffix("."), ids)
    return _text_and_spans(capitalise(segs))


@pytest.mark.parametrize(
    ("text", "pieces", "nouns", "clauses"), EXAMPLES, ids=[e[0] for e in EXAMPLES]
)
def test_constructions_say_what_they_mean(text, pieces, nouns, clauses):
    """Each construction renders as the example, and expand() of its spans is the answer."""
    got, spans = say([*pieces, "."], nouns)
    assert got == text
    assert expand(groups_from_spans(got, spans), BIG) == clauses
    groups = [s["group"] for s in spans if s["role"] != "none"]
    assert groups == sorted(groups), "a group's numbers are contiguous"


def test_a_number_of_role_none_is_not_a_rule_id():
    """In a contrast, the other robot, place or task is role none and in no group."""
    _, spans = say(
        [
            (
                "rule",
                "safety.but_not",
                "{xR} is allowed at {P}, but {R} {is|are:R} not",
                {"xR": [11], "P": [("depot", 2)], "R": [12]},
            )
        ]
    )
    assert [(s["role"], s["group"]) for s in spans] == [("none", -1), ("depot", 0), ("robot", 0)]
