"""A permission taken away, written as the ban it states.

"Robot 6 can no longer use depot 1", "robot 6 is no longer allowed in depot 1" and "robot 6 no
longer has access to depot 1" ban robot 6 from depot 1 from now on; the tagger reads "no longer"
as the word of a lifted ban and gives no clause. :func:`read_lost_permissions` writes each as
the plain ban ("must not use", "is not allowed in", "must not enter"). A lifted ban ("is no
longer banned from", "no longer needs to avoid") is left as it is.

>>> read_lost_permissions("Robot 6 can no longer use depot 1.")
'Robot 6 must not use depot 1.'
>>> read_lost_permissions("Robot 6 is no longer banned from depot 1.")
'Robot 6 is no longer banned from depot 1.'
"""

from __future__ import annotations

import re

__all__ = ["read_lost_permissions"]

_CAN_NO_LONGER = re.compile(
    r"\b(?:can|may|could)\s+no\s+longer\s+(?=(?:use|enter|visit|go|access|be\s+in|drive|pass"
    r"|park|stop)\b)",
    re.IGNORECASE,
)
_NO_LONGER_ALLOWED = re.compile(
    r"\b(?P<be>is|are)\s+no\s+longer\s+(?:allowed|permitted|cleared|welcome)\b", re.IGNORECASE
)
_NO_LONGER_ACCESS = re.compile(r"\bno\s+longer\s+(?:has|have)\s+access\s+to\b", re.IGNORECASE)


def read_lost_permissions(text: str) -> str:
    """``text`` with each permission taken away written as the ban it states (see the module)."""
    if "longer" not in text.lower():
        return text  # none of the patterns can match (a cheap test first)
    text = _CAN_NO_LONGER.sub("must not ", text)
    text = _NO_LONGER_ALLOWED.sub(lambda m: f"{m['be']} not allowed", text)
    return _NO_LONGER_ACCESS.sub("must not enter", text)
