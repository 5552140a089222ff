"""The mission-rule corpus: clause sets rendered into English by a domain grammar (no LLM).

Every row is a pure function of ``(seed, split, index)``. A row is drawn in three steps:

1. an environment in the paper's Table I ranges (3-6 depots, 15-100 tasks, 3-6 species of 3-6
   robots each);
2. rule statements ("groups"): a *safety* group (robots R, forbidden places P), a *sequential*
   group (tasks A that must be done before tasks B) or a *chain* (tasks c1, c2, ... in execution
   order), checked so that no clause repeats and the precedences have no cycle; two
   precedences may share a task (a *linked pair*: "task 9 waits for task 3, and task 10 waits
   for task 9"), and are then stated in one sentence;
3. English text from the tables of :mod:`nl2ltl._grammar`: an idiom per group (or one for a
   linked pair), a style frame per sentence, list and noun variants, and (in hard rows)
   distractors that state no constraint, as sentences of their own, inside a rule's idiom
   ("robot 11 is allowed at depot 2, but robot 12 is not") or next to a rule in its sentence.

A number has one role in one group, and the numbers of a group are contiguous among the rule
numbers of the text (role-"none" numbers may sit between them), so a tagger that opens a group
at its first number and continues it to the next group's first number can represent every row.
A task between two others ("task 40 goes after task 35 but before task 41") is therefore
written as two statements that name the middle task twice ("task 40 goes after task 35, and
task 40 goes before task 41").

Besides the paper's chat rows, each row carries the character span and *role* of every number of
its text, so that a translator can be trained to tag numbers. The answer is a function of the
tagged numbers alone (:func:`groups_from_spans` then :func:`expand`):

>>> env = Environment(num_agents=9, num_tasks=15, num_depots=3)
>>> # "Task 5 is off limits to robots 3 and 4":
>>> expand([[("task", 5), ("robot", 3), ("robot", 4)]], env)
[{'type': 'safety', 'agent_id': 3, 'node_id': 8}, {'type': 'safety', 'agent_id': 4, 'node_id': 8}]
>>> expand([[("chain", 8), ("chain", 9), ("chain", 10)]], env)  # "task 8, then 9, then 10"
... # doctest: +NORMALIZE_WHITESPACE
[{'type': 'sequential', 'predecessor_task_id': 8, 'successor_task_id': 9},
 {'type': 'sequential', 'predecessor_task_id': 9, 'successor_task_id': 10}]

Idioms whose ``marker`` string is in :data:`HELD_OUT` never occur in train rows; about a third of
the simple and hard test rows use at least one of them (``meta["held_out"]``).
"""

from __future__ import annotations

import argparse
import itertools
import json
import random
import re
import sys
from collections.abc import Collection, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType
from typing import Any, TypeVar

from nl2ltl._grammar import (
    ASIDES_AFTER,
    ASIDES_BEFORE,
    BRIEF_NOUNS,
    CHAIN,
    CONNECTORS,
    DISTRACTORS,
    END,
    FRAMES,
    GREETINGS,
    IMPERATIVE,
    JOINERS,
    LINKED,
    MIXERS,
    NOUNS,
    NUMBER_RANGES,
    NUMBER_WORDS,
    PRECEDENCE,
    REASONS,
    SAFETY,
    SIGNOFFS,
    ChainForm,
    Form,
    Marked,
    Phrase,
    entries,
    plural,
)
from nl2ltl.schema import Environment, TranslationError, canonical_json, chat_row, clause_to_ltl
from nl2ltl.tagging import Mention, node_id
from nl2ltl.tagging import expand_statements as expand

__all__ = [
    "HELD_OUT",
    "IDIOMS",
    "ROLES",
    "SPLITS",
    "STYLES",
    "expand",
    "generate_rows",
    "groups_from_spans",
    "main",
    "test_split",
    "write_corpus",
]

SPLITS = ("train", "simple", "hard")
STYLES = ("formal", "casual", "urgent", "explanatory", "brief")
ROLES = ("robot", "task", "depot", "node", "pred", "succ", "chain", "none")
_CODE = {"formal": "f", "casual": "c", "urgent": "u", "explanatory": "e", "brief": "b"}

IDIOMS: Mapping[str, str | None] = MappingProxyType({e.id: e.marker for e in entries()})
"""Every idiom, frame, connector and distractor id of the grammar -> its held-out marker or None."""

HELD_OUT: frozenset[str] = frozenset(m for m in IDIOMS.values() if m is not None)
"""The strings (matched case-insensitively) of the held-out idioms: never in a train row's text."""

# --------------------------------------------------------------------------------------------
# Roles and expansion
# --------------------------------------------------------------------------------------------


def groups_from_spans(text: str, spans: Sequence[Mapping[str, Any]]) -> list[list[Mention]]:
    """The rule statements of a row: its non-``none`` spans, grouped, in order of mention.

    Args:
        text: the command.
        spans: the row's spans (``start``, ``end``, ``role``, ``group``).

    Returns:
        Per group (0, 1, ...), its ``(role, id)`` mentions in text order; ready for :func:`expand`.

    Raises:
        TranslationError: a span is not a number of ``text``, or the groups are not numbered
            0, 1, ... in order of first mention.
    """
    groups: dict[int, list[Mention]] = {}
    for span in sorted(spans, key=lambda s: s["start"]):
        digits = text[span["start"] : span["end"]]
        if not digits.isdigit():
            raise TranslationError(f"span {span['start']}:{span['end']} is not a number")
        if span["role"] != "none":
            groups.setdefault(span["group"], []).append((span["role"], int(digits)))
    if list(groups) != list(range(len(groups))):
        raise TranslationError(f"groups {list(groups)} are not numbered in order of mention")
    return list(groups.values())


# --------------------------------------------------------------------------------------------
# Rule statements
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class _Group:
    """A rule statement: ``family`` "safety" / "sequential" / "chain" and its mentions."""

    family: str
    first: tuple[Mention, ...]  # robots, preds or the chain
    second: tuple[Mention, ...] = ()  # places or succs
    link: bool = False  # a precedence whose pred is the previous group's succ (a linked pair)

    @property
    def mentions(self) -> list[Mention]:
        return [*self.first, *self.second]


_T = TypeVar("_T")
_M = TypeVar("_M", bound=Marked)


def _weighted(rng: random.Random, table: Sequence[tuple[_T, float]]) -> _T:
    return rng.choices([v for v, _ in table], weights=[w for _, w in table])[0]


_SHAPES = {  # (first, second) list sizes and weights
    "simple": ((1, 1, 8.0), (1, 2, 1.0), (2, 1, 1.0)),
    "hard": (
        (1, 1, 6.0),
        (1, 2, 2.0),
        (2, 1, 2.0),
        (1, 3, 0.7),
        (3, 1, 0.7),
        (2, 2, 1.0),
        (2, 3, 0.2),
        (3, 2, 0.2),
    ),
}


class _Plan:
    """The rule statements of one row, kept free of repeated clauses and precedence cycles."""

    def __init__(self, rng: random.Random, env: Environment) -> None:
        self.rng = rng
        self.env = env
        self.groups: list[_Group] = []
        self.banned: set[tuple[int, int]] = set()  # (robot, node)
        self.after: dict[int, set[int]] = {}  # task -> tasks that wait for it

    def reaches(self, a: int, b: int) -> bool:
        """Whether task ``b`` must wait (directly or not) for task ``a``."""
        seen, todo = {a}, [a]
        while todo:
            for nxt in self.after.get(todo.pop(), ()):
                if nxt == b:
                    return True
                if nxt not in seen:
                    seen.add(nxt)
                    todo.append(nxt)
        return False

    def add(self, level: str, budget: int) -> int:
        """Draw and add one group of at most ``budget`` clauses; its number of clauses, or 0."""
        rng, env = self.rng, self.env
        kinds = (("safety", 0.55), ("sequential", 0.35), ("chain", 0.1))
        if level == "hard":
            kinds = (("safety", 0.4), ("sequential", 0.35), ("chain", 0.25))
        family = _weighted(rng, kinds)
        if family == "chain":
            longest = min(budget + 1, 3 if level == "simple" else 5)
            if longest < 2:
                return 0
            m = _weighted(rng, [(k, 3.0 if k == 3 else 1.0) for k in range(2, longest + 1)])
            tasks = rng.sample(range(env.num_tasks), m)
            return self._order(_Group("chain", tuple(("chain", t) for t in tasks)), tasks, [])
        if family == "sequential" and budget >= 2 and rng.random() < 0.2:
            return self._linked()
        shapes = [((a, b), w) for a, b, w in _SHAPES[level] if a * b <= budget]
        na, nb = _weighted(rng, shapes)
        if family == "sequential":
            tasks = rng.sample(range(env.num_tasks), na + nb)
            preds, succs = tasks[:na], tasks[na:]
            group = _Group(
                "sequential", tuple(("pred", a) for a in preds), tuple(("succ", b) for b in succs)
            )
            return self._order(group, [], [(a, b) for a in preds for b in succs])
        robots = rng.sample(range(env.num_agents), na)
        places: list[Mention] = []
        nodes: set[int] = set()
        for _ in range(nb):
            role = _weighted(rng, (("task", 0.6), ("depot", 0.37), ("node", 0.03)))
            limit = {"task": env.num_tasks, "depot": env.num_depots, "node": env.num_nodes}[role]
            n = rng.randrange(limit)
            if node_id(role, n, env) in nodes:
                return 0
            nodes.add(node_id(role, n, env))
            places.append((role, n))
        pairs = {(r, v) for r in robots for v in nodes}
        if pairs & self.banned:
            return 0
        self.banned |= pairs
        self.groups.append(_Group("safety", tuple(("robot", r) for r in robots), tuple(places)))
        return len(pairs)

    def _linked(self) -> int:
        """Add two precedences a -> m and m -> c (a linked pair); their clauses, or 0."""
        a, m, c = self.rng.sample(range(self.env.num_tasks), 3)
        first = _Group("sequential", (("pred", a),), (("succ", m),))
        if not self._order(first, [], [(a, m)]):
            return 0
        second = _Group("sequential", (("pred", m),), (("succ", c),), link=True)
        if not self._order(second, [], [(m, c)]):
            self.groups.pop()
            self.after[a].discard(m)
            return 0
        return 2

    def ordered(self) -> set[int]:
        """The tasks that some precedence of the row orders."""
        return {a for a, bs in self.after.items() if bs} | set().union(*self.after.values())

    def _order(self, group: _Group, chain: list[int], pairs: list[tuple[int, int]]) -> int:
        pairs = pairs or list(itertools.pairwise(chain))
        added: list[tuple[int, int]] = []
        for a, b in pairs:
            if b in self.after.get(a, ()) or self.reaches(b, a):
                for x, y in added:  # undo this group's edges
                    self.after[x].discard(y)
                return 0
            self.after.setdefault(a, set()).add(b)
            added.append((a, b))
        self.groups.append(group)
        return len(pairs)


# --------------------------------------------------------------------------------------------
# Rendering
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class _Num:
    """A number of the text: its digits, role and group (-1 for role "none")."""

    digits: str
    role: str = "none"
    group: int = -1


_Seg = str | _Num
_SLOT = re.compile(r"\{([^{}]+)\}")
_EMPHASIS = re.compile(r"\b(never|not|must)\b")


def _capitalise(segs: list[_Seg]) -> list[_Seg]:
    for i, seg in enumerate(segs):
        if isinstance(seg, _Num):
            return segs
        for j, ch in enumerate(seg):
            if ch.isalpha():
                return [*segs[:i], seg[:j] + ch.upper() + seg[j + 1 :], *segs[i + 1 :]]
    return segs


def _uncapitalise(segs: list[_Seg]) -> list[_Seg]:
    """The segments with a capitalised first word lower-cased ("The shift ..."; not "R3")."""
    if segs and isinstance(segs[0], str):
        word = re.match(r"[A-Z][a-z]+\b", segs[0])
        if word:
            return [segs[0][0].lower() + segs[0][1:], *segs[1:]]
    return segs


def _num(n: int, role: str, group: int) -> _Num:
    """A rule number, or a number of role none when ``group`` is -1."""
    return _Num(str(n), role if group >= 0 else "none", group)


def _slot_keys(template: str) -> list[str]:
    """The list slots of a template in order of first use: ``["B", "A"]``."""
    keys = [m.group(1).partition("/")[0] for m in _SLOT.finditer(template) if ":" not in m.group(1)]
    return list(dict.fromkeys(keys))


def _kind_of(template: str) -> str:
    if template.startswith("{"):
        return "decl"
    return "imp" if template.split(" ", 1)[0] in IMPERATIVE else "other"


_Slots = Mapping[str, tuple[Sequence[Mention], int]]  # slot -> (mentions, group; -1: role none)


class _Row:
    """Renders one row: owns its random stream, environment, style and held-out policy."""

    def __init__(
        self,
        rng: random.Random,
        env: Environment,
        style: str,
        level: str,
        held_out: str,
        plan: _Plan,
    ) -> None:
        self.rng = rng
        self.env = env
        self.style = style
        self.code = _CODE[style]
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

    def _pick(self, options: Sequence[_M], *, mode: str = "") -> _M:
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

    def _item(self, form: Form, n: int, role: str, group: int) -> list[_Seg]:
        kind, word = form
        num = _num(n, role, group)
        if kind == "prefix":
            return [word.lower() if self.lower_prefix else word, num]
        return [word + {"word": " ", "hash": " #", "no": " no. "}[kind], num]

    def _join(self, parts: list[list[_Seg]], conj: str) -> list[_Seg]:
        if len(parts) == 1:
            return parts[0]
        out: list[_Seg] = []
        for part in parts[:-2]:
            out += [*part, ", "]
        oxford = "," if len(parts) > 2 and self.rng.random() < 0.3 else ""
        return [*out, *parts[-2], f"{oxford} {conj} ", *parts[-1]]

    def _list(
        self, mentions: Sequence[Mention], group: int, *, conj: str = "and", bare: bool = False
    ) -> list[_Seg]:
        """``robots 3 and 7``, ``R3, R5 and R9``, ``task 13 or depot 2``, bare ``12 and 13``."""
        parts: list[list[_Seg]]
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

    def _chain(self, form: ChainForm, mentions: Sequence[Mention], group: int) -> list[_Seg]:
        if form.items == "list":
            return [form.prefix, *self._list(mentions, group), form.suffix]
        noun = self._form("task")
        bare = form.items == "first" and noun[0] != "prefix" and self.rng.random() < 0.5
        out: list[_Seg] = [form.prefix]
        for i, (role, n) in enumerate(mentions):
            if i:
                out.append(form.last if i == len(mentions) - 1 else form.mid)
            out += [_num(n, role, group)] if bare and i else self._item(noun, n, role, group)
        out.append(form.suffix)
        return out

    def _fill(self, template: str, slots: _Slots, bare: Collection[str] = ()) -> list[_Seg]:
        out: list[_Seg] = []
        pos = 0
        for m in _SLOT.finditer(template):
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

    def _numbers(self, text: str, ids: Mapping[str, Mention] | None = None) -> list[_Seg]:
        """A distractor, reason or aside with its slots filled by role-"none" numbers."""
        rng, env, ids = self.rng, self.env, ids or {}
        out: list[_Seg] = []
        pos = 0
        for m in _SLOT.finditer(text):
            out.append(text[pos : m.start()])
            key = m.group(1)
            if key == "time":
                hour, minute = rng.randrange(6, 23), rng.randrange(0, 60, 5)
                out += [_Num(f"{hour:02d}"), ":", _Num(f"{minute:02d}")]
            elif key == "w":
                out.append(rng.choice(NUMBER_WORDS))
            elif key in ids:
                kind, n = ids[key]
                out += self._item(self._form(kind), n, "none", -1)
            elif key in ("cnt_r", "cnt_t"):  # often the true fleet or task count
                true = env.num_agents if key == "cnt_r" else env.num_tasks
                out.append(_Num(str(true if rng.random() < 0.6 else rng.randrange(5, 120))))
            else:
                out.append(_Num(str(rng.randrange(*NUMBER_RANGES[key]))))
            pos = m.end()
        out.append(text[pos:])
        return [s for s in out if s != ""]

    # -- ids that state no constraint inside a rule ------------------------------------------

    def _extras(self, template: str, group: _Group) -> dict[str, tuple[list[Mention], int]] | None:
        """Ids for the ``{xR}`` / ``{xP}`` / ``{xT}`` slots of a template, or None if none fit."""
        keys = sorted({m.group(1) for m in _SLOT.finditer(template) if m.group(1)[0] == "x"})
        out: dict[str, tuple[list[Mention], int]] = {}
        for key in keys:
            for _ in range(20):
                mention = self._extra(key, group)
                if mention is not None:
                    out[key] = ([mention], -1)
                    break
            else:
                return None
        return out

    def _extra(self, key: str, group: _Group) -> Mention | None:
        """One draw of an id that makes the template's side remark true under the plan."""
        rng, env, plan = self.rng, self.env, self.plan
        if group.family != "safety":  # "task 6 can be done any time": no rule orders it
            t = rng.randrange(env.num_tasks)
            return ("task", t) if t not in plan.ordered() else None
        robots = [n for _, n in group.first]
        nodes = {node_id(role, n, env) for role, n in group.second}
        if key == "xR":  # "robot 11 is allowed at depot 2, but robot 12 is not"
            r = rng.randrange(env.num_agents)
            free = r not in robots and all((r, v) not in plan.banned for v in nodes)
            return ("robot", r) if free else None
        kind = "task"  # xT: "let bot 8 do task 4, but keep it away from task 5"
        if key == "xP":  # "robot 9 is fine at depot 2 but must stay out of depot 3"
            kind = group.second[0][0] if group.second[0][0] in ("task", "depot") else "depot"
            if rng.random() < 0.3:
                kind = "depot" if kind == "task" else "task"
        n = rng.randrange(env.num_tasks if kind == "task" else env.num_depots)
        v = node_id(kind, n, env)
        free = v not in nodes and all((r, v) not in plan.banned for r in robots)
        return (kind, n) if free else None

    def _bare(self, template: str, group: _Group) -> set[str]:
        """The precedence slots written as bare numbers ("nobody starts 12 before 11 is done")."""
        if group.family != "sequential" or self.code == "b" or self.rng.random() >= 0.12:
            return set()
        keys = [k for k in _slot_keys(template) if k in ("A", "B")]
        return set(keys) if self.rng.random() < 0.3 else {keys[-1]}

    # -- rules -----------------------------------------------------------------------------

    def core(self, group: _Group, mode: str) -> tuple[list[_Seg], str, bool]:
        """A rule statement without frame: its segments, template kind, and whether reasoned."""
        index = self.next_group
        self.next_group += 1
        brief = self.code == "b"
        if group.family == "chain":
            chains = [
                c
                for c in CHAIN
                if (c.brief if brief else c.full)
                and (brief or self.code in c.styles)
                and c.min_len <= len(group.first)
            ]
            chain = self._pick(chains, mode=mode)
            form = self.rng.choice(chain.brief if brief else chain.full)
            segs = self._chain(form, group.first, index)
            kind = _kind_of(form.prefix) if form.prefix else "decl"  # "T3, then T7": no verb
            return [s for s in segs if s != ""], kind, chain.reasoned
        table = SAFETY if group.family == "safety" else PRECEDENCE
        idioms = [
            i
            for i in table
            if (i.brief if brief else i.full)
            and (brief or self.code in i.styles)
            and not (i.hard_only and self.level == "simple")  # simple rows: rule numbers only
        ]
        if group.family == "safety":
            slots: dict[str, tuple[Sequence[Mention], int]] = {
                "R": (group.first, index),
                "P": (group.second, index),
            }
        else:
            slots = {"A": (group.first, index), "B": (group.second, index)}
        while True:  # an idiom with side ids that no id fits is dropped (safe ones always fit)
            rule = self._choose(idioms, mode)
            template = self.rng.choice(rule.brief if brief else rule.full)
            extras = self._extras(template, group)
            if extras is not None:
                break
            idioms = [i for i in idioms if i is not rule]
        self._note(rule)
        bare = self._bare(template, group)
        segs = self._fill(template, {**slots, **extras}, bare)
        return segs, _kind_of(template), rule.reasoned

    def linked_core(
        self, groups: Sequence[_Group], modes: Sequence[str]
    ) -> tuple[list[_Seg], str, bool] | None:
        """A linked pair in one idiom of :data:`LINKED` (half the time), or None."""
        if self.rng.random() < 0.5:
            return None
        mode = next((m for m in ("require", "allow") if m in modes), "never")
        brief = self.code == "b"
        idioms = [
            i for i in LINKED if (i.brief if brief else i.full) and (brief or self.code in i.styles)
        ]
        if not self._allowed(idioms, mode):
            return None
        rule = self._pick(idioms, mode=mode)
        template = self.rng.choice(rule.brief if brief else rule.full)
        first, second = groups
        index = self.next_group
        self.next_group += 2
        slots = {
            "A1": (first.first, index),
            "B1": (first.second, index),
            "A2": (second.first, index + 1),
            "B2": (second.second, index + 1),
        }
        return self._fill(template, slots), _kind_of(template), rule.reasoned

    def rule_sentence(
        self, groups: Sequence[_Group], modes: Sequence[str], first: bool, mix: bool = False
    ) -> list[_Seg]:
        """One sentence stating one or two groups, framed in the row's style.

        With ``mix`` (one group, hard rows), a distractor clause joins the rule in the sentence
        ("robot 4 may visit depot 1, but robot 7 must avoid task 3") and no frame is used.
        """
        linked = None
        if len(groups) == 2 and groups[1].link:
            linked = self.linked_core(groups, modes)
        if linked is not None:
            segs, kind, reasoned = linked
        else:
            cores = [self.core(g, m) for g, m in zip(groups, modes, strict=True)]
            segs, kind, reasoned = cores[0]
            if len(cores) == 2:
                joiner = self._pick([j for j in JOINERS if self.code in j.styles])
                a, b = joiner.text.split("{a}")[1].split("{b}")
                segs = [*segs, a, *cores[1][0], *b]
                reasoned = reasoned or cores[1][2]
        if self.level == "hard" and self.rng.random() < 0.2:
            segs = [*segs, *self._numbers(self._pick(ASIDES_AFTER).text)]
        clause = self._distractor_clause() if mix and not reasoned else None
        colon = any(isinstance(s, str) and ":" in s for s in segs)
        frames = [
            f
            for f in self._allowed(FRAMES[self.style])
            if f.accepts in ("any", kind)
            and f.id not in self.idioms  # a frame once per row
            and not (colon and ":" in f.text)
            and not (first and f.id == "frame.casual.oh_and")
        ]
        need_reason = self.style == "explanatory" and first and not reasoned
        framed = self.rng.random() < (0.2 if self.style == "brief" else 0.55)
        if clause is not None:
            out = _capitalise([*self._mix(segs, *clause), END[self.style]])
        elif frames and not reasoned and (need_reason or framed):
            frame = self._pick(frames)
            out = self._frame(frame.text, segs, groups[0].family)
        else:
            prefix: list[_Seg] = []
            if not first and self.rng.random() < 0.4:
                connectors = [c for c in CONNECTORS if self.code in c.styles]
                if connectors:
                    prefix = [self._pick(connectors).text]
            if not prefix and self.level == "hard" and self.rng.random() < 0.1:
                prefix = self._numbers(self._pick(ASIDES_BEFORE).text)
            out = _capitalise([*prefix, *segs, END[self.style]])
        if self.style == "urgent":
            if self.rng.random() < 0.1:
                out = [s.upper() if isinstance(s, str) else s for s in out]
            elif self.rng.random() < 0.5:
                out = [
                    _EMPHASIS.sub(lambda m: m.group(1).upper(), s) if isinstance(s, str) else s
                    for s in out
                ]
        return out

    def _mix(self, rule: list[_Seg], clause: list[_Seg], contrast: bool) -> list[_Seg]:
        """A rule and a distractor clause in one sentence, by a phrase of :data:`MIXERS`."""
        contrast &= not any(isinstance(s, str) and re.search(r"\bbut\b", s) for s in rule)
        mixers = [m for m in MIXERS if self.code in m.styles and (contrast or m.accepts == "any")]
        mixer = self._pick(mixers)
        out: list[_Seg] = []
        for piece in re.split(r"(\{[sd]\})", mixer.text):
            if piece == "{s}":
                out += rule
            elif piece == "{d}":
                out += clause if not out else _uncapitalise(clause)
            elif piece:
                out.append(piece)
        return out

    def _frame(self, text: str, segs: list[_Seg], family: str) -> list[_Seg]:
        out: list[_Seg] = []
        for piece in re.split(r"(\{[sSr]\})", text):
            if piece == "{s}":
                out += segs
            elif piece == "{S}":
                out += _capitalise(segs)
            elif piece == "{r}":
                reasons = REASONS["safety" if family == "safety" else "order"]
                if self.level != "hard":
                    reasons = tuple(r for r in reasons if "{" not in r.text)
                out += self._numbers(self.rng.choice(reasons).text)
            elif piece:
                out.append(piece)
        return _capitalise(out)

    # -- distractors -----------------------------------------------------------------------

    def distractor(self, plan: _Plan, mode: str = "") -> list[_Seg] | None:
        """A sentence that states no constraint, with ids that contradict no rule; or None."""
        _, segs = self._distractor(plan, mode)
        return None if segs is None else _capitalise(segs)

    def _distractor_clause(self) -> tuple[list[_Seg], bool] | None:
        """A distractor without its full stop, and whether it can contrast with a rule; or None.

        It can when it speaks of ids a rule could have named (a permission, a lifted ban ...).
        """
        for _ in range(10):
            phrase, segs = self._distractor(self.plan)
            if segs is not None:
                last = segs[-1]
                assert isinstance(last, str) and last.endswith(".")
                segs = [*segs[:-1], last[:-1]] if last != "." else segs[:-1]
                return segs, bool(phrase.check)
        return None

    def _distractor(self, plan: _Plan, mode: str = "") -> tuple[Phrase, list[_Seg] | None]:
        # no repeated fact
        fresh = [d for d in DISTRACTORS if d.text not in self.distractors]
        phrase = self._pick(fresh, mode=mode)
        self.distractors.add(phrase.text)
        for _ in range(20):
            ids = self._draw_ids()
            if self._consistent(phrase.check, ids, plan):
                return phrase, self._numbers(phrase.text, ids)
        return phrase, None

    def _draw_ids(self) -> dict[str, Mention]:
        rng, env = self.rng, self.env
        task, depot = (
            ("task", rng.randrange(env.num_tasks)),
            ("depot", rng.randrange(env.num_depots)),
        )
        return {
            "r": ("robot", rng.randrange(env.num_agents)),
            "t": task,
            "t2": ("task", rng.randrange(env.num_tasks)),
            "d": depot,
            "p": ("task", rng.randrange(env.num_tasks)) if rng.random() < 0.7 else depot,
        }

    def _consistent(self, check: str, ids: Mapping[str, Mention], plan: _Plan) -> bool:
        """Whether a distractor on these ids contradicts none of the row's rules."""
        env = self.env
        robot = ids["r"][1]
        if check == "pair":
            return all((robot, node_id(*ids[k], env)) not in plan.banned for k in ("p", "d", "t"))
        t, t2 = ids["t"][1], ids["t2"][1]
        if check == "free":
            return t != t2 and not plan.reaches(t, t2) and not plan.reaches(t2, t)
        if check == "idle":
            return t not in plan.ordered() and (robot, node_id("task", t, env)) not in plan.banned
        return True


def _kind_of_role(role: str) -> str:
    """The kind of thing a role's id names: robot, task, depot or node."""
    return {"robot": "robot", "depot": "depot", "node": "node"}.get(role, "task")


# --------------------------------------------------------------------------------------------
# Rows
# --------------------------------------------------------------------------------------------


def _environment(rng: random.Random) -> Environment:
    species, per_species = rng.randint(3, 6), rng.randint(3, 6)
    return Environment(
        num_agents=species * per_species,
        num_tasks=rng.randint(15, 100),
        num_depots=rng.randint(3, 6),
    )


def _plan(rng: random.Random, env: Environment, level: str) -> _Plan:
    plan = _Plan(rng, env)
    if level == "empty":
        return plan
    target = (1 if rng.random() < 0.6 else 2) if level == "simple" else rng.randint(2, 6)
    clauses = 0
    for _ in range(200):
        if clauses >= target:
            break
        clauses += plan.add(level, target - clauses)
    return plan


def _render(
    rng: random.Random, level: str, held_out: str
) -> tuple[str, Environment, dict[str, Any]]:
    """One row's text, environment, spans, clauses and meta (without split and index)."""
    env = _environment(rng)
    style = rng.choice(STYLES)
    plan = _plan(rng, env, level)
    row = _Row(rng, env, style, level, held_out, plan)
    groups = plan.groups
    forced = rng.randrange(len(groups)) if held_out == "require" and groups else -1
    modes = [
        "require" if i == forced else ("allow" if held_out == "require" else "never")
        for i in range(len(groups))
    ]
    # sentences of one or two groups; a linked pair always shares a sentence
    units: list[list[int]] = []
    i = 0
    while i < len(groups):
        linked = i + 1 < len(groups) and groups[i + 1].link
        free = i + 1 < len(groups) and not (i + 2 < len(groups) and groups[i + 2].link)
        pair = linked or (free and rng.random() < (0.4 if level == "simple" else 0.3))
        units.append([i, i + 1] if pair else [i])
        i += 2 if pair else 1
    sentences: list[list[_Seg]] = [
        row.rule_sentence(
            [groups[k] for k in unit],
            [modes[k] for k in unit],
            first=n == 0,
            mix=level == "hard" and len(unit) == 1 and rng.random() < 0.15,
        )
        for n, unit in enumerate(units)
    ]
    if level != "simple":
        count = _weighted(rng, ((1, 0.4), (2, 0.4), (3, 0.2))) if groups else rng.randint(2, 4)
        extra: list[list[_Seg]] = []
        for j in range(count):
            mode = "require" if held_out == "require" and not groups and j == 0 else ""
            for _ in range(10):  # another phrase when no ids fit this one
                sentence = row.distractor(plan, mode)
                if sentence is not None:
                    extra.append(sentence)
                    break
            else:
                return _render(rng, level, held_out)
        for sentence in extra:
            sentences.insert(rng.randrange(len(sentences) + 1), sentence)
        code = _CODE[style]
        if rng.random() < 0.3:
            greeting = row._pick([g for g in GREETINGS if code in g.styles])
            sentences.insert(0, row._numbers(greeting.text))
        if rng.random() < 0.2:
            signoff = row._pick([g for g in SIGNOFFS if code in g.styles])
            sentences.append(row._numbers(signoff.text))
    segs: list[_Seg] = []
    for sentence in sentences:
        segs += [" ", *sentence] if segs else sentence
    text, spans = _text_and_spans(segs)
    clauses = expand(groups_from_spans(text, spans), env)
    planned = expand([g.mentions for g in groups], env)
    if sorted(map(canonical_json, ([c] for c in clauses))) != sorted(
        map(canonical_json, ([c] for c in planned))
    ):
        raise RuntimeError(f"nl2ltl.corpus: the text {text!r} does not state its plan")
    meta = {"style": style, "held_out": row.used_held_out, "idioms": row.idioms, "level": level}
    return text, env, {"clauses": clauses, "spans": spans, "meta": meta}


def _text_and_spans(segs: Sequence[_Seg]) -> tuple[str, list[dict[str, Any]]]:
    """The text of rendered segments and the span, role and group of each of its numbers."""
    text = "".join(s if isinstance(s, str) else s.digits for s in segs)
    spans, pos = [], 0
    for seg in segs:
        if isinstance(seg, _Num):
            spans.append(
                {"start": pos, "end": pos + len(seg.digits), "role": seg.role, "group": seg.group}
            )
            pos += len(seg.digits)
        else:
            pos += len(seg)
    runs = [(m.start(), m.end()) for m in re.finditer(r"\d+", text)]
    if runs != [(s["start"], s["end"]) for s in spans]:  # a table has a digit or two numbers touch
        raise RuntimeError(f"nl2ltl.corpus: spans do not match the numbers of {text!r}")
    return text, spans


def _level(rng: random.Random, split: str) -> str:
    if split == "simple" or (split == "train" and rng.random() < 0.5):
        return "simple"
    return "empty" if rng.random() < 0.03 else "hard"


def generate_rows(
    *,
    seed: int,
    split: str,
    count: int,
    exclude: Collection[str] = (),
) -> list[dict[str, Any]]:
    """The first ``count`` rows of a split's stream; a pure function of its arguments.

    Each split has its own random stream, so the rows of one split do not depend on the others
    or on ``count`` (a shorter call returns a prefix). A row whose text is in ``exclude`` or was
    produced earlier in the same call is dropped and redrawn.

    Args:
        seed: a non-negative int.
        split: ``"train"`` (simple-like and hard-like rows, no held-out idioms), ``"simple"``
            (1-2 clauses, no distractors) or ``"hard"`` (2-6 clauses, distractors, 3% rows that
            state no constraint).
        count: how many rows.
        exclude: texts that must not be produced (those of other splits).

    Returns:
        Chat rows (:func:`nl2ltl.schema.chat_row`) with ``ltl``, ``meta`` and ``spans`` keys.

    Raises:
        ValueError: an argument is out of its domain.

    >>> rows = generate_rows(seed=0, split="simple", count=2)
    >>> rows == generate_rows(seed=0, split="simple", count=2)
    True
    >>> sorted(rows[0]), rows[0]["meta"]["split"]
    (['ltl', 'messages', 'meta', 'spans'], 'simple')
    """
    seed = _non_negative("seed", seed)
    count = _non_negative("count", count)
    if split not in SPLITS:
        raise ValueError(f"split must be one of {', '.join(SPLITS)}, got {split!r}")
    if isinstance(exclude, str):
        raise ValueError("exclude must be a collection of texts, not one string")
    rng = random.Random(f"nl2ltl.corpus/{seed}/{split}")
    seen = set(exclude)
    rows: list[dict[str, Any]] = []
    redraws = 0
    while len(rows) < count:
        level = _level(rng, split)
        held_out = "require" if split != "train" and rng.random() < 0.35 else "never"
        text, env, row = _render(rng, level, held_out)
        if text in seen:
            redraws += 1
            if redraws > 1000 + count:
                raise RuntimeError("nl2ltl.corpus: too many repeated texts")
            continue
        seen.add(text)
        meta = {"split": split, "index": len(rows), "seed": seed, **row["meta"]}
        rows.append(
            chat_row(
                text,
                env,
                row["clauses"],
                ltl=[clause_to_ltl(c) for c in row["clauses"]],
                meta=meta,
                spans=row["spans"],
            )
        )
    return rows


def _non_negative(name: str, value: Any) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < 0:
        raise ValueError(f"{name} must be a non-negative int, got {value!r}")
    return value


def _text(row: Mapping[str, Any]) -> str:
    return str(json.loads(row["messages"][1]["content"])["text"])


def write_corpus(
    out_dir: str | Path, *, seed: int = 0, train: int = 6000, simple: int = 2000, hard: int = 2000
) -> dict[str, Path]:
    """Write ``train.jsonl``, ``simple.jsonl`` and ``hard.jsonl`` (UTF-8, one row a line).

    The splits are drawn in that order, each excluding the texts of those before it, so no text
    appears twice in the corpus.

    Args:
        out_dir: the folder (created if missing).
        seed: the corpus seed.
        train: rows of the train split.
        simple: rows of the simple test split.
        hard: rows of the hard test split.

    Returns:
        The path of each split's file, by split name.

    Raises:
        ValueError: a count or the seed is not a non-negative int.
        OSError: the files cannot be written.
    """
    splits = _corpus(seed, {"train": train, "simple": simple, "hard": hard})
    folder = Path(out_dir)
    folder.mkdir(parents=True, exist_ok=True)
    paths: dict[str, Path] = {}
    for split, rows in splits.items():
        path = folder / f"{split}.jsonl"
        with path.open("w", encoding="utf-8") as fh:
            for r in rows:
                fh.write(json.dumps(r, ensure_ascii=False) + "\n")
        paths[split] = path
    return paths


def _corpus(seed: int, counts: Mapping[str, int]) -> dict[str, list[dict[str, Any]]]:
    """The splits in ``counts`` order, each excluding the texts of those before it."""
    for name, value in counts.items():
        _non_negative(name, value)
    seen: set[str] = set()
    out: dict[str, list[dict[str, Any]]] = {}
    for split, count in counts.items():
        out[split] = generate_rows(seed=seed, split=split, count=count, exclude=seen)
        seen.update(_text(r) for r in out[split])
    return out


def test_split(name: str, *, seed: int = 0) -> list[dict[str, Any]]:
    """The rows of a test split exactly as :func:`write_corpus` writes them at the paper's sizes.

    Args:
        name: ``"simple"`` or ``"hard"``.
        seed: the corpus seed.

    Returns:
        The 2000 rows of the split (drawn after the 6000 train rows, whose texts they avoid).

    Raises:
        ValueError: ``name`` is not a test split, or the seed is not a non-negative int.
    """
    if name not in ("simple", "hard"):
        raise ValueError(f"test split must be 'simple' or 'hard', got {name!r}")
    counts = {"train": 6000, "simple": 2000, "hard": 2000 if name == "hard" else 0}
    return _corpus(seed, counts)[name]


test_split.__test__ = False  # type: ignore[attr-defined]  # a split, not a pytest test


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m nl2ltl.corpus --out DIR [--seed S] [--train N] [--simple N] [--hard N]``.

    Returns:
        0 when the corpus was written, 2 when it could not be.
    """
    parser = argparse.ArgumentParser(
        prog="python -m nl2ltl.corpus", description="Write the mission-rule corpus (JSONL)."
    )
    parser.add_argument("--out", required=True, type=Path, help="output folder")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--train", type=int, default=6000, help="train rows (default 6000)")
    parser.add_argument("--simple", type=int, default=2000, help="simple test rows (default 2000)")
    parser.add_argument("--hard", type=int, default=2000, help="hard test rows (default 2000)")
    args = parser.parse_args(argv)
    try:
        paths = write_corpus(
            args.out, seed=args.seed, train=args.train, simple=args.simple, hard=args.hard
        )
    except (ValueError, OSError) as err:
        print(f"nl2ltl.corpus: {err}", file=sys.stderr)
        return 2
    counts = {"train": args.train, "simple": args.simple, "hard": args.hard}
    for split, path in paths.items():
        print(f"wrote {counts[split]} {split} rows to {path}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
