"""An operator's message cut into statements, each read as a hard rule or as something else.

A message is cut at sentence ends (``.``, ``!`` or ``?`` before a space, a line break), and at a
``;`` or a spaced dash (`` - ``) where what follows starts a statement of its own: it names a
robot, task, depot or node and so does what comes before, or it starts a correction ("- no,
depot 3"). Lists and orderings are never cut ("robots 1 - 3", "T10, T11 - one after the other").
:mod:`nl2ltl.sentence_cuts` holds the cuts within a sentence.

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
from dataclasses import dataclass, replace

from nl2ltl.correction_spelling import fix_correction_spelling
from nl2ltl.mentions import mentions
from nl2ltl.reasons import (
    CORRECTION_START,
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
from nl2ltl.sentence_cuts import (
    after_cancels,
    after_corrections,
    scopes_over_sentence,
    soft_cuts,
    spans,
    strip,
)
from nl2ltl.state_cues import DEADLINE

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


# Cuts between statements, and between the clauses of one sentence.
_ABBREVIATION = re.compile(
    r"\b(?:e\.g|i\.e|etc|approx|no|nr|vs|dr|st|min|max|fig|ca|exc|excl)\.$", re.I
)
_SENTENCE_END = re.compile(r"(?<=[.!?])[\"')\]]*\s+|\s*\n\s*|\s*[\u2022\u25aa\u25cf]\s*")
#: The items of a list written on one line with stars ("notes: * robot 6 ... * task 11 ..."):
#: an item each, where two or more stars stand between spaces.
_STAR_ITEM = re.compile(r"\s+\*\s+(?=\S)")
_CLAUSE_CUT = re.compile(
    r",\s*(?:and|but|while|whereas|although|though|so|yet|however)\s+"
    r"|\s+(?:but|whereas|while|although)\s+"
    r"|,\s*(?=(?:so )?from now on\b)",
    re.IGNORECASE,
)
#: A sentence that opens with a subordinate clause ("Although robot 4 prefers T9, ...") is cut
#: after it.
_SUBORDINATE_LEAD = re.compile(r"(?:although|though|even though|whereas|while)\b[^,]*,\s*", re.I)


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
    return [strip(text, a, b) for a, b in out if text[a:b].strip()]


#: The comma before a hedged deadline that ends a sentence (:data:`nl2ltl.state_cues.DEADLINE`).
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
    parts = [(x, y) for x, y in spans(text, _CLAUSE_CUT, a, b) if x < y]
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
        scopes_over_sentence(r, lower_text(text[x:y]))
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
            pieces, because = after_cancels(spelt, soft_cuts(spelt, a, b))
        pieces = [p for x, y in pieces for p in _cut_at_aside(spelt, x, y)]
        for x, y in after_corrections(spelt, pieces):
            for c, d, reason in _clauses(spelt, x, y, sentence_reason(lower_text(spelt[x:y]))):
                if x in because and reason is None:
                    reason = Reason.REPORT  # why a rule was withdrawn
                c, d = strip(spelt, c, d)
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
