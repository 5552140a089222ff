"""The report of ``robosched bench``: its markdown tables (:func:`markdown_tables`), beside the
paper's makespans, the makespan plot (:func:`plot_makespans`), the report's section around them
(:func:`report_section`) and its place in a markdown file (:func:`update_markdown`), all read
from the records of :mod:`robosched.bench`.
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from robosched.bench import BOUND, TABLES, Outputs, unbudgeted_names
from robosched.methods.budget import PAPER_BUDGETS
from robosched.run import mean_std, summarize
from robosched.sim import EpisodeResult

__all__ = ["PAPER", "markdown_tables", "plot_makespans", "report_section", "update_markdown"]


#: The paper's makespans (Tables III-V) for comparison; None: no successful episode.
PAPER: dict[str, dict[str, tuple[float | None, ...]]] = {
    "III": {
        "Greedy": (22.75, 29.64, 25.58, 24.78),
        "GA": (33.67, 56.83, 55.31, 57.11),
        "AVNR": (25.67, 42.71, 41.88, 44.16),
        "ALIS-WC": (19.97, 25.57, 21.45, 20.03),
    },
    "IV": {
        "Greedy": (23.15, 31.54, 25.99, 25.84),
        "GA": (38.17, 60.06, 52.45, 55.85),
        "AVNR": (None, None, None, None),
        "ALIS-WC": (21.18, 27.04, 22.27, 21.19),
    },
    "V": {"Greedy": (29.96,), "ALIS-WC": (26.28,)},
}


_MARK_START = "<!-- robosched bench: start -->"
_MARK_END = "<!-- robosched bench: end -->"


def _select(
    records: Mapping[tuple[Any, ...], dict[str, Any]], table: str, tier: str, method: str,
    scale: float | None,
) -> list[dict[str, Any]]:  # fmt: skip
    want = None if scale is None else round(PAPER_BUDGETS[tier] * scale, 6)
    return [
        r
        for (t, ti, _, m, b), r in records.items()
        if t == table and ti == tier and m == method and b == want
    ]


def _series(
    records: Mapping[tuple[Any, ...], dict[str, Any]], table: str, methods: Sequence[str]
) -> list[tuple[str, str, float | None]]:
    """``(label, method, budget scale)`` of every method and budget in the table's records, the
    paper's budget first; methods without a budget have scale None."""
    unbudgeted = unbudgeted_names()
    out: list[tuple[str, str, float | None]] = []
    for m in methods:
        if m in unbudgeted:
            out.append(("lower bound" if m == BOUND else m, m, None))
            continue
        scales = {
            round(b / PAPER_BUDGETS[ti], 6)
            for (t, ti, _, mm, b), _r in records.items()
            if t == table and mm == m and b is not None
        }
        for sc in sorted(scales, reverse=True):
            out.append((m if sc == 1 else f"{m} (budget x{sc:g})", m, sc))
    return out


def markdown_tables(
    records: Mapping[tuple[Any, ...], dict[str, Any]],
    *,
    tables: Sequence[str] = ("III", "IV", "V"),
    methods: Sequence[str] = ("greedy", "ga", "avnr", "ortools", BOUND),
) -> str:
    """Markdown: per table, makespan (mean ± sd over successes, and x Greedy) per method, budget
    and tier, then success rate, LTL satisfaction, distance and solving time. Every budget found
    in the records gets its own row (``ga (budget x0.05)``: 5% of the paper's budgets)."""
    lines: list[str] = []
    for t in tables:
        title, cols = TABLES[t]
        tiers = [tier for tier, _ in cols]
        head = " | ".join(f"tier {x}" if x != "stress" else "stress" for x in tiers)
        lines += [f"#### {title}", "", f"| makespan | {head} |", "|---|" + "---|" * len(tiers)]
        greedy_mean = {
            tier: mean_std([r["makespan"] for r in _select(records, t, tier, "greedy", None)])[0]
            for tier in tiers
        }
        detail: list[str] = []
        for name, m, scale in _series(records, t, methods):
            cells, info = [], []
            for tier in tiers:
                recs = _select(records, t, tier, m, scale)
                if not recs:
                    cells.append("")
                    info.append("")
                    continue
                if m == BOUND:
                    mean, std = mean_std([r["makespan"] for r in recs])
                else:
                    su = summarize(m, [EpisodeResult.from_dict(r) for r in recs])
                    mean, std = su.makespan_mean, su.makespan_std
                    info.append(
                        f"{100 * su.success_rate:.0f}% / {100 * su.ltl_satisfaction_rate:.0f}% / "
                        f"{su.travel_distance_mean:.1f} / {su.solve_time_mean:.2f}"
                    )
                g = greedy_mean[tier]
                ratio = f" ({mean / g:.3f} x)" if g == g and mean == mean else ""
                n = f" [{len(recs)}]" if len(recs) != 30 else ""
                cells.append(f"{mean:.2f} ± {std:.2f}{ratio}{n}")
            lines.append(f"| {name} | " + " | ".join(cells) + " |")
            if m != BOUND:
                detail.append(f"| {name} | " + " | ".join(info) + " |")
        for name, values in PAPER.get(t, {}).items():
            shown = ["- (0% success)" if v is None else f"{v:.2f}" for v in values]
            lines.append(f"| *paper: {name}* | " + " | ".join(shown) + " |")
        lines += [
            "",
            f"| success / LTL sat. / distance / solve s | {head} |",
            "|---|" + "---|" * len(tiers),
            *detail,
            "",
        ]
        use = _budget_use(records, t, methods)
        if use:
            lines += ["Largest solve time / budget: " + ", ".join(use) + ".", ""]
    return "\n".join(lines)


def _budget_use(
    records: Mapping[tuple[Any, ...], dict[str, Any]], table: str, methods: Sequence[str]
) -> list[str]:
    """Per budgeted method of the table: the largest ratio of wall time to budget."""
    out = []
    for m in methods:
        ratios = [
            r["solve_time"] / b
            for (t, _, _, mm, b), r in records.items()
            if t == table and mm == m and b and "solve_time" in r
        ]
        if ratios:
            out.append(f"{m} {max(ratios):.3f}")
    return out


def plot_makespans(
    records: Mapping[tuple[Any, ...], dict[str, Any]],
    path: str | Path,
    *,
    tables: Sequence[str] = ("III", "IV", "V"),
    methods: Sequence[str] = ("greedy", "ga", "avnr", "ortools", BOUND),
) -> Path:
    """A PNG: mean makespan per tier and method, one panel per table (needs matplotlib)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ratios = [len(TABLES[t][1]) + 0.6 for t in tables]
    fig, axes = plt.subplots(
        1, len(tables), figsize=(1.0 + 1.2 * sum(ratios), 5.0), squeeze=False,
        gridspec_kw={"width_ratios": ratios}, sharey=True,
    )  # fmt: skip
    series: list[tuple[str, str, float | None]] = []
    for t in tables:  # one colour per (method, budget) across the panels
        series += [x for x in _series(records, t, methods) if x not in series]
    colours = [plt.get_cmap("tab10")(i) for i in range(10)]
    width = 0.8 / max(1, len(series))
    for ax, t in zip(axes[0], tables, strict=True):
        title, cols = TABLES[t]
        tiers = [tier for tier, _ in cols]
        x = np.arange(len(tiers))
        for i, (label, m, scale) in enumerate(series):
            means, stds = [], []
            for tier in tiers:
                ok = [r["makespan"] for r in _select(records, t, tier, m, scale) if r["success"]]
                mean, std = mean_std(ok)
                means.append(mean)
                stds.append(std)
            style: dict[str, Any] = (
                {"hatch": "//", "fill": False, "edgecolor": "0.3"}
                if m == BOUND
                else {"color": colours[i % len(colours)]}
            )
            ax.bar(
                x + (i - (len(series) - 1) / 2) * width, means, width, yerr=stds,
                label=label, capsize=2, **style,
            )  # fmt: skip
        ax.set_xticks(x, [f"tier {tt}" if tt != "stress" else "stress" for tt in tiers])
        ax.set_title(title.split(":")[0] if t == "V" else title, fontsize=9)  # V's is long
        ax.grid(axis="y", alpha=0.3)
    axes[0][0].set_ylabel("makespan (mean ± sd over the tier seeds)")
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=min(4, len(labels)), fontsize=8,
               frameon=False)  # fmt: skip
    rows = (len(labels) + 3) // 4
    fig.tight_layout(rect=(0, 0.06 * rows, 1, 1))
    out = Path(path)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def report_section(
    records: Mapping[tuple[Any, ...], dict[str, Any]],
    paths: Outputs,
    *,
    tables: Sequence[str] = ("III", "IV", "V"),
    methods: Sequence[str] = ("greedy", "ga", "avnr", "ortools", BOUND),
) -> str:
    """The bench section of the report ``paths.report``: a heading, what the numbers are, the
    :func:`markdown_tables` and the plot, with the results file and the plot linked from the
    report's folder."""
    data = _link(paths.results, paths.report)
    return (
        "### Baselines on the paper's tier seeds\n\n"
        f"Written by `robosched bench` from [`{data}`]({data}). Makespan: mean ± sd "
        "over successful episodes (x Greedy's mean); [n]: only n instances finished so far. "
        "The searching methods get the paper's budgets (30/60/120/240 s on tiers 1-4, 240 s "
        "stress) or the fraction shown (`budget x0.05`: 1.5/3/6/12 s). Solve s: wall seconds "
        "per instance.\n\n"
        + markdown_tables(records, tables=tables, methods=methods)
        + f"\n![makespans per tier]({_link(paths.plot, paths.report)})\n"
    )


def _link(path: Path, page: Path) -> str:
    """``path`` as a markdown link from the file ``page``."""
    return Path(os.path.relpath(path, page.parent)).as_posix()


def update_markdown(path: str | Path, block: str) -> Path:
    """Replace the bench section of a markdown file (between its markers), or append it."""
    p = Path(path)
    text = p.read_text(encoding="utf-8") if p.exists() else ""
    section = f"{_MARK_START}\n{block.rstrip()}\n{_MARK_END}"
    if _MARK_START in text and _MARK_END in text:
        head, rest = text.split(_MARK_START, 1)
        tail = rest.split(_MARK_END, 1)[1]
        text = head + section + tail
    else:
        text = text.rstrip() + "\n\n" + section + "\n"
    p.write_text(text, encoding="utf-8")
    return p
