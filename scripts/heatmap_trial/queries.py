"""Step 1 of the heatmap trial (scripts/heatmap_trial.sh): the city-crop queries of
scripts/city_queries.py from numpy seed SEED, with what the later steps need (the raw crop,
the query, the fifth model's input and region, the label, the LTA* waypoints, the corners),
pickled to OUT. Runs in the package's environment:

    .venv/bin/python scripts/heatmap_trial/queries.py SEED COUNT OUT
"""
import pickle
import sys
from pathlib import Path

import cnrrt

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
from city_queries import city_crop_queries  # noqa: E402


def main():
    seed, count, out = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
    model = cnrrt.Model()
    queries = []
    for prepared, start, goal, labels in city_crop_queries(seed, count):
        shipped = prepared.plan(start, goal, "convex-neural-rrt-star", 0, profile="paper", model=model)
        queries.append({
            "raw": prepared.raw.copy(), "margin": prepared.margin, "start": start, "goal": goal,
            "input": prepared.encode(start, goal, True), "region": shipped.region.copy(),
            "label": labels.waypoint_mask.astype(bool), "waypoints": labels.waypoints.copy(),
            "corners": prepared.corners.copy(),
        })
    with open(out, "wb") as f:
        pickle.dump(queries, f)


if __name__ == "__main__":
    main()
