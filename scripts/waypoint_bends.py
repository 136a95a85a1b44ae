"""How sharply the exact shortest path turns at its waypoints, per set of maps, and how many
convex corners it passes close by without turning at them. docs/decisions.md ("What the
waypoint channel would have to see") quotes what it prints.

    .venv/bin/python scripts/waypoint_bends.py > docs/results/city-region/bends.md
                                                        (about 1 minute)

The sets: the committed fixtures (three densities, fixtures/maps) and evaluation families
(fixtures/families), and the 100 held-out city crops of scripts/city_region_probe.py (numpy
seed 98101). For every LTA* waypoint, its bend is the angle between the path's direction into
it and out of it (0 = straight on). A corner the path grazes is a convex corner that is not a
waypoint and lies within GRAZE cells of the path, away from the start, the goal and every
waypoint (farther than the label's radius from each): seen locally, a corner like it and a
waypoint of small bend look alike. The last columns say how much of the shipped model's
region falls on those: its waypoint recall split by bend, and its corners that are grazed.
Also counted: the queries LTA* answered by its grid fallback (whose waypoints are vertices of
a tautened grid path, not corners), and the median length of the path's segments, the legs
from the start and to the goal included.
"""
import json
import math
import statistics

import numpy as np
import cnrrt

from city_queries import city_crop_queries
from city_region_probe import LABEL_RADIUS, distance_to_path

CITY_SEED = 98101
CITY_QUERIES = 100
SHALLOW = 10.0  # degrees: a bend below this is a shallow one
GRAZE = 2.0  # cells


def committed_queries(folder, key):
    """(set name, prepared map, start, goal, LTA* labels) for each scenario of a committed
    folder."""
    with open(f"{folder}/scenarios.json") as f:
        for s in json.load(f):
            prepared = cnrrt.Map(cnrrt.load_map(f"{folder}/{s['map']}"), s["margin"])
            start, goal = tuple(map(int, s["start"])), tuple(map(int, s["goal"]))
            yield s[key], prepared, start, goal, prepared.lta_star(start, goal)


def all_queries():
    yield from committed_queries("fixtures/maps", "density")
    for family in ("thin-walls", "maze", "curved", "rooms", "city-crop"):
        yield from committed_queries(f"fixtures/families/{family}", "family")
    for prepared, start, goal, labels in city_crop_queries(CITY_SEED, CITY_QUERIES):
        yield f"city crops, held out (seed {CITY_SEED})", prepared, start, goal, labels


def bends(path):
    """The turning angle (degrees) at each interior vertex of the polyline `path` (a taut
    path has no zero-length segment)."""
    out = []
    for a, b, c in zip(path[:-2], path[1:-1], path[2:]):
        u, v = b - a, c - b
        lengths = np.linalg.norm(u) * np.linalg.norm(v)
        assert lengths > 0, "a repeated path vertex"
        cos = float(u @ v) / lengths
        out.append(math.degrees(math.acos(max(-1.0, min(1.0, cos)))))
    return out


def grazed_corners(corners, labels, start, goal):
    """For each convex corner (x, y), whether the path of `labels` grazes it: within GRAZE
    cells of the path and more than the label's radius from the start, the goal and every
    waypoint."""
    anchors = np.vstack([labels.waypoints.reshape(-1, 2), [start, goal]]).astype(float)
    points = corners.astype(float)
    away = np.min(np.linalg.norm(points[:, None] - anchors[None], axis=2), axis=1) > LABEL_RADIUS
    return away & (distance_to_path(points, labels.path) <= GRAZE)


def main():
    model = cnrrt.Model()
    sets = {}
    for name, prepared, start, goal, labels in all_queries():
        assert labels.success, "every committed problem and every drawn query is solvable"
        row = sets.setdefault(name, {"queries": 0, "bends": [], "segments": [], "fallbacks": 0,
                                     "grazed": 0, "label_corners": 0,
                                     "covered": {True: [0, 0], False: [0, 0]},
                                     "region_corners": 0, "region_grazed": 0})
        row["queries"] += 1
        # A grid fallback's waypoints are vertices of a tautened grid path, not corners.
        row["fallbacks"] += int(labels.grid_fallback)
        row["segments"] += list(np.linalg.norm(np.diff(labels.path, axis=0), axis=1))
        region = prepared.plan(start, goal, "convex-neural-rrt-star", 0, profile="paper", model=model).region
        label = labels.waypoint_mask.astype(bool)
        corners = prepared.corners
        cx, cy = corners[:, 0], corners[:, 1]
        row["label_corners"] += int(label[cy, cx].sum())
        row["region_corners"] += int(region[cy, cx].sum())
        turn = bends(labels.path)
        row["bends"] += turn
        for (x, y), bend in zip(np.rint(labels.waypoints).astype(int), turn):
            counts = row["covered"][bend < SHALLOW]
            counts[0] += int(region[y, x])
            counts[1] += 1
        grazed = grazed_corners(corners, labels, start, goal)
        row["grazed"] += int(grazed.sum())
        row["region_grazed"] += int((grazed & region[cy, cx]).sum())

    print("# How the exact path turns at its waypoints, and the corners it grazes\n")
    print("Regenerate: `.venv/bin/python scripts/waypoint_bends.py > docs/results/city-region/bends.md` "
          "(the script's docstring says what it measures).\n")
    print(f"LTA* on every committed fixture and family problem, and on {CITY_QUERIES} held-out crops of "
          f"Boston_0_256 and Paris_0_256 (numpy seed {CITY_SEED}, the queries of "
          "`scripts/city_region_probe.py`). A bend is the angle between the path's direction into a "
          f"waypoint and out of it; shallow means under {SHALLOW:g}°. A grazed corner is a convex "
          f"corner within {GRAZE:g} cells of the path and more than {LABEL_RADIUS} cells from the start, "
          "the goal and every waypoint. The model is the shipped one, at its operating point.\n")
    print("| set | queries | grid fallbacks | waypoints per query | median segment (cells) | "
          "median bend (°) | shallow bends | grazed corners per query | label's corners per query | "
          "model recall, shallow / other bends | model's corners per query | of them grazed |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for name, row in sets.items():
        q, b = row["queries"], row["bends"]
        shallow = sum(x < SHALLOW for x in b)
        rec = {k: (f"{c / n:.3f}" if n else "-") for k, (c, n) in row["covered"].items()}
        print(f"| {name} | {q} | {row['fallbacks']} | {len(b) / q:.1f} | {statistics.median(row['segments']):.1f} | "
              f"{statistics.median(b):.1f} | "
              f"{100 * shallow / len(b):.0f} % | {row['grazed'] / q:.1f} | {row['label_corners'] / q:.1f} | "
              f"{rec[True]} / {rec[False]} | {row['region_corners'] / q:.1f} | "
              f"{row['region_grazed'] / q:.1f} |")


if __name__ == "__main__":
    main()
