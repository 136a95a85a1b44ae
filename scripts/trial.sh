# Sourced by the trial scripts (scripts/stride2_scratch.sh, more_data.sh, city_oversample.sh,
# city_rotation.sh, city_ceiling.sh, city_only.sh, street_trial.sh); sources
# scripts/pythons.sh (py, cnrrt_py, both checked) and scripts/fifth_comparison.sh
# (fifth_model, compare_with_fifth, pool_fifth, fifth_samples):
#   trial_stages "ALLOWED" "DEFAULT" ARGS...   sets `stages` to ARGS (DEFAULT when none) and
#                                              stops the script with exit 2 on a stage not in
#                                              ALLOWED, before anything builds or trains
#   more_data_setup                            builds the dataset writer and the benchmarks,
#                                              writes the 4000-map dataset (sets `data`) and the
#                                              fifth model (sets `fifth`)
#   more_data_trial NAME [ARGS...]             trial_stages "train evaluate" for ARGS, then
#                                              sets out (training/runs/NAME), control (the
#                                              more-data run) and results (docs/results/NAME),
#                                              makes their folders and runs more_data_setup
#   train_candidate NAME [TRAIN.PY ARGS...]   train_more_data into `out`, its card copied to
#                                              `results`/candidates/NAME.json
#   evaluate_candidate CITY_SEED FIRST_SEED SCRIPT [SAMPLE...]
#                                              compare_with_fifth for `out`'s model with the
#                                              control, then the fifth model's gap pooled over
#                                              fifth_samples, the SAMPLEs and this trial's
#                                              (`results`/pooled.md)
#   train_cities DATA OUT CHECKPOINT          the checkpoint trained on DATA's city crops alone
#                                              (train.py --only city-crop), epochs 27–34 at
#                                              3·10⁻⁴ with the corner term, exported at
#                                              validation recall 0.98 into OUT (log in
#                                              OUT/train.log)
#   export_at RECALL DATA CHECKPOINT EPOCH OUT [TRAIN.PY ARGS...]
#                                              the checkpoint's weights (EPOCH its last, so no
#                                              epoch runs) calibrated on DATA at validation
#                                              recall RECALL and exported into OUT (the walk
#                                              channel and the corner term, as trained)
#   train_more_data OUT [TRAIN.PY ARGS...]     the more-data trial's training: the fifth model,
#                                              epochs 27–32 at 3·10⁻⁴ on that dataset with its
#                                              loss, exported at validation recall 0.98, into OUT
#                                              (log in OUT/train.log)
source scripts/pythons.sh
source scripts/fifth_comparison.sh
trial_stages() {
    local allowed=$1 default=$2 stage
    shift 2
    stages=${*:-$default}
    for stage in $stages; do
        [[ " $allowed " == *" $stage "* ]] && continue
        echo "$(basename "$0"): unknown stage '$stage'; expected one of: $allowed" >&2
        exit 2
    done
}
more_data_setup() {
    cargo build --release -p cnrrt-bench -p cnrrt-cli   # the dataset's writer, the benchmarks
    source scripts/datasets.sh
    data=target/dataset-40k
    dataset_three_scales $data 4000
    fifth_model
}
more_data_trial() {
    local name=$1
    shift
    trial_stages "train evaluate" "train evaluate" "$@"
    out=training/runs/$name
    control=training/runs/more-data
    results=docs/results/$name
    mkdir -p "$out" "$results/candidates"
    more_data_setup
}
train_more_data() {
    local out=$1
    shift
    $py -u training/train.py --data $data --out "$out" --resume $fifth/checkpoint.pt --walk-channel \
        --corner-weight 1 --lr 3e-4 --epochs 32 --recall-target 0.98 "$@" 2>&1 | tee "$out/train.log"
}
export_at() {
    $py -u training/train.py --data "$2" --resume "$3" --epochs "$4" --out "$5" --walk-channel --corner-weight 1 \
        --recall-target "$1" "${@:6}"
}
train_candidate() {
    local name=$1
    shift
    train_more_data $out "$@"
    cp $out/guidance.json $results/candidates/$name.json
}
evaluate_candidate() {
    compare_with_fifth $results "$1" "$2" "$3" $control/guidance.onnx $out/guidance.onnx
    pool_fifth "${fifth_samples[@]}" "${@:4}" $results/gap.json > $results/pooled.md
}
train_cities() {
    mkdir -p "$2"
    $py -u training/train.py --data "$1" --only city-crop --walk-channel --corner-weight 1 --recall-target 0.98 \
        --out "$2" --resume "$3" --lr 3e-4 --epochs 34 2>&1 | tee "$2/train.log"
}
