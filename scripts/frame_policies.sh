#!/usr/bin/env bash
# The frame policies of docs/decisions.md ("Maps of any size", the walk rule): the band of
# the `walk` policy chosen on the tuning collection's large maps, then every policy reported
# on the evaluation collection's (the Berlin street maps, `large-896`) and on a held-out
# sample of 30 synthetic family maps at 512 and at 1024 a side (seeds 95 000+ and 96 000+).
# Writes docs/results/frames/frames-{tune,eval,held-out}.md and .json. About 9 minutes on
# 2 cores, one run at a time.
set -euo pipefail
cargo build --release -p cnrrt-bench
bench=target/release/cnrrt-bench
out=docs/results/frames
me=scripts/frame_policies.sh
$bench frames --sets tune --maps 10 --seeds 3 --made-by $me --out $out \
    --frames squash,native,walk:1024:15,walk,walk:1024:45,walk:1024:60
$bench frames --sets eval --maps 10 --seeds 3 --made-by $me --out $out \
    --frames squash,native,auto,walk
$bench frames --sets held-out --maps 30 --seeds 3 --made-by $me --out $out \
    --frames squash,native,auto,walk
