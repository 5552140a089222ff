"""Numbers of things that are not robots, tasks, depots or nodes, taken out before tagging.

Operators number many places that the clauses do not know: "berth 2", "bay 4", "aisle 6", "gate
1", "room 3", "radio channel 3", "ext. 4471". The tagger reads a number after a noun it has not
learned as an id of some kind ("At berth 2, unit 5 is barred from depot 2" would ban robot 2
too), the worst reading. :func:`drop_other_numbers` keeps the noun and drops its number: no id
of the environment is named that way (the id nouns are those of :data:`nl2ltl.ranges.ID_NOUNS`).

>>> drop_other_numbers("At berth 2, unit 5 is barred from depot 2.")
'At berth, unit 5 is barred from depot 2.'
"""

from __future__ import annotations

import re

__all__ = ["drop_other_numbers"]

_OTHER = re.compile(
    r"\b(?P<noun>berths?|bays?|aisles?|lanes?|gates?|doors?|rooms?|zones?|piers?|quays?"
    r"|platforms?|wards?|beds?|shel(?:f|ves)|racks?|floors?|channels?|docks?|ext\.?|extension"
    r"|phone|radio)\s+(?:no\.?\s*|number\s+|#\s*)?\d+(?:[-./]\d+)*\b",
    re.IGNORECASE,
)
_HINT = re.compile(
    r"berth|bay|aisle|lane|gate|door|room|zone|pier|quay|platform|ward|bed|shel|rack|floor"
    r"|channel|dock|ext|phone|radio",
    re.IGNORECASE,
)


def drop_other_numbers(text: str) -> str:
    """``text`` with the number of each place or line that is not an id dropped (see the
    module)."""
    if not _HINT.search(text):
        return text
    return _OTHER.sub(lambda m: m["noun"], text)
