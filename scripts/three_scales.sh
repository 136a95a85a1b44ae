#!/usr/bin/env bash
# The three-scale city crops of docs/decisions.md ("City crops at three scales"): the dataset,
# four more epochs of the epoch-12 network on it with the corner term, its exports at
# validation recall 0.95, 0.85 and 0.80 (offsets up and down), the second model evaluated on the new splits, and the tuning
# comparison with the frame policies (writes docs/results/guidance-tune.md and .json; about 25
# minutes on 2 cores, one run at a time). The epoch-12 checkpoint is the
# second model's, `git show 64cf11b:fixtures/models/checkpoint.pt`.
set -euo pipefail
py=.venv/bin/python
cargo build --release -p cnrrt-bench -p cnrrt-cli
source scripts/datasets.sh
dataset_three_scales target/dataset
mkdir -p target/candidates
git show 64cf11b:fixtures/models/checkpoint.pt > target/candidates/second-model.pt
train() { local name=$1; shift; mkdir -p "target/candidates/$name"
    $py training/train.py --data target/dataset --out "target/candidates/$name" "$@" | tee "target/candidates/$name/train.log"; }
train scales-corner-1 --resume target/candidates/second-model.pt --epochs 16 --corner-weight 1
for r in 95 85 80; do
    train scales-corner-1-r$r --resume target/candidates/scales-corner-1/checkpoint.pt --epochs 16 --recall-target 0.$r
done
train second-on-scales --resume target/candidates/second-model.pt --epochs 12
# The first model's frame policies are the ones measured: the shipped network first.
models=target/candidates/scales-corner-1/guidance.onnx
for name in scales-corner-1-r95 scales-corner-1-r85 scales-corner-1-r80 second-on-scales; do models="$models,target/candidates/$name/guidance.onnx"; done
target/release/cnrrt-bench guidance --models "$models" --seeds 5 --collection tune --frames squash,native:512,native:1024,auto --processes 2
$py - <<'PY'
import json
print("| run | val. recall | test recall | logit offset |")
print("|---|---|---|---|")
for name in ["second-on-scales", "scales-corner-1", "scales-corner-1-r95", "scales-corner-1-r85", "scales-corner-1-r80"]:
    d = json.load(open(f"target/candidates/{name}/guidance.json"))
    v, t = d["operating_point"]["validation"], d["test"]
    print(f"| {name} | {v['waypoint_recall']:.3f} | {t['waypoint_recall']:.3f} | {d['operating_point']['waypoint_logit_offset']:+.2f} |")
PY
