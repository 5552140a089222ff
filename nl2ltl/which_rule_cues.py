"""The words that say which rule a correction or withdrawal is for: by number ("rule 2", "delete
rules 1 and 3", "the last two rules", "the second one"), by its part of a sentence that joins
several ("the first one"), by description ("the depot ban", "the ordering", "the ban on robot
3", "for the depot rule") or all of them ("everything", "both", "in both"), as
:mod:`nl2ltl.corrections` and :mod:`nl2ltl.withdrawals` read them (lower-cased text, straight
quotes).
"""

from __future__ import annotations

import re

__all__ = [
    "ABOUT_RULE",
    "ALL",
    "BAN",
    "COUNTED",
    "COUNTS",
    "DESCRIPTION",
    "EVERYWHERE",
    "FIRST",
    "IN_THE_ABOVE",
    "ITEM",
    "ITEMS",
    "NUMBERED",
    "OF_THOSE",
    "ORDERING",
    "ORDINAL",
    "ORDINALS",
    "PART",
    "PLACES_IN_LIST",
    "PLACE_WORD",
    "RULES_WRONG",
    "RULE_ABOUT",
    "RULE_OF_IDS",
    "RULE_REF",
    "WHICH_RULE",
]

ALL = re.compile(
    r"(?<!after )(?<!at )\b(?:all|everything|every|both|each|none of"
    r"|neither(?:\s+of)?(?=\s+(?:those|them|these|the|appl|stand|hold|count))|(?:my|the|those"
    r"|these) (?:notes"
    r"|rules|bans|instructions|restrictions|orderings|robots(?!\s*#?\d))"
    r"|the (?:two|three|four) (?:(?:ordering|order|depot|task|safety|robot|sequence|precedence)"
    r"\s+)?(?:rules|bans|orderings|ones|restrictions))\b"
)

#: "the last rule", "the first one" of a statement that joins several rules: only that one.
PART = re.compile(
    r"\bthe (first|last|middle)(?: (?:rule|one|ban|instruction|bit|part|order(?:ing)?)\b"
    r"|(?=[\s.!]*$))"
)

FIRST = re.compile(
    r"\bfirst (?:rule|one|note|instruction|line|bullet|ban|order(?:ing)?|precedence|chain|item"
    r"|point"
    r"|message"
    r"|sentence|statement"
    r"|bullet)\b|\bthe first(?=[\s.!]*$)"
)

BAN = re.compile(
    r"\b(?:ban|banned|bans|restriction|prohibition|exclusion|keep-?out|no-?go"
    r"|avoid\w*|block|lock-?out|robots(?!\s*#?\d)|go anywhere|robot (?:rule|one|part|bit))\b"
)

ORDERING = re.compile(
    r"\b(?:order(?:ing)?s?(?!\s*#?\d)|sequences?|precedences?|chains?|prerequisites?"
    r"|dependency|dependencies|before|after(?!\s+all))\b"
    # not "after the update"
    r"(?!\s+(?:the|a|an|his|her|its|their|lunch|that|this)\s+(?!(?:tasks?|jobs?)\b))"
)

PLACE_WORD = {
    "depot": re.compile(r"\b(?:depots?|warehouses?|bases?|hubs?)\b(?!\s*#?\d)"),
    "task": re.compile(r"\b(?:tasks?|jobs?|deliver(?:y|ies))\b(?!\s*#?\d)"),
}

#: "Correction on the first rule: add robot 8": which rule, before what the correction says.
ABOUT_RULE = re.compile(
    r"(?:(?:on|to|for|about|of)\s+(?:the\s+|my\s+)?(?:first|second|third|last|previous|earlier)"
    r"\s+(?:rule|one|item|line|note|message|instruction|sentence|ban|order)\s*[:,-]?\s*)?"
)

#: Where a correction's own words name the rule it corrects ("the first rule is for robot 10,
#: not robot 9"): words that say which, not a rule.
WHICH_RULE = re.compile(
    r"\b(?:the (?:first|second|last|previous|earlier|other) (?:rule|one|ban|order(?:ing)?)|that"
    r"|it|this|the rule|the ban)\s+(?:is|was|should be|was meant|is meant)\s+(?:for|about|on)?\b"
    r"|\b(?:that|it)'s\s+(?:for|about|on)\b"
)

#: The number of an item of a list, as a cancel names it ("delete rule 2", "scratch item 3").
ITEM = re.compile(
    r"(?:\b(?:rule|item|point|line|number|no\.)|(?<![\w#])(?<!robot )(?<!robots )(?<!bot )"
    r"(?<!unit )(?<!agv )(?<!task )(?<!tasks )(?<!job )(?<!depot )(?<!hub )(?<!node )#)\s*#?(\d+)\b"
)

#: "delete rules 1 and 3", "items 2, 4": several items of a list.
ITEMS = re.compile(
    r"\b(?:rules|items|points|lines|numbers|nos\.)\s*#?(\d+)((?:\s*(?:,|and|&)\s*#?\d+)+)\b"
    r"|\b(?:rule|item|point|line|number)\s*#?(\d+)((?:\s*(?:,|and|&)\s*(?:rule|item|point|line"
    r"|number)\s*#?\d+)+)\b"
)

#: "the last two rules", "the first 2 ones": that many rule statements from one end.
COUNTED = re.compile(
    r"\bthe (?P<end>last|first|previous) (?P<n>two|three|four|2|3|4)(?: (?:rules|ones|items|bans"
    r"|instructions|notes|lines|orderings)\b|(?=[\s.!]*$))"
)

COUNTS = {"two": 2, "three": 3, "four": 4, "2": 2, "3": 3, "4": 4}

ORDINALS = {"second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6}

ORDINAL = re.compile(
    r"\b(second|third|fourth|fifth|sixth) (?:rule|one|note|instruction|line|bullet|ban|item|point"
    r"|part"
    r"|message"
    r"|sentence|statement"
    r"|bit|half)\b|\bthe (second|third|fourth|fifth|sixth)(?=[\s.!]*$)"
)

#: Words that name the rule a correction is for ("also robot 5 for the depot rule", "not robot
#: 4 on that ban"): no ids of their own.
DESCRIPTION = re.compile(
    r"\b(?:for|to|on|in|of|from)\s+(?:the|that|this|my)\s+(?:(?:depot|task|safety|ordering|order"
    r"|precedence|first|second|third|last|previous|earlier|other|same)\s+)*(?:rule|ban|one|bans"
    r"|rules|restriction|list|order(?:ing)?|chain|sequence|instruction|note)\b"
)

#: "in both", "everywhere": a replace in every rule that names the old ids.
EVERYWHERE = re.compile(
    r"\s+(?:in|for|on|across)\s+(?:both|all|every|each)(?:\s+(?:of them|of the rules"
    r"|(?:(?:depot|task|robot|place)\s+)?(?:rules?|bans?|ones?|places?|orders?)))?\b"
    r"|\s+everywhere\b|\s+throughout\b"
)

#: "the ban on robot 3 (should be on depot 2)": the words that name a rule by its ids.
RULE_ABOUT = re.compile(
    r"^\s*(?:the|that|my)\s+(?:ban|rule|restriction|order(?:ing)?|one|instruction)\s+"
    r"(?:on|for|about|of|regarding)\s+"
)

#: Which rule a correction is for ("correction on the first rule: ...", "rule 1: make that
#: robot 5", "in the second rule, ..."): its number, or -1 for the last.
RULE_REF = re.compile(
    r"(?:\b(?:on|to|for|of|in|about|re|regarding)\s+)?\b(?:(?:the|my)\s+(?P<ord>first|second|third"
    r"|fourth|fifth|last|previous)(?:\s+(?:(?:hard|real|new)\s+)?(?:rule|one|item|line|bullet|ban"
    r"|note|instruction|bit|part"
    r"|order(?:ing)?)"
    r"|(?=[\s.!]*$)|(?=\s*:)|(?=\s+(?:was|is|should)\s+(?:meant|supposed|intended|be)\b)"
    r"|(?=\s*,\s*(?:make|change|set)\s+it\b))"
    r"|(?:rule|item|point|line|bullet|number|no\.)\s*#?(?P<n>\d{1,2}))\b\s*[:,-]?\s*"
)

PLACES_IN_LIST = {"first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5}

#: "rules 1 and 3 are wrong, drop them": the rules named by number withdrawn.
RULES_WRONG = re.compile(
    r"^(?:the\s+)?(?:rules?|items?|points?|lines?|#)\s*#?\d{1,2}(?:\s*(?:,|and|&)\s*#?\d{1,2})*\s+"
    r"(?:is|are|was|were)\s+(?:wrong|incorrect|a mistake|mistakes|not right|void|obsolete"
    r"|outdated|cancell?ed|withdrawn)(?:\s*[,;:-]?\s*(?:(?:so|please|just)\s+)?(?:drop|delete"
    r"|remove|ignore|scrap|scratch|forget|cancel|skip)\s+(?:it|them|those|both))?[\s.!]*$"
)

#: A correction word with a bare number after "to"/"on"/"for" and before a colon ("correction to
#: 3: robot 7", "fix for #2 -"): the number of the rule it is for.
NUMBERED = re.compile(
    r"^(?P<word>\W*(?:(?:small|quick|minor|one) )?(?:correction|fix|update|amendment)"
    r"\s+(?:to|on|for|of|in))\s+#?"
    r"(?P<n>\d{1,2})(?=\s*(?::|[-\u2013\u2014]\s|,))"
)

#: Words after a change that name the rule just stated: no ids, no more than "that".
IN_THE_ABOVE = re.compile(
    r"\s+(?:in|from|of)\s+(?:the above|(?:the|my) (?:last|previous|earlier) (?:rule|one|message"
    r"|sentence|line|note)|that(?: one)?|it)(?=[\s.!]*$)"
)

#: "the robot 3 rule", "robot 3's ban": a rule named by its ids.
RULE_OF_IDS = re.compile(
    r"\b(?:the\s+)?(?P<ids>(?:robot|task|depot)s?\s?#?\d+(?:\s*(?:,|and)\s*#?\d+)*)(?:'s)?\s+"
    r"(?P<rule>rule|ban|restriction|order(?:ing)?)\b"
)

#: "the first of those", "the second of the two": the rule so placed, as "the first one".
OF_THOSE = re.compile(
    r"\bthe (first|second|third|last) of (?:those|these|them|both|the (?:two|three|four)"
    r"(?: (?:rules|ones|bans|lines))?)\b"
)


#: A rule named by its place in the message or its number ("the first line", "rule 2"), and the
#: words that strike it: "scratch the first line" (a regular expression, inside others).
STRUCK_PLACED = (
    r"(?:scratch|strike|scrap|forget|delete|drop|ignore|disregard|replace)\s+(?:the\s+(?:first"
    r"|second|third|fourth|fifth|last)\s+(?:line|rule|one|item|bullet|point)|(?:rule|line|item"
    r"|point|bullet|number)\s*#?\d{1,2})"
)

#: The words before the ids that name the rule a fix is for ("regarding robot 3: ...", "what I
#: said about task 4 - ...") (a regular expression, inside others).
ABOUT = r"(?:regarding|re|about|as for|as to|concerning|what i (?:said|wrote|put) (?:about|on|for))"
