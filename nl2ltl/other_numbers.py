"""Numbers of things that are not robots, tasks, depots or nodes, taken out before tagging.

Operators number many places that the clauses do not know: "berth 2", "bay 4", "aisle 6", "gate
1", "room 3", "radio channel 3", "ext. 4471", and documents: "SOP-12 section 4", "rev 3". The
tagger reads a number after a noun it has not learned as an id of some kind ("At berth 2, unit 5
is barred from depot 2" would ban robot 2 too), the worst reading. :func:`drop_other_numbers`
keeps the noun and drops its number: no id of the environment is named that way (the id nouns
are those of :data:`nl2ltl.ranges.ID_NOUNS`). Counts of other things go the same way ("3 of 5
operators want ...": "operators want ...").

>>> drop_other_numbers("At berth 2, unit 5 is barred from depot 2.")
'At berth, unit 5 is barred from depot 2.'
"""

from __future__ import annotations

import re

__all__ = ["drop_other_numbers"]

_OTHER = re.compile(
    r"\b(?P<noun>berths?|bays?|aisles?|lanes?|gates?|doors?|rooms?|zones?|piers?|quays?"
    r"|platforms?|wards?|beds?|shel(?:f|ves)|racks?|floors?|channels?|docks?|ext\.?|extension"
    r"|phone|radio|actions?|sops?|sections?|sec\.|paragraphs?|para\.?|pages?|clauses?|revisions?"
    r"|rev\.?|versions?|policy|policies|procedures?|forms?|wi|levels?|drifts?|stopes?|fans?"
    r"|crosscuts?|shafts?|portals?|flights?)(?:\s+|-)(?:no\.?\s*"
    r"|number\s+|#\s*)?\d+(?:[-./]\d+)*\b",
    re.IGNORECASE,
)
_HINTS = (
    "berth", "bay", "aisle", "lane", "gate", "door", "room", "zone", "pier", "quay", "platform",
    "ward", "bed", "shel", "rack", "floor", "channel", "dock", "ext", "phone", "radio", "action",
    "sop", "sec", "para", "page", "clause", "rev", "version", "polic", "procedure",
    "form", "wi", "level", "drift", "stope", "fan", "crosscut", "shaft", "portal", "flight",
)  # fmt: skip


#: A count of things that are not ids: "3 of 5 operators", "2 out of the 4 shifts".
_COUNT_OF = re.compile(
    r"\b\d+\s+(?:of|out\s+of)\s+(?:the\s+|our\s+)?\d+\s+(?!(?:robots?|bots?|units?|tasks?|jobs?"
    r"|depots?|nodes?|agents?|agvs?|orders?)\b)(?P<noun>[a-z]+s)\b",
    re.IGNORECASE,
)


#: A code of capitals and a number ("QC1", "BA214", "SOP-12"): a crane, a flight, a form; the
#: capitals of an id noun's short form ("AGV3", "R2", "T5", "DEP2") name an id.
_CODE = re.compile(r"\b(?!(?:AGVS?|AMRS?|DEPS?|TSK|RBT|BOT)-?\d)(?P<code>[A-Z]{2,4})-?\d+[A-Z]?\b")


def drop_other_numbers(text: str) -> str:
    """``text`` with the number of each place or line that is not an id dropped, and so the
    numbers of a count of other things ("3 of 5 operators": "operators") and of a code ("cranes
    QC1 to QC3": "cranes QC to QC"; see the module)."""
    text = _CODE.sub(lambda m: m["code"], text)
    low = text.lower()
    if " of " in low:
        text = _COUNT_OF.sub(lambda m: m["noun"], text)
    if not any(w in low for w in _HINTS):
        return text
    return _OTHER.sub(lambda m: m["noun"], text)
