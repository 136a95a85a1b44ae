"""Waypoint regions from a cheap approximate path, against the label and the shipped model, on
held-out city crops. The approximate path: the cheapest 8-connected walk from start to goal on
the planning grid (straight steps 1, diagonal √2, a diagonal only between two free cells),
pulled taut (each bend dropped while the bends either side of it see each other). Its bends
are where a shortest path would turn if it took the walk's route; discs round them make a
region shaped like the label's. Convex-Neural RRT*, paper profile, each region as its mask,
paired with the label's run of the same query and seed.

    .venv/bin/python scripts/taut_path_probe.py --seed S [--queries 100] [--seeds 20]

The regions: the label (discs of radius 6 round the LTA* waypoints); the shipped model's; discs
round the taut walk's bends at a few radii; the model's region inside those discs. The queries
are scripts/city_queries.py's, from numpy seed S.
"""
import argparse
import math
import statistics

import numpy as np
import scipy.sparse
import scipy.sparse.csgraph
import cnrrt

from city_queries import city_crop_queries
from city_region_probe import LABEL_RADIUS, discs, paired, plan_regions

RADII = (4, 6, 9)
SEGMENT_STEP = 0.1  # cells between the points a sight line is checked at


def walk_graph(occupied):
    """The 8-connected grid graph of the free cells (a diagonal only where both cells beside it
    are free), as a sparse matrix over the cells' flat indices."""
    h, w = occupied.shape
    free = ~occupied
    rows, cols, costs = [], [], []
    index = np.arange(h * w).reshape(h, w)
    for dy, dx in ((0, 1), (1, 0), (1, 1), (1, -1)):
        ys = slice(0, h - dy)
        xs = slice(max(0, -dx), w - max(0, dx))
        xs_to = slice(max(0, dx), w - max(0, -dx))
        a, b = free[ys, xs], free[dy:, xs_to]
        ok = a & b
        if dx and dy:
            ok &= free[dy:, xs] & free[ys, xs_to]  # no cutting past an occupied cell
        src, dst = index[ys, xs][ok], index[dy:, xs_to][ok]
        rows += [src, dst]
        cols += [dst, src]
        cost = math.sqrt(2.0) if dx and dy else 1.0
        costs += [np.full(len(src), cost)] * 2
    n = h * w
    return scipy.sparse.csr_matrix((np.concatenate(costs), (np.concatenate(rows), np.concatenate(cols))), shape=(n, n))


def cheapest_walk(occupied, start, goal):
    """The cells (x, y) of a cheapest 8-connected walk from `start` to `goal`, or None."""
    h, w = occupied.shape
    s, g = start[1] * w + start[0], goal[1] * w + goal[0]
    _, pred = scipy.sparse.csgraph.dijkstra(walk_graph(occupied), indices=s, return_predecessors=True)
    if pred[g] < 0 and g != s:
        return None
    cells = [g]
    while cells[-1] != s:
        cells.append(pred[cells[-1]])
    return np.array([(c % w, c // w) for c in reversed(cells)], float)


def sees(occupied, a, b):
    """Whether the segment from cell centre `a` to `b` passes only free cells (checked at points
    SEGMENT_STEP apart; a point lies in the cell whose centre is nearest)."""
    n = max(2, int(math.dist(a, b) / SEGMENT_STEP) + 1)
    t = np.linspace(0.0, 1.0, n)
    xs = np.rint(a[0] + t * (b[0] - a[0])).astype(int)
    ys = np.rint(a[1] + t * (b[1] - a[1])).astype(int)
    return not occupied[ys, xs].any()


def taut_bends(occupied, walk):
    """The bends of `walk` pulled taut: from each anchor, the farthest walk cell it sees
    (looking up to 8 cells past the last one it sees), then each bend dropped while its
    neighbours see each other. A walk that needs no bend gives none (an empty region)."""
    points, anchor = [walk[0]], 0
    while anchor < len(walk) - 1:
        far = anchor + 1
        for j in range(anchor + 1, len(walk)):
            if sees(occupied, walk[anchor], walk[j]):
                far = j
            elif j - far > 8:  # far enough past the last visible cell to stop looking
                break
        points.append(walk[far])
        anchor = far
    changed = True
    while changed and len(points) > 2:
        changed = False
        for k in range(1, len(points) - 1):
            if sees(occupied, points[k - 1], points[k + 1]):
                del points[k]
                changed = True
                break
    return np.array(points[1:-1])


def taut_route(prepared, start, goal, labels):
    """(bends, length over LTA*'s, LTA* waypoints within the label's radius of a bend) of the
    query's taut walk; no bends and a ratio of None when no walk joins start and goal."""
    occupied = prepared.planning.astype(bool)
    walk = cheapest_walk(occupied, start, goal)
    if walk is None:
        return np.zeros((0, 2)), None, 0
    bends = taut_bends(occupied, walk)
    taut = np.vstack([start, *bends, goal]) if len(bends) else np.array([start, goal], float)
    ratio = float(np.linalg.norm(np.diff(taut, axis=0), axis=1).sum()) / labels.length
    cells = np.rint(labels.waypoints).astype(int)
    near = discs(occupied.shape, bends, LABEL_RADIUS)[cells[:, 1], cells[:, 0]]
    return bends, ratio, int(near.sum())


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seed", type=int, required=True)
    ap.add_argument("--queries", type=int, default=100)
    ap.add_argument("--seeds", type=int, default=20)
    args = ap.parse_args()
    model = cnrrt.Model()
    seeds = range(args.seeds)
    rows, waypoint_count, bend_count, ratios, whole = {}, 0, 0, [], 0
    for prepared, start, goal, labels in city_crop_queries(args.seed, args.queries):
        waypoint_cells = np.rint(labels.waypoints).astype(int)
        waypoint_count += len(waypoint_cells)
        label = labels.waypoint_mask.astype(bool)
        region = prepared.plan(start, goal, "convex-neural-rrt-star", 0, profile="paper", model=model).region
        bends, ratio, near = taut_route(prepared, start, goal, labels)
        bend_count += len(bends)
        if ratio is not None:
            ratios.append(ratio)
            whole += near == len(waypoint_cells)
        regions = [(f"label (discs of radius {LABEL_RADIUS})", label), ("model (shipped)", region)]
        for r in RADII:
            around = discs(label.shape, bends, r)
            regions += [(f"taut walk's bends, discs of radius {r}", around),
                        (f"model inside the taut walk's discs of radius {r}", region & around)]
        plan_regions(rows, prepared, start, goal, regions, seeds, waypoint_cells)
    names = list(rows)
    print(f"{args.queries} queries on crops of Boston and Paris (numpy seed {args.seed}), "
          f"{waypoint_count} LTA* waypoints, {bend_count / args.queries:.1f} taut-walk bends per query "
          f"({args.queries - len(ratios)} queries without a walk); paper profile, seeds {seeds.start}-{seeds.stop - 1}. "
          f"The taut walk's length over LTA*'s: median {statistics.median(ratios):.4f}, quartiles "
          f"{np.quantile(ratios, 0.25):.4f} and {np.quantile(ratios, 0.75):.4f} (its sight lines are checked at "
          f"points {SEGMENT_STEP} cells apart, so it can cut a corner LTA* may not); on {whole} of the "
          f"{len(ratios)} queries its discs of radius {LABEL_RADIUS} hold every LTA* waypoint.\n")
    print("| region | corners per query | waypoint recall | success | difference from the label (points) |")
    print("|---|---|---|---|---|")
    label_runs = rows[names[0]]["success"]
    for name in names:
        row = rows[name]
        diff = "-" if name == names[0] else paired(row["success"], label_runs)
        print(f"| {name} | {row['corners'] / args.queries:.1f} | {row['covered'] / waypoint_count:.3f} | "
              f"{100 * statistics.fmean(row['success']):.1f} % | {diff} |")


if __name__ == "__main__":
    main()
