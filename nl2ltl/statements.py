"""An operator's message cut into statements, each read as a hard rule or as something else.

A message is cut at sentence ends (``.``, ``!`` or ``?`` before a space, a line break), and at a
``;`` or a spaced dash (`` - ``) where what follows starts a statement of its own: it names a
robot, task, depot or node and so does what comes before, or it starts a correction ("- no,
depot 3"). Lists and orderings are never cut ("robots 1 - 3", "T10, T11 - one after the other").

Each statement is then read for what it is (:func:`classify`): a hard rule, which the
translator reads, or one of the kinds of :class:`Reason` that state no rule the clause schema
can hold:

- a question ("Can robot 3 use depot 2?"), but not a polite request ("Could you make sure
  task 4 waits for task 9?") nor a rule with a tag ("..., ok?");
- a hypothetical ("Say we closed depot 2, ...", "If robot 5 breaks down, ...", "robot 6 would
  ...");
- a preference ("preferably", "ideally", "if possible", "nice to have", "not a hard
  requirement");
- a report of what happened ("Last night robot 6 scraped the door of depot 2"), unless the
  statement also lays down a rule ("..., so from now on robot 6 must stay out of depot 2");
- a time window or schedule ("after lunch", "from 15:00 to 17:00", "by noon", "scheduled"):
  the clauses hold at all times, so a rule for a window is not one of them;
- a manner or speed remark ("go slowly through depot 2"), unless it also bans an entry.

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
from dataclasses import dataclass
from enum import StrEnum

from nl2ltl.mentions import mentions
from nl2ltl.number_words import digits_for_number_words

__all__ = [
    "CORRECTION_START",
    "Reason",
    "Statement",
    "classify",
    "split_statements",
]


class Reason(StrEnum):
    """Why a statement gave no clause."""

    QUESTION = "question"
    HYPOTHETICAL = "hypothetical"
    PREFERENCE = "preference"
    REPORT = "report"
    TIME_WINDOW = "time window"
    MANNER = "manner"
    #: names no robot, task, depot or node: a greeting, a count, a reason, a sign-off
    NO_IDS = "no ids"
    PERMISSION = "permission"
    LIFTED = "lifted ban"
    #: names ids, but the translator read no rule in it
    NO_RULE = "no rule"
    #: withdrawn by a later statement of the message
    CANCELLED = "cancelled"
    #: a correction that names nothing it could apply to
    UNRESOLVED = "unresolved correction"

    def __str__(self) -> str:
        return self.value

    @property
    def words(self) -> str:
        """The reason in a few words, for people."""
        return _WORDS[self]


_WORDS = {
    Reason.QUESTION: "a question",
    Reason.HYPOTHETICAL: "a hypothetical or a condition",
    Reason.PREFERENCE: "a preference, not a hard rule",
    Reason.REPORT: "a report of what happened",
    Reason.TIME_WINDOW: "a time window or schedule (clauses hold at all times)",
    Reason.MANNER: "a remark on manner or speed",
    Reason.NO_IDS: "names no robot, task, depot or node",
    Reason.PERMISSION: "a permission",
    Reason.LIFTED: "a lifted ban",
    Reason.NO_RULE: "no rule found in it",
    Reason.CANCELLED: "withdrawn by a later statement",
    Reason.UNRESOLVED: "a correction that matches no earlier rule",
}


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


# -- cues ----------------------------------------------------------------------------------------
# Text is lower-cased (and curly quotes made straight) before these are matched.

#: A statement that corrects or withdraws an earlier one starts so (after an "oh", "oops" ...).
CORRECTION_START = re.compile(
    r"^(?:(?:oh|oops|whoops|hmm|ah|er|um|wait|sorry|apologies|my bad|my mistake|ugh|and|but)"
    r"\b[\s,!.:-]*)*"
    r"(?:no\b(?!\s+(?:robots?|bots?|units?|one|entry|access|go|longer|need)\b)|nope\b|correction\b"
    r"|actually\b|i mean\b|i meant\b|make (?:that|it)\b|change (?:that|it) to\b"
    r"|that should (?:be|read|say)\b|should (?:be|have been|read)\b|rather\b|or rather\b"
    r"|scratch\b|strike\b|forget\b|disregard\b|ignore\b|never ?mind\b|cancel\b|delete\b"
    r"|remove\b|drop\b|undo\b|retract\b|withdraw\b|take (?:that|it) back\b|i take\b"
    r"|i had\b|(?:it'?s|its|that'?s) (?:the )?(?:other way|opposite|reverse)"
    r"|(?:the )?other way (?:round|around)|swap\b|flip\b|reverse\b)"
)

_LEAD = (
    r"^(?:(?:ok|okay|so|and|also|now|hey|hi|btw|by the way|oh|one more thing|quick question)"
    r"\b[\s,:;!-]*)*"
)
_INTERROGATIVE = re.compile(
    _LEAD + r"(?:quick question\b|question\b|is|are|was|were|am|can|could|should|would|will|shall"
    r"|do|does|did|has|have|had|may|might|must|why|what|when|where|which|who|whom|whose|how"
    r"|isn't|aren't|can't|couldn't|shouldn't|won't|wouldn't|doesn't|don't|didn't|hasn't|haven't"
    r"|any (?:chance|reason|idea|update|news)|anyone|anybody|does anyone)\b"
)
#: "Could you make sure ...": a request, read as the rule it asks for.
_REQUEST = re.compile(
    _LEAD + r"(?:can|could|would|will)\s+(?:you|we|someone|somebody|you guys|y'all)\s+"
    r"(?:please\s+|kindly\s+|just\s+|also\s+)*(?!tell|check|confirm|let me|say|find|see|explain"
    r"|remind|look|verify|think|know|clarify|help me|remember)\w+"
)
_TAG = re.compile(
    r",\s*(?:ok|okay|right|yes|yeah|alright|all right|got it|understood|clear"
    r"|thanks|thank you|agreed|deal|yes or no)\s*\?+\s*$"
)
_INDIRECT_QUESTION = re.compile(
    _LEAD + r"(?:i (?:was )?wonder(?:ing)?|do you know|does anyone know|can someone tell me"
    r"|i'?m not sure (?:if|whether)|not sure (?:if|whether))\b"
)

#: A condition or supposition that leads a sentence: the rest depends on it.
_HYPOTHETICAL_LEAD = re.compile(
    r"^(?:(?:and|but|also|so|now|ok|okay|hmm|just|oh|one more thing)\b[\s,:]*)*"
    r"(?:if(?!\s+(?:possible|at all possible|(?:you|we) can|feasible|convenient)\b)"
    r"|say|let'?s say|suppose|supposing|imagine|assuming|assume|what if|in case"
    r"|in the event (?:that|of)|hypothetically|in theory|theoretically|were|should(?= \w+ \d)"
    r"|provided(?: that)?|on the off chance)\b"
)
#: A condition or supposition inside a clause.
_HYPOTHETICAL = re.compile(
    r"(?<!know )(?<!ask )(?<!see )(?<!check )(?<!wonder )(?<!sure )(?<!tell me )(?<!only )\bif\b"
    r"(?!\s+(?:possible|at all possible|you (?:like|want|wish|prefer|please|can|could)"
    r"|need be|needed|necessary|feasible|convenient|so)\b)"
    r"|\b(?:in case|assuming|supposing|hypothetically|in the event (?:that|of)|were .{0,30}to)\b"
    r"|\b(?:\d+|it|they|we|that|this one|he|she)\s+(?:would|'d)\s+(?!like|prefer|rather|love"
    r"|be (?:nice|good|great|better|ideal))\w+"
)
_PREFERENCE = re.compile(
    r"\b(?:preferabl[ey]|preferred|prefers?|ideally|if (?:at all )?possible|wherever possible"
    r"|where possible|whenever possible|when possible|as far as possible|as much as possible"
    r"|if (?:you|we) can|if feasible|if convenient|nice to have|nice-to-have"
    r"|(?:would|'d) be (?:nice|good|great|better|ideal|helpful)|not (?:a|an) (?:hard|strict|firm"
    r"|absolute) (?:rule|requirement|constraint|must)|not (?:strictly )?(?:required|mandatory"
    r"|essential)|no hard (?:rule|requirement)|optional(?:ly)?|soft (?:rule|constraint"
    r"|requirement|preference)|(?:try|trying|attempt) to|if it'?s not too much trouble"
    r"|(?:would|'d) (?:like|love|prefer|rather)|rather than|better if|nice if|where you can"
    r"|no big deal|(?:we|i) (?:prefer|favou?r)|usually|typically|normally|tends? to"
    r"|if you get the chance|when you get a chance|bonus if|it'?s a wish|wish list)\b"
)
_PAST_TIME = re.compile(
    r"\b(?:yesterday|last (?:night|week|shift|time|month|year|monday|tuesday|wednesday|thursday"
    r"|friday|saturday|sunday|evening|run)|earlier (?:today|this (?:morning|week|shift))"
    r"|ago|previously|the other day|over the weekend|on (?:monday|tuesday"
    r"|wednesday|thursday|friday|saturday|sunday)|during the (?:night|last|previous) shift"
    r"|overnight|just now)\b"
)
_PAST_VERB = re.compile(
    r"\b(?:was|were|went|entered|visited|scraped|bumped|hit|crashed|collided|broke|got|stalled"
    r"|stopped|ran|drove|did|had|finished|completed|delivered|dropped|spilled|failed|caused"
    r"|damaged|blocked|tripped|reported|happened|came|left|took|wandered|strayed|knocked"
    r"|skipped|missed|lost|overheated|died|rolled|backed)\b"
)
_INCIDENT = re.compile(
    r"\b(?:scraped|bumped into|crashed|collided|broke down|got stuck|tripped|spilled|knocked"
    r" over|overheated|wandered into|strayed into)\b"
)
#: A rule laid down in the present, which a report before it does not undo.
_OBLIGATION = re.compile(
    r"\b(?:must|mustn't|has to|have to|needs? to|should|shall|is to|are to|from now on"
    r"|going forward|henceforth|until further notice|from today|never|don't|do not|may not"
    r"|cannot|can't|keep|stay|avoid)\b|\b(?:is|are) (?:not allowed|banned|barred|forbidden"
    r"|prohibited|off limits|off-limits)\b"
)
_CLOCK = (
    r"(?:\d{1,2}[:.]\d{2}(?:\s*(?:am|pm|h|hrs)\b)?|\d{1,2}\s*(?:am|pm|o'?clock)\b"
    r"|\d{3,4}\s*h(?:rs|ours)?\b|noon|midday|midnight|lunch(?:time)?|the (?:lunch |coffee )?break"
    r"|(?:the )?shift change|(?:the )?end of (?:the )?(?:shift|day)|tonight|tomorrow|dawn"
    r"|this (?:afternoon|evening)|the (?:morning|afternoon|evening|night) shift)"
)
_TIME_WINDOW = re.compile(
    rf"\b(?:from|between)\s+(?:about\s+)?{_CLOCK}\s*(?:to|until|till|and|-|through)\s*{_CLOCK}"
    rf"|\b(?:until|till|til|before|after|by|starting(?: at)?|from|since|not before|no later"
    rf" than|for the rest of)\s+(?:about\s+|around\s+)?{_CLOCK}"
    rf"|\b{_CLOCK}\s*(?:-|to)\s*{_CLOCK}"
    r"|\b(?:for|during|in) the next \d+\s*(?:min(?:ute)?s?|h(?:ou)?rs?)\b"
    r"|\bfor (?:an?|one|two|three|four|\d+) (?:more )?(?:hours?|minutes?|mins?)\b"
    r"|\b(?:scheduled|is booked|are booked|booked (?:for|in)|maintenance window|service window"
    r"|planned for|on the schedule|rota for (?:today|tomorrow))\b"
)
_MANNER = re.compile(
    r"\b(?:slow(?:ly|er)?|slow down|carefully|careful|cautious(?:ly)?|gently|(?:reduced|low"
    r"|lower|half|top|full|walking|crawl(?:ing)?) (?:speed|pace)|speed (?:limit|up|down)"
    r"|go easy|take it easy|easy around|quietly|no faster than|max(?:imum)? speed|km/h|mph"
    r"|don'?t rush|no rushing|no speeding|honk|beep|lights on|in reverse|single file"
    r"|one at a time)\b"
)
#: A ban on entering a place, which a manner remark beside it does not make softer.
_ENTRY_BAN = re.compile(
    r"\b(?:avoid\w*|stay(?:s|ing)? (?:out|away|clear)|keep\w* (?:\w+ ){0,6}?(?:out|away|clear)"
    r"|banned|barred|forbidden|prohibited|off limits|off-limits|no-go|locked out"
    r"|(?:must|may|should|shall) not (?:enter|visit|go)|never (?:enter|visit|go)"
    r"|not (?:allowed|permitted) (?:in|at|into|near|to)|mustn't|can'?t (?:enter|go|visit))\b"
)

# Cuts between statements, and between the clauses of one sentence.
_ABBREVIATION = re.compile(r"\b(?:e\.g|i\.e|etc|approx|no|nr|vs|dr|st|min|max|fig|ca)\.$", re.I)
_SENTENCE_END = re.compile(r"(?<=[.!?])[\"')\]]*\s+|\s*\n\s*")
_SOFT_CUT = re.compile(
    r"\s*;\s*|\s+[-\u2013\u2014]+\s+|\s*[\u2013\u2014]\s*"
    r"|,\s*(?=(?:no,|nope\b|sorry,|i mean\b|i meant\b|make (?:that|it)\b|or rather\b"
    r"|correction\b))",
    re.IGNORECASE,
)
_CLAUSE_CUT = re.compile(
    r",\s*(?:and|but|while|whereas|although|though|so|yet|however)\s+|\s+(?:but|whereas|while)\s+"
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
    r"|starting|since|for|during|in the next|not before|no later than)\b"
)


def _has_numbers(text: str) -> bool:
    """Whether ``text`` holds a number, in digits or as a number word after an id noun."""
    return bool(re.search(r"\d", text)) or digits_for_number_words(text) != text


def _names_ids(text: str) -> bool:
    """Whether ``text`` names a robot, task, depot or node ("robot 3", "robot three")."""
    return bool(mentions(text)) or (
        _has_numbers(text) and bool(mentions(digits_for_number_words(text)))
    )


def _lower(text: str) -> str:
    return text.lower().replace("\u2019", "'").replace("\u2018", "'")


def _clause_reason(low: str, whole: str) -> Reason | None:
    """The reason one clause ``low`` is not a rule (``whole``: its whole statement)."""
    if _TIME_WINDOW.search(low):
        return Reason.TIME_WINDOW
    if _PREFERENCE.search(low):
        return Reason.PREFERENCE
    if _HYPOTHETICAL.search(low):
        return Reason.HYPOTHETICAL
    if _MANNER.search(low) and not _ENTRY_BAN.search(low):
        return Reason.MANNER
    past = (_PAST_TIME.search(low) and _PAST_VERB.search(low)) or _INCIDENT.search(low)
    if past and not _OBLIGATION.search(whole):
        return Reason.REPORT
    return None


def _sentence_reason(low: str) -> Reason | None:
    """The reason a whole sentence is not a rule, whatever its clauses say."""
    low = low.strip()
    if _INDIRECT_QUESTION.match(low):
        return Reason.QUESTION
    if low.rstrip("\"') ").endswith("?"):
        if _TAG.search(low) or _REQUEST.match(low):
            return None  # "..., ok?" and "Could you make sure ...?" ask for the rule they state
        return Reason.QUESTION
    if _HYPOTHETICAL_LEAD.match(low):
        return Reason.HYPOTHETICAL
    return None


def classify(text: str) -> Reason | None:
    """Why a statement is not a hard rule, or None when it may be one.

    >>> classify("Could you make sure task 22 waits for task 9?") is None
    True
    >>> classify("Robots 1-3 get new batteries after lunch."), classify("Go slowly past D2.")
    (<Reason.TIME_WINDOW: 'time window'>, <Reason.MANNER: 'manner'>)
    """
    low = _lower(text)
    return _sentence_reason(low) or _clause_reason(low, low)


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
    for m in _SENTENCE_END.finditer(text):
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
        if text[out[-1][1] : x].strip() == "," and not _has_numbers(prev):
            out[-1] = (out[-1][0], y)  # "Sorry, I meant ...": the correction's own words
            continue
        own = _has_numbers(piece) and not piece[:1].isdigit()
        own = own and (_names_ids(prev) or classify(prev) is not None)
        reason = classify(piece)
        remark = not _has_numbers(piece) and reason is not None  # "; it charges for two hours"
        remark = remark and not _scopes_over_sentence(reason, _lower(piece))
        if own or remark or CORRECTION_START.match(_lower(piece)) or reason is Reason.QUESTION:
            out.append((x, y))
        else:
            out[-1] = (out[-1][0], y)  # "T10, T11 - one after the other": one statement
    return out


def _scopes_over_sentence(reason: Reason | None, clause: str) -> bool:
    """Whether a clause that names no ids makes its whole sentence not a rule: a hedge or a
    condition does ("..., if possible"), and so does a bare time window ("..., but only until
    17:00"); a remark on manner or a report beside a rule does not."""
    if reason is Reason.TIME_WINDOW:
        return _WINDOW_FRAGMENT.match(clause.strip()) is not None
    return reason in (Reason.PREFERENCE, Reason.HYPOTHETICAL)


def _clauses(
    text: str, a: int, b: int, reason_of_whole: Reason | None
) -> list[tuple[int, int, Reason | None]]:
    """A statement as one piece with its reason, or cut into clauses where only some of them
    are not rules and those name ids of their own."""
    if reason_of_whole is not None or CORRECTION_START.match(_lower(text[a:b])):
        return [(a, b, reason_of_whole)]
    whole = _lower(text[a:b])
    parts = [(x, y) for x, y in _spans(text, _CLAUSE_CUT, a, b) if x < y]
    lead = _SUBORDINATE_LEAD.match(text, parts[0][0], parts[0][1])
    if lead:
        parts[:1] = [(parts[0][0], lead.end()), (lead.end(), parts[0][1])]
    reasons = [_clause_reason(_lower(text[x:y]), whole) for x, y in parts]
    if not any(reasons):
        return [(a, b, None)]
    named = [_names_ids(text[x:y]) for x, y in parts]
    first = next(r for r in reasons if r)
    hedged_whole = any(
        _scopes_over_sentence(r, _lower(text[x:y]))
        for (x, y), r, n in zip(parts, reasons, named, strict=True)
        if not n
    )
    if hedged_whole or all(reasons) or len(parts) == 1:
        return [(a, b, first)]
    out: list[tuple[int, int, Reason | None]] = []
    for (x, y), r, n in zip(parts, reasons, named, strict=True):
        if r is not None and not n:
            r = None  # "..., and go slowly": names nothing, stays with the rule beside it
        if out and out[-1][2] is None and r is None:
            out[-1] = (out[-1][0], y, None)
        else:
            out.append((x, y, r))
    return out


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
    for a, b in _sentences(text):
        lead = _HYPOTHETICAL_LEAD.match(_lower(text[a:b]))  # "Suppose ...; then ...": one
        for x, y in [(a, b)] if lead else _soft_cuts(text, a, b):
            for c, d, reason in _clauses(text, x, y, _sentence_reason(_lower(text[x:y]))):
                c, d = _strip(text, c, d)
                out.append(Statement(len(out) + 1, text[c:d], c, d, reason))
    return tuple(out)
