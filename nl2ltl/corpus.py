"""The mission-rule corpus: clause sets rendered into English by a domain grammar (no LLM).

Every row is a pure function of ``(seed, split, index)``. A row is drawn in three steps:

1. an environment in the paper's Table I ranges (3-6 depots, 15-100 tasks, 3-6 species of 3-6
   robots each);
2. rule statements ("groups"): a *safety* group (robots R, forbidden places P), a *sequential*
   group (tasks A that must be done before tasks B) or a *chain* (tasks c1, c2, ... in execution
   order), checked so that no clause repeats and the precedences have no cycle;
3. English text from the tables below: an idiom per group, a style frame per sentence, list and
   noun variants, and (in hard rows) distractors that state no constraint.

Besides the paper's chat rows, each row carries the character span and *role* of every number of
its text, so that a translator can be trained to tag numbers. The answer is a function of the
tagged numbers alone (:func:`groups_from_spans` then :func:`expand`):

>>> env = Environment(num_agents=9, num_tasks=15, num_depots=3)
>>> # "Task 5 is off limits to robots 3 and 4":
>>> expand([[("task", 5), ("robot", 3), ("robot", 4)]], env)
[{'type': 'safety', 'agent_id': 3, 'node_id': 8}, {'type': 'safety', 'agent_id': 4, 'node_id': 8}]
>>> expand([[("chain", 8), ("chain", 9), ("chain", 10)]], env)  # "task 8, then 9, then 10"
... # doctest: +NORMALIZE_WHITESPACE
[{'type': 'sequential', 'predecessor_task_id': 8, 'successor_task_id': 9},
 {'type': 'sequential', 'predecessor_task_id': 9, 'successor_task_id': 10}]

Idioms whose ``marker`` string is in :data:`HELD_OUT` never occur in train rows; about a third of
the simple and hard test rows use at least one of them (``meta["held_out"]``).
"""

from __future__ import annotations

import argparse
import itertools
import json
import random
import re
import sys
from collections.abc import Collection, Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType
from typing import Any, Protocol, TypeVar

from nl2ltl.schema import Environment, TranslationError, canonical_json, chat_row, clause_to_ltl

__all__ = [
    "HELD_OUT",
    "IDIOMS",
    "ROLES",
    "SPLITS",
    "STYLES",
    "expand",
    "generate_rows",
    "groups_from_spans",
    "main",
    "test_split",
    "write_corpus",
]

SPLITS = ("train", "simple", "hard")
STYLES = ("formal", "casual", "urgent", "explanatory", "brief")
ROLES = ("robot", "task", "depot", "node", "pred", "succ", "chain", "none")
_CODE = {"formal": "f", "casual": "c", "urgent": "u", "explanatory": "e", "brief": "b"}
_PLACE_ROLES = frozenset({"task", "depot", "node"})

# --------------------------------------------------------------------------------------------
# Grammar tables. Slots in templates: {R} robots, {P} forbidden places, {A} tasks done first,
# {B} tasks that wait; "/or" lets a list be joined with "or" (only where a negation scopes over
# it: "must never enter task 3 or 4"); {one|many:X} picks a word by the size of list X.
# A template that starts with a slot is a statement ("robot 3 must ..."), one that starts with
# a verb of _IMPERATIVE a command; only statements follow "that", only commands "please".
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class _Idiom:
    """One way to state a safety or sequential rule; ``marker`` is set iff it is held out."""

    id: str
    full: tuple[str, ...]
    brief: tuple[str, ...] = ()
    styles: str = "fcue"  # the non-brief styles that may use ``full``
    marker: str | None = None
    reasoned: bool = False  # the template gives its own reason: no explanatory frame


def _idiom(
    id: str,
    full: Sequence[str],
    brief: Sequence[str] = (),
    *,
    styles: str = "fcue",
    marker: str | None = None,
    reasoned: bool = False,
) -> _Idiom:
    return _Idiom(id, tuple(full), tuple(brief), styles, marker, reasoned)


_SAFETY = (
    _idiom(
        "safety.never",
        [
            "{R} must never visit {P/or}",
            "{R} should never go to {P/or}",
            "{R} may never enter {P/or}",
            "{R} can never be sent to {P/or}",
        ],
        ["{R}: never {P/or}", "{R} never to {P/or}"],
    ),
    _idiom(
        "safety.must_not",
        ["{R} must not enter {P/or}", "{R} must not visit {P/or}", "{R} must not go to {P/or}"],
        ["{R} must not enter {P/or}", "{R}: must not visit {P/or}"],
    ),
    _idiom(
        "safety.may_not",
        ["{R} may not enter {P/or}", "{R} may not be sent to {P/or}", "{R} may not visit {P/or}"],
        ["{R} may not enter {P/or}"],
    ),
    _idiom(
        "safety.keep_away",
        ["{R} must keep away from {P}", "keep {R} away from {P}", "{R} should keep away from {P}"],
        ["{R}: keep away from {P}", "keep {R} away from {P}"],
    ),
    _idiom(
        "safety.banned",
        ["{R} {is|are:R} banned from {P}", "{R} {is|are:R} banned from entering {P}"],
        ["{R} banned from {P}"],
    ),
    _idiom(
        "safety.stay_out",
        ["{R} must stay out of {P}", "{R} should stay out of {P}"],
        ["{R}: stay out of {P}"],
    ),
    _idiom(
        "safety.not_allowed",
        [
            "{R} {is|are:R} not allowed to enter {P/or}",
            "{R} {is|are:R} not allowed at {P/or}",
            "{R} {is|are:R} not allowed to go to {P/or}",
        ],
        ["{R} not allowed at {P/or}"],
    ),
    _idiom(
        "safety.forbidden",
        [
            "{R} {is|are:R} forbidden to go to {P/or}",
            "{R} {is|are:R} forbidden from visiting {P/or}",
            "{R} {is|are:R} forbidden to enter {P/or}",
        ],
        ["{R} forbidden at {P/or}"],
    ),
    _idiom(
        "safety.avoid",
        ["{R} must avoid {P}", "{R} should avoid {P}", "{R} {has|have:R} to avoid {P}"],
        ["{R}: avoid {P}", "{R} avoid {P}"],
    ),
    _idiom(
        "safety.off_limits",
        ["{P} {is|are:P} off limits to {R}", "{P} {is|are:P} off-limits for {R}"],
        ["{P}: off limits to {R}", "{P} off-limits for {R}"],
    ),
    _idiom(
        "safety.set_foot",
        ["{R} should never set foot in {P/or}", "{R} must never set foot in {P/or}"],
    ),
    _idiom(
        "safety.no_access",
        ["{R} {has|have:R} no access to {P}", "no access to {P} for {R}"],
        ["{R}: no access to {P}", "no access to {P} for {R}"],
    ),
    _idiom(
        "safety.keep_clear",
        ["keep {R} clear of {P}", "{R} must be kept clear of {P}"],
        ["keep {R} clear of {P}"],
    ),
    _idiom(
        "safety.do_not_send",
        [
            "do not send {R/or} to {P/or}",
            "never send {R/or} to {P/or}",
            "don't send {R/or} to {P/or}",
        ],
        ["don't send {R/or} to {P/or}"],
    ),
    _idiom(
        "safety.no_circumstances",
        [
            "under no circumstances may {R} enter {P/or}",
            "under no circumstances should {R} visit {P/or}",
        ],
        styles="fue",
    ),
    _idiom(
        "safety.not_permitted",
        ["{R} {is|are:R} not permitted to enter {P/or}", "{R} {is|are:R} not permitted at {P/or}"],
        styles="fue",
    ),
    _idiom("safety.closed_to", ["{P} {is|are:P} closed to {R}"], ["{P} closed to {R}"]),
    _idiom(
        "safety.prohibited",
        ["{R} {is|are:R} prohibited from entering {P/or}", "entry to {P} is prohibited for {R}"],
        ["{R} prohibited from {P}"],
        styles="fue",
    ),
    _idiom(
        "safety.no_entry",
        ["no entry to {P} for {R}", "there is no entry to {P} for {R}"],
        ["no entry to {P} for {R}", "{R}: no entry to {P}"],
    ),
    _idiom(
        "safety.let_near",
        ["don't let {R} near {P}", "don't let {R} anywhere near {P}", "{R} shouldn't go near {P}"],
        styles="c",
    ),
    _idiom("safety.cant_go", ["{R} can't go to {P/or}", "{R} can't go into {P/or}"], styles="c"),
    _idiom("safety.keep_out", ["keep {R} out of {P}"], ["keep {R} out of {P}"], styles="cu"),
    _idiom(
        "safety.so_there",
        [
            "{P} {is|are:P} being repaired, so {R} must stay away from there",
            "the floor at {P} is wet, so {R} should never go there",
            "{P} {has a broken door|have broken doors:P}, so keep {R} out of there",
        ],
        styles="e",
        reasoned=True,
    ),
    # held out: never in train rows
    _idiom(
        "safety.barred",
        ["{R} {is|are:R} barred from {P}", "{R} {is|are:R} barred from entering {P}"],
        ["{R} barred from {P}"],
        marker="barred from",
    ),
    _idiom(
        "safety.steer_clear",
        [
            "{R} must steer clear of {P}",
            "{R} should steer clear of {P}",
            "have {R} steer clear of {P}",
        ],
        ["{R}: steer clear of {P}"],
        marker="steer clear of",
    ),
    _idiom(
        "safety.no_go",
        ["{P} {is a no-go zone|are no-go zones:P} for {R}", "treat {P} as no-go for {R}"],
        ["{P}: no-go for {R}"],
        marker="no-go",
    ),
    _idiom(
        "safety.out_of_bounds",
        ["{P} {is|are:P} out of bounds for {R}", "{P} {is|are:P} out of bounds to {R}"],
        ["{P} out of bounds for {R}"],
        marker="out of bounds",
    ),
    _idiom(
        "safety.kept_out",
        ["{R} must be kept out of {P}", "{R} {is|are:R} to be kept out of {P}"],
        ["{R} kept out of {P}"],
        marker="kept out of",
    ),
)

_PRECEDENCE = (
    _idiom(
        "prec.before",
        [
            "{A} must be completed before {B}",
            "{A} {has|have:A} to be done before {B}",
            "finish {A} before {B}",
            "complete {A} before starting {B}",
        ],
        ["{A} before {B}"],
    ),
    _idiom(
        "prec.after",
        [
            "{B} must come after {A}",
            "{B} can only be done after {A}",
            "do {B} only after {A}",
            "{B} {is|are:B} to be handled after {A}",
        ],
        ["{B} after {A}"],
    ),
    _idiom(
        "prec.prior_to",
        ["{A} must be finished prior to {B}", "complete {A} prior to {B}"],
        ["{A} prior to {B}"],
    ),
    _idiom(
        "prec.only_once",
        [
            "{B} may start only once {A} {is|are:A} done",
            "start {B} only once {A} {is|are:A} finished",
        ],
        ["{B} only once {A} done"],
    ),
    _idiom(
        "prec.not_until",
        [
            "do not start {B} until {A} {is|are:A} complete",
            "{B} must not begin until {A} {has|have:A} been finished",
            "don't start {B} until {A} {is|are:A} done",
        ],
        ["{B} not until {A} done"],
    ),
    _idiom(
        "prec.first_then",
        ["first finish {A}, then start {B}", "first complete {A}, then move on to {B}"],
    ),
    _idiom(
        "prec.depends_on",
        ["{B} {depends|depend:B} on {A}", "{B} {is|are:B} dependent on {A}"],
        ["{B} {depends|depend:B} on {A}"],
    ),
    _idiom(
        "prec.prerequisite",
        [
            "{A} {is a prerequisite|are prerequisites:A} for {B}",
            "{A} {is|are:A} required before {B}",
        ],
        ["{A} prerequisite for {B}"],
    ),
    _idiom(
        "prec.wait_for",
        ["{B} must wait for {A}", "{B} {has|have:B} to wait for {A}"],
        ["{B} {waits|wait:B} for {A}"],
    ),
    _idiom(
        "prec.cannot_start",
        [
            "{B} cannot start before {A} {is|are:A} finished",
            "{B} can't begin before {A} {is|are:A} done",
            "{B} cannot be started before {A} {is|are:A} completed",
        ],
    ),
    _idiom(
        "prec.ahead_of",
        ["do {A} ahead of {B}", "{A} must be handled ahead of {B}"],
        ["{A} ahead of {B}"],
    ),
    _idiom(
        "prec.precede",
        ["{A} must precede {B}", "{A} should precede {B}"],
        ["{A} {precedes|precede:A} {B}"],
    ),
    _idiom(
        "prec.requires_first",
        ["{B} {requires|require:B} {A} to be completed first", "{B} {needs|need:B} {A} done first"],
        ["{B} {needs|need:B} {A} first"],
    ),
    _idiom(
        "prec.blocked_until",
        [
            "{B} {is|are:B} blocked until {A} {is|are:A} complete",
            "{B} {stays|stay:B} blocked until {A} {is|are:A} done",
        ],
        ["{B} blocked until {A} done"],
    ),
    _idiom(
        "prec.wait_till",
        ["{B} {has|have:B} to wait till {A} {is|are:A} done", "get {A} out of the way before {B}"],
        styles="c",
    ),
    _idiom(
        "prec.so_wait",
        [
            "{B} {uses|use:B} the output of {A}, so {it has|they have:B} to wait",
            "{B} {needs|need:B} the parts from {A}, so {it comes|they come:B} later",
        ],
        styles="e",
        reasoned=True,
    ),
    # held out
    _idiom(
        "prec.earlier_than",
        ["{A} must be done earlier than {B}", "{A} {has|have:A} to be finished earlier than {B}"],
        ["{A} earlier than {B}"],
        marker="earlier than",
    ),
    _idiom(
        "prec.contingent_on",
        ["{B} {is|are:B} contingent on {A}", "starting {B} is contingent on {A} being finished"],
        ["{B} contingent on {A}"],
        marker="contingent on",
    ),
    _idiom(
        "prec.hold_off",
        [
            "hold off on {B} until {A} {is|are:A} done",
            "hold off on {B} until {A} {has|have:A} been completed",
        ],
        ["hold off on {B} until {A} done"],
        marker="hold off on",
    ),
    _idiom(
        "prec.in_advance_of",
        ["finish {A} in advance of {B}", "{A} must be completed in advance of {B}"],
        ["{A} in advance of {B}"],
        marker="in advance of",
    ),
)


@dataclass(frozen=True, slots=True)
class _ChainForm:
    """``prefix c1 mid c2 mid ... last cm suffix``; ``items`` says which tasks carry a noun."""

    prefix: str
    mid: str
    last: str
    suffix: str = ""
    items: str = "first"  # "first": the first (the rest maybe bare), "all": every, "list": plural


@dataclass(frozen=True, slots=True)
class _ChainIdiom:
    """One way to state a chain of tasks in execution order."""

    id: str
    full: tuple[_ChainForm, ...]
    brief: tuple[_ChainForm, ...] = ()
    styles: str = "fcue"
    marker: str | None = None
    min_len: int = 2
    reasoned: bool = False


_F = _ChainForm
_CHAIN = (
    _ChainIdiom(
        "chain.then",
        (_F("do ", ", then ", ", then "), _F("process ", ", then ", ", then ")),
        (_F("", ", then ", ", then "),),
    ),
    _ChainIdiom(
        "chain.first_finally",
        (_F("first do ", ", then ", ", and finally "), _F("first ", ", then ", ", and finally ")),
        min_len=3,
    ),
    _ChainIdiom(
        "chain.in_that_order",
        (_F("handle ", ", ", " and ", " in that order", "list"),),
        (_F("", ", ", ", ", " in that order", "list"),),
    ),
    _ChainIdiom(
        "chain.order_listed", (_F("complete ", ", ", " and ", " in the order listed", "list"),)
    ),
    _ChainIdiom(
        "chain.in_sequence",
        (
            _F("run ", ", ", " and ", " in sequence", "list"),
            _F("process ", ", ", " and ", " strictly in sequence", "list"),
        ),
    ),
    _ChainIdiom("chain.followed_by", (_F("do ", ", followed by ", ", followed by ", "", "all"),)),
    _ChainIdiom(
        "chain.start_end", (_F("start with ", ", continue with ", ", and end with ", "", "all"),)
    ),
    _ChainIdiom("chain.after_that", (_F("do ", "; after that, ", "; after that, "),)),
    _ChainIdiom("chain.sequence_is", (_F("the required sequence is ", ", ", ", ", "", "all"),)),
    _ChainIdiom(
        "chain.arrow",
        (),
        (_F("", " -> ", " -> ", "", "all"), _F("sequence: ", " -> ", " -> ", "", "all")),
    ),
    _ChainIdiom(
        "chain.so_line",
        (_F("the line is one-way, so do ", ", then ", ", then "),),
        styles="e",
        reasoned=True,
    ),
    # held out
    _ChainIdiom(
        "chain.and_then",
        (_F("do ", " and then ", " and then "),),
        (_F("", " and then ", " and then "),),
        marker="and then",
    ),
    _ChainIdiom(
        "chain.order_given",
        (
            _F("take ", ", ", " and ", " in the order given", "list"),
            _F("carry out ", ", ", " and ", " in the order given", "list"),
        ),
        marker="in the order given",
    ),
    _ChainIdiom(
        "chain.sequentially",
        (_F("handle ", ", ", " and ", " sequentially, as listed", "list"),),
        marker="sequentially",
    ),
)

_IMPERATIVE = frozenset(
    {"keep", "do", "don't", "never", "finish", "complete", "start", "first", "hold", "have"}
    | {"treat", "get", "handle", "process", "run", "take", "carry"}
)


@dataclass(frozen=True, slots=True)
class _Phrase:
    """A frame, connector, joiner, reason or distractor; ``marker`` is set iff held out.

    Frames and joiners use ``{s}`` (the rule as is), ``{S}`` (capitalised), ``{r}`` (a reason),
    ``{a}`` / ``{b}`` (two rules). Distractors and asides use id slots ({r} robot, {t} / {t2}
    tasks, {d} depot, {p} task or depot) and number slots ({n} reference, {k} quantity, {pct},
    {time}, {cnt_r} / {cnt_t} counts, {c} cargo type); {w} is a number word.
    """

    id: str
    text: str
    styles: str = "fcueb"
    marker: str | None = None
    accepts: str = "any"  # frames: "any", "decl" (a statement), "imp" (a command)
    check: str = ""  # distractors: "pair" (r, p not banned), "free" (t, t2 unordered), "idle"


_P = _Phrase
_FRAMES: Mapping[str, tuple[_Phrase, ...]] = {
    "formal": (
        _P("frame.formal.note_that", "Please note that {s}.", accepts="decl"),
        _P("frame.formal.note", "Note: {S}."),
        _P("frame.formal.rule", "Rule: {S}."),
        _P("frame.formal.effective", "Effective immediately, {s}."),
        _P("frame.formal.please", "Please {s}.", accepts="imp"),
        _P("frame.formal.be_advised", "Be advised that {s}.", accepts="decl", marker="be advised"),
    ),
    "casual": (
        _P("frame.casual.hey", "Hey, {s}, ok?"),
        _P("frame.casual.thanks", "{S}, thanks!"),
        _P("frame.casual.fyi", "Just so you know, {s}."),
        _P("frame.casual.pls", "Pls {s}.", accepts="imp"),
        _P("frame.casual.oh_and", "Oh and {s}."),
        _P("frame.casual.quick_reminder", "Quick reminder: {s}!", marker="quick reminder"),
    ),
    "urgent": (
        _P("frame.urgent.urgent", "URGENT: {S}!"),
        _P("frame.urgent.attention", "Attention: {S}!"),
        _P("frame.urgent.critical", "Critical: {S}."),
        _P("frame.urgent.important", "IMPORTANT: {S}."),
        _P("frame.urgent.top_priority", "Top priority: {S}!", marker="top priority"),
    ),
    "explanatory": (
        _P("frame.explanatory.because_after", "{S}, because {r}."),
        _P("frame.explanatory.because_before", "Because {r}, {s}."),
        _P("frame.explanatory.since", "Since {r}, {s}."),
        _P("frame.explanatory.reason_is", "{S}; the reason is that {r}."),
        _P("frame.explanatory.as", "{S}, as {r}."),
        _P("frame.explanatory.given_that", "Given that {r}, {s}.", marker="given that"),
    ),
    "brief": (
        _P("frame.brief.rule", "Rule: {S}."),
        _P("frame.brief.nb", "NB: {S}.", marker="nb:"),
    ),
}
_END = {"formal": ".", "casual": ".", "urgent": "!", "explanatory": ".", "brief": "."}

# Sentence connectors (before a plain sentence that follows a rule) and joiners of two rules in
# one sentence; semicolons keep the end of one rule's list apart from the next rule.
_CONNECTORS = (
    _P("join.also", "Also, ", "fcue"),
    _P("join.moreover", "Moreover, ", "fe"),
    _P("join.in_addition", "In addition, ", "fue"),
    _P("join.additionally", "Additionally, ", "fe"),
    _P("join.furthermore", "Furthermore, ", "fe"),
    _P("join.plus", "Plus, ", "c"),
    _P("join.and", "And ", "c"),
    _P("join.on_top", "On top of that, ", "fcue", marker="on top of that"),
)
_JOINERS = (
    _P("join.semicolon_also", "{a}; also, {b}", "fcue"),
    _P("join.semicolon", "{a}; {b}", "fcueb"),
    _P("join.semicolon_in_addition", "{a}; in addition, {b}", "fe"),
    _P("join.semicolon_and", "{a}; and {b}", "fcu"),
    _P("join.semicolon_plus", "{a}; plus, {b}", "c"),
)

_REASONS: Mapping[str, tuple[_Phrase, ...]] = {  # no ids, and readable before or after a rule
    "safety": (
        _P("reason", "the floor is wet"),
        _P("reason", "the area is being repainted"),
        _P("reason", "the aisle is blocked by pallets"),
        _P("reason", "the ramp is too steep"),
        _P("reason", "the ceiling is too low"),
        _P("reason", "the zone is reserved for manual picking"),
        _P("reason", "the charging rails are faulty"),
        _P("reason", "maintenance is under way"),
        _P("reason", "the ramp has a {pct}% grade"),
        _P("reason", "the aisle is only {k} cm wide"),
        _P("reason", "the floor carries at most {k} kg"),
    ),
    "order": (
        _P("reason", "the shelves have to be cleared first"),
        _P("reason", "the parts are needed downstream"),
        _P("reason", "that is the assembly sequence"),
        _P("reason", "the customer asked for it"),
        _P("reason", "the aisle would get blocked otherwise"),
        _P("reason", "the pallets are stacked that way"),
        _P("reason", "the truck leaves at {time}"),
        _P("reason", "{k} pallets have to be moved out of the way"),
    ),
}

_GREETINGS = (
    _P("distractor.greeting", "Good morning team!", "fueb"),
    _P("distractor.greeting", "Hi all.", "cueb"),
    _P("distractor.greeting", "Hello everyone.", "fe"),
    _P("distractor.greeting", "Good afternoon, everyone.", "f"),
    _P("distractor.greeting", "Hey crew!", "c"),
    _P("distractor.greeting", "Morning, folks.", "c"),
)
_SIGNOFFS = (
    _P("distractor.signoff", "Thanks!", "cub"),
    _P("distractor.signoff", "Thank you.", "feb"),
    _P("distractor.signoff", "Cheers!", "c"),
    _P("distractor.signoff", "Let me know if anything is unclear.", "fce"),
    _P("distractor.signoff", "Stay safe out there.", "cu"),
    _P("distractor.signoff", "Questions to the ops desk, extension {n}."),
)
_DISTRACTORS = (
    _P("distractor.count", "We have {cnt_r} robots on the floor today."),
    _P("distractor.count", "There are {cnt_t} open tasks right now."),
    _P("distractor.count", "Only {w} depots are staffed this morning."),
    _P("distractor.count", "{cnt_r} robots are online."),
    _P("distractor.count", "We are running {w} robots short today."),
    _P("distractor.time", "The shift starts at {time}."),
    _P("distractor.time", "Please report back by {time}."),
    _P("distractor.time", "The next briefing is at {time}."),
    _P("distractor.time", "Lunch break starts at {time} and lasts {k} minutes."),
    _P("distractor.quantity", "{t} needs {k} crates."),
    _P("distractor.quantity", "{t} has {k} pallets waiting."),
    _P("distractor.quantity", "{d} is at {pct}% capacity."),
    _P("distractor.quantity", "{d} holds {k} boxes of cargo type {c}."),
    _P("distractor.status", "{r} is charging at {pct}%."),
    _P("distractor.status", "{r} is back from maintenance."),
    _P("distractor.status", "{r} just finished {t}.", check="idle"),
    _P("distractor.status", "The battery of {r} is at {pct}%."),
    _P("distractor.permission", "{r} may visit {p}.", check="pair"),
    _P("distractor.permission", "{r} is allowed to go to {p}.", check="pair"),
    _P("distractor.permission", "{r} can use {p} as usual.", check="pair"),
    _P("distractor.permission", "{p} is open to {r}.", check="pair"),
    _P("distractor.preference", "{r} prefers {p}.", check="pair"),
    _P("distractor.preference", "{r} usually starts at {d}.", check="pair"),
    _P("distractor.preference", "It would be nice if {r} handled {t}.", check="pair"),
    _P("distractor.lifted", "The ban on {r} at {p} has been lifted.", check="pair"),
    _P("distractor.lifted", "{r} may enter {p} again.", check="pair"),
    _P("distractor.lifted", "{t} no longer has to wait for {t2}.", check="free"),
    _P("distractor.any_order", "{t} and {t2} can be done in any order.", check="free"),
    _P("distractor.any_order", "The sequence of {t} and {t2} does not matter.", check="free"),
    # held out
    _P(
        "distractor.cleared",
        "{r} is cleared to visit {p}.",
        check="pair",
        marker="cleared to visit",
    ),
    _P(
        "distractor.feel_free",
        "Feel free to send {r} to {p}.",
        check="pair",
        marker="feel free to send",
    ),
)
_ASIDES_AFTER = (
    _P("aside.ticket", " (ticket {n})"),
    _P("aside.memo", " as per memo {k}"),
    _P("aside.report", " (see incident report {n})"),
    _P("aside.change", " per change request {n}"),
)
_ASIDES_BEFORE = (
    _P("aside.briefing", "As discussed at the {time} briefing, "),
    _P("aside.check", "Following the {time} safety check, "),
)
_NUMBER_RANGES = {"n": (100, 10000), "k": (2, 41), "pct": (5, 100), "c": (0, 5)}
_NUMBER_WORDS = ("two", "three", "four", "five", "six")

# Nouns: (form, word, weight); forms "word" ("robot 3"), "prefix" ("R3"), "hash" ("robot #3"),
# "no" ("robot no. 3", singular only). A word is never used for two kinds of thing.
_Form = tuple[str, str]
_NOUNS: Mapping[str, tuple[tuple[str, str, float], ...]] = {
    "robot": (
        ("word", "robot", 5),
        ("word", "bot", 2),
        ("word", "unit", 1.5),
        ("word", "vehicle", 1),
        ("word", "AGV", 1.5),
        ("word", "agent", 1),
        ("prefix", "R", 2),
        ("hash", "robot", 0.6),
        ("no", "robot", 0.4),
    ),
    "task": (
        ("word", "task", 6),
        ("word", "job", 2),
        ("word", "delivery point", 1),
        ("word", "order", 1),
        ("prefix", "T", 2),
        ("hash", "task", 0.6),
        ("no", "task", 0.4),
    ),
    "depot": (
        ("word", "depot", 6),
        ("word", "warehouse", 1.5),
        ("word", "base", 1),
        ("word", "hub", 1.5),
        ("prefix", "D", 2),
        ("hash", "depot", 0.4),
        ("no", "depot", 0.3),
    ),
    "node": (("word", "node", 1),),
}
_BRIEF_NOUNS: Mapping[str, tuple[tuple[str, str, float], ...]] = {
    "robot": (("prefix", "R", 6), ("word", "robot", 1), ("word", "bot", 1), ("hash", "robot", 0.5)),
    "task": (("prefix", "T", 6), ("word", "task", 1), ("word", "job", 1), ("hash", "task", 0.5)),
    "depot": (("prefix", "D", 6), ("word", "depot", 1), ("word", "hub", 1)),
    "node": (("word", "node", 1),),
}


class _Marked(Protocol):
    @property
    def id(self) -> str: ...

    @property
    def marker(self) -> str | None: ...


def _all_entries() -> Iterator[_Marked]:
    yield from _SAFETY
    yield from _PRECEDENCE
    yield from _CHAIN
    for frames in _FRAMES.values():
        yield from frames
    for table in (_CONNECTORS, _JOINERS, _GREETINGS, _SIGNOFFS, _DISTRACTORS):
        yield from table
    yield from _ASIDES_AFTER
    yield from _ASIDES_BEFORE


IDIOMS: Mapping[str, str | None] = MappingProxyType({e.id: e.marker for e in _all_entries()})
"""Every idiom, frame, connector and distractor id of the grammar -> its held-out marker or None."""

HELD_OUT: frozenset[str] = frozenset(m for m in IDIOMS.values() if m is not None)
"""The strings (matched case-insensitively) of the held-out idioms: never in a train row's text."""

# --------------------------------------------------------------------------------------------
# Roles and expansion
# --------------------------------------------------------------------------------------------

Mention = tuple[str, int]


def expand(groups: Sequence[Sequence[Mention]], env: Environment) -> list[dict[str, Any]]:
    """The clauses of rule statements given as ``(role, id)`` mentions in text order.

    A safety group (robots and places) gives one clause per robot and place, robot-major; a
    sequential group (``pred`` and ``succ`` tasks) one per pred and succ, pred-major; a chain
    (``chain`` tasks) one per consecutive pair. The answer is the groups' clauses in order.

    Args:
        groups: per rule statement, its ``(role, id)`` mentions in order of mention; roles are
            those of :data:`ROLES` except ``"none"``.
        env: the environment, for the node ids of depots and tasks.

    Returns:
        The clause objects of the paper's schema.

    Raises:
        TranslationError: a group mixes families, lacks a needed role, or is a one-task chain.
    """
    out: list[dict[str, Any]] = []
    for i, group in enumerate(groups):
        roles = {role for role, _ in group}
        ids = {role: [n for r, n in group if r == role] for role in roles}
        if roles and roles <= {"robot"} | _PLACE_ROLES:
            robots = ids.get("robot", [])
            places = [_node(role, n, env) for role, n in group if role in _PLACE_ROLES]
            if not robots or not places:
                raise TranslationError(f"group {i}: a safety rule needs a robot and a place")
            out += [{"type": "safety", "agent_id": r, "node_id": p} for r in robots for p in places]
        elif roles and roles <= {"pred", "succ"}:
            preds, succs = ids.get("pred", []), ids.get("succ", [])
            if not preds or not succs:
                raise TranslationError(f"group {i}: a sequential rule needs a pred and a succ")
            out += [_sequential(a, b) for a in preds for b in succs]
        elif roles == {"chain"}:
            chain = ids["chain"]
            if len(chain) < 2:
                raise TranslationError(f"group {i}: a chain needs at least two tasks")
            out += [_sequential(a, b) for a, b in itertools.pairwise(chain)]
        else:
            raise TranslationError(f"group {i}: roles {sorted(roles)} do not form one rule")
    return out


def _node(role: str, n: int, env: Environment) -> int:
    return n if role in ("depot", "node") else env.num_depots + n


def _sequential(a: int, b: int) -> dict[str, Any]:
    return {"type": "sequential", "predecessor_task_id": a, "successor_task_id": b}


def groups_from_spans(text: str, spans: Sequence[Mapping[str, Any]]) -> list[list[Mention]]:
    """The rule statements of a row: its non-``none`` spans, grouped, in order of mention.

    Args:
        text: the command.
        spans: the row's spans (``start``, ``end``, ``role``, ``group``).

    Returns:
        Per group (0, 1, ...), its ``(role, id)`` mentions in text order; ready for :func:`expand`.

    Raises:
        TranslationError: a span is not a number of ``text``, or the groups are not numbered
            0, 1, ... in order of first mention.
    """
    groups: dict[int, list[Mention]] = {}
    for span in sorted(spans, key=lambda s: s["start"]):
        digits = text[span["start"] : span["end"]]
        if not digits.isdigit():
            raise TranslationError(f"span {span['start']}:{span['end']} is not a number")
        if span["role"] != "none":
            groups.setdefault(span["group"], []).append((span["role"], int(digits)))
    if list(groups) != list(range(len(groups))):
        raise TranslationError(f"groups {list(groups)} are not numbered in order of mention")
    return list(groups.values())


# --------------------------------------------------------------------------------------------
# Rule statements
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class _Group:
    """A rule statement: ``family`` "safety" / "sequential" / "chain" and its mentions."""

    family: str
    first: tuple[Mention, ...]  # robots, preds or the chain
    second: tuple[Mention, ...] = ()  # places or succs

    @property
    def mentions(self) -> list[Mention]:
        return [*self.first, *self.second]


_T = TypeVar("_T")
_M = TypeVar("_M", bound=_Marked)


def _weighted(rng: random.Random, table: Sequence[tuple[_T, float]]) -> _T:
    return rng.choices([v for v, _ in table], weights=[w for _, w in table])[0]


_SHAPES = {  # (first, second) list sizes and weights
    "simple": ((1, 1, 8.0), (1, 2, 1.0), (2, 1, 1.0)),
    "hard": (
        (1, 1, 6.0),
        (1, 2, 2.0),
        (2, 1, 2.0),
        (1, 3, 0.7),
        (3, 1, 0.7),
        (2, 2, 0.6),
        (2, 3, 0.2),
        (3, 2, 0.2),
    ),
}


class _Plan:
    """The rule statements of one row, kept free of repeated clauses and precedence cycles."""

    def __init__(self, rng: random.Random, env: Environment) -> None:
        self.rng = rng
        self.env = env
        self.groups: list[_Group] = []
        self.banned: set[tuple[int, int]] = set()  # (robot, node)
        self.after: dict[int, set[int]] = {}  # task -> tasks that wait for it

    def reaches(self, a: int, b: int) -> bool:
        """Whether task ``b`` must wait (directly or not) for task ``a``."""
        seen, todo = {a}, [a]
        while todo:
            for nxt in self.after.get(todo.pop(), ()):
                if nxt == b:
                    return True
                if nxt not in seen:
                    seen.add(nxt)
                    todo.append(nxt)
        return False

    def add(self, level: str, budget: int) -> int:
        """Draw and add one group of at most ``budget`` clauses; its number of clauses, or 0."""
        rng, env = self.rng, self.env
        kinds = (("safety", 0.55), ("sequential", 0.35), ("chain", 0.1))
        if level == "hard":
            kinds = (("safety", 0.4), ("sequential", 0.35), ("chain", 0.25))
        family = _weighted(rng, kinds)
        if family == "chain":
            longest = min(budget + 1, 3 if level == "simple" else 5)
            if longest < 2:
                return 0
            m = _weighted(rng, [(k, 3.0 if k == 3 else 1.0) for k in range(2, longest + 1)])
            tasks = rng.sample(range(env.num_tasks), m)
            return self._order(_Group("chain", tuple(("chain", t) for t in tasks)), tasks, [])
        shapes = [((a, b), w) for a, b, w in _SHAPES[level] if a * b <= budget]
        na, nb = _weighted(rng, shapes)
        if family == "sequential":
            tasks = rng.sample(range(env.num_tasks), na + nb)
            preds, succs = tasks[:na], tasks[na:]
            group = _Group(
                "sequential", tuple(("pred", a) for a in preds), tuple(("succ", b) for b in succs)
            )
            return self._order(group, [], [(a, b) for a in preds for b in succs])
        robots = rng.sample(range(env.num_agents), na)
        places: list[Mention] = []
        nodes: set[int] = set()
        for _ in range(nb):
            role = _weighted(rng, (("task", 0.6), ("depot", 0.37), ("node", 0.03)))
            limit = {"task": env.num_tasks, "depot": env.num_depots, "node": env.num_nodes}[role]
            n = rng.randrange(limit)
            if _node(role, n, env) in nodes:
                return 0
            nodes.add(_node(role, n, env))
            places.append((role, n))
        pairs = {(r, v) for r in robots for v in nodes}
        if pairs & self.banned:
            return 0
        self.banned |= pairs
        self.groups.append(_Group("safety", tuple(("robot", r) for r in robots), tuple(places)))
        return len(pairs)

    def _order(self, group: _Group, chain: list[int], pairs: list[tuple[int, int]]) -> int:
        pairs = pairs or list(itertools.pairwise(chain))
        added: list[tuple[int, int]] = []
        for a, b in pairs:
            if b in self.after.get(a, ()) or self.reaches(b, a):
                for x, y in added:  # undo this group's edges
                    self.after[x].discard(y)
                return 0
            self.after.setdefault(a, set()).add(b)
            added.append((a, b))
        self.groups.append(group)
        return len(pairs)


# --------------------------------------------------------------------------------------------
# Rendering
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class _Num:
    """A number of the text: its digits, role and group (-1 for role "none")."""

    digits: str
    role: str = "none"
    group: int = -1


_Seg = str | _Num
_SLOT = re.compile(r"\{([^{}]+)\}")
_EMPHASIS = re.compile(r"\b(never|not|must)\b")


def _capitalise(segs: list[_Seg]) -> list[_Seg]:
    for i, seg in enumerate(segs):
        if isinstance(seg, _Num):
            return segs
        for j, ch in enumerate(seg):
            if ch.isalpha():
                return [*segs[:i], seg[:j] + ch.upper() + seg[j + 1 :], *segs[i + 1 :]]
    return segs


def _kind_of(template: str) -> str:
    if template.startswith("{"):
        return "decl"
    return "imp" if template.split(" ", 1)[0] in _IMPERATIVE else "other"


class _Row:
    """Renders one row: owns its random stream, environment, style and held-out policy."""

    def __init__(
        self, rng: random.Random, env: Environment, style: str, level: str, held_out: str
    ) -> None:
        self.rng = rng
        self.env = env
        self.style = style
        self.code = _CODE[style]
        self.level = level
        self.held_out = held_out  # "never" or "require" (at least one held-out choice)
        self.used_held_out = False
        self.idioms: list[str] = []
        self.next_group = 0
        nouns = _BRIEF_NOUNS if style == "brief" else _NOUNS
        self.nouns = nouns
        self.lexicon: dict[str, _Form] = {k: self._draw_form(k) for k in nouns}
        self.lower_prefix = style == "brief" and rng.random() < 0.25
        self.distractors: set[str] = set()  # the distractor phrases used so far

    # -- choices ---------------------------------------------------------------------------

    def _allowed(self, options: Sequence[_M], mode: str = "") -> list[_M]:
        """The options the held-out policy lets a choice use (``mode`` overrides the row's)."""
        mode = mode or ("allow" if self.held_out == "require" else "never")
        if mode == "allow":
            return list(options)
        return [o for o in options if (o.marker is not None) == (mode == "require")]

    def _pick(self, options: Sequence[_M], *, mode: str = "") -> _M:
        """An option, uniformly, among those the held-out policy allows; noted in ``idioms``."""
        choice = self.rng.choice(self._allowed(options, mode))
        if choice.id not in self.idioms:
            self.idioms.append(choice.id)
        self.used_held_out |= choice.marker is not None
        return choice

    def _draw_form(self, kind: str) -> _Form:
        form, word, _ = self.rng.choices(
            self.nouns[kind], weights=[w for *_, w in self.nouns[kind]]
        )[0]
        return form, word

    def _form(self, kind: str) -> _Form:
        if self.rng.random() < 0.15:
            return self._draw_form(kind)
        return self.lexicon[kind]

    # -- numbers and lists -----------------------------------------------------------------

    def _item(self, form: _Form, n: int, role: str, group: int) -> list[_Seg]:
        kind, word = form
        num = _Num(str(n), role, group)
        if kind == "prefix":
            return [word.lower() if self.lower_prefix else word, num]
        return [word + {"word": " ", "hash": " #", "no": " no. "}[kind], num]

    def _join(self, parts: list[list[_Seg]], conj: str) -> list[_Seg]:
        if len(parts) == 1:
            return parts[0]
        out: list[_Seg] = []
        for part in parts[:-2]:
            out += [*part, ", "]
        oxford = "," if len(parts) > 2 and self.rng.random() < 0.3 else ""
        return [*out, *parts[-2], f"{oxford} {conj} ", *parts[-1]]

    def _list(self, mentions: Sequence[Mention], group: int, *, conj: str = "and") -> list[_Seg]:
        """``robots 3 and 7``, ``R3, R5 and R9``, ``task 13 or depot 2`` ..."""
        parts: list[list[_Seg]]
        kinds = {_kind_of_role(role) for role, _ in mentions}
        if len(kinds) > 1:
            parts = [self._item(self._form(_kind_of_role(r)), n, r, group) for r, n in mentions]
            return self._join(parts, conj)
        kind = kinds.pop()
        form = self._form(kind)
        if len(mentions) == 1:
            role, n = mentions[0]
            return self._item(form, n, role, group)
        if form[0] == "no":
            form = ("word", form[1])
        nums = [_Num(str(n), role, group) for role, n in mentions]
        if form[0] == "prefix":
            return self._join([self._item(form, n, role, group) for role, n in mentions], conj)
        if form[0] == "hash":
            parts = [["#", num] for num in nums]
        elif self.rng.random() < 0.6:
            parts = [[num] for num in nums]
        else:
            return self._join([self._item(form, n, role, group) for role, n in mentions], conj)
        return [form[1] + "s ", *self._join(parts, conj)]

    def _chain(self, form: _ChainForm, mentions: Sequence[Mention], group: int) -> list[_Seg]:
        if form.items == "list":
            return [form.prefix, *self._list(mentions, group), form.suffix]
        noun = self._form("task")
        bare = form.items == "first" and noun[0] != "prefix" and self.rng.random() < 0.5
        out: list[_Seg] = [form.prefix]
        for i, (role, n) in enumerate(mentions):
            if i:
                out.append(form.last if i == len(mentions) - 1 else form.mid)
            out += [_Num(str(n), role, group)] if bare and i else self._item(noun, n, role, group)
        out.append(form.suffix)
        return out

    def _fill(
        self, template: str, slots: Mapping[str, Sequence[Mention]], group: int
    ) -> list[_Seg]:
        out: list[_Seg] = []
        pos = 0
        for m in _SLOT.finditer(template):
            out.append(template[pos : m.start()])
            body = m.group(1)
            if ":" in body:
                words, key = body.rsplit(":", 1)
                one, many = words.split("|")
                out.append(one if len(slots[key]) == 1 else many)
            else:
                key, _, conj = body.partition("/")
                use_or = conj == "or" and len(slots[key]) > 1 and self.rng.random() < 0.45
                out += self._list(slots[key], group, conj="or" if use_or else "and")
            pos = m.end()
        out.append(template[pos:])
        return [s for s in out if s != ""]

    def _numbers(self, text: str, ids: Mapping[str, Mention] | None = None) -> list[_Seg]:
        """A distractor, reason or aside with its slots filled by role-"none" numbers."""
        rng, env, ids = self.rng, self.env, ids or {}
        out: list[_Seg] = []
        pos = 0
        for m in _SLOT.finditer(text):
            out.append(text[pos : m.start()])
            key = m.group(1)
            if key == "time":
                hour, minute = rng.randrange(6, 23), rng.randrange(0, 60, 5)
                out += [_Num(f"{hour:02d}"), ":", _Num(f"{minute:02d}")]
            elif key == "w":
                out.append(rng.choice(_NUMBER_WORDS))
            elif key in ids:
                kind, n = ids[key]
                out += self._item(self._form(kind), n, "none", -1)
            elif key in ("cnt_r", "cnt_t"):  # often the true fleet or task count
                true = env.num_agents if key == "cnt_r" else env.num_tasks
                out.append(_Num(str(true if rng.random() < 0.6 else rng.randrange(5, 120))))
            else:
                out.append(_Num(str(rng.randrange(*_NUMBER_RANGES[key]))))
            pos = m.end()
        out.append(text[pos:])
        return [s for s in out if s != ""]

    # -- rules -----------------------------------------------------------------------------

    def core(self, group: _Group, mode: str) -> tuple[list[_Seg], str, bool]:
        """A rule statement without frame: its segments, template kind, and whether reasoned."""
        index = self.next_group
        self.next_group += 1
        brief = self.code == "b"
        if group.family == "chain":
            chains = [
                c
                for c in _CHAIN
                if (c.brief if brief else c.full)
                and (brief or self.code in c.styles)
                and c.min_len <= len(group.first)
            ]
            idiom = self._pick(chains, mode=mode)
            form = self.rng.choice(idiom.brief if brief else idiom.full)
            segs = self._chain(form, group.first, index)
            kind = _kind_of(form.prefix) if form.prefix else "decl"  # "T3, then T7": no verb
            return [s for s in segs if s != ""], kind, idiom.reasoned
        table = _SAFETY if group.family == "safety" else _PRECEDENCE
        idioms = [
            i for i in table if (i.brief if brief else i.full) and (brief or self.code in i.styles)
        ]
        rule = self._pick(idioms, mode=mode)
        template = self.rng.choice(rule.brief if brief else rule.full)
        if group.family == "safety":
            slots = {"R": group.first, "P": group.second}
        else:
            slots = {"A": group.first, "B": group.second}
        return self._fill(template, slots, index), _kind_of(template), rule.reasoned

    def rule_sentence(
        self, groups: Sequence[_Group], modes: Sequence[str], first: bool
    ) -> list[_Seg]:
        """One sentence stating one or two groups, framed in the row's style."""
        cores = [self.core(g, m) for g, m in zip(groups, modes, strict=True)]
        segs, kind, reasoned = cores[0]
        if len(cores) == 2:
            joiner = self._pick([j for j in _JOINERS if self.code in j.styles])
            a, b = joiner.text.split("{a}")[1].split("{b}")
            segs = [*segs, a, *cores[1][0], *b]
            reasoned = reasoned or cores[1][2]
        if self.level == "hard" and self.rng.random() < 0.2:
            segs = [*segs, *self._numbers(self._pick(_ASIDES_AFTER).text)]
        colon = any(isinstance(s, str) and ":" in s for s in segs)
        frames = [
            f
            for f in self._allowed(_FRAMES[self.style])
            if f.accepts in ("any", kind)
            and f.id not in self.idioms  # a frame once per row
            and not (colon and ":" in f.text)
            and not (first and f.id == "frame.casual.oh_and")
        ]
        need_reason = self.style == "explanatory" and first and not reasoned
        framed = self.rng.random() < (0.2 if self.style == "brief" else 0.55)
        if frames and not reasoned and (need_reason or framed):
            frame = self._pick(frames)
            out = self._frame(frame.text, segs, groups[0].family)
        else:
            prefix: list[_Seg] = []
            if not first and self.rng.random() < 0.4:
                connectors = [c for c in _CONNECTORS if self.code in c.styles]
                if connectors:
                    prefix = [self._pick(connectors).text]
            if not prefix and self.level == "hard" and self.rng.random() < 0.1:
                prefix = self._numbers(self._pick(_ASIDES_BEFORE).text)
            out = _capitalise([*prefix, *segs, _END[self.style]])
        if self.style == "urgent":
            if self.rng.random() < 0.1:
                out = [s.upper() if isinstance(s, str) else s for s in out]
            elif self.rng.random() < 0.5:
                out = [
                    _EMPHASIS.sub(lambda m: m.group(1).upper(), s) if isinstance(s, str) else s
                    for s in out
                ]
        return out

    def _frame(self, text: str, segs: list[_Seg], family: str) -> list[_Seg]:
        out: list[_Seg] = []
        for piece in re.split(r"(\{[sSr]\})", text):
            if piece == "{s}":
                out += segs
            elif piece == "{S}":
                out += _capitalise(segs)
            elif piece == "{r}":
                reasons = _REASONS["safety" if family == "safety" else "order"]
                if self.level != "hard":
                    reasons = tuple(r for r in reasons if "{" not in r.text)
                out += self._numbers(self.rng.choice(reasons).text)
            elif piece:
                out.append(piece)
        return _capitalise(out)

    # -- distractors -----------------------------------------------------------------------

    def distractor(self, plan: _Plan, mode: str = "") -> list[_Seg] | None:
        """A sentence that states no constraint, with ids that contradict no rule; or None."""
        fresh = [d for d in _DISTRACTORS if d.text not in self.distractors]  # no repeated fact
        phrase = self._pick(fresh, mode=mode)
        self.distractors.add(phrase.text)
        for _ in range(20):
            ids = self._draw_ids()
            if self._consistent(phrase.check, ids, plan):
                return _capitalise(self._numbers(phrase.text, ids))
        return None

    def _draw_ids(self) -> dict[str, Mention]:
        rng, env = self.rng, self.env
        task, depot = (
            ("task", rng.randrange(env.num_tasks)),
            ("depot", rng.randrange(env.num_depots)),
        )
        return {
            "r": ("robot", rng.randrange(env.num_agents)),
            "t": task,
            "t2": ("task", rng.randrange(env.num_tasks)),
            "d": depot,
            "p": ("task", rng.randrange(env.num_tasks)) if rng.random() < 0.7 else depot,
        }

    def _consistent(self, check: str, ids: Mapping[str, Mention], plan: _Plan) -> bool:
        """Whether a distractor on these ids contradicts none of the row's rules."""
        env = self.env
        robot = ids["r"][1]
        if check == "pair":
            return all((robot, _node(*ids[k], env)) not in plan.banned for k in ("p", "d", "t"))
        t, t2 = ids["t"][1], ids["t2"][1]
        if check == "free":
            return t != t2 and not plan.reaches(t, t2) and not plan.reaches(t2, t)
        if check == "idle":
            ordered = {a for a, bs in plan.after.items() if bs} | {
                b for bs in plan.after.values() for b in bs
            }
            return t not in ordered and (robot, _node("task", t, env)) not in plan.banned
        return True


def _kind_of_role(role: str) -> str:
    """The kind of thing a role's id names: robot, task, depot or node."""
    return {"robot": "robot", "depot": "depot", "node": "node"}.get(role, "task")


# --------------------------------------------------------------------------------------------
# Rows
# --------------------------------------------------------------------------------------------


def _environment(rng: random.Random) -> Environment:
    species, per_species = rng.randint(3, 6), rng.randint(3, 6)
    return Environment(
        num_agents=species * per_species,
        num_tasks=rng.randint(15, 100),
        num_depots=rng.randint(3, 6),
    )


def _plan(rng: random.Random, env: Environment, level: str) -> _Plan:
    plan = _Plan(rng, env)
    if level == "empty":
        return plan
    target = (1 if rng.random() < 0.6 else 2) if level == "simple" else rng.randint(2, 6)
    clauses = 0
    for _ in range(200):
        if clauses >= target:
            break
        clauses += plan.add(level, target - clauses)
    return plan


def _render(
    rng: random.Random, level: str, held_out: str
) -> tuple[str, Environment, dict[str, Any]]:
    """One row's text, environment, spans, clauses and meta (without split and index)."""
    env = _environment(rng)
    style = rng.choice(STYLES)
    plan = _plan(rng, env, level)
    row = _Row(rng, env, style, level, held_out)
    groups = plan.groups
    forced = rng.randrange(len(groups)) if held_out == "require" and groups else -1
    modes = [
        "require" if i == forced else ("allow" if held_out == "require" else "never")
        for i in range(len(groups))
    ]
    # sentences of one or two groups
    units: list[list[int]] = []
    i = 0
    while i < len(groups):
        pair = i + 1 < len(groups) and rng.random() < (0.4 if level == "simple" else 0.3)
        units.append([i, i + 1] if pair else [i])
        i += 2 if pair else 1
    sentences: list[list[_Seg]] = [
        row.rule_sentence([groups[k] for k in unit], [modes[k] for k in unit], first=n == 0)
        for n, unit in enumerate(units)
    ]
    if level != "simple":
        count = _weighted(rng, ((1, 0.4), (2, 0.4), (3, 0.2))) if groups else rng.randint(2, 4)
        extra: list[list[_Seg]] = []
        for j in range(count):
            mode = "require" if held_out == "require" and not groups and j == 0 else ""
            for _ in range(10):  # another phrase when no ids fit this one
                sentence = row.distractor(plan, mode)
                if sentence is not None:
                    extra.append(sentence)
                    break
            else:
                return _render(rng, level, held_out)
        for sentence in extra:
            sentences.insert(rng.randrange(len(sentences) + 1), sentence)
        code = _CODE[style]
        if rng.random() < 0.3:
            greeting = row._pick([g for g in _GREETINGS if code in g.styles])
            sentences.insert(0, row._numbers(greeting.text))
        if rng.random() < 0.2:
            signoff = row._pick([g for g in _SIGNOFFS if code in g.styles])
            sentences.append(row._numbers(signoff.text))
    segs: list[_Seg] = []
    for sentence in sentences:
        segs += [" ", *sentence] if segs else sentence
    text = "".join(s if isinstance(s, str) else s.digits for s in segs)
    spans, pos = [], 0
    for seg in segs:
        if isinstance(seg, _Num):
            spans.append(
                {"start": pos, "end": pos + len(seg.digits), "role": seg.role, "group": seg.group}
            )
            pos += len(seg.digits)
        else:
            pos += len(seg)
    runs = [(m.start(), m.end()) for m in re.finditer(r"\d+", text)]
    if runs != [(s["start"], s["end"]) for s in spans]:  # a table has a digit or two numbers touch
        raise RuntimeError(f"nl2ltl.corpus: spans do not match the numbers of {text!r}")
    clauses = expand(groups_from_spans(text, spans), env)
    planned = expand([g.mentions for g in groups], env)
    if sorted(map(canonical_json, ([c] for c in clauses))) != sorted(
        map(canonical_json, ([c] for c in planned))
    ):
        raise RuntimeError(f"nl2ltl.corpus: the text {text!r} does not state its plan")
    meta = {"style": style, "held_out": row.used_held_out, "idioms": row.idioms, "level": level}
    return text, env, {"clauses": clauses, "spans": spans, "meta": meta}


def _level(rng: random.Random, split: str) -> str:
    if split == "simple" or (split == "train" and rng.random() < 0.5):
        return "simple"
    return "empty" if rng.random() < 0.03 else "hard"


def generate_rows(
    *, seed: int, split: str, count: int, exclude: Collection[str] = ()
) -> list[dict[str, Any]]:
    """The first ``count`` rows of a split's stream; a pure function of its arguments.

    Each split has its own random stream, so the rows of one split do not depend on the others
    or on ``count`` (a shorter call returns a prefix). A row whose text is in ``exclude`` or was
    produced earlier in the same call is dropped and redrawn.

    Args:
        seed: a non-negative int.
        split: ``"train"`` (simple-like and hard-like rows, no held-out idioms), ``"simple"``
            (1-2 clauses, no distractors) or ``"hard"`` (2-6 clauses, distractors, 3% rows that
            state no constraint).
        count: how many rows.
        exclude: texts that must not be produced (those of other splits).

    Returns:
        Chat rows (:func:`nl2ltl.schema.chat_row`) with ``ltl``, ``meta`` and ``spans`` keys.

    Raises:
        ValueError: an argument is out of its domain.

    >>> rows = generate_rows(seed=0, split="simple", count=2)
    >>> rows == generate_rows(seed=0, split="simple", count=2)
    True
    >>> sorted(rows[0]), rows[0]["meta"]["split"]
    (['ltl', 'messages', 'meta', 'spans'], 'simple')
    """
    seed = _non_negative("seed", seed)
    count = _non_negative("count", count)
    if split not in SPLITS:
        raise ValueError(f"split must be one of {', '.join(SPLITS)}, got {split!r}")
    if isinstance(exclude, str):
        raise ValueError("exclude must be a collection of texts, not one string")
    rng = random.Random(f"nl2ltl.corpus/{seed}/{split}")
    seen = set(exclude)
    rows: list[dict[str, Any]] = []
    redraws = 0
    while len(rows) < count:
        level = _level(rng, split)
        held_out = "require" if split != "train" and rng.random() < 0.35 else "never"
        text, env, row = _render(rng, level, held_out)
        if text in seen:
            redraws += 1
            if redraws > 1000 + count:
                raise RuntimeError("nl2ltl.corpus: too many repeated texts")
            continue
        seen.add(text)
        meta = {"split": split, "index": len(rows), "seed": seed, **row["meta"]}
        rows.append(
            chat_row(
                text,
                env,
                row["clauses"],
                ltl=[clause_to_ltl(c) for c in row["clauses"]],
                meta=meta,
                spans=row["spans"],
            )
        )
    return rows


def _non_negative(name: str, value: Any) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < 0:
        raise ValueError(f"{name} must be a non-negative int, got {value!r}")
    return value


def _text(row: Mapping[str, Any]) -> str:
    return str(json.loads(row["messages"][1]["content"])["text"])


def write_corpus(
    out_dir: str | Path, *, seed: int = 0, train: int = 6000, simple: int = 2000, hard: int = 2000
) -> dict[str, Path]:
    """Write ``train.jsonl``, ``simple.jsonl`` and ``hard.jsonl`` (UTF-8, one row a line).

    The splits are drawn in that order, each excluding the texts of those before it, so no text
    appears twice in the corpus.

    Args:
        out_dir: the folder (created if missing).
        seed: the corpus seed.
        train: rows of the train split.
        simple: rows of the simple test split.
        hard: rows of the hard test split.

    Returns:
        The path of each split's file, by split name.

    Raises:
        ValueError: a count or the seed is not a non-negative int.
        OSError: the files cannot be written.
    """
    splits = _corpus(seed, {"train": train, "simple": simple, "hard": hard})
    folder = Path(out_dir)
    folder.mkdir(parents=True, exist_ok=True)
    paths: dict[str, Path] = {}
    for split, rows in splits.items():
        path = folder / f"{split}.jsonl"
        with path.open("w", encoding="utf-8") as fh:
            for r in rows:
                fh.write(json.dumps(r, ensure_ascii=False) + "\n")
        paths[split] = path
    return paths


def _corpus(seed: int, counts: Mapping[str, int]) -> dict[str, list[dict[str, Any]]]:
    """The splits in ``counts`` order, each excluding the texts of those before it."""
    for name, value in counts.items():
        _non_negative(name, value)
    seen: set[str] = set()
    out: dict[str, list[dict[str, Any]]] = {}
    for split, count in counts.items():
        out[split] = generate_rows(seed=seed, split=split, count=count, exclude=seen)
        seen.update(_text(r) for r in out[split])
    return out


def test_split(name: str, *, seed: int = 0) -> list[dict[str, Any]]:
    """The rows of a test split exactly as :func:`write_corpus` writes them at the paper's sizes.

    Args:
        name: ``"simple"`` or ``"hard"``.
        seed: the corpus seed.

    Returns:
        The 2000 rows of the split (drawn after the 6000 train rows, whose texts they avoid).

    Raises:
        ValueError: ``name`` is not a test split, or the seed is not a non-negative int.
    """
    if name not in ("simple", "hard"):
        raise ValueError(f"test split must be 'simple' or 'hard', got {name!r}")
    counts = {"train": 6000, "simple": 2000, "hard": 2000 if name == "hard" else 0}
    return _corpus(seed, counts)[name]


test_split.__test__ = False  # type: ignore[attr-defined]  # a split, not a pytest test


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m nl2ltl.corpus --out DIR [--seed S] [--train N] [--simple N] [--hard N]``.

    Returns:
        0 when the corpus was written, 2 when it could not be.
    """
    parser = argparse.ArgumentParser(
        prog="python -m nl2ltl.corpus", description="Write the mission-rule corpus (JSONL)."
    )
    parser.add_argument("--out", required=True, type=Path, help="output folder")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--train", type=int, default=6000, help="train rows (default 6000)")
    parser.add_argument("--simple", type=int, default=2000, help="simple test rows (default 2000)")
    parser.add_argument("--hard", type=int, default=2000, help="hard test rows (default 2000)")
    args = parser.parse_args(argv)
    try:
        paths = write_corpus(
            args.out, seed=args.seed, train=args.train, simple=args.simple, hard=args.hard
        )
    except (ValueError, OSError) as err:
        print(f"nl2ltl.corpus: {err}", file=sys.stderr)
        return 2
    counts = {"train": args.train, "simple": args.simple, "hard": args.hard}
    for split, path in paths.items():
        print(f"wrote {counts[split]} {split} rows to {path}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
