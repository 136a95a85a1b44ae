use crate::GridError;
use cnrrt_core::{Bounds, Point};

/// The largest grid this crate builds: 2^26 cells (8192 × 8192). Map files that declare more
/// are refused before any allocation.
pub const MAX_CELLS: usize = 1 << 26;

/// A binary occupancy grid: `height` rows × `width` columns, row 0 at the top (image order).
///
/// Cell `(row, col)` is the unit square centred at `(x = col, y = row)`; the map covers
/// `x ∈ [−0.5, width−0.5)`, `y ∈ [−0.5, height−0.5)`. Cells outside the map are occupied.
///
/// ```
/// use cnrrt_grid::OccupancyGrid;
/// use cnrrt_core::Point;
/// let g = OccupancyGrid::from_ascii("..#\n...").unwrap();
/// assert_eq!((g.width(), g.height()), (3, 2));
/// assert!(g.is_occupied(0, 2));
/// assert!(g.is_occupied(-1, 0)); // outside the map
/// assert_eq!(g.cell_of(&Point::new(1.4, 0.6)), Some((1, 1)));
/// ```
#[derive(Clone, PartialEq, Eq, Hash)]
pub struct OccupancyGrid {
    width: usize,
    height: usize,
    occupied: Vec<bool>,
}

impl std::fmt::Debug for OccupancyGrid {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "OccupancyGrid {}x{} ({} occupied)",
            self.width,
            self.height,
            self.occupied_count()
        )?;
        if self.width * self.height <= 4096 {
            write!(f, "\n{}", self.to_ascii())?;
        }
        Ok(())
    }
}

fn check_size(width: usize, height: usize) -> Result<usize, GridError> {
    if width == 0 || height == 0 {
        return Err(GridError::Empty { width, height });
    }
    match width.checked_mul(height) {
        Some(n) if n <= MAX_CELLS => Ok(n),
        _ => Err(GridError::TooLarge {
            width,
            height,
            max: MAX_CELLS,
        }),
    }
}

impl OccupancyGrid {
    /// An all-free grid.
    pub fn new(width: usize, height: usize) -> Result<Self, GridError> {
        let n = check_size(width, height)?;
        Ok(Self {
            width,
            height,
            occupied: vec![false; n],
        })
    }

    /// A grid from row-major cells (`true` = occupied).
    pub fn from_cells(width: usize, height: usize, occupied: Vec<bool>) -> Result<Self, GridError> {
        let n = check_size(width, height)?;
        if occupied.len() != n {
            return Err(GridError::CellCount {
                width,
                height,
                expected: n,
                got: occupied.len(),
            });
        }
        Ok(Self {
            width,
            height,
            occupied,
        })
    }

    /// A grid whose cell `(row, col)` is occupied when `f(row, col)` is true.
    ///
    /// ```
    /// # use cnrrt_grid::OccupancyGrid;
    /// let border = OccupancyGrid::from_fn(4, 3, |r, c| r == 0 || c == 0).unwrap();
    /// assert_eq!(border.occupied_count(), 6);
    /// ```
    pub fn from_fn(
        width: usize,
        height: usize,
        mut f: impl FnMut(usize, usize) -> bool,
    ) -> Result<Self, GridError> {
        let n = check_size(width, height)?;
        let mut occupied = Vec::with_capacity(n);
        for r in 0..height {
            for c in 0..width {
                occupied.push(f(r, c));
            }
        }
        Ok(Self {
            width,
            height,
            occupied,
        })
    }

    /// Parses a picture: `#` or `@` occupied, `.` free, one line per row (blank lines and
    /// surrounding whitespace ignored). Handy for tests and examples.
    pub fn from_ascii(text: &str) -> Result<Self, GridError> {
        let mut width = None;
        let mut occupied = Vec::new();
        let mut height = 0;
        for (i, line) in text.lines().enumerate() {
            let line = line.trim();
            if line.is_empty() {
                continue;
            }
            let w = line.chars().count();
            match width {
                None => width = Some(w),
                Some(expected) if expected != w => {
                    return Err(GridError::Ascii {
                        line: i + 1,
                        message: format!(
                            "row has {w} cells; expected {expected} like the first row"
                        ),
                    });
                }
                _ => {}
            }
            for ch in line.chars() {
                occupied.push(match ch {
                    '#' | '@' => true,
                    '.' => false,
                    other => {
                        return Err(GridError::Ascii {
                            line: i + 1,
                            message: format!("unknown cell {other:?}; expected '.', '#' or '@'"),
                        });
                    }
                });
            }
            height += 1;
        }
        Self::from_cells(width.unwrap_or(0), height, occupied)
    }

    /// The picture [`OccupancyGrid::from_ascii`] reads.
    pub fn to_ascii(&self) -> String {
        let mut s = String::with_capacity((self.width + 1) * self.height);
        for row in self.occupied.chunks(self.width) {
            s.extend(row.iter().map(|&o| if o { '#' } else { '.' }));
            s.push('\n');
        }
        s
    }

    /// Columns.
    pub fn width(&self) -> usize {
        self.width
    }

    /// Rows.
    pub fn height(&self) -> usize {
        self.height
    }

    /// Row-major cells, `true` = occupied.
    pub fn cells(&self) -> &[bool] {
        &self.occupied
    }

    /// Whether cell `(row, col)` is occupied; cells outside the map are.
    #[inline]
    pub fn is_occupied(&self, row: isize, col: isize) -> bool {
        if row < 0 || col < 0 || row as usize >= self.height || col as usize >= self.width {
            return true;
        }
        self.occupied[row as usize * self.width + col as usize]
    }

    /// The cell `(row, col)`, or `None` outside the map.
    pub fn get(&self, row: usize, col: usize) -> Option<bool> {
        (row < self.height && col < self.width).then(|| self.occupied[row * self.width + col])
    }

    /// Mutable access to cell `(row, col)`, or `None` outside the map.
    ///
    /// ```
    /// # use cnrrt_grid::OccupancyGrid;
    /// let mut g = OccupancyGrid::new(2, 2).unwrap();
    /// *g.get_mut(1, 0).unwrap() = true;
    /// assert_eq!(g.get(1, 0), Some(true));
    /// assert!(g.get_mut(2, 0).is_none());
    /// ```
    pub fn get_mut(&mut self, row: usize, col: usize) -> Option<&mut bool> {
        if row < self.height && col < self.width {
            Some(&mut self.occupied[row * self.width + col])
        } else {
            None
        }
    }

    /// Number of occupied cells.
    pub fn occupied_count(&self) -> usize {
        self.occupied.iter().filter(|&&o| o).count()
    }

    /// Fraction of cells occupied, in `[0, 1]`.
    pub fn occupied_fraction(&self) -> f64 {
        self.occupied_count() as f64 / self.occupied.len() as f64
    }

    /// The region the map covers, `[−0.5, width−0.5) × [−0.5, height−0.5)`.
    pub fn bounds(&self) -> Bounds {
        Bounds {
            min: Point::new(-0.5, -0.5),
            max: Point::new(self.width as f64 - 0.5, self.height as f64 - 0.5),
        }
    }

    /// The centre of cell `(row, col)`: `(x = col, y = row)`.
    pub fn cell_center(row: usize, col: usize) -> Point {
        Point::new(col as f64, row as f64)
    }

    /// The `(row, col)` of the cell containing `p`, or `None` when `p` is outside the map
    /// (or not finite). Cells are half-open: `x ∈ [c−0.5, c+0.5)`.
    pub fn cell_of(&self, p: &Point) -> Option<(usize, usize)> {
        let c = half_open_index(p.x)?;
        let r = half_open_index(p.y)?;
        (r >= 0 && c >= 0 && (r as usize) < self.height && (c as usize) < self.width)
            .then_some((r as usize, c as usize))
    }
}

/// The integer `k` with `k − 0.5 ≤ v < k + 0.5`, computed exactly (`v + 0.5` alone can round).
pub(crate) fn half_open_index(v: f64) -> Option<i64> {
    if !v.is_finite() || v.abs() > 1e15 {
        return None;
    }
    let mut k = (v + 0.5).floor();
    if k - 0.5 > v {
        k -= 1.0;
    } else if k + 0.5 <= v {
        k += 1.0;
    }
    Some(k as i64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_are_checked() {
        assert!(matches!(
            OccupancyGrid::new(0, 3),
            Err(GridError::Empty { .. })
        ));
        assert!(matches!(
            OccupancyGrid::new(1 << 14, 1 << 14),
            Err(GridError::TooLarge { .. })
        ));
        assert!(matches!(
            OccupancyGrid::new(usize::MAX, 2),
            Err(GridError::TooLarge { .. })
        ));
        assert!(matches!(
            OccupancyGrid::from_cells(2, 2, vec![false; 3]),
            Err(GridError::CellCount { .. })
        ));
        assert!(OccupancyGrid::new(1, 1).is_ok());
    }

    #[test]
    fn ascii_round_trip_and_errors() {
        let text = "..#\n#..\n";
        let g = OccupancyGrid::from_ascii(text).unwrap();
        assert_eq!(g.to_ascii(), text);
        assert!(matches!(
            OccupancyGrid::from_ascii("..\n...").unwrap_err(),
            GridError::Ascii { line: 2, .. }
        ));
        assert!(matches!(
            OccupancyGrid::from_ascii("..x").unwrap_err(),
            GridError::Ascii { line: 1, .. }
        ));
        assert!(matches!(
            OccupancyGrid::from_ascii("").unwrap_err(),
            GridError::Empty { .. }
        ));
    }

    #[test]
    fn cell_of_follows_the_half_open_convention() {
        let g = OccupancyGrid::new(3, 2).unwrap();
        assert_eq!(g.cell_of(&Point::new(-0.5, -0.5)), Some((0, 0)));
        assert_eq!(g.cell_of(&Point::new(0.5, 0.0)), Some((0, 1)));
        assert_eq!(g.cell_of(&Point::new(0.5 - 1e-16, 0.0)), Some((0, 0)));
        assert_eq!(g.cell_of(&Point::new(2.5, 0.0)), None);
        assert_eq!(g.cell_of(&Point::new(0.0, 1.5)), None);
        assert_eq!(g.cell_of(&Point::new(-0.5 - 1e-12, 0.0)), None);
        assert_eq!(g.cell_of(&Point::new(f64::NAN, 0.0)), None);
        assert_eq!(g.cell_of(&Point::new(f64::INFINITY, 0.0)), None);
        // x + 0.5 rounds up to 1.0 for this x, yet x < 0.5: the cell is column 0
        let x = 0.5 - f64::EPSILON / 4.0;
        assert!(x < 0.5);
        assert_eq!(g.cell_of(&Point::new(x, 0.0)), Some((0, 0)));
    }
}
