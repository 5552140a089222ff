"""Statements that correct or withdraw an earlier statement of the same message.

:func:`parse_directive` reads one statement as a :class:`Directive`, or None when it states
something of its own. The kinds, and what each does to the rule statements before it (the
*targets*; only statements that went to the translator, and were not withdrawn, are targets):

- ``cancel`` ("scratch that", "delete the last rule", "disregard my note on robot 4", "never mind
  the depot ban", "forget everything about task 5"): the target statements are dropped, as if
  never written. Without a description the target is the latest rule statement; a description
  narrows the choice to statements that name its ids ("robot 4"), its kind of place ("the depot
  ban") or its kind of rule ("ban", "restriction" for a safety rule; "ordering", "sequence" for a
  precedence), and "all", "everything" or "both" takes every match instead of the latest one.
- ``replace`` ("- no, depot 3", "make that robot 11", "I meant depot 3, not depot 2"): in the
  target, the latest one that names ids of the same kind, the last such mention (or the one
  holding the ids after "not" / "instead of") is replaced by the new ids; robots replace robots,
  and a task, depot or node replaces any place. The target keeps its place in the message.
- ``narrow`` ("- not robot 4", "actually, except robot 4"): those ids are taken out of the
  target's mention that holds them; a mention left empty withdraws the target.
- ``widen`` ("Robot 5 too.", "Add depot 2 to that."): a statement of nothing but ids and
  "too", "as well" or "add" puts them into the last mention of their kind in the target, the
  latest rule statement with one ("Robot 3 must avoid depot 1. Robot 5 too." reads as "robots 3
  and 5 must avoid depot 1"). Other follow-ups ("Same for unit 7", "Also robot 5") are left to
  the translator, which reads the statements together.
- ``restate`` ("Correction: robot 4 must avoid depot 3", "no, task 6 before task 5"): a whole
  rule after a correction word replaces the target (the latest rule statement sharing an id with
  it, else the latest rule statement), in the target's place.
- ``reverse`` ("I had them backwards", "the other way round"): the precedences of the latest
  rule statement are turned around (each ``a`` before ``b`` becomes ``b`` before ``a``); a safety
  rule has no other way round, so its clauses are withdrawn instead.

A directive that finds no target changes nothing and is reported as an unresolved correction.
Words such as "actually" or "sorry" before a whole rule are not a correction: "Actually, robot 5
must avoid depot 2 too" is one more rule.

>>> parse_directive("- no, depot 3.").kind, parse_directive("Scratch that.").kind
('replace', 'cancel')
>>> parse_directive("Robot 5 must avoid depot 2.") is None
True
"""

from __future__ import annotations

import re
from dataclasses import replace

from nl2ltl import correction_cues as cues
from nl2ltl import replacement_cues as swaps
from nl2ltl import which_rule_cues as which
from nl2ltl.aimed_fixes import aimed_edit, meant_at_end
from nl2ltl.correction_bodies import (
    RANGE_END,
    bare_narrowing,
    bare_numbers,
    exempting,
    ids_the_rule_is_for,
    instead_ids,
    mentions_out,
    narrowing,
    only_one,
    only_with_reason,
    replace_and_widen,
    rule_about,
    rule_not_ids,
    shifted,
    struck_out,
    wrong_about_ids,
    x_not_y,
)
from nl2ltl.correction_cues import only_ids
from nl2ltl.correction_reasons import reason_tail
from nl2ltl.correction_rewrites import said_plainly
from nl2ltl.correction_spelling import fix_correction_spelling
from nl2ltl.directive import BARE_KIND, Directive
from nl2ltl.edits import (
    RULE_WORD,
    narrow_ids,
    replace_ids,
    rule_spans,
    widen_ids,
    write_mention,
)
from nl2ltl.mentions import Mention, mentions
from nl2ltl.named_rule_edits import described
from nl2ltl.old_ids import tasks_named
from nl2ltl.reorders import parse_reorder
from nl2ltl.withdrawals import KEEP_ONLY, NO, parse_cancel, parse_undo

__all__ = [
    "BARE_KIND",
    "Directive",
    "narrow_ids",
    "parse_directive",
    "replace_ids",
    "rule_spans",
    "widen_ids",
    "write_mention",
]


def _old_word(body: str) -> re.Match[str] | None:
    """ "not" (or "instead of" ...) right before ids, where the old ids follow ("..., not depot
    2"), not the "not" of a rule ("must not go to task 4")."""
    for m in swaps.OLD_WORD.finditer(body):
        after = mentions(body[m.end() :])
        if after and not body[m.end() : m.end() + after[0].start].strip(" the"):
            return m
        if re.fullmatch(r"\s*#?\d{1,3}[\s.!]*", body[m.end() :]):
            return m  # "task 31 not 30"
    return None


def _lower(text: str) -> str:
    low = text.lower().replace("\u2019", "'").replace("\u2018", "'")
    if low.count(")") > low.count("("):  # "sorry, robot 21, not 20)": cut from its bracket
        low = re.sub(r"\)(?=[\s.!]*$)", "", low)
    return low


_ORDINAL_DIGITS = re.compile(r"\b(1st|2nd|3rd|4th|5th)\b")
_ORDINAL_WORDS = {"1st": "first", "2nd": "second", "3rd": "third", "4th": "fourth", "5th": "fifth"}
_FORMER = re.compile(r"\bthe (former|latter)\b(?: (?:one|rule|ban))?")
_FORMER_AS = {"former": "the first one", "latter": "the last one"}
_ITS_IDS = re.compile(r"\bits(?=\s+(?:robots?|depots?|tasks?|bots?|units?)\s*#?\d)")


def parse_directive(text: str) -> Directive | None:
    """The correction or withdrawal a statement makes, or None (see the module's docstring)."""
    tail = reason_tail(_lower(text))
    return (_parse_whole(text[: tail.start()]) if tail else None) or _parse_whole(text)


def _parse_whole(text: str) -> Directive | None:
    text = said_plainly(text)
    return _parse_said(text) or meant_at_end(_lower(text), _parse_directive)


def _parse_said(text: str) -> Directive | None:
    low = _lower(text)
    if cues.BOTH.match(low):  # "make that both": the replace undone, its new ids kept beside
        return Directive("undo", body=low, every=True)
    about = aimed_edit(low, parse_directive)  # "regarding robot 3: ...", "for robot 15 it's ..."
    if about is not None:
        return about
    text = fix_correction_spelling(_lower(text))  # "acutally make that depot 1"
    text = _ORDINAL_DIGITS.sub(lambda m: _ORDINAL_WORDS[m[1]], text)  # "the 2nd one"
    text = _ITS_IDS.sub("it's", text)  # "its robot 8"
    text = _FORMER.sub(lambda m: _FORMER_AS[m[1]], text)  # "drop the former"
    text = which.OF_THOSE.sub(r"the \1 one", text)  # "undo the first of those"
    lead = cues.INTERJECTION.match(text).end()  # type: ignore[union-attr]
    text = text[:lead] + cues.IDS_ONLY.sub(r"\1only \2", text[lead:])  # "depot 2 only"
    text = cues.ONLY_MATTERS.sub(r"\g<lead>", text)  # "only task 21 matters": "only task 21"
    text = swaps.A_BAN_ON.sub(r"\1 ", text)  # "make that a ban from task 7": "make that task 7"
    text = swaps.DOES_NOT_MATTER.sub(lambda m: f", not {m['ids'] or m['ids2']}", text)
    text = which.NUMBERED.sub(r"\g<word> rule \g<n>", text)  # "correction to 3: robot 7": rule 3
    text = swaps.OTHER_MEANT.sub("i meant ", text)  # "omar's wrong, he meant robot 10"
    # "the robot 3 rule should say ..."
    text = which.RULE_OF_IDS.sub(r"the \g<rule> for \g<ids>", text)
    text = ids_the_rule_is_for(text)  # "no, it's robot 4 that must avoid it": "no, robot 4"
    found = _parse_directive(text)
    if found is not None and found.kind in ("cancel", "reverse"):
        return found
    low = _lower(text)
    ref = which.RULE_REF.search(low)
    if ref is None:
        return described(low, found) if found is not None else None  # "to the depot ban"
    aimed = _parse_directive(_spaced(low[: ref.start()] + " " + low[ref.end() :]))
    if aimed is None:  # "make the second one robot 2": as "make that robot 2"
        aimed = _parse_directive(_spaced(low[: ref.start()] + " that " + low[ref.end() :]))
    if aimed is None or aimed.kind in ("cancel", "reverse"):
        return found
    target = int(ref["n"]) if ref["n"] else which.PLACES_IN_LIST.get(ref["ord"], -1)
    return replace(aimed, target=target)  # "correction on the first rule: add robot 8"


def _spaced(text: str) -> str:
    return re.sub(r"\s+", " ", text).strip()


def _parse_directive(text: str) -> Directive | None:
    """:func:`parse_directive` without the rule a correction names."""
    low = _lower(text).strip()
    star = re.match(r"\*+(?=\w)", low)  # "*depot 2": the ids meant, written after a star
    starred = re.search(r"(?<=\w)\*+[\s.!]*$", low)  # "depot 2*"
    if starred and not star and mentions(low) and only_ids(low[: starred.start()]):
        return Directive("replace", body=low, new=mentions(low))
    if star and mentions(low) and only_ids(low[star.end() :]):
        return Directive("replace", body=low, new=mentions(low))
    if star and not mentions(low):
        return bare_numbers(low[star.end() :])  # "*2"
    undone = parse_undo(low)
    if undone is not None:
        return undone
    lead = cues.INTERJECTION.match(low).end()  # type: ignore[union-attr]
    apology = cues.SORRY.search(low[:lead]) is not None  # "oops, ..." goes with the interjections
    lead_words = low[:lead]
    low = low[lead:]
    tail = cues.TRAILING_APOLOGY.search(low)
    if tail and mentions(low[: tail.start()]):  # "depot 2, sorry": the apology goes in front
        low, apology = low[: tail.start()], True
    weak_tail = cues.TRAILING_WEAK.search(low)
    head = low[: weak_tail.start()].strip() if weak_tail else ""
    said_bare = swaps.BARE.match(head) or swaps.BARE_IDS.match(head) or RANGE_END.match(head)
    if weak_tail and ((mentions(head) and only_ids(head)) or said_bare):  # "through 4 actually"
        low, apology = low[: weak_tail.start()], True  # "only task 3, actually"
    never = swaps.NEVER_MIND_IDS.match(low)
    if never and mentions(never["rest"]) and only_ids(never["rest"]):
        news = shifted(mentions(never["rest"]), never.start("rest"))  # "never mind, depot 2"
        return Directive("replace", body=low, new=news)
    found = mentions(low)
    one_kind = len(found) == 1 or all(m.kind == "robot" for m in found)
    if re.search(r"\balso\W*$", lead_words) and found and one_kind and only_ids(low):
        return Directive("widen", body=low, new=found)  # "oh also robot 5"
    bare = swaps.BARE_IDS.match(low) or swaps.BARE.match(low)
    if re.search(r"\balso\W*$", lead_words) and not found and bare:
        ids = tuple(int(n) for n in re.findall(r"\d+", low))  # "also 4 and 5": of the list's kind
        return Directive("widen", body=low, new=(Mention(BARE_KIND, ids, 0, 0),))
    rest = low
    while (weak := cues.WEAK.match(rest) or NO.match(rest) or _WAIT.match(rest)) and weak.end():
        rest = rest[weak.end() :].lstrip(" ,")  # "actually no, forget it": the cancel it leads
    if rest != low and (cues.CANCEL_STRONG.match(rest) or cues.CANCEL_WEAK.match(rest)):
        low = rest
    stripped = low
    while (cue_at := cues.STRONG.match(stripped) or cues.WEAK.match(stripped)) and cue_at.end():
        stripped = stripped[cue_at.end() :].lstrip(" ,")
    reorder = parse_reorder(stripped.strip())  # "swap the depots", "no - task 2 comes first"
    if reorder is not None:
        return reorder
    digits = bool(re.search(r"\d", low))
    turned = cues.REVERSE.search(low)
    then = (
        re.compile(r"\s*(?::|;|,|\s[-\u2013\u2014]\s)\s*").search(low, turned.end())
        if turned
        else None
    )
    put = parse_reorder(low[then.end() :].strip(" .!")) if then and digits else None
    if put is not None and put.put:  # "i had that backwards: task 4 goes first"
        return put
    meant_rule = low[then.end() :].strip(" .!") if then and digits else ""
    meant_ids = mentions(meant_rule)  # "i had the chain backwards: it's task 11, then task 10,
    if len(meant_ids) >= 2 and cues.RULE_VERB.search(meant_rule):  # then task 12": restated
        return Directive("restate", body=meant_rule + ".", new=meant_ids, about=meant_ids)
    if cues.REVERSE.search(low) and (
        not digits or cues.STRONG.match(low) or low.startswith("i had")
    ):
        plural = re.search(r"\btasks\b(?!\s*#?\d)", low)  # "i had the tasks backwards"
        family = "sequential" if which.ORDERING.search(low) or plural else ""
        first = bool(which.FIRST.search(low) or re.search(r"\bthe first one\b", low))
        every = re.search(r"\b(?:both|all)\b", low) is not None  # "both are the wrong way round"
        ends = re.search(r"\bthe last (?:one|pair|order(?:ing)?)\b", low) is not None
        return Directive(  # "the last one's the other way round": its last precedence
            "reverse", body=low, family=family, first=first, every=every, pair=-1 if ends else None
        )
    named = mentions(low) if digits and cues.REVERSE.search(low) else ()
    if named and all(m.kind == "task" for m in named):  # "the task 3 / task 4 order is backwards"
        rest = _REVERSE_WORDS.sub(" ", cues.REVERSE.sub(" ", mentions_out(low)))
        if not cues.FILLER.sub("", rest).strip():
            return Directive("reverse", body=low, new=named, family="sequential")
    meant = swaps.MEANT_FOR.match(low.rstrip(" .!"))
    if meant and mentions(meant["new"]) and only_ids(meant["new"]):
        news = shifted(mentions(meant["new"]), meant.start("new"))  # "it was meant for robot 9"
        return Directive("replace", body=low, new=news)
    keep = KEEP_ONLY.match(low[(cues.WEAK.match(low) or cues.INTERJECTION.match(low)).end() :])  # type: ignore[union-attr]
    if keep:  # "actually just the first one": the others go
        return Directive("cancel", body=low, part=f"only {keep[1]}")
    numbered = "#" in low or which.ITEM.search(low)  # "strike #2": the rule so numbered
    if not mentions(low) and not numbered and swaps.BARE_NARROW.match(low):  # "scratch 3"
        return bare_narrowing(low)
    if which.RULES_WRONG.match(low):  # "rules 1 and 3 are wrong, drop them"
        return parse_cancel(low)
    struck = struck_out(low)  # "strike the 9, make it 19": no withdrawal
    if struck is not None:
        return struck
    cancel = cues.CANCEL_STRONG.match(low) or cues.CANCEL_WEAK.match(low)
    that = cues.CANCEL_THAT.match(low) if cancel else None
    again = _parse_directive(low[that.end() :]) if that and mentions(low[that.end() :]) else None
    if again is not None and again.kind == "replace":
        return again  # "strike that, i was thinking of robot 5": the ids meant
    if cancel or cues.CANCEL_PASSIVE.search(low):
        return parse_cancel(low)
    everywhere = which.EVERYWHERE.search(low)  # "change depot 1 to depot 2 in both"
    said = low[: everywhere.start()] + low[everywhere.end() :] if everywhere else low
    said = which.IN_THE_ABOVE.sub("", said)  # "replace depot 1 with depot 2 in the above"
    change = swaps.CHANGE.match(said) or swaps.WAS_WRONG.match(said) or swaps.SHOULD_BE.match(said)
    change = change or swaps.SAID_MEANT.match(said) or swaps.ARROW.match(said)
    change = change or swaps.FINE_NOT.match(said) or swaps.FOR_READ.match(said)
    change = change or swaps.READ_FOR.match(said) or swaps.SED.match(said)
    wrong_about = wrong_about_ids(said)  # "i was wrong about robot 2(, it's robot 3)"
    if wrong_about is not None:
        return wrong_about
    if change:  # "change robot 3 to robot 4", "robot 4 should be robot 5"
        olds, news = mentions(change["old"]), mentions(change["new"])
        about = rule_about(change["old"], change["new"])
        if about is not None:  # "the ban on robot 3 should be on depot 2 instead"
            return Directive("replace", body=said, new=shifted(news, change.start("new")),
                             about=about)  # fmt: skip
        tasks = all(m.kind == "task" for m in (*olds, *news))  # "task 3 -> task 5": an order
        arrow = change.re is swaps.ARROW
        numbers = [re.fullmatch(r"#?(\d{1,3})", change[g].strip(" .!")) for g in ("old", "new")]
        if arrow and tasks:
            olds = news = ()
        elif not olds and not news and all(numbers) and not arrow:  # "i typed 6, meant 16"
            gone, fresh = (Mention(BARE_KIND, (int(n[1]),), 0, 0) for n in numbers if n)
            return Directive("replace", body=low, new=(fresh,), old=(gone,))
        if olds and news and only_ids(change["old"]) and only_ids(change["new"]):
            at = change.start("new")
            olds = shifted(olds, change.start("old"))
            return Directive(
                "replace", body=said, new=shifted(news, at), old=olds, every=bool(everywhere)
            )
    strong = cues.STRONG.match(low)
    cue = strong or cues.WEAK.match(low)
    same = cues.SAME_AS.match(low)
    if same and only_ids(same["new"]) and only_ids(same["ref"]) and mentions(same["new"]):
        refs = shifted(mentions(same["ref"]), same.start("ref"))  # "robot 10, same as robot 11"
        return Directive("widen", body=low, new=mentions(same["new"]), old=refs)
    widen = cue is None and cues.WIDEN.search(low) and mentions(low)
    tasks = any(m.kind == "task" for m in mentions(low))
    if widen and tasks and cues.SAME_WIDEN.search(low):
        widen = False  # "; the same goes for task 6": an order of its own, for the translator
    if widen and only_ids(cues.WIDEN_WORDS.sub(" ", which.DESCRIPTION.sub(" ", low))):
        return Directive("widen", body=low, new=mentions(low))
    if cue is None and re.search(r"\band\W*$", lead_words) and only_ids(low):
        found = mentions(low)  # "And robot 5.": robots for the rule just stated
        if found and all(m.kind == "robot" for m in found):
            return Directive("widen", body=low, new=found)
    if cue is None and cues.SELF_INTERRUPT.search(lead_words) and cues.ORDER_ONLY.match(low):
        return Directive("reverse", body=low)  # "task 7 after task 6. er, before."
    if cue is None:  # "Not robot 4." after a rule: a narrowing without a correction word
        plain = only_with_reason(low)  # "only robot 3, robot 2 is fine"
        plain = plain or narrowing(low) or exempting(low) or x_not_y(low) or instead_ids(low)
        if plain is None and not mentions(low):
            plain = bare_narrowing(low)  # "- except 2", "2 is exempt"
        if plain is None and not mentions(low) and cues.ONLY.match(low):
            plain = bare_numbers(low)  # "only 8 and 10": the whole list they replace
        if plain is None and not mentions(low):
            plain = only_one(low)  # "only 2": the one id meant, for the whole list it ends
        only = re.match(r"(?:only|just)\s+(?!then\b|after\b|before\b|once\b)", low)
        if plain is None and mentions(low) and only and only_ids(low):
            plain = Directive("replace", body=low, new=mentions(low), whole=True)  # "only depot 2"
        instead_of = re.search(r"\b(?:instead of|in place of|rather than)\b", low)
        if plain is None and not mentions(low) and instead_of:
            plain = bare_numbers(low)  # "8 instead of 6"
        so_only = re.search(r",?\s+so\s+(?=(?:only|just)\s)", low)  # "..., so only robot 2"
        if plain is None and so_only and mentions(low[so_only.end() :]):
            rest = low[so_only.end() :]
            if only_ids(rest):
                news = shifted(mentions(rest), so_only.end())
                return Directive("replace", body=low, new=news, whole=True)
        if plain is None and apology and mentions(low) and only_ids(low):
            whole = cues.ONLY.search(low) is not None  # "only task 3, sorry": the whole list
            plain = Directive("replace", body=low, new=mentions(low), whole=whole)
        instead = cues.INSTEAD.search(low) and mentions(low) and RULE_WORD.search(low)
        if plain is None and instead and not cues.ALSO.search(low) and not only_ids(low):
            body = cues.INSTEAD.sub("", low).replace(
                " .", "."
            )  # "robot 4 should avoid depot 2 instead"
            return Directive("restate", body=body, new=mentions(low))
        if (
            plain is None
            and not mentions(low)
            and (apology or cues.SELF_INTERRUPT.search(lead_words))
        ):
            plain = bare_numbers(low)  # "oops, 2 not 3", "er, 2"
        if plain is None:
            plain = rule_not_ids(low)  # "wait, task 3 before task 4, not task 2": the rule again
        interrupted = cues.SELF_INTERRUPT.search(lead_words) and mentions(low) and only_ids(low)
        if plain is None and interrupted:  # "hold on, that's task 13"
            plain = Directive("replace", body=low, new=mentions(low), whole=True)
        rule = plain is None and apology and mentions(low) and RULE_WORD.search(low)
        if rule and not cues.ALSO.search(low) and not only_ids(low):
            return Directive("restate", body=low, new=mentions(low))  # "oops, <the rule>"
        halt = plain is None and bool(cues.SELF_INTERRUPT.search(lead_words))
        halt = halt and bool(cues.RULE_VERB.search(low))
        halt = halt and not cues.PERMITS.search(
            low
        )  # "oh wait, robot 1 is allowed in depot 2": a lift
        if halt and mentions(low) and not cues.ALSO.search(low) and not only_ids(low):
            found = mentions(low)  # "wait, task 4 before task 10": the rule it shares ids with
            return Directive("restate", body=low, new=found, about=found)
        return plain
    body = low[cue.end() :].strip()
    body = body[which.ABOUT_RULE.match(body).end() :]  # type: ignore[union-attr]
    also = cues.ALSO.search(body)  # before "also" goes with the interjections
    while True:  # "no, make that robot 11", "sorry, I meant ...": one correction
        body = body[cues.INTERJECTION.match(body).end() :]  # type: ignore[union-attr]
        more = cues.STRONG.match(body) or cues.WEAK.match(body)
        if more is None or not more.end():
            break
        strong = strong or cues.STRONG.match(body)
        body = body[more.end() :].strip()
    wrong = (
        swaps.WAS_WRONG.match(body) or swaps.SAID_MEANT.match(body) or swaps.FINE_NOT.match(body)
    )
    wrong = wrong or swaps.SHOULD_BE.match(body)  # "small fix: robot 8 should be robot 6"
    if wrong and only_ids(wrong["old"]) and only_ids(wrong["new"]):
        olds, news = mentions(wrong["old"]), mentions(wrong["new"])  # "task 3 was wrong, task 8"
        if olds and news:
            return Directive("replace", body=body, new=shifted(news, wrong.start("new")), old=olds)
    found = mentions(body)
    if not found:
        if cues.ORDER_ONLY.match(body):  # "task 4 after task 9 - sorry, I mean before"
            return Directive("reverse", body=body)
        # "make it 13", "sorry, 13 not 3": ids of the kind they replace; "actually no, 7 is exempt"
        return bare_numbers(body) or bare_narrowing(body)
    narrowed = narrowing(body) or exempting(body)  # "actually robot 6 is fine"
    if narrowed is not None and narrowed.kind == "narrow" and cues.EXCEPT_LEAD.match(body):
        return replace(narrowed, exception=True)  # "sorry, except robot 3"
    if narrowed is not None:
        return narrowed
    mixed = replace_and_widen(body, found)
    if mixed is not None:
        return mixed
    if (also or cues.ALSO.search(body)) and only_ids(
        cues.WIDEN_WORDS.sub(" ", which.DESCRIPTION.sub(" ", body))
    ):
        return Directive("widen", body=body, new=found)  # "actually also robot 8"
    old = _old_word(body)
    if old:
        at = old.end()
        after = body[at:]
        if body[: old.start()].strip(" ,") == "":  # "not Y but X" / "not Y, X"
            cut = re.search(r"\bbut\b|,", after)
            olds = mentions(after[: cut.start()] if cut else after)
            news = shifted(mentions(after[cut.end() :]), at + cut.end()) if cut else ()
        else:  # "X, not Y" / "X instead of Y"
            news, olds = mentions(body[: old.start()]), mentions(after)
            bare = re.fullmatch(r"\s*#?(\d{1,3})[\s.!]*", after)
            if news and bare:  # "task 31 not 30": the old id of the (last) new one's kind
                olds = (Mention(news[-1].kind, (int(bare[1]),), at, at + len(after)),)
            head = body[: old.start()].strip(" ,")
            if len(news) > 1 and olds and cues.RULE_VERB.search(mentions_out(head)):
                # "task 3 before 4, not 2"
                return Directive("restate", body=head + ".", new=news, old=olds)
        if news and olds:  # "robot 5 instead of robot 2 for both (of those)": in each rule
            each = which.EVERYWHERE.search(body) or _BOTH_OF_THOSE.search(body)
            return Directive("replace", body=body, new=news, old=olds, every=each is not None)
        return None
    everywhere = which.EVERYWHERE.search(body)  # "i meant robot 3 for both (depot bans)"
    if only_ids(body[: everywhere.start()] + body[everywhere.end() :] if everywhere else body):
        return Directive(  # the new ids stand for the whole list they replace ("make that depot 2")
            "replace", body=body, new=found, whole=True, every=everywhere is not None
        )
    just = re.match(r"(?:only|just)\s+", body)  # "sorry, only before task 3": the whole list
    said = body[just.end() :] if just else body
    relation = cues.RELATION.match(said)
    if relation and only_ids(said[relation.end() :]):
        word = re.match(r"\W*(?:it'?s\s+|it\s+is\s+|that'?s\s+)?(before|after)\b", said)
        side = word[1] if word else ""  # "sorry, before task 4": the order word too
        return Directive(
            "replace", body=body, new=found, relation=side, whole=just is not None
        )  # "no wait, after task 2"
    can_but = swaps.IT_CAN_BUT.match(body)  # "i mean it can, but robot 5 can't"
    if can_but and mentions(can_but["new"]) and only_ids(can_but["new"]):
        new = shifted(mentions(can_but["new"]), can_but.start("new"))
        return Directive("replace", body=body, new=new, whole=True)
    last = _LAST_PART.split(body)[-1]  # "my mistake, i was looking at the wrong sheet - depot 2"
    if last != body and mentions(last) and only_ids(last):
        return Directive("replace", body=last, new=mentions(last), whole=True)
    short = _ELLIPSIS.sub("", body)  # "correction: only robot 1 must": the ids alone
    if short != body and mentions(short) and only_ids(short):
        return Directive("replace", body=short, new=mentions(short), whole=True)
    sorry = (apology or cues.SORRY.match(low) is not None) and not cues.ALSO.search(body)
    if (strong or sorry or cues.INSTEAD.search(body)) and cues.RULE_VERB.search(body):
        return Directive("restate", body=cues.INSTEAD.sub("", body).replace(" .", "."), new=found)
    only = re.match(r"(?:only|just)\s+", body)
    named = mentions(tasks_named(body)) if only else ()  # "... before 19": task 19
    others = named[1:] if only and named[0].start == only.end() else ()
    if others and cues.RULE_VERB.search(body):  # "actually only tasks 10 and 12 need to be done
        return Directive("restate", body=body, new=others, about=others)  # before task 19"
    return None


#: "no wait, scrap that": the hesitation before a withdrawal.
_WAIT = re.compile(r"(?:wait|hold on|hang on)\b[\s,.!-]*")

#: "put robot 5 on both of those instead of robot 2": the rules the fix is for, all of them.
_BOTH_OF_THOSE = re.compile(r"\b(?:both|all|each) of (?:those|them|these)\b")

#: Where a correction's explanation ends and the ids meant follow ("..., it's depot 2").
_LAST_PART = re.compile(r"\s[-\u2013\u2014]+\s|:\s|;\s")

#: The verb of a rule left unsaid after its ids ("only robot 1 must", "robot 3 should too").
_ELLIPSIS = re.compile(
    r"\s+(?:must|should|has to|have to|needs? to|can'?t|cannot|mustn'?t|shouldn'?t|is|are|does"
    r"|do)(?:\s+(?:not|stay away|keep out|stay out|avoid it|keep away|stay clear))?[\s.!]*$"
)


#: The words around the tasks of a reversal that names them ("the task 3 / task 4 ordering is
#: the wrong way round").
_REVERSE_WORDS = re.compile(
    r"\b(?:the|ordering|order|precedence|sequence|rule|one|is|are|was|were|between|of|for|with"
    r"|in|round|around|got|have|i|had|it|that|those)\b|/"
)
