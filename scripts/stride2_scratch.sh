#!/usr/bin/env bash
# The stride-2 network of base 8 trained from scratch (docs/decisions.md, "A stride-2 network
# from scratch"): the fifth model's data, loss and schedule (26 epochs, learning rate 10⁻³ for
# 1–22 and 3·10⁻⁴ for 23–26, the corner term at weight 1, the walk channel from the first
# epoch), exported at validation recall 0.98; its inference and load time; then it and the
# fifth model on the tuning collection (for the choice), on 100 fresh city crops (numpy seed
# 99303) and on a held-out sample of fresh seeds (94 000 upwards; for the report):
#   scripts/stride2_scratch.sh [part1] [part2] [evaluate]      (all three when none is named)
# On 2 cores part 1 took 97 minutes (about 87 of them without other work beside it), part 2
# 19 and the evaluation about 8, one run at a time. (The evaluation now runs through
# scripts/fifth_comparison.sh, whose city.md adds a table per city below the committed one.) The run's folder, training/runs/stride2-scratch, is committed after each part
# (checkpoint.pt holds the weights, Adam's state, the random state and the history), so the
# parts can run in different sessions. The fifth model comes from git history (commit
# 42f7b7a), so the script reruns the same experiment after the shipped model changes.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/trial.sh   # trial_stages; py, cnrrt_py, fifth_model, compare_with_fifth, pool_fifth
trial_stages "part1 part2 evaluate" "part1 part2 evaluate" "$@"
out=training/runs/stride2-scratch
results=docs/results/stride2-scratch
mkdir -p $out $results/candidates
cargo build --release -p cnrrt-bench -p cnrrt-cli   # the dataset's writer, the benchmarks
source scripts/datasets.sh
dataset_three_scales target/dataset
common=(--data target/dataset --out $out --walk-channel --corner-weight 1 --recall-target 0.98)
for stage in $stages; do
    case $stage in
    part1)
        $py -u training/train.py "${common[@]}" --base 8 --stem-stride 2 --epochs 22 2>&1 | tee $out/part1.log ;;
    part2)
        $py -u training/train.py "${common[@]}" --resume $out/checkpoint.pt --lr 3e-4 --epochs 26 2>&1 | tee $out/part2.log
        cp $out/guidance.json $results/candidates/stride2-scratch.json ;;
    evaluate)
        compare_with_fifth $results 99303 94000 scripts/stride2_scratch.sh $out/guidance.onnx ;;
    esac
done
