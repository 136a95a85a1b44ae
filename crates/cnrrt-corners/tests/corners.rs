//! Property tests of the convex-corner rule and the corner partition, against brute force.
use cnrrt_core::{Bounds, Point, Problem};
use cnrrt_corners::{Cell, convex_corners, is_convex_corner, partition_corners};
use cnrrt_grid::OccupancyGrid;
use proptest::prelude::*;
use robust::{Coord, orient2d};
use std::collections::BTreeSet;

/// The rule of docs/conventions.md ("Convex corners"), literally: free, and exactly one
/// occupied 8-neighbour (outside = occupied).
fn brute_force(grid: &OccupancyGrid) -> Vec<Cell> {
    let mut out = Vec::new();
    for r in 0..grid.height() {
        for c in 0..grid.width() {
            if grid.get(r, c) == Some(true) {
                continue;
            }
            let mut n = 0;
            for dr in [-1isize, 0, 1] {
                for dc in [-1isize, 0, 1] {
                    if (dr, dc) == (0, 0) {
                        continue;
                    }
                    let (rr, cc) = (r as isize + dr, c as isize + dc);
                    let outside = rr < 0
                        || cc < 0
                        || rr >= grid.height() as isize
                        || cc >= grid.width() as isize;
                    if outside || grid.get(rr as usize, cc as usize) == Some(true) {
                        n += 1;
                    }
                }
            }
            if n == 1 {
                out.push(Cell { row: r, col: c });
            }
        }
    }
    out
}

fn grid_strategy(max: usize) -> impl Strategy<Value = OccupancyGrid> {
    (1..=max, 1..=max, 0.0f64..0.6).prop_flat_map(|(w, h, density)| {
        proptest::collection::vec(proptest::bool::weighted(density), w * h)
            .prop_map(move |cells| OccupancyGrid::from_cells(w, h, cells).unwrap())
    })
}

/// The 8 symmetries of the square acting on a `w × h` grid: `(transpose, flip rows, flip
/// cols)`, applied in that order.
type Symmetry = (bool, bool, bool);

fn map_cell(s: Symmetry, w: usize, h: usize, cell: Cell) -> Cell {
    let (mut r, mut c, mut hh, mut ww) = (cell.row, cell.col, h, w);
    if s.0 {
        std::mem::swap(&mut r, &mut c);
        std::mem::swap(&mut hh, &mut ww);
    }
    if s.1 {
        r = hh - 1 - r;
    }
    if s.2 {
        c = ww - 1 - c;
    }
    Cell { row: r, col: c }
}

fn transform(s: Symmetry, g: &OccupancyGrid) -> OccupancyGrid {
    let (w, h) = (g.width(), g.height());
    let (nw, nh) = if s.0 { (h, w) } else { (w, h) };
    let mut out = OccupancyGrid::new(nw, nh).unwrap();
    for r in 0..h {
        for c in 0..w {
            let t = map_cell(s, w, h, Cell { row: r, col: c });
            *out.get_mut(t.row, t.col).unwrap() = g.get(r, c).unwrap();
        }
    }
    out
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn corners_equal_brute_force(grid in grid_strategy(40)) {
        let corners = convex_corners(&grid);
        prop_assert_eq!(&corners, &brute_force(&grid)); // same set, same row-major order
        for c in &corners {
            prop_assert!(is_convex_corner(&grid, c.row, c.col));
        }
    }

    #[test]
    fn corners_are_equivariant_under_the_8_symmetries(
        grid in grid_strategy(24),
        s in (any::<bool>(), any::<bool>(), any::<bool>()),
    ) {
        let (w, h) = (grid.width(), grid.height());
        let moved: BTreeSet<Cell> = convex_corners(&grid).into_iter().map(|c| map_cell(s, w, h, c)).collect();
        let of_moved: BTreeSet<Cell> = convex_corners(&transform(s, &grid)).into_iter().collect();
        prop_assert_eq!(moved, of_moved);
    }

    #[test]
    fn an_isolated_rectangle_has_its_four_diagonal_cells(
        (w, h) in (8usize..30, 8usize..30),
        (rh, rw) in (2usize..6, 2usize..6),
        (dr, dc) in (0usize..100, 0usize..100),
    ) {
        // Keep two free cells between the rectangle and the border, so the border's own
        // corners never touch the rectangle's neighbourhood.
        prop_assume!(rh + 4 < h && rw + 4 < w);
        let r0 = 2 + dr % (h - rh - 3);
        let c0 = 2 + dc % (w - rw - 3);
        prop_assume!(r0 + rh + 2 <= h && c0 + rw + 2 <= w);
        let grid = OccupancyGrid::from_fn(w, h, |r, c| (r0..r0 + rh).contains(&r) && (c0..c0 + rw).contains(&c)).unwrap();
        let corners: BTreeSet<Cell> = convex_corners(&grid).into_iter().collect();
        let expected: BTreeSet<Cell> = [
            (r0 - 1, c0 - 1), (r0 - 1, c0 + rw), (r0 + rh, c0 - 1), (r0 + rh, c0 + rw),
        ].into_iter().map(|(row, col)| Cell { row, col }).collect();
        prop_assert_eq!(corners, expected);
    }
}

#[test]
fn empty_full_and_thin_grids() {
    for (w, h) in [(1, 1), (1, 7), (7, 1), (2, 2), (30, 20)] {
        let empty = OccupancyGrid::new(w, h).unwrap();
        assert!(convex_corners(&empty).is_empty(), "{w}x{h} empty");
        let full = OccupancyGrid::from_fn(w, h, |_, _| true).unwrap();
        assert!(convex_corners(&full).is_empty(), "{w}x{h} full");
    }
    // Thin grids with content: only "no panic and equal to the rule" can be asked of them.
    for (w, h) in [(1, 9), (9, 1), (2, 9), (9, 2)] {
        let g = OccupancyGrid::from_fn(w, h, |r, c| (r * 7 + c * 3) % 4 == 0).unwrap();
        assert_eq!(convex_corners(&g), brute_force(&g));
    }
}

fn orient(a: &Point, b: &Point, c: &Point) -> f64 {
    orient2d(
        Coord { x: a.x, y: a.y },
        Coord { x: b.x, y: b.y },
        Coord { x: c.x, y: c.y },
    )
}

/// Carathéodory: `p` is in the closed hull of `s` iff it is one of the points, on a segment
/// between two of them, or in a closed triangle of three (exact orientation tests).
fn in_hull_brute_force(s: &[Point], p: &Point) -> bool {
    let on_seg = |a: &Point, b: &Point| {
        orient(a, b, p) == 0.0
            && p.x >= a.x.min(b.x)
            && p.x <= a.x.max(b.x)
            && p.y >= a.y.min(b.y)
            && p.y <= a.y.max(b.y)
    };
    let n = s.len();
    for i in 0..n {
        if s[i] == *p {
            return true;
        }
        for j in i + 1..n {
            if on_seg(&s[i], &s[j]) {
                return true;
            }
            for k in j + 1..n {
                let (a, b, c) = (&s[i], &s[j], &s[k]);
                if orient(a, b, c) == 0.0 {
                    continue; // a degenerate triangle is covered by its segments
                }
                let d = [orient(a, b, p), orient(b, c, p), orient(c, a, p)];
                if d.iter().all(|&x| x >= 0.0) || d.iter().all(|&x| x <= 0.0) {
                    return true;
                }
            }
        }
    }
    false
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn partition_is_exact(
        cells in proptest::collection::btree_set((0usize..20, 0usize..20), 0..40),
        mask_bits in any::<u64>(),
        start in (0usize..20, 0usize..20),
        goal in (0usize..20, 0usize..20),
        offset in (0.0f64..0.49, 0.0f64..0.49),
    ) {
        let corners: Vec<Cell> = cells.iter().map(|&(row, col)| Cell { row, col }).collect();
        let in_mask = |c: Cell| (mask_bits >> ((c.row * 7 + c.col * 3) % 64)) & 1 == 1;
        let bounds = Bounds::new(Point::new(-0.5, -0.5), Point::new(19.5, 19.5)).unwrap();
        // Start off the lattice too, so hull edges pass between cell centres.
        let s = Point::new(start.1 as f64 + offset.0, start.0 as f64);
        let g = Point::new(goal.1 as f64, goal.0 as f64 + offset.1);
        let problem = Problem::new(s, g, bounds).unwrap();
        let parts = partition_corners(&corners, in_mask, &problem);

        let all: BTreeSet<(u64, u64)> = corners.iter().map(|c| (c.point().x.to_bits(), c.point().y.to_bits())).collect();
        let key = |p: &Point| (p.x.to_bits(), p.y.to_bits());
        let mut seen = BTreeSet::new();
        for p in parts.predicted.iter().chain(&parts.inside).chain(&parts.outside) {
            prop_assert!(seen.insert(key(p)), "a corner is in two sets");
        }
        prop_assert_eq!(seen, all);

        let cell_of = |p: &Point| Cell { row: p.y as usize, col: p.x as usize };
        let mut spanning = parts.predicted.clone();
        spanning.extend([s, g]);
        for p in &parts.predicted {
            prop_assert!(in_mask(cell_of(p)));
            prop_assert!(parts.hull.contains(p));
        }
        for p in &parts.inside {
            prop_assert!(!in_mask(cell_of(p)));
            prop_assert!(in_hull_brute_force(&spanning, p), "{p:?} is not in the hull");
        }
        for p in &parts.outside {
            prop_assert!(!in_mask(cell_of(p)));
            prop_assert!(!in_hull_brute_force(&spanning, p), "{p:?} is in the hull");
        }
        for v in parts.hull.vertices() {
            prop_assert!(spanning.contains(v));
        }
    }
}
