#!/usr/bin/env bash
# The evaluation cities alone: a ceiling, never a candidate (docs/decisions.md, "The evaluation
# cities alone"). A dataset of 6000 maps whose 1500 city crops are cut from Boston_0_256 and
# Paris_0_256 (the held-out cities), trained on with `train.py --only city-crop`: every split
# holds city crops only, the validation split every ninth training map (the generator's cycle
# puts none of them in it). Two networks trained on from their own checkpoints at 3·10⁻⁴ with
# the corner term, exported at validation recall 0.98:
#   stride4   the fifth model (stride 4, base 16), epochs 27–34
#   stride2   the stride-2 network of base 8 (scripts/stride2_scratch.sh), epochs 27–34
# and one from scratch, the fifth model's network (stride 4, base 16) with its loss and the walk
# channel from the first epoch, 18 epochs at 10⁻³ and 4 at 3·10⁻⁴ (two parts):
#   scratch   training/runs/city-only-scratch
# and the stride-4 network's weights exported at validation recall 0.95 and 0.90 as well
# (no training; target/candidates/city-only-R):
#   points
# then 200 fresh crops of Boston and Paris (numpy seed 99601), paper profile, 20 seeds, with
# the fifth model and all of them:
#   scripts/city_only.sh [stride4] [stride2] [scratch] [points] [evaluate]   (all when none is named)
# On 2 cores writing the dataset takes about 9 minutes, the stride-4 fine-tune about 25, the
# stride-2 one about 25, the scratch run about 50 and the evaluation about 5, one run at a time. The run folders
# (training/runs/city-only, city-only-stride2, city-only-scratch) are committed after training.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/trial.sh   # trial_stages; py, cnrrt_py, fifth_model
source scripts/datasets.sh   # write_dataset
trial_stages "stride4 stride2 scratch points evaluate" "stride4 stride2 scratch points evaluate" "$@"
results=docs/results/city-only
data=target/dataset-cities-only
mkdir -p $results
cargo build --release -p cnrrt-cli   # the dataset's writer
write_dataset $data fixtures/movingai/Boston_0_256.map,fixtures/movingai/Paris_0_256.map 6000 0 city-crop
fifth_model
cities_only=(--data $data --only city-crop --walk-channel --corner-weight 1)
train_cities() { # out, checkpoint to continue, last epoch
    mkdir -p "$1"
    $py -u training/train.py "${cities_only[@]}" --recall-target 0.98 --out "$1" --resume "$2" --lr 3e-4 \
        --epochs "$3" 2>&1 | tee "$1/train.log"
}
for stage in $stages; do
    case $stage in
    stride4) train_cities training/runs/city-only $fifth/checkpoint.pt 34 ;;
    stride2) train_cities training/runs/city-only-stride2 training/runs/stride2-scratch/checkpoint.pt 34 ;;
    scratch)
        out=training/runs/city-only-scratch
        mkdir -p $out
        $py -u training/train.py "${cities_only[@]}" --recall-target 0.98 --out $out --stem-stride 4 --base 16 --epochs 18 2>&1 | tee $out/part1.log
        $py -u training/train.py "${cities_only[@]}" --recall-target 0.98 --out $out --resume $out/checkpoint.pt --lr 3e-4 --epochs 22 \
            2>&1 | tee $out/part2.log ;;
    points)
        for recall in 0.95 0.90; do
            # --epochs 34 is the checkpoint's last: no epoch runs, the weights are exported.
            $py -u training/train.py "${cities_only[@]}" --recall-target $recall --out target/candidates/city-only-$recall \
                --resume training/runs/city-only/checkpoint.pt --epochs 34
        done ;;
    evaluate)
        models=($fifth/guidance.onnx training/runs/city-only/guidance.onnx target/candidates/city-only-0.95/guidance.onnx
                target/candidates/city-only-0.90/guidance.onnx training/runs/city-only-stride2/guidance.onnx
                training/runs/city-only-scratch/guidance.onnx)
        { echo "# The fifth model and the networks trained on Boston and Paris alone"
          echo
          echo "Regenerate: \`scripts/city_only.sh evaluate\` (runs \`scripts/city_models.py ${models[*]} --by-city --seed 99601 --queries 200\`). Every model but the first trained on crops of these two cities only (docs/decisions.md, \"The evaluation cities alone\")."
          echo
          $cnrrt_py scripts/city_models.py "${models[@]}" --by-city --seed 99601 --queries 200
        } > $results/held-out.md ;;
    esac
done
