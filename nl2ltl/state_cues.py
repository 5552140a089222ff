"""Cue words of statements that name ids but state no rule for all time, which
:func:`nl2ltl.reasons.classify` reads (lower-cased text): a rule that lasts until an event ("...
until the paint dries", "until maintenance checks it") or while a state lasts ("while the floor
is wet"), a time window or schedule ("from 15:00 to 17:00", "enter depot 2 at 14:00", "robot 1
will visit depot 3") and a hedged deadline ("ideally by 10:30"), robots said to be on a rota or
a shift, and a statement that only permits robots one place ("Robots 0 and 1 can enter depot
0.").
"""

from __future__ import annotations

import re

__all__ = [
    "DEADLINE",
    "FROM_ON",
    "LET_IN",
    "MAY_ENTER",
    "ON_DUTY",
    "TIME_WINDOW",
    "UNTIL_EVENT",
    "UNTIL_TASK_DONE",
    "WHILE_STATE",
    "at_window",
]

#: A rule that holds until an event ("... until the paint dries", "until it has been cleaned"):
#: a window, not a rule for all time. "Until further notice", "until told otherwise" and "until
#: task 8 is done" (an order) are not events of this kind.
UNTIL_EVENT = re.compile(
    r"\b(?:until|till|til)\s+(?:the|it|its|it's|this|that|those|these|our|they|we|someone"
    r"|somebody|maintenance|repairs?|cleaning|inspection)\b(?![^.;!?]*\bnotice\b)"
    r"[^.;!?\d]{0,40}?\b(?:is|are|has|have|gets?|got|dr(?:y|ies|ied)|clears?|cleared|finish(?:es)?"
    r"|finished|done|over|back|fixed|repaired|cleaned|re-?opens?|re-?opened|opens?|ends?|arrives?"
    r"|returns?|replaced|sorted|resolved|removed|mopped|inspected|checked|cools?|cooled|tested"
    r"|checks|inspects|tests|looks at|signs? (?:it )?off|approves|clears? it"
    r"|approved|installed|calibrated|ready|completed?)\b"
)
#: "Task 6 can't start until it's done" (after "task 5 is late"): an order, "it" a task.
UNTIL_TASK_DONE = re.compile(
    r"\b(?:tasks?|jobs?|t)\s*-?#?\d+[^.;!?]*?\b(?:start|begin|go ahead|run|proceed|wait)\w*\s+"
    r"(?:until|till|til)\s+(?:it|that one|that)(?:'s|\s+is|\s+has\s+been)\s+(?:done|finished"
    r"|complete|completed|over|signed off)\b"
)

#: A sentence that is only a permission of robots for one place ("Robots 0 and 1 can enter depot
#: 0."): the tagger reads it as none alone, but as a ban beside an elliptical one after it
#: ("robots 2 and 3 may not"). Joined to the next clause by a semicolon ("bot 32 can go to depot
#: 2; bot 20 cannot") it is left to the tagger, which reads that contrast as written.
#: The robots of a permission: "robot 3", "the robots 2, 4 & 5", "robots 1 to 4".
_ROBOTS = (
    r"(?:the\s+)?(?:robots?|bots?|units?)\s+#?\d+(?:\s*(?:,|and|&|or|to|through|-)\s*"
    r"(?:robot\s+)?#?\d+)*"
)
MAY_ENTER = re.compile(
    rf"^\W*{_ROBOTS}"
    r"\s+(?:can|may|is\s+allowed\s+to|are\s+allowed\s+to)\s+(?:also\s+|still\s+|once\s+again\s+"
    r"|again\s+)?(?:(?:go\s+(?:to|into|in)|enter|use|visit|access|set\s+foot\s+in)\s+(?:depots?|tasks?)"
    r"\s+#?\d+|go\s+(?:in\s+)?there|go\s+in|enter\s+it|use\s+it)"
    r"(?:\s+(?:now|again|once\s+more|once\s+again|from\s+now\s+on))?"
    r"(?:\s*,?\s*(?:but\s+)?(?:carefully|slowly|with\s+care|gently))?"
    r"(?:\s*,?\s+and\s+(?:robots?|bots?|units?)\s+#?\d+(?:\s*(?:,|and)\s*#?\d+)*"
    r"\s+(?:too|as well))?"
    r"(?:\s*[;,]\s*the\s+(?:old\s+)?(?:ban|rule|restriction)\s+(?:is\s+gone|is\s+lifted|no\s+longer"
    r"\s+applies))?"
    r"\s*[.!]\s*$"
)


#: A robot let into a place ("hmm, let robot 3 into depot 1 after all", "you can let robots 2
#: and 4 use depot 0 again"): a permission.
LET_IN = re.compile(
    r"^(?![^.;!?]*\b(?:don'?t|do not|never|not|no)\b)\W*(?:(?:[a-z]+\W+){0,3}?let\s+"
    rf"{_ROBOTS}|[^.;!?]*?\b{_ROBOTS}\b[^.;!?]*?,\s*(?:so\s+)?let\s+(?:it|him|her|them))"
    r"\s+(?:back\s+)?(?:into|in|in to|use|enter|visit"
    r"|go\s+(?:in|into|to))\s+(?:depots?|tasks?)\s*#?\d+(?:\s+(?:again|after all|now|once more))*"
    r"[\s.!]*$"
)


#: Robots said to be on a rota, a shift or a loan, or out for a repair ("robot 2 is out for a
#: tyre change", "out of service"): a state, no rule (the tagger would read their ids into the
#: next statement's ban).
ON_DUTY = re.compile(
    r"\b(?:is|are)\s+(?:now\s+|still\s+|both\s+|all\s+)?(?:on|off)\s+(?:the\s+)?(?:[a-z-]+\s+)?"
    r"(?:rota|roster|rotation|shift|duty|schedule|call|standby|break|loan|leave|charge|charger"
    r"|cycle)\b"
    r"|\b(?:is|are)\s+(?:now\s+|still\s+)?(?:out|down|away|off)\s+(?:for\s+(?:a|an|the|its|their)"
    r"\s+(?:[a-z-]+\s+)?(?:change|repair|service|inspection|check|swap|fix|update|calibration)"
    r"|of\s+(?:service|action|commission|order)|with\s+(?:a|an)\s+[a-z-]+)\b"
)


_CLOCK = (
    r"(?:\d{1,2}[:.]\d{2}(?:\s*(?:am|pm|h|hrs)\b)?|\d{1,2}\s*(?:am|pm|o'?clock)\b"
    r"|\d{3,4}\s*h(?:rs|ours)?\b|noon|midday|midnight|lunch(?:time)?|the (?:lunch |coffee )?break"
    r"|(?:the )?shift change|(?:the )?end of (?:the )?(?:shift|day)|tonight|tomorrow|dawn"
    r"|this (?:afternoon|evening)|the (?:morning|afternoon|evening|night) shift)"
)
TIME_WINDOW = re.compile(
    rf"\b(?:from|between)\s+(?:about\s+)?{_CLOCK}\s*(?:to|until|till|and|-|through)\s*{_CLOCK}"
    rf"|\b(?:until|till|til|before|after|by|starting(?: at)?|from|since|not before|no later"
    rf" than|for the rest of)\s+(?:about\s+|around\s+)?{_CLOCK}"
    rf"|\b{_CLOCK}\s*(?:-|to)\s*{_CLOCK}"
    r"|(?<!robots )(?<!tasks )(?<!depots )(?<!nodes )(?<!jobs )(?<!goes )(?<!go )(?<!comes )"
    r"(?<!come )(?<!sits )(?<!fits )(?<!runs )(?<!is )\bbetween\s+(?:[1-9]|1\d|2[0-4])\s*(?:and|-)"
    r"\s*(?:[1-9]|1\d|2[0-4])\b(?!\s*(?:robots?|tasks?|depots?|nodes?|jobs?)\b(?!\s*#?\d))"
    r"|(?<!robots )(?<!tasks )(?<!depots )(?<!nodes )(?<!jobs )(?<!robot )(?<!task )(?<!depot )"
    r"\bfrom\s+(?:[1-9]|1\d|2[0-4])\s*"
    r"(?:to|till|until|-)\s*(?:[1-9]|1\d|2[0-4])\b(?!\s*(?:robots?|tasks?|depots?|nodes?|jobs?)\b)"
    r"|\b(?:only|just)\s+(?:this (?:afternoon|evening|morning)|tonight|today|for today|for now)\b"
    r"|^\W*(?:robots?|bots?|units?)\s*#?\d+[^.;!?]*?\b(?:may|can)\s+(?:use|enter|visit|go|access)\b"
    r"[^.;!?]*\bonly\s+(?:after|once|when|while)\b"
    r"|\b(?:will|'ll)\s+(?:(?:also|then|first|later|soon)\s+)?(?:visit|go to|go into|use|enter"
    r"|charge|head to|stop at|pass through|do|handle|take|pick up|drop off|be at|be in|work on"
    r"|leave|exit|return to|arrive at|come back to)\b"
    r"|\bin\s+(?:about\s+)?(?:\d+|a few|a couple of|two|three|five|ten|fifteen|twenty|thirty)\s+"
    r"(?:min(?:ute)?s?|h(?:ou)?rs?)\b|\bin\s+(?:an|one|half an)\s+hour\b"
    rf"|\b(?:from|between)\s+\d{{1,2}}(?:[:.]\d{{2}})?\s*(?:to|until|till|and|-)\s*{_CLOCK}"
    r"|\b(?:for|during|in|over) the next (?:\d+|few|a few|couple of|a couple of|one|two|three"
    r"|four|five|six|ten|twelve|twenty|thirty|forty-five)\s*(?:min(?:ute)?s?|h(?:ou)?rs?|days?)\b"
    r"|\b(?:for|during|in|over) the (?:next|coming) (?:hour|day|shift|week|while|few (?:minutes"
    r"|hours|days))\b"
    r"|\b(?:during|over) (?:the |a |each |every )?(?:night|day|early|late|morning"
    r"|afternoon|evening|weekend|second|third|first) shifts?\b|\bat night\b"
    r"|\bduring the (?:night|day)\b|\bon weekends\b|\bat weekends\b"
    r"|\b(?:during|for the duration of|while) the (?:visit|inspection|audit|tour|demo|meeting"
    r"|delivery|drill|fire drill|stocktake|clean-?up)\b"
    r"|\bduring (?:that|this|the) (?:window|time|period|slot)\b"
    r"|\bduring (?:today|tomorrow|tonight|this (?:morning|afternoon|evening))(?:'s)?"
    r"(?:\s+(?:morning|afternoon|evening|night))?(?:'s)?\s+\w+"
    r"|\bover the (?:weekend|holidays?|break|night)\b|\bthis weekend\b"
    r"|\b(?:on|every) (?:mondays?|tuesdays?|wednesdays?|thursdays?|fridays?|saturdays?|sundays?"
    r"|weekdays|weekends|public holidays)\b|\b(?:later today|later on|next (?:week|month|monday"
    r"|tuesday|wednesday|thursday|friday|saturday|sunday))\b"
    r"|\b(?:will be \w+ing|(?:is|are) going to|the plan is for|(?:we|i) plan to|is due to)\b"
    r"|\bfor (?:an?|one|two|three|four|\d+) (?:more )?(?:hours?|minutes?|mins?)\b"
    r"|\b(?:scheduled|is booked|are booked|booked (?:for|in)|maintenance window|service window"
    r"|planned for|on the schedule|rota for (?:today|tomorrow))\b"
)
#: "from tonight on", "from now on": from the message on, for good, not a window.
FROM_ON = re.compile(
    r"\b(?:from|starting)\s+(?:now|today|tonight|this\s+(?:shift|morning|afternoon|evening))\s+"
    r"on(?:wards?)?\b"
)
#: A time of day on an id ("enter depot 2 at 14:00", "robot 7, at 14:00, ..."): the time the
#: rule holds, a window, unless it stands in a reason or a time stamp beside the rule
#: (:data:`_NOT_THE_RULES_TIME`). A time of day elsewhere in a sentence is as often the time of
#: something else ("the shift starts at 14:50", "the truck leaves at 09:00").
_AT_CLOCK = re.compile(
    r"\b(?:robots?|bots?|units?|depots?|tasks?|jobs?|nodes?|[rtd])\s*-?#?\d+\s*,?\s+at\s+"
    rf"(?:about\s+|around\s+)?{_CLOCK}"
)
#: Words before a time of day, in its clause, that make it the time of something else:
#: "because the truck leaves at 09:00", "logged at 21:10".
_NOT_THE_RULES_TIME = re.compile(
    r"\b(?:because|as|since|given that|seeing as|now that|so that|due to|logged|noted|sent|posted"
    r"|reported|recorded|updated|received|written|filed|stamped|issued)\b[^,;:()]*$"
)


def at_window(low: str) -> bool:
    """Whether ``low`` names a time of day the rule holds at ("avoid depot 2 at 14:00")."""
    return any(not _NOT_THE_RULES_TIME.search(low, 0, m.start()) for m in _AT_CLOCK.finditer(low))


#: A rule that holds while a state lasts ("... while the floor is wet", "as long as depot 2 is
#: being cleaned"): a window, not a rule for all time.
WHILE_STATE = re.compile(
    r"\b(?:(?:while|whilst|as long as|for as long as|whenever|when|unless)\s+(?:the|it|its|we)"
    r"|(?:while|whilst|as long as|for as long as|whenever|when)\s+[a-z]+\s*#?\d+)\b"
    r"[^.;!?\d]{0,30}?(?:\b(?:is|are|gets?|remains?|stays?)\b|'s|'re)\s+(?:still\s+)?"
    r"(?:being \w+ed|wet|closed|shut|blocked|busy|occupied|down|offline|full|empty|raining|snowing"
    r"|under (?:repair|maintenance|construction)|out of (?:service|order)|in use|flooded|dark|icy"
    r"|slippery|cleaned|repaired|crowded|congested)\b"
)
#: A deadline, hedged, with nothing else ("ideally by 10:30", "preferably before noon"): after
#: an order of tasks it softens the deadline only, not the order before it (a schedule of its
#: own; :mod:`nl2ltl.statements` cuts it off).
DEADLINE = re.compile(
    r"^(?:(?:and|but)\s+)?(?:ideally|preferably|hopefully|if (?:at all )?possible|if (?:we|you) can"
    r"|where possible|whenever possible)\s*,?\s+(?:by|no later than|before|not after)\s+"
    rf"(?:about\s+|around\s+)?{_CLOCK}[\s.!]*$"
)
