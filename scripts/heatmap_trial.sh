#!/usr/bin/env bash
# The keypoint-heatmap trial (docs/decisions.md, "A keypoint heatmap for the waypoint
# channel"): retrains the fifth model's waypoint channel as a heatmap for two epochs (about
# 23 minutes on 2 cores), then plans on 100 fresh city crops (numpy seed 98101, the queries of
# docs/results/city-region/) with discs round its peaks, and writes
# docs/results/city-region/heatmap.md. Needs the dataset (scripts/datasets.sh), the package
# in .venv and the training environment in $PY (default /work/trainenv/bin/python).
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PY:-/work/trainenv/bin/python}
work=target/heatmap-trial
mkdir -p "$work"
"$PY" scripts/heatmap_trial/train_heatmap.py 2.0 2 "$work/checkpoint.pt"
.venv/bin/python scripts/heatmap_trial/queries.py 98101 100 "$work/queries.pkl"
"$PY" scripts/heatmap_trial/heatmaps.py "$work/queries.pkl" "$work/checkpoint.pt" "$work/heatmaps.pkl"
{
  echo "# A keypoint heatmap for the waypoint channel, on city crops"
  echo
  echo "Regenerate: \`scripts/heatmap_trial.sh\` (two epochs of scripts/heatmap_trial/train_heatmap.py,"
  echo "Gaussian of 2 cells, from the fifth model's checkpoint; then the 100 queries of"
  echo "scripts/city_queries.py from numpy seed 98101, Convex-Neural RRT*, paper profile, seeds 0-19)."
  echo
  .venv/bin/python scripts/heatmap_trial/plan_regions.py "$work/heatmaps.pkl" 0.05,0.1,0.2,0.3
} > docs/results/city-region/heatmap.md
