#!/usr/bin/env bash
# The evaluation cities alone: a ceiling, never a candidate (docs/decisions.md, "The evaluation
# cities alone"). A dataset of 6000 maps whose 1500 city crops are cut from Boston_0_256 and
# Paris_0_256 (the held-out cities), trained on with `train.py --only city-crop`: every split
# holds city crops only, the validation split every ninth training map (the generator's cycle
# puts none of them in it). Networks trained on from their own checkpoints, epochs 27–34 at
# 3·10⁻⁴ with the corner term, exported at validation recall 0.98:
#   stride4   the fifth model (stride 4, base 16)          training/runs/city-only
#   stride2   the stride-2 network of base 8               training/runs/city-only-stride2
#             (scripts/stride2_scratch.sh)
#   boston    the fifth model on Boston's crops alone      training/runs/boston-only
#             (a 4000-map dataset, 1000 crops), so Paris is a city it has not seen
# and the fifth model's network (stride 4, base 16) from scratch on the two cities, its loss and
# the walk channel from the first epoch, 12 epochs at 10⁻³ then 3 at 3·10⁻⁴ (two parts):
#   scratch                                                training/runs/city-only-scratch
# Exports of finished weights at lower operating points (no training; target/candidates/; the
# committed results' exports ran these commands with their flags in another order):
#   points    city-only at validation recall 0.95 and 0.90, boston-only, city-only-scratch, the
#             fifth model and the city-rotation model (scripts/city_rotation.sh) at 0.95
# Then, paper profile, 20 seeds (scripts/city_models.py):
#   evaluate  held-out.md: 200 fresh crops of Boston and Paris (numpy seed 99601);
#             paris.md: 100 fresh crops of Paris (numpy seed 99607)
#   scripts/city_only.sh [stride4] [stride2] [boston] [scratch] [points] [evaluate]
#                                                          (all when none is named)
# On 2 cores writing the two datasets takes about 8.5 and 5.5 minutes; the fine-tunes took
# 24.5 (stride4), 33.3 (stride2, 16 of them its first epoch beside other work) and 11.7 minutes
# (boston), the scratch run 20.0; each export takes about 2 and the evaluation about 8, one run
# at a time. The run folders are committed after training.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/trial.sh   # trial_stages, export_at, train_cities; py, cnrrt_py, fifth_model
source scripts/datasets.sh   # write_dataset, dataset_three_scales, dataset_three_scales_rotated
trial_stages "stride4 stride2 boston scratch points evaluate" "stride4 stride2 boston scratch points evaluate" "$@"
results=docs/results/city-only
cities=target/dataset-cities-only
boston=target/dataset-boston-only
mkdir -p $results
cargo build --release -p cnrrt-cli   # the dataset's writer
write_dataset $cities fixtures/movingai/Boston_0_256.map,fixtures/movingai/Paris_0_256.map 6000 0 city-crop
write_dataset $boston fixtures/movingai/Boston_0_256.map 4000 0 city-crop
fifth_model
candidates=target/candidates
for stage in $stages; do
    case $stage in
    stride4) train_cities $cities training/runs/city-only $fifth/checkpoint.pt ;;
    stride2) train_cities $cities training/runs/city-only-stride2 training/runs/stride2-scratch/checkpoint.pt ;;
    boston) train_cities $boston training/runs/boston-only $fifth/checkpoint.pt ;;
    scratch)
        out=training/runs/city-only-scratch
        mkdir -p $out
        scratch=(--data $cities --only city-crop --walk-channel --corner-weight 1 --recall-target 0.98 --out $out)
        $py -u training/train.py "${scratch[@]}" --stem-stride 4 --base 16 --epochs 12 2>&1 | tee $out/part1.log
        $py -u training/train.py "${scratch[@]}" --resume $out/checkpoint.pt --lr 3e-4 --epochs 15 2>&1 | tee $out/part2.log ;;
    points)
        for recall in 0.95 0.90; do
            export_at $recall $cities training/runs/city-only/checkpoint.pt 34 $candidates/city-only-$recall --only city-crop
        done
        export_at 0.95 $boston training/runs/boston-only/checkpoint.pt 34 $candidates/boston-only-0.95 --only city-crop
        export_at 0.95 $cities training/runs/city-only-scratch/checkpoint.pt 15 $candidates/city-only-scratch-0.95 --only city-crop
        dataset_three_scales target/dataset
        export_at 0.95 target/dataset $fifth/checkpoint.pt 26 $candidates/fifth-0.95
        dataset_three_scales_rotated target/dataset-40k-rotated 4000
        export_at 0.95 target/dataset-40k-rotated training/runs/city-rotation/checkpoint.pt 32 $candidates/city-rotation-0.95 ;;
    evaluate)
        held_out=($fifth/guidance.onnx $candidates/fifth-0.95/guidance.onnx training/runs/city-rotation/guidance.onnx
                  $candidates/city-rotation-0.95/guidance.onnx training/runs/city-only/guidance.onnx
                  $candidates/city-only-0.95/guidance.onnx $candidates/city-only-0.90/guidance.onnx
                  training/runs/city-only-stride2/guidance.onnx training/runs/city-only-scratch/guidance.onnx
                  $candidates/city-only-scratch-0.95/guidance.onnx)
        paris=($fifth/guidance.onnx $candidates/fifth-0.95/guidance.onnx training/runs/boston-only/guidance.onnx
               $candidates/boston-only-0.95/guidance.onnx training/runs/city-only/guidance.onnx
               $candidates/city-only-0.95/guidance.onnx)
        for set in "held-out 99601 200 Boston Paris" "paris 99607 100 Paris"; do
            read -r name seed queries names <<<"$set"
            if [ "$name" = held-out ]; then
                models=("${held_out[@]}") flags=(--by-city)
                about="city-only trained on crops of Boston and Paris alone (city-only-stride2 the stride-2 network, city-only-scratch the stride-4 one from scratch); city-rotation on Berlin's crops turned at random angles (scripts/city_rotation.sh)"
            else
                models=("${paris[@]}") flags=()
                about="boston-only trained on Boston's crops alone, so Paris is new to it; city-only on crops of Boston and Paris alone"
            fi
            { echo "# Models trained on Berlin and on the evaluation cities, at two operating points, on crops of ${names// / and }"
              echo
              echo "Regenerate: \`scripts/city_only.sh evaluate\` (runs \`scripts/city_models.py ${models[*]} ${flags[*]} --seed $seed --queries $queries --cities $names\`). $about; a name ending in a recall is the same weights exported at that validation recall (docs/decisions.md, \"The evaluation cities alone\")."
              echo
              $cnrrt_py scripts/city_models.py "${models[@]}" ${flags[@]+"${flags[@]}"} --seed $seed --queries $queries --cities $names
            } > $results/$name.md
        done ;;
    esac
done
