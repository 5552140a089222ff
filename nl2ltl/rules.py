"""A hand-written, rule-based baseline translator: an operator's English to clause objects.

It is the comparison point for the learned translator. Regular expressions find the robots,
tasks, depots and nodes a sentence names; keyword tables find prohibitions, permissions,
preferences and ordering idioms; a few functions turn each rule statement into clauses by the
corpus conventions: statements in order of first mention, safety clauses robot-major, sequential
clauses predecessor-major, chains ("8, then 9, then 10") pairwise.

Known limits, by design of a keyword baseline: idioms outside the tables ("give depot 0 a wide
berth", "hands off task 7", "route robot 4 around depot 1") give nothing; an elided ordering
("... before task 10, and so does task 7") is not resolved; conditions and exceptions over sets
("all robots except 3", "only robot 2 may ...") are not expanded.

>>> env = Environment(num_agents=10, num_tasks=20, num_depots=3)
>>> rt = RuleTranslator()
>>> [(c["agent_id"], c["node_id"]) for c in rt.translate("Task 5 is off limits to R3 and R4.", env)]
[(3, 8), (4, 8)]
>>> [(c["predecessor_task_id"], c["successor_task_id"])
...  for c in rt.translate("Task 9 only after tasks 4 and 2.", env)]
[(4, 9), (2, 9)]
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass
from itertools import pairwise
from types import MappingProxyType
from typing import Any

from nl2ltl.schema import Environment, UnknownIdError

__all__ = ["TASK_WORDS", "WORD_CLASSES", "RuleTranslator"]

# ---------------------------------------------------------------------------------------------
# Entity words. A word (or a one-letter prefix such as R3, T12, D2) followed by ids is a mention.
_ROBOT = r"robots?|bots?|units?|vehicles?|agvs?|amrs?|carts?"
_TASK = r"tasks?|jobs?|orders?|deliver(?:y|ies)|pick-?ups?"
#: The words for a task (a regular expression over lower-cased text), as the mention tables read.
TASK_WORDS = _TASK
_DEPOT = r"depots?|warehouses?|bases?|hubs?"
_NODE = r"nodes?"
_LETTERS = MappingProxyType({"r": "robot", "t": "task", "d": "depot"})

# A number that is a time or a quantity ("14:00", "3 pallets", "2 hours") is never an id.
_NOT_QTY = (
    r"(?!\s*(?::\d|%|(?:am|pm|h|hrs?|hours?|mins?|minutes?|kg|pallets?|boxes|items|times)\b))"
)
_RANGE = r"\s*(?:-|to|through|thru)\s*#?\d+\b"
_ONE = rf"#?\d+\b(?:{_RANGE})?{_NOT_QTY}"
_SEP = r"(?:\s*,\s*(?:and\s+|or\s+)?|\s+(?:and|or|nor)\s+|\s*/\s*)"
_MENTION = re.compile(
    rf"\b(?:(?P<robot>{_ROBOT})|(?P<task>{_TASK})|(?P<depot>{_DEPOT})|(?P<node>{_NODE}))"
    rf"\s*(?:number\s+)?(?P<ids>{_ONE}(?:{_SEP}{_ONE})*)"
    rf"|\b(?P<letter>[rtd])-?(?P<lid>\d+)\b(?:\s*(?:-|to|through|thru)\s*(?P=letter)?-?(?P<lend>\d+)\b)?"
)
_BARE = re.compile(rf"(?<![\w#])#?\d+\b(?:{_RANGE})?{_NOT_QTY}")
_ID_PART = re.compile(r"(\d+)(?:\s*(?:-|to|through|thru)\s*#?(\d+))?")
# A bare number takes the kind of the mention before it across these words ("task 8, then 9").
_INHERIT_GAP = re.compile(
    r"(?:\s|,|/|\b(?:and|or|nor|then|followed by|before|after|next|finally|lastly)\b)*"
)
# Mentions of one kind separated only by these words form one list ("robot 3 and robot 4").
_LIST_GAP = re.compile(r"(?:\s|,|/|\b(?:and|or|nor|as well as|plus|along with|also)\b)*")

# ---------------------------------------------------------------------------------------------
# Keyword tables (text is lower-cased first).
_NEG = re.compile(
    r"\b(?:not|never|no|none|nobody|neither|nor|cannot|mustn|shan|except|other than)\b|n't\b"
    r"|\b(?:avoid\w*|bann?(?:ed|ing|s)?|barred|bars?|forbid\w*|prohibit\w*|exclud\w*|disallow\w*"
    r"|skip\w*|off limits|out of bounds|no-go|away from|out of|clear of|locked out|closed to"
    r"|restricted from|stay\w* (?:off|clear))\b"
    r"|\bkeep\w*\b[^.]{0,40}?\b(?:off|clear|away|out)\b"
)
_FLIP_NEG = re.compile(r"\b(?:not|never|no|nobody|cannot)\b|n't\b")
_PERMIT = re.compile(
    r"\b(?:may|can|could|allowed|permitted|free to|ok|okay|fine|cleared|welcome|authori[sz]ed"
    r"|let|lets|able to|freely)\b"
)
_PREFER = re.compile(
    r"\b(?:prefers?|preferred|preferably|ideally|if possible|would like|would be nice|rather"
    r"|usually|typically|normally|tends? to|try to|when possible|where possible)\b"
)
_LIFT = re.compile(
    r"\bno longer (?:banned|barred|restricted|blocked|forbidden|prohibited|excluded|off limits"
    r"|needs? to|has to|have to)\b|\blifted\b|\b(?:no need|doesn't need|don't need|needn't)"
    r"|\bnot (?:banned|barred|forbidden|prohibited|off limits)\b"
)
_MARKER = re.compile(
    r"\b(?:too|as well|also|likewise|either|same (?:goes |applies )?(?:for|to)|the same"
    r"|so (?:must|should|does|do|is|are|can't|cannot|may not))\b"
)
_PRONOUN = re.compile(r"\b(?:it|them|they|those|these|that (?:robot|bot|unit|vehicle|one))\b")
_CHAIN_IDIOM = re.compile(
    r"\bin (?:that|this|the (?:given|listed|same)) order\b|\bin order\b(?! to)|\bin sequence\b"
    r"|\bsequentially\b|\bone after (?:another|the other)\b|\bconsecutively\b"
)
# Ordering idioms. "A <chain|fwd> B" reads A before B; "A <rev|wait> B" reads B before A. As a
# lead-in ("Before B, A"; "Once A is done, B") fwd words read backwards and rev/wait words forwards.
_CHAIN_WORDS = (
    "then|and then|followed by|next|finally|lastly|after that|afterwards|thereafter|blocks"
    "|is a prerequisite for|prerequisite for|prerequisite of|prerequisite to|unlocks|enables"
)
_FWD_WORDS = "before|prior to|ahead of|earlier than|precede|precedes|first"
_REV_WORDS = "after|later than|following"
_WAIT_WORDS = (
    "once|only once|until|till|not until|until after|unless|when|only when|as soon as|behind"
    "|depends on|depend on|dependent on|relies on|waits for|wait for|waits on|wait on"
    "|waiting for|waiting on|requires|require|needs|need|blocked by|preceded by|follows|follow"
    "|gated by|gated on"
)
_ORDER_WORDS = MappingProxyType(
    {
        **dict.fromkeys(_CHAIN_WORDS.split("|"), "chain"),
        **dict.fromkeys(_FWD_WORDS.split("|"), "fwd"),
        **dict.fromkeys(_REV_WORDS.split("|"), "rev"),
        **dict.fromkeys(_WAIT_WORDS.split("|"), "wait"),
    }
)
_FLIPPABLE = frozenset(("before", "prior to", "ahead of", "earlier than", "after", "later than"))
_ORDER = re.compile(
    r"\b(?:"
    + "|".join(re.escape(w) for w in sorted(_ORDER_WORDS, key=len, reverse=True))
    + r")\b(?!\s+to\b)"
)


def _any_word(words: str) -> re.Pattern[str]:
    return re.compile(r"\b(?:" + words + r")\b")


#: The keyword tables as named word classes, in a fixed order (:mod:`nl2ltl.lexicon` gives
#: them to the learned translator as token features).
WORD_CLASSES: Mapping[str, re.Pattern[str]] = MappingProxyType(
    {
        "neg": _NEG,
        "flip": _FLIP_NEG,
        "permit": _PERMIT,
        "prefer": _PREFER,
        "lift": _LIFT,
        "chain_idiom": _CHAIN_IDIOM,
        "chain": _any_word(_CHAIN_WORDS),
        "fwd": _any_word(_FWD_WORDS),
        "rev": _any_word(_REV_WORDS),
        "wait": _any_word(_WAIT_WORDS),
        "marker": _MARKER,
        "pronoun": _PRONOUN,
    }
)

# Sentences end at . ! ? ; or a line break; clause cuts are commas and a few conjunctions.
_SENTENCE = re.compile(r"(?<=[.!?;])\s+|\s*\n\s*|\s+-\s+")
_CUT = re.compile(
    r"(\s*,\s*(?:and also|and|but|while|whereas|also|plus|however)?\s*,?\s*"
    r"|\s+(?:and also|but|while|whereas|and)\s+)"
)
_CONT_START = re.compile(
    r"(?:#?\d|(?:then|and then|followed by|before|after|next|finally|lastly|or|nor|plus)\b)"
)


@dataclass(frozen=True, slots=True)
class _Group:
    """A list of ids of one kind, as written: ``kind`` is robot, task, depot or node."""

    kind: str
    ids: tuple[int, ...]
    start: int
    end: int


@dataclass(frozen=True, slots=True)
class _Piece:
    """A piece of a sentence with its mentions and the keyword classes it contains."""

    text: str
    groups: tuple[_Group, ...]

    def has(self, pattern: re.Pattern[str]) -> bool:
        return pattern.search(self.text) is not None

    def ids(self, *kinds: str) -> list[tuple[str, int]]:
        return [(g.kind, i) for g in self.groups if g.kind in kinds for i in g.ids]

    @property
    def robots(self) -> list[int]:
        return _unique(i for _, i in self.ids("robot"))

    @property
    def places(self) -> list[tuple[str, int]]:
        return _unique(self.ids("depot", "task", "node"))

    @property
    def ordered(self) -> bool:
        return len(self.ids("task")) >= 2 and (self.has(_ORDER) or self.has(_CHAIN_IDIOM))

    @property
    def complete(self) -> bool:
        polar = self.has(_NEG) or self.has(_PERMIT) or self.has(_PREFER) or self.has(_LIFT)
        return bool(self.robots and self.places and polar) or self.ordered

    @property
    def ellipsis(self) -> bool:
        one_side = bool(self.robots) != bool(self.places)
        return not self.complete and one_side and (self.has(_NEG) or self.has(_MARKER))

    @property
    def neg_safety(self) -> bool:
        return bool(self.robots and self.places) and self.has(_NEG)


def _unique(items: Any) -> list[Any]:
    return list(dict.fromkeys(items))


def _ids(text: str) -> tuple[int, ...]:
    """The ids of "3, 5 and 7" or "0 through 4" (a range written backwards keeps both ends)."""
    out: list[int] = []
    for a, b in _ID_PART.findall(text):
        lo, hi = int(a), int(b) if b else int(a)
        out.extend(range(lo, hi + 1) if hi > lo else (lo, hi) if b else (lo,))
    return tuple(out)


def _groups(text: str) -> tuple[_Group, ...]:
    """The mentions of ``text`` in order, lists of one kind merged into one group."""
    found = []
    for m in _MENTION.finditer(text):
        if m.group("letter"):
            lo, hi = int(m.group("lid")), int(m.group("lend") or m.group("lid"))
            ids = tuple(range(lo, hi + 1)) if hi > lo else (lo,)
            found.append(_Group(_LETTERS[m.group("letter")], ids, m.start(), m.end()))
        else:
            kind = next(k for k in ("robot", "task", "depot", "node") if m.group(k))
            found.append(_Group(kind, _ids(m.group("ids")), m.start(), m.end()))
    bare = [m for m in _BARE.finditer(text) if not any(g.start <= m.start() < g.end for g in found)]
    items: list[_Group] = []
    for g in sorted([*found, *(_Group("", (), m.start(), m.end()) for m in bare)], key=_start):
        if not g.kind:  # a bare number: inherit the kind of the mention before it
            prev = items[-1] if items else None
            if prev and _INHERIT_GAP.fullmatch(text[prev.end : g.start]):
                g = _Group(prev.kind, _ids(text[g.start : g.end]), g.start, g.end)
            elif text[g.start] == "#":
                g = _Group("task", _ids(text[g.start : g.end]), g.start, g.end)
            else:
                continue
        items.append(g)
    merged: list[_Group] = []
    for g in items:
        last = merged[-1] if merged else None
        if last and last.kind == g.kind and _LIST_GAP.fullmatch(text[last.end : g.start]):
            merged[-1] = _Group(g.kind, last.ids + g.ids, last.start, g.end)
        else:
            merged.append(g)
    return tuple(merged)


def _start(g: _Group) -> int:
    return g.start


def _piece(text: str) -> _Piece:
    return _Piece(text, _groups(text))


def _normalise(text: str) -> str:
    text = text.lower().replace("\u2019", "'").replace("\u2018", "'")
    text = re.sub(r"\s*(?:-+>|=>|\u2192|\u27f6)\s*", " then ", text)
    text = re.sub(r"[\u2013\u2014]", "-", text).replace("&", " and ")
    return text.replace("off-limits", "off limits").replace("no one", "nobody")


def _ends_with(p: _Piece, kind: str) -> bool:
    last = p.groups[-1] if p.groups else None
    return bool(last and last.kind == kind and last.end >= len(p.text.rstrip(" ,")))


def _joins(cur: _Piece, nxt: _Piece, *, lists: bool = True) -> bool:
    """Whether an unfinished piece takes in the next one ("keep robots 1" + "3 away from T2")."""
    if not cur.groups:  # a lead-in such as "if possible" or "heads up"
        return True
    if cur.complete:
        return False
    if not nxt.complete:
        return True
    first = nxt.groups[0] if nxt.groups else None
    return bool(lists and first and first.start == 0 and _ends_with(cur, first.kind))


def _list_tail(prev: _Piece, p: _Piece) -> bool:
    """Whether ``p`` ("T2 and T3") goes on with the list that ends ``prev`` ("... avoid T1")."""
    rest = p.text
    for g in reversed(p.groups):
        rest = rest[: g.start] + rest[g.end :]
    listy = bool(p.groups) and _LIST_GAP.fullmatch(rest) is not None
    return listy and _ends_with(prev, p.groups[0].kind)


def _elided(p: _Piece, prev: str) -> bool:
    """Whether ``p`` is a follow-up statement that leaves out robots or places ("but R6 not")."""
    return p.ellipsis and not (p.places and _piece(prev).neg_safety)


def _segments(sentence: str) -> list[str]:
    """The rule statements of one sentence: clause cuts, with fragments joined to a neighbour."""
    parts = _CUT.split(sentence)
    pieces, seps = parts[0::2], parts[1::2]
    segs: list[str] = []
    i = 0
    while i < len(pieces):
        if segs and _CONT_START.match(pieces[i]):  # "..., then 9" continues the statement
            segs[-1] += seps[i - 1] + pieces[i]
            i += 1
            continue
        tail = bool(segs) and _list_tail(_piece(segs[-1]), _piece(pieces[i]))
        cur, j = pieces[i], i
        while j + 1 < len(pieces) and _joins(_piece(cur), _piece(pieces[j + 1]), lists=not tail):
            cur += seps[j] + pieces[j + 1]
            j += 1
        p = _piece(cur)
        if not segs or p.complete or (not tail and _elided(p, segs[-1])):
            segs.append(cur)
        else:
            segs[-1] += seps[i - 1] + cur
        i = j + 1
    return segs


def _pairs(p: _Piece) -> list[tuple[int, int]]:
    """The (predecessor, successor) pairs of an ordering statement."""
    text = _CHAIN_IDIOM.sub(lambda m: " " * len(m.group()), p.text)
    tasks = [g for g in p.groups if g.kind == "task"]
    if len(tasks) == 1:
        ids = tasks[0].ids
        return list(pairwise(ids)) if p.has(_CHAIN_IDIOM) else []
    out: list[tuple[int, int]] = []
    for k in range(len(tasks) - 1):
        left, right = tasks[k], tasks[k + 1]
        gap = text[left.end : right.start]
        words = [m.group() for m in _ORDER.finditer(gap)]
        word = words[-1] if words else None
        kind = _ORDER_WORDS[word] if word else None
        if kind is None and k == 0:  # "Before task 7, ..." or "After task 1, ..."
            lead = [m.group() for m in _ORDER.finditer(text[: left.start])]
            lead_kind = _ORDER_WORDS[lead[-1]] if lead else None
            word = lead[-1] if lead and lead[-1] != "first" else None
            kind = (
                {"fwd": "rev", "rev": "fwd", "wait": "fwd"}.get(lead_kind or "") if word else None
            )
            if kind is None and re.search(r"\bfirst\b", text[right.end :]):
                kind = "rev"  # "do task 5, but task 3 first"
        if kind is None:
            continue
        if k and kind != "chain" and re.match(r"[\s,]*(?:and|but|yet)\b", gap):
            left = tasks[0]  # "task 6 comes after task 2 and before task 9"
        if word in _FLIPPABLE and _FLIP_NEG.search(text[: right.end]):
            kind = "rev" if kind == "fwd" else "fwd"  # "task 2 cannot start before task 10"
        first, then = (left, right) if kind in ("fwd", "chain") else (right, left)
        out.extend((a, b) for a in first.ids for b in then.ids if a != b)
    return out


class RuleTranslator:
    """Keyword-and-regex translator of operators' rules (the project's hand-written baseline).

    Each sentence is cut into rule statements. A statement naming robots and places with a
    prohibition idiom gives safety clauses; one naming two or more tasks with an ordering idiom
    gives sequential clauses; permissions, preferences, counts and chatter give nothing. A short
    follow-up ("but robot 6 must not", "same for unit 7") borrows what it leaves out from the
    statement before it.
    """

    def translate(self, text: str, env: Environment) -> list[dict[str, Any]]:
        """The clause objects of an operator's command.

        Args:
            text: the command in English.
            env: the environment whose robots, tasks and depots the ids refer to.

        Returns:
            The clauses in the corpus order, a repeated clause kept once; ``[]`` for text that
            states no constraint.

        Raises:
            UnknownIdError: a rule names a robot, task, depot or node the environment lacks
                (ids are checked in the statements that give clauses).
        """
        return [dict(c) for c in dict.fromkeys(_freeze(_check(c, env)) for c in self._raw(text))]

    def roles(self, text: str) -> frozenset[tuple[str, int]]:
        """The roles the rules give the ids of a command, unchecked against any environment.

        Args:
            text: the command.

        Returns:
            ``(role, id)`` pairs; role ``"robot"``, ``"place"`` (a task, depot or node kept
            away from), ``"pred"`` or ``"succ"``. A learned tagger may read them as features
            (``nl2ltl.lexicon.rule_roles``).

        >>> sorted(RuleTranslator().roles("R3 must avoid T5. Task 9 only after task 4."))
        [('place', 5), ('pred', 4), ('robot', 3), ('succ', 9)]
        """
        out: set[tuple[str, int]] = set()
        for c in self._raw(text):
            if c["type"] == "sequential":
                out.update((("pred", c["predecessor_task_id"]), ("succ", c["successor_task_id"])))
            else:
                out.update((("robot", c["agent_id"]), ("place", c["node"][1])))
        return frozenset(out)

    def _raw(self, text: str) -> list[dict[str, Any]]:
        """The clauses of the statements in order, places still (kind, id), ids unchecked."""
        clauses: list[dict[str, Any]] = []
        robots: list[int] = []
        places: list[tuple[str, int]] = []
        last_safety = False
        for sentence in _SENTENCE.split(_normalise(text)):
            for n, seg in enumerate(_segments(sentence.strip(" .!?;"))):
                p = _piece(seg)
                new, last_safety = self._statement(p, robots, places, last_safety, n > 0)
                robots, places = p.robots or robots, p.places or places
                clauses.extend(new)
        return clauses

    def _statement(
        self,
        p: _Piece,
        robots: list[int],
        places: list[tuple[str, int]],
        last_safety: bool,
        continuation: bool,
    ) -> tuple[list[dict[str, Any]], bool]:
        """The clauses of one statement and whether it was a safety statement."""
        if p.has(_LIFT) or p.has(_PREFER):
            return [], False
        neg = p.has(_NEG) or (p.has(_MARKER) and last_safety)
        if p.robots and p.places:
            if p.has(_NEG):
                return _safety(p.robots, p.places), True
            if p.has(_PERMIT):
                return [], False
        if p.ordered:
            return [_sequential(a, b) for a, b in _pairs(p)], False
        if p.robots and not p.places and neg and (continuation or p.has(_MARKER)):
            return _safety(p.robots, places), True
        anaphor = continuation or p.has(_MARKER) or p.has(_PRONOUN)
        if p.places and not p.robots and neg and anaphor:
            return _safety(robots, p.places), True
        return [], False


def _safety(robots: list[int], places: list[tuple[str, int]]) -> list[dict[str, Any]]:
    """Robot-major safety clauses; ``node`` keeps (kind, id) until :func:`_check` resolves it."""
    return [{"type": "safety", "agent_id": r, "node": place} for r in robots for place in places]


def _sequential(a: int, b: int) -> dict[str, Any]:
    return {"type": "sequential", "predecessor_task_id": a, "successor_task_id": b}


def _check(clause: dict[str, Any], env: Environment) -> dict[str, Any]:
    """The clause in the schema, its ids checked against ``env`` (node ids resolved)."""
    limits = {"robot": env.num_agents, "task": env.num_tasks, "depot": env.num_depots}
    limits["node"] = env.num_nodes

    def ok(kind: str, i: int) -> int:
        if i >= limits[kind]:
            raise UnknownIdError(kind, i, limits[kind])
        return i

    if clause["type"] == "sequential":
        return _sequential(
            ok("task", clause["predecessor_task_id"]), ok("task", clause["successor_task_id"])
        )
    kind, i = clause["node"]
    node = ok(kind, i) + (env.num_depots if kind == "task" else 0)
    return {"type": "safety", "agent_id": ok("robot", clause["agent_id"]), "node_id": node}


def _freeze(clause: dict[str, Any]) -> tuple[tuple[str, Any], ...]:
    return tuple(clause.items())
