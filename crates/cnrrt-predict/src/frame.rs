//! Fitting a map of any size to the model's input frame, and the prediction back.
use crate::MODEL_SIDE;
use cnrrt_core::Point;
use cnrrt_grid::OccupancyGrid;

/// The widest average band of shortest walks, in cells, that [`FramePolicy::DETAIL`] runs
/// natively (docs/decisions.md, "Maps of any size", for how it was chosen).
pub const DETAIL_BAND: u32 = 30;

/// The thickest obstacles, on average and in cells of the squashed frame, that
/// [`FramePolicy::DETAIL`] runs natively ([`obstacle_thickness`]; docs/decisions.md, "Maps of
/// any size").
pub const DETAIL_THIN: u32 = 2;

/// Frame sides other than 224 are multiples of this: the networks `training/train.py` makes
/// downsample by 32 in all (a stride-2 stem and four poolings, or a stride-4 stem and three).
pub const FRAME_STEP: usize = 32;

/// How a map larger than 224 cells a side is fitted to the network (docs/decisions.md, "Maps
/// of any size"). Maps no larger than 224 are framed the same way by every policy.
///
/// ```
/// use cnrrt_predict::{FramePolicy, ModelFrame};
/// let squash = ModelFrame::with_policy(1024, 1024, FramePolicy::Squash);
/// assert_eq!((squash.frame_width(), squash.scale()), (224, 1024.0 / 224.0));
/// let native = ModelFrame::with_policy(1024, 1024, FramePolicy::Native { max_side: 1024 });
/// assert_eq!((native.frame_width(), native.scale()), (1024, 1.0));
/// let capped = ModelFrame::with_policy(1024, 1024, FramePolicy::Native { max_side: 512 });
/// assert_eq!((capped.frame_width(), capped.scale()), (512, 2.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FramePolicy {
    /// Downscale the map uniformly into one 224 × 224 frame (the first model's policy): one
    /// inference of fixed cost, but a passage narrower than the scale closes.
    Squash,
    /// Run the fully convolutional network at the map's own resolution, on a frame of the
    /// map's size rounded up to [`FRAME_STEP`] (at least 224 a side); a map larger than
    /// `max_side` on a side is downscaled uniformly to fit `max_side`. Inference time grows
    /// with the frame's area.
    Native {
        /// The largest frame side (rounded down to [`FRAME_STEP`], at least 224).
        max_side: usize,
    },
    /// By the map's size: [`FramePolicy::Squash`] for a map no larger than `squash_up_to`
    /// on its longest side, [`FramePolicy::Native`] up to `max_side` above it. Squashing
    /// keeps the whole map in the network's view at a fixed cost; on a large map it closes
    /// the passages the native frame keeps (docs/decisions.md, "Maps of any size").
    BySize {
        /// The longest side still squashed.
        squash_up_to: usize,
        /// The native frame's largest side.
        max_side: usize,
    },
    /// By the map and the query: [`FramePolicy::Native`] up to `max_side` where squashing
    /// would lose detail the query needs, [`FramePolicy::Squash`] otherwise. Two tests, either
    /// of which runs natively:
    /// - *a channelled walk*: the cells on some shortest 4-connected walk from start to goal
    ///   through free cells (the walk channel's peak,
    ///   [`cnrrt_dataset::walk_channel_and_steps`]) number at most `band` times the walk's
    ///   steps, so the band averages at most `band` cells across. In a maze or behind doors
    ///   the walk channel then traces the route, and the network reads the local detail
    ///   along it at full resolution. In open space, as on street maps, many walks tie
    ///   across a wide band, the route depends on what lies beyond the network's view, and
    ///   the squashed frame keeps the whole map in that view;
    /// - *thin obstacles*: the map's obstacles average at most `thin` cells of the squashed
    ///   frame across ([`obstacle_thickness`] over the squashing scale). Squashed, such walls
    ///   become lines one or two frame cells wide whose ends and corners, where the
    ///   waypoints are, move by up to a frame cell.
    ///
    /// `band` or `thin` 0 switches its test off (docs/decisions.md, "Maps of any size").
    Detail {
        /// The native frame's largest side.
        max_side: usize,
        /// The widest average band, in cells, of a channelled walk.
        band: u32,
        /// The thickest mean obstacle, in squashed frame cells, that counts as thin.
        thin: u32,
    },
}

impl Default for FramePolicy {
    /// [`FramePolicy::Squash`]: one inference of fixed cost. [`FramePolicy::AUTO`] covers
    /// more of the optimal path's waypoints on maps above 512 a side, at 5–6.5 × the
    /// inference and with the same planner success (docs/decisions.md, "Maps of any size").
    fn default() -> Self {
        FramePolicy::Squash
    }
}

impl FramePolicy {
    /// [`FramePolicy::Native`] up to 1024 a side (what `native` parses to).
    pub const NATIVE: FramePolicy = FramePolicy::Native { max_side: 1024 };

    /// [`FramePolicy::BySize`], squashing up to 512 a side and native up to 1024 above (what
    /// `auto` parses to).
    pub const AUTO: FramePolicy = FramePolicy::BySize {
        squash_up_to: 512,
        max_side: 1024,
    };

    /// [`FramePolicy::Detail`] up to 1024 a side with a band of [`DETAIL_BAND`] cells and
    /// obstacles of up to [`DETAIL_THIN`] frame cells counted thin (what `detail` parses to).
    pub const DETAIL: FramePolicy = FramePolicy::Detail {
        max_side: 1024,
        band: DETAIL_BAND,
        thin: DETAIL_THIN,
    };

    /// Whether this policy reads the map's [`obstacle_thickness`] (a
    /// [`FramePolicy::Detail`] whose thickness test is on).
    pub fn needs_thickness(self) -> bool {
        matches!(self, FramePolicy::Detail { thin, .. } if thin > 0)
    }

    /// The plain policy this one applies to a map whose longest side is `longest`, before a
    /// query is known ([`FramePolicy::Detail`] squashes then; [`ModelFrame::for_query`]
    /// decides with the query).
    ///
    /// ```
    /// use cnrrt_predict::FramePolicy;
    /// assert_eq!(FramePolicy::AUTO.for_side(512), FramePolicy::Squash);
    /// assert_eq!(FramePolicy::AUTO.for_side(896), FramePolicy::NATIVE);
    /// assert_eq!(FramePolicy::Squash.for_side(896), FramePolicy::Squash);
    /// ```
    pub fn for_side(self, longest: usize) -> FramePolicy {
        match self {
            FramePolicy::BySize {
                squash_up_to,
                max_side,
            } if longest > squash_up_to => FramePolicy::Native { max_side },
            FramePolicy::BySize { .. } | FramePolicy::Detail { .. } => FramePolicy::Squash,
            plain => plain,
        }
    }
}

impl std::fmt::Display for FramePolicy {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FramePolicy::Squash => f.write_str("squash"),
            FramePolicy::Native { max_side } => write!(f, "native:{max_side}"),
            FramePolicy::BySize {
                squash_up_to,
                max_side: 1024,
            } => write!(f, "auto:{squash_up_to}"),
            FramePolicy::BySize {
                squash_up_to,
                max_side,
            } => write!(f, "auto:{squash_up_to}:{max_side}"),
            FramePolicy::Detail {
                max_side: 1024,
                band: DETAIL_BAND,
                thin: DETAIL_THIN,
            } => f.write_str("detail"),
            FramePolicy::Detail {
                max_side,
                band: DETAIL_BAND,
                thin: DETAIL_THIN,
            } => write!(f, "detail:{max_side}"),
            FramePolicy::Detail {
                max_side,
                band,
                thin,
            } => write!(f, "detail:{max_side}:{band}:{thin}"),
        }
    }
}

impl std::str::FromStr for FramePolicy {
    type Err = String;
    /// `squash`, `native` (up to 1024), `native:N`, `auto` (squash up to 512, native up to
    /// 1024 above), `auto:S` (squash up to S), `auto:S:N`, `detail` (native up to 1024 when the
    /// query's shortest walks run in a band of at most 30 cells or the obstacles average at
    /// most 2 squashed cells across, squash otherwise), `detail:N` or `detail:N:B:T` (a band
    /// of up to B cells, obstacles of up to T frame cells; 0 switches a test off).
    ///
    /// ```
    /// use cnrrt_predict::FramePolicy;
    /// for text in ["squash", "native:512", "auto:512", "auto:300:768", "detail:512:20:0"] {
    ///     assert_eq!(text.parse::<FramePolicy>().unwrap().to_string(), text);
    /// }
    /// assert_eq!("auto".parse::<FramePolicy>(), Ok(FramePolicy::AUTO));
    /// assert_eq!("detail".parse::<FramePolicy>(), Ok(FramePolicy::DETAIL));
    /// assert!("auto:100".parse::<FramePolicy>().is_err());
    /// ```
    fn from_str(s: &str) -> Result<Self, String> {
        let bad = || {
            format!(
                "unknown frame policy {s:?}; expected squash, native, native:N, auto, auto:S, \
                 auto:S:N, detail, detail:N or detail:N:B:T (S and N >= 224; B a whole number \
                 of map cells and T of squashed frame cells, 0 to switch that test off)"
            )
        };
        let side = |n: &str| n.parse::<usize>().ok().filter(|&n| n >= MODEL_SIDE);
        let parts: Vec<&str> = s.split(':').collect();
        match parts.as_slice() {
            ["squash"] => Ok(FramePolicy::Squash),
            ["native"] => Ok(FramePolicy::NATIVE),
            ["native", n] => side(n)
                .map(|max_side| FramePolicy::Native { max_side })
                .ok_or_else(bad),
            ["auto"] => Ok(FramePolicy::AUTO),
            ["auto", up_to] => side(up_to)
                .map(|squash_up_to| FramePolicy::BySize {
                    squash_up_to,
                    max_side: 1024,
                })
                .ok_or_else(bad),
            ["auto", up_to, n] => match (side(up_to), side(n)) {
                (Some(squash_up_to), Some(max_side)) => Ok(FramePolicy::BySize {
                    squash_up_to,
                    max_side,
                }),
                _ => Err(bad()),
            },
            ["detail"] => Ok(FramePolicy::DETAIL),
            ["detail", n] => side(n)
                .map(|max_side| FramePolicy::Detail {
                    max_side,
                    band: DETAIL_BAND,
                    thin: DETAIL_THIN,
                })
                .ok_or_else(bad),
            ["detail", n, b, t] => match (side(n), b.parse::<u32>(), t.parse::<u32>()) {
                (Some(max_side), Ok(band), Ok(thin)) => Ok(FramePolicy::Detail {
                    max_side,
                    band,
                    thin,
                }),
                _ => Err(bad()),
            },
            _ => Err(bad()),
        }
    }
}

/// The mean thickness of a grid's obstacles, in cells: twice the occupied cells over their
/// edges with free cells (each edge between an occupied and a free cell, 4-neighbours inside
/// the grid, counts once). A wall `t` cells thick and `L` long has `t·L` cells and `2·L`
/// such edges, so this is `t`; a solid block counts its perimeter only. Only edges inside the
/// grid count, so an obstacle along the map's border (where planners see obstacles too)
/// counts as if it went on past it: a border wall `t` thick counts `2t`. `None` when no
/// occupied cell touches a free one. One pass over the grid, row by row.
///
/// ```
/// use cnrrt_grid::OccupancyGrid;
/// use cnrrt_predict::obstacle_thickness;
/// // A wall 3 cells thick across a 100-cell map: 300 cells, 200 edges with free cells.
/// let wall = OccupancyGrid::from_fn(100, 20, |r, _| (8..11).contains(&r)).unwrap();
/// assert_eq!(obstacle_thickness(&wall), Some(3.0));
/// assert_eq!(obstacle_thickness(&OccupancyGrid::new(10, 10).unwrap()), None);
/// ```
pub fn obstacle_thickness(grid: &OccupancyGrid) -> Option<f64> {
    // Per row, sums of 0/1 bytes in u32 (a row is shorter than 2³²), which the compiler
    // vectorises; a row's edges to the right, then its edges to the row below.
    let ones = |cells: &[bool]| cells.iter().map(|&c| u32::from(c)).sum::<u32>();
    let differ = |a: &[bool], b: &[bool]| {
        a.iter()
            .zip(b)
            .map(|(&x, &y)| u32::from(x ^ y))
            .sum::<u32>()
    };
    let rows: Vec<&[bool]> = grid.cells().chunks_exact(grid.width()).collect();
    let (mut occupied, mut edges) = (0u64, 0u64);
    for (r, row) in rows.iter().enumerate() {
        occupied += u64::from(ones(row));
        edges += u64::from(differ(&row[1..], &row[..row.len() - 1]));
        if let Some(below) = rows.get(r + 1) {
            edges += u64::from(differ(row, below));
        }
    }
    (edges > 0).then(|| 2.0 * occupied as f64 / edges as f64)
}

/// How a `width × height` map sits in the model's input frame.
///
/// - A map no larger than 224 on either side is placed at the top-left of a `224 × 224` frame,
///   unscaled, and the rest of the frame is padded with obstacles — exactly what lies outside a
///   map for a planner, so a small map is predicted without distortion.
/// - A larger map is framed by its [`FramePolicy`]: downscaled uniformly by
///   `k = max(width, height) / side` (aspect kept, then padded). A frame cell is occupied when
///   any map cell it covers is, so thin walls survive (a passage narrower than `k` cells may
///   close: the prediction is guidance only, the planner still checks every edge on the
///   full-resolution grid).
/// - The prediction comes back by nearest neighbour: each map cell takes the frame cell that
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
    frame_width: usize,
    frame_height: usize,
}

impl ModelFrame {
    /// The squashing frame ([`FramePolicy::Squash`]) for a `width × height` map.
    pub fn new(width: usize, height: usize) -> Self {
        Self::with_policy(width, height, FramePolicy::Squash)
    }

    /// The frame `policy` gives a `width × height` map before a query is known: a
    /// [`FramePolicy::Detail`] squashes here, and decides with the query in
    /// [`Self::for_query`] (which the predictor uses).
    pub fn with_policy(width: usize, height: usize, policy: FramePolicy) -> Self {
        let longest = width.max(height) as f64;
        match policy.for_side(width.max(height)) {
            // `for_side` never returns `BySize` or `Detail`.
            FramePolicy::Squash | FramePolicy::BySize { .. } | FramePolicy::Detail { .. } => Self {
                width,
                height,
                scale: (longest / MODEL_SIDE as f64).max(1.0),
                frame_width: MODEL_SIDE,
                frame_height: MODEL_SIDE,
            },
            FramePolicy::Native { max_side } => {
                let max_side = (max_side / FRAME_STEP * FRAME_STEP).max(MODEL_SIDE);
                let scale = (longest / max_side as f64).max(1.0);
                let side = |cells: usize| {
                    let scaled = (cells as f64 / scale).ceil() as usize;
                    scaled.div_ceil(FRAME_STEP).max(1) * FRAME_STEP
                };
                Self {
                    width,
                    height,
                    scale,
                    frame_width: side(width).clamp(MODEL_SIDE, max_side),
                    frame_height: side(height).clamp(MODEL_SIDE, max_side),
                }
            }
        }
    }

    /// The frame `policy` gives the query from `start` to `goal` on `grid` (the planning
    /// grid): [`Self::with_policy`], except that [`FramePolicy::Detail`] reads the query's
    /// walk channel ([`cnrrt_dataset::walk_channel_and_steps`]) and the map's
    /// [`obstacle_thickness`], and decides by [`Self::for_content`].
    ///
    /// ```
    /// use cnrrt_core::Point;
    /// use cnrrt_grid::OccupancyGrid;
    /// use cnrrt_predict::{FramePolicy, ModelFrame};
    /// // Walls 8 rows apart, open at alternate ends: one corridor winds from top to bottom,
    /// // its shortest walks in a band about 7 cells wide, so the query down it runs
    /// // natively (the thickness test switched off: these one-cell walls are thin too).
    /// let band_only = FramePolicy::Detail { max_side: 1024, band: 30, thin: 0 };
    /// let maze = OccupancyGrid::from_fn(448, 448, |r, c| {
    ///     r % 8 == 7 && if r % 16 == 7 { c < 440 } else { c > 7 }
    /// })
    /// .unwrap();
    /// let (s, g) = (Point::new(2.0, 2.0), Point::new(2.0, 445.0));
    /// let frame = ModelFrame::for_query(&maze, &s, &g, band_only);
    /// assert_eq!((frame.frame_width(), frame.scale()), (448, 1.0));
    /// // Across open ground every monotone staircase is a shortest walk: squash.
    /// let open = OccupancyGrid::new(448, 448).unwrap();
    /// let far = Point::new(445.0, 445.0);
    /// let frame = ModelFrame::for_query(&open, &s, &far, FramePolicy::DETAIL);
    /// assert_eq!((frame.frame_width(), frame.scale()), (224, 2.0));
    /// // One-cell posts scattered over open ground: a wide band, but thin obstacles.
    /// let posts = OccupancyGrid::from_fn(448, 448, |r, c| r % 40 == 20 && c % 40 == 20).unwrap();
    /// let frame = ModelFrame::for_query(&posts, &s, &far, FramePolicy::DETAIL);
    /// assert_eq!((frame.frame_width(), frame.scale()), (448, 1.0));
    /// ```
    pub fn for_query(
        grid: &OccupancyGrid,
        start: &Point,
        goal: &Point,
        policy: FramePolicy,
    ) -> Self {
        let (width, height) = (grid.width(), grid.height());
        match policy {
            FramePolicy::Detail { .. } if width.max(height) > MODEL_SIDE => {
                let (walk, steps) = cnrrt_dataset::walk_channel_and_steps(grid, start, goal);
                let thickness = policy.needs_thickness().then(|| obstacle_thickness(grid));
                Self::for_content(width, height, policy, &walk, steps, thickness.flatten())
            }
            _ => Self::with_policy(width, height, policy),
        }
    }

    /// The frame `policy` gives a `width × height` map whose query has the walk channel
    /// `walk` and the fewest start–goal steps `steps` (both from
    /// [`cnrrt_dataset::walk_channel_and_steps`]), and whose obstacles have the mean
    /// `thickness` ([`obstacle_thickness`]). For [`FramePolicy::Detail`]: native when the
    /// cells at the channel's peak (255: on some shortest walk) number at most `band` ×
    /// `steps` (a channelled walk; not when no walk joins start and goal), or when
    /// `thickness` is at most `thin` × the squashing scale (thin obstacles); squashed
    /// otherwise, and for a query whose start and goal share a cell (no walk to follow). Other policies ignore the content. The predictor computes the channel once
    /// for both this and the model's input.
    pub fn for_content(
        width: usize,
        height: usize,
        policy: FramePolicy,
        walk: &[u8],
        steps: Option<u32>,
        thickness: Option<f64>,
    ) -> Self {
        let FramePolicy::Detail {
            max_side,
            band,
            thin,
        } = policy
        else {
            return Self::with_policy(width, height, policy);
        };
        let squash = Self::with_policy(width, height, FramePolicy::Squash);
        // In blocks of 0/1 sums that fit u32 and vectorise.
        let on_shortest: u64 = (walk.chunks(1 << 20))
            .map(|block| u64::from(block.iter().map(|&b| u32::from(b == u8::MAX)).sum::<u32>()))
            .sum();
        let channelled = steps.is_some_and(|steps| {
            band > 0 && steps > 0 && on_shortest <= u64::from(band) * u64::from(steps)
        });
        let thin_obstacles =
            thickness.is_some_and(|t| thin > 0 && t <= f64::from(thin) * squash.scale);
        if squash.scale > 1.0 && (channelled || thin_obstacles) {
            Self::with_policy(width, height, FramePolicy::Native { max_side })
        } else {
            squash
        }
    }

    /// Map cells per frame cell along each axis (1 for maps up to 224 a side).
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// Columns of the frame the network runs on.
    pub fn frame_width(&self) -> usize {
        self.frame_width
    }

    /// Rows of the frame the network runs on.
    pub fn frame_height(&self) -> usize {
        self.frame_height
    }

    /// The frame cell `(row, col)` containing the centre of map cell `(row, col)`.
    pub fn model_cell(&self, row: usize, col: usize) -> (usize, usize) {
        let m = |i: usize, side: usize| (((i as f64 + 0.5) / self.scale) as usize).min(side - 1);
        (m(row, self.frame_height), m(col, self.frame_width))
    }

    /// A map point (cell-centre coordinates) in frame coordinates.
    pub fn to_model(&self, p: &Point) -> Point {
        let m = |v: f64| (v + 0.5) / self.scale - 0.5;
        Point::new(m(p.x), m(p.y))
    }

    /// The map as the network sees it: `frame_width × frame_height`, padding occupied.
    pub fn grid(&self, grid: &OccupancyGrid) -> OccupancyGrid {
        let (fw, fh) = (self.frame_width, self.frame_height);
        let mut occupied = vec![true; fw * fh];
        if self.scale == 1.0 {
            for r in 0..grid.height() {
                let row = &grid.cells()[r * grid.width()..(r + 1) * grid.width()];
                occupied[r * fw..r * fw + grid.width()].copy_from_slice(row);
            }
        } else {
            // Each map cell marks the frame cell holding its centre free or occupied; a frame
            // cell is free only if every map cell in it is free.
            let mut seen = vec![false; fw * fh];
            let mut any_occupied = vec![false; fw * fh];
            let columns = self.frame_columns(grid.width());
            for (r, row) in grid.cells().chunks_exact(grid.width()).enumerate() {
                let base = self.model_cell(r, 0).0 * fw;
                for (&cell, &mc) in row.iter().zip(&columns) {
                    seen[base + mc] = true;
                    any_occupied[base + mc] |= cell;
                }
            }
            for i in 0..occupied.len() {
                occupied[i] = !seen[i] || any_occupied[i];
            }
        }
        OccupancyGrid::from_cells(fw, fh, occupied).expect("a frame no larger than its map or 224")
    }

    /// A map channel (`width × height`, row-major) in the frame: each frame cell takes the
    /// largest value among the map cells whose centres it holds, and 0 where it holds none
    /// (the padding). The predictor frames the walk channel this way, so a passage that
    /// squashing closes in [`Self::grid`] still shows in it.
    ///
    /// ```
    /// use cnrrt_predict::ModelFrame;
    /// let big = ModelFrame::new(448, 448);
    /// let mut channel = vec![0u8; 448 * 448];
    /// channel[448 + 1] = 200; // map cell (1, 1), in frame cell (0, 0)
    /// let framed = big.to_frame_max(&channel);
    /// assert_eq!((framed.len(), framed[0], framed[1]), (224 * 224, 200, 0));
    /// ```
    pub fn to_frame_max(&self, channel: &[u8]) -> Vec<u8> {
        let mut out = vec![0u8; self.frame_width * self.frame_height];
        let columns = self.frame_columns(self.width);
        for (r, row) in channel.chunks_exact(self.width).enumerate() {
            let frame_row = self.model_cell(r, 0).0 * self.frame_width;
            let out_row = &mut out[frame_row..frame_row + self.frame_width];
            for (&v, &mc) in row.iter().zip(&columns) {
                out_row[mc] = out_row[mc].max(v);
            }
        }
        out
    }

    /// A frame channel (`frame_width × frame_height`, row-major) brought back to the map's size.
    pub fn to_map(&self, channel: &[f32]) -> Vec<f32> {
        let mut out = Vec::with_capacity(self.width * self.height);
        let columns = self.frame_columns(self.width);
        let mut previous = None;
        for r in 0..self.height {
            let mr = self.model_cell(r, 0).0;
            if previous == Some(mr) {
                // The map rows of one frame row are equal: copy the one just written.
                let last = out.len() - self.width;
                out.extend_from_within(last..);
            } else {
                let frame_row = &channel[mr * self.frame_width..(mr + 1) * self.frame_width];
                out.extend(columns.iter().map(|&mc| frame_row[mc]));
            }
            previous = Some(mr);
        }
        out
    }

    /// The frame column of each of `width` map columns. [`Self::model_cell`] is separable, so
    /// a whole map is framed with one such lookup and one row per map row, not a division
    /// per cell.
    fn frame_columns(&self, width: usize) -> Vec<usize> {
        (0..width).map(|c| self.model_cell(0, c).1).collect()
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
    fn native_frames_keep_the_resolution_up_to_their_cap() {
        let native = FramePolicy::Native { max_side: 1024 };
        // 300 x 500: frame 320 x 512 at scale 1; the map sits unscaled at the top-left.
        let f = ModelFrame::with_policy(300, 500, native);
        assert_eq!(
            (f.frame_width(), f.frame_height(), f.scale()),
            (320, 512, 1.0)
        );
        let g = OccupancyGrid::from_fn(300, 500, |r, c| (r + c) % 7 == 0).unwrap();
        let m = f.grid(&g);
        for r in 0..512 {
            for c in 0..320 {
                let inside = r < 500 && c < 300;
                let expected = !inside || (r + c) % 7 == 0;
                assert_eq!(m.get(r, c), Some(expected), "({r}, {c})");
            }
        }
        // Small maps: the same 224 frame as squashing.
        assert_eq!(
            ModelFrame::with_policy(100, 50, native),
            ModelFrame::new(100, 50)
        );
        // Above the cap: a uniform downscale to it, rounded to the step.
        let capped = ModelFrame::with_policy(2000, 1000, FramePolicy::Native { max_side: 500 });
        assert_eq!((capped.frame_width(), capped.frame_height()), (480, 256));
        assert_eq!(capped.scale(), 2000.0 / 480.0);
        assert_eq!(capped.model_cell(999, 1999), (239, 479));
    }

    #[test]
    fn frame_policies_parse_and_print() {
        for p in [FramePolicy::Squash, FramePolicy::Native { max_side: 512 }] {
            assert_eq!(p.to_string().parse::<FramePolicy>(), Ok(p));
        }
        assert_eq!("native".parse::<FramePolicy>(), Ok(FramePolicy::NATIVE));
        assert_eq!(FramePolicy::default(), FramePolicy::Squash);
        for bad in ["", "native:100", "native:x", "tiles"] {
            assert!(bad.parse::<FramePolicy>().is_err(), "{bad}");
        }
    }

    #[test]
    fn separable_framing_equals_the_per_cell_definition() {
        // to_map and grid look a row and a column up once each; the definition looks up
        // model_cell for every cell. Odd, unequal sides exercise the rounding.
        for (w, h) in [(1000, 500), (449, 300), (230, 1021), (224, 225)] {
            let f = ModelFrame::new(w, h);
            let (fw, fh) = (f.frame_width, f.frame_height);
            let channel: Vec<f32> = (0..fw * fh).map(|i| i as f32).collect();
            let expected: Vec<f32> = (0..h * w)
                .map(|i| {
                    let (mr, mc) = f.model_cell(i / w, i % w);
                    channel[mr * fw + mc]
                })
                .collect();
            assert_eq!(f.to_map(&channel), expected, "to_map at {w}x{h}");
            let g = OccupancyGrid::from_fn(w, h, |r, c| (r * 7 + c * 13) % 29 == 0).unwrap();
            // Per frame cell: does it hold any map cell, and any occupied one?
            let (mut holds, mut holds_occupied) = (vec![false; fw * fh], vec![false; fw * fh]);
            for i in 0..h * w {
                let (mr, mc) = f.model_cell(i / w, i % w);
                holds[mr * fw + mc] = true;
                holds_occupied[mr * fw + mc] |= g.cells()[i];
            }
            let framed = f.grid(&g);
            for k in 0..fw * fh {
                let occupied = !holds[k] || holds_occupied[k];
                assert_eq!(
                    framed.get(k / fw, k % fw),
                    Some(occupied),
                    "grid at {w}x{h}, cell {k}"
                );
            }
        }
    }

    #[test]
    fn detail_runs_natively_exactly_when_the_shortest_walks_are_channelled() {
        // Rooms of random widths joined by one-cell doors at random rows, some with a second
        // door: the band of shortest walks is narrow where one door decides the route and
        // wider where walks tie. The reference marks the cells on some shortest walk (steps
        // from start plus steps to goal equal to the fewest) by two breadth-first searches
        // of its own.
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut next = |n: usize| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state % n as u64) as usize
        };
        let (mut native_seen, mut squash_seen) = (0, 0);
        for trial in 0..30 {
            let side = if trial % 2 == 0 { 256 } else { 300 };
            let mut blocked = vec![false; side * side];
            let walls = 1 + next(6);
            for k in 1..=walls {
                let col = k * side / (walls + 1);
                let doors = [next(side), next(side)];
                let open = 1 + next(2);
                for r in 0..side {
                    blocked[r * side + col] = !doors[..open].contains(&r);
                }
            }
            let grid = OccupancyGrid::from_cells(side, side, blocked.clone()).unwrap();
            let start = Point::new(0.0, next(side) as f64);
            let goal = Point::new((side - 1) as f64, next(side) as f64);
            // One-cell walls are thin at any scale: the band test alone is checked here.
            let band_only = FramePolicy::Detail {
                max_side: 1024,
                band: DETAIL_BAND,
                thin: 0,
            };
            let frame = ModelFrame::for_query(&grid, &start, &goal, band_only);

            let bfs = |from: usize| {
                let mut steps = vec![usize::MAX; side * side];
                let mut queue = std::collections::VecDeque::from([from]);
                steps[from] = 0;
                while let Some(i) = queue.pop_front() {
                    let (r, c) = (i / side, i % side);
                    let near = [
                        (r > 0).then(|| i - side),
                        (r + 1 < side).then(|| i + side),
                        (c > 0).then(|| i - 1),
                        (c + 1 < side).then(|| i + 1),
                    ];
                    for j in near.into_iter().flatten() {
                        if !blocked[j] && steps[j] == usize::MAX {
                            steps[j] = steps[i] + 1;
                            queue.push_back(j);
                        }
                    }
                }
                steps
            };
            let index = |p: &Point| p.y as usize * side + p.x as usize;
            let (from_start, from_goal) = (bfs(index(&start)), bfs(index(&goal)));
            let best = from_start[index(&goal)];
            let on_shortest = (0..side * side)
                .filter(|&i| {
                    from_start[i] != usize::MAX
                        && from_goal[i] != usize::MAX
                        && from_start[i] + from_goal[i] == best
                })
                .count();
            let expected = if on_shortest <= DETAIL_BAND as usize * best {
                native_seen += 1;
                ModelFrame::with_policy(side, side, FramePolicy::NATIVE)
            } else {
                squash_seen += 1;
                ModelFrame::new(side, side)
            };
            assert_eq!(
                frame, expected,
                "trial {trial}: {on_shortest} cells, {best} steps"
            );
        }
        // Both outcomes occur, so the comparison means something either way.
        assert!(
            native_seen >= 5 && squash_seen >= 5,
            "{native_seen} native, {squash_seen} squashed"
        );
    }

    #[test]
    fn detail_runs_natively_exactly_when_the_obstacles_are_thin() {
        // Horizontal walls `t` rows thick every 40 rows, with a door at alternate ends, on
        // 448 (squashed 2:1) and 896 (4:1) maps. The walls' mean thickness is `t` (the
        // doors' few edges aside), so with the band test off the frame is native exactly
        // when t <= 2 frame cells, i.e. t <= 4 and t <= 8 map cells.
        let thin_only = FramePolicy::Detail {
            max_side: 1024,
            band: 0,
            thin: DETAIL_THIN,
        };
        for side in [448usize, 896] {
            let scale = side as f64 / MODEL_SIDE as f64;
            for t in [1usize, 3, 4, 5, 8, 9, 12] {
                let grid = OccupancyGrid::from_fn(side, side, |r, c| {
                    let (band, door) = (r / 40, c < 20 || c + 20 >= side);
                    r % 40 >= 20 && r % 40 < 20 + t && !(door && (band % 2 == 0) == (c < 20))
                })
                .unwrap();
                let thickness = obstacle_thickness(&grid).unwrap();
                assert!(
                    (thickness - t as f64).abs() < 0.1 * t as f64,
                    "{t}: {thickness}"
                );
                let (s, g) = (Point::new(2.0, 2.0), Point::new(2.0, (side - 3) as f64));
                let frame = ModelFrame::for_query(&grid, &s, &g, thin_only);
                let native = t as f64 <= DETAIL_THIN as f64 * scale;
                assert_eq!(frame.scale() == 1.0, native, "side {side}, walls {t} thick");
            }
        }
    }

    #[test]
    fn obstacle_thickness_counts_cells_over_half_their_free_edges() {
        // A k × k block alone: k² cells, 4k edges, so k / 2; a checkerboard: every edge is
        // between an occupied and a free cell.
        for k in [1usize, 2, 5, 10] {
            let g = OccupancyGrid::from_fn(30, 30, |r, c| {
                (10..10 + k).contains(&r) && (10..10 + k).contains(&c)
            })
            .unwrap();
            assert_eq!(obstacle_thickness(&g), Some(k as f64 / 2.0), "{k}");
        }
        let board = OccupancyGrid::from_fn(4, 4, |r, c| (r + c) % 2 == 0).unwrap();
        // 8 occupied cells, 24 inner edges, all mixed.
        assert_eq!(obstacle_thickness(&board), Some(16.0 / 24.0));
        // Walls that touch the side borders, on an odd width: a row's last cell and the
        // next row's first must not count as neighbours. Two walls 3 and 1 thick across 7
        // columns: 28 cells, 4 × 7 edges with free rows.
        let walls = OccupancyGrid::from_fn(7, 9, |r, _| (2..5).contains(&r) || r == 7).unwrap();
        assert_eq!(obstacle_thickness(&walls), Some(2.0));
        // Alternate cells of a one-row grid of odd width: no wrap to count.
        let row = OccupancyGrid::from_fn(5, 1, |_, c| c % 2 == 0).unwrap();
        assert_eq!(obstacle_thickness(&row), Some(6.0 / 4.0));
        assert_eq!(
            obstacle_thickness(&OccupancyGrid::from_fn(5, 5, |_, _| true).unwrap()),
            None
        );
    }

    #[test]
    fn detail_squashes_what_it_cannot_walk_and_what_is_small() {
        // Start and goal parted by a thick wall: no walk to follow and no thin obstacle.
        let walled = OccupancyGrid::from_fn(448, 448, |_, c| (200..240).contains(&c)).unwrap();
        let (s, g) = (Point::new(10.0, 10.0), Point::new(400.0, 10.0));
        let f = ModelFrame::for_query(&walled, &s, &g, FramePolicy::DETAIL);
        assert_eq!(f, ModelFrame::new(448, 448));
        // Outside the map, or start and goal in one cell: no walk to follow, so squash,
        // where a query through the same maze runs natively.
        let band_only = FramePolicy::Detail {
            max_side: 1024,
            band: DETAIL_BAND,
            thin: 0,
        };
        let maze = OccupancyGrid::from_fn(448, 448, |r, c| {
            r % 8 == 7 && if r % 16 == 7 { c < 440 } else { c > 7 }
        })
        .unwrap();
        let (top, bottom) = (Point::new(2.0, 2.0), Point::new(2.0, 445.0));
        let inside = ModelFrame::for_query(&maze, &top, &bottom, band_only);
        assert_eq!(inside.scale(), 1.0);
        for (a, b) in [(Point::new(-5.0, 2.0), bottom), (top, top)] {
            let f = ModelFrame::for_query(&maze, &a, &b, band_only);
            assert_eq!(f, ModelFrame::new(448, 448), "{a:?} {b:?}");
        }
        // A map no larger than 224, thin walls and all: the one frame every policy gives it.
        let small = OccupancyGrid::from_fn(200, 100, |r, _| r == 50).unwrap();
        let f = ModelFrame::for_query(&small, &s, &Point::new(150.0, 10.0), FramePolicy::DETAIL);
        assert_eq!(f, ModelFrame::new(200, 100));
        // Other policies ignore the content.
        let f = ModelFrame::for_query(&walled, &s, &g, FramePolicy::AUTO);
        assert_eq!(f, ModelFrame::with_policy(448, 448, FramePolicy::AUTO));
    }

    #[test]
    fn detail_policies_parse_and_print() {
        let p = FramePolicy::Detail {
            max_side: 768,
            band: 10,
            thin: 0,
        };
        assert_eq!(p.to_string(), "detail:768:10:0");
        assert_eq!("detail:768:10:0".parse::<FramePolicy>(), Ok(p));
        assert_eq!(
            "detail:512".parse::<FramePolicy>(),
            Ok(FramePolicy::Detail {
                max_side: 512,
                band: DETAIL_BAND,
                thin: DETAIL_THIN,
            })
        );
        assert_eq!(FramePolicy::DETAIL.to_string(), "detail");
        for bad in [
            "detail:100",
            "detail:512:10",
            "detail:512:-1:2",
            "detail:512:x:2",
            "detail:512:10:2:1",
            "walk",
        ] {
            assert!(bad.parse::<FramePolicy>().is_err(), "{bad}");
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
