"""The hard formula families of ``benchmarks/bench_hard.py``: parameterised formulas from the LTL
literature, bounded deadlines, random formulas with a ``G F`` conjunct, and safety clauses.

Each :class:`Family` makes its formula for a size ``n``; :data:`FAMILIES` names them all
(``python benchmarks/bench_hard.py --list`` prints them with their sizes).
"""

from __future__ import annotations

import random
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from ltlshield.normal import conjunction
from ltlshield.syntax import (
    TRUE,
    And,
    Atom,
    BoundedFinally,
    BoundedGlobally,
    Equiv,
    Finally,
    Formula,
    Globally,
    Implies,
    Next,
    Not,
    Or,
    Release,
    StrongNext,
    Until,
    WeakUntil,
)
from tests.operators import UNARY


def p(i: int) -> Atom:
    return Atom(f"p{i}")


def q(i: int) -> Atom:
    return Atom(f"q{i}")


def disj(fs: Sequence[Formula]) -> Formula:
    return fs[0] if len(fs) == 1 else Or(tuple(fs))


def gf(f: Formula) -> Formula:
    return Globally(Finally(f))


def fg(f: Formula) -> Formula:
    return Finally(Globally(f))


def nexts(f: Formula, k: int, *, strong: bool = False) -> Formula:
    """``X X ... X f`` (``k`` nexts, weak or strong) as a chain of next nodes."""
    for _ in range(k):
        f = StrongNext(f) if strong else Next(f)
    return f


def left_nest(op: Callable[[Formula, Formula], Formula], fs: Sequence[Formula]) -> Formula:
    out = fs[0]
    for f in fs[1:]:
        out = op(out, f)
    return out


def right_nest(op: Callable[[Formula, Formula], Formula], fs: Sequence[Formula]) -> Formula:
    out = fs[-1]
    for f in reversed(fs[:-1]):
        out = op(f, out)
    return out


def ccj_alpha(n: int) -> Formula:
    def chain(x: Callable[[int], Atom]) -> Formula:
        out: Formula = Finally(x(n))
        for i in range(n - 1, 0, -1):
            out = Finally(And((x(i), out)))
        return out

    return And((chain(p), chain(q)))


def ccj_beta(n: int) -> Formula:
    def run(x: Atom) -> Formula:  # x & X!(x & X!(x ...)): x at n steps in a row
        out: Formula = x
        for _ in range(n - 1):
            out = And((x, StrongNext(out)))
        return Finally(out)

    return And((run(Atom("p")), run(Atom("q"))))


def ccj_beta_prime(n: int) -> Formula:
    def run(x: Atom) -> Formula:  # x & X!x & X!X!x & ...
        return Finally(conjunction([nexts(x, k, strong=True) for k in range(n)]))

    return And((run(Atom("p")), run(Atom("q"))))


def gh_q(n: int) -> Formula:
    return conjunction([Or((Finally(p(i)), Globally(p(i + 1)))) for i in range(1, n + 1)])


def gh_r(n: int) -> Formula:
    return conjunction([Or((gf(p(i)), fg(p(i + 1)))) for i in range(1, n + 1)])


def gf_implies(n: int) -> Formula:
    left = conjunction([gf(p(i)) for i in range(1, n + 1)])
    right = conjunction([gf(q(i)) for i in range(1, n + 1)])
    return Implies(left, right)


def gf_equiv(n: int) -> Formula:
    return Equiv(conjunction([gf(p(i)) for i in range(1, n + 1)]), gf(Atom("z")))


def gxf_and(n: int) -> Formula:
    out: Formula = p(n)
    for i in range(n - 1, -1, -1):
        out = And((p(i), Next(Finally(out))))
    return Globally(out)


def fxg_or(n: int) -> Formula:
    out: Formula = p(n)
    for i in range(n - 1, -1, -1):
        out = Or((p(i), StrongNext(Globally(out))))
    return Finally(out)


def tv_uu(n: int) -> Formula:
    out: Formula = Until(p(n - 1), p(n))
    for i in range(n - 2, 0, -1):
        out = Until(p(i), And((p(i + 1), out)))
    return Globally(Implies(p(1), out))


def rv_counter(n: int) -> Formula:
    """An n-bit binary counter with carry (after Rozier and Vardi's counter formulas): ``m``
    marks the first bit of each block of ``n`` steps, ``b`` is the bit (least significant first),
    ``c`` the carry into it; the counter starts at 0 and each block is the previous one plus 1.
    Weak nexts throughout, so every prefix of the counting trace is accepted."""
    m, b, c = Atom("m"), Atom("b"), Atom("c")
    marker = [m, Globally(Implies(m, nexts(m, n)))]
    marker += [Globally(Implies(m, nexts(Not(m), k))) for k in range(1, n)]
    zero = [nexts(Not(b), k) for k in range(n)]
    flip = Or((And((b, Not(c))), And((Not(b), c))))  # b xor c: the bit one block later
    add = [
        Globally(Implies(m, c)),
        Globally(Implies(flip, nexts(b, n))),
        Globally(Implies(Not(flip), nexts(Not(b), n))),
        Globally(Implies(And((b, c)), Next(Or((m, c))))),
        Globally(Implies(Not(And((b, c))), Next(Or((m, Not(c)))))),
    ]
    return conjunction(marker + zero + add)


def nth_last(n: int) -> Formula:
    """``a`` holds exactly n steps before the last: ``F(a & X!^n (!X! true))``. The classic
    exponential DFA (2^n states for both tools: the last n+1 values of ``a`` must be kept)."""
    return Finally(And((Atom("a"), nexts(Not(StrongNext(TRUE)), n, strong=True))))


def x_copy(n: int) -> Formula:
    """Nested nexts over a window of 2n steps, in the spirit of Kupferman and Rosenberg's kr-n:
    after each marker ``s`` the next n values of ``b`` repeat in the n steps after them,
    ``G(s -> AND_i (X^i b <-> X^(n+i) b))``."""
    s, b = Atom("s"), Atom("b")
    same = [Equiv(nexts(b, i), nexts(b, n + i)) for i in range(1, n + 1)]
    return Globally(Implies(s, conjunction(same)))


def deadline(n: int) -> Formula:
    """``G(req -> F[0..n!] ack)``: every request is acknowledged within n steps, before the end."""
    return Globally(Implies(Atom("req"), BoundedFinally(Atom("ack"), 0, n, True)))


def deadline_x(n: int) -> Formula:
    """:func:`deadline` spelled out with strong nexts, ``G(req -> (ack | X!(ack | X!(...))))``,
    as a formula without bounded operators would write it."""
    ack: Formula = Atom("ack")
    out = ack
    for _ in range(n):
        out = Or((ack, StrongNext(out)))
    return Globally(Implies(Atom("req"), out))


def window(n: int) -> Formula:
    """``F[n..n+3] p & G[0..n] q``."""
    return And((BoundedFinally(Atom("p"), n, n + 3), BoundedGlobally(Atom("q"), 0, n)))


def safety(n: int) -> Formula:
    """``G !p1 & ... & G !pn``: n safety clauses, as a shield with n rules would hold them."""
    return conjunction([Globally(Not(p(i))) for i in range(1, n + 1)])


_RANDOM_BINARY: tuple[Callable[[Formula, Formula], Formula], ...] = (
    Implies,
    Until,
    WeakUntil,
    Release,
    lambda x, y: And((x, y)),
    lambda x, y: Or((x, y)),
)


def _random_tree(rng: random.Random, size: int, atoms: Sequence[Atom]) -> Formula:
    if size == 1:
        return rng.choice(atoms)
    if size == 2 or rng.random() < 0.3:
        return rng.choice(UNARY)(_random_tree(rng, size - 1, atoms))
    k = rng.randint(1, size - 2)
    left = _random_tree(rng, k, atoms)
    return rng.choice(_RANDOM_BINARY)(left, _random_tree(rng, size - 1 - k, atoms))


def random_base(n: int) -> Formula:
    """Random formula number n (seeded by n): 12 to 18 nodes over 5 to 7 of p1 .. p7, each atom
    used at least once."""
    rng = random.Random(1000 + n)
    atoms = [p(i) for i in range(1, rng.randint(5, 7) + 1)]
    while True:
        f = _random_tree(rng, rng.randint(12, 18), atoms)
        if f.atoms() == frozenset(atoms):
            return f


def random_gf(n: int) -> Formula:
    """:func:`random_base` with a conjunct over two fresh atoms: ``(F G p10 -> G F p11)`` for
    odd n, ``G F p10 & G F p11`` for even n."""
    extra = Implies(fg(p(10)), gf(p(11))) if n % 2 else And((gf(p(10)), gf(p(11))))
    return And((random_base(n), extra))


Maker = Callable[[int], Formula]


@dataclass(frozen=True)
class Family:
    name: str
    shape: str  # the published form, for --list and the report
    make: Maker
    max_n: int
    start: int = 1
    geometric: bool = False  # n = 1, 2, 5, 10, 20, 50, ... instead of start, start+1, ...
    scaling: bool = True  # whether two failures in a row end the family (not for random ones)
    smoke: tuple[int, ...] = (1, 2)

    def ns(self, max_n: int | None = None) -> list[int]:
        top = self.max_n if max_n is None else max_n
        if not self.geometric:
            return list(range(self.start, top + 1))
        out: list[int] = []
        k = 0
        while True:
            n = (1, 2, 5)[k % 3] * 10 ** (k // 3)
            if n > top:
                return out
            if n >= self.start:
                out.append(n)
            k += 1


def each(op: Callable[[Formula], Formula], join: Callable[[Sequence[Formula]], Formula]) -> Maker:
    """``n -> join(op(p1), ..., op(pn))``."""
    return lambda n: join([op(p(i)) for i in range(1, n + 1)])


def nest(op: Callable[[Formula, Formula], Formula], side: str) -> Maker:
    """``n -> (((p1 op p2) op p3) ... op pn)`` (left) or ``p1 op (p2 op (... op pn))`` (right)."""
    nester = left_nest if side == "left" else right_nest
    return lambda n: nester(op, [p(i) for i in range(1, n + 1)])


_LIST = [
    Family("and-f", "F p1 & F p2 & ... & F pn", each(Finally, conjunction), 12),
    Family("or-g", "G p1 | G p2 | ... | G pn", each(Globally, disj), 12),
    Family("and-gf", "GF p1 & ... & GF pn", each(gf, conjunction), 12),
    Family("or-gf", "GF p1 | ... | GF pn", each(gf, disj), 12),
    Family("and-fg", "FG p1 & ... & FG pn", each(fg, conjunction), 12),
    Family("or-fg", "FG p1 | ... | FG pn", each(fg, disj), 12),
    Family("u-left", "(((p1 U p2) U p3) ... U pn)", nest(Until, "left"), 12, 2, smoke=(2, 3)),
    Family("u-right", "p1 U (p2 U (... U pn))", nest(Until, "right"), 12, 2, smoke=(2, 3)),
    Family("r-left", "(((p1 R p2) R p3) ... R pn)", nest(Release, "left"), 12, 2, smoke=(2, 3)),
    Family("r-right", "p1 R (p2 R (... R pn))", nest(Release, "right"), 12, 2, smoke=(2, 3)),
    Family("ccj-alpha", "F(p1 & F(p2 & ... F pn)) & F(q1 & F(q2 & ... F qn))", ccj_alpha, 10),
    Family("ccj-beta", "F(p & X!(p & X!(p ...))) & F(q & X!(q ...)), n each", ccj_beta, 12),
    Family("ccj-beta-prime", "F(p & X!p & X!X!p ...) & F(q & X!q ...), n each", ccj_beta_prime, 12),
    Family("gh-q", "(F p1 | G p2) & (F p2 | G p3) & ... & (F pn | G p(n+1))", gh_q, 10),
    Family("gh-r", "(GF p1 | FG p2) & (GF p2 | FG p3) & ... & (GF pn | FG p(n+1))", gh_r, 10),
    Family("gf-implies", "(GF p1 & ... & GF pn) -> (GF q1 & ... & GF qn)", gf_implies, 10),
    Family("gf-equiv", "(GF p1 & ... & GF pn) <-> GF z", gf_equiv, 10),
    Family("gxf-and", "G(p0 & X F(p1 & X F(p2 & ... X F pn)))", gxf_and, 10),
    Family("fxg-or", "F(p0 | X! G(p1 | X! G(p2 | ... X! G pn)))", fxg_or, 10),
    Family(
        "tv-uu", "G(p1 -> (p1 U (p2 & (p2 U (... (p(n-1) U pn))))))", tv_uu, 10, 2, smoke=(2, 3)
    ),
    Family("rv-counter", "n-bit counter with carry (m marker, b bit, c carry)", rv_counter, 8),
    Family("nth-last", "F(a & X!^n !X! true): a exactly n steps before the end", nth_last, 10),
    Family("x-copy", "G(s -> AND_i (X^i b <-> X^(n+i) b)), i = 1..n", x_copy, 8),
    Family("deadline", "G(req -> F[0..n!] ack)", deadline, 200, geometric=True),
    Family(
        "deadline-x",
        "G(req -> (ack | X!(ack | X!(... ack)))), n X!",
        deadline_x,
        200,
        geometric=True,
    ),
    Family("window", "F[n..n+3] p & G[0..n] q", window, 200, geometric=True),
    Family("rand", "random formula n: 12-18 nodes, 5-7 atoms", random_base, 12, scaling=False),
    Family(
        "rand-gf",
        "rand n & (FG p10 -> GF p11) (n odd) / GF p10 & GF p11 (even)",
        random_gf,
        12,
        scaling=False,
    ),
    Family("safety", "G !p1 & G !p2 & ... & G !pn", safety, 1000, geometric=True, smoke=(1, 5)),
]
FAMILIES: dict[str, Family] = {f.name: f for f in _LIST}
