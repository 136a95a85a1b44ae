"""Procedural street maps: building footprints along street grids at any angle.

A lever against the city gap (docs/decisions.md, "Procedural street maps"): a network that
has seen only Berlin does not carry over to Boston and Paris, so scripts/street_trial.sh
mixes the training city crops with crops of maps drawn here, each district of which has its
own street angle, block size, street width and building style. The maps are written as
Moving AI `.map` files, so `cnrrt dataset --families ... --cities` crops them as it crops
Berlin.

    python scripts/street_maps.py --out target/street-maps --maps 3 --size 1024 --seed 77001

Each map is a patchwork of districts (the Voronoi cells of 8–14 random points). A district
lays a grid of blocks at a random angle, on a pitch of 16–44 cells along the street and
12–36 across, the street 4–10 cells wide (so a block is at least 8 by 6 cells). A block is
one of: a solid block cut into 1–4 buildings by 1–3-cell gaps (some with an L-shaped notch),
a courtyard block, up to 4 detached buildings, or empty (a square or a park). The sizes are
those of a 256-cell Moving AI city, where a street is a few cells wide. Deterministic for a
given NumPy: numpy's PCG64 from the seed, the same on any machine (the trial's maps were
drawn with NumPy 2.4.6, training/requirements.lock; NumPy does not promise the same
streams or float rounding across versions).
"""

import argparse
import os
import sys

import numpy as np


def district_layout(rng, size):
    """The district of every cell (the nearest of 8–14 random centres), the number of
    districts, and every cell centre's x and y."""
    count = int(rng.integers(8, 15))
    centres = rng.uniform(0, size, (count, 2))
    ys, xs = np.mgrid[0:size, 0:size].astype(np.float32) + 0.5
    best = np.full((size, size), np.inf, dtype=np.float32)
    district = np.zeros((size, size), dtype=np.int32)
    for k, (cx, cy) in enumerate(centres):
        d = (xs - cx) ** 2 + (ys - cy) ** 2
        closer = d < best
        best[closer] = d[closer]
        district[closer] = k
    return district, count, xs, ys


def draw_map(seed, size):
    """One street map, `size` cells a side: True where a building stands."""
    rng = np.random.default_rng(seed)
    district, count, xs, ys = district_layout(rng, size)
    occupied = np.zeros((size, size), dtype=bool)
    for k in range(count):
        cells = district == k
        angle = rng.uniform(0, np.pi)
        pitch_u = rng.uniform(16, 44)  # along the street
        pitch_v = rng.uniform(12, 36)  # across it
        # Blocks keep at least 6 cells across and 8 along once the street is taken off.
        street = rng.uniform(4, min(10, pitch_v - 6, pitch_u - 8))
        ox, oy = rng.uniform(0, pitch_u), rng.uniform(0, pitch_v)
        x, y = xs[cells], ys[cells]
        u = x * np.cos(angle) + y * np.sin(angle) + ox
        v = -x * np.sin(angle) + y * np.cos(angle) + oy
        iu, iv = np.floor(u / pitch_u).astype(np.int64), np.floor(v / pitch_v).astype(np.int64)
        # Position inside the block, the street taken off both sides.
        bu = u - iu * pitch_u - street / 2
        bv = v - iv * pitch_v - street / 2
        lu, lv = pitch_u - street, pitch_v - street
        # Per-block parameters, drawn for the district's whole range of block indices.
        iu0, iv0 = iu.min(), iv.min()
        shape = (iu.max() - iu0 + 1, iv.max() - iv0 + 1)
        pu, pv = iu - iu0, iv - iv0
        style = rng.choice(4, size=shape, p=[0.4, 0.15, 0.3, 0.15])[pu, pv]
        inside = (bu >= 0) & (bu < lu) & (bv >= 0) & (bv < lv)
        # Style 0: a solid block cut across into buildings by narrow gaps, some notched.
        # Evenly spaced cuts, jittered, and few enough to leave each building about 7 cells
        # along.
        cuts = np.minimum(rng.integers(0, 4, size=shape)[pu, pv], max(int(lu // 7) - 1, 0))
        jitter = rng.uniform(-0.15, 0.15, size=shape + (3,))[pu, pv]
        gap = rng.uniform(1, 3, size=shape)[pu, pv]
        solid = inside.copy()
        for j in range(3):
            at = (j + 1 + jitter[:, j]) / (cuts + 1) * lu
            solid &= ~((j < cuts) & (np.abs(bu - at) < gap / 2))
        notch_u = rng.uniform(0.3, 0.6, size=shape)[pu, pv] * lu
        notch_v = rng.uniform(0.3, 0.6, size=shape)[pu, pv] * lv
        notched = rng.uniform(size=shape)[pu, pv] < 0.3
        solid &= ~(notched & (bu > lu - notch_u) & (bv > lv - notch_v))
        # Style 1: a courtyard block.
        wall = rng.uniform(4, 8, size=shape)[pu, pv]
        court = inside & ~((bu > wall) & (bu < lu - wall) & (bv > wall) & (bv < lv - wall))
        # Style 2: detached buildings, one per quarter of the block, each a random box in it.
        qu, qv = (bu >= lu / 2).astype(np.int64), (bv >= lv / 2).astype(np.int64)
        boxes = rng.uniform(0, 1, size=shape + (2, 2, 4))[pu, pv, qu, qv]
        present = rng.uniform(size=shape + (2, 2))[pu, pv, qu, qv] < 0.8
        su, sv = bu - qu * lu / 2, bv - qv * lv / 2
        hu, hv = lu / 2, lv / 2
        u0, u1 = boxes[:, 0] * 0.25 * hu, hu - boxes[:, 1] * 0.25 * hu
        v0, v1 = boxes[:, 2] * 0.25 * hv, hv - boxes[:, 3] * 0.25 * hv
        detached = inside & present & (su >= u0) & (su < u1) & (sv >= v0) & (sv < v1)
        occupied[cells] = np.select([style == 0, style == 1, style == 2], [solid, court, detached], False)
    return occupied


def write_map(path, occupied):
    """Writes `occupied` as a Moving AI `.map` file (`@` occupied, `.` free)."""
    h, w = occupied.shape
    rows = np.where(occupied, "@", ".")
    with open(path, "w") as f:
        f.write(f"type octile\nheight {h}\nwidth {w}\nmap\n")
        f.write("\n".join("".join(r) for r in rows))
        f.write("\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True, help="folder the .map files are written to")
    ap.add_argument("--maps", type=int, default=3, help="how many maps (at least 1)")
    ap.add_argument("--size", type=int, default=1024, help="cells a side (at least 224)")
    ap.add_argument("--seed", type=int, required=True, help="map k uses seed + k")
    args = ap.parse_args()
    if args.maps < 1 or args.size < 224:
        sys.exit(f"street_maps.py: --maps {args.maps} --size {args.size}; expected at least 1 and 224")
    os.makedirs(args.out, exist_ok=True)
    for k in range(args.maps):
        occupied = draw_map(args.seed + k, args.size)
        path = os.path.join(args.out, f"streets_{args.seed + k}_{args.size}.map")
        write_map(path, occupied)
        print(f"{path}: {occupied.mean():.3f} occupied", file=sys.stderr)


if __name__ == "__main__":
    main()
