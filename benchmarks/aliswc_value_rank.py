"""Could the network's value head pick among greedy+'s candidates, as a search would?

"The network as a value, inside a search" is the first thing docs/aliswc.md lists to try
next: score each of greedy+'s top candidates by the value of the state it leads to, instead of
a greedy+ continuation. The differences that matter are about 1% of the makespan. This
measures whether the value head resolves them.

On tier-sized instances of training seeds (never tier seeds), without clauses, the shipped
policy plays its episode. At every decision with a choice:

- the truth: :func:`robosched.aliswc.expert.candidate_scores`, the makespan of taking each of
  greedy+'s top three actions and following greedy+ to the end (the expert's labels);
- the value's guess: each candidate is applied to a copy of the env, which runs to the next
  decision with a choice, and the value head reads that state. The return-to-go there is
  ``-makespan + shaping * (1 - tasks done / tasks)`` (``robosched.env``), so the value, brought
  back from its normalisation, gives a predicted makespan.

Reported per tier:

- pairwise accuracy: over pairs of candidates whose true makespans differ, how often the
  predicted makespans order them the same way (0.5: chance), for all pairs and for pairs
  closer than 1% of the makespan;
- the rank correlation of predicted and true makespans over all candidates of all states;
- the share of these decisions where greedy+'s first choice is not the best of its three;
- regret: the mean true excess over the best candidate of greedy+'s first choice, of the
  candidate the value picks, and of a candidate drawn at random (lower is better; 0 is the
  expert's one-step choice). Along greedy+'s own episode one deviation often pays, so greedy+'s
  first choice need not beat a random pick here; a useful value beats both.

Run:  python benchmarks/aliswc_value_rank.py [--instances 4] [--tiers 2 4] [--checkpoint PATH]
"""

from __future__ import annotations

import argparse
import copy
import json
import sys
import time
from pathlib import Path

import numpy as np
import torch

from robosched.aliswc.data import obs_batch
from robosched.aliswc.expert import candidate_scores, training_seeds
from robosched.aliswc.policy import DEFAULT_CHECKPOINT, AliswcPolicy, load_checkpoint, with_hint
from robosched.generate import generate_instance

SEEDS = 6_000_000  # a block of training seeds no training stream or other benchmark uses


def predicted_makespan(policy: AliswcPolicy, env, obs, stats: tuple[float, float]) -> float:  # type: ignore[no-untyped-def]
    """The makespan the value head predicts from the env's current decision."""
    mean, std = stats
    b = obs_batch(with_hint(env, obs, policy.cfg.hint, scorer=policy.cfg.scorer), policy.cfg)
    with torch.inference_mode():
        value = float(policy.model(*b.inputs())[3][0]) * std + mean
    frac = env.sim.tasks_done / env.instance.num_tasks
    return -value + env.shaping * (1.0 - frac)


def states_of(policy: AliswcPolicy, inst, stats, every: int):  # type: ignore[no-untyped-def]
    """(true makespans, predicted makespans) of greedy+'s top candidates, every ``every``-th
    decision with a choice of the policy's episode."""
    env = policy.make_env(inst, skip_forced=True)
    obs, _ = env.reset(options={"instance": inst})
    done, n, out = False, 0, []
    while not done:
        mask = obs["action_mask"]
        if mask.sum() > 1:
            if n % every == 0:
                scored = candidate_scores(env.sim, env.robot, k=3)
                if len(scored) > 1:
                    truth, guess = [], []
                    for action, score in scored:
                        twin = copy.deepcopy(env)
                        tobs, _, tdone, _, info = twin.step(env.encode_action(action))
                        truth.append(score)
                        if tdone:
                            guess.append(float(info["episode"]["makespan"]))
                        else:
                            guess.append(predicted_makespan(policy, twin, tobs, stats))
                    out.append((np.array(truth), np.array(guess)))
            n += 1
            hinted = with_hint(env, obs, policy.cfg.hint, scorer=policy.cfg.scorer)
            action = policy.decide(hinted)[0]
        else:
            action = int(np.flatnonzero(mask)[0])
        obs, _, done, _, _ = env.step(action)
    return out


def summarise(states) -> dict[str, float]:  # type: ignore[no-untyped-def]
    agree = close_agree = pairs = close_pairs = 0
    regret_first, regret_value, regret_random = [], [], []
    all_t, all_g = [], []
    for truth, guess in states:
        best = truth.min()
        regret_first.append(truth[0] - best)
        regret_value.append(truth[int(np.argmin(guess))] - best)
        regret_random.append(float(np.mean(truth)) - best)
        all_t += list(truth - truth.mean())
        all_g += list(guess - guess.mean())
        for i in range(len(truth)):
            for j in range(i + 1, len(truth)):
                d = truth[i] - truth[j]
                if abs(d) < 1e-9:
                    continue
                ok = np.sign(guess[i] - guess[j]) == np.sign(d)
                pairs += 1
                agree += ok
                if abs(d) < 0.01 * best:
                    close_pairs += 1
                    close_agree += ok
    rt, rg = np.argsort(np.argsort(all_t)), np.argsort(np.argsort(all_g))
    return {
        "states": len(states),
        "pairs": pairs,
        "pairwise_accuracy": agree / pairs if pairs else float("nan"),
        "close_pairs": close_pairs,
        "close_pairwise_accuracy": close_agree / close_pairs if close_pairs else float("nan"),
        "rank_correlation_within_state": float(np.corrcoef(rt, rg)[0, 1]),
        "regret_greedyplus_first": float(np.mean(regret_first)),
        "share_first_not_best": float(np.mean(np.array(regret_first) > 1e-9)),
        "regret_value_pick": float(np.mean(regret_value)),
        "regret_random_pick": float(np.mean(regret_random)),
        "mean_best_makespan": float(np.mean([t.min() for t, _ in states])),
    }


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--instances", type=int, default=4, help="instances per tier")
    p.add_argument("--tiers", nargs="+", default=["2", "4"])
    p.add_argument("--every", type=int, default=2, help="score every N-th decision")
    p.add_argument("--checkpoint", default=str(DEFAULT_CHECKPOINT))
    p.add_argument("--out", help="JSON file for the summary")
    args = p.parse_args(argv)
    torch.set_num_threads(1)
    model, meta = load_checkpoint(args.checkpoint)
    stats = (float(meta["ret_mean"]), float(meta["ret_std"]))
    policy = AliswcPolicy(model)
    report = {}
    print(
        "| tier | states | pairs | pairwise accuracy | pairs within 1% | accuracy within 1% "
        "| rank correlation | greedy+'s first not best | regret: greedy+'s first "
        "| value's pick | random pick |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for tier in args.tiers:
        start = time.perf_counter()
        states = []
        for s in training_seeds(SEEDS + 1000 * int(tier), args.instances):
            states += states_of(policy, generate_instance(s, tier), stats, args.every)
        r = summarise(states)
        r["seconds"] = time.perf_counter() - start
        report[tier] = r
        print(
            f"| {tier} | {r['states']} | {r['pairs']} | {r['pairwise_accuracy']:.3f} "
            f"| {r['close_pairs']} | {r['close_pairwise_accuracy']:.3f} "
            f"| {r['rank_correlation_within_state']:.3f} | {r['share_first_not_best']:.3f} "
            f"| {r['regret_greedyplus_first']:.3f} "
            f"| {r['regret_value_pick']:.3f} | {r['regret_random_pick']:.3f} |",
            flush=True,
        )
    if args.out:
        Path(args.out).write_text(json.dumps(report, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
