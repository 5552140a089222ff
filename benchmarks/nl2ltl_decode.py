"""What the constrained decoder costs next to the tagger's network, per command.

On the first ``--rows`` commands of a split, the network's label scores are computed once; then,
round after round, the decoder of this checkout (with its cues) and the network are
timed on the same commands, and with ``--against PATH`` the decoder of another checkout's
``nl2ltl/tagging.py`` too, side by side in one process. The best round of each is reported, in
ms per command. Pin it to one core for per-core figures: ``taskset -c 0``.

Run:  taskset -c 0 python benchmarks/nl2ltl_decode.py [--split hard] [--rows 400]
          [--against /tmp/old/nl2ltl/tagging.py]
"""

from __future__ import annotations

import argparse
import importlib.util
import sys
import time
from collections.abc import Callable
from typing import Any

from nl2ltl.corpus import test_split
from nl2ltl.lexicon import number_cues
from nl2ltl.schema import parse_user_message
from nl2ltl.tagging import decode, tokenize
from nl2ltl.translate import TaggerTranslator


def load_other(path: str, name: str) -> Any:
    """A module of another checkout, by file path, as ``name`` (it imports the rest of nl2ltl
    from this checkout)."""
    spec = importlib.util.spec_from_file_location(name, path)
    if spec is None or spec.loader is None:
        raise SystemExit(f"cannot load {path}")
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--split", default="hard", help="simple or hard (default hard)")
    ap.add_argument("--rows", type=int, default=400, help="commands (default 400)")
    ap.add_argument("--rounds", type=int, default=5, help="timing rounds (default 5)")
    ap.add_argument("--against", help="another checkout's nl2ltl/tagging.py")
    args = ap.parse_args(argv)
    tagger = TaggerTranslator().tagger
    cases = []
    for row in test_split(args.split, seed=0)[: args.rows]:
        text, _ = parse_user_message(row["messages"][1]["content"])
        tokens = tokenize(text)
        if any(t.is_number for t in tokens):
            cases.append((text, tokens, tagger.log_probs(tokens, text)))
    if not cases:
        ap.error("no command with a number in those rows")
    timed: dict[str, Callable[[], object]] = {
        "network": lambda: [tagger.log_probs(tok, text) for text, tok, _ in cases],
        "decoder": lambda: [decode(lp, cues=number_cues(text, tok)) for text, tok, lp in cases],
    }
    if args.against:
        other = load_other(args.against, "other_tagging").decode
        timed["other decoder"] = lambda: [other(lp) for _, _, lp in cases]
    best = dict.fromkeys(timed, float("inf"))
    for _ in range(args.rounds):
        for name, run in timed.items():
            start = time.perf_counter()
            run()
            best[name] = min(best[name], time.perf_counter() - start)
    print(f"{len(cases)} {args.split} commands, best of {args.rounds} rounds, ms per command")
    for name, seconds in best.items():
        print(f"  {name:14s} {seconds / len(cases) * 1000:7.3f}")
    if args.against:
        print(f"  decoder / other decoder: {best['decoder'] / best['other decoder']:.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
