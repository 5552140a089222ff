"""The atoms that events can carry, and the clause atoms outside them.

A clause that mentions an atom no event ever carries never fires: a labelling function that
writes ``at(lave)`` leaves the rule ``G !at(lava)`` silent while the agent walks into lava. A
:class:`Vocabulary` names the atoms that can occur (patterns allowed: ``visit(*, n7)``,
``done(*)``) so that such atoms are found before the run, with the spelling they were probably
meant to have.

>>> vocab = Vocabulary(["at(lava)", "at(door)", "has(key)"])
>>> vocab.outside("G !at(lave) & F has(key)")
(Atom(name='at', args=('lave',)),)
>>> vocab.close_matches(Atom("at", ("lave",)))
('at(lava)',)
>>> Vocabulary(["visit(*, *)"]).covers(Atom("visit", ("r3", "n12")))
True
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable

from ltlshield.parse import as_formula, parse_atom
from ltlshield.syntax import WILDCARD, Atom, Formula

__all__ = ["Vocabulary", "VocabularyLike"]

VocabularyLike = Iterable[Atom | str]


class Vocabulary:
    """An immutable set of atoms (and patterns of atoms) that events can carry.

    Args:
        atoms: atoms or their texts; an argument ``*`` stands for any value.

    An atom is *covered* when some atom of the vocabulary can be it: the same name and arity,
    and at each argument the same value or a wildcard on either side (the clause pattern
    ``visit(*, n7)`` is covered by ``visit(r1, n7)``).
    """

    __slots__ = ("_atoms", "_by_arg", "_concrete", "_patterns")

    def __init__(self, atoms: VocabularyLike) -> None:
        if isinstance(atoms, str | Atom):
            raise TypeError("a vocabulary is an iterable of atoms; wrap a single atom in a list")
        items = frozenset(a if isinstance(a, Atom) else parse_atom(_text(a)) for a in atoms)
        self._atoms = items
        self._concrete = frozenset(a for a in items if not a.is_pattern)
        self._patterns: dict[tuple[str, int], list[Atom]] = {}
        # concrete atoms by (name, arity, position, value), and by (name, arity, -1, ""): a clause
        # pattern such as visit(*, n7) looks up the atoms that agree on its first concrete argument
        self._by_arg: dict[tuple[str, int, int, str], list[Atom]] = {}
        for a in items:
            if a.is_pattern:
                self._patterns.setdefault((a.name, len(a.args)), []).append(a)
            else:
                for key in _keys(a):
                    self._by_arg.setdefault(key, []).append(a)

    @classmethod
    def of(cls, value: Vocabulary | VocabularyLike) -> Vocabulary:
        """``value`` itself when it is a vocabulary, else the vocabulary of its atoms."""
        return value if isinstance(value, Vocabulary) else cls(value)

    @property
    def atoms(self) -> frozenset[Atom]:
        return self._atoms

    def __len__(self) -> int:
        return len(self._atoms)

    def __repr__(self) -> str:
        shown = ", ".join(sorted(map(str, self._atoms))[:5])
        more = f", ... ({len(self)} atoms)" if len(self) > 5 else ""
        return f"Vocabulary([{shown}{more}])"

    def covers(self, atom: Atom) -> bool:
        """Whether some event carrying only vocabulary atoms can make ``atom`` true."""
        if atom in self._concrete:
            return True
        key = (atom.name, len(atom.args))
        if any(_overlap(atom, p) for p in self._patterns.get(key, ())):
            return True
        if atom.is_pattern:
            first = next((i for i, arg in enumerate(atom.args) if arg != WILDCARD), -1)
            value = "" if first < 0 else atom.args[first]
            candidates = self._by_arg.get((atom.name, len(atom.args), first, value), ())
            return any(_overlap(atom, a) for a in candidates)
        return False

    def outside(self, formula: Formula | str) -> tuple[Atom, ...]:
        """The atoms of ``formula`` that the vocabulary does not cover, sorted by their text."""
        atoms = as_formula(formula).atoms()
        return tuple(sorted((a for a in atoms if not self.covers(a)), key=str))

    def close_matches(self, atom: Atom, *, limit: int = 3) -> tuple[str, ...]:
        """Vocabulary atoms spelt like ``atom`` (for "did you mean ...?"), closest first."""
        names = sorted(map(str, self._atoms))
        return tuple(difflib.get_close_matches(str(atom), names, n=limit, cutoff=0.6))

    def explain(self, atom: Atom) -> str:
        """``atom``, with the vocabulary atoms it was probably meant to be."""
        near = self.close_matches(atom)
        return f"{atom} (did you mean {' or '.join(near)}?)" if near else str(atom)


def _keys(atom: Atom) -> list[tuple[str, int, int, str]]:
    n = len(atom.args)
    return [(atom.name, n, -1, ""), *((atom.name, n, i, arg) for i, arg in enumerate(atom.args))]


def _overlap(a: Atom, b: Atom) -> bool:
    return (a.name, len(a.args)) == (b.name, len(b.args)) and all(
        x == y or WILDCARD in (x, y) for x, y in zip(a.args, b.args, strict=True)
    )


def _text(value: object) -> str:
    if not isinstance(value, str):
        raise TypeError(f"a vocabulary holds atoms or their texts, got {value!r}")
    return value
