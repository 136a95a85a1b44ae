#!/usr/bin/env bash
# The operating-point choice of docs/decisions.md ("The second guidance model"): exports the
# shipped network from the committed checkpoint at waypoint-recall targets 0.90, 0.93, 0.95
# and 0.97 (validation split), then runs the guidance benchmark on the tuning collection with
# them and the shipped model (no shift), and the frame policies for the shipped model
# (writes docs/results/guidance-tune.md and .json):
#   scripts/operating_points.sh [dataset folder, default target/dataset]
set -euo pipefail
data="${1:-target/dataset}"
models=fixtures/models/guidance.onnx
for t in 0.90 0.93 0.95 0.97; do
    .venv/bin/python training/train.py --data "$data" --out "target/op/$t" \
        --resume fixtures/models/checkpoint.pt --epochs 12 --recall-target "$t"
    models="$models,target/op/$t/guidance.onnx"
done
cargo build --release -p cnrrt-bench -p cnrrt-cli
target/release/cnrrt-bench guidance --collection tune --models "$models"
