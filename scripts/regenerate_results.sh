#!/usr/bin/env bash
# Regenerates every table of docs/results/ that depends on the guidance model, one experiment
# at a time, after one release build (run it after replacing fixtures/models/guidance.onnx):
#   scripts/regenerate_results.sh            # all
#   scripts/regenerate_results.sh quick      # the paper tables, quality and practical
# Each experiment writes the files its own "Regenerate:" line names.
set -euo pipefail
cargo build --release -p cnrrt-bench -p cnrrt-cli --bins
cargo build --release --example hard_map
bench=target/release/cnrrt-bench
run() { printf '\n==> %s (%s)\n' "$*" "$(date -u +%H:%M:%S)"; "$@"; }
run $bench paper --seeds 10
run python3 scripts/paper_side_by_side.py
run $bench quality --seeds 10 --corner-radius 0 --alpha-pred 0.5 --alpha-explore 0.2
run $bench quality --seeds 10 --corner-radius 0 --alpha-pred 0.5 --alpha-explore 0.2 \
    --shortcut --rescue-after 50 --rescue-share 0.5 --rescue-region path-region --out docs/results/tuned
run $bench reliability --ablate
# docs/results/guidance.md compares several models: scripts/train_candidates.sh makes them.
if [ "${1:-all}" = quick ]; then exit 0; fi
run $bench scaling --queries 10 --seeds 3
run $bench convergence --seeds 10 --iterations 1000
run $bench noise --seeds 10
run $bench noise --seeds 10 --profile practical --out docs/results/practical-noise
run $bench sensitivity --maps 10 --runs 20
run python3 scripts/heldout_rescue.py
run python3 scripts/memory.py
run $bench stress
# The examples print their tables on stdout: the step header goes to stderr here.
echo "==> hard_map (paper, then practical; pictures in target/pictures/hard_map/)" >&2
target/release/examples/hard_map paper > docs/results/hard_map-paper.txt
cp target/pictures/hard_map/convex-neural-rrt-star.png docs/results/pictures/hard_map1_convex-neural-rrt-star-paper.png
target/release/examples/hard_map > docs/results/hard_map.txt
cp target/pictures/hard_map/convex-neural-rrt-star.png docs/results/pictures/hard_map1_convex-neural-rrt-star.png
cp target/pictures/hard_map/rrt-star.png docs/results/pictures/hard_map1_rrt-star.png
