"""How much the waypoint label moves when the query barely does: LTA* from the start and from a
neighbouring free cell of it, to the same goal. On maps with one clear shortest route the two
paths turn at the same corners; where many routes are almost as short, moving the start by one
cell can switch the route, and the label's discs move with it. A predictor that places a
region for one route then misses the other's waypoints, however good it is.

    .venv/bin/python scripts/label_stability.py --seed S [--queries 100]

For each set: the generated maps, test-split queries of the shipped dataset (`target/dataset`,
written by scripts/datasets.sh; planning grids, so margin 0 here), the first QUERIES of each
kind with at least one waypoint (that split holds medium, thin-walls and curved maps only, and
its city crops are left to the next set); the city crops, scripts/city_queries.py's queries of
Boston and Paris from numpy seed S. Per query the start moves to one of its 8 neighbours
(seeded by S; free, LTA* reaches the goal from it). Printed per set: the share of the original
path's waypoints within the label's radius (6) of a waypoint of the moved query's path (one
way: waypoints only the moved path has are not counted), the share of queries whose every
waypoint is, and the length change (the one-cell move included).
"""
import argparse
import json
import statistics

import numpy as np
import cnrrt

from city_queries import city_crop_queries
from city_region_probe import LABEL_RADIUS

NEIGHBOURS = [(dx, dy) for dx in (-1, 0, 1) for dy in (-1, 0, 1) if (dx, dy) != (0, 0)]


def family_queries(root, per_kind):
    """(kind, map, start, goal, labels) for the first `per_kind` test-split samples of each
    kind in the dataset at `root` that LTA* joins with a waypoint."""
    index = json.loads(open(f"{root}/index.json").read())
    maps = np.load(f"{root}/maps.npy", mmap_mode="r")
    samples = np.load(f"{root}/samples.npy")
    test = set(index["splits"]["test"])
    kinds = [m.get("family") or m.get("density") for m in index["map_list"]]
    taken = {}
    for m, sx, sy, gx, gy in samples:
        kind = kinds[m]
        if int(m) not in test or kind == "city-crop" or taken.get(kind, 0) >= per_kind:
            continue
        prepared = cnrrt.Map(np.array(maps[m]).astype(bool), 0.0)
        labels = prepared.lta_star((int(sx), int(sy)), (int(gx), int(gy)))
        if labels.success and len(labels.waypoints):
            taken[kind] = taken.get(kind, 0) + 1
            yield kind, prepared, (int(sx), int(sy)), (int(gx), int(gy)), labels


def moved_start(prepared, start, goal, rng):
    """LTA*'s labels from a random free neighbour of `start` that reaches `goal`, or None."""
    for k in rng.permutation(len(NEIGHBOURS)):
        dx, dy = NEIGHBOURS[k]
        x, y = start[0] + dx, start[1] + dy
        if 0 <= x < prepared.width and 0 <= y < prepared.height and not prepared.planning[y, x]:
            labels = prepared.lta_star((x, y), goal)
            if labels.success:
                return labels
    return None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seed", type=int, required=True)
    ap.add_argument("--queries", type=int, default=100)
    ap.add_argument("--data", default="target/dataset")
    args = ap.parse_args()
    rng = np.random.default_rng(args.seed)
    sets = {}

    def record(kind, prepared, start, goal, labels):
        moved = moved_start(prepared, start, goal, rng)
        if moved is None:
            return
        row = sets.setdefault(kind, {"waypoints": 0, "kept": 0, "whole": 0, "queries": 0, "length": []})
        ours = np.asarray(labels.waypoints, float)
        theirs = np.asarray(moved.waypoints, float).reshape(-1, 2)
        near = (np.min(np.linalg.norm(ours[:, None] - theirs[None], axis=2), axis=1) <= LABEL_RADIUS
                if len(theirs) else np.zeros(len(ours), bool))
        row["waypoints"] += len(ours)
        row["kept"] += int(near.sum())
        row["whole"] += bool(near.all())
        row["queries"] += 1
        row["length"].append(abs(moved.length - labels.length) / labels.length)

    for query in family_queries(args.data, args.queries):
        record(*query)
    for prepared, start, goal, labels in city_crop_queries(args.seed, args.queries):
        record("city-crop (Boston, Paris)", prepared, start, goal, labels)
    print(f"The start moved to a random free neighbour (numpy seed {args.seed}); generated families: "
          f"test-split queries of `{args.data}`; city crops: scripts/city_queries.py's from seed {args.seed}.\n")
    print(f"| set | queries | waypoints | waypoints within {LABEL_RADIUS} cells of the moved query's | "
          "queries with every waypoint kept | median length change |")
    print("|---|---|---|---|---|---|")
    for kind, row in sets.items():
        print(f"| {kind} | {row['queries']} | {row['waypoints']} | {row['kept'] / row['waypoints']:.3f} | "
              f"{row['whole'] / row['queries']:.2f} | {100 * statistics.median(row['length']):.2f} % |")


if __name__ == "__main__":
    main()
