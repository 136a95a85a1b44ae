//! The CI slice of the stress sweep (`cnrrt-bench stress` runs 10 000): 360 problems, two
//! full cycles of density × margin × size × endpoint kind, every planner, no broken invariant.
use cnrrt::core::Point;
use cnrrt::grid::OccupancyGrid;
use cnrrt_bench::stress::{
    StressOptions, check_problem, solvable_by_grid_search, stress_problem, stress_variants,
};

#[test]
fn a_slice_of_the_sweep_breaks_no_invariant() {
    let options = StressOptions {
        problems: 360,
        iterations: 300,
        ..StressOptions::default()
    };
    let (mut checked, mut solvable, mut unsolvable) = (0, 0, 0);
    for i in 0..options.problems {
        let Some(problem) = stress_problem(&options, i) else {
            continue;
        };
        let outcome = check_problem(&problem, &stress_variants(), options.iterations);
        assert!(
            outcome.violations.is_empty(),
            "problem {i}: {:?}",
            outcome.violations
        );
        checked += 1;
        if outcome.solvable {
            solvable += 1;
        } else {
            unsolvable += 1;
        }
    }
    assert!(checked >= 300, "only {checked} problems generated");
    assert!(
        solvable >= 50 && unsolvable >= 20,
        "{solvable} / {unsolvable}"
    );
}

/// Problems of the full sweep that once broke an invariant (LTA* found no path where the
/// corners did not connect the ends; fixed by its grid fallback): replayed every run.
const FOUND_BUGS: [usize; 8] = [2662, 3115, 3536, 3728, 3905, 6433, 7390, 8283];

#[test]
fn the_problems_that_found_bugs_stay_fixed() {
    let options = StressOptions::default();
    for i in FOUND_BUGS {
        let problem = stress_problem(&options, i).expect("the problem generates");
        let outcome = check_problem(&problem, &stress_variants(), options.iterations);
        assert!(outcome.solvable, "problem {i}");
        assert!(
            outcome.violations.is_empty(),
            "problem {i}: {:?}",
            outcome.violations
        );
    }
}

#[test]
fn the_grid_search_follows_the_segment_rule() {
    // Free cells touching only at a lattice corner are not joined (the diagonal touches both
    // occupied cells); a gap of one free cell is passable.
    let g = OccupancyGrid::from_ascii(".#.\n#..\n...").unwrap();
    let p = |x: f64, y: f64| Point::new(x, y);
    assert!(!solvable_by_grid_search(&g, &p(0.0, 0.0), &p(2.0, 2.0)));
    assert!(solvable_by_grid_search(&g, &p(2.0, 0.0), &p(0.0, 2.0)));
    // Inside-cell endpoints join their cell's centre.
    assert!(solvable_by_grid_search(&g, &p(2.3, -0.4), &p(0.2, 2.4)));
    let wall = OccupancyGrid::from_ascii("..#..\n..#..").unwrap();
    assert!(!solvable_by_grid_search(&wall, &p(0.0, 0.0), &p(4.0, 1.0)));
    assert!(solvable_by_grid_search(&wall, &p(1.0, 1.0), &p(1.0, 1.0)));
}
