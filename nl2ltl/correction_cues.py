"""The words that mark a statement as a correction or a withdrawal, and say which kind it is,
which :func:`nl2ltl.corrections.parse_directive` reads (lower-cased text, straight quotes).

Each pattern names one cue: the interjections before a correction ("oh", "wait", "on second
thought"), strong and weak correction words ("no, ...", "make that ...", "sorry, ..."), the
words of a withdrawal, a widening, a narrowing and a reversal, and the filler that says nothing
more. The words that say which rule a correction is for ("the first rule", "rule 2") are in
:mod:`nl2ltl.which_rule_cues`; the phrasings of old ids and new ones ("change robot 3 to robot
4", "make it 13") in :mod:`nl2ltl.replacement_cues`.
"""

from __future__ import annotations

import re

from nl2ltl.edits import NO_ENTRY
from nl2ltl.mentions import mentions
from nl2ltl.which_rule_cues import DESCRIPTION

__all__ = [
    "ALSO",
    "BOTH",
    "CANCEL_PASSIVE",
    "CANCEL_STRONG",
    "CANCEL_THAT",
    "CANCEL_WEAK",
    "EXCEPT_LEAD",
    "EXEMPT",
    "FILLER",
    "IDS_ONLY",
    "INSTEAD",
    "INSTEAD_LEAD",
    "INTERJECTION",
    "NARROW",
    "NARROW_TAIL",
    "ONLY",
    "ONLY_MATTERS",
    "ONLY_ONE",
    "ORDER_ONLY",
    "PERMITS",
    "RELATION",
    "REVERSE",
    "RULE_VERB",
    "SAME_AS",
    "SAME_WIDEN",
    "SELF_INTERRUPT",
    "SORRY",
    "STRONG",
    "TRAILING_APOLOGY",
    "TRAILING_WEAK",
    "UNDO",
    "WAS_RIGHT",
    "WEAK",
    "WIDEN",
    "WIDEN_WORDS",
    "only_ids",
]

INTERJECTION = re.compile(
    r"^(?:[-\u2013\u2014\u2022\u00b7*\s,.(>^:]|\[[^\]]{0,20}\]|\d{1,2}:\d{2}\b|[a-z]+ here(?=,)"
    r"|(?:on )?(?:second|further) thoughts?\s*:"
    r"|(?:oh+|oops|whoops|hmm+|ah+|e+h+|er+m*|uh+|um+|wait|hang on|hold on|and|but|ok|okay|also"
    r"|then"
    r"|i think|i guess|i believe|well|p\.?s\.?(?=\s|:)"
    r"|so|ugh|on (?:second|further) thoughts?|second thoughts?(?=\s*[,-])|on reflection"
    r"|update(?=\s*[\u2013\u2014-])|(?:later\s+)?amendment(?=\s*:)"
    r"|re\s+the\s+(?:first|second|third|last)\s+(?:thing|point|bit)(?=\s*[:,])"
    r"|(?:widen|narrow|extend|tighten|loosen)\s+(?:that|it|this)(?:\s+(?:a\s+bit|a\s+little|up))?(?=\s*[:,;-])"
    r"|(?:one|a|small|quick|last)\s+(?:change|edit|fix|correction|amendment|tweak|update)"
    r"(?=\s*[:,\u2013\u2014-]|\s+(?:to|on|for)\s+the\b|\s+(?:add|drop|remove|make|change|swap"
    r"|delete)\b)"
    r"|come to think of it|thinking about it|thinking (?:again|it over)|on (?:a )?second look"
    r"|looking (?:at it )?again|ignore me(?=\s*[,:;-])"
    r"|having thought about it|after (?:some|more|further) thought|having slept on it"
    r"|(?:in|on|for|about|re|regarding) (?:the|my) (?:first|second|third"
    r"|last|previous|earlier) (?:rule|one|item|line|note|ban)(?: (?:above|before))?"
    r"|(?:in|on|for|about|re|regarding) the (?:depot|task|ordering|order|sequence|precedence|safety"
    r"|robot)(?: (?:rule|ban|one|restriction))?(?=\s*[,:]))\b)*"
)

#: Words that correct what was just said, with ids after them ("no, depot 3").
STRONG = re.compile(
    r"(?:no(?:\s+no)*(?=\s*[,!.:;-]|\s+(?:wait|hang on|hold on)\b"
    r"|\s+(?:(?:depots?|tasks?|jobs?|nodes?)\s*#?|[td]-?)\d+"
    r"[\s.!]*$)|nope"
    r"|correction|(?:edit|amend)(?=\s*[:,\u2013\u2014-])|(?:i )?meant to (?:say|write|type)"
    r"|i mean|i meant|meant"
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
    r"|should (?:be|have been|read|say)|or rather|rather"
    r"|(?:let me|i'?ll|i will|allow me to|i need to|i have to) correct (?:that|this|myself)"
    r"|correcting (?:that|this|myself)"
    r"|(?:(?:small|quick|minor|tiny|one|another) )?fix(?: that)?|i got (?:that|it|this) wrong"
    r"|i was thinking (?:of|about)|i had (?:the wrong \w+|\w+ \d+) in mind"
    r"|i (?:got|had|have) (?:the|those|these|my) (?:\w+ )?(?:wrong|mixed up|muddled|switched"
    r"|swapped"
    r"|confused)|change of plans?|(?:i )?(?:mixed|muddled) up (?:the|my) \w+(?=\s*[:;,-])"
    r"|not (?:all|every one|each) of (?:them|those|these)(?=\s*[:;,-])"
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

#: "Let me", "I'll" before a withdrawal ("let me walk back the first rule", "I'll drop the robot 9
#: one").
_I_WILL = r"(?:(?:let me|let'?s|i'?ll|i will|i'?m going to|we'?ll|i want to|i'?d like to)\s+)?"
CANCEL_STRONG = re.compile(
    rf"{_I_WILL}(?:please\s+)?(?:scratch|scrap|scrub|strike|forget|disregard|never ?mind|nvm|undo"
    r"|retract(?:ing)?"
    r"|withdraw(?:ing)?"
    r"|don'?t (?:worry|bother)"
    r" about|let'?s not (?:bother|worry)(?: (?:with|about))?|(?:don'?t|no need to) bother with"
    r"|take (?:that|it|this|the (?:first|second|third|last|other) (?:part|one|rule|bit|half))"
    r" back|take back|i take back|i take (?:that|it|this) back|ignore what i said"
    r"|(?:that'?s|that is|that was)"
    r" (?:wrong|incorrect|a mistake|not right)(?![\s,:;-]+(?:(?:it'?s|it is)\s+)?(?:robots?"
    r"|bots?|units?|tasks?|depots?|#?\d))"
    r"|ignore(?=[\s.!]*$|\s*[,;-]\s*(?:my\s+(?:mistake|bad|error)|sorry|oops|wrong \w+)[\s.!]*$)"
    r"|i (?:retract|withdraw|cancel)|i(?:'ve| have)? changed my mind"
    r"|(?:i|we) (?:don'?t|do not) need (?:that|this|it)(?: one| rule)?"
    r"(?= after all| any ?more|[\s.!]*$)"
    r"|cancel(?=[\s.!]*$)|belay|rescind|revoke|pretend i never said|no longer needed"
    r"|leave (?:out )?the whole (?:thing|rule|ban|lot)"
    r"|none of (?:them|those)(?:,?\s*(?:actually|then|after all))?(?=\s*[.;!]|\s*$)"
    r"|(?:they|it|he|she) (?:can|may|are allowed to|is allowed to) (?:both |all )?(?:go|enter"
    r"|use|visit)(?: in)? (?:there|it)(?=[\s.!]*$|\s*,|\s+(?:after all|again|now)\b)"
    r"|wrong (?:chat|channel|thread|group|site|window|team|room|person|recipient)"
    r"|(?:let'?s )?start (?:over|again|afresh|from scratch)|reset(?=[\s.!:]*$)|clean slate"
    r"|not needed(?: any ?more| after all)?(?=[\s.!]*$)"
    r"|let'?s (?:drop|forget|scrap|skip|cancel|remove|lose)"
    r"|let (?:it|him|her|them|(?:the |that )?(?:robot|bot|unit)s?(?: #?\d+)?) (?:go|roam|drive|run)"
    r" (?:anywhere|wherever|everywhere|freely))\b(?!\s+about\s+\w+ing\b)"
)

CANCEL_WEAK = re.compile(
    rf"{_I_WILL}(?:please\s+)?(?:delete|remove|drop|ignore|cancel|void|skip"
    r"|don'?t (?:worry|bother) about"
    r"|no need for|lift|get rid of|lose|bin|kill|nix|axe|x|trash|toss|dump|walk back|take out"
    r"|pull)\s+"
    r"(?=(?:robots?|bots?|units?|tasks?|depots?)\s*#?\d+'s\b"
    r"|(?:that|this|it|those|these|the|my|what|everything|all|both|last"
    r"|previous|above|earlier|rules?|items?|points?|lines?|numbers?|no\.|#)\b)"
)

#: What a passive withdrawal says is withdrawn: "that rule", "rule 2", "both of those", "the ban
#: on robot 3", "everything about task 5".
_WITHDRAWN = (
    r"\b(?:(?:that|this) (?:rule|ban|one|instruction|restriction|order(?:ing)?)|that|this|it"
    r"|(?:rule|item|line)\s*#?\d{1,2}"
    r"|both(?: of (?:those|them|these))?|all of (?:those|them|these)|those|these"
    r"|everything(?:\s+(?:about|on|for|regarding|concerning)\s+[\w\s]{1,30}?)?"
    r"|(?:the|my|our|an?|earlier|previous|yesterday'?s?) [\w\s-]{0,40}?(?:rule|ban|one|note"
    r"|instruction|restriction|order"
    r"|ordering|sequence|constraint|line|request|message|sentence|point|item|thing|bit|part)s?"
    r"(?:\s+(?:i|we)\s+(?:sent|wrote|gave|posted|mentioned|made|added))?"
    r"(?:\s+(?:about|on|for|of|regarding|concerning)\s+[\w\s]{1,30}?)?)"
)

CANCEL_PASSIVE = re.compile(
    _WITHDRAWN + r"(?:'s|\s+(?:is|are|was|were|has been|have been))\s+(?:(?:all|now)\s+)?"
    r"(?:cancel+ed|void|withdrawn|off(?![-\s]*limits)|scrapped|dropped|removed)\b"
    r"|\b(?:that|this|it)(?:\s+(?:rule|ban|one|restriction|instruction))?(?:'s|\s+(?:is|was"
    r"|has been))\s+(?:now\s+)?(?:lifted|revoked|rescinded|no longer in (?:force|effect))\b"
    r"|" + _WITHDRAWN + r"\s+(?:(?:was|were)\s+(?:(?:sent|written|added|posted|typed|made"
    r"|included)\s+)?(?:by mistake|in error|a mistake|an error|a typo|mistakes)\b"
    r"(?![\s,:;-]+(?:(?:it'?s|it is|(?:it\s+)?should(?:\s+have)?\s+(?:be(?:en)?|read|say|said)"
    r"|i\s+meant|make\s+it|use)\s+)?(?:robots?|bots?|units?|tasks?|depots?|#?\d))"
    r"|no longer appl(?:y|ies)|no longer stands?|(?:is|are) off the table"
    r"|(?:doesn'?t|does not|don'?t|do not) apply"
    r"|(?:was|is|were|are)\s+(?:just\s+)?(?:a joke|joking|kidding|not serious|a test|testing)\b"
    r"|(?:is|was|are|were)\s+wrong(?:\s*[,;-]?\s*(?:so\s+|please\s+|just\s+)*(?:delete|drop|remove"
    r"|ignore|scrap|scratch|cancel|bin)(?:\s+(?:it|that|them|this))?)?(?=[\s.!]*$))"
    r"|^\W*(?:the\s+)?(?:previous|last|above|earlier)\s+(?:message|rule|note|one|instruction|line)s?"
    r"\s+(?:void|cancel+ed|withdrawn|scrapped|invalid)\b"
    r"|\b(?:neither|none)(?: of (?:those|them|these|the above|the two|my rules))?\s+"
    r"(?:(?:still|now)\s+)?(?:appl(?:y|ies)|stands?|holds?|counts?)\b"
    r"|\b(?:(?:that|this|the) [\w\s#-]{0,40}?(?:rule|ban|line|one|bit|part|note|instruction"
    r"|item|point|restriction)|that|this)\s+(?:can|could|may|should)\s+(?:go|be (?:dropped"
    r"|deleted|removed|scrapped|binned|ignored))(?=[\s.!]*$)"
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
    r"|this|it|to|nor|neither|can|may|must|should|does|will|shall|oh|extend|apply|the|let'?s"
    r"|let us)\b"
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
    r"|the order(?:ing)?|the chain|the sequence)|(?:reverse|flip|swap) (?:both|all)(?: of)?"
    r"(?: (?:those|them|these))?)\b"
)

#: A correction that is only an ordering word ("sorry, I mean before"): the order turned round.
ORDER_ONLY = re.compile(
    r"^(?:before|after|the other way|first|second)(?:\s+(?:it|that|them|those))?[\s.!]*$"
)

#: "not robot 4", "except robot 4", "leave robot 4 out": ids taken out of the target.
NARROW = re.compile(
    r"^(?:but\s+)?(?:not|except(?: for)?|other than|apart from|aside from|without|minus|excluding"
    r"|leave out|leave|drop|remove|cross out|cross off"
    r"|take out|take|exclude|strike)\b"
)

#: A withdrawal of a correction, not of a rule ("forget the change", "undo that").
UNDO = re.compile(
    r"^(?:(?:please\s+)?(?:forget|scratch|scrap|scrub|ignore|undo|disregard|cancel|revert|drop"
    r"|never ?mind"
    r"|scrap)\s+(?:the|that|my|this)\s+(?:last\s+)?(?:change|correction|edit|fix)"
    r"|revert (?:that|it)|go back to (?:the original|what i had"
    r"|what i said|the first version))[\s.!]*$"
)

#: "depot 3 was right (after all)": the ids as first written, the correction after them undone.
WAS_RIGHT = re.compile(
    r"^(?P<ids>.+?)\s+(?:was|is)\s+(?:right|correct)(?:\s+(?:after all|all along|originally"
    r"|the first time|before))?[\s.!]*$"
    r"|^(?:it|that)(?:'s|\s+is|\s+was)\s+(?P<ids2>(?:robots?|tasks?|depots?)\s*#?\d+(?:\s*(?:,|and)\s*"
    r"#?\d+)*)\s+(?:after all|all along|as before|as first said)[\s.!]*$"
)

#: An exception word that opens a correction ("sorry, except robot 3").
EXCEPT_LEAD = re.compile(r"^(?:but\s+)?(?:except(?:\s+for)?|other than|apart from|excluding)\b")

#: "Robot 5 is exempt": the ids leave the rule they were named in.
EXEMPT = re.compile(
    r"\b(?:is|are)\s+(?:exempt(?:ed)?|excluded|excused|spared|an exception|exceptions"
    r"|not included|left out|not affected|not part of (?:that|this|it))\b"
    r"|\b(?:can|could|should|may)\s+be\s+(?:dropped|removed|taken out|left out|taken off)"
    r"(?:\s*(?:from|off|out of|of)\s+(?:that|it|this|the list|them))?(?=[\s,.!]*$)"
    r"|\b(?:is|are)\s+(?:actually\s+|also\s+)?(?:fine|ok|okay|alright|all right|allowed|permitted)"
    r"(?=[\s,.!]*(?:though|tho|actually|after all"
    r"|(?:ignore|scratch|scrap|forget|drop) (?:that|this|it)|leave (?:it|him|her|them) out|$))"
    r"|\b(?:doesn'?t|does not|don'?t|do not|needn'?t|no longer|not)\s+(?:needs?|has|have)\s+to"
    r"(?:\s+(?:avoid it|do that|either|after all))?(?=[\s,.!]*$)"
    r"|\b(?:doesn'?t|does not|don'?t|do not)(?=[\s,.!]*(?:actually|though|after all)?[\s.!]*$)"
    r"|\b(?:can|may)\s+(?:go|enter|use|visit|access)\s+(?:there|it|in there|that (?:one|depot"
    r"|place|task))(?=[\s,.!]*(?:though|tho|actually|after all|$))"
)

#: "then" between two tasks: the order word of a chain ("task 4 then task 7").
_THEN_ORDER = re.compile(r"\d\s*,?\s*then\s+(?:(?:tasks?|jobs?)\s*)?#?\d")


#: The verbs of a rule: a statement with one states a rule, not only a correction of ids.
RULE_VERB = re.compile(
    r"\b(?:must|never|avoid\w*|keep\w*|stay\w*|ban|banned|barred|forbidden|before|after|precedes?"
    r"|depends?|requires?|needs?|not (?:allowed|permitted)|prohibited|off[- ]limits|cannot"
    rf"|follows?|waits?|enter\w*|visit\w*|go(?:es)?|use|{NO_ENTRY}"
    r"|(?:off|out\s+of|away\s+from)(?=\s+(?:tasks?|depots?)\s*#?\d))\b"
    r"|n't\b|->|\u2192|" + _THEN_ORDER.pattern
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
    r"|(?:they|it|he|she|both)(?:'re|'s|\s+are|\s+is)\s+(?:fine|ok|okay|exempt|allowed|excused"
    r"|not affected)"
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
    r"^(?:it'?s\s+|it\s+is\s+|that'?s\s+)?(?:after|before|ahead of|prior to|following|gated on"
    r"|contingent on|dependent on|depends on|waits? (?:for|on)|from"
    r"|into|in|out of|away from|to|for|on)\s+"
)

FILLER = re.compile(
    r"\b(?:and|or|the|too|also|as well|please|pls|instead|just|only|i mean|i meant|that is|then"
    r"|sorry|oops|my bad|my mistake|apologies|actually|though|tho|thanks|thx|typo|now|i think"
    r"|i guess|i believe|obviously|of course|ofc|clearly|duh|lol|haha|cheers|for now"
    r"|for the time being"
    r"|for (?:both|all|each|every one|everyone|them)(?: of them)?|it'?s|it is|that'?s"
    r"|after all(?=[\s.!]*$)|(?:in\s+)?there(?=[\s.!]*$))\b"
    r"|[\s,.;:!?()'\"-]"
)

#: "Robot 10, same rule as robot 11": more ids for the rule that names the others.
SAME_AS = re.compile(
    r"^(?P<new>.+?)\s*[,:;-]?\s*(?:gets\s+|has\s+|follows\s+)?(?:the\s+)?same\s+(?:rule|ban"
    r"|restriction|thing|deal|order(?:ing)?)?\s*as\s+(?P<ref>.+?)[\s.!]*$"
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

#: Words with which a writer stops to correct themself ("wait", "hang on", "oops").
SELF_INTERRUPT = re.compile(r"\b(?:wait|hang on|hold on|oops|whoops|hmm+|ugh|er+m*|um+)\b")

INSTEAD_LEAD = re.compile(
    r"^(?:instead of|rather than|in place of)\s+(?P<old>[^,]+),\s*(?P<new>.+)$"
)


def only_ids(text: str) -> bool:
    """Whether ``text`` says nothing beyond its mentions ("depot 3", "robots 4 and 5 too") and
    words that name the rule it corrects ("for the depot rule")."""
    if _THEN_ORDER.search(text):
        return False  # "task 4 then task 7": an order, not ids
    rest = DESCRIPTION.sub(" ", text)
    for m in reversed(mentions(text)):
        rest = rest[: m.start] + " " + rest[m.end :]
    return not FILLER.sub("", rest).strip()


#: "make that both", "both, actually", "no wait, both of them": the ids a replace took out, back
#: beside those it put in.
BOTH = re.compile(
    r"^\W*(?:(?:oh|hmm+|wait|no|actually|ok|okay|sorry|hold on|on second thoughts?)\b[\s,.!-]*)*"
    r"(?:make (?:that|it|this)|let'?s (?:say|do|make (?:that|it))|it'?s|it should be|i meant"
    r"|i mean|should be)?\s*both(?:\s+of\s+them)?(?:\s+(?:robots|depots|tasks))?"
    r"(?:[\s,]+(?:actually|then|please|really|in fact))?[\s.!]*$"
)


#: A withdrawal of "that" before a correction of its ids ("strike that, I was thinking of robot 5").
CANCEL_THAT = re.compile(
    r"^(?:(?:please\s+)?(?:scratch|scrap|scrub|strike|forget|ignore|disregard|cancel|drop|undo)"
    r"\s+(?:that|this|it)(?:\s+one)?|(?:that'?s|that is|that was) (?:wrong|incorrect|not right"
    r"|a mistake))\s*(?:[,;:]|\s[-\u2013\u2014]+)\s*"
)

#: "only 2", "just 5": one bare id meant, for the whole list of the rule it corrects.
ONLY_ONE = re.compile(r"(?:only|just)\s+#?(\d{1,3})[\s.!]*")

#: "only task 21 matters", "just robot 3 counts": the ids meant, with a verb that adds nothing.
ONLY_MATTERS = re.compile(
    r"^(?P<lead>.*\b(?:only|just)\s+[^,;:]+?)\s+(?:matters?|counts?|appl(?:y|ies)|stands?"
    r"|is (?:needed|relevant|affected|meant))(?=[\s.!]*$)"
)

#: "2 only", "depot 2 only": ids, then "only", as "only depot 2" reads.
IDS_ONLY = re.compile(
    r"^(\W*)((?:(?:robots?|depots?|tasks?)\s*)?#?\d{1,3}(?:\s*(?:,|and|-|to|through|thru)\s*#?\d{1,3})*)"
    r"\s+only"
    r"(?=[\s.!]*$)"
)

#: The words of a permission, which a self-interruption before it does not make a restated rule.
PERMITS = re.compile(
    r"\b(?:allowed|permitted|fine|welcome|free to|(?:may|can)(?!\s*(?:not|never)\b))\b"
)
