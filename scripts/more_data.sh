#!/usr/bin/env bash
# More data (docs/decisions.md, "More data: the paper's 40 000 samples"): the shipped dataset's
# generator run for 4000 maps instead of 2500 (39 989 samples, about the paper's 40 000; map i
# has seed 10000 + i, so the first 2500 maps are the shipped model's), and the fifth model
# trained on it for six more epochs (27–32) at its last learning rate, 3·10⁻⁴, with its loss
# (the corner term at weight 1, the walk channel), exported at validation recall 0.98. The
# control is stop 28's `epochs-30` run: the same model four more epochs on the 2500 maps
# (docs/results/gap-wide); the fifth model's own card on the new splits (calibrated there, no
# epoch trained) is written beside this one's. Then its inference and load time, and it and the
# fifth model on the tuning collection (for the choice), on 100 fresh city crops (numpy seed
# 99505) and on a held-out sample of fresh seeds (92 000 upwards; for the report); last, the
# fifth model's gap pooled over its five held-out samples:
#   scripts/more_data.sh [train] [evaluate]      (both when none is named)
# On 2 cores the dataset takes about 3 minutes (37 s of generation, then the walk channels), training about 30 and the evaluation about 6,
# one run at a time. The run's folder, training/runs/more-data, is committed after training
# (checkpoint.pt holds the weights, Adam's state, the random state and the history). The fifth
# model comes from git history (commit 42f7b7a), so the script reruns the same experiment after
# the shipped model changes.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/trial.sh   # py, cnrrt_py, fifth_model, compare_with_fifth, pool_fifth, more_data_trial, train_more_data
more_data_trial more-data "$@"   # sets out, control, results
for stage in $stages; do
    case $stage in
    train)
        train_more_data $out
        cp $out/guidance.json $results/candidates/more-data.json
        # The fifth model's card on the same splits (no epoch trained: calibrated on the larger
        # validation split and measured on its test split), so the two cards compare.
        $py -u training/train.py --data $data --out target/candidates/fifth-40k --resume $fifth/checkpoint.pt \
            --walk-channel --corner-weight 1 --epochs 26 --recall-target 0.98 2>&1 | tail -2
        cp target/candidates/fifth-40k/guidance.json $results/candidates/fifth-on-40k-splits.json ;;
    evaluate)
        compare_with_fifth $results 99505 92000 scripts/more_data.sh $out/guidance.onnx
        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
    esac
done
