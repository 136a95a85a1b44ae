#!/usr/bin/env bash
# The corner-term experiment of docs/decisions.md ("A corner term in the loss"): four more
# epochs from the committed checkpoint without and with `--corner-weight`, the operating points
# at validation recall 0.95, and the tuning collection's comparison of them (about an hour on 2
# cores, one run at a time):
#   scripts/corner_term.sh [dataset folder, default target/dataset]
# The dataset is docs/dataset.md's command for the shipped model. Each run's validation and
# test figures are in target/candidates/<name>/guidance.json; the table is printed at the end
# and the tuning comparison written to target/tune-eval/guidance-tune.md.
set -euo pipefail
data="${1:-target/dataset}"
py=.venv/bin/python
train() { local name=$1; shift; mkdir -p "target/candidates/$name"
    $py training/train.py --data "$data" --out "target/candidates/$name" "$@" | tee "target/candidates/$name/train.log"; }
$py training/check_corners.py --data "$data"
train base-eval --resume fixtures/models/checkpoint.pt --epochs 12
train control-16 --resume fixtures/models/checkpoint.pt --epochs 16
train corner-1 --resume fixtures/models/checkpoint.pt --epochs 16 --corner-weight 1
train corner-4 --resume fixtures/models/checkpoint.pt --epochs 16 --corner-weight 4
train corner-1-22 --resume target/candidates/corner-1/checkpoint.pt --epochs 22 --corner-weight 1
train corner-1-r95 --resume target/candidates/corner-1/checkpoint.pt --epochs 16 --recall-target 0.95
train base-r95 --resume fixtures/models/checkpoint.pt --epochs 12 --recall-target 0.95
cargo build --release -p cnrrt-bench
models=fixtures/models/guidance.onnx
for name in control-16 corner-1 corner-4 corner-1-22 corner-1-r95 base-r95; do models="$models,target/candidates/$name/guidance.onnx"; done
target/release/cnrrt-bench guidance --models "$models" --seeds 5 --collection tune --frames squash --processes 2 --out target/tune-eval
$py - <<'PY'
import json
print("| run | val. recall | predicted corners per sample (precision) | test recall | logit offset |")
print("|---|---|---|---|---|")
for name in ["base-eval", "control-16", "corner-1", "corner-4", "corner-1-22", "corner-1-r95", "base-r95"]:
    d = json.load(open(f"target/candidates/{name}/guidance.json"))
    v, t = d["operating_point"]["validation"], d["test"]
    print(f"| {name} | {v['waypoint_recall']:.3f} | {v['predicted_corners_per_sample']:.1f} ({v['corner_precision']:.3f}) "
          f"| {t['waypoint_recall']:.3f} | {d['operating_point']['waypoint_logit_offset']:+.2f} |")
PY
