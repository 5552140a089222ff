"""Where robots go, are sent or are based, and what state tasks are in, said with no word of a
ban or an order: no rule.

The clause schema holds bans and orders of tasks, never a visit, so a statement of where a
robot goes ("Robot 4 goes to depot 1 for charging"), is sent ("send robot 3 to depot 1", "put
bot 2 on task 6") or is based ("robots 0, 1 and 2 share depot 0", "robot 4 is based at depot
1") states none; read as written, the tagger would make a ban of its robot and place, the worst
reading. :func:`whereabouts` tells such a statement, unless the statement also has a word of a
ban ("not", "never", "keep", "avoid", "only", "but" ...) or, for a dispatch or a fact, of an
order of tasks ("before", "then").

>>> whereabouts("send robot 3 to depot 1.", "send robot 3 to depot 1.")
'plan'
>>> whereabouts("never send robot 3 to depot 1.", "never send robot 3 to depot 1.") is None
True
"""

from __future__ import annotations

import re
from typing import Literal

__all__ = ["task_state", "whereabouts"]

#: A robot said to go somewhere, in the present, with nothing that bans it ("Robot 4 goes to
#: depot 1 for charging", "R2 heads back to D0 after task 5"): what it does, a schedule; the
#: clause schema has no place for a visit.
_GOES_TO = re.compile(
    r"\b(?:robots?|bots?|units?|r)\s*-?#?\d+(?:\s*(?:,|and)\s*(?:robots?\s*|r)?\d+)*\s+"
    r"(?:(?:usually|normally|always|then|now|first|also|just|will)\s+)?(?:goes|go|heads|head"
    r"|drives|drive|returns|return|travels|moves|charges|parks|docks|waits|comes)\s+(?:back\s+)?"
    r"(?:to|into|at|in|through|via)\b"
)
_NO_GO_WORD = re.compile(
    r"\b(?:not|never|no|nobody|none|nowhere|nothing|except|only|but|avoid\w*|stay\w*|keep\w*"
    r"|banned|barred|forbidden|prohibited|off|out|away|clear|must|mustn't|cannot|may|allowed)\b|n't\b"
)
_NO_GO_WORD = re.compile(
    r"\b(?:not|never|no|nobody|none|nowhere|nothing|except|only|but|avoid\w*|stay\w*|keep\w*"
    r"|banned|barred|forbidden|prohibited|off|out|away|clear|must|mustn't|cannot|may|allowed)\b|n't\b"
)
#: A robot said to share, be based at, work at, cover or be assigned to a place, with no word of
#: a ban ("robots 0, 1 and 2 share depot 0", "robot 4 is based at depot 1", "robot 10 covers
#: tasks 20-25"), or one that someone moved or sent ("we moved robot 7 to depot 3"): a fact.
_FACT = re.compile(
    r"\b(?:robots?|bots?|units?|r)\s*-?#?\d+(?:\s*(?:,|and)\s*(?:(?:robots?|bots?|units?)\s*|r)?"
    r"\d+)*\s+(?:(?:all|both|usually|normally|currently)\s+)?(?:share|shares|(?:is|are)\s+"
    r"(?:(?:all|both|usually|normally|currently)\s+)?(?:based|stationed|parked|housed|charging"
    r"|docked|working)\s+(?:at|in|on)|belongs?\s+to|covers?|(?:is|are)\s+(?:(?:re)?assigned"
    r"|allocated)\s+to)\b"
    r"|\b(?:we|i|they|someone|maintenance|the\s+\w+\s+team)\s+(?:just\s+|have\s+|'ve\s+)?(?:moved"
    r"|sent|took|put|parked|brought|towed|dispatched|routed|assigned)\s+(?:robots?|bots?|units?|r)"
    r"\s*-?#?\d+"
)
#: A robot sent to, or put on, a place or a task, with no word of a ban or an order ("send robot
#: 3 to depot 1", "put bot 2 on task 6"): a dispatch, a schedule; the clauses hold no visit.
_DISPATCH = re.compile(
    r"^(?:(?:please|pls|just|then|now|also|and|so|ok|okay)\b[\s,]*)*(?:send|dispatch|assign|route"
    r"|put|move|allocate|give)\s+(?:robots?|bots?|units?|agvs?|r)\s*-?#?\d+(?:\s*(?:,|and)\s*"
    r"(?:(?:robots?|bots?|units?)\s*)?#?\d+)*\s+(?:back\s+)?(?:to|into|onto|on)\b"
)
_ORDER_CUE = re.compile(r"\b(?:before|after|then|first|until|till|prior|ahead|once|precede\w*)\b")


def whereabouts(low: str, whole: str) -> Literal["plan", "fact"] | None:
    """Whether the clause ``low`` (lower-cased; ``whole``: its whole statement) says where a
    robot goes or is sent ("plan", a schedule) or is based ("fact", a report), with nothing in
    ``whole`` that makes it a rule; else None."""
    if _NO_GO_WORD.search(whole):
        return None
    if _GOES_TO.search(low):
        return "plan"
    if _ORDER_CUE.search(whole):
        return None
    if _FACT.search(low):
        return "fact"
    return "plan" if _DISPATCH.match(low.strip()) else None


_ORDER_WORD = re.compile(r"\b(?:before|after|until|till|then|precede\w*|follow\w*|first|once)\b")
#: A statement that gives no more than the state of tasks ("Task 3 is done.", "Task 5 is on
#: hold until Monday", "task 4 took 20 min"): a report.
_TASK_STATE = re.compile(
    r"^\W*(?:(?:status|update|progress|fyi|note)\s*:\s*)?"
    r"(?:tasks?|jobs?|orders?|t)\s*-?#?\d+(?:\s*(?:,|and|-|\u2013|to|through|thru)\s*"
    r"(?:(?:tasks?|jobs?|t)\s*)?#?\d+)*"
    r"\s+(?:(?:(?:is|are|was|were|has been|have been)\s+(?:now\s+|already\s+|just\s+|still\s+)?"
    r"|(?=(?:all\s+)?(?:done|finished|completed?|pending|outstanding)\b(?![^.;!?]*\b"
    r"(?:must|mustn'?t|not|never|avoid|keep|stay|banned|before|after)\b)))(?:all\s+)?"
    r"(?:done|finished|complete|completed|over|on hold|cancell?ed|running late|late|in progress"
    r"|underway|paused|delayed|ready|pending|outstanding)(?!\s+(?:to|for)\b)|took|lasted|ran long"
    r"|ran late)\b"
    r"[^.;!?]*[.!]?$"
)


def task_state(whole: str) -> bool:
    """Whether the statement ``whole`` (lower-cased) gives no more than the state of tasks
    ("task 3 is done.", "task 5 is on hold until monday", "task 4 took 20 min"), with no word of
    an order."""
    return _TASK_STATE.match(whole.strip()) is not None and not _ORDER_WORD.search(whole)
