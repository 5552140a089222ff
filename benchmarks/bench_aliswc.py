"""Decision latency of the learned policy on one CPU core, next to greedy+ and rollout.

Per tier (the first N tier seeds, with the tier's clauses), one episode each of: ALIS-WC (the
shipped checkpoint, or ``--checkpoint``, torch limited to one thread), greedy+, and (``--rollout``)
the rollout at its full budget. Reported: milliseconds per decision (all decisions) and per
network call (decisions with a choice), seconds per episode, and the rollout / ALIS-WC time
ratio, all measured in this run. ``--compare-plain`` also plays each episode the plain way (an
observation built for every forced decision, ``skip_forced`` off), alternating with the
shipped way, and gives the ratio of their times per decision. ``--compare-engines`` also plays
each episode with the torch network deciding (instead of the numpy forward pass of
``robosched.aliswc.infer``), alternating with the shipped numpy way, checks that the two make the
same decisions, and gives the ratio of their times. Run it on an idle machine: the timings are
wall time.

Run:  python benchmarks/bench_aliswc.py [--seeds N] [--tiers 1 2 3 4] [--rollout] [--compare-plain]
                                        [--compare-engines]
"""

from __future__ import annotations

import argparse
import statistics
import time

import torch

from robosched import generate_instance, run_episode, tier_seeds
from robosched.aliswc.config import join_action
from robosched.aliswc.data import obs_batch
from robosched.aliswc.model import masked_log_probs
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


class _Torch(_Counting):
    """Greedy decisions of the torch network itself (one thread), instead of the numpy pass."""

    def decide(self, obs):  # type: ignore[no-untyped-def]
        start = time.perf_counter()
        b = obs_batch(obs, self.cfg)
        with torch.inference_mode():
            logits = self.model(*b.inputs())
            lop, ldest, lcargo = masked_log_probs(logits[:3], b.mask)
        op, dest, cargo = int(lop[0].argmax()), int(ldest[0].argmax()), int(lcargo[0].argmax())
        self.seconds += time.perf_counter() - start
        self.calls += 1
        return join_action(op, dest, cargo, self.cfg), 0.0, float(logits[3][0])


def _torch_episode(model, inst):  # type: ignore[no-untyped-def]
    """ms per decision, ms per network call and (makespan, decisions) of the torch way."""
    ref = _Torch(model, threads=1)
    start = time.perf_counter()
    res = ref.play(inst)
    per_decision = 1e3 * (time.perf_counter() - start) / res.decisions
    return per_decision, 1e3 * ref.seconds / max(ref.calls, 1), (res.makespan, res.decisions)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--tiers", nargs="+", default=["1", "2", "3", "4"])
    ap.add_argument("--checkpoint", default=str(DEFAULT_CHECKPOINT))
    ap.add_argument("--rollout", action="store_true", help="also time the rollout (slow)")
    ap.add_argument(
        "--compare-plain", action="store_true", help="also time the plain way (see above)"
    )
    ap.add_argument(
        "--compare-engines", action="store_true", help="also time torch's decisions (see above)"
    )
    args = ap.parse_args()
    torch.set_num_threads(1)
    model, _ = load_checkpoint(args.checkpoint)
    print(
        "| tier | ms / decision | ms / network call | s / episode | greedy+ s / episode "
        "| rollout s / episode | rollout / ALIS-WC | plain ms / decision | shipped / plain "
        "| torch ms / decision | torch ms / network call | shipped / torch |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for tier in args.tiers:
        per_dec, per_call, ep_s, gp_s, ro_s, plain = [], [], [], [], [], []
        torch_dec: list[float] = []
        torch_call: list[float] = []
        for i, seed in enumerate(tier_seeds(args.seeds)):
            inst = generate_instance(seed, tier, ltl=True)

            runs: list[tuple[float, float, tuple[float, int]]] = []
            if args.compare_engines and i % 2:  # alternate which way plays first
                runs.append(_torch_episode(model, inst))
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
            if args.compare_engines:
                if not i % 2:
                    runs.append(_torch_episode(model, inst))
                dec, call, outcome = runs[0]
                assert outcome == (res.makespan, res.decisions), "the engines disagree"
                torch_dec.append(dec)
                torch_call.append(call)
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
        tc = (
            f"{m(torch_dec):.2f} | {m(torch_call):.2f} | {m(per_dec) / m(torch_dec):.2f}"
            if torch_dec
            else "- | - | -"
        )
        print(
            f"| {tier} | {m(per_dec):.2f} | {m(per_call):.2f} | {m(ep_s):.2f} | "
            f"{m(gp_s):.3f} | {ro} | {ratio} | {pl} | {tc} |"
        )


if __name__ == "__main__":
    main()
