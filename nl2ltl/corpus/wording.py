"""How a row writes its numbers: ids with their nouns ("robot 3", "R3", "task #4"), lists
("robots 3 and 7"), chains ("T3, then T7"), template slots, and role-"none" numbers in
distractors and asides; and how it chooses among the grammar's options under its held-out
policy.

A rendered text is a list of segments (:data:`Seg`): strings, and the numbers (:class:`Num`)
with the role and group of each, from which the row's spans are read.
"""

from __future__ import annotations

import random
import re
from collections.abc import Collection, Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, TypeVar

from nl2ltl.corpus._entries import CODE, STYLES
from nl2ltl.corpus._grammar import (
    BRIEF_NOUNS,
    IMPERATIVE,
    NOUNS,
    NUMBER_RANGES,
    NUMBER_WORDS,
    ChainForm,
    Form,
    Marked,
    plural,
)
from nl2ltl.schema import Environment
from nl2ltl.tagging import Mention

if TYPE_CHECKING:
    from nl2ltl.corpus.plan import Plan

__all__ = [
    "CODE",
    "SLOT",
    "STYLES",
    "Num",
    "Seg",
    "Wording",
    "capitalise",
    "slot_keys",
    "template_kind",
    "uncapitalise",
]


_M = TypeVar("_M", bound=Marked)


@dataclass(frozen=True, slots=True)
class Num:
    """A number of the text: its digits, role and group (-1 for role "none")."""

    digits: str
    role: str = "none"
    group: int = -1


Seg = str | Num
SLOT = re.compile(r"\{([^{}]+)\}")


def capitalise(segs: list[Seg]) -> list[Seg]:
    """The segments with their first letter upper-cased (none when a number comes first)."""
    for i, seg in enumerate(segs):
        if isinstance(seg, Num):
            return segs
        for j, ch in enumerate(seg):
            if ch.isalpha():
                return [*segs[:i], seg[:j] + ch.upper() + seg[j + 1 :], *segs[i + 1 :]]
    return segs


def uncapitalise(segs: list[Seg]) -> list[Seg]:
    """The segments with a capitalised first word lower-cased ("The shift ..."; not "R3")."""
    if segs and isinstance(segs[0], str):
        word = re.match(r"[A-Z][a-z]+\b", segs[0])
        if word:
            return [segs[0][0].lower() + segs[0][1:], *segs[1:]]
    return segs


def _num(n: int, role: str, group: int) -> Num:
    """A rule number, or a number of role none when ``group`` is -1."""
    return Num(str(n), role if group >= 0 else "none", group)


def slot_keys(template: str) -> list[str]:
    """The list slots of a template in order of first use: ``["B", "A"]``."""
    keys = [m.group(1).partition("/")[0] for m in SLOT.finditer(template) if ":" not in m.group(1)]
    return list(dict.fromkeys(keys))


def template_kind(template: str) -> str:
    """How a template starts: ``"decl"`` (with a slot), ``"imp"`` (an imperative verb) or
    ``"other"``; a frame accepts some kinds only."""
    if template.startswith("{"):
        return "decl"
    return "imp" if template.split(" ", 1)[0] in IMPERATIVE else "other"


_Slots = Mapping[str, tuple[Sequence[Mention], int]]  # slot -> (mentions, group; -1: role none)


class Wording:
    """One row's words: its random stream, environment, style, nouns and held-out policy; the
    choices among the grammar's options, and how ids, lists and template slots are written.
    :class:`nl2ltl.corpus.sentence.RowWriter` builds the row's sentences on it."""

    def __init__(
        self,
        rng: random.Random,
        env: Environment,
        style: str,
        level: str,
        held_out: str,
        plan: Plan,
    ) -> None:
        self.rng = rng
        self.env = env
        self.style = style
        self.code = CODE[style]
        self.level = level
        self.held_out = held_out  # "never" or "require" (at least one held-out choice)
        self.plan = plan
        self.used_held_out = False
        self.idioms: list[str] = []
        self.next_group = 0
        nouns = BRIEF_NOUNS if style == "brief" else NOUNS
        self.nouns = nouns
        self.lexicon: dict[str, Form] = {k: self._draw_form(k) for k in nouns}
        self.lower_prefix = style == "brief" and rng.random() < 0.25
        self.distractors: set[str] = set()  # the distractor phrases used so far

    # -- choices ---------------------------------------------------------------------------

    def _allowed(self, options: Sequence[_M], mode: str = "") -> list[_M]:
        """The options the held-out policy lets a choice use (``mode`` overrides the row's)."""
        mode = mode or ("allow" if self.held_out == "require" else "never")
        if mode == "allow":
            return list(options)
        return [o for o in options if (o.marker is not None) == (mode == "require")]

    def _choose(self, options: Sequence[_M], mode: str = "") -> _M:
        """An option, uniformly, among those the held-out policy allows (not noted yet)."""
        return self.rng.choice(self._allowed(options, mode))

    def _note(self, choice: Marked) -> None:
        if choice.id not in self.idioms:
            self.idioms.append(choice.id)
        self.used_held_out |= choice.marker is not None

    def pick(self, options: Sequence[_M], *, mode: str = "") -> _M:
        """An option, uniformly, among those the held-out policy allows; noted in ``idioms``."""
        choice = self._choose(options, mode)
        self._note(choice)
        return choice

    def _draw_form(self, kind: str) -> Form:
        form, word, _ = self.rng.choices(
            self.nouns[kind], weights=[w for *_, w in self.nouns[kind]]
        )[0]
        return form, word

    def _form(self, kind: str) -> Form:
        if self.rng.random() < 0.15:
            return self._draw_form(kind)
        return self.lexicon[kind]

    # -- numbers and lists -----------------------------------------------------------------

    def _item(self, form: Form, n: int, role: str, group: int) -> list[Seg]:
        kind, word = form
        num = _num(n, role, group)
        if kind == "prefix":
            return [word.lower() if self.lower_prefix else word, num]
        return [word + {"word": " ", "hash": " #", "no": " no. "}[kind], num]

    def _join(self, parts: list[list[Seg]], conj: str) -> list[Seg]:
        if len(parts) == 1:
            return parts[0]
        out: list[Seg] = []
        for part in parts[:-2]:
            out += [*part, ", "]
        oxford = "," if len(parts) > 2 and self.rng.random() < 0.3 else ""
        return [*out, *parts[-2], f"{oxford} {conj} ", *parts[-1]]

    def _list(
        self, mentions: Sequence[Mention], group: int, *, conj: str = "and", bare: bool = False
    ) -> list[Seg]:
        """``robots 3 and 7``, ``R3, R5 and R9``, ``task 13 or depot 2``, bare ``12 and 13``."""
        parts: list[list[Seg]]
        if bare:
            return self._join([[_num(n, role, group)] for role, n in mentions], conj)
        kinds = {_kind_of_role(role) for role, _ in mentions}
        if len(kinds) > 1:
            parts = [self._item(self._form(_kind_of_role(r)), n, r, group) for r, n in mentions]
            return self._join(parts, conj)
        kind = kinds.pop()
        form = self._form(kind)
        if len(mentions) == 1:
            role, n = mentions[0]
            return self._item(form, n, role, group)
        if form[0] == "no":
            form = ("word", form[1])
        nums = [_num(n, role, group) for role, n in mentions]
        if form[0] == "prefix":
            return self._join([self._item(form, n, role, group) for role, n in mentions], conj)
        if form[0] == "hash":
            parts = [["#", num] for num in nums]
        elif self.rng.random() < 0.6:
            parts = [[num] for num in nums]
        else:
            return self._join([self._item(form, n, role, group) for role, n in mentions], conj)
        return [plural(form[1]) + " ", *self._join(parts, conj)]

    def _chain(self, form: ChainForm, mentions: Sequence[Mention], group: int) -> list[Seg]:
        if form.items == "list":
            return [form.prefix, *self._list(mentions, group), form.suffix]
        noun = self._form("task")
        bare = form.items == "first" and noun[0] != "prefix" and self.rng.random() < 0.5
        out: list[Seg] = [form.prefix]
        for i, (role, n) in enumerate(mentions):
            if i:
                out.append(form.last if i == len(mentions) - 1 else form.mid)
            out += [_num(n, role, group)] if bare and i else self._item(noun, n, role, group)
        out.append(form.suffix)
        return out

    def _fill(self, template: str, slots: _Slots, bare: Collection[str] = ()) -> list[Seg]:
        out: list[Seg] = []
        pos = 0
        for m in SLOT.finditer(template):
            out.append(template[pos : m.start()])
            body = m.group(1)
            if ":" in body:
                words, key = body.rsplit(":", 1)
                one, many = words.split("|")
                out.append(one if len(slots[key][0]) == 1 else many)
            else:
                key, _, conj = body.partition("/")
                mentions, group = slots[key]
                use_or = conj == "or" and len(mentions) > 1 and self.rng.random() < 0.45
                out += self._list(mentions, group, conj="or" if use_or else "and", bare=key in bare)
            pos = m.end()
        out.append(template[pos:])
        return [s for s in out if s != ""]

    def numbers(self, text: str, ids: Mapping[str, Mention] | None = None) -> list[Seg]:
        """A distractor, reason or aside with its slots filled by role-"none" numbers."""
        rng, env, ids = self.rng, self.env, ids or {}
        out: list[Seg] = []
        pos = 0
        for m in SLOT.finditer(text):
            out.append(text[pos : m.start()])
            key = m.group(1)
            if key == "time":
                hour, minute = rng.randrange(6, 23), rng.randrange(0, 60, 5)
                out += [Num(f"{hour:02d}"), ":", Num(f"{minute:02d}")]
            elif key == "w":
                out.append(rng.choice(NUMBER_WORDS))
            elif key in ids:
                kind, n = ids[key]
                out += self._item(self._form(kind), n, "none", -1)
            elif key in ("cnt_r", "cnt_t"):  # often the true fleet or task count
                true = env.num_agents if key == "cnt_r" else env.num_tasks
                out.append(Num(str(true if rng.random() < 0.6 else rng.randrange(5, 120))))
            else:
                out.append(Num(str(rng.randrange(*NUMBER_RANGES[key]))))
            pos = m.end()
        out.append(text[pos:])
        return [s for s in out if s != ""]


def _kind_of_role(role: str) -> str:
    """The kind of thing a role's id names: robot, task, depot or node."""
    return {"robot": "robot", "depot": "depot", "node": "node"}.get(role, "task")
