"""Bans a later statement of the same message takes back: "robot 3 may enter depot 1 again",
"oh wait, robot 1 is allowed in depot 2", "robot 9 is fine in depot 2 after all, but keep it
out of depot 3". :func:`lifted_pairs` and :func:`lifted_in_parts` give the safety clauses a
statement lifts the ban of, :func:`lift_bans` those of them stated before it."""

from __future__ import annotations

import re
from typing import Any

from nl2ltl.amend import clause_key
from nl2ltl.directive import Directive
from nl2ltl.edits import write_mention
from nl2ltl.mentions import mentions
from nl2ltl.reading import Correction
from nl2ltl.reasons import FINE
from nl2ltl.rules import WORD_CLASSES
from nl2ltl.schema import Environment
from nl2ltl.slot import Slot
from nl2ltl.state_cues import LET_IN

__all__ = [
    "STAYS",
    "lift_bans",
    "lift_of_cancel",
    "lifted_in_parts",
    "lifted_pairs",
    "with_subject_after_lift",
]


#: A lifted ban withdraws the clauses it names when it says so plainly: "no longer", "again",
#: "after all", "is now allowed", "lifted", "an exception".
_LIFT = re.compile(
    WORD_CLASSES["lift"].pattern
    + r"|\b(?:again|after all|now (?:allowed|permitted|free|cleared|ok)|back (?:in|into|to)"
    + r"|(?:an|one|the) exception)\b"
    + r"|\bnow(?=[\s.!]*$)"
)


#: A correction word before a permission: the permission takes back a ban stated before it.
_AMENDING = re.compile(
    r"^(?:(?:oh|ah|hmm+|and|but)\b[\s,]*)*(?:wait|actually|sorry|oops|one exception"
    r"|(?:later\s+)?correction(?:\s+from\s+[a-z ]{1,20}?)?"
    r"|ok|okay"
    r"|exception|update|edit|on (?:second|further) thoughts?|on reflection|come to think of it"
    r"|after (?:some|more|further) thought"
    r"|having thought about it|thinking about it)\b[\s,:!-]*"
)


def _permits(low: str) -> bool:
    """Whether the lower-case ``low`` grants something ("may", "is allowed", "is fine")."""
    return bool(WORD_CLASSES["permit"].search(low) or FINE.search(low))


def lifted_pairs(text: str, env: Environment) -> set[tuple[Any, ...]]:
    """The safety clauses (as :func:`clause_key`) a statement lifts the ban of, if it says so
    plainly ("robot 3 may enter depot 1 again"); empty if it lifts none."""
    low = text.lower()
    plain = _LIFT.search(low) is not None or FINE.search(low) is not None  # a later "fine"
    plain = plain or LET_IN.match(low.strip()) is not None  # "..., let it into depot 3"
    amending = _AMENDING.match(low)
    if not plain and amending and _permits(low):
        low = low[amending.end() :]
        plain = True  # "oh wait, robot 1 is allowed in depot 2": a lift of a ban just stated
    if not plain or WORD_CLASSES["neg"].search(_PLACE_BAN.sub(" ", _LIFT.sub(" ", low))):
        return set()
    stays = STAYS.search(text)  # "robot 21 is fine there now, only 20": robot 20 stays banned
    ms = mentions(text[: stays.start()] if stays else text)
    robots = {i for m in ms if m.kind == "robot" for i in m.ids}
    nodes = {env.num_depots + i if m.kind == "task" else i for m in ms if m.is_place for i in m.ids}
    if not robots and nodes and _PLACE_BAN.search(low):  # "the depot 1 ban is lifted": any robot's
        robots = set(range(env.num_agents))
    return {
        clause_key({"type": "safety", "agent_id": r, "node_id": n}) for r in robots for n in nodes
    }


#: A ban named by its place alone: "the depot 1 ban", "the ban on task 5".
_PLACE_BAN = re.compile(
    r"\bthe\s+(?:(?:depot|task|job)s?\s*#?\d+\s+(?:ban|restriction|block)|(?:ban|restriction|block)"
    r"\s+(?:on|for|at)\s+(?:depot|task|job)s?\s*#?\d+)\b"
)

#: After a lift, the ids whose ban stays: "..., only robot 20", "- just robot 2 now", "it's
#: robots 2 to 4 only".
STAYS = re.compile(
    r"\s*(?:[,;]|\s[-\u2013\u2014]+)\s*(?:but\s+|so\s+)?(?:it'?s\s+)?(?:(?:only|just|still|keep)\b"
    r"[^,;.!?]*?|(?:robots?|bots?|units?)\s*#?\d+(?:\s*(?:,|and|&|-|to|through)\s*#?\d+)*\s+only)[\s.!]*$",
    re.IGNORECASE,
)

#: Where a sentence joins a lifted ban and a rule ("robot 9 is fine in depot 2 after all, but
#: keep it out of depot 3").
_LIFT_AND_RULE = re.compile(r",?\s*;\s*|,\s*(?:but|and|while|though|so)\s+|\s+but\s+", re.I)


def lifted_in_parts(text: str, env: Environment) -> set[tuple[Any, ...]]:
    """The safety clauses a statement that also states a rule lifts the ban of, in a part of its
    own that says so plainly ("Robot 9 is fine in depot 2 after all, but keep it out of depot
    3": robot 9 at depot 2); empty where no part of it lifts a ban."""
    whole = lifted_pairs(text, env)
    if whole:
        return whole
    parts = _LIFT_AND_RULE.split(text)
    if len(parts) < 2:
        return set()
    return {pair for part in parts for pair in lifted_pairs(part, env)}


def with_subject_after_lift(text: str, env: Environment) -> str:
    """``text`` with the robot of a lifted ban written into the rule after it where that rule
    names no robot ("robot 7 is allowed at depot 0, but never at depot 3": "..., but robot 7
    never at depot 3"), so that the new ban is not read as the robot's before it."""
    parts = _LIFT_AND_RULE.split(text, maxsplit=1)
    if len(parts) != 2 or not _BARE_BAN.match(parts[1]):
        return text  # (not "... can go anywhere but T15": one rule, not two)
    low, rest = parts[0].lower(), parts[1]
    if not _permits(low) or WORD_CLASSES["neg"].search(low):
        return text
    robots = {i for m in mentions(parts[0]) if m.kind == "robot" for i in m.ids}
    named = mentions(rest)
    if len(robots) != 1 or not named or any(m.kind == "robot" for m in named):
        return text
    sep = text[len(parts[0]) : len(text) - len(rest)]
    return f"{parts[0]}{sep}robot {robots.pop()} {rest}"


def lift_of_cancel(d: Directive) -> str | None:
    """A withdrawal that names one robot mention and places ("cancel the task 18 part for robot
    12") as the lift of those bans alone, in words :func:`lifted_pairs` reads ("robot 12 is fine
    in task 18"); None for any other correction."""
    if d.kind != "cancel" or d.every:
        return None
    robots = [m for m in d.new if m.kind == "robot"]
    places = [m for m in d.new if m.is_place]
    if len(robots) != 1 or not places or len(robots) + len(places) != len(d.new):
        return None
    where = " and ".join(write_mention(m.kind, m.ids) for m in places)
    return f"{write_mention('robot', robots[0].ids)} is fine in {where}."


def lift_bans(
    slot: Slot, out: list[tuple[dict[str, Any], Slot]], env: Environment
) -> tuple[set[tuple[Any, ...]], Correction] | None:
    """The clauses before ``slot`` that its lifted ban names, and the correction; None if it
    lifts none. ``slot`` may be a permission the message reading set aside ("Actually, depot 3
    is fine for robot 1"): its ``normal`` is then its text with its ids written out."""
    pairs = lifted_pairs(slot.normal, env) or _lifted_by_pronoun(slot, out, env)
    pairs = pairs or _lifted_there(slot, out, env) or _robots_ban_lifted(slot, out, env)
    pairs = pairs or _lifted_for_all(slot, out, env)
    gone = {
        clause_key(c)
        for c, o in out
        if o.statement.number < slot.statement.number and clause_key(c) in pairs
    }
    if not gone:
        return None
    targets = tuple(dict.fromkeys(o.statement for c, o in out if clause_key(c) in gone))
    n = len(gone)
    return gone, Correction(slot.statement, "lift", targets, f"{n} ban{'s' * (n > 1)} lifted")


#: A ban without its subject after a lift: "never at depot 3", "not depot 7".
_BARE_BAN = re.compile(r"(?:never|not)\b", re.IGNORECASE)

#: A robot named by a pronoun: "on second thought, he can visit depot 1".
_PRONOUN = re.compile(r"\b(?:he|she|it|they)\b", re.IGNORECASE)


def _lifted_there(
    slot: Slot, out: list[tuple[dict[str, Any], Slot]], env: Environment
) -> set[tuple[Any, ...]]:
    """The bans a lift that names its place by "there" takes back: the one place of the latest
    statement before it with a ban ("robots 2 to 5 must not enter depot 1. Task 3 before task
    10. Robot 5 is fine there"); none where that statement bans several places."""
    there = _THERE.search(slot.normal) or _LET_IN_NO_PLACE.search(slot.normal)
    if there is None:
        return set()
    nodes = {c["node_id"] for c in _latest_bans(slot, out)}
    if len(nodes) != 1:
        return set()
    node = nodes.pop()
    place = f"depot {node}" if node < env.num_depots else f"task {node - env.num_depots}"
    at = there.span("there") if there.re is _LET_IN_NO_PLACE else there.span()
    named = slot.normal[: at[0]] + f"in {place}" + slot.normal[at[1] :]
    return lifted_pairs(named, env)


def _bans_before(
    slot: Slot, out: list[tuple[dict[str, Any], Slot]]
) -> list[tuple[dict[str, Any], Slot]]:
    """The bans stated before ``slot``, with their statements."""
    n = slot.statement.number
    return [(c, o) for c, o in out if o.statement.number < n and c["type"] == "safety"]


def _latest_bans(slot: Slot, out: list[tuple[dict[str, Any], Slot]]) -> list[dict[str, Any]]:
    """The bans of the latest statement before ``slot`` that states any."""
    bans = _bans_before(slot, out)
    last = bans[-1][1].statement.number if bans else None
    return [c for c, o in bans if o.statement.number == last]


#: A robot's ban said to be lifted, its place left out: "the ban on robot 18 is lifted", "the
#: depot ban for robots 3 and 4 is gone", "robot 6's task ban is over".
_ROBOTS_BAN_LIFTED = re.compile(
    r"\b(?:the\s+(?:(?P<kind>depot|task)\s+)?(?:ban|restriction)s?\s+(?:on|for|of)\s+"
    r"(?P<who>(?:robots?|bots?)\s*#?\d+(?:\s*(?:,|and)\s*(?:robot\s*)?#?\d+)*)"
    r"|(?P<who2>(?:robots?|bots?)\s*#?\d+)'s\s+(?:(?P<kind2>depot|task)\s+)?(?:ban|restriction)s?)"
    r"\s+(?:is|are|has\s+been|have\s+been)\s+(?:now\s+)?(?:lifted|gone|over|off|removed"
    r"|cancell?ed|history)\b",
    re.IGNORECASE,
)


def _robots_ban_lifted(
    slot: Slot, out: list[tuple[dict[str, Any], Slot]], env: Environment
) -> set[tuple[Any, ...]]:
    """The bans stated before ``slot`` of the robots whose ban it says is lifted, without
    naming the place (of the kind of place it names, if any); none for any other text."""
    m = _ROBOTS_BAN_LIFTED.search(slot.normal)
    if m is None or any(x.is_place for x in mentions(slot.normal)):
        return set()
    robots = {i for x in mentions(m["who"] or m["who2"]) if x.kind == "robot" for i in x.ids}
    kind = (m["kind"] or m["kind2"] or "").lower()
    return {
        clause_key(c)
        for c, _ in _bans_before(slot, out)
        if c["agent_id"] in robots
        and (not kind or (c["node_id"] < env.num_depots) == (kind == "depot"))
    }


#: Robots named by a plural after bans on a place: "both robots are fine in depot 3 now".
_ALL_FINE = re.compile(
    r"\b(?:both(?:\s+(?:robots|bots|of them))?|all\s+(?:of\s+them|(?:two|three|four)(?:\s+robots)?)"
    r"|they|those\s+(?:robots|bots|two|three))\s+(?:are|can|may)\s+(?:now\s+)?(?:fine|ok|okay|allowed"
    r"|cleared|free|go\s+back)\b",
    re.IGNORECASE,
)


def _lifted_for_all(
    slot: Slot, out: list[tuple[dict[str, Any], Slot]], env: Environment
) -> set[tuple[Any, ...]]:
    """The bans before ``slot`` on the places it names, where it lifts them for robots it names
    by a plural ("both robots are fine in depot 3 now") and names no robot itself."""
    ms = mentions(slot.normal)
    if not _ALL_FINE.search(slot.normal) or any(m.kind == "robot" for m in ms):
        return set()
    nodes = {env.num_depots + i if m.kind == "task" else i for m in ms if m.is_place for i in m.ids}
    return {clause_key(c) for c, _ in _bans_before(slot, out) if c["node_id"] in nodes}


#: A place named by "there": "robot 5 is fine there".
_THERE = re.compile(r"\bthere\b", re.IGNORECASE)
#: A place left out after "let ... in": "let robot 2 in after all".
_LET_IN_NO_PLACE = re.compile(
    r"\blet\s+(?:robots?|bots?)\s*#?\d+(?:\s*(?:,|and)\s*#?\d+)*\s+(?:back\s+)?(?P<there>in)\b"
    r"(?!\s*(?:to\s+)?(?:depots?|tasks?|jobs?|#?\d))",
    re.IGNORECASE,
)


def _lifted_by_pronoun(
    slot: Slot, out: list[tuple[dict[str, Any], Slot]], env: Environment
) -> set[tuple[Any, ...]]:
    """The bans a lift that names its robot by a pronoun takes back: the pronoun stands for
    the one robot of the latest statement before it with a ban ("robot 5 can't visit depot 0,
    ... depot 2. On second thought, he can visit depot 1"); none where that statement bans
    several robots or the lift names a robot itself."""
    if not _PRONOUN.search(slot.normal) or any(m.kind == "robot" for m in mentions(slot.normal)):
        return set()
    robots = {c["agent_id"] for c in _latest_bans(slot, out)}
    if len(robots) != 1:
        return set()
    named = _PRONOUN.sub(f"robot {robots.pop()}", slot.normal, count=1)
    return lifted_pairs(named, env)
