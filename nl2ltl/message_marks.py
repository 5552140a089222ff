"""The marks of a chat, an e-mail or a radio call that are not statements, and the shorthand
notations of a fix, written as plain words before a message is cut into statements.

Operators paste threads and replies. What frames a statement is not part of it, and a number in
a frame is never an id:

- the number of a heading ("Update 2:", "Edit 1:", "PS 2:") is dropped, the heading kept
  ("Update:" is a correction cue of its own);
- the speakers of a thread (two or more lines opening with "Name:") are dropped from their
  lines, so is a speaker addressed at the start of a line ("Ben, no, ..."), and a speaker's
  rule taken back by name ("Sam's one is wrong, drop it", "scrap mine", "ignore my last")
  becomes a withdrawal of that rule by what it names ("disregard the rule on robot 2");
- a quoted line ("> robot 7 shouldn't go to depot 1") that repeats an earlier line is blanked
  (it is a reply's quote, not a second rule); another quoted line loses its ``>``;
- a radio call's procedure words ("over", "over and out", "base to ops,") are blanked.

Shorthand fixes become the words the corrections read (:mod:`nl2ltl.corrections`): "B instead
of A" for ``s/A/B/``, "(not A - B)", a statement "not A, B", and ``X -> Y (corrected)`` (the
numbers in which X and Y differ, each with the noun before it), a dash after an apology as a
comma ("(sorry - robot 21)"), the id after a hesitation in its place ("robot 3 er 4": robot
4), "10 -> 11" after robot 10 as "11 instead of 10", and a bare old
number after
"instead of" gets the new id's noun ("task 77 instead of 79": "... instead of task 79").

Blanking keeps every other character where it was; only the shorthand fixes and the named
withdrawals change the length of the text.

>>> plain_message("Update 2: only depot 6")
'Update:   only depot 6'
>>> plain_message("task 5 must precede task 10. EDIT: s/10/11/")
'task 5 must precede task 10. EDIT: 11 instead of 10'
"""

from __future__ import annotations

import re

from nl2ltl.mentions import mentions

__all__ = ["plain_message"]


def plain_message(text: str) -> str:
    """``text`` with its frames blanked and its shorthand fixes in words (see the module)."""
    if not isinstance(text, str):
        raise TypeError(f"text must be a str, got {type(text).__name__}")
    low = text.lower()  # each rewrite only where its mark is (a cheap test first)
    if ":" in text or ")" in text:
        text = _HEADING_BEFORE_CUE.sub(lambda m: m[1] + " " * len(m[2]), text)
        text = _HEADING_NUMBER.sub(lambda m: m[1] + m[3] + " " * (m.end(2) - m.end(1)), text)
    if ">" in text:
        text = _unquoted(text)
    if "\n" in text and (":" in text or "<" in text):
        text = _without_speakers(text)
    if "over" in low:
        text = _RADIO_END.sub(lambda m: " " * len(m[0]), text)
    if "negative" in low or "again" in low or "belay" in low or "copy" in low or "break" in low:
        for pattern, words in _RADIO_WORDS:
            text = pattern.sub(words, text)
    if " to " in low and "," in text:
        text = _RADIO_CALL.sub(lambda m: m[1] + " " * (len(m[0]) - len(m[1])), text)
    if "/" in text:
        text = _SED.sub(lambda m: f"{m[2]} instead of {m[1]}", text)
    if "(" in text:
        text = _IN_BRACKETS.sub(_bracketed, text)
    if "not" in low:
        text = _NOT_COMMA.sub(lambda m: f"{m[1]}{m[3]} instead of {m[2]}", text)
    if "meant" in low:  # "I said 14 - I meant 15"
        text = _SAID_MEANT.sub(lambda m: f"I meant {m['b']} instead of {m['a']}", text)
    if "should" in low:
        text = _SHOULD_BE.sub(lambda m: f"{m[1]}{m[3]} instead of {m[2]}", text)
    if "(" in text and any(a in text for a in ("->", "=>", "\u2192")):
        text = _CORRECTED.sub(_corrected, text)
    if re.search(r"\d\s*,?\s*(?:er+m?|uh+|um+|ehm)\b", low):
        text = _HESITATION.sub(lambda m: f"{m['noun']} {m['new']}", text)
    if any(w in low for w in ("sorry", "oops", "my bad", "apologies")):
        text = _APOLOGY_DASH.sub(lambda m: m[1] + "," + " " * (len(m[0]) - len(m[1]) - 1), text)
    if any(a in text for a in ("->", "=>", "\u2192")):
        text = _BARE_ARROW.sub(_bare_arrow, text)
    if re.search(r"\b(?:the|that|it'?s|make|change)\b", low):
        text = _BARE_FIX.sub(_bare_fix, text)
    if "before" in low and "wrong" in low:
        text = _PAIR_WRONG.sub(_pair_wrong, text)
    if "instead of" in low or "rather than" in low or "in place of" in low:
        text = _BARE_OLD.sub(lambda m: f"{m[1]}{m['noun']} {m['old']}", text)
    return text


#: A heading word and its number: "Update 2:", "EDIT 1)", "PS 2:".
_HEADING_NUMBER = re.compile(
    r"(?im)((?:^[ \t]*|[.!?;][ \t]+)"
    r"(?:update|edit|ps|p\.s\.|note|addendum|amendment|revision|correction))"
    r"(\s*#?\d{1,2})(\s*[:)])"
)
#: A heading before words that correct of their own ("Update 2: my bad, I meant ..."): the
#: heading adds nothing to them.
_HEADING_BEFORE_CUE = re.compile(
    r"(?im)((?:^[ \t]*|[.!?;][ \t]+))((?:update|edit|ps|p\.s\.|note)(?:\s*#?\d{1,2})?\s*[:)])"
    r"(?=\s*(?:my bad|my mistake|my error|sorry|oops|whoops|i meant|i mean|correction|scratch"
    r"|scrap|forget|ignore|disregard|never mind|nvm)\b)"
)
#: A quoted line of a reply.
_QUOTE = re.compile(r"^[ \t]*>+[ \t]?")
#: A line's speaker: one or two capitalised words and a colon, not a heading of a rule.
_SPEAKER = re.compile(
    r"^[ \t]*(?:\[?\d{1,2}:\d{2}(?::\d{2})?(?:\s*[ap]m)?\]?[ \t]*(?:-[ \t]*)?)?"
    r"(?:<(?P<irc>[A-Za-z][\w.-]{0,20})>|(?P<name>[A-Z][a-z]{1,14}(?: [A-Z][a-z]{1,14})?)"
    r"(?:[ \t]*\([^()\n]{1,20}\))?:)[ \t]+"
)
#: Words before a colon that head a rule or a correction, not a speaker.
_NOT_SPEAKER = re.compile(
    r"(?:update|edit|note|ps|correction|fix|orders?|rules?|robots?|tasks?|depots?|nodes?|units?"
    r"|bots?|agvs?|also|and|but|then|attention|all|re|fyi|important|urgent|reminder|hi|hello"
    r"|hey|dear|team|morning|afternoon|evening|nights?|today|tonight|tomorrow|weekdays"
    r"|weekends?|monday|tuesday|wednesday|thursday|friday|saturday|sunday|shift|days?|later"
    r"|first|second|third|next|before|after|until|during|steps|plan|summary)",
    re.IGNORECASE,
)


def _unquoted(text: str) -> str:
    """Quoted lines that repeat an earlier line blanked, other quoted lines unmarked."""
    lines = text.split("\n")
    seen: set[str] = set()
    out = []
    for line in lines:
        mark = _QUOTE.match(line)
        body = line[mark.end() :] if mark else line
        key = _key(body)
        if mark and key in seen:
            out.append(" " * len(line))
            continue
        out.append(" " * mark.end() + body if mark else line)
        if key:
            seen.add(key)
    return "\n".join(out)


def _key(line: str) -> str:
    """A line as compared with its quote: its words, lower-cased."""
    return " ".join(re.findall(r"[a-z0-9']+", line.lower()))


def _without_speakers(text: str) -> str:
    """The speakers of a thread blanked, and the rules its speakers take back by name."""
    lines = text.split("\n")
    said = [_SPEAKER.match(line) for line in lines]
    who_said = [(m["irc"] or m["name"]) if m else None for m in said]
    names = [w for w in who_said if w and not _NOT_SPEAKER.fullmatch(w.split()[0])]
    if len(said) < 2 or sum(w is not None and w in names for w in who_said) < 2:
        return text
    speakers = set(names)
    rules: dict[str, str] = {}  # each speaker's last line that names ids
    out = []
    for line, m, who in zip(lines, said, who_said, strict=True):
        if m is None or who not in speakers:
            out.append(line)
            continue
        body = line[m.end() :]
        called = re.match(rf"({'|'.join(map(re.escape, speakers))}),\s*", body)
        if called:  # "Ben, no, that's wrong": Ben is addressed
            body = " " * len(called[0]) + body[called.end() :]
        owner = _owner(body, who, speakers)
        if owner is not None and owner in rules:
            named = mentions(rules[owner])
            if named:
                m0 = named[0]
                body = f"disregard the rule on {rules[owner][m0.start : m0.end]}"
        elif mentions(body):
            rules[who] = body
        out.append(" " * m.end() + body)
    return "\n".join(out)


def _owner(body: str, who: str, speakers: set[str]) -> str | None:
    """The speaker whose rule ``body`` takes back, or None where it takes back none by name."""
    if not _TAKE_BACK.search(body) or mentions(body):
        return None
    own = re.search(r"\b(?:mine|my (?:one|rule|last|line|bit))\b", body, re.IGNORECASE)
    if own:
        return who
    for name in speakers:
        if re.search(rf"\b{re.escape(name)}'s\b", body):
            return name
    return None


#: Words that take a rule back.
_TAKE_BACK = re.compile(
    r"\b(?:drop|scrap|scratch|ignore|disregard|delete|remove|cancel|strike|forget|withdraw)\b",
    re.IGNORECASE,
)
#: A radio call's closing words, at the end of a statement.
_RADIO_END = re.compile(
    r"(?i)(?<!\bis)(?<!\bare)(?<!\bwas)(?<!\bwere)(?<!\bbe)(?<!\bbeen)(?<!'s),?[ \t]+over"
    r"(?:[ \t]+and[ \t]+out)?(?=[ \t]*(?:[.!]|$))"
)
#: Radio words of a correction, in the words the reading knows: "negative" (no), "say again"
#: (correction), "belay that" (scratch that), "belay the correction" (forget the change);
#: "copy," and "break, break" open a call and say nothing.
_RADIO_WORDS = (
    (
        re.compile(
            r"(?i)\bnegative\s+on\s+(?P<old>(?:robot|task|depot)\s*#?\d+)\s*[,;:\u2014\u2013-]+\s*(?:it'?s"
            r"|it\s+is|that'?s|that\s+is|make\s+(?:it|that))\s+(?P<new>(?:robot|task|depot)\s*#?\d+)"
        ),
        r"no, \g<new>, not \g<old>,",
    ),
    (
        re.compile(
            r"(?i)\bnegative\s+on\s+the\s+(?:flip|swap|change|correction|reversal|last\s+one)\b"
        ),
        "forget the change",
    ),
    (re.compile(r"(?i)\bnegative\b(?=\s*(?:[,;:!.\u2014\u2013]|-\s))"), "no"),
    (re.compile(r"(?i)\bsay again\b"), "correction"),
    (re.compile(r"(?i)\bbelay (?:the|my) (?:correction|change|fix)\b"), "forget the change"),
    (re.compile(r"(?i)\bbelay (?=that|this|it|the|my)\b"), "scratch "),
    (
        re.compile(
            r"(?im)(?:^|(?<=[.!?]\s))[ \t]*(?:copy(?: that)?|break,? break)"
            r"\s*[,;:\u2014\u2013-]+\s*"
        ),
        "",
    ),
)
#: A radio call's opening ("base to ops,", "tower to unit 3,"): kept up to the first letter.
_RADIO_CALL = re.compile(r"(?im)^([ \t]*)[a-z]+ to [a-z]+,[ \t]*(?=\S)")
#: A number said and the one meant: "I said 14 - I meant 15", "I typed 6... meant 16".
_SAID_MEANT = re.compile(
    r"(?i)\bi\s+(?:said|wrote|typed|put)\s+#?(?P<a>\d{1,3})\s*(?:[-\u2013\u2014,;]+|\.{2,})\s*(?:i\s+)?"
    r"meant\s+#?(?P<b>\d{1,3})\b"
)
#: A sed-style substitution: "s/10/11/", "s/robot 2/robot 3/".
_SED = re.compile(r"\bs/([^/\n]{1,20})/([^/\n]{1,20})/g?")
#: "(not 4 - 14)", "(not 4, 14)", "(not 4 but 14)", "(4 -> 14)": 4 was meant as 14.
_IN_BRACKETS = re.compile(
    r"\s*\(\s*(?:not\s+#?(?P<a>\d{1,3})\s*(?:-+|\u2013|->|\u2192|=>|,|;|but|,\s*but)"
    r"|(?P<b>\d{1,3})\s*(?:->|\u2192|=>))\s*#?(?P<new>\d{1,3})\s*\)\.?"
)


def _named_before(m: re.Match[str], number: str) -> bool:
    """Whether ``number`` stands in the text before the match (not as part of a time or a
    longer number)."""
    return re.search(rf"(?<![\d:.]){number}\b", m.string[: m.start()]) is not None


def _bracketed(m: re.Match[str]) -> str:
    """A fix in brackets as "new instead of old", where the old number is named before it."""
    old = m["a"] or m["b"]
    if not _named_before(m, old):
        return m[0]
    return f". {m['new']} instead of {old}."


#: A statement "4 should be 14" of bare numbers (after a heading such as "EDIT:").
_SHOULD_BE = re.compile(
    r"(?im)(^|[.!?;:]\s+)#?(\d{1,3})\s+(?:should (?:be|read|have been)|should'?ve been)"
    r"\s+#?(\d{1,3})(?=\s*(?:[.!]|$))"
)
#: A statement "not 2, 9": 2 was meant as 9.
_NOT_COMMA = re.compile(r"(?im)(^|[.!?;]\s+)not\s+#?(\d{1,3}),\s*#?(\d{1,3})(?=\s*(?:[.!]|$))")
#: "X -> Y (corrected)": the statement X written again as Y.
_CORRECTED = re.compile(
    r"(?im)^([^\n>]*?\d[^\n>]*?)\s*(?:->|\u2192|=>)\s*([^\n]*?\d[^\n]*?)\s*"
    r"\((?:corrected|fixed|typo|correction)\)"
)
_NUMBER = re.compile(r"#?\d{1,3}\b")
#: A statement "10 -> 11" of bare numbers: 10 was meant as 11, where 10 is a robot or a depot
#: named before it (between tasks an arrow is an order).
_BARE_ARROW = re.compile(
    r"(?m)(^|[.!?;]\s+)#?(\d{1,3})\s*(?:->|=>|\u2192)\s*#?(\d{1,3})(?=\s*(?:[.!]|$))"
)


def _bare_arrow(m: re.Match[str]) -> str:
    """``10 -> 11`` as "11 instead of 10", where 10 is named before it as a robot or a depot."""
    named = re.search(
        rf"\b(?:robots?|bots?|units?|depots?|r|d)\s*-?#?{m[2]}\b", m.string[: m.start()], re.I
    )
    return f"{m[1]}{m[3]} instead of {m[2]}" if named else m[0]


#: Bare fixes with words around them: "the 8 should be 9", "change that 8 to a 9", "make the
#: 12 a 13", "it's 13, not 12": the new number instead of the old one.
_BARE_FIX = re.compile(
    r"(?im)(^|[.!?;]\s+|[-\u2013\u2014]\s+)(?:(?:the|that)\s+#?(?P<a>\d{1,3})\s+(?:should\s+(?:be|read"
    r"|have\s+been)|is\s+(?:wrong|a\s+typo)\s*,?\s*(?:it'?s|should\s+be))\s+(?:an?\s+)?#?(?P<b>\d{1,3})"
    r"|change\s+(?:that|the)\s+#?(?P<c>\d{1,3})\s+(?:to|into)\s+(?:an?\s+)?#?(?P<d>\d{1,3})"
    r"|make\s+(?:that|the)\s+#?(?P<e>\d{1,3})\s+(?:an?\s+|into\s+)?#?(?P<f>\d{1,3})"
    r"|it'?s\s+#?(?P<h>\d{1,3})\s*,\s*not\s+#?(?P<g>\d{1,3}))(?=\s*(?:[.!]|$))"
)


def _bare_fix(m: re.Match[str]) -> str:
    """A bare fix as "new instead of old", where the old number is named before it."""
    old = m["a"] or m["c"] or m["e"] or m["g"]
    new = m["b"] or m["d"] or m["f"] or m["h"]
    if not _named_before(m, old):
        return m[0]
    return f"{m[1]}{new} instead of {old}"


#: "the 3-before-5 rule is wrong, it's 3 before 6": a precedence named by its tasks, then the
#: one meant.
_PAIR_WRONG = re.compile(
    r"(?i)\bthe\s+(?:task\s+)?(?P<a>\d{1,3})[-\s]before[-\s](?:task\s+)?(?P<b>\d{1,3})\s+(?:rule|one"
    r"|order(?:ing)?|precedence)\s+(?:is|was)\s+wrong\s*[,;:-]*\s*(?:it'?s|it is"
    r"|(?:it\s+)?should\s+be|make\s+it)\s+(?:task\s+)?(?P<c>\d{1,3})\s+before\s+(?:task\s+)?(?P<d>\d{1,3})\b"
)


def _pair_wrong(m: re.Match[str]) -> str:
    """The precedence meant, with the task it no longer names after "not" (as a restated rule
    reads it); as written where both tasks differ."""
    a, b, c, d = (m[k] for k in "abcd")
    if a == c and b != d:
        return f"task {c} before task {d}, not task {b}"
    if b == d and a != c:
        return f"task {c} before task {d}, not task {a}"
    return m[0]


#: "robot 3 er 4", "task 5, um, 6": the id meant after a hesitation, in the old one's place.
_HESITATION = re.compile(
    r"(?i)\b(?P<noun>robots?|bots?|units?|depots?|tasks?|jobs?)\s*#?\d{1,3}\s*,?\s*(?:er+m?|uh+|um+"
    r"|ehm)\s*,?\s+#?(?P<new>\d{1,3})\b"
)


#: "(sorry - robot 21)": the dash after an apology joins it to the fix, as a comma would.
_APOLOGY_DASH = re.compile(
    r"(?i)(\b(?:sorry|oops|my bad|apologies))\s*(?:-+|\u2013|\u2014)\s*(?=\S)"
)
#: "task 77 instead of 79": the bare old number is of the new one's kind ("instead of task 79").
_BARE_OLD = re.compile(
    r"(?i)(\b(?P<noun>tasks?|depots?|robots?|bots?|jobs?|nodes?|units?)\s*#?\d{1,3}\s+"
    r"(?:instead of|rather than|in place of)\s+)#?(?P<old>\d{1,3})\b(?![:.]\d)"
)


def _corrected(m: re.Match[str]) -> str:
    """``X -> Y (corrected)`` as X and "b instead of a" for each number in which they differ."""
    old, new = m[1].strip(), m[2].strip()
    if _NUMBER.sub("#", old).lower() != _NUMBER.sub("#", new).lower():
        return f"{old}. no, {new}"
    fixes = []
    for a, b in zip(_NUMBER.finditer(old), _NUMBER.finditer(new), strict=True):
        if a[0] != b[0]:
            noun = re.search(r"([a-z]+)\s*$", old[: a.start()], re.IGNORECASE)
            lead = f"{noun[1]} " if noun else ""
            fixes.append(f"{lead}{b[0]} instead of {lead}{a[0]}")
    return f"{old}. {', '.join(fixes)}" if fixes else old
