# Sourced by the trial scripts that time their models: `model_timings "COMMAND" MODEL...` prints
# a markdown table of each model's criterion medians (`cargo bench -p cnrrt-predict --bench
# predict`: inference on one 224 x 224 map and load), one model after the other, as
# docs/model.md's table measures them. COMMAND is the line that regenerates the table.
model_timings() {
    local command=$1 model
    shift
    median() { python3 -c "import json,sys;print(f\"{json.load(open(sys.argv[1]))['median']['point_estimate']/1e6:.2f}\")" "$1"; }
    echo "Regenerate: \`$command\`. Criterion medians of \`cargo bench -p cnrrt-predict --bench predict\`,"
    echo "one model after the other on $(nproc) cores, commit $(git rev-parse --short HEAD)."
    echo
    echo "| model | predict_224 median (ms) | load median (ms) |"
    echo "|---|---|---|"
    for model in "$@"; do
        CNRRT_BENCH_MODEL="$PWD/$model" cargo bench -q -p cnrrt-predict --bench predict -- \
            --warm-up-time 1 --measurement-time 5 --noplot > /dev/null 2>&1
        echo "| \`$model\` | $(median target/criterion/predict_224/new/estimates.json) | $(median target/criterion/predictor_load/load_and_optimise/new/estimates.json) |"
    done
}
