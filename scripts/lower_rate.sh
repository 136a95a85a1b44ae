#!/usr/bin/env bash
# The lower learning rate of docs/decisions.md ("A lower learning rate for the last epochs:
# the fifth model"): four more epochs (23–26) of the walk-channel model at learning rate
# 3·10⁻⁴ instead of 10⁻³, exported at its validation operating point (offset 0) and at the
# offset that gives validation recall 0.98, and the tuning comparison of both against the
# walk-channel model (writes docs/results/lower-rate/guidance-tune.md and .json), then four
# operating points of the same weights at 20 seeds (validation recall 0.95, offset 0, 0.98,
# 0.99; docs/results/lower-rate/operating-points/; about 25 minutes on 2 cores in all, one run
# at a time). The walk-channel model and its epoch-22 checkpoint
# are `git show 13141e7:…`.
set -euo pipefail
py=${PY:-.venv/bin/python} # PY: a Python with training/requirements.lock installed
cargo build --release -p cnrrt-bench -p cnrrt-cli
source scripts/datasets.sh
dataset_three_scales target/dataset
mkdir -p target/candidates/walk-lr target/models
git show 13141e7:fixtures/models/checkpoint.pt > target/candidates/walk-model.pt
git show 13141e7:fixtures/models/guidance.onnx > target/models/walk-model.onnx
$py training/train.py --data target/dataset --out target/candidates/walk-lr \
    --resume target/candidates/walk-model.pt --walk-channel --epochs 26 --corner-weight 1 --lr 3e-4 \
    | tee target/candidates/walk-lr/train.log
# The same weights, exported at the offsets that cover 95, 98 and 99 % of the validation
# waypoints (the 0.98 one ships).
for target in 95 98 99; do
    mkdir -p target/candidates/walk-lr-$target
    $py training/train.py --data target/dataset --out target/candidates/walk-lr-$target \
        --resume target/candidates/walk-lr/checkpoint.pt --epochs 26 --corner-weight 1 --lr 3e-4 \
        --recall-target 0.$target | tee target/candidates/walk-lr-$target/train.log
done
target/release/cnrrt-bench guidance \
    --models target/candidates/walk-lr/guidance.onnx,target/candidates/walk-lr-98/guidance.onnx,target/models/walk-model.onnx \
    --seeds 5 --collection tune --frames squash --processes 2 --made-by scripts/lower_rate.sh \
    --out docs/results/lower-rate
target/release/cnrrt-bench guidance \
    --models target/candidates/walk-lr-99/guidance.onnx,target/candidates/walk-lr-98/guidance.onnx,target/candidates/walk-lr/guidance.onnx,target/candidates/walk-lr-95/guidance.onnx \
    --seeds 20 --collection tune --frames squash --processes 2 --made-by scripts/lower_rate.sh \
    --out docs/results/lower-rate/operating-points
