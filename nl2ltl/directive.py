"""What a correcting statement asks for: the frozen :class:`Directive` that
:func:`nl2ltl.corrections.parse_directive` reads and :mod:`nl2ltl.amend` applies."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from nl2ltl.mentions import Mention

__all__ = ["BARE_KIND", "Directive", "Kind"]

Kind = Literal["cancel", "replace", "narrow", "widen", "restate", "reverse", "undo", "swap"]

#: The kind of a mention read from bare numbers: that of the mention it replaces in the target.
BARE_KIND = "same"


@dataclass(frozen=True, slots=True)
class Directive:
    """What a correcting statement asks for.

    Attributes:
        kind: ``cancel``, ``replace``, ``narrow``, ``widen``, ``restate``, ``reverse``,
            ``undo`` (the latest edit of ids taken back: "forget the change") or ``swap`` (two
            ids of a kind exchanged in the target: "swap the depots", "swap robots 2 and 3").
        body: the statement's text after its correction words (lower-cased): for ``restate``
            the rule that stands in the target's place, for ``replace`` and ``narrow`` where
            ``new`` and ``old`` point.
        new: the mentions that come in (``replace``, ``widen``) or go out (``narrow``) of the
            target.
        old: the mentions they replace, when the statement says ("..., not depot 2").
        every: a cancel of every matching statement ("everything about robot 4"), a replace
            in each statement that holds the old ids ("... in both"), a reverse of the last two
            statements of precedences ("both") or of all of them ("all").
        first: a cancel of the first matching statement ("the first rule").
        family: the kind of rule a cancel names: ``"safety"``, ``"sequential"`` or ``""``.
        place_kinds: the kinds of place a cancel names without ids ("the depot ban").
        item: the number of the rule a cancel names ("delete rule 2", "the second rule"): the
            item so numbered in a list of the message, else the rule stated in that place.
        whole: a replace whose new ids stand for every old one of their kind in the target's
            list ("actually just task 2"), not only for the last mention.
        part: ``"first"`` or ``"last"`` for a cancel of "the first rule" / "the last one": of a
            statement that joins several rules, only that rule goes.
        more: for a replace, the mentions that join the target besides ("make that depot 1 and
            robot 6 too": depot 1 replaces, robot 6 widens).
        items: for a cancel of several rules, their numbers ("delete rules 1 and 3"), or from
            the end, -1 the last ("the last two rules": -2 and -1).
        target: for a replace, narrow, widen or restate, the rule it names ("correction on the
            first rule: ..."): the list's item so numbered, else the rule stated in that place;
            -1 for the last.
        pair: for a reverse, the number of the one precedence of the target turned around
            ("swap the second pair"), -1 for the last.
        put: for a reverse, ``"first"`` or ``"last"``: the tasks of ``new`` go there in the
            target's precedences ("no - task 2 comes first").
        about: for a replace, ids of another kind that name its target ("the ban on robot 3
            should be on depot 2": robot 3); for a restate, the ids the target must share with
            it ("wait, task 4 before task 10"), else the rule is one of its own.
        relation: for a replace that opens with ``"before"`` or ``"after"`` ("sorry, before task
            4"): the order word the new ids take in the target; ``"through"`` for a new end of
            the target's range ("hmm, through 4 actually").
        exception: a narrow after a correction word ("sorry, except robot 3"): its ids stand in
            place of the target's exception where it has one ("every robot except robot 4").
        spare: a cancel of every rule but those its description names ("scratch everything
            above except the depot rule").
        words: for a cancel, the words of its own it names its rule by ("strike the crane bot
            rule", "the loading-bay rule"): it withdraws a rule statement that holds them all.
    """

    kind: Kind
    body: str = ""
    new: tuple[Mention, ...] = ()
    old: tuple[Mention, ...] = ()
    every: bool = False
    first: bool = False
    family: str = ""
    place_kinds: tuple[str, ...] = ()
    item: int | None = None
    whole: bool = False
    part: str = ""
    more: tuple[Mention, ...] = ()
    items: tuple[int, ...] = ()
    target: int | None = None
    exception: bool = False
    pair: int | None = None
    put: str = ""
    about: tuple[Mention, ...] = ()
    relation: str = ""
    spare: bool = False
    words: tuple[str, ...] = ()
