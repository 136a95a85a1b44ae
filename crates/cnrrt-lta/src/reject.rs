//! Cheap, exact rejections of invalid segments: each answers `true` only for a segment the
//! validity rule (docs/conventions.md) rejects, so a search may drop it unchecked; what they
//! miss, the full check catches.
use cnrrt_core::Point;
use cnrrt_grid::OccupancyGrid;

/// Cells between the probe points of [`certainly_blocked`].
const PROBE_SPACING: f64 = 4.0;

/// Whether the segment `t·d`, `0 ≤ t ≤ 1`, passes through the interior of the unit square
/// centred at `m` (shrunk by a hair: a segment that only grazes the boundary is left to the
/// exact check, so this never rejects a valid edge). With `m` a corner's occupied
/// neighbour, relative to the corner, it rejects segments through the corner's own obstacle.
pub(crate) fn segment_enters_square(d: (f64, f64), m: (f64, f64)) -> bool {
    let eps = 1e-7;
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    for (di, mi) in [(d.0, m.0), (d.1, m.1)] {
        let (a, b) = (mi - 0.5 + eps, mi + 0.5 - eps);
        if di == 0.0 {
            if !(a < 0.0 && 0.0 < b) {
                return false;
            }
        } else {
            let (t0, t1) = ((a / di).min(b / di), (a / di).max(b / di));
            lo = lo.max(t0);
            hi = hi.min(t1);
        }
    }
    lo < hi
}

/// Whether one of a few evenly spaced points of the segment `c → c + b` (one every
/// [`PROBE_SPACING`] cells, at most 7) lies in an occupied cell: then the segment touches
/// that cell and is invalid. `length` is `|b|`; `c` and `c + b` must be valid points.
///
/// Between two cell centres (`integral`: integer coordinates) a probe's exact position has a
/// denominator of at most 8, so it lies on a cell boundary — where it touches both cells,
/// either of which proves the segment invalid — or at least 1/16 from one: rounding cannot
/// move it into a cell the segment does not touch. From an arbitrary start (`integral`
/// false) a probe within rounding distance of a boundary is skipped instead.
pub(crate) fn certainly_blocked(
    grid: &OccupancyGrid,
    c: &Point,
    b: (f64, f64),
    length: f64,
    integral: bool,
) -> bool {
    let (w, h) = (grid.width(), grid.height());
    let cells = grid.cells();
    let probes = ((length / PROBE_SPACING) as usize).clamp(1, 7);
    let step = 1.0 / (probes + 1) as f64;
    (1..=probes).any(|k| {
        let t = k as f64 * step;
        // Points of a segment between valid points lie in [−0.5, size − 0.5): + 0.5 and
        // truncation is the floor (no libm call in this hot loop), and the index is in range.
        let (x, y) = (c.x + t * b.0 + 0.5, c.y + t * b.1 + 0.5);
        let (col, row) = (x as usize, y as usize);
        let near_edge = |v: f64, k: usize| !(1e-9..=1.0 - 1e-9).contains(&(v - k as f64));
        if !integral && (near_edge(x, col) || near_edge(y, row)) {
            return false;
        }
        row < h && col < w && cells[row * w + col]
    })
}

/// Whether `p` has integer coordinates (a cell centre): [`certainly_blocked`]'s `integral`.
pub(crate) fn is_integral(p: &Point) -> bool {
    p.x == p.x.trunc() && p.y == p.y.trunc()
}
