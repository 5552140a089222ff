"""Do weight averages of DAgger rounds' networks play better than one round's network?

Each candidate is a checkpoint or, written ``A+B+C``, the elementwise mean of several
checkpoints' tensors (paths without suffix). Every candidate plays 120 validation instances
drawn from ``training_seeds(--seed-base, 40)`` (never tier seeds): 40 at tier-2 sizes with
clauses, 40 at tier-4 sizes with clauses, 40 at tier-4 sizes without; the score is the mean
of makespan / greedy+'s makespan on the same instance.

    PYTHONPATH=$PWD python benchmarks/aliswc_soup.py --seed-base 6000000 \
        runs/clauses/r14/ck runs/clauses/r12/ck+runs/clauses/r14/ck+runs/clauses/r16/ck
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path
from statistics import mean

import numpy as np
from safetensors.numpy import load_file, save_file

from robosched import generate_instance
from robosched.aliswc.expert import training_seeds
from robosched.aliswc.method import aliswc_method
from robosched.methods import get_method
from robosched.sim import Params


def soup(parts: list[str], out: Path) -> str:
    tensors = [load_file(p + ".safetensors") for p in parts]
    save_file(
        {
            k: np.mean([t[k] for t in tensors], axis=0).astype(tensors[0][k].dtype)
            for k in tensors[0]
        },
        str(out.with_suffix(".safetensors")),
    )
    out.with_suffix(".json").write_text(Path(parts[-1] + ".json").read_text())
    return str(out)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("candidates", nargs="+")
    ap.add_argument("--seed-base", type=int, default=6_000_000)
    ap.add_argument("--per-group", type=int, default=40)
    args = ap.parse_args()
    seeds = training_seeds(args.seed_base, args.per_group)
    insts = [generate_instance(s, t, ltl=True) for t in ("2", "4") for s in seeds]
    insts += [generate_instance(s, "4", ltl=False) for s in seeds]
    gp = get_method("greedy+")
    base = [gp.solve(i, params=Params(), seed=i.seed, budget=None).makespan for i in insts]
    n = args.per_group
    with tempfile.TemporaryDirectory() as tmp:
        for k, cand in enumerate(args.candidates):
            parts = cand.split("+")
            path = parts[0] if len(parts) == 1 else soup(parts, Path(tmp) / f"soup{k}")
            m = aliswc_method(path)
            t0, r, ok = time.time(), [], 0
            for inst, b in zip(insts, base, strict=True):
                res = m.solve(inst, params=Params(), seed=inst.seed, budget=None)
                ok += bool(res.success)
                r.append(res.makespan / b)
            print(
                json.dumps(
                    {
                        "candidate": cand,
                        "score": round(mean(r), 4),
                        "tier2_clauses": round(mean(r[:n]), 4),
                        "tier4_clauses": round(mean(r[n : 2 * n]), 4),
                        "tier4": round(mean(r[2 * n :]), 4),
                        "success": f"{ok}/{len(insts)}",
                        "seconds": round(time.time() - t0),
                    }
                ),
                flush=True,
            )


if __name__ == "__main__":
    main()
