#!/usr/bin/env bash
# Runs every fuzz target for SECONDS (default 600) one after another, with the committed
# seeds and a local corpus; logs in fuzz/logs/, crashes in fuzz/artifacts/.
# Needs the nightly toolchain and cargo-fuzz (`cargo install cargo-fuzz`).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
for t in parse_image parse_movingai_map parse_scen parse_ros_yaml plan_small_grid; do
    mkdir -p fuzz/corpus/$t fuzz/logs
    cargo +nightly fuzz run -O "$t" "fuzz/corpus/$t" "fuzz/seeds/$t" -- \
        -max_total_time="$seconds" -print_final_stats=1 >"fuzz/logs/$t.log" 2>&1 \
        || echo "$t: exited non-zero, see fuzz/logs/$t.log"
    echo "$t: $(grep -E '^Done' "fuzz/logs/$t.log" || true)"
done
