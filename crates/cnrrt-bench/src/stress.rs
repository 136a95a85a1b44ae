//! The seeded stress sweep of issue 9: generated problems across densities, margins and map
//! sizes, every planner on each, and the invariants every result must satisfy.
//!
//! For each problem:
//! - every planner returns `Ok` (the query is valid), within its iteration budget;
//! - a returned path starts at the start, ends at the goal, is valid under the validity rule
//!   (docs/conventions.md) by the brute-force reference, and is no shorter than the straight
//!   line;
//! - an independent grid search decides solvability: breadth-first over free cells, a move
//!   between 8-neighbours allowed when the brute-force reference accepts the segment between
//!   their centres, each endpoint joined to its own cell's centre the same way. With
//!   endpoints strictly inside their cells this is exact both ways (the validity rule joins
//!   two cells exactly when they are edge-connected through free cells), so LTA* must succeed
//!   exactly on the solvable problems, and no planner may return a path on the others;
//! - every tenth problem is planned twice with the same seed, and the solutions must agree.
use crate::Posed;
use cnrrt::PlannerKind;
use cnrrt::Query;
use cnrrt::core::{Point, SeededRng, Solution};
use cnrrt::corners::convex_corners;
use cnrrt::grid::generate::{Density, GeneratorOptions, generate_map};
use cnrrt::grid::reference::{is_valid_path_brute_force, is_valid_segment_brute_force};
use cnrrt::grid::{Mask, OccupancyGrid};
use cnrrt::{Guidance, PlanOptions, Profile};
use std::collections::VecDeque;

/// What the sweep covers.
#[derive(Clone, Debug, PartialEq)]
pub struct StressOptions {
    /// Problems to generate (problem `i` uses seed `first_seed + i`).
    pub problems: usize,
    /// Seed of problem 0.
    pub first_seed: u64,
    /// Map sides to cycle through.
    pub sizes: Vec<usize>,
    /// Safety margins to cycle through.
    pub margins: Vec<f64>,
    /// Iterations per sampling planner.
    pub iterations: usize,
}

impl Default for StressOptions {
    /// 10 000 problems on 32-, 64- and 96-cell maps, margins 0, 1, 2 and 3.5, 500 iterations.
    fn default() -> Self {
        Self {
            problems: 10_000,
            first_seed: 900_000,
            sizes: vec![32, 64, 96],
            margins: vec![0.0, 1.0, 2.0, 3.5],
            iterations: 500,
        }
    }
}

/// One generated problem.
#[derive(Clone, Debug)]
pub struct StressProblem {
    /// Index in the sweep.
    pub index: usize,
    /// Obstacle density.
    pub density: Density,
    /// Safety margin.
    pub margin: f64,
    /// The query on its prepared map (raw map, planning grid, start, goal).
    pub posed: Posed,
    /// The predicted region handed to the learned planners: one of several kinds (empty,
    /// everything, random cells, a band along the start–goal line), so the samplers see
    /// masks of every quality.
    pub mask: Mask,
    /// How the endpoints were drawn.
    pub endpoints: &'static str,
}

/// The kinds of endpoint pairs, cycled by problem index. "walled-in goal" draws a closed
/// square ring of obstacle cells around the goal (beyond the margin, so the goal stays
/// valid): unreachable from any start outside it.
pub const ENDPOINTS: [&str; 5] = [
    "free cells",
    "inside cells",
    "same point",
    "corner",
    "walled-in goal",
];

/// Generates problem `index`, or `None` when its map has fewer than two free cells.
pub fn stress_problem(options: &StressOptions, index: usize) -> Option<StressProblem> {
    let seed = options.first_seed + index as u64;
    let density = Density::ALL[index % 3];
    let margin = options.margins[(index / 3) % options.margins.len()];
    let size = options.sizes[(index / 12) % options.sizes.len()];
    let mut rng = SeededRng::new(seed);
    // The generator's own pair is reachable; the stress draws its own endpoints (reachable
    // or not), so only the map is used.
    let generator = GeneratorOptions {
        width: size,
        height: size + (index % 5) * 3,
        margin: 0.0,
        min_distance: 0.0,
        reject_visible: false,
    };
    let endpoints = ENDPOINTS[(index / 36) % ENDPOINTS.len()];
    let mut raw = generate_map(density, seed, &generator).ok()?.raw;
    let mut planning = raw.inflate(margin).ok()?;
    let mut walled = None;
    if endpoints == "walled-in goal" {
        let free = free_cells(&planning);
        if free.is_empty() {
            return None;
        }
        let (gr, gc) = free[rng.index(free.len())];
        let k = margin.ceil() as i64 + 2;
        let ring = |r: usize, c: usize| {
            let (dr, dc) = ((r as i64 - gr as i64).abs(), (c as i64 - gc as i64).abs());
            dr.max(dc) == k
        };
        raw = OccupancyGrid::from_fn(raw.width(), raw.height(), |r, c| {
            raw.get(r, c) == Some(true) || ring(r, c)
        })
        .ok()?;
        planning = raw.inflate(margin).ok()?;
        walled = Some(OccupancyGrid::cell_center(gr, gc));
    }
    let free = free_cells(&planning);
    if free.is_empty() {
        return None;
    }
    let mut cell = || {
        let (r, c) = free[rng.index(free.len())];
        OccupancyGrid::cell_center(r, c)
    };
    let (start, goal) = match endpoints {
        "walled-in goal" => (cell(), walled?),
        "inside cells" => {
            let (a, b) = (cell(), cell());
            let mut jitter = SeededRng::new(seed ^ 0x5eed);
            let mut off = || jitter.uniform(-0.45, 0.45);
            (
                Point::new(a.x + off(), a.y + off()),
                Point::new(b.x + off(), b.y + off()),
            )
        }
        "same point" => {
            let a = cell();
            (a, a)
        }
        "corner" => {
            let corners = convex_corners(&planning);
            match corners.first() {
                Some(c) => (c.point(), cell()),
                None => (cell(), cell()),
            }
        }
        _ => (cell(), cell()),
    };
    let posed = Posed::prepare(raw, margin, Query::new(start, goal), "stress").ok()?;
    let (w, h) = (planning.width(), planning.height());
    let mut mask_rng = SeededRng::new(seed ^ 0x3a5c);
    let mask = match index % 4 {
        0 => Mask::from_fn(w, h, |_, _| false),
        1 => Mask::from_fn(w, h, |_, _| true),
        2 => {
            let cells: Vec<bool> = (0..w * h).map(|_| mask_rng.chance(0.1)).collect();
            Mask::from_values(w, h, cells)
        }
        _ => Mask::from_fn(w, h, |r, c| {
            distance_to_segment(&OccupancyGrid::cell_center(r, c), &start, &goal) <= 3.0
        }),
    }
    .ok()?;
    Some(StressProblem {
        index,
        density,
        margin,
        posed,
        mask,
        endpoints,
    })
}

fn free_cells(grid: &OccupancyGrid) -> Vec<(usize, usize)> {
    (0..grid.height())
        .flat_map(|r| (0..grid.width()).map(move |c| (r, c)))
        .filter(|&(r, c)| grid.get(r, c) == Some(false))
        .collect()
}

fn distance_to_segment(p: &Point, a: &Point, b: &Point) -> f64 {
    let ab = b - a;
    let len2 = ab.norm_squared();
    let t = if len2 == 0.0 {
        0.0
    } else {
        ((p - a).dot(&ab) / len2).clamp(0.0, 1.0)
    };
    (p - (a + ab * t)).norm()
}

/// Whether `goal` can be reached from `start` on `grid`, by breadth-first search over cells
/// with every move checked by the brute-force reference of the segment rule
/// (docs/conventions.md "The validity rule"; see the module documentation). Independent of
/// every planner's code.
pub fn solvable_by_grid_search(grid: &OccupancyGrid, start: &Point, goal: &Point) -> bool {
    let (Some(s), Some(g)) = (grid.cell_of(start), grid.cell_of(goal)) else {
        return false;
    };
    let centre = |(r, c): (usize, usize)| OccupancyGrid::cell_center(r, c);
    if start == goal {
        return is_valid_path_brute_force(grid, &[*start]);
    }
    if !is_valid_segment_brute_force(grid, start, &centre(s))
        || !is_valid_segment_brute_force(grid, &centre(g), goal)
    {
        return false;
    }
    let (w, h) = (grid.width(), grid.height());
    let mut seen = vec![false; w * h];
    let mut queue = VecDeque::from([s]);
    seen[s.0 * w + s.1] = true;
    while let Some((r, c)) = queue.pop_front() {
        if (r, c) == g {
            return true;
        }
        for dr in -1i64..=1 {
            for dc in -1i64..=1 {
                let (nr, nc) = (r as i64 + dr, c as i64 + dc);
                if (dr, dc) == (0, 0) || nr < 0 || nc < 0 || nr >= h as i64 || nc >= w as i64 {
                    continue;
                }
                let n = (nr as usize, nc as usize);
                if !seen[n.0 * w + n.1]
                    && is_valid_segment_brute_force(grid, &centre((r, c)), &centre(n))
                {
                    seen[n.0 * w + n.1] = true;
                    queue.push_back(n);
                }
            }
        }
    }
    false
}

/// What one problem gave.
#[derive(Clone, Debug, PartialEq)]
pub struct StressOutcome {
    /// Problem index.
    pub index: usize,
    /// Density, margin and endpoint kind, for the tables.
    pub density: Density,
    /// Safety margin.
    pub margin: f64,
    /// Endpoint kind.
    pub endpoints: &'static str,
    /// The independent grid search's verdict.
    pub solvable: bool,
    /// Per planner and profile: whether it returned a path.
    pub solved: Vec<((PlannerKind, Profile), bool)>,
    /// Broken invariants, each a sentence; empty when all hold.
    pub violations: Vec<String>,
}

/// What the sweep runs: every planner under the paper profile (with the sweep's iteration
/// budget), and every sampling planner under the practical profile (with its own budgets).
pub fn stress_variants() -> Vec<(PlannerKind, Profile)> {
    let paper = PlannerKind::ALL.map(|k| (k, Profile::Paper));
    let practical = PlannerKind::ALL
        .into_iter()
        .filter(|&k| k != PlannerKind::LtaStar)
        .map(|k| (k, Profile::Practical));
    paper.into_iter().chain(practical).collect()
}

/// Runs every planner and profile in `variants` on `problem` and checks the invariants;
/// `iterations` is the paper profile's budget.
pub fn check_problem(
    problem: &StressProblem,
    variants: &[(PlannerKind, Profile)],
    iterations: usize,
) -> StressOutcome {
    let q = &problem.posed;
    let (start, goal) = (q.problem.start, q.problem.goal);
    let solvable = solvable_by_grid_search(q.planning(), &start, &goal);
    let mut violations = Vec::new();
    let mut solved = Vec::new();
    let seed = problem.index as u64;
    let config_of = |kind: PlannerKind, profile: Profile| {
        let mut config = profile.config(kind, &q.problem, q.planning());
        if profile == Profile::Paper {
            config.max_iterations = iterations;
        }
        config
    };
    let run = |kind: PlannerKind, profile: Profile| {
        let options = PlanOptions {
            config: Some(config_of(kind, profile)),
            ..PlanOptions::with_profile(profile, seed)
        };
        let plan = q.plan(kind, Guidance::Mask(&problem.mask), &options);
        plan.map(|plan| plan.solution)
    };
    for &(kind, profile) in variants {
        let s: Solution = match run(kind, profile) {
            Ok(s) => s,
            Err(e) => {
                violations.push(format!("{kind} ({profile}): error on a valid query: {e}"));
                solved.push(((kind, profile), false));
                continue;
            }
        };
        let budget = if kind == PlannerKind::LtaStar {
            usize::MAX
        } else {
            config_of(kind, profile).max_iterations
        };
        if s.iterations > budget {
            violations.push(format!(
                "{kind} ({profile}): {} iterations > {budget}",
                s.iterations
            ));
        }
        let success = s.is_success();
        if success {
            if s.path.first() != Some(&start) || s.path.last() != Some(&goal) {
                violations.push(format!(
                    "{kind} ({profile}): path does not join start and goal"
                ));
            }
            if !is_valid_path_brute_force(q.planning(), &s.path) {
                violations.push(format!("{kind} ({profile}): invalid path {:?}", s.path));
            }
            if s.length < (goal - start).norm() - 1e-9 {
                violations.push(format!(
                    "{kind} ({profile}): length {} < straight line",
                    s.length
                ));
            }
            if !solvable {
                violations.push(format!(
                    "{kind} ({profile}): a path where the grid search finds none"
                ));
            }
        } else if !s.path.is_empty() {
            violations.push(format!("{kind} ({profile}): failure with a path"));
        }
        if kind == PlannerKind::LtaStar && success != solvable {
            violations.push(format!("LTA*: success {success} but solvable {solvable}"));
        }
        if problem.index.is_multiple_of(10) {
            match run(kind, profile) {
                Ok(again) if again.path == s.path && again.iterations == s.iterations => {}
                _ => violations.push(format!(
                    "{kind} ({profile}): not reproducible with seed {seed}"
                )),
            }
        }
        solved.push(((kind, profile), success));
    }
    StressOutcome {
        index: problem.index,
        density: problem.density,
        margin: problem.margin,
        endpoints: problem.endpoints,
        solvable,
        solved,
        violations,
    }
}
