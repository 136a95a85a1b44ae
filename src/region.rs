//! Growing a predicted region: Convex-Neural RRT*'s corner radius.
use crate::grid::Mask;

/// The default [`crate::PlanOptions::corner_radius`], in cells (docs/decisions.md).
pub const DEFAULT_CORNER_RADIUS: f64 = 0.0;

/// `mask` grown by `radius` cells: every cell whose centre is within `radius` of a cell
/// centre in `mask` (exact, by the squared distance transform).
///
/// ```
/// use cnrrt::{dilate_mask, grid::Mask};
/// let m = Mask::from_fn(7, 7, |r, c| (r, c) == (3, 3)).unwrap();
/// let d = dilate_mask(&m, 2.0);
/// assert_eq!(d.count(), 13); // the cells within distance 2 of the centre
/// assert_eq!(dilate_mask(&m, 0.0), m);
/// ```
pub fn dilate_mask(mask: &Mask, radius: f64) -> Mask {
    if radius.is_nan() || radius <= 0.0 {
        return mask.clone();
    }
    let (w, h) = (mask.width(), mask.height());
    let as_grid = crate::grid::OccupancyGrid::from_fn(w, h, |r, c| mask.get(r, c) == Some(true))
        .expect("a mask's size is a valid grid size");
    let d2 = crate::grid::squared_distance_transform(&as_grid);
    let limit = radius * radius;
    Mask::from_values(w, h, d2.iter().map(|&d| (d as f64) <= limit).collect()).expect("sizes match")
}
