//! The one input encoding and the two label masks, shared by the dataset, the Python
//! training code (`training/`) and the Rust predictor.
use cnrrt_core::Point;
use cnrrt_grid::{
    OCTILE_STRAIGHT, OccupancyGrid, UNREACHED, grid_octile_field, grid_step_field, segment_cells,
};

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
    detour_channel(grid, start, goal, grid_step_field, 1)
}

/// The octile walk channel of a query, row-major, one byte a cell: [`walk_channel`] with
/// 8-connected walks ([`cnrrt_grid::grid_octile_field`]: a straight step costs
/// [`OCTILE_STRAIGHT`], a diagonal one [`cnrrt_grid::OCTILE_DIAGONAL`], about √2 times as
/// much).
///
/// A cell's detour `e` is its least start–goal cost through it less the least cost over the
/// cells, in straight steps (the cost / [`OCTILE_STRAIGHT`]), and its byte is
/// `round(255 · WALK_SCALE / (WALK_SCALE + e))`, as in the 4-connected channel. That one
/// ties every staircase through a street grid; this one keeps 255 for a narrower band round
/// the diagonal, nearer the Euclidean path (docs/dataset.md). Unreached cells are 0.
///
/// ```
/// use cnrrt_core::Point;
/// use cnrrt_dataset::{octile_walk_channel, walk_channel};
/// use cnrrt_grid::OccupancyGrid;
/// let g = OccupancyGrid::from_ascii("....\n....\n....").unwrap();
/// let (s, t) = (Point::new(0.0, 0.0), Point::new(2.0, 2.0));
/// // Every cell of the square lies on a shortest 4-connected walk, only the diagonal on
/// // an octile one.
/// assert!(walk_channel(&g, &s, &t).chunks(4).all(|row| row[..3] == [255; 3]));
/// let q = octile_walk_channel(&g, &s, &t);
/// assert_eq!((q[0], q[5], q[10]), (255, 255, 255));
/// assert!(q[1] < 255 && q[2] < q[1]);
/// ```
pub fn octile_walk_channel(grid: &OccupancyGrid, start: &Point, goal: &Point) -> Vec<u8> {
    detour_channel(grid, start, goal, grid_octile_field, OCTILE_STRAIGHT).0
}

/// The detour channel of two cost fields from the start's and the goal's cells, their costs
/// in units of `unit` per straight step, and the least start–goal cost in straight steps.
fn detour_channel(
    grid: &OccupancyGrid,
    start: &Point,
    goal: &Point,
    field: impl Fn(&OccupancyGrid, (usize, usize)) -> Vec<u32>,
    unit: u32,
) -> (Vec<u8>, Option<u32>) {
    let n = grid.width() * grid.height();
    let (Some(s), Some(g)) = (grid.cell_of(start), grid.cell_of(goal)) else {
        return (vec![0; n], None);
    };
    let from_goal = field(grid, g);
    let scale = u64::from(WALK_SCALE * unit);
    // The start–goal cost through each cell, in place and in 32 bits, one pass over the
    // cells (the channel at 224² is bound by memory). An occupied start or goal begins its
    // own walk but is 0 like every occupied cell.
    let mut through = field(grid, s);
    let mut overflow = false;
    for ((t, &b), &occupied) in through.iter_mut().zip(&from_goal).zip(grid.cells()) {
        *t = if *t == UNREACHED || b == UNREACHED || occupied {
            UNREACHED
        } else if let Some(c) = t.checked_add(b).filter(|&c| c != UNREACHED) {
            c
        } else {
            overflow = true;
            UNREACHED
        };
    }
    let (channel, best) = if overflow {
        // Two 4-connected counts always fit; two octile costs may not, on a map of millions
        // of cells whose one cheapest walk covers most of them. Then in 64 bits (a single
        // octile cost past 32 bits is clamped by grid_octile_field).
        let from_start = field(grid, s);
        let wide: Vec<Option<u64>> = (0..n)
            .map(|i| {
                let (a, b) = (from_start[i], from_goal[i]);
                (a != UNREACHED && b != UNREACHED && !grid.cells()[i])
                    .then(|| u64::from(a) + u64::from(b))
            })
            .collect();
        let best = wide.iter().flatten().copied().min();
        let bytes = wide
            .iter()
            .map(|t| t.map_or(0, |t| detour_byte(t - best.unwrap_or(t), scale)))
            .collect();
        (bytes, best)
    } else {
        let Some(best) = through.iter().copied().min().filter(|&b| b != UNREACHED) else {
            return (vec![0; n], None);
        };
        let bytes = through
            .into_iter()
            .map(|t| {
                if t == UNREACHED {
                    0
                } else {
                    detour_byte(u64::from(t - best), scale)
                }
            })
            .collect();
        (bytes, Some(u64::from(best)))
    };
    // The least cost in straight steps; exact for the 4-connected walk (unit 1).
    (
        channel,
        best.and_then(|b| u32::try_from(b / u64::from(unit)).ok()),
    )
}

/// `round(255 · scale / (scale + detour))` in integers, so every platform writes the same
/// bytes; 0 once the detour passes 510 · scale, where the byte rounds to 0.
#[inline]
fn detour_byte(detour: u64, scale: u64) -> u8 {
    if detour > 510 * scale {
        return 0;
    }
    // Fits 32 bits: 255 · scale + d / 2 is at most 511 · scale, scale at most 16 · 70.
    let (scale, d) = (scale as u32, (scale + detour) as u32);
    ((255 * scale + d / 2) / d) as u8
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

/// Input channels of the octile walk encoding ([`encode_input_with_octile_walk`]): the four
/// of [`encode_input_with_walk`] and the octile walk channel ([`octile_walk_channel`]).
pub const OCTILE_WALK_CHANNELS: usize = 5;

/// The octile walk encoding of a query: [`encode_input_with_walk`]'s four channels, then the
/// octile walk channel ([`octile_walk_channel`]) as its byte / 255, `5 × height × width`
/// row-major `f32`. Models whose input has five channels read this.
///
/// ```
/// use cnrrt_core::Point;
/// use cnrrt_dataset::{encode_input_with_octile_walk, encode_input_with_walk};
/// use cnrrt_grid::OccupancyGrid;
/// let g = OccupancyGrid::from_ascii("....\n....").unwrap();
/// let (s, t) = (Point::new(0.0, 0.0), Point::new(3.0, 0.0));
/// let x = encode_input_with_octile_walk(&g, &s, &t);
/// assert_eq!(&x[..32], &encode_input_with_walk(&g, &s, &t)[..]);
/// assert_eq!(x.len(), 5 * 8);
/// assert_eq!(x[32], 1.0); // the start's cell is on the shortest octile walk
/// ```
pub fn encode_input_with_octile_walk(
    grid: &OccupancyGrid,
    start: &Point,
    goal: &Point,
) -> Vec<f32> {
    let mut x = encode_input_with_walk(grid, start, goal);
    x.extend(
        octile_walk_channel(grid, start, goal)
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Costs of 2³¹ and more, whose sums leave 32 bits, give the bytes the same detours give
    /// at small costs: the 64-bit path measures from the same least cost.
    #[test]
    fn detours_of_costs_past_32_bits_match_small_ones() {
        fn field(base: u32) -> impl Fn(&OccupancyGrid, (usize, usize)) -> Vec<u32> {
            move |g, from| {
                (0..g.width())
                    .map(|c| base + 70 * c.abs_diff(from.1) as u32)
                    .collect()
            }
        }
        let g = OccupancyGrid::from_ascii("....").unwrap();
        let (s, t) = (Point::new(1.0, 0.0), Point::new(2.0, 0.0));
        let expected = (vec![227, 255, 255, 227], Some(1));
        assert_eq!(detour_channel(&g, &s, &t, field(0), 70), expected);
        let (bytes, _) = detour_channel(&g, &s, &t, field(1 << 31), 70);
        assert_eq!(bytes, expected.0);
    }
}
