"""Where translators fail on the corpus's test splits: errors per held-out idiom, side by side.

    python benchmarks/nl2ltl_idioms.py --translator default --translator tagger:runs/x.safetensors

For every translator and split (simple, hard by default) it prints exact match overall, on the
rows without a held-out idiom and on the rows with one, then, for each held-out idiom of the
corpus grammar (``nl2ltl.corpus.IDIOMS``), how many test rows use it and how many of those each
translator gets wrong. One core, the translators one after the other on the same rows.
"""

from __future__ import annotations

import argparse
import sys
from collections import Counter

from nl2ltl.corpus import IDIOMS
from nl2ltl.evaluate import evaluate, load_split
from nl2ltl.translate import get_translator


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--translator", action="append", required=True, help="a translator spec")
    p.add_argument("--split", action="append", help="simple and hard unless given")
    p.add_argument("--top", type=int, default=15, help="idioms listed, most errors first")
    args = p.parse_args()
    from threadpoolctl import threadpool_limits

    threadpool_limits(1)
    specs = args.translator
    for split in args.split or ["simple", "hard"]:
        rows = load_split(split)
        uses: Counter[str] = Counter()
        for r in rows:
            for idiom in set(r["meta"]["idioms"]):
                if IDIOMS.get(idiom):
                    uses[idiom] += 1
        wrong: dict[str, Counter[str]] = {}
        print(f"\n## {split} ({len(rows)} rows)\n")
        print("| translator | exact | rows without held-out idiom | rows with one |")
        print("|---|---:|---:|---:|")
        for spec in specs:
            summary, errors = evaluate(get_translator(spec), rows)
            bad = {e["index"] for e in errors}
            plain = [i for i, r in enumerate(rows) if not r["meta"]["held_out"]]
            held = [i for i, r in enumerate(rows) if r["meta"]["held_out"]]
            counts: Counter[str] = Counter()
            for e in errors:
                for idiom in set(e["meta"]["idioms"]):
                    if IDIOMS.get(idiom):
                        counts[idiom] += 1
            wrong[spec] = counts

            def rate(idx: list[int], bad: set[int] = bad) -> str:
                return f"{sum(i not in bad for i in idx) / len(idx):.1%}" if idx else "-"

            print(f"| {spec} | {summary['exact']:.1%} | {rate(plain)} | {rate(held)} |")
        order = sorted(uses, key=lambda i: (-max(w[i] for w in wrong.values()), i))[: args.top]
        print(f"\nerrors per held-out idiom (rows using it), {split}:\n")
        print("| idiom | marker | rows | " + " | ".join(specs) + " |")
        print("|---|---|---:|" + "---:|" * len(specs))
        for idiom in order:
            cells = " | ".join(str(wrong[s][idiom]) for s in specs)
            print(f"| {idiom} | {IDIOMS[idiom]} | {uses[idiom]} | {cells} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
