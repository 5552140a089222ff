"""Tests of the vector env's compiled kernels against the numpy they stand in for."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

pytest.importorskip("numba")

from robosched.env.arrays import _pack
from robosched.env.kernel_obs import _pairwise
from robosched.env.pcg import permutation


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 2**63 - 1), st.lists(st.integers(1, 40), min_size=1, max_size=12))
def test_permutations_are_numpys(seed: int, sizes: list[int]) -> None:
    """A run of ``permutation`` calls on a generator's state gives numpy's
    ``Generator.permutation`` of each size and leaves the generator in numpy's state (the
    robots' order of the simulator, which the compiled episodes must break ties by)."""
    gen = np.random.default_rng(seed)
    words = np.array(_pack(gen.bit_generator.state), dtype=np.uint64)
    out = np.zeros(40, np.int64)
    for n in sizes:
        permutation(words, n, out)
        assert out[:n].tolist() == gen.permutation(n).tolist()
    assert words.tolist() == _pack(gen.bit_generator.state)


@settings(max_examples=80, deadline=None)
@given(st.integers(1, 700), st.integers(0, 2**32 - 1))
def test_pairwise_sums_are_numpys(n: int, seed: int) -> None:
    """The kernel's sum of a contiguous float64 run is numpy's ``sum``, to the bit (numpy adds
    such runs pairwise; the one-type observation's need column depends on it)."""
    a = np.random.default_rng(seed).integers(0, 6, n) * 0.2
    assert _pairwise(a, n) == a.sum()
