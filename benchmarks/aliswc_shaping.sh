#!/usr/bin/env bash
# Table VI and Fig. 6 of the paper at this machine's scale: PPO from scratch (no imitation, no
# greedy+ hints: the paper's observation), with the progress shaping (lambda = 10) and with the
# sparse reward, three training seeds each, one core. Each run is resumable: run the script
# again and every run continues where it stopped.
#
#   bash benchmarks/aliswc_shaping.sh [RUNS_DIR] [UPDATES]
#
# Then: python benchmarks/aliswc_shaping.py RUNS_DIR (Table VI), and the curves (Fig. 6):
#   python -m robosched.aliswc.report --arm shaped RUNS_DIR/shaped_s{0,1,2} \
#       --arm sparse RUNS_DIR/sparse_s{0,1,2} --out docs/aliswc_shaping.png
set -euo pipefail
out=${1:-runs/t6}
updates=${2:-150}
mkdir -p "$out"
for seed in 0 1 2; do
  for arm in shaped sparse; do
    shaping=10; [ "$arm" = sparse ] && shaping=0
    dir="$out/${arm}_s$seed"
    resume=(); [ -f "$dir/state.json" ] && resume=(--resume)
    python -m robosched.aliswc.train --run-dir "$dir" "${resume[@]}" --seed "$seed" \
      --demos 0 --hint none --shaping "$shaping" --tier 1 \
      --lr 5e-4 --lr-final 5e-5 --lr-decay-updates 100 \
      --ppo-updates "$updates" --ppo-steps 512 --checkpoint-every 10 --eval-episodes 16 \
      --workers 1 --threads 1 > "$dir.log" 2>&1 || { echo "run $dir failed: see $dir.log"; exit 1; }
    echo "$(date +%T) $dir done"
  done
done
