//! Inflation by the safety margin (paper §3.1, SPEC.md "Obstacles and inflation").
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
    let cells = grid.cells();
    // Pass 1: per column, the distance in rows to the nearest occupied cell (row-major sweeps).
    let mut vertical = vec![FAR; w * h];
    for c in 0..w {
        if cells[c] {
            vertical[c] = 0;
        }
    }
    for r in 1..h {
        let (above, here) = vertical.split_at_mut(r * w);
        let above = &above[(r - 1) * w..];
        for c in 0..w {
            here[c] = if cells[r * w + c] {
                0
            } else {
                above[c].saturating_add(1).min(FAR)
            };
        }
    }
    for r in (0..h.saturating_sub(1)).rev() {
        let (here, below) = vertical.split_at_mut((r + 1) * w);
        let here = &mut here[r * w..];
        for c in 0..w {
            let b = below[c].saturating_add(1);
            if b < here[c] {
                here[c] = b;
            }
        }
    }
    // Pass 2: per row, the lower envelope of parabolas f(q) + (c − q)².
    let mut out = vec![FAR; w * h];
    let mut f = vec![0u64; w];
    let mut v = vec![0usize; w];
    let mut z = vec![0usize; w + 1]; // envelope boundaries, as "first column where parabola k wins"
    for r in 0..h {
        for c in 0..w {
            let d = vertical[r * w + c];
            f[c] = if d >= FAR { FAR } else { d * d };
        }
        lower_envelope(&f, &mut v, &mut z, &mut out[r * w..(r + 1) * w]);
    }
    out
}

/// One row of the transform: `out[c] = min_q f[q] + (c − q)²` over finite `f[q]`.
fn lower_envelope(f: &[u64], v: &mut [usize], z: &mut [usize], out: &mut [u64]) {
    let n = f.len();
    // Parabola q beats parabola p (< q) from column ceil(s) on, s = ((f_q+q²) − (f_p+p²)) / 2(q−p).
    // `start_of(p, q)` is the first integer column ≥ 0 where q is at least as low as p.
    let start_of = |p: usize, q: usize| -> i64 {
        let num = (f[q] + (q * q) as u64) as i128 - (f[p] + (p * p) as u64) as i128;
        let den = 2 * (q - p) as i128;
        // ceil(num / den) for den > 0
        let s = num.div_euclid(den) + i128::from(num.rem_euclid(den) != 0);
        s.clamp(0, n as i128) as i64
    };
    let mut k: usize = 0;
    let mut any = false;
    for q in 0..n {
        if f[q] >= FAR {
            continue;
        }
        if !any {
            any = true;
            v[0] = q;
            z[0] = 0;
            k = 0;
            continue;
        }
        loop {
            let s = start_of(v[k], q) as usize;
            if s <= z[k] {
                // q wins from before where v[k] starts: v[k] never appears
                if k == 0 {
                    v[0] = q;
                    z[0] = 0;
                    break;
                }
                k -= 1;
            } else {
                k += 1;
                v[k] = q;
                z[k] = s;
                break;
            }
        }
    }
    if !any {
        out.fill(FAR);
        return;
    }
    z[k + 1] = n;
    let mut j = 0;
    for (c, o) in out.iter_mut().enumerate() {
        while z[j + 1] <= c {
            j += 1;
        }
        let q = v[j];
        let d = c.abs_diff(q) as u64;
        *o = f[q] + d * d;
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
/// grow into the map (SPEC.md inflates from raw-occupied cells).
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
    let d2 = squared_distance_transform(raw);
    let cells = d2.into_iter().map(|d| d <= t).collect();
    OccupancyGrid::from_cells(raw.width(), raw.height(), cells)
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
            1.4142135623730951,
            1.5,
            2.0,
            2.2360679774997896,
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
