"""How narrow each walk's band is on city crops: for the 4-, 8- (octile) and 16-connected
walks, the convex corners whose detour is no more than the largest of the query's LTA*
waypoints', and the share of waypoints at zero detour. docs/decisions.md ("The octile walk
channel") quotes what it prints.

    .venv/bin/python scripts/walk_band_probe.py [QUERIES] > docs/results/octile-walk/band-probe.md
                                                        (default 30; about 5 minutes)

The queries of scripts/city_queries.py from seed 97001 (used nowhere else). The walks are searched here in Python,
independently of cnrrt's own: Dijkstra with float costs 1, sqrt(2) and sqrt(5), a move
allowed when every cell its segment between the cell centres touches is free (the supercover
rule of docs/conventions.md: both cells beside a diagonal, as cnrrt_grid::grid_octile_field
requires; the two cells a knight's move crosses).
"""
import heapq
import math
import sys

import numpy as np

from city_queries import city_crop_queries


def walk_costs(free, source, moves):
    """Least walk cost from `source` ((x, y)) to every cell over `moves` ((dx, dy) pairs)."""
    h, w = free.shape
    d = np.full((h, w), np.inf)
    d[source[1], source[0]] = 0.0
    queue = [(0.0, source[0], source[1])]
    while queue:
        k, x, y = heapq.heappop(queue)
        if k > d[y, x]:
            continue
        for dx, dy in moves:
            u, v = x + dx, y + dy
            if not (0 <= u < w and 0 <= v < h):
                continue
            if not all(free[y + b, x + a] for a, b in touched(dx, dy)):
                continue
            c = k + math.hypot(dx, dy)
            if c < d[v, u]:
                d[v, u] = c
                heapq.heappush(queue, (c, u, v))
    return d


def touched(dx, dy):
    """The cells (as offsets) the segment from a cell's centre to the centre `dx, dy` away
    touches, for |dx|, |dy| <= 2 and coprime: both ends, both side cells of a diagonal (it
    passes their shared corner), and for a knight's move the two cells of the middle column
    (or row), which it crosses at their shared edge's midpoint."""
    sx, sy = (dx > 0) - (dx < 0), (dy > 0) - (dy < 0)
    cells = [(0, 0), (dx, dy)]
    if abs(dx) == 1 and abs(dy) == 1:
        cells += [(dx, 0), (0, dy)]
    elif abs(dx) == 2:
        cells += [(sx, 0), (sx, dy)]
    elif abs(dy) == 2:
        cells += [(0, sy), (dx, sy)]
    return cells


STRAIGHT = [(1, 0), (-1, 0), (0, 1), (0, -1)]
OCTILE = STRAIGHT + [(1, 1), (1, -1), (-1, 1), (-1, -1)]
SIXTEEN = [(dx, dy) for dx in range(-2, 3) for dy in range(-2, 3)
           if (dx, dy) != (0, 0) and math.gcd(abs(dx), abs(dy)) == 1]
WALKS = [("4-connected", STRAIGHT), ("8-connected (octile)", OCTILE), ("16-connected", SIXTEEN)]


def main():
    queries = int(sys.argv[1]) if len(sys.argv) > 1 else 30
    rows = {name: [] for name, _ in WALKS}
    for m, s, g, labels in city_crop_queries(97001, queries):
        free = ~m.planning
        cx, cy = m.corners[:, 0], m.corners[:, 1]
        wp = np.rint(labels.waypoints).astype(int)
        for name, moves in WALKS:
            through = walk_costs(free, s, moves) + walk_costs(free, g, moves)
            detour = through - through[g[1], g[0]]
            detour[np.abs(detour) < 1e-6] = 0.0
            at_corners, at_waypoints = detour[cy, cx], detour[wp[:, 1], wp[:, 0]]
            rows[name].append((int((at_corners <= at_waypoints.max()).sum()), float(np.mean(at_waypoints == 0))))
    print("# How narrow each walk's band is on city crops\n")
    print(f"Regenerate: `.venv/bin/python scripts/walk_band_probe.py {queries}` (the script's docstring says what it measures).\n")
    print(f"{queries} queries on 224 x 224 crops of Boston_0_256 and Paris_0_256 (numpy seed 97001). Per query: the convex corners whose detour is no more than the largest of its LTA* waypoints', and the share of its waypoints at zero detour; the median and the mean over the queries.\n")
    print("| walk | corners within the detour that covers every waypoint (median) | share of a query's waypoints at zero detour (mean) |")
    print("|---|---|---|")
    for name, r in rows.items():
        r = np.array(r)
        print(f"| {name} | {np.median(r[:, 0]):.0f} | {r[:, 1].mean():.2f} |")


if __name__ == "__main__":
    main()
