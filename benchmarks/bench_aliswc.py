"""Decision latency of the learned policy on one CPU core, next to greedy+ and rollout.

Per tier (the first N tier seeds, with the tier's clauses), one episode each of: ALIS-WC (the
shipped checkpoint, or ``--checkpoint``, torch limited to one thread), greedy+, and (``--rollout``)
the rollout at its full budget. Reported: milliseconds per decision (all decisions) and per
network call (decisions with a choice), seconds per episode, and the rollout / ALIS-WC time
ratio, all measured in this run. ``--compare-plain`` also plays each episode the plain way (an
observation built for every forced decision, as before ``skip_forced``), alternating with the
shipped way, and gives the ratio of their times per decision. Run it on an idle machine: the
timings are wall time.

Run:  python benchmarks/bench_aliswc.py [--seeds N] [--tiers 1 2 3 4] [--rollout] [--compare-plain]
"""

from __future__ import annotations

import argparse
import statistics
import time

import torch

from robosched import generate_instance, run_episode, tier_seeds
from robosched.aliswc.policy import DEFAULT_CHECKPOINT, AliswcPolicy, load_checkpoint
from robosched.methods import GreedyPlus
from robosched.methods.rollout import rollout_episode


class _Counting(AliswcPolicy):
    calls = 0
    seconds = 0.0

    def decide(self, obs):  # type: ignore[no-untyped-def]
        start = time.perf_counter()
        out = super().decide(obs)
        self.seconds += time.perf_counter() - start
        self.calls += 1
        return out


class _Plain(_Counting):
    """The plain way: every forced decision stepped through the env with its observation."""

    def make_env(self, instance, params=None, *, skip_forced=False):  # type: ignore[no-untyped-def]
        return super().make_env(instance, params, skip_forced=False)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--tiers", nargs="+", default=["1", "2", "3", "4"])
    ap.add_argument("--checkpoint", default=str(DEFAULT_CHECKPOINT))
    ap.add_argument("--rollout", action="store_true", help="also time the rollout (slow)")
    ap.add_argument(
        "--compare-plain", action="store_true", help="also time the plain way (see above)"
    )
    args = ap.parse_args()
    torch.set_num_threads(1)
    model, _ = load_checkpoint(args.checkpoint)
    print(
        "| tier | ms / decision | ms / network call | s / episode | greedy+ s / episode "
        "| rollout s / episode | rollout / ALIS-WC | plain ms / decision | shipped / plain |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    for tier in args.tiers:
        per_dec, per_call, ep_s, gp_s, ro_s, plain = [], [], [], [], [], []
        for seed in tier_seeds(args.seeds):
            inst = generate_instance(seed, tier, ltl=True)
            pol = _Counting(model, threads=1)
            start = time.perf_counter()
            res = pol.play(inst)
            t = time.perf_counter() - start
            assert res.success
            if args.compare_plain:
                slow = _Plain(model, threads=1)
                start = time.perf_counter()
                again = slow.play(inst)
                plain.append(1e3 * (time.perf_counter() - start) / again.decisions)
                assert (again.makespan, again.decisions) == (res.makespan, res.decisions)
            per_dec.append(1e3 * t / res.decisions)
            per_call.append(1e3 * pol.seconds / max(pol.calls, 1))
            ep_s.append(t)
            start = time.perf_counter()
            run_episode(inst, GreedyPlus())
            gp_s.append(time.perf_counter() - start)
            if args.rollout:
                start = time.perf_counter()
                rollout_episode(inst, base=GreedyPlus(), budget=1e9)
                ro_s.append(time.perf_counter() - start)
        m = statistics.mean
        ro = f"{m(ro_s):.2f}" if ro_s else "-"
        ratio = f"{m(ro_s) / m(ep_s):.1f}x" if ro_s else "-"
        pl = f"{m(plain):.2f} | {m(per_dec) / m(plain):.2f}" if plain else "- | -"
        print(
            f"| {tier} | {m(per_dec):.2f} | {m(per_call):.2f} | {m(ep_s):.2f} | "
            f"{m(gp_s):.3f} | {ro} | {ratio} | {pl} |"
        )


if __name__ == "__main__":
    main()
