"""The training corpus as tagging examples, and the exact match a tagger scores on them: what
the tagger's and the encoder tagger's training share.

A row is tagged on the text the tagger reads of it at inference (:func:`tagger_view`): the
message reading (:func:`nl2ltl.discourse.read_message`) sets aside the statements that state no
rule and applies the corrections, and :func:`nl2ltl.normalise.normalise` rewrites what is left
("robot twelve" -> "robot 12", "robots 0 to 5 except 2" -> "robots 0, 1, 3, 4 and 5", clock
times dropped). Tagging the row as written would teach the tagger words it never sees, and
miss the ones it does. Where that text is the row's own, the row's spans label it; otherwise
its numbers are matched, statement by statement, to the rule statements the row says the tagger
reads (``meta["tagged"]``, else the spans' groups), and a row whose match does not give back
those statements' clauses is left out (:func:`rows_to_examples` counts them).
"""

from __future__ import annotations

import contextlib
from collections import Counter
from collections.abc import Sequence
from typing import Any

from nl2ltl.lexicon import number_cues
from nl2ltl.schema import (
    Environment,
    NL2LTLError,
    UnknownIdError,
    canonical_json,
    parse_user_message,
)
from nl2ltl.tagging import Mention, decode, expand, expand_statements, labels_from_spans, tokenize

__all__ = ["exact_match", "rows_to_examples", "tagger_view"]


class _Recorder:
    """A translator that reads nothing and keeps the text the message reading gives it last."""

    def __init__(self) -> None:
        self.text = ""

    def translate(self, text: str, env: Environment) -> list[dict[str, Any]]:
        self.text = text
        return []


def tagger_view(text: str, env: Environment) -> str:
    """The text the default translator's tagger reads of a message: its rule statements, as the
    message reading leaves them, normalised."""
    from nl2ltl.discourse import read_message
    from nl2ltl.normalise import normalise

    recorder = _Recorder()
    read_message(text, env, translator=recorder)
    return normalise(recorder.text, env) if recorder.text else ""


def _statements(row: dict[str, Any], text: str) -> list[list[Mention]]:
    tagged = row["meta"].get("tagged")
    if tagged is not None:
        return [[(role, int(n)) for role, n in s] for s in tagged]
    from nl2ltl.corpus import groups_from_spans

    return groups_from_spans(text, row["spans"])


#: The roles a number may have after each id noun ("robot 3", "T4", "depot 2", "node 5").
_ROLES_AFTER = {
    "robot": frozenset({"robot"}),
    "task": frozenset({"task", "node", "pred", "succ", "chain"}),
    "depot": frozenset({"depot", "node"}),
    "node": frozenset({"task", "depot", "node", "pred", "succ", "chain"}),
}


def _fits(noun: str | None, roles: Sequence[str]) -> str | None:
    """The first of ``roles`` a number after ``noun`` may have (any, without a noun)."""
    allowed = _ROLES_AFTER.get(noun) if noun is not None else None
    return next((r for r in roles if allowed is None or r in allowed), None)


def _take(
    values: Sequence[int], nouns: Sequence[str | None], start: int, statement: list[Mention]
) -> list[tuple[int, str]] | None:
    """The numbers a group opened at ``start`` takes, with their roles, when it takes each
    number whose value it still needs, and whose noun allows a role it still needs, as it
    comes; None if ``start`` is not such a number or the numbers after it do not hold the
    group."""
    left = [(r, n) for r, n in statement]
    taken = []
    for i in range(start, len(values)):
        roles = [r for r, n in left if n == values[i]]
        role = _fits(nouns[i], roles) if roles else None
        if role is None:
            if i == start:
                return None
            continue
        left.remove((role, values[i]))
        taken.append((i, role))
        if not left:
            return taken
    return None


def _match(view: str, statements: list[list[Mention]]) -> list[dict[str, Any]] | None:
    """Spans over ``view``'s numbers that give each statement its mentions, in order; None if
    the numbers do not hold them.

    The statements' numbers are known by value and role only, and a number of the same value
    can come before a statement's own (a report's "the battery of R1 is at 37%" before "R3, R1
    and R6 are restricted from T31"). A number takes only a role its id noun allows ("R1" a
    robot's, "T6" a task's). Of the ways to place the statements in order, each a group of the
    numbers it needs, the one whose groups hold the fewest other numbers between their first
    and last is taken, then the one with the fewest numbers without an id noun ("6 kg"), then
    the earliest: a group is a run of one sentence, the distractors sit around it.
    """
    all_toks = tokenize(view)
    toks = [t for t in all_toks if t.value is not None]
    values = [int(t.value) for t in toks]  # type: ignore[arg-type]
    nouns = [c.noun for c in number_cues(view, all_toks)]
    best: dict[tuple[int, int], tuple[tuple[int, int], list[list[tuple[int, str]]]] | None] = {}

    def place(k: int, p: int) -> tuple[tuple[int, int], list[list[tuple[int, str]]]] | None:
        """((others inside groups, numbers without a noun), groups) of the best placement of
        statements ``k..`` from number ``p`` on."""
        if k == len(statements):
            return ((0, 0), [])
        if not statements[k]:  # a statement without numbers takes none
            rest = place(k + 1, p)
            return None if rest is None else (rest[0], [[], *rest[1]])
        if (k, p) not in best:
            got = None
            for i in range(p, len(values)):
                taken = _take(values, nouns, i, statements[k])
                if taken is None:
                    continue
                rest = place(k + 1, taken[-1][0] + 1)
                if rest is None:
                    continue
                inside = taken[-1][0] - i + 1 - len(taken)
                bare = sum(nouns[j] is None for j, _ in taken)
                cost = (rest[0][0] + inside, rest[0][1] + bare)
                if got is None or cost < got[0]:
                    got = (cost, [taken, *rest[1]])
            best[k, p] = got
        return best[k, p]

    placed = place(0, 0)
    if placed is None:
        return None
    group_of = {i: (k, role) for k, taken in enumerate(placed[1]) for i, role in taken}
    spans = []
    for i, tok in enumerate(toks):
        k, role = group_of.get(i, (-1, "none"))
        spans.append({"start": tok.start, "end": tok.end, "role": role, "group": k})
    return spans


def rows_to_examples(
    rows: Sequence[dict[str, Any]], *, dropped: Counter[str] | None = None
) -> list[dict[str, Any]]:
    """Per corpus row: the text its tagger reads, tokens, the numbers' labels, environment and
    the answer (JSON) of that text's rule statements. A row of which the tagger reads nothing
    (every statement set aside or withdrawn) gives no example.

    Args:
        rows: corpus rows (:func:`nl2ltl.corpus.generate_rows`).
        dropped: where given, counts the rows left out, by their first message kind ("plain"
            for a row without one).
    """
    out = []
    for row in rows:
        text, env = parse_user_message(row["messages"][1]["content"])
        statements = _statements(row, text)
        view = tagger_view(text, env)
        if not view.strip():  # the message reading leaves the tagger nothing to read
            continue
        plain = view == text and not row["meta"].get("kinds")
        spans = row["spans"] if plain else _match(view, statements)
        toks = tokenize(view)
        example = None
        if spans is not None:
            labels = labels_from_spans(toks, spans)
            with contextlib.suppress(NL2LTLError):
                want = expand_statements(statements, env)
                got = expand(toks, labels, env)
                if sorted(map(canonical_json, ([c] for c in got))) == sorted(
                    map(canonical_json, ([c] for c in want))
                ):
                    example = {
                        "text": view,
                        "tokens": toks,
                        "labels": labels,
                        "env": env,
                        "answer": canonical_json(got),
                    }
        if example is None:
            if dropped is not None:
                dropped[(row["meta"].get("kinds") or ["plain"])[0]] += 1
            continue
        out.append(example)
    return out


def exact_match(tagger: Any, examples: Sequence[dict[str, Any]]) -> float:
    """The share of ``examples`` whose answer the tagger's reading (decoded and expanded as the
    shipped translator does) gives exactly; 1.0 for none."""
    ok = 0
    for ex in examples:
        cues = number_cues(ex["text"], ex["tokens"])
        labels = decode(tagger.log_probs(ex["tokens"], ex["text"]), cues=cues)
        # A number misread as a place the environment lacks raises: a miss.
        with contextlib.suppress(UnknownIdError):
            ok += canonical_json(expand(ex["tokens"], labels, ex["env"])) == ex["answer"]
    return ok / len(examples) if examples else 1.0
