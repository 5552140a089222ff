"""numpy's ``PCG64`` generator and its ``Generator.permutation``, compiled with numba.

The simulator draws the order in which robots ready at the same time decide from a numpy
generator (``default_rng``, a PCG64); the vector env's compiled episodes carry that generator's
state as six words (``state_hi, state_lo, inc_hi, inc_lo, has_uint32, uinteger``, the fields of
``bit_generator.state``) and draw from it here, number for number: PCG64's 128-bit step and its
XSL-RR output, the 32-bit outputs served two from each 64-bit one, numpy's bounded integers by
masked rejection and its Fisher-Yates shuffle.
"""

from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["permutation"]

_M_HI = np.uint64(2549297995355413924)  # PCG64's 128-bit multiplier
_M_LO = np.uint64(4865540595714422341)
_LOW32 = np.uint64(0xFFFFFFFF)
_U32, _U58, _U64, _U63 = np.uint64(32), np.uint64(58), np.uint64(64), np.uint64(63)


@njit(cache=True, error_model="numpy")
def _mulhi(a: np.uint64, b: np.uint64) -> np.uint64:
    """The high 64 bits of the 128-bit product ``a * b``."""
    a_lo, a_hi = a & _LOW32, a >> _U32
    b_lo, b_hi = b & _LOW32, b >> _U32
    p0, p1, p2, p3 = a_lo * b_lo, a_lo * b_hi, a_hi * b_lo, a_hi * b_hi
    mid = (p0 >> _U32) + (p1 & _LOW32) + (p2 & _LOW32)
    return p3 + (p1 >> _U32) + (p2 >> _U32) + (mid >> _U32)


@njit(cache=True, error_model="numpy")
def _next64(st: np.ndarray) -> np.uint64:
    """PCG64's next output: step the 128-bit state, then XSL-RR of it."""
    hi, lo = st[0], st[1]
    new_lo = lo * _M_LO
    new_hi = _mulhi(lo, _M_LO) + lo * _M_HI + hi * _M_LO
    lo2 = new_lo + st[3]
    carry = np.uint64(1) if lo2 < new_lo else np.uint64(0)
    hi2 = new_hi + st[2] + carry
    st[0], st[1] = hi2, lo2
    v = hi2 ^ lo2
    rot = hi2 >> _U58
    return (v >> rot) | (v << ((_U64 - rot) & _U63))


@njit(cache=True, error_model="numpy")
def _next32(st: np.ndarray) -> np.uint64:
    """PCG64's 32-bit output: each 64-bit output serves two, low half first."""
    if st[4]:
        st[4] = np.uint64(0)
        return st[5]
    n = _next64(st)
    st[4] = np.uint64(1)
    st[5] = n >> _U32
    return n & _LOW32


@njit(cache=True, error_model="numpy")
def _interval(st: np.ndarray, most: int) -> np.int64:
    """A uniform integer in ``0..most`` (``most`` < 2**32), by masked rejection."""
    if most == 0:
        return np.int64(0)
    m = np.uint64(most)
    mask = m
    for shift in (1, 2, 4, 8, 16, 32):
        mask |= mask >> np.uint64(shift)
    while True:
        v = _next32(st) & mask
        if v <= m:
            return np.int64(v)


@njit(cache=True, error_model="numpy")
def permutation(st: np.ndarray, n: int, out: np.ndarray) -> None:
    """``out[:n]`` = ``Generator.permutation(n)`` of the generator whose state is ``st``."""
    for i in range(n):
        out[i] = i
    for i in range(n - 1, 0, -1):
        j = _interval(st, i)
        out[i], out[j] = out[j], out[i]
