"""What joint answers cost: the joint shield side by side with the per-clause one, in one run.

Three shields are timed, each in its own process, the processes alternating so that a slow
spell of the shared machine hits all alike:

* ``joint``: this checkout's shield (joint answers, the default);
* ``per-clause``: this checkout's shield with ``joint=False``;
* ``REV`` (``--against``, default ``575df5f``): the per-clause shield of another revision,
  checked out in a temporary git worktree.

Measured, on the paper's tier-4 scale (36 robots, 106 nodes):

* Greedy episodes on the 30 tier seeds with the tier's 10 clauses and in the stress setting
  (60 clauses): mean wall seconds per episode (best of the repeats per seed), simulator
  construction included, and the makespans, which must be equal (these clause sets have no
  joint dead ends). Goals: at most 0.05 s and 0.075 s.
* one robot's 106-move mask with 60 clauses when no monitor changed: ``mask(batch)`` (interned
  once) and the 106 events as sets of strings (``{"visit(r0,n5)"}``), texts and Atom objects,
  median microseconds. Goals: at most 20 us for the batch, at most 1 us per event for every
  form once seen.
* 1,000 random interacting clauses (groups of 2-5 clauses over shared atoms, several families,
  including clauses tied by the end of the trace): along a random trace of allowed events, the
  first mask over 64 random events after each step (when caches are stale), microseconds per
  event. Goal: joint at most 10x per-clause.

Run:  python benchmarks/bench_joint.py [--repeats N] [--against REV] [--json OUT]
(about 3 minutes with the defaults)
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
ROBOTS, DEPOTS, TASKS = 36, 6, 100
NODES = DEPOTS + TASKS
FAMILIES = (
    "G({a} -> F {b})",
    "!{b} U {a}",
    "!{b} W {a}",
    "G !({a} & {b})",
    "F {a}",
    "G({a} -> X !{a})",
    "G({a} -> X {b})",
    "{a} R !{b}",
    "G({a} -> F[0..3] {b})",
)


# -- the measurements, in a child process ---------------------------------------------------------


def _shield_factory(setting: str):
    from ltlshield import Shield

    if setting == "per-clause":
        return lambda *a, **k: Shield(*a, joint=False, **k)
    return Shield


def _episodes(setting: str, repeats: int) -> dict:
    import robosched.sim.shielding as shielding
    from robosched import Simulator, generate_instance, greedy, tier_seeds

    shielding.Shield = _shield_factory(setting)  # the simulator's shields, for this process
    out = {}
    for name, kw in (("10 clauses", {"tier": 4, "ltl": True}), ("stress", {"tier": "stress"})):
        insts = [generate_instance(s, **kw) for s in tier_seeds()]
        best = [float("inf")] * len(insts)
        makespans = []
        for rep in range(repeats):
            for i, inst in enumerate(insts):
                start = time.perf_counter()
                sim = Simulator(inst)
                robot = sim.reset()
                while robot is not None:
                    robot = sim.step(greedy(sim, robot, sim.mask))
                best[i] = min(best[i], time.perf_counter() - start)
                if rep == 0:
                    makespans.append(round(sim.result().makespan, 6))
        out[name] = {"episode_s": statistics.fmean(best), "makespans": makespans}
    return out


def _median_us(fn, repeats: int) -> float:
    samples = []
    for _ in range(repeats):
        t0 = time.perf_counter_ns()
        fn()
        samples.append((time.perf_counter_ns() - t0) / 1000)
    return statistics.median(samples)


def _masks(setting: str, repeats: int) -> dict:
    sys.path.insert(0, str(ROOT / "benchmarks"))
    from bench_shield import make_clauses

    from ltlshield import visit

    shield = _shield_factory(setting)(make_clauses(60, 0))
    moves = [visit(0, v) for v in range(NODES)]
    batch = shield.batch(moves)
    sets = [{f"visit(r0,n{v})"} for v in range(NODES)]
    texts = [f"visit(r0,n{v})" for v in range(NODES)]
    for form in (batch, sets, texts, moves):
        shield.mask(form)  # seen once
    return {
        "mask_batch_us": _median_us(lambda: shield.mask(batch), repeats),
        "mask_sets_us": _median_us(lambda: shield.mask(sets), repeats),
        "mask_texts_us": _median_us(lambda: shield.mask(texts), repeats),
        "mask_atoms_us": _median_us(lambda: shield.mask(moves), repeats),
    }


def random_clauses(n: int, seed: int) -> list[str]:
    """``n`` clauses in groups of 2-5 that share atoms; each group jointly satisfiable."""
    import random

    from ltlshield import Shield, ShieldError

    rng = random.Random(seed)
    out: list[str] = []
    g = 0
    while len(out) < n:
        pool = [f"p{g}_{k}" for k in range(rng.randint(2, 4))]
        size = min(rng.randint(2, 5), n - len(out))
        group = []
        for _ in range(size):
            a, b = rng.sample(pool, 2)
            group.append(rng.choice(FAMILIES).format(a=a, b=b))
        try:
            Shield(group)
        except ShieldError:
            continue  # the group cannot hold together: draw another
        out.extend(group)
        g += 1
    return out


def _joint_decisions(setting: str, steps: int, seed: int) -> dict:
    import random

    import numpy as np

    clauses = random_clauses(1000, seed)
    factory = _shield_factory(setting)
    shield = factory(clauses)
    # the trace: events the joint shield allows, the same for every setting
    from ltlshield import Shield

    guide = Shield(clauses)
    atoms = sorted({a for c in clauses for a in __import__("re").findall(r"p\d+_\d+", c)})
    rng = random.Random(seed)
    total_us = 0.0
    asked = 0
    for _ in range(steps):
        events = [frozenset(rng.sample(atoms, rng.randint(0, 2))) for _ in range(64)]
        t0 = time.perf_counter_ns()
        shield.mask(events)
        total_us += (time.perf_counter_ns() - t0) / 1000
        asked += len(events)
        ok = np.flatnonzero(guide.mask(events))
        event = events[int(rng.choice(ok.tolist()))] if ok.size else frozenset()
        guide.step(event)
        shield.step(event)
    return {"us_per_event": total_us / asked, "groups_clauses": len(clauses)}


def child(setting: str, repeats: int) -> dict:
    out = {"episodes": _episodes(setting, repeats), "masks": _masks(setting, 2000)}
    # the old revision has no joint shield to guide the trace with
    out["random"] = None if setting == "old" else _joint_decisions(setting, steps=150, seed=1)
    return out


# -- the parent: alternate the children ---------------------------------------------------------


def _run_child(checkout: Path, setting: str, repeats: int) -> dict:
    env = dict(os.environ, PYTHONPATH=str(checkout))
    script = Path(__file__).resolve()
    proc = subprocess.run(
        [sys.executable, str(script), "--child", setting, "--repeats", str(repeats)],
        cwd=checkout,
        env=env,
        capture_output=True,
        text=True,
        check=False,
    )
    if proc.returncode:
        raise SystemExit(f"the {setting} run in {checkout} failed:\n{proc.stderr[-3000:]}")
    return json.loads(proc.stdout.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=2, help="episodes per seed (best is kept)")
    ap.add_argument("--rounds", type=int, default=2, help="alternations of the three processes")
    ap.add_argument("--against", default="575df5f", help="the revision of the old shield")
    ap.add_argument("--json", metavar="OUT")
    ap.add_argument("--child", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child:
        print(json.dumps(child(args.child, args.repeats)))
        return
    with tempfile.TemporaryDirectory() as tmp:
        other = Path(tmp) / "old"
        subprocess.run(
            ["git", "-C", str(ROOT), "worktree", "add", "--detach", str(other), args.against],
            check=True,
            capture_output=True,
        )
        try:
            runs: dict[str, list[dict]] = {"joint": [], "per-clause": [], args.against: []}
            for _ in range(args.rounds):
                runs["joint"].append(_run_child(ROOT, "joint", args.repeats))
                runs["per-clause"].append(_run_child(ROOT, "per-clause", args.repeats))
                runs[args.against].append(_run_child(other, "old", args.repeats))
        finally:
            subprocess.run(
                ["git", "-C", str(ROOT), "worktree", "remove", "--force", str(other)],
                check=False,
                capture_output=True,
            )
    report(runs, args.against)
    if args.json:
        Path(args.json).write_text(json.dumps(runs, indent=2), encoding="utf-8")


def _best(rs: list[dict], *path: str) -> float:
    vals = []
    for r in rs:
        x = r
        for p in path:
            x = x[p]
        vals.append(x)
    return min(vals)


def report(runs: dict[str, list[dict]], against: str) -> None:
    names = list(runs)
    print(f"{'measure (tier 4)':44}" + "".join(f"{n:>14}" for n in names))
    rows = [
        ("greedy episode, 10 clauses (s)", ("episodes", "10 clauses", "episode_s"), "{:.4f}"),
        ("greedy episode, stress 60 clauses (s)", ("episodes", "stress", "episode_s"), "{:.4f}"),
        ("mask(batch), 106 moves, 60 clauses (us)", ("masks", "mask_batch_us"), "{:.1f}"),
        ("mask(sets of strings), 106 moves (us)", ("masks", "mask_sets_us"), "{:.1f}"),
        ("mask(texts), 106 moves (us)", ("masks", "mask_texts_us"), "{:.1f}"),
        ("mask(Atom objects), 106 moves (us)", ("masks", "mask_atoms_us"), "{:.1f}"),
    ]
    for label, path, fmt in rows:
        print(f"{label:44}" + "".join(f"{fmt.format(_best(runs[n], *path)):>14}" for n in names))
    cells = []
    for n in names:
        got = [r["random"] for r in runs[n]]
        cells.append("-" if got[0] is None else f"{min(g['us_per_event'] for g in got):.2f}")
    print(
        f"{'1,000 random interacting clauses (us/event)':44}" + "".join(f"{c:>14}" for c in cells)
    )
    for setting in ("10 clauses", "stress"):
        spans = {n: runs[n][0]["episodes"][setting]["makespans"] for n in names}
        same = all(s == spans[names[0]] for s in spans.values())
        print(f"makespans, {setting}: {'identical' if same else 'DIFFER'} across the three shields")
    joint_us = min(r["random"]["us_per_event"] for r in runs["joint"])
    per_us = min(r["random"]["us_per_event"] for r in runs["per-clause"])
    print(f"random interacting clauses, joint / per-clause: {joint_us / per_us:.1f}x (goal <= 10x)")


if __name__ == "__main__":
    main()
