"""Edits said of a rule by its place or kind, rewritten as the corrections the parser reads (a
step of :func:`nl2ltl.correction_rewrites.said_plainly`).

- A rule named by its place and an edit word: "narrow the first rule: only ..." as "correction
  to the first rule: only ...", "that first rule should read robot 9" as "the first rule should
  be robot 9".
- A robot's places: "only task 71 for robot 27" as "for robot 27, only task 71".
- A rule named by its ids before the fix: "the depot 0 ban: make that robots 30 through 35
  only" as "regarding the depot 0 ban: ...".
- A second narrowing: "and remove robot 0 from the task 8 ban too", the "too" of no weight.
- A rule widened by its place: "widen the depot 5 rule so that it also covers depot 4" as "add
  depot 4 to the depot 5 rule".
- The exception named: "the exception should be robot 2, not robot 1" as "sorry, except robot
  2".

>>> rule_edits_said_plainly("the exception should be robot 2, not robot 1",
...                         "the exception should be robot 2, not robot 1")
'sorry, except robot 2.'
"""

from __future__ import annotations

import re

__all__ = ["rule_edits_said_plainly"]

#: "Edit: the exception should be robot 2, not robot 1": in place of the exception, robot 2.
_EXCEPTION_SHOULD = re.compile(
    r"^\W*(?:(?:edit|update|correction|sorry|oops|oh|actually)\W+)*(?:the|that)\s+"
    r"(?:exception|exemption)\s+(?:should\s+(?:be|read|say|have\s+been)|is\s+meant\s+to\s+be"
    r"|was\s+meant\s+to\s+be|is\s+actually)\s+(?P<ids>(?:robots?|r)\s*#?\d+(?:\s*(?:,|and)"
    r"\s*(?:robots?\s*)?#?\d+)*)(?:\s*,?\s*not\s+[^.;!?]*)?[\s.!]*$",
    re.IGNORECASE,
)

#: "Narrow the first rule: only ...", "widen rule 2: ...": a correction of that rule.
_EDIT_THE_RULE = re.compile(
    r"^\W*(?:(?:edit|update|oh|ok|okay)\W+)*(?:narrow|tighten|restrict|limit|widen|extend"
    r"|broaden|expand)\s+(?P<rule>the\s+(?:first|second|third|fourth|last|previous)\s+"
    r"(?:rule|one|ban|order|item|line)|(?:rule|item)\s+#?\d{1,2})\s*[:,\u2013\u2014-]\s*",
    re.IGNORECASE,
)

#: "widen the depot 5 rule so that it also covers depot 4": depot 4 added to that rule.
_WIDEN_TO_COVER = re.compile(
    r"^\W*(?:(?:edit|update|oh|ok|okay|also)\W+)*(?:widen|extend|expand|broaden)\s+"
    r"(?P<rule>(?:the|that|this)\s+(?:(?:depots?|tasks?|robots?)\s+#?\d+\s+)?"
    r"(?:rule|ban|restriction|one))\s+(?:so\s+(?:that\s+)?(?:it\s+)?)?(?:also\s+)?"
    r"(?:covers?|includes?|to\s+(?:also\s+)?(?:cover|include))\s+(?:also\s+)?"
    r"(?P<ids>(?:depots?|tasks?|robots?)\s*#?\d+(?:\s*(?:,|and)\s*#?\d+)*)"
    r"(?:\s+as\s+well|\s+too)?[\s.!]*$",
    re.IGNORECASE,
)

#: "(correction on the first one:) only task 71 for robot 27": robot 27's rule, its places.
_ONLY_FOR_ROBOT = re.compile(
    r"(?P<lead>^.*?:\s*|^\W*)(?P<only>(?:only|just)\s+(?:tasks?|depots?|jobs?)\s*#?\d+(?:\s*(?:,|and)"
    r"\s*#?\d+)*)\s+for\s+(?P<who>(?:robots?|bots?|units?|r)\s*#?\d+)[\s.!]*$",
    re.IGNORECASE,
)

#: "and remove robot 0 from the task 8 ban too": a second narrowing, the "too" of no weight.
_TAKEN_OUT_TOO = re.compile(
    r"^(\W*(?:(?:and|also|oh|ok|okay|plus)\W+)*(?:remove|drop|take|exclude|leave)\b.*?)\s*,?\s+"
    r"(?:too|as\s+well)([\s.!]*)$",
    re.IGNORECASE,
)

#: "that first rule", "this last one": the rule so placed.
_THAT_NTH = re.compile(
    r"\b(?:that|this)\s+((?:first|second|third|fourth|last|other)\s+(?:rule|one|ban|order|line))\b",
    re.IGNORECASE,
)

#: "that first rule should read robot 9, not robot 1": "should be".
_SHOULD_READ = re.compile(
    r"(?<!\bi )\bshould\s+(?:read|say)\s+(?=(?:robots?|tasks?|depots?|r|t|d)\s*#?\d)", re.IGNORECASE
)


#: "The depot 0 ban: make that robots 30 through 35 only": a rule named by its ids, then the fix.
_NAMED_THEN_FIX = re.compile(
    r"^\W*(?:the|that)\s+(?P<rule>(?:depots?|tasks?|robots?)\s*#?\d+\s+(?:ban|rule|restriction"
    r"|order))\s*[:\u2013\u2014-]\s*",
    re.IGNORECASE,
)


def rule_edits_said_plainly(text: str, low: str) -> str:
    """``text`` with the edits of the module written as the corrections they are; each rewrite
    only where its words are in ``low`` (the statement lower-cased, as
    :func:`nl2ltl.correction_rewrites.said_plainly` reads it)."""
    if ":" in low or "-" in low or "\u2013" in low or "\u2014" in low:
        text = _NAMED_THEN_FIX.sub(lambda m: f"regarding the {m['rule']}: ", text)
    if ":" in low or "," in low or "-" in low:
        text = _EDIT_THE_RULE.sub(lambda m: f"correction to {m['rule']}: ", text)
    if " for " in low and ("only" in low or "just" in low):
        text = _ONLY_FOR_ROBOT.sub(r"\g<lead>for \g<who>, \g<only>.", text)
    if " too" in low or " as well" in low:
        text = _TAKEN_OUT_TOO.sub(r"\1\2", text)
    if "widen" in low or "extend" in low or "expand" in low or "broaden" in low:
        text = _WIDEN_TO_COVER.sub(lambda m: f"add {m['ids']} to {m['rule']}.", text)
    if "exception" in low or "exemption" in low:
        text = _EXCEPTION_SHOULD.sub(lambda m: f"sorry, except {m['ids']}.", text)
    if " should " in low:
        text = _SHOULD_READ.sub("should be ", text)
        text = _THAT_NTH.sub(r"the \1", text)
    return text
