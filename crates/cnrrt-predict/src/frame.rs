//! Fitting a map of any size to the model's fixed square input, and the prediction back.
use crate::MODEL_SIDE;
use cnrrt_core::Point;
use cnrrt_grid::OccupancyGrid;

/// How a `width × height` map sits in the model's `224 × 224` frame.
///
/// The policy (docs/decisions.md):
/// - a map no larger than 224 on either side is placed at the top-left, unscaled, and the
///   rest of the frame is padded with obstacles — exactly what lies outside a map for a
///   planner, so a small map is predicted without distortion;
/// - a larger map is downscaled uniformly by `k = max(width, height) / 224` (aspect kept, then
///   padded): a model cell is occupied when any map cell it covers is, so thin walls survive
///   (a passage narrower than `k` cells may close: the prediction is guidance only, the
///   planner still checks every edge on the full-resolution grid);
/// - the prediction comes back by nearest neighbour: each map cell takes the model cell that
///   contains its centre.
///
/// ```
/// use cnrrt_core::Point;
/// use cnrrt_predict::ModelFrame;
/// let small = ModelFrame::new(100, 50);
/// assert_eq!(small.scale(), 1.0);
/// let big = ModelFrame::new(448, 224);
/// assert_eq!(big.scale(), 2.0);
/// // Map cell centres (0, 0) and (1, 1) both fall in model cell (0, 0).
/// assert_eq!(big.model_cell(1, 1), (0, 0));
/// assert_eq!(big.to_model(&Point::new(3.0, 1.0)), Point::new(1.25, 0.25));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModelFrame {
    width: usize,
    height: usize,
    scale: f64,
}

impl ModelFrame {
    /// The frame for a `width × height` map.
    pub fn new(width: usize, height: usize) -> Self {
        let side = width.max(height) as f64;
        let scale = (side / MODEL_SIDE as f64).max(1.0);
        Self {
            width,
            height,
            scale,
        }
    }

    /// Map cells per model cell along each axis (1 for maps up to 224 a side).
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// The model cell `(row, col)` containing the centre of map cell `(row, col)`.
    pub fn model_cell(&self, row: usize, col: usize) -> (usize, usize) {
        let m = |i: usize| (((i as f64 + 0.5) / self.scale) as usize).min(MODEL_SIDE - 1);
        (m(row), m(col))
    }

    /// A map point (cell-centre coordinates) in model coordinates.
    pub fn to_model(&self, p: &Point) -> Point {
        let m = |v: f64| (v + 0.5) / self.scale - 0.5;
        Point::new(m(p.x), m(p.y))
    }

    /// The map as the model sees it: `224 × 224`, padding occupied.
    pub fn grid(&self, grid: &OccupancyGrid) -> OccupancyGrid {
        let mut occupied = vec![true; MODEL_SIDE * MODEL_SIDE];
        if self.scale == 1.0 {
            for r in 0..grid.height() {
                let row = &grid.cells()[r * grid.width()..(r + 1) * grid.width()];
                occupied[r * MODEL_SIDE..r * MODEL_SIDE + grid.width()].copy_from_slice(row);
            }
        } else {
            // Each map cell marks the model cell holding its centre free or occupied; a model
            // cell is free only if every map cell in it is free.
            let mut seen = vec![false; MODEL_SIDE * MODEL_SIDE];
            let mut any_occupied = vec![false; MODEL_SIDE * MODEL_SIDE];
            for r in 0..grid.height() {
                for c in 0..grid.width() {
                    let (mr, mc) = self.model_cell(r, c);
                    let i = mr * MODEL_SIDE + mc;
                    seen[i] = true;
                    any_occupied[i] |= grid.cells()[r * grid.width() + c];
                }
            }
            for i in 0..occupied.len() {
                occupied[i] = !seen[i] || any_occupied[i];
            }
        }
        OccupancyGrid::from_cells(MODEL_SIDE, MODEL_SIDE, occupied)
            .expect("224 x 224 is a valid grid size")
    }

    /// A model-frame channel (`224 × 224`, row-major) brought back to the map's size.
    pub fn to_map(&self, channel: &[f32]) -> Vec<f32> {
        let mut out = Vec::with_capacity(self.width * self.height);
        for r in 0..self.height {
            for c in 0..self.width {
                let (mr, mc) = self.model_cell(r, c);
                out.push(channel[mr * MODEL_SIDE + mc]);
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_maps_are_padded_with_obstacles_unscaled() {
        let g = OccupancyGrid::from_fn(30, 20, |r, c| r == 5 && c == 7).unwrap();
        let f = ModelFrame::new(30, 20);
        let m = f.grid(&g);
        for r in 0..MODEL_SIDE {
            for c in 0..MODEL_SIDE {
                let expected = if r < 20 && c < 30 {
                    r == 5 && c == 7
                } else {
                    true
                };
                assert_eq!(m.get(r, c), Some(expected), "({r}, {c})");
            }
        }
        assert_eq!(f.to_model(&Point::new(7.0, 5.0)), Point::new(7.0, 5.0));
        let channel: Vec<f32> = (0..MODEL_SIDE * MODEL_SIDE).map(|i| i as f32).collect();
        let back = f.to_map(&channel);
        assert_eq!(back.len(), 600);
        assert_eq!(back[5 * 30 + 7], (5 * MODEL_SIDE + 7) as f32);
    }

    #[test]
    fn large_maps_keep_every_obstacle_cell() {
        // 1000 x 500: scale 1000/224; one occupied map cell must make its model cell occupied.
        let (w, h) = (1000, 500);
        let f = ModelFrame::new(w, h);
        for &(r, c) in &[(0, 0), (499, 999), (250, 613), (3, 4)] {
            let g = OccupancyGrid::from_fn(w, h, |rr, cc| (rr, cc) == (r, c)).unwrap();
            let m = f.grid(&g);
            let (mr, mc) = f.model_cell(r, c);
            assert_eq!(m.get(mr, mc), Some(true));
            // Only that model cell is occupied inside the map's footprint.
            let footprint_rows = f.model_cell(h - 1, 0).0;
            let free_inside = (0..=footprint_rows)
                .flat_map(|rr| (0..MODEL_SIDE).map(move |cc| (rr, cc)))
                .filter(|&(rr, cc)| m.get(rr, cc) == Some(false))
                .count();
            assert_eq!(free_inside, (footprint_rows + 1) * MODEL_SIDE - 1);
        }
    }

    #[test]
    fn model_cells_cover_the_frame_monotonically() {
        let f = ModelFrame::new(1024, 1024);
        assert_eq!(f.model_cell(0, 0), (0, 0));
        assert_eq!(f.model_cell(1023, 1023), (223, 223));
        let mut last = 0;
        for i in 0..1024 {
            let (m, _) = f.model_cell(i, 0);
            assert!(m == last || m == last + 1);
            last = m;
        }
    }
}
