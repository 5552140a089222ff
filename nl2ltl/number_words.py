"""Number words that name ids ("robot twelve", "task twenty-one"), written as digits.

The tagger reads the roles of numbers written as digits. :func:`digits_for_number_words` writes
as digits the number words after an id noun ("robot twelve", "depot #three", "task one hundred
and five") and the items of the list it heads ("robots two, three and five", "robots two to
five except four"), up to 999. A number word anywhere else stays a word ("one of the robots",
"no one", "three robots", "the first rule"), as does one followed by a unit, an id noun or a
word that makes it a count ("tasks one by one", "jobs two at a time").
"""

from __future__ import annotations

import re

from nl2ltl.ranges import ID_NOUNS
from nl2ltl.times import TIME_UNIT

__all__ = ["NUMBER_WORD", "digits_for_number_words", "spelt_value"]

_NOUN = "|".join(ID_NOUNS.values())
_ONES = ["one", "two", "three", "four", "five", "six", "seven", "eight", "nine"]
_TEENS = ["ten", "eleven", "twelve", "thirteen", "fourteen", "fifteen", "sixteen", "seventeen"]
_TEENS += ["eighteen", "nineteen"]
_TENS = ["twenty", "thirty", "forty", "fifty", "sixty", "seventy", "eighty", "ninety"]
#: Number words as they are often misspelt ("task ninteen").
_MISSPELT = {"fourty": 40, "ninty": 90, "ninteen": 19, "forteen": 14, "fiveteen": 15}
_MISSPELT |= {"eightteen": 18}
_VALUE = {
    "zero": 0,
    **{w: i + 1 for i, w in enumerate(_ONES)},
    **{w: i + 10 for i, w in enumerate(_TEENS)},
    **{w: 10 * (i + 2) for i, w in enumerate(_TENS)},
    **_MISSPELT,
}
_W1 = "|".join(_ONES)
#: One number word, "zero" to "ninety" (and "fourty"), a regular expression.
NUMBER_WORD = "|".join(_VALUE)
_UNDER_100 = (
    rf"(?:(?:{'|'.join(_TENS)}|fourty|ninty)(?:[-\s](?:{_W1}))?"
    rf"|{'|'.join(_TEENS)}|ninteen|forteen|fiveteen|eightteen|{_W1})"
)
_SPELT = rf"(?:(?:{_W1})\s+hundred(?:\s+(?:and\s+)?{_UNDER_100})?|{_UNDER_100}|zero)\b"
#: What makes a number word a count or a manner, not an id: "tasks one by one", "two of them".
_NOT_ID = (
    rf"(?!\s*(?:-\s*)?(?:{_NOUN}|{TIME_UNIT}|of|more|less|fewer|other(?!\s+than)|others|another|after|by"
    r"|at a time|each|else|apiece|extra|too\s+(?:many|much|few)|times|percent|%)\b)"
)
_ITEM = re.compile(rf"(?:(?P<word>{_SPELT})|(?P<digits>\d+\b)){_NOT_ID}", re.IGNORECASE)
_HEAD = re.compile(rf"\b(?:{_NOUN}|dep)\b\s*(?:#\s*|no\.?\s*|number\s+)?", re.IGNORECASE)
_LIST_SEP = re.compile(
    rf"(?:\s*,?\s*(?:but\s+not|except(?:\s+for)?|other\s+than|excluding)\s+"
    rf"|\s*,\s*(?:and\s+|or\s+)?|\s+(?:and|or|nor|to|through|thru)\s+|\s*[-–/]\s*)"
    rf"(?:(?:{_NOUN})\s*)?#?",
    re.IGNORECASE,
)


#: "the task one", "that depot one": a rule named by its kind, "one" no number.
_THE = re.compile(r"\b(?:the|that|this|my)\s+$", re.IGNORECASE)
_THE_KIND_ONE = re.compile(
    rf"(?:{_NOUN})\s+one\b(?=[\s.!?]*$|\s*[;:]|\s+(?:is|was|too|as well|instead|actually|please"
    r"|rule|ban)\b)",
    re.IGNORECASE,
)


def spelt_value(words: str) -> int:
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
        if _THE_KIND_ONE.match(text, head.start()) and _THE.search(text, 0, head.start()):
            continue  # "for the task one": the rule about tasks, not task 1
        at = head.end()
        while True:
            item = _ITEM.match(text, at)
            if item is None:
                break
            if item["word"] is not None:
                out += [text[pos : item.start()], str(spelt_value(item["word"]))]
                pos = item.end()
            sep = _LIST_SEP.match(text, item.end())
            if sep is None or _ITEM.match(text, sep.end()) is None:
                break
            at = sep.end()
    return "".join([*out, text[pos:]])
