"""The readings of a correction's body: what the ids after a correction word ("- no, depot 3",
"not robot 4", "robot 9 instead", "13, not 3") replace, narrow or restate.

Each reader takes the lower-cased body of one statement and gives the :class:`Directive` it
states, or None when the body is not of its form; :func:`nl2ltl.corrections.parse_directive`
tries them in turn. :func:`shifted` and :func:`mentions_out` are the mention helpers they share;
:func:`ids_the_rule_is_for` cuts a rule restated only to say whose it is to those ids.
"""

from __future__ import annotations

import re

from nl2ltl import correction_cues as cues
from nl2ltl import replacement_cues as swaps
from nl2ltl import which_rule_cues as which
from nl2ltl.correction_cues import only_ids
from nl2ltl.directive import BARE_KIND, Directive
from nl2ltl.mentions import Mention, mentions
from nl2ltl.number_words import NUMBER_WORD, spelt_value

__all__ = [
    "RANGE_END",
    "bare_narrowing",
    "bare_numbers",
    "exempting",
    "ids_the_rule_is_for",
    "instead_ids",
    "mentions_out",
    "narrowing",
    "only_one",
    "only_with_reason",
    "replace_and_widen",
    "rule_about",
    "rule_not_ids",
    "shifted",
    "struck_out",
    "wrong_about_ids",
    "x_not_y",
]


def wrong_about_ids(said: str) -> Directive | None:
    """ "I was wrong about robot 2": a narrow of those ids; with the right ids after it ("...,
    it's robot 3") a replace; None for any other text."""
    m = swaps.WRONG_ABOUT.match(said)
    if m is None or not mentions(m["old"]) or not only_ids(m["old"]):
        return None
    olds = shifted(mentions(m["old"]), m.start("old"))
    rest = ids_the_rule_is_for(m["rest"] or "")  # "..., it's robot 10 that must stay away ..."
    news = mentions(rest)
    if news and only_ids(rest):
        return Directive("replace", body=said, new=shifted(news, m.start("rest")), old=olds)
    if not rest or re.fullmatch(
        r"(?:it|they|he|she)\s*(?:can|may|is fine|is ok|is allowed)\W*", rest
    ):
        return Directive("narrow", body=said, new=olds)
    return None


def bare_narrowing(body: str) -> Directive | None:
    """ "except 2" after a rule: a narrow of ids of the kind that holds them (:data:`BARE_KIND`);
    None for anything else."""
    bare = swaps.BARE_NARROW.match(body) or swaps.BARE_EXEMPT.match(body)
    if bare is None:
        return None
    ids = tuple(int(n) for n in re.findall(r"\d+", next((g for g in bare.groups() if g), "")))
    return Directive("narrow", body=body, new=(Mention(BARE_KIND, ids, 0, 0),))


_NUMBER_ALONE = re.compile(rf"(?:it\s+|that\s+)?({NUMBER_WORD})[\s.!)]*")
RANGE_END = re.compile(r"^(?:through|thru|up to|till|until|to)\s+#?(\d{1,3})[\s.!)]*$")
#: "no wait, before 7": the task an order now goes before (or after).
_ORDER_END = re.compile(
    r"(?:it'?s\s+|it\s+is\s+)?(?P<side>before|after)\s+#?(?P<n>\d{1,3})[\s.!)]*"
)


def bare_numbers(body: str) -> Directive | None:
    """ "13", "13, not 3" after a correction word: a replace of ids of the kind they replace in
    the target (:data:`BARE_KIND`); "before 7", of the task on that side of an order; None for
    anything else."""
    word = _NUMBER_ALONE.fullmatch(body.strip())
    if word:  # "no, eight": the number as digits
        body = body.replace(word[1], str(spelt_value(word[1])))
    order = _ORDER_END.fullmatch(body.strip())
    if order:  # "before 7": of the order corrected, the task it now goes before
        new = (Mention("task", (int(order["n"]),), order.start("n"), order.end("n")),)
        return Directive("replace", body=body, new=new, relation=order["side"])
    end = RANGE_END.match(body)
    if end:  # "through 4": the range before ends at 4
        new = (Mention(BARE_KIND, (int(end[1]),), end.start(1), end.end(1)),)
        return Directive("replace", body=body, new=new, relation="through")
    bare = swaps.BARE.match(body) or swaps.BARE_NOT_MEANT.match(body)
    many = swaps.BARE_IDS.match(body)
    if bare is None and many is not None:  # "sorry, 5 through 8": the whole list they replace
        a, b = int(many["a"]), int(many["b"])
        if re.search(r"[,a]", many["sep"]):  # "5 and 6", "5, 6 and 7"
            ids = (a, b, *(int(n) for n in re.findall(r"\d+", many["more"])))
        elif a < b and not many["more"]:
            ids = tuple(range(a, b + 1))
        else:
            return None
        new = (Mention(BARE_KIND, ids, many.start("a"), many.end()),)
        return Directive("replace", body=body, new=new, whole=True)
    if bare is None:
        return None
    fresh = (Mention(BARE_KIND, (int(bare["new"]),), bare.start("new"), bare.end("new")),)
    stale = (Mention(BARE_KIND, (int(bare["old"]),), 0, 0),) if bare["old"] else ()
    whole = not stale and cues.ONLY.search(body) is not None  # "4 only": the whole list
    return Directive("replace", body=body, new=fresh, old=stale, whole=whole)


def rule_about(old: str, new: str) -> tuple[Mention, ...] | None:
    """The ids that name the rule in "the ban on robot 3 should be on depot 2", where the new
    ids are of another kind (a place for a robot's rule); None for anything else."""
    head = which.RULE_ABOUT.match(old)
    if head is None:
        return None
    named, news = mentions(old[head.end() :]), mentions(new)
    if not named or not news or not only_ids(old[head.end() :]):
        return None
    if not only_ids(re.sub(r"^\s*(?:on|for|at|in|about|to)\b", "", new)):
        return None
    if {m.kind == "robot" for m in named} & {m.kind == "robot" for m in news}:
        return None
    return named


def mentions_out(text: str) -> str:
    """``text`` with its mentions taken out (what else it says)."""
    for m in reversed(mentions(text)):
        text = text[: m.start] + " " + text[m.end :]
    return text


def rule_not_ids(body: str) -> Directive | None:
    """ "task 3 before task 4, not task 2": a whole rule, then the ids it is not about; the rule
    restated; None for anything else."""
    old = swaps.NOT_IDS.search(body)
    if old is None or not only_ids(body[old.end() :]) or body[: old.start()].endswith(" but"):
        return None
    head = body[: old.start()].strip(" ,")
    news = mentions(head)
    if len(news) < 2 or not cues.RULE_VERB.search(mentions_out(head)):
        return None
    olds = shifted(mentions(body[old.end() :]), old.end())
    return Directive("restate", body=head + ".", new=news, old=olds)


def replace_and_widen(body: str, found: tuple[Mention, ...]) -> Directive | None:
    """ "depot 1 and robot 6 too" after "make that": a replace of the mentions without "too",
    "also" ..., a widen by those with it; None unless the correction holds both."""
    if len(found) < 2 or not only_ids(cues.WIDEN_WORDS.sub(" ", which.DESCRIPTION.sub(" ", body))):
        return None
    added = []
    for k, m in enumerate(found):
        after = body[m.end : found[k + 1].start if k + 1 < len(found) else len(body)]
        before = body[found[k - 1].end if k else 0 : m.start]
        added.append(
            bool(re.search(r"\b(?:too|as well)\b", after))
            or bool(re.search(r"\b(?:also|plus|add|include)\b", before) and k)
        )
    if all(added) or not any(added):
        return None
    new = tuple(m for m, a in zip(found, added, strict=True) if not a)
    more = tuple(m for m, a in zip(found, added, strict=True) if a)
    return Directive("replace", body=body, new=new, more=more)


_SAY = re.compile(r"^(?:use|take|go with|pick|say|read|put|write)\s+")


def instead_ids(body: str) -> Directive | None:
    """ "Robot 9 instead.", "Instead of task 12, task 13.", "task 13 in place of task 12": a
    replace; None for anything else."""
    body = _SAY.sub("", body)  # "put robot 5 in place of robot 4"
    lead = re.match(
        r"^(?:instead of|rather than|in place of)\s+(?P<old>[^,]+),\s*(?P<new>.+)$", body
    )
    if lead and only_ids(lead["old"]) and only_ids(lead["new"]):
        news, olds = mentions(lead["new"]), mentions(lead["old"])
        if news and olds:
            return Directive("replace", body=body, new=shifted(news, lead.start("new")), old=olds)
    tail = re.search(r"\b(?:instead of|rather than|in place of)\b", body)
    if tail and only_ids(body[: tail.start()]) and only_ids(body[tail.end() :]):
        news, olds = mentions(body[: tail.start()]), mentions(body[tail.end() :])
        if news and olds:
            return Directive("replace", body=body, new=news, old=shifted(olds, tail.end()))
    said = body  # "use depot 2 instead"
    if cues.INSTEAD.search(said) and mentions(said) and only_ids(cues.INSTEAD.sub(" ", said)):
        return Directive("replace", body=body, new=mentions(body))
    return None


def only_one(body: str) -> Directive | None:
    """ "only 2", "just 5": a replace of the whole list of the kind the id replaces by that one
    id; None for anything else."""
    one = cues.ONLY_ONE.fullmatch(body)
    if one is None:
        return None
    sole = (Mention(BARE_KIND, (int(one[1]),), one.start(1), one.end(1)),)
    return Directive("replace", body=body, new=sole, whole=True)


#: "Robot 5 just got its lidar replaced, so it's exempt": the robots of the reason before.
_SO_EXEMPT = re.compile(
    r"^(?P<why>[^.;!?]+?)\s*,?\s+(?:so|and|which means)\s+(?:it|they|he|she)(?:'s|'re|\s+is"
    r"|\s+are)\s+(?:now\s+|also\s+)?(?:exempt(?:ed)?|excused|spared)\b"
)


def exempting(body: str) -> Directive | None:
    """ "Robot 5 is exempt (actually)", "robot 5 got a new lidar, so it's exempt": a narrow of
    those ids; None for anything else."""
    so = _SO_EXEMPT.match(body)
    why = mentions(so["why"]) if so else ()
    if why and all(m.kind == "robot" for m in why):
        return Directive("narrow", body=body, new=why)
    exempt = cues.EXEMPT.search(body)
    found = mentions(body) if exempt else ()
    if exempt and mentions(body[: exempt.start()]):  # "depot 3 is fine, just depot 1": depot 3
        found = mentions(body[: exempt.start()])
    if (
        exempt
        and found
        and only_ids(cues.NARROW_TAIL.sub(" ", body[: exempt.start()] + " " + body[exempt.end() :]))
    ):
        return Directive("narrow", body=body, new=found)
    return None


def x_not_y(body: str) -> Directive | None:
    """ "depot 2, not depot 3", "the first rule is for robot 10, not robot 9": the ids before
    "not" replace those after it, where nothing else states a rule; None otherwise."""
    old = swaps.NOT_IDS.search(body)
    bare = None if old else re.search(r",?\s*\bnot\s+#?(\d{1,3})[\s.!]*$", body)
    news = mentions(body[: bare.start()]) if bare else ()
    if bare and len(news) == 1 and only_ids(body[: bare.start()]):  # "robot 11, not 10"
        stale = (Mention(news[0].kind, (int(bare[1]),), bare.start(1), bare.end(1)),)
        return Directive("replace", body=body, new=news, old=stale)
    if old is None:
        return None
    news, olds = mentions(body[: old.start()]), mentions(body[old.end() :])
    if (
        not news
        or not olds
        or {m.kind == "robot" for m in news} != {m.kind == "robot" for m in olds}
    ):
        return None
    rest = which.WHICH_RULE.sub(" ", body)
    for m in reversed(mentions(rest)):
        rest = rest[: m.start] + " " + rest[m.end :]
    if cues.RULE_VERB.search(rest) or not only_ids(
        which.WHICH_RULE.sub(" ", body).replace(" not ", " ")
    ):
        return None
    return Directive("replace", body=body, new=news, old=shifted(olds, old.end()))


def narrowing(body: str) -> Directive | None:
    """ "not robot 4", "drop robot 2 from that", "except robot 4, forgot to say" as a narrow,
    "not task 5, task 6" as a replace; None for anything else."""
    narrow = cues.NARROW.match(body)
    found = mentions(body) if narrow else ()
    if not narrow or not found:
        return None
    rest = body[narrow.end() :]
    if narrow.group().strip().startswith("not"):  # "not task 5, task 6", "not 5 but 6"
        cut = re.search(r"\bbut\b|[,:]|\binstead\b|\s[-\u2013\u2014]+\s|\u2014", rest)
        if cut:
            head = rest[: cut.start()]  # "not depot 2 for robot 4 - depot 1": robot 4's rule
            aimed = re.search(r"\s+for\s+(?=(?:robots?|bots?|units?|r)\s*#?\d)", head)
            olds = mentions(head[: aimed.start()] if aimed else head)
            about = mentions(head[aimed.end() :]) if aimed else ()
            news = shifted(mentions(rest[cut.end() :]), narrow.end() + cut.end())
            if olds and news and only_ids(rest[cut.end() :]):
                return Directive("replace", body=body, new=news, old=olds, about=about)
    if only_ids(cues.NARROW_TAIL.sub(" ", rest)):
        return Directive("narrow", body=body, new=found)
    return None


def shifted(found: tuple[Mention, ...], by: int) -> tuple[Mention, ...]:
    return tuple(Mention(m.kind, m.ids, m.start + by, m.end + by) for m in found)


def struck_out(body: str) -> Directive | None:
    """ "strike the 9, make it 19", "scratch depot 1, use depot 3": a replace of the ids struck
    out by those after them (bare numbers of the kind they replace); None for anything else."""
    m = swaps.STRUCK_PUT.match(body.strip())
    if m is None:
        return None
    olds, news = mentions(m["old"]), mentions(m["new"])
    if olds and news and only_ids(m["old"]) and only_ids(m["new"]):
        return Directive(
            "replace",
            body=body,
            new=shifted(news, m.start("new")),
            old=shifted(olds, m.start("old")),
        )
    numbers = [re.fullmatch(r"#?(\d{1,3})", m[g].strip(" .!")) for g in ("old", "new")]
    if olds or news or not all(numbers):
        return None
    gone, fresh = (Mention(BARE_KIND, (int(n[1]),), 0, 0) for n in numbers if n)
    return Directive("replace", body=body, new=(fresh,), old=(gone,))


def ids_the_rule_is_for(text: str) -> str:
    """``text`` with a rule restated only to say whose it is cut to those ids: "no, it's robot 4
    that must avoid it" as "no, robot 4", "robot 4, not robot 3, is the one to keep out" as
    "robot 4, not robot 3"; unchanged where ids come before them."""
    for cue in (swaps.IT_IS_THAT, swaps.THE_ONE):
        m = cue.search(text)
        if m is None or not mentions(m["ids"]):
            continue
        head = text[: m.start("ids")]
        if mentions(head) or re.search(r"\d", head):
            continue
        ids = m["ids"]
        lead = _CUE_LEAD.match(ids)  # "hmm no, depot 3 is the one i meant": "no," leads
        head, ids = head + ids[: lead.end()], ids[lead.end() :]  # type: ignore[union-attr]
        if only_ids(re.sub(r",?\s*\bnot\b", " ", ids)):
            meant = cue is swaps.THE_ONE and not head.strip() and _MEANT.search(m[0])
            return ("i meant " if meant else head) + ids  # "depot 3 is the one i meant"
    return text


#: The correction words before the ids of "..., depot 3 is the one i meant".
_CUE_LEAD = re.compile(
    r"(?:\W*(?:oh+|hmm+|wait|no+|nope|sorry|oops|actually|er+m*|um+|sorry)\b[\s,.!:-]*)*"
)
#: "the one I meant": the ids before it are the ones meant.
_MEANT = re.compile(r"\b(?:meant|intended|wanted|had in mind)\b")


#: "only robot 3, robot 2 is fine": the ids meant, then why the others go.
_ONLY_WHY = re.compile(
    r"^(?:only|just)\s+(?P<ids>[^,;]+?)\s*(?:[,;]|\s[-\u2013\u2014]+)\s*(?P<why>.+)$"
)


#: "the others are fine", "the rest can go there": the ids not named leave the rule.
_OTHERS_FINE = re.compile(
    r"^(?:the\s+)?(?:others?|rest)\b(?:\s+\w+){0,2}?\s+(?:are|is|can|may)\s+(?:fine|ok|okay|exempt"
    r"|allowed|free|go)\b"
)


def only_with_reason(body: str) -> Directive | None:
    """ "only robot 3, robot 2 is fine": a replace of the whole list by the ids after "only",
    where what follows exempts other ids; None for anything else."""
    m = _ONLY_WHY.match(body.strip())
    if m is not None and not mentions(body) and _OTHERS_FINE.match(m["why"]):
        return bare_numbers(f"only {m['ids']}")  # "only 1 and 2, the others are fine"
    if m is None or not mentions(m["ids"]) or not only_ids(m["ids"]):
        return None
    why = exempting(m["why"]) or narrowing(m["why"])
    if why is None or why.kind != "narrow":
        return None
    news = shifted(mentions(m["ids"]), m.start("ids"))
    if {(x.kind, i) for x in news for i in x.ids} & {(x.kind, i) for x in why.new for i in x.ids}:
        return None
    return Directive("replace", body=body, new=news, whole=True)
