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
  instead of the shipped equal weights, for several weights ``w`` of member 0;
- *prior*: exact match and missed-rule rows when every label whose role the baseline gives the
  number (:func:`nl2ltl.lexicon.rule_roles`) gains ``delta`` in log-probability before decoding,
  a soft vote of the baseline on top of the roles member 0 already reads.

One core. Nothing here is shipped: it measures whether another referee could help (see
docs/results.md).
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

import numpy as np
from nl2ltl_draws import missed_rule  # this script's folder is on the path when it runs

from nl2ltl.lexicon import RULE_ROLES, rule_roles
from nl2ltl.schema import NL2LTLError, canonical_json, parse_user_message
from nl2ltl.tagging import LABELS
from nl2ltl.training.evaluate import load_split
from nl2ltl.translate import TaggerTranslator, get_translator

THRESHOLDS = (0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9)
WEIGHTS = (0.0, 0.3, 0.4, 0.45, 0.5, 0.55, 0.6, 0.7, 1.0)
DELTAS = (0.0, 0.5, 1.0, 2.0, 3.0, 5.0)
#: The baseline's role (a column of ``rule_roles``) that backs each role of a label: a place
#: backs the task, depot and node labels; a chain's tasks are predecessors and successors.
_BACKS = {
    "robot": ("robot",),
    "task": ("place",),
    "depot": ("place",),
    "node": ("place",),
    "pred": ("pred",),
    "succ": ("succ",),
    "chain": ("pred", "succ"),
}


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


class Prior:
    """A tagger whose labels gain ``delta`` in log-probability where the rule baseline gives
    the number that label's role; the tagger runs once per command."""

    def __init__(self, tagger: Any) -> None:
        self.tagger = tagger
        self.delta = 0.0
        self._text: str | None = None
        self._base = np.zeros(0)
        self._bias = np.zeros(0)
        columns = [
            [RULE_ROLES.index(r) for r in _BACKS[label.split("-", 1)[1]]] if i else []
            for i, label in enumerate(LABELS)
        ]
        self._backs = np.zeros((len(RULE_ROLES), len(LABELS)), np.float32)
        for label, cols in enumerate(columns):
            self._backs[cols, label] = 1.0

    def log_probs(self, tokens: Any, text: str = "") -> np.ndarray:
        if text != self._text:
            numbers = [i for i, t in enumerate(tokens) if t.is_number]
            self._base = np.asarray(self.tagger.log_probs(tokens, text))
            roles = rule_roles(text, tokens)[numbers]
            self._text, self._bias = text, np.minimum(roles @ self._backs, 1.0)
        out = self._base + self.delta * self._bias
        return out - np.logaddexp.reduce(out, axis=1, keepdims=True)


def missed(reference: str, got: str | None) -> bool:
    """Whether a reference clause is absent from the answer (a reversed order counts)."""
    predicted = None if got is None else json.loads(got)
    return missed_rule({"expected": json.loads(reference), "predicted": predicted})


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
    prior = Prior(default.tagger)
    primed = TaggerTranslator(tagger=prior)
    print(
        "| split | rows | default | tie-break | members differ | "
        + " | ".join(f"back-off < {t}" for t in THRESHOLDS)
        + " |"
    )
    print("|---|---:|---:|---:|---:|" + "---:|" * len(THRESHOLDS))
    flags, by_weight, by_delta = [], [], []
    for split in ("simple", "hard"):
        ok, rule_ok, tie_ok, conf, differ = [], [], [], [], 0
        weight_ok = np.zeros(len(WEIGHTS), int)
        delta_ok, delta_missed = np.zeros(len(DELTAS), int), np.zeros(len(DELTAS), int)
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
                for j, delta in enumerate(DELTAS):
                    prior.delta = delta
                    got = answer(primed, text, env)
                    delta_ok[j] += got == ref
                    delta_missed[j] += got != ref and missed(ref, got)
        good, base, c = np.array(ok), np.array(rule_ok), np.array(conf)
        backs = [np.where(c < t, base, good).mean() for t in THRESHOLDS]
        print(
            f"| {split} | {len(good)} | {good.mean():.2%} | {np.mean(tie_ok):.2%} | {differ} | "
            + " | ".join(f"{b:.2%}" for b in backs)
            + " |"
        )
        flags += [(split, t, (c < t).mean(), (c < t)[~good].mean()) for t in THRESHOLDS]
        by_weight.append((split, len(good), weight_ok))
        by_delta.append((split, len(good), delta_ok, delta_missed))
    print("\n| split | confidence below | rows flagged | errors flagged |\n|---|---:|---:|---:|")
    for split, t, rows, errors in flags:
        print(f"| {split} | {t} | {rows:.1%} | {errors:.1%} |")
    print("\n| split | rows | " + " | ".join(f"w = {w}" for w in WEIGHTS) + " |")
    print("|---|---:|" + "---:|" * len(WEIGHTS))
    for split, n, counts in by_weight:
        print(f"| {split} | {n} | " + " | ".join(str(int(k)) for k in counts) + " |")
    print("\nexact / missed-rule rows with the baseline's prior")
    print("| split | rows | " + " | ".join(f"delta = {d}" for d in DELTAS) + " |")
    print("|---|---:|" + "---:|" * len(DELTAS))
    for split, n, exact, miss in by_delta:
        cells = " | ".join(f"{int(e)} / {int(m)}" for e, m in zip(exact, miss, strict=True))
        print(f"| {split} | {n} | {cells} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
