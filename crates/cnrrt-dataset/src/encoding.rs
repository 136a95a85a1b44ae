//! The one input encoding and the two label masks, shared by the dataset, the Python
//! training code (`training/`) and the Rust predictor.
use cnrrt_core::Point;
use cnrrt_grid::{OccupancyGrid, segment_cells};

/// Input channels.
pub const CHANNELS: usize = 3;

/// Radius, in cells, of the start and goal discs of channel 2.
pub const ENDPOINT_RADIUS: f64 = 3.0;

/// Radius of each waypoint's disc in the waypoint-region mask (paper §3.6).
pub const WAYPOINT_RADIUS: f64 = 6.0;

/// Radius of the band around the path in the path-region mask.
pub const PATH_RADIUS: f64 = 3.0;

/// The network input for a query, as `3 × height × width` row-major `f32` (channel-major):
///
/// - channel 0: 1 where the planning (inflated) grid is free, else 0;
/// - channel 1: 1 where it is occupied, else 0;
/// - channel 2: 1 within [`ENDPOINT_RADIUS`] cells (centre distance ≤ 3) of the start or of
///   the goal, else 0.
///
/// ```
/// use cnrrt_core::Point;
/// use cnrrt_dataset::encode_input;
/// use cnrrt_grid::OccupancyGrid;
/// let g = OccupancyGrid::from_ascii("#...\n....").unwrap();
/// let x = encode_input(&g, &Point::new(3.0, 1.0), &Point::new(3.0, 0.0));
/// assert_eq!(x.len(), 3 * 8);
/// assert_eq!((x[0], x[8], x[16 + 3]), (0.0, 1.0, 1.0)); // cell (0,0): occupied; (0,3): goal
/// ```
pub fn encode_input(grid: &OccupancyGrid, start: &Point, goal: &Point) -> Vec<f32> {
    let n = grid.width() * grid.height();
    let mut x = vec![0.0f32; CHANNELS * n];
    for (i, &occ) in grid.cells().iter().enumerate() {
        x[if occ { n + i } else { i }] = 1.0;
    }
    for p in [start, goal] {
        for i in disc(grid, p, ENDPOINT_RADIUS) {
            x[2 * n + i] = 1.0;
        }
    }
    x
}

/// Row-major indices of the cells whose centres lie within `radius` of `p`.
fn disc(grid: &OccupancyGrid, p: &Point, radius: f64) -> impl Iterator<Item = usize> + use<> {
    let (w, h) = (grid.width() as i64, grid.height() as i64);
    let (c0, c1) = ((p.x - radius).floor() as i64, (p.x + radius).ceil() as i64);
    let (r0, r1) = ((p.y - radius).floor() as i64, (p.y + radius).ceil() as i64);
    let p = *p;
    (r0.max(0)..=r1.min(h - 1)).flat_map(move |r| {
        (c0.max(0)..=c1.min(w - 1)).filter_map(move |c| {
            let (dx, dy) = (c as f64 - p.x, r as f64 - p.y);
            (dx * dx + dy * dy <= radius * radius).then_some((r * w + c) as usize)
        })
    })
}

/// The waypoint-region label: discs of [`WAYPOINT_RADIUS`] around each intermediate waypoint
/// of the optimal path (start and goal excluded), row-major, 1 inside.
pub fn waypoint_mask(grid: &OccupancyGrid, waypoints: &[Point]) -> Vec<u8> {
    let mut m = vec![0u8; grid.width() * grid.height()];
    for p in waypoints {
        for i in disc(grid, p, WAYPOINT_RADIUS) {
            m[i] = 1;
        }
    }
    m
}

/// The path-region label: every cell the path's segments touch (the supercover of the
/// validity rule, docs/conventions.md), widened by [`PATH_RADIUS`], row-major, 1 inside.
pub fn path_mask(grid: &OccupancyGrid, path: &[Point]) -> Vec<u8> {
    let (w, h) = (grid.width(), grid.height());
    let mut m = vec![0u8; w * h];
    for seg in path.windows(2) {
        for (r, c) in segment_cells(&seg[0], &seg[1]) {
            if r >= 0 && c >= 0 && (r as usize) < h && (c as usize) < w {
                for i in disc(grid, &Point::new(c as f64, r as f64), PATH_RADIUS) {
                    m[i] = 1;
                }
            }
        }
    }
    m
}
