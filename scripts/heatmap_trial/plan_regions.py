"""Step 4 of the heatmap trial (scripts/heatmap_trial.sh): Convex-Neural RRT* in the paper
profile, 20 seeds, on each query of QUERIES with three kinds of region as its mask: the label,
the fifth model's region, and discs of the label's radius round the heatmap's peaks of at
least each threshold of THRESHOLDS (comma-separated). Prints a Markdown table; each difference
is paired with the label's run of the same query and seed, ± the 95 % interval with the query
as the unit. Runs in the package's environment:

    .venv/bin/python scripts/heatmap_trial/plan_regions.py QUERIES THRESHOLDS
"""
import math
import pickle
import statistics
import sys
from pathlib import Path

import numpy as np
import cnrrt

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
from city_region_probe import LABEL_RADIUS, discs  # noqa: E402
from pool_gap import t_975  # noqa: E402

SEEDS = range(20)


def peak_discs(query, threshold):
    """Discs of the label's radius round the heatmap's peaks of at least `threshold`."""
    rows, cols = np.nonzero(query["peak"] & (query["heat"] >= threshold))
    return discs(query["heat"].shape, list(zip(cols, rows)), LABEL_RADIUS)


def main():
    with open(sys.argv[1], "rb") as f:
        queries = pickle.load(f)
    thresholds = [float(t) for t in sys.argv[2].split(",")]
    regions = [("label", lambda q: q["label"]), ("the fifth model", lambda q: q["region"])]
    regions += [(f"heatmap peaks of at least {t}, discs of radius {LABEL_RADIUS}",
                 lambda q, t=t: peak_discs(q, t)) for t in thresholds]
    rows = {name: {"success": [], "corners": 0, "covered": 0} for name, _ in regions}
    waypoint_count = 0
    for query in queries:
        prepared = cnrrt.Map(query["raw"], query["margin"])
        corner_x, corner_y = query["corners"][:, 0], query["corners"][:, 1]
        waypoint_cells = np.rint(query["waypoints"]).astype(int)
        waypoint_count += len(waypoint_cells)
        for name, region_of in regions:
            inside = region_of(query)
            mask = inside.astype(np.uint8)
            wins = sum(prepared.plan(query["start"], query["goal"], "convex-neural-rrt-star", seed,
                                     profile="paper", mask=mask).success for seed in SEEDS)
            row = rows[name]
            row["success"].append(wins / len(SEEDS))
            row["corners"] += int(inside[corner_y, corner_x].sum())
            row["covered"] += int(inside[waypoint_cells[:, 1], waypoint_cells[:, 0]].sum())
    print("| region | corners in the region per query | waypoint recall | success | difference from the label (points) |")
    print("|---|---|---|---|---|")
    label_runs = rows["label"]["success"]
    for name, row in rows.items():
        diffs = [a - b for a, b in zip(row["success"], label_runs)]
        half = t_975(len(diffs) - 1) * statistics.stdev(diffs) / math.sqrt(len(diffs))
        difference = "-" if name == "label" else f"{100 * statistics.fmean(diffs):+.1f} ± {100 * half:.1f}"
        print(f"| {name} | {row['corners'] / len(queries):.1f} | {row['covered'] / waypoint_count:.3f} | "
              f"{100 * statistics.fmean(row['success']):.1f} % | {difference} |")


if __name__ == "__main__":
    main()
