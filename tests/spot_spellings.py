"""Random Spot spellings of a formula: ``render`` writes it with random operator spellings
(unicode, Wring, ``*``/``+``), comments, odd whitespace, redundant parentheses and every
bracket separator; ``NAMES`` are atom names that are awkward for Spot's lexer. Shared by the
syntax round-trip tests and the peer tests of the compiler."""

from __future__ import annotations

import random
import re

from ltlshield.syntax import (
    And,
    Atom,
    Binary,
    BoundedFinally,
    BoundedGlobally,
    Const,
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
    StrongRelease,
    Until,
    WeakUntil,
    Xor,
)

__all__ = ["NAMES", "render"]

_IMPL, _OR, _XOR, _AND, _TEMPORAL, _UNARY, _ATOM = range(7)
_WORD = re.compile(r"[A-Za-z0-9_.]")

SPELLINGS: dict[type, list[str]] = {
    Not: ["!", "~", "\u00ac"],
    Next: ["X", "()", "\u25cb", "\u25ef"],
    StrongNext: ["X[!]", "X [!]", "X[ !]", "X\n[!]", "\u24cd"],
    Finally: ["F", "<>", "\u25c7", "\u22c4", "\u2662"],
    Globally: ["G", "[]", "\u25a1", "\u2b1c", "\u25fb"],
    And: ["&", "&&", "/\\", "*", "\u2227", "\u2229"],
    Or: ["|", "||", "\\/", "+", "\u2228", "\u222a"],
    Xor: ["xor", "^", "\u2295"],
    Implies: ["->", "-->", "=>", "\u2192", "\u27f6", "\u21d2", "\u27f9"],
    Equiv: ["<->", "<-->", "<=>", "\u2194", "\u21d4"],
    Until: ["U"],
    WeakUntil: ["W"],
    Release: ["R", "V"],
    StrongRelease: ["M"],
}
_LEVEL = {Implies: _IMPL, Equiv: _IMPL, Xor: _XOR, Until: _TEMPORAL, WeakUntil: _TEMPORAL}
_LEVEL |= {Release: _TEMPORAL, StrongRelease: _TEMPORAL}
CONSTANTS = {True: ["true", "TRUE", "True", "tRuE", "1"], False: ["false", "FALSE", "FaLsE", "0"]}
SEPARATORS = ["..", ":", ",", "to", " to "]
UNBOUNDED = ["", "$", "inf", " $ ", " inf"]
BLANKS = [" ", "  ", "\t", "\n", "\r\n", " \r "]
COMMENTS = [
    "/* c */",
    "/* a /* nested */ comment */",
    '/*\n two lines -> ( [*] "\n*/',
    "/* / and * alone, *) (/ */",
]
NAMES = (
    "a",
    "b",
    "Abc",
    "P_0",
    "a.b",
    ".x",
    "X1",
    "F0",
    "G1z",
    "Ua",
    "trueish",
    "xorx",
    "to",
    "F",
    "TRUE",
    "U",
    "a b",
    "a/*b",
    'q"x',
)


def _blank(r: random.Random, needed: bool = False) -> str:
    """Whitespace, comments or nothing (something when ``needed``)."""
    roll = r.random()
    if roll < 0.45 and not needed:
        return ""
    if roll < 0.8:
        return r.choice(BLANKS)
    return r.choice(["", " "]) + r.choice(COMMENTS) + r.choice(["", " ", "\n"])


def _join(r: random.Random, *parts: str) -> str:
    """The parts with random blanks between them; a blank where two words would touch."""
    out = parts[0]
    for part in parts[1:]:
        touching = bool(out) and bool(part) and _WORD.match(out[-1]) and _WORD.match(part[0])
        out += _blank(r, needed=bool(touching)) + part
    return out


def _atom(f: Atom, r: random.Random) -> str:
    if f.args:
        args = [part for arg in f.args for part in (",", arg)][1:]
        return _join(r, f.name, "(", *args, ")")
    if not f.needs_quotes and r.random() < 0.7:
        return f.name
    return '"' + f.name.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _bracket(r: random.Random, lo: int, hi: int | None, strong: bool, letter: str) -> str:
    """The bracket of a bounded operator: the letter, optional plain whitespace (no comment may
    come between the letter and '['), then the bounds with anything between them."""
    gap = r.choice(["", "", " ", "\n", "\t "])
    if letter == "X":
        body = [str(lo)]
    else:
        first, second = (hi, lo) if hi is not None and hi > lo and r.random() < 0.2 else (lo, hi)
        last = r.choice(UNBOUNDED) if second is None else str(second)
        body = [str(first), r.choice(SEPARATORS), last]
    close = "!]" if strong else "]"
    return letter + gap + _join(r, "[", *[x for x in body if x], close)


def _render(f: Formula, r: random.Random) -> tuple[str, int]:
    """(text, binding level) of ``f`` in a random Spot spelling."""
    text, level = _spell(f, r)
    if r.random() < 0.12:  # redundant parentheses
        return _join(r, "(", text, ")"), _ATOM
    return text, level


def _operand(f: Formula, r: random.Random, need: int) -> str:
    text, level = _render(f, r)
    return text if level >= need else _join(r, "(", text, ")")


def _spell(f: Formula, r: random.Random) -> tuple[str, int]:
    if isinstance(f, Const):
        return r.choice(CONSTANTS[f.value]), _ATOM
    if isinstance(f, Atom):
        text = _atom(f, r)
        if r.random() < 0.15:
            text = _join(r, text, "=1")  # Wring: p=1 is p
        return text, _ATOM
    if isinstance(f, Not) and isinstance(f.arg, Atom) and r.random() < 0.4:
        return _join(r, _atom(f.arg, r), r.choice(["=0", "\u0305", "\u0304"])), _ATOM
    if (
        isinstance(f, Next | Finally | Globally)
        and isinstance(f.arg, Globally)
        and r.random() < 0.3
    ):
        # X[] f is X G f, F[] f is F G f, G[] f is G G f
        letter = {Next: "X", Finally: "F", Globally: "G"}[type(f)] + r.choice(["", " "])
        return _join(r, letter + "[]", _operand(f.arg.arg, r, _UNARY)), _UNARY
    if isinstance(f, Not | Next | StrongNext | Finally | Globally):
        return _join(r, r.choice(SPELLINGS[type(f)]), _operand(f.arg, r, _UNARY)), _UNARY
    if isinstance(f, BoundedFinally | BoundedGlobally):
        letter = "G" if isinstance(f, BoundedGlobally) else "F"
        if letter == "F" and f.lo == f.hi and r.random() < 0.6:
            letter = "X"
        opener = _bracket(r, f.lo, f.hi, f.strong, letter)
        return _join(r, opener, _operand(f.arg, r, _UNARY)), _UNARY
    if isinstance(f, And | Or):
        level = _AND if isinstance(f, And) else _OR
        parts = []
        for i, arg in enumerate(f.args):
            if i:
                parts.append(r.choice(SPELLINGS[type(f)]))
            if type(arg) is type(f):  # a nested And in an And keeps its parentheses
                parts.append(_join(r, "(", _render(arg, r)[0], ")"))
            else:
                parts.append(_operand(arg, r, level + 1))
        return _join(r, *parts), level
    if isinstance(f, Binary):
        level = _LEVEL[type(f)]
        if level == _XOR:  # left-associative
            left, right = _operand(f.left, r, level), _operand(f.right, r, level + 1)
        else:  # right-associative
            left, right = _operand(f.left, r, level + 1), _operand(f.right, r, level)
        return _join(r, left, r.choice(SPELLINGS[type(f)]), right), level
    raise TypeError(f)


def render(f: Formula, r: random.Random) -> str:
    return _join(r, "", _render(f, r)[0], "")
