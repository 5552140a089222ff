"""Where one sentence of a message is cut into statements: at ``;``, at a spaced dash
(`` - ``) and at a comma before a correction word ("..., no, depot 3"), and where the pieces
stay one statement.

:func:`soft_cuts` cuts a sentence there where what follows is a statement of its own: it names
ids and so does what comes before, it starts a correction, or it is a remark beside the rule
("; it charges for two hours"). The pieces of one correction ("not robot 4 - robot 7", "strike
the 9, make it 19"), a list or an ordering ("T10, T11 - one after the other") and a request for
opinions ("- thoughts?") stay one statement. :func:`after_corrections` cuts a correction that
goes on to a rule of its own ("actually make that depot 2, and robot 4 must avoid task 5"), and
:func:`after_cancels` a withdrawal that goes on to one ("Forget that, robot 8 must avoid task
3"). :mod:`nl2ltl.statements` cuts a message into sentences and reads the pieces; it shares the
spans these work on (:func:`spans`, :func:`strip`) and :func:`scopes_over_sentence`.

>>> text = "Robot 3 must avoid depot 1 - no, depot 3. Task 4 before task 9; robot 2 avoids depot 1."
>>> [text[a:b] for a, b in soft_cuts(text, 0, 41)]
['Robot 3 must avoid depot 1', 'no, depot 3.']
>>> [text[a:b] for a, b in soft_cuts(text, 42, len(text))]
['Task 4 before task 9', 'robot 2 avoids depot 1.']
"""

from __future__ import annotations

import re
from collections.abc import Iterator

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
from nl2ltl.reasons import (
    CORRECTION_START,
    Reason,
    classify,
    has_numbers,
    lower_text,
    names_ids,
)
from nl2ltl.state_cues import DEADLINE
from nl2ltl.which_rule_cues import ABOUT, STRUCK_PLACED

__all__ = [
    "after_cancels",
    "after_corrections",
    "scopes_over_sentence",
    "soft_cuts",
    "spans",
    "strip",
]


#: A withdrawal of the whole message ("please disregard my message"), a statement of its own.
_WHOLE_CANCEL = (
    r"(?:so\s+)?(?:please\s+)?(?:disregard|ignore|scrap|scratch|forget|cancel|delete)\s+"
    r"(?:my|this|the|that)\s+(?:whole\s+|entire\s+)?(?:message|note|post|e-?mail)\b"
)

#: Where a sentence may be cut (:func:`soft_cuts` decides where it is).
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


def spans(text: str, cut: re.Pattern[str], start: int, end: int) -> Iterator[tuple[int, int]]:
    """The pieces of ``text[start:end]`` between the matches of ``cut``, stripped."""
    pos = start
    for m in cut.finditer(text, start, end):
        yield pos, m.start()
        pos = m.end()
    yield pos, end


def strip(text: str, a: int, b: int) -> tuple[int, int]:
    while a < b and text[a].isspace():
        a += 1
    while b > a and text[b - 1].isspace():
        b -= 1
    return a, b


def soft_cuts(text: str, a: int, b: int) -> list[tuple[int, int]]:
    """A sentence cut at ``;``, spaced dashes and a comma before a correction word ("..., no,
    depot 3") where what follows is a statement of its own."""
    pieces = [strip(text, x, y) for x, y in spans(text, _SOFT_CUT, a, b)]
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
        remark = remark and not scopes_over_sentence(reason, lower_text(piece))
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


def after_corrections(text: str, pieces: list[tuple[int, int]]) -> list[tuple[int, int]]:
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


def after_cancels(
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


#: A time window with no ids of its own that still bounds the rule beside it ("..., but only
#: until 17:00"), unlike an instruction of its own ("..., while please report back by 19:45").
_WINDOW_FRAGMENT = re.compile(
    r"^(?:(?:only|just|and|but|at least|not|that'?s|this is|it'?s|which is|the (?:ban|rule"
    r"|restriction) (?:is|holds|applies))\s+)*(?:from|between|until|till|til|before|after|by"
    r"|starting|since|for|during|in the next|not before|no later than|this (?:afternoon|evening"
    r"|morning)|tonight|today)\b"
)


def scopes_over_sentence(reason: Reason | None, clause: str) -> bool:
    """Whether a clause that names no ids makes its whole sentence not a rule: a hedge or a
    condition does ("..., if possible"), and so does a bare time window ("..., but only until
    17:00"); a remark on manner or a report beside a rule does not, nor does a hedged deadline
    cut off an order ("..., ideally by 10:30")."""
    if DEADLINE.match(clause.strip()):
        return False
    if reason is Reason.TIME_WINDOW:
        return _WINDOW_FRAGMENT.match(clause.strip()) is not None
    return reason in (Reason.PREFERENCE, Reason.HYPOTHETICAL)
