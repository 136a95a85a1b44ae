"""How well each source of evidence ranks a city crop's convex corners, and how the paper
profile fares on regions of equal size: the share of LTA* waypoints among the top corners at
fixed region sizes, then the paper profile's success on some of those regions and on the
label with corners added. docs/decisions.md ("Ranking the corners") quotes what it prints.

    .venv/bin/python scripts/corner_ranking.py --seed 99101 --models fixtures/models/guidance.onnx \
        target/candidates/finer-stem/guidance.onnx target/candidates/octile-32/guidance.onnx \
        --label-plus --plan ... --out docs/results/city-region/ranking.md    (about 4 minutes)

Each result file's Regenerate line gives its whole command. The two candidates are made by
scripts/finer_stem.sh and scripts/octile_walk.sh. The queries are scripts/city_queries.py's
(held-out Boston and Paris crops). Every corner gets scores from:
- each network's waypoint probability p at the corner (onnxruntime on `Map.encode`, the input
  the predictor builds; the region the planners take is the corners at 0.5 or more);
- the corner's detour, d(start, c) + d(c, goal) - d(start, goal) in cells, under four
  metrics: 4-connected steps (the walk channel's), 8-connected steps with sqrt(2) diagonals
  (the octile walk's), 16-connected steps (adding the (1, 2) moves), and exact Euclidean
  shortest paths (LTA*, which the label itself comes from: a ceiling, not a predictor);
- products p * exp(-detour / lambda) of a network's probability and a grid detour.

A score's region of size K keeps the corners at or above one threshold for all queries, the
one that keeps K corners per query on average: a fixed rule, as the planners' 0.5 is. The
table prints the waypoint recall at each K, with a bootstrap interval over the queries. With
`--plan`, the paper profile plans (20 seeds) on the named scores' regions of `--plan-size`
corners per query, each paired with the label's runs. With `--label-plus` it also plans on the
label with the corners its path grazes added (scripts/waypoint_bends.py's definition), and
with as many corners 4-12 cells from the path and over 6 from its ends added instead, drawn
at random: the same number of corners, on the route or beside it; the two are also paired
with each other.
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
from city_region_probe import LABEL_RADIUS, distance_to_path, paired
from waypoint_bends import grazed_corners

SIZES = (55, 80, 110)  # corners per query: about the label's, 1.5 times it, twice it
LAMBDA = 2.0  # cells; set from a first run on numpy seed 98707 (ranking-tune.md), not the reported seed
SEEDS = range(20)
BESIDE = (4.0, 12.0)  # cells from the LTA* path: near the route, not grazed
BOOTSTRAP = 1000
GRAZED = "label + the corners its path grazes"
BESIDE_NAME = f"label + as many corners {BESIDE[0]:g}-{BESIDE[1]:g} cells from its path, away from its ends"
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


def recall_at(scored, size, waypoint_counts, rng):
    """The waypoint recall (of all LTA* waypoints, `waypoint_counts` per query; those that are
    not corners are never kept) of the regions that keep the corners scoring at least the
    threshold that keeps `size` corners per query on average, with a 95 % bootstrap interval
    over the queries, and that threshold."""
    scores = np.concatenate([s for s, _ in scored])
    order = np.sort(scores)[::-1]
    threshold = order[min(size * len(scored), len(order)) - 1]
    kept = np.array([int(w[s >= threshold].sum()) for s, w in scored])
    totals = np.asarray(waypoint_counts)
    draws = rng.integers(0, len(kept), (BOOTSTRAP, len(kept)))
    low, high = np.percentile(kept[draws].sum(axis=1) / totals[draws].sum(axis=1), [2.5, 97.5])
    return kept.sum() / totals.sum(), (low, high), threshold


def score_queries(args, sessions):
    """Per query: (prepared map, start, goal, labels, scores by name, exact detours, whether
    each corner is a waypoint)."""
    queries = []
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
        scores = {f"{name}: p": p for name, p in probability.items()}
        for metric, d in detour.items():
            # A smaller detour ranks higher; the first model's probability breaks ties, which
            # matters most for the 4-connected walk, whose staircases all tie at 0.
            scores[f"{metric} detour"] = -d + 1e-6 * probability[args.models[0]]
        for name, p in probability.items():
            for metric in METRICS[:3]:
                for lam in args.lam:
                    scores[f"{name}: p * exp(-{metric} detour / {lam:g})"] = p * np.exp(-detour[metric] / lam)
        # An unreachable corner (infinite detour) ranks last.
        scores = {k: np.nan_to_num(v, nan=-1e9, neginf=-1e9) for k, v in scores.items()}
        queries.append((prepared, start, goal, labels, scores, detour["exact"], is_waypoint))
        print(f"query {len(queries)}", file=sys.stderr)
    return queries


def plan_rows(args, queries, thresholds):
    """The paper profile's success on each region per query, with the region's corners, the
    waypoints it covers and its corners inside the label."""
    rows = {}
    rng = np.random.default_rng([args.seed, 1])  # not the query generator's stream
    for prepared, start, goal, labels, scores, exact, _ in queries:
        corners = prepared.corners
        cx, cy = corners[:, 0], corners[:, 1]
        cells = np.rint(labels.waypoints).astype(int)
        label = labels.waypoint_mask.astype(bool)
        regions = {"label": label}
        for key in args.plan:
            region = np.zeros(label.shape, bool)
            keep = scores[key] >= thresholds[key]
            region[cy[keep], cx[keep]] = True
            regions[key] = region
        if args.label_plus:
            points = corners.astype(float)
            ends = np.array([start, goal], float)
            away = np.min(np.linalg.norm(points[:, None] - ends[None], axis=2), axis=1) > LABEL_RADIUS
            outside = ~label[cy, cx]
            grazed = np.nonzero(outside & grazed_corners(corners, labels, start, goal))[0]
            to_path = distance_to_path(points, labels.path)
            beside = np.nonzero(outside & away & (to_path >= BESIDE[0]) & (to_path <= BESIDE[1]))[0]
            beside = rng.choice(beside, min(len(grazed), len(beside)), replace=False)
            for name, extra in ((GRAZED, grazed), (BESIDE_NAME, beside)):
                region = label.copy()
                region[cy[extra], cx[extra]] = True
                regions[name] = region
        for key, region in regions.items():
            mask = region.astype(np.uint8)
            wins = sum(prepared.plan(start, goal, "convex-neural-rrt-star", s, profile="paper", mask=mask).success
                       for s in SEEDS)
            row = rows.setdefault(key, {"success": [], "corners": 0, "covered": 0, "in_label": 0})
            row["success"].append(wins / len(SEEDS))
            row["corners"] += int(region[cy, cx].sum())
            row["in_label"] += int((region & label)[cy, cx].sum())
            row["covered"] += int(region[cells[:, 1], cells[:, 0]].sum())
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seed", type=int, required=True)
    ap.add_argument("--queries", type=int, default=100)
    ap.add_argument("--models", nargs="+", required=True)
    ap.add_argument("--plan", nargs="*", default=[], help="scores to plan on at --plan-size")
    ap.add_argument("--plan-size", type=int, default=SIZES[0])
    ap.add_argument("--label-plus", action="store_true",
                    help="also plan on the label plus the corners its path grazes, and plus as many beside it")
    ap.add_argument("--lambda", dest="lam", type=float, nargs="+", default=[LAMBDA],
                    help="detour scales (cells) of the products")
    ap.add_argument("--out", required=True, help="the markdown file to write")
    args = ap.parse_args()
    sessions = [ort.InferenceSession(m, providers=["CPUExecutionProvider"]) for m in args.models]
    queries = score_queries(args, sessions)
    names = list(queries[0][4])
    unknown = [key for key in args.plan if key not in names]
    if unknown:
        sys.exit(f"corner_ranking.py: no score named {unknown}; the scores are {names}")

    n = len(queries)
    waypoint_counts = [len(q[3].waypoints) for q in queries]
    corner_waypoints = sum(int(q[6].sum()) for q in queries)
    rng = np.random.default_rng([args.seed, 2])
    lines = ["# Ranking a city crop's corners: waypoint recall at fixed region sizes\n"]
    command = (f".venv/bin/python scripts/corner_ranking.py --seed {args.seed} --queries {n} "
               f"--models {' '.join(args.models)}"
               + (f" --plan {' '.join(repr(p) for p in args.plan)} --plan-size {args.plan_size}" if args.plan else "")
               + (" --label-plus" if args.label_plus else "")
               + f" --lambda {' '.join(f'{lam:g}' for lam in args.lam)} --out {args.out}")
    lines.append(f"Regenerate: `{command}` (the script's docstring says what it measures and which "
                 "scripts make the models).\n")
    lines.append(f"{n} queries on 224 x 224 crops of Boston_0_256 and Paris_0_256 (numpy seed {args.seed}), "
                 f"{sum(waypoint_counts)} LTA* waypoints, {corner_waypoints} of them convex corners; "
                 f"{statistics.fmean(len(q[0].corners) for q in queries):.0f} corners per crop. "
                 f"Detours in cells; products with lambda = {', '.join(f'{lam:g}' for lam in args.lam)} cells. "
                 "Ties of a detour are broken by the first model's probability. Recall ± a 95 % "
                 f"bootstrap interval over the queries ({BOOTSTRAP} resamples).\n")
    sizes = sorted(set(SIZES) | {args.plan_size})
    lines.append("| score | " + " | ".join(f"recall at {k} corners per query" for k in sizes) + " |")
    lines.append("|---|" + "---|" * len(sizes))
    thresholds = {}
    for key in names:
        scored = [(q[4][key], q[6]) for q in queries]
        cells = []
        for k in sizes:
            recall, (low, high), threshold = recall_at(scored, k, waypoint_counts, rng)
            cells.append(f"{recall:.3f} ({low:.3f}-{high:.3f})")
            if k == args.plan_size:
                thresholds[key] = threshold
        lines.append(f"| {key} | " + " | ".join(cells) + " |")

    if args.plan or args.label_plus:
        rows = plan_rows(args, queries, thresholds)
        lines.append(f"\nThe paper profile (seeds {SEEDS.start}-{SEEDS.stop - 1}) on each region as its "
                     "mask, paired with the label's run of the same query and seed (± the 95 % "
                     "interval, the query as the unit)"
                     + (f"; the scores' regions keep {args.plan_size} corners per query" if args.plan else "")
                     + ":\n")
        lines.append("| region | corners per query | of them in the label | waypoint recall | success | "
                     "difference from the label (points) |")
        lines.append("|---|---|---|---|---|---|")
        for key, row in rows.items():
            diff = "-" if key == "label" else paired(row["success"], rows["label"]["success"])
            lines.append(f"| {key} | {row['corners'] / n:.1f} | {row['in_label'] / n:.1f} | "
                         f"{row['covered'] / sum(waypoint_counts):.3f} | "
                         f"{100 * statistics.fmean(row['success']):.1f} % | {diff} |")
        if args.label_plus:
            lines.append(f"\nThe two added sets against each other, paired: {GRAZED} minus "
                         f"{BESIDE_NAME}: {paired(rows[GRAZED]['success'], rows[BESIDE_NAME]['success'])} points.")
    with open(args.out, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
