#!/usr/bin/env bash
# The graze term of docs/decisions.md ("A graze term: tried at stop 33, not kept"): the
# shipped (fifth) model trained 4 more epochs (27–30, at its learning rate 3·10⁻⁴) with the
# corner term's negatives inside the path label weighted 5 instead of 1
# (`train.py --graze-weight 4`), exported at validation recall 0.98 as the shipped model is,
# then both models paired with the label on 100 fresh city crops (numpy seed 98303, 20
# seeds). Writes docs/results/city-region/graze.md; about 40 minutes on 2 cores, the
# training alone on the machine.
set -euo pipefail
py=${PY:-.venv/bin/python}            # the Python with the cnrrt package (README)
train_py=${TRAIN_PY:-.venv/bin/python} # a Python with training/requirements.lock installed
cargo build --release -p cnrrt-cli
source scripts/datasets.sh
dataset_three_scales target/dataset
out=target/candidates/graze-30
mkdir -p $out
$train_py training/train.py --data target/dataset --out $out --resume fixtures/models/checkpoint.pt \
    --walk-channel --epochs 30 --corner-weight 1 --graze-weight 4 --recall-target 0.98 | tee $out/train.log
{
    echo "# A graze term for the waypoint channel, on held-out city crops"
    echo
    echo "Regenerate: \`scripts/graze_trial.sh\` (the script's comment says what it trains)."
    echo
    echo "The candidate: \`$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["training"]["parts"][-1]["command"])' $out/guidance.json)\`."
    echo "Its epochs and operating point, as train.py printed them:"
    echo
    grep '^epoch\|^operating point' $out/train.log | sed 's/^/    /'
    echo
    $py scripts/city_models.py --seed 98303 fixtures/models/guidance.onnx $out/guidance.onnx
} > docs/results/city-region/graze.md.new
mv docs/results/city-region/graze.md.new docs/results/city-region/graze.md
