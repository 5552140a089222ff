"""The rule statements of a message read by the translator, and each clause credited to the
statement it came from (a step of :func:`nl2ltl.discourse.read_message`).

:func:`read_slots` reads the statements together, joined as one message (:func:`_join`: the
words between neighbours kept, a full stop between the lines of a list or the items after a
bullet), and credits each clause to the last statement that names its ids. Where the credit
decides clauses, or the translator refuses a statement, it reads them run by run instead (the
first statement, the first two, ...), so a refused statement is named in its error and left out
of the runs after it.
"""

from __future__ import annotations

import itertools
import re
from typing import Any, Protocol

from nl2ltl.amend import clause_key
from nl2ltl.mentions import mentions
from nl2ltl.reading import Misread
from nl2ltl.schema import AnswerError, Environment, NL2LTLError, TranslationError, UnknownIdError
from nl2ltl.slot import Slot
from nl2ltl.statements import Statement

__all__ = ["Translator", "kept_slots", "read_slots"]


class Translator(Protocol):
    """What reads the rule statements (:class:`nl2ltl.translate.Translator`: this module sits
    below :mod:`nl2ltl.translate`, whose ``translate`` reads messages through it)."""

    def translate(self, text: str, env: Environment) -> list[dict[str, Any]]: ...


#: The mark of a list's item inside a sentence ("... depot 1 2) task 4 before task 6").
_INLINE_ITEM = re.compile(r"\(?\d{1,2}\)\s")


def read_slots(
    slots: list[Slot], text: str, total: int, env: Environment, reader: Translator, *, exact: bool
) -> tuple[list[dict[str, Any]], list[Slot], list[Misread], float | None]:
    """The translator's clauses of the rule statements, the statement each is credited to, the
    statements it refused and its confidence.

    The statements are read together once; each clause is credited to the last statement that
    names its ids (all of them if one does, else any). Where the credit decides clauses (a
    reversal, a lifted ban) or a statement is refused, they are read run by run instead: the
    first statement, the first two, and so on, a refused statement left out of the runs after
    it; a clause is then credited to the first statement from which on every run gives it.
    """
    if not slots:
        return [], [], [], None
    if not exact:
        try:
            got, conf = _translate(reader, _join(text, slots, total), env)
        except (TranslationError, AnswerError):
            pass  # find the statement it came from, run by run
        else:
            named = [_ids_named(slot.normal, env) for slot in slots]
            return got, [slots[_credit_by_ids(c, named, env)] for c in got], [], conf
    kept: list[Slot] = []
    runs: list[list[dict[str, Any]]] = []
    errors: list[Misread] = []
    confidence: float | None = None
    for slot in slots:
        try:
            got, conf = _translate(reader, _join(text, [*kept, slot], total), env)
        except (TranslationError, AnswerError) as err:
            errors.append(Misread(slot.statement, _naming(err, slot.statement)))
            continue
        kept.append(slot)
        runs.append(got)
        confidence = conf
    clauses = runs[-1] if runs else []
    return clauses, [kept[_credit(c, runs)] for c in clauses], errors, confidence


def _translate(
    reader: Translator, text: str, env: Environment
) -> tuple[list[dict[str, Any]], float | None]:
    """The translator's clauses and, where it has one, its confidence."""
    with_confidence = getattr(reader, "translate_with_confidence", None)
    if callable(with_confidence):
        clauses, confidence = with_confidence(text, env)
        return clauses, confidence
    return reader.translate(text, env), None


def kept_slots(slots: list[Slot], errors: list[Misread]) -> list[Slot]:
    refused = {e.statement.number for e in errors}
    return [s for s in slots if s.statement.number not in refused]


_DIGITS = re.compile(r"(?<![\w#.:])#?(\d+)\b(?![:.]\d|\s*%)")


def _ids_named(text: str, env: Environment) -> set[tuple[str, int]]:
    """The ``(kind, id)`` a statement names: its mentions, and bare numbers after a mention
    taking its kind ("task 8, then 9"); a task or depot also as its node."""
    found = mentions(text)
    out: set[tuple[str, int]] = set()
    for m in found:
        out.update((m.kind, i) for i in m.ids)
    for d in _DIGITS.finditer(text):
        before = [m for m in found if m.start <= d.start()]
        if before and before[-1].end <= d.start():
            out.add((before[-1].kind, int(d.group(1))))
    nodes = {("node", i + env.num_depots) for k, i in out if k == "task"}
    nodes |= {("node", i) for k, i in out if k in ("depot", "node")}
    return out | nodes


def _clause_ids(clause: dict[str, Any]) -> list[tuple[str, int]]:
    if clause["type"] == "sequential":
        return [("task", clause["predecessor_task_id"]), ("task", clause["successor_task_id"])]
    return [("robot", clause["agent_id"]), ("node", clause["node_id"])]


def _credit_by_ids(
    clause: dict[str, Any], named: list[set[tuple[str, int]]], env: Environment
) -> int:
    """The last statement that names all of the clause's ids, else the last naming any, else
    the last statement."""
    ids = _clause_ids(clause)
    for test in (all, any):
        hits = [k for k, n in enumerate(named) if test(i in n for i in ids)]
        if hits:
            return hits[-1]
    return len(named) - 1


def _credit(clause: dict[str, Any], runs: list[list[dict[str, Any]]]) -> int:
    """The first run from which on every run has ``clause`` (the last run has it)."""
    k = len(runs) - 1
    key = clause_key(clause)
    while k > 0 and key in {clause_key(c) for c in runs[k - 1]}:
        k -= 1
    return k


#: What stands between the items of a list written on one line ("... depot 1 • task 4 ...").
_BULLET = re.compile(r"\s*[\u2022\u25aa\u25cf*]\s*")


def _join(text: str, slots: list[Slot], total: int) -> str:
    """The rule statements' texts as one message: with the words between them where they were
    neighbours, else after a full stop. Unchanged and all kept, that is the message itself."""
    if not slots:
        return ""
    parts = [text[: slots[0].statement.start]] if slots[0].statement.number == 1 else []
    for a, b in itertools.pairwise(slots):
        parts.append(a.text)
        if b.statement.number == a.statement.number + 1:
            gap = text[a.statement.end : b.statement.start]
            ended = re.search(r"[.!?;:,]\W*$", a.text)
            if ("\n" in gap or _BULLET.fullmatch(gap)) and not ended:
                gap = "." + gap  # the lines of a list are sentences of their own
            elif not gap.strip() and _INLINE_ITEM.match(b.statement.text):
                gap = ";" + gap  # "... depot 1 2) task 4 ...": an item of its own
            parts.append(gap)
        else:
            parts.append(" " if re.search(r"[.!?;:]\W*$", a.text) else ". ")
    parts.append(slots[-1].text)
    if slots[-1].statement.number == total:
        parts.append(text[slots[-1].statement.end :])
    return "".join(parts)


def _naming(err: NL2LTLError, s: Statement) -> NL2LTLError:
    """``err`` again, its message naming the statement it came from."""
    if isinstance(err, UnknownIdError):
        named: NL2LTLError = UnknownIdError(err.kind, err.id, err.limit, where=str(s))
    elif isinstance(err, AnswerError):
        named = AnswerError(f"{s}: {err}")
    else:
        named = TranslationError(f"{s}: {err}")
    named.__cause__ = err
    return named
