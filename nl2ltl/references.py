"""Words of a statement that point back at a place or a robot named in an earlier statement.

"Robot 4 must never enter depot 2. Robot 7 must not go there either.": the second statement
names its robot but not its place; "there" is depot 2. :func:`resolve_references` writes the
place (or robot) in for the word, so the statement reads as the rule it states and the
message reading can edit, credit and lift it like any other.

- A place: "there", "that depot", "that place", "the same depot", and "it" or "them" right
  after a verb of entry ("avoid it", "keep out of it"), in a statement that names a robot and
  no place ("stay safe out there" is left as it is).
- A robot: "it", "them" after "fine for", "allowed for" ... ("depot 3 is fine for it"), and
  "it" / "they" as the subject of a rule or "keep it out of" ("Robot 6 broke down. Keep it out
  of depot 2."), in a statement that names no robot; the subject or object is the robot of the
  statement just before, when that names robots in one mention.

- An order that goes on from the statement before: "Do task 2. Then task 5." (or "Next, ...",
  "Finally, ...") reads the second as "task 2 before task 5" (the last task named before, then
  the tasks after "then", "after that", "next", "after those" ...), where the statement names
  one mention of tasks and nothing else, and the one before names tasks and nothing else and is
  a sentence of its own (or the lead is plural, "after those"); so does "it" as the subject of
  an order ("Task 9 goes after task 8; it also goes before task 10": task 9, the first task of
  the order before).

A task added "at the end" (or "at the start") of a chain follows its last task (or precedes its
first).

Robots denied what the statement before allowed ("Robots 0 and 1 are fine in depot 2; robots 2
and 3 are not") are banned from its places.

A clause after a semicolon reads the clause before it as the statement before ("Robot 0 had
issues at depot 3 last night; from now on it must not go there": robot 0, depot 3), where it
names no id of its own.

The word stands for the last mention of its kind in the latest earlier statement that has one
("depots 1 and 2" as a whole). A statement that names the kind itself keeps its words ("Robot 3
must avoid depot 1; it is closed"), and without an earlier mention nothing is written in.

>>> resolve_references("Robot 7 must not go there either.", ["Robot 4 must never enter depot 2."])
'Robot 7 must not go to depot 2 either.'
>>> resolve_references("Robot 3 must avoid it as well.", ["Robot 2 must keep out of task 5."])
'Robot 3 must avoid task 5 as well.'
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from nl2ltl.mentions import Mention, mentions
from nl2ltl.order_steps import plural_objects

__all__ = ["pronoun_robot", "resolve_references"]

#: Where a word stands for a place: "there", "that depot", "the same place", "avoid it".
_PLACE_REF = re.compile(
    r"(?P<motion>\b(?:go|goes|going|get|gets|drive|drives|head|heads|travel|travels|come|comes"
    r"|wander|wanders|send|sent|be sent|return|returns)\s+)?(?<!out )(?<!over )(?<!up )(?<!down )"
    r"(?<!in )\bthere\b(?!\s+(?:is|are|was|were|will|has|have)\b)"
    r"|\b(?:that|this|the same)\s+(?:depot|place|spot|area|zone|location|task|station|one)\b"
    r"(?!\s*#?\d)"
    r"|(?P<verb>\b(?:avoid|enter|visit|use|access|near|out of|away from|into|clear of|off)\s+)"
    r"(?:it|them)\b"
    r"(?!\s+(?:is|are|was|were|must|should|will|can|may)\b)"
    r"|(?P<make>\bmake\s+)(?:it|them)\b(?=\s+(?:off[- ]limits|a no-go|no-go|out of bounds)\b)",
    re.IGNORECASE,
)
#: A robot as the subject of a rule ("It must stay out of depot 1", "They must both avoid ...")
#: or its object ("keep it out of depot 2").
_ROBOT_PRONOUN = re.compile(
    r"^(?P<lead>(?:(?:so|and|then|now|from now on|going forward|also|actually|oh|wait|ok|okay)\b"
    r"[\s,]*)*)"
    r"(?P<p>it|they|this robot|that robot|the robot|this one|that one)\b(?=\s+(?:must|should|has to"
    r"|have to|needs? to|may not|can'?t|cannot|is not|isn'?t|are not|aren'?t|will not|won'?t"
    r"|shall|never|mustn'?t|shouldn'?t|also|both|too|can|may|is allowed|is fine|is ok|is okay)\b)"
    r"|(?P<verb>\b(?:keep|send|let|route|take|move|get)\s+)(?P<o>it|them)\b(?=\s+(?:out|away|clear"
    r"|off|from|to|into|near)\b)",
    re.IGNORECASE,
)
#: Where a word stands for a robot: "for it", "for them".
_ROBOT_REF = re.compile(
    r"\b(?:fine|ok|okay|alright|all right|allowed|permitted|open|cleared)\s+for\s+(?:it|them)\b",
    re.IGNORECASE,
)


#: "Then (do) task 5", "after that, task 7": an order going on from the last task named.
_THEN_LEAD = re.compile(
    r"^(?:and\s+)?(?:then|after that|afterwards|after this|next|thereafter|followed by|finally"
    r"|lastly|last of all"
    r"|after (?:those|these|them|both|that one|those two|all of them|both of them)"
    r"|once (?:that'?s|that is|it'?s|it is|those are|these are|they are|they'?re|both are)"
    r" (?:done|finished|complete|completed))\s*,?\s*"
    r"(?:(?:you\s+|we\s+)?(?:do|start(?:\s+on)?|begin|comes?|goes?|run|finish|complete)\s+)?"
    r"(?=(?:the\s+)?(?:tasks?|jobs?|t)\s*-?#?\d)",
    re.IGNORECASE,
)


#: "It must also go before task 10" after an order: the task the order before was about.
_TASK_PRONOUN = re.compile(
    r"^(?P<lead>(?:and|but|also|then)\s*,?\s+)?(?P<p>it|this task|that task|the same task)\s+"
    r"(?=(?:(?:must|should|has\s+to|needs\s+to|will|can|may|also|then|only|in\s+turn)\s+)*"
    r"(?:(?:come|go|be\s+done|be\s+finished|be\s+completed|happen|run|wait)\s+)?(?:before|after"
    r"|precedes?|follows?|for|until)\b)",
    re.IGNORECASE,
)


#: The leads of :data:`_THEN_LEAD` that point back at several tasks ("after those"), which the
#: tagger does not resolve even within a sentence.
_PLURAL_LEAD = re.compile(
    r"^(?:and\s+)?(?:after (?:those|these|them|both|those two|all of them|both of them)"
    r"|once (?:those|these|they|both))\b",
    re.IGNORECASE,
)


#: "Task 5 is late; task 6 can't start until it's done": "it" is the task of the statement before.
_UNTIL_IT = re.compile(
    r"\b(?P<w>until|till|once|after|when)\s+(?P<p>it|that one|that)(?P<v>'s|\s+is|\s+has\s+been"
    r"|\s+gets)\s+(?=(?:done|finished|complete|completed|over|signed\s+off|wrapped\s+up)\b)",
    re.IGNORECASE,
)
_BOTH_HINT = re.compile(r"\b(?:both|them|those|these)\b", re.IGNORECASE)


def _until_it(text: str, before: str) -> str:
    """``text`` with "until it's done" written with the one task of ``before``, where the clause
    of ``text`` that says so names one task of its own and ``before`` names tasks only, one."""
    found = _UNTIL_IT.search(text)
    start = (
        max(text.rfind(cut, 0, found.start()) for cut in (", and ", ", but ", "; "))
        if found
        else -1
    )
    own = [
        m
        for m in mentions(text[max(start, 0) : found.end() if found else None])
        if m.kind == "task"
    ]
    earlier = mentions(before)
    if len(own) != 1 or len(earlier) != 1 or earlier[0].kind != "task" or len(earlier[0].ids) != 1:
        return text
    task = before[earlier[0].start : earlier[0].end]
    task = task[0].lower() + task[1:]

    def written(m: re.Match[str]) -> str:
        verb = "is" if m["v"] == "'s" else m["v"].strip()
        return f"{m['w']} {task} {verb} "

    return _UNTIL_IT.sub(written, text, count=1)


#: "it" as the object of an order ("task 10 must come before it", "tasks 31 to 34 feed into it").
_ORDER_IT = re.compile(
    r"\b(?:before|after|precedes?|follows?|waits?\s+for|feeds?(?:\s+into)?)\s+(?P<p>it|that one"
    r"|that task)\b(?!'s|\s+is\b)",
    re.IGNORECASE,
)


def _order_it(text: str, said: Sequence[str]) -> str:
    """``text``, an order of its own tasks, with "it" after its order word written as the one
    task of the statement before ("Task 12 is the big one. Task 10 must come before it.")."""
    m = _ORDER_IT.search(text) if said else None
    own = mentions(text)
    if m is None or not own or any(x.kind != "task" for x in own):
        return text
    before = mentions(said[-1])
    if len(before) != 1 or before[0].kind != "task" or len(before[0].ids) != 1:
        return text
    words = said[-1][before[0].start : before[0].end]
    return text[: m.start("p")] + words + text[m.end("p") :]


def _then_from_before(text: str, said: Sequence[str]) -> str:
    """``text`` with a leading "then" written as the last task of the statement before it, or
    a leading "it" of an order as the first task of the order before it."""
    lead = _THEN_LEAD.match(text)
    pronoun = None if lead else _TASK_PRONOUN.match(text)
    if (lead is None and pronoun is None) or not said or len(mentions(text)) != 1:
        return text  # "Then task 4 before task 5": an order of its own
    plural = lead is not None and _PLURAL_LEAD.match(text) is not None
    if lead is not None and not plural and not said[-1].rstrip("\"') ").endswith((".", "!")):
        return text  # "do task 20; after that, task 24": one sentence, which the tagger reads
    before = mentions(said[-1])
    tasks = [m for m in before if m.kind == "task"]
    if not tasks or len(tasks) != len(before):
        return text  # "Robot 2 must avoid task 3. Then ...": not an order going on
    if pronoun is not None:
        first = said[-1][tasks[0].start : tasks[0].end]
        return text[: pronoun.start("p")] + first + text[pronoun.end("p") :]
    if lead is None:
        return text
    last = said[-1][tasks[-1].start : tasks[-1].end]
    last = last[0].upper() + last[1:]
    return f"{last} before {text[lead.end() :]}"


#: "robots 2 and 3 are not", "but robot 4 isn't": robots denied what the statement before allowed.
_ARE_NOT = re.compile(
    r"^\W*(?:but|and|however|while|whereas)?\s*,?\s*(?P<who>(?:the\s+)?(?:robots?|bots?|units?)\b"
    r"[^.;!?]*?)\s+(?:(?:is|are)(?:n't|\s+not)|may\s+not|can'?t|cannot|can\s+not)"
    r"(?:\s*,?\s*(?:though|tho|either|at all|however))?[\s.!]*$",
    re.IGNORECASE,
)
#: The statement before, allowing robots a place: "Robots 0 and 1 are fine in depot 2".
_ALLOWED = re.compile(
    r"\b(?:is|are)\s+(?:fine|ok|okay|alright|all right|allowed|permitted|cleared|good)\b"
    r"|\b(?:can|may)\s+(?:go|enter|use|visit|access)\b",
    re.IGNORECASE,
)


def _denied(text: str, before: str) -> str:
    """``text`` ("robots 2 and 3 are not") written as the ban it states, on the places of
    ``before`` ("Robots 0 and 1 are fine in depot 2"), where ``before`` allows robots places and
    ``text`` names robots only; else ``text``."""
    m = _ARE_NOT.match(text)
    found = mentions(text)
    if m is None or not found or any(x.kind != "robot" for x in found):
        return text
    places = [x for x in mentions(before) if x.is_place]
    if (
        not places
        or not _ALLOWED.search(before)
        or not any(x.kind == "robot" for x in mentions(before))
    ):
        return text
    where = " and ".join(before[x.start : x.end] for x in places)
    return f"{m['who'][0].upper()}{m['who'][1:]} must not enter {where}."


#: "add task 4 at the end", "put task 0 at the start of the chain": a task joins a chain.
_AT_END = re.compile(
    r"^\W*(?:(?:and|also|then|oh|please|pls)\s*,?\s+)*(?:add|append|put|tack\s+on|stick|place)"
    r"\s+(?P<t>(?:(?:task|job)\s*#?|t-?)\d+)\s+(?:at|to|on|onto)\s+(?:the\s+)?(?P<end>end|back"
    r"|bottom|start|front|beginning|top|head)\b(?:\s+of\s+(?:the|that|this|it)(?:\s+(?:chain"
    r"|sequence|list|order(?:ing)?|line))?)?[\s.!]*$",
    re.IGNORECASE,
)


def _at_end(text: str, earlier: Sequence[str]) -> str:
    """``text`` ("add task 4 at the end") as the precedence it adds to the latest chain of
    ``earlier`` (a rule statement of tasks only, two or more): after its last task, or before its
    first; else ``text``."""
    m = _AT_END.match(text)
    if m is None:
        return text
    for before in reversed(earlier):
        found = mentions(before)
        ids = [i for x in found for i in x.ids]
        if found and all(x.kind == "task" for x in found) and len(set(ids)) >= 2:
            new = int(re.findall(r"\d+", m["t"])[0])
            if m["end"].lower() in ("end", "back", "bottom"):
                return f"Task {ids[-1]} before task {new}."
            return f"Task {new} before task {ids[0]}."
        if found:
            return text
    return text


def pronoun_robot(text: str) -> bool:
    """Whether ``text`` names its robot by a pronoun that :func:`resolve_references` writes out
    ("It must stay out of depot 1", "keep it out of depot 2") and names no robot itself."""
    own = mentions(text)
    return not any(m.kind == "robot" for m in own) and _ROBOT_PRONOUN.search(text) is not None


def _last(earlier: Sequence[str], robots: bool) -> tuple[str, Mention] | None:
    """The last mention of robots (or of places) in the latest earlier text with one."""
    for text in reversed(earlier):
        found = [m for m in mentions(text) if (m.kind == "robot") == robots]
        if found:
            return text, found[-1]
    return None


def resolve_references(
    text: str, earlier: Sequence[str], *, said: Sequence[str] | None = None
) -> str:
    """``text`` with its words that point back at a place or a robot replaced by the mention
    they stand for, from the ``earlier`` rule statements' texts (see the module); a robot as
    the subject or object of a rule ("It must avoid depot 1") is the robot of the statement just
    before it, the last of ``said`` (every earlier statement, a report too), where that names
    robots in one mention."""
    if not isinstance(text, str):
        raise TypeError(f"text must be a str, got {type(text).__name__}")
    cut = text.rfind("; ")  # "... at depot 3 last night; from now on it must not go there"
    if cut > 0 and mentions(text[:cut]) and not mentions(text[cut:]):
        head, tail = text[: cut + 2], text[cut + 2 :]
        told = resolve_references(tail, [*earlier, head], said=[*(said or ()), head])
        if told != tail:
            return head + told
    if earlier and _AT_END.match(text):
        return _at_end(text, earlier)  # "add task 4 at the end"
    denial = re.search(r"\bnot\b|n't\b", text, re.IGNORECASE)
    if said and said[-1] not in earlier and denial:  # the permission before was set aside
        text = _denied(text, said[-1])  # "Robots 0 and 1 are fine in depot 2; robots 2 ... not"
    if said and _BOTH_HINT.search(text):  # "Can tasks 2 and 3 go in any order? Task 4 must
        text = plural_objects(text, said[-1])  # wait for both."
    text = _then_from_before(text, said or ())
    text = _order_it(text, said or ())
    if said and _UNTIL_IT.search(text):
        text = _until_it(text, said[-1])
    own = mentions(text)
    if said and not any(m.kind == "robot" for m in own):
        before = [m for m in mentions(said[-1]) if m.kind == "robot"]
        pronoun = _ROBOT_PRONOUN.search(text)
        if len(before) == 1 and pronoun:
            words = said[-1][before[0].start : before[0].end]
            if pronoun["p"]:
                start, end = pronoun.start("p"), pronoun.end("p")
                words = words[0].upper() + words[1:] if start == 0 else words
            else:
                start, end = pronoun.start("o"), pronoun.end("o")
            text = text[:start] + words + text[end:]
            own = mentions(text)
    if not any(m.kind == "robot" for m in own) and _ROBOT_REF.search(text):
        last = _last(earlier, robots=True)
        if last is not None:
            words = last[0][last[1].start : last[1].end]
            text = _ROBOT_REF.sub(lambda m: m[0].rsplit(None, 1)[0] + " " + words, text, count=1)
    named = any(m.kind == "robot" for m in own)
    if named and not any(m.is_place for m in own) and _PLACE_REF.search(text):
        bans = [t for t in earlier if any(m.kind == "robot" for m in mentions(t))]
        last = _last(bans, robots=False)  # a robot's place: of a ban, not of an order between
        last = last or _last(earlier, robots=False) or _last(said or [], robots=False)
        if last is not None:  # "... at depot 3 last night; from now on it must not go there"
            words = last[0][last[1].start : last[1].end]

            def place(m: re.Match[str]) -> str:
                if m[0].lower().endswith("there"):
                    lead = m["motion"] or ""
                    return f"{lead}to {words}" if lead else f"in {words}"
                return (m["verb"] or m["make"] or "") + words

            text = _PLACE_REF.sub(place, text, count=1)
    return text
