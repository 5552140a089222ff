"""Statements that correct or withdraw an earlier statement of the same message.

:func:`parse_directive` reads one statement as a :class:`Directive`, or None when it states
something of its own. The kinds, and what each does to the rule statements before it (the
*targets*; only statements that went to the translator, and were not withdrawn, are targets):

- ``cancel`` ("scratch that", "delete the last rule", "disregard my note on robot 4", "never mind
  the depot ban", "forget everything about task 5"): the target statements are dropped, as if
  never written. Without a description the target is the latest rule statement; a description
  narrows the choice to statements that name its ids ("robot 4"), its kind of place ("the depot
  ban") or its kind of rule ("ban", "restriction" for a safety rule; "ordering", "sequence" for a
  precedence), and "all", "everything" or "both" takes every match instead of the latest one.
- ``replace`` ("- no, depot 3", "make that robot 11", "I meant depot 3, not depot 2"): in the
  target, the latest one that names ids of the same kind, the last such mention (or the one
  holding the ids after "not" / "instead of") is replaced by the new ids; robots replace robots,
  and a task, depot or node replaces any place. The target keeps its place in the message.
- ``narrow`` ("- not robot 4", "actually, except robot 4"): those ids are taken out of the
  target's mention that holds them; a mention left empty withdraws the target.
- ``widen`` ("Robot 5 too.", "Add depot 2 to that."): a statement of nothing but ids and
  "too", "as well" or "add" puts them into the last mention of their kind in the target, the
  latest rule statement with one ("Robot 3 must avoid depot 1. Robot 5 too." reads as "robots 3
  and 5 must avoid depot 1"). Other follow-ups ("Same for unit 7", "Also robot 5") are left to
  the translator, which reads the statements together.
- ``restate`` ("Correction: robot 4 must avoid depot 3", "no, task 6 before task 5"): a whole
  rule after a correction word replaces the target (the latest rule statement sharing an id with
  it, else the latest rule statement), in the target's place.
- ``reverse`` ("I had them backwards", "the other way round"): the precedences of the latest
  rule statement are turned around (each ``a`` before ``b`` becomes ``b`` before ``a``); a safety
  rule has no other way round, so its clauses are withdrawn instead.

A directive that finds no target changes nothing and is reported as an unresolved correction.
Words such as "actually" or "sorry" before a whole rule are not a correction: "Actually, robot 5
must avoid depot 2 too" is one more rule.

>>> parse_directive("- no, depot 3.").kind, parse_directive("Scratch that.").kind
('replace', 'cancel')
>>> parse_directive("Robot 5 must avoid depot 2.") is None
True
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Literal

from nl2ltl.mentions import Mention, mentions

__all__ = [
    "Directive",
    "narrow_ids",
    "parse_directive",
    "replace_ids",
    "widen_ids",
    "write_mention",
]

Kind = Literal["cancel", "replace", "narrow", "widen", "restate", "reverse"]

_INTERJECTION = re.compile(
    r"^(?:[-\u2013\u2014\s,.]|(?:oh|oops|whoops|hmm+|ah|er+|um+|wait|hang on|and|but|ok|okay|also"
    r"|so|ugh)\b)*"
)
#: Words that correct what was just said, with ids after them ("no, depot 3").
_STRONG = re.compile(
    r"(?:no(?=\s*[,!.:;-]|\s+wait\b)|nope|correction|i mean|i meant|make (?:that|it)"
    r"|change (?:that|it) to|that should (?:be|read|say)|(?:it|that) should have been"
    r"|should (?:be|have been|read)|or rather|rather)\b[\s,:!.-]*"
)
#: Softer words, a correction only when what follows is no more than ids ("sorry, depot 3").
_WEAK = re.compile(
    r"(?:actually|sorry|apologies|my bad|my mistake|oops|typo)\b[\s,:!.-]*(?:(?:i )?(?:mean|meant)"
    r"\b[\s,:]*)?"
)
_CANCEL_STRONG = re.compile(
    r"(?:scratch|strike|forget|disregard|never ?mind|undo|retract|withdraw|take (?:that|it|this)"
    r" back|i take (?:that|it|this) back|ignore what i said)\b(?!\s+about\s+\w+ing\b)"
)
_CANCEL_WEAK = re.compile(
    r"(?:please\s+)?(?:delete|remove|drop|ignore|cancel|void|skip|don'?t (?:worry|bother) about"
    r"|no need for)\s+(?=(?:that|this|it|those|these|the|my|what|everything|all|both|last"
    r"|previous|above|earlier)\b)"
)
_CANCEL_PASSIVE = re.compile(
    r"\b(?:that|this|it|the [\w\s]{0,40}?(?:rule|ban|one|note|instruction|restriction|order"
    r"|ordering|sequence|constraint|line|request))\s+(?:(?:is|was|has been)\s+(?:cancel+ed|void"
    r"|withdrawn|off|scrapped|dropped)\b|no longer applies|(?:doesn'?t|does not) apply)"
)
#: "Robot 5 too.", "Add depot 2 to that.": more ids for the rule just stated.
_WIDEN = re.compile(r"\b(?:too|as well|add|added|include|included)\b")
_WIDEN_WORDS = re.compile(
    r"\b(?:too|as well|add|added|include|included|to (?:that|it|the list"
    r"|them)|is|are|please)\b"
)
_REVERSE = re.compile(
    r"\b(?:backwards?|(?:the )?other way (?:round|around)|(?:the )?wrong way (?:round|around)"
    r"|the (?:opposite|reverse)|reversed|swap(?:ped)? (?:them|those|it|that|the two|the order)"
    r"|flip(?:ped)? (?:them|those|it|that|the order)|mixed (?:them|those|it|that) up"
    r"|switched (?:them|those|it) (?:round|around)|inverted)\b"
)
_ALL = re.compile(r"\b(?:all|everything|every|both|each)\b")
_FIRST = re.compile(r"\bfirst (?:rule|one|note|instruction|line|ban)\b")
_BAN = re.compile(
    r"\b(?:ban|banned|bans|restriction|prohibition|exclusion|keep-?out|no-?go"
    r"|avoid\w*|block|lock-?out)\b"
)
_ORDERING = re.compile(
    r"\b(?:order(?:ing)?(?!\s*#?\d)|sequence|precedence|chain|prerequisite"
    r"|dependency|before|after)\b"
)
_PLACE_WORD = {
    "depot": re.compile(r"\b(?:depots?|warehouses?|bases?|hubs?)\b(?!\s*#?\d)"),
    "task": re.compile(r"\b(?:tasks?|jobs?|deliver(?:y|ies))\b(?!\s*#?\d)"),
}
#: "X, not Y", "X instead of Y", "not Y but X": the ids after the word are the old ones.
_OLD = re.compile(r"\b(?:not|instead of|rather than|in place of)\b")
#: "not robot 4", "except robot 4", "leave robot 4 out": ids taken out of the target.
_NARROW = re.compile(
    r"^(?:but\s+)?(?:not|except(?: for)?|without|minus|excluding|leave out|leave|drop|remove"
    r"|take out)\b"
)
_RULE_WORD = re.compile(
    r"\b(?:must|never|not|avoid\w*|keep\w*|stay\w*|banned|barred|forbidden|prohibited|off limits"
    r"|out of|away from|before|after|then|until|once|first|precedes?|follows?|waits?|depends?"
    r"|prior to|ahead of|allowed|may|can)\b|n't\b"
)
_FILLER = re.compile(
    r"\b(?:and|or|the|too|also|as well|please|instead|just|only|i mean|i meant|that is|then)\b"
    r"|[\s,.;:!?()'\"-]"
)


@dataclass(frozen=True, slots=True)
class Directive:
    """What a correcting statement asks for.

    Attributes:
        kind: ``cancel``, ``replace``, ``narrow``, ``widen``, ``restate`` or ``reverse``.
        body: the statement's text after its correction words (lower-cased): for ``restate``
            the rule that stands in the target's place, for ``replace`` and ``narrow`` where
            ``new`` and ``old`` point.
        new: the mentions that come in (``replace``, ``widen``) or go out (``narrow``) of the
            target.
        old: the mentions they replace, when the statement says ("..., not depot 2").
        every: a cancel of every matching statement ("everything about robot 4").
        first: a cancel of the first matching statement ("the first rule").
        family: the kind of rule a cancel names: ``"safety"``, ``"sequential"`` or ``""``.
        place_kinds: the kinds of place a cancel names without ids ("the depot ban").
    """

    kind: Kind
    body: str = ""
    new: tuple[Mention, ...] = ()
    old: tuple[Mention, ...] = ()
    every: bool = False
    first: bool = False
    family: str = ""
    place_kinds: tuple[str, ...] = ()


def _lower(text: str) -> str:
    return text.lower().replace("\u2019", "'").replace("\u2018", "'")


def _only_ids(text: str) -> bool:
    """Whether ``text`` says nothing beyond its mentions ("depot 3", "robots 4 and 5 too")."""
    rest = text
    for m in reversed(mentions(text)):
        rest = rest[: m.start] + " " + rest[m.end :]
    return not _FILLER.sub("", rest).strip()


def parse_directive(text: str) -> Directive | None:
    """The correction or withdrawal a statement makes, or None (see the module's docstring)."""
    low = _lower(text).strip()
    low = low[_INTERJECTION.match(low).end() :]  # type: ignore[union-attr]
    digits = bool(re.search(r"\d", low))
    if _REVERSE.search(low) and (not digits or _STRONG.match(low) or low.startswith("i had")):
        return Directive("reverse", body=low)
    cancel = _CANCEL_STRONG.match(low) or _CANCEL_WEAK.match(low)
    if cancel or _CANCEL_PASSIVE.search(low):
        return _cancel(low)
    strong = _STRONG.match(low)
    cue = strong or _WEAK.match(low)
    widen = cue is None and _WIDEN.search(low) and mentions(low)
    if widen and _only_ids(_WIDEN_WORDS.sub(" ", low)):
        return Directive("widen", body=low, new=mentions(low))
    if cue is None:  # "Not robot 4." after a rule: a narrowing without a correction word
        narrow = _NARROW.match(low)
        if narrow and mentions(low) and _only_ids(low[narrow.end() :]):
            return Directive("narrow", body=low, new=mentions(low))
        return None
    body = low[cue.end() :].strip()
    while True:  # "no, make that robot 11", "sorry, I meant ...": one correction
        body = body[_INTERJECTION.match(body).end() :]  # type: ignore[union-attr]
        more = _STRONG.match(body) or _WEAK.match(body)
        if more is None or not more.end():
            break
        strong = strong or _STRONG.match(body)
        body = body[more.end() :].strip()
    found = mentions(body)
    if not found:
        return None
    narrow = _NARROW.match(body)
    if narrow and _only_ids(body[narrow.end() :]):
        return Directive("narrow", body=body, new=found)
    old = _OLD.search(body)
    if old:
        at = old.end()
        after = body[at:]
        if body[: old.start()].strip(" ,") == "":  # "not Y but X" / "not Y, X"
            cut = re.search(r"\bbut\b|,", after)
            olds = mentions(after[: cut.start()] if cut else after)
            news = _shifted(mentions(after[cut.end() :]), at + cut.end()) if cut else ()
        else:  # "X, not Y" / "X instead of Y"
            news, olds = mentions(body[: old.start()]), mentions(after)
        if news and olds:
            return Directive("replace", body=body, new=news, old=olds)
        return None
    if _only_ids(body):
        return Directive("replace", body=body, new=found)
    if strong and _RULE_WORD.search(body):
        return Directive("restate", body=body, new=found)
    return None


def _shifted(found: tuple[Mention, ...], by: int) -> tuple[Mention, ...]:
    return tuple(Mention(m.kind, m.ids, m.start + by, m.end + by) for m in found)


def _cancel(low: str) -> Directive:
    family = "safety" if _BAN.search(low) else "sequential" if _ORDERING.search(low) else ""
    places = tuple(k for k, p in _PLACE_WORD.items() if p.search(low))
    return Directive(
        "cancel",
        body=low,
        new=mentions(low),
        every=bool(_ALL.search(low)),
        first=bool(_FIRST.search(low)),
        family=family,
        place_kinds=places,
    )


def _plural(kind: str, n: int) -> str:
    return (
        kind
        if n == 1
        else {"robot": "robots", "task": "tasks", "depot": "depots"}.get(kind, "nodes")
    )


def write_mention(kind: str, ids: tuple[int, ...]) -> str:
    """A mention in plain words: ``robot 3``, ``tasks 4 and 5``, ``depots 0, 1 and 2``."""
    words = [str(i) for i in ids]
    listed = words[0] if len(words) == 1 else ", ".join(words[:-1]) + " and " + words[-1]
    return f"{_plural(kind, len(ids))} {listed}"


def replace_ids(
    text: str, new: tuple[Mention, ...], new_text: str, old: tuple[Mention, ...] = ()
) -> str | None:
    """``text`` with the mentions ``new`` (found in ``new_text``) put in, or None if ``text``
    has no mention they could replace (see ``replace`` in the module's docstring)."""
    targets = mentions(text)
    edits: list[tuple[int, int, str]] = []
    for robots in (True, False):
        incoming = [m for m in new if (m.kind == "robot") == robots]
        if not incoming:
            continue
        outgoing = [m for m in old if (m.kind == "robot") == robots]
        same = [m for m in targets if (m.kind == "robot") == robots]
        if outgoing:
            gone = {i for m in outgoing for i in m.ids}
            same = [m for m in same if gone & set(m.ids)]
        if not same:
            return None
        spot = same[-1]
        words = new_text[incoming[0].start : incoming[-1].end]
        if outgoing and not set(spot.ids) <= gone:  # "robots 3, 4 and 5 - robot 6, not 4"
            ids = [i for i in spot.ids if i not in gone]
            at = min(k for k, i in enumerate(spot.ids) if i in gone)
            ids[at:at] = [i for m in incoming for i in m.ids]
            words = write_mention(spot.kind, tuple(dict.fromkeys(ids)))
        edits.append((spot.start, spot.end, words))
    return rewrite(text, edits)


def widen_ids(text: str, more: tuple[Mention, ...]) -> str | None:
    """``text`` with the ids of ``more`` added to the last mention of their kind (robots to
    robots, places to places), or None if it has none."""
    edits: list[tuple[int, int, str]] = []
    targets = mentions(text)
    for robots in (True, False):
        extra = [i for m in more if (m.kind == "robot") == robots for i in m.ids]
        same = [m for m in targets if (m.kind == "robot") == robots]
        if not extra:
            continue
        if not same:
            return None
        spot = same[-1]
        kind = (
            spot.kind
            if all(m.kind == spot.kind for m in more if (m.kind == "robot") == robots)
            else None
        )
        if kind is None:  # "avoid depot 1. Task 5 too.": a list of two kinds of place
            words = (
                text[spot.start : spot.end]
                + " and "
                + " and ".join(write_mention(m.kind, m.ids) for m in more if m.is_place)
            )
        else:
            words = write_mention(kind, tuple(dict.fromkeys((*spot.ids, *extra))))
        edits.append((spot.start, spot.end, words))
    return rewrite(text, edits)


def narrow_ids(text: str, gone: tuple[Mention, ...]) -> str | None:
    """``text`` with the ids of ``gone`` taken out of the mentions that hold them; None if no
    mention holds them, ``""`` if a mention is left empty (the statement is withdrawn)."""
    out = set()
    edits: list[tuple[int, int, str]] = []
    for m in mentions(text):
        drop = {i for g in gone if (g.kind == "robot") == (m.kind == "robot") for i in g.ids}
        if drop & set(m.ids):
            out |= drop & set(m.ids)
            ids = tuple(i for i in m.ids if i not in drop)
            if not ids:
                return ""
            edits.append((m.start, m.end, write_mention(m.kind, ids)))
    return rewrite(text, edits) if edits else None


def rewrite(text: str, edits: list[tuple[int, int, str]]) -> str:
    """``text`` with each ``(start, end, words)`` span replaced (spans do not overlap)."""
    for start, end, words in sorted(edits, reverse=True):
        text = text[:start] + words + text[end:]
    return text
