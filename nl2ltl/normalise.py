"""One statement's text put into the words the tagger knows, before it is tagged.

The tagger (:mod:`nl2ltl.translate`) reads the roles of the numbers in a text, and it learned
them from generated English. Operators write some things the generator never does; each is
rewritten here into an equivalent the tagger reads right. Every rewrite is a pattern over
words and numbers, each keeps the meaning, and none adds an id the text does not name or a rule
the text does not state. In order:

1. **Times, dates and durations** (:func:`neutralise_times`) lose their numbers, which are never
   ids: a clock time ("15:00", "9am", "3 pm", "9.30 a.m."), an hour span ("from 9 to 11",
   "between 14:30 and 16:00", "9-11am"), a duration ("for 2 hours", "45 mins", "the next 3
   hours"), a date ("the 5th", "May 3") and a named time with an ordering word ("after lunch",
   "before the break") become one neutral phrase (:data:`TIME_WORD`, :data:`SPAN_WORD`), taking
   their preposition with them, so that "until 14:00" leaves no "until" to read as an order.
   A bare span after an id noun is a range of ids, not hours ("tasks from 9 to 11").
2. **Misspelt id nouns and ordering words** (:func:`fix_spelling`) are spelt right: a word that
   is not English (not in the shipped word table, :mod:`nl2ltl.vectors`) and is one edit from
   "task", "robot", "depot", "before", "after", "until" ... (two edits for words of six letters
   or more; a swap of two letters is one edit), or one of a few shorthands ("tsk", "rbt", "b4").
   An id noun is only respelt before an id ("taks 5", not "taks five robots"), an ordering word
   only before a number in its sentence. "desk", "tack" and "ask" are English and stay.
3. **Number words that name ids** (:func:`digits_for_number_words`) become digits: after an id
   noun ("robot twelve", "depot #three", "task one hundred and five"), and the items of the
   list it heads ("robots two, three and five"), up to 999. A number word anywhere else stays a
   word ("one of the robots", "no one", "three robots", "the first rule"), as does one followed
   by a unit, an id noun or a word that makes it a count ("tasks one by one", "jobs two at a
   time").
4. **Ranges and sets of ids** become lists (:mod:`nl2ltl.ranges`): "robots 0 through 4", and
   with the environment's sizes "every robot except 2 and 6" or "robots 0 to 5 except 2".
5. **Relative clauses of an order** (:func:`split_relative_orders`) become their own statement
   about the id they refer to: "task 8 precedes task 9, which (in turn) precedes task 10" reads
   "task 8 precedes task 9; task 9 precedes task 10" (8 < 9 and 9 < 10, not 8 < 10).
6. **"Only then"** after a task (:func:`read_only_then`) is the ordering word it stands for:
   "finish task 1 first; only then may tasks 2, 3 and 4 start" reads "finish task 1 before tasks
   2, 3 and 4 start".

Passives ("depot 2 is not to be entered by robot 9", "task 4 must be preceded by task 3") and
"once task 3 is done, task 4 may start" are read right by the tagger as they are, so they are not
rewritten.

>>> normalise("Robot twelve must stay out of deopt 3 from 15:00 to 17:00.")
'Robot 12 must stay out of depot 3 for a while.'
>>> normalise("Task 8 precedes task 9, which in turn precedes task 10.")
'Task 8 precedes task 9; task 9 precedes task 10.'
"""

from __future__ import annotations

import functools
import re

from nl2ltl.ranges import ID_NOUNS, write_out_ranges
from nl2ltl.schema import Environment
from nl2ltl.sets import write_out_sets

__all__ = [
    "SPAN_WORD",
    "TIME_WORD",
    "digits_for_number_words",
    "fix_spelling",
    "neutralise_times",
    "normalise",
    "read_only_then",
    "split_relative_orders",
]

#: What a time of day, a date or an hour span becomes, preposition and all.
TIME_WORD = "for a while"
#: What a duration becomes ("for 2 hours", "45 minutes").
SPAN_WORD = "a while"


def normalise(text: str, env: Environment | None = None) -> str:
    """``text`` with each rewrite of the module applied in turn (see the module).

    Args:
        text: one statement, or a message of several.
        env: the environment's sizes, for "every robot except ..."; without them a set over a
            whole kind is left as written.
    """
    if not isinstance(text, str):
        raise TypeError(f"text must be a str, got {type(text).__name__}")
    if env is not None and not isinstance(env, Environment):
        raise TypeError(f"env must be an Environment or None, got {type(env).__name__}")
    text = neutralise_times(text)
    text = fix_spelling(text)
    text = digits_for_number_words(text)
    text = write_out_sets(write_out_ranges(text), env)
    return read_only_then(split_relative_orders(text))


# -- 1. times, dates, durations -------------------------------------------------------------

_AMPM = r"(?:[ap]\.m\.(?=\s+(?-i:[a-z]))|[ap]\.m(?=\.)|[ap]m\b|o'?clock\b)"
_CLOCK = rf"(?:\d{{1,2}}:\d{{2}}(?:\s*{_AMPM})?|\d{{1,2}}\.\d{{2}}\s*{_AMPM}|\d{{1,2}}\s*{_AMPM})"
_HOUR = r"(?:[01]?\d|2[0-4])(?!\d|:|\.\d)"
_TIME_PREP = (
    r"(?:(?:starting|beginning|ending|effective)\s+)?"
    r"(?:from|at|by|until|till|til|before|after|since|around|about|as of|past|on|no later than)"
)
_UNTIL = r"\s*(?:-|–|\bto\b|\btill\b|\btil\b|\buntil\b|\band\b)\s*"
_NOUN = "|".join(ID_NOUNS.values())
#: "from 9 to 11", "between 14:30 and 16:00", "9-11am", "14:00-15:00", but not "tasks from 9 to
#: 11": a span whose ends are hours, or one end a clock time.
_SPAN = re.compile(
    rf"(?<!#)(?:\b(?P<prep>from|between)\s+)?\b(?P<a>{_CLOCK}|{_HOUR}){_UNTIL}"
    rf"(?P<b>{_CLOCK}|{_HOUR})",
    re.IGNORECASE,
)
_CLOCK_AT = re.compile(rf"(?:\b{_TIME_PREP}\s+)?(?<![\w#])(?:{_CLOCK})", re.IGNORECASE)
_UNIT = (
    r"(?:hours?|hrs?|h|minutes?|mins?|seconds|secs?|days?|weeks?|months?|shifts?"
    r"|half[- ]hours?)\b"
)
_DURATION = re.compile(
    r"(?:\b(?:the|a)\s+)?(?:\b(?:next|first|last|coming|following|other|another)\s+)?"
    rf"(?<![\w#])\d+(?:\.\d+)?(?:\s*(?:-|–|to|or)\s*\d+(?:\.\d+)?)?\s*{_UNIT}",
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


def _span(m: re.Match[str]) -> str:
    clock = re.compile(_CLOCK, re.IGNORECASE)
    a_clock = clock.fullmatch(m["a"]) is not None
    if not a_clock and m["prep"] is None and clock.fullmatch(m["b"]) is None:
        return m[0]  # "3-5", "2 and 4": no sign of hours
    if not a_clock:  # "from 9 to 11" is hours, "tasks from 9 to 11" and "task 12 until 14:00" not
        before = m.string[: m.start()].rstrip().lower()
        if re.search(rf"\b(?:{_NOUN})\s*(?:#|no\.?|number)?$", before):
            return m[0]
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
    text = _CLOCK_AT.sub(TIME_WORD, text)
    text = _DURATION.sub(SPAN_WORD, text)
    text = _DATE.sub(TIME_WORD, text)
    return _NAMED_TIME.sub(TIME_WORD, text)


# -- 2. spelling ------------------------------------------------------------------------------

#: The words respelt: nouns that head ids.
_KIND_VOCAB = (
    "robot robots task tasks depot depots vehicle vehicles warehouse warehouses delivery"
    " deliveries node nodes"
).split()
#: Ordering words and "never", respelt only before a number in their sentence.
_CUE_VOCAB = "before after until precede precedes following never".split()
#: Shorthands one edit cannot reach, and what they stand for.
_SHORTHANDS = {
    "tsk": "task",
    "tsks": "tasks",
    "rbt": "robot",
    "rbts": "robots",
    "dpt": "depot",
    "dpts": "depots",
    "dep": "depot",
    "deps": "depots",
    "bfr": "before",
    "b4": "before",
    # contractions written without their apostrophe
    **{f"{w}nt": f"{w}n't" for w in "do does did is are was were could would should must need".split()},
    "cant": "can't",
    "wont": "won't",
    "shant": "shan't",
    "musnt": "mustn't",
}
_NUMBER_WORD = (
    r"zero|one|two|three|four|five|six|seven|eight|nine|ten|eleven|twelve|thirteen|fourteen"
    r"|fifteen|sixteen|seventeen|eighteen|nineteen|twenty|thirty|forty|fourty|fifty|sixty"
    r"|seventy|eighty|ninety"
)
#: After an id noun: an id ("5", "#5", "no. 5", "number five"), not a count ("5 robots").
_ID_AFTER = re.compile(
    rf"\s*(?:#\s*|no\.?\s*|number\s+)?(?:\d+|(?:{_NUMBER_WORD})\b)"
    rf"(?![\w-]*\s+(?:{_NOUN}|{_UNIT}))",
    re.IGNORECASE,
)
#: After an ordering word: a number later in its sentence.
_NUMBER_AHEAD = re.compile(rf"[^.!?;\n]*?(?:\d|\b(?:{_NUMBER_WORD})\b)", re.IGNORECASE)
#: After "b4": an id within three words ("T3 b4 T5", "b4 starting task 5"), not "aisle B4.".
#: After "b4": an id within three words ("T3 b4 T5", "b4 starting tsk 5"), not "aisle B4.": a
#: short form, or a word that is (or is respelt as) a noun of ids before a number.
_ID_AHEAD = re.compile(
    rf"(?:\s+\w+){{0,2}}?\s+(?:(?P<noun>[^\W\d_]+)\.?\s*#?(?:\d|(?:{_NUMBER_WORD})\b)|[rtd]-?\d)",
    re.IGNORECASE,
)
#: An abbreviation's dot before an id ("dep. 2"), which would end the sentence.
_ABBREVIATION = re.compile(r"\b(?P<word>dep|dpt|tsk|rbt)\.(?=\s*#?\d)", re.IGNORECASE)
_WORD = re.compile(r"\b[^\W\d_]{3,}\b|\bb4\b", re.IGNORECASE)


@functools.cache
def _english() -> frozenset[str]:
    """The words of the shipped word-vector table: whole English words and the corpus's."""
    from nl2ltl.vectors import default_vectors

    return frozenset(default_vectors().words)


def _distance(a: str, b: str) -> int:
    """Edits (insert, delete, replace, swap two neighbours) from ``a`` to ``b``."""
    prev2: list[int] = []
    prev = list(range(len(b) + 1))
    for i, ca in enumerate(a, 1):
        cur = [i]
        for j, cb in enumerate(b, 1):
            d = min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (ca != cb))
            if i > 1 and j > 1 and ca == b[j - 2] and a[i - 2] == cb:
                d = min(d, prev2[j - 2] + 1)
            cur.append(d)
        prev2, prev = prev, cur
    return prev[-1]


@functools.lru_cache(maxsize=4096)
def _nearest(word: str) -> str | None:
    """The one word of the vocabulary within reach of ``word`` (lower case), or None."""
    if word in _SHORTHANDS:
        return _SHORTHANDS[word]
    if len(word) < 4 or word in _KIND_VOCAB or word in _CUE_VOCAB or word in _english():
        return None
    reach = 1 if len(word) < 6 else 2
    best: list[tuple[int, str]] = []
    for target in (*_KIND_VOCAB, *_CUE_VOCAB):
        if abs(len(target) - len(word)) <= reach:
            d = _distance(word, target)
            if 0 < d <= reach:
                best.append((d, target))
    if not best:
        return None
    nearest = [t for d, t in best if d == min(best)[0]]
    if len({_stem(t) for t in nearest}) > 1:
        return None  # two words within the same reach: no telling which was meant
    # one word in two forms ("taks": "task" by a swap, "tasks" by an insert): the one as long
    return min(nearest, key=lambda t: (abs(len(t) - len(word)), len(t)))


def _stem(word: str) -> str:
    """``word`` less a plural or verb ending: "tasks" and "task", "deliveries" and "delivery"."""
    return re.sub(r"(?:ies|y|s)$", "", word)


def _respelt(m: re.Match[str]) -> str:
    word = m[0]
    low = word.lower()
    target = _nearest(low)
    if target is None:
        return word
    text, end = m.string, m.end()
    if target in _KIND_VOCAB:
        if not _ID_AFTER.match(text, end):
            return word
    elif low == "b4":
        ahead = _ID_AHEAD.match(text, end)
        if ahead is None or not _names_ids(ahead["noun"]):
            return word
    elif not _NUMBER_AHEAD.match(text, end):
        return word
    if word.isupper() and len(word) > 1:
        return target.upper()
    return target.capitalize() if word[0].isupper() else target


def _names_ids(noun: str | None) -> bool:
    """Whether ``noun`` (None for a short form like "T5") is a noun of ids, as written or as
    respelt."""
    if noun is None or noun.lower() in ("r", "t", "d"):
        return True
    low = noun.lower()
    return re.fullmatch(_NOUN, low) is not None or _nearest(low) in _KIND_VOCAB


def fix_spelling(text: str) -> str:
    """``text`` with misspelt id nouns and ordering words spelt right (see the module).

    >>> fix_spelling("Do taks 3 befor tsk 5; the desk 2 stays.")
    'Do task 3 before task 5; the desk 2 stays.'
    """
    return _WORD.sub(_respelt, _ABBREVIATION.sub(r"\g<word>", text))


# -- 3. number words ------------------------------------------------------------------------

_ONES = "one two three four five six seven eight nine".split()
_TEENS = "ten eleven twelve thirteen fourteen fifteen sixteen seventeen eighteen nineteen".split()
_TENS = "twenty thirty forty fifty sixty seventy eighty ninety".split()
_VALUE = {
    "zero": 0,
    **{w: i + 1 for i, w in enumerate(_ONES)},
    **{w: i + 10 for i, w in enumerate(_TEENS)},
    **{w: 10 * (i + 2) for i, w in enumerate(_TENS)},
    "fourty": 40,
}
_W1 = "|".join(_ONES)
_UNDER_100 = rf"(?:(?:{'|'.join(_TENS)}|fourty)(?:[-\s](?:{_W1}))?|{'|'.join(_TEENS)}|{_W1})"
_SPELT = rf"(?:(?:{_W1})\s+hundred(?:\s+(?:and\s+)?{_UNDER_100})?|{_UNDER_100}|zero)\b"
#: What makes a number word a count or a manner, not an id: "tasks one by one", "two of them".
_NOT_ID = (
    rf"(?!\s*(?:-\s*)?(?:{_NOUN}|{_UNIT}|of|more|less|fewer|other(?!\s+than)|others|another|after|by"
    r"|at a time|each|else|apiece|extra|too|times|percent|%)\b)"
)
_ITEM = re.compile(rf"(?:(?P<word>{_SPELT})|(?P<digits>\d+\b)){_NOT_ID}", re.IGNORECASE)
_HEAD = re.compile(rf"\b(?:{_NOUN}|dep)\b\s*(?:#\s*|no\.?\s*|number\s+)?", re.IGNORECASE)
_LIST_SEP = re.compile(
    rf"(?:\s*,\s*(?:and\s+|or\s+)?|\s+(?:and|or|nor|to|through|thru)\s+|\s*[-–/]\s*)"
    rf"(?:(?:{_NOUN})\s*)?#?",
    re.IGNORECASE,
)


def _spelt_value(words: str) -> int:
    """The value of a spelt number of :data:`_SPELT` ("one hundred and five" is 105)."""
    total = 0
    for w in re.split(r"[-\s]+", words.lower()):
        if w == "hundred":
            total *= 100
        elif w != "and":
            total += _VALUE[w]
    return total


def digits_for_number_words(text: str) -> str:
    """``text`` with the number words that name ids written as digits (see the module).

    >>> digits_for_number_words("Robots two, three and 5 avoid depot twenty-one, one of them.")
    'Robots 2, 3 and 5 avoid depot 21, one of them.'
    """
    out: list[str] = []
    pos = 0
    for head in _HEAD.finditer(text):
        if head.start() < pos:
            continue
        at = head.end()
        while True:
            item = _ITEM.match(text, at)
            if item is None:
                break
            if item["word"] is not None:
                out += [text[pos : item.start()], str(_spelt_value(item["word"]))]
                pos = item.end()
            sep = _LIST_SEP.match(text, item.end())
            if sep is None or _ITEM.match(text, sep.end()) is None:
                break
            at = sep.end()
    return "".join([*out, text[pos:]])


# -- 5. relative clauses of an order ------------------------------------------------------

_TASK_NOUN = ID_NOUNS["task"]
_TASK_LIST = rf"#?\d+(?:(?:\s*,\s*(?:and\s+|or\s+)?|\s+(?:and|or)\s+)(?:(?:{_TASK_NOUN})\s+)?#?\d+)*"
#: A mention of tasks: "task 9", "tasks 9 and 10", "T9".
_TASKS = rf"(?:\b(?:{_TASK_NOUN})\s+{_TASK_LIST}\b|\bt-?\d+(?:\s+(?:and|or)\s+t-?\d+)*\b)"
#: The words of an order in a relative clause: "which precedes", "that must come before", "which
#: in turn has to wait for", "which is followed by".
_ORDER_IN_CLAUSE = (
    r"(?:before|after|until|till|precedes?|preceded|follows?|followed|prior to|ahead of"
    r"|depends on|waits? for|waiting for|waits? on|requires?|blocks|unlocks|enables"
    r"|prerequisite for)"
)
_RELATIVE = re.compile(
    rf"(?P<ante>{_TASKS})\s*,?\s*\b(?:which|that)\b(?:\s*,?\s*in turn\b(?:\s*,)?|\s+itself\b)?"
    rf"(?=[^\d.;!?]{{0,60}}?\b{_ORDER_IN_CLAUSE}\b[^\d.;!?]{{0,20}}?"
    rf"(?:\b(?:{_TASK_NOUN})\s*#?|\bt-?)\d)",
    re.IGNORECASE,
)


#: A relative clause of an order inside its sentence, about the sentence's first tasks: "Task
#: 9, which must follow task 8, comes before task 10."
_EMBEDDED = re.compile(
    rf"(?P<lead>^\s*|[.;:!?\n]\s*)(?P<ante>{_TASKS})\s*,\s*(?:which|that)\b"
    rf"(?P<body>[^,.;!?]*?\b{_ORDER_IN_CLAUSE}\b[^,.;!?]*?"
    rf"(?:\b(?:{_TASK_NOUN})\s*#?|\bt-?)\d+[^,.;!?]*?)\s*,\s*(?P<rest>(?!and\b|or\b)\w)",
    re.IGNORECASE,
)


def split_relative_orders(text: str) -> str:
    """``text`` with each relative clause of an order about a task made its own statement.

    >>> split_relative_orders("T1 comes before T2, which comes before T3.")
    'T1 comes before T2; T2 comes before T3.'
    >>> split_relative_orders("Task 9, which must follow task 8, comes before task 10.")
    'Task 9 must follow task 8; task 9 comes before task 10.'
    >>> split_relative_orders("Robot 3, which has a weak battery, avoids task 5.")
    'Robot 3, which has a weak battery, avoids task 5.'
    """
    text = _EMBEDDED.sub(
        lambda m: f"{m['lead']}{m['ante']}{m['body']}; {_lower_first(m['ante'])} {m['rest']}",
        text,
    )
    return _RELATIVE.sub(lambda m: f"{m['ante']}; {_lower_first(m['ante'])}", text)


def _lower_first(s: str) -> str:
    return s[0].lower() + s[1:] if s[:1].isupper() and not s[1:2].isdigit() else s


# -- 6. only then --------------------------------------------------------------------------

_ONLY_THEN = re.compile(
    rf"(?P<pre>{_TASKS}[^\d.;!?]{{0,40}}?)(?:\s+first\b)?\s*(?:[;,:.]|\s-+)?\s*"
    r"(?:and\s+)?(?:only\s+then|then\s+and\s+only\s+then|only\s+after\s+that"
    r"|only\s+afterwards|only\s+thereafter|only\s+after\s+this)\s*,?\s+"
    r"(?:(?:may|can|could|should|shall|will|must|do|does|is|are|would)\s+)?"
    rf"(?=(?:the\s+)?(?:(?:start|begin|do|run|process)\w*\s+(?:on\s+|with\s+)?)?{_TASKS})",
    re.IGNORECASE,
)


def read_only_then(text: str) -> str:
    """``text`` with "X first; only then Y" read as "X before Y", where X and Y are tasks.

    >>> read_only_then("Finish task 1 first; only then may tasks 2, 3 and 4 start.")
    'Finish task 1 before tasks 2, 3 and 4 start.'
    """
    return _ONLY_THEN.sub(lambda m: f"{m['pre']} before ", text)
