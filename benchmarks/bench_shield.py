"""Shield query latency at the paper's tier-4 scale (36 robots, 106 nodes).

For 60, 1,000 and 10,000 clauses (never-visit safety clauses, half of them but at most 1,908 (half
of all robot-node pairs), and precedence clauses in the form the scheduler enforces,
``!visit(*, nB) W done(tA)``, for the rest), it measures one robot's full move mask
(106 events) as the scheduler asks for it:

* ``mask(batch)``: the events interned once with ``Shield.batch`` (the intended hot path);
* ``mask(list)``: the same 106 ``Atom`` objects as a plain list (interned by lookup each call);
* ``mask(text)``: the 106 atoms as text (``"visit(r0,n5)"``), looked up each call;
* ``check(event)``: one full ``Decision`` for a blocked move;
* ``step(done)``: recording a task completion that wakes a precedence clause.

Run:  python benchmarks/bench_shield.py [--repeats N] [--json OUT]
"""

from __future__ import annotations

import argparse
import json
import statistics
import time

import numpy as np

from ltlshield import Shield, done, visit
from ltlshield.syntax import Globally, Not, WeakUntil

ROBOTS, DEPOTS, TASKS = 36, 6, 100
NODES = DEPOTS + TASKS


def make_clauses(n: int, seed: int) -> list:
    rng = np.random.default_rng(seed)
    out = []
    seen = set()
    n_safety = min(n // 2, ROBOTS * NODES // 2)  # at most half of all (robot, node) pairs
    while len(out) < n:
        if len(out) < n_safety:
            r, v = int(rng.integers(ROBOTS)), int(rng.integers(NODES))
            key = ("s", r, v)
            f = Globally(Not(visit(r, v)))
        else:
            a, b = (int(x) for x in rng.choice(TASKS, 2, replace=False))
            key = ("p", a, b)
            f = WeakUntil(Not(visit("*", DEPOTS + b)), done(a))
        if key not in seen:
            seen.add(key)
            out.append(f)
    return out


def timeit(fn, repeats: int) -> tuple[float, float]:
    samples = []
    for _ in range(repeats):
        t0 = time.perf_counter_ns()
        fn()
        samples.append((time.perf_counter_ns() - t0) / 1000)
    samples.sort()
    return statistics.median(samples), samples[int(0.99 * (len(samples) - 1))]


def bench(n: int, repeats: int, seed: int) -> dict:
    t0 = time.perf_counter()
    shield = Shield(make_clauses(n, seed))
    build_s = time.perf_counter() - t0
    robot = 0
    moves = [visit(robot, v) for v in range(NODES)]
    batch = shield.batch(moves)
    shield.mask(batch)  # warm
    blocked = next((m for m, ok in zip(moves, shield.mask(batch), strict=True) if not ok), moves[0])
    res = {"clauses": n, "build_s": round(build_s, 3)}
    res["mask_batch_us"] = timeit(lambda: shield.mask(batch), repeats)
    res["mask_list_us"] = timeit(lambda: shield.mask(moves), repeats)
    texts = [str(m) for m in moves]
    res["mask_text_us"] = timeit(lambda: shield.mask(texts), repeats)
    res["check_us"] = timeit(lambda: shield.check(blocked), repeats)
    snap = shield.snapshot()
    k = iter(range(10**9))

    def step_done():
        shield.step(done(next(k) % TASKS))

    res["step_done_us"] = timeit(step_done, min(repeats, 2000))
    shield.restore(snap)
    res["snapshot_restore_us"] = timeit(lambda: shield.restore(shield.snapshot()), repeats)
    return res


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--json", metavar="OUT")
    args = ap.parse_args()
    rows = [bench(n, args.repeats, args.seed) for n in (60, 1000, 10000)]
    cols = [
        ("mask_batch_us", "mask(batch)"),
        ("mask_list_us", "mask(list)"),
        ("mask_text_us", "mask(text)"),
        ("check_us", "check"),
        ("step_done_us", "step(done)"),
        ("snapshot_restore_us", "snapshot+restore"),
    ]
    print("median / p99 in microseconds (one robot's 106 moves for the masks)\n")
    print("| clauses | build s | " + " | ".join(name for _, name in cols) + " |")
    print("|---:|---:|" + "---:|" * len(cols))
    for r in rows:
        cells = [f"{r[key][0]:.1f} / {r[key][1]:.1f}" for key, _ in cols]
        print(f"| {r['clauses']:,} | {r['build_s']} | " + " | ".join(cells) + " |")
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(rows, fh, indent=2)


if __name__ == "__main__":
    main()
