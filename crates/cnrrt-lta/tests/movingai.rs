//! LTA* on real Moving AI street maps (margin 0) against the `.scen` octile optima.
use cnrrt_core::{Point, Problem};
use cnrrt_corners::convex_corners;
use cnrrt_grid::{io, reference};
use cnrrt_lta::{PreparedLta, VisibilityGraph, lta_star_with_corners};
use std::path::PathBuf;

fn data() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/movingai")
}

/// Any-angle paths that bend only at corner cells against 8-connected optima. The corner model
/// cannot bend inside a passage one or two cells wide (no cell there has exactly one occupied
/// neighbour), so a few queries are longer than their octile path: at most 10% + 2 cells
/// (docs/decisions.md). On average the corner paths must be several percent shorter.
#[test]
fn any_angle_lengths_beat_the_octile_optima() {
    const RELATIVE: f64 = 0.10;
    const ABSOLUTE: f64 = 2.0;
    let mut ratios = Vec::new();
    for name in ["Berlin_0_256", "Boston_0_256", "Paris_0_256"] {
        let dir = data();
        let grid = io::load_movingai_map(dir.join(format!("{name}.map"))).unwrap();
        let scen = io::load_scen(dir.join(format!("{name}.map.scen"))).unwrap();
        let corners = convex_corners(&grid);
        // Every 25th scenario: all buckets, short to long.
        for s in scen.iter().step_by(25) {
            let start = Point::new(s.start.0 as f64, s.start.1 as f64);
            let goal = Point::new(s.goal.0 as f64, s.goal.1 as f64);
            let problem = Problem::new(start, goal, grid.bounds()).unwrap();
            let r = lta_star_with_corners(&grid, &corners, &problem).unwrap();
            assert!(
                r.solution.is_success(),
                "{name} {start:?}->{goal:?}: no path"
            );
            assert!(reference::is_valid_path_brute_force(
                &grid,
                &r.solution.path
            ));
            let len = r.solution.length;
            let allowed = (1.0 + RELATIVE) * s.optimal + ABSOLUTE;
            assert!(
                len <= allowed,
                "{name} {start:?}->{goal:?}: {len} vs octile {}",
                s.optimal
            );
            if s.optimal > 0.0 {
                ratios.push(len / s.optimal);
            }
        }
    }
    let mean = ratios.iter().sum::<f64>() / ratios.len() as f64;
    eprintln!(
        "{} queries, mean any-angle / octile = {mean:.4}",
        ratios.len()
    );
    assert!(ratios.len() >= 100);
    assert!(
        mean < 0.97,
        "mean ratio {mean}: not several percent shorter"
    );
}

/// A prepared street map answers its scenarios with the optimum: the full visibility graph's
/// length on a few (it costs a check per pair of 2 284 corners each), one-shot LTA*'s —
/// itself tested against the graph — on the rest.
#[test]
fn a_prepared_street_map_finds_the_optimum() {
    let dir = data();
    let grid = io::load_movingai_map(dir.join("Berlin_0_256.map")).unwrap();
    let scen = io::load_scen(dir.join("Berlin_0_256.map.scen")).unwrap();
    let map = PreparedLta::new(grid);
    let grid = map.grid();
    for (k, s) in scen.iter().step_by(37).enumerate() {
        let start = Point::new(s.start.0 as f64, s.start.1 as f64);
        let goal = Point::new(s.goal.0 as f64, s.goal.1 as f64);
        let problem = Problem::new(start, goal, grid.bounds()).unwrap();
        let prepared = map.search(&problem).unwrap();
        let reference = if k % 10 == 0 {
            VisibilityGraph::with_corners(grid, map.corners(), &problem)
                .unwrap()
                .shortest_path()
        } else {
            lta_star_with_corners(grid, map.corners(), &problem).unwrap()
        };
        let (a, b) = (prepared.solution.length, reference.solution.length);
        assert!(
            (a - b).abs() <= 1e-9 * b.max(1.0),
            "{start:?}->{goal:?}: prepared {a} vs {b}"
        );
        assert!(reference::is_valid_path_brute_force(
            grid,
            &prepared.solution.path
        ));
    }
}
