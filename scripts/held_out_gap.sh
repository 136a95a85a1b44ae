#!/usr/bin/env bash
# The larger held-out sample of docs/decisions.md ("The gap on a larger held-out sample"):
# Convex-Neural RRT*'s paper-profile gap to the label on 200 fresh maps per density and per
# family (docs/results/gap-wide/gap.md), for the shipped model, three other operating points
# of its weights, and three candidates trained four epochs further (27–30) from its
# checkpoint: on the same dataset (`epochs-30`), on a dataset whose city crops also come from
# Boston (`boston-30`; Paris stays held out), and with a full-resolution refinement
# (`refine-30`). Also the tuning comparison of the three candidates
# (docs/results/gap-wide/tune/). About 80 minutes on 2 cores, one run at a time.
set -euo pipefail
py=${PY:-.venv/bin/python} # PY: a Python with training/requirements.lock installed
cargo build --release -p cnrrt-bench -p cnrrt-cli
source scripts/datasets.sh
dataset_three_scales target/dataset
write_dataset target/dataset-boston "$cities_three_scales,fixtures/movingai/Boston_0_256.map"
checkpoint=fixtures/models/checkpoint.pt
# The shipped weights at the offsets that cover 95 and 99 % of the validation waypoints, and
# at offset 0 (the shipped export covers 98 %): the exports of scripts/lower_rate.sh, made
# here (no epoch trained) only where that script has not left them.
for target in 95 99; do
    [ -f target/candidates/walk-lr-$target/guidance.onnx ] && continue
    mkdir -p target/candidates/walk-lr-$target
    $py training/train.py --data target/dataset --out target/candidates/walk-lr-$target \
        --resume $checkpoint --epochs 26 --corner-weight 1 --recall-target 0.$target \
        | tee target/candidates/walk-lr-$target/train.log
done
if [ ! -f target/candidates/walk-lr/guidance.onnx ]; then
    mkdir -p target/candidates/walk-lr
    $py training/train.py --data target/dataset --out target/candidates/walk-lr \
        --resume $checkpoint --epochs 26 --corner-weight 1 | tee target/candidates/walk-lr/train.log
fi
# Four more epochs at 3e-4, on each dataset, and with a full-resolution refinement of 8
# channels (about 22 minutes), exported at validation recall 0.98.
for name in epochs-30:target/dataset:0 boston-30:target/dataset-boston:0 refine-30:target/dataset:8; do
    IFS=: read -r candidate data refine <<<"$name"
    out=target/candidates/$candidate
    mkdir -p "$out"
    $py training/train.py --data "$data" --out "$out" --resume $checkpoint --walk-channel \
        --refine "$refine" --epochs 30 --corner-weight 1 --lr 3e-4 --recall-target 0.98 | tee "$out/train.log"
    # The candidate's card (its training history, validation and test metrics) is kept.
    mkdir -p docs/results/gap-wide/candidates
    cp "$out/guidance.json" "docs/results/gap-wide/candidates/$candidate.json"
done
target/release/cnrrt-bench guidance \
    --models fixtures/models/guidance.onnx,target/candidates/epochs-30/guidance.onnx,target/candidates/boston-30/guidance.onnx,target/candidates/refine-30/guidance.onnx \
    --seeds 5 --collection tune --frames squash --processes 2 --made-by scripts/held_out_gap.sh \
    --out docs/results/gap-wide/tune
target/release/cnrrt-bench gap \
    --models fixtures/models/guidance.onnx,target/candidates/walk-lr-95/guidance.onnx,target/candidates/walk-lr/guidance.onnx,target/candidates/walk-lr-99/guidance.onnx,target/candidates/epochs-30/guidance.onnx,target/candidates/boston-30/guidance.onnx,target/candidates/refine-30/guidance.onnx \
    --maps 200 --seeds 20 --made-by scripts/held_out_gap.sh --out docs/results/gap-wide
