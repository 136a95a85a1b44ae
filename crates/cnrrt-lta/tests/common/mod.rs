//! What the integration tests share: the fixture problems and the independent checks of
//! one answer against the full visibility graph.
#![allow(dead_code)] // each test file uses its own part

use cnrrt_core::{Point, Problem};
use cnrrt_corners::convex_corners;
use cnrrt_grid::generate::{Density, GeneratedMap, GeneratorOptions, Scenario, generate_map};
use cnrrt_grid::{OccupancyGrid, io, reference};
use cnrrt_lta::LtaSolution;
use std::path::PathBuf;

/// The 18 fixture problems (fixtures/maps/scenarios.json): name, inflated grid, problem.
pub fn fixture_problems() -> Vec<(String, OccupancyGrid, Problem)> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/maps");
    let scenarios: Vec<Scenario> =
        cnrrt_grid::scenarios::load_scenarios(dir.join("scenarios.json")).unwrap();
    scenarios
        .iter()
        .map(|s| {
            let grid = io::load_map(dir.join(&s.map))
                .unwrap()
                .inflate(s.margin)
                .unwrap();
            let problem = Problem::new(
                Point::new(s.start[0], s.start[1]),
                Point::new(s.goal[0], s.goal[1]),
                grid.bounds(),
            )
            .unwrap();
            (s.map.clone(), grid, problem)
        })
        .collect()
}

/// A generated 96×96 map of every density at margins 0, 1 and 2 for each of `seeds` (the
/// ones the generator can make), with the options it was made with.
pub fn generated_maps(
    seeds: std::ops::Range<u64>,
) -> Vec<(Density, f64, u64, GeneratorOptions, GeneratedMap)> {
    let mut maps = Vec::new();
    for density in Density::ALL {
        for margin in [0.0, 1.0, 2.0] {
            for seed in seeds.clone() {
                let opts = GeneratorOptions {
                    width: 96,
                    height: 96,
                    margin,
                    min_distance: 20.0,
                    reject_visible: false,
                };
                if let Ok(map) = generate_map(density, seed, &opts) {
                    maps.push((density, margin, seed, opts, map));
                }
            }
        }
    }
    maps
}

/// Every guarantee of one LTA* answer, checked independently of the search.
pub fn check(
    grid: &OccupancyGrid,
    problem: &Problem,
    lta: &LtaSolution,
    full: &LtaSolution,
    what: &str,
) {
    let (a, b) = (&lta.solution, &full.solution);
    if lta.grid_fallback {
        // The corners do not connect the ends: the graph has no path, LTA* the grid's.
        assert!(
            !b.is_success(),
            "{what}: fallback although the graph has a path"
        );
        assert!(a.is_success(), "{what}: fallback without a path");
        assert!(
            reference::is_valid_path_brute_force(grid, &a.path),
            "{what}: invalid fallback path"
        );
        assert_eq!(a.path.first(), Some(&problem.start), "{what}");
        assert_eq!(a.path.last(), Some(&problem.goal), "{what}");
        return;
    }
    assert_eq!(a.is_success(), b.is_success(), "{what}: success differs");
    if !a.is_success() {
        return;
    }
    assert!(
        (a.length - b.length).abs() <= 1e-9 * b.length.max(1.0),
        "{what}: LTA* {} vs graph {}",
        a.length,
        b.length
    );
    let p = &a.path;
    assert_eq!(p.first(), Some(&problem.start), "{what}");
    assert_eq!(p.last(), Some(&problem.goal), "{what}");
    assert!(
        reference::is_valid_path_brute_force(grid, p),
        "{what}: invalid segment"
    );
    assert!(
        a.length >= problem.straight_line_distance() - 1e-12,
        "{what}"
    );
    // Taut: no intermediate waypoint can be dropped.
    for i in 1..p.len().saturating_sub(1) {
        assert!(
            !reference::is_valid_segment_brute_force(grid, &p[i - 1], &p[i + 1]),
            "{what}: waypoint {i} removable"
        );
    }
    // Waypoints are corners.
    let corners = convex_corners(grid);
    for w in lta.waypoints() {
        assert!(
            corners.iter().any(|c| c.point() == *w),
            "{what}: {w:?} is not a corner"
        );
    }
}
