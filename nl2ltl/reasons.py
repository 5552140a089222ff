"""Why a statement of a message is not a hard rule: the kinds of :class:`Reason`, the cue
words of each, and :func:`classify`, which reads one statement for them.

A statement is a hard rule, which the translator reads, or one of the kinds of :class:`Reason`
that state no rule the clause schema can hold:

- a question ("Can robot 3 use depot 2?"), but not a polite request ("Could you make sure
  task 4 waits for task 9?") nor a rule with a tag ("..., ok?");
- a hypothetical ("Say we closed depot 2, ...", "If robot 5 breaks down, ...", "robot 6 would
  ...");
- a preference ("preferably", "ideally", "if possible", "nice to have", "not a hard
  requirement");
- a report of what happened ("Last night robot 6 scraped the door of depot 2"), unless the
  statement also lays down a rule ("..., so from now on robot 6 must stay out of depot 2");
- a time window or schedule ("after lunch", "from 15:00 to 17:00", "by noon", "scheduled",
  "until the paint dries", "robot 1 will visit depot 3", "robot 4 goes to depot 1 for
  charging"): the clauses hold at all times, so a rule for a window is not one of them, and
  they hold no visit;
- a manner or speed remark ("go slowly through depot 2"), unless it also bans an entry;
- a permission ("robot 2 can skip task 4", "robots 2 and 3 are welcome in depot 1") or a ban
  said to be needed no more ("robot 3 doesn't have to avoid depot 2").

The cues are matched on lower-cased text with straight quotes (:func:`lower_text`).
:func:`sentence_reason` reads what makes a whole sentence not a rule (a question, a leading
condition, a state the rule lasts for), :func:`clause_reason` what makes one clause of it not a
rule; :mod:`nl2ltl.statements` decides which clauses of a sentence a reason covers.

>>> classify("Could you make sure task 22 waits for task 9?") is None
True
>>> classify("Is depot 2 open?")
<Reason.QUESTION: 'question'>
"""

from __future__ import annotations

import re
from enum import StrEnum

from nl2ltl import state_cues
from nl2ltl.mentions import mentions
from nl2ltl.number_words import digits_for_number_words
from nl2ltl.whereabouts import task_state, whereabouts

__all__ = [
    "CORRECTION_START",
    "FINE",
    "HYPOTHETICAL_LEAD",
    "Reason",
    "classify",
    "clause_reason",
    "has_numbers",
    "lower_text",
    "names_ids",
    "said_fine",
    "sentence_reason",
]


class Reason(StrEnum):
    """Why a statement gave no clause."""

    QUESTION = "question"
    HYPOTHETICAL = "hypothetical"
    PREFERENCE = "preference"
    REPORT = "report"
    TIME_WINDOW = "time window"
    MANNER = "manner"
    #: names no robot, task, depot or node: a greeting, a count, a reason, a sign-off
    NO_IDS = "no ids"
    PERMISSION = "permission"
    LIFTED = "lifted ban"
    #: names ids, but the translator read no rule in it
    NO_RULE = "no rule"
    #: withdrawn by a later statement of the message
    CANCELLED = "cancelled"
    #: a correction that names nothing it could apply to
    UNRESOLVED = "unresolved correction"

    def __str__(self) -> str:
        return self.value

    @property
    def words(self) -> str:
        """The reason in a few words, for people."""
        return _WORDS[self]


_WORDS = {
    Reason.QUESTION: "a question",
    Reason.HYPOTHETICAL: "a hypothetical or a condition",
    Reason.PREFERENCE: "a preference, not a hard rule",
    Reason.REPORT: "a report of what happened",
    Reason.TIME_WINDOW: "a time window or schedule (clauses hold at all times)",
    Reason.MANNER: "a remark on manner or speed",
    Reason.NO_IDS: "names no robot, task, depot or node",
    Reason.PERMISSION: "a permission",
    Reason.LIFTED: "a lifted ban",
    Reason.NO_RULE: "no rule found in it",
    Reason.CANCELLED: "withdrawn by a later statement",
    Reason.UNRESOLVED: "a correction that matches no earlier rule",
}


# -- cues ----------------------------------------------------------------------------------------
# Text is lower-cased (and curly quotes made straight) before these are matched.

#: A statement that corrects or withdraws an earlier one starts so (after an "oh", "oops" ...).
CORRECTION_START = re.compile(
    r"^(?:(?:oh|oops|whoops|hmm|ah|er|um|wait|sorry|apologies|my bad|my mistake|ugh|and|but|so"
    r"|please)"
    r"\b[\s,!.:-]*)*"
    r"(?:no\b(?!\s+(?:robots?|bots?|units?|one|entry|access|go|longer|need|hard|rules?|restrictions?"
    r"|constraints?|changes?|new)\b)|nope\b|correction\b"
    r"|actually\b|i mean\b|i meant\b|make (?:that|it)\b|change (?:that|it) to\b"
    r"|that should (?:be|read|say)\b|should (?:be|have been|read)\b|rather\b|or rather\b"
    r"|scratch\b|scrap\b|strike\b|forget\b|disregard\b|ignore\b|never ?mind\b|cancel\b|delete\b"
    r"|remove\b|drop\b|undo\b|retract\b|withdraw\b|take (?:that|it) back\b|i take\b"
    r"|i had\b|(?:it'?s|its|that'?s) (?:the )?(?:other way|opposite|reverse)"
    r"|(?:the )?other way (?:round|around)|swap\b|flip\b|reverse\b)"
)

_LEAD = (
    r"^(?:(?:ok|okay|so|and|also|now|hey|hi|btw|by the way|oh|one more thing|quick question)"
    r"\b[\s,:;!-]*)*"
)
_INTERROGATIVE = re.compile(
    _LEAD + r"(?:quick question\b|question\b|is|are|was|were|am|can|could|should|would|will|shall"
    r"|do|does|did|has|have|had|may|might|must|why|what|when|where|which|who|whom|whose|how"
    r"|isn't|aren't|can't|couldn't|shouldn't|won't|wouldn't|doesn't|don't|didn't|hasn't|haven't"
    r"|any (?:chance|reason|idea|update|news)|anyone|anybody|does anyone)\b"
)
#: "Could you make sure ...": a request, read as the rule it asks for.
_REQUEST = re.compile(
    _LEAD + r"(?:can|could|would|will)\s+(?:you|we|someone|somebody|you guys|y'all|everyone"
    r"|everybody|you all|all of you)\s+"
    r"(?:please\s+|kindly\s+|just\s+|also\s+)*(?!tell|check|confirm|let me|say|find|see|explain"
    r"|remind|look|verify|think|know|clarify|help me|remember)\w+"
)
#: "Could we put task 12 before task 13?", "can we try robot 1 on task 14?": a proposal put up for
#: discussion, a question (unlike "can we make sure ...?", a request).
_PROPOSAL = re.compile(
    _LEAD + r"(?:can|could|should|shall)\s+we\s+(?:also\s+|maybe\s+|perhaps\s+|just\s+)*(?:put|try"
    r"|move|swap|switch|change|schedule|give|send|assign|use|run|do|consider|reorder|shift|let|get"
    r"|have)\b"
)
#: "Please can robot 3 stay out of depot 1?": a request with "please", read as the rule it asks
#: for where it states a ban.
_PLEASE_ASK = re.compile(_LEAD + r"(?:please|pls|kindly)\s*,?\s+(?:can|could|would|will)\b")
_TAG = re.compile(
    r",\s*(?:ok|okay|right|yes|yeah|alright|all right|got it|understood|clear"
    r"|thanks|thank you|agreed|deal|yes or no)\s*\?+\s*$"
)
_INDIRECT_QUESTION = re.compile(
    _LEAD + r"(?:i (?:was )?wonder(?:ing)?|do you know|does anyone know|can someone tell me"
    r"|i'?m not (?:sure|certain|convinced)|i am not (?:sure|certain)|not sure (?:if|whether))\b"
    r"|^[^.;!?]*\b(?:you|someone|somebody|people|they|others|the \w+) (?:asked|wondered|were asking"
    r"|are asking|was asking|is asking) (?:whether|if)\b"
)

#: A condition or supposition that leads a sentence: the rest depends on it.
HYPOTHETICAL_LEAD = re.compile(
    r"^(?:(?:and|but|also|so|now|ok|okay|hmm|just|oh|one more thing)\b[\s,:]*)*"
    r"(?:if(?!\s+(?:possible|at all possible|(?:you|we) can|feasible|convenient"
    r"|(?:anyone|anybody|someone|you) (?:asks?|wonders?)|in doubt)\b)"
    r"|say|let'?s say|suppose|supposing|imagine|assuming|assume|what if"
    r"|in case(?!\s+(?:anyone|anybody|someone|you)\s+(?:asks?|wonders?|is wondering|forgot)\b)"
    r"|in the event (?:that|of)|hypothetically|in theory|theoretically|were|should(?= \w+ \d)"
    r"|provided(?: that)?|on the off chance)\b"
)
#: A condition or supposition inside a clause.
_HYPOTHETICAL = re.compile(
    r"(?<!know )(?<!ask )(?<!see )(?<!check )(?<!wonder )(?<!sure )(?<!tell me )(?<!only )\bif\b"
    r"(?!\s+(?:possible|at all possible|you (?:like|want|wish|prefer|please|can|could)"
    r"|need be|needed|necessary|feasible|convenient|so|(?:anyone|anybody|someone|you) (?:asks?"
    r"|wonders?)|in doubt)\b)"
    r"|\b(?:in case(?!\s+(?:anyone|anybody|someone|you)\s+(?:asks?|wonders?|is wondering|forgot)\b)"
    r"|assuming|supposing|hypothetically|in the event (?:that|of)|were .{0,30}to"
    r"|(?:might|may|could) (?:need|have) to)\b"
    r"|\bunless\b(?!\s+(?:told|instructed|notified|advised|otherwise|further|i say|you hear|we say"
    r"|(?:tasks?|jobs?|orders?|t)\s*-?#?\d))"
    r"|\b(?:\d+|it|they|we|that|this one|he|she)\s+(?:would|'d)\s+(?!like|prefer|rather|love"
    r"|be (?:nice|good|great|better|ideal))\w+"
)
_PREFERENCE = re.compile(
    r"\b(?:preferabl[ey]|preferred|prefers?|ideally|if (?:at all )?possible|wherever possible"
    r"|where possible|whenever possible|when possible|as far as possible|as much as possible"
    r"|if (?:you|we) can|if feasible|if convenient|nice to have|nice-to-have"
    r"|(?:would|'d) be (?:nice|good|great|better|ideal|helpful)|not (?:a|an) (?:hard|strict|firm"
    r"|absolute) (?:rule|requirement|constraint|must)|not (?:strictly )?(?:required|mandatory"
    r"|essential)|no hard (?:rule|requirement)|(?<!not )(?<!non-)(?<!n't )optional(?:ly)?"
    r"|soft (?:rule|constraint|requirement|preference)|(?:try|trying|attempt) to"
    r"|if it'?s not too much trouble"
    r"|(?:would|'d) (?:like|love|prefer|rather)|rather than|better if|nice if|where you can"
    r"|no big deal|(?:we|i) (?:prefer|favou?r)|usually|typically|normally|tends? to"
    r"|if you get the chance|when you get a chance|bonus if|it'?s a wish|wish list|perhaps"
    r"|hopefully|maybe|possibly|probably|could do with|could use a|suggested|proposed|proposal"
    r"|not yet approved|(?:would|'d)n'?t be the end of the world|not the end of the world"
    r"|decided against|voted against|(?:rejected|dropped) the idea"
    r"|(?:could|might)\s+(?:also\s+)?(?:go|come|be done|be completed|happen|run|precede|follow"
    r"|avoid|stay|skip|use|enter|visit)"
    r"|i think(?! (?:that'?s|this is|it'?s) (?:clear|obvious|final|fair))|i guess|i suppose"
    r"|i reckon|i believe|i feel like|in my opinion|imo|if you ask me"
    r"|i'?d say|(?:might|may) want|at some point|let'?s discuss"
    r"|to be discussed|up for discussion|tbd|open question|for discussion|i (?:would |'d )?suggest"
    r"|i propose|let'?s (?:try|test|experiment|see)|(?:are|am|is|'re|'m)\s+(?:considering"
    r"|contemplating|thinking (?:about|of)|planning (?:on|to)|discussing|debating)"
    r"|not (?:fixed|final|set in stone)|subject to"
    r" change|tentative(?:ly)?|provisional(?:ly)?)\b"
    r"|\bnot sure(?: yet| about (?:that|this|it))?(?=[\s.!)]*$)"
)
_PAST_TIME = re.compile(
    r"\b(?:yesterday|last (?:night|week|shift|time|month|year|monday|tuesday|wednesday|thursday"
    r"|friday|saturday|sunday|evening|run)|earlier (?:today|this (?:morning|week|shift))"
    r"|ago|previously|the other day|over the weekend|on (?:monday|tuesday"
    r"|wednesday|thursday|friday|saturday|sunday)|during the (?:night|last|previous) shift"
    r"|overnight|just now|as (?:planned|scheduled|expected|usual)"
    r"|(?:was|were) \w+ed\b[^.;!?]*\bthis (?:morning|afternoon|week|shift))\b"
)
_PAST_VERB = re.compile(
    r"\b(?:was|were|went|entered|visited|scraped|bumped|hit|crashed|collided|broke|got|stalled"
    r"|stopped|ran|drove|did|had|finished|completed|delivered|dropped|spilled|failed|caused"
    r"|damaged|blocked|tripped|reported|happened|came|left|took|wandered|strayed|knocked"
    r"|skipped|missed|lost|overheated|died|rolled|backed|swapped|moved|switched|transferred"
    r"|reassigned|parked)\b"
)
_INCIDENT = re.compile(
    r"\b(?:scraped|bumped into|crashed|collided|broke down|got stuck|tripped|spilled|knocked"
    r" over|overheated|wandered into|strayed into)\b"
)
#: A rule laid down in the present, which a report before it does not undo.
#: A robot as the subject of a verb in the past ("Robot 7 entered depot 2 at 3am", "R4 used to
#: be banned from D1"): a report, or a former rule, unless the statement lays one down as well.
_PAST_SUBJECT = re.compile(
    r"\b(?:robots?|bots?|units?|r)\s*-?#?\d+(?:\s*(?:,|and)\s*(?:robots?\s*|r)?\d+)*\s+"
    r"(?:(?:just|also|again|accidentally|apparently|twice|already|briefly|somehow)\s+)*"
    r"(?:entered|visited|went|drove|wandered|strayed|came|left|reported|hit|bumped"
    r"|was|were|used to|had been|ended up|passed|tried|parked|stopped|crashed"
    r"|collided|picked up|dropped off|spent|returned|avoided|stayed|skipped|ignored|didn'?t"
    r"|did|finished|completed|handled|covered|processed|delivered|worked on|took care of"
    r"|(?:has|have) been \w+ing|(?:has|have) been (?:re)?(?:assigned|moved|sent|transferred"
    r"|relocated|repaired|fixed|serviced|upgraded|charged|parked|deployed|switched|reset|rebooted"
    r"|returned))\b"
    r"(?!\s+(?:banned|barred|forbidden))",
    re.IGNORECASE,
)
#: Thanks or an acknowledgement that only names ids ("Thanks for the update on robot 4").
_ACKNOWLEDGEMENT = re.compile(
    r"^(?:(?:ok|okay|great|perfect|cool)\b[\s,!.]*)?(?:thanks|thank you|thx|cheers|ta|noted"
    r"|got it|understood|acknowledged|roger)\b"
)
#: A rule said to have held once ("was supposed to", "used to"), not one laid down.
_FORMER = re.compile(
    r"\b(?:was|were) (?:supposed|meant|told|asked) to\b|\bused to\b|\bshould have\b"
    r"|\b(?:i|we) had (?:originally |initially |first |at first )?(?:also )?(?:wanted|planned"
    r"|intended|meant)\b"
)
#: A rule laid down now, in so many words (stricter than :data:`_OBLIGATION`: "avoid", "keep"
#: and "should" also describe what a robot did or was meant to do).
_PRESENT_RULE = re.compile(
    r"\b(?:must|mustn't|has to|have to|needs? to|shall|is to|are to|from now on|going forward"
    r"|henceforth|until further notice|from today|may not|cannot|can't|never|don't|do not)\b"
    r"|\b(?:is|are) (?:not allowed|banned|barred|forbidden|prohibited|off limits|off-limits)\b"
)
_OBLIGATION = re.compile(
    r"\b(?:must|mustn't|has to|have to|needs? to|should|shall|is to|are to|from now on"
    r"|going forward|henceforth|until further notice|from today|never|don't|do not|may not"
    r"|cannot|can't|keep|stay|avoid)\b|\b(?:is|are) (?:not allowed|banned|barred|forbidden"
    r"|prohibited|off limits|off-limits)\b"
)
_MANNER = re.compile(
    r"\b(?:slow(?:ly|er)?|slow down|carefully|careful|cautious(?:ly)?|gently|(?:reduced|low"
    r"|lower|half|top|full|walking|crawl(?:ing)?) (?:speed|pace)|speed (?:limit|up|down)"
    r"|go easy|take it easy|easy around|quietly|no faster than|max(?:imum)? speed|km/h|mph"
    r"|don'?t rush|no rushing|no speeding|honk|beep|lights on|in reverse|single file"
    r"|one at a time)\b"
)
#: A ban on entering a place, which a manner remark beside it does not make softer.
_ENTRY_BAN = re.compile(
    r"\b(?:avoid\w*|stay(?:s|ing)? (?:out|away|clear)|keep\w* (?:\w+ ){0,6}?(?:out|away|clear)"
    r"|banned|barred|forbidden|prohibited|off limits|off-limits|no-go|locked out"
    r"|(?:must|may|should|shall) not (?:enter|visit|go)|never (?:enter|visit|go)"
    r"|not (?:allowed|permitted) (?:in|at|into|near|to)|mustn't|can'?t (?:enter|go|visit))\b"
)

#: A permission in so many words ("feel free to send robot 0 to task 23", "you're welcome to use
#: depot 1"): no ban, unless the statement states one beside it.
_FREE_TO = re.compile(
    r"\b(?:feel free to|(?:you'?re|you are) (?:free|welcome) to|go ahead and|no problem if you)\b"
)
#: A permission to leave a task out ("robot 2 can skip task 4"): no ban.
_SKIP_PERMISSION = re.compile(
    r"(?<!not )\b(?:can|could|may|is free to|are free to|is allowed to|are allowed to"
    r"|is welcome to|gets to)\s+(?:also\s+)?skip\b"
)
#: A permission in words the tagger does not know as one ("robots 2 and 3 are welcome in depot
#: 1", "robot 9 isn't banned from depot 1"); with "again", "no longer" ... it lifts a ban stated
#: before it, which the message reading withdraws, so it is left to that.
_PERMISSION_WORDS = re.compile(
    r"\b(?:is|are)\s+(?:very\s+)?welcome\b|\b(?:is|are)\s+(?:cleared|authori[sz]ed|approved)\s+"
    r"(?:for|to)\b|(?<!n't )(?<!not )(?<!never )\b(?:has|have|gets?|got|is given|are given)\s+"
    r"(?:permission|clearance|access|the green light|the go-ahead)\s+(?:to|for)\b"
    r"|\bno problem with\b|\b(?:is|are)\s+exempt(?:ed)?\s+from\b"
    r"|\b(?:isn'?t|is not|aren'?t|are not)\s+(?:banned|barred"
    r"|forbidden|prohibited|restricted|blocked)\b"
)
#: A place or a robot said to be fine ("it's fine for robot 1 to use depot 2", "depot 3 is fine
#: for robot 1", "robot 1 is fine in depot 2"): a permission, whatever words go with it (the
#: tagger would read the ids as a ban). After a correction word it lifts a ban stated before it.
FINE = re.compile(
    r"\b(?:it'?s|it is|that'?s|that is|it'?d be|it would be)\s+(?:totally\s+|perfectly\s+|also\s+)?"
    r"(?:fine|ok|okay|alright|all right)\s+(?:for|if)\b|\b(?:is|are|should\s+be|will\s+be"
    r"|would\s+be)\s+(?:totally\s+|perfectly\s+"
    r"|also\s+)?(?:fine|ok|okay|alright|all right)\s+(?:to|in|there|for|with)\b"
    r"|\bleave\s+(?:\S+\s+){1,4}?(?:open|free|accessible|available)\s+(?:for|to)\b"
)
#: A ban beside a place said to be fine ("robot 2 is fine at depot 1 but must stay out of depot
#: 2", "..., but not robot 9"): the statement is read as the rule it also states.
_BAN_BESIDE = re.compile(r"\bnot\b|n't\b|\bnever\b|\bmust\b|\bavoid|\bstay\b|\bkeep\b")
_LIFT_CUE = re.compile(
    r"\b(?:again|anymore|any more|any longer|no longer|after all|now|lifted|back)\b"
)
#: A ban said to be needed no more ("robot 3 doesn't have to avoid depot 2 anymore").
_NOT_NEEDED = re.compile(
    r"\b(?:doesn'?t|does not|don'?t|do not|no longer|needn'?t|need not|won'?t)"
    r" (?:(?:have|need|needs)"
    r" to )?(?:avoid|stay|keep|skip)\b|\b(?:isn'?t|is not|aren'?t|are not|not) (?:required|obliged"
    r"|forced|obligated) to (?:avoid|stay|keep|skip)\b"
    r"|^\W*the\s+(?:old\s+|former\s+|previous\s+)?(?:ban|rule|restriction)\b[^.;!?]*?\d[^.;!?]*\b(?:is|was)"
    r"\s+(?:now\s+)?(?:gone|over|lifted|off|removed|history)\b"
)


def has_numbers(text: str) -> bool:
    """Whether ``text`` holds a number, in digits or as a number word after an id noun."""
    return bool(re.search(r"\d", text)) or digits_for_number_words(text) != text


def names_ids(text: str) -> bool:
    """Whether ``text`` names a robot, task, depot or node ("robot 3", "robot three")."""
    return bool(mentions(text)) or (
        has_numbers(text) and bool(mentions(digits_for_number_words(text)))
    )


def lower_text(text: str) -> str:
    return text.lower().replace("\u2019", "'").replace("\u2018", "'")


def said_fine(low: str, whole: str) -> bool:
    """Whether the clause ``low`` says a place is fine for a robot and its statement ``whole``
    states no ban beside it: a permission, also after a correction word ("Actually, depot 2 is
    fine for robot 5")."""
    return FINE.search(low) is not None and not _BAN_BESIDE.search(whole)


def clause_reason(low: str, whole: str) -> Reason | None:
    """The reason one clause ``low`` is not a rule (``whole``: its whole statement)."""
    if task_state(whole):
        return Reason.REPORT  # "Task 3 is done."
    # "from tonight on": no window
    timed = state_cues.FROM_ON.sub(" ", low) if " on" in low else low
    if state_cues.TIME_WINDOW.search(timed) or ("at " in timed and state_cues.at_window(timed)):
        return Reason.TIME_WINDOW
    if _PREFERENCE.search(low):
        return Reason.PREFERENCE
    if _HYPOTHETICAL.search(low):
        return Reason.HYPOTHETICAL
    if _MANNER.search(low) and not _ENTRY_BAN.search(low):
        return Reason.MANNER
    if _FREE_TO.search(low) and not _BAN_BESIDE.search(low):
        return Reason.PERMISSION  # "feel free to send bot 0 to task 23"
    where = whereabouts(low, whole)
    if where is not None:  # "robot 4 goes to depot 1 for charging", "send robot 3 to depot 1"
        return Reason.REPORT if where == "fact" else Reason.TIME_WINDOW
    past = (_PAST_TIME.search(low) and _PAST_VERB.search(low)) or _INCIDENT.search(low)
    if past and not _OBLIGATION.search(whole):
        return Reason.REPORT
    if _ACKNOWLEDGEMENT.match(low.strip()) and names_ids(low) and not _OBLIGATION.search(whole):
        return Reason.REPORT
    if _PAST_SUBJECT.search(low) and not _OBLIGATION.search(whole):
        return Reason.REPORT  # "robot 7 entered depot 2 at 3am"
    if state_cues.ON_DUTY.search(low) and not _OBLIGATION.search(whole):
        return Reason.REPORT  # "robots 9 and 10 are on the night rota"
    if _FORMER.search(low) and not _PRESENT_RULE.search(whole):
        return Reason.REPORT  # "robot 6 was supposed to avoid task 2 but didn't"
    if (
        _SKIP_PERMISSION.search(low)
        or said_fine(low, whole)
        or state_cues.MAY_ENTER.match(whole.strip())
        or state_cues.LET_IN.match(whole.strip())
        or (_PERMISSION_WORDS.search(low) and not _LIFT_CUE.search(low))
    ):
        return Reason.PERMISSION
    if _NOT_NEEDED.search(low) and not _PRESENT_RULE.search(_NOT_NEEDED.sub(" ", low)):
        return Reason.LIFTED
    return None


def sentence_reason(low: str) -> Reason | None:
    """The reason a whole sentence is not a rule, whatever its clauses say."""
    low = low.strip()
    if _INDIRECT_QUESTION.match(low):
        return Reason.QUESTION
    if low.rstrip("\"') ").endswith("?"):
        if _TAG.search(low) or (_REQUEST.match(low) and not _PROPOSAL.match(low)):
            return None  # "..., ok?" and "Could you make sure ...?" ask for the rule they state
        if _PLEASE_ASK.match(low) and _ENTRY_BAN.search(low):
            return None  # "please can robot 3 stay out of depot 1?": the ban it asks for
        return Reason.QUESTION
    if HYPOTHETICAL_LEAD.match(low):
        return Reason.HYPOTHETICAL
    if state_cues.WHILE_STATE.search(low) or (
        state_cues.UNTIL_EVENT.search(low) and not state_cues.UNTIL_TASK_DONE.search(low)
    ):
        return Reason.TIME_WINDOW
    return None


def classify(text: str) -> Reason | None:
    """Why a statement is not a hard rule, or None when it may be one.

    >>> classify("Could you make sure task 22 waits for task 9?") is None
    True
    >>> classify("Robots 1-3 get new batteries after lunch."), classify("Go slowly past D2.")
    (<Reason.TIME_WINDOW: 'time window'>, <Reason.MANNER: 'manner'>)
    """
    low = lower_text(text)
    return sentence_reason(low) or clause_reason(low, low)
