"""Ways of saying a correction that :func:`nl2ltl.corrections.parse_directive` does not read,
written as ones it does.

:func:`said_plainly` rewrites a statement before it is parsed: "Robot 6, same." reads as "same
for robot 6.", "not those two, I mean robots 8 and 11" as "make that robots 8 and 11", "robot 5's
ban applies to depot 1, not depot 2" as "for robot 5 it's depot 1, not depot 2", "scratch the
first line: I meant ..." as "correction on the first line: ...". Each rewrite runs only where
its words are. The reasons an operator gives after a correction are in
:mod:`nl2ltl.correction_reasons`.

>>> said_plainly("Robot 6, same.")
'same for robot 6.'
"""

from __future__ import annotations

import re

from nl2ltl import which_rule_cues as which
from nl2ltl.item_marks import item_number
from nl2ltl.mentions import mentions
from nl2ltl.number_words import NUMBER_WORD, spelt_value
from nl2ltl.reasons import lower_text
from nl2ltl.rule_edit_rewrites import rule_edits_said_plainly

__all__ = ["WRONG_SHOULD", "said_plainly"]


#: A list of robots ("robot 6", "robots 7 and 8", "robots 1, 2 & robot 3").
_ROBOT_LIST = (
    r"(?:robots?|bots?|units?)\s*#?\d+(?:\s*(?:,|and|&)\s*(?:(?:robot|bot|unit)\s*)?#?\d+)*"
)
#: "Robot 6, same.", "robots 7 and 8 likewise": the ids, then a word that they share the rule.
_IDS_SAME = re.compile(
    rf"^\W*(?P<ids>{_ROBOT_LIST})\s*[,:-]?\s*(?:same|ditto|likewise|the same)"
    r"(?:\s+(?:here|again|rule|goes))?[\s.!]*$"
)


#: "Correction: robot 5 should be kept out too": the ids, a ban said without its place, "too".
_IDS_TOO = re.compile(
    r"^\W*(?:correction\s*:\s*|amend\s+item\s+\d+\s*:\s*|(?:oh|and|also|actually),?\s+)*"
    rf"(?P<ids>{_ROBOT_LIST})"
    r"\s+(?:(?:should|must|has\s+to|have\s+to|needs\s+to|is\s+to)\s+(?:be\s+)?(?:kept\s+out|stay\s+out"
    r"|keep\s+out|banned|excluded|kept\s+away|stay\s+away)(?:\s+(?:of|from)\s+(?:it|there))?\s*,?\s*"
    r"(?:too|as\s+well|also)|(?:is|are)\s+not\s+exempt(?:\s+after\s+all|\s+any\s*more)?)"
    r"(?:\s*[,;]\s*only\s+[^.;!?]*?\s+(?:is|are)\s+exempt)?[\s.!]*$"
)


#: "I meant robots 10 through 13 earlier": the word of time after the ids meant.
_MEANT_EARLIER = re.compile(
    r"\b(i\s+meant\s+[^,.;!?]*?\d)\s+(?:earlier|above|back\s+there)(?=\s*[,.;!?]|\s*$)",
    re.IGNORECASE,
)
#: Rules and items numbered in words ("strike rules one and three").
_RULES_IN_WORDS = re.compile(
    r"\b(?:rules?|items?|points?|bullets?)\s+(?:one|two|three|four|five|six)"
    r"(?:\s*(?:,|and|&)\s*(?:one|two|three|four|five|six))*\b",
    re.IGNORECASE,
)
_IN_WORDS = re.compile(rf"\b(?:{NUMBER_WORD})\b", re.IGNORECASE)
#: A list of ids, or bare numbers, as the rewrites below name them.
_NOUN = r"(?:(?:robots?|bots?|units?|tasks?|depots?)\s*)?"
_IDS = rf"{_NOUN}#?\d+(?:\s*(?:,|and|&|to|through|-)\s*{_NOUN}#?\d+)*"
#: The words of :data:`_WIDEN_THAT`, a cheap test.
_WIDEN_WORDS = re.compile(r"\b(?:widen|extend|expand|broaden|replace)\b")
#: "actually both robot 8 and robot 2": both ids for the one of the rule.
_BOTH_IDS = re.compile(
    rf"^(?P<lead>\W*(?:actually|sorry|no|oh|wait|hmm)\W+)both\s+(?P<ids>{_IDS})(?=[\s.!]*$)",
    re.IGNORECASE,
)
#: "let me widen that: robots 0 through 7" (the ids added), "replace that with depot 3 and task
#: 20" (the ids meant).
_WIDEN_THAT = re.compile(
    rf"\b(?:let me\s+|i'?ll\s+)?(?P<verb>widen|extend|expand|broaden)\s+(?:that|it|this|the rule)"
    rf"(?:\s+to|\s*:)\s+(?P<ids>{_IDS})(?=[\s.!]*$)|\breplace\s+(?:that|it|this)\s+with\s+"
    rf"(?P<new>{_IDS})(?=[\s.!]*$)",
    re.IGNORECASE,
)


def _widened(m: re.Match[str]) -> str:
    return f"add {m['ids']} to that" if m["verb"] else f"make that {m['new']}"


#: "as you were, depot 4 it is": the ids meant.
_IT_IS = re.compile(rf"^(?:[^,;:]*[,;:]\s*)?(?P<ids>{_IDS})\s+it\s+is(?=[\s.!]*$)", re.IGNORECASE)
#: "Not 12 - 13.": 13 in place of 12.
_NOT_DASH = re.compile(
    rf"^\W*not\s+(?P<old>{_IDS})\s*(?:\s[-\u2013\u2014]+\s*|[\u2013\u2014]\s*)(?P<new>{_IDS})(?=[\s.!]*$)",
    re.IGNORECASE,
)
#: "7 needs it", "robot 4 uses that one": the robot exempt from the rule just stated.
_NEEDS_IT = re.compile(
    rf"(?P<ids>{_IDS})\s+(?:needs|uses|has to use|needs to use|relies on)\s+"
    r"(?:it|that(?: one)?|them)(?=[\s.!]*$)",
    re.IGNORECASE,
)
#: "(last thing -) the earlier note about robot 12 was wrong": as "i was wrong about robot 12".
_NOTE_WRONG = re.compile(
    r"^(?:[^,;:]*?(?:[,;:]|\s[-\u2013\u2014]+)\s*)??"  # "last thing - ": its lead goes
    rf"\b(?:the|my)\s+(?:(?:earlier|previous|last|first|second)\s+)?(?:note|rule|one|bit|line)"
    rf"\s+(?:about|on|for)\s+(?P<ids>{_IDS})\s+(?:was|is)\s+(?:wrong|a mistake|incorrect)",
    re.IGNORECASE,
)
#: "task 3 isn't a prerequisite after all": that task out of the order's list.
_NOT_FIRST = re.compile(
    rf"(?P<ids>{_IDS})\s+(?:isn'?t|is not|is no longer|aren'?t|are not)\s+(?:a\s+)?"
    r"(?:prerequisites?|predecessors?)(?:\s+after\s+all)?(?=\s*(?:[,;.!]|$))",
    re.IGNORECASE,
)
#: "ignore me" beside the correction it softens.
_IGNORE_ME = re.compile(r"(?:,\s*|\b)ignore\s+me\s*(?:,\s*)?(?=\S|$)", re.IGNORECASE)
#: "robot 5 loses its exemption, only robot 4 gets in": the robot back under the ban.
_LOSES_EXEMPTION = re.compile(
    r"(?P<who>\b(?:robots?|bots?|units?)\s*#?\d+)\s+(?:loses|lost|no\s+longer\s+has)\s+(?:its|their|the)"
    r"\s+exemption\b(?:\s*,\s*only\s+[^.;!?]*?\s+(?:gets|get|is|are)\s+(?:in|exempt))?",
    re.IGNORECASE,
)
#: "robot 6 should have been robot 7": the ids meant, and those written.
_SHOULD_HAVE_BEEN = re.compile(
    r"\b(?P<old>(?:robots?|bots?|units?|tasks?|depots?)\s*#?\d+)\s+should\s+have\s+been\s+"
    r"(?P<new>(?:robots?|bots?|units?|tasks?|depots?)\s*#?\d+)",
    re.IGNORECASE,
)
#: "narrow that to depot 3 only": the ids that stay, as a replacement of the list.
_NARROW_TO = re.compile(r"\bnarrow\s+(?:that|it|this)\s+(?:down\s+)?to\s+(?=\S)", re.IGNORECASE)
#: "un-ban robot 1": the robot taken out of the rule that bans it.
_UNBAN = re.compile(
    r"\bun-?ban\s+(?P<who>(?:robots?|bots?|units?)\s*#?\d+(?:\s*(?:,|and)\s*#?\d+)*)", re.IGNORECASE
)
#: "robot 16 is out of it": the robot taken out of the rule named before.
_IS_OUT_OF = re.compile(
    r"\b(?P<who>(?:robots?|bots?|units?)\s*#?\d+(?:\s*(?:,|and)\s*#?\d+)*)\s+(?:is|are)\s+out\s+of\s+"
    r"(?:it|that|this)\b",
    re.IGNORECASE,
)
#: "I messed that up:", "I got that wrong -": a correction word before the rule as meant.
_MESSED_UP = re.compile(
    r"^\W*(?:(?:hmm+|oh|ok|okay|sorry|oops|argh|ugh),?\s+)*i\s+(?:messed|mixed|screwed|muddled)\s+"
    r"(?:that|it|this|those|them)\s+up\s*[:;,-]\s*|^\W*i\s+got\s+(?:that|it|this)\s+wrong\s*[:;,-]\s*",
    re.IGNORECASE,
)
#: An item of a list named by its letter ("drop (b)", "item c"): as its number.
_LETTER_ITEM = re.compile(
    r"\(([a-h])\)|\b(?<=item\s)([a-h])\b|\b(?<=rule\s)([a-h])\b", re.IGNORECASE
)


def _letter_item(m: re.Match[str]) -> str:
    n = item_number(m[1] or m[2] or m[3])
    return f"item {n}" if m[1] else str(n)


#: A list item named by its mark in a correction: "on b., I meant depot 2", "re (3): ...",
#: "scratch 2)", "one correction to (1): ...".
_ON_ITEM = re.compile(
    r"^(?P<lead>\W*(?:(?:oh|ok|okay|and|also|sorry|actually)\W+)*)(?:on|re|for|about|regarding)\s+"
    r"(?:item\s+)?(?:\((?P<a>[a-h]|\d{1,2})\)|(?P<b>[a-h]|\d{1,2})[.)])\s*[,:;-]\s*",
    re.IGNORECASE,
)
_STRUCK_ITEM = re.compile(
    r"\b(?P<verb>scratch|strike|drop|delete|remove|cancel|ignore|forget|disregard|scrap|withdraw)"
    r"\s+(?P<n>\(?\d{1,2}\)(?:\s*(?:,|and|&)\s*\(?\d{1,2}\))*)",
    re.IGNORECASE,
)


def _struck_items(m: re.Match[str]) -> str:
    """ "scratch 2) and 3)": "scratch items 2 and 3"."""
    numbers = re.findall(r"\d+", m["n"])
    if len(numbers) == 1:
        return f"{m['verb']} item {numbers[0]}"
    return f"{m['verb']} items {', '.join(numbers[:-1])} and {numbers[-1]}"


_ONE_CORRECTION = re.compile(
    r"\b(?:one|a|another|small|quick|last)\s+(correction|fix)(?=\s+(?:to|on|for)\b)", re.IGNORECASE
)


#: The rule a correction is for, named after it: "correction: robot 16, not 17, for the depot
#: ban" (as "correction on the depot ban: robot 16, not 17").
_FOR_THE_RULE = re.compile(
    r"^(?P<lead>\W*(?:(?:oh|ok|okay|and|also|sorry|actually)\W+)*(?:correction|fix)\s*[:,-]?\s*)"
    r"(?P<body>[^.;!?]+?),?\s+(?:for|on|in)\s+the\s+(?P<rule>(?:depot|task|order|ordering|chain"
    r"|precedence)(?:\s+[\w#-]+)?\s+(?:ban|rule|one|restriction)|(?:order|ordering|chain|precedence)"
    r")[\s.!]*$",
    re.IGNORECASE,
)


#: A chain restated with the task it replaces after it: "the chain is task 3, then task 4, then
#: task 9, not task 8" (the chain restated); "skip task 3, it goes 1, 2, 4" (the chain without it).
_CHAIN_NOT = re.compile(
    r"^(?P<lead>.*?\bthe\s+(?:chain|order|sequence)\s+(?:is|should\s+be|goes|reads)\s*:?\s*)"
    r"(?P<chain>[^.;!?]*?\bthen\b[^.;!?]*?)\s*,?\s+not\s+(?:task\s+)?#?\d+[\s.!]*$",
    re.IGNORECASE,
)
_SKIP_GOES = re.compile(
    r"^(?P<lead>\W*(?:(?:oh|ok|okay|sorry|actually|correction)[^a-z]+)*(?:correction\s+on\s+the\s+"
    r"(?:chain|order|sequence)\s*[-:,]?\s*)?)(?:skip|drop|remove|cut)\s+(?:task\s+)?#?\d+\s*[,;:-]\s*"
    r"(?:so\s+)?(?:it|the\s+(?:chain|order))\s+(?:goes|is|runs|becomes)\s*:?\s*(?P<chain>(?:(?:tasks?\s+)?"
    r"#?\d+\s*(?:,|then|->|\u2192|and\s+then)?\s*){2,})[\s.!]*$",
    re.IGNORECASE,
)


def _chain_restated(m: re.Match[str]) -> str:
    """ "skip task 3, it goes 1, 2, 4": "the chain is task 1, then task 2, then task 4"."""
    steps = re.findall(r"\d+", m["chain"])
    return m["lead"] + "the chain is " + ", then ".join(f"task {n}" for n in steps) + "."


#: A withdrawal after its reason: "hang on, the door's fine now, so forget the depot 4 bans"
#: (the reason names no ids).
_SO_CANCEL = re.compile(
    r"^(?P<why>[^.;!?]*?),?\s+so\s+(?=(?:please\s+)?(?:forget|drop|scratch|scrap|cancel|ignore|disregard"
    r"|strike|remove|lift|delete)\b)",
    re.IGNORECASE,
)


#: "depot 2 is the one he has to stay out of": the place meant (what it is for is the rule's).
_THE_ONE_TO_AVOID = re.compile(
    r"\b(?P<one>(?:is|are)\s+the\s+ones?)\s+(?:that\s+)?(?:he|she|it|they|robot\s*#?\d+)\s+(?:has|have"
    r"|needs?|must|should)(?:\s+to)?\s+(?:stay\s+out\s+of|avoid|keep\s+out\s+of|stay\s+away\s+from"
    r"|keep\s+clear\s+of|stay\s+clear\s+of)(?=[\s.!]*$)",
    re.IGNORECASE,
)


#: "not those two, I mean ...": the ids that follow stand for the whole list.
_NOT_THOSE = re.compile(
    r"\bnot\s+(?:those|these|them|the\s+two|those\s+two|these\s+two|that\s+one|that\s+pair)"
    r"(?:\s+ones)?\s*[,;-]\s*(?:i\s+mean|i\s+meant|it'?s|make\s+it|rather)\s+",
    re.IGNORECASE,
)
#: "robot 5's ban applies to depot 1, not depot 2": the rule named by its robot, then its place.
_BAN_APPLIES = re.compile(
    r"\b(?P<who>(?:robot|bot|unit)\s*#?\d+)'s\s+(?:ban|rule|restriction)\s+(?:applies\s+to|is\s+for"
    r"|is\s+on|should\s+be\s+(?:on|for)|covers)\s+(?=(?:depots?|tasks?)\s*#?\d)",
    re.IGNORECASE,
)
#: "I got the depots wrong for robot 12: it's depot 0 and depot 2": the rule named by its robot.
_GOT_WRONG = re.compile(
    r"\bi\s+got\s+the\s+(?:depots?|tasks?|places?)\s+wrong\s+for\s+(?P<who>(?:robot|bot|unit)\s*#?\d+)"
    r"\s*[:;,-]\s*it'?s\s+",
    re.IGNORECASE,
)
#: "I should say ...", "I should have said ...": as "I meant ...".
_SHOULD_SAY = re.compile(r"\bi\s+should\s+(?:say|have\s+said|have\s+written)\s+", re.IGNORECASE)
#: "Later: Helen says swap ...": a correction passed on, its own words after who said it.
_SAYS = re.compile(
    r"^\W*(?:(?:later|update|edit)\s*[:,-]?\s*)?[a-z]+\s+(?:says|said|wants|asked)\s+(?:to\s+|we\s+)?"
    r"(?=swap\b)",
    re.IGNORECASE,
)
#: "swap 7 and 11 in the chain": two bare numbers of an order, tasks.
_BARE_SWAP = re.compile(
    r"\bswap\s+(?:tasks\s+)?#?(\d+)\s+and\s+(?:task\s+)?#?(\d+)\b(?:\s+(?:in|of)\s+the\s+(?:chain"
    r"|order|sequence|list)\b)?",
    re.IGNORECASE,
)
#: "that should read task 13": the ids meant.
_THAT_SHOULD = re.compile(rf"\b(?:that|it)\s+should\s+(?:read|say|be)\s+(?={_IDS}[\s.!]*$)", re.I)
#: "that range should be 15-18": the new ids of the rule's list.
_RANGE_SHOULD = re.compile(
    r"\b(?:that|the)\s+(?:range|list|set)\s+should\s+(?:be|read|say)\s+(?=#?\d)", re.IGNORECASE
)
#: "the second one's wrong, it should be task 9": the fix of the rule said to be wrong, as
#: "the second one is wrong, make it task 9".
WRONG_SHOULD = re.compile(
    r"(?P<wrong>(?:'s|\s+is|\s+was)\s+wrong)\s*[,;:-]\s*it\s+should\s+(?:be|say|read)\s+",
    re.IGNORECASE,
)
#: "scrap that, robot 2 is fine there, it's robot 3": one robot of the rule for another.
_FINE_ITS = re.compile(
    r"^\W*(?:(?:scrap|scratch|strike|forget|sorry|no|oops|correction)(?:\s+that)?\s*[,:]\s*)+"
    r"(?P<old>(?:robot|bot|unit)\s*#?\d+)\s+(?:is|'s)\s+fine(?:\s+there)?\s*[,;-]\s*it(?:'s|\s+was)\s+"
    r"(?P<new>(?:robot|bot|unit)\s*#?\d+)(?:\s+i\s+meant)?[\s.!]*$"
)
#: "task 9 isn't in the cold store after all, so take it off that ban": the ids the pronoun
#: stands for, out of the rule.
_TAKE_IT_OFF = re.compile(
    r"^\W*(?:correction\s*:\s*|(?:oh|and|actually|update|sorry),?\s+)*(?P<ids>(?:robots?|tasks?"
    r"|depots?)\s*#?\d+)\b[^.;!?]*?,?\s*(?:so\s+)?(?:please\s+)?(?:take|drop|remove|leave|strike)"
    r"\s+(?:it|them)\s+(?:off|out\s+of|from)\s+(?:that|the|this)\s+(?:ban|rule|list|restriction)"
    r"[\s.!]*$"
)
#: "make it 12, then 11, then 13": a chain of bare numbers after "make it", tasks.
_BARE_CHAIN = re.compile(
    r"\bmake\s+(?:it|that)\s+\d+(?:\s*(?:,|->)?\s*(?:then\s+)?\d+)*(?:\s*,?\s*then\s+\d+)+",
    re.IGNORECASE,
)
#: "Scratch the first line: I meant robot 3 must not visit depot 2": a rule named by its place,
#: struck, and the rule meant in its place.
_STRUCK_MEANT = re.compile(
    rf"^\W*(?P<struck>{which.STRUCK_PLACED})\s*[:,;-]\s*i\s+meant\s+(?P<rule>.+)$"
)


#: "the depot 1 ban covers robot 4 as well", "make the depot 3 ban apply to robot 6 too": the
#: robots added to the rule named.
_RULE_COVERS = re.compile(
    r"^(?P<lead>\W*(?:(?:oh|ok|okay|also|and|actually)\W+)*)(?:make\s+|let\s+)?the\s+"
    r"(?P<rule>[\w#-]+(?:\s+[\w#-]+){0,3}?)\s+(?:ban|rule|restriction)\s+(?:covers?|includes?"
    r"|appl(?:y|ies)\s+to|(?:should|must|has\s+to)\s+(?:cover|include|apply\s+to))\s+"
    r"(?P<who>[^,;.!?]+?)\s+(?:too|as\s+well|also)[\s.!]*$",
    re.IGNORECASE,
)

#: "robot 28's ban also covers task 51": the places added to that robot's rule.
_ROBOTS_BAN_COVERS = re.compile(
    r"^(?P<lead>\W*(?:(?:oh|ok|okay|also|and|actually)\W+)*)(?P<who>(?:robots?|bots?)\s*#?\d+)(?:'s|s'?)"
    r"\s+(?:ban|rule|restriction)\s+(?:now\s+|also\s+)*(?:covers?|includes?|applies\s+to|extends\s+to)\s+"
    r"(?P<place>(?:depots?|tasks?)\s*#?\d+(?:\s*(?:,|and)\s*(?:depot|task)?\s*#?\d+)*)"
    r"(?:\s+(?:too|as\s+well|also))?[\s.!]*$",
    re.IGNORECASE,
)

#: "drop robot 5 from the depot 4 rule and put robot 6 in its place": robot 6 for robot 5 there.
_PUT_IN_PLACE = re.compile(
    r"\b(?:drop|remove|take)\s+(?P<old>(?:robot|task|depot)\s*#?\d+)\s+(?:from|off|out\s+of)\s+the\s+"
    r"(?P<rule>[\w#-]+(?:\s+[\w#-]+){0,3}?)\s+(?:rule|ban|list|restriction)\s*,?\s+and\s+(?:put|add"
    r"|use)\s+(?P<new>(?:robot|task|depot)\s*#?\d+)\s+in\s+(?:its|his|her|their)\s+(?:place|stead)\b",
    re.IGNORECASE,
)

#: "only robot 3, actually, not the rest", "only task 10 matters there, forget 11": the ids
#: that stay, the others out.
_ONLY_NOT_REST = re.compile(
    r"^(?P<lead>\W*(?:\w+\W+)?(?:only|just)\s+[^,;:]+?)(?:\s+(?:matters?|counts?)(?:\s+there)?)?"
    r"(?:\s*,\s*(?:actually|really|then))?\s*(?:,|;|\s[-\u2013\u2014])\s*(?:not\s+the\s+(?:rest"
    r"|others|other\s+ones)|forget\s+(?:about\s+)?(?:the\s+(?:rest|others)|#?\d+(?:\s+and\s+#?\d+)*))"
    r"[\s.!]*$",
    re.IGNORECASE,
)


def said_plainly(text: str) -> str:
    """``text`` with the ways of saying a correction that the parser below does not read
    written as ones it does ("Robot 6, same.": "same for robot 6."); each rewrite only where its
    words are."""
    low = lower_text(text)
    if " same" in low or "ditto" in low or "likewise" in low:
        same = _IDS_SAME.match(low)
        if same:  # "Robot 6, same.": as "Same for robot 6."
            text = f"same for {same['ids']}."
    if " up" in low or "wrong" in low:
        text = _MESSED_UP.sub("correction: ", text)  # "I messed that up: ..."
        text = _GOT_WRONG.sub(r"for \g<who> it's ", text)  # "I got the depots wrong for robot 12"
    if "action " in low:  # "action 2 should only cover robot 13": the list's item 2
        text = re.sub(r"\baction\s+(\d{1,2})\b", r"item \1", text, flags=re.IGNORECASE)
    if ")" in low or "." in low:  # "on b., I meant depot 2": "correction on item 2: ..."
        text = _ON_ITEM.sub(
            lambda m: f"{m['lead']}correction on item {item_number(m['a'] or m['b'])}: ", text
        )
        text = _STRUCK_ITEM.sub(_struck_items, text)  # "scratch 2)": item 2
    if "correction" in low or "fix" in low:
        text = _ONE_CORRECTION.sub(r"\1", text)  # "one correction to (1): ..."
    if "(" in low or "item " in low or "rule " in low:
        text = _LETTER_ITEM.sub(_letter_item, text)  # "drop (b)": "drop item 2"
    if "not th" in low:
        text = _NOT_THOSE.sub("make that ", text)  # "no, not those two, I mean robots 8 and 11"
    text = rule_edits_said_plainly(text, low)  # "narrow the first rule: ...", "... too"
    if " should " in low:
        text = _RANGE_SHOULD.sub("make that ", text)  # "that range should be 15-18"
        text = _THAT_SHOULD.sub("make that ", text)  # "typo, that should read task 13"
        text = _SHOULD_SAY.sub("i meant ", text)  # "I should say robots 0 through 3"
    if "'s " in low:
        text = _BAN_APPLIES.sub(r"for \g<who> it's ", text)  # "robot 5's ban applies to depot 1"
    if "fine" in low:
        fine = _FINE_ITS.match(lower_text(text))
        if fine:  # "scrap that, robot 2 is fine there, it's robot 3"
            text = f"make that {fine['new']}, not {fine['old']}"
    if "swap" in low:  # "swap 7 and 11 in the chain": tasks; "Helen says swap ...": the swap
        text = _SAYS.sub("", text)
        text = _BARE_SWAP.sub(r"swap tasks \1 and \2", text)
    if "then" in low:
        text = _BARE_CHAIN.sub(lambda m: re.sub(r"(?<!\w)(\d+)", r"task \1", m[0]), text)
    if "meant" in low:  # "I meant robots 10 through 13 earlier": no word of time after the ids
        text = _MEANT_EARLIER.sub(r"\1", text)
        struck = _STRUCK_MEANT.match(lower_text(text))
        if struck:  # "scratch the first line: I meant ...": that line restated
            placed = re.sub(r"^\w+\s+", "", struck["struck"])  # "the first line"
            text = f"correction on {placed}: {struck['rule']}"
    if _RULES_IN_WORDS.search(low):  # "strike rules one and three": rules 1 and 3
        text = _RULES_IN_WORDS.sub(
            lambda m: _IN_WORDS.sub(lambda w: str(spelt_value(w[0])), m[0]), text
        )
    if "both" in low:  # "actually both robot 8 and robot 2": the two for the one
        text = _BOTH_IDS.sub(r"\g<lead>make that \g<ids>", text)
    if _WIDEN_WORDS.search(low):  # "widen that: robots 0 through 7", "replace that with ..."
        text = _WIDEN_THAT.sub(_widened, text)
    if (" the " in low) and ("correction" in low or "fix" in low):  # "..., for the depot ban"
        text = _FOR_THE_RULE.sub(r"\g<lead>on the \g<rule>: \g<body>", text)
    if " not " in low and "then" in low:  # "the chain is 3, then 4, then 9, not task 8"
        text = _CHAIN_NOT.sub(r"\g<lead>\g<chain>.", text)
    if "goes" in low or " is " in low or "runs" in low:  # "skip task 3, it goes 1, 2, 4"
        text = _SKIP_GOES.sub(_chain_restated, text)
    if " place" in low or " stead" in low:  # "drop robot 5 from ... and put robot 6 in its place"
        text = _PUT_IN_PLACE.sub(r"correction on the \g<rule> rule: \g<new>, not \g<old>", text)
    if " the one" in low:  # "depot 2 is the one he has to stay out of"
        text = _THE_ONE_TO_AVOID.sub(r"\g<one>", text)
    if " so " in low:
        so = _SO_CANCEL.match(text)
        if so and not mentions(so["why"]):  # "the door's fine now, so forget the depot 4 bans"
            text = text[so.end() :]
    if " cover" in low or " appl" in low or " includ" in low or " extend" in low:
        # "the depot 1 ban covers robot 4 as well", "robot 28's ban also covers task 51"
        text = _RULE_COVERS.sub(r"\g<lead>add \g<who> to the \g<rule> ban", text)
        text = _ROBOTS_BAN_COVERS.sub(r"\g<lead>add \g<place> to the \g<who> ban", text)
    if "only " in low or "just " in low:  # "only robot 3, not the rest": only robot 3
        text = _ONLY_NOT_REST.sub(r"\g<lead>.", text)
    if " it is" in low:  # "as you were, depot 4 it is"
        text = _IT_IS.sub(r"make that \g<ids>", text)
    if re.match(r"\W*not\s", low):  # "Not 12 - 13."
        text = _NOT_DASH.sub(r"make that \g<new>, not \g<old>", text)
    if "need" in low or "use" in low:  # "actually no, 7 needs it": 7 is exempt
        text = _NEEDS_IT.sub(r"\g<ids> is exempt", text)
    if "wrong" in low:  # "the earlier note about robot 12 was wrong, it's robot 10 ..."
        text = _NOTE_WRONG.sub(r"i was wrong about \g<ids>", text)
    if "prerequisite" in low or "predecessor" in low:  # "task 3 isn't a prerequisite after all"
        text = _NOT_FIRST.sub(r"drop \g<ids> from that", text)
    if "ignore me" in low:  # "ugh, ignore me, task 6 was right all along": the words after
        text = _IGNORE_ME.sub(" ", text)
    if "exemption" in low:  # "robot 5 loses its exemption": robot 5 too
        text = _LOSES_EXEMPTION.sub(r"\g<who> too", text)
    if "should have been" in low:  # "robot 6 should have been robot 7"
        text = _SHOULD_HAVE_BEEN.sub(r"make that \g<new>, not \g<old>", text)
        text = re.sub(r"(?i)\bcorrection\s+to\s+that\s*:", "correction:", text)
    if "narrow" in low:  # "narrow that to depot 3 only": the ids that stay
        text = _NARROW_TO.sub("make that ", text)
    if "ban" in low:  # "un-ban robot 1": that robot out of its ban
        text = _UNBAN.sub(r"drop \g<who> from that", text)
    if " out of " in low:  # "robot 16 is out of it": that robot out of the rule
        text = _IS_OUT_OF.sub(r"drop \g<who> from that", text)
    if " off " in low or " out of " in low or " from " in low:
        taken = _TAKE_IT_OFF.match(lower_text(text))
        if taken:  # "task 9 isn't in the cold store after all, so take it off that ban"
            text = f"drop {taken['ids']} from that"
    if " too" in low or " as well" in low or "exempt" in low or " also" in low:
        too = _IDS_TOO.match(lower_text(text))
        if too:  # "robot 5 should be kept out too": as "Robot 5 too."
            text = f"{too['ids']} too."
    return text
