#!/usr/bin/env bash
# Procedural street maps (docs/decisions.md, "Procedural street maps"): the more-data trial
# (scripts/more_data.sh: the fifth model, six more epochs 27–32 at 3·10⁻⁴ on a 4000-map
# dataset, its loss, exported at validation recall 0.98) with one change: half the city
# crops are cut from six 1024-cell street maps drawn by scripts/street_maps.py (seeds
# 77001–77006) instead of Berlin. The city list alternates Berlin at 256, 512 and 1024 cells
# with the street maps, so 250 of the dataset's 500 city crops are Berlin's, 250 the street
# maps'. The more-data model is the control (its run folder is committed:
# training/runs/more-data). Stages:
#   train     the candidate, into training/runs/street-maps (committed after training);
#   evaluate  the three models (the fifth, the control, this one): inference and load time,
#             the tuning collection and 100 fresh city crops (numpy seed 99721), both for the
#             choice, and a held-out sample of fresh seeds (99 000 upwards; for the report),
#             paired with the fifth model and with the control; then the fifth model's gap
#             pooled over its nine held-out samples;
#   streets   streets.md: the three models on 100 crops of two fresh street maps (seeds 77101
#             and 77102, numpy seed 99723), the kind the candidate trained on but other maps;
#             and scales.md: those maps' crops beside the Moving AI cities' (scripts/city_scales.py);
#   points    the three models exported again at validation recall 0.95 (target/candidates/)
#             and points.md: the six exports on the streets stage's crops and on 100 fresh
#             Boston and Paris crops (numpy seed 99725);
#   ceiling   a ceiling, never a candidate: the fifth model trained on street maps alone, as
#             scripts/city_only.sh trains it on the evaluation cities (6000 maps whose 1500
#             city crops are cut from twelve street maps, seeds 77001–77012; train.py --only
#             city-crop, epochs 27–34 at 3·10⁻⁴, training/runs/street-only), exported at
#             validation recall 0.98 and 0.95, and ceiling.md: it beside the fifth model and
#             the candidate on the streets stage's crops and on the points stage's city crops.
#   scripts/street_trial.sh [train] [evaluate] [streets] [points] [ceiling]   (all when none is named)
# On 2 cores the street maps take about a minute, the dataset under one, training 15 to 30
# (by machine: 14.6 minutes of epochs here, where the control took 29.6 at stop 36), the
# evaluation about 10, the streets and points stages about 6 and the ceiling about 10 (its
# dataset 2, its epochs 6), one run at a time. Every run first
# builds, draws the maps and checks the dataset (about a minute when they are there).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/trial.sh   # py, cnrrt_py, fifth_model, trial_stages, train_candidate, evaluate_candidate, export_at
trial_stages "train evaluate streets points ceiling" "train evaluate streets points ceiling" "$@"
out=training/runs/street-maps
control=training/runs/more-data
results=docs/results/street-maps
mkdir -p "$out" "$results/candidates"
cargo build --release -p cnrrt-bench -p cnrrt-cli   # the dataset's writer, the benchmarks
source scripts/datasets.sh
fifth_model
streets=target/street-maps
$cnrrt_py scripts/street_maps.py --out $streets --maps 6 --size 1024 --seed 77001
cities=
for k in 1 2 3 4 5 6; do
    berlin=$(cut -d, -f$(( (k - 1) % 3 + 1 )) <<<"$cities_three_scales")
    cities+="${cities:+,}$berlin,$streets/streets_$((77000 + k))_1024.map"
done
data=target/dataset-streets   # train_more_data reads `data`
write_dataset $data "$cities" 4000
fresh=target/street-maps-fresh   # the streets, points and ceiling stages' maps, which no model trains on
$cnrrt_py scripts/street_maps.py --out $fresh --maps 2 --size 1024 --seed 77101
# The models' tables (scripts/city_models.py) on 100 crops of the fresh street maps (numpy seed
# 99723) and on 100 crops of Boston and Paris, one table a city too (numpy seed 99725).
street_table() {
    $cnrrt_py scripts/city_models.py "$@" --seed 99723 --cities $fresh/streets_77101_1024.map $fresh/streets_77102_1024.map
}
city_table() { $cnrrt_py scripts/city_models.py "$@" --seed 99725 --by-city; }
for stage in $stages; do
    case $stage in
    train) train_candidate street-maps ;;
    evaluate)
        # The fifth model's gap pooled over its nine held-out samples (1800 maps per set).
        evaluate_candidate 99721 99000 scripts/street_trial.sh docs/results/more-data/gap.json \
            docs/results/city-oversample/gap.json docs/results/city-rotation/gap.json docs/results/city-ceiling/gap.json ;;
    streets)
        {
            printf '# Fresh street maps\n\nRegenerate: `scripts/street_trial.sh streets` (about a minute). '
            printf 'The queries of `scripts/city_queries.py`, cut from two street maps of `scripts/street_maps.py` '
            printf 'that no model trained on (seeds 77101 and 77102, 1024 cells a side), instead of Boston and Paris.\n\n'
            street_table $fifth/guidance.onnx $control/guidance.onnx $out/guidance.onnx
        } > $results/streets.md
        {
            printf '# The street maps beside the Moving AI cities\n\nRegenerate: `scripts/street_trial.sh streets`. '
            printf 'A training street map (77001) and the two fresh ones after the Moving AI maps; convex cells by '
            printf 'the 3 x 3 rule on the raw grid (`scripts/city_scales.py`).\n\n'
            python3 scripts/city_scales.py $streets/streets_77001_1024.map $fresh/streets_77101_1024.map \
                $fresh/streets_77102_1024.map
        } > $results/scales.md ;;
    points)
        candidates=target/candidates
        export_at 0.95 $data $out/checkpoint.pt 32 $candidates/street-maps-0.95
        dataset_three_scales target/dataset-40k 4000
        export_at 0.95 target/dataset-40k $control/checkpoint.pt 32 $candidates/more-data-0.95
        dataset_three_scales target/dataset
        export_at 0.95 target/dataset $fifth/checkpoint.pt 26 $candidates/fifth-0.95
        models=($fifth/guidance.onnx $candidates/fifth-0.95/guidance.onnx $control/guidance.onnx
                $candidates/more-data-0.95/guidance.onnx $out/guidance.onnx $candidates/street-maps-0.95/guidance.onnx)
        {
            printf '# Two operating points\n\nRegenerate: `scripts/street_trial.sh points` (about 5 minutes). '
            printf 'Each model as exported (validation recall 0.98) and exported again at validation recall 0.95 '
            printf '(target/candidates/), first on the streets stage'"'"'s fresh street-map crops, then on fresh '
            printf 'crops of the held-out cities.\n\n'
            street_table "${models[@]}"
            printf '\n'
            city_table "${models[@]}"
        } > $results/points.md ;;
    ceiling)
        # Six more street maps beside the train stage's six (77001–77006).
        $cnrrt_py scripts/street_maps.py --out $streets --maps 6 --size 1024 --seed 77007
        only=target/dataset-streets-only
        write_dataset $only "$(printf "$streets/streets_%s_1024.map\n" $(seq 77001 77012) | paste -sd,)" 6000 0 city-crop
        train_cities $only training/runs/street-only $fifth/checkpoint.pt
        export_at 0.95 $only training/runs/street-only/checkpoint.pt 34 target/candidates/street-only-0.95 --only city-crop
        models=($fifth/guidance.onnx $out/guidance.onnx training/runs/street-only/guidance.onnx
                target/candidates/street-only-0.95/guidance.onnx)
        {
            printf '# Street maps alone: a ceiling\n\nRegenerate: `scripts/street_trial.sh ceiling`. '
            printf 'The fifth model trained on street-map crops alone (training/runs/street-only), as exported '
            printf '(validation recall 0.98) and at validation recall 0.95, beside the fifth model and the '
            printf 'candidate: first on the streets stage'"'"'s fresh street-map crops, then on the points '
            printf 'stage'"'"'s crops of the held-out cities.\n\n'
            street_table "${models[@]}"
            printf '\n'
            city_table "${models[@]}"
        } > $results/ceiling.md ;;
    esac
done
