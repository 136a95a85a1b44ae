#!/usr/bin/env bash
# The keypoint-heatmap trial (docs/decisions.md, "A keypoint heatmap for the waypoint
# channel"): fine-tunes the fifth model with a heatmap as the waypoint target for two epochs
# (about 24 minutes on 2 cores), then plans on the 100 city crops of
# scripts/city_region_probe.py (numpy seed 98101) with discs round its peaks, and writes
# docs/results/city-region/heatmap.md. Needs the dataset (scripts/datasets.sh), the package
# in .venv and the training environment in $PY (default /work/trainenv/bin/python).
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PY:-/work/trainenv/bin/python}
work=target/heatmap-trial
mkdir -p "$work"
# The queries first: it fails in seconds where the package is missing, before the training.
.venv/bin/python scripts/heatmap_trial/queries.py 98101 100 "$work/queries.pkl"
"$PY" scripts/heatmap_trial/train_heatmap.py 2.0 2 "$work/checkpoint.pt"
"$PY" scripts/heatmap_trial/heatmaps.py "$work/queries.pkl" "$work/checkpoint.pt" "$work/heatmaps.pkl"
{
  echo "# A keypoint heatmap for the waypoint channel, on city crops"
  echo
  echo "Regenerate: \`scripts/heatmap_trial.sh\` (two epochs of scripts/heatmap_trial/train_heatmap.py,"
  echo "Gaussian of 2 cells, from the fifth model's checkpoint; then the 100 queries of"
  echo "scripts/city_queries.py from numpy seed 98101, Convex-Neural RRT*, paper profile, seeds 0-19)."
  echo
  .venv/bin/python scripts/heatmap_trial/plan_regions.py "$work/heatmaps.pkl" 0.05,0.1,0.2,0.3
} > "$work/heatmap.md"
# Replaced only once the whole table is written.
mv "$work/heatmap.md" docs/results/city-region/heatmap.md
