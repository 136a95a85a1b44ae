#!/usr/bin/env bash
# The walk channel of docs/decisions.md ("The walk channel: the fourth model"): the dataset
# (with walks.npy), six more epochs of the third model's network with a fourth input channel
# (its weights start at zero), and the tuning comparison against the third model (writes
# docs/results/walk-channel/guidance-tune.md and .json; about 30 minutes on 2 cores, one run
# at a time). The third model and its epoch-16 checkpoint are `git show 714fcea:…`.
set -euo pipefail
py=${PY:-.venv/bin/python} # PY: a Python with training/requirements.lock installed
cargo build --release -p cnrrt-bench -p cnrrt-cli
source scripts/datasets.sh
dataset_three_scales target/dataset
mkdir -p target/candidates/walk-22 target/models
git show 714fcea:fixtures/models/checkpoint.pt > target/candidates/third-model.pt
git show 714fcea:fixtures/models/guidance.onnx > target/models/three-channel.onnx
$py training/train.py --data target/dataset --out target/candidates/walk-22 \
    --resume target/candidates/third-model.pt --walk-channel --epochs 22 --corner-weight 1 \
    | tee target/candidates/walk-22/train.log
target/release/cnrrt-bench guidance --models target/candidates/walk-22/guidance.onnx,target/models/three-channel.onnx \
    --seeds 5 --collection tune --frames squash --processes 2 --made-by scripts/walk_channel.sh \
    --out docs/results/walk-channel
$py - <<'PY'
import json
print("| model | val. recall | predicted corners (precision) | val. IoU waypoint / path | test recall |")
print("|---|---|---|---|---|")
for name, path in [("third model (3 channels, epoch 16)", "target/candidates/third-model.pt"),
                   ("walk channel, epoch 22", "target/candidates/walk-22/guidance.json")]:
    if path.endswith(".pt"):
        import torch
        v = torch.load(path, weights_only=False)["history"][-1]
        t = None
    else:
        d = json.load(open(path))
        v, t = d["operating_point"]["validation"], d["test"]
    test = f"{t['waypoint_recall']:.3f}" if t else "–"
    print(f"| {name} | {v['waypoint_recall']:.3f} | {v['predicted_corners_per_sample']:.1f} ({v['corner_precision']:.3f}) "
          f"| {v['waypoint_iou']:.3f} / {v['path_iou']:.3f} | {test} |")
PY
