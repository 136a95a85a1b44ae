#!/usr/bin/env bash
# Trains the candidate guidance architectures of docs/model.md's table, each on the same
# dataset and the same short schedule (2 epochs), into target/candidates/<name>/.
#   scripts/train_candidates.sh [dataset folder, default target/dataset]
# Then `cargo run --release -p cnrrt-bench -- candidates` measures them (docs/results/model-candidates.md).
set -euo pipefail
data="${1:-target/dataset}"
py=.venv/bin/python
for spec in "unet 16 4" "unet 8 4" "unet 8 2"; do
    read -r arch base stride <<<"$spec"
    name="$arch-$base-s$stride"
    echo "== $name"
    $py training/train.py --data "$data" --out "target/candidates/$name" \
        --arch "$arch" --base "$base" --stem-stride "$stride" --epochs 2
done
