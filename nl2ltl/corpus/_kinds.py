"""The idioms of the corpus's message kinds (:mod:`nl2ltl.corpus.message`): per kind, its train
idioms and its held-out ones (``marker`` set), and the kinds each level of row draws."""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["HARD_WEIGHTS", "KINDS", "ORDER", "SAFETY", "SIMPLE_KINDS", "MessageIdiom"]


@dataclass(frozen=True, slots=True)
class MessageIdiom:
    """One way to write a kind: its id (``message.<kind>.<name>``), templates, held-out marker."""

    id: str
    templates: tuple[str, ...]
    marker: str | None = None


def _i(idiom_id: str, *templates: str, marker: str | None = None) -> MessageIdiom:
    return MessageIdiom(idiom_id, templates, marker)


# Placeholders: {R} robots, {P} places, {A} {B} tasks first / waiting, {C} the third task of a
# relative clause, {W} the id a correction replaces, {X} an exception (bare number), {LO} {HI}
# the ends of a range (bare), {N} the plural noun of a range, {r} {p} {d} {t} {t2} ids of a
# statement that states no rule, {time} {time2} clock times, {k} a count.
SAFETY = (
    "{R} must never enter {P}",
    "{R} must stay out of {P}",
    "keep {R} away from {P}",
    "{R} is not allowed at {P}",
)
ORDER = ("{A} must be done before {B}", "{B} has to wait for {A}", "finish {A} before {B}")

KINDS: dict[str, tuple[MessageIdiom, ...]] = {
    "number_words": (
        _i("message.number_words.teens", *SAFETY, *ORDER),
        _i("message.number_words.tens", *SAFETY, *ORDER, marker="ty-"),
    ),
    "times": (
        _i("message.times.briefing", "At the {time} briefing we agreed: {rule}."),
        _i(
            "message.times.sent",
            "{Rule} (sent {time}).",
            "{Rule}. Task {k} takes about {k2} minutes to clear.",
        ),
        _i("message.times.standup", "Following the {time} stand-up, {rule}.", marker="stand-up"),
        _i("message.times.logged", "{Rule} - logged at {time}.", marker="logged at"),
    ),
    "exceptions": (
        _i(
            "message.exceptions.except",
            "{N} {LO} to {HI} except {X} must never enter {P}.",
            "{N} {LO} through {HI} except {X} must stay out of {P}.",
        ),
        _i("message.exceptions.apart", "{N} {LO} to {HI} apart from {X} must avoid {P}."),
        _i("message.exceptions.all_but", "All robots except robot {X} must stay out of {P}."),
        _i(
            "message.exceptions.other_than",
            "{N} {LO} to {HI} other than {X} must never enter {P}.",
            "No robot other than robot {X} may enter {P}.",
            marker="other than",
        ),
        _i(
            "message.exceptions.every_but",
            "Every robot but robot {X} must keep out of {P}.",
            marker="every robot but",
        ),
    ),
    "relative": (
        _i(
            "message.relative.which",
            "{A} precedes {B}, which precedes {C}.",
            "{A} comes before {B}, which comes before {C}.",
        ),
        _i("message.relative.waits", "{C} waits for {B}, which waits for {A}."),
        _i(
            "message.relative.itself",
            "{A} must be done before {B}, which itself must be done before {C}.",
            marker="which itself",
        ),
    ),
    "only_then": (
        _i(
            "message.only_then.then",
            "Finish {A} first; only then start {B}.",
            "{A} has to be done, and only then can {B} begin.",
        ),
        _i(
            "message.only_then.after_that",
            "{A} comes first, and only after that {B}.",
            marker="only after that",
        ),
    ),
    "passive": (
        _i(
            "message.passive.entered",
            "{P} is not to be entered by {R}.",
            "{P} must not be visited by {R}.",
            "{B} must be preceded by {A}.",
        ),
        _i("message.passive.avoided", "{P} is to be avoided by {R}.", marker="to be avoided by"),
        _i(
            "message.passive.preceded",
            "{B} is to be preceded by {A}.",
            marker="is to be preceded by",
        ),
    ),
    "not_a_rule": (
        _i(
            "message.not_a_rule.question",
            "Can {r} use {p}?",
            "Is {t} done yet?",
            "Why is {t} waiting for {t2}?",
        ),
        _i(
            "message.not_a_rule.hypothetical",
            "If {r} breaks down, send it to {d}.",
            "Say we closed {d}, {r} would have to wait.",
        ),
        _i(
            "message.not_a_rule.preference",
            "Ideally {r} avoids {p}.",
            "Preferably {t} goes before {t2}.",
            "If possible, keep {r} away from {d}.",
        ),
        _i(
            "message.not_a_rule.report",
            "Last night {r} scraped the door of {d}.",
            "Yesterday {r} got stuck at {p}.",
        ),
        _i(
            "message.not_a_rule.window",
            "{r} must stay out of {d} until noon.",
            "From {time} to {time2} {r} must not enter {d}.",
            "{r} must avoid {p} for two hours.",
        ),
        _i(
            "message.not_a_rule.manner",
            "Go slowly through {d}.",
            "{r} should take it easy around {p}.",
        ),
        _i("message.not_a_rule.any_chance", "Any chance {r} could take {t}?", marker="any chance"),
        _i(
            "message.not_a_rule.supposing",
            "Supposing {r} loses power near {p}, what then?",
            marker="supposing",
        ),
        _i(
            "message.not_a_rule.great",
            "It would be great if {r} skipped {p}.",
            marker="would be great",
        ),
        _i(
            "message.not_a_rule.earlier",
            "Earlier today {r} bumped into a shelf at {d}.",
            marker="earlier today",
        ),
        _i(
            "message.not_a_rule.night",
            "During the night shift {r} must not use {d}.",
            marker="night shift",
        ),
        _i("message.not_a_rule.gently", "Have {r} move gently past {p}.", marker="gently"),
    ),
    "replace": (
        _i("message.replace.no", "{Rule:W} - no, {new}."),
        _i("message.replace.make_that", "{Rule:W}. Make that {new}."),
        _i("message.replace.meant", "{Rule:W}. Sorry, I meant {new}, not {W}.", marker="i meant"),
    ),
    "reverse": (
        _i("message.reverse.backwards", "{Order}. I had them backwards."),
        _i(
            "message.reverse.other_way",
            "{Order}. It's the other way round.",
            marker="other way round",
        ),
    ),
    "cancel": (
        _i("message.cancel.scratch", "{Rule}. Scratch that.", "{Rule}. Delete the last rule."),
        _i(
            "message.cancel.disregard",
            "{Rule}. Disregard my note on {r}.",
            marker="disregard my note",
        ),
    ),
    "widen": (
        _i("message.widen.too", "{Rule}. {new} too."),
        _i("message.widen.add", "{Rule}. Add {new} to that.", marker="to that."),
    ),
    "narrow": (
        _i("message.narrow.not", "{Rule} - not {gone}."),
        _i("message.narrow.no_wait", "{Rule}. No wait, not {gone}.", marker="no wait"),
    ),
}
"""Each kind's idioms; those with a marker are held out of train rows."""

#: The kinds a simple row may hold (one or two clauses, no other numbers).
SIMPLE_KINDS = ("number_words", "exceptions", "relative", "only_then", "passive")
HARD_WEIGHTS = (
    ("number_words", 1.0),
    ("times", 1.0),
    ("exceptions", 1.0),
    ("relative", 1.0),
    ("only_then", 0.8),
    ("passive", 0.8),
    ("not_a_rule", 3.0),
    ("replace", 1.2),
    ("reverse", 0.6),
    ("cancel", 0.8),
    ("widen", 0.6),
    ("narrow", 0.6),
)
