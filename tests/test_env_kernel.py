"""Tests of the vector env's compiled kernels against the numpy they stand in for."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

pytest.importorskip("numba")

from robosched.env.arrays import _pack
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


@pytest.mark.parametrize("tier", ["1", "3"])
def test_the_kept_sums_are_the_arrays_sums(tier: str) -> None:
    """The per-type sums the simulator kernel keeps as it changes the needs (the tasks with an
    effective need, the remaining need, the effective need's positive part) are the sums over
    the task arrays after every step, through episodes and auto-resets."""
    from robosched.env import RoboschedVectorEnv

    vec = RoboschedVectorEnv(4, tier=tier, skip_forced=True)
    episodes = vec._episodes
    vec.reset(seed=3)
    rng = np.random.default_rng(0)
    for _ in range(400):
        masks = vec.action_masks()
        vec.step(np.array([rng.choice(np.flatnonzero(m)) for m in masks]))
        eff, rem = episodes.eff, episodes.rem
        assert (episodes.need[:, 0] == (eff > 0).sum(axis=1)).all()
        assert (episodes.need[:, 1] == rem.sum(axis=1)).all()
        assert (episodes.need[:, 2] == np.maximum(eff, 0).sum(axis=1)).all()
    vec.close()
