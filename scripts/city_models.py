"""Guidance models side by side on held-out city crops: Convex-Neural RRT* in the paper
profile with each model, paired with the LTA* label as the mask and with the first model, on
the same queries and seeds.

    .venv/bin/python scripts/city_models.py --seed 98303 fixtures/models/guidance.onnx OTHER.onnx ...

The queries of scripts/city_queries.py from the given numpy seed. Per model: the convex
corners in its region and the grazed ones among them (scripts/waypoint_bends.py's
definition), its waypoint recall, its success, and the paired differences, each ± the 95 %
interval with the query as the unit. Prints a markdown table.
"""
import argparse
import statistics

import numpy as np
import cnrrt

from city_queries import city_crop_queries
from city_region_probe import paired
from waypoint_bends import grazed_corners


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("models", nargs="+")
    ap.add_argument("--seed", type=int, required=True)
    ap.add_argument("--queries", type=int, default=100)
    ap.add_argument("--seeds", type=int, default=20)
    args = ap.parse_args()
    models = [cnrrt.Model(path) for path in args.models]
    names = ["label"] + args.models
    rows = {n: {"success": [], "corners": 0, "grazed": 0, "covered": 0} for n in names}
    waypoints = 0
    for prepared, start, goal, labels in city_crop_queries(args.seed, args.queries):
        cells = np.rint(labels.waypoints).astype(int)
        waypoints += len(cells)
        corners = prepared.corners
        cx, cy = corners[:, 0], corners[:, 1]
        grazed = grazed_corners(corners, labels, start, goal)
        regions = [labels.waypoint_mask.astype(bool)]
        for model in models:
            regions.append(prepared.plan(start, goal, "convex-neural-rrt-star", 0, profile="paper",
                                         model=model).region)
        for name, region in zip(names, regions):
            mask = region.astype(np.uint8)
            wins = sum(prepared.plan(start, goal, "convex-neural-rrt-star", s, profile="paper", mask=mask).success
                       for s in range(args.seeds))
            row = rows[name]
            row["success"].append(wins / args.seeds)
            row["corners"] += int(region[cy, cx].sum())
            row["grazed"] += int((region[cy, cx] & grazed).sum())
            row["covered"] += int(region[cells[:, 1], cells[:, 0]].sum())
    q = args.queries
    print(f"{q} city-crop queries (numpy seed {args.seed}), {waypoints} LTA* waypoints, paper profile, "
          f"seeds 0-{args.seeds - 1}; each region given as the mask.\n")
    print("| region | corners per query | of them grazed | waypoint recall | success | "
          "difference from the label (points) | difference from the first model (points) |")
    print("|---|---|---|---|---|---|---|")
    for name in names:
        row = rows[name]
        vs_label = "-" if name == "label" else paired(row["success"], rows["label"]["success"])
        vs_first = "-" if name in ("label", names[1]) else paired(row["success"], rows[names[1]]["success"])
        print(f"| {name} | {row['corners'] / q:.1f} | {row['grazed'] / q:.1f} | {row['covered'] / waypoints:.3f} | "
              f"{100 * statistics.fmean(row['success']):.1f} % | {vs_label} | {vs_first} |")


if __name__ == "__main__":
    main()
