//! LTA* against the full visibility-graph search, and the path's own guarantees.
mod common;

use cnrrt_core::{Point, Problem, SeededRng};
use cnrrt_corners::convex_corners;
use cnrrt_grid::generate::sample_pairs;
use cnrrt_grid::{OccupancyGrid, Regions};
use cnrrt_lta::{VisibilityGraph, lta_star, lta_star_with_corners};
use common::{check, fixture_problems, generated_maps};

#[test]
fn lta_star_equals_the_full_graph_on_every_fixture() {
    for (name, grid, problem) in fixture_problems() {
        let lta = lta_star(&grid, &problem).unwrap();
        let full = VisibilityGraph::new(&grid, &problem)
            .unwrap()
            .shortest_path();
        assert!(lta.solution.is_success(), "{name}");
        check(&grid, &problem, &lta, &full, &name);
    }
}

/// The seeded sweep: generated 96×96 maps of every density and several margins, ten pairs
/// each, plus pairs that are unreachable, start on a corner, and mutually visible.
#[test]
fn lta_star_equals_the_full_graph_on_generated_problems() {
    let mut problems = 0;
    for (density, margin, seed, opts, map) in generated_maps(0..24) {
        let grid = &map.planning;
        let corners = convex_corners(grid);
        let mut rng = SeededRng::new(seed);
        let mut pairs = sample_pairs(grid, 10, &opts, &mut rng);
        // A corner as the start, and arbitrary free cells (maybe unreachable).
        if let Some(c) = corners.first() {
            pairs.push((c.point(), map.goal));
        }
        let free: Vec<(usize, usize)> = (0..96)
            .flat_map(|r| (0..96).map(move |c| (r, c)))
            .filter(|&(r, c)| grid.get(r, c) == Some(false))
            .collect();
        for _ in 0..4 {
            let (a, b) = (free[rng.index(free.len())], free[rng.index(free.len())]);
            pairs.push((
                OccupancyGrid::cell_center(a.0, a.1),
                OccupancyGrid::cell_center(b.0, b.1),
            ));
        }
        let graph_problem = |s: Point, g: Point| Problem::new(s, g, grid.bounds()).unwrap();
        let regions = Regions::new(grid);
        for (s, g) in pairs {
            let problem = graph_problem(s, g);
            let lta = lta_star_with_corners(grid, &corners, &problem).unwrap();
            let full = VisibilityGraph::with_corners(grid, &corners, &problem)
                .unwrap()
                .shortest_path();
            let what = format!("{density} margin {margin} seed {seed} {s:?}->{g:?}");
            check(grid, &problem, &lta, &full, &what);
            let reachable =
                regions.connected((s.y as usize, s.x as usize), (g.y as usize, g.x as usize));
            // Cell centres: reachable exactly when the regions are connected.
            assert_eq!(lta.solution.is_success(), reachable, "{what}");
            problems += 1;
        }
    }
    assert!(problems >= 3000, "only {problems} problems");
}

#[test]
fn edge_cases() {
    let grid = OccupancyGrid::from_fn(20, 12, |r, c| c == 10 && r < 9).unwrap();
    let b = grid.bounds();
    // Start equal to goal.
    let same = Problem::new(Point::new(2.0, 2.0), Point::new(2.0, 2.0), b).unwrap();
    let s = lta_star(&grid, &same).unwrap();
    assert_eq!(s.solution.path, vec![same.start, same.goal]);
    assert!(s.waypoints().is_empty());
    // Mutually visible: the straight segment; only the start is expanded (once per pass).
    let vis = Problem::new(Point::new(2.0, 2.0), Point::new(8.0, 8.0), b).unwrap();
    let s = lta_star(&grid, &vis).unwrap();
    assert_eq!(s.solution.path, vec![vis.start, vis.goal]);
    assert!(s.solution.iterations <= 2, "{}", s.solution.iterations);
    // Around the wall's end: one waypoint, the corner below it.
    let around = Problem::new(Point::new(5.0, 2.0), Point::new(15.0, 2.0), b).unwrap();
    let s = lta_star(&grid, &around).unwrap();
    assert_eq!(
        s.waypoints(),
        &[Point::new(9.0, 9.0), Point::new(11.0, 9.0)]
    );
    // Unreachable: a sealed wall; a clean no-path.
    let sealed = OccupancyGrid::from_fn(20, 12, |_, c| c == 10).unwrap();
    let p = Problem::new(Point::new(5.0, 2.0), Point::new(15.0, 2.0), sealed.bounds()).unwrap();
    let s = lta_star(&sealed, &p).unwrap();
    assert!(!s.solution.is_success() && s.solution.length.is_infinite());
    // A bent corridor one cell wide has no convex corner: the grid fallback finds the path.
    let corridor = OccupancyGrid::from_ascii("#####\n#...#\n###.#\n###.#\n#####").unwrap();
    assert!(convex_corners(&corridor).is_empty());
    let p = Problem::new(
        Point::new(1.0, 1.0),
        Point::new(3.0, 3.0),
        corridor.bounds(),
    )
    .unwrap();
    let s = lta_star(&corridor, &p).unwrap();
    assert!(s.grid_fallback);
    assert_eq!(
        s.solution.path,
        vec![p.start, Point::new(3.0, 1.0), p.goal],
        "taut through the bend"
    );
    assert_eq!(s.solution.length, 4.0);
    assert!(
        !VisibilityGraph::new(&corridor, &p)
            .unwrap()
            .shortest_path()
            .solution
            .is_success()
    );
    // Start inside an obstacle: a typed error.
    let bad = Problem::new(Point::new(10.0, 2.0), Point::new(15.0, 2.0), b).unwrap();
    assert!(
        lta_star(&grid, &bad)
            .unwrap_err()
            .to_string()
            .contains("start")
    );
}
