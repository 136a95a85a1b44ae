//! Inflation by the safety margin (paper §3.1, docs/conventions.md "Inflation").
use crate::{GridError, OccupancyGrid};

/// The default safety margin `r_c`, in cells, used by the CLI and the benchmark scenarios.
pub const DEFAULT_MARGIN: f64 = 2.0;

/// Distance value for cells with no occupied cell at all (an empty map).
const FAR: u64 = u64::MAX / 4;

/// Squared Euclidean distance from every cell centre to the nearest occupied cell centre,
/// row-major; `u64::MAX / 4` everywhere when no cell is occupied.
///
/// Exact (integer arithmetic throughout): the two-pass lower-envelope transform of
/// Felzenszwalb and Huttenlocher, *Distance Transforms of Sampled Functions* (2012), linear in
/// the number of cells.
///
/// ```
/// use cnrrt_grid::{squared_distance_transform, OccupancyGrid};
/// let g = OccupancyGrid::from_ascii("#...\n....").unwrap();
/// assert_eq!(squared_distance_transform(&g), vec![0, 1, 4, 9, 1, 2, 5, 10]);
/// ```
pub fn squared_distance_transform(grid: &OccupancyGrid) -> Vec<u64> {
    let (w, h) = (grid.width(), grid.height());
    // Pass 1: per column, the distance in rows to the nearest occupied cell; `u32::MAX`
    // means "no occupied cell in this column".
    const NONE: u32 = u32::MAX;
    let vertical = column_distances(grid, NONE);
    // Pass 2: per row, the lower envelope of the parabolas f(q) + (c − q)².
    let mut out = vec![FAR; w * h];
    let mut f = vec![0i64; w];
    let mut stack = vec![(0usize, 0i64); w];
    for r in 0..h {
        let mut any = false;
        for (fc, &d) in f.iter_mut().zip(&vertical[r * w..(r + 1) * w]) {
            *fc = if d == NONE {
                -1
            } else {
                any = true;
                i64::from(d) * i64::from(d)
            };
        }
        if any {
            lower_envelope(&f, &mut stack, &mut out[r * w..(r + 1) * w]);
        }
    }
    out
}

/// Per column, the distance in rows from each cell to the nearest occupied cell, capped at
/// `cap ≥ 1` (distances that reach the cap stay there; `a.min(cap − 1) + 1` is a capped
/// increment that never overflows and vectorises), row-major. Two row-major sweeps (down,
/// then up), so memory is read in order.
fn column_distances(grid: &OccupancyGrid, cap: u32) -> Vec<u32> {
    let (w, h) = (grid.width(), grid.height());
    let cells = grid.cells();
    let mut vertical = vec![cap; w * h];
    for (v, &occ) in vertical[..w].iter_mut().zip(&cells[..w]) {
        if occ {
            *v = 0;
        }
    }
    for r in 1..h {
        let (above, here) = vertical.split_at_mut(r * w);
        let above = &above[(r - 1) * w..];
        let row = &cells[r * w..(r + 1) * w];
        for ((v, &a), &occ) in here[..w].iter_mut().zip(above).zip(row) {
            *v = if occ { 0 } else { a.min(cap - 1) + 1 };
        }
    }
    for r in (0..h.saturating_sub(1)).rev() {
        let (here, below) = vertical.split_at_mut((r + 1) * w);
        for (v, &b) in here[r * w..].iter_mut().zip(&below[..w]) {
            *v = (*v).min(b.min(cap - 1) + 1);
        }
    }
    vertical
}

/// One row of the transform: `out[c] = min_q f[q] + (c − q)²` over the `f[q] ≥ 0` (at least
/// one). Division-free: parabola crossings are compared by cross-multiplication, so the
/// result is exact. `stack` holds `(q, f[q] + q²)`.
fn lower_envelope(f: &[i64], stack: &mut [(usize, i64)], out: &mut [u64]) {
    // F(q) = f(q) + q² < 2^54; a crossing comparison multiplies it by a column distance, which
    // fits i64 while both stay below 2^62 (rows up to 2^20 cells wide), i128 beyond.
    if f.len() <= 1 << 20 {
        envelope::<i64>(f, stack, out)
    } else {
        envelope::<i128>(f, stack, out)
    }
}

fn envelope<T>(f: &[i64], stack: &mut [(usize, i64)], out: &mut [u64])
where
    T: Copy + From<i64> + PartialOrd + std::ops::Sub<Output = T> + std::ops::Mul<Output = T>,
{
    // Parabola b (between a < b < c) is never strictly lowest when the crossing of a and b
    // lies at or right of the crossing of b and c: s(a, b) ≥ s(b, c), where
    // s(p, q) = (F(q) − F(p)) / 2(q − p).
    let hidden = |(a, fa): (usize, i64), (b, fb): (usize, i64), (c, fc): (usize, i64)| -> bool {
        let (ab, bc) = (T::from((b - a) as i64), T::from((c - b) as i64));
        (T::from(fb) - T::from(fa)) * bc >= (T::from(fc) - T::from(fb)) * ab
    };
    let mut len = 0usize;
    for (q, &fq) in f.iter().enumerate() {
        if fq < 0 {
            continue;
        }
        let entry = (q, fq + (q * q) as i64);
        while len >= 2 && hidden(stack[len - 2], stack[len - 1], entry) {
            len -= 1;
        }
        stack[len] = entry;
        len += 1;
    }
    // Crossings increase along the stack, so one forward sweep finds each column's parabola.
    let value = |q: usize, c: usize| -> u64 {
        let d = c.abs_diff(q) as u64;
        f[q] as u64 + d * d
    };
    let mut j = 0;
    for (c, o) in out.iter_mut().enumerate() {
        while j + 1 < len && value(stack[j + 1].0, c) <= value(stack[j].0, c) {
            j += 1;
        }
        *o = value(stack[j].0, c);
    }
}

/// The largest integer `t` with `sqrt(t) ≤ margin`, so `d² ≤ t ⇔ distance ≤ margin` exactly as
/// the brute-force definition computes it.
fn squared_threshold(margin: f64) -> u64 {
    let mut t = (margin * margin).floor().min(1e18) as u64;
    while t > 0 && (t as f64).sqrt() > margin {
        t -= 1;
    }
    while ((t + 1) as f64).sqrt() <= margin && t < 1_000_000_000_000_000_000 {
        t += 1;
    }
    t
}

/// The planning grid: a cell is occupied when the distance between its centre and the centre
/// of some occupied cell of `raw` is `≤ margin`. `margin = 0` returns a copy of `raw`.
///
/// Only cells of the map inflate: the outside of the map is occupied for validity but does not
/// grow into the map (inflation starts from raw-occupied cells, docs/conventions.md "Inflation").
///
/// ```
/// use cnrrt_grid::{inflate, OccupancyGrid};
/// let raw = OccupancyGrid::from_ascii(".....\n.....\n..#..\n.....\n.....").unwrap();
/// let g = inflate(&raw, 1.5).unwrap(); // distance √2 ≤ 1.5: a 3×3 block
/// assert_eq!(g.occupied_count(), 9);
/// assert!(inflate(&raw, -1.0).is_err());
/// ```
pub fn inflate(raw: &OccupancyGrid, margin: f64) -> Result<OccupancyGrid, GridError> {
    if !margin.is_finite() || margin < 0.0 {
        return Err(GridError::InvalidMargin(margin));
    }
    if margin < 1.0 {
        return Ok(raw.clone());
    }
    let t = squared_threshold(margin);
    let cells = truncated_transform(raw, t);
    OccupancyGrid::from_cells(raw.width(), raw.height(), cells)
}

/// Whether each cell's squared distance to the nearest occupied cell is `≤ t`: the exact
/// distance transform of [`squared_distance_transform`] truncated at `t`, which is all
/// inflation needs and lets both passes run branch-free in row-major order.
///
/// Pass 1 is the same column distance, capped at `r + 1` with `r = ⌊√t⌋` (a larger column
/// distance can never reach `t`). Pass 2 replaces the lower envelope by its truncated form:
/// column `q` with column distance `d ≤ r` covers the columns `c` with
/// `d² + (c − q)² ≤ t`, i.e. `|c − q| ≤ ⌊√(t − d²)⌋`; two running-extreme sweeps take the
/// union of these intervals.
fn truncated_transform(grid: &OccupancyGrid, t: u64) -> Vec<bool> {
    let (w, h) = (grid.width(), grid.height());
    // Distances beyond the map's extent behave like "never": cap there so the table is small.
    let cap = t.isqrt().min(w.max(h) as u64) as u32 + 1;
    // half[d] = ⌊√(t − d²)⌋ for d < cap; half[cap] sends the interval out of reach.
    let far = -(1i64 << 40);
    let half: Vec<i64> = (0..=cap)
        .map(|d| {
            if d == cap {
                far
            } else {
                (t - u64::from(d) * u64::from(d)).isqrt().min(w as u64) as i64
            }
        })
        .collect();
    let vertical = column_distances(grid, cap);
    let mut out = vec![false; w * h];
    for (vrow, orow) in vertical.chunks_exact(w).zip(out.chunks_exact_mut(w)) {
        let mut reach = far;
        for (c, (&d, o)) in vrow.iter().zip(orow.iter_mut()).enumerate() {
            reach = reach.max(c as i64 + half[d as usize]);
            *o = reach >= c as i64;
        }
        let mut reach = i64::MAX;
        for (c, (&d, o)) in vrow.iter().zip(orow.iter_mut()).enumerate().rev() {
            reach = reach.min(c as i64 - half[d as usize]);
            *o |= reach <= c as i64;
        }
    }
    out
}

impl OccupancyGrid {
    /// This grid inflated by `margin` cells; see [`inflate`].
    ///
    /// ```
    /// # use cnrrt_grid::OccupancyGrid;
    /// let raw = OccupancyGrid::from_ascii("...\n.#.\n...").unwrap();
    /// assert_eq!(raw.inflate(1.0).unwrap().to_ascii(), ".#.\n###\n.#.\n");
    /// ```
    pub fn inflate(&self, margin: f64) -> Result<OccupancyGrid, GridError> {
        inflate(self, margin)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn threshold_matches_sqrt_comparison() {
        for &m in &[
            0.0,
            0.5,
            1.0,
            std::f64::consts::SQRT_2,
            1.5,
            2.0,
            5f64.sqrt(),
            3.0,
            7.9,
            100.0,
        ] {
            let t = squared_threshold(m);
            assert!((t as f64).sqrt() <= m);
            assert!(((t + 1) as f64).sqrt() > m);
        }
    }

    #[test]
    fn empty_map_stays_free_and_full_map_stays_full() {
        let free = OccupancyGrid::new(5, 4).unwrap();
        assert_eq!(free.inflate(3.0).unwrap().occupied_count(), 0);
        let full = OccupancyGrid::from_fn(5, 4, |_, _| true).unwrap();
        assert_eq!(full.inflate(3.0).unwrap().occupied_count(), 20);
    }
}
