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


def _match(view: str, statements: list[list[Mention]]) -> list[dict[str, Any]] | None:
    """Spans over ``view``'s numbers that give each statement its mentions, in order; None if
    the numbers do not hold them."""
    left = [Counter(n for _, n in s) for s in statements]
    roles = [{n: [r for r, m in s if m == n] for _, n in s} for s in statements]
    spans = []
    k = 0
    for tok in tokenize(view):
        v = tok.value
        if v is None:
            continue
        if k < len(left) and not left[k].total() and k + 1 < len(left) and left[k + 1][v]:
            k += 1
        if k < len(left) and left[k][v]:
            left[k][v] -= 1
            role = roles[k][v].pop(0)
            spans.append({"start": tok.start, "end": tok.end, "role": role, "group": k})
        else:
            spans.append({"start": tok.start, "end": tok.end, "role": "none", "group": -1})
    if any(c.total() for c in left):
        return None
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
