"""Score a translator on a split: ``python -m nl2ltl.training.evaluate --split hard``.

Metrics per command, averaged over the split:

- ``parse_ok``: the translator read every statement (no error, no unparsable answer);
- ``schema_ok``: that, and the clauses are valid clause objects with ids inside the environment;
- ``exact``: canonical JSON equal to the reference (sorted keys, compact; order matters). The
  clauses are those of the message reading (:func:`nl2ltl.discourse.read_message`): a statement
  the translator refuses is left out and the others still count;
- ``order_invariant``: the same multiset of clauses;
- ``semantic``: the conjunction of the predicted clauses is equivalent to the reference's,
  decided by ltlshield (the same rules, however written);
- latency p50 / p95 / mean per command, in milliseconds (wall time of ``read_message``, which
  splits the message, classifies its statements and runs the translator once per rule
  statement, on the statements up to it);
- for a tagger translator, ``unsure_commands``: the share of commands whose confidence is below
  :data:`nl2ltl.translate.UNSURE_BELOW` (where ``nl2ltl translate`` asks for a second look),
  and ``unsure_errors``: the share of the errors among them;
- when rows have a ``"kind"`` field, ``by_kind``: per kind, its commands, its exact match and
  ``with_extra_clause``, how many of its rows got a clause the reference does not have (for
  the kind ``"not a rule"``: rules read into text that states none).

Splits: ``simple`` and ``hard`` are the corpus's test splits (``nl2ltl.corpus``, seed 0, the
paper's sizes); ``operator``, ``blind``, ``blind2`` and ``blind3`` the hand-written commands in
``nl2ltl/data/`` (a development set and three blind ones, see docs/nl2ltl.md); or any JSONL
file in the paper's chat format. Writes ``summary.json`` and ``errors.jsonl`` (every command
not matched exactly) to ``--out``.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections import Counter
from collections.abc import Callable, Sequence
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from ltlshield.classify import equivalent
from ltlshield.clauses import clause_from_dict
from ltlshield.normal import conjunction
from nl2ltl.discourse import read_message
from nl2ltl.schema import (
    AnswerError,
    NL2LTLError,
    canonical_json,
    check_clauses,
    parse_user_message,
)
from nl2ltl.translate import (
    UNSURE_BELOW,
    TaggerTranslator,
    Translator,
    get_translator,
)

__all__ = ["evaluate", "load_split", "main", "semantic_match"]


def load_split(name: str, *, seed: int = 0) -> list[dict[str, Any]]:
    """The rows of a split: ``simple``, ``hard``, ``operator``, ``blind``, ``blind2``, ``blind3``
    or a JSONL file."""
    if name in ("simple", "hard"):
        from nl2ltl.corpus import test_split

        return test_split(name, seed=seed)
    files = {
        "operator": "operator_rules.jsonl",
        "blind": "operator_blind.jsonl",
        "blind2": "operator_blind2.jsonl",
        "blind3": "operator_blind3.jsonl",
    }
    if name in files:
        path = Path(str(resources.files("nl2ltl") / "data" / files[name]))
    else:
        path = Path(name)
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except OSError as err:
        raise FileNotFoundError(f"cannot read split {name!r}: {err.strerror or err}") from err
    rows = []
    for i, line in enumerate(lines, 1):
        if line.strip():
            try:
                rows.append(json.loads(line))
            except json.JSONDecodeError as err:
                raise ValueError(f"{path}:{i}: not JSON: {err}") from err
    return rows


def semantic_match(pred: Sequence[dict[str, Any]], ref: Sequence[dict[str, Any]]) -> bool:
    """Whether two clause lists state the same rules (equivalent conjunctions)."""
    if {canonical_json([c]) for c in pred} == {canonical_json([c]) for c in ref}:
        return True
    if not pred or not ref:
        return False
    f = conjunction([clause_from_dict(c).to_formula() for c in pred])
    g = conjunction([clause_from_dict(c).to_formula() for c in ref])
    return equivalent(f, g)


def evaluate(
    translator: Translator,
    rows: Sequence[dict[str, Any]],
    *,
    progress: Callable[[int, int], None] | None = None,
) -> tuple[dict[str, Any], list[dict[str, Any]]]:
    """Score ``translator`` on ``rows``; returns the summary and the errors (no I/O here)."""
    counts = Counter[str]()
    latencies: list[float] = []
    errors: list[dict[str, Any]] = []
    kinds: dict[str, Counter[str]] = {}
    for i, row in enumerate(rows):
        text, env = parse_user_message(row["messages"][1]["content"])
        reference = json.loads(row["messages"][2]["content"])
        start = time.perf_counter()
        reading = read_message(text, env, translator=translator)
        latencies.append(time.perf_counter() - start)
        pred = list(reading.clauses)
        problem = ""
        if reading.errors:
            err = reading.errors[0].error
            kind = "unparsable answer" if isinstance(err, AnswerError) else "translation error"
            problem = f"{kind}: {err}"
        unsure = None if reading.confidence is None else reading.confidence < UNSURE_BELOW
        counts["unsure"] += bool(unsure)
        counts["parse_ok"] += not reading.errors
        try:
            check_clauses(pred, env)
            counts["schema_ok"] += not reading.errors
        except NL2LTLError as err:
            problem = f"schema: {err}"
        exact = canonical_json(pred) == canonical_json(reference)
        counts["exact"] += exact
        counts["order_invariant"] += Counter(canonical_json([c]) for c in pred) == Counter(
            canonical_json([c]) for c in reference
        )
        counts["semantic"] += not problem.startswith("schema") and semantic_match(pred, reference)
        if "kind" in row:
            k = kinds.setdefault(str(row["kind"]), Counter())
            k["commands"] += 1
            k["exact"] += exact
            ref = {canonical_json([c]) for c in reference}
            k["with_extra_clause"] += any(canonical_json([c]) not in ref for c in pred)
        if not exact:
            errors.append(
                {
                    "index": i,
                    "text": text,
                    "environment": env.to_dict(),
                    "expected": reference,
                    "predicted": pred,
                    "problem": problem,
                    "unsure": unsure,
                    "meta": row.get("meta"),
                    **({"kind": row["kind"]} if "kind" in row else {}),
                }
            )
        if progress is not None:
            progress(i + 1, len(rows))
    n = len(rows)
    lat = np.array(latencies) * 1000 if latencies else np.zeros(1)
    summary: dict[str, Any] = {
        "commands": n,
        **{
            k: counts[k] / n if n else 0.0
            for k in ("parse_ok", "schema_ok", "exact", "order_invariant", "semantic")
        },
        "latency_ms_p50": float(np.percentile(lat, 50)),
        "latency_ms_p95": float(np.percentile(lat, 95)),
        "latency_ms_mean": float(lat.mean()),
    }
    if isinstance(translator, TaggerTranslator) and n:  # the second-look note's reach
        summary["unsure_commands"] = counts["unsure"] / n
        summary["unsure_errors"] = (
            sum(bool(e["unsure"]) for e in errors) / len(errors) if errors else 0.0
        )
    idx = [i for i, r in enumerate(rows) if (r.get("meta") or {}).get("held_out")]
    if idx:
        wrong = {e["index"] for e in errors}
        summary["held_out_commands"] = len(idx)
        summary["held_out_exact"] = sum(i not in wrong for i in idx) / len(idx)
    if kinds:
        summary["by_kind"] = {
            k: {
                "commands": c["commands"],
                "exact": c["exact"] / c["commands"],
                "with_extra_clause": c["with_extra_clause"],
            }
            for k, c in kinds.items()
        }
    return summary, errors


def main(argv: Sequence[str] | None = None) -> int:
    """The command line; exit 0 ok, 2 usage or input error."""
    p = argparse.ArgumentParser(
        prog="python -m nl2ltl.training.evaluate", description=__doc__.splitlines()[0]
    )
    p.add_argument(
        "--split",
        required=True,
        help="simple, hard, operator, blind, blind2, blind3 or a JSONL file",
    )
    p.add_argument(
        "--translator",
        default="default",
        help="default, rules, tagger:PATH, encoder:FOLDER, mix:A+B, hf:PATH",
    )
    p.add_argument("--out", default=None, help="folder for summary.json and errors.jsonl")
    p.add_argument("--limit", type=int, default=None, help="only the first N commands")
    p.add_argument("--threads", type=int, default=1, help="BLAS threads (latency is per core)")
    args = p.parse_args(argv)
    _limit_threads(args.threads)
    try:
        translator = get_translator(args.translator)
        rows = load_split(args.split)
    except (OSError, ValueError, NL2LTLError, ImportError) as err:
        print(f"nl2ltl evaluate: {err}", file=sys.stderr)
        return 2
    if args.limit is not None:
        rows = rows[: args.limit]
    from tqdm import tqdm

    bar = tqdm(
        total=len(rows), desc=f"{args.translator} on {args.split}", file=sys.stderr, disable=None
    )
    summary, errors = evaluate(translator, rows, progress=lambda i, n: bar.update(1))
    bar.close()
    summary = {"split": args.split, "translator": args.translator, **summary}
    print(json.dumps(summary, indent=1))
    if args.out:
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        (out / "summary.json").write_text(json.dumps(summary, indent=1) + "\n", encoding="utf-8")
        with (out / "errors.jsonl").open("w", encoding="utf-8") as fh:
            for e in errors:
                fh.write(json.dumps(e) + "\n")
        print(f"wrote {out / 'summary.json'} and {out / 'errors.jsonl'}", file=sys.stderr)
    return 0


def _limit_threads(n: int) -> None:
    from threadpoolctl import threadpool_limits

    threadpool_limits(n)


if __name__ == "__main__":
    sys.exit(main())
