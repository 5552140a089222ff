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
from dataclasses import dataclass, replace
from typing import Literal

from nl2ltl.edits import (
    RULE_WORD,
    narrow_ids,
    replace_ids,
    rule_spans,
    widen_ids,
    write_mention,
)
from nl2ltl.mentions import Mention, mentions

__all__ = [
    "BARE_KIND",
    "Directive",
    "narrow_ids",
    "parse_directive",
    "replace_ids",
    "rule_spans",
    "widen_ids",
    "write_mention",
]

Kind = Literal["cancel", "replace", "narrow", "widen", "restate", "reverse"]

_INTERJECTION = re.compile(
    r"^(?:[-\u2013\u2014\u2022\u00b7*\s,.(]|\[[^\]]{0,20}\]|\d{1,2}:\d{2}\b"
    r"|(?:oh|oops|whoops|hmm+|ah|er+|um+|wait|hang on|and|but|ok|okay|also"
    r"|so|ugh|on (?:second|further) thoughts?|on reflection|come to think of it|thinking about it"
    r"|having thought about it|(?:in|on|for|about|re|regarding) (?:the|my) (?:first|second|third"
    r"|last|previous|earlier) (?:rule|one|item|line|note|ban)(?: (?:above|before))?)\b)*"
)
#: Words that correct what was just said, with ids after them ("no, depot 3").
_STRONG = re.compile(
    r"(?:no(?:\s+no)*(?=\s*[,!.:;-]|\s+wait\b|\s+(?:(?:depots?|tasks?|jobs?|nodes?)\s*#?|[td]-?)\d+"
    r"[\s.!]*$)|nope"
    r"|correction|edit(?=\s*:)|i mean|i meant"
    r"|make (?:that|it)|make (?:the|my) (?:first|second|third|last|previous) (?:rule|one)"
    r"(?: (?:read|say|be|into))?"
    r"|change (?:that|it) to|that should (?:be|read|say)|(?:it|that) should have been"
    r"|should (?:be|have been|read|say)|or rather|rather|let me correct (?:that|this|myself)"
    r"|fix(?: that)?"
    r"|let'?s (?:say|make (?:that|it))|let us say)\b[\s,:!.-]*"
)
#: Softer words, a correction only when what follows is no more than ids ("sorry, depot 3").
_WEAK = re.compile(
    r"(?:actually|sorry|apologies|my bad|my mistake|oops|typo|auto-?correct(?:ed)?|wrong (?:robot"
    r"|depot|task|one|number|id|place))\b[\s,:!.-]*(?:(?:i )?(?:mean|meant)"
    r"\b[\s,:]*)?"
)
_CANCEL_STRONG = re.compile(
    r"(?:please\s+)?(?:scratch|strike|forget|disregard|never ?mind|nvm|undo|retract|withdraw"
    r"|don'?t (?:worry|bother)"
    r" about|take (?:that|it|this)"
    r" back|i take (?:that|it|this) back|ignore what i said|(?:that'?s|that is|that was)"
    r" (?:wrong|incorrect|a mistake|not right))\b(?!\s+about\s+\w+ing\b)"
)
_CANCEL_WEAK = re.compile(
    r"(?:please\s+)?(?:delete|remove|drop|ignore|cancel|void|skip|don'?t (?:worry|bother) about"
    r"|no need for)\s+(?=(?:that|this|it|those|these|the|my|what|everything|all|both|last"
    r"|previous|above|earlier|rules?|items?|points?|lines?|numbers?|no\.|#)\b)"
)
_CANCEL_PASSIVE = re.compile(
    r"\b(?:that|this|it|both(?: of (?:those|them|these))?|all of (?:those|them|these)|those|these"
    r"|the [\w\s]{0,40}?(?:rule|ban|one|note|instruction|restriction|order"
    r"|ordering|sequence|constraint|line|request)s?(?:\s+(?:about|on|for|of|regarding|concerning)"
    r"\s+[\w\s]{1,30}?)?)\s+(?:(?:is|are|was|were|has been|have been)\s+"
    r"(?:cancel+ed|void|withdrawn|off|scrapped|dropped|removed)\b|no longer appl(?:y|ies)"
    r"|(?:doesn'?t|does not|don'?t|do not) apply)"
)
#: "Robot 5 too.", "Add depot 2 to that.": more ids for the rule just stated.
_WIDEN = re.compile(
    r"\b(?:too|as well|also|add|added|include|included|likewise|ditto|same (?:rule|here|again)"
    r"|(?:the )?same applies to|extend (?:that|this|it|the rule|the ban) to"
    r"|apply (?:that|this|it|the same)(?: rule| ban)? to"
    r"|(?:that|this|it) (?:goes|applies) for|(?:that|this|it) applies to|nor|neither)\b"
)
_WIDEN_WORDS = re.compile(
    r"\b(?:too|as well|add|added|include|included|to (?:that|it|the list"
    r"|them)|is|are|please|also|likewise|ditto|same|rule|here|again|for|applies|goes|that"
    r"|this|it|to|nor|neither|can|may|must|should|does|will|shall|oh|extend|apply|the)\b"
)
_REVERSE = re.compile(
    r"\b(?:backwards?|(?:the )?other way (?:round|around)|(?:the )?wrong way (?:round|around)"
    r"|the (?:opposite|reverse)|reversed|swap(?:ped)? (?:them|those|it|that|the two|the order)"
    r"|flip(?:ped)? (?:them|those|it|that|the order)|mixed (?:them|those|it|that) up"
    r"|switch(?:ed)? (?:them|those|it|that|the two|the order)(?: (?:round|around))?"
    r"|inverted|reverse the (?:first|second|last|previous) (?:one|rule|order(?:ing)?)"
    r"|reverse (?:that|it|this|those|them"
    r"|the order(?:ing)?|the chain|the sequence))\b"
)
_ALL = re.compile(
    r"(?<!after )(?<!at )\b(?:all|everything|every|both|each|(?:my|the|those|these) (?:notes"
    r"|rules|bans|instructions|restrictions|orderings))\b"
)
#: "the last rule", "the first one" of a statement that joins several rules: only that one.
_PART = re.compile(r"\bthe (first|last) (?:rule|one|ban|instruction|bit|part|order(?:ing)?)\b")
#: "Change robot 3 to robot 4", "swap depot 1 for depot 2": old ids, then new ones.
_CHANGE = re.compile(
    r"^(?:please\s+)?(?:change|switch|swap|replace|turn|make)\s+(?P<old>.+?)\s+(?:to|with|for|into)"
    r"\s+(?P<new>.+?)[\s.!]*$"
)
#: A correction that is only an ordering word ("sorry, I mean before"): the order turned round.
_ORDER_ONLY = re.compile(r"^(?:before|after|the other way|first|second)[\s.!]*$")
_FIRST = re.compile(
    r"\bfirst (?:rule|one|note|instruction|line|ban|order(?:ing)?|precedence|chain|item|point"
    r"|bullet)\b"
)
_BAN = re.compile(
    r"\b(?:ban|banned|bans|restriction|prohibition|exclusion|keep-?out|no-?go"
    r"|avoid\w*|block|lock-?out)\b"
)
_ORDERING = re.compile(
    r"\b(?:order(?:ing)?(?!\s*#?\d)|sequence|precedence|chain|prerequisite"
    r"|dependency|before|after(?!\s+all))\b"
)
_PLACE_WORD = {
    "depot": re.compile(r"\b(?:depots?|warehouses?|bases?|hubs?)\b(?!\s*#?\d)"),
    "task": re.compile(r"\b(?:tasks?|jobs?|deliver(?:y|ies))\b(?!\s*#?\d)"),
}
#: "X, not Y", "X instead of Y", "not Y but X": the ids after the word are the old ones.
_OLD_WORD = re.compile(r"\b(?:not|instead of|rather than|in place of)\b")


def _old_word(body: str) -> re.Match[str] | None:
    """ "not" (or "instead of" ...) right before ids, where the old ids follow ("..., not depot
    2"), not the "not" of a rule ("must not go to task 4")."""
    for m in _OLD_WORD.finditer(body):
        after = mentions(body[m.end() :])
        if after and not body[m.end() : m.end() + after[0].start].strip(" the"):
            return m
    return None


#: "not robot 4", "except robot 4", "leave robot 4 out": ids taken out of the target.
_NARROW = re.compile(
    r"^(?:but\s+)?(?:not|except(?: for)?|without|minus|excluding|leave out|leave|drop|remove"
    r"|take out|take|exclude|strike)\b"
)
#: "Correction on the first rule: add robot 8": which rule, before what the correction says.
_ABOUT_RULE = re.compile(
    r"(?:(?:on|to|for|about|of)\s+(?:the\s+|my\s+)?(?:first|second|third|last|previous|earlier)"
    r"\s+(?:rule|one|item|line|note)\s*[:,-]?\s*)?"
)
#: "Robot 5 is exempt": the ids leave the rule they were named in.
_EXEMPT = re.compile(
    r"\b(?:is|are)\s+(?:exempt(?:ed)?|excluded|an exception|exceptions|not included|left out"
    r"|not affected|not part of (?:that|this|it))\b"
    r"|\b(?:is|are)\s+(?:fine|ok|okay|alright|all right)(?=[\s,.!]*(?:though|tho|actually|after all"
    r"|(?:ignore|scratch|forget|drop) (?:that|this|it)|$))"
    r"|\b(?:doesn'?t|does not|don'?t|do not|needn'?t)\s+(?:need|have)\s+to"
    r"(?:\s+(?:avoid it|do that|either|after all))?(?=[\s,.!]*$)"
)
#: The verbs of a rule: a statement with one states a rule, not only a correction of ids.
_RULE_VERB = re.compile(
    r"\b(?:must|never|avoid\w*|keep\w*|stay\w*|banned|barred|forbidden|before|after|precedes?"
    r"|follows?|waits?|enter\w*|visit\w*|go(?:es)?|use)\b|n't\b"
)
#: Where a correction's own words name the rule it corrects ("the first rule is for robot 10,
#: not robot 9"): words that say which, not a rule.
_WHICH_RULE = re.compile(
    r"\b(?:the (?:first|second|last|previous|earlier|other) (?:rule|one|ban|order(?:ing)?)|that"
    r"|it|this|the rule|the ban)\s+(?:is|was|should be|was meant|is meant)\s+(?:for|about|on)?\b"
)
#: Words after a narrowing that say nothing more ("drop robot 2 from that", "not robot 1
#: though", "except robot 4, forgot to say").
_NARROW_TAIL = re.compile(
    r"\b(?:from|off|out of)\s+(?:that|it|this|them|there|the)(?:\s+(?:list|rule|ban|chain"
    r"|sequence|order(?:ing)?|(?:last|first"
    r"|second|previous|earlier) (?:one|rule|ban)|above|order|one))?\b"
    r"|\b(?:out|off|though|tho|either|forgot to (?:say|mention)"
    r"|i forgot|sorry|please|as well|actually|by the way|btw|for the record|to be clear"
    r"|(?:ignore|scratch|forget|drop) (?:that|this|it)(?: one| rule| part)?"
    r"|(?:on|for|from) (?:the|that|this) (?:\w+ )?(?:rule|ban|one|list))\b"
)
#: "just task 2", "only robots 1 and 2": the new ids stand for all of the old ones of their kind.
_ONLY = re.compile(r"\b(?:just|only|solely)\b")
#: "instead" at the end of a restated rule ("robot 1 must avoid depot 3 instead").
#: An apology before a whole rule: the rule it stands for replaces the one just stated ("Sorry,
#: task 10 before 12"), unlike "actually", which adds one.
_SORRY = re.compile(r"(?:sorry|apologies|my bad|my mistake|oops|typo)\b")
_INSTEAD = re.compile(r"\binstead\b(?!\s+of)")
#: More ids after a correction word ("actually also robot 8", "sorry, robot 5 too").
_ALSO = re.compile(r"\b(?:also|too|as well|add|plus|include|either)\b")
#: A relation word before the new ids ("no wait, after task 2", "sorry, before task 7").
_RELATION = re.compile(
    r"^(?:it'?s\s+|it\s+is\s+|that'?s\s+)?(?:after|before|ahead of|prior to|following|from"
    r"|into|in|out of|away from|to|for|on)\s+"
)
#: The number of an item of a list, as a cancel names it ("delete rule 2", "scratch item 3").
_ITEM = re.compile(r"\b(?:rule|item|point|line|number|no\.|#)\s*#?(\d+)\b")
#: "delete rules 1 and 3", "items 2, 4": several items of a list.
_ITEMS = re.compile(
    r"\b(?:rules|items|points|lines|numbers|nos\.)\s*#?(\d+)((?:\s*(?:,|and|&)\s*#?\d+)+)\b"
)
#: "the last two rules", "the first 2 ones": that many rule statements from one end.
_COUNTED = re.compile(
    r"\bthe (?P<end>last|first|previous) (?P<n>two|three|four|2|3|4) (?:rules|ones|items|bans"
    r"|instructions|notes|lines|orderings)\b"
)
_COUNTS = {"two": 2, "three": 3, "four": 4, "2": 2, "3": 3, "4": 4}
_ORDINALS = {"second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6}
_ORDINAL = re.compile(
    r"\b(second|third|fourth|fifth|sixth) (?:rule|one|note|instruction|line|ban|item|point)\b"
)
_FILLER = re.compile(
    r"\b(?:and|or|the|too|also|as well|please|pls|instead|just|only|i mean|i meant|that is|then"
    r"|sorry|oops|my bad|my mistake|apologies|actually|though|tho|thanks|thx)\b"
    r"|[\s,.;:!?()'\"-]"
)


#: Words that name the rule a correction is for ("also robot 5 for the depot rule", "not robot
#: 4 on that ban"): no ids of their own.
_DESCRIPTION = re.compile(
    r"\b(?:for|to|on|in|of|from)\s+(?:the|that|this|my)\s+(?:(?:depot|task|safety|ordering|order"
    r"|precedence|first|second|third|last|previous|earlier|other|same)\s+)*(?:rule|ban|one|bans"
    r"|rules|restriction|list|order(?:ing)?|chain|sequence|instruction|note)\b"
)
#: "it was meant for robot 9", "that one should have been for depot 2": the ids the rule just
#: stated was for.
_MEANT_FOR = re.compile(
    r"^(?:(?:ignore|scratch|forget|disregard) (?:that|this|it)\s*[,;:-]?\s*)?"
    r"(?:it|that|this)(?:\s+(?:one|rule|ban|last one))?\s+(?:was|is|should be|should have been)"
    r"\s+(?:(?:meant|supposed to be|intended|actually|really)\s+)*(?:for|about)\s+(?P<new>.+)$"
)
#: "Robot 10, same rule as robot 11": more ids for the rule that names the others.
_SAME_AS = re.compile(
    r"^(?P<new>.+?)\s*[,:;-]?\s*(?:gets\s+|has\s+|follows\s+)?(?:the\s+)?same\s+(?:rule|ban"
    r"|restriction|thing|deal|order(?:ing)?)?\s*as\s+(?P<ref>.+?)[\s.!]*$"
)
#: "robot 4 should be robot 5": the first ids, then the ones in their place.
_SHOULD_BE = re.compile(
    r"^(?P<old>.+?)\s+(?:should|ought to|needs to|has to)\s+(?:be|have been|read|say)\s+"
    r"(?P<new>.+?)[\s.!]*$"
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
        item: the number of the rule a cancel names ("delete rule 2", "the second rule"): the
            item so numbered in a list of the message, else the rule stated in that place.
        whole: a replace whose new ids stand for every old one of their kind in the target's
            list ("actually just task 2"), not only for the last mention.
        part: ``"first"`` or ``"last"`` for a cancel of "the first rule" / "the last one": of a
            statement that joins several rules, only that rule goes.
        more: for a replace, the mentions that join the target besides ("make that depot 1 and
            robot 6 too": depot 1 replaces, robot 6 widens).
        items: for a cancel of several rules, their numbers ("delete rules 1 and 3"), or from
            the end, -1 the last ("the last two rules": -2 and -1).
        target: for a replace, narrow, widen or restate, the rule it names ("correction on the
            first rule: ..."): the list's item so numbered, else the rule stated in that place;
            -1 for the last.
    """

    kind: Kind
    body: str = ""
    new: tuple[Mention, ...] = ()
    old: tuple[Mention, ...] = ()
    every: bool = False
    first: bool = False
    family: str = ""
    place_kinds: tuple[str, ...] = ()
    item: int | None = None
    whole: bool = False
    part: str = ""
    more: tuple[Mention, ...] = ()
    items: tuple[int, ...] = ()
    target: int | None = None


def _lower(text: str) -> str:
    return text.lower().replace("\u2019", "'").replace("\u2018", "'")


def _only_ids(text: str) -> bool:
    """Whether ``text`` says nothing beyond its mentions ("depot 3", "robots 4 and 5 too") and
    words that name the rule it corrects ("for the depot rule")."""
    rest = _DESCRIPTION.sub(" ", text)
    for m in reversed(mentions(text)):
        rest = rest[: m.start] + " " + rest[m.end :]
    return not _FILLER.sub("", rest).strip()


#: Which rule a correction is for ("correction on the first rule: ...", "rule 1: make that
#: robot 5", "in the second rule, ..."): its number, or -1 for the last.
_RULE_REF = re.compile(
    r"(?:\b(?:on|to|for|of|in|about|re|regarding)\s+)?\b(?:(?:the|my)\s+(?P<ord>first|second|third"
    r"|fourth|fifth|last|previous)\s+(?:rule|one|item|line|ban|note|instruction|order(?:ing)?)"
    r"|(?:rule|item|point|line)\s*#?(?P<n>\d{1,2}))\b\s*[:,-]?\s*"
)
_PLACES_IN_LIST = {"first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5}


def parse_directive(text: str) -> Directive | None:
    """The correction or withdrawal a statement makes, or None (see the module's docstring)."""
    found = _parse_directive(text)
    if found is not None and found.kind in ("cancel", "reverse"):
        return found
    low = _lower(text)
    ref = _RULE_REF.search(low)
    if ref is None:
        return found
    aimed = _parse_directive(low[: ref.start()] + " " + low[ref.end() :])
    if aimed is None or aimed.kind in ("cancel", "reverse"):
        return found
    target = int(ref["n"]) if ref["n"] else _PLACES_IN_LIST.get(ref["ord"], -1)
    return replace(aimed, target=target)  # "correction on the first rule: add robot 8"


def _parse_directive(text: str) -> Directive | None:
    """:func:`parse_directive` without the rule a correction names."""
    low = _lower(text).strip()
    star = re.match(r"\*+(?=\w)", low)  # "*depot 2": the ids meant, written after a star
    if star and mentions(low) and _only_ids(low[star.end() :]):
        return Directive("replace", body=low, new=mentions(low))
    lead = _INTERJECTION.match(low).end()  # type: ignore[union-attr]
    apology = _SORRY.search(low[:lead]) is not None  # "oops, ..." goes with the interjections
    lead_words = low[:lead]
    low = low[lead:]
    tail = _TRAILING_APOLOGY.search(low)
    if tail and mentions(low[: tail.start()]):  # "depot 2, sorry": the apology goes in front
        low, apology = low[: tail.start()], True
    never = _NEVER_MIND_IDS.match(low)
    if never and mentions(never["rest"]) and _only_ids(never["rest"]):
        news = _shifted(mentions(never["rest"]), never.start("rest"))  # "never mind, depot 2"
        return Directive("replace", body=low, new=news)
    found = mentions(low)
    one_kind = len(found) == 1 or all(m.kind == "robot" for m in found)
    if re.search(r"\balso\W*$", lead_words) and found and one_kind and _only_ids(low):
        return Directive("widen", body=low, new=found)  # "oh also robot 5"
    weak = _WEAK.match(low)
    if weak and weak.end():  # "actually disregard my note on robot 12": the cancel it leads
        rest = low[weak.end() :].lstrip(" ,")
        if _CANCEL_STRONG.match(rest) or _CANCEL_WEAK.match(rest):
            low = rest
    digits = bool(re.search(r"\d", low))
    if _REVERSE.search(low) and (not digits or _STRONG.match(low) or low.startswith("i had")):
        family = "sequential" if _ORDERING.search(low) else ""
        first = bool(_FIRST.search(low) or re.search(r"\bthe first one\b", low))
        return Directive("reverse", body=low, family=family, first=first)  # "reverse the chain"
    meant = _MEANT_FOR.match(low.rstrip(" .!"))
    if meant and mentions(meant["new"]) and _only_ids(meant["new"]):
        news = _shifted(mentions(meant["new"]), meant.start("new"))  # "it was meant for robot 9"
        return Directive("replace", body=low, new=news)
    cancel = _CANCEL_STRONG.match(low) or _CANCEL_WEAK.match(low)
    if cancel or _CANCEL_PASSIVE.search(low):
        return _cancel(low)
    change = _CHANGE.match(low) or _SHOULD_BE.match(low) or _SAID_MEANT.match(low)
    change = change or _WAS_WRONG.match(low)
    if change:  # "change robot 3 to robot 4", "robot 4 should be robot 5"
        olds, news = mentions(change["old"]), mentions(change["new"])
        if olds and news and _only_ids(change["old"]) and _only_ids(change["new"]):
            at = change.start("new")
            return Directive("replace", body=low, new=_shifted(news, at),
                             old=_shifted(olds, change.start("old")))  # fmt: skip
    strong = _STRONG.match(low)
    cue = strong or _WEAK.match(low)
    same = _SAME_AS.match(low)
    if same and _only_ids(same["new"]) and _only_ids(same["ref"]) and mentions(same["new"]):
        refs = _shifted(mentions(same["ref"]), same.start("ref"))  # "robot 10, same as robot 11"
        return Directive("widen", body=low, new=mentions(same["new"]), old=refs)
    widen = cue is None and _WIDEN.search(low) and mentions(low)
    tasks = any(m.kind == "task" for m in mentions(low))
    if widen and tasks and _SAME_WIDEN.search(low):
        widen = False  # "; the same goes for task 6": an order of its own, for the translator
    if widen and _only_ids(_WIDEN_WORDS.sub(" ", _DESCRIPTION.sub(" ", low))):
        return Directive("widen", body=low, new=mentions(low))
    if cue is None and re.search(r"\band\W*$", lead_words) and _only_ids(low):
        found = mentions(low)  # "And robot 5.": robots for the rule just stated
        if found and all(m.kind == "robot" for m in found):
            return Directive("widen", body=low, new=found)
    if cue is None:  # "Not robot 4." after a rule: a narrowing without a correction word
        plain = _narrowing(low) or _exempting(low) or _x_not_y(low) or _instead(low)
        if plain is None and not mentions(low):
            plain = _bare_narrowing(low)  # "- except 2", "2 is exempt"
        if plain is None and apology and mentions(low) and _only_ids(low):
            plain = Directive("replace", body=low, new=mentions(low))  # "depot 2, sorry"
        instead = _INSTEAD.search(low) and mentions(low) and RULE_WORD.search(low)
        if plain is None and instead and not _ALSO.search(low) and not _only_ids(low):
            body = _INSTEAD.sub("", low).replace(
                " .", "."
            )  # "robot 4 should avoid depot 2 instead"
            return Directive("restate", body=body, new=mentions(low))
        if plain is None and apology and not mentions(low):
            plain = _bare(low)  # "oops, 2 not 3"
        if plain is None and _SELF_INTERRUPT.search(lead_words):
            plain = _rule_not_ids(low)  # "wait, task 3 before task 4, not task 2": the rule again
        rule = plain is None and apology and mentions(low) and RULE_WORD.search(low)
        if rule and not _ALSO.search(low) and not _only_ids(low):
            return Directive("restate", body=low, new=mentions(low))  # "oops, <the rule>"
        return plain
    body = low[cue.end() :].strip()
    body = body[_ABOUT_RULE.match(body).end() :]  # type: ignore[union-attr]
    also = _ALSO.search(body)  # before "also" goes with the interjections
    while True:  # "no, make that robot 11", "sorry, I meant ...": one correction
        body = body[_INTERJECTION.match(body).end() :]  # type: ignore[union-attr]
        more = _STRONG.match(body) or _WEAK.match(body)
        if more is None or not more.end():
            break
        strong = strong or _STRONG.match(body)
        body = body[more.end() :].strip()
    wrong = _WAS_WRONG.match(body) or _SAID_MEANT.match(body)
    if wrong and _only_ids(wrong["old"]) and _only_ids(wrong["new"]):
        olds, news = mentions(wrong["old"]), mentions(wrong["new"])  # "task 3 was wrong, task 8"
        if olds and news:
            return Directive("replace", body=body, new=_shifted(news, wrong.start("new")), old=olds)
    found = mentions(body)
    if not found:
        if _ORDER_ONLY.match(body):  # "task 4 after task 9 - sorry, I mean before"
            return Directive("reverse", body=body)
        return _bare(body)  # "make it 13", "sorry, 13 not 3": ids of the kind they replace
    narrowed = _narrowing(body) or _exempting(body)  # "actually robot 6 is fine"
    if narrowed is not None:
        return narrowed
    mixed = _replace_and_widen(body, found)
    if mixed is not None:
        return mixed
    if (also or _ALSO.search(body)) and _only_ids(
        _WIDEN_WORDS.sub(" ", _DESCRIPTION.sub(" ", body))
    ):
        return Directive("widen", body=body, new=found)  # "actually also robot 8"
    old = _old_word(body)
    if old:
        at = old.end()
        after = body[at:]
        if body[: old.start()].strip(" ,") == "":  # "not Y but X" / "not Y, X"
            cut = re.search(r"\bbut\b|,", after)
            olds = mentions(after[: cut.start()] if cut else after)
            news = _shifted(mentions(after[cut.end() :]), at + cut.end()) if cut else ()
        else:  # "X, not Y" / "X instead of Y"
            news, olds = mentions(body[: old.start()]), mentions(after)
            head = body[: old.start()].strip(" ,")
            if len(news) > 1 and olds and _RULE_VERB.search(_mentions_out(head)):
                return Directive("restate", body=head + ".", new=news)  # "task 3 before 4, not 2"
        if news and olds:
            return Directive("replace", body=body, new=news, old=olds)
        return None
    if _only_ids(body):  # the new ids stand for the whole list they replace ("make that depot 2"
        return Directive("replace", body=body, new=found, whole=True)  # after "depot 0 and 1")
    relation = _RELATION.match(body)
    if relation and _only_ids(body[relation.end() :]):
        return Directive("replace", body=body, new=found)  # "no wait, after task 2"
    sorry = (apology or _SORRY.match(low) is not None) and not _ALSO.search(body)
    if (strong or sorry or _INSTEAD.search(body)) and _RULE_VERB.search(body):
        return Directive("restate", body=_INSTEAD.sub("", body).replace(" .", "."), new=found)
    return None


#: Numbers without a noun after a correction word ("make it 13", "13, not 3"): the new id and,
#: maybe, the old one.
_BARE = re.compile(
    r"^(?:it\s+|that\s+)?#?(?P<new>\d{1,3})(?:\s*,?\s*(?:not|instead of|rather than)\s+#?"
    r"(?P<old>\d{1,3}))?(?:\s+(?:instead|actually|please))?[\s.!)]*$"
)
#: The kind of a mention read from bare numbers: that of the mention it replaces in the target.
BARE_KIND = "same"


#: "never mind, depot 2": not a withdrawal but the ids meant.
_NEVER_MIND_IDS = re.compile(
    r"^(?:never ?mind|nvm|no wait|(?:scratch|forget|ignore|strike) that)\s*[,;:-]+\s*(?P<rest>.+)$"
)
#: The words of a widening that also state an order of tasks ("the same goes for task 6").
_SAME_WIDEN = re.compile(r"\bsame\b|\bextend\b|\bapply\b")
#: An apology at the end of a correction ("depot 2, sorry").
_TRAILING_APOLOGY = re.compile(r"[\s,;-]*(?:sorry|my bad|my mistake|oops|apologies|typo)[\s.!]*$")
#: "I said depot 1 but I meant depot 2": the ids said, then the ones meant.
_SAID_MEANT = re.compile(
    r"^i (?:said|wrote|typed|put)\s+(?P<old>.+?),?\s+but\s+(?:i\s+)?(?:meant|mean|wanted)\s+"
    r"(?P<new>.+?)[\s.!]*$"
)
#: "task 3 was wrong, it's task 8": the wrong ids, then the right ones.
_WAS_WRONG = re.compile(
    r"^(?P<old>.+?)\s+(?:was|is)\s+(?:wrong|a typo|incorrect|a mistake)\s*[,;:-]*\s*"
    r"(?:(?:it'?s|it is|it should be|should be|make it|use|i meant|it was)\s+)?(?P<new>.+?)[\s.!]*$"
)
#: "except 2", "not 5 and 6": bare numbers taken out of the rule before.
_BARE_NARROW = re.compile(
    r"^(?:but\s+)?(?:not|except(?: for)?|without|minus|excluding)\s+"
    r"(?P<ids>#?\d{1,3}(?:\s*(?:,|and)\s*#?\d{1,3})*)(?:\s+(?:though|tho|actually|please))?[\s.!)]*$"
)


#: "2 is exempt", "5 and 6 are fine": bare numbers that leave the rule before.
_BARE_EXEMPT = re.compile(
    r"^(?P<ids>#?\d{1,3}(?:\s*(?:,|and)\s*#?\d{1,3})*)\s+(?:is|are)\s+(?:exempt(?:ed)?|excluded"
    r"|not included|fine|ok|okay)(?:\s+(?:though|tho|actually|too))?[\s.!)]*$"
)


def _bare_narrowing(body: str) -> Directive | None:
    """ "except 2" after a rule: a narrow of ids of the kind that holds them (:data:`BARE_KIND`);
    None for anything else."""
    bare = _BARE_NARROW.match(body) or _BARE_EXEMPT.match(body)
    if bare is None:
        return None
    ids = tuple(int(n) for n in re.findall(r"\d+", bare["ids"]))
    return Directive("narrow", body=body, new=(Mention(BARE_KIND, ids, 0, 0),))


def _bare(body: str) -> Directive | None:
    """ "13", "13, not 3" after a correction word: a replace of ids of the kind they replace in
    the target (:data:`BARE_KIND`); None for anything else."""
    bare = _BARE.match(body)
    if bare is None:
        return None
    fresh = (Mention(BARE_KIND, (int(bare["new"]),), bare.start("new"), bare.end("new")),)
    stale = (Mention(BARE_KIND, (int(bare["old"]),), 0, 0),) if bare["old"] else ()
    return Directive("replace", body=body, new=fresh, old=stale)


def _mentions_out(text: str) -> str:
    """``text`` with its mentions taken out (what else it says)."""
    for m in reversed(mentions(text)):
        text = text[: m.start] + " " + text[m.end :]
    return text


#: Words with which a writer stops to correct themself ("wait", "hang on", "oops").
_SELF_INTERRUPT = re.compile(r"\b(?:wait|hang on|oops|whoops|hmm+|ugh|er+|um+)\b")


def _rule_not_ids(body: str) -> Directive | None:
    """ "task 3 before task 4, not task 2": a whole rule, then the ids it is not about; the rule
    restated; None for anything else."""
    old = _NOT_IDS.search(body)
    if old is None or not _only_ids(body[old.end() :]):
        return None
    head = body[: old.start()].strip(" ,")
    news = mentions(head)
    if len(news) < 2 or not _RULE_VERB.search(_mentions_out(head)):
        return None
    return Directive("restate", body=head + ".", new=news)


def _replace_and_widen(body: str, found: tuple[Mention, ...]) -> Directive | None:
    """ "depot 1 and robot 6 too" after "make that": a replace of the mentions without "too",
    "also" ..., a widen by those with it; None unless the correction holds both."""
    if len(found) < 2 or not _only_ids(_WIDEN_WORDS.sub(" ", _DESCRIPTION.sub(" ", body))):
        return None
    added = []
    for k, m in enumerate(found):
        after = body[m.end : found[k + 1].start if k + 1 < len(found) else len(body)]
        before = body[found[k - 1].end if k else 0 : m.start]
        added.append(
            bool(re.search(r"\b(?:too|as well)\b", after))
            or bool(re.search(r"\b(?:also|plus|add|include)\b", before) and k)
        )
    if all(added) or not any(added):
        return None
    new = tuple(m for m, a in zip(found, added, strict=True) if not a)
    more = tuple(m for m, a in zip(found, added, strict=True) if a)
    return Directive("replace", body=body, new=new, more=more)


_INSTEAD_LEAD = re.compile(
    r"^(?:instead of|rather than|in place of)\s+(?P<old>[^,]+),\s*(?P<new>.+)$"
)


def _instead(body: str) -> Directive | None:
    """ "Robot 9 instead.", "Instead of task 12, task 13.", "task 13 in place of task 12": a
    replace; None for anything else."""
    lead = re.match(
        r"^(?:instead of|rather than|in place of)\s+(?P<old>[^,]+),\s*(?P<new>.+)$", body
    )
    if lead and _only_ids(lead["old"]) and _only_ids(lead["new"]):
        news, olds = mentions(lead["new"]), mentions(lead["old"])
        if news and olds:
            return Directive("replace", body=body, new=_shifted(news, lead.start("new")), old=olds)
    tail = re.search(r"\b(?:instead of|rather than|in place of)\b", body)
    if tail and _only_ids(body[: tail.start()]) and _only_ids(body[tail.end() :]):
        news, olds = mentions(body[: tail.start()]), mentions(body[tail.end() :])
        if news and olds:
            return Directive("replace", body=body, new=news, old=_shifted(olds, tail.end()))
    if _INSTEAD.search(body) and mentions(body) and _only_ids(_INSTEAD.sub(" ", body)):
        return Directive("replace", body=body, new=mentions(body))
    return None


def _exempting(body: str) -> Directive | None:
    """ "Robot 5 is exempt (actually)": a narrow of those ids; None for anything else."""
    exempt = _EXEMPT.search(body)
    found = mentions(body) if exempt else ()
    if (
        exempt
        and found
        and _only_ids(_NARROW_TAIL.sub(" ", body[: exempt.start()] + " " + body[exempt.end() :]))
    ):
        return Directive("narrow", body=body, new=found)
    return None


def _x_not_y(body: str) -> Directive | None:
    """ "depot 2, not depot 3", "the first rule is for robot 10, not robot 9": the ids before
    "not" replace those after it, where nothing else states a rule; None otherwise."""
    old = _NOT_IDS.search(body)
    if old is None:
        return None
    news, olds = mentions(body[: old.start()]), mentions(body[old.end() :])
    if (
        not news
        or not olds
        or {m.kind == "robot" for m in news} != {m.kind == "robot" for m in olds}
    ):
        return None
    rest = _WHICH_RULE.sub(" ", body)
    for m in reversed(mentions(rest)):
        rest = rest[: m.start] + " " + rest[m.end :]
    if _RULE_VERB.search(rest) or not _only_ids(_WHICH_RULE.sub(" ", body).replace(" not ", " ")):
        return None
    return Directive("replace", body=body, new=news, old=_shifted(olds, old.end()))


#: "..., not robot 9", "... and not depot 3": "not" right before ids.
_NOT_IDS = re.compile(
    r"(?:,\s*|\s+)(?:and\s+)?not\s+(?=(?:the\s+)?(?:robots?|bots?|units?|tasks?|jobs?|depots?"
    r"|nodes?|deliver|warehouses?|bases?|hubs?|[rtd]-?\d))"
)


def _narrowing(body: str) -> Directive | None:
    """ "not robot 4", "drop robot 2 from that", "except robot 4, forgot to say" as a narrow,
    "not task 5, task 6" as a replace; None for anything else."""
    narrow = _NARROW.match(body)
    found = mentions(body) if narrow else ()
    if not narrow or not found:
        return None
    rest = body[narrow.end() :]
    if narrow.group().strip().startswith("not"):  # "not task 5, task 6", "not 5 but 6"
        cut = re.search(r"\bbut\b|,|\binstead\b", rest)
        if cut:
            olds = mentions(rest[: cut.start()])
            news = _shifted(mentions(rest[cut.end() :]), narrow.end() + cut.end())
            if olds and news and _only_ids(rest[cut.end() :]):
                return Directive("replace", body=body, new=news, old=olds)
    if _only_ids(_NARROW_TAIL.sub(" ", rest)):
        return Directive("narrow", body=body, new=found)
    return None


def _shifted(found: tuple[Mention, ...], by: int) -> tuple[Mention, ...]:
    return tuple(Mention(m.kind, m.ids, m.start + by, m.end + by) for m in found)


def _cancel(low: str) -> Directive:
    family = "safety" if _BAN.search(low) else "sequential" if _ORDERING.search(low) else ""
    places = tuple(k for k, p in _PLACE_WORD.items() if p.search(low))
    item, ordinal, part = _ITEM.search(low), _ORDINAL.search(low), _PART.search(low)
    items = _ITEMS.search(low)
    counted = _COUNTED.search(low)
    if item or ordinal or items or counted:
        family = ""  # "delete rule 2": the number says which, whatever its kind
    if items:
        numbers = tuple(int(n) for n in re.findall(r"\d+", items[0]))
    elif counted:
        n = _COUNTS[counted["n"]]
        numbers = tuple(range(-n, 0)) if counted["end"] != "first" else tuple(range(1, n + 1))
    else:
        numbers = ()
    return Directive(
        "cancel",
        body=low,
        new=mentions(low),
        every=bool(_ALL.search(low)),
        first=bool(_FIRST.search(low)),
        family=family,
        place_kinds=places,
        item=int(item[1]) if item else _ORDINALS[ordinal[1]] if ordinal else None,
        part=part[1] if part else "",
        items=numbers,
    )
