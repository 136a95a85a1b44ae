#!/usr/bin/env python3
"""The scale of the street maps' 224 x 224 crops (docs/decisions.md, "City crops at three
scales"): for each Moving AI map of fixtures/movingai, over 20 crops at seeded offsets, the
occupied share, the convex cells per crop (the 3 x 3 rule of cnrrt-corners on the raw grid:
a free cell with exactly one occupied cell among its 8 neighbours, outside the crop counting
as occupied) and the median length of a free run along a row (a run ends at an obstacle
or at the crop's edge).

    python3 scripts/city_scales.py [MAP ...]   # standard library only, a few seconds a map

Any MAP given (a `.map` file, e.g. one of scripts/street_maps.py's) gets a row after the
Moving AI maps'.
"""

import random
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CROP = 224
CROPS = 20
MAPS = ["Berlin_0_1024", "Berlin_0_512", "Berlin_0_256", "Boston_0_256", "Paris_0_256"]


def load(path):
    """Rows of booleans, True = blocked (Moving AI: '.' and 'G' are passable)."""
    lines = path.read_text().splitlines()
    rows = lines[lines.index("map") + 1 :]
    return [[ch not in ".G" for ch in row] for row in rows if row]


def crop_stats(grid, seed=1):
    rng = random.Random(seed)
    h, w = len(grid), len(grid[0])
    occupied = corners = 0
    runs = []
    for _ in range(CROPS):
        r0, c0 = rng.randrange(h - CROP + 1), rng.randrange(w - CROP + 1)
        sub = [row[c0 : c0 + CROP] for row in grid[r0 : r0 + CROP]]
        blocked = lambda r, c: not (0 <= r < CROP and 0 <= c < CROP) or sub[r][c]
        for r in range(CROP):
            run = 0
            for c in range(CROP):
                if sub[r][c]:
                    occupied += 1
                    if run:
                        runs.append(run)
                    run = 0
                    continue
                run += 1
                around = sum(blocked(r + dr, c + dc) for dr in (-1, 0, 1) for dc in (-1, 0, 1) if dr or dc)
                corners += around == 1
            if run:  # a run that reaches the crop's edge counts too
                runs.append(run)
    runs.sort()
    return occupied / (CROPS * CROP * CROP), corners / CROPS, runs[len(runs) // 2]


def main():
    print(f"{CROPS} crops of {CROP} x {CROP} per map, offsets from random.Random(1)")
    print("| map | occupied share | convex cells per crop | median free run (cells) |")
    print("|---|---|---|---|")
    paths = [(name, ROOT / "fixtures/movingai" / f"{name}.map") for name in MAPS]
    paths += [(Path(arg).stem, Path(arg)) for arg in sys.argv[1:]]
    for name, path in paths:
        occ, corners, run = crop_stats(load(path))
        print(f"| {name} | {occ:.3f} | {corners:.0f} | {run} |")


if __name__ == "__main__":
    main()
