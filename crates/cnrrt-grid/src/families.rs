//! Seeded map families unlike the benchmark generator's polygons: thin walls, mazes, curved
//! obstacles, rooms joined by doors, and crops of real city maps. They are where a planner
//! tuned on polygons is tested (the reliability issue; `fixtures/families/`).
//!
//! Like [`crate::generate`], everything is a function of the seed: the same seed gives the
//! same map, byte for byte, on any machine (the trigonometry is `libm`'s).
use crate::OccupancyGrid;
use crate::generate::{
    Drawn, GenerateError, GeneratorOptions, MAP_ATTEMPTS, check_options, draw_with_query,
};
use cnrrt_core::{Point, SeededRng};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::fmt;
use std::str::FromStr;

/// A family of maps.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Family {
    /// Long walls 1–3 cells thick, each spanning most of the map with a gap at one end (a
    /// serpentine), plus a few short walls.
    ThinWalls,
    /// A maze on a grid of 28–37-cell cells, walls 1–3 cells thick, with a few extra
    /// openings so that more than one way exists.
    Maze,
    /// Discs, rotated ellipses and smooth blobs.
    Curved,
    /// Rooms made by recursive division, walls 2–3 cells thick, each wall with one door of
    /// 10–16 cells, and some furniture.
    Rooms,
    /// A 224×224 crop of a real city map (Moving AI street maps), at a random offset and
    /// in one of the 8 orientations of the square ([`city_crop`]), or turned by any angle
    /// ([`rotated_city_crop`]).
    CityCrop,
}

impl Family {
    /// The four families drawn from nothing but the seed (the city crops need a source map).
    pub const SYNTHETIC: [Family; 4] = [
        Family::ThinWalls,
        Family::Maze,
        Family::Curved,
        Family::Rooms,
    ];

    /// The kebab-case name used in files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Family::ThinWalls => "thin-walls",
            Family::Maze => "maze",
            Family::Curved => "curved",
            Family::Rooms => "rooms",
            Family::CityCrop => "city-crop",
        }
    }

    fn salt(self) -> u64 {
        match self {
            Family::ThinWalls => 0x5448_494e_0000_0001,
            Family::Maze => 0x4d41_5a45_0000_0002,
            Family::Curved => 0x4355_5256_0000_0003,
            Family::Rooms => 0x524f_4f4d_0000_0004,
            Family::CityCrop => 0x4349_5459_0000_0005,
        }
    }
}

impl fmt::Display for Family {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A family name that is none of [`Family`]'s.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown map family {0:?}; expected thin-walls, maze, curved, rooms or city-crop")]
pub struct UnknownFamily(pub String);

impl FromStr for Family {
    type Err = UnknownFamily;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        [
            Family::ThinWalls,
            Family::Maze,
            Family::Curved,
            Family::Rooms,
            Family::CityCrop,
        ]
        .into_iter()
        .find(|f| f.name() == s)
        .ok_or_else(|| UnknownFamily(s.to_string()))
    }
}

/// A generated family map with one start–goal query (valid under the margin, reachable, far
/// apart and out of direct sight, as [`crate::generate::sample_pairs`] draws them).
#[derive(Clone, Debug, PartialEq)]
pub struct FamilyMap {
    /// The raw obstacles.
    pub raw: OccupancyGrid,
    /// `raw` inflated by the margin.
    pub planning: OccupancyGrid,
    /// The family.
    pub family: Family,
    /// The seed asked for.
    pub seed: u64,
    /// Start (a free cell centre of the planning grid).
    pub start: Point,
    /// Goal, reachable from the start.
    pub goal: Point,
    /// The margin.
    pub margin: f64,
}

/// One entry of a family's `scenarios.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FamilyScenario {
    /// The map file, relative to the scenario file's folder.
    pub map: String,
    /// The family.
    pub family: Family,
    /// `[x, y]`.
    pub start: [f64; 2],
    /// `[x, y]`.
    pub goal: [f64; 2],
    /// Safety margin in cells.
    pub margin: f64,
    /// The seed that regenerates the map.
    pub seed: u64,
}

impl FamilyMap {
    /// This map's scenario entry, naming the map file `map`.
    pub fn scenario(&self, map: impl Into<String>) -> FamilyScenario {
        FamilyScenario {
            map: map.into(),
            family: self.family,
            start: [self.start.x, self.start.y],
            goal: [self.goal.x, self.goal.y],
            margin: self.margin,
            seed: self.seed,
        }
    }
}

/// A map of a synthetic `family` for `seed` (224×224 with [`GeneratorOptions::default`]).
/// [`Family::CityCrop`] needs a source map: use [`city_crop`].
///
/// ```
/// use cnrrt_grid::families::{generate_family_map, Family};
/// use cnrrt_grid::generate::GeneratorOptions;
/// let opts = GeneratorOptions::default();
/// let a = generate_family_map(Family::Maze, 3, &opts).unwrap();
/// assert_eq!(a, generate_family_map(Family::Maze, 3, &opts).unwrap());
/// assert!((a.goal - a.start).norm() >= opts.min_distance);
/// assert!(generate_family_map(Family::CityCrop, 3, &opts).is_err());
/// ```
pub fn generate_family_map(
    family: Family,
    seed: u64,
    options: &GeneratorOptions,
) -> Result<FamilyMap, GenerateError> {
    check_options(options)?;
    let (w, h) = (options.width, options.height);
    let draw = |rng: &mut SeededRng| match family {
        Family::ThinWalls => Some(thin_walls(w, h, rng)),
        Family::Maze => Some(maze(w, h, rng)),
        Family::Curved => Some(curved(w, h, rng)),
        Family::Rooms => Some(rooms(w, h, rng)),
        Family::CityCrop => None,
    };
    let mut rng = SeededRng::new(seed ^ family.salt());
    if draw(&mut rng.fork()).is_none() {
        return Err(GenerateError::InvalidOption {
            field: "family",
            value: family.name().into(),
            expected: "a synthetic family; city crops are made by city_crop from a source map",
        });
    }
    pick_query(family, seed, options, &mut rng, draw)
}

/// A `options.width × options.height` crop of `source` at an offset drawn from `seed`, with
/// one query. The source must be at least that large.
///
/// ```
/// use cnrrt_grid::families::{city_crop, Family};
/// use cnrrt_grid::generate::GeneratorOptions;
/// use cnrrt_grid::OccupancyGrid;
/// let city = OccupancyGrid::from_fn(256, 256, |r, c| r % 40 < 8 && c % 50 > 30).unwrap();
/// let m = city_crop(&city, 9, &GeneratorOptions::default()).unwrap();
/// assert_eq!((m.raw.width(), m.family), (224, Family::CityCrop));
/// ```
pub fn city_crop(
    source: &OccupancyGrid,
    seed: u64,
    options: &GeneratorOptions,
) -> Result<FamilyMap, GenerateError> {
    let (w, h) = check_crop_source(source, options)?;
    let mut rng = SeededRng::new(seed ^ Family::CityCrop.salt());
    let draw = |rng: &mut SeededRng| {
        let c0 = rng.index(source.width() - w + 1);
        let r0 = rng.index(source.height() - h + 1);
        let orientation = rng.index(8);
        Some(
            OccupancyGrid::from_fn(w, h, |r, c| {
                // Flip and transpose within the crop (transposed only when it is square).
                let (mut r, mut c) = (r, c);
                if orientation & 1 == 1 {
                    c = w - 1 - c;
                }
                if orientation & 2 == 2 {
                    r = h - 1 - r;
                }
                if orientation & 4 == 4 && w == h {
                    (r, c) = (c, r);
                }
                source.get(r0 + r, c0 + c) == Some(true)
            })
            .expect("the crop's size is a valid grid size"),
        )
    };
    pick_query(Family::CityCrop, seed, options, &mut rng, draw)
}

/// Like [`city_crop`], but turned by an angle drawn uniformly from [0°, 360°) (and mirrored
/// at random): a `options.width × options.height` window at a random place in `source`,
/// each of its cells the source cell under its turned centre. The window lies inside the
/// source where it fits at the angle drawn; where it does not (a 224 window turned 45° needs
/// 317 cells), it is centred and the cells beyond the source's edge are read mirrored back in.
///
/// Why: a street map drawn on the axes (Berlin) shows a network none of the diagonal streets
/// other cities have, whose buildings rasterise as staircases of convex corners (Boston).
/// Training crops turned this way show those staircases. The evaluation families keep
/// [`city_crop`], so they regenerate unchanged.
///
/// ```
/// use cnrrt_grid::families::{rotated_city_crop, Family};
/// use cnrrt_grid::generate::GeneratorOptions;
/// use cnrrt_grid::OccupancyGrid;
/// let city = OccupancyGrid::from_fn(256, 256, |r, c| r % 40 < 8 && c % 50 > 30).unwrap();
/// let opts = GeneratorOptions::default();
/// let m = rotated_city_crop(&city, 9, &opts).unwrap();
/// assert_eq!((m.raw.width(), m.family), (224, Family::CityCrop));
/// assert_eq!(m, rotated_city_crop(&city, 9, &opts).unwrap());
/// ```
pub fn rotated_city_crop(
    source: &OccupancyGrid,
    seed: u64,
    options: &GeneratorOptions,
) -> Result<FamilyMap, GenerateError> {
    let (w, h) = check_crop_source(source, options)?;
    let mut rng = SeededRng::new(seed ^ Family::CityCrop.salt() ^ ROTATED_SALT);
    let draw = |rng: &mut SeededRng| {
        let angle = rng.uniform(0.0, 2.0 * PI);
        let mirrored = rng.chance(0.5);
        let (cos, sin) = (libm::cos(angle), libm::sin(angle));
        // The centre keeps the turned window inside the source where it fits, so mirrored
        // cells appear only where the source is too small for the window at this angle.
        let half_x = (w as f64 * cos.abs() + h as f64 * sin.abs()) / 2.0;
        let half_y = (w as f64 * sin.abs() + h as f64 * cos.abs()) / 2.0;
        let centre = |rng: &mut SeededRng, size: usize, half: f64| {
            let room = size as f64 - 2.0 * half;
            if room > 0.0 {
                half + rng.uniform(0.0, room)
            } else {
                size as f64 / 2.0
            }
        };
        let centre_x = centre(rng, source.width(), half_x);
        let centre_y = centre(rng, source.height(), half_y);
        Some(
            OccupancyGrid::from_fn(w, h, |r, c| {
                let dx = c as f64 + 0.5 - w as f64 / 2.0;
                let dx = if mirrored { -dx } else { dx };
                let dy = r as f64 + 0.5 - h as f64 / 2.0;
                let x = centre_x + dx * cos - dy * sin;
                let y = centre_y + dx * sin + dy * cos;
                let column = mirror_index(libm::floor(x) as i64, source.width());
                let row = mirror_index(libm::floor(y) as i64, source.height());
                source.get(row, column) == Some(true)
            })
            .expect("the crop's size is a valid grid size"),
        )
    };
    pick_query(Family::CityCrop, seed, options, &mut rng, draw)
}

/// Checks the options and that `source` holds a crop of their size; gives that size.
fn check_crop_source(
    source: &OccupancyGrid,
    options: &GeneratorOptions,
) -> Result<(usize, usize), GenerateError> {
    check_options(options)?;
    let (w, h) = (options.width, options.height);
    if source.width() < w || source.height() < h {
        return Err(GenerateError::InvalidOption {
            field: "source",
            value: format!("{}x{}", source.width(), source.height()),
            expected: "a source map at least as large as the crop",
        });
    }
    Ok((w, h))
}

/// Separates the rotated crops' random stream from the plain crops' of the same seed.
const ROTATED_SALT: u64 = 0x524F_5441_5445_0000;

/// `i` folded into `0..n` by mirroring at both edges (…, 1, 0, 0, 1, …, n−1, n−1, n−2, …).
fn mirror_index(i: i64, n: usize) -> usize {
    let n = n as i64;
    let m = i.rem_euclid(2 * n);
    (if m < n { m } else { 2 * n - 1 - m }) as usize
}

fn pick_query(
    family: Family,
    seed: u64,
    options: &GeneratorOptions,
    rng: &mut SeededRng,
    draw: impl Fn(&mut SeededRng) -> Option<OccupancyGrid>,
) -> Result<FamilyMap, GenerateError> {
    let Drawn {
        raw,
        planning,
        start,
        goal,
    } = draw_with_query(rng, options, draw)?.ok_or(GenerateError::NoFamilyPair {
        family: family.name(),
        min_distance: options.min_distance,
        attempts: MAP_ATTEMPTS,
    })?;
    Ok(FamilyMap {
        raw,
        planning,
        family,
        seed,
        start,
        goal,
        margin: options.margin,
    })
}

/// Occupies columns `round(x0)..=round(x1)` of rows `round(y0)..=round(y1)` (clipped to the
/// map), so a wall drawn from `x` to `x + t − 1` is exactly `t` cells thick.
fn fill_box(grid: &mut OccupancyGrid, x0: f64, y0: f64, x1: f64, y1: f64) {
    let (w, h) = (grid.width() as f64, grid.height() as f64);
    let (c0, c1) = (x0.round().max(0.0), x1.round().min(w - 1.0));
    let (r0, r1) = (y0.round().max(0.0), y1.round().min(h - 1.0));
    if c1 < c0 || r1 < r0 {
        return;
    }
    for r in r0 as usize..=r1 as usize {
        for c in c0 as usize..=c1 as usize {
            *grid.get_mut(r, c).expect("clamped to the map") = true;
        }
    }
}

/// Occupies the cells whose centres satisfy `inside(x, y)` within the box around `centre`.
fn fill_where(
    grid: &mut OccupancyGrid,
    centre: Point,
    reach: f64,
    inside: impl Fn(f64, f64) -> bool,
) {
    let (w, h) = (grid.width() as f64, grid.height() as f64);
    let (c0, c1) = (
        (centre.x - reach).max(0.0).ceil(),
        (centre.x + reach).min(w - 1.0).floor(),
    );
    let (r0, r1) = (
        (centre.y - reach).max(0.0).ceil(),
        (centre.y + reach).min(h - 1.0).floor(),
    );
    if c1 < c0 || r1 < r0 {
        return;
    }
    for r in r0 as usize..=r1 as usize {
        for c in c0 as usize..=c1 as usize {
            if inside(c as f64 - centre.x, r as f64 - centre.y) {
                *grid.get_mut(r, c).expect("clamped to the map") = true;
            }
        }
    }
}

fn empty(w: usize, h: usize) -> OccupancyGrid {
    OccupancyGrid::new(w, h).expect("generator sizes are checked")
}

fn thin_walls(w: usize, h: usize, rng: &mut SeededRng) -> OccupancyGrid {
    let mut g = empty(w, h);
    let vertical = rng.chance(0.5);
    // Work in (along, across) and transpose at the end for horizontal serpentines.
    let (len, span) = if vertical { (w, h) } else { (h, w) } as (usize, usize);
    let walls = 3 + rng.index(4); // 3..=6
    let spacing = len as f64 / (walls + 1) as f64;
    let mut boxes = Vec::new();
    for i in 0..walls {
        let thick = 1.0 + rng.index(3) as f64; // 1..=3 cells
        let x = spacing * (i + 1) as f64 + rng.uniform(-0.15, 0.15) * spacing;
        let gap = rng.uniform(16.0, 30.0);
        let from_top = (i % 2 == 0) ^ rng.chance(0.2);
        let (y0, y1) = if from_top {
            (-1.0, span as f64 - gap)
        } else {
            (gap, span as f64 + 1.0)
        };
        boxes.push((x, x + thick - 1.0, y0, y1));
        // Now and then a second gap in the middle of the wall.
        if rng.chance(0.25) {
            let mid = rng.uniform(0.3, 0.7) * span as f64;
            let door = rng.uniform(12.0, 20.0);
            boxes.pop();
            boxes.push((x, x + thick - 1.0, y0, mid - door / 2.0));
            boxes.push((x, x + thick - 1.0, mid + door / 2.0, y1));
        }
    }
    // A few short stubs between the walls.
    for _ in 0..rng.index(5) {
        let thick = 1.0 + rng.index(3) as f64;
        let x = rng.uniform(0.0, len as f64);
        let y = rng.uniform(0.0, span as f64);
        let l = rng.uniform(15.0, 45.0);
        if rng.chance(0.5) {
            boxes.push((x, x + l, y, y + thick - 1.0));
        } else {
            boxes.push((x, x + thick - 1.0, y, y + l));
        }
    }
    for (a0, a1, b0, b1) in boxes {
        if vertical {
            fill_box(&mut g, a0, b0, a1, b1);
        } else {
            fill_box(&mut g, b0, a0, b1, a1);
        }
    }
    g
}

fn maze(w: usize, h: usize, rng: &mut SeededRng) -> OccupancyGrid {
    let mut g = empty(w, h);
    let cell = rng.uniform(28.0, 37.0);
    let thick = 1.0 + rng.index(3) as f64;
    let cols = ((w as f64) / cell).floor().max(2.0) as usize;
    let rows = ((h as f64) / cell).floor().max(2.0) as usize;
    let (cw, ch) = (w as f64 / cols as f64, h as f64 / rows as f64);
    // Walls: east wall of (r, c) and south wall of (r, c); true = standing.
    let mut east = vec![true; rows * cols];
    let mut south = vec![true; rows * cols];
    // Depth-first maze from a random cell.
    let mut seen = vec![false; rows * cols];
    let start = rng.index(rows * cols);
    let mut stack = vec![start];
    seen[start] = true;
    while let Some(&cur) = stack.last() {
        let (r, c) = (cur / cols, cur % cols);
        let mut next = Vec::with_capacity(4);
        if r > 0 && !seen[cur - cols] {
            next.push(cur - cols);
        }
        if r + 1 < rows && !seen[cur + cols] {
            next.push(cur + cols);
        }
        if c > 0 && !seen[cur - 1] {
            next.push(cur - 1);
        }
        if c + 1 < cols && !seen[cur + 1] {
            next.push(cur + 1);
        }
        if next.is_empty() {
            stack.pop();
            continue;
        }
        let n = next[rng.index(next.len())];
        match n {
            n if n + cols == cur => south[n] = false,
            n if n == cur + cols => south[cur] = false,
            n if n + 1 == cur => east[n] = false,
            _ => east[cur] = false,
        }
        seen[n] = true;
        stack.push(n);
    }
    // Extra openings: loops, so the shortest way is not the only way.
    for _ in 0..(rows * cols) / 6 {
        let i = rng.index(rows * cols);
        if rng.chance(0.5) {
            east[i] = false;
        } else {
            south[i] = false;
        }
    }
    let t = thick - 1.0;
    for r in 0..rows {
        for c in 0..cols {
            let (x0, y0) = (c as f64 * cw, r as f64 * ch);
            let (x1, y1) = (x0 + cw, y0 + ch);
            if east[r * cols + c] && c + 1 < cols {
                fill_box(
                    &mut g,
                    x1 - t / 2.0,
                    y0 - t / 2.0,
                    x1 + t / 2.0,
                    y1 + t / 2.0,
                );
            }
            if south[r * cols + c] && r + 1 < rows {
                fill_box(
                    &mut g,
                    x0 - t / 2.0,
                    y1 - t / 2.0,
                    x1 + t / 2.0,
                    y1 + t / 2.0,
                );
            }
        }
    }
    g
}

fn curved(w: usize, h: usize, rng: &mut SeededRng) -> OccupancyGrid {
    let mut g = empty(w, h);
    let scale = (w.min(h) as f64) / 224.0;
    let count = 14 + rng.index(14);
    for _ in 0..count {
        let centre = Point::new(rng.uniform(0.0, w as f64), rng.uniform(0.0, h as f64));
        match rng.index(3) {
            0 => {
                let r = rng.uniform(6.0, 20.0) * scale;
                fill_where(&mut g, centre, r, |x, y| x * x + y * y <= r * r);
            }
            1 => {
                let (a, b) = (
                    rng.uniform(8.0, 30.0) * scale,
                    rng.uniform(3.0, 12.0) * scale,
                );
                let angle = rng.uniform(0.0, PI);
                let (ca, sa) = (libm::cos(angle), libm::sin(angle));
                fill_where(&mut g, centre, a, |x, y| {
                    let (u, v) = (ca * x + sa * y, -sa * x + ca * y);
                    (u / a).powi(2) + (v / b).powi(2) <= 1.0
                });
            }
            _ => {
                // A blob: radius r(θ) = r0·(1 + Σ a_k cos(kθ + φ_k)), k = 2..4.
                let r0 = rng.uniform(8.0, 20.0) * scale;
                let harmonics: Vec<(f64, f64, f64)> = (2..=4)
                    .map(|k| (k as f64, rng.uniform(0.0, 0.18), rng.uniform(0.0, 2.0 * PI)))
                    .collect();
                let reach = r0 * 1.6;
                fill_where(&mut g, centre, reach, |x, y| {
                    let theta = libm::atan2(y, x);
                    let f: f64 = harmonics
                        .iter()
                        .map(|&(k, a, phi)| a * libm::cos(k * theta + phi))
                        .sum();
                    (x * x + y * y).sqrt() <= r0 * (1.0 + f)
                });
            }
        }
    }
    g
}

fn rooms(w: usize, h: usize, rng: &mut SeededRng) -> OccupancyGrid {
    let mut g = empty(w, h);
    let thick = 2.0 + rng.index(2) as f64; // 2..=3
    // Outer walls are the map's edge; divide recursively.
    let mut open = vec![(0.0, 0.0, w as f64, h as f64)];
    let min_room = 44.0;
    let mut doors: Vec<(f64, f64, f64, f64)> = Vec::new();
    while let Some((x0, y0, x1, y1)) = open.pop() {
        let (rw, rh) = (x1 - x0, y1 - y0);
        let split_vertical = if rw > 1.25 * rh {
            true
        } else if rh > 1.25 * rw {
            false
        } else {
            rng.chance(0.5)
        };
        let extent = if split_vertical { rw } else { rh };
        if extent < 2.0 * min_room {
            continue;
        }
        let at = rng.uniform(min_room, extent - min_room);
        let door = rng.uniform(10.0, 16.0);
        if split_vertical {
            let x = x0 + at;
            let d = rng.uniform(y0 + 4.0, y1 - door - 4.0);
            fill_box(&mut g, x, y0, x + thick - 1.0, y1);
            doors.push((x - 1.0, d, x + thick, d + door));
            open.push((x0, y0, x, y1));
            open.push((x + thick, y0, x1, y1));
        } else {
            let y = y0 + at;
            let d = rng.uniform(x0 + 4.0, x1 - door - 4.0);
            fill_box(&mut g, x0, y, x1, y + thick - 1.0);
            doors.push((d, y - 1.0, d + door, y + thick));
            open.push((x0, y0, x1, y));
            open.push((x0, y + thick, x1, y1));
        }
    }
    // Furniture: small boxes, kept clear of the doors.
    let pieces = 4 + rng.index(8);
    for _ in 0..pieces {
        let (bw, bh) = (rng.uniform(5.0, 16.0), rng.uniform(5.0, 16.0));
        let (x, y) = (
            rng.uniform(0.0, w as f64 - bw),
            rng.uniform(0.0, h as f64 - bh),
        );
        let near_door = doors.iter().any(|&(a0, b0, a1, b1)| {
            x < a1 + 12.0 && x + bw > a0 - 12.0 && y < b1 + 12.0 && y + bh > b0 - 12.0
        });
        if !near_door {
            fill_box(&mut g, x, y, x + bw, y + bh);
        }
    }
    // Cut the doors last, so walls drawn later never close one.
    for (a0, b0, a1, b1) in doors {
        let (c0, c1) = (
            a0.max(0.0).ceil() as usize,
            a1.min(w as f64 - 1.0).floor() as usize,
        );
        let (r0, r1) = (
            b0.max(0.0).ceil() as usize,
            b1.min(h as f64 - 1.0).floor() as usize,
        );
        for r in r0..=r1 {
            for c in c0..=c1 {
                if let Some(cell) = g.get_mut(r, c) {
                    *cell = false;
                }
            }
        }
    }
    g
}

#[cfg(test)]
mod tests {
    use super::*;
    use cnrrt_core::Validity;

    #[test]
    fn every_family_gives_a_valid_far_hidden_query() {
        let opts = GeneratorOptions::default();
        for family in Family::SYNTHETIC {
            for seed in 0..6 {
                let m = generate_family_map(family, seed, &opts).unwrap();
                assert!(m.planning.is_valid_point(&m.start), "{family} {seed}");
                assert!(m.planning.is_valid_point(&m.goal), "{family} {seed}");
                assert!((m.goal - m.start).norm() >= opts.min_distance);
                assert!(!m.planning.is_valid_segment(&m.start, &m.goal));
                let regions = crate::Regions::new(&m.planning);
                let cell = |p: &Point| m.planning.cell_of(p).unwrap();
                assert!(regions.connected(cell(&m.start), cell(&m.goal)));
            }
        }
    }

    #[test]
    fn mirror_index_folds_every_integer_into_the_range() {
        let folded: Vec<usize> = (-4..8).map(|i| mirror_index(i, 3)).collect();
        assert_eq!(folded, [2, 2, 1, 0, 0, 1, 2, 2, 1, 0, 0, 1]);
    }

    /// How many of a 224×224 grid's rows (or columns) are wholly free.
    fn free_lines(grid: &OccupancyGrid, by_rows: bool) -> usize {
        (0..224)
            .filter(|&i| {
                (0..224).all(|j| {
                    let cell = if by_rows {
                        grid.get(i, j)
                    } else {
                        grid.get(j, i)
                    };
                    cell == Some(false)
                })
            })
            .count()
    }

    #[test]
    fn rotated_crops_are_turned_keep_the_density_and_give_a_hidden_query() {
        // Bars along the rows, 3 cells thick every 10, with a gap of 9 cells every 37: in a
        // plain crop (one of the square's orientations) 7 rows in 10, or 7 columns in 10, are
        // wholly free. A turned crop keeps the bars' density but crosses them, so almost no
        // row or column is free.
        let opts = GeneratorOptions::default();
        let bars = OccupancyGrid::from_fn(256, 256, |r, c| r % 10 < 3 && c % 37 > 8).unwrap();
        for seed in 0..6 {
            let m = rotated_city_crop(&bars, seed, &opts).unwrap();
            assert_eq!((m.raw.width(), m.raw.height()), (224, 224));
            assert!(m.planning.is_valid_point(&m.start) && m.planning.is_valid_point(&m.goal));
            assert!((m.goal - m.start).norm() >= opts.min_distance);
            assert!(!m.planning.is_valid_segment(&m.start, &m.goal));
            // Only a turn within a few degrees of a quarter turn would leave many lines between
            // two bars; none of these six seeds draws one.
            let (rows, columns) = (free_lines(&m.raw, true), free_lines(&m.raw, false));
            assert!(
                rows < 40 && columns < 40,
                "seed {seed}: {rows} {columns} free"
            );
            let plain = city_crop(&bars, seed, &opts).unwrap();
            let plain_free = free_lines(&plain.raw, true).max(free_lines(&plain.raw, false));
            assert!(
                plain_free > 140,
                "seed {seed}: the plain crop has {plain_free} free lines"
            );
            let cell = |r, c| m.raw.get(r, c) == Some(true);
            let occupied = (0..224)
                .flat_map(|r| (0..224).map(move |c| (r, c)))
                .filter(|&(r, c)| cell(r, c))
                .count();
            // 3/10 · 28/37 of the source is occupied; any turn keeps that share within a few
            // points.
            let share = occupied as f64 / (224.0 * 224.0);
            assert!(
                (share - 0.3 * 28.0 / 37.0).abs() < 0.05,
                "seed {seed}: {share}"
            );
        }
        // An empty source gives an empty crop, whose query has a straight line: no hidden
        // query exists, and the typed error comes back, never a panic.
        let empty = OccupancyGrid::from_fn(256, 256, |_, _| false).unwrap();
        assert!(matches!(
            rotated_city_crop(&empty, 1, &opts),
            Err(GenerateError::NoFamilyPair { .. })
        ));
        // A source narrower than the crop is refused before anything is drawn.
        let narrow = OccupancyGrid::from_fn(100, 300, |r, _| r % 10 < 3).unwrap();
        assert!(matches!(
            rotated_city_crop(&narrow, 1, &opts),
            Err(GenerateError::InvalidOption {
                field: "source",
                ..
            })
        ));
    }

    #[test]
    fn walls_are_one_to_three_cells_thick() {
        // Every occupied run across a thin-wall map's walls is 1–3 cells, except where two
        // walls cross (stubs); check that most runs are thin.
        let opts = GeneratorOptions::default();
        let m = generate_family_map(Family::Maze, 11, &opts).unwrap();
        let mut runs = Vec::new();
        for r in 0..m.raw.height() {
            let mut run = 0;
            for c in 0..m.raw.width() {
                if m.raw.get(r, c) == Some(true) {
                    run += 1;
                } else if run > 0 {
                    runs.push(run);
                    run = 0;
                }
            }
        }
        let thin = runs.iter().filter(|&&r| r <= 3).count();
        assert!(thin * 10 >= runs.len() * 9, "{runs:?}");
    }
}
