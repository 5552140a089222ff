"""Multi-terminal BDDs: the symbolic transition tables of the compiler and the automata.

A table holds hash-consed nodes. A reference is an ``int``: ``r >= 0`` is an internal node
(``var[r]``, ``lo[r]``, ``hi[r]``), ``r < 0`` is the terminal ``~r``. Structurally equal functions
get the same reference. Every walk here is iterative, so a BDD over thousands of variables (a
conjunction of a thousand clauses) is no deeper for Python than one over three.
"""

from __future__ import annotations

from collections.abc import Sequence

__all__ = ["BDD", "copy", "terminals"]


class BDD:
    """A table of hash-consed multi-terminal BDD nodes."""

    __slots__ = ("_unique", "hi", "lo", "var")

    def __init__(self) -> None:
        self.var: list[int] = []
        self.lo: list[int] = []
        self.hi: list[int] = []
        self._unique: dict[tuple[int, int, int], int] = {}

    def __len__(self) -> int:
        return len(self.var)

    def mk(self, var: int, lo: int, hi: int) -> int:
        """The node testing ``var`` (``lo`` when false, ``hi`` when true), reduced and shared."""
        if lo == hi:
            return lo
        key = (var, lo, hi)
        ref = self._unique.get(key)
        if ref is None:
            ref = len(self.var)
            self.var.append(var)
            self.lo.append(lo)
            self.hi.append(hi)
            self._unique[key] = ref
        return ref

    def relabel(self, root: int, leaf: Sequence[int], memo: dict[int, int]) -> int:
        """The BDD of ``root`` with terminal ``t`` replaced by terminal ``leaf[t]``, in this
        table (``memo`` is shared between calls on the same ``leaf``)."""
        return copy(self, self, root, leaf, memo)


def copy(src: BDD, dst: BDD, root: int, leaf: Sequence[int], memo: dict[int, int]) -> int:
    """``root`` of ``src`` rebuilt in ``dst``, with terminal ``t`` replaced by ``leaf[t]``."""
    if root < 0:
        return ~leaf[~root]
    got = memo.get(root)
    if got is not None:
        return got
    var, lo, hi, mk = src.var, src.lo, src.hi, dst.mk
    stack = [root]
    while stack:
        r = stack[-1]
        rl, rh = lo[r], hi[r]
        nl: int | None
        nh: int | None
        if rl < 0:
            nl = ~leaf[~rl]
        else:
            nl = memo.get(rl)
            if nl is None:
                stack.append(rl)
                continue
        if rh < 0:
            nh = ~leaf[~rh]
        else:
            nh = memo.get(rh)
            if nh is None:
                stack.append(rh)
                continue
        memo[r] = mk(var[r], nl, nh)
        stack.pop()
    return memo[root]


def terminals(bdd: BDD, root: int) -> list[int]:
    """The terminals reachable from ``root`` (a state's successors), sorted."""
    seen: set[int] = set()
    out: list[int] = []
    stack = [root]
    while stack:
        r = stack.pop()
        if r in seen:
            continue
        seen.add(r)
        if r < 0:
            out.append(~r)
        else:
            stack.append(bdd.hi[r])
            stack.append(bdd.lo[r])
    return sorted(out)
