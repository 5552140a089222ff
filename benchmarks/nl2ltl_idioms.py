"""Where translators fail on the corpus's test splits: errors per held-out idiom, side by side.

    python benchmarks/nl2ltl_idioms.py --translator default --translator tagger:runs/x.safetensors

For every translator and split (simple, hard by default) it prints exact match overall, on the
rows without a held-out idiom and on the rows with one, then, for each held-out idiom of the
corpus grammar (``nl2ltl.corpus.IDIOMS``), how many test rows use it and how many of those each
translator gets wrong. One core, the translators one after the other on the same rows.
``--plot FILE`` also draws those counts as bars (PNG), one panel per split.
"""

from __future__ import annotations

import argparse
import sys
from collections import Counter

from nl2ltl.corpus import IDIOMS
from nl2ltl.training.evaluate import evaluate, load_split
from nl2ltl.translate import get_translator


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--translator", action="append", required=True, help="a translator spec")
    p.add_argument("--split", action="append", help="simple and hard unless given")
    p.add_argument("--top", type=int, default=15, help="idioms listed, most errors first")
    p.add_argument("--plot", help="PNG file: errors per held-out idiom, one panel per split")
    p.add_argument("--label", action="append", help="a name per translator for the plot")
    args = p.parse_args()
    from threadpoolctl import threadpool_limits

    threadpool_limits(1)
    specs = args.translator
    panels = []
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
        panels.append((split, [(IDIOMS[i], uses[i], [wrong[s][i] for s in specs]) for i in order]))
    if args.plot:
        _plot(panels, args.label or specs, args.plot)
    return 0


def _plot(panels: list, labels: list[str], out: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    fig, axes = plt.subplots(1, len(panels), figsize=(6.5 * len(panels), 6), squeeze=False)
    for ax, (split, rows) in zip(axes[0], panels, strict=True):
        y = np.arange(len(rows))
        h = 0.8 / len(labels)
        for j, label in enumerate(labels):
            ax.barh(y + j * h, [r[2][j] for r in rows], height=h, label=label)
        ax.set_yticks(y + 0.4 - h / 2, [f'"{r[0]}" ({r[1]} rows)' for r in rows])
        ax.invert_yaxis()
        ax.set_xlabel("commands wrong")
        ax.set_title(f"{split}: errors per held-out idiom")
        ax.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    sys.exit(main())
