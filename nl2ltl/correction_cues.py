"""The words that mark a statement as a correction or a withdrawal, and the words around its
ids, which :func:`nl2ltl.corrections.parse_directive` reads (lower-cased text, straight quotes).

Each pattern names one cue: the interjections before a correction ("oh", "wait", "on second
thought"), strong and weak correction words ("no, ...", "make that ...", "sorry, ..."), the
words of a withdrawal, a widening, a narrowing and a reversal, the words that say which rule a
correction is for ("the first rule", "rule 2") and the filler that says nothing more.
"""

from __future__ import annotations

import re

from nl2ltl.mentions import mentions

__all__ = [
    "ABOUT_RULE",
    "ALL",
    "ALSO",
    "ARROW",
    "BAN",
    "BARE",
    "BARE_EXEMPT",
    "BARE_IDS",
    "BARE_NARROW",
    "BARE_NOT_MEANT",
    "CANCEL_PASSIVE",
    "CANCEL_STRONG",
    "CANCEL_WEAK",
    "CHANGE",
    "COUNTED",
    "COUNTS",
    "DESCRIPTION",
    "EVERYWHERE",
    "EXCEPT_LEAD",
    "EXEMPT",
    "FILLER",
    "FINE_NOT",
    "FIRST",
    "FOR_IDS",
    "FOR_READ",
    "INSTEAD",
    "INSTEAD_LEAD",
    "INTERJECTION",
    "ITEM",
    "ITEMS",
    "IT_CAN_BUT",
    "IT_IS_THAT",
    "MEANT_FOR",
    "NARROW",
    "NARROW_TAIL",
    "NEVER_MIND_IDS",
    "NOT_IDS",
    "OLD_WORD",
    "ONLY",
    "ORDERING",
    "ORDER_ONLY",
    "ORDINAL",
    "ORDINALS",
    "OTHER_MEANT",
    "PART",
    "PLACES_IN_LIST",
    "PLACE_WORD",
    "READ_FOR",
    "RELATION",
    "REVERSE",
    "RULES_WRONG",
    "RULE_ABOUT",
    "RULE_REF",
    "RULE_VERB",
    "SAID_MEANT",
    "SAME_AS",
    "SAME_WIDEN",
    "SED",
    "SELF_INTERRUPT",
    "SHOULD_BE",
    "SORRY",
    "STRONG",
    "THE_ONE",
    "TRAILING_APOLOGY",
    "TRAILING_WEAK",
    "UNDO",
    "WAS_RIGHT",
    "WAS_WRONG",
    "WEAK",
    "WHICH_RULE",
    "WIDEN",
    "WIDEN_WORDS",
    "WRONG_ABOUT",
    "only_ids",
]

INTERJECTION = re.compile(
    r"^(?:[-\u2013\u2014\u2022\u00b7*\s,.(>^]|\[[^\]]{0,20}\]|\d{1,2}:\d{2}\b|[a-z]+ here(?=,)"
    r"|(?:oh+|oops|whoops|hmm+|ah+|e+h+|er+m*|uh+|um+|wait|hang on|hold on|and|but|ok|okay|also"
    r"|then"
    r"|i think|i guess|i believe|well|p\.?s\.?(?=\s|:)"
    r"|so|ugh|on (?:second|further) thoughts?|on reflection|come to think of it|thinking about it"
    r"|having thought about it|(?:in|on|for|about|re|regarding) (?:the|my) (?:first|second|third"
    r"|last|previous|earlier) (?:rule|one|item|line|note|ban)(?: (?:above|before))?"
    r"|(?:in|on|for|about|re|regarding) the (?:depot|task|ordering|order|sequence|precedence|safety"
    r"|robot) (?:rule|ban|one|restriction)(?=\s*,))\b)*"
)

#: Words that correct what was just said, with ids after them ("no, depot 3").
STRONG = re.compile(
    r"(?:no(?:\s+no)*(?=\s*[,!.:;-]|\s+wait\b|\s+(?:(?:depots?|tasks?|jobs?|nodes?)\s*#?|[td]-?)\d+"
    r"[\s.!]*$)|nope"
    r"|correction|edit(?=\s*[:-])|(?:i )?meant to (?:say|write|type)|i mean|i meant|meant"
    r"|what i meant (?:was|is)|to clarify"
    r"|(?:that'?s|that is|that was) (?:wrong|incorrect|a mistake|not right)(?=[\s,:;-]+"
    r"(?:(?:it'?s|it is)\s+)?(?:robots?|bots?|units?|tasks?|depots?|#?\d))"
    r"|(?:please )?(?:amend|correct|revise) (?:that|it|this)(?: to)?|(?:please )?amend to"
    r"|revised|revision|erratum|errata|amendment|(?:i think )?it was actually|i think it was"
    r"|it was(?= (?:robots?|depots?|tasks?|nodes?|jobs?) ?#?\d+[\s.!]*$)"
    r"|(?:the )?(?:robot|depot|task|place)(?: number| id)? (?:was|is) wrong"
    r"|(?:the )?(?:wrong|other) way(?: (?:round|around))?(?=\s*[,:;-]\s*\S)"
    r"|make (?:that|it|this) (?:about|for|apply to)"
    r"|make (?:that|it)|make (?:the|my) (?:first|second|third|last|previous) (?:rule|one)"
    r"(?: (?:read|say|be|into))?"
    r"|change (?:that|it) to|that should (?:be|read|say)|(?:it|that) should have been"
    r"|should (?:be|have been|read|say)|or rather|rather|let me correct (?:that|this|myself)"
    r"|(?:(?:small|quick|minor|tiny|one|another) )?fix(?: that)?|i got (?:that|it|this) wrong"
    r"|i was thinking (?:of|about)|i had (?:the wrong \w+|\w+ \d+) in mind"
    r"|i (?:got|had|have) (?:the|those|these|my) (?:\w+ )?(?:wrong|mixed up|muddled|switched"
    r"|swapped"
    r"|confused)|change of plans?"
    r"|(?:it|that|this) should (?:be|read|say)|(?:it|that|this) should'?ve been|should'?ve been"
    r"|(?:i )?should(?:'?ve| have) (?:said|written|typed)|i meant to (?:say|write|type)"
    r"|(?:that|it|this) was (?:supposed|meant) to (?:be|say|read)|let me correct myself"
    r"|let me rephrase(?: that)?|to rephrase|rephrasing"
    r"|let'?s (?:say|make (?:that|it))|let us say"
    r"|wrong (?:robot|depot|task|one|number|id|place)(?=\s*[:,;-])"
    r"|(?:narrow|limit|restrict|widen|expand|broaden|shrink|cut)"
    r"(?: (?:that|it|this|them|the (?:rule"
    r"|ban|list|set|range|group)))?(?: (?:down|back|out|up))? to)\b[\s,:!.-]*"
)

#: Softer words, a correction only when what follows is no more than ids ("sorry, depot 3").
WEAK = re.compile(
    r"(?:(?:sorry|apologies) (?:for|about) (?:the|that|my) (?:confusion|mix-?up|mess|typo|error"
    r"|mistake)|auto-?correct(?:ed)? strikes again"
    r"|actually|sorry|(?:my )?apologies|my bad|my mistake|my error|oops|typo|update"
    r"|i misspoke|i mistyped|i misspelled|auto-?correct(?:ed)?"
    r"|wrong (?:robot"
    r"|depot|task|one|number|id|place))\b[\s,:!.-]*(?:(?:i )?(?:mean|meant)"
    r"\b[\s,:]*)?"
)

CANCEL_STRONG = re.compile(
    r"(?:please\s+)?(?:scratch|scrap|strike|forget|disregard|never ?mind|nvm|undo|retract|withdraw"
    r"|don'?t (?:worry|bother)"
    r" about|let'?s not (?:bother|worry)(?: (?:with|about))?|(?:don'?t|no need to) bother with"
    r"|take (?:that|it|this)"
    r" back|take back|i take back|i take (?:that|it|this) back|ignore what i said"
    r"|(?:that'?s|that is|that was)"
    r" (?:wrong|incorrect|a mistake|not right)(?![\s,:;-]+(?:(?:it'?s|it is)\s+)?(?:robots?"
    r"|bots?|units?|tasks?|depots?|#?\d))"
    r"|ignore(?=[\s.!]*$)|i (?:retract|withdraw|cancel)|i(?:'ve| have)? changed my mind"
    r"|cancel(?=[\s.!]*$)|belay|rescind|revoke|pretend i never said|no longer needed"
    r"|(?:let'?s )?start (?:over|again|afresh|from scratch)|reset(?=[\s.!:]*$)|clean slate"
    r"|not needed(?: any ?more| after all)?(?=[\s.!]*$)"
    r"|let'?s (?:drop|forget|scrap|skip|cancel|remove|lose)"
    r"|let (?:it|him|her|them|(?:the |that )?(?:robot|bot|unit)s?(?: #?\d+)?) (?:go|roam|drive|run)"
    r" (?:anywhere|wherever|everywhere|freely))\b(?!\s+about\s+\w+ing\b)"
)

CANCEL_WEAK = re.compile(
    r"(?:please\s+)?(?:delete|remove|drop|ignore|cancel|void|skip|don'?t (?:worry|bother) about"
    r"|no need for|lift|get rid of|lose|bin|kill|nix|axe|x|trash|toss|dump)\s+"
    r"(?=(?:robots?|bots?|units?|tasks?|depots?)\s*#?\d+'s\b"
    r"|(?:that|this|it|those|these|the|my|what|everything|all|both|last"
    r"|previous|above|earlier|rules?|items?|points?|lines?|numbers?|no\.|#)\b)"
)

CANCEL_PASSIVE = re.compile(
    r"\b(?:(?:that|this) (?:rule|ban|one|instruction|restriction|order(?:ing)?)|that|this|it"
    r"|(?:rule|item|line)\s*#?\d{1,2}"
    r"|both(?: of (?:those|them|these))?|all of (?:those|them|these)|those|these"
    r"|everything(?:\s+(?:about|on|for|regarding|concerning)\s+[\w\s]{1,30}?)?"
    r"|the [\w\s]{0,40}?(?:rule|ban|one|note|instruction|restriction|order"
    r"|ordering|sequence|constraint|line|request)s?(?:\s+(?:about|on|for|of|regarding|concerning)"
    r"\s+[\w\s]{1,30}?)?)\s+(?:(?:is|are|was|were|has been|have been)\s+"
    r"(?:cancel+ed|void|withdrawn|off(?![-\s]*limits)|scrapped|dropped|removed)\b"
    r"|no longer appl(?:y|ies)|no longer stands?|(?:is|are) off the table"
    r"|(?:doesn'?t|does not|don'?t|do not) apply)"
)

#: "Robot 11 mustn't either": the negated rule just stated, for more ids.
_NOT_EITHER = (
    r"(?:mustn't|must not|can't|cannot|may not|shouldn't|should not|(?:is|are)(?:n't| not) allowed"
    r")(?:\s+(?:to\s+)?(?:go|enter|visit|use))?(?:\s+(?:there|it|in|in there))?\s+either"
)
#: "Robot 5 too.", "Add depot 2 to that.": more ids for the rule just stated.
WIDEN = re.compile(
    rf"\b(?:{_NOT_EITHER}|too|as well|also|plus|add|added|include|included|likewise|ditto"
    r"|same (?:rule|here|again)|(?:the )?same (?:goes |applies )?for"
    r"|(?:the )?same applies to|extend (?:that|this|it|the rule|the ban) to"
    r"|apply (?:that|this|it|the same)(?: rule| ban)? to"
    r"|(?:that|this|it) (?:goes|applies) for|(?:that|this|it) applies to|nor|neither)\b"
)

WIDEN_WORDS = re.compile(
    rf"\b(?:{_NOT_EITHER}|too|as well|add|added|include|included|(?:to|in) (?:that|it|the list"
    r"|this|them)|plus|is|are|please|also|likewise|ditto|same|rule|here|again|for|applies|goes|that"
    r"|this|it|to|nor|neither|can|may|must|should|does|will|shall|oh|extend|apply|the)\b"
)

REVERSE = re.compile(
    r"\b(?:backwards?|(?:the )?other way (?:round|around)|(?:the )?wrong way (?:round|around)"
    r"|(?:the )?(?:other|wrong) way(?=\s*[:;,-])"
    r"|(?:flip|reverse|swap|switch|invert) the (?:ordering|order|sequence|precedence)"
    r"(?: rule| one)?"
    r"|the (?:opposite|reverse)|reversed|swap(?:ped)? (?:them|those|it|that|the two|the order)"
    r"|flip(?:ped)? (?:them|those|it|that|the order)|mixed (?:them|those|it|that) up"
    r"|switch(?:ed)? (?:them|those|it|that|the two|the order)(?: (?:round|around))?"
    r"|inverted|(?:reverse|flip|invert) the (?:first|second|last|previous)"
    r" (?:one|rule|order(?:ing)?)"
    r"|^(?:it'?s\s+)?(?:the\s+)?opposite(?=[\s,.!]*(?:actually|then|please|sorry)?[\s.!]*$)"
    r"|reverse (?:that|it|this|those|them"
    r"|the order(?:ing)?|the chain|the sequence))\b"
)

ALL = re.compile(
    r"(?<!after )(?<!at )\b(?:all|everything|every|both|each|(?:my|the|those|these) (?:notes"
    r"|rules|bans|instructions|restrictions|orderings|robots(?!\s*#?\d))"
    r"|the (?:two|three|four) (?:(?:ordering|order|depot|task|safety|robot|sequence|precedence)"
    r"\s+)?(?:rules|bans|orderings|ones|restrictions))\b"
)

#: "the last rule", "the first one" of a statement that joins several rules: only that one.
PART = re.compile(
    r"\bthe (first|last|middle)(?: (?:rule|one|ban|instruction|bit|part|order(?:ing)?)\b"
    r"|(?=[\s.!]*$))"
)

#: "Change robot 3 to robot 4", "swap depot 1 for depot 2": old ids, then new ones.
CHANGE = re.compile(
    r"^(?:please\s+)?(?:change|switch|swap|replace|turn|make)\s+(?P<old>.+?)\s+(?:to|with|for|into|by)"
    r"\s+(?P<new>.+?)[\s.!]*$"
)

#: A correction that is only an ordering word ("sorry, I mean before"): the order turned round.
ORDER_ONLY = re.compile(
    r"^(?:before|after|the other way|first|second)(?:\s+(?:it|that|them|those))?[\s.!]*$"
)

FIRST = re.compile(
    r"\bfirst (?:rule|one|note|instruction|line|ban|order(?:ing)?|precedence|chain|item|point"
    r"|sentence|statement"
    r"|bullet)\b|\bthe first(?=[\s.!]*$)"
)

BAN = re.compile(
    r"\b(?:ban|banned|bans|restriction|prohibition|exclusion|keep-?out|no-?go"
    r"|avoid\w*|block|lock-?out|robots(?!\s*#?\d)|go anywhere)\b"
)

ORDERING = re.compile(
    r"\b(?:order(?:ing)?s?(?!\s*#?\d)|sequences?|precedences?|chains?|prerequisites?"
    r"|dependency|dependencies|before|after(?!\s+all))\b"
)

PLACE_WORD = {
    "depot": re.compile(r"\b(?:depots?|warehouses?|bases?|hubs?)\b(?!\s*#?\d)"),
    "task": re.compile(r"\b(?:tasks?|jobs?|deliver(?:y|ies))\b(?!\s*#?\d)"),
}

#: "X, not Y", "X instead of Y", "not Y but X": the ids after the word are the old ones.
OLD_WORD = re.compile(r"\b(?:not|instead of|rather than|in place of)\b")

#: "not robot 4", "except robot 4", "leave robot 4 out": ids taken out of the target.
NARROW = re.compile(
    r"^(?:but\s+)?(?:not|except(?: for)?|other than|apart from|aside from|without|minus|excluding"
    r"|leave out|leave|drop|remove|cross out|cross off"
    r"|take out|take|exclude|strike)\b"
)

#: A withdrawal of a correction, not of a rule ("forget the change", "undo that").
UNDO = re.compile(
    r"^(?:(?:please\s+)?(?:forget|scratch|scrap|ignore|undo|disregard|cancel|revert|drop"
    r"|never ?mind"
    r"|scrap)\s+(?:the|that|my|this)\s+(?:last\s+)?(?:change|correction|edit|fix)"
    r"|revert (?:that|it)|go back to (?:the original|what i had"
    r"|what i said|the first version))[\s.!]*$"
)

#: "depot 3 was right (after all)": the ids as first written, the correction after them undone.
WAS_RIGHT = re.compile(
    r"^(?P<ids>.+?)\s+(?:was|is)\s+(?:right|correct)(?:\s+(?:after all|all along|originally"
    r"|the first time|before))?[\s.!]*$"
)

#: An exception word that opens a correction ("sorry, except robot 3").
EXCEPT_LEAD = re.compile(r"^(?:but\s+)?(?:except(?:\s+for)?|other than|apart from|excluding)\b")

#: "Correction on the first rule: add robot 8": which rule, before what the correction says.
ABOUT_RULE = re.compile(
    r"(?:(?:on|to|for|about|of)\s+(?:the\s+|my\s+)?(?:first|second|third|last|previous|earlier)"
    r"\s+(?:rule|one|item|line|note|message|instruction|sentence|ban|order)\s*[:,-]?\s*)?"
)

#: "Robot 5 is exempt": the ids leave the rule they were named in.
EXEMPT = re.compile(
    r"\b(?:is|are)\s+(?:exempt(?:ed)?|excluded|excused|spared|an exception|exceptions"
    r"|not included|left out|not affected|not part of (?:that|this|it))\b"
    r"|\b(?:is|are)\s+(?:actually\s+|also\s+)?(?:fine|ok|okay|alright|all right|allowed|permitted)"
    r"(?=[\s,.!]*(?:though|tho|actually|after all"
    r"|(?:ignore|scratch|scrap|forget|drop) (?:that|this|it)|leave (?:it|him|her|them) out|$))"
    r"|\b(?:doesn'?t|does not|don'?t|do not|needn'?t|no longer|not)\s+(?:needs?|has|have)\s+to"
    r"(?:\s+(?:avoid it|do that|either|after all))?(?=[\s,.!]*$)"
    r"|\b(?:doesn'?t|does not|don'?t|do not)(?=[\s,.!]*(?:actually|though|after all)?[\s.!]*$)"
    r"|\b(?:can|may)\s+(?:go|enter|use|visit|access)\s+(?:there|it|in there|that (?:one|depot"
    r"|place|task))(?=[\s,.!]*(?:though|tho|actually|after all|$))"
)

#: The verbs of a rule: a statement with one states a rule, not only a correction of ids.
RULE_VERB = re.compile(
    r"\b(?:must|never|avoid\w*|keep\w*|stay\w*|ban|banned|barred|forbidden|before|after|precedes?"
    r"|depends?|requires?|needs?|not (?:allowed|permitted)|prohibited|off[- ]limits|cannot"
    r"|follows?|waits?|enter\w*|visit\w*|go(?:es)?|use)\b|n't\b|->|\u2192"
)

#: Where a correction's own words name the rule it corrects ("the first rule is for robot 10,
#: not robot 9"): words that say which, not a rule.
WHICH_RULE = re.compile(
    r"\b(?:the (?:first|second|last|previous|earlier|other) (?:rule|one|ban|order(?:ing)?)|that"
    r"|it|this|the rule|the ban)\s+(?:is|was|should be|was meant|is meant)\s+(?:for|about|on)?\b"
    r"|\b(?:that|it)'s\s+(?:for|about|on)\b"
)

#: Words after a narrowing that say nothing more ("drop robot 2 from that", "not robot 1
#: though", "except robot 4, forgot to say").
NARROW_TAIL = re.compile(
    r"\b(?:from|off|out of)\s+(?:that|it|this|them|there|the)(?:\s+(?:list|rule|ban|chain"
    r"|sequence|order(?:ing)?|(?:last|first"
    r"|second|previous|earlier) (?:one|rule|ban)|above|order|one))?\b"
    r"|\b(?:out|off|though|tho|either|after all|forgot to (?:say|mention)"
    r"|i forgot|sorry|please|as well|actually|by the way|btw|for the record|to be clear|again"
    r"|leave (?:it|him|her|them) out"
    r"|(?:ignore|scratch|scrap|forget|drop) (?:that|this|it)(?: one| rule| part)?"
    r"|(?:on|for|from) (?:the|that|this) (?:\w+ )?(?:rule|ban|one|list))\b"
)

#: "just task 2", "only robots 1 and 2": the new ids stand for all of the old ones of their kind.
ONLY = re.compile(r"\b(?:just|only|solely)\b")

#: "instead" at the end of a restated rule ("robot 1 must avoid depot 3 instead").
#: An apology before a whole rule: the rule it stands for replaces the one just stated ("Sorry,
#: task 10 before 12"), unlike "actually", which adds one.
SORRY = re.compile(r"(?:sorry|apologies|my bad|my mistake|oops|typo)\b")

INSTEAD = re.compile(r"\binstead\b(?!\s+of)")

#: More ids after a correction word ("actually also robot 8", "sorry, robot 5 too").
ALSO = re.compile(r"\b(?:also|too|as well|add|plus|include|either)\b")

#: A relation word before the new ids ("no wait, after task 2", "sorry, before task 7").
RELATION = re.compile(
    r"^(?:it'?s\s+|it\s+is\s+|that'?s\s+)?(?:after|before|ahead of|prior to|following|from"
    r"|into|in|out of|away from|to|for|on)\s+"
)

#: The number of an item of a list, as a cancel names it ("delete rule 2", "scratch item 3").
ITEM = re.compile(r"\b(?:rule|item|point|line|number|no\.|#)\s*#?(\d+)\b")

#: "delete rules 1 and 3", "items 2, 4": several items of a list.
ITEMS = re.compile(
    r"\b(?:rules|items|points|lines|numbers|nos\.)\s*#?(\d+)((?:\s*(?:,|and|&)\s*#?\d+)+)\b"
)

#: "the last two rules", "the first 2 ones": that many rule statements from one end.
COUNTED = re.compile(
    r"\bthe (?P<end>last|first|previous) (?P<n>two|three|four|2|3|4)(?: (?:rules|ones|items|bans"
    r"|instructions|notes|lines|orderings)\b|(?=[\s.!]*$))"
)

COUNTS = {"two": 2, "three": 3, "four": 4, "2": 2, "3": 3, "4": 4}

ORDINALS = {"second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6}

ORDINAL = re.compile(
    r"\b(second|third|fourth|fifth|sixth) (?:rule|one|note|instruction|line|ban|item|point|part"
    r"|sentence|statement"
    r"|bit|half)\b|\bthe (second|third|fourth|fifth|sixth)(?=[\s.!]*$)"
)

FILLER = re.compile(
    r"\b(?:and|or|the|too|also|as well|please|pls|instead|just|only|i mean|i meant|that is|then"
    r"|sorry|oops|my bad|my mistake|apologies|actually|though|tho|thanks|thx|typo|now|i think"
    r"|i guess|i believe|obviously|of course|ofc|clearly|duh|lol|haha|cheers|for now"
    r"|for the time being"
    r"|for (?:both|all|each|every one|everyone|them)(?: of them)?|it'?s|it is|that'?s"
    r"|after all(?=[\s.!]*$))\b"
    r"|[\s,.;:!?()'\"-]"
)

#: Words that name the rule a correction is for ("also robot 5 for the depot rule", "not robot
#: 4 on that ban"): no ids of their own.
DESCRIPTION = re.compile(
    r"\b(?:for|to|on|in|of|from)\s+(?:the|that|this|my)\s+(?:(?:depot|task|safety|ordering|order"
    r"|precedence|first|second|third|last|previous|earlier|other|same)\s+)*(?:rule|ban|one|bans"
    r"|rules|restriction|list|order(?:ing)?|chain|sequence|instruction|note)\b"
)

#: "it was meant for robot 9", "that one should have been for depot 2": the ids the rule just
#: stated was for.
MEANT_FOR = re.compile(
    r"^(?:(?:ignore|scratch|scrap|forget|disregard)(?: (?:that|this|it))?\s*[,;:-]?\s*)?"
    r"(?:it|that|this)(?:\s+(?:one|rule|ban|last one))?\s+(?:was|is|should be|should have been)"
    r"\s+(?:(?:meant|supposed to be|intended|actually|really)\s+)*(?:for|about)\s+(?P<new>.+)$"
)

#: "in both", "everywhere": a replace in every rule that names the old ids.
EVERYWHERE = re.compile(
    r"\s+(?:in|for|on|across)\s+(?:both|all|every|each)(?:\s+(?:of them|of the rules|rules?"
    r"|ones?|places?))?\b|\s+everywhere\b|\s+throughout\b"
)

#: "robot 4 -> robot 7": old ids, then new ones.
ARROW = re.compile(r"^(?P<old>.+?)\s*(?:->|\u2192|=>)\s*(?P<new>.+?)[\s.!]*$")

#: "the ban on robot 3 (should be on depot 2)": the words that name a rule by its ids.
RULE_ABOUT = re.compile(
    r"^\s*(?:the|that|my)\s+(?:ban|rule|restriction|order(?:ing)?|one|instruction)\s+"
    r"(?:on|for|about|of|regarding)\s+"
)

#: "Robot 10, same rule as robot 11": more ids for the rule that names the others.
SAME_AS = re.compile(
    r"^(?P<new>.+?)\s*[,:;-]?\s*(?:gets\s+|has\s+|follows\s+)?(?:the\s+)?same\s+(?:rule|ban"
    r"|restriction|thing|deal|order(?:ing)?)?\s*as\s+(?P<ref>.+?)[\s.!]*$"
)

#: "robot 4 should be robot 5": the first ids, then the ones in their place.
SHOULD_BE = re.compile(
    r"^(?P<old>.+?)\s+(?:should|ought to|needs to|has to)\s+(?:be|have been|read|say)\s+"
    r"(?P<new>.+?)[\s.!]*$"
)

#: Which rule a correction is for ("correction on the first rule: ...", "rule 1: make that
#: robot 5", "in the second rule, ..."): its number, or -1 for the last.
RULE_REF = re.compile(
    r"(?:\b(?:on|to|for|of|in|about|re|regarding)\s+)?\b(?:(?:the|my)\s+(?P<ord>first|second|third"
    r"|fourth|fifth|last|previous)(?:\s+(?:rule|one|item|line|ban|note|instruction|order(?:ing)?)"
    r"|(?=[\s.!]*$)|(?=\s*:))"
    r"|(?:rule|item|point|line)\s*#?(?P<n>\d{1,2}))\b\s*[:,-]?\s*"
)

PLACES_IN_LIST = {"first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5}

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

#: The words of a widening that also state an order of tasks ("the same goes for task 6").
SAME_WIDEN = re.compile(r"\bsame\b|\bextend\b|\bapply\b")

#: An apology at the end of a correction ("depot 2, sorry").
TRAILING_APOLOGY = re.compile(r"[\s,;-]*(?:sorry|my bad|my mistake|oops|apologies|typo)[\s.!]*$")

#: "actually" after ids ("only task 3, actually"): a correction word as if written first.
TRAILING_WEAK = re.compile(
    r"[\s,;-]*(?:actually|i mean|i meant|rather|(?:is|was) (?:the (?:right |correct )?one"
    r"|what i meant|the one i meant)|i meant)[\s.!]*$"
)

#: "it's task 41 for robot 15", "for robot 15 make it task 41": new ids, and the ids that name
#: the rule they go in.
FOR_IDS = re.compile(
    r"^(?:and\s+|but\s+|also\s+)?(?:(?:it'?s|it is|make (?:it|that)|should be|that'?s)\s+"
    r"(?P<new>.+?)\s+for\s+(?P<about>.+?)|for\s+(?P<about2>.+?)\s*,?\s+(?:it'?s|it is|make it"
    r"|make that|use|read)\s+(?P<new2>.+?))[\s.!]*$"
)

#: "for depot 1 read depot 2", "for 6 read 8", "read depot 2 for depot 1", "s/depot 1/depot
#: 2/": the old ids, then the new.
FOR_READ = re.compile(r"^for\s+(?P<old>.+?),?\s+read\s+(?P<new>.+?)[\s.!]*$")
READ_FOR = re.compile(
    r"^read\s+(?P<new>.+?)\s+(?:for|instead of|in place of)\s+(?P<old>.+?)[\s.!]*$"
)
SED = re.compile(r"^s/(?P<old>[^/]+)/(?P<new>[^/]+)/?g?[\s.!]*$")

#: "I was wrong about robot 2", "..., it's robot 3": the ids taken back, maybe the new ones.
WRONG_ABOUT = re.compile(
    r"^i (?:was|am|got it) wrong (?:about|on|with) (?P<old>[^,;:]+?)(?:\s*[,;:-]+\s*(?P<rest>.*?))?"
    r"[\s.!]*$"
)

#: "it's robot 4 that must avoid it": the ids the rule is for, then the rule again.
IT_IS_THAT = re.compile(
    r"(?:it'?s|it is|it was)\s+(?P<ids>[^,;:]+?)\s+(?:that|who|which)\s+(?:\w+\s*){1,8}[.!]*$"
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

#: "rules 1 and 3 are wrong, drop them": the rules named by number withdrawn.
RULES_WRONG = re.compile(
    r"^(?:the\s+)?(?:rules?|items?|points?|lines?|#)\s*#?\d{1,2}(?:\s*(?:,|and|&)\s*#?\d{1,2})*\s+"
    r"(?:is|are|was|were)\s+(?:wrong|incorrect|a mistake|mistakes|not right|void|obsolete"
    r"|outdated|cancell?ed|withdrawn)(?:\s*[,;:-]?\s*(?:(?:so|please|just)\s+)?(?:drop|delete"
    r"|remove|ignore|scrap|scratch|forget|cancel|skip)\s+(?:it|them|those|both))?[\s.!]*$"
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
    r"(?:(?:it'?s|it is|it should be|should be|make it|use|i meant|it was|for)\s+)?"
    r"(?P<new>.+?)[\s.!]*$"
)

#: "except 2", "not 5 and 6": bare numbers taken out of the rule before.
BARE_NARROW = re.compile(
    r"^(?:but\s+)?(?:not|except(?: for)?|without|minus|excluding|remove|drop|take out|leave out"
    r"|scratch|strike|cross out|cross off|delete)\s+"
    r"(?P<ids>#?\d{1,3}(?:\s*(?:,|and)\s*#?\d{1,3})*)(?:\s+(?:though|tho|actually|please))?[\s.!)]*$"
)

#: "2 is exempt", "5 and 6 are fine": bare numbers that leave the rule before.
BARE_EXEMPT = re.compile(
    r"^(?P<ids>#?\d{1,3}(?:\s*(?:,|and)\s*#?\d{1,3})*)\s+(?:is|are)\s+(?:exempt(?:ed)?|excluded"
    r"|not included|fine|ok|okay)(?:\s+(?:though|tho|actually|too))?[\s.!)]*$"
)

#: Words with which a writer stops to correct themself ("wait", "hang on", "oops").
SELF_INTERRUPT = re.compile(r"\b(?:wait|hang on|hold on|oops|whoops|hmm+|ugh|er+m*|um+)\b")

INSTEAD_LEAD = re.compile(
    r"^(?:instead of|rather than|in place of)\s+(?P<old>[^,]+),\s*(?P<new>.+)$"
)

#: "..., not robot 9", "... and not depot 3": "not" right before ids.
NOT_IDS = re.compile(
    r"(?:,\s*|\s+)(?:and\s+)?(?:not|rather than|instead of)\s+(?=(?:the\s+)?(?:robots?|bots?|units?"
    r"|tasks?|jobs?|depots?"
    r"|nodes?|deliver|warehouses?|bases?|hubs?|[rtd]-?\d))"
)


def only_ids(text: str) -> bool:
    """Whether ``text`` says nothing beyond its mentions ("depot 3", "robots 4 and 5 too") and
    words that name the rule it corrects ("for the depot rule")."""
    rest = DESCRIPTION.sub(" ", text)
    for m in reversed(mentions(text)):
        rest = rest[: m.start] + " " + rest[m.end :]
    return not FILLER.sub("", rest).strip()
