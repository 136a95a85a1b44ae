#!/usr/bin/env bash
# The graze term of docs/decisions.md ("A graze term: tried at stop 33, not kept"): the
# shipped (fifth) model trained 4 more epochs (27–30, at its learning rate 3·10⁻⁴) with the
# corner term's negatives inside the path label weighted 5 instead of 1
# (`train.py --graze-weight 4`), exported at validation recall 0.98 as the shipped model is,
# then both models paired with the label on 100 fresh city crops (numpy seed 98303, 20
# seeds). Writes docs/results/city-region/graze.md; about 15 minutes of training on an idle
# 2-core machine, then a minute of planning.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/pythons.sh   # py (PY) trains, cnrrt_py (CNRRT_PY) plans; both checked
cargo build --release -p cnrrt-cli
source scripts/datasets.sh
dataset_three_scales target/dataset
out=target/candidates/graze-30
mkdir -p $out
$py training/train.py --data target/dataset --out $out --resume fixtures/models/checkpoint.pt \
    --walk-channel --epochs 30 --corner-weight 1 --graze-weight 4 --recall-target 0.98 2>&1 | tee $out/train.log
command=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["training"]["parts"][-1]["command"])' \
    $out/guidance.json)
pairs=$($cnrrt_py scripts/city_models.py --seed 98303 fixtures/models/guidance.onnx $out/guidance.onnx)
{
    echo "# A graze term for the waypoint channel, on held-out city crops"
    echo
    echo "Regenerate: \`scripts/graze_trial.sh\` (the script's comment says what it trains)."
    echo
    echo "The candidate: \`$command\`."
    echo "Its epochs and operating point, as train.py printed them:"
    echo
    grep '^epoch\|^operating point' $out/train.log | sed 's/^/    /'
    echo
    echo "$pairs"
} > $out/graze.md
mv $out/graze.md docs/results/city-region/graze.md
