#!/usr/bin/env bash
# Issue 18: the Python call's overhead with the extension as `pip install ./crates/cnrrt-py`
# builds it (the release profile, which reuses the workspace's build) against the `wheel`
# profile (whole-program LTO in one code unit; root Cargo.toml). Builds both wheels into
# target/python-builds/, then runs part (g) of the overhead benchmark with each in turn,
# ROUNDS times (default 8), which build goes first alternating, and writes
# docs/results/python-builds.md. About 20 minutes from a built workspace on 2 cores (the
# `wheel` build is most of it); run nothing else meanwhile.
#   scripts/python_builds.sh [ROUNDS]
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PY:-.venv/bin/python}
ROUNDS=${1:-8}
if ! [[ "$ROUNDS" =~ ^[1-9][0-9]*$ ]]; then
    echo "error: ROUNDS must be a whole number, 1 or more (got '$ROUNDS')" >&2
    exit 2
fi
OUT=target/python-builds
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$PWD/target}"
for build in release wheel; do
    rm -rf "${OUT:?}/$build" && mkdir -p "$OUT/$build"
    MATURIN_PEP517_ARGS="--profile $build" "$PY" -m pip wheel --quiet --no-deps -w "$OUT/$build/dist" ./crates/cnrrt-py
    "$PY" -m zipfile -e "$OUT/$build"/dist/*.whl "$OUT/$build/site"
done
# Odd rounds run release first, even rounds wheel first, so that an order effect cancels.
for round in $(seq 1 "$ROUNDS"); do
    order="release wheel"
    if (( round % 2 == 0 )); then order="wheel release"; fi
    for build in $order; do
        PYTHONPATH="$OUT/$build/site" "$PY" crates/cnrrt-py/benches/bench_overhead.py \
            --skip a,b,c,d,e,f --floor-rounds 100 --out "$OUT/$build-$round.md" > /dev/null
    done
done
# Written aside first, so a failed summary leaves the committed table as it was.
"$PY" crates/cnrrt-py/benches/compare_builds.py "$OUT" "$ROUNDS" release wheel > "$OUT/python-builds.md"
mv "$OUT/python-builds.md" docs/results/python-builds.md
cat docs/results/python-builds.md
