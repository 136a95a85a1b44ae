#!/usr/bin/env bash
# Inference and load time of every candidate architecture (random weights: the time does not
# depend on them), one at a time, with the criterion benchmark of cnrrt-predict:
#   scripts/candidate_timings.sh
# Prints one line per candidate: name, parameters, predict_224 median (ms), load median (ms)
# (load includes the warm-up run).
set -euo pipefail
.venv/bin/python training/export_untrained.py --out target/untrained > target/untrained.txt 2>/dev/null
cargo bench -p cnrrt-predict --bench predict --no-run
for model in target/untrained/*.onnx; do
    CNRRT_BENCH_MODEL="$PWD/$model" cargo bench -q -p cnrrt-predict --bench predict -- \
        --warm-up-time 1 --measurement-time 4 --noplot > /dev/null 2>&1
    name=$(basename "$model" .onnx)
    params=$(grep "/$name.onnx:" target/untrained.txt | awk '{print $2}')
    median() { python3 -c "import json,sys;print(f\"{json.load(open(sys.argv[1]))['median']['point_estimate']/1e6:.2f}\")" "$1"; }
    echo "$name $params $(median target/criterion/predict_224/new/estimates.json) $(median target/criterion/predictor_load/load_and_optimise/new/estimates.json)"
done
