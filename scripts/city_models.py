"""Guidance models side by side on held-out city crops: Convex-Neural RRT* in the paper
profile with each model, paired with the LTA* label as the mask and with the first model, on
the same queries and seeds.

    .venv/bin/python scripts/city_models.py --seed 98303 fixtures/models/guidance.onnx OTHER.onnx ...

The queries of scripts/city_queries.py from the given numpy seed. Per model: the convex
corners in its region and the grazed ones among them (scripts/waypoint_bends.py's
definition), its waypoint recall, its success, and the paired differences, each ± the 95 %
interval with the query as the unit. Prints a markdown table; with --by-city, one table for
each city after it (the queries take the cities in turn: Boston and Paris, the held-out
cities, unless --cities names others; Berlin is the training city).
"""
import argparse
import os
import statistics

import numpy as np
import cnrrt

from city_queries import CITIES, city_crop_queries, city_map_path
from city_region_probe import paired
from waypoint_bends import grazed_corners


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("models", nargs="+")
    ap.add_argument("--seed", type=int, required=True)
    ap.add_argument("--queries", type=int, default=100)
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--by-city", action="store_true", help="also one table per city")
    ap.add_argument("--cities", nargs="+", default=list(CITIES),
                    help="the cities to crop, in turn (default: the held-out Boston and Paris; "
                         "Berlin is the training city), or .map files")
    args = ap.parse_args()
    # Each table pairs by query (a t interval), so each city needs two queries at least.
    if args.queries < 2 * len(args.cities) or args.seeds < 1:
        ap.error(f"--queries {args.queries} --seeds {args.seeds}: expected at least 2 queries a city "
                 f"({2 * len(args.cities)} for {len(args.cities)}) and 1 seed")
    for city in args.cities:
        if not os.path.exists(city_map_path(city)):
            ap.error(f"--cities {city}: expected a city with fixtures/movingai/{city}_0_256.map, "
                     f"or a .map file that exists")
    models = [cnrrt.Model(path) for path in args.models]
    names = ["label"] + args.models
    # One entry per query and region: its success share, corners, grazed corners, covered
    # waypoints; and per query its city and number of waypoints.
    rows = {n: {"success": [], "corners": [], "grazed": [], "covered": []} for n in names}
    cities, waypoints = [], []
    for k, (prepared, start, goal, labels) in enumerate(city_crop_queries(args.seed, args.queries, args.cities)):
        cells = np.rint(labels.waypoints).astype(int)
        cities.append(args.cities[k % len(args.cities)])
        waypoints.append(len(cells))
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
            row["corners"].append(int(region[cy, cx].sum()))
            row["grazed"].append(int((region[cy, cx] & grazed).sum()))
            row["covered"].append(int(region[cells[:, 1], cells[:, 0]].sum()))
    print(f"{args.queries} crops of {', '.join(args.cities)} (numpy seed {args.seed}), {sum(waypoints)} LTA* waypoints, "
          f"paper profile, seeds 0-{args.seeds - 1}; each region given as the mask.\n")
    table(names, rows, range(args.queries), waypoints)
    for city in args.cities if args.by_city else ():
        keep = [k for k, c in enumerate(cities) if c == city]
        print(f"\n{city} alone: {len(keep)} queries, {sum(waypoints[k] for k in keep)} LTA* waypoints.\n")
        table(names, rows, keep, waypoints)


def table(names, rows, keep, waypoints):
    """Prints the markdown table of the queries numbered in `keep`."""
    keep = list(keep)
    q, total = len(keep), sum(waypoints[k] for k in keep)
    pick = lambda name, key: [rows[name][key][k] for k in keep]
    print("| region | corners per query | of them grazed | waypoint recall | success | "
          "difference from the label (points) | difference from the first model (points) |")
    print("|---|---|---|---|---|---|---|")
    for name in names:
        success = pick(name, "success")
        vs_label = "-" if name == "label" else paired(success, pick("label", "success"))
        vs_first = "-" if name in ("label", names[1]) else paired(success, pick(names[1], "success"))
        print(f"| {name} | {sum(pick(name, 'corners')) / q:.1f} | {sum(pick(name, 'grazed')) / q:.1f} | "
              f"{sum(pick(name, 'covered')) / total:.3f} | {100 * statistics.fmean(success):.1f} % | "
              f"{vs_label} | {vs_first} |")


if __name__ == "__main__":
    main()
