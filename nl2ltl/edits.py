"""Edits of a rule statement's ids, as a correction asks for them: new ids in place of old
ones (:func:`replace_ids`), more ids in a mention (:func:`widen_ids`), ids taken out
(:func:`narrow_ids`), and the rules one sentence joins (:func:`rule_spans`).

Each edit works on the text of the statement, so the corrected statement reads as if it had been
written in its final form ("Robots 3 and 4 must avoid depot 1" less robot 4 reads "Robots 3 must
avoid depot 1" with its mention rewritten: "robot 3"), and the translator reads it so.

>>> replace_ids("Robot 6 must avoid depot 2.", mentions("depot 3"), "depot 3")
'Robot 6 must avoid depot 3.'
>>> narrow_ids("Robots 3 and 4 must avoid depot 1.", mentions("robot 4"))
'robot 3 must avoid depot 1.'
"""

from __future__ import annotations

import re
from collections.abc import Iterable

from nl2ltl.mentions import Mention, mentions

__all__ = [
    "NO_ENTRY",
    "RULE_WORD",
    "joined_rules",
    "narrow_ids",
    "replace_exception",
    "replace_ids",
    "rewrite",
    "rule_spans",
    "widen_ids",
    "without_exception",
    "without_inline_old",
    "write_mention",
]

#: The words of a rule: a piece of a sentence with one (and ids) states a rule of its own.
#: Bans written as a place's state rather than a verb: "robot 8 no entry to task 34".
NO_ENTRY = r"no (?:entry|access)|closed to|clear of"

RULE_WORD = re.compile(
    r"\b(?:must|never|not|avoid\w*|keep\w*|stay\w*|banned|barred|forbidden|prohibited|off limits"
    r"|out of|away from|before|after|then|until|once|first|precedes?|follows?|waits?|depends?"
    r"|prior to|ahead of|allowed|may|can|cant|cannot|wont|mustnt|shouldnt|dont|doesnt"
    rf"|{NO_ENTRY}|no go|no-go|off-limits)\b|n't\b"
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
    text: str,
    new: tuple[Mention, ...],
    new_text: str,
    old: tuple[Mention, ...] = (),
    *,
    whole: bool = False,
) -> str | None:
    """``text`` with the mentions ``new`` (found in ``new_text``) put in, or None if ``text``
    has no mention they could replace (see ``replace`` in the module's docstring). Without
    ``old``, the mention replaced is the last of its kind that shares an id with the new ones
    ("tasks 1 and 2 before task 6 - sorry, tasks 1 and 3"), else the last of its kind; with
    ``whole``, the list of mentions it ends ("task 1 or task 2") goes with it."""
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
        elif all(m.kind == "depot" for m in incoming):
            same = _outside_orders(text, same)  # a depot never goes into an order beside a ban
        if not same:
            return None
        coming = {i for m in incoming for i in m.ids}
        sharing = [m for m in same if coming & set(m.ids)] if not outgoing else []
        spot = sharing[-1] if sharing else same[-1]
        if whole and not outgoing:
            k = j = same.index(spot)
            while k > 0 and _LIST_GLUE.fullmatch(text[same[k - 1].end : same[k].start]):
                k -= 1
            while j + 1 < len(same) and _LIST_GLUE.fullmatch(text[same[j].end : same[j + 1].start]):
                j += 1
            spot = Mention(spot.kind, spot.ids, same[k].start, same[j].end)
        words = new_text[incoming[0].start : incoming[-1].end]
        if outgoing and not set(spot.ids) <= gone:  # "robots 3, 4 and 5 - robot 6, not 4"
            ids = [i for i in spot.ids if i not in gone]
            at = min(k for k, i in enumerate(spot.ids) if i in gone)
            ids[at:at] = [i for m in incoming for i in m.ids]
            if robots:  # a list of robots as if written in its final form: in ascending order
                ids.sort()
            words = write_mention(spot.kind, tuple(dict.fromkeys(ids)))
        edits.append((spot.start, spot.end, words))
    return rewrite(text, edits)


def _outside_orders(text: str, places: list[Mention]) -> list[Mention]:
    """``places`` less the tasks of a precedence that ``text`` joins to a ban ("robot 0 may not
    use depot 3, and task 6 must precede task 8": not task 6 or task 8)."""
    spans = rule_spans(text)
    if len(spans) < 2:
        return places
    orders = [(a, b) for a, b in spans if all(m.kind == "task" for m in mentions(text[a:b]))]
    return [m for m in places if not any(a <= m.start < b for a, b in orders)]


#: What joins the mentions of one list ("task 1 or task 2", "depot 1, and depot 2").
_LIST_GLUE = re.compile(r"\s*(?:,\s*)?(?:(?:and|or|nor)\s+)?(?:(?:to|into|from|in)\s+)?", re.I)


#: An exception word right before a mention: the ids it names are left out, not the rule's.
_EXCEPTED = re.compile(
    r"\b(?:except(?:\s+for)?|but\s+not|other\s+than|apart\s+from|aside\s+from|excluding|save"
    r"\s+for|not)\s*$",
    re.I,
)


#: An exception of bare numbers ("robots 0-5 except 1"), of the kind of the list before it.
_EXCEPTED_BARE = re.compile(
    r"\b(?:except(?:\s+for)?|but\s+not|other\s+than|apart\s+from|excluding)\s+"
    r"(?P<ids>#?\d+(?:\s*(?:,|and|or)\s*#?\d+)*)\b(?!\s*(?:[-:.]\d|%))",
    re.I,
)


def replace_exception(text: str, new: tuple[Mention, ...]) -> str | None:
    """``text`` with the ids of ``new`` in place of its last exception of their kind ("every
    robot except robot 4" with robot 3: "every robot except robot 3"); None where it has none."""
    robots = {m.kind == "robot" for m in new}
    if len(robots) != 1:
        return None
    held = [
        m
        for m in mentions(text)
        if (m.kind == "robot") in robots and _EXCEPTED.search(text, 0, m.start)
    ]
    if not held:
        bare = list(_EXCEPTED_BARE.finditer(text))  # "robots 0-5 except 1": the bare ids
        if not bare:
            return None
        ids = tuple(i for m in new for i in m.ids)
        return rewrite(
            text, [(bare[-1].start("ids"), bare[-1].end("ids"), write_mention(new[0].kind, ids))]
        )
    spot = held[-1]
    ids = tuple(i for m in new for i in m.ids)
    kind = new[0].kind if all(m.kind == new[0].kind for m in new) else spot.kind
    return rewrite(text, [(spot.start, spot.end, write_mention(kind, ids))])


def without_exception(text: str, named: tuple[Mention, ...] = ()) -> str | None:
    """``text`` without its last exception ("robots 20-24 are barred from depot 3, except robot
    22": "robots 20-24 are barred from depot 3"), or the last that names an id of ``named``;
    None where it has none."""
    ids = {i for m in named for i in m.ids}
    found = mentions(text)
    for m in reversed(found):
        cue = _EXCEPTED.search(text, 0, m.start)
        if cue is None or (ids and not ids & set(m.ids)):
            continue
        at = cue.start()
        end = m.end
        if text[:at].rstrip().endswith(","):
            at = text[:at].rstrip().rfind(",")
        rest = text[end:]
        if at > 0 and text[at] == "," and rest.lstrip().startswith(","):
            rest = rest.lstrip()[1:]  # "robots 0-9, but not robot 3, are barred": one comma
        return re.sub(r"\s+(?=[\s,.;!?])", "", text[:at] + rest)
    return None


def widen_ids(text: str, more: tuple[Mention, ...]) -> str | None:
    """``text`` with the ids of ``more`` added to the last mention of their kind (robots to
    robots, places to places), or None if it has none."""
    edits: list[tuple[int, int, str]] = []
    targets = mentions(text)
    for robots in (True, False):
        extra = [i for m in more if (m.kind == "robot") == robots for i in m.ids]
        same = [m for m in targets if (m.kind == "robot") == robots]
        kept = [m for m in same if not _EXCEPTED.search(text, 0, m.start)]
        if robots and extra and not kept and same and set(extra) <= set(same[-1].ids):
            spot = same[-1]  # "all robots except 3 and 4. Robot 4 too.": out of the exception
            left = tuple(i for i in spot.ids if i not in extra)
            if not left:
                return None
            edits.append((spot.start, spot.end, write_mention(spot.kind, left)))
            continue
        same = kept or same  # "robots 4 to 7 except robot 6. Add robot 8.": not the exception
        if not extra:
            continue
        if not same:
            return None
        spot = same[-1]
        lists = [m for m in same if len(m.ids) > 1 and m.kind == "task"]
        if not robots and lists and all(m.kind == "task" for m in (*same, *more)):
            spot = lists[-1]  # "tasks 4, 5 and 6 must precede task 19. Plus task 7.": the list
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
            ids = tuple(dict.fromkeys((*spot.ids, *extra)))
            words = write_mention(kind, tuple(sorted(ids)) if robots else ids)  # robot by robot
        edits.append((spot.start, spot.end, words))
    return rewrite(text, edits)


def narrow_ids(text: str, gone: tuple[Mention, ...]) -> str | None:
    """``text`` with the ids of ``gone`` taken out of the mentions that hold them; None if no
    mention holds them, ``""`` if a mention is left empty (the statement is withdrawn)."""
    out = set()
    edits: list[tuple[int, int, str]] = []
    found = mentions(text)
    excepted = {
        (m.kind == "robot", i) for m in found if _EXCEPTED.search(text[: m.start]) for i in m.ids
    }
    for m in found:
        drop = {i for g in gone if (g.kind == "robot") == (m.kind == "robot") for i in g.ids}
        drop -= {i for r, i in excepted if r == (m.kind == "robot")}  # out of the rule already
        if _EXCEPTED.search(text[: m.start]):
            continue  # "every robot except robot 2": not a list of the rule's own ids
        if drop & set(m.ids):
            out |= drop & set(m.ids)
            ids = tuple(i for i in m.ids if i not in drop)
            if not ids:
                listed = _without_list_member(text, m)
                if listed is not None:  # "task 4 and task 5" less task 5
                    return narrow_ids(listed, gone) or listed
                return _without_clause(text, m)
            edits.append((m.start, m.end, write_mention(m.kind, ids)))
    return rewrite(text, edits) if edits else None


def _without_list_member(text: str, gone: Mention) -> str | None:
    """``text`` without the mention ``gone`` where it is one of a list of mentions of its kind
    ("task 4 and task 5", "depot 1, depot 2 or depot 3"); None where it stands alone."""
    same = [m for m in mentions(text) if (m.kind == "robot") == (gone.kind == "robot")]
    k = next(i for i, m in enumerate(same) if m.start == gone.start)
    if k > 0 and _LIST_GLUE.fullmatch(text[same[k - 1].end : gone.start]):
        return text[: same[k - 1].end] + text[gone.end :]
    if k + 1 < len(same) and _LIST_GLUE.fullmatch(text[gone.end : same[k + 1].start]):
        return text[: gone.start] + text[same[k + 1].start :]
    if 0 < k < len(same) - 1 and _CHAIN_GLUE.fullmatch(text[gone.end : same[k + 1].start]):
        return text[: gone.start] + text[same[k + 1].start :]  # "task 3, then task 4, then 5"
    return None


#: What joins the tasks of a chain ("task 3, then task 4").
_CHAIN_GLUE = re.compile(r"\s*,?\s*(?:and\s+)?then\s+|\s*(?:->|\u2192)\s*", re.I)


#: Where one sentence joins two rules ("robot 4 must avoid task 9, and robot 5 must ...").
_RULE_JOIN = re.compile(
    r",?\s*;\s*|,\s*(?:and|but|while|plus)\s+|,?\s+and\s+(?=(?:robots?|bots?|units?|r)\s*-?\d)"
    r"|,\s+(?=(?:robots?|bots?|units?|r)\s*-?\d)|(?:\s+and|,)\s+(?=(?:tasks?|t)\s*-?\d+\s+(?:must|has"
    r"|should|needs|comes|goes|is|before|after|precedes|follows))",
    re.I,
)


#: "robot 9, not robot 8, must ...", "robot 9 (not robot 8) must ...": the old ids set off
#: right after the new ones.
_INLINE_OLD = re.compile(r"\s*[,(]\s*(?:not|rather than|instead of)\s+", re.IGNORECASE)
_INLINE_END = re.compile(r"\s*[,)]")
_RULE_VERB_NEXT = re.compile(
    r"\s*(?:must|should|shall|has to|have to|needs? to|is to|are to|may not|can'?t|cannot"
    r"|mustn'?t|shouldn'?t|never|is not|isn'?t|are not|aren'?t|will not|won'?t|stays?|keeps?"
    r"|avoids?|out\s+of|away\s+from|off|clear\s+of|from)\b",
    re.IGNORECASE,
)


def without_inline_old(text: str) -> str:
    """``text`` without the robots it corrects in passing ("Robot 9, not robot 8, must stay away
    from task 2" reads as "Robot 9 must stay away from task 2"): the robots set off by commas or
    brackets after "not" or "instead of", right after the robots that are the subject (or the
    object: "keep robot 3, not robot 2, out of depot 1") of its rule and before the rule's verb.
    Elsewhere "X, not Y" states a rule ("bot 18 may do T26, not T23") and stays."""
    found = mentions(text)
    if len(found) < 2 or found[0].kind != "robot" or found[1].kind != "robot":
        return text
    a, b = found[0], found[1]
    lead = _INLINE_OLD.match(text, a.end)
    end = _INLINE_END.match(text, b.end)
    if lead is None or lead.end() != b.start or end is None:
        return text
    if ("(" in lead[0]) != (")" in end[0]) or not _RULE_VERB_NEXT.match(text, end.end()):
        return text
    return text[: a.end] + text[end.end() :]


def rule_spans(text: str) -> list[tuple[int, int]]:
    """Where ``text`` states rules of their own, joined in one sentence ("robot 2 must avoid
    depot 1 and task 4 must precede task 5"): one span per rule, or one for the whole text."""
    pieces, pos = [], 0
    for j in _RULE_JOIN.finditer(text):
        pieces.append((pos, j.start()))
        pos = j.end()
    pieces.append((pos, len(text)))
    good = len(pieces) > 1 and all(
        mentions(text[a:b]) and RULE_WORD.search(text[a:b].lower()) for a, b in pieces
    )
    return pieces if good else [(0, len(text))]


#: A rule of its own, or one that says the rule before holds for more ids ("and so does robot
#: 5", "and robot 5 too").
_RULE_OR_ALSO = re.compile(
    RULE_WORD.pattern + r"|\bso (?:does|do|must|should|may|can|is|are)\b|\b(?:too|as well)\b"
)


#: Where one subject's rules join as verb phrases ("robot 0 must not enter depot 3 and must not
#: visit task 2", "task 70 must be done before task 71 and before task 72"): before the second.
_MODAL = (
    r"(?:must|mustn'?t|should(?:n'?t)?|can'?t|cannot|may not|never|has to|have to|needs? to"
    r"|is not|isn'?t|before|after)\b"
)
_VERB_JOIN = re.compile(rf",?\s+(?:and|but)\s+(?:also\s+)?(?={_MODAL})", re.I)
_VERB = re.compile(rf"\b{_MODAL}", re.I)


def _without_verb_phrase(text: str, gone: Mention) -> str:
    """``text`` without the verb phrase that holds ``gone``, where one subject's rules join as
    verb phrases; ``""`` where they do not."""
    cuts = list(_VERB_JOIN.finditer(text))
    verb = _VERB.search(text)
    if not cuts or verb is None or verb.start() > cuts[0].start():
        return ""
    bounds = [verb.start(), *(c.end() for c in cuts)]
    ends = [*(c.start() for c in cuts), len(text)]
    phrases = [(a, b) for a, b in zip(bounds, ends, strict=True)]
    keep = [text[a:b].strip(" ,.") for a, b in phrases if not a <= gone.start < b]
    if len(keep) == len(phrases) or not all(mentions(k) for k in keep):
        return ""
    return f"{text[: verb.start()].strip()} {' and '.join(keep)}."


def _without_clause(text: str, gone: Mention) -> str:
    """``text`` without the rule of its sentence that holds ``gone`` (all of whose ids go),
    where the sentence joins rules of their own; ``""`` (withdrawn) where it does not."""
    if _VERB_JOIN.search(text):
        return _without_verb_phrase(text, gone)
    pieces, pos = [], 0
    for j in _RULE_JOIN.finditer(text):
        pieces.append((pos, j.start(), j.end()))
        pos = j.end()
    pieces.append((pos, len(text), len(text)))
    if len(pieces) < 2 or not all(_RULE_OR_ALSO.search(text[a:b].lower()) for a, b, _ in pieces):
        return ""
    keep = [(a, b) for a, b, _ in pieces if not a <= gone.start < b]
    if len(keep) == len(pieces) or not all(mentions(text[a:b]) for a, b in keep):
        return ""
    return joined_rules(text[a:b] for a, b in keep)


def joined_rules(rules: Iterable[str]) -> str:
    """The rules of a sentence, the rest of it once some went, joined again: "Robot 3 must
    avoid depot 1, and task 4 must precede task 5." (``""`` for none).

    >>> joined_rules(["robot 3 must avoid depot 1,", " task 4 must precede task 5."])
    'Robot 3 must avoid depot 1, and task 4 must precede task 5.'
    """
    out = ", and ".join(r.strip(" ,.") for r in rules)
    return out[0].upper() + out[1:] + "." if out else ""


def rewrite(text: str, edits: list[tuple[int, int, str]]) -> str:
    """``text`` with each ``(start, end, words)`` span replaced (spans do not overlap)."""
    for start, end, words in sorted(edits, reverse=True):
        text = text[:start] + words + text[end:]
    return text
