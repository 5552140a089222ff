"""Formulas written in random Spot spellings, compiled from their text, against ltlf2dfa + MONA.

The spelling generator is ``tests/spot_spellings.py`` (every operator spelling, unicode,
Wring's ``=0``/``=1``, ``*``/``+``, comments, bounded operators with every separator):
``tests/test_spot_syntax_roundtrip.py`` checks that the text parses to the formula; here that
what the text compiles to is the peer's automaton for the formula, so the syntax and the
compiler are checked end to end.
"""

from __future__ import annotations

import random
import shutil
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import ltlshield
from ltlshield.syntax import Formula
from tests.peer import peer_automaton, peer_names, to_peer
from tests.peer_compare import first_disagreement, letters_of
from tests.spot_spellings import NAMES, render
from tests.strategies import formulas

pytest.importorskip("ltlf2dfa.parser.ltlf")  # peer_parser, from conftest.py
ltlf_base = pytest.importorskip("ltlf2dfa.base")

pytestmark = pytest.mark.skipif(shutil.which("mona") is None, reason="MONA is not installed")


_FORMULAS = st.lists(st.sampled_from(NAMES), min_size=1, max_size=3, unique=True).flatmap(
    lambda names: formulas(tuple(names), max_leaves=7)
)


@settings(max_examples=80, deadline=None)
@given(_FORMULAS, st.randoms(use_true_random=False))
def test_spelled_formulas_compile_to_the_peers_automaton(
    peer_parser: Any, f: Formula, r: random.Random
) -> None:
    text = render(f, r)
    ours = ltlshield.compile(text)
    names = peer_names(ours.atoms)
    peer = peer_automaton(peer_parser, ltlf_base, to_peer(f, names))
    word = first_disagreement(ours, peer, letters_of(ours.atoms, names))
    assert word is None, (text, str(f), word)
