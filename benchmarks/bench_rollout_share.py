"""How much of the rollout's gain a random share of searched decisions keeps, and at what time.

Per tier, N training-range instances (generator seeds from 9,100,000 on, never tier seeds, no
clauses): greedy+, then the fortified rollout over greedy+ (k = 3, no budget) searching a share
of its decisions with a choice, drawn at random (``rollout_episode(share=...)``), and, for
comparison at one share, searching the decisions where greedy+'s two best scores are closest
(the same share, by a closeness threshold). Reported: makespan / greedy+'s (mean), the share of
choices searched, seconds per episode and the time as a fraction of the full rollout's, all in
this run. This is how ``rollout-lite``'s share (``LITE_SHARE``) was chosen. Run it on an idle
core: the timings are wall time.

Run:  python benchmarks/bench_rollout_share.py [--seeds N] [--tiers 1 2 3 4]
          [--shares 0.02 0.05 0.15 1] [--gate-share 0.15]
"""

from __future__ import annotations

import argparse
import statistics
import time

from robosched import generate_instance, run_episode
from robosched.aliswc.expert import training_seeds
from robosched.aliswc.hints import closeness
from robosched.methods import GreedyPlus
from robosched.methods.rollout import RolloutStats, rollout_episode

_SEEDS_FROM = 9_100_000


class _ClosestRanker:
    """greedy+'s top 3 where its second score is within ``threshold`` of its first, else its
    first alone (so the rollout searches only the near ties); counts both kinds."""

    def __init__(self, base: GreedyPlus, threshold: float) -> None:
        self.base, self.threshold = base, threshold
        self.choices = self.searched = 0

    def __call__(self, sim, r, mask):  # type: ignore[no-untyped-def]
        scored = self.base.scored(sim, r, mask)
        if len(scored) == 1:
            return [scored[0][0]]
        self.choices += 1
        if closeness(scored[1][1], scored[0][1]) >= self.threshold:
            self.searched += 1
            return [a for a, _ in scored[:3]]
        return [scored[0][0]]


Run = tuple[float, float, RolloutStats]


def _row(label: str, runs: list[Run], full: float, searched: float | None = None) -> str:
    ratio = statistics.fmean(r for r, _, _ in runs)
    secs = statistics.fmean(t for _, t, _ in runs)
    if searched is None:
        searched = sum(s.searched for *_, s in runs) / max(sum(s.choices for *_, s in runs), 1)
    return f"| {label} | {ratio:.4f} | {searched:.3f} | {secs:.2f} | {secs / full:.3f} |"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=6)
    ap.add_argument("--tiers", nargs="+", default=["1", "2", "3", "4"])
    ap.add_argument("--shares", nargs="+", type=float, default=[0.02, 0.05, 0.15, 1.0])
    ap.add_argument("--gate-share", type=float, default=0.15, help="0 skips the gate rows")
    args = ap.parse_args()
    base = GreedyPlus()
    for tier in args.tiers:
        insts = [generate_instance(s, tier) for s in training_seeds(_SEEDS_FROM, args.seeds)]
        ref = [run_episode(i, base).makespan for i in insts]
        rows: dict[str, list[Run]] = {}
        gate: _ClosestRanker | None = None

        for share in sorted(args.shares, reverse=True):  # the full rollout first: the unit
            rows[f"random {share:.0%}"] = _runs(insts, ref, base, share=share)
        if args.gate_share:
            gate = _ClosestRanker(base, _gate_threshold(insts, base, args.gate_share))
            rows[f"closest (closeness >= {gate.threshold:.3f})"] = _runs(
                insts, ref, base, ranker=gate
            )
        full = statistics.fmean(t for _, t, _ in rows[f"random {max(args.shares):.0%}"])
        print(f"\ntier {tier}, {args.seeds} training-range instances, no clauses")
        print(
            "| searched | makespan / greedy+ | share of choices searched | s / episode "
            "| time / rollout's |"
        )
        print("|---|---:|---:|---:|---:|")
        for label, runs in rows.items():
            share = None
            if gate is not None and label.startswith("closest"):
                share = gate.searched / max(gate.choices, 1)
            print(_row(label, runs, full, share), flush=True)


def _runs(insts: list, ref: list[float], base: GreedyPlus, **kw: object) -> list[Run]:  # type: ignore[type-arg]
    """One rollout episode per instance: (makespan / greedy+'s, seconds, stats)."""
    out: list[Run] = []
    for j, (inst, m) in enumerate(zip(insts, ref, strict=True)):
        stats: list[RolloutStats] = []
        start = time.perf_counter()
        kw = {**kw, "share_seed": j} if "share" in kw else kw  # independent draws per instance
        res = rollout_episode(inst, base=base, k=3, budget=1e9, stats=stats, **kw)  # type: ignore[arg-type]
        out.append((res.makespan / m, time.perf_counter() - start, stats[0]))
        if not res.success:
            raise SystemExit(f"a rollout episode failed ({kw}): a bug, not a result")
    return out


def _gate_threshold(insts: list, base: GreedyPlus, share: float) -> float:  # type: ignore[type-arg]
    """The closeness threshold above which ``share`` of greedy+'s own choices lie."""
    from robosched.sim import Simulator

    close: list[float] = []
    for inst in insts:
        sim = Simulator(inst)
        r = sim.reset()
        while r is not None:
            scored = base.scored(sim, r, sim.mask)
            if len(scored) > 1:
                close.append(closeness(scored[1][1], scored[0][1]))
            r = sim.step(scored[0][0])
    close.sort(reverse=True)
    return close[min(int(share * len(close)), len(close) - 1)]


if __name__ == "__main__":
    main()
