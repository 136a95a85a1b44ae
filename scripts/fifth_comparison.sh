# Sourced by the trial scripts that judge a candidate against the fifth (shipped) model
# (bash 4.4 or later):
#   fifth_model     writes target/models/fifth-model/guidance.onnx and checkpoint.pt from git
#                   history (commit 42f7b7a), so a trial reruns the same experiment after the
#                   shipped model changes; sets `fifth` to that folder
#   compare_with_fifth RESULTS CITY_SEED FIRST_SEED SCRIPT [CONTROL...] CANDIDATE
# writes into RESULTS: timings.md (criterion inference and load, one model after the other),
# tune/ (the tuning collection, 5 seeds: the choice), city.md (100 fresh city crops of numpy
# seed CITY_SEED, with a table per city), gap.md and gap.json (200 held-out maps per set from
# seed FIRST_SEED, 20 seeds: the report), paired.md (CANDIDATE paired with the fifth model
# there) and, for each CONTROL (another trial's model, given before the candidate),
# paired-with-DIR.md (CANDIDATE paired with it; DIR is the control's folder name) and
# paired-DIR-with-fifth.md (the control paired with the fifth model). SCRIPT is
# the trial's script, whose `evaluate` stage runs this; every file names it. Needs
# scripts/pythons.sh sourced first (cnrrt_py) and the release build of cnrrt-bench.
#   pool_fifth SAMPLE...            the fifth model's gap pooled over held-out samples
#   fifth_samples                   its samples before stop 36
source scripts/model_timings.sh
fifth_model() {
    fifth=target/models/fifth-model
    mkdir -p $fifth
    git show 42f7b7a:fixtures/models/guidance.onnx > $fifth/guidance.onnx
    git show 42f7b7a:fixtures/models/checkpoint.pt > $fifth/checkpoint.pt
}
compare_with_fifth() {
    local results=$1 city_seed=$2 first_seed=$3 script=$4 models control
    shift 4
    (( $# >= 1 )) || { echo "compare_with_fifth: no candidate model given" >&2; return 2; }
    local candidate=${*: -1} controls=("${@:1:$#-1}")
    fifth_model
    models=$(IFS=,; echo "$fifth/guidance.onnx,$*")
    mkdir -p "$results"
    cargo bench -p cnrrt-predict --bench predict --no-run
    model_timings "$script evaluate" $fifth/guidance.onnx "$@" > "$results/timings.md"
    target/release/cnrrt-bench guidance --models "$models" --seeds 5 --collection tune --frames squash \
        --processes 2 --made-by "$script" --out "$results/tune"
    {
        printf 'Regenerate: `%s evaluate` (its `scripts/city_models.py --by-city --seed %s`).\n\n' "$script" "$city_seed"
        $cnrrt_py scripts/city_models.py --by-city --seed "$city_seed" $fifth/guidance.onnx "$@"
    } > "$results/city.md"
    target/release/cnrrt-bench gap --models "$models" --maps 200 --seeds 20 --first-seed "$first_seed" \
        --made-by "$script" --out "$results"
    python3 scripts/pool_gap.py "$results/gap.json" --model $fifth/guidance.onnx \
        --against "$candidate" > "$results/paired.md"
    for control in ${controls[@]+"${controls[@]}"}; do
        python3 scripts/pool_gap.py "$results/gap.json" --model "$control" \
            --against "$candidate" > "$results/paired-with-$(basename "$(dirname "$control")").md"
        python3 scripts/pool_gap.py "$results/gap.json" --model $fifth/guidance.onnx \
            --against "$control" > "$results/paired-$(basename "$(dirname "$control")")-with-fifth.md"
    done
}
# pool_fifth SAMPLE... prints the fifth model's gap pooled over the held-out samples (gap.json
# files of `cnrrt-bench gap`): the first, docs/results/gap-wide's, ran it as the shipped
# fixtures/models/guidance.onnx, every later one as target/models/fifth-model/guidance.onnx.
pool_fifth() {
    local sample models=()
    for sample in "$@"; do
        case $sample in
        docs/results/gap-wide/gap.json) models+=(--model fixtures/models/guidance.onnx) ;;
        *) models+=(--model target/models/fifth-model/guidance.onnx) ;;
        esac
    done
    python3 scripts/pool_gap.py "$@" "${models[@]}"
}
# The fifth model's held-out samples before stop 36 (seeds 90 000, 93 000, 95 000 and 94 000
# upwards, 200 maps per set each).
fifth_samples=(docs/results/gap-wide/gap.json docs/results/octile-walk/gap.json
    docs/results/finer-stem/gap.json docs/results/stride2-scratch/gap.json)
