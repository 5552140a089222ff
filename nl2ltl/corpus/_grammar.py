"""The grammar of :mod:`nl2ltl.corpus`: idioms, frames, joiners, distractors and nouns.

Slots in rule templates: ``{R}`` robots, ``{P}`` forbidden places, ``{A}`` tasks done first,
``{B}`` tasks that wait; ``/or`` lets a list be joined with "or" (only where a negation scopes
over it: "must never enter task 3 or 4"); ``{one|many:X}`` picks a word by the size of list X.
Linked pairs (two precedences that share a task, :data:`LINKED`) use ``{A1}``, ``{B1}`` (the
first statement) and ``{A2}``, ``{B2}`` (the second). ``{xR}``, ``{xP}`` and ``{xT}`` are ids
that state no constraint (role "none"): a robot allowed at every place ``{P}``, a place and a
task every robot ``{R}`` may visit, or (in a precedence) a task no rule orders; templates with
them are for hard rows only, since simple rows hold no other numbers.

A template that starts with a slot is a statement ("robot 3 must ..."), one that starts with a
verb of :data:`IMPERATIVE` a command; only statements follow "that", only commands "please". In a
template the slots of one statement are next to each other (no other statement's slot between
them), so that the numbers of a statement are a contiguous run of the text's rule numbers.

An entry with a ``marker`` is held out of the train split: the marker is a literal string
(matched case-insensitively) in every template of the entry and in no template of any other.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import Protocol


@dataclass(frozen=True, slots=True)
class Idiom:
    """One way to state a safety or sequential rule; ``marker`` is set iff it is held out."""

    id: str
    full: tuple[str, ...]
    brief: tuple[str, ...] = ()
    styles: str = "fcue"  # the non-brief styles that may use ``full``
    marker: str | None = None
    reasoned: bool = False  # the template gives its own reason: no explanatory frame

    @property
    def hard_only(self) -> bool:
        """Whether the templates name ids that state no constraint (``{xR}`` ...)."""
        return any("{x" in t for t in (*self.full, *self.brief))


def _idiom(
    id: str,
    full: Sequence[str],
    brief: Sequence[str] = (),
    *,
    styles: str = "fcue",
    marker: str | None = None,
    reasoned: bool = False,
) -> Idiom:
    return Idiom(id, tuple(full), tuple(brief), styles, marker, reasoned)


SAFETY = (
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
    # everyday verbs, pronouns, contrast and exceptions
    _idiom(
        "safety.go_near",
        ["{R} can't go near {P}", "{R} must not go near {P}", "{R} should never go near {P}"],
        ["{R}: not near {P}"],
    ),
    _idiom(
        "safety.never_sent",
        [
            "{R} must never be sent to {P/or}",
            "{R} should never be sent to {P/or}",
            "{R} {is|are:R} never to be sent to {P/or}",
        ],
        ["{R}: never send to {P/or}"],
    ),
    _idiom(
        "safety.keep_off",
        ["keep {R} off {P}", "{R} must be kept off {P}", "{R} must stay off {P}"],
        ["keep {R} off {P}", "{R} off {P}"],
    ),
    _idiom(
        "safety.not_to",
        [
            "{R} {is|are:R} not to enter {P/or}",
            "{R} {is|are:R} not to visit {P/or}",
            "{R} {is|are:R} not to be sent to {P/or}",
        ],
        ["{R} not to enter {P/or}"],
    ),
    _idiom(
        "safety.contracted",
        [
            "{R} shouldn't go to {P/or}",
            "{R} mustn't visit {P/or}",
            "{R} mustn't go into {P/or}",
            "{R} {isn't|aren't:R} allowed in {P/or}",
            "{R} shouldn't be sent to {P/or}",
        ],
        ["{R} mustn't enter {P/or}", "{R} shouldn't visit {P/or}"],
        styles="cue",
    ),
    _idiom(
        "safety.restricted",
        [
            "{R} {is|are:R} restricted from {P}",
            "{R} {is|are:R} restricted from entering {P}",
            "access to {P} is restricted for {R}",
        ],
        ["{R} restricted from {P}"],
    ),
    _idiom(
        "safety.not_cleared",
        ["{R} {is|are:R} not cleared for {P/or}", "{R} {isn't|aren't:R} cleared for {P/or}"],
        ["{R} not cleared for {P/or}"],
    ),
    _idiom(
        "safety.stay_away",
        [
            "{R} must stay away from {P}",
            "{R} {has|have:R} to stay away from {P}",
            "{R} {is|are:R} to stay away from {P}",
        ],
        ["{R}: stay away from {P}"],
    ),
    _idiom(
        "safety.not_supposed",
        [
            "{R} {is|are:R} not supposed to go to {P/or}",
            "{R} {isn't|aren't:R} supposed to enter {P/or}",
        ],
        styles="cue",
    ),
    _idiom(
        "safety.pronoun",
        [
            "{R}: keep {it|them:R} out of {P}",
            "as for {R}, keep {it|them:R} away from {P}",
            "as for {R}, {it|they:R} must never enter {P/or}",
            "{R}: don't let {it|them:R} into {P}",
        ],
        ["{R}: keep {it|them:R} out of {P}"],
    ),
    _idiom(
        "safety.except",
        [
            "{R} can visit anything except {P}",
            "{R} may go anywhere except {P}",
            "{R} can go everywhere except {P}",
        ],
        ["{R}: anywhere except {P}"],
    ),
    _idiom(  # contrast: another robot may visit the places
        "safety.but_not",
        [
            "{xR} is allowed at {P}, but {R} {is|are:R} not",
            "{xR} may visit {P}, but {R} must not",
            "{xR} can go to {P}; {R} cannot",
            "{xR} is fine at {P}, but not {R}",
        ],
        ["{xR} ok at {P}, {R} not"],
    ),
    _idiom(  # contrast: the robots may visit another place
        "safety.fine_but",
        [
            "{R} {is|are:R} fine at {xP} but must stay out of {P}",
            "{R} may use {xP}, but not {P}",
            "{R} can visit {xP} but must avoid {P}",
        ],
        ["{R}: {xP} ok, {P} not"],
    ),
    _idiom(  # contrast and a pronoun
        "safety.let_do",
        [
            "let {R} do {xT}, but keep {it|them:R} away from {P}",
            "{R} can handle {xT}, but keep {it|them:R} out of {P}",
            "send {R} to {xT} if you like, but never to {P/or}",
        ],
        ["{R} may do {xT}, not {P}"],
    ),
    # held out
    _idiom(
        "safety.no_business",
        ["{R} {has|have:R} no business at {P}", "{R} {has|have:R} no business going to {P}"],
        ["{R}: no business at {P}"],
        marker="no business",
    ),
    _idiom(
        "safety.route_around",
        ["route {R} around {P}", "{R} must be routed around {P}"],
        ["route {R} around {P}"],
        marker="route",
    ),
    _idiom(
        "safety.locked_out",
        ["{R} {is|are:R} locked out of {P}", "keep {R} locked out of {P}"],
        ["{R} locked out of {P}"],
        marker="locked out",
    ),
    _idiom(
        "safety.anywhere_but",
        ["{R} can go anywhere but {P}", "send {R} anywhere but {P}"],
        ["{R}: anywhere but {P}"],
        marker="anywhere but",
    ),
)

PRECEDENCE = (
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
    # sentence-initial subordinate clauses
    _idiom(
        "prec.once_first",
        [
            "once {A} {is|are:A} done, {B} can begin",
            "once {A} {is|are:A} done, {B} can start",
            "once {A} {is|are:A} finished, {B} may start",
            "as soon as {A} {is|are:A} complete, {B} can start",
        ],
        ["once {A} done, {B}"],
    ),
    _idiom(
        "prec.after_first",
        [
            "after {A} {is|are:A} finished, start {B}",
            "after {A} {is|are:A} done, {B} can go ahead",
            "after {A} {has|have:A} been completed, move on to {B}",
        ],
        ["after {A}: {B}"],
    ),
    _idiom(
        "prec.before_first",
        [
            "before {B} {starts|start:B}, {A} {has|have:A} to be wrapped up",
            "before starting {B}, finish {A}",
            "before anyone touches {B}, {A} must be done",
        ],
        ["before {B}: {A}"],
    ),
    _idiom(
        "prec.until_first",
        [
            "until {A} {is|are:A} done, nobody touches {B}",
            "until {A} {is|are:A} finished, {B} {stays|stay:B} on hold",
            "until {A} {is|are:A} complete, leave {B} alone",
        ],
        ["until {A} done, hold {B}"],
    ),
    # negations that flip the order of mention
    _idiom(
        "prec.not_ahead",
        [
            "{B} must not be started ahead of {A}",
            "{B} {is|are:B} not to be started ahead of {A}",
            "{B} should never go ahead of {A}",
        ],
        ["{B} not ahead of {A}"],
    ),
    _idiom(
        "prec.dont_before",
        [
            "don't start {B} until {A} {has|have:A} shipped",
            "do not begin {B} before {A} {is|are:A} finished",
            "never start {B} before {A} {is|are:A} done",
            "{B} cannot begin before {A} {is|are:A} finished",
        ],
        ["no {B} before {A}"],
    ),
    _idiom(
        "prec.nobody",
        [
            "nobody starts {B} before {A} {is|are:A} done",
            "no one touches {B} until {A} {is|are:A} finished",
            "nobody works on {B} before {A} {is|are:A} complete",
        ],
        styles="cue",
    ),
    # comparatives and verbs
    _idiom(
        "prec.out_of_way",
        [
            "{A} {has|have:A} to be out of the way before {B}",
            "{A} must be out of the way before anyone starts on {B}",
        ],
        ["{A} out of the way before {B}"],
    ),
    _idiom(
        "prec.need_done",
        [
            "I need {A} done before anyone starts on {B}",
            "I want {A} finished before {B}",
            "we need {A} wrapped up before {B}",
        ],
    ),
    _idiom(
        "prec.make_sure",
        [
            "make sure {B} {waits|wait:B} for {A}",
            "make sure {A} {is|are:A} done before {B}",
            "ensure {A} {is|are:A} finished before {B} {starts|start:B}",
        ],
    ),
    _idiom(
        "prec.requires",
        ["{B} {requires|require:B} {A}", "{B} can't happen without {A}", "{B} {needs|need:B} {A}"],
        ["{B} {requires|require:B} {A}"],
    ),
    _idiom(
        "prec.goes",
        ["{B} {goes|go:B} after {A}", "{A} {goes|go:A} before {B}", "{B} {follows|follow:B} {A}"],
        ["{B} {follows|follow:B} {A}"],
    ),
    _idiom(  # contrast: another task that no rule orders
        "prec.any_time_but",
        [
            "{xT} can be done any time, but {B} must wait for {A}",
            "{xT} can start whenever, but {B} {has|have:B} to wait for {A}",
            "{xT} is free to start, but {B} must come after {A}",
        ],
        ["{xT} any time, {B} after {A}"],
    ),
    _idiom(  # ellipsis: "..., but task 6 doesn't"
        "prec.but_not",
        [
            "{B} {has|have:B} to wait for {A}, but {xT} doesn't",
            "{B} {depends|depend:B} on {A}, but {xT} does not",
        ],
        ["{B} after {A}, {xT} any time"],
    ),
    # held out
    _idiom(
        "prec.only_when",
        [
            "only when {A} {is|are:A} complete may {B} begin",
            "only when {A} {is|are:A} done can {B} start",
        ],
        ["only when {A} done: {B}"],
        marker="only when",
    ),
    _idiom(
        "prec.later_than",
        [
            "{B} {comes|come:B} later than {A}",
            "{B} must be done later than {A}",
            "{B} should be handled later than {A}",
        ],
        ["{B} later than {A}"],
        marker="later than",
    ),
    _idiom(
        "prec.first_second",
        ["{A} {comes|come:A} first, {B} second", "{A} {goes|go:A} first and {B} second"],
        ["{A} first, {B} second"],
        marker="second",
    ),
)

# Two precedences that share a task (the second statement's {A2} is the first's {B1}): a task
# between two others ("task 40 goes after task 35, and task 40 goes before task 41"), or a
# statement that starts where the last one ended. The shared task is written twice, once in
# each statement, because a number has one role in one statement.
LINKED = (
    _idiom(
        "prec.link.sandwich",
        [
            "{B1} goes after {A1}, and {A2} goes before {B2}",
            "{B1} has to come after {A1}, but {A2} must come before {B2}",
            "{B1} must follow {A1}, and {A2} must precede {B2}",
        ],
        ["{B1} after {A1}, {A2} before {B2}"],
    ),
    _idiom(
        "prec.link.waits",
        [
            "{B1} waits for {A1}, and {B2} waits for {A2}",
            "{B1} depends on {A1}, and {B2} depends on {A2}",
            "{B1} needs {A1} done first, and {B2} needs {A2} done first",
        ],
        ["{B1} waits for {A1}, {B2} waits for {A2}"],
    ),
    # held out
    _idiom(
        "prec.link.in_turn",
        [
            "{A1} comes before {B1}, and {A2} in turn comes before {B2}",
            "{B1} waits for {A1}, and {B2} in turn waits for {A2}",
        ],
        ["{A1} before {B1}, {A2} in turn before {B2}"],
        marker="in turn",
    ),
)


@dataclass(frozen=True, slots=True)
class ChainForm:
    """``prefix c1 mid c2 mid ... last cm suffix``; ``items`` says which tasks carry a noun."""

    prefix: str
    mid: str
    last: str
    suffix: str = ""
    items: str = "first"  # "first": the first (the rest maybe bare), "all": every, "list": plural


@dataclass(frozen=True, slots=True)
class ChainIdiom:
    """One way to state a chain of tasks in execution order."""

    id: str
    full: tuple[ChainForm, ...]
    brief: tuple[ChainForm, ...] = ()
    styles: str = "fcue"
    marker: str | None = None
    min_len: int = 2
    reasoned: bool = False


_F = ChainForm
CHAIN = (
    ChainIdiom(
        "chain.then",
        (
            _F("do ", ", then ", ", then "),
            _F("process ", ", then ", ", then "),
            _F("", " then ", " then "),
        ),
        (_F("", ", then ", ", then "), _F("", " then ", " then ")),
    ),
    ChainIdiom(
        "chain.first_finally",
        (_F("first do ", ", then ", ", and finally "), _F("first ", ", then ", ", and finally ")),
        min_len=3,
    ),
    ChainIdiom(
        "chain.in_that_order",
        (_F("handle ", ", ", " and ", " in that order", "list"),),
        (_F("", ", ", ", ", " in that order", "list"),),
    ),
    ChainIdiom(
        "chain.order_listed", (_F("complete ", ", ", " and ", " in the order listed", "list"),)
    ),
    ChainIdiom(
        "chain.in_sequence",
        (
            _F("run ", ", ", " and ", " in sequence", "list"),
            _F("process ", ", ", " and ", " strictly in sequence", "list"),
        ),
    ),
    ChainIdiom("chain.followed_by", (_F("do ", ", followed by ", ", followed by ", "", "all"),)),
    ChainIdiom(
        "chain.start_end", (_F("start with ", ", continue with ", ", and end with ", "", "all"),)
    ),
    ChainIdiom("chain.after_that", (_F("do ", "; after that, ", "; after that, "),)),
    ChainIdiom("chain.sequence_is", (_F("the required sequence is ", ", ", ", ", "", "all"),)),
    ChainIdiom(
        "chain.arrow",
        (),
        (_F("", " -> ", " -> ", "", "all"), _F("sequence: ", " -> ", " -> ", "", "all")),
    ),
    ChainIdiom(
        "chain.so_line",
        (_F("the line is one-way, so do ", ", then ", ", then "),),
        styles="e",
        reasoned=True,
    ),
    # held out
    ChainIdiom(
        "chain.and_then",
        (_F("do ", " and then ", " and then "),),
        (_F("", " and then ", " and then "),),
        marker="and then",
    ),
    ChainIdiom(
        "chain.order_given",
        (
            _F("take ", ", ", " and ", " in the order given", "list"),
            _F("carry out ", ", ", " and ", " in the order given", "list"),
        ),
        marker="in the order given",
    ),
    ChainIdiom(
        "chain.sequentially",
        (_F("handle ", ", ", " and ", " sequentially, as listed", "list"),),
        marker="sequentially",
    ),
    # new constructions
    ChainIdiom(
        "chain.before",
        (_F("", " before ", " before ", "", "all"),),
        (_F("", " before ", " before ", "", "all"),),
        min_len=3,
    ),
    ChainIdiom(
        "chain.one_after_other",
        (_F("do ", ", ", " and ", " one after the other", "list"),),
        (_F("", ", ", ", ", " one after the other", "list"),),
        marker="one after the other",
    ),
)

# Train-only idioms, for ``generate_rows(wide_idioms=True)``: written by an author who saw only
# the train split's idioms above, never the held-out ones. Every idiom of theirs with a held-out
# marker in any template was dropped (16 of 62: natural English reaches for those first), so no
# test row can draw these and no train row a held-out marker.
TRAIN_SAFETY = (
    _idiom(
        "safety.not_authorised",
        [
            "{R} {is|are:R} not authorised to enter {P/or}",
            "{R} {is|are:R} not authorized to go into {P/or}",
        ],
        ["{R} not authorised for {P/or}"],
        styles="fue",
    ),
    _idiom(
        "safety.exclusion_zone",
        [
            "{P} {is an exclusion zone|are exclusion zones:P} for {R}",
            "{P} {is a no-entry area|are no-entry areas:P} for {R}",
        ],
        ["{P}: exclusion zone for {R}"],
        styles="fu",
    ),
    _idiom(
        "safety.dispatch",
        ["do not dispatch {R/or} to {P/or}", "{R} must never be dispatched to {P/or}"],
        ["never dispatch {R/or} to {P/or}"],
        styles="fue",
    ),
    _idiom(
        "safety.cross_into",
        ["{R} must never cross into {P/or}", "{R} {is|are:R} never to cross into {P/or}"],
        ["{R}: never cross into {P/or}"],
        styles="fcu",
    ),
    _idiom(
        "safety.denied_access",
        [
            "deny {R} access to {P}",
            "{R} {is|are:R} denied access to {P}",
            "{R} must be refused entry to {P}",
        ],
        ["{R}: access to {P} denied"],
        styles="fu",
    ),
    _idiom(
        "safety.at_no_time",
        ["at no time may {R} enter {P/or}", "at no time should {R} be inside {P/or}"],
        styles="fu",
    ),
    _idiom(
        "safety.on_no_account",
        [
            "on no account should {R} go into {P/or}",
            "on no account should {R} be dispatched to {P/or}",
        ],
        styles="fu",
    ),
    _idiom(
        "safety.violation",
        [
            "any visit by {R} to {P/or} is a violation",
            "{R} entering {P/or} counts as a safety violation",
        ],
        ["{R} at {P/or}: violation"],
        styles="fu",
    ),
    _idiom(
        "safety.no_longer",
        ["{R} may no longer enter {P/or}", "{R} {is|are:R} no longer cleared to go into {P/or}"],
        ["{R}: no longer allowed in {P/or}"],
        styles="fcu",
    ),
    _idiom(
        "safety.no_further",
        [
            "{R} must go no further than the boundary of {P}",
            "{R} may get no closer than the perimeter of {P}",
        ],
        styles="fu",
    ),
    _idiom(
        "safety.stop_short",
        ["{R} must always stop short of {P}", "{R} {is|are:R} to stop short of {P} every time"],
        ["{R}: stop short of {P}"],
        styles="fcu",
    ),
    _idiom(
        "safety.standing_ban",
        [
            "there is a standing ban on {R} entering {P/or}",
            "{R} {is|are:R} under a permanent ban from {P}",
        ],
        ["standing ban on {R} at {P/or}"],
        styles="fu",
    ),
    _idiom(
        "safety.passive_place",
        ["{P} must never be visited by {R/or}", "{P} may not be entered by {R/or}"],
        ["{P}: no visits by {R/or}"],
        styles="fu",
    ),
    _idiom("safety.no_no", ["{P} {is|are:P} a no-no for {R}"], ["{P} a no-no for {R}"], styles="c"),
    _idiom(
        "safety.remain_outside",
        ["{R} must remain outside {P} at all times", "{R} {is|are:R} to remain outside {P}"],
        ["{R}: remain outside {P}"],
        styles="fe",
    ),
    _idiom(
        "safety.refrain",
        ["{R} must refrain from entering {P}", "{R} {is|are:R} to refrain from visiting {P}"],
        styles="f",
    ),
    _idiom(
        "safety.geofence",
        ["geofence {R} out of {P}", "{R} {is|are:R} geofenced out of {P}"],
        ["{R} geofenced out of {P}"],
        styles="fcu",
    ),
    _idiom(
        "safety.drive_into",
        ["{R} must never drive into {P/or}", "{R} {is|are:R} not to drive into {P/or}"],
        ["{R}: no driving into {P/or}"],
        styles="cu",
    ),
    _idiom(
        "safety.prevent",
        ["prevent {R} from entering {P}", "{R} must be prevented from reaching {P}"],
        ["block {R} from {P}"],
        styles="fu",
    ),
    _idiom(
        "safety.since",
        [
            "since {P} {holds|hold:P} hazardous goods, {R} must never go in there",
            "since the headroom at {P} is too low for {R}, {it|they:R} must never go in there",
        ],
        styles="e",
        reasoned=True,
    ),
    _idiom(
        "safety.due_to",
        [
            "due to the low headroom at {P}, {R} {is|are:R} never to go there",
            "owing to the hazardous goods stored at {P}, {R} must never be dispatched there",
        ],
        styles="e",
        reasoned=True,
    ),
)
TRAIN_PRECEDENCE = (
    _idiom(
        "prec.park",
        [
            "park {B} until {A} {has|have:A} been completed",
            "{B} {is|are:B} parked until {A} {is|are:A} done",
        ],
        ["park {B} till {A} done"],
        styles="cu",
    ),
    _idiom(
        "prec.gated",
        ["{B} {is|are:B} gated on {A}", "{B} {is|are:B} gated behind the completion of {A}"],
        ["{B} gated on {A}"],
        styles="fc",
    ),
    _idiom(
        "prec.only_if",
        [
            "{B} may proceed only if {A} {has|have:A} been completed",
            "if {A} {is|are:A} incomplete, {B} may not commence",
        ],
        styles="fu",
    ),
    _idiom(
        "prec.unless",
        [
            "{B} cannot start unless {A} {has|have:A} been finished",
            "never begin {B} unless {A} {is|are:A} done",
        ],
        ["no {B} unless {A} done"],
        styles="fcu",
    ),
    _idiom(
        "prec.signed_off",
        [
            "{A} must be signed off before {B} {starts|start:B}",
            "{B} cannot begin until {A} {has|have:A} been signed off",
        ],
        ["{A} signed off before {B}"],
        styles="fu",
    ),
    _idiom(
        "prec.pending",
        [
            "{B} {is|are:B} held pending completion of {A}",
            "{B} {stays|stay:B} pending until {A} {is|are:A} done",
        ],
        ["{B} pending {A}"],
        styles="fc",
    ),
    _idiom(
        "prec.clear_first",
        ["clear {A} first, then pick up {B}", "get {A} cleared before you pick up {B}"],
        ["clear {A}, then {B}"],
        styles="c",
    ),
    _idiom(
        "prec.knock_out",
        ["knock out {A} before you get to {B}", "knock {A} out first, then get to {B}"],
        styles="c",
    ),
    _idiom(
        "prec.kick_off",
        [
            "don't kick off {B} till {A} {is|are:A} finished",
            "kick off {B} once {A} {is|are:A} finished",
        ],
        ["no kicking off {B} till {A} done"],
        styles="cu",
    ),
    _idiom(
        "prec.green_light",
        [
            "{B} {gets|get:B} the green light only after {A} {is|are:A} complete",
            "don't green-light {B} until {A} {is|are:A} finished",
        ],
        ["{B}: green light after {A}"],
        styles="cu",
    ),
    _idiom(
        "prec.schedule",
        [
            "schedule {B} to start only after {A} {has|have:A} finished",
            "{A} must be scheduled to finish before {B} {starts|start:B}",
        ],
        styles="fe",
    ),
    _idiom(
        "prec.precondition",
        [
            "completion of {A} is a precondition for starting {B}",
            "{A} being finished is a hard precondition for {B}",
        ],
        ["precondition for {B}: {A} done"],
        styles="fe",
    ),
    _idiom(
        "prec.queued_behind",
        ["{B} {is|are:B} queued behind {A}", "queue {B} behind {A}"],
        ["{B} queued behind {A}"],
        styles="fc",
    ),
    _idiom(
        "prec.only_then",
        [
            "get {A} done first, and only then start {B}",
            "{A} must be finished; only then may {B} begin",
        ],
        ["{A} first, only then {B}"],
        styles="fcu",
    ),
    _idiom(
        "prec.close_out",
        [
            "close out {A} before releasing {B}",
            "{B} cannot be released until {A} {is|are:A} closed out",
        ],
        ["close out {A} before {B}"],
        styles="fu",
    ),
    _idiom(
        "prec.since_reason",
        [
            "since {B} {draws|draw:B} on stock staged by {A}, "
            "{it|they:B} can only start once that work is finished",
            "as {B} {consumes|consume:B} whatever {A} {produces|produce:A}, "
            "{it|they:B} can only begin after that",
        ],
        styles="e",
        reasoned=True,
    ),
    _idiom(
        "prec.or_else",
        [
            "see {A} through before {B} {starts|start:B}, "
            "or {it|they:B} will have nothing to work with",
            "{B} must hold until {A} {is|are:A} done, "
            "otherwise {it|they:B} will run on missing stock",
        ],
        styles="e",
        reasoned=True,
    ),
)
TRAIN_CHAIN = (
    ChainIdiom(
        "chain.next_lastly",
        (
            _F("begin with ", ", next ", ", and lastly ", "", "all"),
            _F("", ", next ", ", and lastly ", "", "all"),
        ),
        min_len=3,
    ),
    ChainIdiom(
        "chain.one_by_one",
        (
            _F("take ", ", ", " and ", " one by one, as written", "list"),
            _F("work through ", ", ", " and ", " one at a time, as written", "list"),
        ),
        styles="fc",
    ),
    ChainIdiom(
        "chain.when_done",
        (_F("start ", "; when that's done, ", "; when that's done, ", "", "all"),),
        styles="cu",
    ),
    ChainIdiom(
        "chain.order_colon",
        (_F("execute the following in order: ", ", ", " and ", "", "all"),),
        (_F("order of work: ", ", ", ", ", "", "all"),),
        styles="fu",
    ),
    ChainIdiom(
        "chain.kick_off",
        (_F("kick off with ", ", move on to ", ", and wrap up with ", "", "all"),),
        styles="c",
    ),
    ChainIdiom(
        "chain.each_before_next",
        (
            _F("do ", ", ", " and ", ", each one finished before the next starts", "list"),
            _F("run ", ", ", " and ", " so that each finishes before the next begins", "list"),
        ),
        styles="fe",
    ),
    ChainIdiom(
        "chain.succession",
        (_F("carry out ", ", ", " and ", " in strict succession", "list"),),
        (_F("", ", ", " and ", " in succession", "list"),),
        styles="f",
    ),
)

IMPERATIVE = frozenset(
    {"keep", "do", "don't", "never", "finish", "complete", "start", "first", "hold", "have"}
    | {"treat", "get", "handle", "process", "run", "take", "carry"}
    | {"let", "send", "lock", "route", "make", "ensure"}
    | {"begin", "block", "clear", "close", "deny", "execute", "geofence", "kick", "knock"}
    | {"park", "prevent", "queue", "schedule", "see", "work"}  # train-only idioms'
)


@dataclass(frozen=True, slots=True)
class Phrase:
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


_P = Phrase
FRAMES: Mapping[str, tuple[Phrase, ...]] = {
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
END = {"formal": ".", "casual": ".", "urgent": "!", "explanatory": ".", "brief": "."}

# Sentence connectors (before a plain sentence that follows a rule) and joiners of two rules in
# one sentence; semicolons keep the end of one rule's list apart from the next rule.
CONNECTORS = (
    _P("join.also", "Also, ", "fcue"),
    _P("join.moreover", "Moreover, ", "fe"),
    _P("join.in_addition", "In addition, ", "fue"),
    _P("join.additionally", "Additionally, ", "fe"),
    _P("join.furthermore", "Furthermore, ", "fe"),
    _P("join.plus", "Plus, ", "c"),
    _P("join.and", "And ", "c"),
    _P("join.on_top", "On top of that, ", "fcue", marker="on top of that"),
)
JOINERS = (
    _P("join.semicolon_also", "{a}; also, {b}", "fcue"),
    _P("join.semicolon", "{a}; {b}", "fcueb"),
    _P("join.semicolon_in_addition", "{a}; in addition, {b}", "fe"),
    _P("join.semicolon_and", "{a}; and {b}", "fcu"),
    _P("join.semicolon_plus", "{a}; plus, {b}", "c"),
    _P("join.comma_and", "{a}, and {b}", "fcueb"),
    _P("join.comma_and_also", "{a}, and also {b}", "fcu"),
)
# A rule and a distractor in one sentence (hard rows): {s} the rule, {d} the distractor. A
# contrast ("contrast") takes only a distractor about the rule's own things (a permission, a
# lifted ban, tasks in any order: those with a ``check``), and a rule that has no "but" yet.
MIXERS = (
    _P("mix.but_after", "{s}, but {d}", accepts="contrast"),
    _P("mix.but_before", "{d}, but {s}", accepts="contrast"),
    _P("mix.semicolon", "{d}; {s}"),
    _P("mix.and", "{d}, and {s}", "fcue"),
    _P("mix.while", "{s}, while {d}", "fcue"),
    _P("mix.although", "although {d}, {s}", "fcue", marker="although", accepts="contrast"),
)

REASONS: Mapping[str, tuple[Phrase, ...]] = {  # no ids, and readable before or after a rule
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

GREETINGS = (
    _P("distractor.greeting", "Good morning team!", "fueb"),
    _P("distractor.greeting", "Hi all.", "cueb"),
    _P("distractor.greeting", "Hello everyone.", "fe"),
    _P("distractor.greeting", "Good afternoon, everyone.", "f"),
    _P("distractor.greeting", "Hey crew!", "c"),
    _P("distractor.greeting", "Morning, folks.", "c"),
)
SIGNOFFS = (
    _P("distractor.signoff", "Thanks!", "cub"),
    _P("distractor.signoff", "Thank you.", "feb"),
    _P("distractor.signoff", "Cheers!", "c"),
    _P("distractor.signoff", "Let me know if anything is unclear.", "fce"),
    _P("distractor.signoff", "Stay safe out there.", "cu"),
    _P("distractor.signoff", "Questions to the ops desk, extension {n}."),
)
DISTRACTORS = (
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
    _P("distractor.lifted", "{r} is no longer banned from {p}.", check="pair"),
    _P("distractor.lifted", "{r} no longer has to avoid {p}.", check="pair"),
    _P("distractor.lifted", "{r} is now allowed at {p}.", check="pair"),
    _P("distractor.lifted", "{t} no longer depends on {t2}.", check="free"),
    _P("distractor.any_order", "{t} can start whenever.", check="idle"),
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
    _P(
        "distractor.free_to_enter",
        "{r} is free to enter {p}.",
        check="pair",
        marker="free to enter",
    ),
)
#: Permissions for the train split only, with ``generate_rows(permission_pairs=True)``: the
#: positive forms of its negated ban idioms ("may not enter" -> "may enter"), so that the
#: negation, not the verb, is what a ban is learned from. "cleared" is left out: a held-out
#: permission ("cleared to visit") shares the word. Test rows never draw these.
TRAIN_DISTRACTORS = tuple(
    _P("distractor.permission_positive", text, check="pair")
    for text in (
        "{r} may enter {p}.",
        "{r} may be sent to {p}.",
        "{r} is allowed to enter {p}.",
        "{r} is allowed at {p}.",
        "{r} is allowed in {p}.",
        "{r} is permitted to enter {p}.",
        "{r} is permitted at {p}.",
        "{r} can go to {p}.",
        "{r} can go into {p}.",
        "{r} can go near {p}.",
    )
)
ASIDES_AFTER = (
    _P("aside.ticket", " (ticket {n})"),
    _P("aside.memo", " as per memo {k}"),
    _P("aside.report", " (see incident report {n})"),
    _P("aside.change", " per change request {n}"),
)
ASIDES_BEFORE = (
    _P("aside.briefing", "As discussed at the {time} briefing, "),
    _P("aside.check", "Following the {time} safety check, "),
)
NUMBER_RANGES = {"n": (100, 10000), "k": (2, 41), "pct": (5, 100), "c": (0, 5)}
NUMBER_WORDS = ("two", "three", "four", "five", "six")

# Nouns: (form, word, weight); forms "word" ("robot 3"), "prefix" ("R3"), "hash" ("robot #3"),
# "no" ("robot no. 3", singular only). A word is never used for two kinds of thing.
Form = tuple[str, str]
NOUNS: Mapping[str, tuple[tuple[str, str, float], ...]] = {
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
        ("word", "delivery", 1),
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
BRIEF_NOUNS: Mapping[str, tuple[tuple[str, str, float], ...]] = {
    "robot": (("prefix", "R", 6), ("word", "robot", 1), ("word", "bot", 1), ("hash", "robot", 0.5)),
    "task": (("prefix", "T", 6), ("word", "task", 1), ("word", "job", 1), ("hash", "task", 0.5)),
    "depot": (("prefix", "D", 6), ("word", "depot", 1), ("word", "hub", 1)),
    "node": (("word", "node", 1),),
}
PLURALS = {"delivery": "deliveries"}  # the others add "s": "tasks 3 and 4", "AGVs 1 and 2"


def plural(word: str) -> str:
    """The plural of a noun word: ``deliveries``, ``delivery points``, ``robots``."""
    return PLURALS.get(word, word + "s")


class Marked(Protocol):
    @property
    def id(self) -> str: ...

    @property
    def marker(self) -> str | None: ...


def entries() -> Iterator[Marked]:
    """Every idiom, frame, joiner, connector, distractor and aside of the grammar."""
    yield from SAFETY
    yield from PRECEDENCE
    yield from LINKED
    yield from CHAIN
    yield from TRAIN_SAFETY
    yield from TRAIN_PRECEDENCE
    yield from TRAIN_CHAIN
    for frames in FRAMES.values():
        yield from frames
    for table in (CONNECTORS, JOINERS, MIXERS, GREETINGS, SIGNOFFS, DISTRACTORS, TRAIN_DISTRACTORS):
        yield from table
    yield from ASIDES_AFTER
    yield from ASIDES_BEFORE
