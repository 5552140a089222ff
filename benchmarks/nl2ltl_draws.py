"""Translators on fresh draws of the corpus's test splits: exact matches and missed rules.

    python benchmarks/nl2ltl_draws.py --seed 6 --seed 7 --translator default \\
        --translator tagger:runs/x.safetensors

A draw is ``nl2ltl.corpus.test_split(name, seed=S)``: other rows than the test splits (seed 0),
the same generator and the same held-out idioms. Choosing between models on a draw nobody has
read keeps the test splits out of the choice. For every translator, split and seed it prints
the exact matches and the rows with a *missed rule* (a reference clause absent from the
prediction; a reversed order counts): the unsafe error, since an operator must notice a rule
that is not there, while a spurious one is rejected at ``--confirm``. Then the totals per
translator and split, with the 95% interval of the exact match. One core, the translators
one after the other on the same rows.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import defaultdict
from typing import Any

from nl2ltl.training.evaluate import evaluate, load_split
from nl2ltl.translate import get_translator


def missed_rule(error: dict[str, Any]) -> bool:
    """Whether an error row of :func:`nl2ltl.training.evaluate.evaluate` lacks a reference
    clause."""
    got = {json.dumps(c, sort_keys=True) for c in error["predicted"] or []}
    return any(json.dumps(c, sort_keys=True) not in got for c in error["expected"])


def score(translator: Any, rows: list[dict[str, Any]]) -> tuple[int, int]:
    """(exact matches, rows with a missed rule) of ``translator`` on ``rows``; an exact row
    misses nothing, so only the errors are read."""
    summary, errors = evaluate(translator, rows)
    return round(summary["exact"] * len(rows)), sum(map(missed_rule, errors))


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--translator", action="append", required=True, help="a translator spec")
    p.add_argument("--seed", action="append", type=int, required=True, help="a draw's seed")
    p.add_argument("--split", action="append", help="simple and hard unless given")
    args = p.parse_args()
    from threadpoolctl import threadpool_limits

    threadpool_limits(1)
    translators = {spec: get_translator(spec) for spec in args.translator}
    totals: dict[tuple[str, str], list[int]] = defaultdict(lambda: [0, 0, 0])
    print("| translator | split | seed | rows | exact | missed-rule rows |")
    print("|---|---|---:|---:|---:|---:|")
    splits = args.split or ["simple", "hard"]
    for seed in args.seed:
        for split in splits:
            rows = load_split(split, seed=seed)
            for spec, translator in translators.items():
                exact, missed = score(translator, rows)
                for key in ((spec, split), (spec, "all")):
                    t = totals[key]
                    t[0], t[1], t[2] = t[0] + len(rows), t[1] + exact, t[2] + missed
                print(
                    f"| {spec} | {split} | {seed} | {len(rows)} | "
                    f"{exact} ({exact / len(rows):.2%}) | {missed} |",
                    flush=True,
                )
    print(
        "\n| translator | split | rows | exact | 95% interval | missed-rule rows |"
        "\n|---|---|---:|---:|---:|---:|"
    )
    rows_of = [*splits, "all"] if len(splits) > 1 else splits
    for spec, split in ((t, s) for t in translators for s in rows_of):
        n, exact, missed = totals[spec, split]
        low, high = interval(exact, n)
        print(
            f"| {spec} | {split} | {n} | {exact} ({exact / n:.2%}) | "
            f"{low:.2%}-{high:.2%} | {missed} |"
        )
    return 0


def interval(successes: int, trials: int) -> tuple[float, float]:
    """The 95% Wilson score interval of a rate (scipy's): the draws are independent rows of
    one distribution, so it bounds the translator's exact match on that distribution."""
    from scipy.stats import binomtest

    ci = binomtest(successes, trials).proportion_ci(confidence_level=0.95, method="wilson")
    return float(ci.low), float(ci.high)


if __name__ == "__main__":
    sys.exit(main())
