"""The shipped ensemble's network against another checkout's, per command, side by side.

On the first ``--rows`` commands of a split, round after round, this checkout's
``nl2ltl/model.py`` and the one given by ``--against`` compute the shipped ensemble's label
scores for the same commands (the same weights file, loaded by each module). The best round of
each is reported in ms per command, with their ratio and the largest difference between their
log-probabilities. Pin it to one core for per-core figures: ``taskset -c 0``.

Run:  git worktree add /tmp/old HEAD~1
      taskset -c 0 python benchmarks/nl2ltl_gru.py --against /tmp/old/nl2ltl/model.py
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from nl2ltl_decode import load_other  # this script's folder is on the path when it runs

from nl2ltl.corpus import test_split
from nl2ltl.model import load_tagger
from nl2ltl.schema import parse_user_message
from nl2ltl.tagging import tokenize
from nl2ltl.translate import default_weights


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--against", required=True, help="another checkout's nl2ltl/model.py")
    ap.add_argument("--split", default="hard", help="simple or hard (default hard)")
    ap.add_argument("--rows", type=int, default=400, help="commands (default 400)")
    ap.add_argument("--rounds", type=int, default=5, help="timing rounds (default 5)")
    args = ap.parse_args(argv)
    taggers = {
        "this checkout": load_tagger(default_weights()),
        "other": load_other(args.against, "other_model").load_tagger(default_weights()),
    }
    cases = []
    for row in test_split(args.split, seed=0)[: args.rows]:
        text, _ = parse_user_message(row["messages"][1]["content"])
        tokens = tokenize(text)
        if any(t.is_number for t in tokens):
            cases.append((text, tokens))
    if not cases:
        ap.error("no command with a number in those rows")
    mine, theirs = ([t.log_probs(tok, text) for text, tok in cases] for t in taggers.values())
    diff = max(float(np.abs(a - b).max()) for a, b in zip(mine, theirs, strict=True))
    best = dict.fromkeys(taggers, float("inf"))
    for _ in range(args.rounds):
        for name, tagger in taggers.items():
            start = time.perf_counter()
            for text, tokens in cases:
                tagger.log_probs(tokens, text)
            best[name] = min(best[name], time.perf_counter() - start)
    print(f"{len(cases)} {args.split} commands, best of {args.rounds} rounds, ms per command")
    for name, seconds in best.items():
        print(f"  {name:14s} {seconds / len(cases) * 1000:7.3f}")
    print(f"  this checkout / other: {best['this checkout'] / best['other']:.2f}")
    print(f"  largest difference of a log-probability: {diff:.2e}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
