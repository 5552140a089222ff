"""The phrasings that give a correction's old ids and the new ones in their place ("change robot
3 to robot 4", "robot 4 -> robot 7", "for depot 1 read depot 2", "I said depot 1 but I meant
depot 2", "task 3 was wrong, it's task 8", "..., not robot 9") or the ids a rule is for ("it's
robot 4 that must avoid it", "it was meant for robot 9"), and bare numbers after a correction
word, new ("make it 13", "sorry, 5 through 8") or taken out ("except 2", "2 is exempt"), as
:mod:`nl2ltl.corrections` reads them (lower-cased text, straight quotes).
"""

from __future__ import annotations

import re

__all__ = [
    "ARROW",
    "A_BAN_ON",
    "BARE",
    "BARE_EXEMPT",
    "BARE_IDS",
    "BARE_NARROW",
    "BARE_NOT_MEANT",
    "CHANGE",
    "DOES_NOT_MATTER",
    "FINE_NOT",
    "FOR_IDS",
    "FOR_NOT",
    "FOR_READ",
    "IT_CAN_BUT",
    "IT_IS_THAT",
    "MEANT_FOR",
    "NEVER_MIND_IDS",
    "NOT_IDS",
    "OLD_WORD",
    "OTHER_MEANT",
    "READ_FOR",
    "SAID_MEANT",
    "SED",
    "SHOULD_BE",
    "STRUCK_PUT",
    "THE_ONE",
    "WAS_WRONG",
    "WRONG_ABOUT",
]

#: "Change robot 3 to robot 4", "swap depot 1 for depot 2": old ids, then new ones.
CHANGE = re.compile(
    r"^(?:please\s+)?(?:change|switch|swap|replace|turn|make)\s+(?P<old>.+?)\s+(?:to|with|for|into|by)"
    r"\s+(?P<new>.+?)[\s.!]*$"
)

#: "strike the 9, make it 19", "scratch depot 1, use depot 2": the ids struck out, then the new.
STRUCK_PUT = re.compile(
    r"^(?:strike|scratch|scrap|scrub|cross out|delete|remove|drop|lose)\s+(?:the\s+)?[\"']?"
    r"(?P<old>[^,;]+?)[\"']?\s*(?:,|;|\s-+)\s*(?:and\s+)?(?:make (?:it|that)|put|use|write|read"
    r"|it'?s|it should be)"
    r"\s+(?:a\s+)?[\"']?(?P<new>[^,;]+?)[\"']?(?:\s+instead)?[\s.!]*$"
)

#: "X, not Y", "X instead of Y", "not Y but X": the ids after the word are the old ones.
OLD_WORD = re.compile(r"\b(?:not|instead of|rather than|in place of)\b")

#: "it was meant for robot 9", "that one should have been for depot 2": the ids the rule just
#: stated was for.
MEANT_FOR = re.compile(
    r"^(?:(?:ignore|scratch|scrap|forget|disregard|retract(?:ing)?|withdraw(?:ing)?|drop|strike"
    r"|undo|cancel(?:l?ing)?)(?: (?:that|this|it)(?: one| rule| ban)?)?\s*[,;:-]?\s*)?"
    r"(?:it|that|this)(?:\s+(?:one|rule|ban|last one))?\s+(?:was|is|should be|should have been)"
    r"\s+(?:(?:meant|supposed to be|intended|actually|really)\s+)*(?:for|about)\s+(?P<new>.+)$"
)

#: "robot 4 -> robot 7": old ids, then new ones.
ARROW = re.compile(r"^(?P<old>.+?)\s*(?:->|\u2192|=>)\s*(?P<new>.+?)[\s.!]*$")

#: "robot 4 should be robot 5": the first ids, then the ones in their place.
SHOULD_BE = re.compile(
    r"^(?P<old>.+?)\s+(?:should|ought to|needs to|has to)\s+(?:be|have been|read|say)\s+"
    r"(?P<new>.+?)[\s.!]*$"
)

#: Numbers without a noun after a correction word ("make it 13", "13, not 3"): the new id and,
#: maybe, the old one.
#: A range or list of bare numbers after a correction word ("sorry, 5 through 8", "make it 5
#: and 6"): the new ids.
BARE_IDS = re.compile(
    r"^(?:it\s+|that\s+)?(?:(?:only|just)\s+)?#?(?P<a>\d{1,3})(?P<sep>\s*(?:-|\u2013|to|through|thru|till|until|,|and)\s*)"
    r"#?(?P<b>\d{1,3})(?P<more>(?:\s*(?:,|and)\s*#?\d{1,3})*)(?:\s+(?:instead|actually|please|only))?"
    r"[\s.!)]*$"
)

#: "not 5, I meant 6": the old bare number, then the new one.
BARE_NOT_MEANT = re.compile(
    r"^not\s+#?(?P<old>\d{1,3})\s*(?:,|;|\bbut\b|-)\s*"
    r"(?:(?:i\s+)?(?:meant?|it'?s|make (?:it|that))\s+)?"
    r"#?(?P<new>\d{1,3})[\s.!)]*$"
)

BARE = re.compile(
    r"^(?:it\s+|that\s+)?#?(?P<new>\d{1,3})(?:\s*,?\s*(?:not|instead of|rather than)\s+#?"
    r"(?P<old>\d{1,3}))?(?:\s+(?:instead|actually|please|only))?[\s.!)]*$"
)

#: "never mind, depot 2": not a withdrawal but the ids meant.
NEVER_MIND_IDS = re.compile(
    r"^(?:never ?mind|nvm|no wait|(?:scratch|scrap|forget|ignore|strike) that)\s*[,;:-]+\s*"
    r"(?P<rest>.+)$"
)

#: "it's task 41 for robot 15", "for robot 15 make it task 41": new ids, and the ids that name
#: the rule they go in.
FOR_IDS = re.compile(
    r"^(?:and\s+|but\s+|also\s+)?(?:(?:it'?s|it is|make (?:it|that)|should be|that'?s)\s+"
    r"(?P<new>.+?)\s+for\s+(?P<about>.+?)|for\s+(?P<about2>.+?)\s*,?\s+(?:it'?s|it is|make it"
    r"|make that|use|read)\s+(?P<new2>.+?))[\s.!]*$"
)

#: "depot 2 for robot 7, not depot 1": the new ids, the ids of the rule, the old ids.
FOR_NOT = re.compile(
    r"^(?P<new>[^,;:]+?)\s+for\s+(?P<about>[^,;:]+?)\s*,?\s*(?:not|instead\s+of|rather\s+than)"
    r"\s+(?P<old>[^,;:]+?)[\s.!]*$"
)

#: "for depot 1 read depot 2", "for 6 read 8", "read depot 2 for depot 1", "s/depot 1/depot
#: 2/": the old ids, then the new.
FOR_READ = re.compile(r"^for\s+(?P<old>.+?),?\s+read\s+(?P<new>.+?)[\s.!]*$")

READ_FOR = re.compile(
    r"^read\s+(?P<new>.+?)\s+(?:for|instead of|in place of)\s+(?P<old>.+?)"
    r"(?:\s+(?:there|in that|in it|in the rule))?[\s.!]*$"
)

SED = re.compile(r"^s/(?P<old>[^/]+)/(?P<new>[^/]+)/?g?[\s.!]*$")

#: "I was wrong about robot 2", "..., it's robot 3": the ids taken back, maybe the new ones.
WRONG_ABOUT = re.compile(
    r"^i (?:was|am|got it) wrong (?:about|on|with) (?P<old>[^,;:]+?)(?:\s*[,;:-]+\s*(?P<rest>.*?))?"
    r"[\s.!]*$"
)

#: "it's robot 4 that must avoid it": the ids the rule is for, then the rule again.
IT_IS_THAT = re.compile(
    r"(?:it'?s|it is|it was)\s+(?P<ids>[^,;:]+?)\s+(?:that|who|which)(?:'s)?\s+"
    r"(?:\w+\s*){1,8}[.!]*$"
)

#: "(i mean) it can, but robot 5 can't": the robot cleared, then the one the rule is for.
IT_CAN_BUT = re.compile(
    r"^(?:it|they|he|she)\s+(?:can|may|is allowed|is fine|is ok)\s*[,;]?\s*(?:but|it'?s)\s+"
    r"(?P<new>.+?)\s+(?:can'?t|cannot|mustn'?t|may not|shouldn'?t|isn'?t allowed|that can'?t)\b.*$"
)

#: "robot 4, not robot 3, is the one to keep out": the ids the rule is for.
THE_ONE = re.compile(
    r"(?P<ids>[^:;]+?)\s+(?:is|are|was|were)\s+the\s+(?:one|ones|robot|robots)\b(?:\s*\w+){0,8}"
    r"[\s.!]*$"
)

#: "robot 6 is fine, it's robot 7 that can't": the ids cleared, then the ones the rule is for.
FINE_NOT = re.compile(
    r"^(?P<old>.+?)\s+(?:is|are|was|were)\s+(?:fine|ok|okay|alright|all right"
    r"|not the (?:one|problem))"
    r"\s*[,;:-]+\s*(?:(?:it'?s|it is|it was|that'?s)\s+)?(?P<new>.+?)\s+(?:that|who|which)\b.*$"
)

#: "Omar's wrong, he meant robot 10", "Priya got the depot wrong, it's depot 2": someone's
#: mistake, then the ids meant, read as "i meant ...".
OTHER_MEANT = re.compile(
    r"^\W*(?:[a-z]+(?:'s| is| was) (?:wrong|mistaken|off)|[a-z]+ (?:got|had) (?:it|that|this"
    r"|(?:the|his|her|their) (?:robots?|depots?|tasks?|numbers?|ids?|one)) wrong"
    r"|[a-z]+ (?:made|has|had) a (?:typo|mistake))\s*[,;:-]*\s*"
    r"(?:(?:he|she|they|it)\s+(?:meant|means"
    r"|wanted|should have said)|(?:it'?s|it is|it should be|should be|make (?:it|that)))\s+"
)

#: "I said depot 1 but I meant depot 2": the ids said, then the ones meant.
SAID_MEANT = re.compile(
    r"^i (?:said|wrote|typed|put)\s+(?P<old>.+?),?\s+(?:but\s+)?(?:i\s+)?(?:meant|mean|wanted)\s+"
    r"(?P<new>.+?)[\s.!]*$"
)

#: "task 3 was wrong, it's task 8": the wrong ids, then the right ones.
WAS_WRONG = re.compile(
    r"^(?P<old>.+?)\s+(?:was|is)\s+(?:wrong|a typo|incorrect|a mistake)\s*[,;:-]*\s*"
    r"(?:(?:it'?s|it is|(?:it )?should (?:be|read|say)|make it|use|i meant|it was|for)\s+)?"
    r"(?P<new>.+?)[\s.!]*$"
)

#: "except 2", "not 5 and 6": bare numbers taken out of the rule before.
BARE_NARROW = re.compile(
    r"^(?:but\s+)?(?:(?:not|except(?: for)?|without|minus|excluding|remove|drop|take out|leave out"
    r"|scratch|strike|cross out|cross off|delete)\s+"
    r"(?P<ids>#?\d{1,3}(?:\s*(?:,|and)\s*#?\d{1,3})*)"
    r"|(?:leave|keep|take|cross)\s+(?P<off>#?\d{1,3}(?:\s*(?:,|and)\s*#?\d{1,3})*)\s+(?:off|out)"
    r"(?:\s+of\s+(?:it|that|this|them|the\s+list))?)"
    r"(?:\s+(?:though|tho|actually|please))?"
    r"(?:\s*[,;-]\s*(?:they|it|both)(?:'re|'s|\s+are|\s+is)\s+(?:fine|ok|okay|exempt|allowed"
    r"|excused|not affected))?[\s.!)]*$"
)

#: "2 is exempt", "5 and 6 are fine": bare numbers that leave the rule before.
BARE_EXEMPT = re.compile(
    r"^(?P<ids>#?\d{1,3}(?:\s*(?:,|and)\s*#?\d{1,3})*)\s+(?:is|are)\s+(?:exempt(?:ed)?|excluded"
    r"|not included|fine|ok|okay|allowed(?:\s+(?:in|there))?"
    r"|fine to (?:enter|go in|go there|use it))"
    r"(?:\s+(?:though|tho|actually|too))?[\s.!)]*$"
    r"|^(?P<may>#?\d{1,3}(?:\s*(?:,|and)\s*#?\d{1,3})*)\s+(?:can|may)\s+(?:go\s+(?:there|in)"
    r"|enter it|use it)(?:\s+(?:though|tho|actually|after all))?[\s.!)]*$"
)

#: "..., not robot 9", "... and not depot 3": "not" right before ids.
NOT_IDS = re.compile(
    r"(?:,\s*|\s+)(?:and\s+)?(?:not|rather than|instead of)\s+(?=(?:the\s+)?(?:robots?|bots?|units?"
    r"|tasks?|jobs?|depots?"
    r"|nodes?|deliver|warehouses?|bases?|hubs?|[rtd]-?\d))"
)

#: "..., 8 doesn't matter" after a correction: the old ids it leaves, as "..., not 8".
DOES_NOT_MATTER = re.compile(
    r"\s*[,;-]\s*(?P<ids>(?:(?:robots?|tasks?|depots?)\s*)?#?\d{1,3})\s+(?:doesn'?t|does not"
    r"|no longer)\s+(?:matter|count|apply)(?:\s+(?:any ?more|now|at all))?[\s.!]*$"
    r"|\s*[,;-]\s*(?P<ids2>(?:(?:robots?|tasks?|depots?)\s*)?#?\d{1,3})\s+is\s+(?:irrelevant"
    r"|not needed|not relevant|out)[\s.!]*$"
)

#: "make that a ban from task 7": the ids after the words that name the kind of rule.
A_BAN_ON = re.compile(
    r"\b(make (?:that|it)|let'?s make (?:that|it))\s+a\s+(?:ban|rule|restriction|block)\s+"
    r"(?:from|on|for|of|against|at)\s+"
)
