#!/usr/bin/env bash
# The octile walk channel (docs/decisions.md, "The octile walk channel"): the fifth model's
# checkpoint trained six more epochs (27–32, learning rate 3·10⁻⁴, exported at validation
# recall 0.98) with a fifth input channel, the octile walk; then it and the fifth model on
# the tuning collection (for the choice) and on a held-out sample of fresh seeds (93 000
# upwards; for the report), and the fifth model's gap pooled over that sample and the one of
# docs/results/gap-wide/:
#   scripts/octile_walk.sh
# About 50 minutes on 2 cores, one run at a time. The control is stop 28's `epochs-30` run:
# epochs 27–30 of the same seed, data and learning rate without the channel (four of these
# six epochs; its history is docs/results/gap-wide/candidates/epochs-30.json). The fifth
# model comes from git history (commit 4a5f97a), so the script reruns the same experiment
# after the shipped model changes. The committed candidate card records `--resume
# fixtures/models/checkpoint.pt`, the same file as the fifth model's checkpoint when it was
# trained; a rerun records the path below instead.
set -euo pipefail
py=${PY:-.venv/bin/python} # PY: a Python with training/requirements.lock installed
cargo build --release -p cnrrt-bench -p cnrrt-cli
source scripts/datasets.sh
dataset_three_scales target/dataset
fifth=target/models/fifth-model
mkdir -p $fifth
git show 4a5f97a:fixtures/models/checkpoint.pt > $fifth/checkpoint.pt
git show 4a5f97a:fixtures/models/guidance.onnx > $fifth/guidance.onnx
out=target/candidates/octile-32
mkdir -p $out
[ -f $out/guidance.onnx ] || $py training/train.py --data target/dataset --out $out \
    --resume $fifth/checkpoint.pt --octile-walk --epochs 32 --corner-weight 1 --lr 3e-4 \
    --recall-target 0.98 | tee $out/train.log
mkdir -p docs/results/octile-walk/candidates
cp $out/guidance.json docs/results/octile-walk/candidates/octile-32.json
models=$fifth/guidance.onnx,$out/guidance.onnx
target/release/cnrrt-bench guidance --models $models --seeds 5 --collection tune --frames squash \
    --processes 2 --made-by scripts/octile_walk.sh --out docs/results/octile-walk/tune
target/release/cnrrt-bench gap --models $models --maps 200 --seeds 20 --first-seed 93000 \
    --made-by scripts/octile_walk.sh --out docs/results/octile-walk
python3 scripts/pool_gap.py docs/results/gap-wide/gap.json docs/results/octile-walk/gap.json \
    --model fixtures/models/guidance.onnx --model $fifth/guidance.onnx \
    --against $out/guidance.onnx > docs/results/octile-walk/pooled.md
# The fifth model's region gated by the octile walk (cleared below byte 128 and 200, chosen on
# a probe of city crops from seed 97 501), paired with the ungated run on the same sample.
for gate in 128 200; do
    target/release/cnrrt-bench gap --models $fifth/guidance.onnx --maps 200 --seeds 20 \
        --first-seed 93000 --octile-gate $gate --made-by scripts/octile_walk.sh \
        --out docs/results/octile-walk/gate-$gate
    python3 scripts/pool_gap.py docs/results/octile-walk/gap.json --model $fifth/guidance.onnx \
        --against docs/results/octile-walk/gate-$gate/gap.json:$fifth/guidance.onnx \
        > docs/results/octile-walk/gate-$gate/paired.md
done
