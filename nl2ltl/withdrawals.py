"""Statements that withdraw rules or corrections: which rules a withdrawal names
(:func:`parse_cancel`: "scratch that", "delete rule 2", "forget everything about robot 4",
"ignore the ordering part"), a withdrawal of a correction rather than of a rule
(:func:`parse_undo`: "forget the change", "depot 3 was right") and the rule a withdrawal keeps
("just the first one", :data:`KEEP_ONLY`).

>>> parse_cancel("delete rule 2.").item
2
>>> parse_undo("no, forget the change, depot 3 was right.").new[0].ids
(3,)
"""

from __future__ import annotations

import re
from dataclasses import replace

from nl2ltl import correction_cues as cues
from nl2ltl import which_rule_cues as which
from nl2ltl.correction_cues import only_ids
from nl2ltl.directive import BARE_KIND, Directive
from nl2ltl.mentions import Mention, mentions

__all__ = ["KEEP_ONLY", "NO", "UNCANCEL", "UNDO_LEAD", "parse_cancel", "parse_undo"]


#: "just the first one", "only the last rule", "keep the first rule, drop the others": the rule
#: kept, the others withdrawn.
KEEP_ONLY = re.compile(
    r"^(?:just|only|keep only|keep just|only keep|just keep|keep)\s+the\s+(first|second|third"
    r"|last)(?:\s+(?:one|rule|part|bit|ban|order(?:ing)?))?(?:\s+(?:then|please|actually))?"
    r"(?:\s*[,;]?\s*(?:and\s+)?(?:drop|delete|scrap|remove|ignore|forget|lose|bin|cancel)\s+(?:the"
    r"\s+)?(?:others|rest|other ones|other rules))?[\s.!]*$"
)


#: "no" before a withdrawal ("actually no, forget it").
NO = re.compile(r"no+\b[\s,.!-]*")


#: A withdrawal taken back ("actually no, un-cancel it", "reinstate that rule", "it stands after
#: all").
UNCANCEL = re.compile(
    r"\b(?:un-?cancel|un-?scratch|reinstate|restore|bring\s+back)\s+(?:it|that|this|the\s+rule)\b"
    r"|\b(?:withdraw|cancel|undo|scratch|forget|ignore)\s+(?:the|that|my)\s+(?:withdrawal"
    r"|cancell?ation)\b"
    r"|\b(?:it|that|the\s+rule)\s+(?:stands|still\s+stands|stays)\s+after\s+all\b",
    re.IGNORECASE,
)


def parse_undo(low: str) -> Directive | None:
    """ "No, forget the change, depot 3 was right": every piece a withdrawal of a correction or
    ids said to have been right; an ``undo``, else None."""
    pieces = [p for p in re.split(r"[,;]|\s+[-\u2013\u2014]+\s+", low) if p.strip(" .!")]
    found: list[Mention] = []
    bare = 0
    for piece in pieces:
        piece = piece[cues.INTERJECTION.match(piece).end() :]  # type: ignore[union-attr]
        while (lead := cues.STRONG.match(piece) or cues.WEAK.match(piece)) and lead.end():
            piece = piece[lead.end() :]
        if not piece.strip(" .!") or cues.UNDO.match(piece.strip()):
            continue
        if UNDO_LEAD.fullmatch(piece.strip(" .!")):
            bare += 1  # "no, never mind, depot 3 was right": with the ids said to be right
            continue
        right = cues.WAS_RIGHT.match(piece.strip())
        said = (right["ids"] or right["ids2"]) if right else ""
        number = re.fullmatch(r"#?(\d{1,3})", said.strip()) if right else None
        if number:  # "actually 12 was right all along": the number the fix replaced
            found.append(Mention(BARE_KIND, (int(number[1]),), 0, 0))
            continue
        if right is None or not mentions(said) or not only_ids(said):
            return None
        found += mentions(said)
    if not found and (bare or not any(cues.UNDO.search(p.strip()) for p in pieces)):
        return None
    return Directive("undo", body=low, new=tuple(found))


#: The words before "depot 3 was right" that withdraw the correction it restores.
UNDO_LEAD = re.compile(
    r"no+|nope|never ?mind|nvm|(?:scratch|scrap|forget|ignore|disregard) (?:that|it)|my mistake"
    r"|oops|(?:the )?original(?: one| rule| version| order)? (?:stands|stays|holds)"
)


#: "that order", "this order": the instruction just given, not an order of tasks.
_THAT_ORDER = re.compile(r"\b(?:that|this|my last|my previous|the last) order\b(?!\s*#?\d)")

#: "except" after "everything": what follows names the rules that stay.
_SPARE = re.compile(r"\s*\b(?:except(?: for)?|but not|other than|apart from|save for|bar)\s+")


#: "strike the crane bot rule": a rule named by words of its own text.
_DESCRIBED = re.compile(
    r"\bthe\s+(?P<words>[a-z][a-z -]{1,40}?)\s+(?:rule|ban|restriction|instruction|one)s?\b"
)

#: Words of a description that say which rule without being its text: kinds, places, order.
_NOT_OWN = frozenset(
    (
        "robot", "robots", "bot", "bots", "task", "tasks", "depot", "depots", "ordering",
        "order", "precedence", "safety", "first", "second", "third", "last", "previous",
        "earlier", "other", "same", "whole", "entire", "above", "new", "old", "wrong", "bad",
        "incorrect", "mistaken", "latest", "recent", "final", "middle", "extra", "both", "all",
        "these", "those", "two", "three", "four", "only", "just", "said", "stated", "mentioned",
        "ban", "bans", "place", "places", "sequence", "chain", "list", "below", "one",
    )
)  # fmt: skip


def _own_words(low: str) -> tuple[str, ...]:
    """The words a cancel names its rule by that are neither ids nor kinds ("the crane bot
    rule": crane); empty where it has none."""
    m = _DESCRIBED.search(low)
    if m is None or mentions(m["words"]):
        return ()
    words = re.findall(r"[a-z]+", m["words"])  # "loading-bay": loading, bay
    return tuple(w for w in words if w not in _NOT_OWN and len(w) > 2)


#: "disregard my message": every rule of the message.
_WHOLE_MESSAGE = re.compile(
    r"\b(?:my|this|the|that)\s+(?:whole\s+|entire\s+)?(?:message|note|post|e-?mail)\b"
)


#: "scratch the exception": of a rule, its exception (the rule stands for every id it names).
_THE_EXCEPTION = re.compile(r"\b(?:the|that|this|its)\s+(?:exception|exemption|carve[\s-]?out)s?\b")


def parse_cancel(low: str) -> Directive:
    """The withdrawal ``low`` makes (it opens with a cancel word): what it names."""
    low = re.sub(r"[,;]?\s*(?:but|and)?\s*\bkeep\b.*$", "", low)  # "..., keep the second": stays
    if _THE_EXCEPTION.search(low):
        return Directive("cancel", body=low, new=mentions(low), part="exception")
    spare = _SPARE.search(low)
    if spare and which.ALL.search(low[: spare.start()]) and low[spare.end() :].strip(" .!"):
        kept = parse_cancel("drop " + low[spare.end() :])  # "everything except the depot rule"
        return replace(kept, body=low, every=True, first=False, spare=True)
    told = _THAT_ORDER.sub(" ", low)  # "belay that order": the instruction, of any kind
    family = (
        "safety" if which.BAN.search(low) else "sequential" if which.ORDERING.search(told) else ""
    )
    places = tuple(k for k, p in which.PLACE_WORD.items() if p.search(low))
    item, ordinal, part = which.ITEM.search(low), which.ORDINAL.search(low), which.PART.search(low)
    items = which.ITEMS.search(low)
    counted = which.COUNTED.search(low)
    if item or ordinal or items or counted:
        family = ""  # "delete rule 2": the number says which, whatever its kind
    if items:
        numbers = tuple(int(n) for n in re.findall(r"\d+", items[0]))
    elif counted:
        n = which.COUNTS[counted["n"]]
        numbers = tuple(range(-n, 0)) if counted["end"] != "first" else tuple(range(1, n + 1))
    else:
        numbers = ()
    return Directive(
        "cancel",
        body=low,
        new=mentions(low),
        every=bool(which.ALL.search(low) or _WHOLE_MESSAGE.search(low)),
        first=bool(which.FIRST.search(low)),
        family=family,
        place_kinds=places,
        item=int(item[1])
        if item
        else which.ORDINALS[ordinal[1] or ordinal[2]]
        if ordinal
        else None,
        part=part[1] if part else "",
        items=numbers,
        words=() if item or ordinal or items or counted else _own_words(low),
    )
