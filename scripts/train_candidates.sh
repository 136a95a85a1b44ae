#!/usr/bin/env bash
# Makes every model of docs/results/guidance.md's table under target/models/, then runs the
# guidance benchmark on them (writes docs/results/guidance.md and guidance.json):
#   scripts/train_candidates.sh [dataset folder, default target/dataset-berlin-1024]
# - the architecture candidates, each trained for the same 2 epochs (about 7 and 5 minutes on
#   2 cores) on the dataset of the shipped network's first 12 epochs (city crops of
#   Berlin_0_1024 alone; generated here when the folder is missing), exported at offset 0;
# - the shipped network at the operating point of recall 0.95 on the validation split,
#   exported from the committed checkpoint;
# - the four models the shipped one replaces, from git history (commits 3ef520f, 64cf11b,
#   714fcea and 13141e7: the first, the second, the third (without the walk channel) and the
#   fourth (the walk channel, 22 epochs at learning rate 10⁻³)).
# A candidate already trained on this dataset (its target/candidates/<name>/guidance.json
# records `--data <the folder>`) is not trained again: the run would repeat it.
# Last, the shipped model and the label again at 20 seeds, for the per-set gap's interval
# (docs/results/gap-20-seeds/).
set -euo pipefail
data="${1:-target/dataset-berlin-1024}"
py=${PY:-.venv/bin/python} # PY: a Python with training/requirements.lock installed
cargo build --release -p cnrrt-bench -p cnrrt-cli
source scripts/datasets.sh
dataset_berlin_1024 "$data"
mkdir -p target/models
for spec in "unet 16 4 v2-2-epochs" "unet 8 4 unet-8-s4-2-epochs"; do
    read -r arch base stride name <<<"$spec"
    echo "== $name"
    grep -q -- "--data $data " "target/candidates/$name/guidance.json" 2>/dev/null || $py training/train.py --data "$data" --out "target/candidates/$name" \
        --arch "$arch" --base "$base" --stem-stride "$stride" --epochs 2
    cp "target/candidates/$name/guidance.onnx" "target/models/$name.onnx"
done
# The shipped network's own dataset (docs/dataset.md's command) for its operating point.
dataset_three_scales target/dataset
epochs=$($py -c "import json; print(json.load(open('fixtures/models/guidance.json'))['training']['epochs'])")
$py training/train.py --data target/dataset --out target/candidates/v5-recall-0.95 \
    --resume fixtures/models/checkpoint.pt --epochs "$epochs" --recall-target 0.95
cp target/candidates/v5-recall-0.95/guidance.onnx target/models/v5-recall-0.95.onnx
git show 3ef520f:fixtures/models/guidance.onnx > target/models/first-model.onnx
git show 64cf11b:fixtures/models/guidance.onnx > target/models/second-model.onnx
git show 714fcea:fixtures/models/guidance.onnx > target/models/third-model.onnx
git show 13141e7:fixtures/models/guidance.onnx > target/models/fourth-model.onnx
target/release/cnrrt-bench guidance --models fixtures/models/guidance.onnx,target/models/v5-recall-0.95.onnx,target/models/fourth-model.onnx,target/models/third-model.onnx,target/models/second-model.onnx,target/models/v2-2-epochs.onnx,target/models/unet-8-s4-2-epochs.onnx,target/models/first-model.onnx \
    --seeds 5 --collection eval --frames squash,native:512,native:1024,auto --processes 7
target/release/cnrrt-bench guidance --models fixtures/models/guidance.onnx --seeds 20 --collection eval \
    --frames squash --processes 2 --made-by scripts/train_candidates.sh --out docs/results/gap-20-seeds
