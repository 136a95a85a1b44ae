//! Path post-processing and partial steering: the geometric helpers that only ask the
//! validity oracle, never a graph search.
use crate::{Point, Validity, path_length};

/// Bisection steps used by [`reachable_prefix`] and [`tighten_path`]: the answer is within
/// `2⁻¹⁰` of the segment's length of the exact boundary.
const BISECTION_STEPS: usize = 10;

/// Rounds of [`tighten_path`] that [`crate::RrtStarConfig::tighten`] runs.
pub(crate) const TIGHTEN_ROUNDS: usize = 12;

/// The far end of the longest valid prefix of the segment `from → to`, when `from` is valid
/// and that prefix is at least one cell long; `None` otherwise. Validity along a segment from
/// a valid point is monotone (a longer segment covers a shorter one), so bisection finds it.
///
/// ```
/// use cnrrt_core::{reachable_prefix, Point, Validity};
/// /// Blocked for x ≥ 4.
/// struct Wall;
/// impl Validity for Wall {
///     fn is_valid_point(&self, p: &Point) -> bool { p.x < 4.0 }
///     fn is_valid_segment(&self, a: &Point, b: &Point) -> bool { a.x < 4.0 && b.x < 4.0 }
/// }
/// let p = reachable_prefix(&Point::new(0.0, 0.0), &Point::new(10.0, 0.0), &Wall).unwrap();
/// assert!(p.x < 4.0 && p.x > 3.9);
/// assert!(reachable_prefix(&Point::new(3.5, 0.0), &Point::new(10.0, 0.0), &Wall).is_none());
/// ```
pub fn reachable_prefix<V: Validity + ?Sized>(
    from: &Point,
    to: &Point,
    validity: &V,
) -> Option<Point> {
    let length = nalgebra::distance(from, to);
    // Also rejects a NaN length (non-finite ends).
    if length.is_nan() || length < 1.0 {
        return None;
    }
    if validity.is_valid_segment(from, to) {
        return Some(*to);
    }
    let at = |t: f64| from + (to - from) * t;
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..BISECTION_STEPS {
        let mid = 0.5 * (lo + hi);
        if validity.is_valid_segment(from, &at(mid)) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    (lo * length >= 1.0).then(|| at(lo))
}

/// Removes waypoints while the path stays valid: from each kept point, jump to the farthest
/// later point it sees directly (greedy, deterministic; like OMPL's `reduceVertices` without
/// the randomness). The ends are kept; a path that was valid stays valid and never gets
/// longer.
///
/// ```
/// use cnrrt_core::{shortcut_path, Point, Validity};
/// # struct Open;
/// # impl Validity for Open {
/// #     fn is_valid_point(&self, _: &Point) -> bool { true }
/// #     fn is_valid_segment(&self, _: &Point, _: &Point) -> bool { true }
/// # }
/// let zigzag = [Point::new(0.0, 0.0), Point::new(1.0, 1.0), Point::new(2.0, 0.0), Point::new(3.0, 1.0)];
/// assert_eq!(shortcut_path(&zigzag, &Open), vec![zigzag[0], zigzag[3]]);
/// ```
pub fn shortcut_path<V: Validity + ?Sized>(path: &[Point], validity: &V) -> Vec<Point> {
    if path.len() <= 2 {
        return path.to_vec();
    }
    let mut out = vec![path[0]];
    let mut i = 0;
    while i < path.len() - 1 {
        let mut j = path.len() - 1;
        while j > i + 1 && !validity.is_valid_segment(&path[i], &path[j]) {
            j -= 1;
        }
        out.push(path[j]);
        i = j;
    }
    out
}

/// Pulls a valid path taut: up to `rounds` times, every interior waypoint `b` between `a`
/// and `c` is replaced by the two points `b + t(a − b)` and `b + t(c − b)` for the largest
/// `t` (by bisection) whose connecting segment is valid, then the path is shortcut again.
/// Each cut replaces two sides of a triangle by the third, so the path never gets longer; a
/// round is kept only when every segment of its result checks valid, so a valid path stays
/// valid; waypoints slide toward the obstacle corners they wrap. It stops early once a round gains less than 10⁻³.
///
/// This is local: it keeps the path's way around each obstacle (it does not search), which is
/// why the practical profile still needs RRT* to find a good way.
///
/// ```
/// use cnrrt_core::{path_length, tighten_path, Point, Validity};
/// /// A square obstacle (2, 2)–(4, 4).
/// struct Block;
/// impl Validity for Block {
///     fn is_valid_point(&self, p: &Point) -> bool { !(2.0..=4.0).contains(&p.x) || !(2.0..=4.0).contains(&p.y) }
///     fn is_valid_segment(&self, a: &Point, b: &Point) -> bool {
///         (0..=400).all(|i| self.is_valid_point(&(a + (b - a) * (i as f64 / 400.0))))
///     }
/// }
/// // Around the block's top-left corner (2, 4) with a detour through (0, 6).
/// let path = [Point::new(0.0, 3.0), Point::new(0.0, 6.0), Point::new(6.0, 5.0)];
/// let taut = tighten_path(&path, &Block, 12);
/// assert!(path_length(&taut) < path_length(&path));
/// assert!(taut.windows(2).all(|w| Block.is_valid_segment(&w[0], &w[1])));
/// // The taut path bends at the corner (2, 4): within a few hundredths of it.
/// let best = 2.0_f64.hypot(1.0) + 4.0_f64.hypot(1.0);
/// assert!(path_length(&taut) < best + 0.05);
/// ```
pub fn tighten_path<V: Validity + ?Sized>(
    path: &[Point],
    validity: &V,
    rounds: usize,
) -> Vec<Point> {
    let mut path = shortcut_path(path, validity);
    for _ in 0..rounds {
        if path.len() <= 2 {
            break;
        }
        let before = path_length(&path);
        let mut out = Vec::with_capacity(2 * path.len());
        out.push(path[0]);
        for i in 1..path.len() - 1 {
            let a = *out.last().expect("starts with the path's first point");
            let (b, c) = (path[i], path[i + 1]);
            let cut = |t: f64| (b + (a - b) * t, b + (c - b) * t);
            let (mut lo, mut hi) = (0.0, 1.0);
            for _ in 0..BISECTION_STEPS {
                let mid = 0.5 * (lo + hi);
                let (p, q) = cut(mid);
                if validity.is_valid_segment(&p, &q) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            if lo > 0.0 {
                let (p, q) = cut(lo);
                out.push(p);
                out.push(q);
            } else {
                out.push(b);
            }
        }
        out.push(path[path.len() - 1]);
        let next = shortcut_path(&out, validity);
        // The new pieces lie on valid segments in exact arithmetic, but a rounded cut point
        // can land on a cell's boundary where the original segment only grazed it: accept a
        // round only when every segment checks.
        if !next
            .windows(2)
            .all(|w| validity.is_valid_segment(&w[0], &w[1]))
        {
            break;
        }
        let gained = before - path_length(&next);
        if gained >= 0.0 {
            path = next;
        }
        if gained < 1e-3 {
            break;
        }
    }
    path
}
