"""AVNR's neighbourhoods (:mod:`robosched.methods.avnr`): relocate, swap, 2-opt, or-opt and
cross-exchange, each one random move of the current routes (:data:`NEIGHBOURHOODS`, in the order
of the roulette wheel).
"""

from __future__ import annotations

import random

from robosched.methods.avnrmodel import Model, Request, Routes

__all__ = ["NEIGHBOURHOODS"]


#: The neighbourhoods, in the order of the roulette wheel.
NEIGHBOURHOODS = ("relocate", "swap", "2-opt", "or-opt", "cross-exchange")


Move = dict[int, list[Request]]


def _robot(routes: Routes, rng: random.Random, focus: int, least: int) -> int:
    """The critical robot (half the time, if its route is long enough) or a random one."""
    if focus >= 0 and len(routes[focus]) >= least and rng.random() < 0.5:
        return focus
    ok = [r for r, route in enumerate(routes) if len(route) >= least]
    return rng.choice(ok) if ok else -1


def _fits(model: Model, r: int, qs: list[Request]) -> bool:
    return all(model.eligible(r, q) for q in qs)


def _relocate(model: Model, routes: Routes, rng: random.Random, focus: int) -> Move | None:
    """Move one request to another position, in its route or another robot's."""
    a = _robot(routes, rng, focus, 1)
    if a < 0:
        return None
    i = rng.randrange(len(routes[a]))
    q = routes[a][i]
    b = rng.choice([r for r in range(model.R) if model.eligible(r, q)])
    rest = routes[a][:i] + routes[a][i + 1 :]
    if b == a:
        j = rng.randrange(len(rest) + 1)
        return None if j == i else {a: [*rest[:j], q, *rest[j:]]}
    j = rng.randrange(len(routes[b]) + 1)
    return {a: rest, b: [*routes[b][:j], q, *routes[b][j:]]}


def _swap(model: Model, routes: Routes, rng: random.Random, focus: int) -> Move | None:
    """Exchange two requests (of one route or of two)."""
    a = _robot(routes, rng, focus, 1)
    if a < 0:
        return None
    i = rng.randrange(len(routes[a]))
    q = routes[a][i]
    others = [r for r in range(model.R) if routes[r] and model.eligible(r, q)]
    b = rng.choice(others)
    j = rng.randrange(len(routes[b]))
    p = routes[b][j]
    if p == q or not model.eligible(a, p):
        return None
    if a == b:
        new = list(routes[a])
        new[i], new[j] = p, q
        return {a: new}
    ra, rb = list(routes[a]), list(routes[b])
    ra[i], rb[j] = p, q
    return {a: ra, b: rb}


def _two_opt(model: Model, routes: Routes, rng: random.Random, focus: int) -> Move | None:
    """Reverse a stretch of one route."""
    a = _robot(routes, rng, focus, 2)
    if a < 0:
        return None
    i, j = sorted(rng.sample(range(len(routes[a])), 2))
    route = routes[a]
    new = route[:i] + route[i : j + 1][::-1] + route[j + 1 :]
    return None if new == route else {a: new}


def _or_opt(model: Model, routes: Routes, rng: random.Random, focus: int) -> Move | None:
    """Move a chain of 2-3 consecutive requests elsewhere, in its route or another robot's."""
    a = _robot(routes, rng, focus, 2)
    if a < 0:
        return None
    n = len(routes[a])
    size = rng.randint(2, min(3, n))
    i = rng.randrange(n - size + 1)
    chain = routes[a][i : i + size]
    rest = routes[a][:i] + routes[a][i + size :]
    b = rng.choice([r for r in range(model.R) if _fits(model, r, chain)])
    if b == a:
        j = rng.randrange(len(rest) + 1)
        return None if j == i else {a: rest[:j] + chain + rest[j:]}
    j = rng.randrange(len(routes[b]) + 1)
    return {a: rest, b: routes[b][:j] + chain + routes[b][j:]}


def _cross(model: Model, routes: Routes, rng: random.Random, focus: int) -> Move | None:
    """Exchange a stretch of 1-3 requests of one route with a stretch of 1-3 of another."""
    a = _robot(routes, rng, focus, 1)
    others = [r for r in range(model.R) if routes[r] and r != a]
    if a < 0 or not others:
        return None
    b = rng.choice(others)
    ra, rb = routes[a], routes[b]
    la, lb = rng.randint(1, min(3, len(ra))), rng.randint(1, min(3, len(rb)))
    i, j = rng.randrange(len(ra) - la + 1), rng.randrange(len(rb) - lb + 1)
    sa, sb = ra[i : i + la], rb[j : j + lb]
    if not (_fits(model, b, sa) and _fits(model, a, sb)):
        return None
    return {a: ra[:i] + sb + ra[i + la :], b: rb[:j] + sa + rb[j + lb :]}


MOVES = (_relocate, _swap, _two_opt, _or_opt, _cross)
