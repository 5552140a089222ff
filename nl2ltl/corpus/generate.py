"""The corpus's rows: each a pure function of ``(seed, split, index)``, drawn as an environment,
a plan of rule statements (:mod:`nl2ltl.corpus.plan`) and their English
(:mod:`nl2ltl.corpus.sentence`); the splits, and the files :func:`write_corpus` writes."""

from __future__ import annotations

import argparse
import json
import random
import re
import sys
from collections.abc import Collection, Mapping, Sequence
from pathlib import Path
from types import MappingProxyType
from typing import Any

from nl2ltl import tagging
from nl2ltl.corpus import message
from nl2ltl.corpus._grammar import GREETINGS, SIGNOFFS, entries
from nl2ltl.corpus.plan import Plan, weighted
from nl2ltl.corpus.sentence import RowWriter
from nl2ltl.corpus.wording import CODE, STYLES, Num, Seg
from nl2ltl.schema import (
    Environment,
    TranslationError,
    canonical_json,
    chat_row,
    clause_to_ltl,
    parse_user_message,
)
from nl2ltl.tagging import Mention
from nl2ltl.tagging import expand_statements as expand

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
ROLES = (*tagging.ROLES, "none")

IDIOMS: Mapping[str, str | None] = MappingProxyType(
    {e.id: e.marker for e in [*entries(), *message.entries()]}
)
"""Every idiom, frame, connector and distractor id of the grammar, and every idiom of a message
kind (:mod:`nl2ltl.corpus.message`) -> its held-out marker or None."""

HELD_OUT: frozenset[str] = frozenset(m for m in IDIOMS.values() if m is not None)
"""The strings (matched case-insensitively) of the held-out idioms: never in a train row's text."""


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


def _environment(rng: random.Random) -> Environment:
    species, per_species = rng.randint(3, 6), rng.randint(3, 6)
    return Environment(
        num_agents=species * per_species,
        num_tasks=rng.randint(15, 100),
        num_depots=rng.randint(3, 6),
    )


def _plan(rng: random.Random, env: Environment, level: str) -> Plan:
    plan = Plan(rng, env)
    if level == "empty":
        return plan
    target = (1 if rng.random() < 0.6 else 2) if level == "simple" else rng.randint(2, 6)
    clauses = 0
    for _ in range(200):
        if clauses >= target:
            break
        clauses += plan.add(level, target - clauses)
    return plan


def _units(
    rng: random.Random, row: RowWriter, plan: Plan, level: str, held_out: str, alone: bool
) -> list[message.Unit]:
    """The row's units of the message kinds (:mod:`nl2ltl.corpus.message`)."""
    if level == "simple":
        count = 1 if alone else 0
    elif level == "hard":
        count = weighted(rng, ((0, 0.5), (1, 0.35), (2, 0.15)))
    else:
        count = 0
    units: list[message.Unit] = []
    for j in range(count):
        mode = ""
        if held_out == "require" and j == 0 and (alone or rng.random() < 0.5):
            mode = "require"
        unit = message.draw_unit(row, plan, mode=mode)
        if unit is not None:
            units.append(unit)
    return units


def _render(
    rng: random.Random, level: str, held_out: str
) -> tuple[str, Environment, dict[str, Any]]:
    """One row's text, environment, spans, clauses and meta (without split and index)."""
    env = _environment(rng)
    style = rng.choice(STYLES)
    alone = level == "simple" and rng.random() < 0.25  # a simple row of one message kind
    plan = Plan(rng, env) if alone else _plan(rng, env, level)
    row = RowWriter(rng, env, style, level, held_out, plan)
    groups = plan.groups
    units = _units(rng, row, plan, level, held_out, alone)
    if alone and not units:
        return _render(rng, level, held_out)
    forced = rng.randrange(len(groups)) if held_out == "require" and groups else -1
    modes = [
        "require" if i == forced else ("allow" if held_out == "require" else "never")
        for i in range(len(groups))
    ]
    # sentences of one or two groups; a linked pair always shares a sentence
    pieces: list[list[int]] = []
    i = 0
    while i < len(groups):
        linked = i + 1 < len(groups) and groups[i + 1].link
        free = i + 1 < len(groups) and not (i + 2 < len(groups) and groups[i + 2].link)
        pair = linked or (free and rng.random() < (0.4 if level == "simple" else 0.3))
        pieces.append([i, i + 1] if pair else [i])
        i += 2 if pair else 1
    sentences: list[list[Seg] | message.Unit] = [
        row.rule_sentence(
            [groups[k] for k in piece],
            [modes[k] for k in piece],
            first=n == 0,
            mix=level == "hard" and len(piece) == 1 and rng.random() < 0.15,
        )
        for n, piece in enumerate(pieces)
    ]
    for unit in units:
        sentences.insert(rng.randrange(len(sentences) + 1), unit)
    if level != "simple":
        some = groups or units
        count = weighted(rng, ((1, 0.4), (2, 0.4), (3, 0.2))) if some else rng.randint(2, 4)
        extra: list[list[Seg]] = []
        for j in range(count):
            mode = "require" if held_out == "require" and not some and j == 0 else ""
            for _ in range(10):  # another phrase when no ids fit this one
                sentence = row.distractor(mode)
                if sentence is not None:
                    extra.append(sentence)
                    break
            else:
                return _render(rng, level, held_out)
        for sentence in extra:
            sentences.insert(rng.randrange(len(sentences) + 1), sentence)
        code = CODE[style]
        if rng.random() < 0.3:
            greeting = row.pick([g for g in GREETINGS if code in g.styles])
            sentences.insert(0, row.numbers(greeting.text))
        if rng.random() < 0.2:
            signoff = row.pick([g for g in SIGNOFFS if code in g.styles])
            sentences.append(row.numbers(signoff.text))
    segs: list[Seg] = []
    tagged: list[list[Mention]] = []
    final: list[list[Mention]] = []
    reversed_: list[bool] = []
    for said in sentences:
        if isinstance(said, message.Unit):
            body: list[Seg] = [s for block in said.sentences for s in block]
            tagged += [list(t) for t in said.tagged]
            final += [list(t) for t in said.final]
            reversed_ += list(said.reversed_)
        else:
            body = said
            found = _groups_of(body)
            tagged += found
            final += found
            reversed_ += [False] * len(found)
        segs += [" ", *body] if segs else body
    text, spans = _text_and_spans(segs)
    clauses = expand(final, env)
    planned = expand([g.mentions for g in groups] + [list(t) for u in units for t in u.final], env)
    if sorted(map(canonical_json, ([c] for c in clauses))) != sorted(
        map(canonical_json, ([c] for c in planned))
    ) or expand(groups_from_spans(text, spans), env) != expand(
        [t for t, u in zip(tagged, _unit_flags(sentences), strict=True) if not u], env
    ):
        raise RuntimeError(f"nl2ltl.corpus: the text {text!r} does not state its plan")
    meta = {
        "style": style,
        "held_out": row.used_held_out,
        "idioms": row.idioms,
        "level": level,
        "kinds": [u.kind for u in units],
        "tagged": [[[role, n] for role, n in t] for t in tagged],
        "reversed": [k for k, r in enumerate(reversed_) if r],
    }
    return text, env, {"clauses": clauses, "spans": spans, "meta": meta}


def _groups_of(segs: Sequence[Seg]) -> list[list[Mention]]:
    """The rule statements of a sentence's numbers, in order of first mention."""
    found: dict[int, list[Mention]] = {}
    for s in segs:
        if isinstance(s, Num) and s.role != "none":
            found.setdefault(s.group, []).append((s.role, int(s.digits)))
    return list(found.values())


def _unit_flags(sentences: Sequence[list[Seg] | message.Unit]) -> list[bool]:
    """Per tagged statement of the row, whether a unit of a message kind states it."""
    out: list[bool] = []
    for s in sentences:
        if isinstance(s, message.Unit):
            out += [True] * len(s.tagged)
        else:
            out += [False] * len(_groups_of(s))
    return out


def _text_and_spans(segs: Sequence[Seg]) -> tuple[str, list[dict[str, Any]]]:
    """The text of rendered segments and the span, role and group of each of its numbers."""
    text = "".join(s if isinstance(s, str) else s.digits for s in segs)
    spans, pos = [], 0
    for seg in segs:
        if isinstance(seg, Num):
            spans.append(
                {"start": pos, "end": pos + len(seg.digits), "role": seg.role, "group": seg.group}
            )
            pos += len(seg.digits)
        else:
            pos += len(seg)
    runs = [(m.start(), m.end()) for m in re.finditer(r"\d+", text)]
    if runs != [(s["start"], s["end"]) for s in spans]:  # a table has a digit or two numbers touch
        raise RuntimeError(f"nl2ltl.corpus: spans do not match the numbers of {text!r}")
    return text, spans


def _level(rng: random.Random, split: str) -> str:
    if split == "simple" or (split == "train" and rng.random() < 0.5):
        return "simple"
    return "empty" if rng.random() < 0.03 else "hard"


def generate_rows(
    *,
    seed: int,
    split: str,
    count: int,
    exclude: Collection[str] = (),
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
    return parse_user_message(row["messages"][1]["content"])[0]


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
