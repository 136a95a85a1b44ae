"""What the paper profile's success on city crops follows: the corners in the waypoint region,
and the LTA* waypoints among them. Runs Convex-Neural RRT* (paper profile, 20 seeds) on the
same city-crop queries with regions made from the label and from the shipped model, and pairs
each with the label's run and with the model's, query by query. docs/decisions.md ("Why the
city gap stays") quotes what it prints.

    .venv/bin/python scripts/city_region_probe.py > docs/results/city-region/probe.md
                                                        (about 7 minutes)

The queries of scripts/city_queries.py from numpy seed 98101 (used elsewhere only by
scripts/heatmap_trial.sh, which plans on the same queries). The regions:
- the label's discs round the LTA* waypoints at other radii (the label's radius is 6), and at
  radius 6 round points a few cells from each waypoint, in a seeded random direction (a
  prediction that places each waypoint that far off);
- the shipped model's region, and the same region with the label's added or intersected;
- an ensemble of the model over the crop's eight orientations: each oriented copy of the query
  is planned, its region turned back, and a cell is inside when at least k of the eight
  regions hold it.
Every region is passed as `mask`; the model's own region as a mask plans as the model does
(checked at seed 0 on every query). A second table sorts the model's corners outside the label:
those near the start or the goal (which the label has no discs round), then the rest by their
distance to the LTA* path.
"""
import math
import statistics

import numpy as np
import cnrrt

from city_queries import city_crop_queries
from pool_gap import t_975

SEED = 98101
QUERIES = 100
SEEDS = range(20)
LABEL_RADIUS = 6  # cnrrt_dataset::waypoint_mask's discs
LABEL_RADII = (1, 2, 4, 9)
SHIFTS = (2, 4)  # cells between a waypoint and its disc's centre
VOTES = (2, 4, 6)
# Upper bounds (cells) of the distance bands of the second table; a band includes its bound.
BANDS = (3, 6, 12, 24)


def discs(shape, centres, radius):
    """Cells within `radius` (centre distance) of any of `centres` (x, y)."""
    rows, cols = np.mgrid[0:shape[0], 0:shape[1]]
    inside = np.zeros(shape, bool)
    for x, y in centres:
        inside |= (cols - x) ** 2 + (rows - y) ** 2 <= radius * radius
    return inside


def distance_to_path(points, path):
    """Each point's distance to the polyline `path` ((N, 2) x, y)."""
    best = np.full(len(points), np.inf)
    for a, b in zip(path[:-1], path[1:]):
        ab = b - a
        t = np.clip((points - a) @ ab / max(float(ab @ ab), 1e-12), 0.0, 1.0)
        best = np.minimum(best, np.linalg.norm(points - (a + t[:, None] * ab), axis=1))
    return best


def orient(cells, orientation):
    """One of a square array's eight orientations: flip the columns (bit 0), the rows (bit 1),
    then transpose (bit 2)."""
    if orientation & 1:
        cells = cells[:, ::-1]
    if orientation & 2:
        cells = cells[::-1]
    if orientation & 4:
        cells = cells.T
    return np.ascontiguousarray(cells)


def unorient(cells, orientation):
    """The inverse of `orient`: turns an oriented array back."""
    if orientation & 4:
        cells = cells.T
    if orientation & 2:
        cells = cells[::-1]
    if orientation & 1:
        cells = cells[:, ::-1]
    return np.ascontiguousarray(cells)


def orient_point(point, orientation, side):
    """Where cell `point` (x, y) of a `side`-square array lands in `orient`'s array."""
    x, y = point
    if orientation & 1:
        x = side - 1 - x
    if orientation & 2:
        y = side - 1 - y
    if orientation & 4:
        x, y = y, x
    return (x, y)


def orientation_votes(prepared, start, goal, model):
    """For each cell, how many of the eight oriented queries' model regions hold it."""
    side = prepared.raw.shape[0]
    count = np.zeros(prepared.raw.shape, np.int32)
    for orientation in range(8):
        oriented = cnrrt.Map(orient(prepared.raw, orientation), prepared.margin)
        result = oriented.plan(orient_point(start, orientation, side), orient_point(goal, orientation, side),
                               "convex-neural-rrt-star", 0, profile="paper", model=model)
        count += unorient(result.region, orientation)
    return count


def regions_of(prepared, start, goal, labels, region, model, rng):
    """The regions of the table for one query, in its order: (name, boolean cells). `region`
    is the shipped model's region for the query."""
    label = labels.waypoint_mask.astype(bool)
    assert (discs(label.shape, labels.waypoints, LABEL_RADIUS) == label).all(), \
        "the label is the discs round the waypoints"
    votes = orientation_votes(prepared, start, goal, model)
    assert (votes[region] >= 1).all(), "the unturned orientation's region is the model's"
    angles = rng.uniform(0.0, 2 * math.pi, len(labels.waypoints))
    directions = np.stack([np.cos(angles), np.sin(angles)], axis=1)
    return [
        (f"label (discs of radius {LABEL_RADIUS})", label),
        *[(f"label discs, radius {r}", discs(label.shape, labels.waypoints, r)) for r in LABEL_RADII],
        *[(f"label discs centred {d} cells off each waypoint",
           discs(label.shape, labels.waypoints + d * directions, LABEL_RADIUS)) for d in SHIFTS],
        ("model (shipped)", region),
        ("model + label", region | label),
        ("model, inside the label only", region & label),
        *[(f"8 orientations, at least {k} of 8", votes >= k) for k in VOTES],
    ]


def plan_regions(rows, prepared, start, goal, regions, seeds, waypoint_cells):
    """Plans the query with each (name, cells) of `regions` as the mask at every seed of
    `seeds`, and adds to `rows[name]` its success share, its corners and the waypoints of
    `waypoint_cells` ((N, 2) x, y) it covers."""
    corner_x, corner_y = prepared.corners[:, 0], prepared.corners[:, 1]
    for name, inside in regions:
        mask = inside.astype(np.uint8)
        wins = sum(prepared.plan(start, goal, "convex-neural-rrt-star", seed, profile="paper", mask=mask).success
                   for seed in seeds)
        row = rows.setdefault(name, {"success": [], "corners": 0, "covered": 0})
        row["success"].append(wins / len(seeds))
        row["corners"] += int(inside[corner_y, corner_x].sum())
        row["covered"] += int(inside[waypoint_cells[:, 1], waypoint_cells[:, 0]].sum())


def paired(rows, against):
    """The mean paired difference from `against`, in points, ± its 95 % half-width."""
    diffs = [a - b for a, b in zip(rows, against)]
    half = t_975(len(diffs) - 1) * statistics.stdev(diffs) / math.sqrt(len(diffs))
    return f"{100 * statistics.fmean(diffs):+.1f} ± {100 * half:.1f}"


def main():
    model = cnrrt.Model()
    rng = np.random.default_rng(SEED)
    rows = {}
    waypoint_count = 0
    near_ends = 0  # the model's corners outside the label within LABEL_RADIUS of the start or goal
    path_bands = np.zeros(len(BANDS) + 1, np.int64)
    for prepared, start, goal, labels in city_crop_queries(SEED, QUERIES):
        waypoint_cells = np.rint(labels.waypoints).astype(int)
        waypoint_count += len(waypoint_cells)
        corner_x, corner_y = prepared.corners[:, 0], prepared.corners[:, 1]
        shipped = prepared.plan(start, goal, "convex-neural-rrt-star", 0, profile="paper", model=model)
        region = shipped.region
        regions = regions_of(prepared, start, goal, labels, region, model, rng)
        label = regions[0][1]

        as_mask = prepared.plan(start, goal, "convex-neural-rrt-star", 0, profile="paper",
                                mask=region.astype(np.uint8))
        assert (as_mask.success, as_mask.length) == (shipped.success, shipped.length), \
            "the model's region as a mask must plan as the model does"

        outside_label = prepared.corners[region[corner_y, corner_x] & ~label[corner_y, corner_x]].astype(float)
        if len(outside_label):
            ends = np.array([start, goal], float)
            to_ends = np.min(np.linalg.norm(outside_label[:, None] - ends[None], axis=2), axis=1)
            near_ends += int((to_ends <= LABEL_RADIUS).sum())
            rest = outside_label[to_ends > LABEL_RADIUS]
            if len(rest):
                path_bands += np.bincount(np.searchsorted(BANDS, distance_to_path(rest, labels.path)),
                                          minlength=len(BANDS) + 1)

        plan_regions(rows, prepared, start, goal, regions, SEEDS, waypoint_cells)

    names = list(rows)
    print("# The waypoint region on city crops: corners, waypoints and the paper profile's success\n")
    print("Regenerate: `.venv/bin/python scripts/city_region_probe.py > docs/results/city-region/probe.md` "
          "(the script's docstring says what it measures).\n")
    print(f"{QUERIES} queries on 224 x 224 crops of Boston_0_256 and Paris_0_256 (numpy seed {SEED}), "
          f"{waypoint_count} LTA* waypoints; Convex-Neural RRT*, paper profile, seeds "
          f"{SEEDS.start}-{SEEDS.stop - 1} with each region as its mask. A difference is paired "
          "with the label's (or the model's) run of the same query and seed, averaged per query, "
          "± the 95 % interval with the query as the unit.\n")
    print("| region | corners in the region per query | waypoint recall | success | "
          "difference from the label (points) | difference from the model (points) |")
    print("|---|---|---|---|---|---|")
    label_runs, model_runs = rows[names[0]]["success"], rows["model (shipped)"]["success"]
    for name in names:
        row = rows[name]
        from_label = "-" if name == names[0] else paired(row["success"], label_runs)
        from_model = "-" if name == "model (shipped)" else paired(row["success"], model_runs)
        print(f"| {name} | {row['corners'] / QUERIES:.1f} | {row['covered'] / waypoint_count:.3f} | "
              f"{100 * statistics.fmean(row['success']):.1f} % | {from_label} | {from_model} |")
    total = near_ends + int(path_bands.sum())
    print(f"\nThe model's corners outside the label ({total}, {total / QUERIES:.1f} per query): those "
          f"within {LABEL_RADIUS} cells of the start or the goal, then the rest by their distance to "
          "the LTA* path (cells; a band includes its upper bound):\n")
    edges = ["0"] + [str(b) for b in BANDS]
    print(f"| near the start or goal | " + " | ".join(f"{lo}-{hi}" for lo, hi in zip(edges, edges[1:]))
          + f" | over {BANDS[-1]} |")
    print("|" + "---|" * (len(BANDS) + 2))
    print("| " + " | ".join(f"{n} ({100 * n / total:.0f} %)" for n in [near_ends, *path_bands]) + " |")


if __name__ == "__main__":
    main()
