#!/usr/bin/env bash
# The held-out cities trained on: a ceiling, never a candidate (docs/decisions.md, "What the
# network fits: the held-out cities trained on"). The fifth model, six more epochs 27–32 at
# 3·10⁻⁴ with its loss, exported at validation recall 0.98, on a 2500-map dataset whose city
# crops are cut from Boston_0_256 and Paris_0_256 (the evaluation cities) instead of Berlin;
# every other map is the shipped dataset's. Then 100 fresh crops of Boston and Paris (numpy
# seed 99517), and 100 of Berlin (numpy seed 99911, berlin.md's queries), with the fifth
# model and this one, and a held-out sample of 200 maps per set (seeds 91 800 upwards):
#   scripts/city_ceiling.sh [train] [evaluate]      (both when none is named)
# On 2 cores training takes about 28 minutes and the evaluation about 5, one run at a time.
# Its run folder, training/runs/city-ceiling, is committed after training.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/trial.sh   # trial_stages; py, cnrrt_py, fifth_model, compare_with_fifth, pool_fifth
source scripts/datasets.sh   # write_dataset
trial_stages "train evaluate" "train evaluate" "$@"
out=training/runs/city-ceiling
results=docs/results/city-ceiling
data=target/dataset-held-out-cities
mkdir -p $out $results
cargo build --release -p cnrrt-cli   # the dataset's writer
write_dataset $data fixtures/movingai/Boston_0_256.map,fixtures/movingai/Paris_0_256.map
fifth_model
for stage in $stages; do
    case $stage in
    train)
        $py -u training/train.py --data $data --out $out --resume $fifth/checkpoint.pt --walk-channel \
            --corner-weight 1 --lr 3e-4 --epochs 32 --recall-target 0.98 2>&1 | tee $out/train.log ;;
    evaluate)
        for set in "held-out 99517 Boston Paris" "berlin 99911 Berlin"; do
            read -r name seed cities <<<"$set"
            { echo "# The fifth model and the ceiling model on crops of ${cities// / and }"
              echo
              echo "Regenerate: \`scripts/city_ceiling.sh evaluate\` (runs \`scripts/city_models.py $fifth/guidance.onnx $out/guidance.onnx --by-city --seed $seed --cities $cities\`). The ceiling model trained on crops of Boston and Paris."
              echo
              $cnrrt_py scripts/city_models.py $fifth/guidance.onnx $out/guidance.onnx --by-city --seed $seed --cities $cities
            } > $results/$name.md
        done
        # 200 held-out maps per set (seeds 91 800 upwards, 20 seeds), paired with the fifth model.
        cargo build --release -p cnrrt-bench
        target/release/cnrrt-bench gap --models $fifth/guidance.onnx,$out/guidance.onnx --maps 200 --seeds 20 \
            --first-seed 91800 --made-by scripts/city_ceiling.sh --out $results
        python3 scripts/pool_gap.py $results/gap.json --model $fifth/guidance.onnx \
            --against $out/guidance.onnx > $results/paired.md
        # The fifth model's gap pooled over its eight held-out samples (1600 maps per set).
        pool_fifth "${fifth_samples[@]}" docs/results/more-data/gap.json docs/results/city-oversample/gap.json \
            docs/results/city-rotation/gap.json $results/gap.json > $results/pooled.md ;;
    esac
done
