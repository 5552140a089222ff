"""The per-dimension masks of actions made of several choices: every combination they keep is
allowed, they keep one whenever one is allowed, and no dropped value could be put back."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from ltlshield.box import safe_box

shapes = st.lists(st.integers(1, 4), min_size=1, max_size=3).map(tuple)
allowed_sets = shapes.flatmap(lambda s: arrays(bool, s))


@settings(max_examples=300, deadline=None)
@given(allowed_sets)
def test_the_box_is_safe_nonempty_and_maximal(allowed: np.ndarray) -> None:
    keep = safe_box(allowed)
    assert [len(k) for k in keep] == list(allowed.shape)
    inside = list(itertools.product(*(np.flatnonzero(k).tolist() for k in keep)))
    assert all(allowed[c] for c in inside)  # safe: every kept combination is allowed
    assert bool(inside) == bool(allowed.any())  # something kept iff something allowed
    if inside:
        for d, k in enumerate(keep):  # maximal: no value can be added back
            for v in np.flatnonzero(~k).tolist():
                wider = [x.copy() for x in keep]
                wider[d][v] = True
                assert not allowed[np.ix_(*wider)].all()


def test_a_full_set_keeps_everything_and_an_empty_one_nothing() -> None:
    assert all(k.all() for k in safe_box(np.ones((2, 3), bool)))
    assert not any(k.any() for k in safe_box(np.zeros((2, 3), bool)))


def test_an_empty_axis_is_refused() -> None:
    with pytest.raises(ValueError, match="at least one value per axis"):
        safe_box(np.zeros((2, 0), bool))
