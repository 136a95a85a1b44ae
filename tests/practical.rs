//! The practical profile's ingredients, each checked against an independent reference: the
//! brute-force validity rule, the LTA* optimum, and the paper profile it must leave alone.
use cnrrt::core::{Point, StopReason, path_length, reachable_prefix, shortcut_path, tighten_path};
use cnrrt::grid::families::{Family, generate_family_map};
use cnrrt::grid::generate::{Density, GeneratorOptions, generate_map};
use cnrrt::grid::{Mask, OccupancyGrid, reference};
use cnrrt::{PlannerKind, PracticalSettings, Profile};

mod common;
use common::Case;

fn lta_length(q: &Case) -> f64 {
    q.optimum().length
}

/// The training label's shape: the LTA* waypoints grown by 6 cells (an oracle prediction).
fn label(q: &Case) -> Mask {
    let s = q.optimum();
    let (w, h) = (q.planning().width(), q.planning().height());
    Mask::from_fn(w, h, |r, c| {
        s.path
            .iter()
            .any(|p| (p.x - c as f64).hypot(p.y - r as f64) <= 6.0)
    })
    .unwrap()
}

fn query_of(raw: OccupancyGrid, margin: f64, start: Point, goal: Point) -> Case {
    Case::new(raw, margin, start, goal)
}

fn family_queries(family: Family, seeds: std::ops::Range<u64>) -> Vec<Case> {
    let opts = GeneratorOptions::default();
    seeds
        .map(|seed| {
            // Seeds far from the committed evaluation set's 1..=20 and the tuning set's.
            let m = generate_family_map(family, 90_000 + seed, &opts).unwrap();
            query_of(m.raw, m.margin, m.start, m.goal)
        })
        .collect()
}

#[test]
fn the_paper_profile_is_the_paper_configuration() {
    let raw = OccupancyGrid::new(300, 200).unwrap();
    let q = query_of(raw, 2.0, Point::new(5.0, 5.0), Point::new(290.0, 190.0));
    for kind in PlannerKind::ALL {
        assert_eq!(
            Profile::Paper.config(kind, &q.problem, q.planning()),
            kind.paper_config()
        );
    }
    assert_eq!(
        Profile::Paper.sampler_options(),
        cnrrt::SamplerOptions::default()
    );
    assert_eq!(Profile::default(), Profile::Practical);
}

#[test]
fn practical_budgets_follow_the_map_and_the_distance() {
    let settings = PracticalSettings::default();
    let config = |side: usize, goal: f64| {
        let raw = OccupancyGrid::new(side, side).unwrap();
        let q = query_of(raw, 0.0, Point::new(1.0, 1.0), Point::new(goal, goal));
        settings.config(&q.problem, q.planning())
    };
    let (small, large) = (config(224, 200.0), config(1024, 1000.0));
    let diagonal = |side: f64| side * std::f64::consts::SQRT_2;
    assert!((small.step - settings.step_per_diagonal * diagonal(224.0)).abs() < 1e-9);
    assert!((large.step - settings.step_per_diagonal * diagonal(1024.0)).abs() < 1e-9);
    assert!((large.radius / large.step - settings.radius_per_step).abs() < 1e-12);
    assert!(large.max_iterations > 4 * small.max_iterations);
    assert!(small.max_iterations >= settings.iterations_per_reference as usize);
    // A short query on a big map still gets the map's budget floor (half the diagonal).
    let short = config(1024, 30.0);
    assert!(short.max_iterations >= large.max_iterations / 3);
    for c in [&small, &large, &short] {
        assert!(c.validate().is_ok());
        assert!(c.shortcut && c.tighten);
    }
}

/// Paths from the paper profile (zig-zag, many waypoints) on generated maps: shortcutting and
/// tightening keep the ends, stay valid by the brute-force rule, and never lengthen.
#[test]
fn tightening_keeps_paths_valid_and_never_longer() {
    let opts = GeneratorOptions::default();
    let mut tightened_below_shortcut = 0;
    for (i, density) in Density::ALL.into_iter().cycle().take(9).enumerate() {
        let m = generate_map(density, 80_000 + i as u64, &opts).unwrap();
        let q = query_of(m.raw, m.margin, m.start, m.goal);
        let s = q.paper(PlannerKind::RrtStar, None, i as u64);
        if !s.is_success() {
            continue;
        }
        let short = shortcut_path(&s.path, q.planning());
        let taut = tighten_path(&s.path, q.planning(), 12);
        for p in [&short, &taut] {
            assert_eq!(p.first(), s.path.first());
            assert_eq!(p.last(), s.path.last());
            assert!(reference::is_valid_path_brute_force(q.planning(), p));
        }
        assert!(path_length(&short) <= s.length + 1e-9);
        assert!(path_length(&taut) <= path_length(&short) + 1e-9);
        if path_length(&taut) < path_length(&short) - 0.5 {
            tightened_below_shortcut += 1;
        }
    }
    assert!(tightened_below_shortcut >= 3, "tightening never helped");
}

/// The reachable prefix is valid, and a little more of the segment is not: the bisection's
/// boundary, checked by the brute-force rule.
#[test]
fn the_reachable_prefix_ends_at_the_first_obstacle() {
    let opts = GeneratorOptions::default();
    let m = generate_map(Density::Hard, 80_100, &opts).unwrap();
    let grid = &m.planning;
    let mut rng = cnrrt::core::SeededRng::new(5);
    let (mut checked, mut blocked) = (0, 0);
    while checked < 300 {
        let a = Point::new(rng.uniform(0.0, 223.0), rng.uniform(0.0, 223.0));
        let b = Point::new(rng.uniform(0.0, 223.0), rng.uniform(0.0, 223.0));
        if !reference::is_valid_point_brute_force(grid, &a) {
            continue;
        }
        checked += 1;
        let length = (b - a).norm();
        match reachable_prefix(&a, &b, grid) {
            Some(p) => {
                assert!(reference::is_valid_segment_brute_force(grid, &a, &p));
                let t = (p - a).norm() / length;
                assert!((p - a).norm() >= 1.0 - 1e-9);
                if t < 1.0 {
                    blocked += 1;
                    let beyond = a + (b - a) * (t + 1.0 / 1024.0 + 1e-12).min(1.0);
                    assert!(!reference::is_valid_segment_brute_force(grid, &a, &beyond));
                }
            }
            None => {
                // Either too short, or blocked within the first cell.
                let one = a + (b - a) * (1.0 / length).min(1.0);
                assert!(length < 1.0 || !reference::is_valid_segment_brute_force(grid, &a, &one));
            }
        }
    }
    assert!(
        blocked > 50,
        "{blocked} blocked segments: the test exercised too little"
    );
}

/// The stall of a corner-only sampler behind long thin walls: with the exact answer as the
/// mask, the paper profile often freezes; the practical profile solves every seed, close to
/// the optimum.
#[test]
fn the_practical_profile_crosses_thin_walls_with_the_label_as_mask() {
    let kind = PlannerKind::ConvexNeuralRrtStar;
    let (mut paper_ok, mut practical_ok, mut runs) = (0, 0, 0);
    for q in family_queries(Family::ThinWalls, 0..6) {
        let mask = label(&q);
        let optimum = lta_length(&q);
        for seed in 0..4 {
            runs += 1;
            let under = |profile: Profile| q.with(profile, kind, Some(&mask), seed);
            paper_ok += under(Profile::Paper).is_success() as usize;
            let s = under(Profile::Practical);
            assert!(s.is_success(), "seed {seed}");
            assert!(reference::is_valid_path_brute_force(q.planning(), &s.path));
            assert!(s.length <= 1.03 * optimum, "{} vs {optimum}", s.length);
            practical_ok += 1;
        }
    }
    assert_eq!(practical_ok, runs);
    assert!(
        paper_ok < runs,
        "the paper profile never stalled: the test shows nothing"
    );
}

/// Every sampling planner under the practical profile on mazes and rooms: valid, close to
/// the optimum, and the same path for the same seed.
#[test]
fn every_sampling_planner_is_reliable_and_deterministic_in_practice() {
    let mut queries = family_queries(Family::Maze, 0..3);
    queries.extend(family_queries(Family::Rooms, 0..3));
    for q in &queries {
        let mask = label(q);
        let optimum = lta_length(q);
        for kind in PlannerKind::ALL
            .into_iter()
            .filter(|&k| k != PlannerKind::LtaStar)
        {
            let s = q.with(Profile::Practical, kind, Some(&mask), 3);
            assert!(s.is_success(), "{kind}");
            assert!(
                reference::is_valid_path_brute_force(q.planning(), &s.path),
                "{kind}"
            );
            assert!(
                s.length <= 1.05 * optimum,
                "{kind}: {} vs {optimum}",
                s.length
            );
            let again = q.with(Profile::Practical, kind, Some(&mask), 3);
            assert_eq!(again.path, s.path, "{kind}");
        }
    }
}

#[test]
fn unreachable_goals_end_cleanly_under_the_practical_profile() {
    // A wall across the map: the goal side is cut off.
    let raw = OccupancyGrid::from_fn(80, 60, |_, c| (38..42).contains(&c)).unwrap();
    let q = query_of(raw, 1.0, Point::new(5.0, 30.0), Point::new(75.0, 30.0));
    let mask = Mask::from_fn(80, 60, |r, _| r == 30).unwrap();
    for kind in PlannerKind::ALL {
        let s = q.with(Profile::Practical, kind, Some(&mask), 1);
        assert!(!s.is_success(), "{kind}");
        // The flood fill answers before any sample is drawn; the paper profile spends its
        // budget, as the paper's planner does.
        assert_eq!(s.stop_reason, StopReason::SearchComplete, "{kind}");
        if kind != PlannerKind::LtaStar {
            assert_eq!(s.iterations, 0, "{kind}");
            let paper = q.with(Profile::Paper, kind, Some(&mask), 1);
            assert!(!paper.is_success() && paper.iterations > 0, "{kind}");
        }
    }
}

#[test]
fn practical_budgets_follow_the_walk_through_a_maze() {
    // Walls across the map from alternate sides, each leaving a 20-cell gap: any path from
    // the top to the bottom crosses the map once per band, so it is at least
    // bands × (width − 2 · gap − margin) long, far more than the straight distance.
    let (side, band, gap) = (400usize, 40usize, 20usize);
    let raw = OccupancyGrid::from_fn(side, side, |r, c| {
        r % band == band / 2
            && if (r / band) % 2 == 0 {
                c < side - gap
            } else {
                c >= gap
            }
    })
    .unwrap();
    let q = query_of(raw, 1.0, Point::new(200.0, 2.0), Point::new(200.0, 397.0));
    let settings = PracticalSettings::default();
    let config = settings.config(&q.problem, q.planning());
    let walls = side / band;
    let shortest_at_least = ((walls - 1) * (side - 2 * gap - 2)) as f64;
    let per_cell = settings.iterations_per_reference / cnrrt::REFERENCE_DIAGONAL;
    assert!(config.max_iterations as f64 >= per_cell * shortest_at_least);
    assert!(config.max_iterations > 5 * by_distance_config(&settings, &q).max_iterations);
    // On an open map the walk and the distance agree to within √2.
    let open = query_of(
        OccupancyGrid::new(side, side).unwrap(),
        1.0,
        Point::new(2.0, 2.0),
        Point::new(397.0, 397.0),
    );
    let (walk, straight) = (
        settings
            .config(&open.problem, open.planning())
            .max_iterations as f64,
        by_distance_config(&settings, &open).max_iterations as f64,
    );
    assert!(walk >= straight && walk <= straight * std::f64::consts::SQRT_2 + 1.0);
}

/// A plan with the default options searches the walk once for both its unreachable-goal
/// answer and its budget: its settings must be the profile's own, on open and walled maps.
#[test]
fn a_default_plan_runs_the_profiles_own_settings() {
    // The wall's detour is three times the distance, which is itself past the reference, so
    // a budget by distance alone would differ.
    let walled = OccupancyGrid::from_fn(400, 300, |r, c| c == 200 && r > 5).unwrap();
    let open = OccupancyGrid::new(400, 300).unwrap();
    for raw in [walled, open] {
        let q = query_of(raw, 1.0, Point::new(5.0, 290.0), Point::new(395.0, 290.0));
        let by_distance = by_distance_config(&PracticalSettings::default(), &q);
        for kind in [PlannerKind::RrtStar, PlannerKind::NeuralRrtStar] {
            let options = cnrrt::PlanOptions::practical(3);
            let query = cnrrt::Query::new(q.problem.start, q.problem.goal);
            let mask = Mask::from_fn(400, 300, |r, _| r < 8).unwrap();
            let plan = q
                .map
                .plan(kind, &query, cnrrt::Guidance::Mask(&mask), &options)
                .unwrap();
            let expected = Profile::Practical.config(kind, &q.problem, q.planning());
            assert_eq!(plan.config.as_ref(), Some(&expected), "{kind}");
            if q.planning().cells()[200 + 100 * 400] {
                assert!(expected.max_iterations > 2 * by_distance.max_iterations);
            }
            assert!(plan.solution.is_success(), "{kind}");
        }
    }
}

fn by_distance_config(settings: &PracticalSettings, q: &Case) -> cnrrt::core::RrtStarConfig {
    PracticalSettings {
        route_weight: 0.0,
        ..*settings
    }
    .config(&q.problem, q.planning())
}

/// A path found by the reliability harness (generated sparse map 50016, Convex-Neural RRT*,
/// seed 4, shortcut): one rounded cut point used to land on a cell boundary the path only
/// grazed, and the tightened path failed the brute-force rule.
#[test]
fn tightening_a_grazing_path_stays_valid() {
    let m = generate_map(Density::Sparse, 50_016, &GeneratorOptions::default()).unwrap();
    let path: Vec<Point> = [
        [10.0, 74.0],
        [155.0, 75.0],
        [160.69438157943304, 76.72127324579212],
        [188.0, 86.0],
        [201.0, 96.0],
        [202.78503030211644, 97.78503030211643],
        [211.0, 106.0],
    ]
    .iter()
    .map(|&[x, y]| Point::new(x, y))
    .collect();
    assert!(reference::is_valid_path_brute_force(&m.planning, &path));
    let taut = tighten_path(&path, &m.planning, 12);
    assert!(reference::is_valid_path_brute_force(&m.planning, &taut));
    assert!(path_length(&taut) <= path_length(&path));
}
