#!/usr/bin/env bash
# The finer stem (docs/decisions.md, "A finer stem"): the fifth model continued as the
# stride-2 network of base 8 (`train.py --finer-stem`: its levels become levels 1–4, a new
# full-resolution level, stem and head start fresh), 5 epochs (27–31) at learning rate 10⁻³
# and 4 (32–35) at 3·10⁻⁴ as the fifth model's own schedule ended, exported at validation
# recall 0.98; its inference and load time; then it and the fifth model on the tuning
# collection (for the choice), there again with both networks exported at offset 0, on 100
# fresh city crops (numpy seed 98505) and on a held-out sample of fresh seeds (95 000
# upwards; for the report); last, the fifth model's gap pooled over its three held-out
# samples:
#   scripts/finer_stem.sh
# About 45 minutes of training on 2 cores, then about 10 of exports and benchmarks, one run
# at a time. The
# fifth model comes from git history (commit 42f7b7a), so the script reruns the same
# experiment after the shipped model changes. The committed candidate card records `--resume
# fixtures/models/checkpoint.pt` for its first part, the same file as the fifth model's
# checkpoint when it was trained; a rerun records the path below instead.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/pythons.sh   # py (PY) trains, cnrrt_py (CNRRT_PY) plans; both checked
source scripts/model_timings.sh
cargo build --release -p cnrrt-bench -p cnrrt-cli
cargo bench -p cnrrt-predict --bench predict --no-run
source scripts/datasets.sh
dataset_three_scales target/dataset
fifth=target/models/fifth-model
mkdir -p $fifth
$py training/check_finer_stem.py
git show 42f7b7a:fixtures/models/checkpoint.pt > $fifth/checkpoint.pt
git show 42f7b7a:fixtures/models/guidance.onnx > $fifth/guidance.onnx
out=target/candidates/finer-stem
results=docs/results/finer-stem
mkdir -p $out $out-0 $fifth-0 $results/candidates $results/operating-points/candidates
$py training/train.py --data target/dataset --out $out --resume $fifth/checkpoint.pt --finer-stem \
    --walk-channel --corner-weight 1 --lr 1e-3 --epochs 31 --recall-target 0.98 2>&1 | tee $out/part1.log
$py training/train.py --data target/dataset --out $out --resume $out/checkpoint.pt \
    --walk-channel --corner-weight 1 --lr 3e-4 --epochs 35 --recall-target 0.98 2>&1 | tee $out/part2.log
cp $out/guidance.json $results/candidates/finer-stem.json
# Inference and load time, each model alone.
model_timings "scripts/finer_stem.sh" $fifth/guidance.onnx $out/guidance.onnx > $results/timings.md
models=$fifth/guidance.onnx,$out/guidance.onnx
target/release/cnrrt-bench guidance --models $models --seeds 5 --collection tune --frames squash \
    --processes 2 --made-by scripts/finer_stem.sh --out $results/tune
# Both networks at offset 0 too (exports of the same weights, no epoch trained), against the
# recall-0.98 exports on the tuning collection: does another operating point suit the finer
# network better?
$py training/train.py --data target/dataset --out $fifth-0 --resume $fifth/checkpoint.pt \
    --walk-channel --corner-weight 1 --epochs 26
$py training/train.py --data target/dataset --out $out-0 --resume $out/checkpoint.pt \
    --walk-channel --corner-weight 1 --epochs 35
cp $fifth-0/guidance.json $results/operating-points/candidates/fifth-model-0.json
cp $out-0/guidance.json $results/operating-points/candidates/finer-stem-0.json
target/release/cnrrt-bench guidance --seeds 5 --collection tune --frames squash --processes 2 \
    --models $models,$fifth-0/guidance.onnx,$out-0/guidance.onnx \
    --made-by scripts/finer_stem.sh --out $results/operating-points
$cnrrt_py scripts/city_models.py --seed 98505 $fifth/guidance.onnx $out/guidance.onnx > $results/city.md
target/release/cnrrt-bench gap --models $models --maps 200 --seeds 20 --first-seed 95000 \
    --made-by scripts/finer_stem.sh --out $results
python3 scripts/pool_gap.py $results/gap.json --model $fifth/guidance.onnx \
    --against $out/guidance.onnx > $results/paired.md
# The fifth model's gap pooled over its three held-out samples (600 maps per set).
python3 scripts/pool_gap.py docs/results/gap-wide/gap.json docs/results/octile-walk/gap.json $results/gap.json \
    --model fixtures/models/guidance.onnx --model $fifth/guidance.onnx --model $fifth/guidance.onnx \
    > $results/pooled.md
