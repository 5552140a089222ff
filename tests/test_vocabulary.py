"""Clauses that mention atoms no event can carry are found, named and warned about."""

from __future__ import annotations

import warnings

import pytest
from hypothesis import given
from hypothesis import strategies as st

from ltlshield import Atom, Shield, UnknownAtomWarning, Vocabulary
from ltlshield.parse import parse_atom

names = st.sampled_from(["at", "has", "visit"])
values = st.sampled_from(["a", "b", "n1", "n2", "*"])
atoms = st.builds(
    lambda n, args: Atom(n, tuple(args)), names, st.lists(values, min_size=1, max_size=2)
)


def _warnings_of(make) -> list[str]:
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        make()
    return [str(w.message) for w in caught if issubclass(w.category, UnknownAtomWarning)]


def test_a_misspelt_atom_warns_once_per_clause_naming_clause_atom_and_spelling():
    """The lava rule with a vocabulary that has only at(lave) warns, once, with both names."""
    vocab = ["at(lave)", "at(door)", "has(key)"]
    got = _warnings_of(
        lambda: Shield(
            {"no lava": "G !at(lava) & G !at(lava2)", "key": "F has(key)"}, vocabulary=vocab
        )
    )
    assert got == [
        "clause 'no lava' (G !at(lava) & G !at(lava2)) mentions at(lava) (did you mean "
        "at(lave)?), at(lava2) (did you mean at(lave)?), which no event of the vocabulary "
        "carries, so the clause can never fire; fix its spelling, or add the atom to the "
        "vocabulary"
    ]


def test_clauses_inside_the_vocabulary_and_shields_without_one_stay_silent():
    """No vocabulary, or one covering every atom (patterns included), gives no warning."""
    assert _warnings_of(lambda: Shield(["G !at(lava)"])) == []
    assert (
        _warnings_of(
            lambda: Shield(
                ["G !visit(r3, n12)", "!visit(*, n7) W done(t1)"],
                vocabulary=["visit(*, *)", "done(t1)"],
            )
        )
        == []
    )


def test_add_warns_too_and_points_at_the_caller():
    """A clause added later is checked as well; the warning names this file, not the shield's."""
    shield = Shield(vocabulary=["a"])
    with pytest.warns(UnknownAtomWarning, match="clause 'late'") as record:
        shield.add("F b", id="late")
    assert record[0].filename == __file__


@given(atoms, st.lists(atoms, max_size=6))
def test_covers_is_overlap_with_some_vocabulary_atom(atom, vocab):
    """An atom is covered iff some vocabulary atom agrees with it wherever neither is '*'."""
    expected = any(
        a.name == atom.name
        and len(a.args) == len(atom.args)
        and all(x == y or "*" in (x, y) for x, y in zip(a.args, atom.args, strict=True))
        for a in vocab
    )
    assert Vocabulary(vocab).covers(atom) == expected


def test_vocabulary_reads_texts_and_refuses_a_lone_atom():
    """Texts are parsed as atoms (bare ids normalised); a single atom is not an iterable of them."""
    assert Vocabulary(["visit(3, 12)"]).atoms == {parse_atom("visit(r3, n12)")}
    with pytest.raises(TypeError, match="wrap a single atom in a list"):
        Vocabulary("at(lava)")


def test_atoms_seen_are_those_of_the_events_asked_about_or_recorded():
    """atoms_seen() is the union of the events queried and stepped."""
    shield = Shield(["G !a"])
    shield.allows("b, c")
    shield.step("d")
    assert shield.atoms_seen() == {Atom("b"), Atom("c"), Atom("d")}
