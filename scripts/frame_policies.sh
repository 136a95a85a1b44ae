#!/usr/bin/env bash
# The frame policies of docs/decisions.md ("Maps of any size", the detail rule): the band
# and the thickness of the `detail` policy chosen on the tuning collection's large maps
# (`detail:1024:B:0` is the band test alone, `detail:1024:0:T` the thickness test alone),
# then the policies reported on the evaluation collection's large maps (the Berlin street
# maps, `large-896`) and on a held-out sample of 30 synthetic family maps at 512 and at 1024
# a side (seeds 95 000+ and 96 000+). The first held-out sample was run with the band test
# alone before the thickness test was added, so a second one (seeds 97 000+ and 98 000+),
# drawn after the rule was final, is the clean report. Writes
# docs/results/frames/frames-{tune,eval,held-out,held-out-97000}.md and .json. About 17
# minutes on 2 cores, one run at a time.
set -euo pipefail
cargo build --release -p cnrrt-bench
bench=target/release/cnrrt-bench
out=docs/results/frames
me=scripts/frame_policies.sh
$bench frames --sets tune --maps 10 --seeds 3 --made-by $me --out $out \
    --frames squash,native,detail:1024:15:0,detail:1024:30:0,detail:1024:45:0,detail:1024:60:0,detail:1024:0:2,detail:1024:0:4,detail
$bench frames --sets eval --maps 10 --seeds 3 --made-by $me --out $out \
    --frames squash,native,auto,detail:1024:30:0,detail
$bench frames --sets held-out --maps 30 --seeds 3 --made-by $me --out $out \
    --frames squash,native,auto,detail:1024:30:0,detail
$bench frames --sets held-out --first-seed 97000 --maps 30 --seeds 3 --made-by $me --out $out \
    --frames squash,native,detail
