#!/usr/bin/env bash
# Regenerates every table of docs/results/ that depends on the guidance model, one experiment
# at a time, after one release build (run it after replacing fixtures/models/guidance.onnx):
#   scripts/regenerate_results.sh            # all
#   scripts/regenerate_results.sh quick      # the paper tables, quality, practical, guidance
# Each experiment writes the files its own "Regenerate:" line names.
set -euo pipefail
cargo build --release -p cnrrt-bench -p cnrrt-cli --examples --bins
bench=target/release/cnrrt-bench
run() { printf '\n==> %s (%s)\n' "$*" "$(date -u +%H:%M:%S)"; "$@"; }
run $bench paper --seeds 10
run python3 scripts/paper_side_by_side.py
run $bench quality --seeds 10 --corner-radius 0 --alpha-pred 0.5 --alpha-explore 0.2
run $bench quality --seeds 10 --corner-radius 0 --alpha-pred 0.5 --alpha-explore 0.2 \
    --shortcut --rescue-after 50 --rescue-share 0.5 --rescue-region path-region --out docs/results/tuned
run $bench reliability --ablate
run $bench guidance --models fixtures/models/guidance.onnx
if [ "${1:-all}" = quick ]; then exit 0; fi
run $bench scaling --queries 10 --seeds 3
run $bench convergence --seeds 10 --iterations 1000
run $bench noise --seeds 10
run $bench noise --seeds 10 --profile practical --out docs/results/practical-noise
run $bench stress
run cargo run --release --example hard_map > docs/results/hard_map.txt
run cargo run --release --example hard_map -- paper > docs/results/hard_map-paper.txt
