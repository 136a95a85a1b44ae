//! The one input encoding and the two label masks, shared by the dataset, the Python
//! training code (`training/`) and the Rust predictor.
use cnrrt_core::Point;
use cnrrt_grid::{OccupancyGrid, UNREACHED, grid_step_field, segment_cells};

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

/// Input channels of the walk encoding ([`encode_input_with_walk`]): the three of
/// [`encode_input`] and the walk channel ([`walk_channel`]).
pub const WALK_CHANNELS: usize = 4;

/// The detour, in steps, at which the walk channel falls to half its peak.
pub const WALK_SCALE: u32 = 16;

/// The walk channel of a query, row-major, one byte a cell: how little a 4-connected walk
/// through free cells from the start to the goal must detour to pass through the cell.
///
/// With `s(c)` and `g(c)` the fewest edge-to-edge steps from the start's and the goal's cell
/// to `c` ([`cnrrt_grid::grid_step_field`]) and `best` the least `s + g` over the cells, a
/// cell's detour is `e = s(c) + g(c) − best` and its byte is
/// `round(255 · WALK_SCALE / (WALK_SCALE + e))`: 255 on the shortest walks, 127 or 128 at a
/// detour of [`WALK_SCALE`]. Cells that either walk cannot reach (occupied ones included),
/// and every cell when start and goal are not joined or lie outside the map, are 0. It is the
/// global part of the answer that a small network cannot see across a maze: which corridors
/// lead from start to goal at all (docs/model.md).
///
/// ```
/// use cnrrt_core::Point;
/// use cnrrt_dataset::walk_channel;
/// use cnrrt_grid::OccupancyGrid;
/// // A dead end below the corridor: its cell is a detour of 2 steps.
/// let g = OccupancyGrid::from_ascii("....\n#.##").unwrap();
/// let q = walk_channel(&g, &Point::new(0.0, 0.0), &Point::new(3.0, 0.0));
/// assert_eq!(&q[..4], &[255, 255, 255, 255]);
/// assert_eq!(q[5], 227); // round(255 · 16 / 18)
/// assert_eq!((q[4], q[6]), (0, 0)); // occupied
/// ```
pub fn walk_channel(grid: &OccupancyGrid, start: &Point, goal: &Point) -> Vec<u8> {
    walk_channel_and_steps(grid, start, goal).0
}

/// [`walk_channel`] and the fewest start–goal steps it measures detours from (`None` when
/// no walk joins them or either lies outside the map): a cell's byte is 255 exactly when it
/// lies on a walk of that many steps. The predictor's `detail` frame policy reads both
/// (`cnrrt_predict::FramePolicy::Detail`).
///
/// ```
/// use cnrrt_core::Point;
/// use cnrrt_dataset::{walk_channel, walk_channel_and_steps};
/// use cnrrt_grid::OccupancyGrid;
/// let g = OccupancyGrid::from_ascii("....\n#.##").unwrap();
/// let (s, t) = (Point::new(0.0, 0.0), Point::new(3.0, 0.0));
/// let (channel, steps) = walk_channel_and_steps(&g, &s, &t);
/// assert_eq!((channel, steps), (walk_channel(&g, &s, &t), Some(3)));
/// ```
pub fn walk_channel_and_steps(
    grid: &OccupancyGrid,
    start: &Point,
    goal: &Point,
) -> (Vec<u8>, Option<u32>) {
    let n = grid.width() * grid.height();
    let (Some(s), Some(g)) = (grid.cell_of(start), grid.cell_of(goal)) else {
        return (vec![0; n], None);
    };
    let (from_start, from_goal) = (grid_step_field(grid, s), grid_step_field(grid, g));
    // The sum of two reached counts fits below UNREACHED. An occupied start or goal begins
    // its own walk but is 0 like every occupied cell.
    let mut through = from_start;
    for ((t, &b), &occupied) in through.iter_mut().zip(&from_goal).zip(grid.cells()) {
        *t = if *t == UNREACHED || b == UNREACHED || occupied {
            UNREACHED
        } else {
            *t + b
        };
    }
    let best = through.iter().copied().min().unwrap_or(UNREACHED);
    if best == UNREACHED {
        return (vec![0; n], None);
    }
    let channel = through
        .into_iter()
        .map(|t| {
            if t == UNREACHED {
                0
            } else {
                let d = WALK_SCALE + (t - best);
                // Integer rounding, so every platform writes the same bytes.
                ((255 * WALK_SCALE + d / 2) / d) as u8
            }
        })
        .collect();
    (channel, Some(best))
}

/// The walk encoding of a query: [`encode_input`]'s three channels, then the walk channel
/// ([`walk_channel`]) as its byte / 255, `4 × height × width` row-major `f32`. Models whose
/// input has four channels read this.
///
/// ```
/// use cnrrt_core::Point;
/// use cnrrt_dataset::{encode_input, encode_input_with_walk};
/// use cnrrt_grid::OccupancyGrid;
/// let g = OccupancyGrid::from_ascii("....\n....").unwrap();
/// let (s, t) = (Point::new(0.0, 0.0), Point::new(3.0, 0.0));
/// let x = encode_input_with_walk(&g, &s, &t);
/// assert_eq!(&x[..24], &encode_input(&g, &s, &t)[..]);
/// assert_eq!((x[24], x[24 + 4]), (1.0, 227.0 / 255.0)); // detour 0, and 2 below it
/// ```
pub fn encode_input_with_walk(grid: &OccupancyGrid, start: &Point, goal: &Point) -> Vec<f32> {
    let mut x = encode_input(grid, start, goal);
    x.extend(
        walk_channel(grid, start, goal)
            .into_iter()
            .map(|q| f32::from(q) / 255.0),
    );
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
