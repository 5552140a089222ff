"""Who should decide where the default ensemble hesitates: the rule baseline, or a member.

    python benchmarks/nl2ltl_referee.py --seed 12 --seed 13

For every row of the draws (``nl2ltl.corpus.test_split(name, seed=S)``, simple and hard) it
computes the default's answer, its confidence (``TaggerTranslator.confidence``: the smallest
probability of a chosen label over the command's numbers), each member's own answer and the
rule baseline's. Then, per split:

- *back-off*: exact match when the baseline's answer replaces the ensemble's on the rows whose
  confidence is below each threshold;
- *tie-break*: exact match when, on the rows where the two members' answers differ, the one
  the baseline agrees with is taken (if exactly one is);
- how many rows, and how many of the errors, each threshold flags;
- *weights*: exact match when the members' probabilities are mixed as ``w p0 + (1 - w) p1``
  instead of the shipped equal weights, for several weights ``w`` of member 0.

One core. Nothing here is shipped: it measures whether another referee could help (see
docs/results.md).
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

import numpy as np

from nl2ltl.evaluate import load_split
from nl2ltl.schema import NL2LTLError, canonical_json, parse_user_message
from nl2ltl.translate import TaggerTranslator, get_translator

THRESHOLDS = (0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9)
WEIGHTS = (0.0, 0.3, 0.4, 0.45, 0.5, 0.55, 0.6, 0.7, 1.0)


class Weighted:
    """Two taggers mixed with weight ``w`` on the first; each runs once per command, and the
    mixtures for other weights reuse its output."""

    def __init__(self, members: Any) -> None:
        self.members = tuple(members)
        self.w = 0.5
        self._text: str | None = None
        self._probs: tuple[np.ndarray, np.ndarray] = (np.zeros(0), np.zeros(0))

    def log_probs(self, tokens: Any, text: str = "") -> np.ndarray:
        if text != self._text:
            first, second = (np.exp(m.log_probs(tokens, text)) for m in self.members)
            self._text, self._probs = text, (first, second)
        first, second = self._probs
        out: np.ndarray = np.log(self.w * first + (1 - self.w) * second + 1e-30)
        return out


def answer(translator: Any, text: str, env: Any) -> str | None:
    """The canonical JSON of a translator's clauses, or None where it raised."""
    try:
        return canonical_json(translator.translate(text, env))
    except NL2LTLError:  # an id outside the environment, an unparsable answer: not exact
        return None


def read(translator: TaggerTranslator, text: str, env: Any) -> tuple[str | None, float]:
    """:func:`answer` and the confidence of a tagger translator, from one reading."""
    try:
        clauses, confidence = translator.translate_with_confidence(text, env)
    except NL2LTLError:  # the reading is kept by no one: read again for the confidence
        return None, translator.confidence(text)
    return canonical_json(clauses), confidence


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seed", action="append", type=int, required=True, help="a draw's seed")
    args = p.parse_args()
    from threadpoolctl import threadpool_limits

    threadpool_limits(1)
    default = get_translator("default")
    assert isinstance(default, TaggerTranslator)
    members = [TaggerTranslator(tagger=m) for m in default.tagger.members]
    weighted = Weighted(default.tagger.members)
    mixed = TaggerTranslator(tagger=weighted)
    rules = get_translator("rules")
    print(
        "| split | rows | default | tie-break | members differ | "
        + " | ".join(f"back-off < {t}" for t in THRESHOLDS)
        + " |"
    )
    print("|---|---:|---:|---:|---:|" + "---:|" * len(THRESHOLDS))
    flags, by_weight = [], []
    for split in ("simple", "hard"):
        ok, rule_ok, tie_ok, conf, differ = [], [], [], [], 0
        weight_ok = np.zeros(len(WEIGHTS), int)
        for seed in args.seed:
            for row in load_split(split, seed=seed):
                text, env = parse_user_message(row["messages"][1]["content"])
                ref = row["messages"][2]["content"]
                (mine, confidence), theirs = read(default, text, env), answer(rules, text, env)
                own = [answer(m, text, env) for m in members]
                pick = mine
                if len(set(own)) > 1:
                    differ += 1
                    agree = [o for o in own if o == theirs]
                    pick = agree[0] if len(agree) == 1 else mine
                ok.append(mine == ref)
                rule_ok.append(theirs == ref)
                tie_ok.append(pick == ref)
                conf.append(confidence)
                for j, w in enumerate(WEIGHTS):
                    weighted.w = w
                    weight_ok[j] += answer(mixed, text, env) == ref
        good, base, c = np.array(ok), np.array(rule_ok), np.array(conf)
        backs = [np.where(c < t, base, good).mean() for t in THRESHOLDS]
        print(
            f"| {split} | {len(good)} | {good.mean():.2%} | {np.mean(tie_ok):.2%} | {differ} | "
            + " | ".join(f"{b:.2%}" for b in backs)
            + " |"
        )
        flags += [(split, t, (c < t).mean(), (c < t)[~good].mean()) for t in THRESHOLDS]
        by_weight.append((split, len(good), weight_ok))
    print("\n| split | confidence below | rows flagged | errors flagged |\n|---|---:|---:|---:|")
    for split, t, rows, errors in flags:
        print(f"| {split} | {t} | {rows:.1%} | {errors:.1%} |")
    print("\n| split | rows | " + " | ".join(f"w = {w}" for w in WEIGHTS) + " |")
    print("|---|---:|" + "---:|" * len(WEIGHTS))
    for split, n, counts in by_weight:
        print(f"| {split} | {n} | " + " | ".join(str(int(k)) for k in counts) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
