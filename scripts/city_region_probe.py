"""What the paper profile's success on city crops follows: the corners in the waypoint region,
and the LTA* waypoints among them. Runs Convex-Neural RRT* (paper profile, 20 seeds) on the
same city-crop queries with regions made from the label and from the shipped model, and pairs
each with the label, problem by problem. docs/decisions.md ("Why the city gap stays") quotes
what it prints.

    .venv/bin/python scripts/city_region_probe.py > docs/results/city-region/probe.md
                                                        (about 3 minutes)

The queries of scripts/city_queries.py from numpy seed 98101 (used nowhere else). The regions:
- the label's discs around the LTA* waypoints at other radii (the label is radius 6);
- the shipped model's region, and the same region with the label's added or intersected;
- an ensemble of the model over the crop's eight orientations: each oriented copy of the query
  is planned, its region turned back, and a cell is inside when at least k of the eight
  regions hold it.
Every region is passed as `mask`, which the model's region reproduces exactly (checked). A
second table places the model's corners outside the label by their distance to the LTA* path.
"""
import math
import statistics

import numpy as np
import cnrrt

from city_queries import city_crop_queries

SEED = 98101
QUERIES = 100
SEEDS = range(20)


def t_975(df: int) -> float:
    """Student's t quantile at 0.975 (Cornish-Fisher; within 1e-3 for df >= 30)."""
    z = 1.959963984540054
    return z + (z**3 + z) / (4 * df) + (5 * z**5 + 16 * z**3 + 3 * z) / (96 * df**2)


def discs(shape, points, radius):
    """Cells within `radius` (centre distance) of any of `points` (x, y)."""
    yy, xx = np.mgrid[0:shape[0], 0:shape[1]]
    inside = np.zeros(shape, bool)
    for x, y in points:
        inside |= (xx - x) ** 2 + (yy - y) ** 2 <= radius * radius
    return inside


def distance_to_path(points, path):
    """Each point's distance to the polyline `path` ((N, 2) x, y)."""
    best = np.full(len(points), np.inf)
    for a, b in zip(path[:-1], path[1:]):
        ab = b - a
        t = np.clip((points - a) @ ab / max(float(ab @ ab), 1e-12), 0.0, 1.0)
        best = np.minimum(best, np.linalg.norm(points - (a + t[:, None] * ab), axis=1))
    return best


BANDS = (3, 6, 12, 24)


def orient(a, o):
    """Orientation `o` of a square array: flip the columns (bit 0), the rows (bit 1), then
    transpose (bit 2), as `cnrrt_grid::families::city_crop` orients its crops."""
    if o & 1:
        a = a[:, ::-1]
    if o & 2:
        a = a[::-1]
    if o & 4:
        a = a.T
    return np.ascontiguousarray(a)


def unorient(a, o):
    if o & 4:
        a = a.T
    if o & 2:
        a = a[::-1]
    if o & 1:
        a = a[:, ::-1]
    return np.ascontiguousarray(a)


def orient_point(p, o, side):
    x, y = p
    if o & 1:
        x = side - 1 - x
    if o & 2:
        y = side - 1 - y
    if o & 4:
        x, y = y, x
    return (x, y)


def votes(raw, s, g, model):
    """For each cell, how many of the eight oriented plans' regions hold it."""
    count = np.zeros(raw.shape, np.int32)
    for o in range(8):
        m = cnrrt.Map(orient(raw, o), 2.0)
        r = m.plan(orient_point(s, o, raw.shape[0]), orient_point(g, o, raw.shape[0]),
                   "convex-neural-rrt-star", 0, profile="paper", model=model)
        count += unorient(r.region, o)
    return count


def main():
    model = cnrrt.Model()
    names = ["label (discs of radius 6)"] + [f"label discs, radius {r}" for r in (1, 2, 4, 9)] + [
        "model (shipped)", "model + label", "model, inside the label only"] + [
        f"8 orientations, at least {k} of 8" for k in (2, 4, 6)]
    rows = {n: {"success": [], "corners": 0, "covered": 0} for n in names}
    waypoints = 0
    extra_bands = np.zeros(len(BANDS) + 1, np.int64)
    for m, s, g, labels in city_crop_queries(SEED, QUERIES):
        wp = np.rint(labels.waypoints).astype(int)
        label = labels.waypoint_mask.astype(bool)
        shipped = m.plan(s, g, "convex-neural-rrt-star", 0, profile="paper", model=model)
        region = shipped.region
        vote = votes(m.raw, s, g, model)
        regions = {
            names[0]: label,
            **{f"label discs, radius {r}": discs(label.shape, labels.waypoints, r) for r in (1, 2, 4, 9)},
            "model (shipped)": region,
            "model + label": region | label,
            "model, inside the label only": region & label,
            **{f"8 orientations, at least {k} of 8": vote >= k for k in (2, 4, 6)},
        }
        with_mask = m.plan(s, g, "convex-neural-rrt-star", 0, profile="paper", mask=region.astype(np.uint8))
        assert (with_mask.success, with_mask.length) == (shipped.success, shipped.length), \
            "the model's region as a mask must plan as the model does"
        cx, cy = m.corners[:, 0], m.corners[:, 1]
        extra = m.corners[region[cy, cx] & ~label[cy, cx]].astype(float)
        if len(extra):
            extra_bands += np.bincount(np.searchsorted(BANDS, distance_to_path(extra, labels.path)),
                                       minlength=len(BANDS) + 1)
        waypoints += len(wp)
        for name, inside in regions.items():
            mask = inside.astype(np.uint8)
            wins = sum(m.plan(s, g, "convex-neural-rrt-star", seed, profile="paper", mask=mask).success
                       for seed in SEEDS)
            row = rows[name]
            row["success"].append(wins / len(SEEDS))
            row["corners"] += int(inside[cy, cx].sum())
            row["covered"] += int(inside[wp[:, 1], wp[:, 0]].sum())

    print("# The waypoint region on city crops: corners, waypoints and the paper profile's success\n")
    print("Regenerate: `.venv/bin/python scripts/city_region_probe.py > docs/results/city-region/probe.md` "
          "(the script's docstring says what it measures).\n")
    print(f"{QUERIES} queries on 224 x 224 crops of Boston_0_256 and Paris_0_256 (numpy seed {SEED}), "
          f"{waypoints} LTA* waypoints; Convex-Neural RRT*, paper profile, seeds "
          f"{SEEDS.start}-{SEEDS.stop - 1} with each region as its mask. The difference is paired "
          "with the label's run of the same query and seed, averaged per query, ± the 95 % interval "
          "with the query as the unit.\n")
    print("| region | predicted corners per query | waypoint recall | success | difference from the label (points) |")
    print("|---|---|---|---|---|")
    base = rows[names[0]]["success"]
    for name in names:
        row = rows[name]
        diffs = [a - b for a, b in zip(row["success"], base)]
        mean = 100 * statistics.fmean(diffs)
        half = 100 * t_975(len(diffs) - 1) * statistics.stdev(diffs) / math.sqrt(len(diffs))
        diff = "-" if name == names[0] else f"{mean:+.1f} ± {half:.1f}"
        print(f"| {name} | {row['corners'] / QUERIES:.1f} | {row['covered'] / waypoints:.3f} | "
              f"{100 * statistics.fmean(row['success']):.1f} % | {diff} |")
    total = int(extra_bands.sum())
    print(f"\nThe model's corners outside the label ({total}, {total / QUERIES:.1f} per query), by their "
          "distance to the LTA* path (cells; a band includes its upper bound):\n")
    edges = ["0"] + [str(b) for b in BANDS]
    print("| " + " | ".join(f"{lo}-{hi}" for lo, hi in zip(edges, edges[1:])) + f" | over {BANDS[-1]} |")
    print("|" + "---|" * (len(BANDS) + 1))
    print("| " + " | ".join(f"{n} ({100 * n / total:.0f} %)" for n in extra_bands) + " |")


if __name__ == "__main__":
    main()
