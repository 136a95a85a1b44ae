"""How well each source of evidence ranks a city crop's convex corners, and what the paper
profile's success follows: the share of LTA* waypoints among the top corners at fixed region
sizes, then the paper profile's success on some of those regions and on the label with corners
added. docs/decisions.md ("Ranking the corners") quotes what it prints.

    .venv/bin/python scripts/corner_ranking.py --seed 99101 --models fixtures/models/guidance.onnx \
        target/candidates/finer-stem/guidance.onnx target/candidates/octile-32/guidance.onnx \
        --label-plus --plan ... > docs/results/city-region/ranking.md      (about 4 minutes)

The two result files' first lines give their whole commands. The queries are
scripts/city_queries.py's (held-out Boston and Paris crops). Every corner gets scores from:
- each network's waypoint probability p at the corner (onnxruntime on `Map.encode`, the input
  the predictor builds; the region the planners take is the corners at 0.5 or more);
- the corner's detour, d(start, c) + d(c, goal) - d(start, goal) in cells, under four
  metrics: 4-connected steps (the walk channel's), 8-connected steps with sqrt(2) diagonals
  (the octile walk's), 16-connected steps (adding the (1, 2) moves), and exact Euclidean
  shortest paths (LTA*, which the label itself comes from: a ceiling, not a predictor);
- products p * exp(-detour / lambda) of a network's probability and a grid detour.

A score's region of size K keeps the corners above one threshold for all queries, the one
that keeps K corners per query on average: a fixed rule, as the planners' 0.5 is. The table
prints the waypoint recall at each K. With `--plan`, the paper profile plans (20 seeds) on
the named scores' regions of `--plan-size` corners per query, each paired with the label's
runs. With `--label-plus` it also plans on the label with the corners its path grazes added
(scripts/waypoint_bends.py's definition), and with as many corners 4-12 cells from the path
added instead, drawn at random: the same number of corners, on the route or beside it.
"""
import argparse
import math
import statistics
import sys

import numpy as np
import onnxruntime as ort
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from city_queries import city_crop_queries
from city_region_probe import distance_to_path, paired
from waypoint_bends import grazed_corners

SIZES = (55, 80, 110)  # corners per query: about the label's, 1.5 times it, the shipped model's
LAMBDA = 2.0  # cells; set from a first run on numpy seed 98707 (ranking-tune.md), not the reported seed
SEEDS = range(20)
BESIDE = (4.0, 12.0)  # cells from the LTA* path: near the route, not grazed
METRICS = ("4-connected", "8-connected", "16-connected", "exact")
MOVES = {
    "4-connected": [(1, 0), (0, 1), (-1, 0), (0, -1)],
    "8-connected": [(1, 0), (0, 1), (-1, 0), (0, -1), (1, 1), (1, -1), (-1, 1), (-1, -1)],
}
MOVES["16-connected"] = MOVES["8-connected"] + [
    (dx, dy) for dx in (-2, -1, 1, 2) for dy in (-2, -1, 1, 2) if abs(dx) != abs(dy)]


def passes(free, x, y, dx, dy):
    """Whether the move from every cell (x, y) by (dx, dy) stays on free cells, corners not cut:
    a diagonal needs both cells beside it free, a (1, 2) move the two cells it crosses."""
    h, w = free.shape
    tx, ty = x + dx, y + dy
    ok = (tx >= 0) & (tx < w) & (ty >= 0) & (ty < h)
    tx, ty = np.clip(tx, 0, w - 1), np.clip(ty, 0, h - 1)
    ok &= free[ty, tx]
    sx, sy = np.sign(dx), np.sign(dy)
    if abs(dx) == 1 and abs(dy) == 1:
        ok &= free[y, tx] & free[ty, x]
    elif abs(dy) == 2:
        ok &= free[y + sy, x] & free[y + sy, tx]
    elif abs(dx) == 2:
        ok &= free[y, x + sx] & free[ty, x + sx]
    return ok


def grid_fields(free, start, goal, metric):
    """The metric's shortest-path costs (cells) from the start and from the goal to every cell."""
    h, w = free.shape
    ys, xs = np.nonzero(free)
    index = np.full(free.shape, -1)
    index[ys, xs] = np.arange(len(xs))
    rows, cols, costs = [], [], []
    for dx, dy in MOVES[metric]:
        inside = (xs + dx >= 0) & (xs + dx < w) & (ys + dy >= 0) & (ys + dy < h)
        x, y = xs[inside], ys[inside]
        ok = passes(free, x, y, dx, dy)
        rows.append(index[y[ok], x[ok]])
        cols.append(index[y[ok] + dy, x[ok] + dx])
        costs.append(np.full(int(ok.sum()), math.hypot(dx, dy)))
    graph = csr_matrix((np.concatenate(costs), (np.concatenate(rows), np.concatenate(cols))),
                       shape=(len(xs), len(xs)))
    ends = [index[start[1], start[0]], index[goal[1], goal[0]]]
    dist = dijkstra(graph, indices=ends)
    fields = np.full((2,) + free.shape, np.inf)
    fields[:, ys, xs] = dist
    return fields


def detours(prepared, start, goal, labels):
    """Each corner's detour under every metric, in cells (inf where unreachable)."""
    corners = prepared.corners
    cx, cy = corners[:, 0], corners[:, 1]
    free = ~prepared.planning
    out = {}
    for metric in METRICS[:3]:
        fields = grid_fields(free, start, goal, metric)
        out[metric] = fields[0][cy, cx] + fields[1][cy, cx] - fields[0][goal[1], goal[0]]
    exact = np.full(len(corners), np.inf)
    for i, (x, y) in enumerate(corners.tolist()):
        a, b = prepared.lta_star(start, (x, y)), prepared.lta_star((x, y), goal)
        if a.success and b.success:
            exact[i] = a.length + b.length - labels.length
    out["exact"] = exact
    return out


def recall_at(scored, size, waypoint_count):
    """The waypoint recall (of all `waypoint_count` LTA* waypoints; those that are not corners
    are never kept) of the regions that keep `size` corners per query on average, and the
    threshold that does."""
    scores = np.concatenate([s for s, _ in scored])
    threshold = np.sort(scores)[::-1][min(size * len(scored), len(scores) - 1)]
    kept = sum(int(w[s > threshold].sum()) for s, w in scored)
    return kept / waypoint_count, threshold


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seed", type=int, required=True)
    ap.add_argument("--queries", type=int, default=100)
    ap.add_argument("--models", nargs="+", required=True)
    ap.add_argument("--plan", nargs="*", default=[], help="scores to plan on at --plan-size")
    ap.add_argument("--plan-size", type=int, default=SIZES[0])
    ap.add_argument("--label-plus", action="store_true",
                    help="also plan on the label plus the corners its path grazes, and plus as many beside it")
    ap.add_argument("--lambda", dest="lam", type=float, nargs="+", default=[LAMBDA])
    args = ap.parse_args()
    sessions = [ort.InferenceSession(m, providers=["CPUExecutionProvider"]) for m in args.models]
    queries, scores = [], {}
    for prepared, start, goal, labels in city_crop_queries(args.seed, args.queries):
        corners = prepared.corners
        cx, cy = corners[:, 0], corners[:, 1]
        waypoints = {tuple(w) for w in np.rint(labels.waypoints).astype(int).tolist()}
        is_waypoint = np.array([tuple(c) in waypoints for c in corners.tolist()])
        encoded = prepared.encode(start, goal, walk=True, octile=True)
        probability = {}
        for name, session in zip(args.models, sessions):
            channels = session.get_inputs()[0].shape[1]
            out = session.run(None, {session.get_inputs()[0].name: encoded[None, :channels]})[0]
            probability[name] = out[0, 0][cy, cx]
        detour = detours(prepared, start, goal, labels)
        row = {}
        for name, p in probability.items():
            row[f"{name}: p"] = p
        for metric, d in detour.items():
            # A smaller detour ranks higher; a network's probability breaks ties.
            row[f"{metric} detour"] = -d + 1e-6 * probability[args.models[0]]
        for name, p in probability.items():
            for metric in METRICS[:3]:
                for lam in args.lam:
                    row[f"{name}: p * exp(-{metric} detour / {lam:g})"] = p * np.exp(-detour[metric] / lam)
        for key, value in row.items():
            scores.setdefault(key, []).append((np.nan_to_num(value, neginf=-1e9), is_waypoint))
        planned = {k: v for k, v in row.items() if k in args.plan}
        queries.append((prepared, start, goal, labels, planned, detour["exact"]))
        print(f"query {len(queries)}", file=sys.stderr)

    n = len(queries)
    waypoint_count = sum(len(q[3].waypoints) for q in queries)
    corner_waypoints = sum(int(w.sum()) for _, w in next(iter(scores.values())))
    print("# Ranking a city crop's corners: waypoint recall at fixed region sizes\n")
    print(f"Regenerate: `.venv/bin/python scripts/corner_ranking.py --seed {args.seed} --queries {n} "
          f"--models {' '.join(args.models)}" + (f" --plan {' '.join(repr(p) for p in args.plan)} "
                                                 f"--plan-size {args.plan_size}" if args.plan else "")
          + (" --label-plus" if args.label_plus else "")
          + f" --lambda {' '.join(f'{lam:g}' for lam in args.lam)}"
          + "` (the script's docstring says what it measures).\n")
    print(f"{n} queries on 224 x 224 crops of Boston_0_256 and Paris_0_256 (numpy seed {args.seed}), "
          f"{waypoint_count} LTA* waypoints, {corner_waypoints} of them convex corners; "
          f"{statistics.fmean(len(q[0].corners) for q in queries):.0f} corners per crop. "
          f"Detours in cells; LAMBDA = {LAMBDA:g} cells.\n")
    print("| score | " + " | ".join(f"recall at {k} corners per query" for k in SIZES) + " |")
    print("|---|" + "---|" * len(SIZES))
    thresholds = {}
    for key, scored in scores.items():
        cells = []
        for k in SIZES:
            recall, threshold = recall_at(scored, k, waypoint_count)
            cells.append(f"{recall:.3f}")
            thresholds[(key, k)] = threshold
        print(f"| {key} | " + " | ".join(cells) + " |")

    if not args.plan and not args.label_plus:
        return
    print(f"\nThe paper profile on the regions of {args.plan_size} corners per query (seeds "
          f"{SEEDS.start}-{SEEDS.stop - 1}), each as its mask, paired with the label's run of the "
          "same query and seed (± the 95 % interval, the query as the unit):\n")
    print("| region | corners per query | waypoint recall | success | difference from the label (points) |")
    print("|---|---|---|---|---|")
    rows = {"label": {"success": [], "corners": 0, "covered": 0}}
    rng = np.random.default_rng(args.seed)
    for prepared, start, goal, labels, planned, exact in queries:
        corners = prepared.corners
        cx, cy = corners[:, 0], corners[:, 1]
        cells = np.rint(labels.waypoints).astype(int)
        regions = {"label": labels.waypoint_mask.astype(bool)}
        for key, value in planned.items():
            region = np.zeros(prepared.planning.shape, bool)
            keep = np.nan_to_num(value, neginf=-1e9) > thresholds[(key, args.plan_size)] \
                if (key, args.plan_size) in thresholds else None
            region[cy[keep], cx[keep]] = True
            regions[key] = region
        if args.label_plus:
            outside = ~regions["label"][cy, cx]
            to_path = distance_to_path(corners.astype(float), labels.path)
            grazed = np.nonzero(outside & grazed_corners(corners, labels, start, goal))[0]
            beside = np.nonzero(outside & (to_path >= BESIDE[0]) & (to_path <= BESIDE[1]))[0]
            beside = rng.choice(beside, min(len(grazed), len(beside)), replace=False)
            for name, extra in (("label + the corners its path grazes", grazed),
                                (f"label + as many corners {BESIDE[0]:g}-{BESIDE[1]:g} cells from its path", beside)):
                region = regions["label"].copy()
                region[cy[extra], cx[extra]] = True
                regions[name] = region
        for key, region in regions.items():
            mask = region.astype(np.uint8)
            wins = sum(prepared.plan(start, goal, "convex-neural-rrt-star", s, profile="paper", mask=mask).success
                       for s in SEEDS)
            row = rows.setdefault(key, {"success": [], "corners": 0, "covered": 0})
            row["success"].append(wins / len(SEEDS))
            row["corners"] += int(region[cy, cx].sum())
            row["covered"] += int(region[cells[:, 1], cells[:, 0]].sum())
    total = sum(len(q[3].waypoints) for q in queries)
    for key, row in rows.items():
        diff = "-" if key == "label" else paired(row["success"], rows["label"]["success"])
        print(f"| {key} | {row['corners'] / n:.1f} | {row['covered'] / total:.3f} | "
              f"{100 * statistics.fmean(row['success']):.1f} % | {diff} |")


if __name__ == "__main__":
    main()
