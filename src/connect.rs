//! Neural Connect (Huang et al. 2024, the guidance step of Neural Informed RRT*), adapted to
//! grid masks: when the predicted path region does not join start and goal, run the model
//! again between the two ends of the gap and add its region, a few times at most.
use crate::grid::{Mask, OccupancyGrid};
use crate::{MaskKind, PlanError, Prediction, Predictor};
use cnrrt_core::Point;
use std::collections::VecDeque;

/// Neural Connect's settings. [`Default`]: 5 model runs at most (the first included), the
/// planners' threshold of 0.5, start and goal joining the region within 3 cells (the radius of
/// their discs in the model's input).
///
/// ```
/// let c = cnrrt::NeuralConnect::default();
/// assert_eq!((c.runs, c.threshold, c.reach), (5, 0.5, 3.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NeuralConnect {
    /// Model runs at most, the first prediction included (NIRRT*'s code uses 5).
    pub runs: usize,
    /// Probability at or above which a cell is in the path region.
    pub threshold: f32,
    /// Start and goal belong to the region's component of any region cell this close.
    pub reach: f64,
}

impl Default for NeuralConnect {
    fn default() -> Self {
        Self {
            runs: 5,
            threshold: 0.5,
            reach: 3.0,
        }
    }
}

/// What [`neural_connect`] returns: the union of the predictions, how many model runs it took,
/// and whether the union's path region joins start and goal.
#[derive(Clone, Debug)]
pub struct Connected {
    /// Every run's probabilities combined by cell-wise maximum (so the thresholded region is
    /// the union of the runs' regions); `elapsed` is the total inference time.
    pub prediction: Prediction,
    /// Model runs, the first included.
    pub runs: usize,
    /// Whether start and goal are joined through the path region.
    pub connected: bool,
}

/// Joins the predicted path region from `start` to `goal` on `grid` (the planning grid):
/// 1. flood the region (free predicted cells, 8-neighbours) from the start and from the goal;
/// 2. if the start's flood comes within [`NeuralConnect::reach`] of the goal, stop;
/// 3. otherwise pick, on each side, the flood's boundary cell (one next to free cells outside
///    the region) that is best by NIRRT*'s rule: the smallest sum of its rank by
///    `d(start) + d(goal)` (ascending) and its rank by distance from its own side's end
///    (descending), so a cell that is both on a short way and far along;
/// 4. run the model with those two cells as start and goal and add its region; repeat.
///
/// It costs nothing when the first region already connects (one flood), and at most
/// `runs − 1` extra inferences otherwise. docs/decisions.md says how this follows the paper.
///
/// ```no_run
/// use cnrrt::{neural_connect, load_predictor, NeuralConnect, PreparedMap, Query};
/// let map = PreparedMap::new(cnrrt::grid::io::load_map("fixtures/maps/hard/map1.png")?, 2.0)?;
/// let q = Query::from_xy([82.0, 26.0], [206.0, 116.0]);
/// let predictor = load_predictor(None)?;
/// let first = map.predict(&predictor, &q)?;
/// let (s, g) = (q.start, q.goal);
/// let c = neural_connect(&predictor, map.planning(), &s, &g, first, &NeuralConnect::default())?;
/// println!("{} runs, connected: {}", c.runs, c.connected);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn neural_connect(
    predictor: &Predictor,
    grid: &OccupancyGrid,
    start: &Point,
    goal: &Point,
    first: Prediction,
    options: &NeuralConnect,
) -> Result<Connected, PlanError> {
    let mut union = first;
    let mut runs = 1;
    loop {
        let region = region(grid, &union.mask(MaskKind::Path, options.threshold));
        let from_start = flood(grid, &region, start, options.reach);
        if reaches(grid, &from_start, goal, options.reach) {
            return Ok(Connected {
                prediction: union,
                runs,
                connected: true,
            });
        }
        if runs >= options.runs {
            return Ok(Connected {
                prediction: union,
                runs,
                connected: false,
            });
        }
        let from_goal = flood(grid, &region, goal, options.reach);
        let next_start = best_boundary(grid, &region, &from_start, start, goal).unwrap_or(*start);
        let next_goal = best_boundary(grid, &region, &from_goal, goal, start).unwrap_or(*goal);
        let more = predictor.predict(grid, &next_start, &next_goal)?;
        runs += 1;
        union = merge(&union, &more);
    }
}

/// Cell-wise maximum of both channels; the inference times add up.
fn merge(a: &Prediction, b: &Prediction) -> Prediction {
    let max = |k| {
        a.probabilities(k)
            .iter()
            .zip(b.probabilities(k))
            .map(|(x, y)| x.max(*y))
            .collect::<Vec<f32>>()
    };
    let mut p = Prediction::from_probabilities(
        a.width(),
        a.height(),
        max(MaskKind::Waypoint),
        max(MaskKind::Path),
    )
    .expect("both predictions have the map's size");
    p.elapsed = a.elapsed + b.elapsed;
    p
}

/// The free cells of `mask`, row-major.
fn region(grid: &OccupancyGrid, mask: &Mask) -> Vec<bool> {
    let (w, h) = (grid.width(), grid.height());
    (0..h)
        .flat_map(|r| (0..w).map(move |c| (r, c)))
        .map(|(r, c)| mask.get(r, c) == Some(true) && grid.get(r, c) == Some(false))
        .collect()
}

fn neighbours(w: usize, h: usize, i: usize) -> impl Iterator<Item = usize> {
    let (r, c) = ((i / w) as isize, (i % w) as isize);
    (-1isize..=1)
        .flat_map(move |dr| (-1isize..=1).map(move |dc| (r + dr, c + dc)))
        .filter(move |&(rr, cc)| {
            (rr, cc) != (r, c) && rr >= 0 && cc >= 0 && (rr as usize) < h && (cc as usize) < w
        })
        .map(move |(rr, cc)| rr as usize * w + cc as usize)
}

/// The region cells reachable through the region (8-neighbours) from those within `reach` of
/// `from`.
fn flood(grid: &OccupancyGrid, region: &[bool], from: &Point, reach: f64) -> Vec<bool> {
    let (w, h) = (grid.width(), grid.height());
    let mut seen = vec![false; w * h];
    let mut queue: VecDeque<usize> = (0..w * h)
        .filter(|&i| region[i] && near(w, i, from, reach))
        .collect();
    for &i in &queue {
        seen[i] = true;
    }
    while let Some(i) = queue.pop_front() {
        for n in neighbours(w, h, i) {
            if region[n] && !seen[n] {
                seen[n] = true;
                queue.push_back(n);
            }
        }
    }
    seen
}

fn centre(w: usize, i: usize) -> Point {
    OccupancyGrid::cell_center(i / w, i % w)
}

fn near(w: usize, i: usize, p: &Point, reach: f64) -> bool {
    (centre(w, i) - p).norm() <= reach
}

fn reaches(grid: &OccupancyGrid, flooded: &[bool], goal: &Point, reach: f64) -> bool {
    let w = grid.width();
    flooded
        .iter()
        .enumerate()
        .any(|(i, &f)| f && near(w, i, goal, reach))
}

/// The flooded cell next to free space outside the region that NIRRT*'s rule prefers (see
/// [`neural_connect`]); `None` when the flood has no such cell.
fn best_boundary(
    grid: &OccupancyGrid,
    region: &[bool],
    flooded: &[bool],
    own_end: &Point,
    other_end: &Point,
) -> Option<Point> {
    let (w, h) = (grid.width(), grid.height());
    let boundary: Vec<usize> = (0..w * h)
        .filter(|&i| {
            flooded[i]
                && neighbours(w, h, i).any(|n| !region[n] && grid.get(n / w, n % w) == Some(false))
        })
        .collect();
    if boundary.is_empty() {
        return None;
    }
    let rank = |key: &dyn Fn(usize) -> f64| {
        let mut order: Vec<usize> = (0..boundary.len()).collect();
        order.sort_by(|&a, &b| {
            key(boundary[a])
                .total_cmp(&key(boundary[b]))
                .then(a.cmp(&b))
        });
        let mut rank = vec![0usize; boundary.len()];
        for (r, &k) in order.iter().enumerate() {
            rank[k] = r;
        }
        rank
    };
    let d_own = |i: usize| (centre(w, i) - own_end).norm();
    let d_other = |i: usize| (centre(w, i) - other_end).norm();
    let by_total = rank(&|i| d_own(i) + d_other(i));
    let by_far = rank(&|i| -d_own(i));
    let best = (0..boundary.len())
        .min_by_key(|&k| (by_total[k] + by_far[k], k))
        .expect("boundary is not empty");
    Some(centre(w, boundary[best]))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A corridor map: the region covers the left and right thirds of the corridor; the gap in
    /// the middle is free space.
    #[test]
    fn floods_stop_at_gaps_and_boundaries_face_them() {
        let grid = OccupancyGrid::from_fn(30, 5, |r, _| r == 0 || r == 4).unwrap();
        let mask = Mask::from_fn(30, 5, |_, c| !(10..20).contains(&c)).unwrap();
        let region = region(&grid, &mask);
        let (s, g) = (Point::new(1.0, 2.0), Point::new(28.0, 2.0));
        let from_start = flood(&grid, &region, &s, 3.0);
        assert!(!reaches(&grid, &from_start, &g, 3.0));
        assert!(from_start[2 * 30 + 9] && !from_start[2 * 30 + 20]);
        // The start side's best boundary cell is at the gap (column 9), not behind the start.
        let b = best_boundary(&grid, &region, &from_start, &s, &g).unwrap();
        assert_eq!(b.x, 9.0);
        let from_goal = flood(&grid, &region, &g, 3.0);
        let b = best_boundary(&grid, &region, &from_goal, &g, &s).unwrap();
        assert_eq!(b.x, 20.0);
        // With the gap filled, the flood joins the ends.
        let full = self::region(&grid, &Mask::from_fn(30, 5, |_, _| true).unwrap());
        assert!(reaches(&grid, &flood(&grid, &full, &s, 3.0), &g, 3.0));
    }

    #[test]
    fn merging_keeps_the_larger_probability_and_adds_the_times() {
        let mut a = Prediction::from_probabilities(2, 1, vec![0.1, 0.9], vec![0.6, 0.0]).unwrap();
        let mut b = Prediction::from_probabilities(2, 1, vec![0.4, 0.2], vec![0.1, 0.7]).unwrap();
        a.elapsed = std::time::Duration::from_millis(3);
        b.elapsed = std::time::Duration::from_millis(4);
        let m = merge(&a, &b);
        assert_eq!(m.probabilities(MaskKind::Waypoint), &[0.4, 0.9]);
        assert_eq!(m.probabilities(MaskKind::Path), &[0.6, 0.7]);
        assert_eq!(m.elapsed, std::time::Duration::from_millis(7));
    }
}
