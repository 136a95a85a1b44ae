"""Does the street network's angle move the city gap? Crops of a city map turned by a fixed
angle, planned with the paper profile (20 seeds) on each model's region and on the LTA* label,
paired query by query. Motivates, and then checks, the turned city crops of
scripts/city_rotation.sh (docs/decisions.md, "City crops at random angles").

    .venv/bin/python scripts/turned_city_probe.py MODEL.onnx ... --seed 99913 --queries 60 \
        --turn Berlin:0 Berlin:45 Boston:0 Boston:-45

Each CITY:DEGREES turns fixtures/movingai/CITY_0_256.map by DEGREES (nearest cell, scipy's
`ndimage.rotate`, order 0) and crops SIZE x SIZE windows wholly inside the turned map (176 by
default: a 256 map turned 45° holds no 224 window), margin 2, one query each between two
random free cells at least 0.45 SIZE apart that LTA* joins with at least one waypoint. Berlin
is the training city; Boston and Paris are held out. The same numpy seed gives every turn its
own queries (the generator restarts for each). Prints a markdown table.
"""
import argparse
import statistics

import numpy as np
import cnrrt
from scipy import ndimage

from city_queries import draw_query
from city_region_probe import paired

OUTSIDE = 2  # the turned map's cells outside the source


def turned_queries(city: str, degrees: float, seed: int, count: int, size: int):
    """Yields `count` tuples (prepared map, start, goal, LTA* labels) of turned crops."""
    source = cnrrt.load_map(f"fixtures/movingai/{city}_0_256.map").astype(np.uint8)
    turned = ndimage.rotate(source, degrees, order=0, reshape=True, cval=OUTSIDE)
    if min(turned.shape) < size:
        raise SystemExit(f"{city} turned {degrees}: {turned.shape} is smaller than a {size} crop")
    rng = np.random.default_rng(seed)
    done = attempts = 0
    while done < count:
        attempts += 1
        if attempts > 10_000 * count:
            raise SystemExit(f"{city} turned {degrees}: no {size} crop lies inside the turned map")
        r0 = rng.integers(0, turned.shape[0] - size + 1)
        c0 = rng.integers(0, turned.shape[1] - size + 1)
        crop = turned[r0:r0 + size, c0:c0 + size]
        if (crop == OUTSIDE).any():
            continue
        m = cnrrt.Map(crop == 1, 2.0)
        query = draw_query(m, rng, 0.45 * size)
        if query is None:
            continue
        done += 1
        yield (m, *query)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("models", nargs="+")
    ap.add_argument("--turn", nargs="+", required=True, metavar="CITY:DEGREES")
    ap.add_argument("--seed", type=int, required=True)
    ap.add_argument("--queries", type=int, default=60)
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--size", type=int, default=176)
    args = ap.parse_args()
    if args.queries < 2 or args.seeds < 1 or not 32 <= args.size <= 224:
        ap.error("expected at least 2 queries, 1 seed and a crop size of 32-224")
    turns = []
    for turn in args.turn:
        city, _, degrees = turn.partition(":")
        try:
            turns.append((city, float(degrees)))
        except ValueError:
            ap.error(f"--turn {turn}: expected CITY:DEGREES, e.g. Boston:-45")
    models = [cnrrt.Model(path) for path in args.models]
    print(f"{args.queries} queries a turn on {args.size} x {args.size} crops (numpy seed {args.seed}), "
          f"paper profile, seeds 0-{args.seeds - 1}; each region given as the mask.\n")
    print("| city, turned | region | corners per query | waypoint recall | success | "
          "difference from the label (points) |")
    print("|---|---|---|---|---|---|")
    for city, degrees in turns:
        names = ["label"] + args.models
        rows = {n: {"success": [], "corners": [], "covered": 0} for n in names}
        total = 0
        for m, s, g, labels in turned_queries(city, degrees, args.seed, args.queries, args.size):
            cells = np.rint(labels.waypoints).astype(int)
            total += len(cells)
            cx, cy = m.corners[:, 0], m.corners[:, 1]
            regions = [labels.waypoint_mask.astype(bool)]
            regions += [m.plan(s, g, "convex-neural-rrt-star", 0, profile="paper", model=model).region
                        for model in models]
            for name, region in zip(names, regions):
                mask = region.astype(np.uint8)
                wins = sum(m.plan(s, g, "convex-neural-rrt-star", k, profile="paper", mask=mask).success
                           for k in range(args.seeds))
                rows[name]["success"].append(wins / args.seeds)
                rows[name]["corners"].append(int(region[cy, cx].sum()))
                rows[name]["covered"] += int(region[cells[:, 1], cells[:, 0]].sum())
        for name in names:
            row = rows[name]
            vs_label = "-" if name == "label" else paired(row["success"], rows["label"]["success"])
            print(f"| {city} {degrees:g}° | {name} | {statistics.fmean(row['corners']):.1f} | "
                  f"{row['covered'] / total:.3f} | {100 * statistics.fmean(row['success']):.1f} % | {vs_label} |")


if __name__ == "__main__":
    main()
