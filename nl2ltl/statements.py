"""An operator's message cut into statements, each read as a hard rule or as something else.

A message is cut at sentence ends (``.``, ``!`` or ``?`` before a space, a line break), and at a
``;`` or a spaced dash (`` - ``) where what follows starts a statement of its own: it names a
robot, task, depot or node and so does what comes before, or it starts a correction ("- no,
depot 3"). Lists and orderings are never cut ("robots 1 - 3", "T10, T11 - one after the other").

Each statement is then read for what it is (:func:`nl2ltl.reasons.classify`): a hard rule, which
the translator reads, or one of the kinds of :class:`~nl2ltl.reasons.Reason` that state no rule
the clause schema can hold (a question, a hypothetical, a preference, a report, a time window, a
manner remark; :mod:`nl2ltl.reasons` holds their cues).

A hedge or a condition scopes over its statement. Where it sits in one clause of a sentence
joined by ", and", ", but", ", while", ", so" ..., and that clause names ids of its own, only
that clause is set aside and the others stay a rule ("Robot 4 prefers depot 2, but robot 3 must
avoid it" keeps the second clause).

>>> [(s.text, s.reason) for s in split_statements(
...     "Robot 3 must avoid depot 1. Is depot 2 open? Ideally robot 4 skips task 5.")]
... # doctest: +NORMALIZE_WHITESPACE
[('Robot 3 must avoid depot 1.', None), ('Is depot 2 open?', <Reason.QUESTION: 'question'>),
 ('Ideally robot 4 skips task 5.', <Reason.PREFERENCE: 'preference'>)]
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from dataclasses import dataclass, replace

from nl2ltl.correction_cues import only_ids
from nl2ltl.correction_pieces import (
    BARE_MEANT,
    MEANT_AFTER,
    MEANT_BARE,
    NOT_IDS_LEAD,
    ONLY_IDS_REST,
    PUT_INSTEAD,
    STRUCK,
    TOO_AT_END,
    a_ban,
)
from nl2ltl.correction_spelling import fix_correction_spelling
from nl2ltl.mentions import mentions
from nl2ltl.reasons import (
    CORRECTION_START,
    DEADLINE,
    HYPOTHETICAL_LEAD,
    Reason,
    classify,
    clause_reason,
    has_numbers,
    lower_text,
    names_ids,
    said_fine,
    sentence_reason,
)
from nl2ltl.references import pronoun_robot
from nl2ltl.which_rule_cues import ABOUT, STRUCK_PLACED

__all__ = [
    "CORRECTION_START",
    "Reason",
    "Statement",
    "classify",
    "split_statements",
]


@dataclass(frozen=True, slots=True)
class Statement:
    """One statement of a message.

    Attributes:
        number: its place in the message, from 1.
        text: its text as written (a sentence, or a part of one).
        start, end: its character span in the message.
        reason: why it is not a hard rule, or None when it is one (for the translator).
    """

    number: int
    text: str
    start: int
    end: int
    reason: Reason | None = None

    def __str__(self) -> str:
        return f'statement {self.number} ("{self.text}")'


#: A withdrawal of the whole message ("please disregard my message"), a statement of its own.
_WHOLE_CANCEL = (
    r"(?:so\s+)?(?:please\s+)?(?:disregard|ignore|scrap|scratch|forget|cancel|delete)\s+"
    r"(?:my|this|the|that)\s+(?:whole\s+|entire\s+)?(?:message|note|post|e-?mail)\b"
)

# Cuts between statements, and between the clauses of one sentence.
_ABBREVIATION = re.compile(
    r"\b(?:e\.g|i\.e|etc|approx|no|nr|vs|dr|st|min|max|fig|ca|exc|excl)\.$", re.I
)
_SENTENCE_END = re.compile(r"(?<=[.!?])[\"')\]]*\s+|\s*\n\s*|\s*[\u2022\u25aa\u25cf]\s*")
#: The items of a list written on one line with stars ("notes: * robot 6 ... * task 11 ..."):
#: an item each, where two or more stars stand between spaces.
_STAR_ITEM = re.compile(r"\s+\*\s+(?=\S)")
_SOFT_CUT = re.compile(
    r"\s*;\s*|\s+[-\u2013\u2014]+\s+|\s*[\u2013\u2014]\s*|\s*\.{2,}\s*"
    r"|\s*\(\s*(?=(?:no|nope|sorry|oops|whoops|my bad|my mistake|apologies|typo|i mean|i meant"
    r"|make (?:that|it)|or rather|correction|ignore"
    r"|err?|erm"
    r"|um+|uh+"
    r"|scratch|scrap|forget|disregard|delete)\b)"
    r"|\s*,\s*(?=\(?\d{1,2}\)\s+\D)"
    r"|(?<=\d)\s+(?=\(?[2-9]\)\s+[a-z])"  # "1) robot 3 must avoid depot 1 2) task 4 ...": no comma
    r"|,?\s+(?=no\s+wait\b)"
    r"|,\s*(?=" + _WHOLE_CANCEL + ")"
    r"|,\s*(?=so\s+(?:please\s+)?(?:drop|scrap|scratch|forget|ignore|cancel|delete)\s+(?:that|it|this)"
    r"(?:\s+one)?[\s.!]*$)"
    r"|,\s*(?=(?:and\s+)?(?:robots?|bots?|units?|agvs?)\s*#?\d+(?:\s*(?:,|and|&)\s*(?:(?:robot|bot|unit)\s*)?"
    r"#?\d+)*\s+(?:too|as well|neither|either)[\s.!]*$)"  # "..., and robot 6 too": a widening
    r"|,?(?<!\bbut)\s+(?=(?:oops|whoops|sorry|i mean|i meant|or rather|nvm|never mind)\s+"
    r"(?:robots?|bots?|units?"
    r"|tasks?|jobs?|depots?|nodes?)\s*#?\d)"
    r"|,\s*(?=(?:no,|no wait\b|nope\b|sorry,|i mean\b|i meant\b|make (?:that|it)\b|or rather\b"
    r"|(?:actually|sorry|oops),?\s+(?:make (?:that|it)|i mean)\b|well,?\s+actually\b"
    r"|correction\b|(?:scratch|scrap|forget|ignore|disregard|cancel|strike|never mind)"
    r" (?:that|this)\b))",
    re.IGNORECASE,
)
_CLAUSE_CUT = re.compile(
    r",\s*(?:and|but|while|whereas|although|though|so|yet|however)\s+"
    r"|\s+(?:but|whereas|while|although)\s+"
    r"|,\s*(?=(?:so )?from now on\b)",
    re.IGNORECASE,
)
#: A sentence that opens with a subordinate clause ("Although robot 4 prefers T9, ...") is cut
#: after it.
_SUBORDINATE_LEAD = re.compile(r"(?:although|though|even though|whereas|while)\b[^,]*,\s*", re.I)
#: A time window with no ids of its own that still bounds the rule beside it ("..., but only
#: until 17:00"), unlike an instruction of its own ("..., while please report back by 19:45").
_WINDOW_FRAGMENT = re.compile(
    r"^(?:(?:only|just|and|but|at least|not|that'?s|this is|it'?s|which is|the (?:ban|rule"
    r"|restriction) (?:is|holds|applies))\s+)*(?:from|between|until|till|til|before|after|by"
    r"|starting|since|for|during|in the next|not before|no later than|this (?:afternoon|evening"
    r"|morning)|tonight|today)\b"
)


def _spans(text: str, cut: re.Pattern[str], start: int, end: int) -> Iterator[tuple[int, int]]:
    """The pieces of ``text[start:end]`` between the matches of ``cut``, stripped."""
    pos = start
    for m in cut.finditer(text, start, end):
        yield pos, m.start()
        pos = m.end()
    yield pos, end


def _sentences(text: str) -> list[tuple[int, int]]:
    out: list[tuple[int, int]] = []
    pos = 0
    ends = list(_SENTENCE_END.finditer(text))
    if text.count(" * ") > 1:
        ends = sorted([*ends, *_STAR_ITEM.finditer(text)], key=lambda m: m.start())
    for m in ends:
        if m.start() < pos:
            continue
        if "\n" not in m.group() and _ABBREVIATION.search(text[pos : m.start()]):
            continue  # "approx. 5": not the end of a sentence
        out.append((pos, m.start()))
        pos = m.end()
    out.append((pos, len(text)))
    return [_strip(text, a, b) for a, b in out if text[a:b].strip()]


def _strip(text: str, a: int, b: int) -> tuple[int, int]:
    while a < b and text[a].isspace():
        a += 1
    while b > a and text[b - 1].isspace():
        b -= 1
    return a, b


def _soft_cuts(text: str, a: int, b: int) -> list[tuple[int, int]]:
    """A sentence cut at ``;``, spaced dashes and a comma before a correction word ("..., no,
    depot 3") where what follows is a statement of its own."""
    pieces = [_strip(text, x, y) for x, y in _spans(text, _SOFT_CUT, a, b)]
    pieces = [p for p in pieces if p[0] < p[1]]
    out = [pieces[0]] if pieces else []
    for x, y in pieces[1:]:
        piece = text[x:y]
        prev = text[out[-1][0] : out[-1][1]]
        if re.match(_WHOLE_CANCEL, lower_text(piece)):
            out.append((x, y))  # "..., please disregard my message": every rule withdrawn
            continue
        if text[out[-1][1] : x].strip() == "," and not has_numbers(prev):
            out[-1] = (out[-1][0], y)  # "Sorry, I meant ...": the correction's own words
            continue
        if NOT_IDS_LEAD.match(lower_text(prev)) and (
            ONLY_IDS_REST.match(piece) or ONLY_IDS_REST.match(_before_reason(piece))
        ):
            out[-1] = (out[-1][0], y)  # "not robot 4 - robot 7(, the waxing moved)": one fix
            continue
        if TOO_AT_END.match(lower_text(piece)) and not a_ban(lower_text(prev)):
            out[-1] = (out[-1][0], y)  # "robot 3 can enter depot 1, and robot 4 too": one
            continue
        if STRUCK.match(lower_text(prev)) and PUT_INSTEAD.match(lower_text(piece)):
            out[-1] = (out[-1][0], y)  # "strike the 9, make it 19": one correction
            continue
        if BARE_MEANT.match(lower_text(piece)):
            out.append((x, y))  # "task 12 - 13 I mean": a correction of its own
            continue
        if MEANT_AFTER.match(lower_text(piece)):
            out[-1] = (out[-1][0], y)  # "Robot 3, I meant.": the correction's own words
            continue
        if NOT_IDS_LEAD.match(lower_text(prev)) and MEANT_BARE.match(lower_text(piece)):
            out[-1] = (out[-1][0], y)  # "correction, not 5, I meant 6": one correction
            continue
        if _STRUCK_PLACE.match(lower_text(prev)) and lower_text(piece).startswith("i meant "):
            out[-1] = (out[-1][0], y)  # "scratch the first line: I meant ...": one fix
            continue
        about = _ABOUT_LEAD.sub("", lower_text(prev))
        about = re.sub(r"\s+(?:rule|ban|one|restriction|order(?:ing)?)$", "", about)
        if about != lower_text(prev) and only_ids(about):
            out[-1] = (out[-1][0], y)  # "What I said about task 4 - make it task 5": one fix
            continue
        if text[out[-1][1] : x].strip() == ";" and _THEN_STEP.match(lower_text(piece)):
            out[-1] = (out[-1][0], y)  # "task 0 first; then tasks 1 and 2": one chain
            continue
        if _FINE_BEFORE.search(lower_text(prev)) and _ITS_IDS.match(lower_text(piece)):
            out[-1] = (out[-1][0], y)  # "robot 6 is fine - it's robot 16 I meant": one fix
            continue
        if _OPINION_ASK.match(lower_text(piece)):
            out[-1] = (out[-1][0], y)  # "Task 12 before task 13 - thoughts?": asked, not a rule
            continue
        item = _INLINE_ITEM.match(piece) is not None  # "..., 2) task 10 then task 11"
        own = has_numbers(piece) and (not piece[:1].isdigit() or item)
        own = own and (names_ids(prev) or classify(prev) is not None)
        own = own and not ONLY_IDS_REST.match(prev)  # "robot 5 - depot 2 off limits": one
        reason = classify(piece)
        remark = not has_numbers(piece) and reason is not None  # "; it charges for two hours"
        remark = remark and not _scopes_over_sentence(reason, lower_text(piece))
        if _NO_PLACE.match(lower_text(piece)) and _ROBOTS_ONLY.match(lower_text(prev)):
            out[-1] = (out[-1][0], y)  # "1) robot 3 - no depot 1": one rule, no correction
            continue
        again = CORRECTION_START.match(lower_text(prev)) and _BARE_CANCEL.match(lower_text(piece))
        if again:  # "actually robot 6 is fine, ignore that one": one correction
            out[-1] = (out[-1][0], y)
        elif (
            own or remark or CORRECTION_START.match(lower_text(piece)) or reason is Reason.QUESTION
        ):
            out.append((x, y))
        else:
            out[-1] = (out[-1][0], y)  # "T10, T11 - one after the other": one statement
    return out


def _before_reason(piece: str) -> str:
    """``piece`` without the reason after its first comma ("depot 1, the waxing moved"), where
    that reason names no ids."""
    head, _, reason = piece.partition(",")
    return piece if names_ids(reason) else head


#: The next step of a chain ("then tasks 1 and 2 in parallel").
_THEN_STEP = re.compile(r"^then\s+(?:tasks?|jobs?|t)\s*#?\d")
#: Ids said to be fine, then the ids meant after a dash ("robot 6 is fine - it's robot 16").
_FINE_BEFORE = re.compile(
    r"\b(?:is|are|was|were)\s+(?:fine|ok|okay|alright|all right|not the (?:one|problem))\s*$"
)
_ITS_IDS = re.compile(
    r"^(?:it'?s|it is|it was|that'?s|i meant|i mean)\s+"
    r"(?:robots?|tasks?|depots?|bots?|units?|r|t|d)\s*#?\d"
)
#: A rule named by its place and struck ("scratch the first line:"), before the rule meant.
_STRUCK_PLACE = re.compile(rf"^\W*{STRUCK_PLACED}\s*[:,;-]?\s*$")
#: The rule a fix names by its ids, before a dash ("what I said about task 4 - make it task 5").
_ABOUT_LEAD = re.compile(rf"^\W*{ABOUT}\s+(?:the\s+)?(?=\S)")
#: A request for opinions after a dash ("- thoughts?", "- objections?"): what comes before it is
#: put up for discussion.
_OPINION_ASK = re.compile(
    r"^(?:any\s+)?(?:thoughts|opinions|objections|comments|feedback|ideas|views)\s*\?+\s*$"
    r"|^(?:what do (?:you|we) think|does that work|sounds? (?:good|ok|okay)|makes? sense)"
    r"\s*\?+\s*$"
)
#: A withdrawal of no more than "that" ("ignore that one"), after a correction: its own words.
_BARE_CANCEL = re.compile(
    r"(?:scratch|scrap|forget|ignore|disregard|cancel|strike|never mind) (?:that|this)(?: one)?"
    r"[\s.!]*$"
)
#: "Forget that, robot 8 must avoid task 3": a withdrawal, then a statement of its own.
_CANCEL_THEN = re.compile(
    r"^\W*(?:(?:oh|ok|okay|sorry|no|wait|actually|hmm)\W+)*(?:scratch|scrap|forget|ignore|disregard"
    r"|cancel|strike|undo|delete|drop|never ?mind|nvm|start (?:over|again|afresh)|reset"
    r"|(?:i\s+)?take (?:that|this|it) back)"
    r"(?:\s+(?:that|this|it|the last (?:one|rule)|(?:the |my )?previous(?: one| rule| message)?"
    r"|my last message|what i said|everything(?: (?:above|before|so far|i said))?|the above"
    r"|all (?:of )?(?:that|this|the above)"
    r"|(?:the|both|that|this)(?: [a-z]+){0,2}? (?:part|bit|rule|rules|one|ban|exception|order))"
    r")?(?:\s*[,;:]\s*|\s+[-\u2013\u2014]+\s+)",
    re.IGNORECASE,
)


#: Where a correction goes on to a rule of its own ("actually make that depot 2, and robot 4
#: must avoid task 5").
_CORRECTION_THEN = re.compile(r"[,)]\s*(?:and|but|also|plus|then)\s+", re.IGNORECASE)
_RULE_WORDS = re.compile(
    r"\b(?:must|never|avoid\w*|keep\w*|stay\w*|before|after|precedes?|follows?|banned)\b|n't\b",
    re.IGNORECASE,
)


def _after_corrections(text: str, pieces: list[tuple[int, int]]) -> list[tuple[int, int]]:
    """``pieces`` with each correction that goes on, after ", and", to a rule of its own cut
    there."""
    out = []
    for x, y in pieces:
        cut = None
        if CORRECTION_START.match(lower_text(text[x:y])):
            for m in _CORRECTION_THEN.finditer(text, x, y):
                rest = text[m.end() : y]
                if names_ids(text[x : m.start()]) and names_ids(rest) and _RULE_WORDS.search(rest):
                    cut = m
                    break
        out += [(x, cut.start()), (cut.end(), y)] if cut else [(x, y)]
    return out


#: Words that make what follows a withdrawal a rule of its own, not the reason for it.
_RULE_AFTER_CANCEL = re.compile(r"\b(?:not|no|closed|off[- ]limits|out of|only)\b")


def _after_cancels(
    text: str, pieces: list[tuple[int, int]]
) -> tuple[list[tuple[int, int]], set[int]]:
    """``pieces`` with each that opens with a withdrawal and goes on to name ids cut after the
    withdrawal ("Forget that, robot 8 must avoid task 3"); and the starts of the pieces cut off
    that say why, with no rule words ("scratch the depot part - the sensors on depot 3 came
    back clean"): reports."""
    out = []
    because = set()
    for x, y in pieces:
        m = _CANCEL_THEN.match(text[x:y])
        rest = text[x + m.end() : y] if m else ""
        low = lower_text(rest)
        meant = _MEANT.match(low)  # "ignore that, it was meant for robot 9": one
        meant = meant or ONLY_IDS_REST.match(rest)  # "nvm, depot 2": the ids meant
        meant = meant or _WHOSE.search(low)  # "scratch that: robot 4 is the one"
        swap = _NOT_OLD.search(low)  # "scratch that, robot 5 not robot 4": the ids meant
        swapped = swap is not None and only_ids(low[: swap.start()]) and only_ids(low[swap.end() :])
        if m and names_ids(rest) and not _LIFT_WORDS.search(low) and not (meant or swapped):
            out += [(x, x + len(m[0].rstrip(" ,;:-\u2013\u2014"))), (x + m.end(), y)]
            if not _RULE_WORDS.search(rest) and not _RULE_AFTER_CANCEL.search(low):
                because.add(x + m.end())
        else:
            out.append((x, y))
    return out, because


#: "no depot 1", "no entry to task 4" (no comma after "no"): a ban on the robots before a dash.
_NO_PLACE = re.compile(r"^no\s+(?:(?:depots?|tasks?|jobs?|nodes?)\s*#?\d|entry\b|access\b|go\b)")
#: A piece that names robots and nothing else ("robot 3", "1) robots 2 and 4").
_ROBOTS_ONLY = re.compile(
    r"^\W*(?:[a-z]+(?:\s+[a-z]+)?\s*:\s*)?(?:\(?\d{1,2}[).]\s*)?(?:robots?|bots?|units?|r)\s*#?\d+(?:\s*(?:,|and|&)\s*(?:(?:robots?"
    r"|bots?|units?|r)\s*)?#?\d+)*[\s:]*$"
)


#: The mark of an item of a list written inside a sentence ("1) ..., 2) ..., 3) ...").
_INLINE_ITEM = re.compile(r"\(?\d{1,2}\)\s+\D")


#: The word between the ids meant and the ids they replace ("robot 5, not robot 4").
_NOT_OLD = re.compile(r"\s*,?\s*\b(?:not|instead of|rather than|in place of)\s+")


#: Whose the rule just withdrawn is ("scratch that: robot 4, not robot 3, is the one to keep
#: out", "forget that, it's robot 4 that must avoid it"): the withdrawal's own words.
_WHOSE = re.compile(
    r"\b(?:is|are|was|were) the (?:one|ones)\b|^(?:it'?s|it is)\s.+?\s(?:that|who)\b"
)


#: What the rule just withdrawn was for ("ignore that, it was meant for robot 9"): the
#: withdrawal's own words, which make it a correction of ids.
_MEANT = re.compile(
    r"(?:it|that|this)(?:\s+(?:one|rule|ban))?\s+(?:was|is|should be|should have been)\s+"
    r"(?:(?:meant|supposed to be|intended|actually|really)\s+)*(?:for|about)\b"
)


#: A permission after a withdrawal ("never mind, robot 2 can go to task 4 after all"): the
#: withdrawal's own words, not a statement of their own.
_LIFT_WORDS = re.compile(r"\b(?:can|may|is allowed|are allowed|is fine|after all|again)\b")


#: The comma before a hedged deadline that ends a sentence (:data:`nl2ltl.reasons.DEADLINE`).
_DEADLINE_CUT = re.compile(
    r",\s*(?=(?:(?:and|but)\s+)?(?:ideally|preferably|hopefully|if (?:at all )?possible"
    r"|if (?:we|you) can|where possible|whenever possible)\s*,?\s+(?:by|no later than|before"
    r"|not after)\s+[^,;]*$)",
    re.IGNORECASE,
)


#: A clause that only says the clause before holds for more robots ("and robot 4 too"): it is
#: of that clause's kind.
_ALSO_ELLIPSIS = re.compile(
    r"^(?:and\s+)?(?:robots?|bots?|units?|agvs?)\s*#?\d+(?:\s*(?:,|and|&)\s*(?:robots?\s*)?#?\d+)*"
    r"\s+(?:too|as well|also)[\s.!]*$|^(?:and\s+)?so\s+(?:does|do|can|may|is|are|should|must)\s+"
    r"(?:robots?|bots?|units?|agvs?)\s*#?\d"
)


def _scopes_over_sentence(reason: Reason | None, clause: str) -> bool:
    """Whether a clause that names no ids makes its whole sentence not a rule: a hedge or a
    condition does ("..., if possible"), and so does a bare time window ("..., but only until
    17:00"); a remark on manner or a report beside a rule does not, nor does a hedged deadline
    cut off an order ("..., ideally by 10:30")."""
    if DEADLINE.match(clause.strip()):
        return False
    if reason is Reason.TIME_WINDOW:
        return _WINDOW_FRAGMENT.match(clause.strip()) is not None
    return reason in (Reason.PREFERENCE, Reason.HYPOTHETICAL)


def _clauses(
    text: str, a: int, b: int, reason_of_whole: Reason | None
) -> list[tuple[int, int, Reason | None]]:
    """A statement as one piece with its reason, or cut into clauses where only some of them
    are not rules and those name ids of their own."""
    if reason_of_whole is None and said_fine(lower_text(text[a:b]), lower_text(text[a:b])):
        return [(a, b, Reason.PERMISSION)]  # "Actually, depot 2 is fine for robot 5"
    if reason_of_whole is not None or CORRECTION_START.match(lower_text(text[a:b])):
        return [(a, b, reason_of_whole)]
    whole = lower_text(text[a:b])
    parts = [(x, y) for x, y in _spans(text, _CLAUSE_CUT, a, b) if x < y]
    deadline = _DEADLINE_CUT.search(text, *parts[-1])
    tasks = deadline and [m for m in mentions(text[a : deadline.start()]) if m.kind == "task"]
    if deadline and tasks and len(tasks) >= 2:  # "task 4 before task 6, ideally by 10:30"
        parts[-1:] = [(parts[-1][0], deadline.start()), (deadline.end(), parts[-1][1])]
    lead = _SUBORDINATE_LEAD.match(text, parts[0][0], parts[0][1])
    if lead:
        parts[:1] = [(parts[0][0], lead.end()), (lead.end(), parts[0][1])]
    reasons = [clause_reason(lower_text(text[x:y]), whole) for x, y in parts]
    if not any(reasons):
        return [(a, b, None)]
    named = [names_ids(text[x:y]) for x, y in parts]
    first = next(r for r in reasons if r)
    hedged_whole = any(
        _scopes_over_sentence(r, lower_text(text[x:y]))
        for (x, y), r, n in zip(parts, reasons, named, strict=True)
        if not n
    )
    if hedged_whole or all(reasons) or len(parts) == 1:
        return [(a, b, first)]
    out: list[tuple[int, int, Reason | None]] = []
    for (x, y), r, n in zip(parts, reasons, named, strict=True):
        if r is not None and not n and not DEADLINE.match(lower_text(text[x:y]).strip()):
            r = None  # "..., and go slowly": names nothing, stays with the rule beside it
        if (
            out
            and r is None
            and out[-1][2] is not None
            and _ALSO_ELLIPSIS.match(lower_text(text[x:y]))
        ):
            out[-1] = (out[-1][0], y, out[-1][2])  # "ideally robot 3 avoids it, and robot 4 too"
        elif out and r is None and not has_numbers(text[x:y]) and out[-1][2] is not None:
            out[-1] = (out[-1][0], y, out[-1][2])  # "... yesterday but didn't": the report's
        elif out and out[-1][2] is None and r is None:
            out[-1] = (out[-1][0], y, None)
        else:
            out.append((x, y, r))
    return out


#: Where a sentence goes on after a condition or before a question as a statement of its own:
#: "If robot 5 is free, it can do task 4; either way robot 5 must not enter depot 1", "Robot 3
#: must avoid depot 1, but could robot 4 take over task 2?".
_ASIDE_CUT = re.compile(
    r"\s*[;,]\s*(?:(?:and|but)\s+)?(?=(?:either way|regardless|in any case|in any event|anyway"
    r"|whatever happens|no matter what)\b)"
    r"|\s*[;,]\s*(?:and|but|so)\s+(?=(?:could|can|would|should|will|shall|is|are|do|does|did"
    r"|what about|how about)\b[^.;!?]*\?\s*$)",
    re.IGNORECASE,
)


def _cut_at_aside(text: str, a: int, b: int) -> list[tuple[int, int]]:
    """``text[a:b]`` cut where it goes on, after a condition or before a question, to a
    statement of its own (:data:`_ASIDE_CUT`) that names ids, as does what comes before."""
    m = _ASIDE_CUT.search(text, a, b)
    if m is None or not names_ids(text[a : m.start()]) or not names_ids(text[m.end() : b]):
        return [(a, b)]
    return [(a, m.start()), (m.end(), b)]


def split_statements(text: str) -> tuple[Statement, ...]:
    """The statements of a message in order, each with its :func:`classify` reason.

    Args:
        text: the operator's message.

    Returns:
        The statements; ``()`` for blank text.
    """
    if not isinstance(text, str):
        raise TypeError(f"text must be a str, got {type(text).__name__}")
    out: list[Statement] = []
    spelt, back = _respelt(text)  # "Disregrad that, robot 4 ...": cut as "disregard that"
    for a, b in _sentences(spelt):
        lead = HYPOTHETICAL_LEAD.match(lower_text(spelt[a:b]))  # "Suppose ...; then ...": one
        pieces, because = [(a, b)], set[int]()
        if not lead:
            pieces, because = _after_cancels(spelt, _soft_cuts(spelt, a, b))
        pieces = [p for x, y in pieces for p in _cut_at_aside(spelt, x, y)]
        for x, y in _after_corrections(spelt, pieces):
            for c, d, reason in _clauses(spelt, x, y, sentence_reason(lower_text(spelt[x:y]))):
                if x in because and reason is None:
                    reason = Reason.REPORT  # why a rule was withdrawn
                c, d = _strip(spelt, c, d)
                c, d = (back[c], back[d]) if back else (c, d)
                out.append(Statement(len(out) + 1, text[c:d], c, d, reason))
    for k in range(len(out) - 1):  # "Robot 7 came back from repair. It must avoid depot 2."
        report, rule = out[k], out[k + 1]
        pronoun = rule.reason is None and _PRONOUN_RULE.match(lower_text(rule.text))
        robots = [m for m in mentions(report.text) if m.kind == "robot"]
        if len(robots) == 1 and pronoun_robot(rule.text):
            continue  # the message reading writes the robot in ("Robot 8 ...; it must ...")
        if report.reason is Reason.REPORT and pronoun:  # the rule needs the report's robot
            out[k] = replace(report, reason=None)
    return tuple(out)


_WORD = re.compile(r"\b[a-z]{3,}\b", re.IGNORECASE)


def _respelt(text: str) -> tuple[str, list[int] | None]:
    """``text`` with its misspelt correction words spelt right
    (:func:`~nl2ltl.correction_spelling.fix_correction_spelling`), so the cuts before and after
    them are found, and where each of its places was in ``text`` (None where nothing changed)."""
    parts: list[str] = []
    back: list[int] = []
    pos = 0
    for m in _WORD.finditer(text):
        word = fix_correction_spelling(m[0].lower())
        if word == m[0].lower():
            continue
        parts += [text[pos : m.start()], word]
        back += range(pos, m.start())
        back += (m.start() + min(k, len(m[0]) - 1) for k in range(len(word)))
        pos = m.end()
    if not parts:
        return text, None
    parts.append(text[pos:])
    back += range(pos, len(text) + 1)
    return "".join(parts), back


#: A rule whose subject is a pronoun ("It must stay out of depot 2", "so from now on it must
#: ..."): it names its robot only in the statement before it.
_PRONOUN_RULE = re.compile(
    r"^(?:(?:so|and|therefore|hence|thus|now|from now on|going forward|then)\b[\s,]*)*"
    r"(?:it|they|he|she|this robot|that robot|the robot|this one|that one|both)\b(?!\s+(?:is|was)"
    r"\s+(?:fine|ok|okay|back|fixed|repaired))"
)
