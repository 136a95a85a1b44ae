//! Seeded procedural maps like the paper's benchmark environments (paper §4.1).
//!
//! A map is a 224×224 grid with random convex polygons (rotated rectangles, random convex
//! n-gons) and concave ones (L, U and T shapes and star-like polygons), at three densities.
//! Each map comes with start–goal pairs that are valid on the grid inflated by the margin,
//! reachable from each other under the validity rule (docs/conventions.md), at least
//! [`GeneratorOptions::min_distance`] apart, and not in direct sight of each other.
//!
//! Everything is a function of the seed: [`SeededRng`] for the stream and `libm` for the
//! trigonometry, so the same seed gives the same map, byte for byte, on any machine.
use crate::{OccupancyGrid, Regions};
use cnrrt_core::{Point, SeededRng, Validity};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::fmt;
use std::str::FromStr;

/// How cluttered a generated map is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Density {
    /// Open space with a few widely spaced obstacles.
    Sparse,
    /// Typical clutter.
    Medium,
    /// Many obstacles and narrow passages (paper Fig. 8).
    Hard,
}

impl Density {
    /// All three, from sparse to hard.
    pub const ALL: [Density; 3] = [Density::Sparse, Density::Medium, Density::Hard];

    /// The lowercase name used in files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Density::Sparse => "sparse",
            Density::Medium => "medium",
            Density::Hard => "hard",
        }
    }

    /// `(obstacles, smallest size, largest size)` in cells for a 224-cell map; scaled with
    /// the map for other sizes.
    fn clutter(self) -> (usize, f64, f64) {
        match self {
            Density::Sparse => (10, 24.0, 42.0),
            Density::Medium => (22, 20.0, 36.0),
            Density::Hard => (46, 18.0, 32.0),
        }
    }
}

impl fmt::Display for Density {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A density name that is not `sparse`, `medium` or `hard`.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown density {0:?}; expected sparse, medium or hard")]
pub struct UnknownDensity(pub String);

impl FromStr for Density {
    type Err = UnknownDensity;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "sparse" => Ok(Density::Sparse),
            "medium" => Ok(Density::Medium),
            "hard" => Ok(Density::Hard),
            other => Err(UnknownDensity(other.to_string())),
        }
    }
}

/// Generator settings; [`Default`] is the paper's benchmark setting.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GeneratorOptions {
    /// Map width in cells (224).
    pub width: usize,
    /// Map height in cells (224).
    pub height: usize,
    /// Safety margin `r_c` the start and goal must be valid under (2.0, the workspace default).
    pub margin: f64,
    /// Smallest Euclidean start–goal distance, in cells: 0.45 of the map's diagonal (142.5
    /// cells on 224×224), so every query crosses most of the map.
    pub min_distance: f64,
    /// Whether a pair in direct sight (a valid straight segment) is rejected (`true`): such a
    /// query is solved by its first sample and measures nothing.
    pub reject_visible: bool,
}

impl Default for GeneratorOptions {
    fn default() -> Self {
        Self {
            width: 224,
            height: 224,
            margin: crate::DEFAULT_MARGIN,
            min_distance: 0.45 * (224.0f64 * 224.0 * 2.0).sqrt(),
            reject_visible: true,
        }
    }
}

/// Why no map could be generated.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum GenerateError {
    /// The options are unusable (size, margin or distance).
    #[error("generator option {field} = {value}: {expected}")]
    InvalidOption {
        /// The option's name.
        field: &'static str,
        /// Its value.
        value: String,
        /// What was expected.
        expected: &'static str,
    },
    /// No map with a valid, reachable, distant pair was found in the attempts allowed.
    #[error(
        "no {density} map with a start-goal pair at least {min_distance} cells apart after {attempts} attempts; lower min_distance or the margin"
    )]
    NoValidPair {
        /// The density asked for.
        density: Density,
        /// The distance asked for.
        min_distance: f64,
        /// Maps tried.
        attempts: usize,
    },
    /// No map of a family with a valid, reachable, distant pair was found.
    #[error(
        "no {family} map with a start-goal pair at least {min_distance} cells apart after {attempts} attempts; lower min_distance or the margin"
    )]
    NoFamilyPair {
        /// The family asked for.
        family: &'static str,
        /// The distance asked for.
        min_distance: f64,
        /// Maps tried.
        attempts: usize,
    },
}

/// A generated map and one start–goal query on it.
#[derive(Clone, Debug, PartialEq)]
pub struct GeneratedMap {
    /// The raw obstacles (not inflated).
    pub raw: OccupancyGrid,
    /// The planning grid: `raw` inflated by the margin.
    pub planning: OccupancyGrid,
    /// The density asked for.
    pub density: Density,
    /// The seed asked for.
    pub seed: u64,
    /// Start, a free cell centre of the planning grid.
    pub start: Point,
    /// Goal, reachable from the start.
    pub goal: Point,
    /// The margin the pair is valid under.
    pub margin: f64,
}

/// Maps tried per call before giving up (each try uses the next part of the seed's stream).
pub(crate) const MAP_ATTEMPTS: usize = 64;
/// Random pairs tried per map.
const PAIR_ATTEMPTS: usize = 400;

/// A map of `density` for `seed`, with one start–goal pair.
///
/// ```
/// use cnrrt_grid::generate::{generate_map, Density, GeneratorOptions};
/// let a = generate_map(Density::Medium, 7, &GeneratorOptions::default()).unwrap();
/// let b = generate_map(Density::Medium, 7, &GeneratorOptions::default()).unwrap();
/// assert_eq!(a, b);
/// assert_eq!((a.raw.width(), a.raw.height()), (224, 224));
/// assert!((a.goal - a.start).norm() >= GeneratorOptions::default().min_distance);
/// ```
pub fn generate_map(
    density: Density,
    seed: u64,
    options: &GeneratorOptions,
) -> Result<GeneratedMap, GenerateError> {
    check_options(options)?;
    let mut rng = SeededRng::new(seed ^ density_salt(density));
    let (w, h) = (options.width, options.height);
    let drawn = draw_with_query(&mut rng, options, |r| Some(obstacles(density, w, h, r)))?;
    let Drawn {
        raw,
        planning,
        start,
        goal,
    } = drawn.ok_or(GenerateError::NoValidPair {
        density,
        min_distance: options.min_distance,
        attempts: MAP_ATTEMPTS,
    })?;
    Ok(GeneratedMap {
        raw,
        planning,
        density,
        seed,
        start,
        goal,
        margin: options.margin,
    })
}

/// A drawn map and its first query.
pub(crate) struct Drawn {
    pub(crate) raw: OccupancyGrid,
    pub(crate) planning: OccupancyGrid,
    pub(crate) start: Point,
    pub(crate) goal: Point,
}

/// Draws up to [`MAP_ATTEMPTS`] maps with `draw`, each from the next fork of `rng` and its
/// pairs from the fork after, until one has a query meeting `options`; `None` when none has
/// one or `draw` has no map. The benchmark maps and the families share this stream layout,
/// so changing it changes every committed map.
pub(crate) fn draw_with_query(
    rng: &mut SeededRng,
    options: &GeneratorOptions,
    draw: impl Fn(&mut SeededRng) -> Option<OccupancyGrid>,
) -> Result<Option<Drawn>, GenerateError> {
    for _ in 0..MAP_ATTEMPTS {
        let Some(raw) = draw(&mut rng.fork()) else {
            break;
        };
        let planning = raw
            .inflate(options.margin)
            .map_err(|_| GenerateError::InvalidOption {
                field: "margin",
                value: options.margin.to_string(),
                expected: "a finite number of cells >= 0",
            })?;
        if let Some((start, goal)) = sample_pairs(&planning, 1, options, &mut rng.fork()).pop() {
            return Ok(Some(Drawn {
                raw,
                planning,
                start,
                goal,
            }));
        }
    }
    Ok(None)
}

/// Up to `count` distinct start–goal pairs on `planning` meeting `options` (valid,
/// reachable, at least `min_distance` apart, not in direct sight when asked), drawn from
/// `rng`; fewer when the map does not have them.
///
/// ```
/// use cnrrt_core::SeededRng;
/// use cnrrt_grid::generate::{generate_map, sample_pairs, Density, GeneratorOptions};
/// let opts = GeneratorOptions::default();
/// let map = generate_map(Density::Sparse, 1, &opts).unwrap();
/// let pairs = sample_pairs(&map.planning, 10, &opts, &mut SeededRng::new(5));
/// assert_eq!(pairs.len(), 10);
/// ```
pub fn sample_pairs(
    planning: &OccupancyGrid,
    count: usize,
    options: &GeneratorOptions,
    rng: &mut SeededRng,
) -> Vec<(Point, Point)> {
    let regions = Regions::new(planning);
    let Some(main) = regions.largest() else {
        return Vec::new();
    };
    // Draw from the largest region only: a pair there is reachable by construction.
    let free: Vec<(usize, usize)> = (0..planning.height())
        .flat_map(|r| (0..planning.width()).map(move |c| (r, c)))
        .filter(|&cell| regions.label(cell) == Some(main))
        .collect();
    let mut pairs: Vec<(Point, Point)> = Vec::with_capacity(count);
    if free.len() < 2 {
        return pairs;
    }
    for _ in 0..PAIR_ATTEMPTS * count.max(1) {
        if pairs.len() == count {
            break;
        }
        let (a, b) = (free[rng.index(free.len())], free[rng.index(free.len())]);
        let (start, goal) = (
            OccupancyGrid::cell_center(a.0, a.1),
            OccupancyGrid::cell_center(b.0, b.1),
        );
        if (goal - start).norm() < options.min_distance {
            continue;
        }
        if options.reject_visible && planning.is_valid_segment(&start, &goal) {
            continue;
        }
        if pairs.iter().any(|&(s, g)| s == start && g == goal) {
            continue;
        }
        pairs.push((start, goal));
    }
    pairs
}

/// Rejects options no map can be made with (size, margin, distance).
pub(crate) fn check_options(o: &GeneratorOptions) -> Result<(), GenerateError> {
    let bad = |field, value: String, expected| {
        Err(GenerateError::InvalidOption {
            field,
            value,
            expected,
        })
    };
    if o.width < 8 || o.height < 8 || o.width * o.height > crate::MAX_CELLS {
        return bad(
            "size",
            format!("{}x{}", o.width, o.height),
            "at least 8x8 and at most MAX_CELLS cells",
        );
    }
    if !o.margin.is_finite() || o.margin < 0.0 {
        return bad(
            "margin",
            o.margin.to_string(),
            "a finite number of cells >= 0",
        );
    }
    if !o.min_distance.is_finite() || o.min_distance < 0.0 {
        return bad(
            "min_distance",
            o.min_distance.to_string(),
            "a finite number of cells >= 0",
        );
    }
    Ok(())
}

/// Keeps the three densities' streams apart for the same seed.
fn density_salt(d: Density) -> u64 {
    match d {
        Density::Sparse => 0x5350_4152_5345_0000,
        Density::Medium => 0x4d45_4449_554d_0000,
        Density::Hard => 0x4841_5244_0000_0000,
    }
}

/// A simple polygon, vertices in order.
type Polygon = Vec<Point>;

/// The raw obstacle grid: `density`'s number of random shapes.
fn obstacles(density: Density, w: usize, h: usize, rng: &mut SeededRng) -> OccupancyGrid {
    let (count, lo, hi) = density.clutter();
    let scale = (w.min(h) as f64) / 224.0;
    let count = ((count as f64) * scale * scale).round().max(1.0) as usize;
    let mut grid = OccupancyGrid::new(w, h).expect("size checked by check_options");
    for _ in 0..count {
        let size = rng.uniform(lo, hi) * scale;
        let center = Point::new(rng.uniform(0.0, w as f64), rng.uniform(0.0, h as f64));
        let angle = rng.uniform(0.0, PI);
        let shape = Shape::ALL[rng.index(Shape::ALL.len())];
        draw_shape(&mut grid, shape, size, center, angle, rng);
    }
    grid
}

/// The generator's obstacle shapes: two convex kinds and four concave ones.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Shape {
    /// A rectangle with an aspect ratio up to 1:3 (convex).
    Rectangle,
    /// A polygon of 3 to 8 vertices on an ellipse (convex).
    ConvexPolygon,
    /// A vertical bar with a foot (concave).
    L,
    /// Two uprights on a base (concave).
    U,
    /// A top bar on a stem (concave).
    T,
    /// A star of 4 to 7 points (concave).
    Star,
}

impl Shape {
    /// All six, in the order the generator indexes them (part of the seeded stream: do not
    /// reorder).
    pub const ALL: [Shape; 6] = [
        Shape::Rectangle,
        Shape::ConvexPolygon,
        Shape::L,
        Shape::U,
        Shape::T,
        Shape::Star,
    ];

    /// Whether every obstacle of this shape is convex.
    pub fn is_convex(self) -> bool {
        matches!(self, Shape::Rectangle | Shape::ConvexPolygon)
    }
}

/// Occupies one random obstacle of `shape` on `grid`: about `size` cells across, rotated by
/// `angle` (radians) about `center`; its proportions come from `rng`. A cell is occupied when
/// its centre lies inside; the parts off the map are clipped.
///
/// ```
/// use cnrrt_core::{Point, SeededRng};
/// use cnrrt_grid::OccupancyGrid;
/// use cnrrt_grid::generate::{draw_shape, Shape};
/// let mut grid = OccupancyGrid::new(64, 64).unwrap();
/// let mut rng = SeededRng::new(1);
/// draw_shape(&mut grid, Shape::Star, 30.0, Point::new(32.0, 32.0), 0.3, &mut rng);
/// assert!(grid.occupied_count() > 100);
/// ```
pub fn draw_shape(
    grid: &mut OccupancyGrid,
    shape: Shape,
    size: f64,
    center: Point,
    angle: f64,
    rng: &mut SeededRng,
) {
    for poly in shape_of(shape, rng, size) {
        let placed: Polygon = poly.iter().map(|p| place(p, angle, &center)).collect();
        fill_polygon(grid, &placed);
    }
}

/// Rotate by `angle` and move to `center` (libm trigonometry: the same bits everywhere).
fn place(p: &Point, angle: f64, center: &Point) -> Point {
    let (s, c) = (libm::sin(angle), libm::cos(angle));
    Point::new(center.x + c * p.x - s * p.y, center.y + s * p.x + c * p.y)
}

fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Polygon {
    vec![
        Point::new(x0, y0),
        Point::new(x1, y0),
        Point::new(x1, y1),
        Point::new(x0, y1),
    ]
}

/// One random obstacle of `shape` around the origin, about `size` cells across, as polygons
/// whose union is the shape.
fn shape_of(shape: Shape, rng: &mut SeededRng, size: f64) -> Vec<Polygon> {
    let half = size / 2.0;
    // Bar thickness of the concave shapes: thick enough to stay a wall after rasterising.
    let t = (size * rng.uniform(0.22, 0.35)).max(3.0);
    match shape {
        // Rotated rectangle (convex), aspect up to 1:3.
        Shape::Rectangle => {
            let aspect = rng.uniform(0.33, 1.0);
            vec![rect(-half, -half * aspect, half, half * aspect)]
        }
        // Random convex polygon: 3 to 8 vertices on an ellipse.
        Shape::ConvexPolygon => {
            let n = 3 + rng.index(6);
            let squash = rng.uniform(0.5, 1.0);
            // Evenly spread angles with jitter: convex (sorted on an ellipse) and never a sliver.
            let step = 2.0 * PI / n as f64;
            let phase = rng.uniform(0.0, step);
            let angles: Vec<f64> = (0..n)
                .map(|k| phase + step * (k as f64 + rng.uniform(-0.35, 0.35)))
                .collect();
            vec![
                angles
                    .iter()
                    .map(|&a| Point::new(half * libm::cos(a), half * squash * libm::sin(a)))
                    .collect(),
            ]
        }
        // L: a vertical bar and a horizontal foot.
        Shape::L => vec![
            rect(-half, -half, -half + t, half),
            rect(-half, half - t, half, half),
        ],
        // U: two uprights and a base.
        Shape::U => vec![
            rect(-half, -half, -half + t, half),
            rect(half - t, -half, half, half),
            rect(-half, half - t, half, half),
        ],
        // T: a top bar and a stem.
        Shape::T => vec![
            rect(-half, -half, half, -half + t),
            rect(-t / 2.0, -half, t / 2.0, half),
        ],
        // Star-like: alternating outer and inner radii.
        Shape::Star => {
            let points = 4 + rng.index(4);
            let inner = rng.uniform(0.35, 0.55);
            let phase = rng.uniform(0.0, PI);
            vec![
                (0..2 * points)
                    .map(|k| {
                        let a = phase + PI * k as f64 / points as f64;
                        let r = if k % 2 == 0 { half } else { half * inner };
                        Point::new(r * libm::cos(a), r * libm::sin(a))
                    })
                    .collect(),
            ]
        }
    }
}

/// Occupy every cell whose centre lies inside `poly` (even–odd rule, half-open edges).
fn fill_polygon(grid: &mut OccupancyGrid, poly: &[Point]) {
    let (w, h) = (grid.width() as f64, grid.height() as f64);
    let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
    for p in poly {
        x0 = x0.min(p.x);
        y0 = y0.min(p.y);
        x1 = x1.max(p.x);
        y1 = y1.max(p.y);
    }
    let c0 = x0.ceil().max(0.0) as usize;
    let r0 = y0.ceil().max(0.0) as usize;
    let c1 = x1.floor().min(w - 1.0);
    let r1 = y1.floor().min(h - 1.0);
    if c1 < 0.0 || r1 < 0.0 {
        return;
    }
    for r in r0..=r1 as usize {
        for c in c0..=c1 as usize {
            if inside(poly, c as f64, r as f64) {
                *grid.get_mut(r, c).expect("clamped to the map") = true;
            }
        }
    }
}

fn inside(poly: &[Point], x: f64, y: f64) -> bool {
    let mut odd = false;
    let n = poly.len();
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        if (a.y > y) != (b.y > y) {
            let cross_x = a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y);
            if x < cross_x {
                odd = !odd;
            }
        }
    }
    odd
}

/// One entry of `fixtures/maps/scenarios.json` (docs/conventions.md "Scenario files"), plus
/// the seed that regenerates the map.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Scenario {
    /// The map file, relative to the scenario file's folder.
    pub map: String,
    /// The map's density.
    pub density: Density,
    /// `[x, y]`.
    pub start: [f64; 2],
    /// `[x, y]`.
    pub goal: [f64; 2],
    /// Safety margin `r_c` in cells.
    pub margin: f64,
    /// The generator seed (absent for maps not made by the generator).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
}

impl GeneratedMap {
    /// This map's scenario entry, naming the map file `map`.
    pub fn scenario(&self, map: impl Into<String>) -> Scenario {
        Scenario {
            map: map.into(),
            density: self.density,
            start: [self.start.x, self.start.y],
            goal: [self.goal.x, self.goal.y],
            margin: self.margin,
            seed: Some(self.seed),
        }
    }
}

/// The committed benchmark set: `(density, seed, file)` for the 6 + 6 + 6 maps of
/// `fixtures/maps/`, file names relative to that folder.
///
/// ```
/// let set = cnrrt_grid::generate::benchmark_set();
/// assert_eq!(set.len(), 18);
/// assert_eq!(set[0].2, "sparse/map1.png");
/// ```
pub fn benchmark_set() -> Vec<(Density, u64, String)> {
    let mut set = Vec::new();
    for (d, density) in Density::ALL.into_iter().enumerate() {
        for i in 1..=6u64 {
            let seed = 100 * (d as u64 + 1) + i;
            set.push((density, seed, format!("{}/map{i}.png", density.name())));
        }
    }
    set
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn even_odd_fill_matches_the_polygon() {
        let mut g = OccupancyGrid::new(10, 10).unwrap();
        fill_polygon(&mut g, &rect(1.5, 2.5, 4.5, 5.5));
        // Centres with x in 2..=4 and y in 3..=5.
        assert_eq!(g.occupied_count(), 9);
        assert_eq!(g.get(3, 2), Some(true));
        assert_eq!(g.get(2, 2), Some(false));
        // Off the map: clipped, no panic.
        fill_polygon(&mut g, &rect(-20.0, -20.0, -5.0, -5.0));
        fill_polygon(&mut g, &rect(8.5, 8.5, 30.0, 30.0));
        assert_eq!(g.occupied_count(), 9 + 1);
    }
}
