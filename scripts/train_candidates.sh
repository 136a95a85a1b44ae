#!/usr/bin/env bash
# Makes every model of docs/results/guidance.md's table under target/models/, then runs the
# guidance benchmark on them (writes docs/results/guidance.md and guidance.json):
#   scripts/train_candidates.sh [dataset folder, default target/dataset]
# - the candidates, each trained on the same dataset for the same 2 epochs (about 7 and 5
#   minutes on 2 cores), exported at offset 0 like the shipped model;
# - the shipped network at the calibrated operating point (recall 0.97 on the validation
#   split), exported from the committed checkpoint;
# - the first shipped model, from git history (commit 3ef520f).
# The dataset is docs/dataset.md's command for the shipped model.
set -euo pipefail
data="${1:-target/dataset}"
py=.venv/bin/python
mkdir -p target/models
for spec in "unet 16 4 v2-2-epochs" "unet 8 4 unet-8-s4-2-epochs"; do
    read -r arch base stride name <<<"$spec"
    echo "== $name"
    $py training/train.py --data "$data" --out "target/candidates/$name" \
        --arch "$arch" --base "$base" --stem-stride "$stride" --epochs 2
    cp "target/candidates/$name/guidance.onnx" "target/models/$name.onnx"
done
$py training/train.py --data "$data" --out target/candidates/v2-recall-0.97 \
    --resume fixtures/models/checkpoint.pt --epochs 12 --recall-target 0.97
cp target/candidates/v2-recall-0.97/guidance.onnx target/models/v2-recall-0.97.onnx
git show 3ef520f:fixtures/models/guidance.onnx > target/models/first-model.onnx
cargo build --release -p cnrrt-bench -p cnrrt-cli
target/release/cnrrt-bench guidance --models fixtures/models/guidance.onnx,target/models/v2-recall-0.97.onnx,target/models/v2-2-epochs.onnx,target/models/unet-8-s4-2-epochs.onnx,target/models/first-model.onnx
