"""Times of day, dates and durations in an operator's text, which lose their numbers.

A number in a time is never an id, but the tagger (:mod:`nl2ltl.translate`) would read "robot 3
must avoid task 5 from 15:00 to 17:00" with 15 and 17 among the ids, and "until 14:00" as an
order. :func:`neutralise_times` replaces a clock time ("15:00", "9am", "3 pm", "9.30 a.m."),
an hour span ("from 9 to 11", "between 14:30 and 16:00", "9-11am"), a bare hour after "at"
that what follows marks as one ("at 3, ...", "at 7 sharp"), a date ("the 5th", "May 3")
and a named time with an ordering word ("after lunch", "before the break") with
:data:`TIME_WORD`, and a duration ("for 2 hours", "45 mins", "the next 3 hours") with
:data:`SPAN_WORD`, each taking its preposition with it, so that "until 14:00" leaves no "until"
to read as an order. The phrase stays in the text: a time window is still there to be seen.

A bare span after an id noun is a range of ids, not hours ("tasks from 9 to 11"), and an id
before a time keeps its number ("task 12 until 14:00").
"""

from __future__ import annotations

import re

from nl2ltl.ranges import ID_NOUNS

__all__ = ["SPAN_WORD", "TIME_UNIT", "TIME_WORD", "neutralise_times"]

#: What a time of day, a date or an hour span becomes, preposition and all.
TIME_WORD = "for a while"
#: What a duration becomes ("for 2 hours", "45 minutes").
SPAN_WORD = "a while"

_NOUN = "|".join(ID_NOUNS.values())
_AMPM = r"(?:[ap]\.m\.(?=\s+(?-i:[a-z]))|[ap]\.m(?=\.)|[ap]m\b|o'?clock\b)"
_CLOCK = rf"(?:\d{{1,2}}:\d{{2}}(?:\s*{_AMPM})?|\d{{1,2}}\.\d{{2}}\s*{_AMPM}|\d{{1,2}}\s*{_AMPM})"
_HOUR = r"(?:[01]?\d|2[0-4])(?!\d|:|\.\d)"
_TIME_PREP = (
    r"(?:(?:starting|beginning|ending|effective)\s+)?"
    r"(?:from|at|by|until|till|til|before|after|since|around|about|as of|past|on|no later than)"
)
_UNTIL = r"\s*(?:-|–|\bto\b|\btill\b|\btil\b|\buntil\b|\band\b)\s*"
#: "from 9 to 11", "between 14:30 and 16:00", "9-11am", "14:00-15:00", but not "tasks from 9 to
#: 11": a span whose ends are hours, or one end a clock time.
_SPAN = re.compile(
    rf"(?<!#)(?:\b(?P<prep>from|between)\s+)?\b(?P<a>{_CLOCK}|{_HOUR}){_UNTIL}"
    rf"(?P<b>{_CLOCK}|{_HOUR})",
    re.IGNORECASE,
)
_CLOCK_AT = re.compile(rf"(?:\b{_TIME_PREP}\s+)?(?<![\w#])(?:{_CLOCK})", re.IGNORECASE)
#: A unit of time after a number ("2 hours", "45 mins"), a regular expression.
TIME_UNIT = (
    r"(?:hours?|hrs?|h|minutes?|mins?|seconds|secs?|days?|weeks?|months?|years?|shifts?"
    r"|half[- ]hours?)\b"
)
_DURATION = re.compile(
    r"(?:\b(?:the|a)\s+)?(?:\b(?:next|first|last|coming|following|other|another)\s+)?"
    rf"(?<![\w#])\d+(?:\.\d+)?(?:\s*(?:-|–|to|or)\s*\d+(?:\.\d+)?)?\s*{TIME_UNIT}",
    re.IGNORECASE,
)
_MONTHS = (
    "jan(?:uary)?|feb(?:ruary)?|mar(?:ch)?|apr(?:il)?|june?|july?|aug(?:ust)?"
    "|sep(?:t(?:ember)?)?|oct(?:ober)?|nov(?:ember)?|dec(?:ember)?"
)
#: "on the 5th", "until May 3rd" (May first only with a capital M: "robot 2 may 3" is no date),
#: "3 June"; an ordinal before a noun ("the 3rd robot") is left to the tagger.
_DATE = re.compile(
    r"(?:\b(?i:on|from|until|till|by|before|after|since)\s+)?(?:"
    rf"\b(?i:the)\s+\d{{1,2}}(?i:st|nd|rd|th)\b(?:\s+(?i:of)\s+(?i:{_MONTHS}|may)\b)?"
    rf"(?!\s+(?i:{_NOUN})\b)"
    rf"|\b(?:May|(?i:{_MONTHS}))\s+\d{{1,2}}(?i:st|nd|rd|th)?\b(?!\s*:)"
    rf"|\b\d{{1,2}}(?i:st|nd|rd|th)?\s+(?:May|(?i:{_MONTHS}))\b)"
)
_NAMED_TIME = re.compile(
    r"\b(?:before|after|until|till|by|from)\s+(?:the\s+)?"
    r"(?:lunch(?:time| break)?|(?:the\s+)?break|noon|midday|midnight|dinner|breakfast"
    r"|(?:the\s+)?(?:morning|afternoon|evening|night|day|late|early) shift|shift change"
    r"|(?:the\s+)?(?:briefing|handover|weekend|stand-?up))\b",
    re.IGNORECASE,
)


#: A bare hour after "at", marked as a time by what follows it ("At 3, robot 4 ...", "at 7
#: sharp", "at 9 tomorrow"): an id after "at" has its noun ("at depot 3").
_BARE_AT = re.compile(
    r"\b(?:at|around|about)\s+(?:about\s+|around\s+)?(?:[1-9]|1[0-9]|2[0-4])(?!\d|:|\.\d)"
    r"(?=\s*(?:,|sharp\b|today\b|tonight\b|tomorrow\b|this (?:morning|afternoon|evening)\b))",
    re.IGNORECASE,
)


def _span(m: re.Match[str]) -> str:
    clock = re.compile(_CLOCK, re.IGNORECASE)
    a_clock = clock.fullmatch(m["a"]) is not None
    if not a_clock and m["prep"] is None and clock.fullmatch(m["b"]) is None:
        return m[0]  # "3-5", "2 and 4": no sign of hours
    if not a_clock:  # "from 9 to 11" is hours, "tasks from 9 to 11" and "task 12 until 14:00" not
        before = m.string[: m.start()].rstrip().lower()
        if re.search(rf"\b(?:{_NOUN})\s*(?:#|no\.?|number)?$", before):
            return m[0]
        joined = re.search(r"\band\s*$", m.string[m.start("a") : m.start("b")], re.IGNORECASE)
        if joined and (m["prep"] or "").lower() == "from":
            return m[0]  # "all robots apart from 3 and 5": two ids, not a span of hours
    return TIME_WORD


def neutralise_times(text: str) -> str:
    """``text`` with every time of day, date, hour span and duration replaced by a phrase
    without numbers (:data:`TIME_WORD`, :data:`SPAN_WORD`).

    >>> neutralise_times("Robot 6 must avoid depot 1 from 9 to 11, and task 2 for 2 hours.")
    'Robot 6 must avoid depot 1 for a while, and task 2 for a while.'
    >>> neutralise_times("Keep tasks from 9 to 11 clear.")
    'Keep tasks from 9 to 11 clear.'
    """
    text = _SPAN.sub(_span, text)
    text = _BARE_AT.sub(TIME_WORD, _CLOCK_AT.sub(TIME_WORD, text))
    text = _DURATION.sub(SPAN_WORD, text)
    text = _DATE.sub(TIME_WORD, text)
    if " time" in text.lower():
        text = _ALWAYS.sub("", text)  # "must avoid depots 2 and 3 at all times": a plain ban
    return _NAMED_TIME.sub(TIME_WORD, text)


#: Words that say a ban always holds ("at all times"): no time of their own.
_ALWAYS = re.compile(r"\s*,?\s*\b(?:at\s+all\s+times|at\s+any\s+time)\b", re.IGNORECASE)
