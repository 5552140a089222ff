"""Cue words of statements that name ids but state no rule for all time, which
:func:`nl2ltl.reasons.classify` reads (lower-cased text): a rule that lasts until an event ("...
until the paint dries", "until maintenance checks it"), robots said to be on a rota or a shift,
and a statement that only permits robots one place ("Robots 0 and 1 can enter depot 0.").
"""

from __future__ import annotations

import re

__all__ = ["LET_IN", "MAY_ENTER", "ON_DUTY", "UNTIL_EVENT", "UNTIL_TASK_DONE"]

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
