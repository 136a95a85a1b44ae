#!/usr/bin/env bash
# The second model's operating-point choice of docs/decisions.md ("The second guidance
# model"): exports that network (commit 64cf11b's checkpoint, 12 epochs) at waypoint-recall
# targets 0.90, 0.93, 0.95 and 0.97 (validation split of its dataset), then runs the guidance
# benchmark on the tuning collection with them and the model itself (no shift), and the frame
# policies (writes target/operating-points/guidance-tune.md and .json; the third model's
# comparison is docs/results/guidance-tune.md, from scripts/three_scales.sh):
#   scripts/operating_points.sh [dataset folder, default target/dataset-berlin-1024]
set -euo pipefail
data="${1:-target/dataset-berlin-1024}"
cargo build --release -p cnrrt-bench -p cnrrt-cli
source scripts/datasets.sh
dataset_berlin_1024 "$data"
mkdir -p target/operating-points
git show 64cf11b:fixtures/models/checkpoint.pt > target/operating-points/checkpoint.pt
git show 64cf11b:fixtures/models/guidance.onnx > target/operating-points/second-model.onnx
models=target/operating-points/second-model.onnx
for t in 0.90 0.93 0.95 0.97; do
    .venv/bin/python training/train.py --data "$data" --out "target/op/$t" \
        --resume target/operating-points/checkpoint.pt --epochs 12 --recall-target "$t"
    models="$models,target/op/$t/guidance.onnx"
done
target/release/cnrrt-bench guidance --collection tune --models "$models" --out target/operating-points
