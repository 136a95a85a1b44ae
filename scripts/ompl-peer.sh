#!/usr/bin/env bash
# OMPL side by side with cnrrt on the fixture problems: docs/results/ompl-peer.md.
# Needs network access to PyPI once (the `ompl` wheel); run `cnrrt-bench paper` first for
# cnrrt's own rows.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x .venv-ompl/bin/python ] || python3 -m venv .venv-ompl
.venv-ompl/bin/pip install -q ompl==2.0.1 numpy
cargo build --release -p cnrrt-cli
grids=target/ompl-grids
mkdir -p "$grids"
python3 - <<'PY' | while read -r map; do
import json
for s in json.load(open("fixtures/maps/scenarios.json")):
    print(s["map"])
PY
    target/release/cnrrt inflate --map "fixtures/maps/$map" --margin 2 --out "$grids/$(echo "$map" | tr / _ | sed 's/\.png$/.pgm/')"
done
.venv-ompl/bin/python scripts/ompl_peer.py --grids "$grids" "$@"
