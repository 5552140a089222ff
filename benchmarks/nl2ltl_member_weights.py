"""The default ensemble with its two members weighted unequally, on fresh draws.

    python benchmarks/nl2ltl_member_weights.py --seed 10 --seed 11

The shipped ``TaggerEnsemble`` averages its members' label probabilities with equal weights.
For each weight ``w`` of member 0 (``1 - w`` for member 1) this scores the mixture
``w p0 + (1 - w) p1`` by exact match, per split, on the draws
``nl2ltl.corpus.test_split(name, seed=S)``. Each member runs once per row; the mixtures are
decoded from those. One core.
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

import numpy as np

from nl2ltl.evaluate import load_split
from nl2ltl.schema import NL2LTLError, canonical_json, parse_user_message
from nl2ltl.translate import TaggerTranslator, get_translator

WEIGHTS = (0.0, 0.3, 0.4, 0.45, 0.5, 0.55, 0.6, 0.7, 1.0)


class _Weighted:
    """The default's two members mixed with weight ``w`` on member 0; each member runs once
    per command, the mixtures for every weight reuse its output."""

    def __init__(self, members: tuple[Any, Any]) -> None:
        self.members = members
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


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seed", action="append", type=int, required=True, help="a draw's seed")
    args = p.parse_args()
    from threadpoolctl import threadpool_limits

    threadpool_limits(1)
    default = get_translator("default")
    assert isinstance(default, TaggerTranslator)
    weighted = _Weighted(tuple(default.tagger.members))
    mixed = TaggerTranslator(tagger=weighted)
    print("| split | rows | " + " | ".join(f"w = {w}" for w in WEIGHTS) + " |")
    print("|---|---:|" + "---:|" * len(WEIGHTS))
    for split in ("simple", "hard"):
        exact = np.zeros(len(WEIGHTS), int)
        rows = 0
        for seed in args.seed:
            for row in load_split(split, seed=seed):
                rows += 1
                text, env = parse_user_message(row["messages"][1]["content"])
                for j, w in enumerate(WEIGHTS):
                    weighted.w = w
                    try:
                        got = canonical_json(mixed.translate(text, env))
                    except NL2LTLError:  # an id outside the environment: not exact
                        got = None
                    exact[j] += got == row["messages"][2]["content"]
        print(f"| {split} | {rows} | " + " | ".join(str(int(e)) for e in exact) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
