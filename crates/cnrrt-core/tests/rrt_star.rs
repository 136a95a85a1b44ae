//! RRT* against worlds whose optimum is known in closed form, plus its stopping rules and
//! configuration errors.
use cnrrt_core::{
    Bounds, ConfigError, Control, EarlyStop, Informed, Point, Problem, RrtStar, RrtStarConfig,
    SeededRng, StopReason, Uniform, Validity, path_length, path_smoothness,
};
use std::time::Duration;

/// A 100×100 square with a wall `45 ≤ x ≤ 55, y < 80`; segments are checked exactly (a
/// segment is invalid iff it meets the wall rectangle).
struct Wall;
impl Validity for Wall {
    fn is_valid_point(&self, p: &Point) -> bool {
        (0.0..100.0).contains(&p.x)
            && (0.0..100.0).contains(&p.y)
            && !((45.0..=55.0).contains(&p.x) && p.y < 80.0)
    }
    fn is_valid_segment(&self, a: &Point, b: &Point) -> bool {
        if !self.is_valid_point(a) || !self.is_valid_point(b) {
            return false;
        }
        // Clip the segment to the slab 45 ≤ x ≤ 55 and test its lowest y there.
        let (lo, hi) = if a.x <= b.x { (a, b) } else { (b, a) };
        if hi.x < 45.0 || lo.x > 55.0 {
            return true;
        }
        let y_at = |x: f64| {
            if hi.x == lo.x {
                lo.y.min(hi.y)
            } else {
                lo.y + (hi.y - lo.y) * (x - lo.x) / (hi.x - lo.x)
            }
        };
        let (x0, x1) = (lo.x.max(45.0), hi.x.min(55.0));
        y_at(x0).min(y_at(x1)) >= 80.0
    }
}

/// The exact shortest path around the wall's end.
fn wall_optimum() -> f64 {
    2.0 * 35.0f64.hypot(70.0) + 10.0
}

fn wall_problem() -> Problem {
    let bounds = Bounds::new(Point::new(0.0, 0.0), Point::new(100.0, 100.0)).unwrap();
    Problem::new(Point::new(10.0, 10.0), Point::new(90.0, 10.0), bounds).unwrap()
}

fn planner(iterations: usize) -> RrtStar {
    RrtStar::new(RrtStarConfig {
        max_iterations: iterations,
        ..RrtStarConfig::paper()
    })
    .unwrap()
}

fn check_solution_invariants(s: &cnrrt_core::Solution, problem: &Problem, v: &dyn Validity) {
    assert_eq!(s.path.first(), Some(&problem.start));
    assert_eq!(s.path.last(), Some(&problem.goal));
    assert!(v.is_valid_path(&s.path));
    assert_eq!(s.length, path_length(&s.path));
    assert_eq!(s.smoothness, path_smoothness(&s.path));
    assert!(s.length >= problem.straight_line_distance());
    assert_eq!(s.cost_trace.len(), s.iterations);
    assert!(
        s.cost_trace.windows(2).all(|w| w[1] <= w[0]),
        "trace increases"
    );
    let first = s.first_solution_iteration.expect("solved");
    assert!(
        s.cost_trace[..first.saturating_sub(1)]
            .iter()
            .all(|c| c.is_infinite())
    );
    assert!(s.cost_trace[first - 1].is_finite());
    // The tree's cost of the goal equals the path's length (costs were propagated).
    assert!((s.cost_trace.last().unwrap() - s.length).abs() < 1e-9 * s.length);
}

#[test]
fn uniform_and_informed_approach_the_exact_optimum_around_a_wall() {
    let problem = wall_problem();
    let opt = wall_optimum();
    for seed in 0..5 {
        for (name, s) in [
            (
                "uniform",
                planner(4000).plan(&problem, &Wall, &Uniform, seed).unwrap(),
            ),
            (
                "informed",
                planner(4000)
                    .plan(&problem, &Wall, &Informed, seed)
                    .unwrap(),
            ),
        ] {
            assert!(s.is_success(), "{name} seed {seed} failed");
            check_solution_invariants(&s, &problem, &Wall);
            assert!(
                s.length >= opt - 1e-9,
                "{name}: {} below the optimum {opt}",
                s.length
            );
            assert!(
                s.length <= 1.15 * opt,
                "{name} seed {seed}: {} vs optimum {opt}",
                s.length
            );
        }
    }
}

#[test]
fn same_seed_same_path_other_seed_other_path() {
    let problem = wall_problem();
    let p = planner(1500);
    let a = p.plan(&problem, &Wall, &Uniform, 7).unwrap();
    let b = p.plan(&problem, &Wall, &Uniform, 7).unwrap();
    assert_eq!(a.path, b.path);
    assert_eq!(a.cost_trace, b.cost_trace);
    let c = p.plan(&problem, &Wall, &Uniform, 8).unwrap();
    assert_ne!(a.path, c.path);
}

/// The goal sealed inside a box: no path, the full budget is used, and the call returns.
#[test]
fn unreachable_goal_is_a_clean_no_path() {
    struct Sealed;
    impl Validity for Sealed {
        fn is_valid_point(&self, p: &Point) -> bool {
            let in_box = (70.0..=90.0).contains(&p.x) && (70.0..=90.0).contains(&p.y);
            let wall = in_box && !((72.0..88.0).contains(&p.x) && (72.0..88.0).contains(&p.y));
            (0.0..100.0).contains(&p.x) && (0.0..100.0).contains(&p.y) && !wall
        }
        fn is_valid_segment(&self, a: &Point, b: &Point) -> bool {
            (0..=400).all(|i| self.is_valid_point(&(a + (b - a) * (i as f64 / 400.0))))
        }
    }
    let bounds = Bounds::new(Point::new(0.0, 0.0), Point::new(100.0, 100.0)).unwrap();
    let problem = Problem::new(Point::new(10.0, 10.0), Point::new(80.0, 80.0), bounds).unwrap();
    let s = planner(2000).plan(&problem, &Sealed, &Informed, 1).unwrap();
    assert!(!s.is_success());
    assert!(s.path.is_empty() && s.length.is_infinite());
    assert_eq!(s.iterations, 2000);
    assert_eq!(s.stop_reason, StopReason::MaxIterations);
    assert!(s.cost_trace.iter().all(|c| c.is_infinite()));
}

#[test]
fn stopping_rules() {
    let problem = wall_problem();
    // First solution.
    let cfg = RrtStarConfig {
        max_iterations: 5000,
        stop_at_first_solution: true,
        ..RrtStarConfig::paper()
    };
    let s = RrtStar::new(cfg)
        .unwrap()
        .plan(&problem, &Wall, &Uniform, 3)
        .unwrap();
    assert_eq!(s.stop_reason, StopReason::FirstSolution);
    assert_eq!(Some(s.iterations), s.first_solution_iteration);
    // Plateau: |c_k − c_{k−t_s}| < ε once solved.
    let e = EarlyStop {
        window: 50,
        epsilon: 0.5,
    };
    let cfg = RrtStarConfig {
        max_iterations: 20_000,
        early_stop: Some(e),
        ..RrtStarConfig::paper()
    };
    let s = RrtStar::new(cfg)
        .unwrap()
        .plan(&problem, &Wall, &Uniform, 3)
        .unwrap();
    assert_eq!(s.stop_reason, StopReason::CostPlateau);
    let k = s.iterations - 1;
    assert!((s.cost_trace[k] - s.cost_trace[k - 50]).abs() < 0.5);
    assert!(s.iterations < 20_000);
    // Time limit of zero: stops before the first iteration.
    let cfg = RrtStarConfig {
        time_limit: Some(Duration::ZERO),
        ..RrtStarConfig::paper()
    };
    let s = RrtStar::new(cfg)
        .unwrap()
        .plan(&problem, &Wall, &Uniform, 3)
        .unwrap();
    assert_eq!((s.iterations, s.stop_reason), (0, StopReason::TimeLimit));
    // Callback.
    let mut seen = 0;
    let s = planner(1000)
        .plan_with(&problem, &Wall, &Uniform, &mut SeededRng::new(3), |p| {
            seen = p.iteration;
            if p.iteration == 123 {
                Control::Stop
            } else {
                Control::Continue
            }
        })
        .unwrap();
    assert_eq!(
        (seen, s.iterations, s.stop_reason),
        (123, 123, StopReason::Callback)
    );
}

#[test]
fn start_equal_to_goal_and_direct_sight() {
    let bounds = Bounds::new(Point::new(0.0, 0.0), Point::new(100.0, 100.0)).unwrap();
    let same = Problem::new(Point::new(20.0, 20.0), Point::new(20.0, 20.0), bounds).unwrap();
    let s = planner(100).plan(&same, &Wall, &Uniform, 0).unwrap();
    assert_eq!(s.path, vec![same.start, same.goal]);
    assert_eq!(s.length, 0.0);
    // Within r_near and visible: solved before the first iteration.
    let near = Problem::new(Point::new(20.0, 20.0), Point::new(25.0, 24.0), bounds).unwrap();
    let s = planner(10).plan(&near, &Wall, &Uniform, 0).unwrap();
    assert_eq!(s.first_solution_iteration, Some(0));
    assert_eq!(s.path, vec![near.start, near.goal]);
}

#[test]
fn tree_edges_and_shortcut() {
    let problem = wall_problem();
    let cfg = RrtStarConfig {
        max_iterations: 1500,
        record_tree: true,
        ..RrtStarConfig::paper()
    };
    let plain = RrtStar::new(cfg.clone())
        .unwrap()
        .plan(&problem, &Wall, &Uniform, 5)
        .unwrap();
    assert!(!plain.tree.is_empty());
    assert!(plain.tree.iter().all(|[a, b]| Wall.is_valid_segment(a, b)));
    assert!(
        plain
            .tree
            .iter()
            .all(|[a, b]| (a - b).norm() <= cfg.step + 1e-9
                || *b == problem.goal
                || (a - b).norm() <= cfg.radius + 1e-9)
    );
    let cut = RrtStar::new(RrtStarConfig {
        shortcut: true,
        ..cfg
    })
    .unwrap()
    .plan(&problem, &Wall, &Uniform, 5)
    .unwrap();
    assert!(Wall.is_valid_path(&cut.path));
    assert_eq!(cut.unshortened_length, Some(plain.length));
    assert!(cut.length <= plain.length);
    assert!(cut.length >= wall_optimum() - 1e-9);
    assert!(cut.path.len() <= plain.path.len());
}

#[test]
fn bad_configs_and_queries_are_typed_errors() {
    let paper = RrtStarConfig::paper();
    let cases = [
        RrtStarConfig {
            step: 0.0,
            ..paper.clone()
        },
        RrtStarConfig {
            step: f64::NAN,
            ..paper.clone()
        },
        RrtStarConfig {
            radius: -7.0,
            ..paper.clone()
        },
        RrtStarConfig {
            radius: f64::INFINITY,
            ..paper.clone()
        },
        RrtStarConfig {
            max_iterations: 0,
            ..paper.clone()
        },
        RrtStarConfig {
            goal_bias: 1.5,
            ..paper.clone()
        },
        RrtStarConfig {
            early_stop: Some(EarlyStop {
                window: 0,
                epsilon: 0.1,
            }),
            ..paper.clone()
        },
        RrtStarConfig {
            early_stop: Some(EarlyStop {
                window: 5,
                epsilon: f64::NAN,
            }),
            ..paper.clone()
        },
        RrtStarConfig {
            shrinking_radius: Some(0.0),
            ..paper.clone()
        },
    ];
    for c in cases {
        assert!(RrtStar::new(c.clone()).is_err(), "{c:?} accepted");
    }
    let e = RrtStar::new(RrtStarConfig {
        step: -1.0,
        ..paper
    })
    .unwrap_err();
    assert_eq!(
        e,
        ConfigError::Positive {
            name: "step",
            value: -1.0
        }
    );
    // Start inside the wall.
    let bounds = Bounds::new(Point::new(0.0, 0.0), Point::new(100.0, 100.0)).unwrap();
    let bad = Problem::new(Point::new(50.0, 50.0), Point::new(90.0, 10.0), bounds).unwrap();
    let err = planner(10).plan(&bad, &Wall, &Uniform, 0).unwrap_err();
    assert!(err.to_string().contains("start"), "{err}");
}

#[test]
fn shrinking_radius_still_solves() {
    let problem = wall_problem();
    let cfg = RrtStarConfig {
        max_iterations: 4000,
        shrinking_radius: Some(60.0),
        ..RrtStarConfig::paper()
    };
    let s = RrtStar::new(cfg)
        .unwrap()
        .plan(&problem, &Wall, &Uniform, 2)
        .unwrap();
    assert!(s.is_success());
    assert!(s.length >= wall_optimum() - 1e-9 && s.length <= 1.3 * wall_optimum());
}

#[test]
fn first_solution_before_the_loop_stops_at_once_and_goal_is_not_repeated() {
    let bounds = Bounds::new(Point::new(0.0, 0.0), Point::new(100.0, 100.0)).unwrap();
    let near = Problem::new(Point::new(20.0, 20.0), Point::new(25.0, 24.0), bounds).unwrap();
    let cfg = RrtStarConfig {
        stop_at_first_solution: true,
        ..RrtStarConfig::paper()
    };
    let s = RrtStar::new(cfg)
        .unwrap()
        .plan(&near, &Wall, &Uniform, 0)
        .unwrap();
    assert_eq!(
        (s.iterations, s.stop_reason),
        (0, StopReason::FirstSolution)
    );
    // A heavy goal bias steers nodes exactly onto the goal: the goal must appear once.
    let problem = wall_problem();
    let cfg = RrtStarConfig {
        goal_bias: 0.5,
        max_iterations: 3000,
        ..RrtStarConfig::paper()
    };
    for seed in 0..5 {
        let s = RrtStar::new(cfg.clone())
            .unwrap()
            .plan(&problem, &Wall, &Uniform, seed)
            .unwrap();
        if s.is_success() {
            let n = s.path.len();
            assert_ne!(s.path[n - 2], s.path[n - 1], "seed {seed}: goal repeated");
        }
    }
}
