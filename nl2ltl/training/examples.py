"""The training corpus as tagging examples, and the exact match a tagger scores on them: what
the tagger's and the encoder tagger's training share."""

from __future__ import annotations

import contextlib
from collections.abc import Sequence
from typing import Any

from nl2ltl.lexicon import number_cues
from nl2ltl.schema import UnknownIdError, canonical_json, parse_user_message
from nl2ltl.tagging import decode, expand, labels_from_spans, tokenize

__all__ = ["exact_match", "rows_to_examples"]


def rows_to_examples(rows: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per corpus row: its text, tokens, the numbers' labels, environment and answer (JSON)."""
    out = []
    for row in rows:
        text, env = parse_user_message(row["messages"][1]["content"])
        toks = tokenize(text)
        out.append(
            {
                "text": text,
                "tokens": toks,
                "labels": labels_from_spans(toks, row["spans"]),
                "env": env,
                "answer": row["messages"][2]["content"],
            }
        )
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
