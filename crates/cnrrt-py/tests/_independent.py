"""Independent re-implementations, in NumPy and plain Python, of the rules of
docs/conventions.md and docs/dataset.md, written from the documents and not from the Rust code.
The tests check the package against them, so a result is verified by code that shares nothing
with the code that produced it.

Nothing here imports `cnrrt`.
"""

from __future__ import annotations

import heapq
import math
import struct
import zlib
from fractions import Fraction
from pathlib import Path
from typing import Iterable, List, Optional, Sequence, Set, Tuple

import numpy as np

Cell = Tuple[int, int]  # (row, col)
XY = Tuple[float, float]  # (x = col, y = row)

# docs/dataset.md: start/goal discs, waypoint discs and the path band, radii in cells.
ENDPOINT_RADIUS = 3.0
WAYPOINT_RADIUS = 6.0
PATH_RADIUS = 3.0

# ---------------------------------------------------------------------------------------------
# Map files (docs/conventions.md "File formats")
# ---------------------------------------------------------------------------------------------


def decode_png_grey8(path: Path) -> np.ndarray:
    """The pixels of an 8-bit greyscale, non-interlaced PNG (the form the project writes its
    maps in) as a (height, width) uint8 array. Raises ValueError for any other PNG."""
    data = Path(path).read_bytes()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG")
    pos, idat, header = 8, [], None
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos : pos + 4])
        kind = data[pos + 4 : pos + 8]
        body = data[pos + 8 : pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
    if header is None:
        raise ValueError(f"{path}: no IHDR")
    width, height, depth, colour, _, _, interlace = header
    if (depth, colour, interlace) != (8, 0, 0):
        raise ValueError(f"{path}: not 8-bit grey non-interlaced ({depth}, {colour}, {interlace})")
    raw = zlib.decompress(b"".join(idat))
    out = np.zeros((height, width), dtype=np.uint8)
    prev = bytearray(width)
    stride = width + 1
    for r in range(height):
        kind = raw[r * stride]
        line = bytearray(raw[r * stride + 1 : (r + 1) * stride])
        for i in range(width):
            left = line[i - 1] if i > 0 else 0
            up = prev[i]
            up_left = prev[i - 1] if i > 0 else 0
            if kind == 0:
                pred = 0
            elif kind == 1:
                pred = left
            elif kind == 2:
                pred = up
            elif kind == 3:
                pred = (left + up) // 2
            elif kind == 4:
                p = left + up - up_left
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - up_left)
                pred = left if pa <= pb and pa <= pc else (up if pb <= pc else up_left)
            else:
                raise ValueError(f"{path}: filter {kind}")
            line[i] = (line[i] + pred) & 0xFF
        out[r] = np.frombuffer(bytes(line), dtype=np.uint8)
        prev = line
    return out


def occupancy_of_grey(grey: np.ndarray) -> np.ndarray:
    """Image rule: a pixel darker than middle grey (< 128) is occupied."""
    return np.asarray(grey) < 128


def parse_movingai(text: str) -> np.ndarray:
    """Moving AI `.map`: header `type`, `height H`, `width W`, `map`, then H rows of W
    characters; `.` and `G` free, `@ O T S W` occupied."""
    lines = text.splitlines()
    header = {}
    i = 0
    while i < len(lines) and lines[i].strip() != "map":
        key, _, value = lines[i].partition(" ")
        header[key] = value.strip()
        i += 1
    height, width = int(header["height"]), int(header["width"])
    rows = lines[i + 1 : i + 1 + height]
    assert len(rows) == height and all(len(r) == width for r in rows)
    occupied = {"@", "O", "T", "S", "W"}
    free = {".", "G"}
    grid = np.zeros((height, width), dtype=bool)
    for r, row in enumerate(rows):
        for c, ch in enumerate(row):
            assert ch in occupied or ch in free, (r, c, ch)
            grid[r, c] = ch in occupied
    return grid


def write_pgm(path: Path, grey: np.ndarray) -> Path:
    """A binary (P5) 8-bit PGM of `grey`."""
    grey = np.ascontiguousarray(grey, dtype=np.uint8)
    h, w = grey.shape
    Path(path).write_bytes(b"P5\n%d %d\n255\n" % (w, h) + grey.tobytes())
    return Path(path)


def grey_of_occupancy(occupied: np.ndarray) -> np.ndarray:
    """The project's written form: occupied 0, free 255."""
    return np.where(np.asarray(occupied, dtype=bool), 0, 255).astype(np.uint8)


def write_movingai(path: Path, occupied: np.ndarray) -> Path:
    occupied = np.asarray(occupied, dtype=bool)
    h, w = occupied.shape
    rows = ["".join("@" if v else "." for v in row) for row in occupied]
    Path(path).write_text(f"type octile\nheight {h}\nwidth {w}\nmap\n" + "\n".join(rows) + "\n")
    return Path(path)


def write_ros_yaml(path: Path, image_name: str, free_thresh=0.196, occupied_thresh=0.65) -> Path:
    Path(path).write_text(
        f"image: {image_name}\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\n"
        f"occupied_thresh: {occupied_thresh}\nfree_thresh: {free_thresh}\nnegate: 0\n"
    )
    return Path(path)


def ros_trinary_occupancy(grey: np.ndarray, free_thresh=0.196) -> np.ndarray:
    """ROS map_server trinary mode as the conventions state it: occupancy (255 - p) / 255, a
    cell is free only when that is below free_thresh; unknown cells are occupied."""
    occ = (255.0 - np.asarray(grey, dtype=np.float64)) / 255.0
    return ~(occ < free_thresh)


# ---------------------------------------------------------------------------------------------
# Inflation and convex corners (docs/conventions.md "Inflation", "Convex corners")
# ---------------------------------------------------------------------------------------------


def inflate(raw: np.ndarray, margin: float) -> np.ndarray:
    """A cell is occupied when the distance from its centre to the centre of some
    raw-occupied cell is at most `margin`. Only cells of the map inflate."""
    raw = np.asarray(raw, dtype=bool)
    h, w = raw.shape
    out = raw.copy()
    reach = int(math.floor(margin))
    for dr in range(-reach, reach + 1):
        for dc in range(-reach, reach + 1):
            if dr * dr + dc * dc > margin * margin or (dr == 0 and dc == 0):
                continue
            # out[r, c] |= raw[r + dr, c + dc] where that cell exists.
            r0, r1 = max(0, -dr), min(h, h - dr)
            c0, c1 = max(0, -dc), min(w, w - dc)
            if r0 < r1 and c0 < c1:
                out[r0:r1, c0:c1] |= raw[r0 + dr : r1 + dr, c0 + dc : c1 + dc]
    return out


def convex_corners(planning: np.ndarray) -> np.ndarray:
    """The 3x3 rule: a cell is a convex corner when it is free and exactly one of its 8
    neighbours is occupied; neighbours outside the map count as occupied. Returns (K, 2)
    int64 rows of (x = col, y = row) in row-major order."""
    planning = np.asarray(planning, dtype=bool)
    padded = np.pad(planning, 1, constant_values=True).astype(np.int32)
    h, w = planning.shape
    count = np.zeros((h, w), dtype=np.int32)
    for dr in (-1, 0, 1):
        for dc in (-1, 0, 1):
            if dr or dc:
                count += padded[1 + dr : 1 + dr + h, 1 + dc : 1 + dc + w]
    rows, cols = np.nonzero(~planning & (count == 1))  # np.nonzero is row-major
    return np.stack([cols, rows], axis=1).astype(np.int64)


# ---------------------------------------------------------------------------------------------
# The validity rule (docs/conventions.md "The validity rule")
# ---------------------------------------------------------------------------------------------


def cell_of(p: XY) -> Cell:
    """The cell containing p: cells are half-open [c - 0.5, c + 0.5) x [r - 0.5, r + 0.5)."""
    return (math.floor(p[1] + 0.5), math.floor(p[0] + 0.5))


def point_valid(planning: np.ndarray, p: XY) -> bool:
    x, y = float(p[0]), float(p[1])
    if not (math.isfinite(x) and math.isfinite(y)):
        return False
    h, w = planning.shape
    if not (-0.5 <= x < w - 0.5 and -0.5 <= y < h - 0.5):
        return False
    r, c = cell_of((x, y))
    return not planning[r, c]


def _ceil(f: Fraction) -> int:
    return -((-f.numerator) // f.denominator)


def _floor(f: Fraction) -> int:
    return f.numerator // f.denominator


def supercover(a: XY, b: XY) -> Set[Cell]:
    """Every cell whose closed square the closed segment a-b touches, decided exactly (the
    floats are converted to fractions without rounding). Cells may lie outside the map."""
    ax, ay, bx, by = (Fraction(float(v)) for v in (a[0], a[1], b[0], b[1]))
    half = Fraction(1, 2)
    cells: Set[Cell] = set()
    xmin, xmax = min(ax, bx), max(ax, bx)
    for c in range(_ceil(xmin - half), _floor(xmax + half) + 1):
        x0, x1 = max(xmin, c - half), min(xmax, c + half)
        if ax == bx:
            ys = (ay, by)
        else:
            t0, t1 = (x0 - ax) / (bx - ax), (x1 - ax) / (bx - ax)
            ys = (ay + t0 * (by - ay), ay + t1 * (by - ay))
        ylo, yhi = min(ys), max(ys)
        for r in range(_ceil(ylo - half), _floor(yhi + half) + 1):
            cells.add((r, c))
    return cells


def dense_cells(a: XY, b: XY, per_cell: int = 16) -> Set[Cell]:
    """Cells met by dense samples of the segment (closed squares: a sample on a cell edge
    counts for both cells). A subset of `supercover`; it can miss a cell only grazed."""
    a_, b_ = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    n = int(math.ceil(float(np.linalg.norm(b_ - a_)) * per_cell)) + 2
    t = np.linspace(0.0, 1.0, n)[:, None]
    pts = a_[None, :] * (1.0 - t) + b_[None, :] * t
    cells: Set[Cell] = set()
    for axis_x in (False, True):
        for axis_y in (False, True):
            xs = np.floor(pts[:, 0] + 0.5).astype(np.int64)
            ys = np.floor(pts[:, 1] + 0.5).astype(np.int64)
            on_x = (pts[:, 0] + 0.5) == xs  # exactly on the left edge of cell xs
            on_y = (pts[:, 1] + 0.5) == ys
            sel = np.ones(len(pts), dtype=bool)
            if axis_x:
                sel &= on_x
                xs = xs - 1
            if axis_y:
                sel &= on_y
                ys = ys - 1
            cells.update(zip(ys[sel].tolist(), xs[sel].tolist()))
    return cells


def cells_free(planning: np.ndarray, cells: Iterable[Cell]) -> bool:
    h, w = planning.shape
    for r, c in cells:
        if not (0 <= r < h and 0 <= c < w) or planning[r, c]:
            return False
    return True


def segment_valid(planning: np.ndarray, a: XY, b: XY) -> bool:
    return point_valid(planning, a) and point_valid(planning, b) and cells_free(planning, supercover(a, b))


def check_path(planning: np.ndarray, path: np.ndarray, start: XY, goal: XY) -> Optional[str]:
    """None when `path` is valid under the rule (first point the start and last the goal
    exactly, every segment valid both by dense sampling and by the exact supercover), else
    what is wrong."""
    path = np.asarray(path, dtype=np.float64)
    if path.ndim != 2 or path.shape[1] != 2 or len(path) == 0:
        return f"path has shape {path.shape}"
    if tuple(path[0].tolist()) != (float(start[0]), float(start[1])):
        return f"first point {tuple(path[0].tolist())} is not the start {tuple(start)}"
    if tuple(path[-1].tolist()) != (float(goal[0]), float(goal[1])):
        return f"last point {tuple(path[-1].tolist())} is not the goal {tuple(goal)}"
    for i, p in enumerate(path.tolist()):
        if not point_valid(planning, (p[0], p[1])):
            return f"point {i} {tuple(p)} is not valid"
    for i in range(len(path) - 1):
        a = (float(path[i][0]), float(path[i][1]))
        b = (float(path[i + 1][0]), float(path[i + 1][1]))
        dense = dense_cells(a, b)
        if not cells_free(planning, dense):
            return f"segment {i} {a} -> {b} meets an occupied cell (dense sampling)"
        exact = supercover(a, b)
        if not dense <= exact:
            return f"segment {i}: the samples met cells outside the supercover (checker bug)"
        if not cells_free(planning, exact):
            return f"segment {i} {a} -> {b} touches an occupied cell (exact supercover)"
    return None


def path_length(path: np.ndarray) -> float:
    """Sum of the Euclidean segment lengths; 0 for fewer than two points."""
    path = np.asarray(path, dtype=np.float64)
    if len(path) < 2:
        return 0.0
    return float(np.sum(np.linalg.norm(np.diff(path, axis=0), axis=1)))


def path_smoothness(path: np.ndarray) -> float:
    """Sum of |heading changes| wrapped into (-pi, pi], zero-length segments removed."""
    path = np.asarray(path, dtype=np.float64)
    d = np.diff(path, axis=0)
    d = d[np.any(d != 0.0, axis=1)]
    if len(d) < 2:
        return 0.0
    theta = np.arctan2(d[:, 1], d[:, 0])
    turn = np.diff(theta)
    turn = (turn + np.pi) % (2 * np.pi) - np.pi
    turn[turn == -np.pi] = np.pi
    return float(np.sum(np.abs(turn)))


def connected(planning: np.ndarray, a: Cell, b: Cell) -> bool:
    """Two free cells are joined by a valid path exactly when they are 4-connected."""
    planning = np.asarray(planning, dtype=bool)
    if planning[a] or planning[b]:
        return False
    h, w = planning.shape
    seen = np.zeros_like(planning)
    stack = [a]
    seen[a] = True
    while stack:
        r, c = stack.pop()
        if (r, c) == b:
            return True
        for rr, cc in ((r - 1, c), (r + 1, c), (r, c - 1), (r, c + 1)):
            if 0 <= rr < h and 0 <= cc < w and not seen[rr, cc] and not planning[rr, cc]:
                seen[rr, cc] = True
                stack.append((rr, cc))
    return False


def corner_path_optimum(planning: np.ndarray, start: XY, goal: XY) -> float:
    """The shortest path from start to goal whose intermediate points are convex corners of
    `planning`, every segment valid (Dijkstra over the full visibility graph, exact segment
    checks). For small maps only: O(K^2) segment checks. `inf` when there is none."""
    corners = [(float(x), float(y)) for x, y in convex_corners(planning)]
    nodes: List[XY] = [(float(start[0]), float(start[1]))] + corners + [(float(goal[0]), float(goal[1]))]
    goal_i = len(nodes) - 1
    dist = [math.inf] * len(nodes)
    dist[0] = 0.0
    queue = [(0.0, 0)]
    visible = {}
    while queue:
        d, i = heapq.heappop(queue)
        if d > dist[i]:
            continue
        if i == goal_i:
            return d
        for j in range(len(nodes)):
            if j == i:
                continue
            key = (min(i, j), max(i, j))
            if key not in visible:
                visible[key] = segment_valid(planning, nodes[i], nodes[j])
            if visible[key]:
                nd = d + math.dist(nodes[i], nodes[j])
                if nd < dist[j]:
                    dist[j] = nd
                    heapq.heappush(queue, (nd, j))
    return math.inf


def is_corner_path(path: np.ndarray, corners: np.ndarray) -> bool:
    """Whether every intermediate point of `path` is the centre of a convex corner."""
    corner_set = {(int(x), int(y)) for x, y in np.asarray(corners)}
    for x, y in np.asarray(path, dtype=np.float64)[1:-1]:
        if x != math.floor(x) or y != math.floor(y) or (int(x), int(y)) not in corner_set:
            return False
    return True


# ---------------------------------------------------------------------------------------------
# The dataset's encoding and labels (docs/dataset.md)
# ---------------------------------------------------------------------------------------------


def disc(shape: Tuple[int, int], p: XY, radius: float) -> np.ndarray:
    """Cells whose centre lies within `radius` of p (distance <= radius)."""
    h, w = shape
    yy, xx = np.mgrid[0:h, 0:w]
    return (xx - float(p[0])) ** 2 + (yy - float(p[1])) ** 2 <= radius * radius


def encode(planning: np.ndarray, start: XY, goal: XY) -> np.ndarray:
    """(3, H, W) float32: free, occupied (planning grid), within 3 cells of start or goal."""
    planning = np.asarray(planning, dtype=bool)
    ends = disc(planning.shape, start, ENDPOINT_RADIUS) | disc(planning.shape, goal, ENDPOINT_RADIUS)
    return np.stack([~planning, planning, ends]).astype(np.float32)


def waypoint_mask(shape: Tuple[int, int], waypoints: Sequence[XY]) -> np.ndarray:
    m = np.zeros(shape, dtype=bool)
    for p in waypoints:
        m |= disc(shape, p, WAYPOINT_RADIUS)
    return m.astype(np.uint8)


def path_mask(shape: Tuple[int, int], path: np.ndarray) -> np.ndarray:
    """Every cell the path's segments touch (the supercover), widened by a disc of 3."""
    h, w = shape
    touched = np.zeros(shape, dtype=bool)
    path = np.asarray(path, dtype=np.float64)
    for i in range(len(path) - 1):
        for r, c in supercover(tuple(path[i]), tuple(path[i + 1])):
            if 0 <= r < h and 0 <= c < w:
                touched[r, c] = True
    reach = int(PATH_RADIUS)
    out = touched.copy()
    for dr in range(-reach, reach + 1):
        for dc in range(-reach, reach + 1):
            if dr * dr + dc * dc > PATH_RADIUS * PATH_RADIUS:
                continue
            r0, r1 = max(0, -dr), min(h, h - dr)
            c0, c1 = max(0, -dc), min(w, w - dc)
            out[r0:r1, c0:c1] |= touched[r0 + dr : r1 + dr, c0 + dc : c1 + dc]
    return out.astype(np.uint8)
